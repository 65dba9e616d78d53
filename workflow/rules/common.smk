# Helpers of the workflow: config validation, gesture and method lists, targets.
from snakemake.utils import validate

from dppla_bench.study import gesture_entries

validate(config, schema="../schemas/config.schema.yaml")

GESTURES = gesture_entries(config)
SYNTHETIC = [g for g, e in GESTURES.items() if e["type"] == "synthetic"]
# the arm chain follows 3-D end-points and 6-D poses, not the 9-D joint gestures
SYNTHESIS = [
    g
    for g, e in GESTURES.items()
    if not (e["type"] == "synthetic" and e["spec"]["kind"] == "joints")
]

missing = set(config["synthesis"]["methods"]) - set(config["methods"])
if missing:
    raise ValueError(f"synthesis.methods {sorted(missing)} are not in methods")
METHOD_NAMES = list(config["methods"])

missing = set(config["synthesis"]["rates"]) - set(config["rates"])
if missing:
    raise ValueError(f"synthesis.rates {sorted(missing)} are not in rates")
if config["figures"]["rate"] not in config["synthesis"]["rates"]:
    raise ValueError(
        f"figures.rate={config['figures']['rate']} must be one of synthesis.rates"
    )

if config["figures"]["rate"] not in config["rates"]:
    raise ValueError(
        f"figures.rate={config['figures']['rate']} is not one of rates={config['rates']}"
    )


wildcard_constraints:
    gesture="|".join(GESTURES) if GESTURES else "NONE",


def gesture_entry(wildcards):
    """The config entry of one gesture."""
    return GESTURES[wildcards.gesture]


def method_targets(wildcards):
    """Every method's targets of one gesture."""
    return expand(
        "results/targets/{gesture}/{method}.npz",
        gesture=wildcards.gesture,
        method=METHOD_NAMES,
    )


def gesture_tables(name):
    """Per-gesture tables of one kind (input of an aggregation)."""
    return expand(
        "results/tables/gestures/{gesture}/{name}", gesture=GESTURES, name=name
    )


def synthetic_tables(name):
    return expand(
        "results/tables/gestures/{gesture}/{name}", gesture=SYNTHETIC, name=name
    )


def synthesis_tables(name):
    return expand(
        "results/tables/gestures/{gesture}/{name}", gesture=SYNTHESIS, name=name
    )


def study_outputs():
    """Everything `rule all` builds."""
    out = [
        "results/tables/correlations.csv",
        "results/tables/errors.csv",
        "results/tables/paper_comparison.csv",
        "results/paper_comparison.md",
        "results/benchmarks/study_timings.csv",
        "results/figures/fig3_correlation_vs_rate.png",
        "results/figures/methods_comparison.png",
        "results/tables/segmentation.csv",
        "results/tables/synthesis.csv",
    ]
    out += expand("results/figures/fig4_segmentation/{gesture}.png", gesture=GESTURES)
    out += expand("results/figures/fig5_targets_error/{gesture}.png", gesture=SYNTHESIS)
    out += expand("results/figures/fig6_wrist/{gesture}.png", gesture=SYNTHESIS)
    out += expand("results/figures/fig1_targets/{gesture}.png", gesture=GESTURES)
    out += expand("results/figures/fig2_zscored/{gesture}.png", gesture=GESTURES)
    out += expand(
        "results/figures/fig3_correlation_vs_rate/{gesture}.png", gesture=GESTURES
    )
    if SYNTHETIC and config["differentiation_candidates"]:
        out += [
            "results/tables/differentiation.csv",
            "results/figures/differentiation.png",
        ]
    return out
