"""The velocity correlation against the gap between targets in strokes."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from ._style import COLUMN_IN, LABELS, FigAxes, fit_ylim, plt_sns


def fig_stroke_gaps(table: pd.DataFrame, scopes: Sequence[str] | None = ("domain",)) -> FigAxes:
    """Each unit's velocity r against the mean gap between targets over its stroke duration.

    One line per unit (solid: recordings, dashed: synthetic families), its points
    the rates; a ring marks where the unit first fails the threshold (dotted line).
    The x axis is logarithmic: the gap in strokes grows as ``1 / (1 - rate)``.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`dppla_bench.study.science.breakpoints.stroke_gaps`.
    scopes : sequence of str or None
        The units drawn (their ``scope``); None: every unit.

    Returns
    -------
    fig, ax : matplotlib Figure and Axes
    """
    plt, sns = plt_sns()
    t = table if scopes is None or "scope" not in table else table[table["scope"].isin(list(scopes))]
    t = t[np.isfinite(t["gap_over_stroke"].astype(float)) & (t["gap_over_stroke"].astype(float) > 0)]
    units = list(dict.fromkeys(t["unit"]))
    palette = dict(zip(units, sns.color_palette("colorblind" if len(units) <= 10 else "husl", max(len(units), 1))))
    fig, ax = plt.subplots(figsize=(COLUMN_IN, 3.6))
    for unit in units:
        u = t[t["unit"] == unit].sort_values("rate")
        stroke = float(u["stroke_s"].iloc[0])
        style = {"ls": "-" if u["source"].iloc[0] == "recorded" else "--", "marker": "o", "ms": 2.0}
        ax.plot(u["gap_over_stroke"], u["pearson"], color=palette[unit], label=f"{unit} ({stroke:.2f} s)", **style)
        fail = u[u["below"].astype(bool)]
        if len(fail):
            f = fail.iloc[0]
            ax.plot([f["gap_over_stroke"]], [f["pearson"]], "o", ms=5, mfc="none", mec=palette[unit], mew=0.8)
    if len(t):
        ax.axhline(float(t["threshold"].iloc[0]), color="0.3", ls=":", lw=0.8,
                   label=f"threshold {float(t['threshold'].iloc[0]):g}")
        ax.set_xscale("log")
        from matplotlib.ticker import LogLocator, NullFormatter, ScalarFormatter

        ax.xaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
    fit_ylim(ax, np.r_[t["pearson"].to_numpy(float), t["threshold"].to_numpy(float)[:1]])
    ax.set_xlabel("mean gap between targets / stroke duration")
    ax.set_ylabel(LABELS["velocity"])
    ax.set_title("velocity against the gap in strokes (ring: first rate below the threshold)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, frameon=False,
              title="unit (median stroke); solid: recording, dashed: synthetic")
    fig.tight_layout()
    return fig, ax
