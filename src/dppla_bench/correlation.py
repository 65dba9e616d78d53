"""Correlations of target-based and instantaneous measures, with a block bootstrap."""

import zlib

import numpy as np
from scipy.stats import rankdata

from .errors import InputError

#: measures and whether they are correlated on logs (docs/design.md 3)
MEASURES = {"velocity": ("speed", True), "acceleration": ("acceleration", False), "curvature": ("curvature", True)}


def seed_for(base_seed, *keys):
    """A stable seed from a base seed and string keys (independent of PYTHONHASHSEED)."""
    h = zlib.crc32("|".join(str(k) for k in keys).encode())
    return (int(base_seed) * 1_000_003 + h) % (2**32)


def _pearson_rows(A, B):
    """Pearson r of each row pair of two (k, n) arrays."""
    A = A - A.mean(axis=1, keepdims=True)
    B = B - B.mean(axis=1, keepdims=True)
    den = np.sqrt((A * A).sum(axis=1) * (B * B).sum(axis=1))
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den > 0, (A * B).sum(axis=1) / den, np.nan)


def paired_values(x, y, log):
    """Keep the pairs usable for a correlation; on logs, values <= 0 or non-finite go.

    Returns ``(a, b, n_excluded)``.
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if x.shape != y.shape or x.ndim != 1:
        raise InputError(f"x and y must be 1-D of the same length; got {x.shape} and {y.shape}")
    ok = np.isfinite(x) & np.isfinite(y)
    if log:
        ok &= (x > 0) & (y > 0)
    a, b = x[ok], y[ok]
    if log:
        a, b = np.log(a), np.log(b)
    return a, b, int((~ok).sum())


def correlate(x, y, *, log, n_resamples=200, block=10, level=0.95, seed=0):
    """Pearson and Spearman correlation with a moving-block bootstrap interval.

    Parameters
    ----------
    x, y : 1-D arrays
        Paired values in time order (e.g. at the targets).
    log : bool
        Correlate ``log x`` with ``log y`` (non-positive values are left out).
    n_resamples : int
        Bootstrap resamples (0 for none).
    block : int
        Block length of the moving-block bootstrap (keeps serial dependence).
    level : float
        Coverage of the percentile interval.
    seed : int

    Returns
    -------
    dict
        ``pearson, spearman, ci_low, ci_high, n_used, n_excluded``.
    """
    a, b, n_excl = paired_values(x, y, log)
    n = len(a)
    out = {"pearson": np.nan, "spearman": np.nan, "ci_low": np.nan, "ci_high": np.nan,
           "n_used": n, "n_excluded": n_excl}
    if n < 3:
        return out
    out["pearson"] = float(_pearson_rows(a[None], b[None])[0])
    out["spearman"] = float(_pearson_rows(rankdata(a)[None], rankdata(b)[None])[0])
    if n_resamples and n >= 2 * block:
        rng = np.random.default_rng(seed)
        n_blocks = int(np.ceil(n / block))
        starts = rng.integers(0, n - block + 1, size=(n_resamples, n_blocks))
        idx = (starts[:, :, None] + np.arange(block)).reshape(n_resamples, -1)[:, :n]
        r = _pearson_rows(a[idx], b[idx])
        r = r[np.isfinite(r)]
        if len(r):
            q = (1 - level) / 2
            out["ci_low"], out["ci_high"] = (float(v) for v in np.quantile(r, [q, 1 - q]))
    return out
