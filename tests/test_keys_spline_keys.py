"""Spline keys: least-squares splines on knots, free knots, the DP-segmented knot density,
per-channel allocation, the spline peers (uniform, FITPACK), float counts, bad input."""

import itertools

import numpy as np
import pytest
from scipy.interpolate import BSpline

import dppla_bench as db
from dppla_bench.compression.peers import fitpack, fitpack_channels, uniform_lsq
from dppla_bench.keys import allocation as al
from dppla_bench.keys import spline_keys as sk
from dppla_bench.keys import splines as ks
from dppla_bench.keys.reconstruct import reconstruction_errors


def _signal(n=400, d=3, seed=0):
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 1, n)
    # a reach-like signal with a pause and a fast part, plus a little noise
    base = np.column_stack([np.tanh(12 * (t - 0.3)) + 0.3 * np.sin(25 * t * t), np.sin(6 * t) * (t > 0.5),
                            np.cos(9 * t) + 0.2 * t][:d])
    return base + 1e-3 * rng.standard_normal((n, d))


def _sse(X, Y):
    return float(((X - Y) ** 2).sum())


@pytest.mark.parametrize("k", [3, 5])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_lsq_spline_equals_dense_least_squares(k, seed):
    X = _signal(300, 3, seed)
    n = len(X)
    rng = np.random.default_rng(seed)
    interior = np.sort(rng.choice(np.arange(2, n - 2), 25, replace=False) + rng.uniform(0, 0.9, 25))
    t = ks.full_knots(interior, n, k)
    x = np.arange(n, dtype=float)
    nb = len(t) - k - 1
    A = np.empty((n, nb))
    for j in range(nb):  # the slow way: one basis function at a time
        A[:, j] = BSpline(t, np.eye(nb)[j], k, extrapolate=False)(x)
    A = np.nan_to_num(A)
    A[-1, -1] = 1.0  # right end: the last basis function is 1 at t = n - 1
    coef, *_ = np.linalg.lstsq(A, X, rcond=None)
    for method in ("qr", "norm-eq"):
        spl = ks.lsq_spline(X, interior, k=k, method=method)
        assert spl.c.shape == (nb, 3)
        np.testing.assert_allclose(ks.evaluate_spline(spl, n), A @ coef, atol=1e-9, rtol=0)


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_refined_knots_never_worse_than_the_dppla_start(seed):
    X = _signal(500, 3, seed)
    n = len(X)
    tau0 = db.select_targets(X, 30)[1:-1].astype(float)
    tau, s0, s1 = ks.refine_knots(X, tau0)
    assert s0 == pytest.approx(ks.spline_sse(X, tau0)) and s1 <= s0
    assert s1 == pytest.approx(ks.spline_sse(X, tau), rel=1e-9)
    assert tau.size == tau0.size and np.all(np.diff(np.r_[0.0, tau, n - 1.0]) >= 1.0 - 1e-9)


def test_refine_segments_never_worse_and_keeps_the_floats():
    X = _signal(600, 3, 4)
    n = len(X)
    b, c = np.array([0.0, 150.0, 420.0, n - 1.0]), np.array([10, 30, 12])
    b2, c2, s0, s1 = sk.refine_segments(X, b, c)
    assert s1 <= s0 and c2.sum() == c.sum() and c2.size == c.size
    assert np.all(np.diff(b2) > 0) and b2[0] == 0 and b2[-1] == n - 1
    assert s1 == pytest.approx(ks.spline_sse(X, sk.knots_of(b2, c2)))




def test_knots_of_is_numpy_linspace_bit_for_bit():
    rng = np.random.default_rng(3)
    for trial in range(300):
        n, K = int(rng.integers(50, 5000)), int(rng.integers(1, 20))
        b = np.r_[0.0, np.sort(rng.uniform(1, n - 2, K - 1)), n - 1.0]
        if trial % 2:
            b = np.round(b * 8) / 8
        c = rng.integers(1, 40, K)
        ref = np.concatenate([np.linspace(b[i], b[i + 1], int(m) + 1)[1:] for i, m in enumerate(c)])[:-1]
        np.testing.assert_array_equal(sk.knots_of(b, c), ref)

@pytest.mark.parametrize("k", [3, 5])
@pytest.mark.parametrize("seed", [0, 1])
def test_the_screening_kernel_agrees_with_the_spline_sse(k, seed):
    from dppla_bench.keys._lsq_screen import lsq_spline_sse
    X = _signal(400, 3, seed)
    n = len(X)
    rng = np.random.default_rng(seed)
    for m in (0, 5, 60):
        interior = np.sort(rng.choice(np.arange(2, n - 2), m, replace=False) + rng.uniform(0, 0.9, m))
        exact = ks.spline_sse(X, interior, k=k)
        assert lsq_spline_sse(X, ks.full_knots(interior, n, k), k) == pytest.approx(exact, rel=1e-10)


