"""The paper's claims judged on the study's tables, and the summary."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import pandas as pd

from ...methods import exact_method
from .. import claims
from . import summary
from ..science.breakpoints import breakpoints
from ..science.kinematics import differentiation_line
from ..analyses.sensitivity import sensitivity_line
from ..analyses.timescale import timescale_line


@dataclass(frozen=True)
class Judgement:
    """What the judging stage writes.

    Attributes
    ----------
    primary : pandas.DataFrame
        One row per claim, judged on its domain and corrected (:func:`claims.primary_endpoints`).
    secondary : pandas.DataFrame
        The same on subsets of the units: recordings only, synthetic only, leave one
        unit out, the length checks (:func:`claims.secondary_endpoints`).
    verdicts : pandas.DataFrame
        Every unit's verdict of every claim and reference (:func:`claims.unit_verdicts`).
    comparisons : pandas.DataFrame
        The exact method against each baseline (:func:`claims.comparisons`).
    markdown : str
        The per-unit verdicts as Markdown.
    breakpoints : pandas.DataFrame
        The acceleration breakpoints against both references.
    secondary : pandas.DataFrame or None
        The secondary endpoints.
    differences : pandas.DataFrame or None
        Exact minus each baseline pooled over the domain at every rate of the grid, with
        its 95% t interval over units and whether the rate is one of the plan's
        comparison rates (the differences of :func:`domain_tables`; the numbers behind figure 3's
        right column).
    curves : pandas.DataFrame or None
        The exact method's and each baseline's r pooled over the domain at every rate
        (:func:`domain_tables`; figure 3's left column).
    """

    primary: pd.DataFrame
    verdicts: pd.DataFrame
    comparisons: pd.DataFrame
    markdown: str
    breakpoints: pd.DataFrame
    secondary: pd.DataFrame | None = None
    differences: pd.DataFrame | None = None
    curves: pd.DataFrame | None = None


def judge_study(corr: pd.DataFrame, paired: pd.DataFrame, seg: pd.DataFrame | None, synth: pd.DataFrame | None,
                gestures: pd.DataFrame, *, plan: Mapping[str, Any], drops: pd.DataFrame | None = None,
                references: tuple[str, ...] = ("estimated", "exact")) -> Judgement:
    """Judge every claim on the study's tables, as the plan reads them.

    The method judged is the registered exact method (its spec's role).

    Parameters
    ----------
    corr, paired, seg, synth, gestures : pandas.DataFrame
        ``tables/correlations.csv``, ``tables/paired.csv``, ``tables/segmentation.csv``,
        ``tables/synthesis.csv`` (the last two may be None) and ``tables/gestures.csv``.
    plan : mapping
        The config's ``plan`` block.
    drops : pandas.DataFrame or None
        ``tables/drops.csv``: the paired intervals of the breakpoints' drops.
    references : tuple of str
        The references of the per-unit verdicts and the breakpoints.

    Returns
    -------
    Judgement
    """
    p = claims.load_plan(plan)
    method = exact_method()
    primary = claims.primary_endpoints(corr, seg, p, method=method, gestures=gestures)
    secondary = claims.secondary_endpoints(corr, seg, p, method=method, gestures=gestures)
    verdicts = claims.unit_verdicts(corr, seg, p, method=method, references=references)
    comp = claims.comparisons(paired, seg, synth, p, method=method)
    breaks = pd.concat([breakpoints(corr, gestures, reference=r, drops=drops) for r in references], ignore_index=True)
    curves, differences = domain_tables(corr, paired, p, method=method)
    return Judgement(primary=primary, verdicts=verdicts, comparisons=comp,
                     markdown=claims.verdicts_markdown(verdicts), breakpoints=breaks, secondary=secondary,
                     differences=differences, curves=curves)


#: columns of the differences of :func:`domain_tables`
DIFFERENCE_COLUMNS = ["baseline", "measure", "rate", "planned", "n_units", "value", "low", "high"]


def domain_tables(corr: pd.DataFrame, paired: pd.DataFrame, plan: claims.Plan, *,
                  method: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Each method's r and exact minus each baseline, pooled over the domain at every rate.

    The planned comparisons (:func:`claims.comparisons`) test a few rates, corrected; the
    differences give every rate, uncorrected, so that a difference beyond the planned
    rates is seen and said (an exploratory reading: ``planned`` is False there).

    Parameters
    ----------
    corr, paired : pandas.DataFrame
        ``tables/correlations.csv`` and ``tables/paired.csv``.
    plan : Plan
    method : str
        The exact method.

    Returns
    -------
    curves : pandas.DataFrame
        ``tables/curves.csv``: the exact method's and each baseline's r pooled over the
        domain at every rate, with its 95% t interval over units
        (:data:`dppla_bench.study.claims.verdicts.CURVE_COLUMNS`; figure 3's left column).
    differences : pandas.DataFrame
        ``tables/differences.csv`` (:data:`DIFFERENCE_COLUMNS`; its right column):
        ``value`` the pooled ``r(exact) - r(baseline)``, ``low``/``high`` its 95% t
        interval over the domain's units.
    """
    if not len(paired):
        return pd.DataFrame(columns=claims.CURVE_COLUMNS), pd.DataFrame(columns=DIFFERENCE_COLUMNS)
    curves, d = claims.domain_curves(corr, paired, plan, methods=(method, *plan.baselines))
    d = d.rename(columns={"method": "baseline"})
    planned = {round(float(r), 4) for r in plan.comparison_rates}
    d = d.assign(planned=[round(float(r), 4) in planned for r in d["rate"]])
    return curves.reset_index(drop=True), d[DIFFERENCE_COLUMNS].reset_index(drop=True)


def write_summary(primary: pd.DataFrame, verdicts: pd.DataFrame, comp: pd.DataFrame, breaks: pd.DataFrame, *,
                  plan: Mapping[str, Any], secondary: pd.DataFrame | None = None,
                  sensitivity: pd.DataFrame | None = None,
                  timescale: pd.DataFrame | None = None, max_cv: float = 0.25,
                  differentiation: pd.DataFrame | None = None,
                  configured: Mapping[str, Any] | None = None, regime: pd.DataFrame | None = None,
                  differences: pd.DataFrame | None = None) -> str:
    """``results/summary.md`` from the judged tables.

    Parameters
    ----------
    primary, verdicts, comp, breaks : pandas.DataFrame
        The tables of :func:`judge_study`.
    plan : mapping
        The config's ``plan`` block.
    secondary : pandas.DataFrame, optional
        The secondary endpoints (:func:`claims.secondary_endpoints`).
    sensitivity, timescale : pandas.DataFrame, optional
        The full study's sensitivity and time-scale tables.
    max_cv : float
        The time-scale law's criterion (:func:`dppla_bench.study.analyses.timescale.timescale_line`).
    differentiation : pandas.DataFrame, optional
        The differentiation check (:func:`dppla_bench.study.science.kinematics.choose_differentiation`).
    configured : mapping, optional
        The config's differentiation block, compared with the criterion's choice.
    regime : pandas.DataFrame, optional
        ``tables/regime.csv``: the recordings' roles, the verdicts with and without the long ones.
    differences : pandas.DataFrame, optional
        ``tables/differences.csv`` (the differences of :func:`domain_tables`): the exact method against
        the baselines at every rate, read beyond the planned rates (:func:`summary.beyond_line`).

    Returns
    -------
    str
    """
    p = claims.load_plan(plan)
    primary, verdicts, comp = (claims.read_back(t) for t in (primary, verdicts, comp))
    if sensitivity is not None:
        sensitivity = claims.read_back(sensitivity)
    if secondary is not None:
        secondary = claims.read_back(secondary)
    quoted = breaks[(breaks["reference"] == p.reference) & (breaks["method"] == exact_method())]
    extra = summary.beyond_line(differences)
    if sensitivity is not None:
        extra.append(sensitivity_line(sensitivity))
    if timescale is not None and len(timescale):
        extra.append(timescale_line(timescale, max_cv))
    if differentiation is not None and len(differentiation) and configured is not None:
        extra.append(differentiation_line(differentiation, configured))
    return summary.summary_markdown(primary, verdicts, comp, p, quoted, extra=extra, secondary=secondary,
                                    regime=regime)
