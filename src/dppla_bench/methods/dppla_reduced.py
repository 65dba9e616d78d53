"""Reduced-search DPPLA (Kolesnikov & Franti): DP in a corridor, iterated."""

import math

import numpy as np

from .._kernels.relaxed import corridor_dp
from .._kernels.segment import total_error
from ._common import check_float_option, check_int_option, penalized_search, sums, to_exact_count


def corridor_refine(Xc, S, targets, width, max_iter):
    """Iterate the corridor DP of half-width ``width`` around ``targets``."""
    n = Xc.shape[0]
    M = len(targets)
    k = np.arange(M)
    err = total_error(Xc, targets)
    for _ in range(max_iter):
        lo = np.maximum(targets - width, k)
        hi = np.minimum(targets + width, n - M + k)
        lo[0] = hi[0] = 0
        lo[-1] = hi[-1] = n - 1
        new, new_err = corridor_dp(Xc, *S, lo, hi)
        if not new_err < err * (1 - 1e-12):
            break
        targets, err = new, new_err
    return targets


def reference(Xc, S, n_targets, w):
    """A fast near-optimal reference: the windowed Lagrangian DP, count made exact."""
    n = Xc.shape[0]
    cand = np.arange(n, dtype=np.int64)
    span = max(2, math.ceil(w * n / n_targets))
    _, sol, _ = penalized_search(Xc, S, cand, n_targets - 1, span)
    return to_exact_count(Xc, S, sol, n_targets)


def select(Xc, n_targets, *, width=5, max_iter=20, w=4.0):
    """Targets from reduced-search DP around a reference solution.

    Parameters
    ----------
    width : int
        Half-width of the corridor, in samples, around each reference target.
    max_iter : int
        Most corridor iterations; they stop as soon as the error stops falling.
    w : float
        Window factor of the Lagrangian DP that builds the reference.
    """
    width = check_int_option(width, "width", 1)
    max_iter = check_int_option(max_iter, "max_iter", 1)
    w = check_float_option(w, "w", 1.0)
    S = sums(Xc)
    ref = reference(Xc, S, n_targets, w)
    return corridor_refine(Xc, S, ref, width, max_iter)
