"""The study's per-gesture stages, each said once: its outputs, its params, its inputs, its run.

A stage is one job per run and gesture (make the gesture, estimate its
kinematics, select targets, analyse, synthesise, ...). The job's script calls the
stage's :attr:`Stage.run` on what it loaded, and :func:`run_gesture` chains the same
runs in process (the sensitivity, the time-scale law, the benchmarks), so that a
gesture goes through one pipeline wherever it is made. Its rule in
``workflow/rules/`` takes everything from :data:`STAGES` through
:class:`~dppla_bench.study.pipeline.runs.Runs` (``output: **stage_outputs("kinematics")``,
``params: **stage_params("kinematics")``, ``input: **stage_inputs("kinematics")``),
so the params a job receives are exactly those that decide whether two runs of a
sweep can share it (:meth:`~dppla_bench.study.pipeline.runs.Runs.producer`): a param added
to a stage here changes both at once.

A param is a dotted config key (its value in the job's run) or a
:data:`DERIVED` name (a value computed from the run's config for the gesture:
its entry, the methods' options, the recording file).
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from ...errors import InputError

if TYPE_CHECKING:
    import pandas as pd

# A job runs one stage: each stage's run (and the config's helpers, needed to plan, not
# to run) imports its science when called, so that a job imports only its own.


@dataclass(frozen=True)
class Stage:
    """One per-gesture stage of the study.

    Attributes
    ----------
    rule : str
        The rule that runs it (its log is ``{study}/logs/<rule>/{gesture}.log``).
    outputs : dict
        Output name -> path below the run, with ``{gesture}`` (and ``{method}``
        for one file per selection method).
    params : dict
        Param name -> a dotted config key, or a name of :data:`DERIVED`.
    inputs : tuple of str
        The stages whose outputs the job reads (each from the run that made them).
    files : dict
        Input name -> a name of :data:`DERIVED` giving a file outside the study
        (the recording), part of what the job depends on.
    run : callable
        ``run(gesture_id, inputs, params)``: the stage's work on one gesture, where
        ``inputs`` maps each of :attr:`inputs` to that stage's result (and each of
        :attr:`files` to its path, or None) and ``params`` each of :attr:`params` to
        its value; its result is what the next stages receive.
    """

    rule: str
    outputs: dict[str, str]
    params: dict[str, str] = field(default_factory=dict)
    inputs: tuple[str, ...] = ()
    files: dict[str, str] = field(default_factory=dict)
    run: Callable[[str, Mapping[str, Any], Mapping[str, Any]], Any] | None = None


def entries(conf: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """The gestures of one run's config.

    Parameters
    ----------
    conf : mapping
        A run's config.

    Returns
    -------
    dict
        ``{id: entry}`` (:func:`dppla_bench.study.science.gestures.gesture_entries`); the
        recordings of the sheet and of the config's list
        (:func:`dppla_bench.study.pipeline.config.recordings`). Made once per distinct config
        and sheet (the params functions ask for every job): do not change it in place.
    """
    from ..science.gestures import gesture_entries
    from . import config as cfgs

    key = json.dumps([conf["synthetic"], conf.get("recordings"), conf["synthetic_noise_mm"],
                      _sheet_stamp(conf.get("recordings_sheet"))], sort_keys=True, default=str)
    if key not in _ENTRIES:
        _ENTRIES[key] = gesture_entries(synthetic=conf["synthetic"], recordings=cfgs.recordings(conf),
                                        noise_mm=conf["synthetic_noise_mm"])
    return dict(_ENTRIES[key])


_ENTRIES: dict[str, dict[str, dict[str, Any]]] = {}


def _sheet_stamp(path: str | None) -> Any:
    if not path:
        return None
    try:
        st = os.stat(path)
    except OSError:
        return path  # cfgs.recordings names the missing sheet
    return [os.path.abspath(path), st.st_mtime_ns, st.st_size]


def _entry(conf: Mapping[str, Any], gesture: str) -> dict[str, Any]:
    return entries(conf)[gesture]


def _options(conf: Mapping[str, Any], gesture: str) -> dict[str, dict[str, Any]]:
    from ..science.targets import method_options

    return {m: method_options(m, conf["methods"][m], fs=conf["fs"], differentiation=conf["differentiation"])
            for m in conf["methods"]}


def _recording(conf: Mapping[str, Any], gesture: str) -> str | list:
    e = entries(conf)[gesture]
    if e["type"] != "recording":
        return []
    return os.path.join(conf["data_dir"], e["spec"]["file"])


#: values a stage uses that are computed from the run's config for one gesture
DERIVED: dict[str, Callable[[Mapping[str, Any], str], Any]] = {
    "entry": _entry,
    "method_options": _options,
    "recording": _recording,
}


# -- what each stage does to one gesture ---------------------------------------------
def _make(gid: str, inputs: Mapping[str, Any], p: Mapping[str, Any]) -> Any:
    from ..science.gestures import gesture_from_config

    return gesture_from_config(p["entry"], p, path=inputs.get("recording") or None)


def _kinematics(gid: str, inputs: Mapping[str, Any], p: Mapping[str, Any]) -> Any:
    from ..science.kinematics import estimate_kinematics

    return estimate_kinematics(inputs["gesture"], differentiation=p["differentiation"])


def _targets(gid: str, inputs: Mapping[str, Any], p: Mapping[str, Any]) -> dict[str, Any]:
    from ..science.targets import run_method

    return {m: run_method(inputs["gesture"], m, p["rates"], o) for m, o in p["options"].items()}


def _analysis(gid: str, inputs: Mapping[str, Any], p: Mapping[str, Any]) -> dict[str, pd.DataFrame]:
    import pandas as pd

    from ..science.correlations import analyse_gesture, error_table, tag, timing_table
    from ..science.segmentation import gesture_row, segment_gesture

    g, kin, sweeps = inputs["gesture"], inputs["kinematics"], inputs["targets"]
    a = analyse_gesture(gid, g, kin, sweeps, target_curvature=p["target_curvature"], bootstrap=p["bootstrap"],
                        seed=p["seed"], baselines=p["baselines"])
    seg = segment_gesture(gid, g, kin, sweeps, segmentation=p["segmentation"],
                          target_curvature=p["target_curvature"], bootstrap=p["bootstrap"], seed=p["seed"])
    info = pd.DataFrame([gesture_row(gid, g, kin, segmentation=p["segmentation"])])
    return {"correlations": tag(a.correlations, p["entry"]), "paired": tag(a.paired, p["entry"]),
            "drops": tag(a.drops, p["entry"]),
            "errors": error_table(gid, sweeps), "timings": timing_table(gid, g.n_samples, sweeps),
            "segmentation": tag(seg, p["entry"]), "info": tag(info, p["entry"])}


def _differentiation(gid: str, inputs: Mapping[str, Any], p: Mapping[str, Any]) -> pd.DataFrame:
    from ..science.kinematics import evaluate_differentiation

    return evaluate_differentiation(gid, inputs["gesture"], p["candidates"])


def _synthesis(gid: str, inputs: Mapping[str, Any], p: Mapping[str, Any]) -> tuple[pd.DataFrame, dict]:
    from ..science.correlations import tag
    from ..science.synthesis import synthesise_gesture

    table, shown = synthesise_gesture(gid, inputs["gesture"], inputs["targets"], synthesis=p["synthesis"])
    return tag(table, p["entry"]), shown


def _compression(gid: str, inputs: Mapping[str, Any], p: Mapping[str, Any]) -> pd.DataFrame:
    from ...compression.rate_distortion import rate_distortion

    g = inputs["gesture"]
    return rate_distortion(g.X, g.fs, gesture=gid, shares=p["shares"], schemes=p["schemes"], blender=p["blender"],
                           blender_ratios=p["blender_ratios"], blender_errors=p["blender_errors"],
                           V=inputs["kinematics"].dX, max_share=p["max_share"])


_GESTURE_TABLES = "tables/gestures/{gesture}"

#: every per-gesture stage, in the order of the study
STAGES: dict[str, Stage] = {
    "gesture": Stage(
        rule="make_gesture",
        outputs={"gesture": "gestures/{gesture}.npz"},
        params={"entry": "entry", "fs": "fs", "filter": "filter", "max_gap_s": "max_gap_s"},
        files={"recording": "recording"},
        run=_make,
    ),
    "kinematics": Stage(
        rule="estimate_kinematics",
        outputs={"kinematics": "kinematics/{gesture}.npz"},
        params={"differentiation": "differentiation"},
        inputs=("gesture",),
        run=_kinematics,
    ),
    "targets": Stage(
        rule="select_targets",
        outputs={"targets": "targets/{gesture}/{method}.npz"},
        params={"rates": "rates", "options": "method_options"},
        inputs=("gesture",),
        run=_targets,
    ),
    "analysis": Stage(
        rule="analyse_gesture",
        outputs={
            "correlations": f"{_GESTURE_TABLES}/correlations.csv",
            "paired": f"{_GESTURE_TABLES}/paired.csv",
            "drops": f"{_GESTURE_TABLES}/drops.csv",
            "errors": f"{_GESTURE_TABLES}/errors.csv",
            "timings": f"{_GESTURE_TABLES}/timings.csv",
            "segmentation": f"{_GESTURE_TABLES}/segmentation.csv",
            "info": f"{_GESTURE_TABLES}/gesture.csv",
        },
        params={"entry": "entry", "target_curvature": "target_curvature", "bootstrap": "bootstrap",
                "seed": "seed", "segmentation": "segmentation", "baselines": "plan.baselines"},
        inputs=("gesture", "kinematics", "targets"),
        run=_analysis,
    ),
    "differentiation": Stage(
        rule="evaluate_differentiation",
        outputs={"table": f"{_GESTURE_TABLES}/differentiation.csv"},
        params={"candidates": "differentiation_candidates"},
        inputs=("gesture",),
        run=_differentiation,
    ),
    "synthesis": Stage(
        rule="synthesise_gesture",
        outputs={"table": f"{_GESTURE_TABLES}/synthesis.csv", "shown": "synthesis/{gesture}.npz"},
        params={"entry": "entry", "synthesis": "synthesis"},
        inputs=("gesture", "targets"),
        run=_synthesis,
    ),
    "compression": Stage(
        rule="rate_distortion_gesture",
        outputs={"table": f"{_GESTURE_TABLES}/rate_distortion.csv"},
        params={"shares": "rate_distortion.shares", "schemes": "rate_distortion.schemes",
                "blender": "rate_distortion.blender", "blender_ratios": "rate_distortion.blender_ratios",
                "blender_errors": "rate_distortion.blender_errors_m", "max_share": "rate_distortion.max_share"},
        inputs=("gesture", "kinematics"),
        run=_compression,
    ),
}


def whole_posture(entry: Mapping[str, Any]) -> dict[str, Any]:
    """A recording's gesture entry for its whole posture: every marker or joint relative to its origin.

    Parameters
    ----------
    entry : mapping
        A recording's entry (:func:`dppla_bench.study.science.gestures.gesture_entries`).

    Returns
    -------
    dict
        The entry with ``endpoint="all"`` (its origin, axes, frames and units kept), for
        :func:`dppla_bench.study.science.gestures.build_gesture`.

    Raises
    ------
    InputError
        If the entry is not a recording's.
    """
    if entry.get("type") != "recording":
        raise InputError(f"a whole posture needs a recording; got a {entry.get('type')!r} gesture")
    return {**entry, "spec": {**entry["spec"], "endpoint": "all"}}


def skeleton_entries(conf: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """The whole-posture entries of a run's config: the sheet's ``skeleton`` column (or
    ``rate_distortion.skeletons`` where set; :func:`dppla_bench.study.pipeline.config.skeleton_recordings`).

    Parameters
    ----------
    conf : mapping
        A run's validated config (its recordings: the sheet's rows, then its list).

    Returns
    -------
    dict
        Recording name -> its entry with ``endpoint="all"`` (:func:`whole_posture`).

    Raises
    ------
    InputError
        If a name is not one of the config's recordings.
    """
    from . import config as cfgs

    recordings = {r["name"]: r for r in cfgs.recordings(conf)}
    out = {}
    for name in cfgs.skeleton_recordings(conf):
        if name not in recordings:
            raise InputError(f"rate_distortion.skeletons: {name!r} is not a recording of the config; "
                             f"known: {', '.join(recordings) or 'none'}")
        out[name] = whole_posture({"type": "recording", "spec": dict(recordings[name])})
    return out


def stage_params(conf: Mapping[str, Any], stage: str, gesture: str) -> dict[str, Any]:
    """The params one stage's job receives for one gesture of a run (as its rule gives them).

    Parameters
    ----------
    conf : mapping
        A run's config.
    stage : str
        A key of :data:`STAGES`.
    gesture : str
        A gesture id of the run (:func:`entries`).

    Returns
    -------
    dict
    """
    return {name: param_value(conf, spec, gesture) for name, spec in STAGES[stage].params.items()}


def param_value(conf: Mapping[str, Any], spec: str, gesture: str) -> Any:
    """A stage param's value for one gesture of a run: a :data:`DERIVED` name or a dotted config key.

    Parameters
    ----------
    conf : mapping
        A run's config.
    spec : str
        A value of a :attr:`Stage.params`.
    gesture : str
        A gesture id of the run.

    Returns
    -------
    object
    """
    from . import config as cfgs

    return DERIVED[spec](conf, gesture) if spec in DERIVED else cfgs.get(conf, spec)


def _needed(stages: Sequence[str]) -> list[str]:
    """The named stages and those they read, in the order of :data:`STAGES`."""
    want, todo = set(), list(stages)
    while todo:
        s = todo.pop()
        if s not in STAGES:
            raise InputError(f"unknown stage {s!r}; known: {', '.join(STAGES)}")
        if s not in want:
            want.add(s)
            todo.extend(STAGES[s].inputs)
    return [s for s in STAGES if s in want]


def run_gesture(conf: Mapping[str, Any], gesture: str, *, upto: str | Sequence[str] = "analysis",
                cache: dict[str, Any] | None = None) -> dict[str, Any]:
    """Run one gesture's stages in process, from :data:`STAGES`, up to a named stage.

    The same stage runs as the workflow's jobs, with the params their rules would
    give (:func:`stage_params`), so that a config equal to the study's gives the
    study's numbers.

    Parameters
    ----------
    conf : mapping
        A run's config (validated).
    gesture : str
        A gesture id of the run (:func:`entries`).
    upto : str or sequence of str
        The stage (or stages) wanted: they and the stages they read run, nothing else.
    cache : dict, optional
        Results of earlier calls, keyed by the stage, the params and the keys of its
        inputs: a stage whose key is there is not run again (filled as it goes).

    Returns
    -------
    dict
        Stage name -> its result, for ``upto`` and every stage it reads.

    Examples
    --------
    >>> from dppla_bench.study.pipeline.stages import _needed
    >>> _needed(["targets"]), _needed(["kinematics", "targets"])
    (['gesture', 'targets'], ['gesture', 'kinematics', 'targets'])

    Raises
    ------
    InputError
        If ``upto`` or ``gesture`` is unknown.
    """
    if gesture not in entries(conf):
        raise InputError(f"unknown gesture {gesture!r}; known: {', '.join(entries(conf))}")
    cache = {} if cache is None else cache
    out: dict[str, Any] = {}
    keys: dict[str, str] = {}
    for name in _needed([upto] if isinstance(upto, str) else upto):
        stage = STAGES[name]
        params = stage_params(conf, name, gesture)
        files = {f: (DERIVED[spec](conf, gesture) or None) for f, spec in stage.files.items()}
        keys[name] = json.dumps([name, params, files, [keys[i] for i in stage.inputs]], sort_keys=True,
                                default=str)
        if keys[name] not in cache:
            inputs = {i: out[i] for i in stage.inputs} | files
            cache[keys[name]] = stage.run(gesture, inputs, params)
        out[name] = cache[keys[name]]
    return out
