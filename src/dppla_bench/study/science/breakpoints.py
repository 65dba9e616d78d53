"""Where a correlation breaks as the compression rate grows (e.g. acceleration).

Per gesture and method: the first rate where ``r`` drops below a threshold, the
largest one-step drop and where it happens, and both rates also as the mean time
between targets over the gesture's mean stroke duration, so that recordings at
different sampling rates and tempi compare. :func:`plateau_break` reads a
breakpoint relative to the curve's own plateau (censored when the curve never
falls), and :func:`stroke_gaps` puts each unit's velocity correlation against the
gap between targets in strokes.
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
        out.update(drop=d[k], drop_from=rates[k], drop_to=rates[k + 1], k_drop=k + 1)
    return out


def breakpoints(corr: pd.DataFrame, gestures: pd.DataFrame | None = None, *, measure: str = "acceleration",
                reference: str = "estimated", threshold: float = 0.8,
                drops: pd.DataFrame | None = None) -> pd.DataFrame:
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
    drops : pandas.DataFrame or None
        The paired drops of the same gestures
        (:data:`dppla_bench.study.science.correlations.DROP_COLUMNS`, the analysis'
        ``drops`` table): the interval of the largest drop is read from its paired
        bootstrap replicates there. Without it (or without its row), NaN.

    Returns
    -------
    pandas.DataFrame
        :data:`BREAKPOINT_COLUMNS` (plus ``family`` and ``seed`` when ``corr`` has them):
        ``drop`` is the largest one-step fall of r (from ``drop_from`` to ``drop_to``),
        ``[drop_low, drop_high]`` its percentile interval from the paired replicates of
        ``drops`` (the same bootstrap windows at both rates), ``gap_s_*`` the mean time
        between targets at ``rate_below`` and at ``drop_to``, and ``gap_over_stroke_*``
        those over ``stroke_s``. Rates whose r is NaN are left out (``n_rates`` counts
        the others).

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
    paired = {}
    if drops is not None:
        dd = drops[(drops["measure"] == measure) & (drops["reference"] == reference)]
        paired = {(g, m, round(float(a), 2), round(float(b), 2)): (lo, hi) for g, m, a, b, lo, hi in
                  dd[["gesture", "method", "rate_from", "rate_to", "drop_low", "drop_high"]].itertuples(index=False)}
    extra = [c for c in ("family", "seed") if c in corr.columns]
    rows = []
    for (gid, method), s in d.groupby(["gesture", "method"], sort=False):
        s = s.sort_values("rate")
        b = _series_break(s, threshold)
        if np.isfinite(b["drop"]):
            key = (gid, method, round(float(b["drop_from"]), 2), round(float(b["drop_to"]), 2))
            b["drop_low"], b["drop_high"] = paired.get(key, (np.nan, np.nan))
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


def plateau_break(rates: npt.ArrayLike, r: npt.ArrayLike, *, delta: float, plateau_rates: int = 3,
                  sustained: bool = False) -> dict[str, Any]:
    """The first rate where ``r`` falls more than ``delta`` below its plateau.

    The plateau is the median ``r`` over the first ``plateau_rates`` rates (an absolute
    threshold would put a curve whose plateau already sits near it at its first
    wobble). With ``sustained``, the fall is the first rate from which ``r`` stays
    below that level at every later rate (a dip that recovers is not a fall). A curve
    that never falls is *censored*: its breakpoint lies beyond the last rate
    measured, and only that is known.

    Parameters
    ----------
    rates, r : float array
        The rates and the correlation at each (any order; NaN r left out).
    delta : float
        How far below the plateau counts as fallen (> 0).
    plateau_rates : int
        How many of the first rates make the plateau (>= 1).
    sustained : bool
        Read the fall as the start of the last run of rates below the level that
        reaches the last rate.

    Returns
    -------
    dict
        ``plateau``, ``k`` (index of the breakpoint in the sorted finite series, None
        when censored), ``rate_below``, ``r_below`` (NaN when censored),
        ``censored``, ``last_rate`` (the last rate with a finite r) and ``n_rates``.

    Raises
    ------
    InputError
        If ``delta`` is not positive or ``plateau_rates`` is below 1.
    """
    if not delta > 0:
        raise InputError(f"delta must be > 0; got {delta!r}")
    if int(plateau_rates) < 1:
        raise InputError(f"plateau_rates must be >= 1; got {plateau_rates!r}")
    rates, r = np.asarray(rates, float), np.asarray(r, float)
    ok = np.isfinite(r) & np.isfinite(rates)
    order = np.argsort(rates[ok], kind="stable")
    rates, r = rates[ok][order], r[ok][order]
    out: dict[str, Any] = {"plateau": np.nan, "k": None, "rate_below": np.nan, "r_below": np.nan,
                           "censored": True, "last_rate": float(rates[-1]) if len(rates) else np.nan,
                           "n_rates": int(len(r))}
    if not len(r):
        return out
    plateau = float(np.median(r[: int(plateau_rates)]))
    low = r < plateau - float(delta)
    if sustained:
        above = np.flatnonzero(~low)
        start = int(above[-1]) + 1 if len(above) else 0
        below = np.arange(start, len(r))
    else:
        below = np.flatnonzero(low)
    out["plateau"] = plateau
    if len(below):
        k = int(below[0])
        out.update(k=k, rate_below=float(rates[k]), r_below=float(r[k]), censored=False)
    return out


#: columns of :func:`stroke_gaps` (one row per unit and rate)
STROKE_GAP_COLUMNS = [
    "unit", "name", "source", "scope", "n_gestures", "stroke_s", "rate", "gap_s", "gap_over_stroke",
    "pearson", "threshold", "below", "rate_fails", "gap_over_stroke_fails",
]


def _fisher_mean(r: pd.Series) -> float:
    v = r.to_numpy(float)
    v = v[np.isfinite(v)]
    if not len(v):
        return np.nan
    return float(np.tanh(np.mean(np.arctanh(np.clip(v, -1 + 1e-12, 1 - 1e-12)))))


def stroke_gaps(corr: pd.DataFrame, gestures: pd.DataFrame, *, method: str, threshold: float,
                reference: str = "estimated", measure: str = "velocity", min_pairs: int = 0,
                scope: Any = None) -> pd.DataFrame:
    """Each unit's correlation against the mean gap between targets in strokes.

    A unit is a synthetic family (its seeds together) or a recording: its stroke
    duration is the median over its gestures of ``stroke_s``
    (:func:`stroke_duration`); at each rate, its gap is the median over its gestures
    of the mean time between targets (:func:`mean_target_gap`) and its r the mean of
    its gestures' Pearson r on Fisher's z (the units' value of the verdicts). The
    unit *fails* at the first rate whose r is below ``threshold``.

    Parameters
    ----------
    corr : pandas.DataFrame
        ``results/tables/correlations.csv`` (``gesture, method, rate, n_targets,
        measure, reference, pearson``; ``n_used`` when ``min_pairs`` is used).
    gestures : pandas.DataFrame
        ``results/tables/gestures.csv`` (``gesture, n_samples, fs, stroke_s``;
        ``family``, ``name`` and ``source`` when known).
    method : str
        The method whose targets are read (the exact one in the study).
    threshold : float
        The claim's threshold (the velocity claim's level less its tolerance).
    reference, measure : str
        Which correlation rows.
    min_pairs : int
        An r of fewer pairs (``n_used``) is left out, as the verdicts do.
    scope : callable or None
        ``scope(name, source) -> str`` (e.g. :meth:`dppla_bench.study.claims.Plan.scope`);
        without it the ``scope`` column is empty.

    Returns
    -------
    pandas.DataFrame
        :data:`STROKE_GAP_COLUMNS`: ``below`` says whether r is below the threshold at
        that rate; ``rate_fails`` and ``gap_over_stroke_fails`` (the unit's, repeated
        on its rows) are NaN when the unit never fails.

    Raises
    ------
    InputError
        If a table lacks a needed column.
    """
    need = {"gesture", "method", "rate", "n_targets", "measure", "reference", "pearson"}
    if min_pairs:
        need.add("n_used")
    missing = need - set(corr.columns)
    if missing:
        raise InputError(f"corr lacks the column(s) {sorted(missing)}")
    missing = {"gesture", "n_samples", "fs", "stroke_s"} - set(gestures.columns)
    if missing:
        raise InputError(f"gestures lacks the column(s) {sorted(missing)}")
    info = gestures.drop_duplicates("gesture").set_index("gesture")
    d = corr[(corr["method"] == method) & (corr["measure"] == measure) & (corr["reference"] == reference)]
    d = d[d["gesture"].isin(info.index)].copy()
    if min_pairs:
        d["pearson"] = d["pearson"].where(d["n_used"] >= min_pairs)
    g = info.reindex(d["gesture"].to_numpy())
    ids = d["gesture"].to_numpy(object)

    def column(name, default):
        v = g[name].to_numpy(object) if name in g else np.full(len(g), None, object)
        return np.where(pd.isna(v), default, v)

    d["unit"] = column("family", ids)
    stem = pd.Series(d["unit"].astype(str).to_numpy()).str.replace(r"-[0-9.]+mm$", "", regex=True).to_numpy()
    d["name"] = column("name", stem)
    d["source"] = column("source", "recorded")
    d["stroke_s"] = g["stroke_s"].to_numpy(float)
    d["gap_s"] = mean_target_gap(g["n_samples"].to_numpy(float), d["n_targets"].to_numpy(float), 1.0) \
        / g["fs"].to_numpy(float)
    d["gap_over_stroke"] = np.where(d["stroke_s"] > 0, d["gap_s"] / d["stroke_s"].where(d["stroke_s"] > 0), np.nan)
    rows = []
    for unit, u in d.groupby("unit", sort=False):
        first = u.iloc[0]
        base = {"unit": unit, "name": first["name"], "source": first["source"],
                "scope": scope(first["name"], first["source"]) if scope is not None else None,
                "n_gestures": int(u["gesture"].nunique()),
                "stroke_s": float(u.drop_duplicates("gesture")["stroke_s"].median())}
        per = []
        for rate, s in u.groupby("rate", sort=True):
            r = _fisher_mean(s["pearson"])
            per.append({**base, "rate": float(rate), "gap_s": float(s["gap_s"].median()),
                        "gap_over_stroke": float(s["gap_over_stroke"].median()), "pearson": r,
                        "threshold": float(threshold), "below": bool(np.isfinite(r) and r < threshold)})
        fails = [p for p in per if p["below"]]
        for p in per:
            p["rate_fails"] = fails[0]["rate"] if fails else np.nan
            p["gap_over_stroke_fails"] = fails[0]["gap_over_stroke"] if fails else np.nan
        rows += per
    return pd.DataFrame(rows, columns=STROKE_GAP_COLUMNS)
