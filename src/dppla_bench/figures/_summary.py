"""Figures from the tables: correlation vs rate (figure 3), methods, geometry, differentiation."""

import numpy as np
import pandas as pd

from ._style import (
    COLUMN_IN, EXACT, LABELS, MEASURE_ORDER, PAGE_IN, RATE_LABEL, TITLES, FigAxes, Levels, fit_ylim,
    method_palette, method_style, paper_level, plt_sns, rate_axis,
)


def unit_series(d: pd.DataFrame) -> pd.DataFrame:
    """Per unit and rate: the line (mean over seeds) and its band.

    The band is the seed range for a family, the bootstrap interval for one gesture.

    Parameters
    ----------
    d : pandas.DataFrame
        Correlation rows with a ``unit`` column (the gesture, or its synthetic
        family: :func:`dppla_bench.study.claims.units`).

    Returns
    -------
    pandas.DataFrame
    """
    agg = d.groupby(["unit", "rate"], sort=False).agg(
        r=("pearson", "mean"), n=("pearson", "size"), rmin=("pearson", "min"), rmax=("pearson", "max"),
        lo=("ci_low", "min"), hi=("ci_high", "max")).reset_index()
    family = agg["n"] > 1
    agg["band_lo"] = np.where(family, agg["rmin"], agg["lo"])
    agg["band_hi"] = np.where(family, agg["rmax"], agg["hi"])
    return agg


def _lines(ax, agg, palette, style):
    for unit, s in agg.groupby("unit", sort=False):
        s = s.sort_values("rate")
        ax.plot(s["rate"], s["r"], color=palette[unit], label=unit, **style)
        ax.fill_between(s["rate"], s["band_lo"], s["band_hi"], color=palette[unit], alpha=0.15, lw=0)


def fig3_summary(df: pd.DataFrame, levels: Levels | None = None, method: str = EXACT,
                 reference: str = "estimated") -> FigAxes:
    """Correlation vs compression rate of one method, every gesture.

    One row per measure; synthetic families (mean over seeds, band: seed range)
    left, recordings (band: bootstrap 95%) right; the paper's levels dotted. One
    column wide.

    Parameters
    ----------
    df : pandas.DataFrame
        The correlation table with ``unit``, ``seed`` and ``source`` columns
        (:func:`dppla_bench.study.claims.units`): synthetic vs recorded.
    levels : mapping, optional
        The paper's levels, ``{measure: (r, first rate, last rate)}``.
    method : str
        The method drawn (default the exact method).
    reference : str
        The reference of the correlations drawn.

    Returns
    -------
    fig, axes : matplotlib Figure and array (n_measures, 2) of Axes
    """
    plt, sns = plt_sns()
    t = df[(df["method"] == method) & (df["reference"] == reference)]
    measures = [m for m in MEASURE_ORDER[:3] if m in set(t["measure"])]
    fig, axes = plt.subplots(len(measures), 2, figsize=(COLUMN_IN, 1.9 * len(measures) + 0.9), sharex=True,
                             squeeze=False)
    for col, (source, style) in enumerate((("synthetic", {"marker": "o", "ms": 2.2, "lw": 1.0}),
                                           ("recorded", {"marker": "s", "ms": 2.0, "lw": 0.9, "ls": "--"}))):
        part = t[t["source"] == source]
        names = list(dict.fromkeys(part["unit"]))
        palette = dict(zip(names, sns.color_palette("colorblind", max(len(names), 1))))
        for row, measure in enumerate(measures):
            ax = axes[row, col]
            agg = unit_series(part[part["measure"] == measure])
            _lines(ax, agg, palette, style)
            paper_level(ax, measure, levels)
            if row == 0:
                ax.set_title("synthetic families" if source == "synthetic" else "recordings")
            fit_ylim(ax, np.r_[agg["band_lo"], agg["band_hi"], agg["r"]], measure, levels)
            rate_axis(ax, t["rate"])
        axes[-1, col].set_xlabel(RATE_LABEL)
        h, lab = axes[0, col].get_legend_handles_labels()
        band = "band: seed range" if source == "synthetic" else "band: bootstrap 95%"
        fig.legend(h, lab, loc="upper left", bbox_to_anchor=(0.02 + 0.5 * col, 0.0), ncol=1, frameon=False,
                   title=f"{source} ({band})")
    for row, measure in enumerate(measures):
        axes[row, 0].set_ylabel(LABELS[measure])
        lo = min(axes[row, 0].get_ylim()[0], axes[row, 1].get_ylim()[0])
        hi = max(axes[row, 0].get_ylim()[1], axes[row, 1].get_ylim()[1])
        for ax in axes[row]:
            ax.set_ylim(lo, hi)
    fig.tight_layout()
    return fig, axes


