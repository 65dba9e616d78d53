"""The exact engine: Lagrangian reduced-cost pruning, then a sparse layered DP.

1. A near-optimal solution (the penalised DP over short segments, its count made
   exact) bounds the optimum: ``ub``.
2. The segment set ``R``: every segment whose ``fit_bound`` is at most ``ub`` and
   whose reduced cost at the penalty of step 1, with the exact penalised DPs over
   every segment (pruned by ``fit_bound``, ``_kernels.exact``) and its ``fit_bound``
   for its cost, is at most ``ub`` (no segment of a better solution is left out),
   costs computed once and stored.
3. The Lagrangian dual ``max_lam F_lam(n - 1) - lam (M - 1)`` is maximised over ``R``;
   a penalised optimum with exactly ``M - 1`` segments is the optimum. Every
   solution met on the way, its count made exact, may lower ``ub``.
4. The reduced-cost test with the forward and backward DPs ``F_lam``, ``G_lam`` keeps
   only the segments of ``R`` that can be in a solution of error ``<= ub``: ``C``.
5. On ``C``, the segment counts of the chains through each row and a few more
   penalties bound the layers a row can hold; the layered DP runs on those states.

Every step keeps every solution of error ``<= ub`` (plus a rounding slack), so the
answer is the optimum, with the same targets as the plain banded DP. Everything
works on candidate positions: the targets may be restricted to a sorted subset
``cand`` of the samples (the last level of ``dppla_nested``), ``max_span`` counting
candidates.
"""

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ._kernels import exact as ex
from ._kernels import lagrange as lg
from ._kernels.costs import BEZIER, HERMITE, LINEAR, total_error
from ._kernels.sparse import backtrack, layer_ranges, layer_ranges_span, layered_states, sparse_layered
from ._common import search, to_exact_count, window_set

#: window factor of the first penalised DP (segments up to ``SPAN * n / M``)
SPAN = 3.0
#: penalties around the optimal one whose DPs bound the layers of each row
RANGE_FACTORS = (0.9, 0.97, 0.99, 1.0, 1.01, 1.03, 1.1)
#: the reduced-cost cut of the segment set over every segment (``reach_starts``) runs
#: where the fit bound alone keeps more than this many times the window set's
#: segments (a rough signal: measured 20x on a random walk, 3x on a smooth reach,
#: where the cut costs more than the costs it saves)
REACH_FACTOR = 4.0
#: most stored segments (8 bytes each): beyond, the engine gives way to the plain DP.
#: It happens where ``fit_bound`` prunes little: very few targets (long segments),
#: or white noise, where one long segment fits no worse than many short ones
MAX_SEGMENTS = 200_000_000


class TooLarge(Exception):
    """The segment set would exceed :data:`MAX_SEGMENTS`."""


class Bound:
    """The best known solution with ``M`` targets on the candidates ``cand``, no
    segment skipping more than ``max_span`` of them (``targets``, error ``ub``).
    Called with a chain (candidate positions), it is a ``search`` visitor."""

    def __init__(self, args, M, cand, max_span):
        self.args, self.M, self.cand, self.max_span = args, M, cand, max_span
        self.allowed = None
        if len(cand) < args[1].shape[0]:
            self.allowed = np.zeros(args[1].shape[0], np.bool_)
            self.allowed[cand] = True
        self.ub = math.inf
        self.targets = None
        # the rounding of one segment cost (measured: below 4e-14 sum |Xc|^2 at n = 1e5)
        self.cost_slack = 1e-12 * float((args[1] * args[1]).sum())

    def __call__(self, arg, k):
        if abs(k - (self.M - 1)) <= 0.02 * self.M + 2:
            self.offer(lg.chain(arg))

    def offer(self, pos):
        """Make a solution's count exact and keep it if it is the best so far."""
        t = to_exact_count(self.args, self.cand[pos], self.M, self.allowed)
        if np.diff(np.searchsorted(self.cand, t)).max() > self.max_span:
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


