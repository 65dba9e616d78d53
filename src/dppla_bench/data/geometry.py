"""Rotation matrices, one definition for the whole package: axis rotations, the
exponential map (Rodrigues' formula) and its inverse, checked here and computed by
the private kernels of :mod:`dppla_bench.data._rotations` (which other kernels call)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from . import _rotations
from ..errors import InputError


def _axis(axis: int) -> int:
    if isinstance(axis, bool) or not isinstance(axis, (int, np.integer)) or axis not in (0, 1, 2):
        raise InputError(f"axis must be 0, 1 or 2 (x, y, z); got {axis!r}")
    return int(axis)


def _finite(a: npt.ArrayLike, shape: tuple[int, ...], name: str) -> np.ndarray:
    arr = np.ascontiguousarray(a, dtype=float)
    if arr.shape != shape or not np.isfinite(arr).all():
        raise InputError(f"{name} must be a finite array of shape {shape}; got shape {arr.shape}")
    return arr


def axis_rotation(axis: int, angle: float) -> np.ndarray:
    """Right-handed rotation by ``angle`` (rad) about axis ``0, 1, 2`` (x, y, z).

    Parameters
    ----------
    axis : {0, 1, 2}
    angle : float

    Returns
    -------
    array (3, 3)

    Raises
    ------
    InputError
        An axis other than 0, 1, 2 or an angle that is not finite.
    """
    angle = float(angle)
    if not np.isfinite(angle):
        raise InputError(f"angle must be finite; got {angle}")
    return _rotations.axis_rotation(_axis(axis), angle)


def axis_rotations(axis: int, angles: npt.ArrayLike) -> np.ndarray:
    """:func:`axis_rotation` for each angle.

    Parameters
    ----------
    axis : {0, 1, 2}
    angles : array (F,)
        Finite angles (rad).

    Returns
    -------
    array (F, 3, 3)

    Raises
    ------
    InputError
        A bad axis, or angles that are not a finite 1-D array.
    """
    a = np.ascontiguousarray(angles, dtype=float)
    if a.ndim != 1 or not np.isfinite(a).all():
        raise InputError(f"angles must be a finite 1-D array; got shape {a.shape}")
    return _rotations.axis_rotations(_axis(axis), a)


def exp_map(r: npt.ArrayLike) -> np.ndarray:
    """Rotation matrix of a rotation vector ``r`` (axis times angle), by Rodrigues' formula.

    Parameters
    ----------
    r : array (3,)

    Returns
    -------
    array (3, 3)

    Raises
    ------
    InputError
        Unless ``r`` is a finite 3-vector.
    """
    return _rotations.exp_map(_finite(r, (3,), "r"))


def rotvec(R: npt.ArrayLike) -> np.ndarray:
    """Rotation vector of a rotation matrix (the inverse of :func:`exp_map`).

    Parameters
    ----------
    R : array (3, 3)

    Returns
    -------
    array (3,)

    Raises
    ------
    InputError
        Unless ``R`` is a finite 3 x 3 matrix.
    """
    return _rotations.rotvec(_finite(R, (3, 3), "R"))


def rotation_between(u: npt.ArrayLike, v: npt.ArrayLike) -> tuple[np.ndarray, float]:
    """The smallest rotation taking direction ``u`` onto direction ``v``.

    Parameters
    ----------
    u, v : array (3,)
        Directions (any length but 0).

    Returns
    -------
    R : array (3, 3)
        For opposite directions, a half turn about an axis perpendicular to both.
    angle : float
        In degrees.
    """
    u = np.asarray(u, float) / np.linalg.norm(u)
    v = np.asarray(v, float) / np.linalg.norm(v)
    axis = np.cross(u, v)
    s, c = float(np.linalg.norm(axis)), float(u @ v)
    if s < 1e-12 and c > 0:
        R = np.eye(3)
    elif s < 1e-12:
        other = np.eye(3)[int(np.argmin(np.abs(u)))]
        perp = np.cross(u, other)
        R = _rotations.rodrigues(perp / np.linalg.norm(perp), 0.0, -1.0)
    else:
        R = _rotations.rodrigues(axis / s, s, c)
    return R, float(np.degrees(np.arctan2(s, c)))
