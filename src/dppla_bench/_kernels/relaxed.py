"""Kernels of the relaxed DPPLA variants and of the Lagrangian certificate.

All costs are measured on the original samples ``Xc`` (mean-centred); ``cand``
holds the sorted sample indices a DP may place targets on.
"""

import numpy as np
from numba import njit

from .segment import line_fit_cost, seg_cost

INF = np.inf


@njit(cache=True, nogil=True)
def penalized_dp(Xc, S1, ST, S2, cand, lam, max_span, seg_bound=np.inf):
    """Single-layer DP ``min E + lam * (number of segments)`` over ``cand``.

    A segment may skip at most ``max_span`` candidates. Segments whose best affine
    fit alone exceeds ``seg_bound`` are skipped: with ``seg_bound`` = (penalised
    value of a known solution) - ``lam`` they cannot be in the optimum, so the
    result is exact. Returns the chosen candidate positions (sample indices), the
    error ``E`` of that solution and its penalised value. Ties go to fewer segments.
    """
    N = cand.shape[0]
    F = np.full(N, INF)
    cnt = np.zeros(N, np.int64)
    arg = np.zeros(N, np.int64)
    F[0] = 0.0
    jj = 0
    for i in range(1, N):
        best = INF
        bc = 0
        bj = 0
        ci = cand[i]
        jj = max(jj, i - max_span)
        while jj < i - 1 and line_fit_cost(Xc, S1, ST, S2, cand[jj], ci) > seg_bound:
            jj += 1
        for j in range(i - 1, jj - 1, -1):
            v = F[j] + seg_cost(Xc, S1, ST, S2, cand[j], ci) + lam
            if v < best or (v == best and cnt[j] + 1 < bc):
                best = v
                bc = cnt[j] + 1
                bj = j
        F[i] = best
        cnt[i] = bc
        arg[i] = bj
    k = cnt[N - 1]
    out = np.empty(k + 1, np.int64)
    i = N - 1
    for p in range(k, -1, -1):
        out[p] = cand[i]
        i = arg[i]
    err = F[N - 1] - lam * k
    return out, err, F[N - 1]


@njit(cache=True, nogil=True)
def adjust_count(Xc, S1, ST, S2, targets, M):
    """Greedily remove or insert targets until there are exactly ``M``.

    Removal drops the interior target whose removal costs least; insertion
    splits a segment at the sample that lowers the error most, taking the
    segment with the largest such gain.
    """
    t = list(targets)
    while len(t) > M:
        best = INF
        bk = 1
        for k in range(1, len(t) - 1):
            dlt = (seg_cost(Xc, S1, ST, S2, t[k - 1], t[k + 1])
                   - seg_cost(Xc, S1, ST, S2, t[k - 1], t[k])
                   - seg_cost(Xc, S1, ST, S2, t[k], t[k + 1]))
            if dlt < best:
                best = dlt
                bk = k
        t.pop(bk)
    while len(t) < M:
        best = -1.0
        bk = -1
        bp = -1
        for k in range(len(t) - 1):
            a = t[k]
            b = t[k + 1]
            if b - a < 2:
                continue
            base = seg_cost(Xc, S1, ST, S2, a, b)
            for p in range(a + 1, b):
                gain = base - seg_cost(Xc, S1, ST, S2, a, p) - seg_cost(Xc, S1, ST, S2, p, b)
                if gain > best:
                    best = gain
                    bk = k
                    bp = p
        t.insert(bk + 1, bp)
    out = np.empty(len(t), np.int64)
    for k in range(len(t)):
        out[k] = t[k]
    return out


@njit(cache=True, nogil=True)
def corridor_dp(Xc, S1, ST, S2, lo, hi):
    """Exact DP for ``M = len(lo)`` targets, target ``k`` restricted to samples
    ``lo[k]..hi[k]`` (``lo``/``hi`` non-decreasing, first and last fixed).

    Returns the targets and their error.
    """
    M = lo.shape[0]
    off = np.empty(M + 1, np.int64)
    off[0] = 0
    for k in range(M):
        off[k + 1] = off[k] + hi[k] - lo[k] + 1
    C = np.full(off[M], INF)
    A = np.zeros(off[M], np.int64)
    C[0] = 0.0
    for k in range(1, M):
        for p in range(lo[k], hi[k] + 1):
            best = INF
            bq = -1
            for q in range(lo[k - 1], min(hi[k - 1], p - 1) + 1):
                v = C[off[k - 1] + q - lo[k - 1]] + seg_cost(Xc, S1, ST, S2, q, p)
                if v < best:
                    best = v
                    bq = q
            C[off[k] + p - lo[k]] = best
            A[off[k] + p - lo[k]] = bq
    out = np.empty(M, np.int64)
    p = hi[M - 1]
    out[M - 1] = p
    for k in range(M - 1, 0, -1):
        p = A[off[k] + p - lo[k]]
        out[k - 1] = p
    return out, C[off[M - 1] + hi[M - 1] - lo[M - 1]]
