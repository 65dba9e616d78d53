"""``results/summary.md`` from the tables and the analysis plan.

It opens with one sentence per claim (the answer, the number, its interval, its
domain, the rates where it holds and, for a drop, where the fall happens), then
the comparisons with the baselines (where a baseline wins, by how much), the
tallies per unit, the length checks beside their siblings, the secondary endpoints
(recordings only, synthetic only, leave one unit out), the units outside the
domain, and the plan as it was stated. Every number is read from the tables, so the README (which quotes
the headline between :data:`HEADLINE`'s markers) cannot drift from the results.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..claims import VERDICTS, Plan, tallies

#: the markers around the headline (the README quotes it)
HEADLINE = ("<!-- headline:begin -->", "<!-- headline:end -->")

_NAMES = {"velocity": "Velocity", "acceleration": "Acceleration", "acceleration_drop": "The fall of acceleration",
          "curvature": "Curvature", "segmentation": "Segmentation"}
_STATS = {"velocity": "velocity r", "acceleration": "acceleration r", "curvature": "curvature r",
          "curvature_given_speed": "partial curvature r (given speed)", "kappa_w": "weighted kappa of the codings",
          "f1_target": "boundary F1", "joint_rmse_deg": "joint-angle RMSE (deg)",
          "joint_rmse_deg_aligned": "joint-angle RMSE without the IK's configuration switches (deg)",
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


def _beside(primary: pd.Series) -> str:
    """The rates where the claim holds, the gap between targets at the worst rate, the fall."""
    out = []
    holds = primary.get("holds_at")
    if isinstance(holds, str) and holds:
        out.append(f"holds at rates {holds}" if holds != "none" else "holds at no rate")
    gap = primary.get("gap_samples", np.nan)
    if gap is not None and np.isfinite(gap):
        out.append(f"targets every {gap:.1f} samples at the worst rate")
    fall = primary.get("fall_at", np.nan)
    if fall is not None and np.isfinite(fall):
        out.append(f"the fall comes at rate {fall:.2f}: r {_num(primary['fall_value'])} against a plateau of "
                   f"{_num(primary['plateau'])} over the rates before, a drop of {_num(primary['fall_drop'])} "
                   f"[{_num(primary['fall_low'])}, {_num(primary['fall_high'])}]")
    elif "fall_at" in primary and np.isfinite(primary.get("plateau", np.nan)):
        out.append(f"r never falls below its plateau ({_num(primary['plateau'])}) by the drop's threshold")
    return "".join(f"; {x}" for x in out)


def claim_sentence(primary: pd.Series, verdicts: pd.DataFrame) -> str:
    """One sentence of a claim: answer, number, interval, domain, where it holds.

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
            f"{_num(primary['p_adjusted'], '{:.3g}')}); {_domain(primary, verdicts)}{_beside(primary)}.")


#: how each kind of comparison is paired
_PAIRED_ON = {"windows": "paired on the same bootstrap windows", "gestures": "paired by gesture, no windows"}


def _family_groups(comp: pd.DataFrame) -> list[tuple[str, str, pd.DataFrame]]:
    """``(domain, family, rows)`` in the table's order (a table without the columns: one group)."""
    if "domain" not in comp or "test_family" not in comp:
        return [("domain", "all", comp)]
    return [(d, f, g) for (d, f), g in comp.groupby(["domain", "test_family"], sort=False)]


