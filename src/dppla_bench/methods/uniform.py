"""Uniform sub-sampling (the control)."""

import numpy as np

from .base import MethodSpec


def select(Xc: np.ndarray, n_targets: int) -> np.ndarray:
    """``n_targets`` evenly spaced samples, both end-points included."""
    n = Xc.shape[0]
    return np.round(np.linspace(0, n - 1, n_targets)).astype(np.int64)


SPEC = MethodSpec(name="uniform", select=select, kind="baseline",
                  summary="evenly spaced samples (the control)")
