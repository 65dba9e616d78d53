"""Figures of the study (the paper's numbering). Each returns ``(fig, axes)``;
matplotlib is imported lazily (Agg backend). Sized for one column (3.4 in) unless a
docstring says page wide; :func:`save` writes PNG and SVG."""

from ._benchmarks import fig_engine_time, fig_rate_distortion, fig_sweep
from ._paper import fig_rate_distortion_grid
from ._gesture import (
    fig1_targets, fig2_zscored, fig4_segmentation, fig5_targets_error, fig6_wrist, zscore_log,
)
from ._style import COLUMN_IN, EXACT, LABELS, PAGE_IN, RATE_LABEL, Levels, plt_sns, save
from ._verdicts import fig3_domain, fig_forest
from ._timescale import fig_stroke_gaps
from ._summary import (
    fig3_correlation, fig3_summary, fig_differentiation, fig_geometry, fig_methods, unit_series,
)

__all__ = [
    "COLUMN_IN", "EXACT", "LABELS", "Levels", "PAGE_IN", "RATE_LABEL", "fig1_targets", "fig2_zscored",
    "fig3_correlation", "fig3_domain", "fig3_summary", "fig4_segmentation", "fig5_targets_error", "fig6_wrist",
    "fig_differentiation", "fig_engine_time", "fig_forest", "fig_geometry", "fig_methods", "fig_rate_distortion", "fig_sweep",
    "fig_stroke_gaps",
    "fig_rate_distortion_grid",
    "plt_sns", "save", "unit_series", "zscore_log",
]
