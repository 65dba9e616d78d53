"""Arm forward kinematics and damped-least-squares IK (private numba kernels).

Joint angles ``q``: shoulder flexion (about -y), abduction (about x), rotation
(about z), elbow flexion (about -y), forearm rotation (z), wrist flexion (-y) and
deviation (x). The shoulder is the origin; at zero the arm hangs along -z.
"""

import numpy as np
from numba import njit


@njit(cache=True)
def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


@njit(cache=True)
def _ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


@njit(cache=True)
def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@njit(cache=True)
def rotvec(R):
    """Rotation vector of a rotation matrix."""
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    c = min(1.0, max(-1.0, 0.5 * (tr - 1.0)))
    ang = np.arccos(c)
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s = np.sin(ang)
    if s < 1e-9:
        if c > 0:
            return 0.5 * v
        # near pi: axis from the diagonal
        ax = np.sqrt(np.maximum(0.0, (np.array([R[0, 0], R[1, 1], R[2, 2]]) + 1.0) / 2.0))
        k = np.argmax(ax)
        if k == 0:
            ax[1] = np.copysign(ax[1], R[0, 1])
            ax[2] = np.copysign(ax[2], R[0, 2])
        elif k == 1:
            ax[0] = np.copysign(ax[0], R[0, 1])
            ax[2] = np.copysign(ax[2], R[1, 2])
        else:
            ax[0] = np.copysign(ax[0], R[0, 2])
            ax[1] = np.copysign(ax[1], R[1, 2])
        return ang * ax
    return ang / (2.0 * s) * v


@njit(cache=True)
def fk(q, lengths, n_out, length_scale):
    """End-effector of the chain: wrist position (3), plus for ``n_out = 6`` the hand
    orientation as a rotation vector times ``length_scale``."""
    Rs = _ry(-q[0]) @ _rx(q[1]) @ _rz(q[2])
    Re = Rs @ _ry(-q[3])
    out = np.empty(n_out)
    for k in range(3):
        out[k] = -lengths[0] * Rs[k, 2] - lengths[1] * Re[k, 2]
    if n_out == 6:
        Rw = Re @ _rz(q[4]) @ _ry(-q[5]) @ _rx(q[6])
        r = rotvec(Rw)
        for k in range(3):
            out[3 + k] = length_scale * r[k]
    return out


@njit(cache=True)
def _error(target, f, n_out, length_scale):
    e = target - f
    if n_out == 6:
        # orientation error as the rotation vector of R_target R_current^T
        Rt = _exp(target[3:] / length_scale)
        Rc = _exp(f[3:] / length_scale)
        r = rotvec(Rt @ Rc.T)
        for k in range(3):
            e[3 + k] = length_scale * r[k]
    return e


@njit(cache=True)
def _exp(r):
    ang = np.sqrt(r[0] ** 2 + r[1] ** 2 + r[2] ** 2)
    K = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
    if ang < 1e-12:
        return np.eye(3) + K
    K = K / ang
    return np.eye(3) + np.sin(ang) * K + (1.0 - np.cos(ang)) * (K @ K)


@njit(cache=True)
def _descend(q, tgt, lengths, lower, upper, lam2, limit, tol, length_scale):
    """DLS iterations from ``q`` towards ``tgt``: returns (q, iterations, error)."""
    n_out = tgt.shape[0]
    nj = q.shape[0]
    h = 1e-6
    f = fk(q, lengths, n_out, length_scale)
    e = _error(tgt, f, n_out, length_scale)
    it = 0
    while np.sqrt(np.sum(e * e)) > tol and it < limit:
        J = np.empty((n_out, nj))
        for j in range(nj):
            qh = q.copy()
            qh[j] += h
            fh = fk(qh, lengths, n_out, length_scale)
            d = fh - f
            if n_out == 6:
                d[3:] = _error(fh, f, n_out, length_scale)[3:]
            J[:, j] = d / h
        A = J @ J.T + lam2 * np.eye(n_out)
        dq = J.T @ np.linalg.solve(A, e)
        q = np.minimum(np.maximum(q + dq, lower), upper)
        f = fk(q, lengths, n_out, length_scale)
        e = _error(tgt, f, n_out, length_scale)
        it += 1
    return q, it, np.sqrt(np.sum(e * e))


@njit(cache=True)
def solve_sequence(targets, q0, lengths, lower, upper, damping, max_iter, tol, length_scale, restarts,
                   restart_tol):
    """DLS IK for each row of ``targets``, warm-started from the previous solution.

    Where the warm start ends farther than ``restart_tol`` from a target within
    the arm's reach (or the previous frame was reached), the postures of
    ``restarts`` are tried too and the
    best result is kept (the iterations of every try are counted). Returns joint angles (n, n_joints),
    iterations (n,) and final error norms (n,).
    """
    n = targets.shape[0]
    nj = q0.shape[0]
    Q = np.empty((n, nj))
    iters = np.zeros(n, np.int64)
    errs = np.empty(n)
    q = q0.copy()
    lam2 = damping * damping
    prev_ok = True
    for i in range(n):
        limit = max_iter * (10 if i == 0 else 1)
        q, it, err = _descend(q, targets[i], lengths, lower, upper, lam2, limit, tol, length_scale)
        total = it
        # restarts when the warm start misses a target within the arm's reach, or
        # one the previous frame reached (not on every frame of a stretch beyond reach)
        within = np.sqrt(np.sum(targets[i, :3] ** 2)) <= lengths[0] + lengths[1]
        if err > restart_tol and (prev_ok or within or i == 0):
            for r in range(restarts.shape[0]):
                q2, it2, err2 = _descend(restarts[r].copy(), targets[i], lengths, lower, upper, lam2,
                                         2 * max_iter, tol, length_scale)
                total += it2
                if err2 < err:
                    q, err = q2, err2
                if err <= restart_tol:
                    break
        Q[i] = q
        iters[i] = total
        errs[i] = err
        prev_ok = err <= restart_tol
    return Q, iters, errs


@njit(cache=True)
def forward_sequence(Q, lengths, n_out, length_scale):
    """End-effector of every row of joint angles."""
    out = np.empty((Q.shape[0], n_out))
    for i in range(Q.shape[0]):
        out[i] = fk(Q[i], lengths, n_out, length_scale)
    return out
