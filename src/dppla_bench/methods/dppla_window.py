"""DPPLA with an adjustment window (Perez & Vidal): segments capped in length."""

import math

import numba

from .._kernels.exact import layered_dp
from ._common import check_float_option
from .dppla import BLOCK


def select(Xc, n_targets, *, w=16.0):
    """Optimal targets among those whose segments are at most ``w * n / M`` long.

    Parameters
    ----------
    w : float
        Window factor (> 1): the cap is ``ceil(w * n / M)`` samples, never less
        than the shortest cap that still allows ``M`` targets. The default 16 was
        chosen by measurement on the study's gestures: ``w = 8`` is up to 2.5% off
        the optimum on gestures with pauses (long optimal segments), ``w = 16``
        within 0.01%.
    """
    w = check_float_option(w, "w", 1.0)
    n = Xc.shape[0]
    feasible = math.ceil((n - 1) / (n_targets - 1))
    cap = max(feasible, math.ceil(w * n / n_targets))
    targets, _ = layered_dp(Xc, n_targets, min(cap, n), numba.get_num_threads(), BLOCK)
    return targets
