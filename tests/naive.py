"""Slow, obvious references for the selection engine (import them in any test).

Everything here is written for clarity, not speed: numpy interpolation for the
error, every subset for the brute force, a dense O(M n^2) table for the DP.
"""

import itertools

import numpy as np


def direct_error(X, targets):
    """The DPPLA objective by ``numpy.interp``: each dimension interpolated in time
    through the targets, squared residuals summed over samples and dimensions."""
    X = np.asarray(X, dtype=float)
    t = np.asarray(targets)
    time = np.arange(len(X))
    approx = np.column_stack([np.interp(time, t, X[t, k]) for k in range(X.shape[1])])
    return float(((X - approx) ** 2).sum())


def segment_costs(X, max_len=None):
    """Dense table ``cost[a, b]`` of the error of the segment ``[a, b]`` (inf if too long)."""
    n = len(X)
    max_len = n if max_len is None else max_len
    cost = np.full((n, n), np.inf)
    for a in range(n):
        for b in range(a + 1, min(n, a + max_len + 1)):
            cost[a, b] = direct_error(X[a : b + 1], [0, b - a])
    return cost


def brute_force(X, M, max_len=None):
    """Least error over every set of ``M`` targets (and one set reaching it)."""
    n = len(X)
    cost = segment_costs(X, max_len)
    best, best_t = np.inf, None
    for inner in itertools.combinations(range(1, n - 1), M - 2):
        t = (0, *inner, n - 1)
        e = sum(cost[a, b] for a, b in zip(t[:-1], t[1:]))
        if e < best:
            best, best_t = e, np.array(t)
    return best, best_t


def slow_dp(X, M, max_len=None):
    """The textbook O(M n^2) DP on directly evaluated segment costs: least error."""
    n = len(X)
    cost = segment_costs(X, max_len)
    D = np.full((M + 1, n), np.inf)
    D[1, 0] = 0.0
    for m in range(2, M + 1):
        for i in range(1, n):
            D[m, i] = np.min(D[m - 1, :i] + cost[:i, i])
    return D[M, n - 1]


def penalised_optimum(X, lam):
    """``min over every target set of E + lam * (number of segments)``, by a dense DP."""
    n = len(X)
    cost = segment_costs(X)
    F = np.full(n, np.inf)
    F[0] = 0.0
    for i in range(1, n):
        F[i] = np.min(F[:i] + cost[:i, i] + lam)
    return F[n - 1]


def greedy_count(X, targets, M):
    """Remove (cheapest removal) or insert (largest gain, earliest on ties) targets one
    at a time, recomputing every candidate move each time, until there are ``M``."""
    t = list(targets)
    cost = segment_costs(X)
    while len(t) > M:
        gains = [cost[t[k - 1], t[k + 1]] - cost[t[k - 1], t[k]] - cost[t[k], t[k + 1]]
                 for k in range(1, len(t) - 1)]
        t.pop(1 + int(np.argmin(gains)))
    while len(t) < M:
        moves = [(cost[a, b] - cost[a, p] - cost[p, b], -a, -p)
                 for a, b in zip(t[:-1], t[1:]) for p in range(a + 1, b)]
        _, a, p = max(moves)
        t.insert(t.index(-a) + 1, -p)
    return np.array(t)
