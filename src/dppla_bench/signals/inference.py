"""Inference across units: pooled correlations and differences with t intervals,
one-sided tests, and the corrections for several endpoints (Holm, Benjamini-Hochberg).

A *unit* is one gesture or one synthetic family. Correlations are pooled on
Fisher's z (``atanh r``): the mean of the units' z and a Student t interval over
them, back-transformed; differences and other statistics are pooled as they are.
With a single unit there is no spread to estimate: the unit's own interval (its
bootstrap) is used instead.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy import stats

from ..errors import InputError

#: the corrections for several primary endpoints
CORRECTIONS = ("holm", "bh", "none")
#: |z| is capped so that r = +-1 (a perfect fit) stays finite on Fisher's scale
_Z_MAX = 6.0


def fisher_z(r: npt.ArrayLike) -> np.ndarray:
    """``atanh r``, with ``|r| = 1`` mapped to a large finite value.

    Parameters
    ----------
    r : array

    Returns
    -------
    numpy.ndarray
    """
    top = np.tanh(_Z_MAX)
    return np.arctanh(np.clip(np.asarray(r, float), -top, top))


@dataclass(frozen=True)
class Pooled:
    """A statistic pooled over units, with its interval and one-sided test.

    Attributes
    ----------
    value : float
        The pooled estimate (for correlations, back from the mean z).
    low, high : float
        The two-sided interval at the level asked.
    n_units : int
        Units that had a value.
    p : float
        One-sided p value of ``value <= threshold`` (small: the statistic is above it).
    """

    value: float
    low: float
    high: float
    n_units: int
    p: float


def pool(values: npt.ArrayLike, *, threshold: float, level: float = 0.95, correlation: bool = True,
         single: tuple[float, float] | None = None) -> Pooled:
    """Pool one statistic over units: mean, t interval and the test of ``<= threshold``.

    Parameters
    ----------
    values : array
        One value per unit (NaN: no value, left out).
    threshold : float
        The value the one-sided test is against (e.g. the paper's level less its
        tolerance).
    level : float
        Coverage of the two-sided interval; its lower bound is the one-sided bound
        at ``(1 + level) / 2``.
    correlation : bool
        Pool on Fisher's z (values are correlations).
    single : (low, high), optional
        A single unit's own interval, used when only one unit has a value; its
        p value is then read from where the threshold falls (0 when below the
        interval, 1 when above, 0.5 inside): a decision, not a probability.

    Returns
    -------
    Pooled

    Raises
    ------
    InputError
        If ``level`` is not in (0, 1).
    """
    if not 0 < level < 1:
        raise InputError(f"level must be in (0, 1); got {level!r}")
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    k = len(v)
    if k == 0:
        return Pooled(np.nan, np.nan, np.nan, 0, np.nan)
    fwd, back = (fisher_z, np.tanh) if correlation else ((lambda x: np.asarray(x, float)), (lambda x: x))
    z = fwd(v)
    mean = float(np.mean(z))
    if k == 1:
        lo, hi = single if single is not None else (np.nan, np.nan)
        p = np.nan if not np.isfinite(lo) else (0.0 if lo > threshold else 1.0 if hi < threshold else 0.5)
        return Pooled(float(back(mean)), float(lo), float(hi), 1, p)
    se = float(np.std(z, ddof=1) / np.sqrt(k))
    q = stats.t.ppf((1 + level) / 2, k - 1)
    z0 = float(fwd(threshold))
    if se == 0:
        p = 0.0 if mean > z0 else 1.0
    else:
        p = float(stats.t.sf((mean - z0) / se, k - 1))
    return Pooled(float(back(mean)), float(back(mean - q * se)), float(back(mean + q * se)), k, p)


def adjust(p: npt.ArrayLike, method: str = "holm") -> np.ndarray:
    """p values adjusted for several endpoints.

    Parameters
    ----------
    p : array
        One p value per endpoint (NaN: not tested, left out and kept NaN).
    method : {"holm", "bh", "none"}
        Holm's step-down (family-wise error), Benjamini-Hochberg (false discovery
        rate), or none.

    Returns
    -------
    numpy.ndarray
        Adjusted p values (capped at 1), in the order given.

    Raises
    ------
    InputError
        If the method is unknown.
    """
    if method not in CORRECTIONS:
        raise InputError(f"correction must be one of {CORRECTIONS}; got {method!r}")
    p = np.asarray(p, float)
    out = np.full(p.shape, np.nan)
    ok = np.flatnonzero(np.isfinite(p))
    m = len(ok)
    if m == 0 or method == "none":
        out[ok] = p[ok]
        return out
    order = ok[np.argsort(p[ok], kind="stable")]
    ranked = p[order]
    if method == "holm":
        adj = np.maximum.accumulate(ranked * (m - np.arange(m)))
    else:
        adj = np.minimum.accumulate((ranked * m / np.arange(1, m + 1))[::-1])[::-1]
    out[order] = np.minimum(adj, 1.0)
    return out


def corrected_levels(p: npt.ArrayLike, alpha: float, method: str = "holm", *,
                     one_sided: bool = False) -> np.ndarray:
    """The two-sided level of each endpoint's interval, consistent with the correction's decisions.

    Holm's step-down at family-wise ``a`` rejects the endpoint of rank ``j = 1..m``
    (by p value) when it and every endpoint before it have ``p(i) <= a / (m - i + 1)``.
    Two-sided p values are tested at ``a = alpha``; one-sided ones (``one_sided``) at
    ``a = alpha / 2``, each one-sided test being the lower bound of a two-sided
    interval. The endpoint of rank ``j`` gets the level ``1 - alpha / (m - j + 1)``
    (whose one-sided bound is at ``alpha / (2 (m - j + 1))``), and the endpoints from
    the first one not rejected on share that one's level, so that an interval
    excludes the null exactly when the correction rejects it (a t test and its t
    interval are dual). Benjamini-Hochberg gives the false-coverage adjusted level
    ``1 - R alpha / m`` (``R`` rejections at ``alpha``, or at ``alpha / 2`` for
    one-sided p values; at least 1); no correction gives ``1 - alpha``.

    Parameters
    ----------
    p : array
        Each endpoint's p value (two-sided, or one-sided with ``one_sided``); NaN:
        not tested, given ``1 - alpha / m``.
    alpha : float
        The family-wise (or false-discovery) level of the two-sided intervals.
    method : {"holm", "bh", "none"}
    one_sided : bool
        The p values are one-sided: compared with ``alpha / 2`` and its steps.

    Returns
    -------
    numpy.ndarray
        One level per endpoint.
    """
    if method not in CORRECTIONS:
        raise InputError(f"correction must be one of {CORRECTIONS}; got {method!r}")
    p = np.asarray(p, float)
    m = max(int(np.isfinite(p).sum()), 1)
    out = np.full(p.shape, 1 - alpha / m if method == "holm" else 1 - alpha)
    ok = np.flatnonzero(np.isfinite(p))
    if method == "none" or not len(ok):
        return out
    test = alpha / 2 if one_sided else alpha
    if method == "bh":
        r = int((adjust(p, "bh")[ok] <= test).sum())
        out[ok] = 1 - max(r, 1) * alpha / m
        return out
    order = ok[np.argsort(p[ok], kind="stable")]
    stopped = None
    for j, k in enumerate(order):
        level = 1 - alpha / (m - j)
        if stopped is None and p[k] > test / (m - j):
            stopped = level
        out[k] = level if stopped is None else stopped
    return out
