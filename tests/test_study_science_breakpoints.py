"""Breakpoints of a correlation vs compression rate, on tables with a known answer."""

import numpy as np
import pandas as pd
import pytest

from dppla_bench.study.science.breakpoints import (
    breakpoints, gesture_info, mean_target_gap, plateau_break, stroke_duration, stroke_gaps,
)

RATES = np.round(np.arange(0.50, 0.951, 0.05), 2)


def _table(r, gesture="g", method="dppla", n=1000, half_width=0.02, measure="acceleration"):
    M = np.maximum(3, np.round((1 - RATES) * n)).astype(int)
    r = np.asarray(r, float)
    return pd.DataFrame({"gesture": gesture, "method": method, "rate": RATES, "n_targets": M,
                         "measure": measure, "reference": "estimated", "pearson": r, "spearman": r,
                         "ci_low": r - half_width, "ci_high": r + half_width, "n_used": M - 4,
                         "n_excluded": 0})


def test_late_fall_is_located_where_an_average_would_hide_it():
    """salsa-like: flat, then 0.95 -> 0.625 in the last step."""
    r = [0.97, 0.97, 0.96, 0.96, 0.95, 0.95, 0.94, 0.93, 0.95, 0.625]
    b = breakpoints(_table(r)).iloc[0]
    assert b["rate_below"] == 0.95 and np.isclose(b["r_below"], 0.625)
    assert np.isclose(b["drop"], 0.325) and b["drop_from"] == 0.90 and b["drop_to"] == 0.95
    assert np.isnan(b["drop_low"]) and np.isnan(b["drop_high"])  # no paired replicates given
    assert b["n_rates"] == 10 and np.isnan(b["gap_s_below"])
    # the interval is read from the paired drops of the same step, not from the two rates' bounds
    drops = pd.DataFrame({"gesture": "g", "method": "dppla", "rate_from": [0.85, 0.90], "rate_to": [0.90, 0.95],
                          "measure": "acceleration", "reference": "estimated", "drop": [-0.02, 0.325],
                          "drop_low": [-0.03, 0.31], "drop_high": [-0.01, 0.34]})
    b = breakpoints(_table(r), drops=drops).iloc[0]
    assert (b["drop_low"], b["drop_high"]) == (0.31, 0.34)
    other = drops.assign(reference="exact")
    assert np.isnan(breakpoints(_table(r), drops=other).iloc[0]["drop_low"])


def test_no_fall_and_time_scale():
    r = np.linspace(0.99, 0.95, 10)
    b = breakpoints(_table(r), threshold=0.8).iloc[0]
    assert np.isnan(b["rate_below"]) and np.isclose(b["drop"], (0.99 - 0.95) / 9)
    gestures = pd.DataFrame({"gesture": ["g"], "n_samples": [1000], "fs": [100.0], "stroke_s": [0.5]})
    r2 = [0.9, 0.9, 0.9, 0.9, 0.9, 0.7, 0.6, 0.5, 0.4, 0.3]
    b = breakpoints(_table(r2), gestures).iloc[0]
    assert b["rate_below"] == 0.75 and b["drop_to"] == 0.75
    M = round(0.25 * 1000)  # targets at rate 0.75
    assert np.isclose(b["gap_s_below"], 999 / (M - 1) / 100.0)
    assert np.isclose(b["gap_over_stroke_below"], b["gap_s_below"] / 0.5)
    assert np.isclose(mean_target_gap(1000, M, 100.0), b["gap_s_drop"])


def test_groups_nan_rates_and_other_rows_ignored():
    t = pd.concat([_table([0.9] * 5 + [0.5] * 5, method="uniform"), _table([0.9] * 10, gesture="h"),
                   _table([0.2] * 10, measure="velocity")])
    t.loc[(t["gesture"] == "h") & (t["rate"] == 0.6), "pearson"] = np.nan
    t["family"], t["seed"] = "f", 1
    b = breakpoints(t)
    assert len(b) == 2 and set(b["method"]) == {"uniform", "dppla"} and set(b["family"]) == {"f"}
    assert b.set_index("gesture").loc["h", "n_rates"] == 9
    assert b.set_index("gesture").loc["g", "rate_below"] == 0.75
    with pytest.raises(ValueError, match="lacks the column"):
        breakpoints(t.drop(columns="ci_low"))


