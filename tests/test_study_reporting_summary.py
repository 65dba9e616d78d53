"""The summary comes from the tables; the README's measured block from the summary."""

import numpy as np
import pandas as pd
import pytest

from conftest import PLAN

from dppla_bench.study.reporting.judge import judge_study, write_summary
from dppla_bench.study.reporting.readme import check_readme, measured_section, update_readme
from dppla_bench.study.reporting.summary import HEADLINE

RATES = np.round(np.arange(0.50, 0.951, 0.05), 2)


def _tables():
    rng = np.random.default_rng(3)
    rows, seg = [], []
    for gid, fam, seed, refs in [(f"reach-s{s}", "reach", s, ("estimated", "exact")) for s in range(5)] + \
            [("salsa", "salsa", 0, ("estimated",))]:
        for m in ("dppla", "uniform"):
            for ref in refs:
                for measure, base in (("velocity", 0.97), ("acceleration", 0.93), ("curvature", 0.83),
                                      ("curvature_given_speed", 0.3)):
                    r = base - 0.2 * (RATES - 0.5) + rng.normal(0, 0.01, len(RATES))
                    r -= 0.1 if m == "uniform" else 0
                    for k, rate in enumerate(RATES):
                        rows.append({"gesture": gid, "method": m, "rate": rate,
                                     "n_targets": int((1 - rate) * 1000), "measure": measure,
                                     "reference": ref, "pearson": r[k], "spearman": r[k] - 0.01,
                                     "ci_low": r[k] - 0.02, "ci_high": r[k] + 0.02, "n_used": 100,
                                     "n_excluded": 0, "family": fam, "seed": seed})
            for rate in RATES:
                seg.append({"gesture": gid, "method": m, "rate": rate, "n_targets": 100, "share_same": 0.3,
                            "kappa_w": 0.2 + 0.1 * rate, "spearman": 0.4, "n_used": 98, "f1_target": 0.1,
                            "f1_instantaneous": 0.74, "f1_velocity": 0.7, "n_boundaries": 30,
                            "family": fam, "seed": seed})
    return pd.DataFrame(rows), pd.DataFrame(seg)


def _judged():
    corr, seg = _tables()
    corr = corr.assign(source=np.where(corr["family"] == "reach", "synthetic", "recorded"),
                       name=corr["family"].replace({"salsa": "salsa_09"}), ref_sd=1.0)
    seg = seg.assign(source=np.where(seg["family"] == "reach", "synthetic", "recorded"),
                     name=seg["family"].replace({"salsa": "salsa_09"}))
    paired = corr[corr["method"] == "dppla"].merge(
        corr[corr["method"] == "uniform"][["gesture", "rate", "measure", "reference", "pearson"]],
        on=["gesture", "rate", "measure", "reference"], suffixes=("", "_b"))
    paired = paired.assign(baseline="uniform", diff=paired["pearson"] - paired["pearson_b"], diff_low=np.nan,
                           diff_high=np.nan)
    j = judge_study(corr, paired, seg, None, pd.DataFrame(columns=["gesture", "n_samples", "fs", "stroke_s"]),
                    plan=PLAN)
    return j, write_summary(j.primary, j.verdicts, j.comparisons, j.breakpoints, plan=PLAN, secondary=j.secondary)


def test_summary_opens_with_one_sentence_per_claim_read_from_the_tables():
    j, md = _judged()
    head = md.split(HEADLINE[0])[1].split(HEADLINE[1])[0]
    for _, r in j.primary.iterrows():
        line = next(ln for ln in head.splitlines() if ln.startswith("- **") and r["paper"] in ln)
        assert f"**{r['verdict']}**" in line
        if r["verdict"] != "n/a":
            assert f"pooled {r['value']:.3f}" in line and f"[{r['corrected_low']:.3f}, {r['corrected_high']:.3f}]" in line
    vel = j.primary.set_index("claim").loc["velocity"]
    assert vel["n_units"] == 2 and "2 units of 3-D end-points (1 synthetic families, 1 recordings)" in head
    assert "velocity r against uniform" in md and "## The analysis plan (stated before the data)" in md
    t = j.verdicts[(j.verdicts["claim"] == "velocity") & (j.verdicts["reference"] == "estimated")]
    c = t["verdict"].value_counts()
    assert f"| velocity | estimated | {c.get('reproduced', 0)} | {c.get('exceeded', 0)} |" in md


