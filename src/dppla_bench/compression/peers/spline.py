"""Spline peers: what compressors already use, at a budget of stored floats.

Each peer takes a trajectory ``X`` (n, d) sampled at ``t = 0 .. n - 1`` and returns
its reconstruction at every sample with the honest count of what it stores (knot
times and coefficients; evenly spaced knots store no times; the ends ``0`` and
``n - 1`` are implied by ``n``, as for every scheme):

- :func:`uniform_spline`: evenly spaced keys and the not-a-knot cubic spline through
  them (``M d`` floats);
- :func:`uniform_lsq`: the least-squares spline on evenly spaced knots (scipy's
  ``make_lsq_spline``; ``d (m + k + 1)`` floats);
- :func:`fitpack` and :func:`fitpack_channels`: FITPACK's adaptive knots (Dierckx's
  ``parcur`` / ``curfit`` through scipy's ``make_splprep`` / ``make_splrep``), shared by
  the channels or each channel its own, the knot count set by the budget, and the
  least-squares spline on those knots (``m`` knot times + ``d (m + k + 1)``).
"""

from __future__ import annotations

import warnings

import numpy as np
import numpy.typing as npt
from scipy.interpolate import CubicSpline, make_lsq_spline, make_splprep, make_splrep

from ...errors import InputError
from ...keys.splines import (Fit, check_degree, evaluate_spline, lsq_spline, max_interior_within, spline_floats,
                             uniform_interior)
from ...signals.validation import check_n_targets, check_number, check_trajectory


def uniform_times(n_samples: int, n_keys: int) -> np.ndarray:
    """Key indices ``round(linspace(0, n - 1, M))``: known from ``n`` and ``M`` alone.

    Parameters
    ----------
    n_samples, n_keys : int

    Returns
    -------
    int array (n_keys,)
    """
    return np.unique(np.round(np.linspace(0, n_samples - 1, n_keys)).astype(np.int64))


def uniform_spline(X: npt.ArrayLike, n_keys: int) -> tuple[np.ndarray, np.ndarray]:
    """Keys at uniform times and the not-a-knot cubic spline through them.

    Stored numbers: ``M d`` (the times are implied).

    Parameters
    ----------
    X : array (n_samples, n_dims)
    n_keys : int

    Returns
    -------
    times : int array (n_keys,)
    reconstruction : array (n_samples, n_dims)
    """
    X = check_trajectory(X)
    M = check_n_targets(n_keys, X.shape[0])
    t = uniform_times(X.shape[0], M)
    if len(t) < 4:
        Y = np.column_stack([np.interp(np.arange(X.shape[0]), t, X[t, j]) for j in range(X.shape[1])])
        return t, Y
    return t, CubicSpline(t, X[t], axis=0, bc_type="not-a-knot")(np.arange(X.shape[0]))


def _budget(budget, minimum):
    b = check_number(budget, "budget")
    if b < minimum:
        raise InputError(f"budget={budget!r} is below the smallest model of this scheme ({minimum} floats)")
    return b


def uniform_lsq(X: npt.ArrayLike, budget: float, *, k: int = 3) -> Fit:
    """Least-squares spline of degree ``k`` on evenly spaced knots, as many as the budget allows.

    Parameters
    ----------
    X : array (n, d)
    budget : float
        Stored floats (``d (m + k + 1)``, ``m`` interior knots, no times).
    k : int
        Degree (3 or 5).

    Returns
    -------
    Fit
        ``n_keys`` the interior knots; ``even`` True.

    Raises
    ------
    InputError
        If ``budget < d (k + 1)``.
    """
    X = check_trajectory(X, min_samples=8)
    k = check_degree(k)
    n, d = X.shape
    _budget(budget, d * (k + 1))
    m = min(max_interior_within(budget, d, k=k, uniform=True), n - k - 1)
    Y = evaluate_spline(lsq_spline(X, uniform_interior(n, m + 1), k=k), n)
    return Fit(Y, spline_floats(m, d, k=k, uniform=True), m, f"m={m}", True)


