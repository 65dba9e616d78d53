"""The engine benchmark's functions on tiny inputs: its plan follows the specs, its
rows are right (no timing is asserted)."""

import dataclasses

import numpy as np
import pandas as pd
import pytest

import dppla_bench as db
from dppla_bench.study.reporting import bench
from dppla_bench.methods import SPECS, names

CFG = {"sizes": [60, 90], "large_sizes": [150], "rates": [0.8, 0.9], "dims": [3, 6], "repeats": 2}
TINY = {"sizes": [70], "large_sizes": [140], "rates": [0.8], "dims": [3], "repeats": 1}


def test_plan_runs_the_reference_first_and_large_sizes_only_for_scaling_methods(monkeypatch):
    toy = dataclasses.replace(SPECS["uniform"], name="toy", scales_to_100k=False)
    monkeypatch.setitem(SPECS, "toy", toy)
    runs = bench.plan(CFG)
    groups = {}
    for r in runs:
        groups.setdefault((r.n, r.d, r.rate), []).append(r)
    assert len(groups) == 3 * 2 * 2
    for (n, d, rate), rs in groups.items():
        large = n in CFG["large_sizes"]
        assert rs[0].label == bench.REFERENCE == rs[0].method  # the error ratios' denominator first
        labels = [r.label for r in rs]
        want = names() if not large else names(scales_to_100k=True)
        assert set(labels) == set(want) | {"lower_bound"} | ({"dppla_unpruned"} if not large and d == 3 else set())
        assert ("toy" in labels) == (not large)
        assert all(r.repeats == (1 if large or r.label == "dppla_unpruned" else 2) for r in rs)
        unpruned = [r for r in rs if r.label == "dppla_unpruned"]
        assert all(r.method == "dppla" and r.options == {"prune": False} for r in unpruned)


def test_wide_runs_are_the_exact_method_alone_after_the_rest():
    wide = {**CFG, "wide_sizes": [100, 200], "wide_dims": [129], "wide_rates": [0.9]}
    runs = bench.plan(wide)
    assert runs[: len(bench.plan(CFG))] == bench.plan(CFG)
    extra = runs[len(bench.plan(CFG)):]
    assert [(r.n, r.d, r.rate, r.label, r.repeats) for r in extra] == [(100, 129, 0.9, bench.REFERENCE, 1),
                                                                     (200, 129, 0.9, bench.REFERENCE, 1)]
    X = bench.gesture(100, 129)
    assert X.shape == (100, 129) and X.flags.c_contiguous
    np.testing.assert_array_equal(X[:, 3:6], bench.gesture(100, 3, seed=1))  # 43 reaches side by side


def test_timed_returns_what_the_method_returns():
    X = bench.gesture(80, 3)
    M = 12
    t, sec, mb = bench.timed(X, M, "uniform", 3, min_seconds=0.0)
    assert np.array_equal(t, db.select_targets(X, M, "uniform")) and sec > 0 and np.isfinite(mb)
    bound, _, _ = bench.timed(X, M, "lower_bound", 1)
    assert bound == db.lower_bound(X, M)
    assert bound <= db.interpolation_error(X, db.select_targets(X, M)) * (1 + 1e-9)


def test_peak_memory_sees_an_allocation():
    with bench.PeakMemory() as mem:
        a = np.ones(2**23)  # 64 MiB, touched
        a.sum()
    assert mem.megabytes > 40
    with bench.PeakMemory() as idle:
        pass
    assert idle.megabytes < 40


def test_row_error_ratio_is_to_the_reference():
    r = bench._row("uniform", 100, 3, 0.8, 20, 0.1, 1.0, 3.0, 2.0)
    assert r["error_ratio"] == 1.5 and r["reference"] == "exact"
    assert bench._row("dppla", 100, 3, 0.8, 20, 0.1, 1.0, 0.0, 0.0)["error_ratio"] == 1.0


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    mp.setattr(bench, "warm_up", lambda: None)  # not the 1 GB first touch; compile happens in the runs
    out = tmp_path_factory.mktemp("bench") / "engine.csv"
    try:
        df = bench.benchmark(TINY, str(out), log=open("/dev/null", "w"))
    finally:
        mp.undo()
    return df, out


