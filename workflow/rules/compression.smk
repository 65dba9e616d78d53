# Compression as its users measure it: error against stored floats, per gesture, for
# linear / Bezier / Hermite DPPLA and the DPPLA knot-density splines, against Blender's
# Decimate (the optional `peers` extra: without it the table says Blender was not run),
# Douglas-Peucker, uniform keys + cubic spline, least-squares and FITPACK splines and
# curvature extrema; whole postures of the config's `skeletons` (every joint, keyed per
# channel by Blender); the verdicts (best DPPLA scheme against the peers and Blender).
# Options: the `rate_distortion` block of the config.


rule rate_distortion_gesture:
    input:
        **RUNS.stage_inputs("compression"),
    output:
        **RUNS.stage_outputs("compression"),
    log:
        RUNS.stage_log("compression"),
    benchmark:
        RUNS.stage_benchmark("compression")
    params:
        **RUNS.stage_params("compression"),
    script:
        "../scripts/rate_distortion.py"


rule rate_distortion_skeleton:
    input:
        recording=RUNS.skeleton_file,
    output:
        table="{study}/tables/skeletons/{skeleton}/rate_distortion.csv",
    log:
        "{study}/logs/rate_distortion_skeleton/{skeleton}.log",
    benchmark:
        "{study}/benchmarks/rules/rate_distortion_skeleton/{skeleton}.tsv"
    params:
        entry=RUNS.skeleton_entry,
        fs=RUNS.param("fs"),
        filter=RUNS.param("filter"),
        max_gap_s=RUNS.param("max_gap_s"),
        shares=RUNS.param("rate_distortion.shares"),
        schemes=RUNS.param("rate_distortion.skeleton_schemes"),
        blender=RUNS.param("rate_distortion.blender"),
        blender_ratios=RUNS.param("rate_distortion.skeleton_blender_ratios"),
        max_share=RUNS.param("rate_distortion.max_share"),
    script:
        "../scripts/rate_distortion_skeleton.py"


rule rate_distortion:
    input:
        tables=RUNS.gesture_tables("compression", "table", "compression"),
        skeletons=RUNS.skeleton_tables,
    output:
        **figure_outputs("rate_distortion"),
        table=report(
            "{study}/tables/rate_distortion.csv",
            caption="../report/rate_distortion.rst",
            category="Compression",
        ),
        summary=report(
            "{study}/tables/compression_summary.csv",
            caption="../report/compression_summary.rst",
            category="Compression",
        ),
    log:
        "{study}/logs/rate_distortion.log",
    benchmark:
        "{study}/benchmarks/rules/rate_distortion/run.tsv"
    script:
        "../scripts/plot_rate_distortion.py"
