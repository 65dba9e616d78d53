"""Figures of the study's benchmarks: compression (rate-distortion), the engine's
time, and a sweep's summary."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
import pandas as pd

from ._style import (
    COLUMN_IN, EXACT, LABELS, MEASURE_ORDER, PAGE_IN, TITLES, FigAxes, finish_grid, method_palette, method_style,
    plt_sns,
)

if TYPE_CHECKING:
    from matplotlib.figure import Figure


def fig_rate_distortion(df: pd.DataFrame, ncols: int = 4) -> tuple[Figure, npt.NDArray[np.object_]]:
    """The study's rate-distortion figure: the paper's small multiples
    (:func:`dppla_bench.figures.fig_rate_distortion_grid`), one panel per gesture,
    ``ncols`` a row, a page wide (about 2100 px at the saved 300 dpi, whatever the
    number of gestures), the schemes' styles from the scheme registry and one legend
    below every panel.

    Parameters
    ----------
    df : pandas.DataFrame
        A rate-distortion table (:func:`dppla_bench.compression.rate_distortion.rate_distortion`).
    ncols : int
        Panels per row.

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : array (rows, ncols) of matplotlib Axes
        Unused panels hidden.
    """
    from ._paper import fig_rate_distortion_grid

    return fig_rate_distortion_grid(df, ncols=ncols)


def fig_engine_time(df: pd.DataFrame, ncols: int = 2) -> FigAxes:
    """Time against n (log-log), one line per method, one panel per rate, ``ncols``
    panels a row, a page wide; one legend below the panels.

    Parameters
    ----------
    df : pandas.DataFrame
        The engine benchmark's table (:func:`dppla_bench.study.reporting.bench.benchmark`).
    ncols : int
        Panels per row.

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : array (rows, ncols) of matplotlib Axes
        Unused panels hidden.
    """
    from matplotlib.ticker import NullFormatter

    plt, sns = plt_sns()
    d = df[(df["d"] == df["d"].min()) & ~df["method"].isin(["ruptures.Dynp", "lower_bound"])]
    d = d[np.isfinite(d["rate"].astype(float)) & (d["seconds"].astype(float) > 0)]
    rates = sorted(d["rate"].unique()) or [np.nan]
    ncols = max(1, min(ncols, len(rates)))
    nrows = int(np.ceil(len(rates) / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(PAGE_IN if ncols > 1 else COLUMN_IN, 2.3 * nrows + 0.3),
                             sharex=True, sharey=True, squeeze=False)
    methods = list(dict.fromkeys(d["method"]))
    palette = method_palette(methods, sns)
    for k, rate in enumerate(rates):
        ax = axes[k // ncols, k % ncols]
        part = d[d["rate"] == rate]
        for m in sorted(methods, key=lambda x: x == EXACT):
            q = part[part["method"] == m].groupby("n")["seconds"].median()
            if len(q):
                ax.plot(q.index, q.to_numpy(), **method_style(m, palette))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())  # the decades only: minor labels overlap
        ax.set_title(f"rate {rate:.2f}")
    handles = finish_grid(axes, len(rates), xlabel="samples $n$", ylabel="time (s, median of repeats)")
    fig.tight_layout()
    fig.legend(list(handles.values()), list(handles), loc="upper center", bbox_to_anchor=(0.5, 0.0),
               ncol=min(4, max(1, len(handles))), frameon=False,
               title=f"engine time vs n, d = {d['d'].min() if len(d) else ''} (JIT excluded)")
    return fig, axes


def _sources(table: pd.DataFrame) -> dict[str, str]:
    """``{gesture: "synthetic" or "recorded"}``: the table's ``source`` column, else
    synthetic for the gestures with rows against the exact ground truth (as
    :func:`dppla_bench.study.claims.units` infers it)."""
    if "source" in table:
        return dict(zip(table["gesture"], table["source"].fillna("recorded")))
    exact = set(table.loc[table["reference"] == "exact", "gesture"]) if "reference" in table else set()
    return {g: "synthetic" if g in exact else "recorded" for g in table["gesture"]}


def _key_label(key: str) -> str:
    """A swept key as an axis label: ``synthetic_noise_mm`` -> "synthetic noise (mm)"."""
    for tail, unit in (("_mm", "mm"), ("_hz", "Hz"), ("_s", "s")):
        if key.endswith(tail):
            return f"{key[: -len(tail)].replace('_', ' ')} ({unit})"
    return key.replace("_", " ")


def fig_sweep(table: pd.DataFrame, key: str, *, rates: Sequence[float], method: str = EXACT,
              reference: str = "estimated") -> tuple[Figure, npt.NDArray[np.object_]]:
    """Each measure's correlation against the swept value, with its bootstrap band (page wide).

    One panel per measure, each with its y label; one colour per family or recording,
    one line style per rate. Synthetic families are drawn with markers, recordings
    thinner and without: a sweep of a ``synthetic_*`` key (the noise added to the
    synthetic gestures) leaves the recordings unchanged, so their lines are flat, and
    the legend's title says so.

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
    source = _sources(table)
    d = table[(table["method"] == method) & (table["reference"] == reference)]
    d = d[np.isin(d["rate"].round(2), np.round(rates, 2))]
    d = d.assign(family=d["family"].fillna(d["gesture"]) if "family" in d else d["gesture"])
    d = d.assign(source=d["gesture"].map(source))
    measures = [m for m in MEASURE_ORDER[:3] if m in set(d["measure"])] or list(MEASURE_ORDER[:3])
    fig, axes = plt.subplots(1, len(measures), figsize=(PAGE_IN, 2.5), sharey=False, squeeze=False)
    axes = axes[0]
    numeric = pd.api.types.is_numeric_dtype(d[key])
    values = sorted(d[key].unique()) if numeric else list(dict.fromkeys(d[key]))
    x_of = (lambda v: v) if numeric else (lambda v: values.index(v))
    families = sorted(dict.fromkeys(d["family"]), key=lambda f: (d.loc[d["family"] == f, "source"].iloc[0] != "synthetic", str(f)))
    colours = dict(zip(families, sns.color_palette("colorblind", max(1, len(families)))))
    styles = dict(zip(sorted(set(np.round(rates, 2))), ["-", "--", ":", "-."] * 4))
    recorded = set(d.loc[d["source"] == "recorded", "family"])
    for ax, measure in zip(axes, measures):
        m = d[d["measure"] == measure]
        for fam in families:
            mf = m[m["family"] == fam]
            for rate, g in mf.groupby(mf["rate"].round(2).to_numpy(), sort=True):
                g = g.groupby(key, sort=False)[["pearson", "ci_low", "ci_high"]].mean().reset_index()
                g = g.assign(x=g[key].map(x_of)).sort_values("x")
                rec = fam in recorded
                look = {"lw": 0.8, "marker": None} if rec else {"lw": 1.1, "marker": "o", "ms": 2.6}
                ax.plot(g["x"], g["pearson"], styles[rate], color=colours[fam], zorder=3 if rec else 4,
                        label=f"{fam}{' (recording)' if rec else ''}, rate {rate:.2f}", **look)
                ax.fill_between(g["x"], g["ci_low"], g["ci_high"], color=colours[fam], alpha=0.12, lw=0)
        ax.set_title(TITLES[measure])
        ax.set_xlabel(_key_label(key))
        ax.set_ylabel(LABELS[measure])
        if not numeric:
            ax.set_xticks(range(len(values)), values, rotation=30, ha="right")
    fig.tight_layout(w_pad=0.8)
    handles = {}
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    title = f"{method} targets vs instantaneous ({reference}); band: bootstrap 95%"
    if recorded and key.startswith("synthetic"):
        title += "\nrecordings (no markers): unchanged by the sweep (no noise added), so flat"
    fig.legend(list(handles.values()), list(handles), loc="upper center", bbox_to_anchor=(0.5, 0.0),
               ncol=min(3, max(1, len(handles))), frameon=False, title=title)
    return fig, axes
