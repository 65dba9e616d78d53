"""The paper's segmentation application, per gesture: the 7-level codings of v kappa
and V_Tg K_Tg compared, and the stroke boundaries scored; the gesture's row (its strokes).

Readings of the comparison (every one at the targets, each method's own):

- *primary* (``share_same, kappa_w, spearman, n_used, kappa_low, kappa_high``):
  the reading the config's ``segmentation.gate`` names: ``"moving"`` (the
  default) compares the codings at the targets in motion only
  (:func:`moving_samples`: estimated speed above ``segmentation.gate_speed`` times
  the gesture's 95th-percentile speed), since ``v kappa`` at rest is noise;
  ``"all"`` at every target. The interval is the block bootstrap of the
  correlations (the same windows: ``seed_for(seed, gid, "blocks")``).
- ``*_all`` and ``*_gated``: both gates, whatever ``gate`` says.
- *secondary* target-only proxies at the primary gate's targets, each coded
  against ``v kappa`` the same way: ``kappa_w_turning, spearman_turning`` (the
  turning angle over the mean gap, :func:`~dppla_bench.signals.segmentation.turning_rate`,
  a proxy of the tangent's angular speed), ``kappa_w_density, spearman_density``
  (the key density ``2 / dt`` alone), and ``spearman_product_density`` (of
  ``V_Tg K_Tg`` with ``2 / dt``: how much the product is the density of targets,
  the identity ``V_Tg K_Tg = (2 / dt)(chord / arc)``). The ``uniform`` method's
  rows are each proxy's baseline (evenly spaced keys: a constant density).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from ...data.gestures import Gesture
from ...signals.correlation import TimeBlocks, seed_for
from ...signals.kinematics import target_kinematics
from ...signals.segmentation import (
    agreement, boundary_scores, key_density, moving, product_boundaries, turning_rate, velocity_boundaries,
)
from .breakpoints import gesture_info
from .kinematics import GestureKinematics
from .targets import TargetSweep

SEGMENTATION_COLUMNS = [
    "gesture", "method", "rate", "n_targets", "share_same", "kappa_w", "spearman", "n_used",
    "precision_target", "recall_target", "f1_target", "precision_instantaneous", "recall_instantaneous",
    "f1_instantaneous", "precision_velocity", "recall_velocity", "f1_velocity", "n_boundaries",
    "kappa_low", "kappa_high",
    "share_same_all", "kappa_w_all", "spearman_all", "n_all",
    "share_same_gated", "kappa_w_gated", "spearman_gated", "n_gated",
    "kappa_w_turning", "spearman_turning", "kappa_w_density", "spearman_density", "spearman_product_density",
]
_SCORES = ("precision", "recall", "f1")

#: the readings of ``segmentation.gate`` and the defaults of the gate's keys
GATES = ("moving", "all")
DEFAULT_GATE = "moving"
DEFAULT_GATE_SPEED = 0.1


def moving_samples(kin: GestureKinematics, segmentation: Mapping[str, Any],
                   gate: str | None = None) -> np.ndarray:
    """The samples the primary (or the named) reading compares.

    Parameters
    ----------
    kin : GestureKinematics
        The estimated speed decides.
    segmentation : mapping
        The config's segmentation block (``gate``, ``gate_speed``).
    gate : {"moving", "all"}, optional
        Instead of ``segmentation["gate"]``.

    Returns
    -------
    bool array (n_samples,)
        ``"moving"``: speed above ``gate_speed`` times the 95th-percentile speed
        (:func:`~dppla_bench.signals.segmentation.moving`); ``"all"``: every sample.

    Raises
    ------
    ValueError
        If the gate is unknown.
    """
    gate = segmentation.get("gate", DEFAULT_GATE) if gate is None else gate
    speed = kin.estimated["speed"].to_numpy()
    if gate == "all":
        return np.ones(len(speed), bool)
    if gate != "moving":
        raise ValueError(f"segmentation.gate must be one of {GATES}; got {gate!r}")
    return moving(speed, float(segmentation.get("gate_speed", DEFAULT_GATE_SPEED)))


def _blocks(gid: str, gesture: Gesture, bootstrap: Mapping[str, Any] | None, seed: int) -> TimeBlocks | None:
    """The correlations' bootstrap windows of the gesture (None without resamples)."""
    if bootstrap is None or int(bootstrap.get("n_resamples", 0)) <= 0:
        return None
    return TimeBlocks.draw(gesture.n_samples / gesture.fs, float(bootstrap["block_s"]),
                           int(bootstrap["n_resamples"]), seed_for(seed, gid, "blocks"))