def test_stroke_duration():
    assert stroke_duration(1200, 120.0, [300, 600, 900]) == 2.5
    assert np.isnan(stroke_duration(1200, 120.0, None)) and np.isnan(stroke_duration(1200, 120.0, []))


def test_gesture_info_from_known_or_given_boundaries():
    from dppla_bench.data.gestures import Gesture, make_gesture

    g = make_gesture("draw_varied", n_samples=2400, seed=1)
    row = gesture_info("d", g)
    assert row["n_samples"] == 2400 and row["fs"] == 120.0
    assert np.isclose(row["stroke_s"], 20.0 / (len(g.boundaries) + 1))
    rec = Gesture(X=g.X, fs=120.0)
    assert np.isnan(gesture_info("r", rec)["stroke_s"])
    assert gesture_info("r", rec, boundaries=[600, 1200, 1800])["stroke_s"] == 5.0


def test_a_plateau_relative_breakpoint_ignores_a_low_plateau_and_censors_a_curve_that_never_falls():
    """A plateau near 0.8 wobbling across it (an absolute 0.8 would break at 0.60) falls at 0.85."""
    rates = [0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90]
    r = [0.81, 0.80, 0.79, 0.80, 0.78, 0.76, 0.74, 0.65, 0.40]
    assert breakpoints(_table(r + [0.3])).iloc[0]["rate_below"] == 0.60
    b = plateau_break(rates, r, delta=0.10)
    assert b["plateau"] == 0.80 and b["rate_below"] == 0.85 and b["r_below"] == 0.65
    assert not b["censored"] and b["k"] == 7 and b["last_rate"] == 0.90
    # order does not matter, a NaN is left out, the plateau takes plateau_rates rates
    b = plateau_break(rates[::-1] + [0.95], r[::-1] + [np.nan], delta=0.10, plateau_rates=1)
    assert b["plateau"] == 0.81 and b["rate_below"] == 0.85 and b["n_rates"] == 9
    c = plateau_break(rates, np.linspace(0.99, 0.92, 9), delta=0.10)
    assert c["censored"] and np.isnan(c["rate_below"]) and c["k"] is None and c["last_rate"] == 0.90
    with pytest.raises(ValueError, match="delta"):
        plateau_break(rates, r, delta=0.0)
    # a dip that recovers (the 2 s strokes near a 0.06 s gap) is a first fall but not a sustained one
    dip = [0.90, 0.88, 0.85, 0.78, 0.75, 0.85, 0.86, 0.70, 0.50]
    assert plateau_break(rates, dip, delta=0.10)["rate_below"] == 0.70  # plateau 0.88: 0.75 < 0.78
    s = plateau_break(rates, dip, delta=0.10, sustained=True)
    assert s["rate_below"] == 0.85 and s["r_below"] == 0.70 and not s["censored"]
    # recovered at the last rate: no sustained fall, censored
    assert plateau_break(rates, dip[:-1] + [0.86], delta=0.10, sustained=True)["censored"]