def _both_ways(args, cand, max_span, lam, slack, W):
    """The exact forward and backward penalised DPs over every segment (W's costs
    read), side by side in two threads (the kernels release the GIL)."""
    with ThreadPoolExecutor(2) as pool:
        back = pool.submit(ex.pruned_backward, *args, cand, max_span, lam, slack, W[0], W[2])
        fwd = ex.pruned_forward(*args, cand, max_span, lam, slack, W[0], W[2])
        return fwd, back.result()


def reach_starts(args, cand, max_span, jlow, lam, n_segments, bound, W):
    """The first start of each row's segments that can be in a solution better than
    ``ub``: the reduced-cost test at ``lam`` with ``F_lam``, ``G_lam`` over EVERY
    segment (exact, pruned by ``fit_bound``: ``_kernels.exact.pruned_forward``), the
    segment's cost bounded below by its ``fit_bound``. Far tighter than ``fit_bound
    <= ub`` on a rough signal, where one long segment fits under the whole budget.
    The penalised optimum met on the way is offered to the bound."""
    slack = bound.cost_slack
    (_, cnt, arg, H), (G, _) = _both_ways(args, cand, max_span, lam, slack, W)
    bound(arg, int(cnt[-1]))
    return ex.reduced_starts(*args, cand, jlow, H, G, lam, bound.threshold(lam) + lam * n_segments, slack)


def reduce(R, n_segments, lam, bound):
    """The segments of ``R`` whose reduced cost at ``lam`` does not exceed ``ub``."""
    F, _, _ = lg.forward(*R, lam)
    G, _ = lg.backward(*R, lam)
    return lg.reduced_filter(*R, F, G, lam, bound.threshold(lam) + lam * n_segments)


class Pruned:
    """What survives the bounds: the segment set ``C`` and the layers of each row."""

    def __init__(self, C, lo, hi, Gs, lams, thr, bound):
        self.C, self.lo, self.hi, self.Gs, self.lams, self.thr, self.bound = C, lo, hi, Gs, lams, thr, bound


def reduced_set(args, M, max_span, cand):
    """Steps 1-4 of the module docstring: ``(bound, C, lam, dual, hit)``, where
    ``dual`` is the best dual value met (a lower bound on the optimum, equal to it
    when a penalised optimum had ``M`` targets: ``hit``); ``None`` when a zero-error
    solution exists."""
    N = len(cand)
    K = M - 1
    bound = Bound(args, M, cand, max_span)
    bound.offer(np.round(np.linspace(0, N - 1, M)).astype(np.int64))
    if bound.ub == 0.0:
        return None
    # 1. a near-optimal solution from the penalised DP over short segments
    span = min(max_span, max(math.ceil((N - 1) / K), math.ceil(SPAN * N / M)))
    lam = bound.ub / K
    W = (np.zeros(0, np.int64), None, np.zeros(0))
    if N * span <= MAX_SEGMENTS:
        W = window_set(args, cand, span)
        lam, _, _ = search(W, K, lam, bound, close=0.01 * K)
    # 2. every segment that fits under the bound and passes the reduced-cost test
    # over all segments (the window's costs reused), 3. the dual over them, 4. reduced costs
    jlow = lg.fit_starts(*args, cand, max_span, bound.fit_threshold())
    if np.sum(np.arange(N) - jlow) > REACH_FACTOR * len(W[2]):
        jlow = np.maximum(jlow, reach_starts(args, cand, max_span, jlow, lam, K, bound, W))
    if np.sum(np.arange(N) - jlow) > MAX_SEGMENTS:
        raise TooLarge(f"{N} candidates, {M} targets")
    R = lg.extend_set(*args, cand, jlow, W[0], W[2])
    del W
    lam, dual, hit = search(R, K, lam, bound, close=0.002 * K)
    C = reduce(R, K, lam, bound)
    del R
    if not hit:  # C holds every solution of error <= ub: its dual is a bound too
        lam, dual_c, hit = search(C, K, lam, bound)
        dual = max(dual, dual_c)
        C = reduce(C, K, lam, bound)
    return bound, C, lam, dual, hit


def _all(args, cand):
    if cand is None:
        return np.arange(args[1].shape[0], dtype=np.int64)
    return np.ascontiguousarray(cand, np.int64)


