"""The exact layered DP over a pruned segment set, storing only the surviving states.

``D_i[m]`` is the least error of a chain of ``m`` targets from the first candidate
to ``i`` (the last at ``i``). Only the layers ``lo[i]..hi[i]`` of row ``i`` are stored:
the layer counts that bounds on both halves of a solution leave possible (see
:func:`layer_ranges`). Each segment cost is applied to the overlapping layers of its
two rows in one contiguous min-plus loop; the breakpoints are recovered by
recomputing the argmin on the way back (same scan order and tie rule as the plain
banded DP, so both return the same targets).
"""

import numpy as np
from numba import njit

from .config import CACHE, INLINE, NOGIL
from .lagrange import _start

INF = np.inf


@njit(cache=CACHE, inline=INLINE)
def _dual(F, lams, i, c):
    """``max_k F[k, i] - lams[k] * c``: a lower bound on the error of ``c`` segments."""
    best = -INF
    for k in range(lams.shape[0]):
        v = F[k, i] - lams[k] * c
        if v > best:
            best = v
    return best


@njit(cache=CACHE, inline=INLINE)
def _excess(Fs, Gs, lams, i, m, M):
    return _dual(Fs, lams, i, m - 1) + _dual(Gs, lams, i, M - m)


@njit(cache=CACHE, nogil=NOGIL)
def layer_ranges(fmin, fmax, gmin, gmax, Fs, Gs, lams, M, thr):
    """The layers each row can hold in a solution whose error is at most ``thr``.

    ``fmin..fmax`` (``gmin..gmax``) bound the segment counts of the chains that reach
    (leave) a row; ``Fs[k]`` and ``Gs[k]`` are the forward and backward penalised DPs at
    ``lams[k]``, so ``max_k Fs[k, i] - lams[k] (m - 1)`` bounds the error of any chain
    of ``m - 1`` segments to ``i``, and likewise after it. Their sum is convex in
    ``m``: the feasible layers form an interval, found by bisection.
    """
    return layer_ranges_span(fmin, fmax, gmin, gmax, Fs, Gs, lams, M, M, thr)


@njit(cache=CACHE, nogil=NOGIL)
def layer_ranges_span(fmin, fmax, gmin, gmax, Fs, Gs, lams, Mmin, M, thr):
    """:func:`layer_ranges` for every count of targets from ``Mmin`` to ``M``.

    The backward bound is taken at ``M`` targets, the loosest (the penalties are
    ``>= 0``, so a bound on ``M - m`` segments also bounds fewer); the counts of the
    chains leaving a row allow any total in ``Mmin..M``.
    """
    N = fmin.shape[0]
    lo = np.ones(N, np.int64)
    hi = np.zeros(N, np.int64)
    for i in range(N):
        if fmax[i] < 0 or gmax[i] < 0:
            continue
        a = max(fmin[i] + 1, Mmin - gmax[i])
        b = min(fmax[i] + 1, M - gmin[i])
        if a > b:
            continue
        # a minimiser of the convex excess: the first m whose right step is >= 0
        x, y = a, b
        while x < y:
            c = (x + y) // 2
            if _excess(Fs, Gs, lams, i, c + 1, M) >= _excess(Fs, Gs, lams, i, c, M):
                y = c
            else:
                x = c + 1
        if _excess(Fs, Gs, lams, i, x, M) > thr:
            continue
        mid = x
        # the first feasible layer at or below the minimiser, the last above it
        while a < x:
            c = (a + x) // 2
            if _excess(Fs, Gs, lams, i, c, M) <= thr:
                x = c
            else:
                a = c + 1
        lo[i] = a
        y = mid
        while y < b:
            c = (y + b + 1) // 2
            if _excess(Fs, Gs, lams, i, c, M) <= thr:
                y = c
            else:
                b = c - 1
        hi[i] = b
    return lo, hi


@njit(cache=CACHE, nogil=NOGIL)
def sparse_layered(ptr, pred, cost, lo, hi, M, Gs, lams, thr):
    """Least error of ``M`` targets over the segment set, layers of row ``i`` in
    ``lo[i]..hi[i]`` (both updated in place to the states that stay alive).

    A state whose value plus the backward bound ``max_k Gs[k, i] - lams[k] (M - m)``
    exceeds ``thr`` cannot lead to a solution of error ``<= thr`` and is dropped.
    Returns the targets (candidate positions, int64) and the error (inf if no
    solution of error ``<= thr`` exists).
    """
    N = ptr.shape[0] - 1
    D, base = layered_states(ptr, pred, cost, lo, hi, M, Gs, lams, thr)
    last = N - 1
    if not (lo[last] <= M <= hi[last]):
        return np.zeros(0, np.int64), INF
    return backtrack(ptr, pred, cost, D, base, lo, hi, M), D[base[last] + M]


@njit(cache=CACHE, nogil=NOGIL)
def layered_states(ptr, pred, cost, lo, hi, M, Gs, lams, thr):
    """The forward pass of :func:`sparse_layered`: the states ``D`` (state ``(i, m)`` at
    ``D[base[i] + m]``, alive when ``lo[i] <= m <= hi[i]``, both updated in place).

    The backward bound is taken at ``M`` targets: with ``lo``, ``hi`` from
    :func:`layer_ranges_span`, the last row then holds the least error of every
    count from ``Mmin`` to ``M`` (those within ``thr``).
    """
    N = ptr.shape[0] - 1
    off = np.zeros(N + 1, np.int64)
    for i in range(N):
        off[i + 1] = off[i] + max(0, hi[i] - lo[i] + 1)
    base = off[:N] - lo  # D[base[i] + m] is state (i, m), whatever lo[i] becomes
    D = np.full(off[N], INF)
    if hi[0] >= 1 >= lo[0]:
        D[base[0] + 1] = 0.0
    for i in range(1, N):
        if hi[i] < lo[i]:
            continue
        dst = base[i]
        for p in range(ptr[i], ptr[i + 1]):
            j = _start(ptr, pred, i, p)
            a = max(lo[i], lo[j] + 1)
            b = min(hi[i], hi[j] + 1)
            if a > b:
                continue
            e = cost[p]
            src = base[j] - 1
            for m in range(a, b + 1):
                v = D[src + m] + e
                if v < D[dst + m]:
                    D[dst + m] = v
        # keep the states that can still end within thr
        a = hi[i] + 1
        b = lo[i] - 1
        for m in range(lo[i], hi[i] + 1):
            if D[dst + m] + _dual(Gs, lams, i, M - m) > thr:
                D[dst + m] = INF
            else:
                a = min(a, m)
                b = m
        lo[i] = a if a <= b else lo[i]
        hi[i] = b if a <= b else lo[i] - 1
    return D, base


@njit(cache=CACHE, nogil=NOGIL)
def backtrack(ptr, pred, cost, D, base, lo, hi, M):
    """The targets of the state ``(last, M)`` of :func:`layered_states` (finite):
    back through the best predecessor again, the latest on ties."""
    N = ptr.shape[0] - 1
    last = N - 1
    targets = np.empty(M, np.int64)
    targets[M - 1] = last
    for m in range(M, 1, -1):
        i = targets[m - 1]
        best = INF
        for p in range(ptr[i], ptr[i + 1]):
            j = _start(ptr, pred, i, p)
            if lo[j] <= m - 1 <= hi[j] and D[base[j] + m - 1] + cost[p] < best:
                best = D[base[j] + m - 1] + cost[p]
                targets[m - 2] = j
    return targets
