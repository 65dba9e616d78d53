"""Inverse kinematics: round trips, joint limits, synthesis from targets, configuration switches."""

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.data.synthesis import Arm
from dppla_bench.data.synthesis.solver import RESTARTS
from dppla_bench.data.gestures import make_gesture
from dppla_bench.signals.preprocess import lowpass
from dppla_bench.data.synthesis import IKSolver, configuration_switches, fit_scale, interpolate, synthesise


def test_forward_kinematics_matches_the_arm_model():
    s = IKSolver()
    rng = np.random.default_rng(1)
    Q = rng.uniform(s.arm.lower[:4], s.arm.upper[:4], (20, 4))
    assert np.allclose(s.forward(Q), s.arm.joints(Q)[:, 1])  # wrist
    q = np.zeros(4)
    assert np.allclose(s.forward(q[None])[0], [0, 0, -s.arm.reach])  # hanging arm


def test_round_trip_on_reachable_random_poses():
    s = IKSolver()
    rng = np.random.default_rng(0)
    Q = rng.uniform(s.arm.lower[:4], s.arm.upper[:4], (200, 4))
    P = s.forward(Q)
    Qs, it, err = s.solve(P)
    assert np.median(err) < 1e-5 and np.mean(err < 1e-3) >= 0.97
    assert np.all(Qs >= s.arm.lower[:4] - 1e-12) and np.all(Qs <= s.arm.upper[:4] + 1e-12)


def test_smooth_sequence_is_followed_with_warm_starts():
    s = IKSolver()
    t = np.linspace(0, 1, 300)[:, None]
    q = np.radians([30, 20, 0, 50]) + np.radians([40, 20, 30, 40]) * np.sin(2 * np.pi * t)
    P = s.forward(q)
    Qs, it, err = s.solve(P)
    assert err.max() < 1e-4 and it[1:].mean() < 5


def test_unreachable_targets_are_clamped_and_counted():
    s = IKSolver()
    P = np.array([[0.3, 0.0, -0.2], [2.0, 0.0, 0.0], [0.3, 0.1, -0.2]])
    Q, it, err = s.solve(P)
    assert err[1] > s.unreachable_tol and err[0] < 1e-4 and err[2] < 1e-4
    assert np.all(Q >= s.arm.lower[:4]) and np.all(Q <= s.arm.upper[:4])


def test_six_d_pose_round_trip():
    s = IKSolver(max_iter=100)
    q = np.radians([[40, 30, 10, 60, 20, 10, 5]])
    P = s.forward(q)
    Q, it, err = s.solve(P, q0=q[0] + 0.05)
    assert err[0] < 1e-4


def test_synthesis_from_targets_on_a_reach():
    g = make_gesture("reach", n_samples=1500, seed=3, noise_mm=0.5)
    X = lowpass(g.X, g.fs)
    s = IKSolver()
    X = X * fit_scale(X, s.arm)
    assert np.linalg.norm(X, axis=1).max() <= 0.95 * s.arm.reach + 1e-12
    full = s.solve(X)
    errs = []
    for rate in (0.5, 0.9):
        tg = db.select_targets(X, db.budget(len(X), rate))
        r = synthesise(X, tg, s, full=full)
        assert r["endpoint_rmse_full"] < 1e-4 and r["unreachable_full"] == 0
        assert r["iterations_targets"] < r["iterations_full"]  # IK work saved
        errs.append(r["endpoint_rmse_targets"])
        c = synthesise(X, tg, s, full=full, space="cartesian", interpolation="minjerk")
        assert c["endpoint_rmse_targets"] < 0.01
    assert errs[0] < errs[1] < 0.01


def test_interpolation_and_bad_options():
    v = np.array([[0.0], [1.0], [3.0]])
    out = interpolate(v, np.array([0, 2, 4]), 5)
    assert np.allclose(out[:, 0], [0, 0.5, 1, 2, 3])
    mj = interpolate(v, np.array([0, 2, 4]), 5, "minjerk")
    assert np.allclose(mj[[0, 2, 4], 0], [0, 1, 3]) and np.isclose(mj[1, 0], 0.5)
    assert np.array_equal(interpolate(v, np.array([0, 2, 4]), 5, interpolation="minjerk"), mj)
    with pytest.warns(DeprecationWarning, match="use interpolation="):  # #27: the old keyword
        assert np.array_equal(interpolate(v, np.array([0, 2, 4]), 5, kind="minjerk"), mj)
    with pytest.raises(ValueError, match="interpolation"):
        interpolate(v, np.array([0, 2, 4]), 5, "cubic")
    with pytest.raises(ValueError, match="3-D positions or 6-D poses"):
        IKSolver().solve(np.zeros((4, 9)))
    assert Arm().reach == pytest.approx(0.56)


def _two_configurations():
    """Two postures of one wrist point: the elbow swung one way and the other about the
    shoulder-wrist axis (the same elbow angle, 78 degrees of upper-arm rotation apart)."""
    s = IKSolver()
    qa = np.radians([40.0, 20.0, 0.0, 60.0])
    p = s.forward(qa[None])
    Qb, _, err = s.solve(p, q0=np.radians([10.0, 90.0, 60.0, 10.0]))
    assert err[0] < 1e-5 and np.degrees(np.abs(Qb[0] - qa)).max() > 60
    return s, qa, Qb[0]


