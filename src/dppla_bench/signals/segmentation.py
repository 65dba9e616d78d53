"""Segmentation from the product of velocity and curvature (the paper's section 5.1).

``P = v * kappa`` (the angular speed of the tangent) and its target-based
approximation ``P_Tg = V_Tg * K_Tg`` are coded on 7 equal-frequency levels
(the paper's table 1); phase boundaries are the peaks of the top level.

What ``V_Tg K_Tg`` measures
---------------------------
With the ``"mean"`` inverse distance, at a target ``i`` with neighbours ``i - 1``
and ``i + 1`` (times ``t``, positions ``X``)::

    V_Tg K_Tg = |X_{i+1} - X_{i-1}| / (t_{i+1} - t_{i-1}) * 2 / (D_{i-1} + D_i)
              = (2 / dt) * (chord / arc)

with ``dt = t_{i+1} - t_{i-1}`` the time of the target's two gaps, ``chord`` the
distance between its neighbours and ``arc = D_{i-1} + D_i`` the length of the
polyline through it (:func:`key_density` and :func:`straightness`). The ratio
``chord / arc`` is at most 1 and *falls* as the path turns at the target, so the
product is the density of targets in time (``2 / dt``) times a straightness: it
rises with turning only when the keys crowd where the path turns. For evenly
spaced keys (``dt`` constant) it ranks *against* ``v kappa``. The target-only
proxy of the tangent's angular speed is the turning angle over the mean gap,
:func:`turning_rate`.

Fair comparison
---------------
At rest the instantaneous ``v kappa`` is noise (the curvature of a jittering
point is large), so the primary reading compares the codings at the *moving*
samples only (:func:`moving`: speed above a stated fraction of the gesture's
95th-percentile speed). :func:`codings` computes the septiles of both products
at exactly the samples compared; the figure codes through the same function.
Intervals of the weighted kappa come from the block bootstrap over time of the
correlations (:class:`~dppla_bench.signals.correlation.TimeBlocks`).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from scipy.signal import find_peaks
from scipy.stats import spearmanr

from ..errors import InputError
from .correlation import TimeBlocks

#: the paper's table 1: colour, code, meaning, from the lowest level to the highest
LEVELS = [
    ("black", "---", "lowest values"),
    ("blue", "--", "very low values"),
    ("cyan", "-", "low values"),
    ("green", "0", "average values"),
    ("yellow", "+", "high values"),
    ("magenta", "++", "very high values"),
    ("red", "+++", "highest values"),
]


def quantize(values: npt.ArrayLike, n_levels: int = 7) -> np.ndarray:
    """Equal-frequency levels ``0..n_levels-1`` of the finite values (-1 elsewhere).

    Level edges are the quantiles ``k / n_levels``; ties go to the lower level.

    Parameters
    ----------
    values : 1-D array
    n_levels : int
        At least 2.

    Returns
    -------
    int array
        The level of each value.

    Raises
    ------
    InputError
        If ``n_levels < 2``.
    """
    v = np.asarray(values, float)
    if n_levels < 2:
        raise InputError(f"n_levels must be >= 2; got {n_levels}")
    out = np.full(v.shape, -1, np.int64)
    ok = np.isfinite(v)
    if not ok.any():
        return out
    edges = np.quantile(v[ok], np.arange(1, n_levels) / n_levels)
    out[ok] = np.searchsorted(edges, v[ok], side="left")
    return out


def weighted_kappa(a: npt.ArrayLike, b: npt.ArrayLike, n_levels: int = 7) -> float:
    """Linearly weighted Cohen's kappa of two codings (pairs with a -1 left out).

    Parameters
    ----------
    a, b : int arrays of the same length
        Levels ``0..n_levels-1`` (as :func:`quantize` gives), -1 for none.
    n_levels : int

    Returns
    -------
    float
    """
    a = np.asarray(a, np.int64)
    b = np.asarray(b, np.int64)
    ok = (a >= 0) & (b >= 0)
    a, b = a[ok], b[ok]
    if len(a) == 0:
        return np.nan
    O = np.zeros((n_levels, n_levels))
    np.add.at(O, (a, b), 1.0)
    return float(_weighted_kappa_tables(O, n_levels))


def _weighted_kappa_tables(O: np.ndarray, n_levels: int) -> np.ndarray:
    """Linearly weighted kappa of each count table of ``O`` (..., n_levels, n_levels)."""
    tot = O.sum(axis=(-2, -1))
    with np.errstate(invalid="ignore", divide="ignore"):
        P = O / tot[..., None, None]
        E = P.sum(axis=-1)[..., :, None] * P.sum(axis=-2)[..., None, :]
        idx = np.arange(n_levels)
        W = np.abs(idx[:, None] - idx[None, :]) / (n_levels - 1)
        den = (W * E).sum(axis=(-2, -1))
        k = 1.0 - (W * P).sum(axis=(-2, -1)) / den
    return np.where((tot > 0) & (den > 0), k, np.nan)


def moving(speed: npt.ArrayLike, fraction: float) -> np.ndarray:
    """The samples in motion: speed above ``fraction`` times the 95th-percentile speed.

    The speed scale is the one of the velocity baseline (:func:`velocity_boundaries`).

    Parameters
    ----------
    speed : array (n_samples,)
    fraction : float
        At least 0; 0 keeps every sample of finite positive speed.

    Returns
    -------
    bool array (n_samples,)

    Raises
    ------
    InputError
        If ``fraction`` is negative.
    """
    v = np.asarray(speed, float)
    if not fraction >= 0:
        raise InputError(f"the speed gate must be >= 0; got {fraction}")
    ok = np.isfinite(v)
    if not ok.any():
        return np.zeros(v.shape, bool)
    ref = np.quantile(v[ok], 0.95)
    with np.errstate(invalid="ignore"):
        return ok & (v > fraction * ref) & (v > 0)


def key_density(targets: npt.ArrayLike, fs: float) -> np.ndarray:
    """``2 / (t_{i+1} - t_{i-1})`` at each target (NaN at the two ends): the factor of
    ``V_Tg K_Tg`` that is the density of targets in time.

    Parameters
    ----------
    targets : int array
        Sorted target sample indices.
    fs : float
        Sampling rate in Hz.

    Returns
    -------
    numpy.ndarray (n_targets,)
    """
    t = np.asarray(targets, float) / float(fs)
    out = np.full(len(t), np.nan)
    if len(t) >= 3:
        out[1:-1] = 2.0 / (t[2:] - t[:-2])
    return out


def straightness(X: npt.ArrayLike, targets: npt.ArrayLike) -> np.ndarray:
    """``chord / arc`` at each target: ``|X_{i+1} - X_{i-1}| / (D_{i-1} + D_i)``.

    1 where the path is straight through the target, 0 where it turns back; NaN at
    the ends and where both gaps are 0.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    targets : int array

    Returns
    -------
    numpy.ndarray (n_targets,)
    """
    P = np.asarray(X, float)[np.asarray(targets, np.int64)]
    out = np.full(len(P), np.nan)
    if len(P) >= 3:
        D = np.linalg.norm(np.diff(P, axis=0), axis=1)
        arc = D[:-1] + D[1:]
        with np.errstate(invalid="ignore", divide="ignore"):
            out[1:-1] = np.where(arc > 0, np.linalg.norm(P[2:] - P[:-2], axis=1) / arc, np.nan)
    return out


def turning_rate(X: npt.ArrayLike, targets: npt.ArrayLike, fs: float) -> np.ndarray:
    """The turning angle at each target over its mean gap, a target-only proxy of
    ``v kappa`` (the angular speed of the tangent, rad/s).

    ``theta_i / ((t_{i+1} - t_{i-1}) / 2)`` with ``theta_i`` the angle between the
    gaps ``X_i - X_{i-1}`` and ``X_{i+1} - X_i``; NaN at the ends and where a gap is 0.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    targets : int array
        Sorted target sample indices.
    fs : float
        Sampling rate in Hz.

    Returns
    -------
    numpy.ndarray (n_targets,)
    """
    tg = np.asarray(targets, np.int64)
    P = np.asarray(X, float)[tg]
    out = np.full(len(P), np.nan)
    if len(P) >= 3:
        G = np.diff(P, axis=0)
        u, w = G[:-1], G[1:]
        nu, nw = np.linalg.norm(u, axis=1), np.linalg.norm(w, axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            c = np.einsum("ij,ij->i", u, w) / (nu * nw)
            theta = np.arccos(np.clip(c, -1.0, 1.0))
            out[1:-1] = np.where((nu > 0) & (nw > 0), theta, np.nan) * key_density(tg, fs)[1:-1]
    return out


def codings(p_inst: npt.ArrayLike, p_target: npt.ArrayLike, keep: npt.ArrayLike | None = None,
            n_levels: int = 7) -> tuple[np.ndarray, np.ndarray]:
    """The two codings compared: each product's equal-frequency levels over the same samples.

    The samples coded are those where ``keep`` holds and both products are finite;
    each product's level edges are its quantiles over exactly those samples
    (:func:`quantize`). Every other sample gets -1. The statistic
    (:func:`agreement`) and the segmentation figure both code through this.

    Parameters
    ----------
    p_inst, p_target : 1-D arrays of the same length
        The two products at the same positions.
    keep : bool array, optional
        The samples compared (all when None), e.g. :func:`moving` at the positions.
    n_levels : int

    Returns
    -------
    (codes_inst, codes_target) : int arrays

    Raises
    ------
    InputError
        If the lengths differ.
    """
    a = np.asarray(p_inst, float)
    b = np.asarray(p_target, float)
    if a.shape != b.shape or (keep is not None and np.shape(keep) != a.shape):
        raise InputError(f"the products and the mask differ in length: {a.shape}, {b.shape}, "
                         f"{None if keep is None else np.shape(keep)}")
    ok = np.isfinite(a) & np.isfinite(b)
    if keep is not None:
        ok &= np.asarray(keep, bool)
    ca = np.full(a.shape, -1, np.int64)
    cb = np.full(b.shape, -1, np.int64)
    if ok.any():
        ca[ok] = quantize(a[ok], n_levels)
        cb[ok] = quantize(b[ok], n_levels)
    return ca, cb


def kappa_replicates(codes_a: npt.ArrayLike, codes_b: npt.ArrayLike, times: npt.ArrayLike, blocks: TimeBlocks,
                     n_levels: int = 7) -> np.ndarray:
    """Weighted kappa of each block-bootstrap replicate of two fixed codings.

    A replicate's table counts the coded pairs whose time falls in its windows (a
    pair in several windows once per window), from prefix sums as the correlations'
    bootstrap does; the codes (the septiles of the whole) stay fixed, the margins are
    the replicate's.

    Parameters
    ----------
    codes_a, codes_b : int arrays
        As :func:`codings` gives (-1: not compared).
    times : array
        Sorted time (s) of each pair.
    blocks : TimeBlocks
    n_levels : int

    Returns
    -------
    numpy.ndarray (n_resamples,)
    """
    a = np.asarray(codes_a, np.int64)
    b = np.asarray(codes_b, np.int64)
    t = np.asarray(times, float)
    ok = (a >= 0) & (b >= 0)
    a, b, m = a[ok], b[ok], int(ok.sum())
    idx = np.arange(n_levels)
    # what a linearly weighted kappa needs: the count, the summed disagreement weight, the margins
    cols = np.zeros((m, 2 + 2 * n_levels))
    cols[:, 0] = 1.0
    cols[:, 1] = np.abs(a - b) / (n_levels - 1)
    cols[np.arange(m), 2 + a] = 1.0
    cols[np.arange(m), 2 + n_levels + b] = 1.0
    S = blocks.sums(t[ok], cols)
    n, dis, rows, colm = S[:, 0], S[:, 1], S[:, 2: 2 + n_levels], S[:, 2 + n_levels:]
    W = np.abs(idx[:, None] - idx[None, :]) / (n_levels - 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        expected = np.einsum("bi,ij,bj->b", rows, W, colm) / n
        k = 1.0 - dis / expected
    return np.where((n > 0) & (expected > 0), k, np.nan)


def _interval(reps: np.ndarray, level: float) -> tuple[float, float]:
    """Percentile interval of the finite replicates (NaN when fewer than half are)."""
    r = reps[np.isfinite(reps)]
    if not len(r) or len(r) < 0.5 * len(reps):
        return np.nan, np.nan
    q = (1.0 - level) / 2.0
    lo, hi = np.quantile(r, [q, 1.0 - q])
    return float(lo), float(hi)


def agreement(p_inst: npt.ArrayLike, p_target: npt.ArrayLike, n_levels: int = 7, *,
              keep: npt.ArrayLike | None = None, times: npt.ArrayLike | None = None,
              blocks: TimeBlocks | None = None, level: float = 0.95) -> dict[str, float]:
    """Agreement of the codings of two products at the same positions.

    Parameters
    ----------
    p_inst, p_target : 1-D arrays of the same length
        The two products (e.g. instantaneous and target-based), coded by :func:`codings`.
    n_levels : int
    keep : bool array, optional
        The samples compared (all when None).
    times : array, optional
        Sorted time (s) of each position; needed with ``blocks``.
    blocks : TimeBlocks, optional
        The bootstrap's windows; without them the interval is NaN.
    level : float
        Coverage of the kappa interval.

    Returns
    -------
    dict
        ``share_same, kappa_w, spearman, n_used, kappa_low, kappa_high``.

    Raises
    ------
    InputError
        If ``blocks`` comes without ``times`` of the right length.
    """
    p_inst = np.asarray(p_inst, float)
    p_target = np.asarray(p_target, float)
    ci, ct = codings(p_inst, p_target, keep, n_levels)
    ok = ci >= 0
    n = int(ok.sum())
    out = {"share_same": np.nan, "kappa_w": np.nan, "spearman": np.nan, "n_used": n,
           "kappa_low": np.nan, "kappa_high": np.nan}
    if n < 3:
        return out
    out.update(share_same=float(np.mean(ci[ok] == ct[ok])), kappa_w=weighted_kappa(ci, ct, n_levels),
               spearman=float(spearmanr(p_inst[ok], p_target[ok]).statistic))
    if blocks is not None:
        if times is None or np.shape(times) != p_inst.shape:
            raise InputError("the kappa's bootstrap needs the time of every position")
        lo, hi = _interval(kappa_replicates(ci, ct, times, blocks, n_levels), level)
        out.update(kappa_low=lo, kappa_high=hi)
    return out


def product_boundaries(positions: npt.ArrayLike, product: npt.ArrayLike, fs: float, *, min_duration_s: float = 0.2,
                       n_levels: int = 7, top: int = 1) -> np.ndarray:
    """Phase boundaries: peaks of the coded product in its top ``top`` level(s).

    Peaks closer than ``min_duration_s`` are merged (the highest kept).

    Parameters
    ----------
    positions : int array
        Sample indices of ``product`` (the targets, or all samples).
    product : array
        The product at ``positions``.
    fs : float
        Sampling rate in Hz.
    min_duration_s, n_levels, top
        Shortest phase (s), number of levels, levels counted as the top.

    Returns
    -------
    int array
        Boundary sample indices, sorted.
    """
    positions = np.asarray(positions, np.int64)
    p = np.asarray(product, float)
    codes = quantize(p, n_levels)
    ok = np.isfinite(p)
    q = np.where(ok, p, -np.inf)
    peaks, _ = find_peaks(np.where(ok, p, np.nanmin(p[ok]) if ok.any() else 0.0))
    peaks = peaks[codes[peaks] >= n_levels - top]
    return _merge(positions[peaks], q[peaks], min_duration_s * fs)


def _merge(pos, score, min_gap):
    """Keep the highest-scoring of any events closer than ``min_gap`` samples."""
    order = np.argsort(-score, kind="stable")
    kept = []
    for k in order:
        if all(abs(pos[k] - pos[j]) >= min_gap for j in kept):
            kept.append(k)
    return np.sort(pos[kept]).astype(np.int64)


def velocity_boundaries(speed: npt.ArrayLike, dX: np.ndarray, fs: float, *, threshold: float = 0.1,
                        angle_deg: float = 45.0, min_duration_s: float = 0.2, window_s: float = 0.1) -> np.ndarray:
    """Classical baseline: movement onsets and ends (speed crossing ``threshold``
    times its 95th percentile) and speed minima inside movements where the direction
    turns by more than ``angle_deg`` (Kita et al.: a change of direction with a
    velocity discontinuity).

    Parameters
    ----------
    speed : array (n_samples,)
    dX : array (n_samples, n_dims)
        The velocity.
    fs : float
        Sampling rate in Hz.
    threshold, angle_deg, min_duration_s, window_s
        As above; the shortest phase and the window of the direction change, s.

    Returns
    -------
    int array
        Boundary sample indices, sorted.
    """
    speed = np.asarray(speed, float)
    ref = np.nanquantile(speed, 0.95)
    moving = speed > threshold * ref
    cross = np.flatnonzero(np.diff(moving.astype(np.int8)) != 0) + 1
    minima, _ = find_peaks(-speed, prominence=0.1 * ref)
    w = max(1, int(round(window_s * fs)))
    turns = []
    for m in minima:
        if not moving[m] or m - w < 0 or m + w >= len(speed):
            continue
        u, v = dX[m - w], dX[m + w]
        c = u @ v / max(np.linalg.norm(u) * np.linalg.norm(v), 1e-300)
        if np.degrees(np.arccos(np.clip(c, -1, 1))) > angle_deg:
            turns.append(m)
    events = np.concatenate([cross, np.asarray(turns, np.int64)])
    score = np.concatenate([np.full(len(cross), 2.0), np.ones(len(turns))])
    return _merge(events, score, min_duration_s * fs)


def boundary_scores(detected: npt.ArrayLike, truth: npt.ArrayLike, fs: float,
                    tolerance_s: float = 0.1) -> dict[str, float]:
    """Precision, recall and F1 of detected boundaries within a tolerance
    (one-to-one matching, nearest first).

    Parameters
    ----------
    detected, truth : int arrays
        Boundary sample indices.
    fs : float
        Sampling rate in Hz.
    tolerance_s : float

    Returns
    -------
    dict
        ``precision, recall, f1, n_detected, n_true``.
    """
    detected = np.sort(np.asarray(detected, np.int64))
    truth = np.sort(np.asarray(truth, np.int64))
    tol = tolerance_s * fs
    pairs = sorted(
        (abs(int(d) - int(t)), i, j) for i, d in enumerate(detected) for j, t in enumerate(truth)
        if abs(int(d) - int(t)) <= tol
    )
    used_d, used_t = set(), set()
    for _, i, j in pairs:
        if i not in used_d and j not in used_t:
            used_d.add(i)
            used_t.add(j)
    tp = len(used_d)
    precision = tp / len(detected) if len(detected) else 0.0
    recall = tp / len(truth) if len(truth) else np.nan
    f1 = 2 * precision * recall / (precision + recall) if precision + recall > 0 else 0.0
    return {"precision": precision, "recall": recall, "f1": f1, "n_detected": len(detected), "n_true": len(truth)}
