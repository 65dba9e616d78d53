"""One entry point for the keys of every method and curve: ``select_targets(..., curve=...)``.

The smooth keys against the keys of the former ``select_smooth`` and against each
method's own ``select`` on the curve's cost; the baselines' curve invariance; the
error-bounded mode of every curve; the checks on every path, with clear messages.
"""

import dataclasses
import itertools
import warnings
from pathlib import Path

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.keys.error_bounded import fewest_targets
from dppla_bench.keys.reconstruct import derivative, derivative_min_samples, make_keys, stored_floats
from dppla_bench.keys.selection import choose_targets
from dppla_bench.methods import SPECS, exact_method, names
from naive import bezier_segment, hermite_segment

SMOOTH = [name for name, spec in SPECS.items() if spec.smooth]
BASELINES = names("baseline")
CURVES = ("linear", "bezier", "hermite")


def walk(seed, n=80, d=2):
    return np.cumsum(np.random.default_rng(seed).normal(size=(n, d)), axis=0)


#: ``select_smooth(X, M, curve)`` (the exact method) before it was folded into ``select_targets``
BEFORE = Path(__file__).parent / "data" / "select_smooth_before.txt"


def _before():
    """``{(input, curve, M): targets}`` from :data:`BEFORE`."""
    out = {}
    for line in BEFORE.read_text().splitlines():
        if line and not line.startswith("#"):
            case, targets = line.split(": ")
            name, curve, M = case.split()
            out[(name, curve, int(M))] = [int(t) for t in targets.split()]
    return out


def named(name):
    if name == "reach":
        return db.make_gesture("reach", n_samples=150, seed=4, noise_mm=0.5).X
    return walk(int(name[-1]))


@pytest.mark.parametrize("case", sorted(_before()), ids=str)
def test_smooth_keys_are_those_of_select_smooth(case):
    name, curve, M = case
    assert db.select_targets(named(name), M, curve=curve).tolist() == _before()[case]


@pytest.mark.parametrize("method", SMOOTH)
@pytest.mark.parametrize("curve", ["bezier", "hermite"])
def test_smooth_keys_are_the_method_own_select_on_the_curve_cost(method, curve):
    """Bit-identical to the method's ``select`` called directly on the centred samples
    with the curve's name and the derivative per sample (what ``select_smooth`` did)."""
    for seed in range(3):
        X = walk(seed, n=120, d=1 + seed) * 10.0 ** (seed - 1) + 5.0 * seed
        fs = 60.0 * (seed + 1)
        V = None if seed == 1 else np.gradient(X, axis=0) * fs
        Xc = np.ascontiguousarray(X - X.mean(axis=0))
        Vs = np.ascontiguousarray(derivative(X, V, fs) / fs) if curve == "hermite" else None
        for M in (3, 9, 40, 119):
            want = SPECS[method].select(Xc, M, curve=curve, V=Vs)
            got = db.select_targets(X, M, method, curve=curve, V=V, fs=fs)
            assert got.dtype == np.int64 and np.array_equal(got, want)


@pytest.mark.parametrize("method", BASELINES)
def test_a_baseline_picks_the_same_targets_whatever_the_kind(method):
    g = db.make_gesture("draw", n_samples=300, seed=1, noise_mm=0.5)
    for M in (3, 30, 120):
        linear = db.select_targets(g.X, M, method, fs=g.fs)
        for curve in CURVES[1:]:
            assert np.array_equal(db.select_targets(g.X, M, method, curve=curve, fs=g.fs), linear)


def test_the_sampling_rate_reaches_the_methods_that_take_it():
    g = db.make_gesture("reach", n_samples=300, seed=2, noise_mm=0.5)
    Xc = np.ascontiguousarray(g.X - g.X.mean(axis=0))
    for fs in (60.0, 120.0, 250.0):
        want = SPECS["curvature_extrema"].select(Xc, 25, fs=fs)
        assert np.array_equal(db.select_targets(g.X, 25, "curvature_extrema", fs=fs), want)


@pytest.mark.parametrize("method", [exact_method(), "dppla_reduced", "douglas_peucker"])
@pytest.mark.parametrize("curve", CURVES)
def test_max_error_of_every_curve_is_met_and_one_key_fewer_is_not(method, curve):
    g = db.make_gesture("reach", n_samples=300, seed=6, noise_mm=0.5)
    n = len(g.X)
    for e in (2e-3, 5e-4):
        t = db.select_targets(g.X, max_error=e, method=method, curve=curve)
        assert db.interpolation_error(g.X, t, curve) <= e * e * n
        M = len(t)
        if M > 2:
            fewer = db.select_targets(g.X, M - 1, method, curve=curve)
            assert db.interpolation_error(g.X, fewer, curve) > e * e * n


