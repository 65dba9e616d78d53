"""The paper's segmentation application, per gesture: the 7-level codings of v kappa
and V_Tg K_Tg compared, and the stroke boundaries scored; the gesture's row (its strokes)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from ...data.gestures import Gesture
from ...signals.kinematics import target_kinematics
from ...signals.segmentation import agreement, boundary_scores, product_boundaries, velocity_boundaries
from .breakpoints import gesture_info
from .kinematics import GestureKinematics
from .targets import TargetSweep

SEGMENTATION_COLUMNS = [
    "gesture", "method", "rate", "n_targets", "share_same", "kappa_w", "spearman", "n_used",
    "precision_target", "recall_target", "f1_target", "precision_instantaneous", "recall_instantaneous",
    "f1_instantaneous", "precision_velocity", "recall_velocity", "f1_velocity", "n_boundaries",
]
_SCORES = ("precision", "recall", "f1")


def segment_gesture(gid: str, gesture: Gesture, kin: GestureKinematics, sweeps: Mapping[str, TargetSweep], *,
                    segmentation: Mapping[str, Any], target_curvature: str) -> pd.DataFrame:
    """Segmentation agreement and boundary scores for every method and rate.

    ``P`` and ``P_Tg`` are coded on equal-frequency levels at the targets;
    boundaries come from the peaks of each coding and from the classical velocity
    baseline, scored against the true stroke boundaries where the gesture has them.

    Parameters
    ----------
    gid : str
        Gesture id.
    gesture : Gesture
    kin : GestureKinematics
        Its instantaneous kinematics (``v kappa`` and the velocity baseline's derivative).
    sweeps : mapping
        ``{method: TargetSweep}``.
    segmentation : mapping
        The config's segmentation block (``n_levels``, ``min_duration_s``,
        ``tolerance_s``, ``velocity_threshold``, ``angle_deg``).
    target_curvature : {"mean", "next"}

    Returns
    -------
    pandas.DataFrame
        One row per method and rate (:data:`SEGMENTATION_COLUMNS`).
    """
    nl = int(segmentation["n_levels"])
    min_dur = float(segmentation["min_duration_s"])
    tol = float(segmentation["tolerance_s"])
    P = kin.product()
    truth = gesture.boundaries
    base = {}
    if truth is not None:
        found = {
            "instantaneous": product_boundaries(np.arange(gesture.n_samples), P, gesture.fs, n_levels=nl,
                                                min_duration_s=min_dur),
            "velocity": _velocity_boundaries(kin, gesture.fs, segmentation),
        }
        for src, b in found.items():
            sc = boundary_scores(b, truth, gesture.fs, tol)
            base.update({f"{k}_{src}": sc[k] for k in _SCORES})
    rows = []
    for method, res in sweeps.items():
        for k, rate in enumerate(res.rates):
            tg = res.at(k)
            tk = target_kinematics(gesture.X, tg, gesture.fs, curvature=target_curvature)
            Ptg = (tk["speed"] * tk["curvature"]).to_numpy()
            row = {"gesture": gid, "method": method, "rate": round(float(rate), 2),
                   "n_targets": int(res.n_targets[k]), **agreement(P[tg], Ptg, nl)}
            if truth is not None:
                b = product_boundaries(tg, Ptg, gesture.fs, n_levels=nl, min_duration_s=min_dur)
                sc = boundary_scores(b, truth, gesture.fs, tol)
                row.update({f"{s}_target": sc[s] for s in _SCORES})
                row.update(base)
                row["n_boundaries"] = len(truth)
            rows.append(row)
    return pd.DataFrame(rows, columns=SEGMENTATION_COLUMNS)


def _velocity_boundaries(kin: GestureKinematics, fs: float, segmentation: Mapping[str, Any]) -> np.ndarray:
    """The classical velocity baseline's stroke boundaries, as configured."""
    return velocity_boundaries(kin.estimated["speed"].to_numpy(), kin.dX, fs,
                               threshold=float(segmentation["velocity_threshold"]),
                               angle_deg=float(segmentation["angle_deg"]),
                               min_duration_s=float(segmentation["min_duration_s"]))


def gesture_row(gid: str, gesture: Gesture, kin: GestureKinematics, *,
                segmentation: Mapping[str, Any]) -> dict[str, Any]:
    """The gesture's row of ``tables/gestures.csv``.

    Strokes from its true boundaries, or for a recording from the velocity
    baseline's boundaries (the time scale of the breakpoints).

    Parameters
    ----------
    gid : str
        Gesture id.
    gesture : Gesture
    kin : GestureKinematics
        Its instantaneous kinematics.
    segmentation : mapping
        The config's segmentation block.

    Returns
    -------
    dict
        ``gesture, n_samples, fs, stroke_s``.
    """
    bounds = gesture.boundaries
    if bounds is None:
        bounds = _velocity_boundaries(kin, gesture.fs, segmentation)
    return gesture_info(gid, gesture, bounds)
