"""The plain banded layered DPPLA programme: the reference of the exact engine.

Every segment cost once, no pruning (O(M n^2) time), optionally with a
segment-length cap. ``D_i[m]`` is the least error of a piecewise-linear
approximation of ``X[0..i]`` with ``m`` targets, the last at ``i``. Only the layers that can still lead to
exactly ``M`` targets at ``n - 1`` are stored (a band per row), which halves the
memory at rate 0.50. Each segment cost ``e(j, i)`` is computed once and applied to
all layers of row ``j`` in one contiguous min-plus loop; the breakpoints are then
recovered by recomputing the argmin on the way back, so no argmin table is kept.
The layers of a row are split in chunks run on the available threads.
"""

import numpy as np
from numba import njit, prange

from .config import CACHE, FASTMATH, INLINE, NOGIL, PARALLEL
from .costs import fit_bound, seg_cost

INF = np.inf


@njit(cache=CACHE)
def _band(n, M):
    lo = np.empty(n, np.int64)
    hi = np.empty(n, np.int64)
    off = np.empty(n + 1, np.int64)
    off[0] = 0
    for i in range(n):
        if i == 0:
            lo[i] = 1
            hi[i] = 1
        else:
            lo[i] = max(2, M - (n - 1 - i))
            hi[i] = min(i + 1, M)
        off[i + 1] = off[i] + max(0, hi[i] - lo[i] + 1)
    return lo, hi, off


@njit(cache=CACHE, inline=INLINE)
def _relax(D, kind, Xc, S, V, lo, hi, off, j, i, m0, m1):
    """Min-plus update of row ``i`` (layers ``m0..m1``) from row ``j``."""
    a = max(m0, lo[i], lo[j] + 1)
    b = min(m1, hi[i], hi[j] + 1)
    if a > b:
        return
    e = seg_cost(kind, Xc, S, V, j, i)
    src = off[j] + (a - 1 - lo[j])
    dst = off[i] + (a - lo[i])
    _minplus(D[dst : dst + b - a + 1], D[src : src + b - a + 1], e)


@njit(cache=CACHE, fastmath=FASTMATH)
def _minplus(dst, src, e):
    for k in range(dst.shape[0]):
        dst[k] = min(dst[k], src[k] + e)


@njit(cache=CACHE, parallel=PARALLEL, nogil=NOGIL)
def layered_dp(kind, Xc, S, V, M, max_len, n_chunks, block):
    """Exact DP for ``M`` targets with segments of at most ``max_len`` samples.

    Rows are processed in blocks of ``block`` rows: every earlier row ``j`` is read
    once per block and applied to all the rows of the block while it is in cache.
    Returns the target indices (int64, length ``M``) and the optimal error.
    """
    n = Xc.shape[0]
    jlow = np.maximum(np.arange(n) - max_len, 0)
    lo, hi, off = _band(n, M)
    D = np.full(off[n], INF)
    D[0] = 0.0
    for I in range(1, n, block):
        Iend = min(n, I + block)
        mlo = lo[I]
        mhi = hi[Iend - 1]
        if mhi < mlo:
            continue
        width = mhi - mlo + 1
        nc = n_chunks if width >= 128 * n_chunks else 1
        step = (width + nc - 1) // nc
        jmin = jlow[I]  # jlow is non-decreasing: the block's first row reaches farthest
        # rows before the block, chunks of layers in parallel
        for c in prange(nc):
            m0 = mlo + c * step
            m1 = min(mhi, m0 + step - 1)
            for j in range(I - 1, jmin - 1, -1):
                for i in range(I, Iend):
                    if j >= jlow[i]:
                        _relax(D, kind, Xc, S, V, lo, hi, off, j, i, m0, m1)
        # rows inside the block, in order
        for i in range(I + 1, Iend):
            for j in range(i - 1, max(I, jlow[i]) - 1, -1):
                _relax(D, kind, Xc, S, V, lo, hi, off, j, i, mlo, mhi)
    targets = np.empty(M, np.int64)
    targets[M - 1] = n - 1
    i = n - 1
    m = M
    while m > 1:
        best = INF
        bj = -1
        for j in range(i - 1, jlow[i] - 1, -1):
            if m - 1 < lo[j] or m - 1 > hi[j]:
                continue
            v = D[off[j] + (m - 1 - lo[j])] + seg_cost(kind, Xc, S, V, j, i)
            if v < best:
                best = v
                bj = j
        i = bj
        m -= 1
        targets[m - 1] = i
    return targets, D[off[n - 1] + (M - lo[n - 1])]


