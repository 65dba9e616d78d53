"""DPPLA with an adjustment window (Perez & Vidal): segments capped in length."""

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .costs import cost_args
from ..utils import renamed_keywords
from .base import MethodSpec, option
from .dppla import solve


@dataclass(frozen=True)
class Options:
    """Options of :func:`select` the config may set.

    Attributes
    ----------
    w : float
        Window factor (> 1): the cap is ``ceil(w * n / M)`` samples, never less
        than the shortest cap that still allows ``M`` targets. ``w = 8`` is up to
        2.5% off the optimum on gestures with pauses (long optimal segments),
        ``w = 16`` within 0.01% on the study's gestures.
    """

    w: float = option(16.0, "Window factor: segments at most ceil(w n / M) samples long.", exclusive_minimum=1)


@renamed_keywords(kind="curve")
def select(Xc: npt.NDArray[np.float64], n_targets: int, *, w: float = Options.w, curve: str = "linear",
           V: npt.ArrayLike | None = None) -> npt.NDArray[np.int64]:
    """Optimal targets among those whose segments are at most ``w * n / M`` long.

    The same engine as exact DPPLA with the cap added, so it is never faster than
    exact DPPLA by more than the few segments the cap removes: exact DPPLA gives
    the true optimum in about the same time, and is the better choice.

    Parameters
    ----------
    Xc, n_targets, curve, V
        As in :func:`dppla_bench.methods.dppla.select`.
    w : float
        The window factor (see :class:`Options`).

    Returns
    -------
    ndarray of int64
        The optimal targets under the cap, sorted.
    """
    n = Xc.shape[0]
    feasible = math.ceil((n - 1) / (n_targets - 1))
    cap = max(feasible, math.ceil(w * n / n_targets))
    return solve(cost_args(Xc, curve, V), n_targets, min(cap, n))


SPEC = MethodSpec(name="dppla_window", select=select, role="relaxed", options=Options, smooth=True,
                  summary="DPPLA with segments capped at w n / M samples (Perez & Vidal's window)")
