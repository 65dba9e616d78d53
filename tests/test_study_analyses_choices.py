"""The study's stated choices: the differentiation by its frequency response, the
sensitivity of the verdicts, the breakpoint as a time-scale law."""

import numpy as np
import pandas as pd
import pytest

from dppla_bench.signals.kinematics import cutoff_hz, derivative_gain
from dppla_bench.study.science.kinematics import choose_differentiation, filter_cutoff
from dppla_bench.study.analyses.sensitivity import flips, sensitivity_line
from dppla_bench.study.analyses.timescale import collapse, timescale_line


def test_the_derivative_gain_is_one_for_slow_sines_and_falls_with_smoothing():
    f = np.arange(0.5, 40.0, 0.5)
    fd = derivative_gain("finite_difference", 120.0, f, order=2)
    assert abs(fd[0] - 1) < 1e-3  # an almost ideal differentiator at 0.5 Hz
    narrow = cutoff_hz(derivative_gain("savgol", 120.0, f, window_s=0.1, polyorder=3), f)
    wide = cutoff_hz(derivative_gain("savgol", 120.0, f, window_s=0.2, polyorder=3), f)
    assert 4.0 < wide < 6.5 < 8.5 < narrow < 11.0  # 0.2 s low-passes near 5 Hz, 0.1 s near 10 Hz
    # the zero-phase Butterworth (order 4, 10 Hz) is -3 dB near 9 Hz: 10 * (sqrt(2) - 1) ** (1 / 8)
    assert filter_cutoff(120.0, 10.0, 4) == pytest.approx(10 * (np.sqrt(2) - 1) ** 0.125, abs=0.1)
    assert cutoff_hz([1.0, 0.9, 0.8], [1.0, 2.0, 3.0]) == np.inf


def test_the_choice_keeps_the_filter_band_then_the_least_error():
    rows = []
    for g in ("a", "b"):
        for window, err in ((0.2, 0.01), (0.1, 0.02), (0.05, 0.03)):
            rows.append({"gesture": g, "method": "savgol", "params": f'{{"polyorder": 3, "window_s": {window}}}',
                         "speed_rel_rmse": err, "acceleration_rel_rmse": err, "curvature_log_mdae": err,
                         "fs": 120.0})
    t = choose_differentiation(pd.DataFrame(rows), filter_block={"cutoff_hz": 10.0, "order": 4})
    by = t.drop_duplicates("params").set_index("params")
    assert by["filter_cutoff_hz"].iloc[0] == pytest.approx(8.96, abs=0.1)
    assert by["cutoff_hz"].tolist() == sorted(by["cutoff_hz"].tolist())  # wider windows smooth more
    # the most accurate candidate smooths below the position filter: excluded
    chosen = t.loc[t["chosen"], "params"].unique()
    assert list(chosen) == ['{"polyorder": 3, "window_s": 0.1}']
    assert not by.loc['{"polyorder": 3, "window_s": 0.2}', "passes_filter_band"]


def test_the_sensitivity_table_names_what_flips():
    primary = pd.DataFrame({"claim": ["velocity", "curvature"], "verdict": ["reproduced", "contradicted"]})
    table = pd.DataFrame({"sweep": "cutoff", "key": "filter.cutoff_hz", "value": ["6.0", "6.0", "8.0", "8.0"],
                          "claim": ["velocity", "curvature"] * 2,
                          "verdict": ["reproduced", "reproduced", "reproduced", "contradicted"]})
    t = flips(table, primary)
    assert t["flipped"].tolist() == [False, True, False, False]
    line = sensitivity_line(t)
    assert "1 of 4 primary verdicts differ" in line and "curvature at filter.cutoff_hz=6.0" in line
    assert "(contradicted -> reproduced)" in line


def test_the_time_scale_law_reports_its_collapse():
    t = pd.DataFrame({"stroke_s": [0.5, 0.5, 1.0, 1.0], "fs": [60, 120, 60, 120], "seed": 1,
                      "rate_below": [0.7, 0.8, 0.85, 0.9], "gap_over_stroke_below": [0.20, 0.21, 0.19, 0.20]})
    c = collapse(t)
    assert c["gap_over_stroke_cv"] < 0.05 and c["never"] == 0
    assert "collapses among them" in timescale_line(t, 0.25)
    assert "does not collapse" in timescale_line(t.assign(gap_over_stroke_below=[0.1, 0.4, 0.2, 0.8]), 0.25)


