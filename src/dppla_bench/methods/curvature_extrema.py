"""Curvature extrema (the paper's ref. [1]): the strongest local maxima of curvature."""

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ..signals.kinematics import DEFAULT_DIFFERENTIATION, derivatives, kinematic_measures
from ..signals.validation import check_positive
from .base import MethodSpec, option


@dataclass(frozen=True)
class Options:
    """Options of :func:`select` the config may set.

    Attributes
    ----------
    min_separation_s : float
        Least time between two maxima kept as peaks, in seconds.
    """

    min_separation_s: float = option(0.05, "Least time between two maxima kept as peaks (s).", minimum=0)


def select(Xc: npt.NDArray[np.float64], n_targets: int, *, fs: float = 120.0,
           min_separation_s: float = Options.min_separation_s,
           differentiation: dict | None = None) -> npt.NDArray[np.int64]:
    """The ``M - 2`` largest local curvature maxima plus both end-points.

    A smooth gesture has fewer maxima than the budget at low compression; the
    remaining targets are then the samples of highest curvature not yet chosen
    (docs/design.md 2, *choice*). Curvature is undefined at rest (NaN): such samples
    rank last.

    Parameters
    ----------
    Xc, n_targets
        The centred samples and the budget ``M`` (see :mod:`dppla_bench.methods`).
    fs : float
        Sampling rate, for the differentiation.
    min_separation_s : float
        Least time between two maxima kept as peaks, in seconds.
    differentiation : dict, optional
        ``{"method": ..., **params}`` of :func:`dppla_bench.signals.kinematics.derivatives`.

    Returns
    -------
    ndarray of int64
        The sorted targets: end-points, curvature peaks, then the highest curvature left.
    """
    # imported here: scipy.signal costs a second, and every selection job imports the methods
    from scipy.signal import find_peaks

    fs = check_positive(fs, "fs")
    sep = float(min_separation_s)
    opts = dict(differentiation or {})
    method = opts.pop("method", DEFAULT_DIFFERENTIATION)
    n = Xc.shape[0]
    _, _, kappa = kinematic_measures(*derivatives(Xc, fs, method, **opts))
    score = np.where(np.isfinite(kappa), kappa, -np.inf)
    score[0] = score[-1] = -np.inf
    peaks, _ = find_peaks(np.nan_to_num(score, neginf=-1.0), distance=max(1, int(round(sep * fs))))
    peaks = peaks[(peaks > 0) & (peaks < n - 1)]
    need = n_targets - 2
    peaks = peaks[np.argsort(-score[peaks], kind="stable")][:need]
    chosen = np.zeros(n, bool)
    chosen[[0, n - 1]] = True
    chosen[peaks] = True
    if len(peaks) < need:
        rest = np.flatnonzero(~chosen)
        order = rest[np.argsort(-score[rest], kind="stable")]
        chosen[order[: need - len(peaks)]] = True
    return np.flatnonzero(chosen).astype(np.int64)


SPEC = MethodSpec(name="curvature_extrema", select=select, role="baseline", options=Options,
                  study_inputs=("fs", "differentiation"),
                  summary="the M - 2 largest local maxima of the instantaneous curvature (the paper's ref. [1])")
