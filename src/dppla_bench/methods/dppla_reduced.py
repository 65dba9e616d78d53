"""Reduced-search DPPLA (Kolesnikov & Franti): DP in a corridor, iterated."""

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ._kernels.costs import total_error
from ._kernels.relaxed import corridor_dp
from ._common import Closest, search, start_penalty, to_exact_count, window_set
from .costs import CostArgs, cost_args
from ..utils import renamed_keywords
from .base import MethodSpec, option


@dataclass(frozen=True)
class Options:
    """Options of :func:`select` the config may set.

    Attributes
    ----------
    width : int
        Half-width of the corridor, in targets: target ``k`` may move between the
        reference targets ``k - width`` and ``k + width``.
    max_iter : int
        Most corridor iterations.
    tol : float
        The iterations stop when one lowers the error by less than this fraction.
    w : float
        Window factor of the Lagrangian DP that builds the reference.
    """

    width: int = option(2, "Corridor half-width (targets).", minimum=1)
    max_iter: int = option(20, "Most corridor iterations.", minimum=1)
    tol: float = option(1e-5, "Least relative gain of an iteration.", minimum=0)
    w: float = option(4.0, "Window factor of the reference's Lagrangian DP.", exclusive_minimum=1)


def corridor_refine(args: CostArgs, targets: npt.NDArray[np.int64], width: int, max_iter: int,
                    tol: float = 1e-4) -> npt.NDArray[np.int64]:
    """Iterate the corridor DP around ``targets`` until the error falls by less
    than a fraction ``tol`` in one iteration (or ``max_iter`` iterations).

    Target ``k`` may move anywhere between the current targets ``k - width`` and
    ``k + width``: the corridor follows the solution's own spacing, so targets can
    migrate from one part of the gesture to another over the iterations.

    Parameters
    ----------
    args : tuple
        The cost arguments ``(code, Xc, S, V)`` (:func:`dppla_bench.methods.costs.cost_args`).
    targets : ndarray of int64
        The starting targets, sorted, both end-points included.
    width, max_iter, tol
        Corridor half-width (targets), most iterations, least relative gain.

    Returns
    -------
    ndarray of int64
        As many targets, of error no higher than ``targets``'.
    """
    n = args[1].shape[0]
    M = len(targets)
    k = np.arange(M)
    err = total_error(*args, targets)
    for _ in range(max_iter):
        lo = np.maximum(targets[np.maximum(k - width, 0)] + 1, k)
        hi = np.minimum(targets[np.minimum(k + width, M - 1)] - 1, n - M + k)
        lo = np.minimum(lo, targets)
        hi = np.maximum(hi, targets)
        lo[0] = hi[0] = 0
        lo[-1] = hi[-1] = n - 1
        new, new_err = corridor_dp(*args, lo, hi)
        if new_err < err:
            targets, gain, err = new, err - new_err, new_err
            if gain > tol * err:
                continue
        break
    return targets


def reference(args: CostArgs, n_targets: int, w: float) -> npt.NDArray[np.int64]:
    """A fast near-optimal reference: the windowed Lagrangian DP, count made exact.

    Parameters
    ----------
    args : tuple
        As in :func:`corridor_refine`.
    n_targets : int
        The budget ``M``.
    w : float
        Window factor: segments at most ``ceil(w n / M)`` samples.

    Returns
    -------
    ndarray of int64
        Exactly ``M`` targets, sorted.
    """
    n = args[1].shape[0]
    span = max(2, math.ceil(w * n / n_targets))
    keep = Closest(n_targets - 1)
    R = window_set(args, np.arange(n, dtype=np.int64), span)
    search(R, n_targets - 1, start_penalty(args, n_targets), keep)
    return to_exact_count(args, keep.chain, n_targets)


@renamed_keywords(kind="curve")
def select(Xc: npt.NDArray[np.float64], n_targets: int, *, width: int = Options.width,
           max_iter: int = Options.max_iter, tol: float = Options.tol, w: float = Options.w,
           curve: str = "linear", V: npt.ArrayLike | None = None) -> npt.NDArray[np.int64]:
    """Targets from reduced-search DP around a reference solution.

    Exact DPPLA is faster than this variant on the benchmark gestures at every
    size (and optimal): the variant is kept for the comparison.

    Parameters
    ----------
    Xc, n_targets, curve, V
        As in :func:`dppla_bench.methods.dppla.select`.
    width, max_iter, tol, w
        The options (see :class:`Options`).

    Returns
    -------
    ndarray of int64
        The refined reference's ``M`` targets, sorted.
    """
    args = cost_args(Xc, curve, V)
    return corridor_refine(args, reference(args, n_targets, w), width, max_iter, tol)


SPEC = MethodSpec(name="dppla_reduced", select=select, role="relaxed", options=Options, smooth=True,
                  summary="reduced-search DPPLA: a DP in a corridor around a reference, iterated "
                          "(Kolesnikov & Franti)")