def dual_bound(args, M, max_span, cand=None):
    """A certified lower bound on the optimum: the Lagrangian dual over the segments
    that can be in a solution better than a known one (restricting the dual to a
    set that still holds the optimum keeps it a bound, and raises it). 0 (the dual
    at no penalty) where the set would be too large: a handful of targets on a
    long trajectory."""
    cand = _all(args, cand)
    if M == 2:
        return float(total_error(*args, cand[[0, -1]]))
    try:
        r = reduced_set(args, M, max_span, cand)
    except TooLarge:
        return 0.0
    return 0.0 if r is None else max(0.0, min(r[3], r[0].ub))


def prune(args, M, max_span, cand=None):
    """Steps 1-5 of the module docstring; ``None`` when a zero-error solution exists."""
    cand = _all(args, cand)
    r = reduced_set(args, M, max_span, cand)
    if r is None:
        return None
    bound, C, lam, _, hit = r
    # 5. layer ranges from the chain counts and a few penalties around the best (the
    # optimal penalty alone where it gave the optimum: C is little more than it)
    lams = np.array([lam * f for f in ((1.0,) if hit else RANGE_FACTORS)])
    Fs = np.empty((len(lams), len(cand)))
    Gs = np.empty((len(lams), len(cand)))
    for k, x in enumerate(lams):
        Fs[k] = lg.forward(*C, x)[0]
        Gs[k] = lg.backward(*C, x)[0]
    thr = bound.threshold(lams.max())
    lo, hi = layer_ranges(*lg.count_ranges(C[0], C[1]), Fs, Gs, lams, M, thr)
    return Pruned(C, lo, hi, Gs, lams, thr, bound)


def solve(args, M, max_span, cand=None):
    """Optimal ``M`` targets (on ``cand``, default all samples), no segment skipping
    more than ``max_span`` candidates.

    Returns ``(targets, error)``, or ``(None, inf)`` if rounding defeated the slack
    or the segment set would be too large (the caller then runs the plain DP).
    """
    try:
        p = prune(args, M, max_span, cand)
    except TooLarge:
        return None, math.inf
    if p is None:  # a zero-error solution: optimal
        c = _all(args, cand)
        return c[np.round(np.linspace(0, len(c) - 1, M)).astype(np.int64)], 0.0
    targets, err = sparse_layered(*p.C, p.lo, p.hi, M, p.Gs, p.lams, p.thr)
    if not np.isfinite(err):
        return None, math.inf
    return p.bound.cand[targets], err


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
#: what one segment cost adds over a LINEAR one (measured: a long smooth segment
#: costs 150-180 ns, from compensated moments, against 10-13 ns). The plain DP pays
#: it per pair, the engine per stored segment: about 3 n^2 / M of them (the window
#: set, whose costs the segment set reuses)
EXTRA_COST_SECONDS = {LINEAR: 0.0, BEZIER: 1.6e-7, HERMITE: 1.6e-7}


def plain_is_faster(n, M, max_len, kind=LINEAR):
    """Whether the plain banded DP is expected to beat the engine (small problems)
    for the segment-cost ``kind`` (the smooth costs move the crossover to smaller n)."""
    c = EXTRA_COST_SECONDS[kind]
    plain = plain_pairs(n, max_len) * (PAIR_SECONDS + c)
    return plain < ENGINE_SECONDS + (ENGINE_SLOPE + 3.0 * c) * n * n / M


#: penalty evaluations of :func:`fewest_within`'s search for the hull's crossing
FEWEST_EVALS = 200