@pytest.mark.parametrize("k", [3, 5])
def test_refine_segments_screened_decides_as_unscreened(monkeypatch, k):
    X = _signal(600, 3, 5)
    n = len(X)
    b, c = np.array([0.0, 100.0, 250.0, 420.0, n - 1.0]), np.array([6, 25, 9, 14])
    screened = sk.refine_segments(X, b, c, k=k, step=16.0, min_step=1.0, sweeps=2)
    monkeypatch.setattr(sk, "lsq_spline_sse", lambda *a: -np.inf)  # never screens a candidate out
    unscreened = sk.refine_segments(X, b, c, k=k, step=16.0, min_step=1.0, sweeps=2)
    for a, u in zip(screened, unscreened):
        np.testing.assert_array_equal(a, u)

def test_float_counts():
    assert ks.spline_floats(10, 3) == 3 * 14 + 10
    assert ks.spline_floats(10, 3, uniform=True) == 42
    assert ks.spline_floats(10, 3, k=5) == 3 * 16 + 10
    assert ks.max_interior_within(52, 3) == 10 and ks.max_interior_within(51, 3) == 9
    assert ks.max_interior_within(42, 3, uniform=True) == 10 and ks.max_interior_within(11, 3) == -1
    # one segment costs what the uniform spline costs; each more: a boundary and a count
    assert sk.density_floats([11], 3) == ks.spline_floats(10, 3, uniform=True)
    assert sk.density_floats([5, 6], 3) == ks.spline_floats(10, 3, uniform=True) + 2
    assert sk.density_floats([5, 6], 3, k=5) == 3 * (11 + 5) + 2
    assert sk.knots_of([0, 10, 40], [2, 3]).tolist() == [5.0, 10.0, 20.0, 30.0]
    assert sk.density_minimum(3) == 12 and sk.density_minimum(3, k=5, per_channel=True) == 20


def test_evenly_spaced():
    assert sk.evenly_spaced([14.0]) and sk.evenly_spaced([10.0, 10.1]) and not sk.evenly_spaced([10.0, 50 / 6])
    X = _signal(400, 3, 1)
    one = sk.DensitySpline([np.array([0.0, 399.0])] * 3, [np.array([10])] * 3, [np.array([c]) for c in range(3)],
                           X, 0)
    assert one.even  # one spacing in every channel
    one.counts = [np.array([10]), np.array([20]), np.array([10])]
    assert not one.even  # the channels' spacings differ: the allocation's choice


def test_density_spline_counts_spends_and_beats_its_start():
    X = _signal(800, 3, 6)
    n, d = X.shape
    budget = 0.08 * n * d
    res = sk.density_spline(X, budget)
    assert res.stored_floats <= budget and res.stored_floats == sk.density_floats(res.counts[0], d)
    assert res.stored_floats > budget - 2 * d - 2  # the budget is spent
    raw = sk.density_spline(X, budget, refine=False)
    assert _sse(X, res.reconstruction) <= _sse(X, raw.reconstruction) * (1 + 1e-12)
    # the reconstruction is the least-squares spline on the segmentation's knots
    knots = sk.knots_of(res.boundaries[0], res.counts[0])
    assert np.allclose(res.reconstruction, ks.evaluate_spline(ks.lsq_spline(X, knots), n))
    pc = sk.density_spline(X, budget, per_channel=True)
    assert pc.stored_floats <= budget
    assert pc.stored_floats == sum(sk.density_floats(c, 1) for c in pc.counts) + d - 1


def test_the_density_follows_the_signal_and_beats_the_uniform_spline():
    """A fast step in a slow drift: more knots at the step, a lower error than evenly spaced knots."""
    t = np.linspace(0.0, 1.0, 1200)
    X = np.c_[np.tanh(40 * (t - 0.6)), np.sin(2 * t)]
    budget = 120
    res = sk.density_spline(X, budget)
    fit = res.fit()
    assert not fit.even and len(res.counts[0]) > 1
    b, c = res.boundaries[0], res.counts[0]
    spacing = np.diff(b) / c
    at_step = np.searchsorted(b, 0.6 * 1199) - 1
    assert spacing[at_step] == spacing.min()
    assert _sse(X, fit.reconstruction) < 0.5 * _sse(X, uniform_lsq(X, budget).reconstruction)


