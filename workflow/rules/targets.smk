# Targets of every method at every compression rate (one job per gesture: process
# start-up and JIT compile are paid once, not once per method).


rule select_targets:
    input:
        gesture=gesture_file,
    output:
        targets=expand(
            "{{study}}/targets/{{gesture}}/{method}.npz", method=RUNS.methods
        ),
    log:
        "{study}/logs/select_targets/{gesture}.log",
    threads: 2
    resources:
        mem_mb=1000,
        runtime=60,
    params:
        rates=param("rates"),
        options=method_options_of,
    script:
        "../scripts/select_targets.py"