def fig3_correlation(df: pd.DataFrame, title: str = "", levels: Levels | None = None) -> FigAxes:
    """Correlation vs compression rate of one gesture.

    One panel per measure, one line per method with its bootstrap band; exact
    DPPLA black and on top.

    Parameters
    ----------
    df : pandas.DataFrame
        The correlation rows of one gesture and one reference.
    title : str
        The figure's title.
    levels : mapping, optional
        The paper's levels (as in :func:`fig3_summary`).

    Returns
    -------
    fig, axes : matplotlib Figure and array (n_measures,) of Axes
    """
    plt, sns = plt_sns()
    measures = [m for m in MEASURE_ORDER if m in set(df["measure"])]
    methods = list(dict.fromkeys(df["method"]))
    palette = method_palette(methods, sns)
    fig, axes = plt.subplots(len(measures), 1, figsize=(COLUMN_IN, 1.55 * len(measures) + 0.8), sharex=True,
                             squeeze=False)
    axes = axes[:, 0]
    for ax, measure in zip(axes, measures):
        d = df[df["measure"] == measure]
        for m in methods:
            s = d[d["method"] == m].sort_values("rate")
            st = method_style(m, palette)
            ax.plot(s["rate"], s["pearson"], **st)
            ax.fill_between(s["rate"], s["ci_low"], s["ci_high"], color=st["color"], alpha=0.10, lw=0,
                            zorder=st["zorder"] - 3)
        paper_level(ax, measure, levels)
        ax.set_ylabel(LABELS[measure])
        fit_ylim(ax, np.r_[d["pearson"], d["ci_low"], d["ci_high"]], measure, levels)
        rate_axis(ax, df["rate"])
    axes[-1].set_xlabel(RATE_LABEL)
    h, lab = axes[0].get_legend_handles_labels()
    fig.legend(h, lab, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=3, frameon=False)
    fig.suptitle(title)
    fig.tight_layout()
    return fig, axes


def fig_methods(errors: pd.DataFrame, corr: pd.DataFrame, levels: Levels | None = None,
                reference: str = "estimated") -> FigAxes:
    """Methods compared (page wide).

    The error ratio to the exact optimum, and each correlation's median over
    gestures, synthetic (top row) and recorded (bottom). Exact DPPLA is drawn
    black and last, so its variants never hide it; the error panel shows how far
    each variant is from it.

    Parameters
    ----------
    errors : pandas.DataFrame
        The interpolation-error table.
    corr : pandas.DataFrame
        The whole correlation table, with ``unit`` and ``source`` (as in :func:`fig3_summary`).
    levels : mapping, optional
        The paper's levels (as in :func:`fig3_summary`).
    reference : str
        The reference of the correlations drawn.

    Returns
    -------
    fig, axes : matplotlib Figure and array (2, 1 + n_measures) of Axes
    """
    plt, sns = plt_sns()
    sources = corr.groupby("gesture")["source"].first()
    t = corr[corr["reference"] == reference]
    e = errors.assign(source=errors["gesture"].map(sources).fillna("recorded"))
    methods = list(dict.fromkeys(corr["method"]))
    palette = method_palette(methods, sns)
    measures = [m for m in MEASURE_ORDER[:3] if m in set(t["measure"])]
    fig, axes = plt.subplots(2, 1 + len(measures), figsize=(PAGE_IN, 3.9), sharex=True, squeeze=False)
    for row, source in enumerate(("synthetic", "recorded")):
        ee = e[(e["source"] == source) & (e["method"] != EXACT)]
        ax = axes[row, 0]
        med = ee.groupby(["method", "rate"], sort=False)["error_ratio"].median().reset_index()
        for m, s in med.groupby("method", sort=False):
            ax.plot(s["rate"], s["error_ratio"] - 1, **method_style(m, palette))
        ax.set_yscale("symlog", linthresh=1e-4)
        ax.set_ylabel(f"{source}\nerror / optimal error $- 1$ (median)")
        c = t[t["source"] == source].groupby(["method", "rate", "measure"], sort=False)["pearson"].median()
        c = c.reset_index()
        for ax, measure in zip(axes[row, 1:], measures):
            cm = c[c["measure"] == measure]
            for m in sorted(methods, key=lambda x: x == EXACT):
                s = cm[cm["method"] == m].sort_values("rate")
                ax.plot(s["rate"], s["pearson"], **method_style(m, palette))
            paper_level(ax, measure, levels)
            ax.set_ylabel(LABELS[measure] + " (median)")
            fit_ylim(ax, cm["pearson"], measure, levels)
            ax.set_title(f"{TITLES[measure]}, {source}")
    for ax in axes[-1]:
        ax.set_xlabel(RATE_LABEL)
        rate_axis(ax, corr["rate"])
    h, lab = axes[0, -1].get_legend_handles_labels()
    fig.legend(h, lab, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=min(5, max(1, len(lab))), frameon=False)
    fig.tight_layout()
    return fig, axes


