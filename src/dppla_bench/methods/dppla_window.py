"""DPPLA with an adjustment window (Perez & Vidal): segments capped in length."""

import math

from .._kernels.costs import LINEAR
from ._common import check_float_option, cost_args
from .dppla import solve


def select(Xc, n_targets, *, w=16.0, kind=LINEAR, V=None):
    """Optimal targets among those whose segments are at most ``w * n / M`` long.

    The same engine as exact DPPLA with the cap added, so it is never faster than
    exact DPPLA by more than the few segments the cap removes: exact DPPLA gives
    the true optimum in about the same time, and is the better choice.

    Parameters
    ----------
    w : float
        Window factor (> 1): the cap is ``ceil(w * n / M)`` samples, never less
        than the shortest cap that still allows ``M`` targets. ``w = 8`` is up to
        2.5% off the optimum on gestures with pauses (long optimal segments),
        ``w = 16`` within 0.01% on the study's gestures.
    kind : int
        Segment-cost kind (``dppla_bench._kernels.costs``); ``V`` its derivatives.
    """
    w = check_float_option(w, "w", 1.0)
    n = Xc.shape[0]
    feasible = math.ceil((n - 1) / (n_targets - 1))
    cap = max(feasible, math.ceil(w * n / n_targets))
    return solve(cost_args(Xc, kind, V), n_targets, min(cap, n))
