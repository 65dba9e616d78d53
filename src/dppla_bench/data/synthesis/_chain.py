"""Forward kinematics of the arm chain (numba kernels, private and pure): one posture
(:func:`chain`, which the IK's residual calls) and many (:func:`chains`). The chain's
definition and the public :class:`~dppla_bench.data.synthesis.arm.Arm` are in
:mod:`dppla_bench.data.synthesis.arm`."""

import numpy as np
from numba import njit


X_AXIS, Y_AXIS, Z_AXIS = 0, 1, 2


@njit(cache=True)
def _turn_about(R: np.ndarray, axis: int, angle: float) -> None:
    """``R = R @ axis_rotation(axis, angle)`` in place: the rotation mixes two of ``R``'s
    columns (no product of matrices, no allocation; the IK calls this millions of times)."""
    c, s = np.cos(angle), np.sin(angle)
    j, k = (axis + 1) % 3, (axis + 2) % 3
    for i in range(3):
        a, b = R[i, j], R[i, k]
        R[i, j] = c * a + s * b
        R[i, k] = c * b - s * a


@njit(cache=True)
def chain(q: np.ndarray, lengths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Forward kinematics of one posture of the arm chain.

    Parameters
    ----------
    q : array (4,) or (7,)
        Joint angles (rad).
    lengths : array (3,)
        Upper arm, forearm, hand (m).

    Returns
    -------
    positions : array (3, 3)
        Elbow, wrist and hand, one per row.
    rotation : array (3, 3)
        The hand's rotation.
    """
    Rs = np.eye(3)
    _turn_about(Rs, Y_AXIS, -q[0])
    _turn_about(Rs, X_AXIS, q[1])
    _turn_about(Rs, Z_AXIS, q[2])
    Re = Rs.copy()
    _turn_about(Re, Y_AXIS, -q[3])
    Rw = Re
    if q.shape[0] >= 7:
        Rw = Re.copy()
        _turn_about(Rw, Z_AXIS, q[4])
        _turn_about(Rw, Y_AXIS, -q[5])
        _turn_about(Rw, X_AXIS, q[6])
    P = np.empty((3, 3))
    for k in range(3):  # each segment along -z of its frame
        P[0, k] = -lengths[0] * Rs[k, 2]
        P[1, k] = -lengths[0] * Rs[k, 2] - lengths[1] * Re[k, 2]
        P[2, k] = P[1, k] - lengths[2] * Rw[k, 2]
    return P, Rw


@njit(cache=True)
def chains(Q: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """The elbow, wrist and hand positions of each posture of ``Q`` (F, 4 or 7): (F, 3, 3)."""
    out = np.empty((Q.shape[0], 3, 3))
    for i in range(Q.shape[0]):
        out[i] = chain(Q[i], lengths)[0]
    return out