def _splprep(X, nest, k):
    x = np.arange(len(X), dtype=np.float64)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # FITPACK warns when s is not reached: the knot count is the point
        spl, _ = make_splprep(list(X.T), u=x, k=k, s=1e-12 * float((X ** 2).sum()), nest=nest)
    return spl


def _splrep(x, y, nest, k):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return make_splrep(x, y, k=k, s=1e-12 * float((y ** 2).sum()), nest=nest)


def _fitted_within(make, room, d, k, n):
    """FITPACK's knots at the largest ``nest`` whose spline fits ``room`` floats."""
    m = min(max_interior_within(room, d, k=k), n - k - 1)
    nest = m + 2 * (k + 1)
    while True:
        spl = make(max(nest, 2 * (k + 1)))
        mi = len(spl.t) - 2 * (k + 1)
        if spline_floats(mi, d, k=k) <= room or nest <= 2 * (k + 1):
            return spl, mi, nest
        nest -= 1


def fitpack(X: npt.ArrayLike, budget: float, *, k: int = 3) -> tuple[Fit, Fit]:
    """FITPACK's adaptive knots (``scipy.interpolate.make_splprep``), shared by the channels.

    FITPACK (Dierckx's ``parcur``) adds knots where the residual is largest until the
    knot vector reaches ``nest`` (the smoothing target ``s`` is set negligibly small,
    so the knot count is what the budget fixes); ``nest`` is the largest whose spline
    fits the budget (``m`` interior knots + ``d (m + k + 1)`` coefficients).

    Parameters
    ----------
    X : array (n, d)
    budget : float
        Stored floats allowed.
    k : int
        Degree (3 or 5).

    Returns
    -------
    fitpack : Fit
        FITPACK's own smoothing spline on its knots.
    fitpack_lsq : Fit
        The least-squares spline on FITPACK's knots (same floats, never a larger SSE).

    Raises
    ------
    InputError
        If ``budget`` is below the smallest spline (no interior knot).
    """
    X = check_trajectory(X, min_samples=8)
    k = check_degree(k)
    n, d = X.shape
    _budget(budget, spline_floats(0, d, k=k))
    spl, mi, nest = _fitted_within(lambda nest: _splprep(X, nest, k), float(budget), d, k, n)
    x = np.arange(n, dtype=np.float64)
    Y = np.asarray(spl(x)).T  # make_splprep's spline has axis=1: (d, n)
    lsq = make_lsq_spline(x, X, spl.t, k=k)
    floats = spline_floats(mi, d, k=k)
    return (Fit(Y, floats, mi, f"nest={nest}"), Fit(evaluate_spline(lsq, n), floats, mi, f"nest={nest}"))


def fitpack_channels(X: npt.ArrayLike, budget: float, *, k: int = 3) -> Fit:
    """FITPACK per channel (``make_splrep``), each channel its own knots, the budget split evenly.

    Parameters
    ----------
    X : array (n, d)
    budget : float
        Per channel: ``m_c`` interior knots + ``m_c + k + 1`` coefficients; plus ``d - 1``
        stored knot counts.
    k : int
        Degree (3 or 5).

    Returns
    -------
    Fit
        The least-squares refit on each channel's FITPACK knots.

    Raises
    ------
    InputError
        If the budget is below ``d (k + 1) + d - 1``.
    """
    X = check_trajectory(X, min_samples=8)
    k = check_degree(k)
    n, d = X.shape
    _budget(budget, d * (k + 1) + d - 1)
    share = (float(budget) - (d - 1)) / d
    x = np.arange(n, dtype=np.float64)
    Y = np.empty_like(X)
    total, knots = d - 1, 0
    for c in range(d):
        spl, mi, _ = _fitted_within(lambda nest, c=c: _splrep(x, X[:, c], nest, k), share, 1, k, n)
        Y[:, c] = make_lsq_spline(x, X[:, c], spl.t, k=k)(x)
        total += spline_floats(mi, 1, k=k)
        knots += mi
    return Fit(Y, total, knots, "per channel")