def test_benchmark_rows_are_optimal_where_they_must_be(table):
    df, out = table
    assert pd.read_csv(out).shape == df.shape and out.with_name("engine_time.png").stat().st_size > 1000
    assert list(zip(df["n"], df["method"])) == [(r.n, r.label) for r in bench.plan(TINY)]
    by = df.set_index(["n", "method"])["error_ratio"]
    assert by[(70, "dppla")] == 1.0 and np.isclose(by[(70, "dppla_unpruned")], 1.0, rtol=1e-9)
    assert by[(140, "lower_bound")] <= 1 + 1e-9 and by[(70, "lower_bound")] <= 1 + 1e-9
    selections = df[~df["method"].isin(["lower_bound"])]
    assert (selections["error_ratio"] >= 1 - 1e-9).all()
    X = bench.gesture(70, 3)
    exact = df[(df["n"] == 70) & (df["method"] == "dppla")].iloc[0]
    assert np.isclose(exact["error"], db.interpolation_error(X, db.select_targets(X, exact["n_targets"])),
                      rtol=1e-5)


def test_extra_runs_rows_are_right():
    """The error-bounded rows meet their bound with keys optimal for their count (RMS);
    the random walk's rows are the exact method's own. No timing is asserted."""
    cfg = {"bounded_sizes": [300], "bounded_error": 0.001, "bounded_kinds": ["rms", "max"],
           "smooth_bounded_sizes": [200], "smooth_kinds": ["bezier"], "walk_sizes": [150], "walk_rates": [0.9]}
    df = bench.extra_runs(cfg, log=open("/dev/null", "w")).set_index("method")
    assert list(df.index) == ["dppla_fewest_rms", "dppla_fewest_max", "dppla_fewest_rms_bezier", "dppla_walk"]
    X = bench.gesture(300, 3)
    for label, norm in (("dppla_fewest_rms", "rms"), ("dppla_fewest_max", "max")):
        r = df.loc[label]
        t = db.select_targets(X, max_error=0.001, error_norm=norm)
        assert r["n_targets"] == len(t) and np.isnan(r["rate"]) and r["max_error_kind"] == norm
        assert np.isclose(r["error"], db.interpolation_error(X, t))
    assert df.loc["dppla_fewest_rms", "error"] <= 0.001**2 * 300 * (1 + 1e-9)
    assert np.isclose(df.loc["dppla_fewest_rms", "error_ratio"], 1.0) and df.loc["dppla_fewest_max", "error_ratio"] >= 1 - 1e-9
    assert np.isclose(df.loc["dppla_fewest_rms_bezier", "error_ratio"], 1.0)
    w = df.loc["dppla_walk"]
    assert w["n_targets"] == bench.budget(150, 0.9)
    assert w["error_ratio"] == 1.0 and np.isclose(w["error"], db.interpolation_error(bench.walk(150), db.select_targets(bench.walk(150), int(w["n_targets"]))))


def test_extra_runs_defaults_follow_the_section():
    full = bench.with_extra_runs({"sizes": [1000, 10000], "large_sizes": [100000], "bounded_error": 0.002})
    assert full["bounded_sizes"] == [10000, 30000, 100000] and full["bounded_error"] == 0.002
    small = bench.with_extra_runs({"sizes": [300, 600], "large_sizes": [3000]})
    assert small["bounded_sizes"] == [600, 3000] and small["smooth_bounded_sizes"] == [600]
    assert small["walk_sizes"] == [3000]
    assert bench.extra_runs({}).empty  # a section without those keys (the tests' TINY) has no extra rows
