"""Nested-approximation DPPLA (after Marteau & Menier, 2009).

A chain of resolutions ``n = N_0 > N_1 > ... > M`` with a constant ratio; each
level keeps about ``N_k / ratio`` of the points kept by the level above with a
windowed Lagrangian DP whose segment costs are always measured on the original
samples. The last level gives exactly ``M`` targets, and a corridor DP on the
original samples polishes them. Each level costs O(N_k * ratio * w), so the whole
is O(n) for a fixed ratio.
"""

import math

import numpy as np

from ._common import check_float_option, check_int_option, penalized_search, sums, to_exact_count
from .dppla_reduced import corridor_refine


def select(Xc, n_targets, *, ratio=4.0, w=4.0, width=2, max_iter=10, tol=1e-6):
    """Near-optimal targets in O(n).

    Parameters
    ----------
    ratio : float
        Reduction factor between two levels (> 1).
    w : float
        Window factor: a segment may skip up to ``w * ratio`` kept points.
    width, max_iter : int
        Corridor half-width (in targets) and iterations of the final polish
        (``max_iter=0`` skips it).
    tol : float
        The polish stops when an iteration lowers the error by less than this fraction.
    """
    ratio = check_float_option(ratio, "ratio", 1.0)
    w = check_float_option(w, "w", 1.0)
    width = check_int_option(width, "width", 1)
    max_iter = check_int_option(max_iter, "max_iter", 0)
    tol = check_float_option(tol, "tol", 0.0, inclusive=True)
    n = Xc.shape[0]
    S = sums(Xc)
    cand = np.arange(n, dtype=np.int64)
    while len(cand) > ratio * n_targets:
        goal = max(n_targets, int(round(len(cand) / ratio)))
        span = max(2, math.ceil(w * ratio))
        _, cand, _ = penalized_search(Xc, S, cand, goal - 1, span)
    span = max(2, math.ceil(w * len(cand) / n_targets))
    _, sol, _ = penalized_search(Xc, S, cand, n_targets - 1, span)
    targets = to_exact_count(Xc, S, sol, n_targets)
    if max_iter:
        targets = corridor_refine(Xc, S, targets, width, max_iter, tol)
    return targets
