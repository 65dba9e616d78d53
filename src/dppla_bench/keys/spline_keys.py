"""Splines whose knots DPPLA's dynamic program chooses: DP-segmented knot density, and DPPLA knots.

Why uniform splines beat keyed schemes at equal stored floats: a C2 cubic spline
spends ``d`` floats per knot (one coefficient per channel) and no time, where a
Bezier key costs ``1 + 3 d`` and a linear key ``1 + d``. A spline with a stored time
per knot pays ``1 + d`` and loses that edge wherever the best knot density is nearly
constant. :func:`density_spline` keeps the spline's price per knot and lets the
dynamic program place the knots:

* the time axis is cut into ``K`` segments ``[a_k, a_{k+1}]`` with ``m_k`` evenly
  spaced knot intervals each; stored: the ``K - 1`` interior boundaries and ``K - 1``
  counts (the last follows from the number of coefficients), then the
  ``d (sum m_k + k)`` coefficients of one clamped least-squares spline of degree ``k``
  (C^{k-1} everywhere, across the boundaries too). ``K = 1`` is the uniform spline
  (:func:`density_floats`);
* the boundaries and counts are an optimal segmentation
  (:func:`dppla_bench.methods.costs.density_segmentation`, DPPLA's dynamic program on
  another additive cost): the squared error a segment would have at spacing
  ``L / m``, read from a table of uniform least-squares fits at a ladder of spacings
  (:func:`residual_table`), plus ``lambda`` times its floats; ``lambda`` is bisected
  to the float budget (Lagrangian relaxation) and the floats left over are spent
  one knot interval at a time where the table promises most;
* the spline is refitted by least squares and the segmentation refined on the true
  squared error (:func:`refine_segments`, a local search that only accepts
  improvements: never worse than the dynamic program's spline).

``per_channel=True`` runs one segmentation per channel with one common ``lambda``
(``group_size=3``: per point of three coordinates, the joints of a skeleton):
the Lagrangian allocation of the budget between channels (at a common slope each
channel's curve is cut where the error per float is the same), each channel its own
knots and one coefficient per knot; the ``d - 1`` per-channel coefficient counts are
stored too.

:func:`dppla_knot_spline` is the other spline scheme of DPPLA: the exact DPPLA keys as
the knots of a least-squares spline (their times stored), moved by free-knot least
squares (:func:`dppla_bench.keys.splines.refine_knots`).

What is optimal and what is not: the segmentation is optimal for the table's cost
over its candidates (boundaries on a grid, counts from the ladder), not for the true
spline error, which is not additive over segments (the spline couples them); the
refinement and the free-knot search are local. A result whose knots come out evenly
spaced (one segment, or segments of one spacing) is marked ``even``: a uniform
spline, the peer's choice, not the dynamic program's.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from ..errors import InputError
from ..methods import exact_method
from ..methods.costs import density_segmentation, density_table_sse
from ..signals.validation import check_integer, check_number, check_trajectory
from ._lsq_screen import SCREEN_ABS, SCREEN_REL, lsq_spline_sse
from .selection import select_targets
from .splines import (Fit, check_degree, evaluate_spline, full_knots, lsq_spline, max_interior_within,
                      refine_knots, spline_floats, spline_sse)

#: relative spread of the knot spacings below which a result counts as evenly spaced
EVEN_SPREAD = 0.02
#: the multipliers the budget's bisection visits: 2^(-1 / LADDER) apart, over
#: LADDER_OCTAVES octaves below the coarsest fit's squared error
LADDER, LADDER_OCTAVES = 8, 48


@dataclass
class DensitySpline:
    """A DP-segmented spline, per group of channels sharing knots.

    Attributes
    ----------
    boundaries : list of float arrays
        Per group, segment boundaries ``0 = a_0 < ... < a_K = n - 1`` (sample times).
    counts : list of int arrays
        Per group, knot intervals ``m_k >= 1`` per segment.
    channels : list of int arrays
        Per group, the channels of ``X`` it fits (one group of all channels, or one per channel).
    reconstruction : array (n, d)
    stored_floats : int
    k : int
        Degree.
    """

    boundaries: list
    counts: list
    channels: list
    reconstruction: np.ndarray
    stored_floats: int
    k: int = 3

    @property
    def n_knots(self) -> int:
        """Interior knots summed over groups."""
        return int(sum(int(c.sum()) - 1 for c in self.counts))

    @property
    def even(self) -> bool:
        """Every knot interval of every group has one spacing (within :data:`EVEN_SPREAD`).

        Per channel, channels of different spacings are not even: the split of the
        budget between them is the scheme's choice (the common Lagrange multiplier).
        """
        return evenly_spaced(np.concatenate([np.diff(np.asarray(b, dtype=np.float64)) / np.asarray(c)
                                             for b, c in zip(self.boundaries, self.counts)]))

    def fit(self) -> Fit:
        """The result as a :class:`~dppla_bench.keys.splines.Fit` (setting: segments per group).

        Returns
        -------
        Fit
        """
        setting = f"K={[len(c) for c in self.counts]}"
        return Fit(self.reconstruction, self.stored_floats, self.n_knots, setting, self.even)


def evenly_spaced(spacings: npt.ArrayLike) -> bool:
    """True when knot spacings are one spacing (within :data:`EVEN_SPREAD`).

    Parameters
    ----------
    spacings : array
        Knot spacings, e.g. ``diff(boundaries) / counts`` of a segmentation.

    Returns
    -------
    bool
    """
    h = np.asarray(spacings, dtype=np.float64)
    return bool(h.max() <= h.min() * (1.0 + EVEN_SPREAD))


def density_floats(counts: npt.ArrayLike, d: int, k: int = 3) -> int:
    """Stored floats of one group: ``d (sum m + k)`` coefficients + ``2 (K - 1)`` boundaries and counts.

    The ``K - 1`` interior boundaries and ``K - 1`` of the counts are stored; the last
    count follows from the number of coefficients (as the uniform spline's knot count
    follows from its stored values), so ``K = 1`` costs what the uniform spline costs.

    Parameters
    ----------
    counts : int array (K,)
        Knot intervals per segment.
    d : int
        Channels of the group.
    k : int
        Degree.

    Returns
    -------
    int
    """
    c = np.asarray(counts, dtype=np.int64)
    return int(d * (c.sum() + k) + 2 * (c.size - 1))


def knots_of(boundaries: npt.ArrayLike, counts: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """Interior knots of a segmentation: ``m_k`` even intervals in each segment.

    Parameters
    ----------
    boundaries : array (K + 1,)
    counts : int array (K,)

    Returns
    -------
    array (sum m - 1,)
    """
    b = np.asarray(boundaries, dtype=np.float64)
    m = np.asarray(counts, dtype=np.int64)
    step = (b[1:] - b[:-1]) / np.maximum(m, 1)
    if m.size == 0 or np.any(m < 1) or np.any(step == 0):  # numpy's own special cases, as it does them
        pieces = [np.linspace(b[i], b[i + 1], int(c) + 1)[1:] for i, c in enumerate(counts)]
        return np.concatenate(pieces)[:-1]
    # every segment at once, rounded as np.linspace(a, b, m + 1)[1:]: j * step + a, the last b itself
    seg = np.repeat(np.arange(m.size), m)
    ends = np.cumsum(m)
    j = np.arange(1, ends[-1] + 1, dtype=np.float64) - np.repeat(ends - m, m)
    y = j * step[seg] + b[:-1][seg]
    y[ends - 1] = b[1:]
    return y[:-1]


def level_counts(n: int, *, min_spacing: float = 1.25, ratio: float = 1.08) -> npt.NDArray[np.int64]:
    """The ladder of global interval counts whose uniform fits make the cost table.

    Parameters
    ----------
    n : int
        Samples.
    min_spacing : float
        Finest knot spacing (samples).
    ratio : float
        Geometric step between spacings (``> 1``).

    Returns
    -------
    int array
        Increasing, from 1 to ``(n - 1) / min_spacing``.
    """
    top = max(1, int((n - 1) / min_spacing))
    steps = int(np.log(top) / np.log(ratio)) + 2 if top > 1 else 1
    c = np.unique(np.round(np.geomspace(1, top, steps)).astype(np.int64))
    return c[c >= 1]


def residual_table(X: npt.ArrayLike, counts: npt.ArrayLike, groups: Sequence[npt.ArrayLike], *, k: int = 3,
                   phases: int = 4) -> tuple[list[npt.NDArray[np.float64]], npt.NDArray[np.float64]]:
    """Per group of channels, prefix sums of the squared residuals of uniform fits at a ladder of spacings.

    Each level is the mean of ``phases`` uniform least-squares fits whose knot grids
    are shifted by ``h / phases`` (so that a segment's cost does not depend on where
    its knots fall by luck), then made non-increasing from coarse to fine levels,
    sample by sample and channel by channel.

    Parameters
    ----------
    X : array (n, d)
    counts : int array (J,)
        Interval counts of the uniform fits, increasing (:func:`level_counts`).
    groups : sequence of int arrays
        The channels each group sums.
    k : int
        Degree.
    phases : int
        Shifted knot grids averaged per level.

    Returns
    -------
    P : list of arrays (J, n + 1)
        Per group, ``P[j, t]`` = the sum over samples ``< t`` (and the group's
        channels) of level ``j``'s squared residual.
    h : array (J,)
        Knot spacing of each level, decreasing.
    """
    X = check_trajectory(X, min_samples=8)
    n, d = X.shape
    counts = np.asarray(counts, dtype=np.int64)
    h = (n - 1.0) / counts
    P = [np.zeros((counts.size, n + 1)) for _ in groups]
    prev = None
    for j, hj in enumerate(h):
        R = np.zeros((n, d))
        for p in range(int(phases)):
            first = hj * (p / phases if p else 1.0)
            tau = np.arange(first, n - 1.0 - 0.5 * hj / phases, hj) if hj < n - 1 else np.empty(0)
            tau = tau[(tau > 0.5) & (tau < n - 1.5)]
            R += (evaluate_spline(lsq_spline(X, tau, k=k, method="norm-eq"), n) - X) ** 2
        R /= phases
        if prev is not None:
            np.minimum(R, prev, out=R)
        prev = R
        for g, ch in enumerate(groups):
            np.cumsum(R[:, ch].sum(axis=1), out=P[g][j, 1:])
    return P, h


def _fill(groups, budget, used, h):
    """Spend the floats left: one interval at a time where the table gains most per float."""

    def push(heap, gi, i):
        Pg, bnd, cnt, dg = groups[gi]
        a, b = int(bnd[i]), int(bnd[i + 1])
        if cnt[i] + 1 <= b - a:
            last = i == cnt.size - 1
            gain = density_table_sse(Pg, h, a, b, cnt[i], last) - density_table_sse(Pg, h, a, b, cnt[i] + 1, last)
            heapq.heappush(heap, (-gain / dg, gi, i))

    heap: list = []
    for gi, g in enumerate(groups):
        for i in range(g[2].size):
            push(heap, gi, i)
    while heap and used < budget:
        _, gi, i = heapq.heappop(heap)
        dg = groups[gi][3]
        if used + dg > budget:
            continue
        groups[gi][2][i] += 1
        used += dg
        push(heap, gi, i)
    return used


def refine_segments(X: npt.ArrayLike, boundaries: npt.ArrayLike, counts: npt.ArrayLike, *, k: int = 3,
                    step: float = 8.0, min_step: float = 0.25,
                    sweeps: int = 6) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int64], float, float]:
    """Local search on the true least-squares SSE: move boundaries, trade intervals.

    Moves, each accepted only when it lowers the SSE of the refitted spline: shift one
    interior boundary by ``+-step`` (continuous times; the step halves down to
    ``min_step`` when a sweep finds nothing), and move one knot interval from a segment
    to a neighbour (floats unchanged). Boundaries stay strictly increasing with at least
    one sample per interval.

    A candidate is first screened by :func:`~dppla_bench.keys._lsq_screen.lsq_spline_sse`
    (the same fit in one numba pass, to rounding); only those not clearly worse than the
    best so far are fitted exactly, and every decision is taken on the exact SSE, so the
    screen changes the time, not the result. Candidates the search revisits are not refitted.

    Parameters
    ----------
    X : array (n, d)
        The channels sharing the knots.
    boundaries : array (K + 1,)
        ``0 = a_0 < ... < a_K = n - 1``.
    counts : int array (K,)
    k : int
        Degree.
    step, min_step : float
        First and last boundary step (samples).
    sweeps : int
        Sweeps at most per step size (a sweep without improvement halves the step).

    Returns
    -------
    boundaries : array (K + 1,)
    counts : int array (K,)
    sse_start, sse_end : float
        ``sse_end <= sse_start``.
    """
    X = check_trajectory(X, min_samples=2)
    b = np.asarray(boundaries, dtype=np.float64).copy()
    c = np.asarray(counts, dtype=np.int64).copy()
    n = X.shape[0]
    Xc = np.ascontiguousarray(X)
    margin = SCREEN_ABS * float((Xc ** 2).sum())
    seen: dict = {}  # candidate -> its cost (the search revisits some)

    def cost(bb, cc, best=np.inf):
        """The candidate's exact SSE; inf where infeasible or, screened, clearly above ``best``.

        ``best`` only decreases during the search, so a candidate screened out once stays
        out: the memo's inf says "not better", which is all the search asks.
        """
        key = (bb.tobytes(), cc.tobytes())
        if key not in seen:
            seen[key] = _cost(bb, cc, best)
        return seen[key]

    def _cost(bb, cc, best):
        if np.any(np.diff(bb) < cc):  # an interval shorter than one sample
            return np.inf
        try:
            tau = knots_of(bb, cc)
            if best < np.inf:
                screened = lsq_spline_sse(Xc, full_knots(tau, n, k), k)
                if screened > best + SCREEN_REL * best + margin:
                    return np.inf
            return spline_sse(X, tau, k=k)
        except (ValueError, np.linalg.LinAlgError):
            return np.inf

    start = best = cost(b, c)
    n_seg = c.size
    s = float(step)
    while s >= min_step and n_seg > 1:
        for _ in range(int(sweeps)):
            improved = False
            for i in range(1, n_seg):
                for delta in (s, -s):
                    bb = b.copy()
                    bb[i] += delta
                    if not bb[i - 1] < bb[i] < bb[i + 1]:
                        continue
                    v = cost(bb, c, best)
                    if v < best:
                        b, best, improved = bb, v, True
                        break
            for i in range(n_seg - 1):
                for give, take in ((i, i + 1), (i + 1, i)):
                    if c[give] <= 1:
                        continue
                    cc = c.copy()
                    cc[give] -= 1
                    cc[take] += 1
                    v = cost(b, cc, best)
                    if v < best:
                        c, best, improved = cc, v, True
                        break
            if not improved:
                break
        s *= 0.5
    return b, c, start, best


@dataclass
class DensityTable:
    """The cost table of :func:`density_spline` for one trajectory, degree and grouping (reusable across budgets).

    Attributes
    ----------
    P : list of arrays (J, n + 1)
        Per group (:func:`residual_table`).
    h : array (J,)
        The levels' spacings.
    channels : list of int arrays
        The groups.
    k : int
        Degree.
    solved : dict
        The segmentations solved so far, by grid and step of the multipliers' ladder
        (the next budget's bisection reuses them; its result does not depend on them).
    """

    P: list
    h: np.ndarray
    channels: list
    k: int
    solved: dict = field(default_factory=dict)


def channel_groups(d: int, *, per_channel: bool = False, group_size: int | None = None) -> list[np.ndarray]:
    """The groups of channels that share knots.

    Parameters
    ----------
    d : int
        Channels.
    per_channel : bool
        One group per channel.
    group_size : int, optional
        Groups of this many consecutive channels (3: one per point of a skeleton); it
        must divide ``d``. Default: one group of all channels (or one per channel).

    Returns
    -------
    list of int arrays

    Raises
    ------
    InputError
        If ``group_size`` does not divide ``d``.
    """
    size = 1 if per_channel else (d if group_size is None else check_integer(group_size, "group_size", minimum=1))
    if d % size:
        raise InputError(f"group_size={group_size!r} must divide the {d} channels")
    return [np.arange(j, j + size) for j in range(0, d, size)]


def density_table(X: npt.ArrayLike, *, k: int = 3, per_channel: bool = False, group_size: int | None = None,
                  min_spacing: float = 1.25, ratio: float = 1.08) -> DensityTable:
    """The cost table of :func:`density_spline`, to reuse across budgets.

    Parameters
    ----------
    X : array (n, d)
    k : int
        Degree (3 or 5).
    per_channel, group_size
        The groups of channels sharing knots (:func:`channel_groups`).
    min_spacing, ratio : float
        The ladder of spacings (:func:`level_counts`).

    Returns
    -------
    DensityTable

    Raises
    ------
    InputError
        If ``X`` has fewer than 8 samples or ``k`` is not 3 or 5.
    """
    X = check_trajectory(X, min_samples=8)
    k = check_degree(k)
    n, d = X.shape
    chans = channel_groups(d, per_channel=per_channel, group_size=group_size)
    levels = level_counts(n, min_spacing=check_number(min_spacing, "min_spacing", minimum=1.0),
                          ratio=check_number(ratio, "ratio", exclusive_minimum=1.0))
    P, h = residual_table(X, levels, chans, k=k)
    return DensityTable(P, h, chans, k)


def density_minimum(d: int, *, k: int = 3, per_channel: bool = False, group_size: int | None = None) -> int:
    """The fewest floats of a density spline (one segment of one interval per group).

    Parameters
    ----------
    d : int
        Channels.
    k : int
        Degree.
    per_channel, group_size
        The groups (:func:`channel_groups`).

    Returns
    -------
    int
    """
    return d * (k + 1) + len(channel_groups(d, per_channel=per_channel, group_size=group_size)) - 1


def density_spline(X: npt.ArrayLike, budget: float, *, k: int = 3, per_channel: bool = False,
                   group_size: int | None = None,
                   grid_step: int | None = None, max_segment: int | None = None, iters: int = 40,
                   tol: float = 0.01, refine: bool = True, sweeps: int = 6, min_step: float = 0.25,
                   uniform_check: bool = True, table: DensityTable | None = None) -> DensitySpline:
    """The DP-segmented spline of degree ``k`` within ``budget`` stored floats.

    Parameters
    ----------
    X : array (n, d)
        Samples at ``t = 0 .. n - 1``.
    budget : float
        Stored floats allowed (:func:`density_floats` per group, plus ``d - 1`` per channel).
    k : int
        Degree (3 cubic, 5 quintic).
    per_channel : bool
        One segmentation per channel (a common Lagrange multiplier) instead of one shared.
    group_size : int, optional
        One segmentation per group of this many channels (3: per point), a common multiplier.
    grid_step : int, optional
        Segment boundaries are multiples of this (samples), and ``n - 1``; default
        ``max(1, n // 250)``.
    max_segment : int, optional
        Longest segment (samples); default no limit.
    iters : int
        Bisection steps on ``lambda`` at most (on a geometric ladder, :data:`LADDER`).
    tol : float
        The bisection stops when the floats are within this share of the budget.
    refine : bool
        Refine the segmentation on the true SSE (:func:`refine_segments`).
    sweeps, min_step
        The refinement's sweeps per step and last step (:func:`refine_segments`).
    uniform_check : bool
        Shared knots: return the uniform spline of the same budget (one segment) when
        its squared error is lower than the segmentation's (the table's cost can
        mislead the dynamic program where evenly spaced knots are best): never worse
        than the uniform least-squares spline of the same degree and floats.
    table : DensityTable, optional
        :func:`density_table` of this ``X``, ``k`` and grouping (computed when not given).

    Returns
    -------
    DensitySpline

    Raises
    ------
    InputError
        If ``X`` has fewer than 8 samples, ``k`` is not 3 or 5, ``grid_step < 1``, the
        table does not match, or ``budget`` is below the smallest spline
        (:func:`density_minimum`).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 1.0, 400)
    >>> X = np.c_[np.tanh(30 * (t - 0.5)), t]  # a fast step in a slow drift
    >>> s = density_spline(X, 80)
    >>> s.stored_floats <= 80, len(s.counts[0]) > 1  # within the budget, knots denser at the step
    (True, True)
    """
    X = check_trajectory(X, min_samples=8)
    k = check_degree(k)
    n, d = X.shape
    grid_step = max(1, n // 250) if grid_step is None else check_integer(grid_step, "grid_step", minimum=1)
    if table is None:
        table = density_table(X, k=k, per_channel=per_channel, group_size=group_size)
    elif (table.k != k or table.P[0].shape[1] != n + 1 or [c.tolist() for c in table.channels]
          != [c.tolist() for c in channel_groups(d, per_channel=per_channel, group_size=group_size)]):
        raise InputError("table was not made for this X, k and grouping (use density_table)")
    chans, h = table.channels, table.h
    extra = len(chans) - 1  # per-channel coefficient counts
    minimum = density_minimum(d, k=k, per_channel=per_channel, group_size=group_size)
    if not check_number(budget, "budget") >= minimum:
        raise InputError(f"budget={budget!r} is below the smallest spline of this scheme ({minimum} floats)")
    grid = np.unique(np.r_[np.arange(0, n - 1, grid_step), n - 1]).astype(np.int64)

    solved = table.solved.setdefault((grid_step, max_segment), {})  # ladder step -> (segmentations, floats)
    scale = max(float(sum(Pg[0, -1] for Pg in table.P)), 1e-300)  # the coarsest fit's SSE

    def solve(e):
        """The segmentation at lambda = scale 2^(-e / LADDER): more floats as e grows."""
        if e not in solved:
            lam = scale * 2.0 ** (-e / LADDER)
            segs = [density_segmentation(Pg, h, grid, lam, len(ch), max_len=max_segment)
                    for Pg, ch in zip(table.P, chans)]
            solved[e] = segs, extra + sum(density_floats(c, len(ch), k) for (_, c), ch in zip(segs, chans))
        return solved[e]

    # bisection on the ladder (the same steps for a budget whatever was solved before:
    # the table only remembers them): the most floats within the budget
    lo, hi = 0, LADDER * LADDER_OCTAVES
    while solve(lo)[1] > budget and lo > -LADDER * LADDER_OCTAVES:
        lo -= 4 * LADDER
    best = solve(lo)
    if solve(hi)[1] <= budget:
        best, lo = solve(hi), hi
    for _ in range(int(iters)):
        if hi - lo <= 1 or best[1] >= budget - max(2.0 * d + 2.0, tol * budget):
            break  # close enough: the greedy fill spends the rest
        mid = (lo + hi) // 2
        if solve(mid)[1] <= budget:
            lo, best = mid, solve(mid)
        else:
            hi = mid
    segs, used = best
    groups = [(Pg, s[0], s[1].copy(), len(ch)) for Pg, s, ch in zip(table.P, segs, chans)]
    _fill(groups, budget, used, h)
    bc = [(g[1].astype(np.float64), g[2]) for g in groups]
    if refine:
        bc = [refine_segments(X[:, ch], bnd, cnt, k=k, step=max(1.0, float(grid_step)), sweeps=sweeps,
                              min_step=min_step)[:2]
              for (bnd, cnt), ch in zip(bc, chans)]
    Y = np.empty_like(X)
    for (bnd, cnt), ch in zip(bc, chans):
        Y[:, ch] = evaluate_spline(lsq_spline(X[:, ch], knots_of(bnd, cnt), k=k), n)
    if uniform_check and len(chans) == 1 and len(bc[0][1]) > 1:
        # one segment (the uniform spline) at the same budget, if it is better
        m = min(int((budget - d * k) // d), n - 1)
        U = evaluate_spline(lsq_spline(X, knots_of([0.0, n - 1.0], [m]), k=k), n)
        if ((X - U) ** 2).sum() < ((X - Y) ** 2).sum():
            bc, Y = [(np.array([0.0, n - 1.0]), np.array([m]))], U
    floats = extra + sum(density_floats(c, len(ch), k) for (_, c), ch in zip(bc, chans))
    return DensitySpline([b for b, _ in bc], [c for _, c in bc], chans, Y, floats, k)


def dppla_knot_spline(X: npt.ArrayLike, budget: float, *, k: int = 3, refine: bool = True) -> Fit:
    """The exact DPPLA keys as spline knots, least squares, then free-knot refinement.

    ``m`` interior knots (the most whose spline fits: ``m`` times plus
    ``d (m + k + 1)`` coefficients) start at the interior keys of exact linear DPPLA
    with ``m + 2`` keys and are moved by :func:`~dppla_bench.keys.splines.refine_knots`
    (never worse than the start).

    Parameters
    ----------
    X : array (n, d)
    budget : float
        Stored floats allowed.
    k : int
        Degree.
    refine : bool
        Move the knots (else the DPPLA keys themselves).

    Returns
    -------
    Fit

    Raises
    ------
    InputError
        If the budget holds no interior knot.
    """
    X = check_trajectory(X, min_samples=8)
    k = check_degree(k)
    n, d = X.shape
    m = min(max_interior_within(check_number(budget, "budget"), d, k=k), n - 2)
    if m < 1:
        raise InputError(f"budget={budget!r} holds no interior knot ({spline_floats(1, d, k=k)} floats needed)")
    tau = select_targets(X, m + 2, exact_method())[1:-1].astype(np.float64)
    if refine:
        tau = refine_knots(X, tau, k=k)[0]
    Y = evaluate_spline(lsq_spline(X, tau, k=k), n)
    return Fit(Y, spline_floats(m, d, k=k), m, f"m={m}")
