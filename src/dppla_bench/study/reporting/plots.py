"""The per-gesture figures of the study, from its stage outputs (the figures layer draws)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from ... import figures
from ...data.gestures import Gesture
from ...signals.kinematics import target_kinematics
from ..claims import load_plan, read_back, units
from ..science.kinematics import GestureKinematics
from ..science.segmentation import moving_samples
from ..science.targets import TargetSweep, figure_targets

if TYPE_CHECKING:
    from matplotlib.figure import Figure


def gesture_figures(gid: str, gesture: Gesture, kin: GestureKinematics, sweeps: Mapping[str, TargetSweep],
                    corr: pd.DataFrame, *, rate: float, target_curvature: str,
                    plan: Mapping[str, Any], segmentation: Mapping[str, Any]) -> dict[str, Figure]:
    """Figures 1-4 of one gesture: targets, z-scored logs, correlation vs rate, 7-level coding.

    Parameters
    ----------
    gid : str
        Gesture id (in the titles).
    gesture : Gesture
    kin : GestureKinematics
        Its instantaneous kinematics.
    sweeps : mapping
        ``{method: TargetSweep}``; the figures show the exact method's targets.
    corr : pandas.DataFrame
        The gesture's correlation table.
    rate : float
        The figure rate (the nearest rate of the sweep is shown).
    target_curvature : {"mean", "next"}
    plan : mapping
        The config's ``plan`` block (the paper's levels drawn in figure 3).
    segmentation : mapping
        The config's ``segmentation`` block: figure 4 codes the samples its reading
        compares (:func:`~dppla_bench.study.science.segmentation.moving_samples`).

    Returns
    -------
    dict
        ``{"fig1", "fig2", "fig3", "fig4"}`` -> matplotlib figure.
    """
    tg, rate = figure_targets(sweeps, rate)
    tk = target_kinematics(gesture.X, tg, gesture.fs, curvature=target_curvature)
    t = np.arange(gesture.n_samples) / gesture.fs
    P_tg = (tk["speed"] * tk["curvature"]).to_numpy()
    return {
        "fig1": figures.fig1_targets(gesture.X, tg, f"{gid}: {len(tg)} targets at rate {rate:.2f}")[0],
        "fig2": figures.fig2_zscored(t, kin.estimated, tg / gesture.fs, tk, f"{gid}, rate {rate:.2f}")[0],
        "fig3": figures.fig3_correlation(corr[corr["reference"] == "estimated"],
                                         f"{gid}: correlation vs compression rate", load_plan(plan).levels())[0],
        "fig4": figures.fig4_segmentation(gesture.X, kin.product(), tg, P_tg,
                                          f"{gid}: 7-level coding, rate {rate:.2f}", fs=gesture.fs,
                                          boundaries=gesture.boundaries,
                                          n_levels=int(segmentation["n_levels"]),
                                          moving=moving_samples(kin, segmentation))[0],
    }


def synthesis_figures(gid: str, shown: Mapping[str, np.ndarray], *, rate: float, method: str,
                      fs: float) -> dict[str, Figure]:
    """Figures 5-6 of one gesture: targets and IK error over time, wrist paths.

    Parameters
    ----------
    gid : str
        Gesture id.
    shown : mapping
        What :func:`dppla_bench.study.synthesise_gesture` keeps for the figures.
    rate : float
        The figure rate (the nearest synthesised rate is shown).
    method : str
        The method whose targets drove the arm (in the title).
    fs : float
        Sampling rate (Hz).

    Returns
    -------
    dict
        ``{"fig5", "fig6"}`` -> matplotlib figure.
    """
    k = int(np.argmin(np.abs(np.asarray(shown["rates"]) - float(rate))))
    X, tg, E = shown["X"], shown[f"targets_{k}"], shown[f"E_{k}"]
    err = np.linalg.norm(E[:, :3] - X[:, :3], axis=1)
    return {
        "fig5": figures.fig5_targets_error(len(X), tg, err, fs, f"{gid}: {method} targets and IK reconstruction error")[0],
        "fig6": figures.fig6_wrist(X, tg, E, f"{gid}: wrist trajectory")[0],
    }


def summary_figures(corr: pd.DataFrame, errors: pd.DataFrame, primary: pd.DataFrame, comparisons: pd.DataFrame,
                    curves: pd.DataFrame, differences: pd.DataFrame, *,
                    plan: Mapping[str, Any]) -> dict[str, Figure]:
    """The study's summary figures.

    Figure 3 over the domain against the baselines with each claim's verdict, the
    same per unit, the methods compared, geometry beyond speed, and the forest plot
    of the verdicts.

    Parameters
    ----------
    corr, errors : pandas.DataFrame
        ``tables/correlations.csv`` and ``tables/errors.csv``.
    primary, comparisons : pandas.DataFrame
        ``tables/primary.csv`` and ``tables/comparisons.csv``.
    curves, differences : pandas.DataFrame
        ``tables/curves.csv`` and ``tables/differences.csv``: the domain's pooled r of
        the exact method and the baselines, and their differences, at every rate
        (:func:`dppla_bench.study.reporting.judge.domain_tables`).
    plan : mapping
        The config's ``plan`` block.

    Returns
    -------
    dict
        ``{"fig3", "fig3_units", "methods", "geometry", "verdicts"}`` -> matplotlib figure.
    """
    p = load_plan(plan)
    primary, comparisons = read_back(primary), read_back(comparisons)
    t = units(corr)
    levels = p.levels()
    diffs = differences.rename(columns={"baseline": "method"})
    said = {}
    for _, r in primary.iterrows():
        claim = p.claims.get(r["claim"])
        if claim is not None and claim.statistic == "pearson":
            said[claim.measure] = f"{r['verdict']} (pooled {r['value']:.2f} at {r['at']:.2f})"
    return {"fig3": figures.fig3_domain(curves, diffs, said, levels)[0],
            "fig3_units": figures.fig3_summary(t, levels)[0],
            "methods": figures.fig_methods(errors, t, levels)[0],
            "geometry": figures.fig_geometry(t)[0],
            "verdicts": figures.fig_forest(primary, comparisons)[0]}
