"""Verdicts of the paper's claims on tables with a known answer, as the plan reads them."""

import dataclasses

import numpy as np
import pandas as pd
import pytest

from conftest import PLAN
from dppla_bench.errors import InputError
from dppla_bench.study.claims import (
    comparisons, domain_curves, load_plan, primary_endpoints, secondary_endpoints, tallies, unit_verdicts,
    verdicts_markdown,
)

RATES = np.round(np.arange(0.50, 0.951, 0.05), 2)
P = load_plan(PLAN)


def _rows(gesture, measure, r, *, half=0.01, method="dppla", reference="estimated", name=None, seed=0,
          family=None, source="recorded", n_used=500, ref_sd=1.0):
    r = np.broadcast_to(np.asarray(r, float), RATES.shape)
    M = np.round((1 - RATES) * 2000).astype(int)
    return pd.DataFrame({"gesture": gesture, "family": family or gesture, "seed": seed, "source": source,
                         "name": name or gesture, "method": method, "rate": RATES, "n_targets": M,
                         "measure": measure, "reference": reference, "pearson": r, "spearman": r,
                         "ci_low": r - half, "ci_high": r + half, "n_used": n_used, "n_excluded": 0,
                         "ref_sd": ref_sd})


def _verdict(v, unit, claim, reference="estimated"):
    return v[(v["unit"] == unit) & (v["claim"] == claim) & (v["reference"] == reference)].iloc[0]


def test_the_readings_give_three_levels_and_n_a():
    acc = P.claims["acceleration"]  # at least 0.85, exceeded from 0.95
    assert acc.verdict(0.86, 0.9) == "reproduced" and acc.verdict(0.96, 0.99) == "exceeded"
    assert acc.verdict(0.80, 0.9) == "inconclusive" and acc.verdict(np.nan, 0.9) == "n/a"
    assert acc.verdict(0.70, 0.84) == "contradicted"
    vel = P.claims["velocity"]  # level 1: r cannot exceed it
    assert vel.verdict(0.99, 1.0) == "reproduced"
    band = dataclasses.replace(acc, reading="band")
    assert band.verdict(0.86, 0.94) == "reproduced" and band.verdict(0.86, 0.97) == "inconclusive"
    assert band.verdict(0.96, 0.99) == "exceeded"
    assert "r >= 0.85 at every rate 0.50-0.70" == acc.describe()


def test_a_unit_reproduces_only_when_every_rate_does():
    good = _rows("rec_a", "acceleration", 0.9, name="tennis_serve")
    r = np.full(10, 0.9)
    r[3] = 0.80  # rate 0.65, inside the claim's 0.50-0.70
    bad = _rows("rec_b", "acceleration", r, name="basket_sprint")
    high = _rows("rec_c", "acceleration", 0.99, name="wave_bye")
    v = unit_verdicts(pd.concat([good, bad, high]), None, P, method="dppla", references=("estimated",))
    assert _verdict(v, "rec_a", "acceleration")["verdict"] == "reproduced"
    row = _verdict(v, "rec_b", "acceleration")
    assert row["verdict"] == "contradicted" and row["at"] == 0.65  # [0.79, 0.81] wholly below 0.85
    assert row["holds_at"] == "0.50-0.60, 0.70-0.95"  # over the whole grid, beyond the claim's rates
    assert _verdict(v, "rec_c", "acceleration")["verdict"] == "exceeded"
    assert set(v["scope"]) == {"domain"} and tallies(v)["acceleration"] == {
        "reproduced": 1, "exceeded": 1, "inconclusive": 0, "contradicted": 1, "n/a": 0}


def test_too_few_pairs_or_a_degenerate_truth_is_n_a_and_controls_stay_apart():
    few = _rows("rec", "velocity", 0.99, name="tennis_serve", n_used=P.min_pairs - 1)
    flat = _rows("cs_s1-0.5mm", "acceleration", 0.5, family="reach_cs-0.5mm", name="reach_cs",
                 source="synthetic", ref_sd=0.0)
    v = unit_verdicts(pd.concat([few, flat]), None, P, method="dppla", references=("estimated",))
    assert _verdict(v, "rec", "velocity")["verdict"] == "n/a"
    row = _verdict(v, "reach_cs-0.5mm", "acceleration")
    assert row["verdict"] == "n/a" and row["scope"] == "control"
    assert "acceleration" not in tallies(v, "domain")


