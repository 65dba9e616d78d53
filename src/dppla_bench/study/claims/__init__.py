"""The paper's claims judged on the study's tables, as the analysis plan reads them.

:mod:`.plan` (the config's ``plan`` block: readings, endpoints, domain),
:mod:`.units` (each unit's statistic with its interval), :mod:`.verdicts` (per
unit, per claim over the domain with the correction, the paired comparisons with
the baselines) and the Markdown of the per-unit verdicts.
"""

from ._markdown import verdicts_markdown
from .plan import HOLDS, READINGS, STATISTICS, VERDICTS, Claim, Plan, load_plan
from .units import SERIES_COLUMNS, series, units
from .verdicts import (
    COMPARISON_COLUMNS, CURVE_COLUMNS, PRIMARY_COLUMNS, SECONDARY_COLUMNS, VERDICT_COLUMNS, comparisons,
    domain_curves, primary_endpoints, rate_ranges, read_back, secondary_endpoints, tallies, unit_verdicts,
)

__all__ = [
    "COMPARISON_COLUMNS", "CURVE_COLUMNS", "HOLDS", "PRIMARY_COLUMNS", "READINGS", "SECONDARY_COLUMNS",
    "SERIES_COLUMNS", "STATISTICS", "VERDICTS", "VERDICT_COLUMNS", "Claim", "Plan", "comparisons",
    "domain_curves", "load_plan", "primary_endpoints", "rate_ranges", "read_back", "secondary_endpoints",
    "series", "tallies", "unit_verdicts", "units", "verdicts_markdown",
]
