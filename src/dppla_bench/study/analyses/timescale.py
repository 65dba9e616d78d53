"""The acceleration breakpoint as a time-scale law.

Where the acceleration correlation breaks should depend on time, not on samples:
when the mean time between targets becomes comparable with a stroke, the
target-based acceleration can no longer follow the strokes. Synthetic reaches are
made at several stroke durations and sampling rates (the same seeds at every
condition) and keyed over the law's own grid of rates (up to 0.99, beyond the
study's). For each, the breakpoint is the first rate where the exact method's
acceleration correlation falls more than ``delta`` below its plateau (the median r
of the first rates; :func:`~dppla_bench.study.science.breakpoints.plateau_break`),
expressed as the mean target gap over the stroke duration. A condition that never
falls is censored: its breakpoint lies beyond the last rate, and it enters the
collapse statistic only as a bound. The law holds when the ratio collapses to one
value across the uncensored conditions (coefficient of variation at most the
criterion) and no censored condition passes the uncensored breakpoints without
falling.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ...errors import InputError
from ...methods import exact_method
from ..science.breakpoints import breakpoints, mean_target_gap, plateau_break, stroke_duration
from ..pipeline.stages import entries, run_gesture
from ..science.correlations import analyse_gesture

#: no bootstrap: the breakpoint is read off the point estimates (with no resample,
#: the block length and the level are not read)
NO_BOOTSTRAP = {"n_resamples": 0, "block_s": 1.0, "level": 0.95}

#: columns of the time-scale table (one row per condition and seed): ``rate_below`` is the
#: plateau-relative breakpoint (NaN when ``censored``: r never falls by ``last_rate``), and
#: ``gap_over_stroke_last`` the gap in strokes at the last rate (a censored breakpoint's bound)
TIMESCALE_COLUMNS = ["stroke_s", "fs", "seed", "n_samples", "mean_stroke_s", "delta", "plateau_rates", "fall",
                     "plateau",
                     "rate_below", "r_below",
                     "gap_s_below", "gap_over_stroke_below", "censored", "last_rate", "gap_over_stroke_last",
                     "drop", "drop_from"]

#: the default criteria: fallen when r is more than DELTA below the median r of the first
#: PLATEAU_RATES rates; the collapse is judged on at least MIN_UNCENSORED uncensored conditions
DELTA = 0.10
PLATEAU_RATES = 3
MIN_UNCENSORED = 4
#: how a fall is read (:func:`~dppla_bench.study.science.breakpoints.plateau_break`): the first rate
#: below the level, or the first from which r stays below it (a dip that recovers is not a fall)
FALLS = ("first", "sustained")


def timescale_table(conf: Mapping[str, Any], *, strokes_s: Sequence[float], rates_hz: Sequence[float],
                    seeds: Sequence[int], duration_s: float, noise_mm: float,
                    rates: Sequence[float] | None = None, delta: float = DELTA,
                    plateau_rates: int = PLATEAU_RATES, fall: str = "sustained") -> pd.DataFrame:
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
    rates : sequence of float, optional
        The law's grid of compression rates (in place of ``conf["rates"]``).
    delta, plateau_rates : float, int
        The breakpoint is the first rate whose r is more than ``delta`` below the
        median r of the first ``plateau_rates`` rates
        (:func:`~dppla_bench.study.science.breakpoints.plateau_break`).
    fall : {"first", "sustained"}
        With ``sustained``, the first rate from which r stays below that level.

    Returns
    -------
    pandas.DataFrame
        :data:`TIMESCALE_COLUMNS`.

    Raises
    ------
    InputError
        If ``fall`` is not one of :data:`FALLS`.
    """
    if fall not in FALLS:
        raise InputError(f"fall must be one of {FALLS}; got {fall!r}")
    method = exact_method()
    grid = [float(x) for x in (conf["rates"] if rates is None else rates)]
    rows = []
    cache: dict[str, Any] = {}
    for stroke in strokes_s:
        for fs in rates_hz:
            for s in seeds:
                n = int(round(duration_s * fs))
                reach = {"name": "timescale", "kind": "reach", "n_samples": n, "seeds": [int(s)],
                         "noise_mm": [float(noise_mm)], "params": {"move_s": [float(stroke), float(stroke)]}}
                run = {**conf, "rates": grid, "fs": float(fs), "synthetic": [reach], "recordings": [],
                       "recordings_sheet": None, "synthetic_noise_mm": None, "data_dir": ".",
                       "methods": {method: conf["methods"][method]}}
                gid, = entries(run)
                done = run_gesture(run, gid, upto=["kinematics", "targets"], cache=cache)
                g, kin, sweeps = done["gesture"], done["kinematics"], done["targets"]
                corr = analyse_gesture("timescale", g, kin, sweeps, target_curvature=conf["target_curvature"],
                                       bootstrap=NO_BOOTSTRAP, seed=conf["seed"], partial=False).correlations
                mean_stroke = stroke_duration(n, g.fs, g.boundaries)
                rows.append({"stroke_s": float(stroke), "fs": float(fs), "seed": int(s), "n_samples": n,
                             "mean_stroke_s": mean_stroke,
                             **condition_break(corr, n, g.fs, mean_stroke, delta=delta,
                                               plateau_rates=plateau_rates, fall=fall)})
    return pd.DataFrame(rows, columns=TIMESCALE_COLUMNS)


