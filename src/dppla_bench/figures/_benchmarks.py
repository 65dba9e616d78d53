"""Figures of the study's benchmarks: compression (rate-distortion), the engine's
time, and a sweep's summary."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
import pandas as pd

from ._style import EXACT, FigAxes, plt_sns

if TYPE_CHECKING:
    from matplotlib.figure import Figure


def fig_rate_distortion(df: pd.DataFrame) -> tuple[Figure, npt.NDArray[np.object_]]:
    """RMSE against stored floats (share of raw), one panel per gesture.

    Points above 100% of the raw numbers (no compression) are drawn grey; peers are
    dashed, DPPLA schemes solid.

    Parameters
    ----------
    df : pandas.DataFrame
        A rate-distortion table (:func:`dppla_bench.compression.rate_distortion.rate_distortion`).

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : array (1, n_gestures) of matplotlib Axes
    """
    plt, sns = plt_sns()
    ok = df[np.isfinite(df["rmse"]) & (df["share"] > 0) & (df["rmse"] > 0)]  # log axes
    gestures = list(dict.fromkeys(df["gesture"]))
    fig, axes = plt.subplots(1, max(1, len(gestures)), figsize=(4.2 * max(1, len(gestures)), 3.6),
                             squeeze=False, sharey=False)
    schemes = sorted(set(ok["scheme"]))
    palette = dict(zip(schemes, sns.color_palette("tab10" if len(schemes) <= 10 else "husl", max(10, len(schemes)))))
    for ax, g in zip(axes[0], gestures):
        sub = ok[ok["gesture"] == g]
        for scheme, part in sub.groupby("scheme", sort=True):
            part = part.sort_values("share")
            inside = part[part["share"] <= 1.0]
            style = "o--" if "family" in part and part["family"].iloc[0] == "peer" else "o-"  # peers dashed
            ax.plot(inside["share"] * 100, inside["rmse"] * 1e3, style, ms=3, label=scheme, color=palette[scheme])
            over = part[part["share"] > 1.0]
            ax.plot(over["share"] * 100, over["rmse"] * 1e3, "o", ms=3, color="0.75")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(0.8, 400)
        ax.axvline(100, color="0.6", lw=0.8, ls="--")
        ax.set_title(g)
        ax.set_xlabel("stored floats (% of raw n d)")
    axes[0][0].set_ylabel("RMSE per sample (mm if X in m)")
    axes[0][-1].legend(fontsize=7, loc="best")
    fig.tight_layout()
    return fig, axes


def fig_engine_time(df: pd.DataFrame) -> FigAxes:
    """Time against n (log-log), one line per method, one panel per rate.

    Parameters
    ----------
    df : pandas.DataFrame
        The engine benchmark's table (:func:`dppla_bench.study.reporting.bench.benchmark`).

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : array of matplotlib Axes
    """
    plt, sns = plt_sns()
    d = df[(df["d"] == df["d"].min()) & ~df["method"].isin(["ruptures.Dynp", "lower_bound"])]
    g = sns.relplot(data=d, x="n", y="seconds", hue="method", col="rate", kind="line", marker="o",
                    height=3.4, aspect=1.0)
    g.set(xscale="log", yscale="log")
    g.figure.suptitle("engine time vs n (median of repeats, JIT excluded)", y=1.03)
    return g.figure, g.axes


def fig_sweep(table: pd.DataFrame, key: str, *, rates: Sequence[float], method: str = EXACT,
                 reference: str = "estimated") -> tuple[Figure, npt.NDArray[np.object_]]:
    """Each measure's correlation against the swept value, with its bootstrap band.

    Parameters
    ----------
    table : pandas.DataFrame
        The sweep's summary (:func:`dppla_bench.study.pipeline.sweeps.summary`) with a ``family`` column.
    key : str
        The swept key on the x-axis (a second swept key, if any, splits lines).
    rates : sequence of float
        Compression rates shown (one line style each).
    method, reference : str
        Which rows are drawn.

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : array (3,) of matplotlib Axes
    """
    plt, sns = plt_sns()
    d = table[(table["method"] == method) & (table["reference"] == reference)]
    d = d[np.isin(d["rate"].round(2), np.round(rates, 2))]
    measures = ["velocity", "acceleration", "curvature"]
    fig, axes = plt.subplots(1, 3, figsize=(10, 3.4), sharey=False)
    numeric = pd.api.types.is_numeric_dtype(d[key])
    values = sorted(d[key].unique()) if numeric else list(dict.fromkeys(d[key]))
    x_of = (lambda v: v) if numeric else (lambda v: values.index(v))
    colours = dict(zip(dict.fromkeys(d["family"]), sns.color_palette("tab10", d["family"].nunique())))
    styles = dict(zip(sorted(set(np.round(rates, 2))), ["-", "--", ":", "-."]))
    for ax, measure in zip(axes, measures):
        m = d[d["measure"] == measure]
        for (fam, rate), g in m.groupby(["family", m["rate"].round(2)], sort=False):
            g = g.groupby(key, sort=False)[["pearson", "ci_low", "ci_high"]].mean().reset_index()
            g = g.assign(x=g[key].map(x_of)).sort_values("x")
            ax.plot(g["x"], g["pearson"], styles[rate], color=colours[fam], marker="o", ms=3,
                    label=f"{fam}, rate {rate:.2f}")
            ax.fill_between(g["x"], g["ci_low"], g["ci_high"], color=colours[fam], alpha=0.15, lw=0)
        ax.set_title(measure)
        ax.set_xlabel(key)
        if not numeric:
            ax.set_xticks(range(len(values)), values, rotation=30, ha="right")
    axes[0].set_ylabel(f"r, {method} targets vs instantaneous")
    axes[-1].legend(fontsize=6, loc="center left", bbox_to_anchor=(1.02, 0.5))
    fig.tight_layout()
    return fig, axes
