"""Reconstructions from key samples: linear, cubic Bezier (free handles), cubic Hermite.

Between consecutive keys ``a < b`` (``L = b - a``, ``s = (t - a) / L``) the curve is
``(1-s)^3 X_a + 3 (1-s)^2 s P1 + 3 (1-s) s^2 P2 + s^3 X_b``.

- Linear: the chord (``P1, P2`` at a third and two thirds of it).
- Bezier: ``P1, P2`` minimise the squared error over the samples of the segment
  (a 2x2 normal system per segment).
- Hermite: ``P1 = X_a + L V_a / (3 fs)``, ``P2 = X_b - L V_b / (3 fs)`` from the
  derivative ``V`` (units of X per second) at the keys.

The keys are reproduced exactly.
"""

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ..errors import InputError
from ..methods import costs
from ..signals.kinematics import DEFAULT_DIFFERENTIATION, DIFFERENTIATORS, derivatives
from ..signals.validation import check_choice, check_positive, check_targets, check_trajectory
from ..utils import renamed_keywords, warn_renamed

#: the curves between keys: one per segment cost of the methods (whose error it is)
CURVES: tuple[str, ...] = costs.CURVES
#: the old name of :data:`CURVES`
KINDS = CURVES


@dataclass
class Keys:
    """What a reconstruction stores: its keys, the targets and what the curve keeps at them.

    Attributes
    ----------
    curve : {"linear", "bezier", "hermite"}
        The curve between the keys (:data:`CURVES`).
    times : int array (M,)
        Key sample indices.
    values : array (M, d)
        ``X`` at the keys.
    handles : array (M - 1, 2, d) or None
        Bezier inner control points ``P1, P2`` of each segment (in units of X).
    tangents : array (M, d) or None
        Hermite derivatives at the keys (units of X per second).
    fs : float
        Sampling rate (Hz): sample ``t`` is at time ``t / fs``.
    """

    curve: str
    times: np.ndarray
    values: np.ndarray
    handles: np.ndarray | None
    tangents: np.ndarray | None
    fs: float

    @property
    def kind(self) -> str:
        """The old name of :attr:`curve` (deprecated)."""
        warn_renamed("Keys.kind", "Keys.curve")
        return self.curve


@renamed_keywords(kind="curve")
def stored_floats(curve: str, n_targets: int, n_dims: int, uniform_times: bool = False) -> int:
    """How many numbers a reconstruction stores.

    Parameters
    ----------
    curve : {"linear", "bezier", "hermite"}
    n_targets, n_dims : int
        ``M >= 2`` and ``d >= 1``.
    uniform_times : bool
        Evenly spaced keys: the ``M`` key times are not stored.

    Returns
    -------
    int
        ``M (1 + d)`` linear, ``M (1 + 2 d)`` Hermite, ``M (1 + d) + 2 d (M - 1)`` Bezier.

    Raises
    ------
    InputError
        If ``curve`` is unknown, ``n_targets < 2`` or ``n_dims < 1``.
    """
    check_choice(curve, "curve", CURVES)
    M, d = int(n_targets), int(n_dims)
    if M < 2 or d < 1:
        raise InputError(f"n_targets must be >= 2 and n_dims >= 1; got {n_targets!r}, {n_dims!r}")
    per_key = {"linear": 1 + d, "bezier": 1 + d, "hermite": 1 + 2 * d}[curve]
    total = M * per_key + (2 * d * (M - 1) if curve == "bezier" else 0)
    return total - (M if uniform_times else 0)


def _segments(times):
    """Per sample ``t`` (excluding the last): its segment index and ``s``."""
    n = int(times[-1]) + 1
    seg = np.repeat(np.arange(len(times) - 1), np.diff(times))
    a = times[seg]
    s = (np.arange(n - 1) - a) / (times[seg + 1] - a)
    return seg, s


def _bernstein(s):
    u = 1.0 - s
    return u**3, 3.0 * u * u * s, 3.0 * u * s * s, s**3


