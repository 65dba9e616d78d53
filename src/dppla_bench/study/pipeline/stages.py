"""The study's per-gesture stages, each said once: its outputs, its params, its inputs.

A stage is one job per run and gesture (make the gesture, estimate its
kinematics, select targets, analyse, synthesise, ...). Its rule in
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
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from ...errors import InputError
from . import config as cfgs
from ..science.gestures import gesture_entries
from ..science.targets import method_options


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
    """

    rule: str
    outputs: dict[str, str]
    params: dict[str, str] = field(default_factory=dict)
    inputs: tuple[str, ...] = ()
    files: dict[str, str] = field(default_factory=dict)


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

_GESTURE_TABLES = "tables/gestures/{gesture}"

#: every per-gesture stage, in the order of the study
STAGES: dict[str, Stage] = {
    "gesture": Stage(
        rule="make_gesture",
        outputs={"gesture": "gestures/{gesture}.npz"},
        params={"entry": "entry", "fs": "fs", "filter": "filter", "max_gap_s": "max_gap_s"},
        files={"recording": "recording"},
    ),
    "kinematics": Stage(
        rule="estimate_kinematics",
        outputs={"kinematics": "kinematics/{gesture}.npz"},
        params={"differentiation": "differentiation"},
        inputs=("gesture",),
    ),
    "targets": Stage(
        rule="select_targets",
        outputs={"targets": "targets/{gesture}/{method}.npz"},
        params={"rates": "rates", "options": "method_options"},
        inputs=("gesture",),
    ),
    "analysis": Stage(
        rule="analyse_gesture",
        outputs={
            "correlations": f"{_GESTURE_TABLES}/correlations.csv",
            "paired": f"{_GESTURE_TABLES}/paired.csv",
            "errors": f"{_GESTURE_TABLES}/errors.csv",
            "timings": f"{_GESTURE_TABLES}/timings.csv",
            "segmentation": f"{_GESTURE_TABLES}/segmentation.csv",
            "info": f"{_GESTURE_TABLES}/gesture.csv",
        },
        params={"entry": "entry", "target_curvature": "target_curvature", "bootstrap": "bootstrap",
                "seed": "seed", "segmentation": "segmentation", "baselines": "plan.baselines"},
        inputs=("gesture", "kinematics", "targets"),
    ),
    "differentiation": Stage(
        rule="evaluate_differentiation",
        outputs={"table": f"{_GESTURE_TABLES}/differentiation.csv"},
        params={"candidates": "differentiation_candidates"},
        inputs=("gesture",),
    ),
    "synthesis": Stage(
        rule="synthesise_gesture",
        outputs={"table": f"{_GESTURE_TABLES}/synthesis.csv", "shown": "synthesis/{gesture}.npz"},
        params={"synthesis": "synthesis"},
        inputs=("gesture", "targets"),
    ),
    "compression": Stage(
        rule="rate_distortion_gesture",
        outputs={"table": f"{_GESTURE_TABLES}/rate_distortion.csv"},
        params={"shares": "rate_distortion.shares", "schemes": "rate_distortion.schemes",
                "blender": "rate_distortion.blender", "blender_ratios": "rate_distortion.blender_ratios",
                "blender_errors": "rate_distortion.blender_errors_m", "max_share": "rate_distortion.max_share"},
        inputs=("gesture", "kinematics"),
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
    """The whole-posture entries of a run's config: ``rate_distortion.skeletons``.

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
    recordings = {r["name"]: r for r in cfgs.recordings(conf)}
    out = {}
    for name in conf["rate_distortion"].get("skeletons", []):
        if name not in recordings:
            raise InputError(f"rate_distortion.skeletons: {name!r} is not a recording of the config; "
                             f"known: {', '.join(recordings) or 'none'}")
        out[name] = whole_posture({"type": "recording", "spec": dict(recordings[name])})
    return out