def comparison_lines(comp: pd.DataFrame) -> list[str]:
    """The comparisons with the baselines, per domain and family of tests, the ones a baseline wins first.

    Each family (``domain``: the domain or the controls; ``family``: a rate, or the
    claims' rates) is corrected on its own; its heading says how many tests it holds.
    The rows that cannot be tested (fewer than two units) are counted, not listed.

    Parameters
    ----------
    comp : pandas.DataFrame
        The comparison table.

    Returns
    -------
    list of str
        Markdown: a heading line per family and its bullets.
    """
    out = []
    order = {"worse": 0, "no difference": 1, "better": 2, "n/a": 3}
    for domain, family, g in _family_groups(comp):
        na = g[g["outcome"] == "n/a"]
        tested = g[g["outcome"] != "n/a"]
        where = "the controls (apart from the domain)" if domain == "controls" else "the domain"
        out.append(f"- **{where}, {family}**: {len(tested)} tests corrected together"
                   + (f"; {len(na)} not tested (fewer than two units)" if len(na) else "") + ".")
        for _, r in tested.sort_values("outcome", key=lambda c: c.map(order), kind="stable").iterrows():
            who = {"worse": f"{r['baseline']} wins", "better": "exact DPPLA wins",
                   "no difference": "no difference"}[r["outcome"]]
            on = _PAIRED_ON.get(r.get("paired_on"), "paired")
            lo, hi = _num(r["corrected_low"], "{:+.3f}"), _num(r["corrected_high"], "{:+.3f}")
            out.append(f"  - {_STATS.get(r['statistic'], r['statistic'])} against {r['baseline']} (rates "
                       f"{r['rates']}, {on}, {r['n_units']} units): **{who}**, advantage of exact DPPLA "
                       f"{_num(r['advantage'], '{:+.3f}')} [{lo}, {hi}] (corrected p "
                       f"{_num(r['p_adjusted'], '{:.3g}')}).")
    return out


def _tally_rows(verdicts: pd.DataFrame, scope: str) -> list[str]:
    rows = ["| claim | reference | " + " | ".join(VERDICTS) + " |", "|---|---|" + "---|" * len(VERDICTS)]
    for ref in dict.fromkeys(verdicts["reference"]):
        for claim, c in tallies(verdicts, scope, ref).items():
            rows.append(f"| {claim} | {ref} | " + " | ".join(str(c[k]) for k in VERDICTS) + " |")
    return rows


def _cell(r: pd.Series) -> str:
    if r["verdict"] == "n/a" or not np.isfinite(r["value"]):
        return "n/a"
    return f"{r['verdict']} {_num(r['value'])} [{_num(r['low'])}, {_num(r['high'])}]"


def length_rows(verdicts: pd.DataFrame, plan: Plan) -> list[str]:
    """Each length check beside its sibling: the verdict and value of every claim.

    Parameters
    ----------
    verdicts : pandas.DataFrame
        The per-unit verdicts.
    plan : Plan
        Its ``lengths``.

    Returns
    -------
    list of str
        A Markdown table (empty when no length check was judged).
    """
    v = verdicts[verdicts["reference"] == plan.reference]
    rows = []
    for fam, sibling in plan.lengths.items():
        a, b = v[v["name"] == fam], v[v["name"] == sibling]
        for claim in dict.fromkeys(a["claim"]):
            x, y = a[a["claim"] == claim], b[b["claim"] == claim]
            mine = _cell(y.iloc[0]) if len(y) else "\u2013"
            rows.append(f"| {claim} | {sibling} | {mine} | {fam} | {_cell(x.iloc[0])} |")
    if not rows:
        return []
    return ["| claim | family | verdict, value at the worst rate [interval] | length check | verdict, value |",
            "|---|---|---|---|---|", *rows]


