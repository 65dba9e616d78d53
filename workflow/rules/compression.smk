# Compression as its users measure it: error against stored floats, per gesture, for
# linear / Bezier / Hermite DPPLA, Blender's Decimate (the optional `peers` extra: without
# it the table says Blender was not run), Douglas-Peucker, uniform keys + cubic spline and
# curvature extrema. Not part of `rule all` until the lead wires it; the values below
# are defaults that a `rate_distortion` config key (not yet in the schema) overrides.

RATE_DISTORTION = {
    "shares": [0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5],
    "schemes": [
        "dppla_linear",
        "dppla_bezier",
        "dppla_hermite",
        "douglas_peucker",
        "curvature_extrema",
        "uniform_spline",
    ],
    "blender": True,
    "blender_ratios": [0.8, 0.9, 0.95, 0.98, 0.99, 0.995],
    "blender_errors_m": [1e-4, 3e-4, 1e-3, 3e-3],
}
RATE_DISTORTION.update(config.get("rate_distortion", {}))


rule rate_distortion_gesture:
    input:
        gesture=gesture_file,
    output:
        table="{study}/tables/gestures/{gesture}/rate_distortion.csv",
    log:
        "{study}/logs/rate_distortion_gesture/{gesture}.log",
    params:
        shares=RATE_DISTORTION["shares"],
        schemes=RATE_DISTORTION["schemes"],
        blender=RATE_DISTORTION["blender"],
        blender_ratios=RATE_DISTORTION["blender_ratios"],
        blender_errors=RATE_DISTORTION["blender_errors_m"],
    script:
        "../scripts/rate_distortion.py"


rule rate_distortion:
    input:
        tables=gesture_tables("rate_distortion.csv"),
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
