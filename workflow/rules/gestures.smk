# Gestures: synthetic (seeded, exact ground truth) and recordings, preprocessed; then
# their instantaneous kinematics, estimated once per differentiation setting.
# (outputs, inputs and params of each stage: dppla_bench.study.pipeline.stages.STAGES)


rule make_gesture:
    input:
        **stage_inputs("gesture"),
    output:
        **stage_outputs("gesture"),
    log:
        stage_log("gesture"),
    params:
        **stage_params("gesture"),
    script:
        "../scripts/make_gesture.py"


rule estimate_kinematics:
    input:
        **stage_inputs("kinematics"),
    output:
        **stage_outputs("kinematics"),
    log:
        stage_log("kinematics"),
    params:
        **stage_params("kinematics"),
    script:
        "../scripts/estimate_kinematics.py"