def test_the_detector_counts_a_switch_between_two_configurations():
    s, qa, qb = _two_configurations()
    t = np.linspace(0, 1, 40)[:, None]
    # a small smooth motion in one configuration, then the other configuration for the same motion
    dq = np.radians([4.0, 3.0, 0.0, 5.0]) * np.sin(np.pi * t)
    Qa = qa + dq
    Pa = s.forward(Qa)
    Qb, _, err = s.solve(Pa, q0=qb)
    assert err.max() < 1e-4
    Q = np.vstack([Qa[:20], Qb[20:]])  # the IK jumps to the other configuration at sample 20
    E = s.forward(Q)
    assert np.allclose(E, Pa, atol=1e-4)  # the end-point does not notice
    assert configuration_switches(Q, E, s.arm.reach).tolist() == [19]
    assert configuration_switches(Qa, Pa, s.arm.reach).size == 0  # the smooth motion is no switch
    # a large joint move with a large end-point move is no switch either
    far = np.radians([[40.0, 20.0, 0.0, 60.0], [90.0, 20.0, 0.0, 20.0]])
    assert configuration_switches(far, s.forward(far), s.arm.reach).size == 0
    assert configuration_switches(Q, E, s.arm.reach, switch_deg=90).size == 0


def test_the_warm_start_keeps_its_configuration():
    s, qa, qb = _two_configurations()
    t = np.linspace(0, 1, 200)[:, None]
    Q0 = qa + np.radians([20.0, 10.0, 0.0, 30.0]) * np.sin(2 * np.pi * t)
    P = s.forward(Q0)
    for q0 in (qa, qb):
        Q, it, err = s.solve(P, q0=q0)
        assert err.max() < 1e-4
        assert configuration_switches(Q, s.forward(Q), s.arm.reach).size == 0
        assert np.degrees(np.abs(Q[0] - q0)).max() < 1.0  # the start's configuration, kept
    # the wrist drawn closer to the shoulder than the elbow's limit allows (missed by a few mm):
    # the arm stays in its configuration rather than jumping between near misses
    d = np.concatenate([np.linspace(0.30, 0.145, 60), np.linspace(0.145, 0.30, 60)])
    u = s.forward(qa[None])[0] / np.linalg.norm(s.forward(qa[None])[0])
    P = d[:, None] * u
    Q, it, err = s.solve(P, q0=qa)
    assert err.max() < s.unreachable_tol and err.max() > 1e-3  # a near miss, not unreachable
    assert configuration_switches(Q, s.forward(Q), s.arm.reach).size == 0


def test_solve_anchored_starts_each_segment_on_its_anchor():
    s, qa, qb = _two_configurations()
    t = np.linspace(0, 1, 60)[:, None]
    P = s.forward(qa + np.radians([6.0, 4.0, 0.0, 8.0]) * np.sin(np.pi * t))
    Qb, _, _ = s.solve(P, q0=qb)
    anchors = np.array([0, 30])
    Q, it, err = s.solve_anchored(P, anchors, np.vstack([qa, Qb[30]]))
    assert err.max() < 1e-4 and it[anchors].sum() == 0
    assert np.degrees(np.abs(Q[:30] - qa)).max() < 15  # qa's configuration up to the anchor
    assert np.allclose(Q[30:], Qb[30:], atol=1e-3)  # the second anchor's configuration after it
    with pytest.raises(ValueError, match="anchors"):
        s.solve_anchored(P, np.array([5]), qa[None])


def test_aligned_joint_error_excludes_a_forced_switch():
    s = IKSolver()
    g = make_gesture("reach", n_samples=600, seed=2, noise_mm=0.5)
    X = lowpass(g.X, g.fs)
    X = X * fit_scale(X, s.arm)
    tg = db.select_targets(X, db.budget(len(X), 0.8))
    r = synthesise(X, tg, s)
    assert r["switches_full"] == 0 and r["switches_targets"] == 0 and r["aligned_share"] == 1.0
    assert 0 <= r["joint_rmse_deg_aligned"] <= r["joint_rmse_deg"] + 1e-9
    # the full IK switching to another configuration halfway: the joint error is the switch's,
    # the aligned error (the targets against the trajectory's IK re-anchored at the targets) is not
    first = s.solve(X)
    h = len(X) // 2
    tries = [s.solve(X[h:], q0=q0) for q0 in RESTARTS[:, :4]]
    other = max((q for q in tries if q[2].max() < 1e-4),
                key=lambda q: np.abs(q[0][0] - first[0][h]).max())
    assert np.degrees(np.abs(other[0][0] - first[0][h])).max() > 30
    switched = (np.vstack([first[0][:h], other[0]]), first[1], first[2])
    rs = synthesise(X, tg, s, full=switched)
    assert rs["switches_full"] == 1 and rs["endpoint_rmse_full"] < 1e-4
    assert rs["joint_rmse_deg"] > 10 * r["joint_rmse_deg"]
    assert rs["joint_rmse_deg_aligned"] == pytest.approx(r["joint_rmse_deg_aligned"], abs=1e-9)