def _censored_table():
    """Six uncensored reaches at one gap in strokes, two censored (one bound below it, one above)."""
    return pd.DataFrame({
        "stroke_s": [0.4, 0.4, 0.8, 0.8, 1.2, 1.2, 2.0, 2.0], "fs": [60, 120] * 4, "seed": 1,
        "delta": 0.1, "plateau_rates": 3,
        "rate_below": [0.80, 0.85, 0.90, 0.92, 0.94, 0.95, np.nan, np.nan],
        "gap_over_stroke_below": [0.20, 0.21, 0.19, 0.20, 0.22, 0.20, np.nan, np.nan],
        "censored": [False] * 6 + [True, True], "last_rate": 0.99,
        "gap_over_stroke_last": [0.6, 0.6, 0.5, 0.5, 0.4, 0.4, 0.15, 0.18]})


def test_censored_conditions_are_excluded_from_the_collapse_and_counted():
    t = _censored_table()
    c = collapse(t, 0.25)
    assert c["censored"] == c["never"] == 2 and c["uncensored"] == 6 and c["n"] == 8
    # the statistic is over the uncensored rows only (a NaN would not enter it anyway: no 0 is
    # read in for a censored breakpoint)
    assert c["gap_over_stroke_mean"] == pytest.approx(np.mean([0.20, 0.21, 0.19, 0.20, 0.22, 0.20]))
    assert c["outcome"] == "collapses" and c["passed"] == 0 and c["strokes_uncensored"] == 3
    assert np.isnan(c["gap_s_cv"])  # no gap in seconds in this table
    secs = collapse(t.assign(gap_s_below=t["gap_over_stroke_below"] * t["stroke_s"]), 0.25)
    assert secs["gap_s_cv"] > c["gap_over_stroke_cv"] and np.isfinite(secs["gap_samples_cv"])
    line = timescale_line(t, 0.25)
    assert "collapses among them (CV <= 0.25)" in line and "over the 6 uncensored reaches" in line
    assert "2 of 8 reaches censored (r never falls by rate 0.99" in line
    assert "more than 0.1 below its plateau, the median r of the first 3 rates" in line
    assert "r stays more than" in timescale_line(t.assign(fall="sustained"), 0.25)
    assert "no reach censored (each falls by rate 0.99)" in timescale_line(t.iloc[:6], 0.25)
    # a censored reach that reaches 0.30 strokes without falling passes every uncensored breakpoint
    passed = t.assign(gap_over_stroke_last=[0.6] * 6 + [0.15, 0.30])
    c = collapse(passed, 0.25)
    assert c["outcome"] == "does not collapse" and c["passed"] == 1
    assert "1 censored reaches pass 0.22 strokes" in timescale_line(passed, 0.25)
    # a censored row read back from a CSV (censored as text) counts the same
    assert collapse(t.assign(censored=t["censored"].astype(str)), 0.25)["censored"] == 2


def test_too_few_uncensored_conditions_are_inconclusive():
    t = _censored_table()
    few = t.assign(censored=[False, False, False] + [True] * 5,
                   rate_below=[0.8, 0.85, 0.9] + [np.nan] * 5,
                   gap_over_stroke_below=[0.2, 0.21, 0.19] + [np.nan] * 5)
    c = collapse(few, 0.25)
    assert c["outcome"] == "inconclusive" and c["uncensored"] == 3 and c["censored"] == 5
    line = timescale_line(few, 0.25)
    assert "inconclusive: too few uncensored reaches (3, at least 4 needed)" in line
    assert "collapses" not in line and "5 of 8 reaches censored" in line
    # enough of them, but all of one stroke duration: the law is not tested across strokes
    one = t.assign(stroke_s=[0.4] * 6 + [2.0, 2.0])
    assert "all of one stroke duration" in timescale_line(one, 0.25)
    assert collapse(one, 0.25)["outcome"] == "inconclusive"


def test_the_summary_says_whether_the_configured_differentiation_is_the_choice():
    from dppla_bench.study.science.kinematics import differentiation_line

    t = pd.DataFrame({"method": ["savgol", "savgol", "spline"],
                      "params": ['{"polyorder": 3, "window_s": 0.1}', '{"polyorder": 3, "window_s": 0.2}', "{}"],
                      "cutoff_hz": [9.6, 5.1, np.inf], "filter_cutoff_hz": 8.96, "chosen": [True, False, False],
                      "passes_filter_band": [True, False, True], "linear_time": [True, True, False],
                      "mean_rank": [3.6, 2.7, 3.3]})
    line = differentiation_line(t, {"method": "savgol", "params": {"window_s": 0.1, "polyorder": 3}})
    assert "keeps 9.6 Hz" in line and "it is the criterion's choice" in line
    assert "spline {} ranks better (3.30 against 3.60) but its cost grows faster" in line
    other = differentiation_line(t, {"method": "savgol", "params": {"window_s": 0.2, "polyorder": 3}})
    assert "not the criterion's choice" in other and "keeps 5.1 Hz" in other
