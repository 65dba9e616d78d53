"""Exact DPPLA: the least interpolation error for exactly ``M`` targets."""

import numba

from .._kernels.exact import layered_dp

#: rows per cache block of the layered DP (measured best on this machine)
BLOCK = 16


def select(Xc, n_targets):
    """Globally optimal targets (O(M n^2) time, O(M n) memory in a band)."""
    n = Xc.shape[0]
    targets, _ = layered_dp(Xc, n_targets, n, numba.get_num_threads(), BLOCK)
    return targets
