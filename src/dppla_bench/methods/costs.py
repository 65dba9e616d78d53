"""The segment costs of the methods, by curve name: what the layers above use.

A segment cost is that of a *curve*: the reconstruction between two consecutive keys whose
squared error a segment costs: ``"linear"`` (time-linear interpolation, the
paper's cost), ``"bezier"`` (a cubic Bezier, inner control points fitted by least
squares) or ``"hermite"`` (a cubic Hermite with the derivatives ``V`` at the keys),
see ``docs/design.md`` section 7. Every DPPLA method's ``select`` takes the curve's
name; the kernels' integer codes (their ``kind``) stay inside :mod:`dppla_bench.methods`.

This module is not a selection method (it has no ``SPEC``): it is the public
surface of the costs for :mod:`dppla_bench.keys` and the study. It also holds the
two other optimal segmentations the keys build on: the knot-density segmentation of
the spline schemes (:func:`density_segmentation`) and the fewest linear keys within
a bound on the largest error (:func:`fewest_within_max`).
"""

from collections.abc import Callable
from functools import partial

import numpy as np
import numpy.typing as npt

from ..signals.validation import check_choice, check_n_targets, check_targets
from ..utils import renamed_keywords
from . import _common, _engine
from ._kernels import costs as _kernel
from ._kernels import density as _density

#: the curves whose segment costs the methods minimise, by name
CURVES: tuple[str, ...] = ("linear", "bezier", "hermite")
#: the old name of :data:`CURVES`
KINDS = CURVES
_CODES = {"linear": _kernel.LINEAR, "bezier": _kernel.BEZIER, "hermite": _kernel.HERMITE}

#: the ``(code, Xc, S, V)`` arguments of every cost kernel (built by :func:`cost_args`)
CostArgs = tuple[int, npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]


@renamed_keywords(kind="curve")
def cost_args(Xc: npt.NDArray[np.float64], curve: str = "linear", V: npt.ArrayLike | None = None) -> CostArgs:
    """The arguments every cost kernel takes, for one trajectory and one curve.

    Parameters
    ----------
    Xc : ndarray (n, d)
        Mean-centred float64 samples, C-contiguous (the selection's checked input).
    curve : {"linear", "bezier", "hermite"}
        The segment cost (:data:`CURVES`).
    V : array (n, d), optional
        Derivatives at every sample in units of X per *sample* (per second divided
        by the sampling rate); required by ``"hermite"``, ignored by the others.

    Returns
    -------
    tuple
        ``(code, Xc, S, V)``: the kernel's code of the curve, the samples, the curve's prefix
        array and the derivatives (an empty ``(0, d)`` array for the curves without).

    Raises
    ------
    InputError
        If ``curve`` is unknown, or ``V`` is missing or not a finite ``(n, d)`` array
        for ``"hermite"``.
    """
    return _common.cost_args(Xc, _CODES[check_choice(curve, "curve", CURVES)], V)


def total_error(args: CostArgs, targets: npt.ArrayLike) -> float:
    """The sum of the segment costs between consecutive targets.

    For every curve it is the squared error of that reconstruction over all samples
    and dimensions (the keys are reproduced exactly, so only inner samples count).

    Parameters
    ----------
    args : tuple
        The cost arguments (:func:`cost_args`).
    targets : int array
        Sorted indices, first 0 and last ``n - 1``.

    Returns
    -------
    float
        The total cost, in squared units of X.
    """
    return float(_kernel.total_error(*args, check_targets(targets, args[1].shape[0])))


def dual_bound(args: CostArgs, n_targets: int) -> float:
    """A certified lower bound on the least total cost with exactly ``n_targets`` targets.

    The Lagrangian dual over the segments that can be part of a solution better
    than a near-optimal one (see ``methods._engine``): at most the optimum, equal to
    it whenever a penalised optimum has exactly ``n_targets`` targets.

    Parameters
    ----------
    args : tuple
        The cost arguments (:func:`cost_args`).
    n_targets : int
        The budget ``M``, ``2 <= M <= n``.

    Returns
    -------
    float
        The bound (0 when ``M == n``, and where the segment set would be too large:
        a handful of targets on a long trajectory).
    """
    n = args[1].shape[0]
    M = check_n_targets(n_targets, n)
    return 0.0 if M == n else float(_engine.dual_bound(args, M, n))