def _fit_handles(X, times):
    """Least-squares ``P1, P2`` of every segment: ``(M - 1, 2, d)``."""
    seg, s = _segments(times)
    a, b = times[:-1], times[1:]
    D = X[b] - X[a]
    R = X[:-1] - X[a][seg] - s[:, None] * D[seg]  # residual from the chord (0 at keys)
    _, b1, b2, _ = _bernstein(s)
    cuts = times[:-1]
    r1 = np.add.reduceat(b1[:, None] * R, cuts, axis=0)
    r2 = np.add.reduceat(b2[:, None] * R, cuts, axis=0)
    g11, g12, g22 = (np.add.reduceat(w, cuts) for w in (b1 * b1, b1 * b2, b2 * b2))
    det = g11 * g22 - g12 * g12
    ok = det > 1e-12 * np.maximum(g11 * g22, 1e-300)
    with np.errstate(divide="ignore", invalid="ignore"):
        u1 = np.where(ok[:, None], (g22[:, None] * r1 - g12[:, None] * r2) / det[:, None], 0.0)
        u2 = np.where(ok[:, None], (g11[:, None] * r2 - g12[:, None] * r1) / det[:, None], 0.0)
        # one inner sample (L = 2, b1 = b2 there): the least-norm offsets, equal
        one = ~ok & (g11 > 0)
        half = np.where(one[:, None], (r1 + r2) / (4.0 * g11[:, None]), 0.0)
    u1, u2 = u1 + half, u2 + half
    P1 = X[a] + D / 3.0 + u1
    P2 = X[a] + 2.0 * D / 3.0 + u2
    return np.stack([P1, P2], axis=1)


@renamed_keywords(kind="curve")
def make_keys(X: npt.ArrayLike, targets: npt.ArrayLike, curve: str = "linear", *,
              V: npt.ArrayLike | None = None, fs: float = 120.0) -> Keys:
    """The stored keys of a reconstruction (see :class:`Keys`).

    Parameters
    ----------
    X : array (n_samples, n_dims)
    targets : int array
        Sorted key indices, first 0 and last ``n_samples - 1``.
    curve : {"linear", "bezier", "hermite"}
    V : array (n_samples, n_dims), optional
        Derivative of ``X`` (units per second) for Hermite; default: the study's
        estimate (:func:`dppla_bench.signals.kinematics.derivatives`, Savitzky-Golay).
    fs : float
        Sampling rate in Hz.

    Returns
    -------
    Keys
    """
    X = check_trajectory(X)
    t = check_targets(targets, X.shape[0])
    check_choice(curve, "curve", CURVES)
    fs = check_positive(fs, "fs")
    handles = tangents = None
    if curve == "bezier":
        handles = _fit_handles(X, t)
    elif curve == "hermite":
        tangents = derivative(X, V, fs)[t]
    return Keys(curve, t, X[t].copy(), handles, tangents, fs)


def derivative_min_samples(fs: float) -> int:
    """Fewest samples the study's derivative estimate takes at ``fs``.

    The default differentiation of :mod:`dppla_bench.signals.kinematics` is a
    Savitzky-Golay filter over ``window_s`` seconds (an odd window of at least
    ``polyorder + 2`` samples); it needs a window's worth of samples, and 8 at least.

    Parameters
    ----------
    fs : float
        Sampling rate in Hz.

    Returns
    -------
    int
        25 at 120 Hz (the 0.2 s window).
    """
    fs = check_positive(fs, "fs")
    if DEFAULT_DIFFERENTIATION != "savgol":  # a differentiation without a window
        return 8
    p = DIFFERENTIATORS["savgol"]  # the window as signals.kinematics sizes it
    return max(8, int(p["polyorder"]) + 2, int(round(float(p["window_s"]) * fs)) | 1)


def derivative(X: npt.NDArray[np.float64], V: npt.ArrayLike | None, fs: float) -> npt.NDArray[np.float64]:
    """``V`` checked against ``X``, or the study's derivative estimate of ``X``.

    Parameters
    ----------
    X, V, fs
        As in :func:`make_keys`.

    Returns
    -------
    array (n_samples, n_dims)
        ``V``, or the estimate.

    Raises
    ------
    InputError
        If ``V`` is not a finite array of the shape of ``X``, or, without ``V``, if
        ``X`` is shorter than the estimate needs (:func:`derivative_min_samples`).
    """
    if V is None:
        need = derivative_min_samples(fs)
        if X.shape[0] < need:
            raise InputError(
                f"X has {X.shape[0]} samples: the Hermite derivative estimate at fs={fs:g} Hz "
                f"(Savitzky-Golay, {need}-sample window) needs at least {need}; give V, the derivative"
            )
        return np.asarray(derivatives(X, fs)[0], dtype=np.float64)
    V = check_trajectory(V, name="V")
    if V.shape != X.shape:
        raise InputError(f"V must have the shape of X {X.shape}; got {V.shape}")
    return V


