"""Exact layered DP over the smooth segment costs (interim, until the engine's dispatch).

Private numba kernels. ``kind`` is 1 (Bezier, free handles) or 2 (Hermite). The DP is
exact: a segment whose best free cubic fit (``cubic_fit_cost``, a lower bound on its
cost that never decreases as the interval grows) already exceeds ``bound``, the error
of a known solution with ``M`` keys, cannot be in a better solution, and since that
bound grows with the interval the allowed starts of the segments ending at ``i`` form an
interval ``[jlow[i], i - 1]`` with ``jlow`` non-decreasing (one O(n) sweep).
"""

import numpy as np
from numba import njit

from .smooth import bezier_cost, cubic_fit_cost, hermite_cost

BEZIER = 1
HERMITE = 2


@njit(cache=True, inline="always")
def smooth_cost(kind, Xc, S, V, a, b):
    if kind == HERMITE:
        return hermite_cost(Xc, S, V, a, b)
    return bezier_cost(Xc, S, a, b)


@njit(cache=True)
def allowed_starts(Xc, S, bound):
    """``jlow[i]``: the earliest start of a segment ending at ``i`` that can beat ``bound``."""
    n = Xc.shape[0]
    jlow = np.zeros(n, np.int64)
    j = 0
    for i in range(1, n):
        while j < i - 1 and cubic_fit_cost(Xc, S, j, i) > bound:
            j += 1
        jlow[i] = j
    return jlow


@njit(cache=True, nogil=True)
def smooth_dp(kind, Xc, S, V, M, bound):
    """Least total cost of ``M`` keys (first 0, last ``n - 1``): ``(targets, error)``.

    ``D[i, m]`` is the least cost of ``m + 1`` keys on ``X[0..i]``, the last at ``i``;
    each segment cost is computed once and applied to every layer of its start row.
    """
    n = Xc.shape[0]
    jlow = allowed_starts(Xc, S, bound)
    D = np.full((n, M), np.inf)
    D[0, 0] = 0.0
    for i in range(1, n):
        mlo = max(1, M - n + i)
        mhi = min(i, M - 1)
        for j in range(i - 1, jlow[i] - 1, -1):
            top = min(mhi, j + 1)
            if top < mlo:
                continue
            e = smooth_cost(kind, Xc, S, V, j, i)
            for m in range(mlo, top + 1):
                v = D[j, m - 1] + e
                if v < D[i, m]:
                    D[i, m] = v
    targets = np.empty(M, np.int64)
    targets[M - 1] = n - 1
    i = n - 1
    for m in range(M - 1, 0, -1):
        best = np.inf
        bj = -1
        for j in range(i - 1, jlow[i] - 1, -1):
            v = D[j, m - 1] + smooth_cost(kind, Xc, S, V, j, i)
            if v < best:
                best = v
                bj = j
        i = bj
        targets[m - 1] = i
    return targets, D[n - 1, M - 1]


@njit(cache=True)
def smooth_total(kind, Xc, S, V, targets):
    """Sum of the segment costs of consecutive keys."""
    e = 0.0
    for k in range(targets.shape[0] - 1):
        e += smooth_cost(kind, Xc, S, V, targets[k], targets[k + 1])
    return e
