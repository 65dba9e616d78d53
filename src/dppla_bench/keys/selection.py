"""The selection facade: one entry point for the keys of every method and curve.

:func:`select_targets` picks the mode (a count, or an error bound) and hands the
work to the primitive (:mod:`.core`) or the error-bounded search
(:mod:`.error_bounded`); :func:`choose_targets` adds what is known of the answer.
"""

from typing import Any

import numpy as np
import numpy.typing as npt

from ..errors import InputError
from ..methods import SPECS, exact_method
from ..methods.costs import cost_args, dual_bound
from ..signals.validation import check_integer, check_rate
from ..utils import renamed_keywords
from .core import error, largest_error, prepare, problem, targets_for_count
from .error_bounded import fewest_targets

#: registry: method name -> ``select(Xc, n_targets, **options)`` (from :data:`dppla_bench.methods.SPECS`)
METHODS = {name: spec.select for name, spec in SPECS.items()}


def budget(n_samples: int, rate: float) -> int:
    """Number of targets for a compression rate: ``max(3, round((1 - rate) * n))``.

    Parameters
    ----------
    n_samples : int
        Length of the trajectory (>= 3).
    rate : float
        Compression rate in ``[0, 1)``.

    Returns
    -------
    int
        The budget ``M``.
    """
    n = check_integer(n_samples, "n_samples", minimum=3)
    r = check_rate(rate)
    return int(max(3, round((1.0 - r) * n)))


def check_mode(n_targets: int | None, max_error: float | None) -> None:
    """Check that exactly one of ``n_targets`` and ``max_error`` is given.

    Parameters
    ----------
    n_targets : int or None
        A target count.
    max_error : float or None
        An error bound (RMS per sample, or the largest).

    Raises
    ------
    InputError
        If both or neither are given.
    """
    if (n_targets is None) == (max_error is None):
        raise InputError(
            "give exactly one of n_targets (a target count) and max_error (an error bound); "
            f"got n_targets={n_targets!r}, max_error={max_error!r}"
        )


@renamed_keywords(kind="curve", max_error_kind="error_norm")
def select_targets(X: npt.ArrayLike, n_targets: int | None = None, method: str = exact_method(), *,
                   max_error: float | None = None, curve: str = "linear", V: npt.ArrayLike | None = None,
                   fs: float = 120.0, error_norm: str = "rms", **options: Any) -> npt.NDArray[np.int64]:
    """Select the targets of a trajectory (the sample indices its keys are at) for a
    curve: a given number, or the fewest within an error bound.

    With a DPPLA method (spec ``smooth=True``: the exact method and its relaxed
    variants) the targets minimise the error of the ``curve``'s own reconstruction:
    the exact method gives the least error for the count, Bezier and Hermite
    included. A baseline (``curvature_extrema``, ``douglas_peucker``, ``uniform``)
    picks the same targets whatever the ``curve``: only the reconstruction
    between them, and so the error, differs.

    Parameters
    ----------
    X : array (n_samples, n_dims)
        Uniformly sampled trajectory (any dimension), finite values.
    n_targets : int, optional
        Exactly this many targets are returned, ``2 <= n_targets <= n_samples``.
    method : str
        A name from :data:`METHODS`; default the exact method
        (:func:`dppla_bench.methods.exact_method`).
    max_error : float, optional
        Instead of ``n_targets``: the fewest targets whose error (units of X, of the
        ``curve``'s reconstruction) is at most this: the RMS error per sample
        (``sqrt(E / n_samples)``), or with ``error_norm="max"`` the largest
        Euclidean error of a sample. With the exact method the count is certified
        the global fewest (the RMS error: any curve; the largest: the linear curve); otherwise it is the
        least found by a search, one fewer (same method and curve) being above the
        bound (see :func:`dppla_bench.keys.error_bounded.fewest_targets`).
    curve : {"linear", "bezier", "hermite"}
        The reconstruction between the keys (:func:`dppla_bench.reconstruct`).
    V : array (n_samples, n_dims), optional
        Hermite only: the derivative of ``X`` (units per second); default the
        study's estimate, which needs a minimum length
        (:func:`dppla_bench.keys.reconstruct.derivative_min_samples`).
    fs : float
        Sampling rate in Hz: for the Hermite derivative, and for the methods that
        take it (``curvature_extrema``).
    error_norm : {"rms", "max"}
        With ``max_error``: the error bounded (RMS per sample, or the largest).
    **options
        Keyword options of the method (see its module), checked by its spec.

    Returns
    -------
    numpy.ndarray of int64
        Sorted unique sample indices, first 0 and last ``n_samples - 1``.

    Raises
    ------
    InputError
        If an argument or option cannot be used (the message names it).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(40) / 39
    >>> X = np.c_[np.sin(4 * t), t ** 2]  # a 2-D curve of 40 samples
    >>> select_targets(X, 5).tolist()  # the exact method, linear reconstruction
    [0, 9, 16, 23, 39]
    >>> select_targets(X, 5, curve="hermite").tolist()  # the least Hermite error
    [0, 3, 14, 19, 39]
    >>> select_targets(X, 5, "uniform", curve="hermite").tolist()  # a baseline: the curve changes nothing
    [0, 10, 20, 29, 39]
    >>> [len(select_targets(X, max_error=0.01, curve=k)) for k in ("linear", "bezier", "hermite")]
    [10, 3, 3]
    >>> len(select_targets(X, max_error=0.01, error_norm="max"))  # every sample within 0.01
    14
    """
    check_mode(n_targets, max_error)
    if max_error is not None:
        return fewest_targets(X, max_error, method, curve=curve, V=V, fs=fs, error_norm=error_norm,
                              **options)[0]
    p, spec, opts = prepare(X, method, options, curve=curve, V=V, fs=fs)
    return targets_for_count(p, n_targets, spec, opts)


