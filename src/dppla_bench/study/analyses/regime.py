"""The regime table: does a recording's length move a claim's statistic, or only its interval?

``tables/regime.csv`` has three kinds of rows (column ``kind``):

- ``recording``: per recording and claim, its length (s, at the study's rate), source
  rate, role (the sheet's), reason, the plan's flags, median stroke duration (between
  the velocity baseline's boundaries), and the claim's statistic, interval and verdict
  (``tables/verdicts.csv``, the plan's reference); an excluded recording has one row,
  its role and reason;
- ``pooled``: each claim's primary endpoint on the domain (``subset`` ``all``) and on the
  domain without the long recordings (at least ``regime.long_s`` seconds; ``short``),
  judged as the primary endpoints are (:func:`dppla_bench.study.claims.primary_endpoints`);
- ``window``: each long recording cut into consecutive windows of ``regime.windows_s``
  seconds: the claim's statistic at its worst rate on each window (the whole recording's
  targets inside the window, the whole recording's reference), their mean, spread and
  range, beside the whole recording's value (``whole``). A statistic that length moves
  drifts with the window; one that it does not keeps its mean while its spread shrinks.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from ...signals.correlation import MEASURES, correlate
from ...signals.kinematics import target_kinematics
from ..claims import Plan, load_plan, primary_endpoints

if TYPE_CHECKING:
    from ...data.gestures import Gesture
    from ..science.kinematics import GestureKinematics
    from ..science.targets import TargetSweep

#: a statistic whose mean over windows of some length differs from the whole recording's by more
#: than this is moved by length; otherwise length narrows its spread only (stated before the data)
MOVES = 0.05
#: columns of ``tables/regime.csv``
REGIME_COLUMNS = ["kind", "unit", "role", "reason", "flags", "length_s", "source_hz", "stroke_s", "claim",
                  "subset", "n_units", "window_s", "n_windows", "value", "low", "high", "sd", "whole", "verdict"]


def median_stroke(n_samples: int, fs: float, boundaries: Sequence[int] | None) -> float:
    """Median duration (s) of the strokes between boundaries (the gesture's ends included).

    Parameters
    ----------
    n_samples : int
    fs : float
    boundaries : sequence of int or None

    Returns
    -------
    float
        NaN without boundaries.

    Examples
    --------
    >>> median_stroke(100, 10.0, [20, 30, 70])
    2.5
    """
    if boundaries is None or len(boundaries) == 0:
        return float("nan")
    edges = np.concatenate([[0], np.sort(np.asarray(boundaries, dtype=float)), [n_samples]])
    return float(np.median(np.diff(edges)) / fs)


def _worst(values: Mapping[float, float], claim) -> float:
    """A claim's statistic from r at each rate: the least r over its rates, or the largest
    one-step drop of r starting at a rate of its range."""
    rates = sorted(values)
    lo, hi = claim.rates
    if claim.statistic == "drop":
        drops = [values[a] - values[b] for a, b in zip(rates, rates[1:]) if lo - 1e-9 <= a <= hi + 1e-9]
        return float(max(drops)) if drops else float("nan")
    inside = [values[r] for r in rates if lo - 1e-9 <= r <= hi + 1e-9]
    return float(min(inside)) if inside else float("nan")


def window_statistics(gesture: Gesture, kin: GestureKinematics, sweep: TargetSweep, plan: Plan, windows_s: Sequence[float], *,
                      target_curvature: str = "mean", min_pairs: int | None = None) -> list[dict[str, Any]]:
    """One long recording's claims on consecutive windows of each length.

    Parameters
    ----------
    gesture : Gesture
    kin : GestureKinematics
        Its instantaneous kinematics (the references).
    sweep : TargetSweep
        The exact method's targets of the whole recording.
    plan : Plan
    windows_s : sequence of float
    target_curvature : str
    min_pairs : int, optional
        A window with fewer targets is left out (default the plan's).

    Returns
    -------
    list of dict
        Per window length and correlation claim: ``window_s, n_windows, value`` (mean over the
        windows), ``sd, low, high`` (their spread and range), ``whole`` (the whole recording).
    """
    min_pairs = plan.min_pairs if min_pairs is None else min_pairs
    ref = kin.references()[plan.reference]
    fs, n = gesture.fs, gesture.n_samples
    per_rate = []
    for k, rate in enumerate(sweep.rates):
        tg = np.asarray(sweep.at(k))
        tk = target_kinematics(gesture.X, tg, fs, curvature=target_curvature)
        per_rate.append((round(float(rate), 2), tg, tk))
    claims = [c for c in plan.claims.values() if c.measure in MEASURES]
    out = []

    def r_of(col, log, tg, tk, keep):
        if keep.sum() < min_pairs:
            return float("nan")
        c, _ = correlate(tk[col].to_numpy()[keep], ref[col].to_numpy()[tg][keep], log=log)
        return float(c["pearson"])

    whole = {}
    for c in claims:
        col, log = MEASURES[c.measure]
        whole[c.id] = _worst({rate: r_of(col, log, tg, tk, np.ones(len(tg), bool)) for rate, tg, tk in per_rate}, c)
    for w in windows_s:
        m = int(round(w * fs))
        starts = list(range(0, n - m + 1, m)) if m <= n else []
        for c in claims:
            col, log = MEASURES[c.measure]
            vals = []
            for a in starts:
                stats = {rate: r_of(col, log, tg, tk, (tg >= a) & (tg < a + m)) for rate, tg, tk in per_rate}
                vals.append(_worst(stats, c))
            v = np.array([x for x in vals if np.isfinite(x)])
            out.append({"claim": c.id, "window_s": float(w), "n_windows": int(len(v)),
                        "value": float(v.mean()) if len(v) else np.nan,
                        "sd": float(v.std(ddof=1)) if len(v) > 1 else np.nan,
                        "low": float(v.min()) if len(v) else np.nan, "high": float(v.max()) if len(v) else np.nan,
                        "whole": whole[c.id]})
    return out


def long_units(plan: Plan, lengths: Mapping[str, float], long_s: float) -> list[str]:
    """The recordings (not excluded) at least ``long_s`` seconds long.

    Parameters
    ----------
    plan : Plan
        The plan, with the sheet's roles.
    lengths : mapping
        Recording name -> its length (s).
    long_s : float
        The shortest long recording (s).

    Returns
    -------
    list of str
    """
    return [n for n, r in plan.roles.items() if r["role"] != "excluded" and lengths.get(n, 0.0) >= long_s]


def regime_table(verdicts: pd.DataFrame, corr: pd.DataFrame, seg: pd.DataFrame | None, gestures: pd.DataFrame,
                 plan: Mapping[str, Any], *, long_s: float, method: str,
                 strokes: Mapping[str, float] | None = None,
                 windows: Mapping[str, Sequence[Mapping[str, Any]]] | None = None) -> pd.DataFrame:
    """``tables/regime.csv`` (see the module's description).

    Parameters
    ----------
    verdicts : pandas.DataFrame
        ``tables/verdicts.csv``.
    corr, seg, gestures : pandas.DataFrame
        ``tables/correlations.csv``, ``segmentation.csv``, ``gestures.csv``.
    plan : mapping
        The config's plan block, with its ``roles`` (the sheet's).
    long_s : float
        A recording at least this long is long.
    method : str
        The exact method.
    strokes : mapping, optional
        ``{recording: median stroke duration (s)}``.
    windows : mapping, optional
        ``{recording: rows of :func:`window_statistics`}``.

    Returns
    -------
    pandas.DataFrame
        :data:`REGIME_COLUMNS`.
    """
    p = load_plan(plan)
    strokes, windows = dict(strokes or {}), dict(windows or {})
    g = gestures.drop_duplicates("gesture").set_index("gesture")
    lengths = {n: float(g.loc[n, "n_samples"]) / float(g.loc[n, "fs"]) for n in p.roles if n in g.index}
    for n, r in p.roles.items():
        if n not in lengths and r.get("duration_s"):
            lengths[n] = float(r["duration_s"])
    longs = long_units(p, lengths, long_s)
    v = verdicts[(verdicts["reference"] == p.reference) & (verdicts["source"] == "recorded")]
    rows = []
    for n, r in p.roles.items():
        base = {"unit": n, "role": r["role"], "reason": r.get("reason") or "",
                "flags": "; ".join(r.get("flags") or []) or "none", "length_s": lengths.get(n, np.nan),
                "source_hz": r.get("rate") if r.get("rate") else np.nan, "stroke_s": strokes.get(n, np.nan)}
        mine = v[v["unit"] == n]
        if r["role"] == "excluded" or mine.empty:
            rows.append({"kind": "recording", **base})
            continue
        for _, x in mine.iterrows():
            rows.append({"kind": "recording", **base, "claim": x["claim"], "value": x["value"], "low": x["low"],
                         "high": x["high"], "verdict": x["verdict"]})
    short_roles = {n: ({**r, "role": "other"} if n in longs else r) for n, r in p.roles.items()}
    for subset, block in (("all", plan), ("short", {**plan, "roles": short_roles})):
        pr = primary_endpoints(corr, seg, load_plan(block), method=method, gestures=gestures)
        pr = pr[pr["reference"] == p.reference] if "reference" in pr else pr
        for _, x in pr.iterrows():
            rows.append({"kind": "pooled", "unit": "domain" if subset == "all" else "domain without " +
                         (", ".join(longs) or "none"), "claim": x["claim"], "subset": subset,
                         "n_units": x["n_units"], "value": x["value"], "low": x["corrected_low"],
                         "high": x["corrected_high"], "verdict": x["verdict"]})
    for n in longs:
        for w in windows.get(n, []):
            rows.append({"kind": "window", "unit": n, "role": p.roles[n]["role"], "length_s": lengths.get(n),
                         **w})
    return pd.DataFrame(rows, columns=REGIME_COLUMNS)


def regime_lines(table: pd.DataFrame | None) -> list[str]:
    """The summary's lines on the regime table: the pooled verdicts with and without the long
    recordings, and for each long recording whether the window's length moves a statistic.

    Parameters
    ----------
    table : pandas.DataFrame or None
        ``tables/regime.csv``.

    Returns
    -------
    list of str
    """
    if table is None or table.empty:
        return []
    out = []
    pooled = table[table["kind"] == "pooled"]
    if not pooled.empty:
        by = {s: dict(zip(d["claim"], d["verdict"])) for s, d in pooled.groupby("subset")}
        short_name = pooled.loc[pooled["subset"] == "short", "unit"]
        changed = [c for c in by.get("all", {}) if by.get("short", {}).get(c) != by["all"][c]]
        short = by.get("short", {})
        listed = ", ".join(f"{c} ({by['all'][c]} with, {short.get(c, 'n/a')} without)" for c in changed)
        what = f"changes {listed}" if changed else "changes no verdict"
        left_out = str(short_name.iloc[0]) if len(short_name) else ""
        if not left_out or left_out in ("none", "domain without none"):
            out.append("- Length (`tables/regime.csv`): no recording of the domain is long enough to be left out "
                       "(`regime.long_s`); the pooled verdicts are the study's.")
        else:
            out.append(f"- Length (`tables/regime.csv`): judging the {left_out} {what}.")
    win = table[table["kind"] == "window"]
    for (unit, claim), d in win.groupby(["unit", "claim"], sort=False):
        d = d[d["n_windows"] > 0].sort_values("window_s")
        if len(d) < 2:
            continue
        means, whole = d["value"].to_numpy(float), float(d["whole"].iloc[0])
        moves = bool(np.nanmax(np.abs(means - whole)) > MOVES)
        out.append(f"- {unit}, {claim}: the mean over windows of "
                   + ", ".join(f"{w:g} s {m:.3f} (range {lo:.3f}-{hi:.3f}, {int(k)} windows)" for w, m, lo, hi, k in
                               zip(d["window_s"], means, d["low"], d["high"], d["n_windows"]))
                   + f" against {whole:.3f} on the whole: length "
                   + ("moves the statistic" if moves else f"narrows its spread only (means within {MOVES:g})")
                   + ".")
    return out
