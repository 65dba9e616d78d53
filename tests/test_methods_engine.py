"""The exact engine against slow references: brute force, the textbook DP, the plain DP.

The engine is called directly (``_engine.solve``), so that it runs even where the
selection API would pick the plain DP for speed.
"""

import itertools

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.methods._kernels import exact as ex
from dppla_bench.methods._kernels import lagrange as lg
from dppla_bench.methods._kernels.costs import total_error
from dppla_bench.methods._kernels.relaxed import adjust_count
from dppla_bench.methods import _engine, dppla
from dppla_bench.methods.costs import cost_args
from naive import brute_force, direct_error, greedy_count, penalised_optimum, segment_costs, slow_dp

KINDS = ("walk", "sine", "steps", "repeated", "offset", "constant")


def signal(kind, n, d, seed):
    """Test signals: random walks, sines, steps with outliers, repeated samples, far
    from the origin (1e4 m), constant."""
    rng = np.random.default_rng(seed)
    if kind == "walk":
        return np.cumsum(rng.normal(size=(n, d)), axis=0)
    if kind == "sine":
        t = np.arange(n)[:, None] / (5.0 + 3.0 * np.arange(d))
        return np.sin(t) + 1e-3 * rng.normal(size=(n, d))
    if kind == "steps":
        X = np.repeat(rng.normal(size=(n // 7 + 1, d)), 7, axis=0)[:n]
        spikes = rng.choice(n, max(1, n // 15), replace=False)
        X[spikes] += 5.0 * rng.normal(size=(len(spikes), d))
        return X
    if kind == "repeated":
        return np.repeat(np.cumsum(rng.normal(size=(n // 3 + 1, d)), axis=0), 3, axis=0)[:n]
    if kind == "offset":
        return 1e4 + 0.01 * np.cumsum(rng.normal(size=(n, d)), axis=0)
    return np.full((n, d), 2.5)


def engine(X, M, max_len=None):
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    args = cost_args(Xc)
    t, err = _engine.solve(args, M, max_len or len(X))
    assert t is not None and len(t) == M and t[0] == 0 and t[-1] == len(X) - 1 and np.all(np.diff(t) > 0)
    assert np.isclose(err, total_error(*args, t), rtol=1e-12, atol=0)
    return t


def plain(X, M, max_len=None):
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    return dppla.plain(cost_args(Xc), M, max_len or len(X))


@pytest.mark.parametrize("seed", range(10))
def test_engine_equals_brute_force(seed):
    kind = KINDS[seed % len(KINDS)]
    rng = np.random.default_rng(seed)
    n = int(rng.integers(5, 13))
    X = signal(kind, n, int(rng.integers(1, 5)), seed)
    for M in range(3, n):
        best, _ = brute_force(X, M)
        assert np.isclose(direct_error(X, engine(X, M)), best, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("kind", KINDS)
def test_engine_equals_the_textbook_dp(kind):
    n = 160
    X = signal(kind, n, 3, 7)
    for M in (3, 17, 55, 120):
        assert np.isclose(direct_error(X, engine(X, M)), slow_dp(X, M), rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("kind", KINDS[:5])
@pytest.mark.parametrize("n", [400, 1500])
def test_engine_returns_the_targets_of_the_plain_dp(kind, n):
    X = signal(kind, n, 3, n)
    for rate in (0.5, 0.8, 0.95):
        M = db.budget(n, rate)
        assert np.array_equal(engine(X, M), plain(X, M))


@pytest.mark.parametrize("kind", ["walk", "sine", "steps"])
def test_capped_segments_equal_the_capped_textbook_dp(kind):
    n, M = 150, 20
    X = signal(kind, n, 2, 3)
    for cap in (8, 12, 30):
        t = engine(X, M, cap)
        assert np.diff(t).max() <= cap
        assert np.isclose(direct_error(X, t), slow_dp(X, M, cap), rtol=1e-9, atol=1e-9)
        assert np.array_equal(t, plain(X, M, cap))


def test_selection_api_uses_the_engine_and_the_plain_dp_alike():
    X = signal("walk", 3000, 3, 1)
    for M in (20, 600, 1500):
        a = db.select_targets(X, M)
        assert np.array_equal(a, db.select_targets(X, M, prune=False))


def test_penalised_dps_match_the_dense_reference():
    X = signal("walk", 60, 2, 5)
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    args = cost_args(Xc)
    cand = np.arange(60)
    R = lg.build_set(*args, cand, np.zeros(60, np.int64))
    cost = segment_costs(X)
    for lam in (0.0, 0.3, 4.0, 50.0):
        F, cnt, arg = lg.forward(*R, lam)
        G, gcnt = lg.backward(*R, lam)
        assert np.isclose(F[-1], penalised_optimum(X, lam), rtol=1e-9)
        assert np.isclose(G[0], F[-1], rtol=1e-12)
        chain = lg.chain(arg)
        assert len(chain) - 1 == cnt[-1] == gcnt[0]
        assert np.isclose(sum(cost[a, b] + lam for a, b in zip(chain[:-1], chain[1:])), F[-1], rtol=1e-9)
        for i in range(1, 60):  # F by its definition, G by the reversed signal
            assert np.isclose(F[i], penalised_optimum(X[: i + 1], lam), rtol=1e-9, atol=1e-12)
        assert np.isclose(G[17], penalised_optimum(X[17:], lam), rtol=1e-9, atol=1e-12)


def _dense(args, cand):
    """Every segment over the candidates, its cost computed (the unpruned reference)."""
    return lg.build_set(*args, cand, np.zeros(len(cand), np.int64))


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("cost_kind", ["linear", "bezier", "hermite"])
def test_pruned_penalised_dps_equal_the_dps_over_every_segment(seed, cost_kind):
    """The exact F and G over every segment, pruned by the fit bound, on rough walks
    (where the bound is loosest), all samples or a candidate subset, capped or not:
    the same values as the forward and backward DPs over the full segment set."""
    rng = np.random.default_rng(300 + seed)
    n = int(rng.integers(60, 200))
    X = np.cumsum(rng.normal(size=(n, 3)), axis=0)
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    args = cost_args(Xc, cost_kind, np.gradient(Xc, axis=0) if cost_kind == "hermite" else None)
    cand = np.arange(n, dtype=np.int64)
    if seed % 2:
        cand = np.unique(np.r_[0, rng.choice(np.arange(1, n - 1), n // 2, replace=False), n - 1])
    span = len(cand) if seed < 4 else 12
    R = lg.build_set(*args, cand, np.maximum(np.arange(len(cand)) - span, 0))
    e = float(total_error(*args, cand[np.round(np.linspace(0, len(cand) - 1, 10)).astype(np.int64)]))
    none = (np.zeros(0, np.int64), np.zeros(0))
    W = lg.build_set(*args, cand, np.maximum(np.arange(len(cand)) - 5, 0))  # costs read from it
    for lam, known in zip((0.0, 0.1 * e / 9, e / 9, 10.0 * e / 9), (none, (W[0], W[2])) * 2):
        F, cnt, arg, H = ex.pruned_forward(*args, cand, span, lam, 0.0, *known)
        G, HG = ex.pruned_backward(*args, cand, span, lam, 0.0, *known)
        Fr, cr, _ = lg.forward(*R, lam)
        Gr, _ = lg.backward(*R, lam)
        assert np.allclose(F, Fr, rtol=1e-12, atol=1e-12 * e)
        assert np.allclose(G, Gr, rtol=1e-12, atol=1e-12 * e)
        assert cnt[-1] == cr[-1] and len(lg.chain(arg)) - 1 == cnt[-1]
        assert np.all(H <= F + 1e-12 * e) and np.all(HG <= G + 1e-12 * e)


@pytest.mark.parametrize("seed", range(6))
def test_reach_starts_keep_every_segment_the_reduced_costs_keep(seed):
    """The rows cut by the fit bound hold every segment of the full set that passes
    the reduced-cost test at the same penalty and threshold (rough walks)."""
    rng = np.random.default_rng(400 + seed)
    n = int(rng.integers(60, 200))
    X = np.cumsum(rng.normal(size=(n, 2)), axis=0)
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    args = cost_args(Xc)
    cand = np.arange(n, dtype=np.int64)
    R = _dense(args, cand)
    M = max(3, n // 10)
    ub = 1.01 * float(total_error(*args, dppla.plain(args, M, n)))
    kept = 0
    for lam in (0.3 * ub / M, ub / M, 3.0 * ub / M):
        _, _, _, H = ex.pruned_forward(*args, cand, n, lam, 0.0, np.zeros(0, np.int64), np.zeros(0))
        G, _ = ex.pruned_backward(*args, cand, n, lam, 0.0, np.zeros(0, np.int64), np.zeros(0))
        thr = ub + lam * (M - 1)
        starts = ex.reduced_starts(*args, cand, np.zeros(n, np.int64), H, G, lam, thr, 0.0)
        F = lg.forward(*R, lam)[0]
        Gr = lg.backward(*R, lam)[0]
        ptr, pred, _ = lg.reduced_filter(*R, F, Gr, lam, thr * (1 - 1e-12))
        for i in range(1, n):
            assert np.all(pred[ptr[i] : ptr[i + 1]] >= starts[i])
        kept += np.sum(np.arange(n) - starts)
    assert kept < 0.8 * 3 * n * (n - 1) / 2  # it prunes


@pytest.mark.parametrize("seed", range(5))
def test_engine_on_rough_walks_equals_the_unpruned_dp(seed, monkeypatch):
    """Rough random walks (the reach bound's hard case) at the benchmark's rate and
    others: the engine returns the plain (unpruned) DP's targets and optimum. The
    reduced-cost cut over every segment runs on every problem (at these sizes the
    engine would skip it: the fit bound keeps few segments beyond the window)."""
    monkeypatch.setattr(_engine, "REACH_FACTOR", 0.0)
    calls = []
    reach = _engine.reach_starts
    monkeypatch.setattr(_engine, "reach_starts", lambda *a: calls.append(1) or reach(*a))
    rng = np.random.default_rng(500 + seed)
    n = int(rng.integers(60, 201))
    X = np.cumsum(rng.normal(size=(n, 3)), axis=0)
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    args = cost_args(Xc)
    for M in sorted({3, max(3, n // 10), n // 5, n // 2}):
        t = engine(X, M)
        assert np.array_equal(t, plain(X, M))
        if seed == 0 and M <= n // 5:
            assert np.isclose(direct_error(X, t), slow_dp(X, M), rtol=1e-9, atol=1e-9)
    if seed == 0:  # a short one against brute force
        X = X[:14]
        for M in (3, 4, 6):
            assert np.isclose(direct_error(X, engine(X, M)), brute_force(X, M)[0], rtol=1e-9, atol=1e-12)
    assert calls


@pytest.mark.parametrize("seed", range(4))
def test_fewest_within_on_rough_walks_equals_the_plain_dp_count_by_count(seed, monkeypatch):
    """The error-bounded search on rough walks (its segment set cut by the reduced
    costs over every segment, forced at these sizes): the fewest targets whose
    optimum is within the limit, by the plain DP for every count."""
    monkeypatch.setattr(_engine, "REACH_FACTOR", 0.0)
    calls = []
    starts = _engine.ex.reduced_starts
    monkeypatch.setattr(_engine.ex, "reduced_starts", lambda *a: calls.append(1) or starts(*a))
    rng = np.random.default_rng(600 + seed)
    n = int(rng.integers(60, 150))
    X = np.cumsum(rng.normal(size=(n, 3)), axis=0)
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    args = cost_args(Xc)
    opt = {M: float(total_error(*args, dppla.plain(args, M, n))) for M in range(2, n + 1)}
    for share in (0.02, 0.1, 0.3):
        limit = share * opt[3]
        t, err, proved = _engine.fewest_within(args, limit)
        fewest = min(M for M in opt if opt[M] <= limit)
        assert len(t) == fewest and proved == fewest - 1
        assert err <= limit and np.isclose(err, opt[fewest], rtol=1e-9, atol=1e-12)
    assert calls


@pytest.mark.parametrize("seed", range(4))
def test_pruning_keeps_every_segment_and_layer_of_every_good_solution(seed):
    """Every solution whose error is within the bound survives, segment and state."""
    kind = ("walk", "steps", "sine", "repeated")[seed]
    n, M = 12, 5
    X = signal(kind, n, 2, seed)
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    args = cost_args(Xc)
    p = _engine.prune(args, M, n)
    ptr, pred, _ = p.C
    kept = {(int(pred[q]), i) for i in range(n) for q in range(ptr[i], ptr[i + 1])}
    cost = segment_costs(X)
    good = 0
    for inner in itertools.combinations(range(1, n - 1), M - 2):
        t = (0, *inner, n - 1)
        if sum(cost[a, b] for a, b in zip(t[:-1], t[1:])) <= p.bound.ub * (1 + 1e-9):
            good += 1
            assert all((a, b) in kept for a, b in zip(t[:-1], t[1:]))
            assert all(p.lo[i] <= m <= p.hi[i] for m, i in enumerate(t, start=1))
    assert good >= 1


def test_count_ranges_match_enumeration():
    rng = np.random.default_rng(2)
    N = 9
    pairs = [(j, i) for i in range(1, N) for j in range(i) if j == i - 1 or rng.random() < 0.4]
    ptr = np.zeros(N + 1, np.int64)
    pred = []
    for i in range(N):
        js = sorted((j for j, b in pairs if b == i), reverse=True)
        pred += js
        ptr[i + 1] = ptr[i] + len(js)
    fmin, fmax, gmin, gmax = lg.count_ranges(ptr, np.array(pred, np.int64))
    succ = {j: [b for a, b in pairs if a == j] for j in range(N)}

    def counts(a, b):  # segment counts of every chain from a to b
        if a == b:
            return {0}
        return {1 + c for s in succ[a] if s <= b for c in counts(s, b)}

    for i in range(N):
        f, g = counts(0, i), counts(i, N - 1)
        assert (fmin[i], fmax[i]) == (min(f), max(f))
        assert (gmin[i], gmax[i]) == (min(g), max(g))


@pytest.mark.parametrize("seed", range(30))
def test_count_adjustment_equals_the_greedy_reference(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(5, 60))
    X = signal(("walk", "sine")[seed % 2], n, 2, seed)  # no exact ties: one greedy path
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    k = int(rng.integers(2, n + 1))
    t = np.unique(np.r_[0, rng.choice(np.arange(1, n - 1), k - 2, replace=False), n - 1]).astype(np.int64)
    M = int(rng.integers(2, n + 1))
    got = adjust_count(*cost_args(Xc), t, M, np.zeros(0, bool))
    want = greedy_count(X, t, M)
    assert len(got) == M
    assert np.isclose(direct_error(X, got), direct_error(X, want), rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("kind", ["walk", "sine", "steps"])
def test_lower_bound_is_below_the_optimum_and_often_equal(kind):
    X = signal(kind, 300, 3, 11)
    tight = 0
    for M in (5, 30, 80, 150, 240):
        exact = direct_error(X, db.select_targets(X, M))
        bound = db.lower_bound(X, M)
        assert 0 <= bound <= exact * (1 + 1e-9) + 1e-12
        tight += bound >= exact * (1 - 1e-9)
    assert tight >= 1


def test_offset_and_units_do_not_change_the_optimum():
    X = signal("walk", 2000, 3, 4) * 0.01
    M = 300
    e0 = direct_error(X, engine(X, M))
    assert np.isclose(direct_error(X, engine(X + 1e4, M)), e0, rtol=1e-6)
    assert np.isclose(direct_error(X, engine(X * 1e-3, M)), e0, rtol=1e-9)


@pytest.mark.parametrize("seed", range(4))
def test_engine_on_a_candidate_subset_equals_brute_force_over_it(seed):
    rng = np.random.default_rng(40 + seed)
    n = 16
    X = signal(("walk", "sine", "steps", "repeated")[seed], n, 2, seed)
    cand = np.unique(np.r_[0, rng.choice(np.arange(1, n - 1), 9, replace=False), n - 1])
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    for M in (3, 5, 8):
        t, err = _engine.solve(cost_args(Xc), M, len(cand), cand)
        assert np.all(np.isin(t, cand)) and len(t) == M
        best, _ = brute_force(X, M, candidates=cand)
        assert np.isclose(direct_error(X, t), best, rtol=1e-9, atol=1e-12)


def test_a_segment_set_too_large_gives_way_to_the_plain_dp(monkeypatch):
    X = signal("walk", 500, 3, 8)
    M = 60
    want = plain(X, M)
    monkeypatch.setattr(_engine, "MAX_SEGMENTS", 1000)
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    assert _engine.solve(cost_args(Xc), M, 500)[0] is None
    assert np.array_equal(db.select_targets(X, M), want)
    assert db.lower_bound(X, M) == 0.0


def test_nested_levels_have_a_constant_ratio_within_the_option():
    from dppla_bench.methods.dppla_nested import level_sizes

    for n, M, ratio in ((100000, 5000, 4.0), (100000, 20000, 4.0), (1000, 500, 4.0), (10**6, 3, 3.0)):
        sizes = [n] + level_sizes(n, M, ratio)
        steps = np.array(sizes[:-1]) / np.array(sizes[1:])
        assert sizes[-1] == M and np.all(np.diff(sizes) < 0)
        assert np.all(steps <= ratio * 1.01) and np.ptp(steps) <= 0.1 * steps.max()  # rounding at small N


def test_every_kernel_takes_its_compile_flags_from_the_config():
    """No ``@njit`` under ``_kernels`` hard-codes a flag: each names a value of
    ``_kernels.config`` (and the cost kernels never use fast-math)."""
    import ast
    from pathlib import Path

    from dppla_bench.methods._kernels import config

    root = Path(config.__file__).parent
    seen = 0
    for path in sorted(root.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.FunctionDef):
                continue
            for dec in node.decorator_list:
                name = dec.func.id if isinstance(dec, ast.Call) else getattr(dec, "id", None)
                if name != "njit":
                    continue
                assert isinstance(dec, ast.Call), f"{path.name}:{node.name}: bare @njit"
                seen += 1
                for kw in dec.keywords:
                    assert isinstance(kw.value, ast.Name) and hasattr(config, kw.value.id), (
                        f"{path.name}:{node.name}: {kw.arg} is not a config value")
                    if kw.arg == "fastmath":
                        assert path.name == "exact.py" and node.name == "_minplus", f"{path.name}:{node.name}"
    assert seen > 30
