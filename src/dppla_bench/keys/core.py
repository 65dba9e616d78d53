"""The primitive of selection: exactly ``M`` targets of one method for one curve.

The facade (:mod:`.selection`) and the error-bounded search (:mod:`.error_bounded`)
are built on it: :func:`prepare` checks the trajectory, the curve, the method and
its options once; :func:`targets_for_count` then gives the targets of one count and
:func:`error` their reconstruction error, as often as a search needs.

A DPPLA method (spec ``smooth=True``) minimises the curve's own segment cost
(:mod:`dppla_bench.methods.costs`): the exact method gives the optimum of that
objective, the relaxed ones a near-optimum. Any other method picks its targets
as it always does, whatever the curve.
"""

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from ..methods import SPECS
from ..methods.base import MethodSpec
from ..methods.costs import cost_args, total_error
from ..signals.validation import check_choice, check_n_targets, check_positive, check_trajectory
from .reconstruct import CURVES, derivative, reconstruct


@dataclass(frozen=True)
class Problem:
    """A trajectory checked once for selection under one curve.

    Attributes
    ----------
    X : ndarray (n, d)
        The samples, float64, C-contiguous.
    Xc : ndarray (n, d)
        ``X`` minus its mean, C-contiguous: what the methods take.
    curve : {"linear", "bezier", "hermite"}
        The reconstruction between the keys.
    fs : float
        Sampling rate (Hz).
    V : ndarray (n, d) or None
        For ``"hermite"``: the derivative of ``X`` in units per second (given, or
        the study's estimate); None for the other curves.
    V_per_sample : ndarray (n, d) or None
        ``V / fs``, C-contiguous: the derivative the Hermite cost takes.
    """

    X: npt.NDArray[np.float64]
    Xc: npt.NDArray[np.float64]
    curve: str
    fs: float
    V: npt.NDArray[np.float64] | None
    V_per_sample: npt.NDArray[np.float64] | None

    @property
    def n(self) -> int:
        """Number of samples."""
        return self.X.shape[0]


def problem(X: npt.ArrayLike, curve: str = "linear", *, V: npt.ArrayLike | None = None,
            fs: float = 120.0) -> Problem:
    """Check a trajectory for one curve: centred copy and, for Hermite, the derivative.

    Parameters
    ----------
    X : array (n_samples, n_dims)
        Uniformly sampled trajectory, finite values.
    curve : {"linear", "bezier", "hermite"}
        The reconstruction.
    V : array (n_samples, n_dims), optional
        Hermite derivative (units of X per second); default the study's estimate
        (:func:`dppla_bench.keys.reconstruct.derivative`). Ignored by the other curves.
    fs : float
        Sampling rate in Hz.

    Returns
    -------
    Problem

    Raises
    ------
    InputError
        If ``X``, ``curve``, ``fs`` or ``V`` cannot be used, or ``X`` is too short
        for the derivative estimate (Hermite, no ``V``).
    """
    check_choice(curve, "curve", CURVES)
    X = check_trajectory(X)
    fs = check_positive(fs, "fs")
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    Vt = derivative(X, V, fs) if curve == "hermite" else None
    Vs = np.ascontiguousarray(Vt / fs) if Vt is not None else None
    return Problem(X, Xc, curve, fs, Vt, Vs)


def method_spec(method: str) -> MethodSpec:
    """The spec of a registered method.

    Parameters
    ----------
    method : str
        A name of :data:`dppla_bench.methods.SPECS`.

    Returns
    -------
    MethodSpec

    Raises
    ------
    InputError
        If no method has that name.
    """
    return SPECS[check_choice(method, "method", tuple(SPECS))]


def prepare(X: npt.ArrayLike, method: str, options: Mapping[str, Any], *, curve: str = "linear",
            V: npt.ArrayLike | None = None, fs: float = 120.0) -> tuple[Problem, MethodSpec, dict[str, Any]]:
    """Everything a selection checks once: the method, its options and the trajectory.

    Parameters
    ----------
    X, curve, V, fs
        As in :func:`problem`.
    method : str
        A registered method.
    options : mapping
        Its options, checked by its spec (:meth:`~dppla_bench.methods.base.MethodSpec.check`);
        a method whose spec takes the sampling rate (``"fs"`` in ``study_inputs``) gets ``fs``.

    Returns
    -------
    problem : Problem
    spec : MethodSpec
    options : dict
        The checked options, ready for :func:`targets_for_count`.
    """
    spec = method_spec(method)
    opts = spec.check(options)
    p = problem(X, curve, V=V, fs=fs)
    if "fs" in spec.study_inputs:
        opts["fs"] = p.fs
    return p, spec, opts


def targets_for_count(p: Problem, n_targets: int, spec: MethodSpec,
                      options: Mapping[str, Any]) -> npt.NDArray[np.int64]:
    """Exactly ``n_targets`` targets of one method for the problem's curve.

    Parameters
    ----------
    p : Problem
        The trajectory (:func:`problem`).
    n_targets : int
        ``2 <= n_targets <= n``.
    spec : MethodSpec
        The method.
    options : mapping
        Its options, already checked (:func:`prepare`).

    Returns
    -------
    ndarray of int64
        Sorted unique sample indices, first 0 and last ``n - 1``.

    Raises
    ------
    RuntimeError
        If the method returns an invalid target set (a bug).
    """
    n = p.n
    M = check_n_targets(n_targets, n)
    if M == n:
        return np.arange(n, dtype=np.int64)
    if M == 2:
        return np.array([0, n - 1], dtype=np.int64)
    if spec.smooth:
        targets = spec.select(p.Xc, M, curve=p.curve, V=p.V_per_sample, **options)
    else:
        targets = spec.select(p.Xc, M, **options)
    targets = np.asarray(targets, dtype=np.int64)
    if len(targets) != M or targets[0] != 0 or targets[-1] != n - 1 or np.any(np.diff(targets) <= 0):
        raise RuntimeError(f"method {spec.name!r} returned an invalid target set (a bug)")
    return targets


def error(p: Problem, targets: npt.ArrayLike) -> float:
    """Sum of squared errors of the problem's reconstruction from ``targets``.

    Parameters
    ----------
    p : Problem
        The trajectory and curve.
    targets : int array
        Sorted indices, first 0 and last ``n - 1``.

    Returns
    -------
    float
        The SSE over all samples and dimensions (linear: from the segment costs of
        the centred samples; Bezier and Hermite: of the reconstruction itself).
    """
    if p.curve == "linear":
        return total_error(cost_args(p.Xc), targets)
    return float(((p.X - reconstruct(p.X, targets, p.curve, V=p.V, fs=p.fs)) ** 2).sum())


def largest_error(p: Problem, targets: npt.ArrayLike) -> float:
    """Largest Euclidean error per sample of the problem's reconstruction from ``targets``.

    Parameters
    ----------
    p : Problem
        The trajectory and curve.
    targets : int array
        Sorted indices, first 0 and last ``n - 1``.

    Returns
    -------
    float
        ``max_t |X_t - Y_t|`` in the units of X.
    """
    Y = reconstruct(p.X, targets, p.curve, V=p.V, fs=p.fs)
    return float(np.sqrt(((p.X - Y) ** 2).sum(axis=1)).max())