def test_a_family_is_one_unit_with_a_t_interval_over_its_seeds():
    seeds = [_rows(f"reach_s{s}-0.5mm", "curvature", 0.86 + 0.01 * s, family="reach-0.5mm", name="reach",
                   seed=s, source="synthetic", half=0.2) for s in range(1, 6)]
    v = unit_verdicts(pd.concat(seeds), None, P, method="dppla", references=("estimated",))
    row = _verdict(v, "reach-0.5mm", "curvature")
    assert row["n_seeds"] == 5 and row["low"] > 0.85  # the seeds agree: wide bootstrap intervals do not matter
    assert row["verdict"] == "reproduced"


def test_primary_endpoints_pool_the_domain_and_are_corrected():
    corr = pd.concat([_rows(f"rec{k}", m, r + 0.002 * k, name=n)
                      for k, n in enumerate(P.recordings[:4])
                      for m, r in (("velocity", 0.99), ("acceleration", 0.70), ("curvature", 0.90))]
                     + [_rows("other", "velocity", 0.1, name="not_in_domain")])
    prim = primary_endpoints(corr, None, P, method="dppla").set_index("claim")
    assert prim.loc["velocity", "verdict"] == "reproduced" and prim.loc["velocity", "n_units"] == 4
    assert prim.loc["acceleration", "verdict"] == "contradicted"  # 0.70 wholly below 0.85
    assert prim.loc["curvature", "verdict"] in ("reproduced", "exceeded")
    assert prim.loc["segmentation", "verdict"] == "n/a"  # no segmentation table
    assert (prim["p_adjusted"].dropna() >= prim["p"].dropna()).all()  # Holm never lowers a p value
    ok = prim["corrected_low"].notna()
    assert (prim.loc[ok, "corrected_low"] <= prim.loc[ok, "low"] + 1e-12).all()  # wider than the plain 95%
    assert "not_in_domain" not in prim.loc["velocity", "units"]


def _paired(names, diffs, *, jitter=0.001, rates=RATES, measure="curvature"):
    """A paired table: one synthetic unit per name (its own family), ``{baseline: diff}`` each."""
    rows = []
    for k, n in enumerate(names):
        for base, d in diffs.items():
            rows.append(pd.DataFrame({"gesture": f"{n}_s1", "family": f"{n}-u{k}", "seed": 1, "source": "synthetic",
                                      "name": n, "method": "dppla", "baseline": base, "rate": rates,
                                      "measure": measure, "reference": "estimated",
                                      "diff": d + jitter * (k + 1) * (-1) ** k, "diff_low": np.nan,
                                      "diff_high": np.nan}))
    return pd.concat(rows, ignore_index=True)


#: a plan whose domain has five families and whose controls two
P5 = dataclasses.replace(P, families=tuple(f"fam{k}" for k in range(5)), controls=("ctl0", "ctl1", "ctl2"),
                         recordings=())
DIFFS = {"uniform": 0.05, "douglas_peucker": -0.04, "curvature_extrema": 0.0}


def _holm(p):
    """Holm's adjusted p values, by brute force: max over the ranks before of (m - i) p_(i), capped at 1."""
    p = np.asarray(p, float)
    order = np.argsort(p)
    m, out, run = len(p), np.empty(len(p)), 0.0
    for i, j in enumerate(order):
        run = max(run, (m - i) * p[j])
        out[j] = min(run, 1.0)
    return out


def test_comparisons_are_paired_and_signed_for_the_exact_method():
    comp = comparisons(_paired(P5.families, DIFFS), None, None, P5, method="dppla")
    comp = comp[(comp["statistic"] == "curvature") & (comp["domain"] == "domain")]
    per = comp[comp["test_family"] == "claims' rates"].set_index("baseline")
    assert per.loc["uniform", "outcome"] == "better" and per.loc["douglas_peucker", "outcome"] == "worse"
    assert per.loc["curvature_extrema", "outcome"] == "no difference"
    assert per.loc["douglas_peucker", "advantage"] == pytest.approx(-0.04, abs=0.01)
    assert per.loc["uniform", "rates"] == "0.50-0.80" and set(comp["paired_on"]) == {"windows"}


