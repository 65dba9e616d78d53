"""Breakpoints of a correlation vs compression rate, on tables with a known answer."""

import numpy as np
import pandas as pd
import pytest

from dppla_bench.study.science.breakpoints import breakpoints, gesture_info, mean_target_gap, stroke_duration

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
    assert np.isclose(b["drop_low"], 0.325 - 0.04) and np.isclose(b["drop_high"], 0.325 + 0.04)
    assert b["n_rates"] == 10 and np.isnan(b["gap_s_below"])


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
