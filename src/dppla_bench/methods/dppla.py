"""Exact DPPLA: the least interpolation error for exactly ``M`` targets."""

from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt

from ._kernels.exact import layered_dp
from . import _engine
from .costs import CostArgs, cost_args
from ..utils import renamed_keywords
from .base import MethodSpec, option

#: rows per cache block of the plain layered DP (measured best on this machine)
BLOCK = 16


def plain(args: CostArgs, n_targets: int, max_len: int) -> npt.NDArray[np.int64]:
    """The plain banded layered DP: every segment cost once, min-plus over the layers.

    Parameters
    ----------
    args : tuple
        The cost arguments ``(code, Xc, S, V)`` (:func:`dppla_bench.methods.costs.cost_args`).
    n_targets : int
        The budget ``M``.
    max_len : int
        Longest segment, in samples (``n`` for no cap).

    Returns
    -------
    ndarray of int64
        The optimal targets under the cap, sorted.
    """
    targets, _ = layered_dp(*args, n_targets, max_len, numba.get_num_threads(), BLOCK)
    return targets


def solve(args: CostArgs, n_targets: int, max_len: int) -> npt.NDArray[np.int64]:
    """Optimal targets with segments of at most ``max_len`` samples.

    The plain DP where it is the faster (small problems), else the pruned engine.

    Parameters
    ----------
    args : tuple
        The cost arguments, as in :func:`plain`.
    n_targets, max_len : int
        The budget and the longest segment (samples).

    Returns
    -------
    ndarray of int64
        The same targets as :func:`plain`.
    """
    n = args[1].shape[0]
    if _engine.plain_is_faster(n, n_targets, max_len, args[0]):
        return plain(args, n_targets, max_len)
    targets, _ = _engine.solve(args, n_targets, max_len)
    if targets is None:  # rounding beat the slack (never seen): no pruning at all
        return plain(args, n_targets, max_len)
    return targets


@dataclass(frozen=True)
class Options:
    """Options of :func:`select` the config may set.

    Attributes
    ----------
    prune : bool
        Prune, exactly, the segments and layer counts that cannot be in the optimum
        (Lagrangian reduced costs against a near-optimal solution, see
        ``methods._engine``): the same targets, seconds instead of hours at
        ``n = 100000``. ``False`` runs the plain banded DP (O(M n^2) time,
        O(M n) memory), the reference of the benchmark.
    """

    prune: bool = option(True, "Prune, exactly, the segments that cannot be optimal (the same targets); "
                               "false runs the plain banded DP.")


@renamed_keywords(kind="curve")
def select(Xc: npt.NDArray[np.float64], n_targets: int, *, prune: bool = Options.prune, curve: str = "linear",
           V: npt.ArrayLike | None = None) -> npt.NDArray[np.int64]:
    """Globally optimal targets.

    Parameters
    ----------
    Xc, n_targets
        The centred samples and the budget ``M`` (see :mod:`dppla_bench.methods`).
    prune : bool
        The option (see :class:`Options`).
    curve : {"linear", "bezier", "hermite"}
        The segment cost minimised (:data:`dppla_bench.methods.costs.CURVES`).
    V : array (n, d), optional
        Derivatives at every sample (units of X per sample), required by ``"hermite"``.

    Returns
    -------
    ndarray of int64
        The ``M`` targets of least error (the same whether pruned or not).
    """
    args = cost_args(Xc, curve, V)
    n = Xc.shape[0]
    return solve(args, n_targets, n) if prune else plain(args, n_targets, n)


SPEC = MethodSpec(name="dppla", select=select, role="exact", options=Options, smooth=True,
                  summary="exact DPPLA: the least interpolation error for exactly M targets")