def test_comparisons_have_a_row_per_statistic_baseline_and_configured_rate():
    assert P5.comparison_rates == (0.80, 0.90, 0.95)
    comp = comparisons(_paired(P5.families, DIFFS), None, None, P5, method="dppla")
    dom = comp[comp["domain"] == "domain"]
    measures = {"velocity", "acceleration", "curvature", "curvature_given_speed"}
    for rate in P5.comparison_rates:
        at = dom[dom["test_family"] == f"rate {rate:.2f}"]
        assert set(at["rates"]) == {f"{rate:.2f}"}
        assert {(s, b) for s, b in zip(at["statistic"], at["baseline"])} == {
            (s, b) for s in measures for b in P5.baselines}  # every row, tested or not
        cur = at[at["statistic"] == "curvature"].set_index("baseline")
        assert cur.loc["uniform", "n_units"] == 5 and cur.loc["uniform", "outcome"] == "better"
        assert at.loc[at["statistic"] == "velocity", "outcome"].eq("n/a").all()  # no units: kept, untested
    # Holm within each rate: the family of rate 0.90 is corrected on its own p values
    at = dom[(dom["test_family"] == "rate 0.90") & dom["p"].notna()]
    assert at["p_adjusted"].to_numpy() == pytest.approx(_holm(at["p"]))
    # a rate the data lack keeps its rows (n/a)
    P7 = dataclasses.replace(P5, comparison_rates=(0.80, 0.97))
    comp = comparisons(_paired(P5.families, DIFFS), None, None, P7, method="dppla")
    assert (comp.loc[comp["test_family"] == "rate 0.97", "outcome"] == "n/a").all()
    assert len(comp[comp["test_family"] == "rate 0.97"]) == 4 * len(P5.baselines)


def test_the_controls_are_a_family_of_their_own():
    dom = _paired(P5.families, DIFFS)
    ctl = _paired(P5.controls, {"uniform": 0.2, "douglas_peucker": 0.001, "curvature_extrema": -0.002},
                  jitter=0.004)
    comp = comparisons(pd.concat([dom, ctl], ignore_index=True), None, None, P5, method="dppla")
    assert set(comp["domain"]) == {"domain", "controls"}
    c = comp[comp["domain"] == "controls"]
    assert set(c["test_family"]) == {"rate 0.80", "rate 0.90", "rate 0.95", "claims' rates"}
    assert (c.loc[c["statistic"] == "curvature", "n_units"] == 3).all()
    for (domain, family), g in comp.groupby(["domain", "test_family"]):
        t = g[g["p"].notna()]
        # the brute-force Holm over this family's own p values only (never the domain's)
        assert t["p_adjusted"].to_numpy() == pytest.approx(_holm(t["p"])), (domain, family)
    # against Holm over the domain's and the controls' p together, the controls' would differ
    both = comp[(comp["test_family"] == "rate 0.90") & comp["p"].notna()]
    joint = pd.Series(_holm(both["p"]), index=both.index)
    mine = both[both["domain"] == "controls"]
    assert not np.allclose(mine["p_adjusted"], joint[mine.index])
    # the controls' rows do not change the domain's
    alone = comparisons(dom, None, None, P5, method="dppla")
    assert comp[comp["domain"] == "domain"]["p_adjusted"].to_numpy() == pytest.approx(
        alone["p_adjusted"].to_numpy(), nan_ok=True)


def test_the_applications_are_paired_by_gesture_at_their_rate():
    rows = []
    for k, n in enumerate(P5.families):
        for m, kappa in (("dppla", 0.8), ("uniform", 0.5), ("douglas_peucker", 0.79), ("curvature_extrema", 0.9)):
            rows.append({"gesture": f"{n}_s1", "family": f"{n}-u{k}", "seed": 1, "source": "synthetic", "name": n,
                         "method": m, "rate": 0.80, "kappa_w": kappa + 0.01 * k * (-1) ** k})
    seg = pd.DataFrame(rows)
    P1 = dataclasses.replace(P5, segmentation=("kappa_w",), not_compared={})  # every pair tested
    comp = comparisons(_paired(P5.families, DIFFS), seg, None, P1, method="dppla")
    k = comp[comp["statistic"] == "kappa_w"].set_index("baseline")
    assert set(k["paired_on"]) == {"gestures"} and set(k["test_family"]) == {"rate 0.80"}
    assert k.loc["uniform", "outcome"] == "better" and k.loc["curvature_extrema", "outcome"] == "worse"
    fam = comp[(comp["domain"] == "domain") & (comp["test_family"] == "rate 0.80") & comp["p"].notna()]
    assert fam["p_adjusted"].to_numpy() == pytest.approx(_holm(fam["p"]))  # with the correlations at 0.80