def segment_cost(args: CostArgs) -> Callable[[int, int], float]:
    """The cost of one segment as a function ``cost(a, b)`` (``0 <= a < b < n``).

    The kernel itself, bound to ``args`` and called from Python (no check of
    ``a`` and ``b``): for a peer's custom cost and micro-benchmarks.

    Parameters
    ----------
    args : tuple
        The cost arguments (:func:`cost_args`).

    Returns
    -------
    callable
        ``cost(a, b)``: the squared error of the samples strictly inside ``[a, b]``.
    """
    return partial(_kernel.seg_cost, *args)


def density_segmentation(P: npt.NDArray[np.float64], h: npt.NDArray[np.float64], grid: npt.NDArray[np.int64],
                         lam: float, coef_floats: float, seg_floats: float = 2.0,
                         max_len: int | None = None) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.int64]]:
    """The optimal segmentation of ``[0, n - 1]`` into segments of evenly spaced knots, for one ``lam``.

    A segment ``[a, b]`` (``a, b`` on ``grid``) with ``m`` knot intervals costs its
    tabulated squared error at spacing ``(b - a) / m`` (:func:`density_table_sse`)
    plus ``lam (seg_floats + coef_floats m)``, its stored floats times the Lagrange
    multiplier; ``m`` is one of ``round((b - a) / h_j)`` over the table's levels. The
    dynamic program is exact over these candidates (its pruning loses nothing).

    Parameters
    ----------
    P : array (J, n + 1)
        ``P[j, t]``: the sum over samples ``< t`` of level ``j``'s squared residual.
    h : array (J,)
        The levels' knot spacings (samples), decreasing.
    grid : int array (G,)
        Candidate boundaries, increasing, from 0 to ``n - 1``.
    lam : float
        The multiplier (squared units of X per float), ``>= 0``.
    coef_floats : float
        Floats per knot interval (the channels sharing the knots).
    seg_floats : float
        Floats per segment (its boundary and its count).
    max_len : int, optional
        Longest segment (samples); default no limit.

    Returns
    -------
    boundaries : int array (K + 1,)
        ``0 = a_0 < ... < a_K = n - 1``.
    counts : int array (K,)
        Knot intervals per segment.
    """
    grid = np.ascontiguousarray(grid, dtype=np.int64)
    n = int(grid[-1]) + 1
    _, back, cnt = _density.density_dp(np.ascontiguousarray(P, dtype=np.float64), np.asarray(h, dtype=np.float64),
                                       grid, float(lam), float(coef_floats), float(seg_floats),
                                       n if max_len is None else int(max_len))
    idx, ms = [grid.size - 1], []
    while idx[-1] != 0:
        ms.append(cnt[idx[-1]])
        idx.append(back[idx[-1]])
    return grid[np.array(idx[::-1])], np.array(ms[::-1], dtype=np.int64)


def density_table_sse(P: npt.NDArray[np.float64], h: npt.NDArray[np.float64], a: int, b: int, m: int,
                      last: bool) -> float:
    """The tabulated squared error of the segment ``[a, b]`` at ``m`` evenly spaced knot intervals.

    Log-linear in the spacing between the table's levels (constant beyond them).

    Parameters
    ----------
    P, h
        As in :func:`density_segmentation`.
    a, b : int
        The segment, ``a < b``.
    m : int
        Knot intervals, ``>= 1``.
    last : bool
        The segment ends the trajectory (its last sample is counted too).

    Returns
    -------
    float
    """
    return float(_density.table_sse(P, np.log(h), int(a), int(b) + 1 if last else int(b), float(b - a), int(m)))


def fewest_within_max(Xc: npt.NDArray[np.float64], bound: float) -> npt.NDArray[np.int64]:
    """The fewest linear keys whose largest Euclidean error per sample is at most ``bound``.

    Exact: the global minimum of the key count for time-linear interpolation between
    keys at samples (both ends kept), by a shortest path over the feasible segments
    (a segment is feasible when every inner sample is within ``bound`` of its chord;
    the scan from a key stops once a necessary condition fails for every longer
    segment). O(n L^2) for segments of up to L samples.

    Parameters
    ----------
    Xc : ndarray (n, d)
        Float64 samples, C-contiguous (centred or not: the error does not change).
    bound : float
        Largest Euclidean error allowed, ``>= 0`` (units of X).

    Returns
    -------
    int64 array
        The keys, sorted, first 0 and last ``n - 1``.
    """
    X = np.ascontiguousarray(Xc, dtype=np.float64)
    _, back = _density.fewest_within(X, float(bound))
    keys = [X.shape[0] - 1]
    while keys[-1] != 0:
        keys.append(int(back[keys[-1]]))
    return np.array(keys[::-1], dtype=np.int64)
