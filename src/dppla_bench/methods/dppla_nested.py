"""Nested-approximation DPPLA (after Marteau & Menier, 2009).

A chain of resolutions ``n = N_0 > N_1 > ... > N_L = M`` with a constant ratio
``r = (n / M) ** (1 / L) <= ratio`` (the fewest levels that do not exceed it); each
level keeps the ``N_{k+1}`` points out of those kept by the level above that are
optimal for a segment window of ``w * ratio`` kept points (the engine of exact
DPPLA, restricted to those points), errors always measured on the original
samples; the last level has no window. A corridor DP on the original samples
then polishes the answer. The levels cost O(n) for a fixed ratio; the polish
O(width^2 n^2 / M) per iteration.

A nested level does not keep the points the next one needs (its optimal points
for ``N_{k+1}`` targets interleave with those for fewer): on the benchmark gesture
the levels alone are 10-17% above the optimum, and the polish brings them within
0.05%.

Exact DPPLA is faster than this variant at equal or better quality on the benchmark
gesture at every size measured (n = 100000: 0.17-1.0 s exact against 0.3-1.2 s
nested, `results/benchmarks/engine.csv`), and 4-13x faster for the smooth curves
(`benchmarks/smooth_keys.py`): prefer ``dppla``; this variant is kept for comparison.
"""

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from . import _engine
from .costs import cost_args
from ..utils import renamed_keywords
from .base import MethodSpec, option
from .dppla_reduced import corridor_refine


@dataclass(frozen=True)
class Options:
    """Options of :func:`select` the config may set.

    Attributes
    ----------
    ratio : float
        Largest reduction factor between two levels (> 1).
    w : float
        Window factor: a segment of an intermediate level may skip up to
        ``w * ratio`` kept points (the last level has no window).
    width : int
        Corridor half-width of the final polish, in targets.
    max_iter : int
        Polish iterations (0 skips the polish).
    tol : float
        The polish stops when an iteration lowers the error by less than this fraction.
    """

    ratio: float = option(4.0, "Largest reduction factor between two levels.", exclusive_minimum=1)
    w: float = option(4.0, "Window factor: a segment may skip up to w ratio kept points.", exclusive_minimum=1)
    width: int = option(2, "Corridor half-width of the polish (targets).", minimum=1)
    max_iter: int = option(10, "Polish iterations (0 skips the polish).", minimum=0)
    tol: float = option(1e-4, "Least relative gain of a polish iteration.", minimum=0)


def level_sizes(n: int, n_targets: int, ratio: float) -> list[int]:
    """``N_1 > ... > N_L = M``: a constant ratio, the fewest levels within ``ratio``.

    Parameters
    ----------
    n : int
        Number of samples ``N_0``.
    n_targets : int
        The budget ``M``.
    ratio : float
        Largest reduction factor between two levels (> 1).

    Returns
    -------
    list of int
        The level sizes, decreasing, the last ``M``.
    """
    L = max(1, math.ceil(math.log(n / n_targets) / math.log(ratio) - 1e-9))
    r = (n / n_targets) ** (1.0 / L)
    return [int(round(n_targets * r ** (L - k))) for k in range(1, L)] + [n_targets]


@renamed_keywords(kind="curve")
def select(Xc: npt.NDArray[np.float64], n_targets: int, *, ratio: float = Options.ratio, w: float = Options.w,
           width: int = Options.width, max_iter: int = Options.max_iter, tol: float = Options.tol,
           curve: str = "linear", V: npt.ArrayLike | None = None) -> npt.NDArray[np.int64]:
    """Near-optimal targets in O(n) (plus the polish).

    Exact DPPLA is about as fast on the benchmark gestures (and optimal): this
    variant is kept for the comparison with the paper's relaxed variants.

    Parameters
    ----------
    Xc, n_targets, curve, V
        As in :func:`dppla_bench.methods.dppla.select`.
    ratio, w, width, max_iter, tol
        The options (see :class:`Options`).

    Returns
    -------
    ndarray of int64
        The last level's ``M`` targets, polished, sorted.
    """
    args = cost_args(Xc, curve, V)
    n = Xc.shape[0]
    cand = np.arange(n, dtype=np.int64)
    sizes = level_sizes(n, n_targets, ratio)
    for k, goal in enumerate(sizes):
        last = k == len(sizes) - 1
        span = len(cand) if last else max(math.ceil(w * ratio), math.ceil((len(cand) - 1) / (goal - 1)))
        targets, _ = _engine.solve(args, goal, span, cand)
        if targets is None:  # rounding beat the engine's slack (never seen): keep a subset
            targets = cand[np.round(np.linspace(0, len(cand) - 1, goal)).astype(np.int64)]
        cand = targets
    if max_iter:
        cand = corridor_refine(args, cand, width, max_iter, tol)
    return cand


SPEC = MethodSpec(name="dppla_nested", select=select, role="relaxed", options=Options, smooth=True,
                  summary="nested-approximation DPPLA: levels of kept points, O(n) (Marteau & Menier)")