def secondary_rows(secondary: pd.DataFrame) -> list[str]:
    """The secondary endpoints: a row per subset, a column per claim (verdict, units).

    Parameters
    ----------
    secondary : pandas.DataFrame
        :func:`dppla_bench.study.claims.secondary_endpoints`.

    Returns
    -------
    list of str
    """
    ids = list(dict.fromkeys(secondary["claim"]))
    rows = ["| subset | " + " | ".join(ids) + " |", "|---|" + "---|" * len(ids)]
    for subset, g in secondary.groupby("subset", sort=False):
        by = g.set_index("claim")
        cells = []
        for c in ids:
            r = by.loc[c]
            cells.append("n/a" if r["verdict"] == "n/a" else
                         f"{r['verdict']} ({int(r['n_units'])}: {_num(r['corrected_low'])})")
        rows.append(f"| {subset} | " + " | ".join(cells) + " |")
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
    lengths = "; ".join(f"{f} a length check of {s}" for f, s in plan.lengths.items())
    per_rate = ", ".join(f"{r:.2f}" for r in plan.comparison_rates) or "none"
    outside = "; ".join(f"{n} {r['role']}" for n, r in plan.roles.items() if r["role"] != "domain")
    rules = plan.flags
    out = [f"- Domain: synthetic families {', '.join(plan.families)}; recordings {', '.join(plan.recordings)} "
           f"(the sheet's role domain{'; the others: ' + outside if outside else ''}); "
           f"controls (own table) {', '.join(plan.controls)}."
           + (f" Each generator counts once: {lengths} (reported beside it, not a unit of the domain)."
              if lengths else ""),
           (f"- Flags (stated before the data, read off the sheet's rate and frames): a recording shorter than "
            f"{rules.get('min_duration_s', 10):g} s, or recorded below {rules.get('min_source_hz', 60):g} Hz "
            "(upsampled), is flagged and keeps its role; only the role excluded leaves a recording out.\n"
            if plan.roles else "") +
           f"- Reference: the {plan.reference} instantaneous measures; a correlation of fewer than "
           f"{plan.min_pairs} pairs, or against a reference whose spread is below {plan.min_reference_sd:g}, "
           "is n/a.",
           f"- Correction: {plan.correction} over the primary endpoints (family-wise alpha {plan.alpha:g}, "
           f"one-sided tests at {plan.alpha / 2:g} and its Holm steps, each claim's two-sided interval at the "
           f"matching level), and separately within each family of comparisons with "
           f"{', '.join(plan.baselines)}: per domain (the domain's units; the controls' apart, their own "
           f"families), one family per rate ({per_rate}; the correlations paired on the same bootstrap "
           f"windows, and at {plan.applications_rate:.2f} the applications, paired by gesture with no "
           "windows) and one over the claims' rates (each correlation averaged over its claim's rates).",
           "- Verdicts, read off the corrected interval at every rate of the claim: reproduced (at or above the "
           "threshold, the paper's level less its tolerance), exceeded (besides, at or above the level plus the "
           "tolerance), inconclusive (the interval contains the threshold), contradicted (wholly below it at "
           "some rate), n/a (too few pairs, a degenerate truth).",
           "- Beside each verdict: the rates of the whole grid where the corrected lower bound clears the "
           "threshold (for a drop, the rates it starts from); the median mean gap between targets, in samples, "
           "at the worst rate (below 4 samples the target curvature is quantised); for a drop, its shape: the "
           "first rate whose pooled r falls below the plateau (the median r of the rates before) by more than "
           "the drop's threshold.",
           "- Segmentation, read at the moving samples only (`segmentation.gate`; v kappa is noise at rest). What "
           "the target product measures: at a target with gaps dt before and after, V_Tg K_Tg = (2/dt) "
           "(chord/arc), the density of targets in time times the path's straightness between its neighbours, "
           "so it follows v kappa as far as DPPLA puts targets where the path turns; for evenly spaced keys it "
           "ranks against v kappa, so their kappa is negative by construction and DPPLA's kappa advantage over "
           "uniform keys is no evidence of turning (the turning rate over time, a proxy of its own, is in "
           "`tables/segmentation.csv`).",
           *([f"- Not compared (no test of the method): "
              + "; ".join(f"{_STATS.get(k, k)} against {', '.join(v)}" for k, v in plan.not_compared.items())
              + " (`plan.applications.not_compared`)."] if plan.not_compared else []),
           "- Secondary endpoints (`tables/secondary.csv`), each corrected on its own: the recordings only, "
           "the synthetic families only, the domain without each unit, each length check in place of its "
           "sibling."]
    for c in plan.claims.values():
        out.append(f"- {c.id}: \"{c.paper}\", read as {c.describe()} (reading {c.reading}, level "
                   f"{c.level:g}, tolerance {c.tolerance:g}).")
    return out


