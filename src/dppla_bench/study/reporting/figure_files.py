"""The study's figure files, one line each.

Every figure a workflow rule draws is a :class:`FigureFile`: the name its drawing
function returns it under (and the rule's output), the rule, where it goes in a run's
folder, its caption and place in Snakemake's report, and, when the paper cites it,
the key the text cites it by. The figure rules take their outputs from here (a PNG in
the report and an SVG beside it, ``workflow/rules/common.smk``'s ``figure_outputs``),
and the paper its figures (:data:`dppla_bench.study.reporting.paper.FIGURES`). A new
figure of an existing rule is then its drawing, one line here, its caption and the
text that cites it.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["FIGURE_FILES", "FigureFile", "of_rule", "paper_figures"]


@dataclass(frozen=True)
class FigureFile:
    """One figure file of the study.

    Attributes
    ----------
    name : str
        The key its drawing function returns it under, and the rule's output name
        (the SVG's is ``<name>_svg``).
    rule : str
        The workflow rule that draws it.
    path : str
        Under the run's folder, without the extension; ``{gesture}`` for a figure per
        gesture.
    caption : str or None
        Its caption's file in ``workflow/report/`` (None: not in the report).
    category, subcategory : str or None
        Where the report shows it.
    paper : str or None
        The key the paper cites it by (None: the paper does not).
    shows : {"synthetic", "recording"} or None
        For a figure per gesture the paper cites: the kind of gesture it shows there.
    """

    name: str
    rule: str
    path: str
    caption: str | None = None
    category: str | None = None
    subcategory: str | None = None
    paper: str | None = None
    shows: str | None = None

    @property
    def per_gesture(self) -> bool:
        """Whether the rule draws it once per gesture."""
        return "{gesture}" in self.path


FIGURE_FILES: tuple[FigureFile, ...] = (
    FigureFile("fig1", "plot_gesture", "figures/fig1_targets/{gesture}", "fig1.rst", "Correlations",
               "Figure 1: targets", paper="targets", shows="synthetic"),
    FigureFile("fig2", "plot_gesture", "figures/fig2_zscored/{gesture}", "fig2.rst", "Correlations",
               "Figure 2: z-scored logs", paper="zscored", shows="synthetic"),
    FigureFile("fig3", "plot_gesture", "figures/fig3_correlation_vs_rate/{gesture}", "fig3.rst", "Correlations",
               "Figure 3: correlation vs rate"),
    FigureFile("fig3", "plot_summary", "figures/fig3_correlation_vs_rate", "fig3_summary.rst", "Correlations",
               "Summary", paper="domain"),
    FigureFile("fig3_units", "plot_summary", "figures/fig3_units", "fig3_units.rst", "Correlations", "Summary",
               paper="units"),
    FigureFile("verdicts", "plot_summary", "figures/verdicts", "primary.rst", "Paper comparison", paper="verdicts"),
    FigureFile("geometry", "plot_summary", "figures/geometry", "geometry.rst", "Correlations", "Summary",
               paper="geometry"),
    FigureFile("methods", "plot_summary", "figures/methods_comparison", "methods.rst", "Engine", paper="methods"),
    FigureFile("fig4", "plot_gesture", "figures/fig4_segmentation/{gesture}", "fig4.rst", "Segmentation",
               paper="segmentation", shows="synthetic"),
    FigureFile("fig5", "plot_synthesis", "figures/fig5_targets_error/{gesture}", "fig5.rst", "Synthesis",
               paper="synthesis_error", shows="synthetic"),
    FigureFile("fig6", "plot_synthesis", "figures/fig6_wrist/{gesture}", "fig6.rst", "Synthesis",
               paper="wrist", shows="recording"),
    FigureFile("rate_distortion", "rate_distortion", "figures/rate_distortion", "rate_distortion.rst",
               "Compression", paper="rate_distortion"),
    FigureFile("stroke_gaps", "plot_stroke_gaps", "figures/stroke_gaps"),
)


def of_rule(rule: str) -> list[FigureFile]:
    """The figures a rule draws, in the order of :data:`FIGURE_FILES`.

    Parameters
    ----------
    rule : str

    Returns
    -------
    list of FigureFile

    Raises
    ------
    KeyError
        If no figure is drawn by ``rule`` (a misspelt rule name).
    """
    out = [f for f in FIGURE_FILES if f.rule == rule]
    if not out:
        raise KeyError(f"no figure of FIGURE_FILES is drawn by rule {rule!r}")
    return out


def paper_figures() -> dict[str, tuple[str, str | None]]:
    """The figures the paper cites: its key -> (the file without extension, the kind of
    gesture a per-gesture figure shows).

    Returns
    -------
    dict
    """
    return {f.paper: (f.path, f.shows) for f in FIGURE_FILES if f.paper is not None}
