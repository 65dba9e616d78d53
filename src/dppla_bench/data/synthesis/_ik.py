"""Damped-least-squares IK of the arm chain (private numba kernels).

The end-effector is the wrist position (3), plus for a 6-D pose the hand's
orientation as a rotation vector times ``length_scale`` (docs/design.md 1).
"""

import numpy as np
from numba import njit

from ._chain import chain
from .._rotations import exp_map, matmul3t, rotvec


@njit(cache=True)
def fk(q, lengths, n_out, length_scale):
    """End-effector of the chain for one posture (see the module docstring)."""
    P, Rw = chain(q, lengths)
    out = np.empty(n_out)
    out[:3] = P[1]
    if n_out == 6:
        r = rotvec(Rw)
        for k in range(3):
            out[3 + k] = length_scale * r[k]
    return out


@njit(cache=True)
def _error(target, R_target, P, R, n_out, length_scale):
    """The residual from the chain's wrist ``P[1]`` and hand rotation ``R`` to ``target``:
    the position's difference, and for a 6-D pose ``length_scale`` times the rotation
    vector of ``R_target R^T``."""
    e = np.empty(n_out)
    for k in range(3):
        e[k] = target[k] - P[1, k]
    if n_out == 6:
        r = rotvec(matmul3t(R_target, R))
        for k in range(3):
            e[3 + k] = length_scale * r[k]
    return e


@njit(cache=True)
def _target_rotation(target, length_scale):
    """The hand's rotation a 6-D target encodes (its rotation vector over ``length_scale``);
    the identity for a 3-D one (no orientation)."""
    if target.shape[0] == 6:
        return exp_map(target[3:] / length_scale)
    return np.eye(3)


@njit(cache=True)
def _spd_solve(A, b):
    """``A^{-1} b`` for a small symmetric positive definite ``A`` (Cholesky, written out:
    LAPACK's call costs more than the solve at this size)."""
    n = b.shape[0]
    L = np.zeros((n, n))
    for i in range(n):
        for j in range(i + 1):
            acc = A[i, j]
            for k in range(j):
                acc -= L[i, k] * L[j, k]
            L[i, j] = np.sqrt(acc) if i == j else acc / L[j, j]
    y = np.empty(n)
    for i in range(n):
        acc = b[i]
        for k in range(i):
            acc -= L[i, k] * y[k]
        y[i] = acc / L[i, i]
    for i in range(n - 1, -1, -1):
        acc = y[i]
        for k in range(i + 1, n):
            acc -= L[k, i] * y[k]
        y[i] = acc / L[i, i]
    return y


@njit(cache=True)
def _descend(q, tgt, lengths, lower, upper, lam2, limit, tol, length_scale):
    """DLS iterations from ``q`` towards ``tgt``: returns (q, iterations, error).

    Each iteration solves ``(J J^T + lam2 I) y = e`` and steps ``dq = J^T y``, with
    ``J`` by forward differences; the small products are written out (see
    :func:`~dppla_bench.data._rotations.matmul3`).
    """
    n_out = tgt.shape[0]
    nj = q.shape[0]
    h = 1e-6
    q = q.copy()
    R_target = _target_rotation(tgt, length_scale)
    P, R = chain(q, lengths)
    e = _error(tgt, R_target, P, R, n_out, length_scale)
    J = np.empty((n_out, nj))
    A = np.empty((n_out, n_out))
    it = 0
    while np.sqrt(np.sum(e * e)) > tol and it < limit:
        for j in range(nj):
            qh = q.copy()
            qh[j] += h
            Ph, Rh = chain(qh, lengths)
            for k in range(3):
                J[k, j] = (Ph[1, k] - P[1, k]) / h
            if n_out == 6:
                d = rotvec(matmul3t(Rh, R))
                for k in range(3):
                    J[3 + k, j] = length_scale * d[k] / h
        for a in range(n_out):
            for b in range(a + 1):
                acc = 0.0
                for j in range(nj):
                    acc += J[a, j] * J[b, j]
                A[a, b] = acc
                A[b, a] = acc
            A[a, a] += lam2
        y = _spd_solve(A, e)
        for j in range(nj):
            acc = 0.0
            for a in range(n_out):
                acc += J[a, j] * y[a]
            q[j] = min(max(q[j] + acc, lower[j]), upper[j])
        P, R = chain(q, lengths)
        e = _error(tgt, R_target, P, R, n_out, length_scale)
        it += 1
    return q, it, np.sqrt(np.sum(e * e))


