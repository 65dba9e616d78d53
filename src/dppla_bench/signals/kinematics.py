"""Instantaneous and target-based kinematics (docs/design.md section 3).

Instantaneous speed, tangential acceleration and curvature come from numerical
derivatives computed by pysindy; the curvature
``sqrt(|X'|^2 |X''|^2 - (X'.X'')^2) / |X'|^3`` is defined in any dimension.
Target-based measures use the targets only.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

if TYPE_CHECKING:
    import pandas as pd

from .validation import check_positive, check_targets, check_trajectory
from ..errors import InputError

#: differentiation methods (pysindy) and their default parameters
DIFFERENTIATORS = {
    "finite_difference": {"order": 2},
    "savgol": {"window_s": 0.2, "polyorder": 3},
    "spline": {"s": 1e-5},
    "kalman": {"alpha": 1e-4},
}

#: the differentiations whose cost grows linearly with the samples (a fixed-width filter);
#: the smoothing spline and the Kalman smoother grow faster (36 s for 10000 samples, spline)
LINEAR_TIME = {"finite_difference": True, "savgol": True, "spline": False, "kalman": False}

#: default differentiation: Savitzky-Golay over 0.2 s, the lowest errors against the synthetic
#: ground truth among the candidates of results/tables/differentiation.csv
DEFAULT_DIFFERENTIATION = "savgol"


def _differentiator(method, fs, order, params):
    import pysindy as ps

    if method not in DIFFERENTIATORS:
        raise InputError(f"unknown differentiation method {method!r}; known: {sorted(DIFFERENTIATORS)}")
    p = dict(DIFFERENTIATORS[method])
    unknown = set(params) - set(p)
    if unknown:
        raise InputError(f"unknown option(s) {sorted(unknown)} for differentiation {method!r}; known: {sorted(p)}")
    p.update(params)
    if method == "finite_difference":
        return ps.FiniteDifference(order=int(p["order"]), d=order)
    if method == "savgol":
        win = max(int(p["polyorder"]) + 2, int(round(float(p["window_s"]) * fs)) | 1)
        # a fresh dict each time: pysindy's default smoother_kws is shared (mutable)
        return ps.SmoothedFiniteDifference(
            smoother_kws={"window_length": win, "polyorder": int(p["polyorder"])}, d=order
        )
    if order != 1:
        return None  # the derivative package's kinds give first derivatives only
    if method == "spline":
        return ps.SINDyDerivative(kind="spline", s=float(p["s"]))
    return ps.SINDyDerivative(kind="kalman", alpha=float(p["alpha"]))


def derivatives(X: npt.ArrayLike, fs: float, method: str = DEFAULT_DIFFERENTIATION,
                **params: float) -> tuple[np.ndarray, np.ndarray]:
    """First and second time derivatives of ``X`` (each ``(n, d)``).

    Parameters
    ----------
    X : array (n_samples, n_dims)
    fs : float
        Sampling rate in Hz.
    method : str
        One of :data:`DIFFERENTIATORS`.
    **params
        Options of that method (see :data:`DIFFERENTIATORS` for their defaults).

    Returns
    -------
    dX, ddX : arrays (n_samples, n_dims)
        Units of ``X`` per second and per second squared.

    Raises
    ------
    InputError
        If the method or one of its options is unknown.
    """
    X = check_trajectory(X, min_samples=8)
    fs = check_positive(fs, "fs")
    t = np.arange(X.shape[0]) / fs
    d1 = _differentiator(method, fs, 1, params)
    dX = np.asarray(d1(X, t=t))
    d2 = _differentiator(method, fs, 2, params)
    ddX = np.asarray(d2(X, t=t)) if d2 is not None else np.asarray(d1(dX, t=t))
    return dX, ddX


def kinematic_measures(dX: np.ndarray, ddX: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Speed, tangential acceleration and curvature from the two derivatives.

    Parameters
    ----------
    dX, ddX : arrays (n_samples, n_dims)

    Returns
    -------
    speed, acceleration, curvature : arrays (n_samples,)
        Curvature is NaN where the speed is 0 (it is undefined at rest).
    """
    speed = np.linalg.norm(dX, axis=1)
    dot = np.einsum("ij,ij->i", dX, ddX)
    a2 = np.einsum("ij,ij->i", ddX, ddX)
    with np.errstate(divide="ignore", invalid="ignore"):
        acc = np.where(speed > 0, dot / speed, 0.0)
        cross2 = np.maximum(speed**2 * a2 - dot**2, 0.0)
        curv = np.where(speed > 0, np.sqrt(cross2) / speed**3, np.nan)
    return speed, acc, curv


