"""Correlations of target-based and instantaneous measures, with a bootstrap over
blocks of time; the speed-controlled (partial) curvature correlation (docs/design.md 8).

The bootstrap resamples *time*: each replicate is a set of moving windows of
``block_s`` seconds (:class:`TimeBlocks`), and a correlation's replicate uses the
pairs whose time falls in them. A window covers the same stretch of motion at
every compression rate (a block of 10 targets is 0.17 s at rate 0.50 but 1.7 s
at 0.95), and the same windows serve every method of a gesture, so the
replicates of two methods are paired: :func:`difference` gives the interval of
``r(A) - r(B)``. Each replicate's statistic comes from prefix sums over the
windows (no resampled arrays), so thousands of replicates cost little.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
import numpy.typing as npt
from scipy.stats import rankdata

from ..errors import InputError
from ._block_sums import window_sums
from .validation import check_integer, check_positive

#: measures and whether they are correlated on logs (docs/design.md 3)
MEASURES = {"velocity": ("speed", True), "acceleration": ("acceleration", False), "curvature": ("curvature", True)}

#: the partial correlation's measure name: log K_Tg with log kappa given log v
PARTIAL_MEASURE = "curvature_given_speed"

#: columns of a correlation table (one row per gesture, method, rate, measure, reference)
CORRELATION_COLUMNS = [
    "gesture", "method", "rate", "n_targets", "measure", "reference",
    "pearson", "spearman", "ci_low", "ci_high", "n_used", "n_excluded", "ref_sd",
]


def seed_for(base_seed: int, *keys: object) -> int:
    """A stable seed from a base seed and string keys (independent of PYTHONHASHSEED).

    Parameters
    ----------
    base_seed : int
    *keys
        Joined by ``|`` as strings.

    Returns
    -------
    int
        In ``[0, 2**32)``.
    """
    h = zlib.crc32("|".join(str(k) for k in keys).encode())
    return (int(base_seed) * 1_000_003 + h) % (2**32)


@dataclass(frozen=True)
class TimeBlocks:
    """The windows of a moving-block bootstrap over time.

    Attributes
    ----------
    starts : array (n_resamples, n_blocks)
        Start time (s) of each window of each replicate, uniform on
        ``[0, duration - length]``; ``n_blocks = ceil(duration / length)``, so a
        replicate covers about the whole duration.
    length : float
        Window length (s).
    """

    starts: np.ndarray
    length: float

    @classmethod
    def draw(cls, duration_s: float, block_s: float, n_resamples: int, seed: int) -> TimeBlocks:
        """Draw the windows of ``n_resamples`` replicates.

        Parameters
        ----------
        duration_s : float
            Duration of the signal (s).
        block_s : float
            Window length (s); longer than the duration means one window of the whole.
        n_resamples : int
            Number of replicates (>= 1).
        seed : int

        Returns
        -------
        TimeBlocks

        Raises
        ------
        InputError
            If a value is not positive.
        """
        duration = check_positive(duration_s, "duration_s")
        length = min(check_positive(block_s, "block_s"), duration)
        B = check_integer(n_resamples, "n_resamples", minimum=1)
        k = max(1, math.ceil(duration / length))
        rng = np.random.default_rng(seed)
        return cls(starts=rng.uniform(0.0, duration - length, size=(B, k)), length=float(length))

    @property
    def n_resamples(self) -> int:
        """Number of replicates."""
        return int(self.starts.shape[0])

    def sums(self, times: npt.ArrayLike, columns: npt.ArrayLike) -> np.ndarray:
        """Per replicate, the sums of ``columns`` over the samples whose time is in its windows.

        Parameters
        ----------
        times : array (n,)
            Sorted times (s) of the samples.
        columns : array (n, k)
            Values to sum.

        Returns
        -------
        numpy.ndarray (n_resamples, k)
            A sample in several windows counts once per window (the bootstrap's draw
            with replacement).
        """
        t = np.asarray(times, float)
        V = np.asarray(columns, float)
        P = np.vstack([np.zeros((1, V.shape[1])), np.cumsum(V, axis=0)])
        order, first, past = self._sorted_windows
        lo = np.empty(order.size, dtype=np.intp)
        hi = np.empty(order.size, dtype=np.intp)
        lo[order] = np.searchsorted(t, first, side="left")  # sorted queries: numpy's fast path
        hi[order] = np.searchsorted(t, past, side="left")
        lo, hi = lo.reshape(self.starts.shape), hi.reshape(self.starts.shape)
        if V.shape[1] == 1:  # numpy sums a single column pairwise: keep its rounding
            return (P[hi] - P[lo]).sum(axis=1)
        return window_sums(P, lo, hi)

    @cached_property
    def _sorted_windows(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The windows in the order of their starts: that order, their starts and their ends."""
        order = np.argsort(self.starts, axis=None, kind="stable")
        return order, self.starts.ravel()[order], (self.starts + self.length).ravel()[order]


