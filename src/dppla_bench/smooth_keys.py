"""Optimal keys for the smooth reconstructions (exact DP over the Bezier/Hermite costs).

Interim: the DP engine will take these costs through its dispatch point; until then a
compact exact layered DP (:mod:`._kernels.smooth_dp`) chooses the keys, pruned exactly by
the cubic-fit lower bound against the error of a known solution.
"""

import numpy as np
import numpy.typing as npt

from ._kernels.smooth import smooth_prefix
from ._kernels.smooth_dp import BEZIER, HERMITE, smooth_dp, smooth_total
from ._validation import check_n_targets, check_positive, check_trajectory
from .errors import InputError
from .reconstruct import derivative

#: relative slack on the pruning bound, far above the rounding of the costs
SLACK = 1e-6
#: the interim DP keeps an (n, M) table: refuse what would not fit (bytes)
MAX_TABLE_BYTES = 4e9
_CODES = {"bezier": BEZIER, "hermite": HERMITE}


def smooth_problem(X, kind, V=None, fs=120.0):
    """Centred data, prefix sums and per-sample derivative of one smooth objective."""
    if kind not in _CODES:
        raise InputError(f"kind must be 'bezier' or 'hermite' here; got {kind!r}")
    X = check_trajectory(X)
    fs = check_positive(fs, "fs")
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    if kind == "hermite":
        Vs = np.ascontiguousarray(derivative(X, V, fs) / fs)
    else:
        Vs = np.zeros((0, X.shape[1]))
    return _CODES[kind], Xc, smooth_prefix(Xc), Vs


def smooth_error(X: npt.ArrayLike, targets: npt.ArrayLike, kind: str, *,
                 V: npt.ArrayLike | None = None, fs: float = 120.0) -> float:
    """Total segment cost of ``targets`` under ``kind`` (equals the SSE of the reconstruction)."""
    code, Xc, S, Vs = smooth_problem(X, kind, V, fs)
    return float(smooth_total(code, Xc, S, Vs, np.ascontiguousarray(targets, np.int64)))


def select_smooth(X: npt.ArrayLike, n_targets: int, kind: str = "bezier", *,
                  V: npt.ArrayLike | None = None, fs: float = 120.0) -> np.ndarray:
    """The ``n_targets`` keys of least Bezier (or Hermite) reconstruction error.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    n_targets : int
    kind : {"bezier", "hermite"}
    V : array (n_samples, n_dims), optional
        Hermite derivative (units per second); default the study's estimate.
    fs : float
        Sampling rate in Hz.

    Returns
    -------
    int64 array of sorted key indices (first 0, last ``n_samples - 1``).
    Time O(M n W) with ``W`` the longest segment the pruning allows, memory O(M n).
    """
    code, Xc, S, Vs = smooth_problem(X, kind, V, fs)
    n = Xc.shape[0]
    M = check_n_targets(n_targets, n)
    if M == n:
        return np.arange(n, dtype=np.int64)
    if 8.0 * n * M > MAX_TABLE_BYTES:
        raise InputError(
            f"the smooth DP for n_samples={n}, n_targets={M} needs {8e-9 * n * M:.1f} GB; "
            "use fewer samples (e.g. frames=) or fewer targets"
        )
    from .selection import select_targets

    # an upper bound: the linear optimum's keys (near-optimal, O(n)) under this cost
    ref = select_targets(Xc, M, "dppla_nested")
    ub = smooth_total(code, Xc, S, Vs, ref)
    bound = ub * (1.0 + SLACK) + 1e-12 * float(S[-1, 0]) + 1e-300
    targets, err = smooth_dp(code, Xc, S, Vs, M, bound)
    if not np.isfinite(err):  # rounding beat the slack: no pruning
        targets, err = smooth_dp(code, Xc, S, Vs, M, np.inf)
    return targets


def choose_keys(X, *, n_targets=None, max_error=None, method="dppla", kind="linear", V=None, fs=120.0):
    """Keys for a reconstruction ``kind``, by count or by RMS error bound, and what is known.

    ``kind="linear"`` uses :func:`select_targets` (and its error-bounded mode);
    ``"bezier"``/``"hermite"`` with ``method="dppla"`` use the exact smooth DP, with
    another method its (linear) targets reconstructed in ``kind``; with ``max_error``
    a doubling/bisection search on the count under the ``kind``'s own error (the
    bound is met, one key fewer is above it).

    Returns ``(targets, info)``; ``info`` has ``sse``, ``rms``, ``optimal`` (the keys
    are exactly optimal for their count), ``certified_gap`` (0 when optimal, else
    ``E / bound - 1`` from the Lagrangian bound for linear, None when unknown) and
    the error-bounded mode's fields.
    """
    from .error_bounded import check_mode, fewest_targets, least_passing
    from .selection import interpolation_error, lower_bound, select_targets

    check_mode(n_targets, max_error)
    X = check_trajectory(X)
    n = X.shape[0]
    smooth = kind != "linear" and method == "dppla"
    if kind == "hermite":
        V = derivative(X, V, fs)  # once, not per evaluation
    info = {}
    if kind == "linear" and max_error is not None:
        targets, info = fewest_targets(X, max_error, method)
    elif kind == "linear":
        targets = select_targets(X, n_targets, method)
    else:
        def keys(M):
            return select_smooth(X, M, kind, V=V, fs=fs) if smooth else select_targets(X, M, method)

        if max_error is not None:
            limit = float(max_error) ** 2 * n

            def passes(M):
                return interpolation_error(X, keys(M), kind, V=V, fs=fs) <= limit

            n_targets = 2 if passes(2) else least_passing(passes, 2, n)[0]
            info = {"certified": n_targets == 2}
        targets = keys(n_targets)
    sse = interpolation_error(X, targets, kind, V=V, fs=fs)
    info.update(sse=sse, rms=float(np.sqrt(sse / n)), n_targets=len(targets), kind=kind, method=method)
    info["optimal"] = method == "dppla" and (kind == "linear" or smooth)
    gap = 0.0 if info["optimal"] or sse == 0 else None
    if gap is None and kind == "linear":
        bound = lower_bound(X, len(targets))
        gap = float(sse / bound - 1.0) if bound > 0 else None
    info["certified_gap"] = gap
    return targets, info