# --- exact penalised DPs over every segment, pruned by the fit bound -------------
#
# ``F_lam(i)`` (``G_lam(j)``), the least ``E + lam k`` of a chain from the first
# candidate to ``i`` (from ``j`` to the last), over EVERY segment skipping at most
# ``max_span`` candidates, not over a stored set. A segment costs at least its
# ``fit_bound`` minus ``slack`` (the rounding of one cost: they are different
# formulas), and ``fit_bound`` is a least-squares fit error, so it is superadditive
# over disjoint runs of samples: ``fit(a, b) >= fit(a, c) + fit(c + 1, b)``. Hence,
# with ``H(j) = min_{j' <= j} F(j') + fit(j', j)`` (the chains to ``j`` whose last
# segment is relaxed to its fit), every start ``j' <= j`` of a segment ending at
# ``i`` gives at least ``H(j) + fit(j + 1, i) + lam``: once that exceeds the best
# value found for ``i``, the scan of row ``i`` stops, and the result is the exact
# ``F_lam`` (the minimum over all segments) at the cost of the segments within
# reach of the bound. ``H(i)`` (a lower bound of it: the rounding slack is taken
# off every fit) comes from the same scan, stopped by the same bound. On a rough
# signal (a random walk) the reach is a few mean segments, where ``fit_bound <= ub``
# (a single segment under the whole budget) reaches a hundred times farther.


@njit(cache=CACHE, nogil=NOGIL)
def pruned_forward(kind, Xc, S, V, cand, max_span, lam, slack, kptr, kcost):
    """``(F, cnt, arg, H)``: ``F_lam`` over every segment (ties to fewer segments, as
    ``lagrange.forward``), its segment counts, best predecessors, and the lower
    bounds ``H[j] <= min_{j' <= j} F(j') + fit_bound(cand[j'], cand[j])``. The costs
    of a known dense set ``(kptr, kcost)`` (a window set; empty: none) are read, not
    recomputed."""
    N = cand.shape[0]
    known = kptr.shape[0] > 0
    F = np.full(N, INF)
    H = np.empty(N)
    cnt = np.zeros(N, np.int64)
    arg = np.zeros(N, np.int64)
    F[0] = 0.0
    H[0] = 0.0
    for i in range(1, N):
        b = cand[i]
        best = INF
        bc = 0
        bj = -1
        h = INF  # min over the starts scanned of F(j) + fit(j, i)
        g = INF  # the bound of the starts not scanned
        fit_next = 0.0  # fit(cand[j + 1], b), reused where cand[j] + 1 == cand[j + 1]
        for j in range(i - 1, -1, -1):
            # every start <= j: F(j') + fit(j', i) >= g
            if cand[j] + 1 == cand[j + 1]:
                g = H[j] + fit_next - slack
            else:
                g = H[j] + fit_bound(kind, Xc, S, V, cand[j] + 1, b) - slack
            if g >= min(h, best) and g + lam > best:
                g = INF
                break
            fit_next = fit_bound(kind, Xc, S, V, cand[j], b)
            if j < i - max_span:
                continue  # too long a segment: only the bound H goes on
            f = F[j] + fit_next - slack
            h = min(h, f)
            if f + lam > best:
                continue
            q = i - 1 - j
            if known and q < kptr[i + 1] - kptr[i]:
                e = kcost[kptr[i] + q]
            else:
                e = seg_cost(kind, Xc, S, V, cand[j], b)
            v = F[j] + e + lam
            if v < best or (v == best and cnt[j] + 1 < bc):
                best = v
                bc = cnt[j] + 1
                bj = j
        F[i] = best
        cnt[i] = bc
        arg[i] = bj
        H[i] = min(h, best, g)
    return F, cnt, arg, H


