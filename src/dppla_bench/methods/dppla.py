"""Exact DPPLA: the least interpolation error for exactly ``M`` targets."""

import numba
import numpy as np

from .._kernels.exact import layered_dp
from .._kernels.segment import total_error

#: rows per cache block of the layered DP (measured best on this machine)
BLOCK = 16
#: relative slack on the pruning bound, far above the rounding of the costs
SLACK = 1e-6


def select(Xc, n_targets, *, prune=True):
    """Globally optimal targets (O(M n^2) time at worst, O(M n) memory in a band).

    Parameters
    ----------
    prune : bool
        First find a near-optimal solution (``dppla_nested``, O(n)); its error
        ``E`` bounds the optimum, so a segment whose best affine fit already costs
        more than ``E`` cannot be in an optimal solution and is skipped. The answer
        is the same; on smooth gestures it is tens to hundreds of times faster.
    """
    n = Xc.shape[0]
    bound = float("inf")
    if prune:
        from .dppla_nested import select as nested

        ref = nested(Xc, n_targets)
        e = total_error(Xc, ref)
        # slack: relative, and absolute at the rounding level of the prefix sums
        bound = e * (1.0 + SLACK) + 1e-10 * float((Xc * Xc).sum()) + 1e-300
    targets, err = layered_dp(Xc, n_targets, n, numba.get_num_threads(), BLOCK, bound)
    if not np.isfinite(err):  # cannot happen unless rounding beat the slack: no pruning
        targets, err = layered_dp(Xc, n_targets, n, numba.get_num_threads(), BLOCK, np.inf)
    return targets