def test_a_table_is_reused_and_checked():
    X = _signal(400, 3, 1)
    table = sk.density_table(X, k=5)
    a = sk.density_spline(X, 90, k=5, table=table)
    b = sk.density_spline(X, 90, k=5)
    assert np.array_equal(a.reconstruction, b.reconstruction)
    with pytest.raises(db.InputError, match="table was not made"):
        sk.density_spline(X, 90, k=3, table=table)


def test_dppla_knot_spline_counts_its_knot_times():
    X = _signal(500, 3, 2)
    fit = sk.dppla_knot_spline(X, 150)
    assert fit.stored_floats == fit.n_keys + 3 * (fit.n_keys + 4) <= 150
    start = sk.dppla_knot_spline(X, 150, refine=False)
    assert _sse(X, fit.reconstruction) <= _sse(X, start.reconstruction) * (1 + 1e-12)


def test_uniform_lsq_and_fitpack_peers():
    X = _signal(400, 3, 7)
    n, d = X.shape
    u = uniform_lsq(X, 150)
    assert u.even and u.stored_floats == d * (u.n_keys + 4) <= 150 < d * (u.n_keys + 5)
    a, b = fitpack(X, 150)
    assert a.stored_floats == b.stored_floats == b.n_keys + d * (b.n_keys + 4) <= 150
    assert _sse(X, b.reconstruction) <= _sse(X, a.reconstruction) * (1 + 1e-9)  # least squares on its knots
    c = fitpack_channels(X, 150)
    assert c.stored_floats <= 150 and c.stored_floats == 2 * c.n_keys + d * 4 + d - 1
    assert uniform_lsq(X, 150, k=5).stored_floats <= 150


def test_reconstruction_errors():
    X = np.zeros((4, 2))
    Y = np.array([[3.0, 4.0], [0, 0], [0, 1], [0, 0]])
    e = reconstruction_errors(X, Y)
    assert e["max_euclid"] == 5.0 and e["max_channel"] == 4.0 and e["sse"] == 26.0
    assert e["rmse"] == pytest.approx(np.sqrt(26 / 4))
    with pytest.raises(db.InputError, match="same shape"):
        reconstruction_errors(X, Y[:3])


def test_lp_refit_lowers_the_lp_norm_on_the_same_knots():
    X = _signal(400, 3, 8)
    n = len(X)
    tau = ks.uniform_interior(n, 20)
    l2 = ks.evaluate_spline(ks.lsq_spline(X, tau), n)
    spl2, _ = ks.lp_refit(X, tau, p=2.0)
    np.testing.assert_allclose(ks.evaluate_spline(spl2, n), l2, atol=1e-12)
    spl4, v4 = ks.lp_refit(X, tau, p=4.0)
    e = lambda Y: np.sqrt(((Y - X) ** 2).sum(axis=1))  # noqa: E731
    assert v4 <= np.mean(e(l2) ** 4) ** 0.25 + 1e-15
    assert v4 == pytest.approx(np.mean(e(ks.evaluate_spline(spl4, n)) ** 4) ** 0.25)
    with pytest.raises(db.InputError, match="p must be"):
        ks.lp_refit(X, tau, p=1.5)


def test_bad_input_names_the_argument():
    X = _signal(300, 3, 0)
    with pytest.raises(db.InputError, match="X has 5 samples"):
        ks.refine_knots(X[:5], [])
    with pytest.raises(db.InputError, match="X has 5 samples"):
        sk.density_spline(X[:5], 100)
    with pytest.raises(db.InputError, match="budget=10"):
        sk.density_spline(X, 10)
    with pytest.raises(db.InputError, match="k must be one of 3, 5"):
        sk.density_spline(X, 100, k=4)
    with pytest.raises(db.InputError, match="grid_step"):
        sk.density_spline(X, 100, grid_step=0)
    with pytest.raises(db.InputError, match="budget=5"):
        uniform_lsq(X, 5)
    with pytest.raises(db.InputError, match="budget=11"):
        fitpack(X, 11)
    with pytest.raises(db.InputError, match="budget=14"):
        sk.dppla_knot_spline(X, 14)
    with pytest.raises(db.InputError, match="interior knots"):
        ks.full_knots([5.0, 3.0], 300)


def _random_curves(rng, d=3, k=5):
    out = []
    for _ in range(d):
        f = np.sort(rng.choice(np.arange(1, 30), k, replace=False))
        e = np.sort(rng.uniform(0, 100, k))[::-1]  # not convex in general
        out.append((f, e))
    return out


