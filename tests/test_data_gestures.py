"""Synthetic generators against their analytic ground truth; gesture files."""

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.data.gestures import load_gesture, make_gesture, save_gesture
from dppla_bench.data.gestures import synthetic
from dppla_bench.signals.kinematics import kinematic_measures


@pytest.mark.parametrize("generator", ["reach", "draw", "pose6d", "joints"])
def test_exact_derivatives_match_the_generator(generator):
    """Derivatives agree with a fine finite difference of the generator itself:
    the same seeded gesture sampled 10 times faster over the same duration."""
    slow = make_gesture(generator, n_samples=1201, seed=3, fs=120.0)
    fast = make_gesture(generator, n_samples=12001, seed=3, fs=1200.0)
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
    from dppla_bench.signals.preprocess import lowpass

    k = db.kinematics(lowpass(g.X, g.fs), g.fs)
    slope, _ = np.polyfit(np.log(k["curvature"][20:-20]), np.log(k["speed"][20:-20]), 1)
    assert abs(slope + 1 / 3) < 0.03


def test_pose6d_and_joints_dimensions():
    p = make_gesture("pose6d", n_samples=1000, seed=0, length_scale=0.2)
    assert p.X.shape == (1000, 6)
    j = make_gesture("joints", n_samples=1000, seed=0)
    assert j.X.shape == (1000, 9)
    # segment lengths of the arm are kept by the joint-space gesture
    from dppla_bench.data.synthesis import Arm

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
    with pytest.raises(ValueError, match="unknown gesture generator"):
        make_gesture("wave")
    with pytest.raises(ValueError, match="noise_mm"):
        make_gesture("reach", noise_mm=-1)
    with pytest.raises(ValueError, match="n_samples"):
        make_gesture("reach", n_samples=5)
    with pytest.raises(ValueError, match="unexpected keyword"):
        make_gesture("reach", n_samples=100, wobble=3)
    with pytest.raises(ValueError, match="unknown draw shape"):
        make_gesture("draw", n_samples=100, shape="square")


# ---- controls and the varied drawing family ----------------------------------------

from dppla_bench.data.gestures._strokes import plan_drawing  # noqa: E402

CONTROLS = [("reach", {"timing": "constant_speed"}), ("draw", {"timing": "constant_speed"}),
            ("draw_varied", {}), ("draw_varied", {"timing": "constant_speed"}),
            ("draw_varied", {"beta": 0.25})]


@pytest.mark.parametrize("generator,params", CONTROLS)
def test_exact_derivatives_of_controls_and_the_varied_drawing(generator, params):
    """As above, against the same seeded gesture sampled 10 times faster; samples
    next to a stroke boundary are left out where the speed steps (constant speed)."""
    slow = make_gesture(generator, n_samples=1201, seed=3, fs=120.0, **params)
    fast = make_gesture(generator, n_samples=12001, seed=3, fs=1200.0, **params)
    assert np.allclose(fast.X[::10], slow.X, atol=1e-12)
    assert np.allclose(slow.dX, fast.dX[::10], atol=1e-12)
    assert np.allclose(slow.ddX, fast.ddX[::10], atol=1e-9)
    h = 1 / 1200.0
    keep = np.ones(len(fast.X) - 2, bool)
    if generator == "reach":
        for b in fast.boundaries:
            keep[max(0, b - 3): b + 2] = False
    d1 = (fast.X[2:] - fast.X[:-2]) / (2 * h)
    d2 = (fast.X[2:] - 2 * fast.X[1:-1] + fast.X[:-2]) / h**2
    err1 = np.abs(d1 - fast.dX[1:-1]).max(axis=1)[keep]
    err2 = np.abs(d2 - fast.ddX[1:-1]).max(axis=1)[keep]
    assert err1.max() < 1e-3 * np.abs(fast.dX).max()
    assert np.quantile(err2, 0.99) < 1e-3 * np.abs(fast.ddX).max()


def _distance_to_path(P, path):
    """Distance of each point of P to a densely sampled path (the polyline through
    its samples: the segments at the 8 nearest samples, as the path may cross itself)."""
    from scipy.spatial import cKDTree

    near = cKDTree(path).query(P, k=8)[1]
    best = np.full(len(P), np.inf)
    for j in near.T:
        best = np.minimum(best, _to_segments(P, path, j))
    return best


