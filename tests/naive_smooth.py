"""Slow, obvious references for the smooth reconstructions (direct numpy, brute force)."""

import itertools

import numpy as np


def bernstein(s):
    u = 1.0 - s
    return np.c_[u**3, 3 * u * u * s, 3 * u * s * s, s**3]


def bezier_segment(X, a, b):
    """Least-squares Bezier of ``X[a..b]`` with the end points fixed: (cost, P1, P2)."""
    X = np.asarray(X, float)
    t = np.arange(a + 1, b)
    B = bernstein((t - a) / (b - a))
    Y = X[t] - np.outer(B[:, 0], X[a]) - np.outer(B[:, 3], X[b])
    P, *_ = np.linalg.lstsq(B[:, 1:3], Y, rcond=None)
    return float(((Y - B[:, 1:3] @ P) ** 2).sum()), P[0], P[1]


def hermite_segment(X, V, a, b):
    """Squared error of the Hermite segment, ``V`` in units of X per sample."""
    X = np.asarray(X, float)
    L = b - a
    t = np.arange(a + 1, b)
    P = np.stack([X[a], X[a] + L * V[a] / 3, X[b] - L * V[b] / 3, X[b]])
    return float(((X[t] - bernstein((t - a) / L) @ P) ** 2).sum())


def cubic_fit(X, a, b):
    """Least squared error of a free cubic in time over ``X[a..b]`` inclusive."""
    X = np.asarray(X, float)
    t = np.arange(a, b + 1)
    u = (t - t.mean()) / max(1, b - a)
    A = np.vander(u, 4)
    c, *_ = np.linalg.lstsq(A, X[t], rcond=None)
    return float(((X[t] - A @ c) ** 2).sum())


def total(cost, targets):
    return sum(cost(a, b) for a, b in zip(targets[:-1], targets[1:]))


def brute_force(cost, n, M):
    """Least total cost over every key set of size ``M`` (and one optimal set)."""
    best, arg = np.inf, None
    for inner in itertools.combinations(range(1, n - 1), M - 2):
        t = (0, *inner, n - 1)
        e = total(cost, t)
        if e < best:
            best, arg = e, t
    return best, arg


def naive_dp(cost, n, M):
    """O(M n^2) DP over directly evaluated costs: one more segment per pass."""
    C = np.array([[cost(a, b) if a < b else np.inf for b in range(n)] for a in range(n)])
    D = np.full(n, np.inf)
    D[0] = 0.0
    for _ in range(M - 1):
        D = np.min(D[:, None] + C, axis=0)  # least cost of one more segment, ending at each b
    return D[n - 1]
