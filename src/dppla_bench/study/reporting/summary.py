"""``results/summary.md`` from the tables and the analysis plan.

It opens with one sentence per claim (the answer, the number, its interval and
its domain), then the comparisons with the baselines (where a baseline wins, by
how much), the tallies per unit, the units outside the domain, and the plan as it
was stated. Every number is read from the tables, so the README (which quotes
the headline between :data:`HEADLINE`'s markers) cannot drift from the results.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..claims import Plan, tallies

#: the markers around the headline (the README quotes it)
HEADLINE = ("<!-- headline:begin -->", "<!-- headline:end -->")

_NAMES = {"velocity": "Velocity", "acceleration": "Acceleration", "acceleration_drop": "The fall of acceleration",
          "curvature": "Curvature", "segmentation": "Segmentation"}
_STATS = {"velocity": "velocity r", "acceleration": "acceleration r", "curvature": "curvature r",
          "curvature_given_speed": "partial curvature r (given speed)", "kappa_w": "weighted kappa of the codings",
          "f1_target": "boundary F1", "joint_rmse_deg": "joint-angle RMSE (deg)",
          "endpoint_rmse_targets": "end-point RMSE of the target-driven IK (m)"}


#: how each correction is named in the text
_CORRECTED = {"holm": "Holm-corrected", "bh": "Benjamini-Hochberg level", "none": "uncorrected"}


def _num(x: float, fmt: str = "{:.3f}") -> str:
    return "n/a" if x is None or not np.isfinite(x) else fmt.format(x)


def _domain(primary: pd.Series, verdicts: pd.DataFrame) -> str:
    names = [u for u in str(primary["units"]).split(", ") if u]
    v = verdicts.drop_duplicates("unit").set_index("unit")
    fam = sum(1 for u in names if u in v.index and v.loc[u, "source"] == "synthetic")
    return (f"{primary['n_units']} units of 3-D end-points ({fam} synthetic families, "
            f"{len(names) - fam} recordings)")


def claim_sentence(primary: pd.Series, verdicts: pd.DataFrame) -> str:
    """One sentence of a claim: answer, number, interval and domain.

    Parameters
    ----------
    primary : pandas.Series
        A row of the primary-endpoint table.
    verdicts : pandas.DataFrame
        The per-unit verdicts (for the domain's make-up).

    Returns
    -------
    str
    """
    name = _NAMES.get(primary["claim"], primary["claim"])
    if primary["verdict"] == "n/a":
        return f"- **{name}** (the paper: {primary['paper']}): **n/a**, no unit of the domain has it."
    at = "" if not np.isfinite(primary["at"]) else f" at rate {primary['at']:.2f} (the worst)"
    return (f"- **{name}** (the paper: {primary['paper']}; read as {primary['reading']}): "
            f"**{primary['verdict']}**: pooled {_num(primary['value'])}{at}, 95% interval "
            f"[{_num(primary['low'])}, {_num(primary['high'])}], {_CORRECTED[primary['correction']]} "
            f"[{_num(primary['corrected_low'])}, {_num(primary['corrected_high'])}] (corrected p "
            f"{_num(primary['p_adjusted'], '{:.3g}')}); {_domain(primary, verdicts)}.")


def comparison_lines(comp: pd.DataFrame) -> list[str]:
    """The comparisons with the baselines, the ones a baseline wins first.

    Parameters
    ----------
    comp : pandas.DataFrame
        The comparison table.

    Returns
    -------
    list of str
        Markdown bullets.
    """
    out = []
    order = {"worse": 0, "no difference": 1, "better": 2, "n/a": 3}
    for _, r in comp.sort_values("outcome", key=lambda c: c.map(order), kind="stable").iterrows():
        who = {"worse": f"{r['baseline']} wins", "better": "exact DPPLA wins",
               "no difference": "no difference", "n/a": "n/a"}[r["outcome"]]
        out.append(f"- {_STATS.get(r['statistic'], r['statistic'])} against {r['baseline']} (rates {r['rates']}, "
                   f"{r['n_units']} units): **{who}**, advantage of exact DPPLA {_num(r['advantage'], '{:+.3f}')} "
                   f"[{_num(r['corrected_low'], '{:+.3f}')}, {_num(r['corrected_high'], '{:+.3f}')}] "
                   f"(corrected p {_num(r['p_adjusted'], '{:.3g}')}).")
    return out


def _tally_rows(verdicts: pd.DataFrame, scope: str) -> list[str]:
    rows = ["| claim | reference | reproduced | exceeded | not reproduced | n/a |", "|---|---|---|---|---|---|"]
    for ref in dict.fromkeys(verdicts["reference"]):
        for claim, c in tallies(verdicts, scope, ref).items():
            rows.append(f"| {claim} | {ref} | {c['reproduced']} | {c['exceeded']} | {c['not reproduced']} "
                        f"| {c['n/a']} |")
    return rows


def plan_lines(plan: Plan) -> list[str]:
    """The plan as it was stated before the data.

    Parameters
    ----------
    plan : Plan

    Returns
    -------
    list of str
    """
    out = [f"- Domain: synthetic families {', '.join(plan.families)}; recordings {', '.join(plan.recordings)}; "
           f"controls (own table) {', '.join(plan.controls)}.",
           f"- Reference: the {plan.reference} instantaneous measures; a correlation of fewer than "
           f"{plan.min_pairs} pairs, or against a reference whose spread is below {plan.min_reference_sd:g}, "
           "is n/a.",
           f"- Correction: {plan.correction} over the primary endpoints (family-wise alpha {plan.alpha:g}, "
           f"one-sided tests at {plan.alpha / 2:g}), and separately over the comparisons with "
           f"{', '.join(plan.baselines)}; the applications at rate {plan.applications_rate:.2f}."]
    for c in plan.claims.values():
        out.append(f"- {c.id}: \"{c.paper}\", read as {c.describe()} (reading {c.reading}, level "
                   f"{c.level:g}, tolerance {c.tolerance:g}).")
    return out


def headline(primary: pd.DataFrame, verdicts: pd.DataFrame, comp: pd.DataFrame,
             extra: list[str] | None = None) -> str:
    """The headline (Markdown): a sentence per claim, then the tallies and the comparisons' count.

    Parameters
    ----------
    primary, verdicts, comp : pandas.DataFrame
        The primary endpoints, the per-unit verdicts and the comparisons.
    extra : list of str, optional
        More bullets (the sensitivity, the time-scale law).

    Returns
    -------
    str
    """
    lines = [claim_sentence(r, verdicts) for _, r in primary.iterrows()]
    t = tallies(verdicts, "domain", primary["reference"].iloc[0] if len(primary) else None)
    counts = "; ".join(f"{c} {v['reproduced']}/{v['exceeded']}/{v['not reproduced']}/{v['n/a']}"
                       for c, v in t.items())
    lines.append(f"- Per unit of the domain (reproduced/exceeded/not reproduced/n/a): {counts}.")
    if len(comp):
        oc = comp["outcome"].value_counts()
        worse = comp[comp["outcome"] == "worse"]
        lost = "; ".join(f"{_STATS.get(r['statistic'], r['statistic'])} vs {r['baseline']} "
                         f"({r['advantage']:+.3f})" for _, r in worse.iterrows()) or "none"
        lines.append(f"- Against the baselines ({len(comp)} comparisons): exact DPPLA better in "
                     f"{oc.get('better', 0)}, a baseline better in {oc.get('worse', 0)} ({lost}), no difference "
                     f"in {oc.get('no difference', 0)}.")
    return "\n".join(lines + list(extra or []))


def summary_markdown(primary: pd.DataFrame, verdicts: pd.DataFrame, comp: pd.DataFrame, plan: Plan,
                     breaks: pd.DataFrame | None = None, extra: list[str] | None = None) -> str:
    """The content of ``results/summary.md``.

    Parameters
    ----------
    primary, verdicts, comp : pandas.DataFrame
        The primary endpoints, per-unit verdicts and comparisons.
    plan : Plan
        Printed at the end as it was stated.
    breaks : pandas.DataFrame, optional
        The acceleration breakpoints (exact method, primary reference).
    extra : list of str, optional
        More headline bullets (as in :func:`headline`).

    Returns
    -------
    str
    """
    out = ["# Summary of the study", "", "Generated from `results/tables/` (every number below comes from",
           "the tables): `primary.csv`, `comparisons.csv`, `verdicts.csv` (per unit: `results/verdicts.md`).", "",
           HEADLINE[0], headline(primary, verdicts, comp, extra), HEADLINE[1], "",
           "## Against the baselines", "", *comparison_lines(comp), "",
           "## Tallies per unit of the domain", "", *_tally_rows(verdicts, "domain"), ""]
    for scope, title in (("control", "Controls"), ("other", "Other dimensions and units outside the domain")):
        if (verdicts["scope"] == scope).any():
            out += [f"## {title} (never in the paper's tallies)", "", *_tally_rows(verdicts, scope), ""]
    if breaks is not None and len(breaks):
        b = breaks
        never = int(b["rate_below"].isna().sum())
        out += ["## Acceleration breakpoints", "",
                f"r first below 0.8 at rates {_num(b['rate_below'].min(), '{:.2f}')} to "
                f"{_num(b['rate_below'].max(), '{:.2f}')} ({never} of {len(b)} gestures never); mean target gap "
                f"over stroke duration there {_num(b['gap_over_stroke_below'].min(), '{:.2f}')} to "
                f"{_num(b['gap_over_stroke_below'].max(), '{:.2f}')}.", ""]
    out += ["## The analysis plan (stated before the data)", "", *plan_lines(plan), ""]
    return "\n".join(out)