def test_markdown_and_curves():
    corr = pd.concat([_rows("rec", "velocity", 0.99, name=P.recordings[0]),
                      _rows("rec", "velocity", 0.9, name=P.recordings[0], method="uniform")])
    v = unit_verdicts(corr, None, P, method="dppla", references=("estimated",))
    md = verdicts_markdown(v)
    assert "## velocity: r >= 0.95 at every rate 0.50-0.95" in md and "**reproduced**" in md
    paired = pd.DataFrame(columns=["gesture", "baseline", "rate", "measure", "reference", "diff"])
    curves, diffs = domain_curves(corr, paired, P, methods=("dppla", "uniform"))
    v95 = curves[(curves["method"] == "uniform") & (curves["rate"] == 0.95) & (curves["measure"] == "velocity")]
    assert v95["value"].iloc[0] == pytest.approx(0.9) and diffs.empty


def test_a_bad_plan_is_refused():
    bad = {**PLAN, "claims": {**PLAN["claims"], "velocity": {**PLAN["claims"]["velocity"], "reading": "about"}}}
    with pytest.raises(InputError, match="reading"):
        load_plan(bad)


def _shape_study():
    """Four recordings: velocity 0.99 up to 0.90 and around its threshold 0.95 at 0.95; acceleration
    0.99 up to 0.90 and 0.80 at 0.95 (the fall beyond the claim's 0.70-0.80)."""
    rows = []
    for k, n in enumerate(P.recordings[:4]):
        v = np.where(RATES <= 0.90, 0.99, (0.92, 0.975, 0.93, 0.97)[k])
        a = np.where(RATES <= 0.90, 0.99 - 0.002 * k, 0.80 + 0.005 * k)
        rows += [_rows(f"rec{k}", "velocity", v, name=n), _rows(f"rec{k}", "acceleration", a, name=n)]
    gestures = pd.DataFrame({"gesture": [f"rec{k}" for k in range(4)], "n_samples": 2001})
    return pd.concat(rows), gestures


def test_an_interval_containing_the_threshold_is_inconclusive_and_one_below_it_contradicted():
    corr, gestures = _shape_study()
    prim = primary_endpoints(corr, None, P, method="dppla", gestures=gestures).set_index("claim")
    vel = prim.loc["velocity"]
    assert vel["corrected_low"] < 0.95 < vel["corrected_high"] and vel["verdict"] == "inconclusive"
    assert vel["at"] == 0.95 and vel["holds_at"] == "0.50-0.90"  # where the corrected bound clears 0.95
    assert vel["gap_samples"] == pytest.approx(2000 / 99)  # 100 targets of 2001 samples at 0.95
    drop = prim.loc["acceleration_drop"]
    assert drop["corrected_high"] < 0.10 and drop["verdict"] == "contradicted"
    assert drop["holds_at"] == "0.90"  # the drop clears 0.10 only from 0.90 to 0.95
    # the shape: the fall comes at 0.95, from a plateau of about 0.99
    assert drop["fall_at"] == 0.95 and drop["plateau"] == pytest.approx(0.987, abs=0.002)
    assert drop["fall_low"] > 0.10 and drop["fall_drop"] == pytest.approx(0.1795, abs=0.003)
    assert prim.loc["acceleration", "verdict"] == "exceeded" and np.isnan(prim.loc["velocity", "fall_at"])


def test_the_verdict_follows_the_corrected_interval_at_every_level():
    c = P.claims["curvature"]  # threshold 0.80, exceeded from 0.90
    rng = np.random.default_rng(3)
    for _ in range(300):
        lo, hi = np.sort(rng.uniform(0.6, 1.0, 2))
        v = c.verdict(lo, hi)
        want = ("contradicted" if hi < 0.80 else "inconclusive" if lo < 0.80 else
                "exceeded" if lo >= 0.90 else "reproduced")
        assert v == want
    assert c.combine(["reproduced", "exceeded"]) == "reproduced"
    assert c.combine(["exceeded", "inconclusive", "contradicted"]) == "contradicted"
    assert c.combine(["reproduced", "inconclusive"]) == "inconclusive" and c.combine([]) == "n/a"