def _crossing(R, limit, kmin, slack):
    """The two vertices of the lower convex hull of ``k -> opt(k)`` over ``R`` around
    ``limit``: ``a`` (``k`` segments, error ``<= limit``, the fewest such vertex) and
    ``b`` (the next vertex, error above the limit; None when ``a`` has the fewest
    segments any chain of ``R`` has). Each is ``(k, E, lam, arg)``."""
    a = b = None
    lam = limit / 64.0 + 1e-300
    intersection = False
    for _ in range(FEWEST_EVALS):
        F, cnt, arg = lg.forward(*R, lam)
        k = int(cnt[-1])
        E = float(F[-1]) - lam * k
        if intersection:  # lam is the slope of the chord from a to b
            line = a[1] + lam * a[0]
            if E + lam * k >= line - 1e-12 * abs(line) - slack:
                return a, b  # nothing below the chord: a and b are adjacent
        v = (k, E, lam, arg)
        if E <= limit:
            if a is None or k < a[0] or (k == a[0] and E < a[1]):
                a = v
            if k <= kmin:
                return a, None
        elif b is None or k > b[0] or (k == b[0] and E < b[1]):
            b = v
        if a is not None and b is not None:
            if a[0] - b[0] <= 1:
                return a, b
            lam = (b[1] - a[1]) / (a[0] - b[0])
            intersection = True
        elif a is not None:  # within the limit: raise the penalty for fewer segments
            lam *= 4.0
            intersection = False
        else:
            lam /= 4.0
            intersection = False
    raise RuntimeError("the penalty search did not converge (a bug)")


#: shortest window of the first penalised DPs of :func:`fewest_within`
FEWEST_SPAN = 8


def _fewest_set(args, cand, jlow, limit, slack):
    """Step 1 of :func:`fewest_within`: the segments (``jlow[i] <= j < i``, the fit
    bound) that can be in a chain within the limit with no more segments than a known
    one within it.

    The known chain (``k_a`` segments, error ``<= limit``) and a penalty ``lam`` come
    from the crossing over a window set (the segments of the fit bound up to a few
    mean ones; all of them where that is not many more: then no cut). A chain
    of ``k <= k_a`` segments and error ``<= limit`` through ``(j, i)`` has
    ``F(j) + e(j, i) + lam + G(i) <= limit + lam k_a`` for the penalised DPs ``F``, ``G``
    over EVERY segment (``_kernels.exact``, exact): the rows are cut where the fit
    bound fails that, and every count up to ``k_a`` keeps all its chains within the
    limit (no more is ever needed, ``k_a`` being feasible). Far fewer segments than
    ``fit_bound <= limit`` on a rough signal."""
    n = len(cand)
    span = FEWEST_SPAN
    W = None
    while W is None or (span < n - 1 and 3 * (n - 1) > span * a[0]):
        if W is not None:
            span = min(n - 1, max(2 * span, math.ceil(3 * (n - 1) / a[0])))
        W = lg.build_set(*args, cand, np.maximum(cand - span, jlow))
        a, b = _crossing(W, limit, int(lg.count_ranges(W[0], W[1])[0][-1]), slack)
    if np.sum(cand - jlow) <= REACH_FACTOR * len(W[2]):
        return lg.extend_set(*args, cand, jlow, W[0], W[2])
    lam = a[2] if b is None else (b[1] - a[1]) / (a[0] - b[0])
    (F, cnt, arg, H), (G, _) = _both_ways(args, cand, n, lam, slack, W)
    k = int(cnt[-1])
    ka = min(a[0], k) if float(F[-1]) - lam * k <= limit else a[0]
    thr = limit * (1 + 1e-9) + slack + lam * ka * (1 + 1e-9) + 1e-300
    jlow = np.maximum(jlow, ex.reduced_starts(*args, cand, jlow, H, G, lam, thr, slack))
    if np.sum(cand - jlow) > MAX_SEGMENTS:
        raise TooLarge(f"{n} samples, error limit {limit}")
    return lg.extend_set(*args, cand, jlow, W[0], W[2])


