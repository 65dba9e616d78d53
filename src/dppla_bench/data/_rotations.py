"""Rotation kernels (numba, private and pure): axis rotations, Rodrigues' formula,
the exponential map and its inverse, callable from other kernels (the arm chain, the
IK's residual) and wrapped with input checks in :mod:`dppla_bench.data.geometry`."""

import numpy as np
from numba import njit


@njit(cache=True)
def axis_rotation(axis: int, angle: float) -> np.ndarray:
    """Rotation by ``angle`` about axis ``axis`` (0, 1, 2): :func:`dppla_bench.data.geometry.axis_rotation`."""
    c, s = np.cos(angle), np.sin(angle)
    R = np.eye(3)
    j, k = (axis + 1) % 3, (axis + 2) % 3
    R[j, j] = c
    R[k, k] = c
    R[j, k] = -s
    R[k, j] = s
    return R


@njit(cache=True)
def matmul3(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """``A @ B`` for two 3x3 matrices, written out: numba's ``@`` calls BLAS, whose
    call costs more than the product at this size (the IK's residual makes millions)."""
    C = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            C[i, j] = A[i, 0] * B[0, j] + A[i, 1] * B[1, j] + A[i, 2] * B[2, j]
    return C


@njit(cache=True)
def matmul3t(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """``A @ B.T`` for two 3x3 matrices, written out (see :func:`matmul3`)."""
    C = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            C[i, j] = A[i, 0] * B[j, 0] + A[i, 1] * B[j, 1] + A[i, 2] * B[j, 2]
    return C


@njit(cache=True)
def axis_rotations(axis: int, angles: np.ndarray) -> np.ndarray:
    """``axis_rotation`` for each angle: :func:`dppla_bench.data.geometry.axis_rotations`."""
    out = np.empty((angles.shape[0], 3, 3))
    for f in range(angles.shape[0]):
        out[f] = axis_rotation(axis, angles[f])
    return out


@njit(cache=True)
def _skew(r: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


@njit(cache=True)
def rodrigues(axis: np.ndarray, s: float, c: float) -> np.ndarray:
    """Rotation about the unit vector ``axis`` by the angle whose sine and cosine
    are ``s`` and ``c``: ``I + s K + (1 - c) K^2`` (Rodrigues' formula).

    Parameters
    ----------
    axis : array (3,)
        A unit vector.
    s, c : float
        Sine and cosine of the angle.

    Returns
    -------
    array (3, 3)
    """
    K = _skew(axis)
    return np.eye(3) + s * K + (1.0 - c) * matmul3(K, K)


@njit(cache=True)
def exp_map(r: np.ndarray) -> np.ndarray:
    """Rotation matrix of a rotation vector: :func:`dppla_bench.data.geometry.exp_map`."""
    ang = np.sqrt(r[0] ** 2 + r[1] ** 2 + r[2] ** 2)
    if ang < 1e-12:
        return np.eye(3) + _skew(r)
    return rodrigues(r / ang, np.sin(ang), np.cos(ang))


@njit(cache=True)
def rotvec(R: np.ndarray) -> np.ndarray:
    """Rotation vector of a rotation matrix: :func:`dppla_bench.data.geometry.rotvec`."""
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
