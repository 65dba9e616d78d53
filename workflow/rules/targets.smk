# Targets of every method at every compression rate (one job per gesture: process
# start-up and JIT compile are paid once, not once per method).


rule select_targets:
    input:
        **RUNS.stage_inputs("targets"),
    output:
        **RUNS.stage_outputs("targets"),
    log:
        RUNS.stage_log("targets"),
    benchmark:
        RUNS.stage_benchmark("targets")
    # memory and runtime: profiles/default
    threads: 2
    params:
        **RUNS.stage_params("targets"),
    script:
        "../scripts/select_targets.py"
