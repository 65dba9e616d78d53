"""The windowed sums of the moving-block bootstrap (a private numba kernel).

:func:`window_sums` is ``(P[hi] - P[lo]).sum(axis=1)`` of
:meth:`dppla_bench.signals.correlation.TimeBlocks.sums` without its two
``(n_resamples, n_blocks, k)`` temporaries, in numpy's order: each window's difference
of prefix sums, then the windows added one after the other, so the sums are the same
to the last bit.
"""

import numpy as np
from numba import njit


@njit(cache=True)
def window_sums(P, lo, hi):
    """Per replicate, the sum over its windows of ``P[hi] - P[lo]``.

    Parameters
    ----------
    P : float array (n + 1, k)
        Prefix sums of the columns (``P[0] = 0``).
    lo, hi : int arrays (n_resamples, n_blocks)
        Each window's first sample and one past its last.

    Returns
    -------
    float array (n_resamples, k)
    """
    B, W = lo.shape
    k = P.shape[1]
    out = np.empty((B, k))
    for r in range(B):
        for c in range(k):
            out[r, c] = P[hi[r, 0], c] - P[lo[r, 0], c]
        for w in range(1, W):
            a, b = lo[r, w], hi[r, w]
            for c in range(k):
                out[r, c] += P[b, c] - P[a, c]
    return out