def fig_geometry(corr: pd.DataFrame, method: str = EXACT, baseline: str = "uniform") -> FigAxes:
    """Geometry beyond speed, synthetic families.

    The plain (left) and the partial (right, given log v) curvature correlation
    of ``method`` (solid) and ``baseline`` (dashed), against the estimated (top)
    and exact (bottom) curvature; bands: the seed range.

    Parameters
    ----------
    corr : pandas.DataFrame
        The correlation table with its partial rows, and ``unit`` and ``source``
        columns (as in :func:`fig3_summary`).
    method : str
        The method drawn solid (default the exact method).
    baseline : str
        The method drawn dashed.

    Returns
    -------
    fig, axes : matplotlib Figure and array (2, 2) of Axes
    """
    plt, sns = plt_sns()
    t = corr[(corr["source"] == "synthetic") & corr["method"].isin([method, baseline])]
    names = list(dict.fromkeys(t["unit"]))
    palette = dict(zip(names, sns.color_palette("colorblind", max(len(names), 1))))
    fig, axes = plt.subplots(2, 2, figsize=(COLUMN_IN, 4.6), sharex=True, sharey=True)
    for row, ref in enumerate(("estimated", "exact")):
        for col, measure in enumerate(("curvature", "curvature_given_speed")):
            ax = axes[row, col]
            d = t[(t["reference"] == ref) & (t["measure"] == measure)]
            for m, style in ((method, {"lw": 1.2}), (baseline, {"lw": 0.9, "ls": "--"})):
                _lines(ax, unit_series(d[d["method"] == m]), palette, style)
            if row == 0:
                ax.set_title("plain" if col == 0 else r"partial, given $\log v$")
            if col == 0:
                ax.set_ylabel(f"{ref} curvature\n" + r"$r$ of $\log K_{Tg}$ vs $\log \kappa$")
    values = t[t["measure"].isin(["curvature", "curvature_given_speed"])][["pearson"]].to_numpy()
    fit_ylim(axes[0, 0], values)
    for ax in axes[-1]:
        ax.set_xlabel(RATE_LABEL)
        rate_axis(ax, t["rate"] if len(t) else [0.5, 0.95])
    h, lab = axes[0, 0].get_legend_handles_labels()
    fig.legend(h[: len(names)], lab[: len(names)], loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=3,
               frameon=False, title=f"solid: {method}, dashed: {baseline}; partial = given $\\log v$")
    fig.tight_layout()
    return fig, axes


def fig_differentiation(df: pd.DataFrame) -> FigAxes:
    """Error of each differentiation candidate against the exact ground truth.

    Parameters
    ----------
    df : pandas.DataFrame
        As :func:`dppla_bench.study.science.kinematics.evaluate_differentiation` makes it.

    Returns
    -------
    fig, axes : matplotlib Figure and array (3,) of Axes
    """
    plt, sns = plt_sns()
    d = df.copy()
    d["candidate"] = d["method"] + " " + d["params"]
    fig, axes = plt.subplots(1, 3, figsize=(PAGE_IN, 2.6), sharey=True)
    for ax, col, label in zip(axes, ["speed_rel_rmse", "acceleration_rel_rmse", "curvature_log_mdae"],
                              ["relative RMS error of $v$", "relative RMS error of $a_t$",
                               r"median $|\log \hat\kappa - \log \kappa|$"]):
        sns.barplot(data=d, y="candidate", x=col, hue="noise_mm", ax=ax, orient="h")
        ax.set_xscale("log")
        ax.set_xlabel(label)
        ax.legend(title="noise (mm)")
    axes[0].set_ylabel("candidate (method, parameters)")
    fig.tight_layout()
    return fig, axes
