"""Reduced-search DPPLA (Kolesnikov & Franti): DP in a corridor, iterated."""

import math

import numpy as np

from .._kernels.relaxed import corridor_dp
from .._kernels.costs import LINEAR, empty_derivatives, total_error
from ._common import check_float_option, check_int_option, penalized_search, sums, to_exact_count


def corridor_refine(Xc, S, targets, width, max_iter, tol=1e-4):
    """Iterate the corridor DP around ``targets`` until the error falls by less
    than a fraction ``tol`` in one iteration (or ``max_iter`` iterations).

    Target ``k`` may move anywhere between the current targets ``k - width`` and
    ``k + width``: the corridor follows the solution's own spacing, so targets can
    migrate from one part of the gesture to another over the iterations.
    """
    n = Xc.shape[0]
    M = len(targets)
    k = np.arange(M)
    V = empty_derivatives(Xc.shape[1])
    err = total_error(LINEAR, Xc, S, V, targets)
    for _ in range(max_iter):
        lo = np.maximum(targets[np.maximum(k - width, 0)] + 1, k)
        hi = np.minimum(targets[np.minimum(k + width, M - 1)] - 1, n - M + k)
        lo = np.minimum(lo, targets)
        hi = np.maximum(hi, targets)
        lo[0] = hi[0] = 0
        lo[-1] = hi[-1] = n - 1
        new, new_err = corridor_dp(LINEAR, Xc, S, V, lo, hi)
        if new_err < err:
            targets, gain, err = new, err - new_err, new_err
            if gain > tol * err:
                continue
        break
    return targets


def reference(Xc, S, n_targets, w):
    """A fast near-optimal reference: the windowed Lagrangian DP, count made exact."""
    n = Xc.shape[0]
    cand = np.arange(n, dtype=np.int64)
    span = max(2, math.ceil(w * n / n_targets))
    _, sol, _ = penalized_search(Xc, S, cand, n_targets - 1, span)
    return to_exact_count(Xc, S, sol, n_targets)


def select(Xc, n_targets, *, width=2, max_iter=20, tol=1e-5, w=4.0):
    """Targets from reduced-search DP around a reference solution.

    Parameters
    ----------
    width : int
        Half-width of the corridor, in targets: target ``k`` may move between the
        reference targets ``k - width`` and ``k + width``.
    max_iter : int
        Most corridor iterations.
    tol : float
        The iterations stop when one lowers the error by less than this fraction.
    w : float
        Window factor of the Lagrangian DP that builds the reference.
    """
    width = check_int_option(width, "width", 1)
    max_iter = check_int_option(max_iter, "max_iter", 1)
    w = check_float_option(w, "w", 1.0)
    tol = check_float_option(tol, "tol", 0.0, inclusive=True)
    S = sums(Xc)
    ref = reference(Xc, S, n_targets, w)
    return corridor_refine(Xc, S, ref, width, max_iter, tol)