def beyond(differences: pd.DataFrame | None) -> dict | None:
    """The exact method against the baselines beyond the planned comparisons' rates.

    An exploratory reading of ``tables/differences.csv`` (every rate, uncorrected): the
    rates above the last planned one, where each pooled difference's 95% interval lies
    wholly on one side of zero. A baseline ahead is named with its difference, so that a
    finding against the method beyond the paper's grid is said beside the planned tests.

    Parameters
    ----------
    differences : pandas.DataFrame or None
        The differences of :func:`dppla_bench.study.reporting.judge.domain_tables`.

    Returns
    -------
    dict or None
        ``span`` (the rates, as text), ``n`` (the differences read), ``exact_ahead`` (how
        many clear zero for the exact method) and ``baseline_ahead`` (a phrase per
        difference wholly below zero); None where no rate lies beyond the planned ones.
    """
    if differences is None or not len(differences) or not differences["planned"].any():
        return None
    last = float(differences.loc[differences["planned"].astype(bool), "rate"].max())
    d = differences[(differences["rate"] > last + 1e-9) & (differences["n_units"] >= 2)]
    if not len(d):
        return None
    rates = sorted(d["rate"].unique())
    return {"span": f"{rates[0]:.2f}" if len(rates) == 1 else f"{rates[0]:.2f}-{rates[-1]:.2f}", "n": len(d),
            "exact_ahead": int((d["low"] > 0).sum()),
            "baseline_ahead": [f"{_STATS.get(r['measure'], r['measure'])} vs {r['baseline']} at {r['rate']:.2f} "
                               f"({r['value']:+.3f} [{r['low']:+.3f}, {r['high']:+.3f}])"
                               for _, r in d[d["high"] < 0].iterrows()]}


def beyond_line(differences: pd.DataFrame | None) -> list[str]:
    """:func:`beyond` as one bullet of the summary (none where it is None).

    Parameters
    ----------
    differences : pandas.DataFrame or None

    Returns
    -------
    list of str
    """
    b = beyond(differences)
    if b is None:
        return []
    lost = "; ".join(b["baseline_ahead"])
    return [f"- Beyond the planned comparisons' rates ({b['span']}; exploratory: exact DPPLA minus each baseline "
            f"pooled over the domain's units, 95% t interval, not corrected; `tables/differences.csv`): "
            f"exact DPPLA ahead in {b['exact_ahead']} of {b['n']}, a baseline ahead in "
            f"{len(b['baseline_ahead'])}" + (f" ({lost})" if lost else "") + "."]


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
    counts = "; ".join(f"{c} " + "/".join(str(v[k]) for k in VERDICTS) for c, v in t.items())
    ref = f", against the {primary['reference'].iloc[0]} measures" if len(primary) else ""
    lines.append(f"- Per unit of the domain{ref} ({'/'.join(VERDICTS)}): {counts}.")
    return "\n".join(lines + baselines_line(comp) + list(extra or []))