def _suffixed(d: Mapping[str, Any], suffix: str) -> dict[str, Any]:
    """``share_same, kappa_w, spearman, n_used`` of an agreement, renamed with ``suffix``."""
    return {"share_same" + suffix: d["share_same"], "kappa_w" + suffix: d["kappa_w"],
            "spearman" + suffix: d["spearman"], "n" + suffix: d["n_used"]}


def segment_gesture(gid: str, gesture: Gesture, kin: GestureKinematics, sweeps: Mapping[str, TargetSweep], *,
                    segmentation: Mapping[str, Any], target_curvature: str,
                    bootstrap: Mapping[str, Any] | None = None, seed: int = 0) -> pd.DataFrame:
    """Segmentation agreement and boundary scores for every method and rate.

    ``P`` and ``P_Tg`` are coded on equal-frequency levels at the targets (those
    in motion for the ``"moving"`` gate, see the module); boundaries come from
    the peaks of each coding and from the classical velocity baseline, scored
    against the true stroke boundaries where the gesture has them.

    Parameters
    ----------
    gid : str
        Gesture id.
    gesture : Gesture
    kin : GestureKinematics
        Its instantaneous kinematics (``v kappa``, the speed of the gate and the
        velocity baseline's derivative).
    sweeps : mapping
        ``{method: TargetSweep}``.
    segmentation : mapping
        The config's segmentation block (``n_levels``, ``min_duration_s``,
        ``tolerance_s``, ``velocity_threshold``, ``angle_deg``, ``gate``,
        ``gate_speed``).
    target_curvature : {"mean", "next"}
    bootstrap : mapping, optional
        The config's bootstrap block (``n_resamples``, ``block_s``, ``level``);
        without it, or with no resamples, ``kappa_low, kappa_high`` are NaN.
    seed : int
        Base seed of the bootstrap (the windows are the correlations').

    Returns
    -------
    pandas.DataFrame
        One row per method and rate (:data:`SEGMENTATION_COLUMNS`).
    """
    nl = int(segmentation["n_levels"])
    min_dur = float(segmentation["min_duration_s"])
    tol = float(segmentation["tolerance_s"])
    gate = segmentation.get("gate", DEFAULT_GATE)
    P = kin.product()
    gated = moving_samples(kin, segmentation, "moving")
    primary = moving_samples(kin, segmentation, gate)
    blocks = _blocks(gid, gesture, bootstrap, seed)
    level = float(bootstrap.get("level", 0.95)) if bootstrap is not None else 0.95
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
            Pi, keep = P[tg], primary[tg]
            density = key_density(tg, gesture.fs)
            main = agreement(Pi, Ptg, nl, keep=keep, times=tg / gesture.fs, blocks=blocks, level=level)
            turn = agreement(Pi, turning_rate(gesture.X, tg, gesture.fs), nl, keep=keep)
            dens = agreement(Pi, density, nl, keep=keep)
            prod_dens = agreement(density, Ptg, nl, keep=keep)
            row = {"gesture": gid, "method": method, "rate": round(float(rate), 2),
                   "n_targets": int(res.n_targets[k]), **main,
                   **_suffixed(agreement(Pi, Ptg, nl), "_all"),
                   **_suffixed(agreement(Pi, Ptg, nl, keep=gated[tg]), "_gated"),
                   "kappa_w_turning": turn["kappa_w"], "spearman_turning": turn["spearman"],
                   "kappa_w_density": dens["kappa_w"], "spearman_density": dens["spearman"],
                   "spearman_product_density": prod_dens["spearman"]}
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