def _brute_force(curves, budget):
    best = np.inf
    for combo in itertools.product(*[range(len(f)) for f, _ in curves]):
        if sum(curves[c][0][i] for c, i in enumerate(combo)) <= budget:
            best = min(best, sum(curves[c][1][i] for c, i in enumerate(combo)))
    return best


@pytest.mark.parametrize("seed", range(20))
def test_allocations_within_budget_and_exact_matches_brute_force(seed):
    rng = np.random.default_rng(seed)
    curves = _random_curves(rng)
    budget = float(rng.integers(sum(int(f.min()) for f, _ in curves), 60))
    best = _brute_force(curves, budget)
    for fn in (al.allocate_exact, al.allocate_lagrangian, al.allocate_greedy):
        ch, sse, fl = fn(curves, budget)
        assert fl <= budget and fl == sum(curves[c][0][i] for c, i in enumerate(ch))
        assert sse == pytest.approx(sum(curves[c][1][i] for c, i in enumerate(ch))) and sse >= best - 1e-9
    assert al.allocate_exact(curves, budget)[1] == pytest.approx(best)


def test_greedy_and_lagrangian_on_convex_curves():
    f = np.arange(1, 13)
    curves = [(f, s * 100.0 / f) for s in (1.0, 3.0, 0.5)]  # convex, decreasing
    for budget in (3, 10, 17, 25, 36):
        best = _brute_force(curves, budget)
        assert al.allocate_greedy(curves, budget)[1] == pytest.approx(best)
        assert al.allocate_lagrangian(curves, budget)[1] >= best - 1e-9


def test_allocation_bad_input():
    curves = [(np.array([2, 4]), np.array([5.0, 1.0]))] * 2
    with pytest.raises(db.InputError, match="budget=3"):
        al.allocate_exact(curves, 3)
    with pytest.raises(db.InputError, match=r"curves\[0\]"):
        al.allocate_exact([(np.array([1, 2]), np.array([1.0]))], 5)


def test_per_channel_keys_give_the_busy_channel_more_keys():
    rng = np.random.default_rng(0)
    t = np.linspace(0, 1, 300)
    X = np.column_stack([np.sin(8 * t), 0.01 * t, np.tanh(20 * (t - 0.5))]) + 1e-4 * rng.standard_normal((300, 3))
    fit = al.per_channel_keys(X, 90)
    Ms = [int(v) for v in fit.setting[3:-1].split(",")]
    assert fit.stored_floats == sum(2 * M for M in Ms) + 2 <= 90
    assert Ms[1] < Ms[2]  # the nearly straight channel gets fewer keys
    assert al.per_channel_keys(X, 120, curve="bezier").stored_floats <= 120
    with pytest.raises(db.InputError, match="budget=10"):
        al.per_channel_keys(X, 10)


@pytest.mark.parametrize("k", [3, 5])
def test_density_spline_never_worse_than_the_uniform_spline_of_its_floats(k):
    from dppla_bench.compression.peers import uniform_lsq

    for seed, share in ((0, 0.05), (3, 0.2), (5, 0.3)):
        X = _signal(500, 3, seed)
        budget = share * X.size
        res = sk.density_spline(X, budget, k=k)
        u = uniform_lsq(X, budget, k=k)
        assert _sse(X, res.reconstruction) <= _sse(X, u.reconstruction) * (1 + 1e-9)
        assert res.stored_floats <= budget


def test_groups_of_points_share_knots_within_and_count_their_floats():
    """group_size=3: one segmentation per point (three coordinates), the same floats rule as per channel."""
    X = np.c_[_signal(600, 3, 2), 0.5 * _signal(600, 3, 3)[:, ::-1]]
    n, d = X.shape
    groups = sk.channel_groups(d, group_size=3)
    assert [g.tolist() for g in groups] == [[0, 1, 2], [3, 4, 5]]
    assert [g.tolist() for g in sk.channel_groups(d, per_channel=True)] == [[c] for c in range(d)]
    assert sk.density_minimum(d, group_size=3) == d * 4 + 1
    res = sk.density_spline(X, 0.08 * n * d, group_size=3)
    assert [c.tolist() for c in res.channels] == [g.tolist() for g in groups]
    assert res.stored_floats <= 0.08 * n * d
    assert res.stored_floats == sum(sk.density_floats(c, 3) for c in res.counts) + 1
    with pytest.raises(db.InputError, match="must divide"):
        sk.channel_groups(d, group_size=4)
    with pytest.raises(db.InputError, match="table was not made"):
        sk.density_spline(X, 0.08 * n * d, group_size=3, table=sk.density_table(X))
