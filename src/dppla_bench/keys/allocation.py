"""Per-channel keys: each channel its own DPPLA keys, the float budget split between channels.

Each channel ``c`` has a rate-distortion curve: options ``(floats_c[i], sse_c[i])``
(exact 1-D DPPLA with ``M`` keys: ``2 M`` floats for linear keys, a time and a value
per key). The allocation picks one option per channel minimising the total SSE with
the total floats at most the budget: a multiple-choice knapsack.

* :func:`allocate_exact`: a dynamic program over channels and integer floats, exact.
* :func:`allocate_lagrangian`: one common slope ``lambda``; each channel takes its
  option minimising ``sse + lambda floats``; ``lambda`` bisected to the budget.
  Optimal among the points on the lower convex hull of the summed curve (always
  within the budget, possibly above the exact optimum when the curves are not convex).
* :func:`allocate_greedy`: start from each channel's cheapest option and repeatedly
  take the step of best SSE decrease per float that still fits; optimal on convex curves.

:func:`per_channel_keys` is the compression scheme built on them.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from ..errors import InputError
from ..methods import exact_method
from ..signals.validation import check_choice, check_integer, check_number, check_trajectory
from ..utils import renamed_keywords
from .reconstruct import reconstruct, stored_floats
from .selection import select_targets
from .splines import Fit

Curve = tuple[npt.ArrayLike, npt.ArrayLike]


def _curves(curves: Sequence[Curve]) -> list[tuple[np.ndarray, np.ndarray]]:
    out = []
    if len(curves) == 0:
        raise InputError("curves must hold at least one channel")
    for c, (f, e) in enumerate(curves):
        f = np.asarray(f, dtype=np.int64)
        e = np.asarray(e, dtype=np.float64)
        if f.ndim != 1 or f.shape != e.shape or f.size == 0:
            raise InputError(f"curves[{c}] must be two equal-length 1-D arrays (floats, sse)")
        if np.any(f < 0) or not np.all(np.isfinite(e)):
            raise InputError(f"curves[{c}] has negative floats or non-finite errors")
        out.append((f, e))
    return out


def _check_budget(curves, budget):
    minimum = sum(int(f.min()) for f, _ in curves)
    if not float(budget) >= minimum:
        raise InputError(f"budget={budget!r} is below the cheapest allocation ({minimum} floats)")
    return int(np.floor(float(budget)))


def allocate_exact(curves: Sequence[Curve], budget: float) -> tuple[np.ndarray, float, int]:
    """The least total SSE with one option per channel and total floats <= budget (exact DP).

    Parameters
    ----------
    curves : sequence of (floats, sse)
        Per channel, the options: integer float counts and their SSE.
    budget : float

    Returns
    -------
    choice : int array (n_channels,)
        Index of the option chosen per channel.
    sse : float
        Total SSE.
    floats : int
        Total floats (<= budget).

    Raises
    ------
    InputError
        If a curve is malformed or the budget is below the cheapest allocation.
    """
    cs = _curves(curves)
    B = _check_budget(cs, budget)
    INF = np.inf
    best = np.full(B + 1, INF)
    best[0] = 0.0
    picks = []
    for f, e in cs:
        new = np.full(B + 1, INF)
        arg = np.full(B + 1, -1, dtype=np.int64)
        for i in range(f.size):
            if f[i] > B:
                continue
            cand = np.full(B + 1, INF)
            cand[f[i]:] = best[: B + 1 - f[i]] + e[i]
            better = cand < new
            new[better], arg[better] = cand[better], i
        picks.append(arg)
        best = new
    b = int(np.argmin(best))
    total = float(best[b])
    choice = np.zeros(len(cs), dtype=np.int64)
    for c in range(len(cs) - 1, -1, -1):
        i = int(picks[c][b])
        choice[c] = i
        b -= int(cs[c][0][i])
    floats = int(sum(cs[c][0][choice[c]] for c in range(len(cs))))
    return choice, total, floats


def allocate_lagrangian(curves: Sequence[Curve], budget: float, iters: int = 100) -> tuple[np.ndarray, float, int]:
    """Common-slope allocation: each channel minimises ``sse + lambda floats``; ``lambda`` bisected.

    Parameters
    ----------
    curves : sequence of (floats, sse)
    budget : float
    iters : int

    Returns
    -------
    choice, sse, floats
        As in :func:`allocate_exact`; floats <= budget.

    Raises
    ------
    InputError
        As in :func:`allocate_exact`.
    """
    cs = _curves(curves)
    B = _check_budget(cs, budget)

    def pick(lam):
        ch = np.array([int(np.lexsort((f, e + lam * f))[0]) for f, e in cs])
        return ch, int(sum(cs[c][0][i] for c, i in enumerate(ch))), float(sum(cs[c][1][i] for c, i in enumerate(ch)))

    hi = 1.0
    ch, fl, ss = pick(hi)
    while fl > B:
        hi *= 10.0
        ch, fl, ss = pick(hi)
    best = (ch, ss, fl)
    lo = 0.0
    ch, fl, ss = pick(lo)
    if fl <= B:
        return ch, ss, fl
    for _ in range(int(iters)):
        mid = 0.5 * (lo + hi)
        ch, fl, ss = pick(mid)
        if fl <= B:
            hi, best = mid, (ch, ss, fl)
        else:
            lo = mid
    return best


def allocate_greedy(curves: Sequence[Curve], budget: float) -> tuple[np.ndarray, float, int]:
    """Marginal-return greedy: the best SSE decrease per float that fits, until nothing fits.

    Parameters
    ----------
    curves : sequence of (floats, sse)
    budget : float

    Returns
    -------
    choice, sse, floats
        As in :func:`allocate_exact`; floats <= budget.
    """
    cs = _curves(curves)
    B = _check_budget(cs, budget)
    order = [np.lexsort((e, f)) for f, e in cs]  # by floats, then sse
    ch = [int(o[0]) for o in order]
    used = sum(int(cs[c][0][ch[c]]) for c in range(len(cs)))
    while True:
        best, move = 0.0, None
        for c, (f, e) in enumerate(cs):
            cur_f, cur_e = f[ch[c]], e[ch[c]]
            for i in range(f.size):
                df = f[i] - cur_f
                if df <= 0 or e[i] >= cur_e or used + df > B:
                    continue
                rate = (cur_e - e[i]) / df
                if rate > best:
                    best, move = rate, (c, i, int(df))
        if move is None:
            break
        c, i, df = move
        ch[c] = i
        used += df
    ch = np.array(ch, dtype=np.int64)
    return ch, float(sum(cs[c][1][ch[c]] for c in range(len(cs)))), used


def key_counts(n: int, top: int, n_options: int = 24, around: int | None = None) -> np.ndarray:
    """Candidate key counts of one channel: a geometric ladder from 2 to ``top``, denser near ``around``.

    Parameters
    ----------
    n : int
        Samples (at most ``n`` keys).
    top : int
    n_options : int
        Points of the geometric ladder; as many again within 0.6-1.6 ``around``.
    around : int, optional
        The equal split's key count.

    Returns
    -------
    int array
    """
    top = max(2, min(int(top), n))
    c = np.geomspace(2, top, n_options)
    if around:
        c = np.r_[c, np.geomspace(max(2, 0.6 * around), min(top, 1.6 * around), n_options)]
    return np.unique(np.clip(np.round(c), 2, top).astype(np.int64))


@renamed_keywords(kind="curve")
def per_channel_keys(X: npt.ArrayLike, budget: float, *, curve: str = "linear", n_options: int = 24,
                     fs: float = 120.0) -> Fit:
    """Exact 1-D DPPLA keys per channel, the budget split between channels by :func:`allocate_exact`.

    Each channel's curve is exact DPPLA for the ``curve`` at a ladder of key counts
    (:func:`key_counts`); a channel's keys cost ``stored_floats(curve, M, 1)`` (linear:
    a time and a value per key; Bezier: plus two handle values per segment). The
    ``d - 1`` per-channel key counts are stored too.

    Parameters
    ----------
    X : array (n, d)
    budget : float
        Stored floats allowed.
    curve : {"linear", "bezier"}
        The reconstruction between each channel's keys.
    n_options : int
        Key counts tried per channel (twice that near the equal split).
    fs : float
        Sampling rate (Hz).

    Returns
    -------
    Fit
        ``setting`` lists the keys per channel (``M=[...]``).

    Raises
    ------
    InputError
        If the curve is not linear or Bezier, or the budget cannot hold two keys per channel.
    """
    X = check_trajectory(X, min_samples=3)
    n, d = X.shape
    check_choice(curve, "curve", ("linear", "bezier"))
    n_options = check_integer(n_options, "n_options", minimum=2)
    minimum = d * stored_floats(curve, 2, 1) + d - 1
    if not check_number(budget, "budget") >= minimum:
        raise InputError(f"budget={budget!r} is below the smallest per-channel allocation ({minimum} floats)")
    room = float(budget) - (d - 1)
    per = 2 if curve == "linear" else 4
    options = []
    for c in range(d):
        xc = X[:, [c]]
        f, e, recs = [], [], []
        for M in key_counts(n, int(room // per), n_options, around=int(room // (per * d))):
            fl = stored_floats(curve, int(M), 1)
            if fl > room:
                continue
            Y = reconstruct(xc, select_targets(xc, int(M), exact_method(), curve=curve, fs=fs), curve, fs=fs)
            f.append(fl)
            e.append(float(((Y - xc) ** 2).sum()))
            recs.append((int(M), Y[:, 0]))
        options.append((f, e, recs))
    choice, _, floats = allocate_exact([(o[0], o[1]) for o in options], room)
    Y = np.column_stack([options[c][2][choice[c]][1] for c in range(d)])
    Ms = [options[c][2][choice[c]][0] for c in range(d)]
    return Fit(Y, floats + d - 1, int(sum(Ms)), f"M={Ms}")
