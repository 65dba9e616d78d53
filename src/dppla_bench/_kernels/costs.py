"""The one dispatch point of the segment costs: every DP kernel calls only these.

Contract
--------
A *kind* is an integer constant of this module: ``LINEAR = 0`` (time-linear
interpolation between the keys, the paper's cost). ``BEZIER = 1`` and
``HERMITE = 2`` are reserved for the smooth reconstructions. Each kind defines
three numba functions, and each dispatcher below has one branch per kind:

``prefix(kind, Xc) -> S``
    ONE 2-D float64 array with ``n + 1`` rows (row ``k`` summarises the samples
    ``< k``) whose columns the kind lays out as it needs. LINEAR: ``[S1 | ST | S2 | E]``,
    the prefix sums of ``X`` (``d`` columns), ``t * X`` (``d``) and ``|X|^2`` (1), then
    the directly summed costs of the segments ``[k, k + L]``, ``L = 2 .. 4`` (3).
``seg_cost(kind, Xc, S, V, a, b)``
    The error of the segment ``[a, b]`` (``a < b``): the sum over the samples
    strictly inside of the squared distance to the reconstruction, which
    reproduces the end samples exactly. O(d), non-negative.
``fit_bound(kind, Xc, S, V, a, b)``
    A lower bound on ``seg_cost(kind, ..., a, b)`` that never decreases when the
    interval grows at either end (this is what makes every pruning exact).
    LINEAR: the least squared error of the best affine-in-time fit to ``X[a..b]``.

``Xc`` is the mean-centred ``(n, d)`` trajectory; ``V`` an ``(n, d)`` float64
array of per-sample derivatives (HERMITE only; pass ``empty_derivatives(d)``
otherwise). The kernels take ``(kind, Xc, S, V)`` and never look inside ``S``;
the Python helpers take ``kind`` (default LINEAR) and pass it through
(``methods._common.cost_args`` checks it against :data:`KINDS` and builds ``S``),
so adding a kind means adding its three functions here (and the kind to
:data:`KINDS`) and nothing else.

Speed: ``seg_cost`` is inlined into the DP loops and called 1e7-1e8 times; a loop
inside it (even on a branch rarely taken) stops the compiler from optimising the
callers' loops, about 3x slower (hence LINEAR's table of short-segment costs).

Numba caches each compiled kernel by the time stamp of its own file only, so an
edit of this file (or of a cost module) would leave the callers' caches stale:
importing this module clears the package's kernel caches whenever the source of
``_kernels`` changed since they were written.
"""

import hashlib
from pathlib import Path

import numpy as np
from numba import njit

from .segment import linear_cost, linear_fit, linear_prefix


def _clear_stale_caches():
    here = Path(__file__).parent
    digest = hashlib.sha256(b"".join(p.read_bytes() for p in sorted(here.glob("*.py")))).hexdigest()
    cache = here / "__pycache__"
    stamp = cache / "kernels.sha256"
    try:
        if stamp.exists() and stamp.read_text() == digest:
            return
        for f in [*cache.glob("*.nbi"), *cache.glob("*.nbc")]:
            f.unlink(missing_ok=True)
        cache.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:  # a read-only install: numba keeps its caches elsewhere
        pass


_clear_stale_caches()

LINEAR = 0
#: the kinds implemented so far (the Python helpers check against this)
KINDS = (LINEAR,)


def empty_derivatives(d):
    """The ``V`` argument of the kinds that use no derivatives: an empty ``(0, d)`` array."""
    return np.empty((0, d))


@njit(cache=True)
def prefix(kind, Xc):
    """The prefix array ``S`` of a kind (see the module docstring)."""
    # one branch per kind: ``if kind == BEZIER: return bezier_prefix(Xc)``
    return linear_prefix(Xc)


@njit(cache=True, inline="always")
def seg_cost(kind, Xc, S, V, a, b):
    """Error of the segment ``[a, b]`` (``a < b``), end samples reproduced exactly."""
    return linear_cost(Xc, S, a, b)


@njit(cache=True, inline="always")
def fit_bound(kind, Xc, S, V, a, b):
    """Lower bound on ``seg_cost`` of ``[a, b]``, non-decreasing as the interval grows."""
    return linear_fit(Xc, S, a, b)


@njit(cache=True)
def total_error(kind, Xc, S, V, targets):
    """Sum of the segment costs of consecutive targets."""
    e = 0.0
    for k in range(targets.shape[0] - 1):
        e += seg_cost(kind, Xc, S, V, targets[k], targets[k + 1])
    return e