@renamed_keywords(kind="curve")
def interpolation_error(X: npt.ArrayLike, targets: npt.ArrayLike, curve: str = "linear", *,
                        V: npt.ArrayLike | None = None, fs: float = 120.0) -> float:
    """Sum of squared errors of the reconstruction from ``targets``.

    Parameters
    ----------
    X : array (n_samples, n_dims)
        The trajectory.
    targets : int array
        Sorted indices, first 0 and last ``n_samples - 1``.
    curve : {"linear", "bezier", "hermite"}
        ``"linear"`` is the DPPLA objective (time-linear interpolation); the others
        are the smooth reconstructions of :func:`dppla_bench.keys.reconstruct.reconstruct`.
    V : array (n_samples, n_dims), optional
        Hermite derivative (units per second); default the study's estimate.
    fs : float
        Sampling rate in Hz.

    Returns
    -------
    float
        The SSE over all samples and dimensions, in squared units of X.
    """
    return error(problem(X, curve, V=V, fs=fs), targets)


def lower_bound(X: npt.ArrayLike, n_targets: int) -> float:
    """Certified lower bound on the least (linear) error with exactly ``n_targets`` targets.

    The Lagrangian bound ``max_lam [min over target sets (E + lam * k) - lam * (M - 1)]``
    (``k`` segments), with the minimum taken over the segments that can be part of a
    solution better than a near-optimal one (every better solution, the optimum
    among them, is still there, so the value stays a bound, and only rises). It
    equals the optimum whenever a penalised optimum has exactly ``M`` targets, which
    is the common case. Any method's error ``E`` is within ``E / bound - 1`` of the
    optimum. O(n) segment costs and a few single-layer DPs
    (:func:`dppla_bench.methods.costs.dual_bound`).

    Parameters
    ----------
    X : array (n_samples, n_dims)
        The trajectory.
    n_targets : int
        The budget ``M``.

    Returns
    -------
    float
        A value at most the least linear SSE with ``M`` targets (0 when ``M == n``).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(40) / 39
    >>> X = np.c_[np.sin(4 * t), t ** 2]
    >>> bound = lower_bound(X, 5)
    >>> round(bound, 6), round(interpolation_error(X, select_targets(X, 5)), 6)  # tight here
    (0.063995, 0.063995)
    """
    return dual_bound(cost_args(problem(X).Xc), n_targets)


@renamed_keywords(kind="curve", max_error_kind="error_norm")
def choose_targets(X: npt.ArrayLike, *, n_targets: int | None = None, max_error: float | None = None,
                   method: str = exact_method(), curve: str = "linear", V: npt.ArrayLike | None = None,
                   fs: float = 120.0, error_norm: str = "rms") -> tuple[npt.NDArray[np.int64], dict[str, Any]]:
    """The targets of :func:`select_targets`, and what is known of them (the command line's output).

    Parameters
    ----------
    X, n_targets, max_error, method, curve, V, fs, error_norm
        As in :func:`select_targets` (exactly one of ``n_targets`` and ``max_error``).

    Returns
    -------
    targets : ndarray of int64
        The targets, sorted.
    info : dict
        ``sse``, ``rms``, ``max_error`` (the largest Euclidean error of a sample),
        ``n_targets``, ``curve``, ``method``, ``optimal`` (the targets
        are exactly optimal for their count: the exact method), ``certified_gap``
        (0 when optimal, else ``E / bound - 1`` from :func:`lower_bound` for linear,
        None when unknown); with ``max_error``, also the fields of
        :func:`~dppla_bench.keys.error_bounded.fewest_targets`.
    """
    check_mode(n_targets, max_error)
    info = {}
    if max_error is not None:
        targets, info = fewest_targets(X, max_error, method, curve=curve, V=V, fs=fs, error_norm=error_norm)
    else:
        targets = select_targets(X, n_targets, method, curve=curve, V=V, fs=fs)
    p = problem(X, curve, V=V, fs=fs)
    sse = error(p, targets)
    info.update(sse=sse, rms=float(np.sqrt(sse / p.n)), max_error=largest_error(p, targets),
                n_targets=len(targets), curve=curve, method=method)
    info["optimal"] = SPECS[method].role == "exact" and info.get("method_keys", True)
    gap = 0.0 if info["optimal"] or sse == 0 else None
    if gap is None and curve == "linear":
        bound = lower_bound(p.X, len(targets))
        gap = float(sse / bound - 1.0) if bound > 0 else None
    info["certified_gap"] = gap
    return targets, info