def evaluate(keys: Keys) -> npt.NDArray[np.float64]:
    """The reconstruction at every sample ``0 .. times[-1]`` from the keys alone.

    Parameters
    ----------
    keys : Keys

    Returns
    -------
    array (times[-1] + 1, n_dims)
    """
    t = keys.times
    Y = keys.values
    seg, s = _segments(t)
    if keys.curve == "linear":
        out = Y[seg] + s[:, None] * (Y[seg + 1] - Y[seg])
    else:
        if keys.curve == "bezier":
            P1, P2 = keys.handles[:, 0], keys.handles[:, 1]
        else:
            L = (np.diff(t) / (3.0 * keys.fs))[:, None]
            P1 = Y[:-1] + L * keys.tangents[:-1]
            P2 = Y[1:] - L * keys.tangents[1:]
        w0, w1, w2, w3 = (w[:, None] for w in _bernstein(s))
        out = w0 * Y[seg] + w1 * P1[seg] + w2 * P2[seg] + w3 * Y[seg + 1]
    out = np.vstack([out, Y[-1:]])
    out[t] = Y  # the keys exactly
    return out


@renamed_keywords(kind="curve")
def reconstruct(X: npt.ArrayLike, targets: npt.ArrayLike, curve: str = "linear", *,
                V: npt.ArrayLike | None = None, fs: float = 120.0,
                return_keys: bool = False) -> npt.NDArray[np.float64] | tuple[npt.NDArray[np.float64], Keys]:
    """The reconstruction of ``X`` from its keys at ``targets``, at every sample.

    Parameters
    ----------
    X, targets, curve, V, fs
        As in :func:`make_keys`.
    return_keys : bool
        Also return the :class:`Keys`.

    Returns
    -------
    Y : array (n_samples, n_dims)
    keys : Keys
        Only when ``return_keys``.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.c_[np.arange(5.0) ** 2]  # a parabola in time, one dimension
    >>> reconstruct(X, [0, 2, 4]).ravel().tolist()  # chords between the keys
    [0.0, 2.0, 4.0, 10.0, 16.0]
    >>> reconstruct(X, [0, 4], "bezier").ravel().round(6).tolist()  # a cubic holds it exactly
    [0.0, 1.0, 4.0, 9.0, 16.0]
    >>> V = np.c_[2.0 * np.arange(5.0)]  # its derivative, per second at fs = 1 Hz
    >>> reconstruct(X, [0, 4], "hermite", V=V, fs=1.0).ravel().round(6).tolist()
    [0.0, 1.0, 4.0, 9.0, 16.0]
    """
    keys = make_keys(X, targets, curve, V=V, fs=fs)
    out = evaluate(keys)
    return (out, keys) if return_keys else out


def reconstruction_errors(X: npt.ArrayLike, Y: npt.ArrayLike) -> dict[str, float]:
    """The errors of a reconstruction: squared, RMS, largest per sample and per channel.

    Parameters
    ----------
    X, Y : arrays (n, d)
        The trajectory and its reconstruction.

    Returns
    -------
    dict
        ``sse = sum |X - Y|^2``, ``rmse = sqrt(sse / n)``, ``max_euclid = max_t |X_t - Y_t|``
        (the largest Euclidean error of a sample) and ``max_channel = max_{t, c} |X_tc - Y_tc|``
        (the largest error of one coordinate), in the units of X.

    Raises
    ------
    InputError
        If the shapes differ.
    """
    X, Y = np.asarray(X, dtype=np.float64), np.asarray(Y, dtype=np.float64)
    if X.shape != Y.shape or X.ndim != 2:
        raise InputError(f"X and Y must be 2-D of the same shape; got {X.shape} and {Y.shape}")
    R = X - Y
    e2 = (R ** 2).sum(axis=1)
    sse = float((R ** 2).sum())
    return {"sse": sse, "rmse": float(np.sqrt(sse / len(X))), "max_euclid": float(np.sqrt(e2.max())),
            "max_channel": float(np.abs(R).max())}
