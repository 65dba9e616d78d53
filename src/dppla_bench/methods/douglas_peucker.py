"""Douglas-Peucker in ``n_dims`` dimensions, tolerance set to give exactly ``M``."""

import numpy as np
import numpy.typing as npt

from ._kernels.douglas_peucker import split_thresholds
from .base import MethodSpec


def select(Xc: npt.NDArray[np.float64], n_targets: int) -> npt.NDArray[np.int64]:
    """The ``M`` points Douglas-Peucker keeps at the tolerance that yields ``M``.

    The split tree is built once; each sample's threshold is the largest tolerance
    at which it is kept, so the tolerance bisection is exact: the points kept at a
    tolerance are those whose threshold exceeds it. Ties at the cut are broken by
    sample order.

    Parameters
    ----------
    Xc : ndarray (n, d)
        Centred samples (see :mod:`dppla_bench.methods`).
    n_targets : int
        How many points to keep.

    Returns
    -------
    ndarray of int64
        The kept samples, sorted.
    """
    thr = split_thresholds(Xc)
    order = np.argsort(-thr, kind="stable")
    return np.sort(order[:n_targets]).astype(np.int64)


SPEC = MethodSpec(name="douglas_peucker", select=select, role="baseline",
                  summary="Douglas-Peucker in n dimensions, tolerance bisected exactly to M points")
