"""The exact engine: Lagrangian reduced-cost pruning, then a sparse layered DP.

1. A near-optimal solution (the penalised DP over short segments, its count made
   exact) bounds the optimum: ``ub``.
2. The segment set ``R``: every segment whose ``fit_bound`` is at most ``ub`` (no
   segment of a better solution is left out), costs computed once and stored.
3. The Lagrangian dual ``max_lam F_lam(n - 1) - lam (M - 1)`` is maximised over ``R``;
   a penalised optimum with exactly ``M - 1`` segments is the optimum. Every
   solution met on the way, its count made exact, may lower ``ub``.
4. The reduced-cost test with the forward and backward DPs ``F_lam``, ``G_lam`` keeps
   only the segments of ``R`` that can be in a solution of error ``<= ub``: ``C``.
5. On ``C``, the segment counts of the chains through each row and a few more
   penalties bound the layers a row can hold; the layered DP runs on those states.

Every step keeps every solution of error ``<= ub`` (plus a rounding slack), so the
answer is the optimum, with the same targets as the plain banded DP.
"""

import math
import os
_DEBUG = os.environ.get('ENGDEBUG')

import numpy as np

from .._kernels import lagrange as lg
from .._kernels.costs import total_error
from .._kernels.relaxed import adjust_count
from .._kernels.sparse import layer_ranges, sparse_layered

#: window factor of the first penalised DP (segments up to ``SPAN * n / M``)
SPAN = 3.0
#: penalties around the optimal one whose DPs bound the layers of each row
RANGE_FACTORS = (0.9, 0.97, 0.99, 1.0, 1.01, 1.03, 1.1)


class Bound:
    """The best known solution with ``M`` targets, no segment longer than
    ``max_len`` (``targets``, error ``ub``)."""

    def __init__(self, kind, Xc, S, V, M, max_len):
        self.args = (kind, Xc, S, V)
        self.M = M
        self.max_len = max_len
        self.ub = math.inf
        self.targets = None
        # the rounding of one segment cost (measured: below 4e-14 sum |Xc|^2 at n = 1e5)
        self.cost_slack = 1e-12 * float((Xc * Xc).sum())

    def offer(self, cand_targets):
        """Make a solution's count exact and keep it if it is the best so far."""
        t = adjust_count(*self.args, np.ascontiguousarray(cand_targets, np.int64), self.M)
        if np.diff(t).max() > self.max_len:
            return
        e = total_error(*self.args, t)
        if e < self.ub:
            self.ub, self.targets = e, t

    def fit_threshold(self):
        """Most ``fit_bound`` of a segment of a solution better than ``ub`` (with the
        rounding of one cost: ``fit_bound`` and ``seg_cost`` are different formulas)."""
        return self.ub * (1 + 1e-9) + self.cost_slack

    def threshold(self, lam):
        """``ub`` plus the rounding of a sum of stored costs penalised at ``lam``: every
        test below compares such sums (of the same stored costs) with ``ub``."""
        return self.ub + 1e-9 * (self.ub + abs(lam) * self.M) + 1e-300


def search(R, n_segments, lam, bound=None, close=0, max_evals=60):
    """Maximise the Lagrangian dual over the segment set ``R`` from the penalty ``lam``.

    The penalty is bracketed geometrically, then the bracket narrowed by
    interpolating the segment count as a power of the penalty while it is wide,
    and by intersecting the two bracketing dual lines at the end (where the dual
    is piecewise linear, this ends at its maximum). The search stops early once a
    bracketing count is within ``close`` of ``n_segments``. ``bound`` (a
    :class:`Bound`) is offered the solutions met. Returns ``(lam, value, hit)``: the
    best penalty, its dual value (a lower bound on the error of any
    ``n_segments``-segment solution in ``R``) and whether a penalised optimum had
    exactly ``n_segments`` segments (then ``value`` is that optimum).
    """
    K = n_segments
    best_val, best_lam = -math.inf, lam
    a = b = None  # (k, E, lam) with more, fewer segments than K
    intersection = False
    for _ in range(max_evals):
        F, cnt, arg = lg.forward(*R, lam)
        k = int(cnt[-1])
        E = float(F[-1]) - lam * k
        val = float(F[-1]) - lam * K
        if bound is not None and abs(k - K) <= 0.02 * K + 2:
            bound.offer(lg.chain(arg))
        if val > best_val:
            best_val, best_lam = val, lam
        if k == K:
            return lam, val, True
        if intersection:  # lam was where the lines of a and b cross
            line = a[1] + lam * a[0]
            if E + lam * k >= line - 1e-12 * abs(line):
                break  # no solution below both lines: lam maximises the dual
        if k > K:
            a = (k, E, lam)
        else:
            b = (k, E, lam)
        intersection = False
        if a is not None and b is not None:
            if min(a[0] - K, K - b[0]) <= close:
                break
            if a[0] - b[0] > 8:
                lam = a[2] * (b[2] / a[2]) ** (math.log(a[0] / K) / math.log(a[0] / b[0]))
            else:
                lam = (b[1] - a[1]) / (a[0] - b[0])
                intersection = True
        elif a is not None:  # too many segments: raise the penalty
            lam *= max(1.5, (k / K) ** 3)
        elif lam <= 1e-300:
            break  # fewer segments even for free: every solution costs 0
        else:
            lam /= max(1.5, (K / max(k, 1)) ** 3)
    return best_lam, best_val, False


