"""A fast squared error of a least-squares spline (a private numba kernel), to screen candidates.

:func:`lsq_spline_sse` solves the same problem as
:func:`dppla_bench.keys.splines.spline_sse` (the clamped least-squares spline of degree
``k`` on a knot vector, every channel sharing the knots, unit weights, samples at
``t = 0 .. n - 1``) in one pass over the samples: the ``k + 1`` non-zero B-splines of
each sample (Cox-de Boor), the banded normal equations, their banded Cholesky
factorisation, the two triangular solves and the residual, with no Python between.

It is not bit-for-bit scipy's value (other summation orders, other BLAS): the two agree
to rounding, many orders of magnitude below :data:`SCREEN_REL`. The local search of
:func:`dppla_bench.keys.spline_keys.refine_segments` uses it only to skip the exact
evaluation of a candidate that is clearly worse than the best so far; whatever is near
or better is evaluated exactly, so the search's decisions and results are unchanged.
"""

import numpy as np
from numba import njit


#: a candidate whose screened SSE exceeds the best by more than this share of it (plus
#: :data:`SCREEN_ABS` of the data's squared norm) is rejected without its exact SSE
SCREEN_REL = 1e-9
#: the absolute part of the screen's margin, as a share of ``sum(X ** 2)``
SCREEN_ABS = 1e-12


@njit(cache=True)
def lsq_spline_sse(Y, t, k):
    """SSE of the least-squares spline of degree ``k`` on the full knot vector ``t``.

    Parameters
    ----------
    Y : float array (n, d)
        Samples at ``0 .. n - 1``, C-contiguous.
    t : float array (nc + k + 1,)
        Clamped, non-decreasing knots: ``k + 1`` at ``0``, then the interior ones,
        then ``k + 1`` at ``n - 1``.
    k : int
        Degree.

    Returns
    -------
    float
        The squared error summed over samples and channels; ``inf`` when the normal
        equations are not positive definite (a knot interval without data).
    """
    n, d = Y.shape
    nc = t.size - k - 1
    kp = k + 1
    B = np.zeros((n, kp))  # the non-zero B-splines of each sample
    first = np.empty(n, dtype=np.int64)  # the index of the first of them
    ab = np.zeros((kp, nc))  # lower band of the normal matrix: ab[r, j] = A[j + r, j]
    c = np.zeros((nc, d))  # right-hand side, then the coefficients
    h = np.empty(kp)
    hh = np.empty(kp)
    inv = np.zeros((kp, kp))  # the knot interval's 1 / (t[ell + i] - t[ell + i - j]), 0 where empty
    ell = k
    for s in range(n):
        x = float(s)
        if s == 0 or (ell < nc - 1 and x >= t[ell + 1]):
            while ell < nc - 1 and x >= t[ell + 1]:
                ell += 1
            for j in range(1, kp):
                for i in range(1, j + 1):
                    span = t[ell + i] - t[ell + i - j]
                    inv[j, i] = 1.0 / span if span > 0.0 else 0.0
        h[0] = 1.0
        for j in range(1, kp):  # Cox-de Boor: the non-zero B-splines of degree j at x
            for i in range(j):
                hh[i] = h[i]
            h[0] = 0.0
            for i in range(1, j + 1):
                w = hh[i - 1] * inv[j, i]
                h[i - 1] += w * (t[ell + i] - x)
                h[i] = w * (x - t[ell + i - j])
        f = ell - k
        first[s] = f
        for a in range(kp):
            B[s, a] = h[a]
            for b in range(a + 1):
                ab[a - b, f + b] += h[a] * h[b]
            for ch in range(d):
                c[f + a, ch] += h[a] * Y[s, ch]
    # banded Cholesky A = L L^T, L stored in ab (ab[0] the diagonal)
    for j in range(nc):
        v = ab[0, j]
        for r in range(1, min(kp, j + 1)):
            v -= ab[r, j - r] * ab[r, j - r]
        if not v > 0.0:
            return np.inf
        ljj = np.sqrt(v)
        ab[0, j] = ljj
        for r in range(1, min(kp, nc - j)):
            v = ab[r, j]
            for q in range(1, kp - r):
                if j - q < 0:
                    break
                v -= ab[r + q, j - q] * ab[q, j - q]
            ab[r, j] = v / ljj
    for j in range(nc):  # L z = rhs
        for r in range(1, min(kp, j + 1)):
            for ch in range(d):
                c[j, ch] -= ab[r, j - r] * c[j - r, ch]
        for ch in range(d):
            c[j, ch] /= ab[0, j]
    for j in range(nc - 1, -1, -1):  # L^T c = z
        for r in range(1, min(kp, nc - j)):
            for ch in range(d):
                c[j, ch] -= ab[r, j] * c[j + r, ch]
        for ch in range(d):
            c[j, ch] /= ab[0, j]
    sse = 0.0
    for s in range(n):
        f = first[s]
        for ch in range(d):
            v = -Y[s, ch]
            for a in range(kp):
                v += B[s, a] * c[f + a, ch]
            sse += v * v
    return sse
