# Gestures: synthetic (seeded, exact ground truth) and recordings, preprocessed; then
# their instantaneous kinematics, estimated once per differentiation setting.
# (outputs, inputs and params of each stage: dppla_bench.study.pipeline.stages.STAGES)


rule make_gesture:
    input:
        **RUNS.stage_inputs("gesture"),
    output:
        **RUNS.stage_outputs("gesture"),
    log:
        RUNS.stage_log("gesture"),
    benchmark:
        RUNS.stage_benchmark("gesture")
    params:
        **RUNS.stage_params("gesture"),
    script:
        "../scripts/make_gesture.py"


rule estimate_kinematics:
    input:
        **RUNS.stage_inputs("kinematics"),
    output:
        **RUNS.stage_outputs("kinematics"),
    log:
        RUNS.stage_log("kinematics"),
    benchmark:
        RUNS.stage_benchmark("kinematics")
    params:
        **RUNS.stage_params("kinematics"),
    script:
        "../scripts/estimate_kinematics.py"