def reduce(R, n_segments, lam, bound):
    """The segments of ``R`` whose reduced cost at ``lam`` does not exceed ``ub``."""
    F, _, _ = lg.forward(*R, lam)
    G, _ = lg.backward(*R, lam)
    return lg.reduced_filter(*R, F, G, lam, bound.threshold(lam) + lam * n_segments)


class Pruned:
    """What survives the bounds: the segment set ``C`` and the layers of each row."""

    def __init__(self, C, lo, hi, Gs, lams, thr, bound):
        self.C, self.lo, self.hi, self.Gs, self.lams, self.thr, self.bound = C, lo, hi, Gs, lams, thr, bound


def prune(kind, Xc, S, V, M, max_len):
    """Steps 1-5 of the module docstring; ``None`` when a zero-error solution exists."""
    n = Xc.shape[0]
    cand = np.arange(n, dtype=np.int64)
    K = M - 1
    bound = Bound(kind, Xc, S, V, M, max_len)
    bound.offer(np.round(np.linspace(0, n - 1, M)).astype(np.int64))
    if bound.ub == 0.0:
        return None
    # 1. a near-optimal solution from the penalised DP over short segments
    span = min(max_len, max(math.ceil((n - 1) / K), math.ceil(SPAN * n / M)))
    W = lg.build_set(kind, Xc, S, V, cand, np.maximum(cand - span, 0))
    lam, _, _ = search(W, K, bound.ub / K, bound, close=0.01 * K)
    del W
    # 2. every segment that fits under the bound, 3. the dual over them, 4. reduced costs
    R = lg.build_set(kind, Xc, S, V, cand, lg.fit_starts(kind, Xc, S, V, cand, max_len, bound.fit_threshold()))
    lam, _, hit = search(R, K, lam, bound, close=0.002 * K)
    C = reduce(R, K, lam, bound)
    del R
    if not hit:
        lam, _, _ = search(C, K, lam, bound)
        C = reduce(C, K, lam, bound)
    # 5. layer ranges from the chain counts and a few penalties around the best
    lams = np.array([lam * f for f in RANGE_FACTORS])
    Fs = np.empty((len(lams), n))
    Gs = np.empty((len(lams), n))
    for k, x in enumerate(lams):
        Fs[k] = lg.forward(*C, x)[0]
        Gs[k] = lg.backward(*C, x)[0]
    thr = bound.threshold(lams.max())
    lo, hi = layer_ranges(*lg.count_ranges(C[0], C[1]), Fs, Gs, lams, M, thr)
    return Pruned(C, lo, hi, Gs, lams, thr, bound)


def solve(kind, Xc, S, V, M, max_len):
    """Optimal targets for ``M`` targets, segments at most ``max_len`` samples long.

    Returns ``(targets, error)``, or ``(None, inf)`` if rounding defeated the slack
    (the caller then runs the plain DP).
    """
    p = prune(kind, Xc, S, V, M, max_len)
    if p is None:  # a zero-error solution: optimal
        t = np.round(np.linspace(0, Xc.shape[0] - 1, M)).astype(np.int64)
        return t, 0.0
    if _DEBUG:
        w = np.maximum(p.hi - p.lo + 1, 0)
        print('  |C|', len(p.C[2]), 'states', w.sum(), 'maxw', w.max(), 'ub', p.bound.ub, 'lam', p.lams[3])
    targets, err = sparse_layered(*p.C, p.lo, p.hi, M, p.Gs, p.lams, p.thr)
    if not np.isfinite(err):
        return None, math.inf
    return targets, err


def plain_pairs(n, max_len):
    """Segments the plain DP costs: every ``(j, i)`` up to ``max_len`` apart."""
    L = min(max_len, n - 1)
    return L * (L + 1) // 2 + (n - 1 - L) * L


#: measured on the benchmark machine (benchmarks/crossover.py, n = 30 .. 2000, four
#: rates, a gesture and a random walk): the plain DP costs about PAIR_SECONDS per
#: segment; the engine a fixed ENGINE_SECONDS plus ENGINE_SLOPE * n^2 / M
PAIR_SECONDS = 17e-9
ENGINE_SECONDS = 1.2e-4
ENGINE_SLOPE = 1.5e-7


def plain_is_faster(n, M, max_len):
    """Whether the plain banded DP is expected to beat the engine (small problems)."""
    return plain_pairs(n, max_len) * PAIR_SECONDS < ENGINE_SECONDS + ENGINE_SLOPE * n * n / M
