"""The reproduction paper: ``results/paper.pdf`` from the study's tables and figures.

:mod:`.values` turns the tables (the primary endpoints, the per-unit verdicts, the
comparisons, the sensitivity, ...) and the config's plan into ``values.json`` and the
generated tables; :mod:`.build` lays out Typst's compile root (values, tables, the
study's SVG figures and the manuscript of ``paper/``) and compiles it offline. No
number of the text is typed by hand: the Typst sources read every number and verdict
word from ``values.json`` (a missing key stops the build, naming it).

``python -m dppla_bench.study.reporting.paper`` builds the paper outside the workflow.
"""

from .build import (
    FIGURES, PRINT_PPI, PaperBuildError, build_paper, cited_figures, compile_paper, differentiation_input,
    figure_files, figure_inputs, figure_values, first_page_png, has_differentiation, load_config, prepare,
    shown_gestures,
)
from .values import MissingInput, Study, config_digest, load_study, paper_values, recorded_run, write_tables

__all__ = [
    "FIGURES", "MissingInput", "PRINT_PPI", "PaperBuildError", "Study", "build_paper", "cited_figures",
    "compile_paper", "config_digest", "differentiation_input", "figure_files", "figure_inputs", "figure_values",
    "first_page_png", "has_differentiation", "load_config",
    "load_study", "paper_values", "prepare", "recorded_run", "shown_gestures", "write_tables",
]