def fewest_within(args: tuple, limit: float) -> tuple[np.ndarray, float, int]:
    """The fewest targets whose least error (sum of segment costs) is at most ``limit``.

    One exact search for every count at once, instead of one DP per count:

    1. ``R``: every segment whose ``fit_bound`` is within the limit (with the rounding
       of one cost) and that can be in a chain within the limit with no more segments
       than a known one (:func:`_fewest_set`): a solution within the limit with at
       most that many segments uses no other, so such a count is feasible over ``R``
       exactly when it is feasible at all.
    2. The penalised DPs over ``R`` find the two adjacent vertices of the lower convex
       hull of the least error per count around the limit: ``a`` within it (its
       chain is optimal for its count), ``b`` beyond. The dual line through both
       proves every count below ``k_min`` segments infeasible (the Lagrangian bound).
    3. The counts ``k_min .. k_a - 1`` are decided at once: the segments of ``R``
       whose reduced cost allows a chain within the limit with at most ``k_a - 1``
       segments, then the layered DP over them for all those counts (the layers of a
       row bounded as in :func:`prune`); the last row holds the least error of each
       count, and the first within the limit is the fewest.

    Parameters
    ----------
    args : tuple
        The segment costs' arguments (:func:`dppla_bench.methods.costs.cost_args`), the
        centred trajectory second.
    limit : float
        The bound on the total error (the sum of the segment costs).

    Returns
    -------
    targets : int array
        The fewest targets within the limit, optimal for their count.
    error : float
        Their total error.
    proved : int
        The largest count of targets proved infeasible below the answer
        (``len(targets) - 1`` when certified; it can only be less when rounding
        defeats the slack, never seen).

    Raises
    ------
    TooLarge
        When ``R`` would exceed :data:`MAX_SEGMENTS`.
    """
    Xc = args[1]
    n = Xc.shape[0]
    cand = np.arange(n, dtype=np.int64)
    ends = cand[[0, n - 1]]
    e2 = float(total_error(*args, ends))
    if e2 <= limit or n <= 2:
        return ends, e2, 1
    slack = 1e-12 * float((Xc * Xc).sum())
    tol = 1e-9 * limit + slack
    jlow = lg.fit_starts(*args, cand, n, limit * (1 + 1e-9) + slack)
    R = _fewest_set(args, cand, jlow, limit, slack)
    kmin_R = int(lg.count_ranges(R[0], R[1])[0][-1])
    a, b = _crossing(R, limit, kmin_R, slack)
    ka = a[0]
    if b is None:  # no chain of R has fewer segments: a is the fewest
        return cand[lg.chain(a[3])], a[1], ka
    lam = (b[1] - a[1]) / (a[0] - b[0])
    # every K with E_a + lam (k_a - K) > limit is infeasible (K segments, K + 1 targets)
    kmin = max(b[0] + 1, int(math.floor(ka - (limit + tol - a[1]) / lam)))
    while kmin < ka and a[1] + lam * (ka - kmin) > limit + tol:
        kmin += 1
    while kmin > b[0] + 1 and a[1] + lam * (ka - (kmin - 1)) <= limit + tol:
        kmin -= 1
    if kmin >= ka:
        return cand[lg.chain(a[3])], a[1], ka
    Mmin, Mmax = kmin + 1, ka  # the target counts left to decide
    thr = limit + 1e-9 * (limit + lam * Mmax) + slack + 1e-300
    F = lg.forward(*R, lam)[0]
    G = lg.backward(*R, lam)[0]
    C = lg.reduced_filter(*R, F, G, lam, thr + lam * (Mmax - 1))
    del R, F, G
    lams = np.array([lam * f for f in RANGE_FACTORS])
    Fs = np.empty((len(lams), n))
    Gs = np.empty((len(lams), n))
    for k, x in enumerate(lams):
        Fs[k] = lg.forward(*C, x)[0]
        Gs[k] = lg.backward(*C, x)[0]
    lo, hi = layer_ranges_span(*lg.count_ranges(C[0], C[1]), Fs, Gs, lams, Mmin, Mmax, thr)
    D, base = layered_states(*C, lo, hi, Mmax, Gs, lams, thr)
    proved = kmin
    last = n - 1
    for M in range(Mmin, Mmax + 1):
        v = D[base[last] + M] if lo[last] <= M <= hi[last] else math.inf
        if v > limit + tol:
            if proved == M - 1:
                proved = M
            continue
        t = backtrack(*C, D, base, lo, hi, M)
        e = float(total_error(*args, t))
        if e <= limit:
            return t, e, proved
    return cand[lg.chain(a[3])], a[1], proved
