# Helpers of the workflow: the config (coerced, validated, checked), the runs (the
# study in results/, or each value of a sweep), and the params and inputs of jobs.
import os
import re
from functools import lru_cache

import yaml
from snakemake.utils import validate

from dppla_bench.study import gesture_entries, method_options
from dppla_bench.study import config as cfgs
from dppla_bench.study.sweeps import load_sweep, owner

with open(
    os.path.join(workflow.basedir, "workflow", "schemas", "config.schema.yaml")
) as fh:
    SCHEMA = yaml.safe_load(fh)
config.update(cfgs.coerce(dict(config), SCHEMA))
validate(config, schema="../schemas/config.schema.yaml")
cfgs.check_study(config)

SWEEP = config["sweep"]
if SWEEP:
    SWEEP_FILE = SWEEP if SWEEP.endswith(".yaml") else f"config/sweeps/{SWEEP}.yaml"
    SWEEP = os.path.splitext(os.path.basename(SWEEP_FILE))[0]
    SWEEP_RUNS = {
        f"results/sweeps/{SWEEP}/{r['path']}": r
        for r in load_sweep(SWEEP_FILE, SCHEMA, config)
    }
    RUNS = {study: r["config"] for study, r in SWEEP_RUNS.items()}
    for conf in RUNS.values():
        cfgs.check_study(conf)
else:
    SWEEP_RUNS = {}
    RUNS = {"results": config}


def entries(conf):
    """The gestures of one run's config, ``{id: entry}``."""
    return gesture_entries(
        synthetic=conf["synthetic"],
        recordings=conf["recordings"],
        noise_mm=conf["synthetic_noise_mm"],
    )


GESTURES = {study: entries(conf) for study, conf in RUNS.items()}
# sweeps cannot change the methods (their names fix each job's outputs)
METHOD_NAMES = list(config["methods"])


wildcard_constraints:
    study="|".join(re.escape(s) for s in RUNS),
    gesture="|".join(sorted({re.escape(g) for gs in GESTURES.values() for g in gs}))
    or "NONE",
    method="|".join(METHOD_NAMES),


def param(key):
    """A params function: the value of a dotted config key in the job's run."""

    def value(wildcards):
        return cfgs.get(RUNS[wildcards.study], key)

    return value


def gesture_signature(conf, gesture):
    """Everything the make_gesture job of a gesture uses, in one run's config."""
    e = entries(conf).get(gesture)
    data = conf["data_dir"] if e and e["type"] == "recording" else None
    return [e, conf["fs"], conf["filter"], conf["max_gap_s"], data]


def options_of(conf):
    """Every method's options, with the study's fs/differentiation where used."""
    return {
        m: method_options(
            m,
            conf["methods"][m],
            fs=conf["fs"],
            differentiation=conf["differentiation"],
        )
        for m in METHOD_NAMES
    }


def stage_signature(conf, gesture, stage):
    """Everything a gesture's job of one stage uses (its inputs' signatures too)."""
    base = gesture_signature(conf, gesture)
    targets = [base, conf["rates"], options_of(conf)]
    return {
        "gesture": base,
        "targets": targets,
        "synthesis": [targets, conf["synthesis"]],
        "differentiation": [base, conf["differentiation_candidates"]],
    }[stage]


@lru_cache(maxsize=None)
def producer(study, gesture, stage):
    """The run whose job computes a gesture's stage: the first run of a sweep
    that agrees on everything the job uses (so sweeps share unchanged work)."""
    return owner(RUNS, study, lambda c: stage_signature(c, gesture, stage))


def gesture_entry(wildcards):
    return GESTURES[wildcards.study][wildcards.gesture]


def recording_file(wildcards):
    """The recording read by make_gesture (none for a synthetic gesture)."""
    e = gesture_entry(wildcards)
    if e["type"] != "recording":
        return []
    return os.path.join(RUNS[wildcards.study]["data_dir"], e["spec"]["file"])


def method_options_of(wildcards):
    return options_of(RUNS[wildcards.study])