def kinematics(X: npt.ArrayLike, fs: float, *, method: str = DEFAULT_DIFFERENTIATION,
               **params: float) -> pd.DataFrame:
    """Instantaneous kinematics, one row per sample.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    fs : float
        Sampling rate in Hz.
    method, **params
        The differentiation (see :func:`derivatives`).

    Returns
    -------
    pandas.DataFrame
        Columns ``speed`` (m/s), ``acceleration`` (tangential, m/s^2) and
        ``curvature`` (1/m), indexed by sample.

    Examples
    --------
    A circle of radius 0.1 m run once a second: speed ``2 pi 0.1`` m/s, curvature 10/m.

    >>> import numpy as np
    >>> t = np.arange(240) / 120.0
    >>> X = 0.1 * np.c_[np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)]
    >>> k = kinematics(X, 120.0)
    >>> round(float(k["speed"][120]), 3), round(float(k["curvature"][120]), 1)
    (0.628, 10.0)
    """
    import pandas as pd  # here: the methods import this module, and a selection job needs no pandas

    dX, ddX = derivatives(X, fs, method, **params)
    speed, acc, curv = kinematic_measures(dX, ddX)
    return pd.DataFrame({"speed": speed, "acceleration": acc, "curvature": curv})


#: variants of the inverse target distance (docs/design.md 3, *choice*)
TARGET_CURVATURE = ("mean", "next")


def target_kinematics(X: npt.ArrayLike, targets: npt.ArrayLike, fs: float, *, curvature: str = "mean") -> pd.DataFrame:
    """Target-based velocity ``V_Tg``, acceleration ``A_Tg`` and inverse distance ``K_Tg``.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    targets : int array
        Sorted target sample indices, first 0 and last ``n_samples - 1``.
    fs : float
        Sampling rate in Hz.
    curvature : {"mean", "next"}
        ``K_Tg(i) = 2 / (D_{i-1} + D_i)`` (``"mean"``) or ``1 / D_i`` (``"next"``),
        with ``D_i = |X(n_{i+1}) - X(n_i)|``.

    Returns
    -------
    pandas.DataFrame
        One row per target, indexed by its sample index (``sample``), columns
        ``speed`` (V_Tg), ``acceleration`` (A_Tg), ``curvature`` (K_Tg); NaN where a
        target lacks the neighbours that define it, and inf where a distance is 0.

    Raises
    ------
    InputError
        If ``curvature`` is unknown (or ``X``, ``targets`` or ``fs`` is bad).

    Examples
    --------
    The same circle (radius 0.1 m, once a second) with a target every 12 samples:
    ``V_Tg`` is a chord over its time, ``K_Tg`` the inverse chord, a proxy of the
    curvature (10/m) that the study correlates on logs.

    >>> import numpy as np
    >>> t = np.arange(240) / 120.0
    >>> X = 0.1 * np.c_[np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)]
    >>> tk = target_kinematics(X, [*range(0, 240, 12), 239], 120.0)
    >>> round(float(tk.loc[120, "speed"]), 3), round(float(tk.loc[120, "curvature"]), 2)
    (0.588, 16.18)
    """
    import pandas as pd

    X = check_trajectory(X)
    targets = check_targets(targets, X.shape[0])
    fs = check_positive(fs, "fs")
    if curvature not in TARGET_CURVATURE:
        raise InputError(f"curvature must be one of {TARGET_CURVATURE}; got {curvature!r}")
    P = X[targets]
    t = targets / fs
    M = len(targets)
    V = np.full(M, np.nan)
    A = np.full(M, np.nan)
    K = np.full(M, np.nan)
    D = np.linalg.norm(np.diff(P, axis=0), axis=1)  # D[i] = |P[i+1] - P[i]|
    if M >= 3:
        V[1:-1] = np.linalg.norm(P[2:] - P[:-2], axis=1) / (t[2:] - t[:-2])
        with np.errstate(divide="ignore"):
            if curvature == "mean":
                K[1:-1] = 2.0 / (D[:-1] + D[1:])
            else:
                K[1:-1] = 1.0 / D[1:]
    if M >= 5:
        A[2:-2] = (V[3:-1] - V[1:-3]) / (t[3:-1] - t[1:-3])
    return pd.DataFrame(
        {"speed": V, "acceleration": A, "curvature": K},
        index=pd.Index(targets, name="sample"),
    )


