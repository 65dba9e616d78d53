# Targets of every method at every compression rate (one job per gesture: process
# start-up and JIT compile are paid once, not once per method).


rule select_targets:
    input:
        gesture="results/gestures/{gesture}.npz",
    output:
        targets=expand("results/targets/{{gesture}}/{method}.npz", method=METHOD_NAMES),
    log:
        "logs/select_targets/{gesture}.log",
    threads: 2
    resources:
        mem_mb=1000,
        runtime=60,
    script:
        "../scripts/select_targets.py"