@njit(cache=CACHE, nogil=NOGIL)
def pruned_backward(kind, Xc, S, V, cand, max_span, lam, slack, kptr, kcost):
    """``(G, H)``: ``G_lam`` over every segment and the lower bounds
    ``H[i] <= min_{i' >= i} G(i') + fit_bound(cand[i], cand[i'])``, by the bound of
    :func:`pruned_forward` mirrored (the known costs read likewise)."""
    N = cand.shape[0]
    known = kptr.shape[0] > 0
    G = np.full(N, INF)
    H = np.empty(N)
    G[N - 1] = 0.0
    H[N - 1] = 0.0
    for j in range(N - 2, -1, -1):
        a = cand[j]
        best = INF
        h = INF
        g = INF
        fit_prev = 0.0  # fit(a, cand[i - 1]), reused where cand[i] - 1 == cand[i - 1]
        for i in range(j + 1, N):
            # every end >= i: fit(a, i') + G(i') >= g
            if cand[i] - 1 == cand[i - 1]:
                g = H[i] + fit_prev - slack
            else:
                g = H[i] + fit_bound(kind, Xc, S, V, a, cand[i] - 1) - slack
            if g >= min(h, best) and g + lam > best:
                g = INF
                break
            fit_prev = fit_bound(kind, Xc, S, V, a, cand[i])
            if i > j + max_span:
                continue
            f = G[i] + fit_prev - slack
            h = min(h, f)
            if f + lam > best:
                continue
            q = i - 1 - j
            if known and q < kptr[i + 1] - kptr[i]:
                e = kcost[kptr[i] + q]
            else:
                e = seg_cost(kind, Xc, S, V, a, cand[i])
            v = G[i] + e + lam
            if v < best:
                best = v
        G[j] = best
        H[j] = min(h, best, g)
    return G, H


@njit(cache=CACHE, parallel=PARALLEL, nogil=NOGIL)
def reduced_starts(kind, Xc, S, V, cand, jlow, H, G, lam, thr, slack):
    """For each candidate ``i``, the first start ``j >= jlow[i]`` such that no segment
    ``(j', i)``, ``j' < j``, has ``F(j') + e(j', i) + lam + G(i) <= thr`` (the
    reduced-cost test of ``lagrange.reduced_filter``, with ``F``, ``G`` over every
    segment: it keeps every segment of a chain within ``thr``), by the bound of
    :func:`pruned_forward` (``H`` from it). ``(i - 1, i)`` is always kept.

    The test at ``j`` (``H[j] + fit(cand[j] + 1, b) > r``) clears every start ``<= j``
    at once, so ANY start that fails it bounds the row: one is found by doubling
    steps down from ``i - 2``, then moved up by bisection towards the last that
    passed (O(log) fits a row instead of one per start; the row may keep a few
    starts more than the first failure from the top would, never fewer)."""
    N = cand.shape[0]
    out = np.zeros(N, np.int64)
    for i in prange(1, N):
        b = cand[i]
        r = thr - lam - G[i] + slack
        lowest = jlow[i]
        start = lowest
        p = i - 1  # the last start known to pass (or the row's end)
        q = i - 2
        step = 1
        found = False
        while q >= lowest:
            if H[q] + fit_bound(kind, Xc, S, V, cand[q] + 1, b) > r:
                found = True
                break
            p = q
            step *= 2
            q = max(p - step, lowest) if p > lowest else lowest - 1
        if found:
            while p - q > 1:
                m = (p + q) // 2
                if H[m] + fit_bound(kind, Xc, S, V, cand[m] + 1, b) > r:
                    q = m
                else:
                    p = m
            start = q + 1
        out[i] = min(max(start, lowest), i - 1)
    return out
