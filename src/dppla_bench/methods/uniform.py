"""Uniform sub-sampling (the control)."""

import numpy as np
import numpy.typing as npt

from .base import MethodSpec


def select(Xc: npt.NDArray[np.float64], n_targets: int) -> npt.NDArray[np.int64]:
    """``n_targets`` evenly spaced samples, both end-points included.

    Parameters
    ----------
    Xc : ndarray (n, d)
        The samples (only their count is used).
    n_targets : int
        The budget ``M``.

    Returns
    -------
    ndarray of int64
        ``round(linspace(0, n - 1, M))``.
    """
    n = Xc.shape[0]
    return np.round(np.linspace(0, n - 1, n_targets)).astype(np.int64)


SPEC = MethodSpec(name="uniform", select=select, role="baseline",
                  summary="evenly spaced samples (the control)")