def test_summary_gives_the_new_levels_where_each_claim_holds_and_the_secondary_endpoints():
    j, md = _judged()
    head = md.split(HEADLINE[0])[1].split(HEADLINE[1])[0]
    assert "not reproduced" not in md
    assert "(reproduced/exceeded/inconclusive/contradicted/n/a)" in head
    for _, r in j.primary.iterrows():
        if r["verdict"] != "n/a":
            line = next(ln for ln in head.splitlines() if ln.startswith("- **") and r["paper"] in ln)
            assert (f"holds at rates {r['holds_at']}" if r["holds_at"] != "none" else "holds at no rate") in line
    drop = j.primary.set_index("claim").loc["acceleration_drop"]
    assert np.isnan(drop["fall_at"]) and "never falls below its plateau" in head  # a smooth decline
    # the plan states the levels before the data
    plan = md.split("## The analysis plan (stated before the data)")[1]
    assert "inconclusive (the interval contains the threshold)" in plan and "contradicted" in plan
    assert "reach_10k a length check of reach" in plan
    assert "## Secondary endpoints" in md and "| without salsa |" in md and "| recordings |" in md
    assert set(j.secondary["subset"]) >= {"recordings", "synthetic", "without reach", "without salsa"}


def test_readme_block_is_regenerated_and_checked():
    """The README's one generated block (the study at a glance) follows docs/summary.md's."""
    from dppla_bench.study.reporting.readme import GLANCE_BEGIN, GLANCE_END, glance_section

    _, md = _judged()
    table = "| claim | verdict |\n|---|---|\n| velocity | **inconclusive** |"
    md = f"# Summary\n\n{GLANCE_BEGIN}\n{table}\n{GLANCE_END}\n\n{md}"
    readme = f"# Project\n\n## At a glance\n\n{GLANCE_BEGIN}\nold numbers\n{GLANCE_END}\n\nMore text.\n"
    assert check_readme(readme, md)  # stale
    new = update_readme(readme, md)
    assert check_readme(new, md) == [] and new.startswith("# Project") and new.endswith("More text.\n")
    assert glance_section(md) in new and "old numbers" not in new
    typed = new.replace("**inconclusive**", "**reproduced**")
    problems = check_readme(typed, md)
    assert len(problems) == 1 and "reproduced" in problems[0]
    with pytest.raises(ValueError, match="glance:begin"):
        update_readme("# no markers\n", md)
    with pytest.raises(ValueError, match="headline markers"):
        measured_section("# not a summary\n")
    with pytest.raises(ValueError, match="at-a-glance markers"):
        glance_section("# not a summary\n")


def test_the_comparisons_are_listed_per_family_the_controls_apart():
    from dppla_bench.study.claims import load_plan
    from dppla_bench.study.reporting.summary import comparison_lines, headline, plan_lines

    row = {"statistic": "velocity", "baseline": "uniform", "reference": "estimated", "paired_on": "windows",
           "n_units": 4, "advantage": 0.02, "low": 0.01, "high": 0.03, "corrected_low": 0.005,
           "corrected_high": 0.035, "p": 0.01, "p_adjusted": 0.02, "outcome": "better"}
    comp = pd.DataFrame([
        {**row, "domain": "domain", "test_family": "rate 0.90", "rates": "0.90"},
        {**row, "domain": "domain", "test_family": "rate 0.80", "rates": "0.80", "statistic": "kappa_w",
         "paired_on": "gestures", "outcome": "worse", "advantage": -0.1},
        {**row, "domain": "domain", "test_family": "rate 0.95", "rates": "0.95", "n_units": 1, "p": float("nan"),
         "p_adjusted": float("nan"), "outcome": "n/a"},
        {**row, "domain": "controls", "test_family": "rate 0.90", "rates": "0.90", "outcome": "worse"},
    ])
    lines = comparison_lines(comp)
    assert "- **the domain, rate 0.90**: 1 tests corrected together." in lines
    assert "- **the domain, rate 0.95**: 0 tests corrected together; 1 not tested (fewer than two units)." in lines
    assert any(l.startswith("- **the controls (apart from the domain), rate 0.90**") for l in lines)
    assert any("paired by gesture, no windows" in l and "weighted kappa" in l for l in lines)
    assert not any("same windows" in l and "kappa" in l for l in lines)
    head = headline(pd.DataFrame(columns=["reference"]), pd.DataFrame(columns=["scope", "reference", "claim",
                                                                               "verdict"]), comp)
    assert "on the domain (3 comparisons in 3 families" in head and "controls apart" in head
    plan = "\n".join(plan_lines(load_plan(PLAN)))
    assert "one family per rate (0.80, 0.90, 0.95" in plan and "the controls' apart" in plan