@njit(cache=True)
def solve_sequence(targets, q0, lengths, lower, upper, damping, max_iter, tol, length_scale, restarts,
                   restart_tol, keep_tol):
    """DLS IK for each row of ``targets``, warm-started from the previous solution.

    Where the warm start ends farther than ``restart_tol`` from a target within
    the arm's reach (or the previous frame was reached), the postures of
    ``restarts`` are tried too (the iterations of every try are counted). The
    warm start's configuration is kept unless it misses the target by more than
    ``keep_tol``: only then does a restart replace it, if it comes closer by more
    than ``restart_tol`` (of those reaching the target within ``restart_tol``, the
    one nearest the previous posture, by its largest joint change; else the
    closest). On the first frame, which has no configuration to keep, the least
    error of all tries is kept. Returns joint angles (n, n_joints), iterations (n,)
    and final error norms (n,).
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
        prev = q.copy()
        q, it, err = _descend(q, targets[i], lengths, lower, upper, lam2, limit, tol, length_scale)
        total = it
        # restarts when the warm start misses a target within the arm's reach, or
        # one the previous frame reached (not on every frame of a stretch beyond reach)
        within = np.sqrt(np.sum(targets[i, :3] ** 2)) <= lengths[0] + lengths[1]
        if err > restart_tol and (prev_ok or within or i == 0):
            best_q, best_err, best_jump = q, err, np.inf
            for r in range(restarts.shape[0]):
                q2, it2, err2 = _descend(restarts[r].copy(), targets[i], lengths, lower, upper, lam2,
                                         2 * max_iter, tol, length_scale)
                total += it2
                if i == 0:
                    if err2 < best_err:
                        best_q, best_err = q2, err2
                    if best_err <= restart_tol:
                        break
                elif err > keep_tol and err2 < err - restart_tol:
                    jump = np.max(np.abs(q2 - prev)) if err2 <= restart_tol else np.inf
                    if jump < best_jump or (best_jump == np.inf and err2 < best_err):
                        best_q, best_err, best_jump = q2, err2, jump
            q, err = best_q, best_err
        Q[i] = q
        iters[i] = total
        errs[i] = err
        prev_ok = err <= restart_tol
    return Q, iters, errs


@njit(cache=True)
def solve_anchored(targets, anchored, anchors, lengths, lower, upper, damping, max_iter, tol, length_scale):
    """DLS IK for each row of ``targets``, set to ``anchors[i]`` where ``anchored[i]``
    and warm-started from the previous posture elsewhere, without restarts (the
    configuration of each anchor is kept until the next). Row 0 must be anchored.
    Returns joint angles, iterations and final error norms as :func:`solve_sequence`.
    """
    n = targets.shape[0]
    nj = anchors.shape[1]
    Q = np.empty((n, nj))
    iters = np.zeros(n, np.int64)
    errs = np.zeros(n)
    lam2 = damping * damping
    q = anchors[0].copy()
    for i in range(n):
        if anchored[i]:
            q = anchors[i].copy()
            tgt = targets[i]
            R_target = _target_rotation(tgt, length_scale)
            P, R = chain(q, lengths)
            e = _error(tgt, R_target, P, R, tgt.shape[0], length_scale)
            errs[i] = np.sqrt(np.sum(e * e))
        else:
            q, it, err = _descend(q, targets[i], lengths, lower, upper, lam2, max_iter, tol, length_scale)
            iters[i] = it
            errs[i] = err
        Q[i] = q
    return Q, iters, errs


@njit(cache=True)
def forward_sequence(Q, lengths, n_out, length_scale):
    """End-effector of every row of joint angles."""
    out = np.empty((Q.shape[0], n_out))
    for i in range(Q.shape[0]):
        out[i] = fk(Q[i], lengths, n_out, length_scale)
    return out
