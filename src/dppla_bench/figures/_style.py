"""What every figure shares: the theme, labels with symbols and units, the paper's
levels, method styles, data-driven axis limits and atomic saving."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from types import ModuleType
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

#: what a figure function returns: the figure and its axes (one, a tuple or an array)
FigAxes = tuple["Figure", Any]

from .. import methods

#: width of one column and of the whole page, inches
COLUMN_IN = 3.4
PAGE_IN = 7.0

RATE_LABEL = "compression rate $1 - M/n$"
#: y-axis label of each correlation measure
LABELS = {
    "velocity": r"$r$ of $\log V_{Tg}$ vs $\log v$",
    "acceleration": r"$r$ of $A_{Tg}$ vs $a_t$",
    "curvature": r"$r$ of $\log K_{Tg}$ vs $\log \kappa$",
    "curvature_given_speed": r"partial $r$ of $\log K_{Tg}$ vs $\log \kappa$ | $\log v$",
}
TITLES = {"velocity": "velocity", "acceleration": "tangential acceleration", "curvature": "curvature",
          "curvature_given_speed": "curvature given speed"}
MEASURE_ORDER = ("velocity", "acceleration", "curvature", "curvature_given_speed")
#: what the figures draw of the paper's levels: ``{measure: (r, first rate, last rate)}``, or
#: ``(r, first rate, last rate, threshold tested)`` (the study's plan says them:
#: :meth:`dppla_bench.study.claims.Plan.levels`)
Levels = Mapping[str, tuple[float, ...]]
#: the relaxed DPPLA variants (drawn dashed, in blues) and the exact method, from the method specs
VARIANTS = tuple(methods.names("relaxed"))
EXACT = methods.exact_method()
#: the colour of each verdict (as the paper's template colours the words)
VERDICT_COLOURS = {"reproduced": "#1b7837", "exceeded": "#2166ac", "inconclusive": "#b35806",
                   "contradicted": "#b2182b", "n/a": "#6b6b6b"}


def plt_sns() -> tuple[ModuleType, ModuleType]:
    """matplotlib (Agg) and seaborn with the figures' theme: small type for one column.

    Returns
    -------
    plt, sns : module
        ``matplotlib.pyplot`` and ``seaborn``.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import seaborn as sns

    sns.set_theme(style="whitegrid", context="paper", rc={
        "font.size": 7, "axes.titlesize": 7, "axes.labelsize": 7, "xtick.labelsize": 6, "ytick.labelsize": 6,
        "legend.fontsize": 6, "legend.title_fontsize": 6, "lines.linewidth": 1.0, "lines.markersize": 3,
        "axes.linewidth": 0.6, "grid.linewidth": 0.4, "svg.hashsalt": "dppla-bench"})
    return plt, sns


def save(fig: Figure, stem: str, dpi: int = 300) -> None:
    """Save ``stem.png`` and ``stem.svg``, each written atomically, then close ``fig``.

    Fixed metadata keeps the files byte-stable.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    stem : str
        The path without its extension.
    dpi : int
        Resolution of the PNG.
    """
    import matplotlib.pyplot as plt

    from ..utils import atomic_write

    for ext, meta in (("png", {"Software": None}), ("svg", {"Date": None, "Creator": None})):
        with atomic_write(f"{stem}.{ext}", suffix=f".{ext}") as tmp:
            fig.savefig(tmp, dpi=dpi, bbox_inches="tight", metadata=meta, format=ext)
    plt.close(fig)


def method_style(method: str, palette: dict[str, Any]) -> dict[str, Any]:
    """Line style of a method: exact DPPLA black, thick, on top; its relaxed variants
    thin and dashed beneath it; baselines in colour.

    Parameters
    ----------
    method : str
    palette : dict
        ``{method: colour}`` (:func:`method_palette`).

    Returns
    -------
    dict
        Keyword arguments of ``Axes.plot``.
    """
    if method == EXACT:
        return {"color": "black", "lw": 1.6, "zorder": 6, "marker": "o", "ms": 3.2, "label": f"{method} (exact)"}
    if method in VARIANTS:
        return {"color": palette[method], "lw": 0.8, "ls": "--", "zorder": 4, "marker": "x", "ms": 2.6,
                "label": method}
    return {"color": palette[method], "lw": 1.0, "zorder": 5, "marker": "s", "ms": 2.4, "label": method}


