"""Smooth segment costs, reconstructions and smooth keys against direct references."""

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.methods._kernels.smooth import bezier_cost, cubic_fit_cost, hermite_cost, smooth_prefix
from dppla_bench.keys.reconstruct import make_keys, reconstruct, stored_floats
from dppla_bench.methods.costs import cost_args, total_error
from naive import bezier_segment, cost_brute_force, cost_dp, cubic_fit, hermite_segment, total


def _walk(n, d, seed):
    rng = np.random.default_rng(seed)
    X = np.cumsum(rng.normal(size=(n, d)), axis=0)
    return X - X.mean(axis=0), rng.normal(size=(n, d))


@pytest.mark.parametrize("seed", range(4))
def test_costs_equal_direct_evaluation(seed):
    Xc, V = _walk(120, 1 + seed, seed)
    S = smooth_prefix(Xc)
    rng = np.random.default_rng(seed)
    pairs = [(a, a + L) for L in range(1, 12) for a in (0, 7, 100)]
    pairs += [tuple(sorted(rng.choice(120, 2, replace=False))) for _ in range(40)]
    for a, b in pairs:
        scale = 1e-11 * float((Xc[a : b + 1] ** 2).sum()) + 1e-12
        assert abs(bezier_cost(Xc, S, a, b) - bezier_segment(Xc, a, b)[0]) <= scale
        assert abs(hermite_cost(Xc, S, V, a, b) - hermite_segment(Xc, V, a, b)) <= scale * 10
        assert abs(cubic_fit_cost(Xc, S, a, b) - cubic_fit(Xc, a, b)) <= scale


def test_costs_are_well_conditioned_at_large_offsets_and_n():
    """n = 100000, 1e4 m offset, sub-millimetre wiggles: the compensated prefix sums
    match direct evaluation on short segments at the end, where t^3 ~ 1e15."""
    n = 100_000
    rng = np.random.default_rng(7)
    t = np.arange(n) / 120.0
    X = 1e4 + np.c_[0.3 * np.sin(t), 0.2 * np.cos(0.7 * t), 0.1 * np.sin(1.3 * t)]
    X += rng.normal(scale=1e-4, size=X.shape)
    Xc = X - X.mean(axis=0)
    V = np.gradient(Xc, axis=0)
    S = smooth_prefix(Xc)
    for a, b in [(99_000, 99_010), (99_900, 99_990), (99_980, 99_999), (50_000, 50_500), (0, n - 1)]:
        energy = float((Xc[a : b + 1] ** 2).sum())
        for fast, slow in [
            (bezier_cost(Xc, S, a, b), bezier_segment(Xc, a, b)[0]),
            (hermite_cost(Xc, S, V, a, b), hermite_segment(Xc, V, a, b)),
            (cubic_fit_cost(Xc, S, a, b), cubic_fit(Xc, a, b)),
        ]:
            assert abs(fast - slow) <= 1e-13 * energy + 1e-9 * slow
    # the same through the public paths, on a key set at the end: the cost of the
    # centred samples, and the reconstruction of the raw ones (centring inside)
    keys = np.r_[0, np.arange(99_000, n, 37), n - 1]
    keys = np.unique(keys)
    direct = total(lambda a, b: bezier_segment(Xc, a, b)[0], keys)
    assert np.isclose(total_error(cost_args(np.ascontiguousarray(Xc), "bezier"), keys), direct, rtol=1e-8)
    assert np.isclose(db.interpolation_error(X, keys, "bezier"), direct, rtol=1e-8)


@pytest.mark.parametrize("seed", range(3))
def test_cubic_fit_bounds_both_costs_and_grows(seed):
    Xc, V = _walk(60, 2, 10 + seed)
    S = smooth_prefix(Xc)
    for a in range(0, 50, 3):
        prev = 0.0
        for b in range(a + 1, 60):
            lb = cubic_fit_cost(Xc, S, a, b)
            tol = 1e-10 * (1 + lb)
            assert lb <= bezier_cost(Xc, S, a, b) + tol
            assert lb <= hermite_cost(Xc, S, V, a, b) + tol
            assert lb >= prev - tol  # grows to the right
            if a > 0:
                assert cubic_fit_cost(Xc, S, a - 1, b) >= lb - tol  # and to the left
            prev = lb


