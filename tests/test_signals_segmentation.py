"""Segmentation: levels, weighted kappa, boundaries."""

import numpy as np
import pytest

from dppla_bench.data.gestures import make_gesture
from dppla_bench.signals.kinematics import kinematics
from dppla_bench.signals.preprocess import lowpass
from dppla_bench.signals.correlation import TimeBlocks
from dppla_bench.signals.kinematics import target_kinematics
from dppla_bench.signals.segmentation import (
    LEVELS,
    agreement,
    boundary_scores,
    codings,
    kappa_replicates,
    key_density,
    moving,
    product_boundaries,
    quantize,
    straightness,
    turning_rate,
    velocity_boundaries,
    weighted_kappa,
)


def test_seven_equal_frequency_levels():
    v = np.arange(70.0)[::-1]
    c = quantize(v)
    assert [name for name, _, _ in LEVELS] == ["black", "blue", "cyan", "green", "yellow", "magenta", "red"]
    assert np.array_equal(np.bincount(c), [10] * 7)
    assert c[0] == 6 and c[-1] == 0  # highest value in the top level
    assert np.all(np.diff(c[::-1]) >= 0)
    w = quantize(np.r_[np.nan, v, np.inf])
    assert w[0] == -1 and w[-1] == -1


def test_weighted_kappa_by_hand():
    # 3 levels, 10 pairs: observed table O and expected E from its margins
    a = np.array([0, 0, 0, 1, 1, 1, 2, 2, 2, 2])
    b = np.array([0, 0, 1, 1, 1, 2, 2, 2, 2, 0])
    # O: (0,0)=2 (0,1)=1 (1,1)=2 (1,2)=1 (2,2)=3 (2,0)=1; weights |i-j|/2
    # sum w O = (1*0.5 + 1*0.5 + 1*1.0) / 10 = 0.2
    # rows 0.3 0.3 0.4, cols 0.3 0.3 0.4; sum w E = 0.5*(2*.09 + 2*.12) + 1.0*(2*.12) = 0.45
    assert np.isclose(weighted_kappa(a, b, 3), 1 - 0.2 / 0.45)
    assert np.isclose(weighted_kappa(a, a, 3), 1.0)


def test_agreement_of_identical_and_reversed_products():
    p = np.random.default_rng(0).lognormal(size=200)
    same = agreement(p, p)
    assert same["share_same"] == 1.0 and np.isclose(same["kappa_w"], 1.0) and np.isclose(same["spearman"], 1.0)
    rev = agreement(p, 1 / p)
    assert rev["kappa_w"] < -0.4 and rev["share_same"] < 0.2 and np.isclose(rev["spearman"], -1.0)


def test_boundary_scores_with_tolerance():
    fs = 100.0
    truth = [100, 300, 500]
    s = boundary_scores([105, 290, 700, 702], truth, fs, tolerance_s=0.1)
    assert s["precision"] == 0.5 and np.isclose(s["recall"], 2 / 3) and np.isclose(s["f1"], 4 / 7)
    assert boundary_scores([], truth, fs)["f1"] == 0.0


def test_boundaries_of_a_synthetic_reach():
    g = make_gesture("reach", n_samples=4000, seed=2, noise_mm=0.5)
    X = lowpass(g.X, g.fs)
    k = kinematics(X, g.fs)
    from dppla_bench.signals.kinematics import derivatives

    dX, _ = derivatives(X, g.fs)
    b = velocity_boundaries(k["speed"].to_numpy(), dX, g.fs)
    s = boundary_scores(b, g.boundaries, g.fs, tolerance_s=0.1)
    assert s["f1"] > 0.7  # onsets and ends of the reaches
    P = (k["speed"] * k["curvature"]).to_numpy()
    bp = product_boundaries(np.arange(len(X)), P, g.fs)
    assert len(bp) > 0 and np.all(np.diff(bp) >= 0.2 * g.fs)


@pytest.mark.parametrize("n_levels", [1, 0])
def test_bad_levels(n_levels):
    with pytest.raises(ValueError):
        quantize([1.0, 2.0], n_levels)


def _reach():
    g = make_gesture("reach", n_samples=3000, seed=1, noise_mm=0.5)
    X = lowpass(g.X, g.fs)
    return g, X, kinematics(X, g.fs)


def test_target_product_is_key_density_times_straightness():
    # V_Tg K_Tg = (2 / dt) (chord / arc), numerically, at irregular keys of a 3-D drawing
    g = make_gesture("draw_varied", n_samples=1200, seed=3, noise_mm=0.0)
    rng = np.random.default_rng(5)
    tg = np.unique(np.r_[0, np.sort(rng.choice(np.arange(1, g.n_samples - 1), 300, replace=False)),
                         g.n_samples - 1])
    tk = target_kinematics(g.X, tg, g.fs, curvature="mean")
    prod = (tk["speed"] * tk["curvature"]).to_numpy()
    ident = key_density(tg, g.fs) * straightness(g.X, tg)
    t = tg / g.fs
    P = g.X[tg]
    arc = np.linalg.norm(P[1:-1] - P[:-2], axis=1) + np.linalg.norm(P[2:] - P[1:-1], axis=1)
    by_hand = 2.0 / (t[2:] - t[:-2]) * np.linalg.norm(P[2:] - P[:-2], axis=1) / arc
    assert np.isnan(prod[0]) and np.isnan(ident[0]) and np.isnan(prod[-1]) and np.isnan(ident[-1])
    np.testing.assert_allclose(prod[1:-1], ident[1:-1], rtol=1e-12)
    np.testing.assert_allclose(ident[1:-1], by_hand, rtol=1e-12)
    assert np.all(straightness(g.X, tg)[1:-1] <= 1 + 1e-12)