def test_the_stroke_gap_table_per_unit():
    """Two seeds of a family (strokes 0.4 and 0.6 s) and a recording of 0.3 s strokes."""
    rates = [0.5, 0.9, 0.95]
    rows = []
    for gid, r in (("f_s1", [0.99, 0.97, 0.96]), ("f_s2", [0.99, 0.97, 0.90]), ("rec", [0.99, 0.93, 0.80])):
        for rate, v in zip(rates, r):
            rows += [{"gesture": gid, "method": "dppla", "rate": rate, "n_targets": round((1 - rate) * 1201),
                      "measure": "velocity", "reference": "estimated", "pearson": v, "n_used": 100},
                     {"gesture": gid, "method": "uniform", "rate": rate, "n_targets": 3, "measure": "velocity",
                      "reference": "estimated", "pearson": 0.0, "n_used": 100}]
    corr = pd.DataFrame(rows)
    gestures = pd.DataFrame({"gesture": ["f_s1", "f_s2", "rec"], "family": ["f", "f", np.nan],
                             "source": ["synthetic", "synthetic", "recorded"], "n_samples": 1201,
                             "fs": [120.0, 120.0, 100.0], "stroke_s": [0.4, 0.6, 0.3]})
    t = stroke_gaps(corr, gestures, method="dppla", threshold=0.95, scope=lambda name, source: source)
    assert len(t) == 6 and list(t["unit"].unique()) == ["f", "rec"]
    f, rec = t[t["unit"] == "f"].set_index("rate"), t[t["unit"] == "rec"].set_index("rate")
    assert f["stroke_s"].iloc[0] == pytest.approx(0.5) and f["n_gestures"].iloc[0] == 2
    assert rec["stroke_s"].iloc[0] == 0.3 and rec["scope"].iloc[0] == "recorded" and rec["name"].iloc[0] == "rec"
    gap = 1200 / (round(0.1 * 1201) - 1) / 120.0
    assert f.loc[0.9, "gap_s"] == pytest.approx(gap)
    assert f.loc[0.9, "gap_over_stroke"] == pytest.approx(np.median([gap / 0.4, gap / 0.6]))
    # the family's r: the seeds' mean on Fisher's z; it fails at 0.95 (0.96 and 0.90 -> 0.936)
    assert f.loc[0.95, "pearson"] == pytest.approx(np.tanh(np.mean(np.arctanh([0.96, 0.90]))))
    assert f["rate_fails"].iloc[0] == 0.95 and not f.loc[0.9, "below"] and f.loc[0.95, "below"]
    # the recording fails first at 0.90, where its gap is already a third of a stroke
    rgap = 1200 / (round(0.1 * 1201) - 1) / 100.0
    assert rec["rate_fails"].iloc[0] == 0.9 and rec["gap_over_stroke_fails"].iloc[0] == pytest.approx(rgap / 0.3)
    # too few pairs: left out, so the recording never fails
    few = corr.assign(n_used=np.where((corr["gesture"] == "rec") & (corr["rate"] > 0.6), 5, 100))
    t = stroke_gaps(few, gestures, method="dppla", threshold=0.95, min_pairs=20)
    assert t.loc[t["unit"] == "rec", "rate_fails"].isna().all() and t["scope"].isna().all()
    with pytest.raises(ValueError, match="lacks the column"):
        stroke_gaps(corr.drop(columns="n_targets"), gestures, method="dppla", threshold=0.95)


def test_the_stroke_gap_figure_draws(tmp_path):
    from dppla_bench.figures import fig_stroke_gaps, save

    t = pd.DataFrame({"unit": ["a"] * 3 + ["b"] * 3, "source": ["recorded"] * 3 + ["synthetic"] * 3,
                      "scope": ["domain"] * 5 + ["other"], "stroke_s": [0.3] * 3 + [0.8] * 3,
                      "rate": [0.5, 0.9, 0.95] * 2, "gap_over_stroke": [0.05, 0.3, 0.6, 0.02, 0.1, 0.2],
                      "pearson": [0.99, 0.96, 0.9, 0.99, 0.98, 0.97], "threshold": 0.95,
                      "below": [False, False, True, False, False, False]})
    fig, ax = fig_stroke_gaps(t)
    assert len(ax.get_legend().get_texts()) == 3  # a, b and the threshold
    assert ax.get_xlabel() and ax.get_ylabel() and ax.get_xscale() == "log"
    save(fig, str(tmp_path / "stroke_gaps"))
    import matplotlib.image as mpimg

    assert mpimg.imread(tmp_path / "stroke_gaps.png").shape[1] <= 3000
    fig, ax = fig_stroke_gaps(t, scopes=None)
    assert len(ax.get_legend().get_texts()) == 3