def method_palette(methods: Sequence[str], sns: ModuleType) -> dict[str, Any]:
    """Colours: greys-blues for the variants, a colour-blind palette for the others.

    Parameters
    ----------
    methods : sequence of str
    sns : module
        seaborn.

    Returns
    -------
    dict
        ``{method: colour}``.
    """
    others = [m for m in methods if m not in VARIANTS and m != EXACT]
    pal = dict(zip(others, sns.color_palette("colorblind", max(3, len(others)))[: len(others)]))
    pal.update(dict(zip(VARIANTS, sns.color_palette("Blues_d", len(VARIANTS)))))
    return pal


def paper_level(ax: Axes, measure: str, levels: Levels | None) -> None:
    """The threshold the verdict tests, dashed red, and the paper's level, dotted grey, over
    the rates the paper claims them for.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    measure : str
        A key of ``levels`` (others draw nothing).
    levels : mapping or None
        ``{measure: (r, first rate, last rate[, threshold])}``; without a threshold
        (or with one equal to the level) only the level is drawn, red, as the test.
    """
    if levels and measure in levels:
        r, lo, hi, *rest = levels[measure]
        threshold = rest[0] if rest else r
        if not np.isclose(threshold, r):
            ax.plot([lo, hi], [r, r], color="0.35", ls=":", lw=0.9, zorder=3, label="paper's level")
        ax.plot([lo, hi], [threshold, threshold], color="tab:red", ls="--", lw=1.0, zorder=3,
                label="threshold tested")


def fit_ylim(ax: Axes, values: npt.ArrayLike, measure: str | None = None, levels: Levels | None = None,
             pad: float = 0.05) -> None:
    """y range from the data (never clipped), widened to show the paper's level of
    ``measure`` and the threshold tested when it has them.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    values : array
        The values drawn (NaN ignored).
    measure : str or None
        The measure drawn.
    levels : mapping or None
        The paper's levels (:func:`paper_level`).
    pad : float
        Margin, as a share of the range.
    """
    v = np.asarray(np.ravel(values), float)
    v = v[np.isfinite(v)]
    if levels and measure in levels:
        r, _, _, *rest = levels[measure]
        v = np.r_[v, r, *rest[:1]]
    lo, hi = (v.min(), v.max()) if len(v) else (0.0, 1.0)
    span = max(hi - lo, 0.05)
    ax.set_ylim(lo - pad * span, hi + pad * span)


def rate_axis(ax: Axes, rates: npt.ArrayLike) -> None:
    """x limits and ticks (every 0.1) covering the rates shown.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    rates : array
    """
    lo, hi = float(np.min(rates)), float(np.max(rates))
    ax.set_xlim(lo - 0.02, hi + 0.02)
    ax.set_xticks(np.round(np.arange(np.floor(lo * 10) / 10, hi + 1e-9, 0.1), 1))


def finish_grid(axes: npt.NDArray[np.object_], n_panels: int, *, xlabel: str, ylabel: str) -> dict[str, Any]:
    """Label a grid of small multiples and gather its legend.

    The y label goes on the first panel of each row and the x label (with its tick
    labels) on the last panel of each column; the panels beyond ``n_panels`` are
    hidden.

    Parameters
    ----------
    axes : array (rows, ncols) of matplotlib Axes
        Filled row by row.
    n_panels : int
        The panels drawn.
    xlabel, ylabel : str

    Returns
    -------
    dict
        Legend label -> its first handle over every panel, in order (one legend for
        the whole figure).
    """
    nrows, ncols = axes.shape
    for k in range(min(n_panels, nrows * ncols)):
        ax = axes[k // ncols, k % ncols]
        if k % ncols == 0:
            ax.set_ylabel(ylabel)
        if k + ncols >= n_panels:
            ax.set_xlabel(xlabel)
            ax.xaxis.set_tick_params(labelbottom=True)
    for k in range(n_panels, nrows * ncols):
        axes[k // ncols, k % ncols].set_visible(False)
    handles: dict[str, Any] = {}
    for ax in axes.flat:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    return handles
