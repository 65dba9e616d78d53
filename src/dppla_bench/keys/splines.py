"""Least-squares B-splines on given knots, shared by the channels, and free-knot refinement.

A trajectory ``X`` (n, d) sampled at ``t = 0 .. n - 1`` is approximated by a clamped
B-spline of degree ``k`` (3: cubic, C2; 5: quintic, C4) ``S(t) = sum_j c_j B_j(t)``
whose knot vector is ``[0]*(k+1), interior, [n-1]*(k+1)``. With ``m`` interior knots
there are ``m + k + 1`` coefficients per channel (scipy's ``make_lsq_spline``).

Stored floats (the honest count of the rate-distortion table, the ends ``0`` and
``n - 1`` being implied by ``n`` as for every scheme): ``d (m + k + 1)``
coefficients, plus the ``m`` interior knot times unless the knots are evenly spaced
(then ``m`` follows from the number of coefficients).

These are the splines of the DPPLA spline schemes (:mod:`.spline_keys`) and of the
spline peers (:mod:`dppla_bench.compression.peers`); :class:`Fit` is what every scheme of
the compression benchmark returns.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.interpolate import BSpline, make_lsq_spline
from scipy.optimize import least_squares
from scipy.sparse import csr_matrix

from ..errors import InputError
from ..signals.validation import check_choice, check_integer, check_number, check_trajectory

#: spline degrees the schemes use
DEGREES: tuple[int, ...] = (3, 5)


@dataclass
class Fit:
    """A reconstruction and what it stores.

    Attributes
    ----------
    reconstruction : array (n, d)
        At every sample.
    stored_floats : int
        The honest count (key or knot times, values, coefficients, handles).
    n_keys : int
        Keys, or interior knots (summed over channels for per-channel schemes).
    setting : str
        How it was run (``M=120``, ``m=88``, ``K=[3]``...).
    even : bool
        The times are evenly spaced (a peer's choice, not the dynamic program's).
    """

    reconstruction: np.ndarray
    stored_floats: int
    n_keys: int
    setting: str
    even: bool = False


def check_degree(k: int) -> int:
    """A spline degree of :data:`DEGREES`.

    Parameters
    ----------
    k : int

    Returns
    -------
    int

    Raises
    ------
    InputError
        If ``k`` is not one of :data:`DEGREES`.
    """
    return int(check_choice(k, "k", DEGREES))


def full_knots(interior: npt.ArrayLike, n: int, k: int = 3) -> npt.NDArray[np.float64]:
    """Clamped knot vector of degree ``k`` on ``[0, n - 1]``.

    Parameters
    ----------
    interior : array (m,)
        Strictly increasing knots inside ``(0, n - 1)``.
    n : int
        Number of samples.
    k : int
        Degree.

    Returns
    -------
    array (m + 2 k + 2,)

    Raises
    ------
    InputError
        If ``interior`` is not strictly increasing inside ``(0, n - 1)``.
    """
    tau = np.asarray(interior, dtype=np.float64).ravel()
    if tau.size and (not np.all(np.isfinite(tau)) or tau[0] <= 0 or tau[-1] >= n - 1
                     or np.any(np.diff(tau) <= 0)):
        raise InputError(f"interior knots must be finite and strictly increasing inside (0, {n - 1})")
    return np.r_[[0.0] * (k + 1), tau, [float(n - 1)] * (k + 1)]


def uniform_interior(n: int, n_intervals: int) -> npt.NDArray[np.float64]:
    """Interior knots of ``n_intervals`` equal knot intervals on ``[0, n - 1]``.

    Parameters
    ----------
    n, n_intervals : int
        Samples, and knot intervals (``>= 1``).

    Returns
    -------
    array (n_intervals - 1,)
    """
    return np.linspace(0.0, n - 1.0, int(n_intervals) + 1)[1:-1]


def spline_floats(n_interior: int, d: int, *, k: int = 3, uniform: bool = False) -> int:
    """Stored floats of a clamped spline of degree ``k`` with ``n_interior`` interior knots.

    Parameters
    ----------
    n_interior : int
        Interior knots ``m >= 0``.
    d : int
        Channels sharing the knots.
    k : int
        Degree.
    uniform : bool
        Evenly spaced knots: the times are not stored.

    Returns
    -------
    int
        ``d (m + k + 1) + m`` (``d (m + k + 1)`` if uniform).

    Raises
    ------
    InputError
        If ``n_interior < 0`` or ``d < 1``.
    """
    m = check_integer(n_interior, "n_interior", minimum=0)
    d = check_integer(d, "d", minimum=1)
    return d * (m + k + 1) + (0 if uniform else m)


def max_interior_within(budget: float, d: int, *, k: int = 3, uniform: bool = False) -> int:
    """The most interior knots whose spline fits in ``budget`` floats (-1 if none does).

    Parameters
    ----------
    budget : float
        Stored floats allowed.
    d : int
        Channels sharing the knots.
    k : int
        Degree.
    uniform : bool
        Evenly spaced knots (no stored times).

    Returns
    -------
    int
    """
    per = d + (0 if uniform else 1)
    return int((budget - d * (k + 1)) // per) if budget >= d * (k + 1) else -1


def lsq_spline(X: npt.ArrayLike, interior: npt.ArrayLike, *, k: int = 3, method: str = "qr",
               w: npt.ArrayLike | None = None) -> BSpline:
    """Least-squares spline of degree ``k`` on the given interior knots, one fit for all channels.

    Parameters
    ----------
    X : array (n, d)
        Samples at ``t = 0 .. n - 1``.
    interior : array (m,)
        Strictly increasing knots inside ``(0, n - 1)``; every knot interval's basis
        must see data (Schoenberg-Whitney), which holds when knots are at least one
        sample apart.
    k : int
        Degree.
    method : {"qr", "norm-eq"}
        scipy's solver (``norm-eq``, the banded normal equations, is faster: the
        searches use it).
    w : array (n,), optional
        Sample weights.

    Returns
    -------
    scipy.interpolate.BSpline
        ``c`` of shape ``(m + k + 1, d)``.

    Raises
    ------
    InputError
        If the knots are not inside ``(0, n - 1)`` or strictly increasing.
    """
    X = np.asarray(X, dtype=np.float64)
    n = X.shape[0]
    t = full_knots(interior, n, k)
    return make_lsq_spline(np.arange(n, dtype=np.float64), X, t, k=k, w=w, method=method)


def evaluate_spline(spl: BSpline, n: int) -> npt.NDArray[np.float64]:
    """The spline at ``t = 0 .. n - 1``, as an ``(n, d)`` array.

    Parameters
    ----------
    spl : scipy.interpolate.BSpline
    n : int

    Returns
    -------
    array (n, d)
    """
    Y = spl(np.arange(n, dtype=np.float64))
    return Y if Y.ndim == 2 else Y[:, None]


def spline_sse(X: npt.ArrayLike, interior: npt.ArrayLike, *, k: int = 3, method: str = "norm-eq") -> float:
    """Sum of squared errors of the least-squares spline on ``interior``.

    Parameters
    ----------
    X : array (n, d)
    interior : array (m,)
    k : int
        Degree.
    method : str
        As in :func:`lsq_spline`.

    Returns
    -------
    float
    """
    X = np.asarray(X, dtype=np.float64)
    return float(((evaluate_spline(lsq_spline(X, interior, k=k, method=method), len(X)) - X) ** 2).sum())


def _sparsity(tau, n, d, reach):
    """Rows (samples x channels) each interior knot moves, to a support of ``reach`` intervals."""
    m = tau.size
    edges = np.r_[0.0, tau, n - 1.0]
    rows, cols = [], []
    for i in range(m):
        lo = edges[max(0, i + 1 - reach)]
        hi = edges[min(m + 1, i + 1 + reach)]
        t = np.arange(int(np.floor(lo)), min(n, int(np.ceil(hi)) + 1))
        r = (t[:, None] * d + np.arange(d)[None, :]).ravel()
        rows.append(r)
        cols.append(np.full(r.size, i))
    rows, cols = np.concatenate(rows), np.concatenate(cols)
    return csr_matrix((np.ones(rows.size, dtype=np.int8), (rows, cols)), shape=(n * d, m))


def refine_knots(X: npt.ArrayLike, interior: npt.ArrayLike, *, k: int = 3, min_gap: float = 1.0,
                 rounds: int = 3, max_nfev: int = 30,
                 reach: int | None = None) -> tuple[npt.NDArray[np.float64], float, float]:
    """Free-knot least squares: move the interior knots to lower the spline's SSE.

    Variable projection: the coefficients are the exact least-squares solution for the
    current knots, so the residual is a function of the knots alone, minimised by
    scipy's trust-region reflective ``least_squares`` with a banded finite-difference
    Jacobian (a knot's effect truncated to ``reach`` knot intervals either side; the
    objective itself is exact). Each round bounds every knot between the midpoints to
    its neighbours (less ``min_gap / 2``), so the knots stay strictly increasing, at
    least ``min_gap`` apart and inside ``[min_gap, n - 1 - min_gap]``; the bounds are
    re-centred between rounds. A local search: started from the DPPLA keys it finds a
    better spline near them, never a worse one, and never the global optimum for sure.

    Parameters
    ----------
    X : array (n, d)
    interior : array (m,)
        The start (e.g. the interior DPPLA keys), strictly increasing inside
        ``(0, n - 1)``.
    k : int
        Degree.
    min_gap : float
        Smallest knot spacing kept (samples).
    rounds : int
        Re-centrings of the bounds.
    max_nfev : int
        Function evaluations of each ``least_squares`` round.
    reach : int, optional
        Knot intervals a knot is assumed to influence (Jacobian sparsity); default ``k + 1``.

    Returns
    -------
    interior : array (m,)
        The refined knots.
    sse_start, sse_end : float
        SSE of the start and of the result; ``sse_end <= sse_start`` always (the start is
        returned when no round improved it).

    Raises
    ------
    InputError
        If ``X`` has fewer than 8 samples or the start knots are not valid.
    """
    X = check_trajectory(X, min_samples=8)
    n, d = X.shape
    tau = np.asarray(interior, dtype=np.float64).copy()
    full_knots(tau, n, k)
    min_gap = check_number(min_gap, "min_gap", exclusive_minimum=0)
    reach = k + 1 if reach is None else int(reach)
    start = spline_sse(X, tau, k=k)
    best, best_sse = tau.copy(), start
    if tau.size == 0 or start == 0:
        return best, start, start
    half = 0.5 * min_gap
    norm = 1.0 / np.sqrt(start / X.size)  # residuals of RMS 1 at the start
    for _ in range(int(rounds)):
        edges = np.r_[0.0, best, n - 1.0]
        mids = 0.5 * (edges[:-1] + edges[1:])
        lo, hi = mids[:-1] + half, mids[1:] - half
        lo[0], hi[-1] = max(lo[0], min_gap), min(hi[-1], n - 1 - min_gap)
        ok = lo < hi
        if not ok.any():
            break
        x0 = np.where(ok, np.clip(best, lo, hi), best)
        free = np.flatnonzero(ok)  # knots whose bracket is empty (already at min_gap) stay

        def resid(z, x0=x0, free=free):
            t = x0.copy()
            t[free] = z
            return norm * (evaluate_spline(lsq_spline(X, t, k=k, method="norm-eq"), n) - X).ravel()

        jac = _sparsity(x0, n, d, reach)[:, free]
        try:
            res = least_squares(resid, x0[free], bounds=(lo[free], hi[free]), jac_sparsity=jac, method="trf",
                                max_nfev=max_nfev, x_scale="jac", xtol=1e-10, ftol=1e-10, gtol=1e-12)
        except (ValueError, np.linalg.LinAlgError):
            break
        t = x0.copy()
        t[free] = res.x
        if np.any(np.diff(np.r_[0.0, t, n - 1.0]) <= 0):
            break
        val = spline_sse(X, t, k=k)
        if not val < best_sse * (1 - 1e-12):
            break
        gain = (best_sse - val) / best_sse
        best, best_sse = t, val
        if gain < 1e-4:
            break
    return best, start, best_sse


def lp_refit(X: npt.ArrayLike, interior: npt.ArrayLike, *, k: int = 3, p: float = 4.0,
             iters: int = 20) -> tuple[BSpline, float]:
    """Spline on the given knots minimising ``sum_t |X_t - S(t)|^p`` (Euclidean error per sample).

    Iteratively reweighted least squares, started from the least-squares fit (``p = 2``):
    each step solves the weighted least-squares fit on the same knots with weights
    ``|e_t|^(p - 2)`` and moves the coefficients ``1 / (p - 1)`` of the way to it (the
    Newton step of the ``L_p`` objective; the undamped step diverges for ``p > 3``);
    the iterate with the least ``L_p`` objective is returned. ``p > 2`` trades a little
    RMSE for a lower largest error (``p -> inf`` is the minimax fit); the stored floats
    are those of the same knots.

    Parameters
    ----------
    X : array (n, d)
    interior : array (m,)
    k : int
        Degree.
    p : float
        Norm exponent, ``>= 2``.
    iters : int
        Reweighting steps.

    Returns
    -------
    spl : scipy.interpolate.BSpline
    objective : float
        ``(sum_t |e_t|^p / n)^(1/p)`` of the returned spline.

    Raises
    ------
    InputError
        If ``p < 2`` (or ``X`` or the knots cannot be used).
    """
    p = check_number(p, "p", minimum=2.0)
    X = check_trajectory(X, min_samples=8)
    n = X.shape[0]
    spl = lsq_spline(X, interior, k=k)

    def objective(s):
        e = np.sqrt(((evaluate_spline(s, n) - X) ** 2).sum(axis=1))
        return float(np.mean(e ** p) ** (1.0 / p)), e

    best_val, e = objective(spl)
    best = spl
    for _ in range(int(iters)):
        if best_val == 0:
            break
        w = np.maximum(e, 1e-9 * e.max()) ** ((p - 2.0) / 2.0)
        target = lsq_spline(X, interior, k=k, w=w / w.max())
        spl = BSpline(spl.t, spl.c + (target.c - spl.c) / (p - 1.0), k)
        val, e = objective(spl)
        if val < best_val:
            best, best_val = spl, val
    return best, best_val
