"""Error-bounded mode: what the search and the certified search guarantee."""

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.keys.error_bounded import fewest_targets, least_passing
from dppla_bench.keys.selection import choose_targets
from naive import brute_force, direct_error


def test_least_passing_on_a_non_monotone_predicate():
    """The search only promises that M passes and M - 1 fails."""
    ok = {3, 7, 8, 9, 10}
    M, fails = least_passing(lambda m: m in ok, 1, 10)
    assert M in ok and M - 1 not in ok and M - 1 in fails
    assert M == 7  # 3 passes too, but it is never probed: 2 fails, then 4, 6 fail


def test_non_monotone_case_needs_the_certificate():
    X = np.array([-0.455, 1.083, -0.518, 0.893, -1.092, 0.36])[:, None]
    n = len(X)
    errors = [brute_force(X, M)[0] for M in range(2, n + 1)]
    assert errors[2] < errors[1] and errors[2] < errors[3]  # M = 4 beats M = 3 and M = 5
    e = np.sqrt(errors[2] * (1 + 1e-9) / n)
    t, info = fewest_targets(X, e, certify=False)
    assert info["n_targets"] == 6 and not info["certified"]  # 5 fails, 4 was never tried
    t, info = fewest_targets(X, e)
    assert info["n_targets"] == 4 and info["certified"] and info["infeasible_up_to"] == 3
    assert direct_error(X, t) <= e * e * n
    assert np.array_equal(db.select_targets(X, max_error=e), t)


@pytest.mark.parametrize("seed", range(8))
def test_certified_count_is_the_global_fewest(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(6, 10))
    X = rng.normal(size=(n, int(rng.integers(1, 3))))
    errors = {M: brute_force(X, M)[0] for M in range(2, n + 1)}
    for level in rng.uniform(0, max(errors.values()), size=4):
        e = np.sqrt(level / n)
        t, info = fewest_targets(X, e)
        fewest = min(M for M, v in errors.items() if v <= level * (1 + 1e-12))
        assert info["n_targets"] == fewest == len(t) and info["certified"]
        assert direct_error(X, t) <= level * (1 + 1e-9) + 1e-12


@pytest.mark.parametrize("method", ["dppla_nested", "douglas_peucker", "uniform", "curvature_extrema"])
def test_search_guarantee_of_other_methods(method):
    g = db.make_gesture("reach", n_samples=600, seed=2, noise_mm=0.5)
    n = len(g.X)
    for e in (1e-3, 3e-4):
        t, info = fewest_targets(g.X, e, method)
        M = len(t)
        assert info["n_targets"] == M and direct_error(g.X, t) <= e * e * n * (1 + 1e-9)
        worse = db.select_targets(g.X, M - 1, method)
        assert direct_error(g.X, worse) > e * e * n


def test_on_a_gesture_the_certified_count_meets_the_bound():
    g = db.make_gesture("draw", n_samples=500, seed=4, noise_mm=0.5)
    n = len(g.X)
    t, info = fewest_targets(g.X, 5e-4)
    assert info["certified"]
    assert direct_error(g.X, t) <= 5e-4**2 * n * (1 + 1e-9)
    M = len(t)
    assert db.lower_bound(g.X, M - 1) > 5e-4**2 * n or direct_error(g.X, db.select_targets(g.X, M - 1)) > 5e-4**2 * n


def test_mode_errors():
    X = np.cumsum(np.ones((20, 2)), axis=0)
    with pytest.raises(db.InputError, match="exactly one of n_targets"):
        db.select_targets(X)
    with pytest.raises(db.InputError, match="exactly one of n_targets"):
        db.select_targets(X, 5, max_error=0.1)
    with pytest.raises(db.InputError, match="max_error"):
        db.select_targets(X, max_error=-1.0)
    assert len(db.select_targets(X, max_error=0.0)) == 2  # a straight line


@pytest.mark.parametrize("curve,method", [("bezier", "dppla"), ("hermite", "dppla"), ("hermite", "dppla_nested")])
def test_smooth_kinds_meet_the_bound_and_one_fewer_does_not(curve, method):
    g = db.make_gesture("reach", n_samples=400, seed=5, noise_mm=0.5)
    n = len(g.X)
    e = 1e-3
    t, info = choose_targets(g.X, max_error=e, curve=curve, method=method)
    assert info["rms"] <= e and len(t) == info["n_targets"]
    assert np.array_equal(db.select_targets(g.X, max_error=e, curve=curve, method=method), t)
    M = len(t)
    fewer = db.select_targets(g.X, M - 1, method, curve=curve)  # the method's own keys for the curve's cost
    assert db.interpolation_error(g.X, fewer, curve) > e * e * n


def _largest(X, targets, curve="linear", **kw):
    return float(np.sqrt(((X - db.reconstruct(X, targets, curve, **kw)) ** 2).sum(axis=1)).max())


def _brute_fewest_max(X, bound):
    import itertools

    n = len(X)
    for M in range(2, n + 1):
        for inner in itertools.combinations(range(1, n - 1), M - 2):
            if _largest(X, (0, *inner, n - 1)) <= bound:
                return M
    return n


@pytest.mark.parametrize("seed", range(8))
def test_max_curve_certified_count_is_the_global_fewest(seed):
    """Every key set of one fewer has a sample farther than the bound (brute force)."""
    rng = np.random.default_rng(seed)
    X = np.cumsum(rng.standard_normal((11, 2)), axis=0)
    for bound in (0.3, 1.0, 2.5):
        t, info = fewest_targets(X, bound, error_norm="max")
        assert t[0] == 0 and t[-1] == len(X) - 1 and np.all(np.diff(t) > 0)
        assert info["certified"] and info["infeasible_up_to"] == len(t) - 1
        assert _largest(X, t) <= bound + 1e-12 and info["max_error"] == pytest.approx(_largest(X, t))
        assert len(t) == _brute_fewest_max(X, bound)


