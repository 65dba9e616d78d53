"""Slow, obvious references (import them in any test; no test keeps a local copy).

Everything here is written for clarity, not speed: numpy interpolation for the
error, every subset for the brute force, a dense O(M n^2) table for the DP, the
recursive Douglas-Peucker, least squares for the smooth segments and for the
partial correlation.
"""

import itertools

import numpy as np

# ---- the DPPLA objective and its optimum ------------------------------------------------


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


def total(cost, targets):
    """Sum of ``cost(a, b)`` over the segments of ``targets``."""
    return sum(cost(a, b) for a, b in zip(targets[:-1], targets[1:]))


def cost_brute_force(cost, n, M, candidates=None):
    """Least total ``cost(a, b)`` over every key set of size ``M`` (and one optimal
    set); with ``candidates`` (sorted, both ends included), over its subsets only."""
    best, arg = np.inf, None
    inner_points = range(1, n - 1) if candidates is None else [int(c) for c in candidates[1:-1]]
    for inner in itertools.combinations(inner_points, M - 2):
        t = (0, *inner, n - 1)
        e = total(cost, t)
        if e < best:
            best, arg = e, np.array(t)
    return best, arg


def cost_dp(cost, n, M):
    """O(M n^2) DP over directly evaluated costs: one more segment per pass."""
    C = np.array([[cost(a, b) if a < b else np.inf for b in range(n)] for a in range(n)])
    D = np.full(n, np.inf)
    D[0] = 0.0
    for _ in range(M - 1):
        D = np.min(D[:, None] + C, axis=0)  # least cost of one more segment, ending at each b
    return D[n - 1]


def brute_force(X, M, max_len=None, candidates=None):
    """Least DPPLA error over every set of ``M`` targets (of ``candidates``, when
    given), and one set reaching it."""
    cost = segment_costs(X, max_len)
    return cost_brute_force(lambda a, b: cost[a, b], len(X), M, candidates)


def slow_dp(X, M, max_len=None):
    """The textbook O(M n^2) DP on directly evaluated segment costs: least error."""
    cost = segment_costs(X, max_len)
    return cost_dp(lambda a, b: cost[a, b], len(X), M)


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


# ---- baselines -----------------------------------------------------------------------------


def douglas_peucker(X, tol):
    """The recursive Douglas-Peucker: the sorted indices it keeps at tolerance ``tol``
    (distance to the chord's segment, in ``X``'s dimensions)."""
    X = np.asarray(X, float)
    keep = {0, len(X) - 1}

    def split(a, b):
        if b - a < 2:
            return
        P, Q = X[a], X[b]
        L2 = ((Q - P) ** 2).sum()
        best, bp = -1.0, a + 1
        for t in range(a + 1, b):
            u = 0.0 if L2 == 0 else np.clip((X[t] - P) @ (Q - P) / L2, 0, 1)
            r = np.linalg.norm(X[t] - P - u * (Q - P))
            if r > best:
                best, bp = r, t
        if best > tol:
            keep.add(bp)
            split(a, bp)
            split(bp, b)

    split(0, len(X) - 1)
    return sorted(keep)


# ---- smooth reconstructions (docs/design.md 7) ------------------------------------------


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


# ---- statistics -------------------------------------------------------------------------


def residual_correlation(x, y, z):
    """Partial correlation by its definition: Pearson r of the residuals of ``x`` and
    ``y`` regressed on ``[1, z]``."""
    A = np.c_[np.ones_like(z), z]
    rx = x - A @ np.linalg.lstsq(A, x, rcond=None)[0]
    ry = y - A @ np.linalg.lstsq(A, y, rcond=None)[0]
    return np.corrcoef(rx, ry)[0, 1]
