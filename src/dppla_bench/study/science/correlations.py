"""Target-based vs instantaneous kinematics, errors and timings."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from ...data.gestures import Gesture
from ...methods import exact_method
from ...signals.correlation import (
    CORRELATION_COLUMNS, MEASURES, PARTIAL_MEASURE, TimeBlocks, correlate, difference, partial_correlation,
    seed_for,
)
from ...signals.kinematics import target_kinematics
from .kinematics import GestureKinematics
from .targets import TargetSweep


#: columns of the paired-difference table: the exact method against each baseline
PAIRED_COLUMNS = ["gesture", "method", "baseline", "rate", "measure", "reference", "diff", "diff_low", "diff_high"]
#: columns of the drop table: ``r(rate_from) - r(rate_to)`` of one method between
#: consecutive rates of its sweep, on the same bootstrap windows
DROP_COLUMNS = ["gesture", "method", "rate_from", "rate_to", "measure", "reference", "drop", "drop_low", "drop_high"]


@dataclass(frozen=True)
class Analysis:
    """The correlations of one gesture and the paired differences between methods.

    Attributes
    ----------
    correlations : pandas.DataFrame
        :data:`dppla_bench.signals.correlation.CORRELATION_COLUMNS`.
    paired : pandas.DataFrame
        :data:`PAIRED_COLUMNS`: ``r(method) - r(baseline)`` on the same bootstrap
        windows, with its percentile interval.
    drops : pandas.DataFrame
        :data:`DROP_COLUMNS`: each method's fall of r from one rate of its sweep to
        the next, on the same bootstrap windows (paired replicates), with its
        percentile interval.
    """

    correlations: pd.DataFrame
    paired: pd.DataFrame
    drops: pd.DataFrame


def analyse_gesture(gid: str, gesture: Gesture, kin: GestureKinematics, sweeps: Mapping[str, TargetSweep], *,
                    target_curvature: str, bootstrap: Mapping[str, Any], seed: int,
                    baselines: Sequence[str] = (), partial: bool = True) -> Analysis:
    """Correlation rows for every method x rate x measure x reference of a gesture.

    The bootstrap resamples windows of ``bootstrap["block_s"]`` seconds
    (:class:`~dppla_bench.signals.correlation.TimeBlocks`), the same windows for
    every method, rate, measure and reference of the gesture (seeded by
    ``seed_for(seed, gid, "blocks")``), so that the exact method and each baseline
    are compared on the same stretches of motion.

    Parameters
    ----------
    gid : str
        Gesture id.
    gesture : Gesture
    kin : GestureKinematics
        Its instantaneous kinematics (the references of the correlations).
    sweeps : mapping
        ``{method: TargetSweep}``.
    target_curvature : {"mean", "next"}
        See :func:`dppla_bench.signals.kinematics.target_kinematics`.
    bootstrap : mapping
        ``{"n_resamples", "block_s", "level"}``.
    seed : int
        Base seed of the bootstrap.
    baselines : sequence of str
        The methods the exact method is compared with (those in ``sweeps``).
    partial : bool
        Also the partial correlation of log K_Tg with log curvature given log
        speed (measure ``curvature_given_speed``, docs/design.md 8), after the
        plain rows.

    Returns
    -------
    Analysis
    """
    refs = {ref: df for ref, df in kin.references().items() if df is not None}
    level = float(bootstrap["level"])
    blocks = None
    if int(bootstrap["n_resamples"]) > 0:
        blocks = TimeBlocks.draw(gesture.n_samples / gesture.fs, float(bootstrap["block_s"]),
                                 int(bootstrap["n_resamples"]), seed_for(seed, gid, "blocks"))
    plain, given, reps = [], [], {}
    for method, res in sweeps.items():
        for k, rate in enumerate(res.rates):
            tg = res.at(k)
            tk = target_kinematics(gesture.X, tg, gesture.fs, curvature=target_curvature)
            key = {"gesture": gid, "method": method, "rate": round(float(rate), 2),
                   "n_targets": int(res.n_targets[k])}
            times = tg / gesture.fs
            measures = [(m, col, log) for m, (col, log) in MEASURES.items()]
            for measure, col, log in measures + ([(PARTIAL_MEASURE, None, True)] if partial else []):
                for ref, df in refs.items():
                    if col is None:
                        c, r = partial_correlation(tk["curvature"].to_numpy(), df["curvature"].to_numpy()[tg],
                                                   df["speed"].to_numpy()[tg], times=times, blocks=blocks,
                                                   level=level)
                    else:
                        c, r = correlate(tk[col].to_numpy(), df[col].to_numpy()[tg], log=log, times=times,
                                         blocks=blocks, level=level)
                    (given if col is None else plain).append({**key, "measure": measure, "reference": ref, **c})
                    reps[method, key["rate"], measure, ref] = (c["pearson"], r)
    corr = pd.DataFrame(plain + given, columns=CORRELATION_COLUMNS)
    exact = exact_method()
    rows = []
    for (method, rate, measure, ref), (r, rr) in reps.items():
        if method != exact:
            continue
        for base in baselines:
            if (base, rate, measure, ref) in reps:
                rb, rrb = reps[base, rate, measure, ref]
                rows.append({"gesture": gid, "method": method, "baseline": base, "rate": rate, "measure": measure,
                             "reference": ref, **difference(r, rb, rr, rrb, level)})
    return Analysis(correlations=corr, paired=pd.DataFrame(rows, columns=PAIRED_COLUMNS),
                    drops=_drops(gid, reps, level))


def _drops(gid: str, reps: Mapping[tuple, tuple], level: float) -> pd.DataFrame:
    """:data:`DROP_COLUMNS` from ``{(method, rate, measure, reference): (r, replicates)}``."""
    series: dict[tuple, list] = {}
    for (method, rate, measure, ref), rr in reps.items():
        series.setdefault((method, measure, ref), []).append((rate, rr))
    rows = []
    for (method, measure, ref), points in series.items():
        points.sort(key=lambda p: p[0])
        for (a, (ra, rra)), (b, (rb, rrb)) in zip(points[:-1], points[1:]):
            d = difference(ra, rb, rra, rrb, level)
            rows.append({"gesture": gid, "method": method, "rate_from": a, "rate_to": b, "measure": measure,
                         "reference": ref, "drop": d["diff"], "drop_low": d["diff_low"], "drop_high": d["diff_high"]})
    return pd.DataFrame(rows, columns=DROP_COLUMNS)


def tag(table: pd.DataFrame, entry: Mapping[str, Any]) -> pd.DataFrame:
    """``table`` with the gesture's ``family``, ``seed``, ``source`` and ``name`` (its
    family's name without the noise level, or the recording's) after ``gesture``.

    Parameters
    ----------
    table : pandas.DataFrame
    entry : mapping
        The gesture's entry (:func:`dppla_bench.study.science.gestures.gesture_entries`).

    Returns
    -------
    pandas.DataFrame
    """
    t = table.copy()
    for i, col in enumerate(("family", "seed", "source"), start=1):
        t.insert(i, col, entry[col])
    t.insert(4, "name", entry["spec"]["name"])
    return t


def error_table(gid: str, sweeps: Mapping[str, TargetSweep]) -> pd.DataFrame:
    """Interpolation error of every method and rate, and its ratio to exact DPPLA.

    Parameters
    ----------
    gid : str
    sweeps : mapping
        ``{method: TargetSweep}``.

    Returns
    -------
    pandas.DataFrame
    """
    rows = []
    exact = sweeps.get(exact_method())
    for method, res in sweeps.items():
        for k, rate in enumerate(res.rates):
            e = float(res.errors[k])
            ref = float(exact.errors[k]) if exact is not None else np.nan
            rows.append({"gesture": gid, "method": method, "rate": round(float(rate), 2),
                         "n_targets": int(res.n_targets[k]), "error": e,
                         "error_ratio": e / ref if ref > 0 else (1.0 if e == 0 else np.inf)})
    return pd.DataFrame(rows)


def timing_table(gid: str, n_samples: int, sweeps: Mapping[str, TargetSweep]) -> pd.DataFrame:
    """Selection time of every method and rate (seconds, after a warm-up).

    Parameters
    ----------
    gid : str
    n_samples : int
    sweeps : mapping
        ``{method: TargetSweep}``.

    Returns
    -------
    pandas.DataFrame
    """
    return pd.DataFrame([
        {"gesture": gid, "method": m, "rate": round(float(r), 2), "n_samples": n_samples, "seconds": s}
        for m, res in sweeps.items() for r, s in zip(res.rates, res.seconds)
    ])