def _pearson_rows(A, B):
    """Pearson r of each row pair of two (k, n) arrays."""
    A = A - A.mean(axis=1, keepdims=True)
    B = B - B.mean(axis=1, keepdims=True)
    den = np.sqrt((A * A).sum(axis=1) * (B * B).sum(axis=1))
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den > 0, (A * B).sum(axis=1) / den, np.nan)


def _r_from_sums(n, sa, sb, saa, sbb, sab):
    """Pearson r from the sums of ``1, a, b, a^2, b^2, ab`` (arrays)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        cov = sab - sa * sb / n
        va = saa - sa * sa / n
        vb = sbb - sb * sb / n
        r = cov / np.sqrt(va * vb)
    # fewer than 3 pairs, or a constant side: undefined
    return np.where((n >= 3) & (va > 1e-14 * np.maximum(saa, 1e-300)) & (vb > 1e-14 * np.maximum(sbb, 1e-300)),
                    np.clip(r, -1.0, 1.0), np.nan)


def _partial(rab, rac, rbc):
    """Partial correlation of a and b given c (NaN where it is undefined)."""
    den = (1 - rac**2) * (1 - rbc**2)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den > 1e-12, (rab - rac * rbc) / np.sqrt(den), np.nan)


def _usable(v, log):
    return np.isfinite(v) & (v > 0) if log else np.isfinite(v)


def paired_values(x: npt.ArrayLike, y: npt.ArrayLike, log: bool
                  ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], int]:
    """Keep the pairs usable for a correlation; on logs, values <= 0 or non-finite go.

    Parameters
    ----------
    x, y : 1-D arrays of the same length
    log : bool
        Return the logs of the kept values.

    Returns
    -------
    a, b : 1-D float arrays
    n_excluded : int

    Raises
    ------
    InputError
        If ``x`` and ``y`` are not 1-D of the same length.
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if x.shape != y.shape or x.ndim != 1:
        raise InputError(f"x and y must be 1-D of the same length; got {x.shape} and {y.shape}")
    ok = _usable(x, log) & _usable(y, log)
    a, b = x[ok], y[ok]
    if log:
        a, b = np.log(a), np.log(b)
    return a, b, int((~ok).sum())


def _columns(*values):
    """``1``, the values (centred) and their pairwise products, as sum columns."""
    c = [v - v.mean() for v in values]
    cols = [np.ones_like(c[0]), *c, *(c[i] * c[i] for i in range(len(c)))]
    cols += [c[i] * c[j] for i in range(len(c)) for j in range(i + 1, len(c))]
    return np.column_stack(cols)


def _replicate_r(sums, k):
    """Pearson r of every pair of the ``k`` variables from :func:`_columns` sums."""
    n = sums[:, 0]
    first = sums[:, 1: 1 + k]
    square = sums[:, 1 + k: 1 + 2 * k]
    cross = sums[:, 1 + 2 * k:]
    out, p = {}, 0
    for i in range(k):
        for j in range(i + 1, k):
            out[i, j] = _r_from_sums(n, first[:, i], first[:, j], square[:, i], square[:, j], cross[:, p])
            p += 1
    return out


def _interval(reps, level):
    r = reps[np.isfinite(reps)]
    if len(r) < 0.5 * len(reps) or not len(r):
        return np.nan, np.nan
    q = (1 - level) / 2
    lo, hi = np.quantile(r, [q, 1 - q])
    return float(lo), float(hi)


def _empty(n, n_excl, blocks):
    reps = np.full(blocks.n_resamples if blocks is not None else 0, np.nan)
    return {"pearson": np.nan, "spearman": np.nan, "ci_low": np.nan, "ci_high": np.nan,
            "n_used": n, "n_excluded": n_excl, "ref_sd": np.nan}, reps


def correlate(x: npt.ArrayLike, y: npt.ArrayLike, *, log: bool, times: npt.ArrayLike | None = None,
              blocks: TimeBlocks | None = None, level: float = 0.95) -> tuple[dict[str, Any], np.ndarray]:
    """Pearson and Spearman correlation, with a bootstrap interval over blocks of time.

    Parameters
    ----------
    x, y : 1-D arrays
        Paired values (e.g. target-based and instantaneous, at the targets).
    log : bool
        Correlate ``log x`` with ``log y`` (non-positive values are left out).
    times : 1-D array, optional
        Sorted time (s) of each pair; needed with ``blocks``.
    blocks : TimeBlocks, optional
        The bootstrap's windows (none: no interval).
    level : float
        Coverage of the percentile interval.

    Returns
    -------
    row : dict
        ``pearson, spearman, ci_low, ci_high, n_used, n_excluded`` and ``ref_sd``, the
        spread of the second values (on logs when ``log``): near 0, the reference is
        degenerate and the correlation meaningless.
    replicates : numpy.ndarray (n_resamples,)
        Pearson r of each replicate (NaN where undefined), for paired differences.

    Raises
    ------
    InputError
        As :func:`paired_values`, or if ``blocks`` comes without ``times`` of the right length.
    """
    ok, a, b = _kept((x, y), log)
    n = len(a)
    if n < 3:
        return _empty(n, int((~ok).sum()), blocks)
    out = {"pearson": float(_pearson_rows(a[None], b[None])[0]),
           "spearman": float(_pearson_rows(rankdata(a)[None], rankdata(b)[None])[0]),
           "ci_low": np.nan, "ci_high": np.nan, "n_used": n, "n_excluded": int((~ok).sum()),
           "ref_sd": float(np.std(b))}
    reps = np.zeros(0)
    if blocks is not None:
        t = _times(times, ok)
        reps = _replicate_r(blocks.sums(t, _columns(a, b)), 2)[0, 1]
        out["ci_low"], out["ci_high"] = _interval(reps, level)
    return out, reps