def _fewest(X, level):
    """The global fewest targets with a linear SSE at most ``level``, by brute force."""
    n = len(X)
    for M in range(2, n + 1):
        for inner in itertools.combinations(range(1, n - 1), M - 2):
            t = np.array((0, *inner, n - 1))
            if db.interpolation_error(X, t) <= level:
                return M
    return n


@pytest.mark.parametrize("prune", [True, False])
@pytest.mark.parametrize("seed", range(5))
def test_the_exact_method_is_certified_with_its_options_passed(prune, seed):
    """Options do not turn the certificate off: ``prune`` does not change the optimum."""
    rng = np.random.default_rng(40 + seed)
    n = int(rng.integers(6, 10))
    X = rng.normal(size=(n, 2))
    for level in rng.uniform(0.05, 1.0, size=3) * db.interpolation_error(X, [0, n - 1]):
        e = np.sqrt(level / n)
        t, info = fewest_targets(X, e, exact_method(), prune=prune)
        assert info["certified"] and info["infeasible_up_to"] == len(t) - 1
        assert len(t) == _fewest(X, e * e * n)
        assert np.array_equal(db.select_targets(X, max_error=e, prune=prune), t)


def test_certification_follows_the_spec_role_not_the_name(monkeypatch):
    X = np.array([-0.455, 1.083, -0.518, 0.893, -1.092, 0.36])[:, None]  # non-monotone: needs the bound
    e = np.sqrt(db.interpolation_error(X, db.select_targets(X, 4)) * (1 + 1e-9) / len(X))
    assert len(db.select_targets(X, max_error=e)) == 4
    name = exact_method()
    monkeypatch.setitem(SPECS, name, dataclasses.replace(SPECS[name], role="relaxed"))
    t, info = fewest_targets(X, e, name)
    assert not info["certified"] and len(t) == 6  # the search alone: 5 fails, 4 is never tried


def test_choose_targets_says_optimal_from_the_spec():
    g = db.make_gesture("reach", n_samples=200, seed=3, noise_mm=0.5)
    for method in SPECS:
        for curve in CURVES:
            t, info = choose_targets(g.X, n_targets=20, method=method, curve=curve)
            assert np.array_equal(t, db.select_targets(g.X, 20, method, curve=curve))
            assert info["optimal"] == (SPECS[method].role == "exact") and info["curve"] == curve
            assert np.isclose(info["sse"], db.interpolation_error(g.X, t, curve), rtol=0, atol=0)


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
def test_the_options_are_checked_on_the_smooth_path(curve):
    X = walk(0, n=60)
    with pytest.raises(db.InputError, match=r"^dppla_window: w must be a finite number > 1; got -1$"):
        db.select_targets(X, 10, "dppla_window", curve=curve, w=-1)
    with pytest.raises(db.InputError, match=r"^dppla_nested: max_iter must be an integer >= 0; got -2$"):
        db.select_targets(X, 10, "dppla_nested", curve=curve, max_iter=-2)
    with pytest.raises(db.InputError, match=r"^method 'dppla_reduced' has no option 'window'"):
        db.select_targets(X, 10, "dppla_reduced", curve=curve, window=3)
    with pytest.raises(db.InputError, match=r"^dppla_window: w must be"):
        db.select_targets(X, max_error=0.1, method="dppla_window", curve=curve, w=0.5)


def test_a_bad_curve_or_method_is_named_in_every_entry():
    X = walk(1, n=40)
    t = np.array([0, 20, 39])
    words = r"^curve must be one of linear, bezier, hermite; got "
    for call in (lambda k: db.select_targets(X, 5, curve=k),
                 lambda k: db.select_targets(X, max_error=1.0, curve=k),
                 lambda k: db.interpolation_error(X, t, k), lambda k: db.reconstruct(X, t, k),
                 lambda k: make_keys(X, t, k), lambda k: stored_floats(k, 5, 2)):
        for bad in ("spline", 0, None):
            with pytest.raises(db.InputError, match=words):
                call(bad)
    with pytest.raises(db.InputError, match=r"^method must be one of dppla, .*; got 'dpla'$"):
        db.select_targets(X, 5, "dpla", curve="bezier")