@pytest.mark.parametrize("seed", range(4))
def test_reconstruct_equals_per_segment_least_squares(seed):
    rng = np.random.default_rng(seed)
    n, d = 80, 3
    X = 5e3 + np.cumsum(rng.normal(size=(n, d)), axis=0)
    t = np.unique(np.r_[0, np.sort(rng.choice(np.arange(1, n - 1), 12, replace=False)), 1, 2, n - 1])
    R, keys = reconstruct(X, t, "bezier", return_keys=True)
    assert np.allclose(R[t], X[t], rtol=0, atol=0)
    for k, (a, b) in enumerate(zip(t[:-1], t[1:])):
        cost, P1, P2 = bezier_segment(X, a, b)
        assert np.isclose(((X[a:b] - R[a:b]) ** 2).sum(), cost, rtol=1e-8, atol=1e-9)
        if b - a >= 3:  # the handles are unique
            assert np.allclose(keys.handles[k], [P1, P2], rtol=0, atol=1e-7)
    V = rng.normal(size=(n, d))
    H = reconstruct(X, t, "hermite", V=V, fs=50.0)
    direct = total(lambda a, b: hermite_segment(X, V / 50.0, a, b), t)
    assert np.isclose(((X - H) ** 2).sum(), direct, rtol=1e-9)
    assert np.isclose(db.interpolation_error(X, t, curve="hermite", V=V, fs=50.0), direct, rtol=1e-9)
    linear = np.column_stack([np.interp(np.arange(n), t, X[t, k]) for k in range(d)])
    assert np.allclose(reconstruct(X, t), linear, rtol=1e-12)


@pytest.mark.parametrize("seed", range(6))
def test_bezier_error_at_most_linear_for_any_keys(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(6, 200))
    X = np.cumsum(rng.normal(size=(n, 2)), axis=0)
    M = int(rng.integers(2, n + 1))
    t = np.unique(np.r_[0, rng.choice(n, M), n - 1])
    lin = db.interpolation_error(X, t)
    bez = db.interpolation_error(X, t, curve="bezier")
    assert bez <= lin * (1 + 1e-9) + 1e-9


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
@pytest.mark.parametrize("seed", range(5))
def test_smooth_keys_are_optimal_brute_force(curve, seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(6, 13))
    X = np.cumsum(rng.normal(size=(n, 2)), axis=0)
    V = rng.normal(size=X.shape)
    if curve == "bezier":
        cost = lambda a, b: bezier_segment(X, a, b)[0] if b - a > 1 else 0.0  # noqa: E731
    else:
        cost = lambda a, b: hermite_segment(X, V / 120.0, a, b)  # noqa: E731
    for M in range(3, n):
        best, _ = cost_brute_force(cost, n, M)
        assert np.isclose(cost_dp(cost, n, M), best, rtol=1e-9, atol=1e-12)
        t = db.select_targets(X, M, curve=curve, V=V)
        assert len(t) == M and t[0] == 0 and t[-1] == n - 1
        assert np.isclose(total(cost, t), best, rtol=1e-9, atol=1e-10)


def test_smooth_keys_equal_naive_dp_on_a_longer_gesture():
    g = db.make_gesture("reach", n_samples=90, seed=3, noise_mm=0.5)
    cost = lambda a, b: bezier_segment(g.X, a, b)[0] if b - a > 1 else 0.0  # noqa: E731
    for M in (5, 12, 30):
        t = db.select_targets(g.X, M, curve="bezier")
        assert np.isclose(total(cost, t), cost_dp(cost, 90, M), rtol=1e-9, atol=1e-16)


def test_stored_floats_and_keys():
    assert stored_floats("linear", 10, 3) == 40
    assert stored_floats("hermite", 10, 3) == 70
    assert stored_floats("bezier", 10, 3) == 40 + 54
    assert stored_floats("linear", 10, 3, uniform_times=True) == 30
    X = np.cumsum(np.ones((20, 2)), axis=0)
    k = make_keys(X, [0, 5, 19], "hermite", V=np.ones((20, 2)), fs=2.0)
    assert k.tangents.shape == (3, 2) and k.handles is None
    with pytest.raises(db.DpplaError, match="curve"):
        reconstruct(X, [0, 19], "spline")
    with pytest.raises(db.DpplaError, match="V must have the shape"):
        reconstruct(X, [0, 19], "hermite", V=np.ones((3, 2)))