def _differences(rates=(0.80, 0.90, 0.95, 0.97, 0.98), planned=(0.80, 0.90, 0.95)):
    rows = []
    for base in ("uniform", "douglas_peucker"):
        for rate in rates:
            behind = base == "uniform" and rate == 0.98  # the one baseline ahead, beyond the plan
            v = -0.2 if behind else 0.05
            rows.append({"baseline": base, "measure": "curvature", "rate": rate, "planned": rate in planned,
                         "n_units": 12, "value": v, "low": v - 0.1 if behind else -0.01, "high": v + 0.1})
    return pd.DataFrame(rows)


def test_beyond_the_planned_rates_a_baseline_ahead_is_named_with_its_difference():
    from dppla_bench.study.reporting.summary import beyond_line

    (line,) = beyond_line(_differences())
    assert "(0.97-0.98;" in line and "exact DPPLA ahead in 0 of 4, a baseline ahead in 1" in line
    assert "curvature r vs uniform at 0.98 (-0.200 [-0.300, -0.100])" in line
    # nothing beyond the planned rates, or no plan of rates: no bullet
    assert beyond_line(_differences(rates=(0.80, 0.90, 0.95))) == []
    assert beyond_line(_differences(planned=())) == []


def test_the_domain_tables_pool_every_rate_and_mark_the_planned_ones():
    j, md = _judged()
    d = j.differences
    assert sorted(d["rate"].unique()) == sorted(RATES) and set(d["baseline"]) == {"uniform"}
    # the slow obvious reference: each gesture's difference, averaged over a family's seeds
    # (one unit), then over the two units (reach, salsa)
    corr, _ = _tables()
    v = corr[(corr["measure"] == "velocity") & (corr["reference"] == "estimated")]
    w = v.pivot_table(index=["family", "gesture", "rate"], columns="method", values="pearson")
    per_unit = (w["dppla"] - w["uniform"]).groupby(["family", "rate"]).mean()
    expected = per_unit.groupby("rate").mean()
    cur = d[d["measure"] == "velocity"].set_index("rate")["value"]
    assert np.allclose(cur.sort_index().to_numpy(), expected.sort_index().to_numpy(), atol=1e-12)
    assert ((d["low"] <= d["value"]) & (d["value"] <= d["high"]) & (d["n_units"] == 2)).all()
    planned = {round(r, 4) for r in PLAN.get("comparison_rates", [])}
    assert d["planned"].tolist() == [round(r, 4) in planned for r in d["rate"]]
    # the curves (figure 3's left column, tables/curves.csv) from the same pooling: each
    # method's r per unit (its seeds averaged in Fisher's z), pooled over units in Fisher's z
    c = j.curves[j.curves["measure"] == "velocity"]
    assert set(c["method"]) == {"dppla", "uniform"} and (c["n_units"] == 2).all()
    for method in ("dppla", "uniform"):
        per_unit = np.arctanh(w[method]).groupby(["family", "rate"]).mean()
        expected = np.tanh(per_unit.groupby("rate").mean())
        got = c[c["method"] == method].set_index("rate")["value"].sort_index()
        assert np.allclose(got.to_numpy(), expected.sort_index().to_numpy(), atol=1e-12), method
    assert ((c["low"] <= c["value"]) & (c["value"] <= c["high"])).all()