def test_max_curve_prefers_the_least_squared_error_of_the_count():
    """When the exact keys of the fewest count meet the bound they are returned (optimal for the count)."""
    g = db.make_gesture("draw", n_samples=600, seed=2, noise_mm=0.5)
    t, info = choose_targets(g.X, max_error=2e-3, error_norm="max")
    assert info["certified"] and info["max_error"] <= 2e-3
    exact = db.select_targets(g.X, len(t))
    if _largest(g.X, exact) <= 2e-3:
        assert np.array_equal(t, exact) and info["optimal"] and info["method_keys"]
    else:
        assert not info["optimal"] and not info["method_keys"]
    # the RMS mode with the same number needs no more keys (the RMS is at most the largest error)
    assert len(db.select_targets(g.X, max_error=2e-3)) <= len(t)


@pytest.mark.parametrize("curve,method", [("bezier", "dppla"), ("hermite", "dppla"), ("linear", "douglas_peucker")])
def test_max_curve_search_meets_the_bound_and_one_fewer_does_not(curve, method):
    g = db.make_gesture("reach", n_samples=400, seed=5, noise_mm=0.5)
    e = 2e-3
    t, info = fewest_targets(g.X, e, method, curve=curve, error_norm="max")
    assert not info["certified"] and info["max_error"] <= e
    assert _largest(g.X, t, curve) == pytest.approx(info["max_error"])
    fewer = db.select_targets(g.X, len(t) - 1, method, curve=curve)
    assert _largest(g.X, fewer, curve) > e


def test_max_curve_errors():
    X = np.cumsum(np.ones((20, 2)), axis=0)
    with pytest.raises(db.InputError, match="error_norm must be one of rms, max"):
        db.select_targets(X, max_error=0.1, error_norm="mean")
    assert len(db.select_targets(X, max_error=0.0, error_norm="max")) == 2  # a straight line


def _brute_errors(X, curve, V=None):
    """The least SSE of each count, by trying every key set (the curve's reconstruction)."""
    import itertools

    n = len(X)
    return {M: min(db.interpolation_error(X, (0, *inner, n - 1), curve, V=V, fs=1.0)
                   for inner in itertools.combinations(range(1, n - 1), M - 2))
            for M in range(2, n + 1)}


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
@pytest.mark.parametrize("seed", range(4))
def test_smooth_kinds_certified_count_is_the_global_fewest(curve, seed):
    """The exact method decides every count at once for the smooth curves too (brute force)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(7, 10))
    X = np.cumsum(rng.normal(size=(n, 2)), axis=0)
    V = rng.normal(size=(n, 2)) if curve == "hermite" else None
    errors = _brute_errors(X, curve, V)
    for level in rng.uniform(0, max(errors.values()), size=4):
        e = np.sqrt(level / n)
        t, info = fewest_targets(X, e, curve=curve, V=V, fs=1.0)
        fewest = min(M for M, v in errors.items() if v <= level * (1 + 1e-12))
        assert info["n_targets"] == fewest == len(t) and info["certified"]
        assert info["infeasible_up_to"] == fewest - 1
        assert db.interpolation_error(X, t, curve, V=V, fs=1.0) <= level * (1 + 1e-9) + 1e-12


@pytest.mark.parametrize("gesture,e", [("reach", 1e-3), ("draw", 5e-4)])
def test_all_counts_search_agrees_with_the_search_and_certificate(gesture, e, monkeypatch):
    """The one-search path and the older one (a search, the dual bound, then one exact solve
    per open count: what runs when the segment set is too large) find the same count."""
    from dppla_bench.methods import _engine

    X = db.make_gesture(gesture, n_samples=500, seed=3, noise_mm=0.5).X
    n = len(X)
    t, info = fewest_targets(X, e)
    assert info["certified"] and direct_error(X, t) <= e * e * n * (1 + 1e-9)
    def too_large(*args):
        raise _engine.TooLarge("forced")

    monkeypatch.setattr(_engine, "fewest_within", too_large)  # the older path
    t_old, info_old = fewest_targets(X, e)
    assert info_old["certified"] and len(t_old) == len(t)
    assert direct_error(X, t) == pytest.approx(direct_error(X, t_old), rel=1e-9, abs=1e-15)
    assert direct_error(X, db.select_targets(X, len(t) - 1)) > e * e * n


def test_all_counts_search_decides_counts_the_dual_leaves_open(monkeypatch):
    """Where the least error per count is not convex, the dual leaves counts open below the
    hull's vertex: the layered DP over all of them finds the fewest (brute force per count,
    each count's own optimum as the bound, so that the answers off the hull occur)."""
    from dppla_bench.methods import _engine
    from dppla_bench.methods.costs import cost_args

    runs = []
    layered = _engine.layered_states
    monkeypatch.setattr(_engine, "layered_states", lambda *a: runs.append(1) or layered(*a))
    for seed in range(12):
        rng = np.random.default_rng(seed)
        n = int(rng.integers(7, 10))
        X = rng.normal(size=(n, int(rng.integers(1, 3))))
        errors = {M: brute_force(X, M)[0] for M in range(2, n + 1)}
        args = cost_args(np.ascontiguousarray(X - X.mean(axis=0)))
        for v in errors.values():
            level = v * (1 + 1e-9)
            t, err, proved = _engine.fewest_within(args, level)
            fewest = min(M for M, w in errors.items() if w <= level)
            assert len(t) == fewest and proved == fewest - 1
            assert err == pytest.approx(errors[fewest], rel=1e-9, abs=1e-12) and direct_error(X, t) <= level
    assert len(runs) >= 5  # the open counts were decided by the layered DP