def baselines_line(comp: pd.DataFrame) -> list[str]:
    """The planned comparisons on the domain in one bullet: how many the exact method
    wins, loses (each loss named, with its advantage) and ties.

    Parameters
    ----------
    comp : pandas.DataFrame
        ``tables/comparisons.csv`` (read back: :func:`dppla_bench.study.claims.read_back`).

    Returns
    -------
    list of str
        One bullet, or none where no comparison was made on the domain.
    """
    dom = comp[comp["domain"] == "domain"] if "domain" in comp else comp
    if not len(dom):
        return []
    oc = dom["outcome"].value_counts()
    worse = dom[dom["outcome"] == "worse"]
    lost = "; ".join(f"{_STATS.get(r['statistic'], r['statistic'])} vs {r['baseline']} at {r['rates']} "
                     f"({r['advantage']:+.3f})" for _, r in worse.iterrows()) or "none"
    n_fam = len(_family_groups(dom))
    apart = "; the controls apart (below)" if len(dom) < len(comp) else ""
    return [f"- Against the baselines on the domain ({len(dom)} comparisons in {n_fam} families, "
            f"each corrected on its own): exact DPPLA better in {oc.get('better', 0)}, a baseline "
            f"better in {oc.get('worse', 0)} ({lost}), no difference in "
            f"{oc.get('no difference', 0)}, not tested in {oc.get('n/a', 0)}{apart}."]


def role_rows(plan: Plan, regime: pd.DataFrame | None = None) -> list[str]:
    """Each recording's role and why, its flags, length and source rate (a Markdown table).

    Parameters
    ----------
    plan : Plan
        Its roles (the recordings sheet's).
    regime : pandas.DataFrame, optional
        ``tables/regime.csv`` (the measured length and median stroke).

    Returns
    -------
    list of str
        Empty without recordings.
    """
    if not plan.roles:
        return []
    rec = regime[regime["kind"] == "recording"].drop_duplicates("unit").set_index("unit") if regime is not None \
        else None
    out = ["| recording | role | why | flags (plan.flags) | length (s) | source (Hz) | median stroke (s) |",
           "|---|---|---|---|---|---|---|"]
    for n, r in plan.roles.items():
        length = rec.loc[n, "length_s"] if rec is not None and n in rec.index else r.get("duration_s")
        stroke = rec.loc[n, "stroke_s"] if rec is not None and n in rec.index else None
        flags = "; ".join(r.get("flags") or []) or "none"
        out.append(f"| {n} | {r['role']} | {r.get('reason') or 'the sheet default'} | {flags} | "
                   f"{_num(length, '{:.1f}')} | {_num(r.get('rate'), '{:g}')} | {_num(stroke, '{:.2f}')} |")
    return out


def summary_markdown(primary: pd.DataFrame, verdicts: pd.DataFrame, comp: pd.DataFrame, plan: Plan,
                     breaks: pd.DataFrame | None = None, extra: list[str] | None = None,
                     secondary: pd.DataFrame | None = None, regime: pd.DataFrame | None = None) -> str:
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
    secondary : pandas.DataFrame, optional
        The secondary endpoints (:func:`secondary_rows`).
    regime : pandas.DataFrame, optional
        ``tables/regime.csv`` (:func:`dppla_bench.study.analyses.regime.regime_table`).

    Returns
    -------
    str
    """
    from ..analyses.regime import regime_lines

    extra = list(extra or []) + regime_lines(regime)
    out = ["# Summary of the study", "", "Generated from `results/tables/` (every number below comes from",
           "the tables): `primary.csv`, `comparisons.csv`, `verdicts.csv` (per unit: `results/verdicts.md`).", "",
           HEADLINE[0], headline(primary, verdicts, comp, extra), HEADLINE[1], "",
           "## Against the baselines", "", *comparison_lines(comp), "",
           "## Tallies per unit of the domain", "", *_tally_rows(verdicts, "domain"), ""]
    lengths = length_rows(verdicts, plan)
    if lengths:
        out += ["## Length checks (the same generator at another length, beside its sibling)", "", *lengths, ""]
    if secondary is not None and len(secondary):
        out += ["## Secondary endpoints (verdict, units and corrected lower bound at the worst rate)", "",
                *secondary_rows(secondary), ""]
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
    roles = role_rows(plan, regime)
    if roles:
        out += ["## The recordings: their roles (the sheet's) and why", "", *roles, ""]
    out += ["## The analysis plan (stated before the data)", "", *plan_lines(plan), ""]
    return "\n".join(out)