def _to_segments(P, path, j):
    best = np.full(len(P), np.inf)
    for a, b in ((np.maximum(j - 1, 0), j), (j, np.minimum(j + 1, len(path) - 1))):
        d = path[b] - path[a]
        along = np.einsum("ij,ij->i", P - path[a], d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
        s = np.clip(along, 0, 1)
        best = np.minimum(best, np.linalg.norm(P - path[a] - s[:, None] * d, axis=1))
    return best


@pytest.mark.parametrize("generator", ["reach", "draw_varied"])
def test_constant_speed_control_keeps_the_path_and_flattens_the_speed(generator):
    natural = make_gesture(generator, n_samples=2401, seed=5)
    # the natural path 20x denser; for the drawing also longer, as the control may get
    # further along it (its strokes are drawn one by one, so a longer one starts alike)
    fine = make_gesture(generator, n_samples=48001 if generator == "reach" else 72001, seed=5, fs=2400.0)
    const = make_gesture(generator, n_samples=2401, seed=5, timing="constant_speed")
    # the same path: every sample lies on the natural one (the control's samples as
    # closely as the natural samples themselves), and far from a shuffled path
    # (the reach control runs its reaches back to back, so by the end it is further
    # along them than the natural timing: its samples before its last junction)
    upto = const.boundaries[-1] if generator == "reach" else len(const.X)
    assert _distance_to_path(const.X[:upto], fine.X).max() < 2e-5
    assert _distance_to_path(natural.X, fine.X).max() < 2e-5
    other = make_gesture(generator, n_samples=2401, seed=6, timing="constant_speed")
    assert _distance_to_path(other.X, fine.X).max() > 1e-2
    def spreads(g):  # coefficient of variation of the speed within each stroke
        speed = np.linalg.norm(g.dX, axis=1)
        edges = np.concatenate([[0], g.boundaries, [len(speed)]])
        out = []
        for a, b in zip(edges[:-1], edges[1:]):
            s = speed[a + 12: b - 12] if generator == "draw_varied" else speed[a + 1: b - 1]
            if g is const and generator == "reach":  # the ramps at the junctions left out
                s = speed[a + 8: b - 8]
            s = s[s > 0]
            if len(s) > 10:
                out.append(s.std() / s.mean())
        return np.array(out)

    assert np.median(spreads(natural)) > (0.2 if generator == "reach" else 0.1)
    if generator == "reach":  # every stroke at one speed, exactly, between the ramps; no pauses
        assert spreads(const).max() < 1e-9
        speed = np.linalg.norm(const.dX, axis=1)
        assert (np.linalg.norm(natural.dX, axis=1) == 0).mean() > 0.2 and np.mean(speed == 0) < 0.01
    else:  # constant away from the blends between strokes
        assert np.median(spreads(const)) < 0.02


def test_constant_speed_reach_from_positions_alone():
    """Chord lengths of a 10x finer sampling are equal between the ramps of every
    reach, and alike across reaches (speed from the samples themselves, not from
    the exact derivatives)."""
    g = make_gesture("reach", n_samples=12001, seed=2, fs=1200.0, timing="constant_speed")
    chord = np.linalg.norm(np.diff(g.X, axis=0), axis=1)
    b = np.concatenate([[0], g.boundaries, [len(chord)]])
    ramp = int(0.05 * g.fs) + 2
    medians = []
    for on, off in zip(b[:-1], b[1:]):  # boundaries are the junctions
        c = chord[on + ramp: off - ramp]
        if len(c) < 10:
            continue
        dev = np.abs(c / np.median(c) - 1)  # chords shorten where the path turns sharply
        assert np.quantile(dev, 0.99) < 1e-3 and dev.max() < 2e-2
        medians.append(np.median(c))
    assert len(medians) >= 3 and np.ptp(medians) < 1e-6 * np.mean(medians)  # one speed


def _plan_of(seed, n, fs, **params):
    """The plan a seeded ``draw_varied`` gesture is made from (its first draws)."""
    return plan_drawing((n - 1) / fs, np.random.default_rng(seed), **params)[0]


def test_varied_drawing_is_not_a_pure_harmonic():
    """The 2/3-law ellipse runs at a constant phase rate (harmonic: X'' = -w^2 (X - c));
    the varied drawing's phase rate varies within and between strokes."""
    n, fs = 6000, 120.0
    g = make_gesture("draw_varied", n_samples=n, seed=1)
    plan = _plan_of(1, n, fs)
    t = np.arange(n) / fs
    Phi, t_junction = plan.clock(t)
    rate = plan.rate(Phi)[0]
    fine = np.arange(0, 2 * fs * 50) / (50 * fs)  # the clock runs at that rate (first 2 s)
    assert np.allclose(np.gradient(plan.clock(fine)[0], fine)[1:-1], plan.rate(plan.clock(fine)[0])[0][1:-1],
                       rtol=1e-3)
    assert rate.std() / rate.mean() > 0.2
    durations = np.diff(t_junction)
    assert durations.std() / durations.mean() > 0.1  # tempo varies between strokes
    assert set(plan.names) == {"ellipse", "limacon", "figure8", "free"}
    # spectral check on the gesture itself: the ellipse is one line, the family is not
    ell = make_gesture("draw", n_samples=n, seed=1)

    def peak_share(X):  # share of the power within 3 bins of the highest (Hann window)
        P = (np.abs(np.fft.rfft((X - X.mean(axis=0)) * np.hanning(len(X))[:, None], axis=0)) ** 2).sum(axis=1)
        k = int(np.argmax(P))
        return P[max(0, k - 3): k + 4].sum() / P.sum()

    assert peak_share(ell.X) > 0.999 and peak_share(g.X) < 0.5
    c = synthetic.WORKSPACE_CENTRE  # the ellipse's centre
    w2 = -np.einsum("ij,ij->i", ell.ddX, ell.X - c) / np.einsum("ij,ij->i", ell.X - c, ell.X - c)
    assert np.ptp(w2) < 1e-6 * w2.mean()


@pytest.mark.parametrize("beta", [1 / 3, 0.25, 0.0])
def test_varied_drawing_follows_the_power_law_within_each_stroke(beta):
    """``v q^beta`` equals the stroke's gain ``K`` away from the junction windows, and
    the gains (tempi) differ between strokes."""
    from dppla_bench.data.gestures._curves import signed_curvature

    n, fs = 6000, 120.0
    g = make_gesture("draw_varied", n_samples=n, seed=4, beta=beta)
    plan = _plan_of(4, n, fs, beta=beta)
    sp, _, k = kinematic_measures(g.dX, g.ddX)
    Phi, _ = plan.clock(np.arange(n) / fs)
    stroke = np.searchsorted(plan.starts, Phi, side="right") - 1
    away = np.minimum(Phi - plan.starts[stroke], plan.starts[stroke + 1] - Phi) > plan.blend / 2
    q = np.hypot(k, plan.floor)
    assert np.allclose((sp * q**beta)[away], plan.gain[stroke[away]], rtol=1e-9)
    assert plan.gain.std() / plan.gain.mean() > 0.1
    # the curvature from the exact derivatives is that of the plane curve
    (_, c1, c2, _), _, _ = plan.curve(Phi)
    assert np.allclose(k, np.abs(signed_curvature(c1, c2)), rtol=1e-9)
    assert np.all(np.abs(g.X - g.X.mean(axis=0)) < 0.4)  # stays within an arm's workspace


def test_control_and_family_arguments():
    with pytest.raises(ValueError, match="timing must be one of"):
        make_gesture("reach", n_samples=100, timing="fast")
    with pytest.raises(ValueError, match="unexpected keyword"):
        make_gesture("pose6d", n_samples=100, timing="constant_speed")
    with pytest.raises(ValueError, match="shapes must be"):
        make_gesture("draw_varied", n_samples=100, shapes=["square"])
    with pytest.raises(ValueError, match="size must be a range"):
        make_gesture("draw_varied", n_samples=100, size=(0.1, 0.05))
    with pytest.raises(ValueError, match="blend"):
        make_gesture("draw_varied", n_samples=100, blend=0.9)


def test_the_old_keyword_kind_still_makes_the_gesture():
    """#27: ``make_gesture(kind=...)`` still works, warns, and names ``generator=``; the meta says ``generator``."""
    with pytest.warns(DeprecationWarning, match="make_gesture: the keyword kind= is deprecated; use generator="):
        old = make_gesture(kind="reach", n_samples=200, seed=1)
    new = make_gesture(generator="reach", n_samples=200, seed=1)
    assert np.array_equal(old.X, new.X) and new.meta["generator"] == "reach" and "kind" not in new.meta
    with pytest.raises(db.InputError, match=r"give generator= only \(kind= is its old name\)"):
        make_gesture("reach", kind="reach")
