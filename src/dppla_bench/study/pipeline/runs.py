"""The runs of a workflow invocation: the study in ``results/``, or each value of a sweep.

:class:`Runs` holds every run's config and gestures and answers what the rules
ask. A per-gesture stage's rule (:data:`~dppla_bench.study.pipeline.stages.STAGES`) takes
its outputs, inputs and params from :meth:`Runs.stage_outputs`,
:meth:`Runs.stage_inputs` and :meth:`Runs.stage_params`; a job is shared between
the values of a sweep when everything it receives agrees (:meth:`Runs.producer`).
The per-run rules keep their output paths in the rule files: :meth:`Runs.outputs`
reads them from Snakemake's ``rules`` object. Methods taking ``wildcards`` are
Snakemake input and params functions.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Mapping
from functools import lru_cache
from typing import Any

from . import config as cfgs
from .stages import DERIVED, STAGES, entries, param_value, skeleton_entries
from .sweeps import load_sweep, owner

#: the rules a run builds (``"all"`` of their outputs, or the named ones), and when:
#: always, only with synthetic gestures and differentiation candidates, only in a full run
RUN_RULES: tuple[tuple[str, str], ...] = (
    ("aggregate_tables", "always"),
    ("aggregate_synthesis", "always"),
    ("judge_claims", "always"),
    ("regime", "always"),
    ("write_summary", "always"),
    ("plot_summary", "always"),
    ("aggregate_sensitivity", "full"),
    ("timescale", "full"),
    ("stroke_gaps", "always"),
    ("plot_stroke_gaps", "always"),
    ("aggregate_differentiation", "differentiation"),
    ("rate_distortion", "full"),
    ("build_paper", "full"),
)
#: the per-gesture figure rules and which gestures they draw
FIGURE_RULES: tuple[tuple[str, str], ...] = (("plot_gesture", "primary"), ("plot_synthesis", "synthesis_shown"))


def arm_can_follow(entry: Mapping[str, Any]) -> bool:
    """Synthesised: every seed of a family and every recording, but no 9-D joint gesture
    (the arm chain follows 3-D end-points and 6-D poses).

    Parameters
    ----------
    entry : mapping
        A gesture entry.

    Returns
    -------
    bool
    """
    return not (entry["type"] == "synthetic" and entry["spec"]["kind"] == "joints")


def arm_follows(entry: Mapping[str, Any]) -> bool:
    """Synthesised and drawn (figures 5-6): a family's first seed or a recording that
    :func:`arm_can_follow`.

    Parameters
    ----------
    entry : mapping
        A gesture entry.

    Returns
    -------
    bool
    """
    return entry["primary"] and arm_can_follow(entry)


def _compressed(entry: Mapping[str, Any], conf: Mapping[str, Any]) -> bool:
    """A family's first seed listed in ``rate_distortion.gestures`` (None: every family), or a
    recording whose sheet row says ``compress`` yes."""
    if not entry["primary"]:
        return False
    if entry["type"] == "recording":
        return entry["spec"]["name"] in cfgs.compressed_recordings(conf)
    chosen = conf["rate_distortion"]["gestures"]
    return chosen is None or entry["family"] in chosen


#: the longest synthetic gestures the differentiation check runs on (its smoothing-spline
#: candidate costs 36 s at 10000 samples; the 10000-sample families repeat the 3000-sample kinds)
CHECK_MAX_SAMPLES = 5000

#: which gestures a table or a figure is made for
WHICH: dict[str, Callable[[Mapping[str, Any], Mapping[str, Any]], bool]] = {
    "all": lambda e, c: True,
    "primary": lambda e, c: e["primary"],
    "checked": lambda e, c: (e["type"] == "synthetic" and e["primary"]
                               and int(e["spec"]["n_samples"]) <= CHECK_MAX_SAMPLES),
    "synthesis": lambda e, c: arm_can_follow(e),
    "synthesis_shown": lambda e, c: arm_follows(e),
    "compression": _compressed,
    "recording": lambda e, c: e["type"] == "recording",
}


#: the config's blocks that the primary verdicts do not read (figures, the compression
#: and synthesis studies, the benchmark, the time-scale law, the sensitivity itself)
UNREAD_KEYS = ("figures", "rate_distortion", "synthesis", "benchmark", "timescale", "sensitivity",
               "differentiation_candidates")


def verdict_config(conf: Mapping[str, Any], n_resamples: int) -> dict[str, Any]:
    """What of a value's config :func:`primary_of` reads, so that a sensitivity job's
    params change only when its verdicts can (``bootstrap.n_resamples`` is the
    sensitivity's own).

    Parameters
    ----------
    conf : mapping
        A run's config.
    n_resamples : int
        The sensitivity's bootstrap resamples.

    Returns
    -------
    dict
    """
    out = {k: v for k, v in conf.items() if k not in UNREAD_KEYS}
    out["bootstrap"] = dict(conf["bootstrap"], n_resamples=int(n_resamples))
    return out


class Runs:
    """Every run of one invocation, from the validated config.

    Parameters
    ----------
    config : mapping
        The validated config (``sweep`` names a file of ``config/sweeps/``, or is a path).
    schema : mapping
        The config's JSON Schema, to check the sweep's values.
    rules : object, optional
        Snakemake's ``rules`` namespace (read lazily, once every rule is defined):
        the per-run output paths are those of the rules.
    stages : mapping, optional
        The per-gesture stages (default :data:`~dppla_bench.study.pipeline.stages.STAGES`).
    """

    def __init__(self, config: Mapping[str, Any], schema: Mapping[str, Any], rules: Any = None,
                 stages: Mapping[str, Any] | None = None):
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
        for study, conf in self.configs.items():
            cfgs.check_study(conf)
            self.configs[study] = cfgs.complete(dict(conf))  # the plan's roles: the sheet's
        self.base = config
        self.rules = rules
        self.stages = dict(STAGES if stages is None else stages)
        self.gestures = {study: entries(conf) for study, conf in self.configs.items()}
        # the sensitivity of the main study: each value of each listed sweep, run in one job
        self.sensitivity: dict[str, list[dict[str, Any]]] = {}
        if not sweep:
            for name in config["sensitivity"]["sweeps"]:
                n = config["sensitivity"]["n_resamples"]
                self.sensitivity[name] = [{"labels": dict(r["labels"]),
                                           "config": verdict_config(cfgs.complete(dict(r["config"])), n)}
                                          for r in load_sweep(f"config/sweeps/{name}.yaml", schema, config)]
        # sweeps cannot change the methods (their names fix each job's outputs)
        self.methods = list(config["methods"])

    # -- wildcard constraints ------------------------------------------------
    def constraints(self) -> dict[str, str]:
        """Regular expressions of the ``study``, ``gesture`` and ``method`` wildcards.

        Returns
        -------
        dict
        """
        ids = sorted({re.escape(g) for gs in self.gestures.values() for g in gs})
        return {"study": "|".join(re.escape(s) for s in self.configs), "gesture": "|".join(ids) or "NONE",
                "method": "|".join(self.methods)}

    # -- params ---------------------------------------------------------------
    def param(self, key: str) -> Callable[[Any], Any]:
        """A params function: the value of a dotted config key in the job's run.

        Parameters
        ----------
        key : str

        Returns
        -------
        callable
        """
        def value(wildcards):
            return cfgs.get(self.configs[wildcards.study], key)
        return value

    def _value(self, spec: str, study: str, gesture: str) -> Any:
        return param_value(self.configs[study], spec, gesture)

    def stage_params(self, stage: str) -> dict[str, Callable[[Any], Any]]:
        """The params of a stage's rule: name -> params function.

        Parameters
        ----------
        stage : str
            A key of the stages.

        Returns
        -------
        dict
        """
        def function(spec):
            return lambda wildcards: self._value(spec, wildcards.study, wildcards.gesture)
        return {name: function(spec) for name, spec in self.stages[stage].params.items()}

    # -- outputs and inputs of the stages --------------------------------------
    def _paths(self, stage: str, name: str, study: str, gesture: str) -> str | list[str]:
        pattern = f"{study}/{self.stages[stage].outputs[name]}"
        if "{method}" in pattern:
            return [pattern.format(study=study, gesture=gesture, method=m) for m in self.methods]
        return pattern.format(study=study, gesture=gesture)

    def stage_outputs(self, stage: str) -> dict[str, str | list[str]]:
        """The outputs of a stage's rule (``{study}`` and ``{gesture}`` left as wildcards).

        Parameters
        ----------
        stage : str

        Returns
        -------
        dict
            Name -> path pattern (a list, one per method, where the path has ``{method}``).
        """
        return {name: self._paths(stage, name, "{study}", "{gesture}") for name in self.stages[stage].outputs}

    def stage_log(self, stage: str) -> str:
        """The log of a stage's job.

        Parameters
        ----------
        stage : str

        Returns
        -------
        str
        """
        return f"{{study}}/logs/{self.stages[stage].rule}/{{gesture}}.log"

    def stage_benchmark(self, stage: str) -> str:
        """The benchmark file of a stage's job (wall and CPU seconds, peak memory), summed
        per rule by :func:`dppla_bench.study.reporting.jobs.rule_table`.

        Parameters
        ----------
        stage : str

        Returns
        -------
        str
        """
        return f"{{study}}/benchmarks/rules/{self.stages[stage].rule}/{{gesture}}.tsv"

    def output_of(self, stage: str, name: str | None = None) -> Callable[[Any], str | list[str]]:
        """An input function: one output of a stage (its first by default), from the run that makes it.

        Parameters
        ----------
        stage : str
        name : str, optional

        Returns
        -------
        callable
        """
        name = name or next(iter(self.stages[stage].outputs))

        def path(wildcards):
            run = self.producer(wildcards.study, wildcards.gesture, stage)
            return self._paths(stage, name, run, wildcards.gesture)
        return path

    def stage_inputs(self, stage: str) -> dict[str, Callable[[Any], Any]]:
        """The inputs of a stage's rule: the upstream stages' first outputs and its files.

        Parameters
        ----------
        stage : str

        Returns
        -------
        dict
            Name (the upstream stage, or the file's name) -> input function.
        """
        s = self.stages[stage]
        out = {up: self.output_of(up) for up in s.inputs}
        for name, spec in s.files.items():
            out[name] = (lambda sp: lambda wildcards: self._value(sp, wildcards.study, wildcards.gesture))(spec)
        return out

    # -- sharing between the runs of a sweep ------------------------------------
    def signature(self, study: str, gesture: str, stage: str) -> Any:
        """Everything a stage's job of one run receives: its params, its files and
        the signatures of the stages it reads.

        Parameters
        ----------
        study, gesture, stage : str

        Returns
        -------
        dict
            JSON-serialisable.
        """
        s = self.stages[stage]
        if gesture not in self.gestures[study]:
            return None
        return {"params": {n: self._value(spec, study, gesture) for n, spec in s.params.items()},
                "files": {n: self._value(spec, study, gesture) for n, spec in s.files.items()},
                "inputs": {up: self.signature(study, gesture, up) for up in s.inputs}}

    @lru_cache(maxsize=None)  # noqa: B019 (one Runs per invocation)
    def producer(self, study: str, gesture: str, stage: str) -> str:
        """The run whose job computes a gesture's stage: the first run that agrees
        on everything the job receives (so sweep values share unchanged work).

        Parameters
        ----------
        study, gesture, stage : str

        Returns
        -------
        str
        """
        return owner(list(self.configs), study, lambda run: self.signature(run, gesture, stage))

    def gesture_tables(self, stage: str, name: str, which: str = "all") -> Callable[[Any], list[str]]:
        """An input function: one output of a stage for every gesture of the run it
        concerns, each from the run that makes it.

        Parameters
        ----------
        stage, name : str
            The stage and its output.
        which : str
            A key of :data:`WHICH`.

        Returns
        -------
        callable
        """
        def tables(wildcards):
            conf = self.configs[wildcards.study]
            return [self._paths(stage, name, self.producer(wildcards.study, g, stage), g)
                    for g, e in self.gestures[wildcards.study].items() if WHICH[which](e, conf)]
        return tables

    # -- the sensitivity of the primary verdicts ----------------------------------
    def sensitivity_files(self, wildcards) -> list[str]:
        """Every sensitivity sweep's table (an input function)."""
        if wildcards.study != "results" or self.sweep:
            return []
        pattern = str(self.rules.sensitivity_sweep.output.table)
        return [pattern.format(study=wildcards.study, sweep=name) for name in self.sensitivity]

    def sensitivity_values(self, wildcards) -> list[dict[str, Any]]:
        """``[{"labels": {key: label}, "config": the value's config}]`` of one sweep (a params function)."""
        return self.sensitivity[wildcards.sweep]

    def sensitivity_recordings(self, wildcards) -> list[str]:
        """The recordings that one sensitivity sweep reads (an input function)."""
        return sorted({DERIVED["recording"](v["config"], g) for v in self.sensitivity[wildcards.sweep]
                       for g, e in entries(v["config"]).items() if e["type"] == "recording"})

    # -- the regime table ------------------------------------------------------------
    def regime_targets(self, wildcards) -> list[str]:
        """The exact method's targets of every recording of a run (an input function)."""
        from ...methods import exact_method

        conf, exact = self.configs[wildcards.study], exact_method()
        pattern = self.stages["targets"].outputs["targets"]
        return [f"{self.producer(wildcards.study, g, 'targets')}/{pattern}".format(gesture=g, method=exact)
                for g, e in self.gestures[wildcards.study].items() if WHICH["recording"](e, conf)]

    # -- the whole postures of the rate-distortion study ------------------------------
    def skeleton_file(self, wildcards) -> str:
        """The recording of one whole-posture entry (an input function)."""
        conf = self.configs[wildcards.study]
        return os.path.join(conf["data_dir"], self.skeleton_entry(wildcards)["spec"]["file"])

    def skeleton_entry(self, wildcards) -> dict[str, Any]:
        """One whole-posture entry (a params function)."""
        return skeleton_entries(self.configs[wildcards.study])[wildcards.skeleton]

    def skeleton_tables(self, wildcards) -> list[str]:
        """Every whole-posture rate-distortion table of a run (an input function)."""
        pattern = str(self.rules.rate_distortion_skeleton.output.table)
        return [pattern.format(study=wildcards.study, skeleton=name)
                for name in skeleton_entries(self.configs[wildcards.study])]

    def full_only(self, rule: str, name: str) -> Callable[[Any], list[str]]:
        """An input function: a per-run output of ``rule`` in the full study, nothing in a sweep's runs."""
        def files(wildcards):
            if self.sweep or wildcards.study != "results":
                return []
            return [str(getattr(getattr(self.rules, rule).output, name)).format(study=wildcards.study)]
        return files

    # -- the sweep's summary -------------------------------------------------------
    def _run_output(self, rule: str, name: str, study: str) -> str:
        return str(getattr(getattr(self.rules, rule).output, name)).format(study=study)

    def sweep_tables(self, wildcards) -> list[str]:
        """Every value's correlation table (an input function)."""
        return [self._run_output("aggregate_tables", "correlations", study) for study in self.sweep_runs]

    def sweep_columns(self, wildcards) -> dict[str, dict[str, Any]]:
        """``{table: {swept key: value}}``: numbers as numbers, presets by name."""
        return {self._run_output("aggregate_tables", "correlations", study):
                {k: (v if isinstance(v, (int, float)) else r["labels"][k]) for k, v in r["values"].items()}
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
        compression benchmark and the per-gesture figures (not per sweep value).

        Parameters
        ----------
        study : str
        full : bool

        Returns
        -------
        list of str
        """
        gs, conf = self.gestures[study], self.configs[study]
        when = {"always": True, "full": full,
                "differentiation": any(e["type"] == "synthetic" for e in gs.values())
                and bool(conf["differentiation_candidates"])}
        out = []
        for rule, cond in RUN_RULES:
            if when[cond]:
                out += [str(f).format(study=study) for f in getattr(self.rules, rule).output]
        for rule, which in FIGURE_RULES if full else ():
            patterns = [str(f) for f in getattr(self.rules, rule).output]
            out += [p.format(study=study, gesture=g) for g, e in gs.items() if WHICH[which](e, conf)
                    for p in patterns]
        return out

    def outputs(self) -> list[str]:
        """Everything the default target builds: the study, or every value of the
        sweep (tables and summary figures) and the sweep's summary.

        Returns
        -------
        list of str
        """
        if not self.sweep:
            return self.run_outputs("results")
        out = [f for study in self.configs for f in self.run_outputs(study, full=False)]
        summary = [str(f).format(sweep=self.sweep) for f in self.rules.summarise_sweep.output]
        return out + summary