def condition_break(corr: pd.DataFrame, n_samples: int, fs: float, stroke_s: float, *, delta: float = DELTA,
                    plateau_rates: int = PLATEAU_RATES, fall: str = "sustained") -> dict[str, Any]:
    """The breakpoint columns of one condition's row from its correlations.

    Parameters
    ----------
    corr : pandas.DataFrame
        One gesture's correlations (the exact method; its acceleration rows against
        the estimated reference are read).
    n_samples : int
    fs : float
    stroke_s : float
        Mean stroke duration (s).
    delta, plateau_rates, fall : float, int, str
        As :func:`timescale_table`.

    Returns
    -------
    dict
        The columns of :data:`TIMESCALE_COLUMNS` after ``mean_stroke_s``.
    """
    d = corr[(corr["measure"] == "acceleration") & (corr["reference"] == "estimated")
             & np.isfinite(corr["pearson"])].sort_values("rate")
    p = plateau_break(d["rate"], d["pearson"], delta=delta, plateau_rates=plateau_rates,
                      sustained=fall == "sustained")

    def gap(k):
        if k is None or not len(d):
            return np.nan
        return float(mean_target_gap(n_samples, d["n_targets"].iloc[k], fs))

    below, last = gap(p["k"]), gap(len(d) - 1 if len(d) else None)
    info = pd.DataFrame([{"gesture": "timescale", "n_samples": n_samples, "fs": fs, "stroke_s": stroke_s}])
    b = breakpoints(corr, info, reference="estimated").iloc[0] if len(d) else {"drop": np.nan, "drop_from": np.nan}
    ok = stroke_s > 0
    return {"delta": float(delta), "plateau_rates": int(plateau_rates), "fall": fall, "plateau": p["plateau"],
            "rate_below": p["rate_below"], "r_below": p["r_below"], "gap_s_below": below,
            "gap_over_stroke_below": below / stroke_s if ok else np.nan, "censored": bool(p["censored"]),
            "last_rate": p["last_rate"], "gap_over_stroke_last": last / stroke_s if ok else np.nan,
            "drop": b["drop"], "drop_from": b["drop_from"]}


def _censored(table: pd.DataFrame) -> pd.Series:
    """Which rows are censored (a table without the column: those with no breakpoint)."""
    if "censored" in table:
        return table["censored"].astype(str).str.lower().isin(["true", "1", "1.0"])
    return table["rate_below"].isna()


def collapse(table: pd.DataFrame, max_cv: float | None = None, min_uncensored: int = MIN_UNCENSORED
             ) -> dict[str, Any]:
    """How well the breakpoint collapses when expressed in strokes, censoring handled.

    Only the uncensored conditions (those whose r falls below its plateau within the
    grid) give a breakpoint; the censored ones are counted, and each gives a bound:
    its breakpoint is beyond its gap in strokes at the last rate
    (``gap_over_stroke_last``). A censored condition that passes the largest
    uncensored breakpoint without falling contradicts one value for all.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`timescale_table`.
    max_cv : float, optional
        The criterion (see :func:`timescale_line`); without it ``outcome`` is not judged.
    min_uncensored : int
        Fewer uncensored conditions than this, or uncensored conditions of a single
        stroke duration, leave the law untested (``inconclusive``).

    Returns
    -------
    dict
        ``gap_over_stroke_mean`` and ``gap_over_stroke_cv`` (sd over mean) of the gap
        over the stroke duration at the breakpoint and ``rate_mean``, ``rate_cv`` of
        the breakpoint's rate, all over the uncensored conditions; ``never`` and
        ``censored`` (the censored count), ``uncensored``, ``n``, ``strokes_uncensored``
        (how many stroke durations the uncensored span), ``gap_s_cv`` and
        ``gap_samples_cv`` (the same gaps in seconds and in samples), ``last_rate`` (the grid's
        last rate), ``passed`` (censored conditions whose bound exceeds the largest
        uncensored breakpoint) and ``outcome``: ``collapses``, ``does not collapse``,
        ``inconclusive`` or None (no ``max_cv``).
    """
    cens = _censored(table)
    u = table[~cens]
    g = u["gap_over_stroke_below"].dropna()
    r = u["rate_below"].dropna()

    def cv(v):
        return float(v.std(ddof=1) / v.mean()) if len(v) > 1 and v.mean() != 0 else np.nan

    bound = table.loc[cens, "gap_over_stroke_last"] if "gap_over_stroke_last" in table else pd.Series(dtype=float)
    passed = int((bound > g.max()).sum()) if len(g) else 0
    last = table["last_rate"].max() if "last_rate" in table and len(table) else np.nan
    out = {"gap_over_stroke_mean": float(g.mean()) if len(g) else np.nan, "gap_over_stroke_cv": cv(g),
           "rate_mean": float(r.mean()) if len(r) else np.nan, "rate_cv": cv(r),
           "never": int(cens.sum()), "censored": int(cens.sum()), "uncensored": int(len(g)), "n": int(len(table)),
           "strokes_uncensored": int(u.loc[u["gap_over_stroke_below"].notna(), "stroke_s"].nunique()),
           "last_rate": float(last) if np.isfinite(last) else np.nan, "passed": passed,
           "gap_over_stroke_max": float(g.max()) if len(g) else np.nan, "outcome": None}
    # the same gaps in seconds and in samples: the law says strokes are the unit that collapses best
    gs = u.loc[u["gap_over_stroke_below"].notna(), "gap_s_below"] if "gap_s_below" in u else pd.Series(dtype=float)
    out["gap_s_cv"] = cv(gs.dropna())
    out["gap_samples_cv"] = cv((gs * u.loc[gs.index, "fs"]).dropna()) if "fs" in u else np.nan
    if max_cv is not None:
        if out["uncensored"] < max(2, int(min_uncensored)) or out["strokes_uncensored"] < 2:
            out["outcome"] = "inconclusive"
        elif passed or not (np.isfinite(out["gap_over_stroke_cv"]) and out["gap_over_stroke_cv"] <= max_cv):
            out["outcome"] = "does not collapse"
        else:
            out["outcome"] = "collapses"
    return out