def test_a_length_check_is_not_a_unit_of_the_domain_and_the_secondary_tables_subset_it():
    fams = []
    for fam, name, base in (("reach-0.5mm", "reach", 0.97), ("reach_10k-0.5mm", "reach_10k", 0.99),
                            ("draw_varied-0.5mm", "draw_varied", 0.96)):
        fams += [_rows(f"{name}_s{s}-0.5mm", "velocity", base + 0.002 * s, family=fam, name=name, seed=s,
                       source="synthetic") for s in (1, 2)]
    recs = [_rows(f"rec{k}", "velocity", 0.98 + 0.003 * k, name=n) for k, n in enumerate(P.recordings[:2])]
    corr = pd.concat(fams + recs)
    assert P.scope("reach_10k", "synthetic") == "length" and P.lengths["reach_10k"] == "reach"
    v = unit_verdicts(corr, None, P, method="dppla", references=("estimated",))
    assert _verdict(v, "reach_10k-0.5mm", "velocity")["scope"] == "length"
    prim = primary_endpoints(corr, None, P, method="dppla").set_index("claim")
    assert prim.loc["velocity", "n_units"] == 4 and "reach_10k" not in prim.loc["velocity", "units"]
    sec = secondary_endpoints(corr, None, P, method="dppla")
    vel = sec[sec["claim"] == "velocity"].set_index("subset")
    assert vel.loc["recordings", "n_units"] == 2 and vel.loc["synthetic", "n_units"] == 2
    assert vel.loc["without rec0", "n_units"] == 3 and "rec0" not in vel.loc["without rec0", "units"]
    swapped = vel.loc["reach_10k for reach", "units"]
    assert "reach_10k-0.5mm" in swapped and "reach-0.5mm" not in swapped
    with pytest.raises(InputError, match="lengths"):
        load_plan({**PLAN, "domain": {**PLAN["domain"], "lengths": {"reach_10k": "no_such_family"}}})


def test_a_pair_the_plan_does_not_compare_leaves_the_table_and_its_family():
    """kappa_w against uniform keys is no test of the method (the shipped plan says so): its
    row is gone, and the rest of its family is Holm-corrected without it."""
    assert P.not_compared == {"kappa_w": ("uniform",)}  # the shipped plan's amendment
    rows = []
    for k, n in enumerate(P5.families):
        for m, kappa in (("dppla", 0.3), ("uniform", -0.5), ("douglas_peucker", 0.2), ("curvature_extrema", 0.25)):
            rows.append({"gesture": f"{n}_s1", "family": f"{n}-u{k}", "seed": 1, "source": "synthetic", "name": n,
                         "method": m, "rate": 0.80, "kappa_w": kappa + 0.01 * k * (-1) ** k})
    seg = pd.DataFrame(rows)
    plan = dataclasses.replace(P5, segmentation=("kappa_w",), synthesis=())
    every = comparisons(_paired(P5.families, DIFFS), seg, None, dataclasses.replace(plan, not_compared={}),
                        method="dppla")
    fewer = comparisons(_paired(P5.families, DIFFS), seg, None, plan, method="dppla")
    key = ["domain", "test_family", "statistic", "baseline"]
    gone = set(map(tuple, every[key].to_numpy())) - set(map(tuple, fewer[key].to_numpy()))
    assert gone == {("domain", "rate 0.80", "kappa_w", "uniform")}
    fam = fewer[(fewer["domain"] == "domain") & (fewer["test_family"] == "rate 0.80") & fewer["p"].notna()]
    assert fam["p_adjusted"].to_numpy() == pytest.approx(_holm(fam["p"]))  # corrected without it
    k = fewer[fewer["statistic"] == "kappa_w"].set_index("baseline")
    assert set(k.index) == {"douglas_peucker", "curvature_extrema"}


def test_not_compared_names_a_statistic_and_baselines_of_the_plan():
    app = PLAN["applications"]
    with pytest.raises(InputError, match="not_compared.kappa: not an application statistic"):
        load_plan({**PLAN, "applications": {**app, "not_compared": {"kappa": ["uniform"]}}})
    with pytest.raises(InputError, match="spline not among plan.baselines"):
        load_plan({**PLAN, "applications": {**app, "not_compared": {"kappa_w": ["spline"]}}})
