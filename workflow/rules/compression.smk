# Compression as its users measure it: error against stored floats, per gesture, for
# linear / Bezier / Hermite DPPLA, Blender's Decimate (the optional `peers` extra: without
# it the table says Blender was not run), Douglas-Peucker, uniform keys + cubic spline and
# curvature extrema. Options: the `rate_distortion` block of the config.


rule rate_distortion_gesture:
    input:
        gesture=gesture_file,
    output:
        table="{study}/tables/gestures/{gesture}/rate_distortion.csv",
    log:
        "{study}/logs/rate_distortion_gesture/{gesture}.log",
    params:
        shares=param("rate_distortion.shares"),
        schemes=param("rate_distortion.schemes"),
        blender=param("rate_distortion.blender"),
        blender_ratios=param("rate_distortion.blender_ratios"),
        blender_errors=param("rate_distortion.blender_errors_m"),
    script:
        "../scripts/rate_distortion.py"


rule rate_distortion:
    input:
        tables=gesture_tables("rate_distortion.csv", "compression"),
    output:
        table=report(
            "{study}/tables/rate_distortion.csv",
            caption="../report/rate_distortion.rst",
            category="Compression",
        ),
        figure=report(
            "{study}/figures/rate_distortion.png",
            caption="../report/rate_distortion.rst",
            category="Compression",
        ),
        svg="{study}/figures/rate_distortion.svg",
    log:
        "{study}/logs/rate_distortion.log",
    script:
        "../scripts/plot_rate_distortion.py"