def test_turning_rate_of_a_circle_is_its_angular_speed():
    fs = 120.0
    t = np.arange(1200) / fs
    X = 0.1 * np.c_[np.cos(2 * np.pi * 0.5 * t), np.sin(2 * np.pi * 0.5 * t), 0 * t]
    tg = np.arange(0, 1200, 6)
    w = turning_rate(X, tg, fs)
    np.testing.assert_allclose(w[1:-1], 2 * np.pi * 0.5, rtol=1e-3)  # v kappa = omega
    assert np.isnan(w[0]) and np.isnan(w[-1])


def test_evenly_spaced_keys_rank_against_v_kappa_turning_does_not():
    g, X, k = _reach()
    P = (k["speed"] * k["curvature"]).to_numpy()
    tg = np.r_[np.arange(0, g.n_samples - 1, 5), g.n_samples - 1]
    tk = target_kinematics(X, tg, g.fs)
    keep = moving(k["speed"].to_numpy(), 0.1)[tg]
    prod = agreement(P[tg], (tk["speed"] * tk["curvature"]).to_numpy(), keep=keep)
    assert prod["spearman"] < -0.8 and prod["kappa_w"] < -0.3  # constant 2/dt: the product is chord/arc
    turn = agreement(P[tg], turning_rate(X, tg, g.fs), keep=keep)
    assert turn["spearman"] > 0.8 and turn["kappa_w"] > 0.6


def test_gate_removes_rest_samples():
    g, X, k = _reach()
    speed = k["speed"].to_numpy()
    m = moving(speed, 0.1)
    scale = np.quantile(speed, 0.95)
    assert np.array_equal(m, speed > 0.1 * scale)
    # every pause of the reach (exact speed 0 between strokes) is left out
    rest = np.linalg.norm(g.dX, axis=1) < 1e-9
    assert rest.sum() > 100 and m[rest].mean() < 0.02
    assert moving(speed, 0.0).all() and moving(speed, 0.99).mean() < 0.06
    P = (k["speed"] * k["curvature"]).to_numpy()
    ci, ct = codings(P, P, m)
    assert np.all(ci[~m] == -1) and np.all(ci[m] >= 0) and np.array_equal(np.bincount(ci[m]) > 0, [True] * 7)
    with pytest.raises(ValueError):
        moving(speed, -0.1)


def test_codings_are_septiles_of_the_samples_compared():
    rng = np.random.default_rng(1)
    a, b = rng.lognormal(size=700), rng.lognormal(size=700)
    keep = rng.random(700) < 0.5
    b[3] = np.nan
    ca, cb = codings(a, b, keep)
    ok = keep & np.isfinite(b)
    assert np.array_equal(ca >= 0, ok) and np.array_equal(cb >= 0, ok)
    assert np.array_equal(ca[ok], quantize(a[ok])) and np.array_equal(cb[ok], quantize(b[ok]))
    with pytest.raises(ValueError):
        codings(a, b[:-1])


def test_kappa_replicates_of_one_window_of_everything_is_the_kappa():
    rng = np.random.default_rng(2)
    a = rng.lognormal(size=500)
    ca, cb = codings(a, a * rng.lognormal(size=500))
    whole = TimeBlocks(starts=np.array([[-1.0]]), length=1000.0)
    assert np.isclose(kappa_replicates(ca, cb, np.arange(500) / 10.0, whole)[0], weighted_kappa(ca, cb))


def test_kappa_interval_from_the_block_bootstrap():
    g, X, k = _reach()
    P = (k["speed"] * k["curvature"]).to_numpy()
    tg = np.r_[np.arange(0, g.n_samples - 1, 4), g.n_samples - 1]
    Pt = turning_rate(X, tg, g.fs)
    keep = moving(k["speed"].to_numpy(), 0.1)[tg]
    blocks = TimeBlocks.draw(g.n_samples / g.fs, 1.0, 300, seed=11)
    d = agreement(P[tg], Pt, keep=keep, times=tg / g.fs, blocks=blocks)
    assert d["kappa_low"] < d["kappa_w"] < d["kappa_high"] and d["kappa_high"] - d["kappa_low"] > 0.005
    same_seed = TimeBlocks.draw(g.n_samples / g.fs, 1.0, 300, seed=11)
    again = agreement(P[tg], Pt, keep=keep, times=tg / g.fs, blocks=same_seed)
    assert again == d  # deterministic with the seed
    none = agreement(P[tg], Pt, keep=keep)
    assert np.isnan(none["kappa_low"]) and none["kappa_w"] == d["kappa_w"]
    with pytest.raises(ValueError):
        agreement(P[tg], Pt, blocks=blocks)
