# Targets of every method at every compression rate (one job per gesture x method).


rule select_targets:
    input:
        gesture="results/gestures/{gesture}.npz",
    output:
        targets="results/targets/{gesture}/{method}.npz",
    log:
        "logs/select_targets/{gesture}/{method}.log",
    threads: method_threads
    resources:
        mem_mb=1000,
        runtime=30,
    script:
        "../scripts/select_targets.py"
