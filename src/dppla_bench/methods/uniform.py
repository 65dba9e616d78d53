"""Uniform sub-sampling (the control)."""

import numpy as np


def select(Xc, n_targets):
    """``n_targets`` evenly spaced samples, both end-points included."""
    n = Xc.shape[0]
    return np.round(np.linspace(0, n - 1, n_targets)).astype(np.int64)
