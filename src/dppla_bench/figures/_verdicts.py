"""Figures of the verdicts: figure 3 against the baselines over the domain, and the
forest plot of the primary endpoints and the comparisons."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from ._style import (
    EXACT, LABELS, PAGE_IN, RATE_LABEL, TITLES, VERDICT_COLOURS, FigAxes, Levels, fit_ylim, method_palette,
    method_style, paper_level, plt_sns, rate_axis,
)


def fig3_domain(curves: pd.DataFrame, differences: pd.DataFrame, verdicts: Mapping[str, str],
                levels: Levels | None = None) -> FigAxes:
    """Figure 3 over the domain: each method's pooled r against the rate, and the paired differences.

    One row per measure: left, the exact method and the baselines (pooled over the
    domain's units, band: the 95% t interval over units) with the threshold the
    verdict tests dashed (the paper's level dotted beside it) and the claim's verdict
    in the title; right, ``r(exact) - r(baseline)``
    paired on the same bootstrap windows (band: 95%), the zero line dashed.

    Parameters
    ----------
    curves, differences : pandas.DataFrame
        :func:`dppla_bench.study.claims.domain_curves`.
    verdicts : mapping
        ``{measure: verdict text}`` shown in each row's title.
    levels : mapping, optional
        The paper's levels and the thresholds tested (:func:`._style.paper_level`).

    Returns
    -------
    fig, axes : matplotlib Figure and array (n_measures, 2) of Axes
    """
    plt, sns = plt_sns()
    measures = [m for m in ("velocity", "acceleration", "curvature") if m in set(curves["measure"])]
    methods = list(dict.fromkeys(curves["method"]))
    palette = method_palette(methods, sns)
    fig, axes = plt.subplots(len(measures), 2, figsize=(PAGE_IN, 2.0 * len(measures) + 0.7), squeeze=False,
                             sharex=True)
    for row, measure in enumerate(measures):
        ax, dx = axes[row]
        c = curves[curves["measure"] == measure]
        for m in sorted(methods, key=lambda x: x == EXACT):
            s = c[c["method"] == m].sort_values("rate")
            st = method_style(m, palette)
            ax.plot(s["rate"], s["value"], **st)
            ax.fill_between(s["rate"], s["low"], s["high"], color=st["color"], alpha=0.12, lw=0)
        paper_level(ax, measure, levels)
        fit_ylim(ax, np.r_[c["value"], c["low"], c["high"]], measure, levels)
        ax.set_ylabel(LABELS[measure])
        ax.set_title(f"{TITLES[measure]}: {verdicts.get(measure, '')}", loc="left")
        d = differences[differences["measure"] == measure]
        for base, s in d.groupby("method", sort=False):
            s = s.sort_values("rate")
            colour = palette.get(base, "0.4")
            dx.plot(s["rate"], s["value"], marker="s", ms=2.4, lw=1.0, color=colour, label=f"- {base}")
            dx.fill_between(s["rate"], s["low"], s["high"], color=colour, alpha=0.12, lw=0)
        dx.axhline(0.0, color="0.4", lw=0.8, ls="--")
        dx.set_ylabel(f"$r$({EXACT}) $-$ $r$(baseline)")
        dx.set_title("paired difference (band: 95%)", loc="left")
        for a in (ax, dx):
            rate_axis(a, curves["rate"] if len(curves) else [0.5, 0.95])
    for a in axes[-1]:
        a.set_xlabel(RATE_LABEL)
    h, lab = axes[0, 0].get_legend_handles_labels()
    fig.legend(h, lab, loc="upper center", bbox_to_anchor=(0.27, 0.0), ncol=3, frameon=False,
               title="pooled over the domain (band: 95% over units)")
    h, lab = axes[0, 1].get_legend_handles_labels()
    fig.legend(h, lab, loc="upper center", bbox_to_anchor=(0.77, 0.0), ncol=2, frameon=False)
    fig.tight_layout()
    return fig, axes


#: the comparisons' statistics measured in units (one panel each); the others are
#: correlations, kappas and F1 scores, on one shared scale
UNIT_STATISTICS: dict[str, str] = {"joint_rmse_deg_aligned": "joint RMSE without the IK's switches (deg)",
                                   "joint_rmse_deg": "joint RMSE (deg)", "endpoint_rmse_targets": "end-point RMSE (m)"}


#: the label of the forest's first panel: the differences without a unit
UNITLESS = "r, kappa, F1"


def _span(advantages: pd.Series) -> tuple[float, float]:
    """The x range of the unitless panel: its advantages and zero, padded by half their
    spread (at least 0.1), within [-2, 2] (a difference of correlations)."""
    v = np.asarray(advantages, float)
    v = np.concatenate([v[np.isfinite(v)], [0.0]])
    pad = max(0.5 * (v.max() - v.min()), 0.1)
    return max(v.min() - pad, -2.0), min(v.max() + pad, 2.0)


def _shown(comparisons: pd.DataFrame) -> pd.DataFrame:
    """The comparisons the forest draws: the domain's, per rate (a table without the columns: all)."""
    c = comparisons
    if "domain" in c:
        c = c[c["domain"] == "domain"]
    if "test_family" in c:
        c = c[c["test_family"] != "claims' rates"]
    if "rates" not in c:
        c = c.assign(rates="")
    return c


def fig_forest(primary: pd.DataFrame, comparisons: pd.DataFrame) -> FigAxes:
    """The forest plot: each primary endpoint with its intervals, and each comparison.

    Left: a claim's pooled statistic at its worst rate, the 95% interval (thick)
    and the corrected one (thin), the threshold tested (a red tick) and its verdict
    (coloured by :data:`VERDICT_COLOURS`; a legend names the colours). Right: the advantage of the exact
    method over each baseline with its corrected interval, zero dashed, on the
    domain's units (the controls' rows, reported apart in the tables, and the rows
    averaged over the claims' rates are left out when the table has them): a row per
    statistic and baseline, one interval per rate (offset, shaded from light, the
    lowest rate, to dark; a legend names the rates); the correlations, kappas and F1
    scores share one axis, spanning their advantages (an interval beyond it ends in an
    arrow), and each statistic measured in units
    (:data:`UNIT_STATISTICS`) has a panel of its own.

    Parameters
    ----------
    primary, comparisons : pandas.DataFrame
        The primary-endpoint and comparison tables.

    Returns
    -------
    fig, axes : matplotlib Figure and list of Axes
        The primary endpoints' axes first, then one per group of comparisons.
    """
    plt, sns = plt_sns()
    comparisons = _shown(comparisons)
    unitless = comparisons[~comparisons["statistic"].isin(list(UNIT_STATISTICS))]
    groups = [(UNITLESS, unitless)] + [(label, comparisons[comparisons["statistic"] == s])
                                             for s, label in UNIT_STATISTICS.items()]
    groups = [(label, g) for label, g in groups if len(g)] or [("", comparisons)]
    n = max(len(primary), 1) + max(len(comparisons.drop_duplicates(["statistic", "baseline"])), 1)
    fig = plt.figure(figsize=(PAGE_IN, 1.4 + 0.21 * n))
    outer = fig.add_gridspec(1, 2, width_ratios=[1, 1.3])
    right = outer[1].subgridspec(len(groups), 1, hspace=0.55, height_ratios=[
        max(len(g.drop_duplicates(["statistic", "baseline"])), 1) + 1.5 for _, g in groups])
    axes = [fig.add_subplot(outer[0])] + [fig.add_subplot(right[k]) for k in range(len(groups))]
    colour = VERDICT_COLOURS
    ax = axes[0]
    for i, (_, r) in enumerate(primary.iloc[::-1].iterrows()):
        col = colour.get(r["verdict"], "0.4")
        ax.plot([r["corrected_low"], r["corrected_high"]], [i, i], color=col, lw=0.9)
        ax.plot([r["low"], r["high"]], [i, i], color=col, lw=3.0, solid_capstyle="butt")
        ax.plot([r["value"]], [i], "o", color="black", ms=3)
        if "threshold" in r and np.isfinite(r["threshold"]):
            ax.plot([r["threshold"]], [i], "|", color="tab:red", ms=8, mew=1.2)
        ax.text(1.02, i, r["verdict"], transform=ax.get_yaxis_transform(), va="center", fontsize=6, color=col)
    ax.set_yticks(range(len(primary)), list(primary["claim"].iloc[::-1]))
    seen = [v for v in colour if v in set(primary["verdict"])]
    ax.legend([plt.Line2D([], [], color=colour[v], lw=3) for v in seen] + [plt.Line2D([], [], color="tab:red",
              marker="|", ls="", ms=8)], seen + ["threshold tested"], fontsize=5, loc="upper left", frameon=False)
    ax.set_xlabel("pooled statistic at the worst rate (thick: 95%, thin: corrected)")
    ax.set_title("primary endpoints (domain)", loc="left")
    outcome = {"better": "tab:green", "worse": "tab:red", "no difference": "0.4", "n/a": "0.7"}
    rates = sorted(set(comparisons["rates"].astype(str)))
    shade = {r: 0.35 + 0.65 * k / max(len(rates) - 1, 1) for k, r in enumerate(rates)}
    for k, ((label, g), ax) in enumerate(zip(groups, axes[1:])):
        rows = list(g.groupby(["statistic", "baseline"], sort=False))
        labels = [f"{st} vs {base}" for (st, base), _ in rows]
        # the unitless differences live in [-2, 2]: the axis spans the advantages (never a
        # corrected interval of two units reaching +-80), and an interval beyond it ends in an arrow
        lim = _span(g["advantage"]) if label == UNITLESS else None
        for i, (_, h) in enumerate(rows[::-1]):
            h = h.sort_values("rates", key=lambda c: c.astype(str))
            offsets = np.linspace(-0.25, 0.25, len(h)) if len(h) > 1 else [0.0]
            for dy, (_, r) in zip(offsets, h.iterrows()):
                col, a = outcome.get(r["outcome"], "0.4"), shade.get(str(r["rates"]), 1.0)
                lo, hi = r["corrected_low"], r["corrected_high"]
                if lim is not None:
                    for end, edge, mark in ((lo, lim[0], "<"), (hi, lim[1], ">")):
                        if np.isfinite(end) and (end < edge if mark == "<" else end > edge):
                            ax.plot([edge], [i + dy], mark, color=col, ms=3, alpha=a)
                    lo, hi = np.clip([lo, hi], *lim)
                ax.plot([lo, hi], [i + dy] * 2, color=col, lw=1.4, alpha=a)
                ax.plot([r["advantage"]], [i + dy], "o", color="black", ms=2.2, alpha=a)
        if lim is not None:
            ax.set_xlim(*lim)
        if k == 0 and len(rates) > 1:
            ax.legend([plt.Line2D([], [], color="0.2", lw=1.4, alpha=shade[r]) for r in rates],
                      [f"rate {r}" for r in rates], fontsize=5, loc="lower right", frameon=False)
        ax.axvline(0.0, color="0.4", lw=0.8, ls="--")
        ax.set_yticks(range(len(labels)), labels[::-1], fontsize=6)
        ax.set_ylim(-0.7, max(len(labels), 1) - 0.3)
        ax.set_xlabel(f"advantage of exact DPPLA, {label}" if label else "advantage of exact DPPLA", fontsize=6)
        if k == 0:
            ax.set_title("against the baselines (> 0 favours exact DPPLA)", loc="left")
    fig.tight_layout()
    return fig, axes
