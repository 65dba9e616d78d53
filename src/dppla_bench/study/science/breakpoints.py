"""Where a correlation breaks as the compression rate grows (e.g. acceleration).

Per gesture and method: the first rate where ``r`` drops below a threshold, the
largest one-step drop and where it happens, and both rates also as the mean time
between targets over the gesture's mean stroke duration, so that recordings at
different sampling rates and tempi compare.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt
import pandas as pd

from ...errors import InputError

if TYPE_CHECKING:
    from ...data.gestures.base import Gesture

BREAKPOINT_COLUMNS = [
    "gesture", "method", "reference", "measure", "threshold", "n_rates", "r_first", "rate_below", "r_below",
    "drop", "drop_from", "drop_to", "drop_low", "drop_high", "gap_s_below", "gap_s_drop", "stroke_s",
    "gap_over_stroke_below", "gap_over_stroke_drop",
]


def stroke_duration(n_samples: int, fs: float, boundaries: npt.ArrayLike | None) -> float:
    """Mean duration (s) of the phases that known boundaries cut a gesture into.

    Parameters
    ----------
    n_samples : int
    fs : float
        Sampling rate in Hz.
    boundaries : int array or None
        Phase boundaries (sample indices); for a recording, those of
        :func:`dppla_bench.signals.segmentation.velocity_boundaries` can stand in.

    Returns
    -------
    float
        ``n_samples / fs / (len(boundaries) + 1)``; NaN when no boundary is known.
    """
    if boundaries is None or len(boundaries) == 0:
        return np.nan
    return float(n_samples) / float(fs) / (len(boundaries) + 1)


def gesture_info(gesture_id: str, gesture: Gesture, boundaries: npt.ArrayLike | None = None
                 ) -> dict[str, Any]:
    """A row of the ``gestures`` table of :func:`breakpoints`.

    Parameters
    ----------
    gesture_id : str
    gesture : Gesture
    boundaries : int array or None
        Used when the gesture has no known boundaries (e.g.
        :func:`dppla_bench.signals.segmentation.velocity_boundaries` of a recording).

    Returns
    -------
    dict
        ``gesture, n_samples, fs, stroke_s`` (:func:`stroke_duration`, NaN when unknown).
    """
    b = gesture.boundaries if gesture.boundaries is not None else boundaries
    return {"gesture": gesture_id, "n_samples": gesture.n_samples, "fs": float(gesture.fs),
            "stroke_s": stroke_duration(gesture.n_samples, gesture.fs, b)}


def mean_target_gap(n_samples: npt.ArrayLike, n_targets: npt.ArrayLike, fs: float) -> np.ndarray:
    """Mean time between consecutive targets (s).

    Parameters
    ----------
    n_samples, n_targets : int or int array
    fs : float
        Sampling rate in Hz.

    Returns
    -------
    float array
        ``(n_samples - 1) / (n_targets - 1) / fs``.
    """
    return (np.asarray(n_samples, float) - 1) / (np.asarray(n_targets, float) - 1) / float(fs)


def _series_break(s, threshold):
    """Breakpoint figures of one rate series (sorted by rate, finite r)."""
    r = s["pearson"].to_numpy()
    rates = s["rate"].to_numpy()
    below = np.flatnonzero(r < threshold)
    out = {"n_rates": len(r), "r_first": r[0], "rate_below": np.nan, "r_below": np.nan, "drop": np.nan,
           "drop_from": np.nan, "drop_to": np.nan, "drop_low": np.nan, "drop_high": np.nan,
           "k_below": None, "k_drop": None}
    if len(below):
        k = int(below[0])
        out.update(rate_below=rates[k], r_below=r[k], k_below=k)
    if len(r) >= 2:
        d = r[:-1] - r[1:]
        k = int(np.argmax(d))
        lo, hi = s["ci_low"].to_numpy(), s["ci_high"].to_numpy()
        out.update(drop=d[k], drop_from=rates[k], drop_to=rates[k + 1], k_drop=k + 1,
                   drop_low=lo[k] - hi[k + 1], drop_high=hi[k] - lo[k + 1])
    return out


def breakpoints(corr: pd.DataFrame, gestures: pd.DataFrame | None = None, *, measure: str = "acceleration",
                reference: str = "estimated", threshold: float = 0.8) -> pd.DataFrame:
    """Breakpoints of a correlation vs compression rate, per gesture and method.

    Parameters
    ----------
    corr : pandas.DataFrame
        A correlation table (columns of ``results/tables/correlations.csv``).
    gestures : pandas.DataFrame or None
        One row per gesture: ``gesture, n_samples, fs, stroke_s`` (``stroke_s`` from
        :func:`stroke_duration`, NaN where unknown). Without it the time columns are NaN.
    measure, reference : str
        Which rows to use.
    threshold : float
        ``rate_below`` is the first rate whose Pearson r is below it.

    Returns
    -------
    pandas.DataFrame
        :data:`BREAKPOINT_COLUMNS` (plus ``family`` and ``seed`` when ``corr`` has them):
        ``drop`` is the largest one-step fall of r (from ``drop_from`` to ``drop_to``),
        ``[drop_low, drop_high]`` its range from the two bootstrap intervals
        (conservative), ``gap_s_*`` the mean time between targets at ``rate_below`` and
        at ``drop_to``, and ``gap_over_stroke_*`` those over ``stroke_s``. Rates whose r
        is NaN are left out (``n_rates`` counts the others).

    Raises
    ------
    InputError
        If ``corr`` lacks a needed column.
    """
    need = {"gesture", "method", "rate", "n_targets", "measure", "reference", "pearson", "ci_low", "ci_high"}
    missing = need - set(corr.columns)
    if missing:
        raise InputError(f"corr lacks the column(s) {sorted(missing)}")
    d = corr[(corr["measure"] == measure) & (corr["reference"] == reference) & np.isfinite(corr["pearson"])]
    info = {} if gestures is None else gestures.set_index("gesture").to_dict("index")
    extra = [c for c in ("family", "seed") if c in corr.columns]
    rows = []
    for (gid, method), s in d.groupby(["gesture", "method"], sort=False):
        s = s.sort_values("rate")
        b = _series_break(s, threshold)
        g = info.get(gid, {})
        n, fs, stroke = (float(g.get(c, np.nan)) for c in ("n_samples", "fs", "stroke_s"))
        gaps = {}
        for key in ("below", "drop"):
            k = b.pop(f"k_{key}")
            known = k is not None and np.isfinite(n) and np.isfinite(fs)
            gap = float(mean_target_gap(n, s["n_targets"].iloc[k], fs)) if known else np.nan
            gaps[f"gap_s_{key}"] = gap
            gaps[f"gap_over_stroke_{key}"] = gap / stroke if stroke > 0 else np.nan
        rows.append({"gesture": gid, "method": method, "reference": reference, "measure": measure,
                     "threshold": float(threshold), **b, **gaps, "stroke_s": stroke,
                     **{c: s[c].iloc[0] for c in extra}})
    return pd.DataFrame(rows, columns=BREAKPOINT_COLUMNS + extra)
