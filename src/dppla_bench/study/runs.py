"""The runs of a workflow invocation: the study in ``results/``, or each value of a sweep.

:class:`Runs` holds every run's config and gestures and answers what the rules
ask: the params of a job (:meth:`Runs.param`), the inputs it reads (shared between
sweep values where a stage does not depend on the swept keys, see
:func:`~dppla_bench.study.sweeps.owner`) and what the default target builds.
Its methods taking ``wildcards`` are Snakemake input and params functions.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Mapping
from functools import lru_cache
from typing import Any

from . import config as cfgs
from .gestures import gesture_entries
from .sweeps import load_sweep, owner
from .targets import method_options

_PER_RUN = ("tables/correlations.csv", "tables/errors.csv", "tables/gestures.csv", "tables/verdicts.csv",
            "tables/versus_uniform.csv", "tables/breakpoints.csv", "verdicts.md", "summary.md",
            "benchmarks/study_timings.csv", "tables/segmentation.csv", "tables/synthesis.csv",
            "figures/fig3_correlation_vs_rate.png", "figures/methods_comparison.png", "figures/geometry.png")


def entries(conf: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """The gestures of one run's config.

    Parameters
    ----------
    conf : mapping
        A run's config.

    Returns
    -------
    dict
        ``{id: entry}`` (:func:`dppla_bench.study.gestures.gesture_entries`).
    """
    return gesture_entries(synthetic=conf["synthetic"], recordings=conf["recordings"],
                           noise_mm=conf["synthetic_noise_mm"])


def arm_follows(entry: Mapping[str, Any]) -> bool:
    """Synthesised: a family's first seed or a recording, but no 9-D joint gesture
    (the arm chain follows 3-D end-points and 6-D poses).

    Parameters
    ----------
    entry : mapping
        A gesture entry.

    Returns
    -------
    bool
    """
    return entry["primary"] and not (entry["type"] == "synthetic" and entry["spec"]["kind"] == "joints")


class Runs:
    """Every run of one invocation, from the validated config.

    Parameters
    ----------
    config : the validated config (``sweep`` names a file of ``config/sweeps/``, or is a path).
    schema : the config's JSON Schema, to check the sweep's values.
    """

    def __init__(self, config: Mapping[str, Any], schema: Mapping[str, Any]):
        sweep = config["sweep"]
        self.sweep_runs: dict[str, dict[str, Any]] = {}
        if sweep:
            path = sweep if sweep.endswith(".yaml") else f"config/sweeps/{sweep}.yaml"
            self.sweep = os.path.splitext(os.path.basename(path))[0]
            self.sweep_runs = {f"results/sweeps/{self.sweep}/{r['path']}": r
                               for r in load_sweep(path, schema, config)}
            self.configs = {study: r["config"] for study, r in self.sweep_runs.items()}
        else:
            self.sweep = None
            self.configs = {"results": dict(config)}
        for conf in self.configs.values():
            cfgs.check_study(conf)
        self.base = config
        self.gestures = {study: entries(conf) for study, conf in self.configs.items()}
        # sweeps cannot change the methods (their names fix each job's outputs)
        self.methods = list(config["methods"])

    # -- wildcard constraints ------------------------------------------------
    def constraints(self) -> dict[str, str]:
        """Regular expressions of the ``study``, ``gesture`` and ``method`` wildcards."""
        ids = sorted({re.escape(g) for gs in self.gestures.values() for g in gs})
        return {"study": "|".join(re.escape(s) for s in self.configs), "gesture": "|".join(ids) or "NONE",
                "method": "|".join(self.methods)}

    # -- params ---------------------------------------------------------------
    def param(self, key: str) -> Callable[[Any], Any]:
        """A params function: the value of a dotted config key in the job's run."""
        def value(wildcards):
            return cfgs.get(self.configs[wildcards.study], key)
        return value

    def gesture_entry(self, wildcards) -> dict[str, Any]:
        return self.gestures[wildcards.study][wildcards.gesture]

    def method_options(self, wildcards) -> dict[str, dict[str, Any]]:
        return self._options(self.configs[wildcards.study])

    def _options(self, conf: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
        return {m: method_options(m, conf["methods"][m], fs=conf["fs"], differentiation=conf["differentiation"])
                for m in self.methods}

    # -- inputs ---------------------------------------------------------------
    def recording_file(self, wildcards) -> str | list:
        """The recording read by make_gesture (none for a synthetic gesture)."""
        e = self.gesture_entry(wildcards)
        if e["type"] != "recording":
            return []
        return os.path.join(self.configs[wildcards.study]["data_dir"], e["spec"]["file"])

    def _signature(self, conf: Mapping[str, Any], gesture: str, stage: str) -> Any:
        """Everything a gesture's job of one stage uses (its inputs' signatures too)."""
        e = entries(conf).get(gesture)
        base = [e, conf["fs"], conf["filter"], conf["max_gap_s"],
                conf["data_dir"] if e and e["type"] == "recording" else None]
        targets = [base, conf["rates"], self._options(conf)]
        return {"gesture": base, "targets": targets, "synthesis": [targets, conf["synthesis"]],
                "differentiation": [base, conf["differentiation_candidates"]]}[stage]

    @lru_cache(maxsize=None)  # noqa: B019 (one Runs per invocation)
    def producer(self, study: str, gesture: str, stage: str) -> str:
        """The run whose job computes a gesture's stage: the first run that agrees
        on everything the job uses (so sweep values share unchanged work)."""
        return owner(self.configs, study, lambda c: self._signature(c, gesture, stage))

    def gesture_file(self, wildcards) -> str:
        run = self.producer(wildcards.study, wildcards.gesture, "gesture")
        return f"{run}/gestures/{wildcards.gesture}.npz"

    def target_files(self, wildcards) -> list[str]:
        """Every method's targets of one gesture."""
        run = self.producer(wildcards.study, wildcards.gesture, "targets")
        return [f"{run}/targets/{wildcards.gesture}/{m}.npz" for m in self.methods]

    def gesture_tables(self, name: str, which: str = "all", stage: str | None = None) -> Callable[[Any], list[str]]:
        """An input function: one run's per-gesture tables of one kind (read from
        the producing run where the table's stage is shared)."""
        def compressed(e, conf):
            chosen = conf["rate_distortion"]["gestures"]
            return e["primary"] and (chosen is None or e["family"] in chosen)

        keep = {"all": lambda e, c: True, "compression": compressed,
                "synthetic": lambda e, c: e["type"] == "synthetic" and e["primary"],
                "synthesis": lambda e, c: arm_follows(e)}[which]

        def tables(wildcards):
            out = []
            conf = self.configs[wildcards.study]
            for g, e in self.gestures[wildcards.study].items():
                if keep(e, conf):
                    run = self.producer(wildcards.study, g, stage) if stage else wildcards.study
                    out.append(f"{run}/tables/gestures/{g}/{name}")
            return out
        return tables

    # -- the sweep's summary -------------------------------------------------------
    def sweep_tables(self, wildcards) -> list[str]:
        return [f"{study}/tables/correlations.csv" for study in self.sweep_runs]

    def sweep_columns(self, wildcards) -> dict[str, dict[str, Any]]:
        """``{table: {swept key: value}}``: numbers as numbers, presets by name."""
        return {f"{study}/tables/correlations.csv": {k: (v if isinstance(v, (int, float)) else r["labels"][k])
                                                     for k, v in r["values"].items()}
                for study, r in self.sweep_runs.items()}

    def sweep_families(self, wildcards) -> dict[str, str]:
        """``{gesture id: family}`` over every value (noise sweeps rename gestures)."""
        return {g: e["spec"]["name"] for gs in self.gestures.values() for g, e in gs.items()}

    def sweep_rates(self, wildcards) -> list[float]:
        """Rates shown in the sweep figure: the figure rate and the highest rate."""
        return sorted({self.base["figures"]["rate"], max(self.base["rates"])})

    # -- targets of the default rule ------------------------------------------
    def run_outputs(self, study: str, full: bool = True) -> list[str]:
        """What one run builds: tables and summary figures; with ``full``, also the
        compression benchmark and the per-gesture figures (not per sweep value),
        both for the primary gestures (a family's first seed, every recording)."""
        gs = self.gestures[study]
        out = [f"{study}/{p}" for p in _PER_RUN]
        if any(e["type"] == "synthetic" for e in gs.values()) and self.configs[study]["differentiation_candidates"]:
            out += [f"{study}/tables/differentiation.csv", f"{study}/figures/differentiation.png"]
        if full:
            out += [f"{study}/tables/rate_distortion.csv", f"{study}/figures/rate_distortion.png"]
            for fig in ("fig1_targets", "fig2_zscored", "fig3_correlation_vs_rate", "fig4_segmentation"):
                out += [f"{study}/figures/{fig}/{g}.png" for g, e in gs.items() if e["primary"]]
            for fig in ("fig5_targets_error", "fig6_wrist"):
                out += [f"{study}/figures/{fig}/{g}.png" for g, e in gs.items() if arm_follows(e)]
        return out

    def outputs(self) -> list[str]:
        """Everything the default target builds: the study, or every value of the
        sweep (tables and summary figures) and the sweep's summary."""
        if not self.sweep:
            return self.run_outputs("results")
        out = [f for study in self.configs for f in self.run_outputs(study, full=False)]
        return out + [f"results/sweeps/{self.sweep}/summary.csv", f"results/sweeps/{self.sweep}/summary.png"]
