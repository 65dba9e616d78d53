"""Douglas-Peucker in ``n_dims`` dimensions, tolerance set to give exactly ``M``."""

import numpy as np

from .._kernels.douglas_peucker import split_thresholds


def select(Xc, n_targets):
    """The ``M`` points Douglas-Peucker keeps at the tolerance that yields ``M``.

    The split tree is built once; each sample's threshold is the largest tolerance
    at which it is kept, so the tolerance bisection is exact: the points kept at a
    tolerance are those whose threshold exceeds it. Ties at the cut are broken by
    sample order.
    """
    thr = split_thresholds(Xc)
    order = np.argsort(-thr, kind="stable")
    return np.sort(order[:n_targets]).astype(np.int64)
