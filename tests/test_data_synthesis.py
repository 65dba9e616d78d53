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


def _reference_wrist_and_hand(q, lengths):
    """The arm chain in numpy and scipy, as docs/design.md defines it (an independent reference)."""
    from scipy.spatial.transform import Rotation

    def rot(axis, angle):
        return Rotation.from_rotvec(np.eye(3)[axis] * angle).as_matrix()

    Rs = rot(1, -q[0]) @ rot(0, q[1]) @ rot(2, q[2])
    Re = Rs @ rot(1, -q[3])
    Rw = Re @ rot(2, q[4]) @ rot(1, -q[5]) @ rot(0, q[6]) if q.size == 7 else Re
    return -lengths[0] * Rs[:, 2] - lengths[1] * Re[:, 2], Rw


def _reference_dls_step(q, target, arm, lam2, length_scale):
    """One damped-least-squares step with numpy's algebra: forward-difference Jacobian,
    ``dq = J^T (J J^T + lam2 I)^{-1} e``, clamped to the joint limits."""
    from scipy.spatial.transform import Rotation

    def residual(qq, R_ref):
        P, R = _reference_wrist_and_hand(qq, arm.lengths)
        e = target[:3] - P
        if target.size == 6:
            e = np.r_[e, length_scale * Rotation.from_matrix(R_ref @ R.T).as_rotvec()]
        return e, P, R

    R_target = Rotation.from_rotvec(target[3:] / length_scale).as_matrix() if target.size == 6 else None
    e, P, R = residual(q, R_target)
    J = np.empty((target.size, q.size))
    for j in range(q.size):
        qh = q.copy()
        qh[j] += 1e-6
        Ph, Rh = _reference_wrist_and_hand(qh, arm.lengths)
        J[:3, j] = (Ph - P) / 1e-6
        if target.size == 6:
            J[3:, j] = length_scale * Rotation.from_matrix(Rh @ R.T).as_rotvec() / 1e-6
    dq = J.T @ np.linalg.solve(J @ J.T + lam2 * np.eye(target.size), e)
    nj = q.size
    return np.clip(q + dq, arm.lower[:nj], arm.upper[:nj])


@pytest.mark.parametrize("n_joints, n_out", [(4, 3), (7, 6)])
def test_one_written_out_dls_step_is_numpys(n_joints, n_out):
    """The kernel writes its small products and solve by hand (numba's BLAS calls cost more
    than the algebra): one of its steps equals numpy's and scipy's on random postures."""
    from dppla_bench.data.synthesis._ik import _descend

    s = IKSolver()
    rng = np.random.default_rng(4)
    for _ in range(20):
        q = rng.uniform(s.arm.lower[:n_joints], s.arm.upper[:n_joints])
        target = s.forward(rng.uniform(s.arm.lower[:n_joints], s.arm.upper[:n_joints])[None])[0]
        lam2 = s.damping**2
        q1, it, _ = _descend(q.copy(), target, s.arm.lengths, s.arm.lower[:n_joints].copy(),
                             s.arm.upper[:n_joints].copy(), lam2, 1, 0.0, s.length_scale)
        assert it == 1
        assert np.allclose(q1, _reference_dls_step(q, target, s.arm, lam2, s.length_scale), rtol=0, atol=1e-7)


def test_the_small_products_and_the_solve_are_numpys():
    from dppla_bench.data._rotations import matmul3, matmul3t
    from dppla_bench.data.synthesis._ik import _spd_solve

    rng = np.random.default_rng(5)
    for _ in range(10):
        A, B = rng.normal(size=(2, 3, 3))
        assert np.allclose(matmul3(A, B), A @ B, rtol=1e-14, atol=1e-14)
        assert np.allclose(matmul3t(A, B), A @ B.T, rtol=1e-14, atol=1e-14)
        J = rng.normal(size=(6, 7))
        M = J @ J.T + 4e-4 * np.eye(6)
        b = rng.normal(size=6)
        assert np.allclose(_spd_solve(M, b), np.linalg.solve(M, b), rtol=1e-10, atol=1e-12)