def gesture_file(wildcards):
    run = producer(wildcards.study, wildcards.gesture, "gesture")
    return f"{run}/gestures/{wildcards.gesture}.npz"


def target_files(wildcards):
    """Every method's targets of one gesture."""
    run = producer(wildcards.study, wildcards.gesture, "targets")
    return [f"{run}/targets/{wildcards.gesture}/{m}.npz" for m in METHOD_NAMES]


def gesture_tables(name, which="all", stage=None):
    """An input function: one run's per-gesture tables of one kind (read from
    the producing run where the table's stage is shared)."""

    def tables(wildcards):
        keep = {
            "all": lambda e: True,
            "synthetic": lambda e: e["type"] == "synthetic",
            "synthesis": arm_follows,
        }[which]
        out = []
        for g, e in GESTURES[wildcards.study].items():
            if keep(e):
                run = producer(wildcards.study, g, stage) if stage else wildcards.study
                out.append(f"{run}/tables/gestures/{g}/{name}")
        return out

    return tables


def arm_follows(entry):
    """The arm chain follows 3-D end-points and 6-D poses, not 9-D joint gestures."""
    return not (entry["type"] == "synthetic" and entry["spec"]["kind"] == "joints")


def run_outputs(study, figures=True):
    """What one run of the study builds (per-gesture figures only if asked)."""
    gs = GESTURES[study]
    conf = RUNS[study]
    out = [
        f"{study}/{p}"
        for p in (
            "tables/correlations.csv",
            "tables/errors.csv",
            "tables/paper_comparison.csv",
            "paper_comparison.md",
            "benchmarks/study_timings.csv",
            "tables/segmentation.csv",
            "tables/synthesis.csv",
            "figures/fig3_correlation_vs_rate.png",
            "figures/methods_comparison.png",
        )
    ]
    synthetic = [g for g, e in gs.items() if e["type"] == "synthetic"]
    if synthetic and conf["differentiation_candidates"]:
        out += [
            f"{study}/tables/differentiation.csv",
            f"{study}/figures/differentiation.png",
        ]
    if (
        figures
    ):  # the per-gesture figures and the compression benchmark: not per sweep value
        out += [
            f"{study}/tables/rate_distortion.csv",
            f"{study}/figures/rate_distortion.png",
        ]
        for fig in ("fig1_targets", "fig2_zscored", "fig3_correlation_vs_rate"):
            out += [f"{study}/figures/{fig}/{g}.png" for g in gs]
        out += [f"{study}/figures/fig4_segmentation/{g}.png" for g in gs]
        for fig in ("fig5_targets_error", "fig6_wrist"):
            out += [
                f"{study}/figures/{fig}/{g}.png"
                for g, e in gs.items()
                if arm_follows(e)
            ]
    return out


def study_outputs():
    """Everything the default target builds: the study, or every value of the sweep and
    the sweep's summary (tables and summary figures only, per value)."""
    if not SWEEP:
        return run_outputs("results")
    out = [f for study in RUNS for f in run_outputs(study, figures=False)]
    return out + [
        f"results/sweeps/{SWEEP}/summary.csv",
        f"results/sweeps/{SWEEP}/summary.png",
    ]


def sweep_tables(wildcards):
    return [f"{study}/tables/correlations.csv" for study in SWEEP_RUNS]


def sweep_columns(wildcards):
    """``{run path: {swept key: value}}``: numbers as numbers, presets by name."""
    return {
        f"{study}/tables/correlations.csv": {
            k: (v if isinstance(v, (int, float)) else r["labels"][k])
            for k, v in r["values"].items()
        }
        for study, r in SWEEP_RUNS.items()
    }


def sweep_families(wildcards):
    """``{gesture id: family}`` over every value (noise sweeps rename gestures)."""
    return {g: e["spec"]["name"] for gs in GESTURES.values() for g, e in gs.items()}


def sweep_rates(wildcards):
    """Rates shown in the sweep figure: the figure rate and the highest rate."""
    return sorted({config["figures"]["rate"], max(config["rates"])})
