"""The rate-distortion figure as small multiples a page wide (rows of ``ncols`` gestures):
the paper's and the study's (``figures/rate_distortion.png``, through
:func:`dppla_bench.figures.fig_rate_distortion`) alike."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from ._style import PAGE_IN, finish_grid, plt_sns

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    import numpy.typing as npt

def scheme_styles() -> dict[str, tuple[str, int, str, str]]:
    """Scheme -> (label, colour index, line style, marker), from the scheme registry
    (:data:`dppla_bench.compression.rate_distortion.SCHEMES` and ``BLENDER``): the schemes
    with a style of their own first; a scheme without one gets a spare style.

    Returns
    -------
    dict
    """
    from ..compression.rate_distortion import BLENDER, SCHEMES

    every = SCHEMES | BLENDER
    return {n: (s.title(n), *s.style) for n, s in every.items() if s.style is not None}


def _label(name: str) -> str:
    from ..compression.rate_distortion import scheme_of

    s = scheme_of(name)
    return s.title(name) if s is not None else name.replace("_", " ")


#: markers of the schemes without a style of their own, in turn (none of the styled ones')
_SPARE_MARKERS = ("h", "p", "<", ">", "H", "8", "P", "*", "D", "X", "1", "+")


def _spare_style(name: str, k: int) -> tuple[int, str, str]:
    """The ``k``-th unstyled scheme's colour index, line style and marker: the colours
    taken in turn through the palette (neighbours in the legend never share one), a solid
    or dash-dot line for DPPLA's schemes and a dotted one for the peers, so that the two
    families read apart however many schemes there are."""
    from ..compression.rate_distortion import DPPLA, scheme_of

    s = scheme_of(name)
    ls = "-." if s is not None and s.origin == DPPLA else ":"
    return k % 10, ls, _SPARE_MARKERS[k % len(_SPARE_MARKERS)]


def fig_rate_distortion_grid(table: pd.DataFrame, ncols: int = 4) -> tuple[Figure, npt.NDArray[np.object_]]:
    """Rate-distortion as small multiples a page wide: one panel per gesture, the RMSE
    per sample (mm) against the floats stored as a share of the raw ``n d`` (both log).

    Reads only ``gesture, scheme, share, rmse`` (and ``status``, where present: rows
    whose status is neither "ok" nor a Blender version are left out), so that columns
    added to the table change nothing; unknown schemes get a style of their own.

    Parameters
    ----------
    table : pandas.DataFrame
        The study's ``rate_distortion.csv``.
    ncols : int
        Panels per row.

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : array of matplotlib Axes
        ``(rows, ncols)``; unused panels hidden.
    """
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    plt, sns = plt_sns()
    d = table
    if "status" in d:
        s = d["status"].astype(str)
        d = d[(s == "ok") | s.str.startswith("Blender")]
    d = d[np.isfinite(d["rmse"].astype(float)) & (d["rmse"] > 0) & (d["share"] > 0) & (d["share"] <= 1.0)]
    gestures = list(dict.fromkeys(table["gesture"]))
    ncols = max(1, min(ncols, len(gestures)))
    nrows = max(1, int(np.ceil(len(gestures) / ncols)))
    width = PAGE_IN if ncols > 2 else PAGE_IN * 0.62
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, 1.65 * nrows + 0.3), sharex=True, squeeze=False)
    present = list(dict.fromkeys(d["scheme"]))
    styled = scheme_styles()
    schemes = [s for s in styled if s in present] + [s for s in present if s not in styled]
    colours = sns.color_palette("colorblind", 10)
    style = {}
    spare = [s for s in schemes if s not in styled]
    for s in schemes:
        label, c, ls, mk = styled[s] if s in styled else (_label(s), *_spare_style(s, spare.index(s)))
        style[s] = (label, colours[c % len(colours)], ls, mk)
    for k, g in enumerate(gestures):
        ax = axes[k // ncols, k % ncols]
        part = d[d["gesture"] == g]
        for s in schemes:
            q = part[part["scheme"] == s].sort_values("share")
            if q.empty:
                continue
            label, c, ls, mk = style[s]
            ax.plot(100 * q["share"], 1000 * q["rmse"], ls=ls, marker=mk, ms=2.4, lw=0.8, color=c, label=label)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_title(g, fontsize=6.5, pad=2)
    handles = finish_grid(axes, len(gestures), xlabel="floats stored (% of raw)", ylabel="RMSE (mm)")
    fig.tight_layout(h_pad=0.6, w_pad=0.4)
    # below the panels (the saved figure grows to hold it: figures.save crops tight), so that
    # however many schemes it lists it never covers the bottom row's axis labels
    fig.legend(list(handles.values()), list(handles.keys()), loc="upper center", ncol=min(4, max(1, len(handles))),
               frameon=False, bbox_to_anchor=(0.5, 0.0))
    return fig, axes
