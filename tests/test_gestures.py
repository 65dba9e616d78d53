"""Synthetic generators against their analytic ground truth; gesture files."""

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.gestures import load_gesture, make_gesture, save_gesture
from dppla_bench.kinematics import kinematic_measures


@pytest.mark.parametrize("kind", ["reach", "draw", "pose6d", "joints"])
def test_exact_derivatives_match_the_generator(kind):
    """Derivatives agree with a fine finite difference of the generator itself:
    the same seeded gesture sampled 10 times faster over the same duration."""
    slow = make_gesture(kind, n_samples=1201, seed=3, fs=120.0)
    fast = make_gesture(kind, n_samples=12001, seed=3, fs=1200.0)
    assert np.allclose(fast.X[::10], slow.X, atol=1e-12)
    h = 1 / 1200.0
    d1 = (fast.X[2:] - fast.X[:-2]) / (2 * h)
    d2 = (fast.X[2:] - 2 * fast.X[1:-1] + fast.X[:-2]) / h**2
    scale1 = np.abs(fast.dX).max()
    scale2 = np.abs(fast.ddX).max()
    assert np.max(np.abs(d1 - fast.dX[1:-1])) < 1e-3 * scale1
    # min-jerk acceleration has a kink at submovement ends: compare away from them
    err2 = np.abs(d2 - fast.ddX[1:-1]).max(axis=1)
    assert np.quantile(err2, 0.99) < 1e-3 * scale2
    assert np.allclose(slow.dX, fast.dX[::10]) and np.allclose(slow.ddX, fast.ddX[::10])


def test_reach_boundaries_are_rests_and_strokes_are_curved():
    g = make_gesture("reach", n_samples=6000, seed=1)
    sp, _, k = kinematic_measures(g.dX, g.ddX)
    assert g.X.shape == (6000, 3) and len(g.boundaries) >= 20
    assert np.all(sp[g.boundaries] < 0.02 * sp.max())
    moving = sp > 0.05 * sp.max()
    assert np.mean(k[moving] > 1e-3) > 0.99  # curved everywhere it moves
    # arm-sized workspace
    assert np.all(np.abs(g.X - [0.35, -0.10, -0.05]).max(axis=0) < 0.3)


def test_ellipse_obeys_the_two_thirds_power_law_exactly():
    g = make_gesture("draw", n_samples=3000, seed=2, shape="ellipse")
    sp, _, k = kinematic_measures(g.dX, g.ddX)
    slope, _ = np.polyfit(np.log(k), np.log(sp), 1)
    assert np.isclose(slope, -1 / 3, atol=1e-6)
    # x = a cos wt, y = b sin wt: v = w (ab)^(1/3) kappa^(-1/3), constant phase speed
    ratio = sp * k ** (1 / 3)
    assert np.allclose(ratio, ratio[0], rtol=1e-6)


@pytest.mark.parametrize("shape,beta", [("ellipse", 0.0), ("ellipse", 0.25), ("blob", 1 / 3)])
def test_power_law_exponent_is_recovered(shape, beta):
    g = make_gesture("draw", n_samples=3000, seed=4, shape=shape, beta=beta)
    sp, _, k = kinematic_measures(g.dX, g.ddX)
    ok = k > np.quantile(k, 0.2)  # away from the regularised inflections
    slope, _ = np.polyfit(np.log(k[ok]), np.log(sp[ok]), 1)
    assert abs(slope + beta) < (0.01 if shape == "ellipse" else 0.06)


def test_power_law_on_the_estimated_kinematics_of_a_noisy_ellipse():
    g = make_gesture("draw", n_samples=3000, seed=5, noise_mm=0.5)
    from dppla_bench.preprocess import lowpass

    k = db.kinematics(lowpass(g.X, g.fs), g.fs)
    slope, _ = np.polyfit(np.log(k["curvature"][20:-20]), np.log(k["speed"][20:-20]), 1)
    assert abs(slope + 1 / 3) < 0.03


def test_pose6d_and_joints_dimensions():
    p = make_gesture("pose6d", n_samples=1000, seed=0, length_scale=0.2)
    assert p.X.shape == (1000, 6)
    j = make_gesture("joints", n_samples=1000, seed=0)
    assert j.X.shape == (1000, 9)
    # segment lengths of the arm are kept by the joint-space gesture
    from dppla_bench.synthesis import Arm

    arm = Arm()
    E, W, H = j.X[:, :3], j.X[:, 3:6], j.X[:, 6:]
    assert np.allclose(np.linalg.norm(E, axis=1), arm.upper_arm)
    assert np.allclose(np.linalg.norm(W - E, axis=1), arm.forearm)
    assert np.allclose(np.linalg.norm(H - W, axis=1), arm.hand)


def test_seeded_and_noise_level():
    a = make_gesture("reach", n_samples=2000, seed=9, noise_mm=2.0)
    b = make_gesture("reach", n_samples=2000, seed=9, noise_mm=2.0)
    c = make_gesture("reach", n_samples=2000, seed=9, noise_mm=0.0)
    assert np.array_equal(a.X, b.X)
    assert np.isclose((a.X - c.X).std(), 0.002, rtol=0.05)
    assert np.array_equal(a.dX, c.dX)


def test_save_load_round_trip(tmp_path):
    g = make_gesture("reach", n_samples=500, seed=1, noise_mm=1.0)
    save_gesture(g, tmp_path / "g.npz")
    h = load_gesture(tmp_path / "g.npz")
    for name in ("X", "dX", "ddX", "boundaries"):
        assert np.array_equal(getattr(g, name), getattr(h, name))
    assert h.fs == g.fs and h.meta == g.meta
    assert not list(tmp_path.glob("*.tmp*"))


def test_bad_generator_arguments():
    with pytest.raises(ValueError, match="unknown gesture kind"):
        make_gesture("wave")
    with pytest.raises(ValueError, match="noise_mm"):
        make_gesture("reach", noise_mm=-1)
    with pytest.raises(ValueError, match="n_samples"):
        make_gesture("reach", n_samples=5)
    with pytest.raises(ValueError, match="unexpected keyword"):
        make_gesture("reach", n_samples=100, wobble=3)
    with pytest.raises(ValueError, match="unknown draw shape"):
        make_gesture("draw", n_samples=100, shape="square")
