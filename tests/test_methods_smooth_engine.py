"""The engine's smooth curves (BEZIER, HERMITE) against brute force, the textbook DP
over directly evaluated costs, the unpruned kernel and the relaxed variants."""

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.methods._kernels.costs import BEZIER, HERMITE, KINDS
from dppla_bench.methods import SPECS, _engine, dppla
from dppla_bench.methods.costs import cost_args, total_error
from naive import bezier_segment, cost_brute_force, cost_dp, hermite_segment, total
from test_methods_engine import KINDS as SIGNALS
from test_methods_engine import signal

SMOOTH_METHODS = [name for name, spec in SPECS.items() if spec.smooth]


def curve_cost(X, targets, curve, V, fs=120.0):
    """The total segment cost of ``curve`` (``V`` per second), on the centred samples."""
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    return total_error(cost_args(Xc, curve, V / fs), targets)


def direct_cost(curve, Xc, V):
    """The segment cost of ``curve`` evaluated directly from the samples (``V`` per sample)."""
    if curve == "bezier":
        return lambda a, b: bezier_segment(Xc, a, b)[0] if b - a > 1 else 0.0
    return lambda a, b: hermite_segment(Xc, V, a, b)


def problem(X, curve, seed):
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    V = np.random.default_rng(seed).normal(size=Xc.shape) * Xc.std() / 5.0
    return Xc, V, cost_args(Xc, curve, V)


def engine(args, M, max_len=None, cand=None):
    n = args[1].shape[0]
    t, err = _engine.solve(args, M, max_len or n, cand)
    assert t is not None and len(t) == M and t[0] == 0 and t[-1] == n - 1 and np.all(np.diff(t) > 0)
    assert np.isclose(err, total_error(args, t), rtol=1e-12, atol=0)
    return t


def test_every_curve_is_dispatched():
    assert set(KINDS) == {0, BEZIER, HERMITE}
    Xc = np.ascontiguousarray(np.cumsum(np.ones((20, 2)), axis=0))
    with pytest.raises(db.InputError, match="V .* is required"):
        cost_args(Xc, "hermite")
    for bad in (3, HERMITE, "spline"):  # names only: the kernels' codes stay inside methods
        with pytest.raises(db.InputError, match="curve must be one of linear, bezier, hermite"):
            cost_args(Xc, bad)


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
@pytest.mark.parametrize("seed", range(8))
def test_engine_and_plain_dp_equal_brute_force(curve, seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(6, 13))
    X = signal(SIGNALS[seed % len(SIGNALS)], n, int(rng.integers(1, 4)), seed)
    Xc, V, args = problem(X, curve, seed)
    cost = direct_cost(curve, Xc, V)
    for M in range(3, n):
        best, _ = cost_brute_force(cost, n, M)
        for t in (engine(args, M), dppla.plain(args, M, n)):
            assert np.isclose(total(cost, t), best, rtol=1e-9, atol=1e-10)


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
@pytest.mark.parametrize("sig", ["walk", "sine", "steps", "offset"])
def test_engine_equals_the_textbook_dp_over_direct_costs(curve, sig):
    n = 150
    X = signal(sig, n, 2, 3)
    Xc, V, args = problem(X, curve, 3)
    cost = direct_cost(curve, Xc, V)
    for M in (4, 19, 60):
        assert np.isclose(total(cost, engine(args, M)), cost_dp(cost, n, M), rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
@pytest.mark.parametrize("sig", SIGNALS[:5])
def test_engine_returns_the_targets_of_the_unpruned_kernel(curve, sig):
    n = 700
    X = signal(sig, n, 3, 11)
    _, _, args = problem(X, curve, 11)
    for M in (8, 70, 300):
        t = engine(args, M)
        p = dppla.plain(args, M, n)
        ep, et = total_error(args, p), total_error(args, t)
        assert np.array_equal(t, p) or np.isclose(et, ep, rtol=1e-12, atol=0)


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
def test_capped_segments_and_candidate_subsets_equal_brute_force(curve):
    rng = np.random.default_rng(5)
    n = 12
    X = signal("walk", n, 2, 5)
    Xc, V, args = problem(X, curve, 5)
    cost = direct_cost(curve, Xc, V)
    for M in (4, 6):
        best, _ = cost_brute_force(lambda a, b: cost(a, b) if b - a <= 4 else np.inf, n, M)
        assert np.isclose(total(cost, engine(args, M, max_len=4)), best, rtol=1e-9, atol=1e-10)
    cand = np.r_[0, np.sort(rng.choice(np.arange(1, n - 1), 6, replace=False)), n - 1]
    for M in (3, 5):
        best, _ = cost_brute_force(lambda a, b: cost(cand[a], cand[b]), len(cand), M)
        t = engine(args, M, cand=cand)
        assert set(t) <= set(cand)
        assert np.isclose(total(cost, t), best, rtol=1e-9, atol=1e-10)


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
def test_smooth_methods_are_valid_and_never_beat_the_optimum(curve):
    g = db.make_gesture("reach", n_samples=600, seed=2, noise_mm=0.5)
    V = np.gradient(g.X, axis=0) * g.fs
    for M in (12, 60, 200):
        best = curve_cost(g.X, db.select_targets(g.X, M, curve=curve, V=V, fs=g.fs), curve, V, g.fs)
        for method in SMOOTH_METHODS:
            t = db.select_targets(g.X, M, method, curve=curve, V=V, fs=g.fs)
            assert len(t) == M and t[0] == 0 and t[-1] == len(g.X) - 1 and np.all(np.diff(t) > 0)
            e = curve_cost(g.X, t, curve, V, g.fs)
            assert e >= best * (1 - 1e-9)
            assert np.isclose(e, db.interpolation_error(g.X, t, curve, V=V, fs=g.fs), rtol=1e-8)
            if method == "dppla_window":  # w = 16: within 0.1% on a gesture
                assert e <= best * 1.001
    with pytest.raises(db.InputError, match="dppla_window' has no option 'no_such'"):
        db.select_targets(g.X, 10, "dppla_window", curve=curve, no_such=1)


def test_offset_does_not_change_the_optimal_smooth_keys():
    g = db.make_gesture("draw", n_samples=1500, seed=4, noise_mm=0.2)
    for curve in ("bezier", "hermite"):
        V = np.gradient(g.X, axis=0) * g.fs
        a = db.select_targets(g.X, 150, curve=curve, V=V)
        b = db.select_targets(g.X + 1e4, 150, curve=curve, V=V)
        ea, eb = curve_cost(g.X, a, curve, V), curve_cost(g.X, b, curve, V)
        assert np.array_equal(a, b) or np.isclose(ea, eb, rtol=1e-9)

