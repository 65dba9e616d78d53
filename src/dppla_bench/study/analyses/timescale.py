"""The acceleration breakpoint as a time-scale law.

Where the acceleration correlation breaks should depend on time, not on samples:
when the mean time between targets becomes comparable with a stroke, the
target-based acceleration can no longer follow the strokes. Synthetic reaches are
made at several stroke durations and sampling rates (the same seeds at every
condition); for each, the exact method's acceleration correlation against the
rate gives the breakpoint, and the breakpoint is expressed as the mean target gap
over the stroke duration. The law holds when that ratio collapses to one value
across conditions while the breakpoint's rate does not; the table gives both
spreads (coefficient of variation).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ...methods import exact_method
from ..science.breakpoints import breakpoints, stroke_duration
from ..pipeline.stages import entries, run_gesture
from ..science.correlations import analyse_gesture

#: no bootstrap: the breakpoint is read off the point estimates (with no resample,
#: the block length and the level are not read)
NO_BOOTSTRAP = {"n_resamples": 0, "block_s": 1.0, "level": 0.95}

#: columns of the time-scale table (one row per condition and seed)
TIMESCALE_COLUMNS = ["stroke_s", "fs", "seed", "n_samples", "mean_stroke_s", "rate_below", "gap_s_below",
                     "gap_over_stroke_below", "drop", "drop_from"]


def timescale_table(conf: Mapping[str, Any], *, strokes_s: Sequence[float], rates_hz: Sequence[float],
                    seeds: Sequence[int], duration_s: float, noise_mm: float,
                    threshold: float = 0.8) -> pd.DataFrame:
    """The acceleration breakpoint of synthetic reaches at each stroke duration and sampling rate.

    Each reach goes through the study's stages in process
    (:func:`~dppla_bench.study.pipeline.stages.run_gesture`: made, filtered,
    differentiated and keyed as the study does it, by the exact method), then its
    correlations are computed without the bootstrap (no interval is used).

    Parameters
    ----------
    conf : mapping
        What of the study's config the stages read: ``filter``, ``max_gap_s``,
        ``rates``, ``differentiation``, ``target_curvature``, ``seed`` and the exact
        method's block of ``methods``.
    strokes_s : sequence of float
        Stroke durations (s): each reach takes exactly this long.
    rates_hz : sequence of float
        Sampling rates (Hz).
    seeds : sequence of int
        Seeds of the reaches (the same at every condition).
    duration_s : float
        Length of each gesture (s).
    noise_mm : float
        Measurement noise of the synthetic gestures.
    threshold : float
        The breakpoint is the first rate whose r is below it.

    Returns
    -------
    pandas.DataFrame
        :data:`TIMESCALE_COLUMNS`.
    """
    method = exact_method()
    rows = []
    cache: dict[str, Any] = {}
    for stroke in strokes_s:
        for fs in rates_hz:
            for s in seeds:
                n = int(round(duration_s * fs))
                reach = {"name": "timescale", "kind": "reach", "n_samples": n, "seeds": [int(s)],
                         "noise_mm": [float(noise_mm)], "params": {"move_s": [float(stroke), float(stroke)]}}
                run = {**conf, "fs": float(fs), "synthetic": [reach], "recordings": [], "recordings_sheet": None,
                       "synthetic_noise_mm": None, "data_dir": ".",
                       "methods": {method: conf["methods"][method]}}
                gid, = entries(run)
                done = run_gesture(run, gid, upto=("kinematics", "targets"), cache=cache)
                g, kin, sweeps = done["gesture"], done["kinematics"], done["targets"]
                corr = analyse_gesture("timescale", g, kin, sweeps, target_curvature=conf["target_curvature"],
                                       bootstrap=NO_BOOTSTRAP, seed=conf["seed"], partial=False).correlations
                mean_stroke = stroke_duration(n, g.fs, g.boundaries)
                info = pd.DataFrame([{"gesture": "timescale", "n_samples": n, "fs": g.fs, "stroke_s": mean_stroke}])
                b = breakpoints(corr, info, reference="estimated", threshold=threshold).iloc[0]
                rows.append({"stroke_s": float(stroke), "fs": float(fs), "seed": int(s), "n_samples": n,
                             "mean_stroke_s": mean_stroke, "rate_below": b["rate_below"],
                             "gap_s_below": b["gap_s_below"], "gap_over_stroke_below": b["gap_over_stroke_below"],
                             "drop": b["drop"], "drop_from": b["drop_from"]})
    return pd.DataFrame(rows, columns=TIMESCALE_COLUMNS)


def collapse(table: pd.DataFrame) -> dict[str, float]:
    """How well the breakpoint collapses when expressed in strokes.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`timescale_table`.

    Returns
    -------
    dict
        ``mean`` and ``cv`` (sd over mean) of the gap over the stroke duration at the
        breakpoint, the same of the breakpoint's rate, and ``never`` (conditions whose
        r never falls below the threshold).
    """
    g = table["gap_over_stroke_below"].dropna()
    r = table["rate_below"].dropna()

    def cv(v):
        return float(v.std(ddof=1) / v.mean()) if len(v) > 1 and v.mean() != 0 else np.nan

    return {"gap_over_stroke_mean": float(g.mean()) if len(g) else np.nan, "gap_over_stroke_cv": cv(g),
            "rate_mean": float(r.mean()) if len(r) else np.nan, "rate_cv": cv(r),
            "never": int(table["rate_below"].isna().sum()), "n": int(len(table))}


def timescale_line(table: pd.DataFrame, max_cv: float) -> str:
    """One line for the summary: does the breakpoint collapse in strokes?

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`timescale_table`.
    max_cv : float
        The stated criterion: it collapses to one value when the coefficient of
        variation of the gap over the stroke at the breakpoint is at most this.

    Returns
    -------
    str
    """
    c = collapse(table)
    strokes = ", ".join(f"{s:g}" for s in sorted(set(table["stroke_s"])))
    fss = ", ".join(f"{f:g}" for f in sorted(set(table["fs"])))
    ok = np.isfinite(c["gap_over_stroke_cv"]) and c["gap_over_stroke_cv"] <= max_cv
    verdict = f"collapses to one value (CV <= {max_cv:g})" if ok else f"does not collapse (CV > {max_cv:g})"
    return (f"- Time-scale law (reaches of {strokes} s strokes at {fss} Hz, {c['n']} gestures; "
            f"`tables/timescale.csv`): at the acceleration breakpoint (r first below 0.8) the mean target gap "
            f"is {c['gap_over_stroke_mean']:.2f} strokes (CV {c['gap_over_stroke_cv']:.2f}) against a rate of "
            f"{c['rate_mean']:.2f} (CV {c['rate_cv']:.2f}): in strokes the breakpoint {verdict}; "
            f"{c['never']} gestures never fall below 0.8.")
