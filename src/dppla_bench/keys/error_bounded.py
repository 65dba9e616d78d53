"""Error-bounded mode: the fewest keys whose error is within a bound, RMS or largest.

Two errors can be bounded (``error_norm``), both in the units of X, for any
curve:

- ``"rms"``: the RMS error per sample ``sqrt(E / n)`` (``E`` the sum of squared
  errors of the reconstruction over all samples and dimensions);
- ``"max"``: the largest Euclidean error of a sample, ``max_t |X_t - Y_t|``.

Neither least error is monotone in the number of keys ``M`` (every segment end is
reproduced exactly, so one more key can force a worse segment), hence two levels of
guarantee:

- **search** (any method, any curve, either error): a doubling search on ``M`` then a
  bisection returns an ``M`` whose error is within the bound while ``M - 1`` keys
  (same method, same curve) are not. A smaller ``M`` that passes may exist below a
  failing one: not certified.
- **certified** (the exact method, the one of spec role ``"exact"``): for ``"rms"``,
  any curve, every count is decided in one search
  (:func:`dppla_bench.methods.fewest_within`): over the segments whose fit
  is within the limit (no solution within it uses another), the penalised DPs find
  the two vertices of the lower convex hull of the least error per count around the
  limit; the Lagrangian line through them proves every count below a ``k_min``
  infeasible, and one layered DP over the segments whose reduced cost allows a
  solution within the limit gives the least error of every count still open, the
  first within the limit being the global fewest (its keys are optimal for their
  count). Where that segment set would be too large (a handful of keys on a long
  rough signal), the linear curve falls back to the search then the certificate:
  every ``M`` at or below ``M_c`` is proved infeasible for *any* target set by the
  Lagrangian bound (:func:`dppla_bench.methods.costs.dual_bound`, which only grows
  as ``M`` falls), and the ``M`` between ``M_c`` and the search's answer are solved
  exactly, in increasing order; the smooth curves then fall back to the search. For
  ``"max"`` (linear curve), the
  fewest keys are found directly by a shortest path over the feasible segments
  (:func:`dppla_bench.methods.costs.fewest_within_max`), the global minimum; the
  exact DPPLA keys of that count are returned when they are within the bound (the
  least squared error of the count), else the shortest path's. The exact method's
  options (``prune``) do not change its optimum, so they keep the certificate. The
  other methods, and the smooth curves under ``"max"``, are searched, not certified.

Built on the primitive (:mod:`.core`), not on the facade.
"""

from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

from ..methods import TooLarge, exact_method, fewest_within
from ..methods.costs import cost_args, dual_bound, fewest_within_max
from ..signals.validation import check_choice, check_number
from ..utils import renamed_keywords
from .core import error, largest_error, prepare, targets_for_count

#: the errors an error bound can be on
ERROR_NORMS: tuple[str, ...] = ("rms", "max")
#: the old name of :data:`ERROR_NORMS`
MAX_ERROR_KINDS = ERROR_NORMS


def least_passing(passes: Callable[[int], bool], lo: int, hi: int) -> tuple[int, list[int]]:
    """Doubling then bisection on ``M`` in ``(lo, hi]``, assuming ``passes(hi)``.

    Parameters
    ----------
    passes : callable
        ``passes(M)`` is True when ``M`` targets are enough.
    lo, hi : int
        ``lo`` is known to fail (or is a lower limit), ``hi`` to pass.

    Returns
    -------
    M : int
        ``passes(M)`` holds and ``passes(M - 1)`` does not (or ``M == lo + 1``).
    fails : list of int
        The ``M`` found failing.
    """
    fails = []
    step = 1
    probe = lo + 1
    while probe < hi:
        if passes(probe):
            hi = probe
            break
        fails.append(probe)
        lo = probe
        step *= 2
        probe = lo + step
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if passes(mid):
            hi = mid
        else:
            fails.append(mid)
            lo = mid
    return hi, fails