def test_hermite_keys_of_a_short_input_name_x_and_the_minimum_length():
    assert derivative_min_samples(120.0) == 25 and derivative_min_samples(60.0) == 13
    short = walk(2, n=10)
    words = r"^X has 10 samples: the Hermite derivative estimate at fs=120 Hz .* needs at least 25; give V"
    for call in (lambda: db.select_targets(short, 4, curve="hermite"),
                 lambda: db.select_targets(short, max_error=0.1, curve="hermite"),
                 lambda: db.reconstruct(short, [0, 5, 9], "hermite"),
                 lambda: db.interpolation_error(short, [0, 5, 9], "hermite")):
        with pytest.raises(db.InputError, match=words):
            call()
    V = np.gradient(short, axis=0) * 120.0  # with the derivative given, any length works
    t = db.select_targets(short, 4, curve="hermite", V=V)
    assert len(t) == 4 and db.reconstruct(short, t, "hermite", V=V).shape == short.shape
    for fs in (60.0, 120.0):  # the minimum length is enough, one fewer is not
        need = derivative_min_samples(fs)
        assert len(db.select_targets(walk(3, n=need), 5, curve="hermite", fs=fs)) == 5
        with pytest.raises(db.InputError, match=f"needs at least {need}"):
            db.select_targets(walk(3, n=need - 1), 5, curve="hermite", fs=fs)


def test_the_curve_error_is_the_reconstruction_error():
    """``interpolation_error`` of each curve against the segments summed directly."""
    X = walk(4, n=50, d=3)
    t = np.array([0, 3, 4, 17, 30, 31, 49])
    V = np.random.default_rng(4).normal(size=X.shape)
    pairs = list(zip(t[:-1], t[1:]))
    bez = sum(bezier_segment(X, a, b)[0] for a, b in pairs if b - a > 1)
    her = sum(hermite_segment(X, V / 50.0, a, b) for a, b in pairs)
    assert np.isclose(db.interpolation_error(X, t, "bezier"), bez, rtol=1e-9)
    assert np.isclose(db.interpolation_error(X, t, "hermite", V=V, fs=50.0), her, rtol=1e-9)


# ---- #27: one word per idea; the old keywords still work, with a warning ------------------

def test_the_old_keywords_still_work_and_name_the_new_ones():
    X = walk(5, n=60, d=2)
    calls = [  # (old call, new call, the new keyword the warning names)
        (lambda: db.select_targets(X, 6, kind="bezier"), lambda: db.select_targets(X, 6, curve="bezier"), "curve="),
        (lambda: db.select_targets(X, max_error=0.05, max_error_kind="max"),
         lambda: db.select_targets(X, max_error=0.05, error_norm="max"), "error_norm="),
        (lambda: fewest_targets(X, 0.05, kind="bezier")[0], lambda: fewest_targets(X, 0.05, curve="bezier")[0],
         "curve="),
        (lambda: db.reconstruct(X, [0, 30, 59], kind="bezier"), lambda: db.reconstruct(X, [0, 30, 59], "bezier"),
         "curve="),
        (lambda: db.interpolation_error(X, [0, 30, 59], kind="bezier"),
         lambda: db.interpolation_error(X, [0, 30, 59], curve="bezier"), "curve="),
        (lambda: stored_floats(kind="bezier", n_targets=5, n_dims=2), lambda: stored_floats("bezier", 5, 2), "curve="),
        (lambda: make_keys(X, [0, 59], kind="bezier").handles, lambda: make_keys(X, [0, 59], curve="bezier").handles,
         "curve="),
        (lambda: names(kind="exact"), lambda: names(role="exact"), "role="),
        (lambda: SPECS["dppla"].kind, lambda: SPECS["dppla"].role, "MethodSpec.role"),
        (lambda: make_keys(X, [0, 59], "hermite").kind, lambda: make_keys(X, [0, 59], "hermite").curve, "Keys.curve"),
    ]
    for old, new, word in calls:
        with pytest.warns(DeprecationWarning, match=f"deprecated; use {word}") as record:
            got = old()
        assert record[0].filename == __file__  # the warning points at the caller's line
        assert np.array_equal(np.asarray(got), np.asarray(new()))


def test_an_old_and_a_new_keyword_together_are_refused():
    X = walk(5, n=60, d=2)
    for call in (lambda: db.select_targets(X, 6, kind="bezier", curve="bezier"),
                 lambda: db.select_targets(X, max_error=0.1, max_error_kind="max", error_norm="rms"),
                 lambda: db.reconstruct(X, [0, 59], "linear", kind="linear")):  # the new one by position
        with pytest.raises(db.InputError, match=r"give (curve|error_norm)= only \((kind|max_error_kind)= is its "
                                                r"old name\); got both"):
            call()


def test_the_new_keywords_warn_nothing():
    X = walk(5, n=60, d=2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        db.select_targets(X, 6, curve="hermite", V=np.gradient(X, axis=0))
        db.select_targets(X, max_error=0.1, error_norm="max", curve="linear")
        db.reconstruct(X, [0, 30, 59], curve="bezier")
        choose_targets(X, n_targets=5, curve="bezier", error_norm="rms")