def derivative_gain(method: str, fs: float, frequencies: npt.ArrayLike, *, duration_s: float = 3.0,
                    **params: float) -> np.ndarray:
    """Gain of a differentiation's first derivative against the ideal one, per frequency.

    A unit sine of frequency ``f`` has the derivative amplitude ``2 pi f``; the gain
    is the estimated derivative's amplitude over it, fitted by least squares to a
    sine and a cosine of that frequency on the samples 1 s away from the ends (so
    that a window shorter than a period still gives the amplitude). An ideal
    differentiator has gain 1 at every frequency; a smoothing one falls below 1 as
    the frequency rises, like a low-pass filter.

    Parameters
    ----------
    method : str
        One of :data:`DIFFERENTIATORS`.
    fs : float
        Sampling rate (Hz).
    frequencies : array
        Frequencies (Hz), below ``fs / 2``.
    duration_s : float
        Length of each test sine.
    **params
        Options of the method.

    Returns
    -------
    numpy.ndarray
        One gain per frequency.
    """
    fs = check_positive(fs, "fs")
    f = np.asarray(frequencies, float)
    t = np.arange(int(round(duration_s * fs))) / fs
    edge = int(round(1.0 * fs))
    X = np.sin(2 * np.pi * t[:, None] * f[None, :])  # one sine per column, differentiated at once
    dX = np.asarray(_differentiator(method, fs, 1, params)(X, t=t))[edge:-edge]
    w = 2 * np.pi * t[edge:-edge, None] * f[None, :]
    c, s = np.cos(w), np.sin(w)
    # least squares of each column on its own cosine and sine
    cc, ss, cs = (c * c).sum(0), (s * s).sum(0), (c * s).sum(0)
    yc, ys = (dX * c).sum(0), (dX * s).sum(0)
    det = cc * ss - cs * cs
    a, b = (yc * ss - ys * cs) / det, (ys * cc - yc * cs) / det
    return np.hypot(a, b) / (2 * np.pi * f)


def cutoff_hz(gains: npt.ArrayLike, frequencies: npt.ArrayLike) -> float:
    """The first frequency where a gain falls below ``1 / sqrt(2)`` (-3 dB), interpolated.

    Parameters
    ----------
    gains, frequencies : arrays
        A gain per frequency (ascending).

    Returns
    -------
    float
        inf when the gain never falls that low.
    """
    g, f = np.asarray(gains, float), np.asarray(frequencies, float)
    below = np.flatnonzero(g < 1 / np.sqrt(2))
    if not len(below):
        return float("inf")
    k = below[0]
    if k == 0:
        return float(f[0])
    return float(np.interp(1 / np.sqrt(2), [g[k], g[k - 1]], [f[k], f[k - 1]]))