@renamed_keywords(kind="curve", max_error_kind="error_norm")
def fewest_targets(X: npt.ArrayLike, max_error: float, method: str = exact_method(), *, curve: str = "linear",
                   V: npt.ArrayLike | None = None, fs: float = 120.0, certify: bool = True,
                   error_norm: str = "rms", **options: Any) -> tuple[npt.NDArray[np.int64], dict[str, Any]]:
    """The fewest keys whose reconstruction's error is at most ``max_error`` (RMS or largest).

    Parameters
    ----------
    X : array (n_samples, n_dims)
        The trajectory.
    max_error : float
        The bound, in the units of X (``>= 0``): on the RMS error per sample, or on
        the largest Euclidean error of a sample (``error_norm``).
    method : str
        A selection method (:data:`dppla_bench.METHODS`); default the exact one.
    curve : {"linear", "bezier", "hermite"}
        The reconstruction whose error is bounded (and, for a DPPLA method, whose
        own cost the keys minimise: see :func:`dppla_bench.select_targets`).
    V, fs
        Hermite derivative (units per second, default the study's estimate) and
        sampling rate (Hz), as in :func:`dppla_bench.select_targets`.
    certify : bool
        For the exact method (any curve under ``"rms"``, the linear curve under
        ``"max"``): prove the answer is the global fewest (see the module).
    error_norm : {"rms", "max"}
        The error bounded (:data:`ERROR_NORMS`).
    **options
        Options of the method, checked by its spec.

    Returns
    -------
    targets : int64 array
    info : dict
        ``n_targets``, ``rms``, ``max_error`` (the largest Euclidean error of a
        sample), ``error_norm``, ``certified`` (the answer is proved the global
        fewest), ``infeasible_up_to`` (every ``M`` at or below it is proved
        infeasible; 1 when nothing is proved), ``method_keys`` (the keys are the
        method's own for their count; False when the certified ``"max"`` search
        returns its shortest path's keys instead).

    Raises
    ------
    InputError
        If ``max_error`` is not a finite number ``>= 0``, ``error_norm`` is
        unknown (or ``X``, the curve, the method or its options are bad).
    """
    p, spec, opts = prepare(X, method, options, curve=curve, V=V, fs=fs)
    e = check_number(max_error, "max_error", minimum=0)
    check_choice(error_norm, "error_norm", ERROR_NORMS)
    n = p.n
    certifiable = certify and spec.role == "exact"
    own = True
    if error_norm == "max":
        targets, proved, own = _fewest_max(p, e, spec, opts, certifiable and p.curve == "linear")
    else:
        targets, proved = _fewest_rms(p, e, spec, opts, certifiable)
    M = len(targets)
    info = {"n_targets": int(M), "rms": float(np.sqrt(error(p, targets) / n)),
            "max_error": largest_error(p, targets), "error_norm": error_norm,
            "certified": proved == M - 1, "infeasible_up_to": int(proved), "method_keys": own}
    return targets, info


def _fewest_max(p, e, spec, opts, certifiable):
    """Fewest keys with every sample within ``e``: the shortest path (certified) or the search."""
    if certifiable:
        keys = fewest_within_max(p.Xc, e)
        M = len(keys)
        if M > 2:
            t = targets_for_count(p, M, spec, opts)
            if largest_error(p, t) <= e:
                return t, M - 1, True
        return keys, M - 1, M <= 2
    cache = {}

    def passes(M):
        if M not in cache:
            cache[M] = targets_for_count(p, M, spec, opts)
        return largest_error(p, cache[M]) <= e

    M = 2 if passes(2) else least_passing(passes, 2, p.n)[0]
    return (cache[M] if M in cache else targets_for_count(p, M, spec, opts)), 1, True


def _fewest_rms(p, e, spec, opts, certifiable):
    """Fewest keys within the RMS bound ``e``: every count at once (the exact method),
    else the search, then (linear) the Lagrangian certificate."""
    n = p.n
    limit = e * e * n
    if certifiable:
        found = _fewest_all_counts(p, limit)
        if found is not None:
            return found
    cache = {}

    def sse(M):
        if M not in cache:
            t = targets_for_count(p, M, spec, opts)
            cache[M] = (error(p, t), t)
        return cache[M][0]

    def passes(M):
        return sse(M) <= limit

    M = 2 if passes(2) else least_passing(passes, 2, n)[0]
    proved = 1
    if certifiable and p.curve == "linear" and M > 2:
        args = cost_args(p.Xc)
        lb = {}

        def infeasible(m):
            if m not in lb:
                lb[m] = dual_bound(args, m)
            return lb[m] > limit

        # the largest m < M whose bound exceeds the limit (m = 2 always fails here)
        lo, hi = 2, M
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if infeasible(mid):
                lo = mid
            else:
                hi = mid
        for m in range(lo + 1, M):
            if passes(m):
                M = m
                break
        proved = M - 1
    sse(M)
    return cache[M][1], proved


def _fewest_all_counts(p, limit):
    """The exact method's fewest keys within the SSE ``limit``, every count decided in
    one search (:func:`dppla_bench.methods.fewest_within`), any curve:
    ``(targets, proved)``, or None where its segment set would be too large or the
    reconstruction's own error disagrees with the cost (rounding; never seen)."""
    args = cost_args(p.Xc, p.curve, p.V_per_sample)
    try:
        targets, _, proved = fewest_within(args, limit)
    except TooLarge:
        return None
    if p.curve != "linear" and error(p, targets) > limit:
        return None
    return np.asarray(targets, dtype=np.int64), int(proved)