def partial_correlation(x: npt.ArrayLike, y: npt.ArrayLike, z: npt.ArrayLike, *, log: bool = True,
                        times: npt.ArrayLike | None = None, blocks: TimeBlocks | None = None,
                        level: float = 0.95) -> tuple[dict[str, Any], np.ndarray]:
    """Correlation of ``x`` with ``y`` given ``z``, with the bootstrap of :func:`correlate`.

    ``r_xy.z = (r_xy - r_xz r_yz) / sqrt((1 - r_xz^2)(1 - r_yz^2))`` on the values
    (on their logs when ``log``; a triple with a non-finite value, or a value <= 0 on
    logs, is left out and counted); Spearman's version uses the ranks.

    Parameters
    ----------
    x, y, z : 1-D arrays of the same length
        In time order, e.g. ``K_Tg``, the curvature and the speed at the targets.
    log, times, blocks, level
        As for :func:`correlate`.

    Returns
    -------
    row : dict
        ``pearson, spearman, ci_low, ci_high, n_used, n_excluded, ref_sd`` (partial;
        ``ref_sd`` of ``y``).
    replicates : numpy.ndarray (n_resamples,)

    Raises
    ------
    InputError
        If ``x``, ``y`` and ``z`` are not 1-D of the same length.
    """
    ok, a, b, c = _kept((x, y, z), log)
    n = len(a)
    if n < 4:
        return _empty(n, int((~ok).sum()), blocks)
    r = [_pearson_rows(p[None], q[None])[0] for p, q in ((a, b), (a, c), (b, c))]
    ranks = [rankdata(v)[None] for v in (a, b, c)]
    rs = [_pearson_rows(p, q)[0] for p, q in ((ranks[0], ranks[1]), (ranks[0], ranks[2]), (ranks[1], ranks[2]))]
    out = {"pearson": float(_partial(*r)), "spearman": float(_partial(*rs)), "ci_low": np.nan, "ci_high": np.nan,
           "n_used": n, "n_excluded": int((~ok).sum()), "ref_sd": float(np.std(b))}
    reps = np.zeros(0)
    if blocks is not None:
        rr = _replicate_r(blocks.sums(_times(times, ok), _columns(a, b, c)), 3)
        reps = _partial(rr[0, 1], rr[0, 2], rr[1, 2])
        out["ci_low"], out["ci_high"] = _interval(reps, level)
    return out, reps


def difference(r_a: float, r_b: float, reps_a: np.ndarray, reps_b: np.ndarray,
               level: float = 0.95) -> dict[str, float]:
    """The paired difference ``r(A) - r(B)`` of two correlations on the same windows.

    Parameters
    ----------
    r_a, r_b : float
        The two point estimates.
    reps_a, reps_b : arrays (n_resamples,)
        Their replicates on the same :class:`TimeBlocks`.
    level : float
        Coverage of the percentile interval of the difference.

    Returns
    -------
    dict
        ``diff, diff_low, diff_high`` (NaN where undefined).
    """
    d = float(r_a - r_b) if np.isfinite(r_a) and np.isfinite(r_b) else np.nan
    lo, hi = _interval(np.asarray(reps_a) - np.asarray(reps_b), level) if len(reps_a) else (np.nan, np.nan)
    return {"diff": d, "diff_low": lo, "diff_high": hi}


def _kept(values, log):
    v = [np.asarray(x, float) for x in values]
    if any(x.shape != v[0].shape for x in v) or v[0].ndim != 1:
        shapes = " and ".join(str(x.shape) for x in v)
        raise InputError(f"the values must be 1-D of the same length; got {shapes}")
    ok = np.logical_and.reduce([_usable(x, log) for x in v])
    return (ok, *(np.log(x[ok]) if log else x[ok] for x in v))


def _times(times, ok):
    if times is None:
        raise InputError("a bootstrap over time needs the times of the pairs (times=...)")
    t = np.asarray(times, float)
    if t.shape != ok.shape:
        raise InputError(f"times must have one value per pair ({ok.shape[0]}); got shape {t.shape}")
    return t[ok]