def timescale_line(table: pd.DataFrame, max_cv: float, min_uncensored: int = MIN_UNCENSORED) -> str:
    """One line for the summary: does the breakpoint collapse in strokes?

    The conclusion goes only as far as the uncensored conditions allow: it
    collapses (among them, CV at most ``max_cv``, no censored condition passing
    their breakpoints), does not collapse, or is inconclusive (too few uncensored
    conditions, or all of one stroke duration).

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`timescale_table`.
    max_cv : float
        The stated criterion: it collapses to one value when the coefficient of
        variation of the gap over the stroke at the breakpoint is at most this.
    min_uncensored : int
        See :func:`collapse`.

    Returns
    -------
    str
    """
    c = collapse(table, max_cv, min_uncensored)
    strokes = ", ".join(f"{s:g}" for s in sorted(set(table["stroke_s"])))
    fss = ", ".join(f"{f:g}" for f in sorted(set(table["fs"])))
    if "delta" in table and len(table):
        stays = "stays" if "fall" in table and table["fall"].iloc[0] == "sustained" else "first falls"
        fall = (f"r {stays} more than {table['delta'].iloc[0]:g} below its plateau, the median r of the first "
                f"{int(table['plateau_rates'].iloc[0])} rates")
    else:
        fall = "r first below the threshold"
    last = f"{c['last_rate']:.2f}" if np.isfinite(c["last_rate"]) else "the last rate"
    censored = (f"{c['censored']} of {c['n']} reaches censored (r never falls by rate {last}: "
                "their breakpoint lies beyond it)" if c["censored"] else f"no reach censored (each falls by rate {last})")
    head = f"- Time-scale law (reaches of {strokes} s strokes at {fss} Hz, {c['n']} reaches; `tables/timescale.csv`): "
    if c["outcome"] == "inconclusive":
        why = (f"too few uncensored reaches ({c['uncensored']}, at least {max(2, int(min_uncensored))} needed)"
               if c["uncensored"] < max(2, int(min_uncensored))
               else f"the {c['uncensored']} uncensored reaches are all of one stroke duration")
        spread = (f" (their breakpoint: {c['gap_over_stroke_mean']:.2f} strokes, CV "
                  f"{c['gap_over_stroke_cv']:.2f})" if np.isfinite(c["gap_over_stroke_cv"]) else "")
        return head + f"inconclusive: {why}{spread}; {censored}."
    others = "".join(f", in {unit} CV {c[key]:.2f}" for unit, key in (("seconds", "gap_s_cv"),
                                                                    ("samples", "gap_samples_cv"))
                     if np.isfinite(c.get(key, np.nan)))
    stats = (f"at the acceleration breakpoint ({fall}) the mean target gap is {c['gap_over_stroke_mean']:.2f} "
             f"strokes (CV {c['gap_over_stroke_cv']:.2f}{others}) against a rate of {c['rate_mean']:.2f} "
             f"(CV {c['rate_cv']:.2f}) over the {c['uncensored']} uncensored reaches")
    if c["outcome"] == "collapses":
        verdict = f"in strokes the breakpoint collapses among them (CV <= {max_cv:g})"
    elif c["passed"]:
        verdict = (f"in strokes the breakpoint does not collapse: {c['passed']} censored reaches pass "
                   f"{c['gap_over_stroke_max']:.2f} strokes, the latest uncensored breakpoint, without falling")
    else:
        verdict = f"in strokes the breakpoint does not collapse among them (CV > {max_cv:g})"
    return head + f"{stats}: {verdict}; {censored}."
