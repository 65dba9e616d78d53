"""Units of judgement: a gesture, or a synthetic family (its seeds together).

Each unit has a value of a claim's statistic at every rate of the claim, with an
interval: a single gesture's bootstrap interval over blocks of time, or for a
family the t interval over its seeds (on Fisher's z for correlations). A value is
n/a where it cannot be trusted: fewer pairs than the plan's ``min_pairs``, or a
reference whose spread at the targets is below ``min_reference_sd`` (a degenerate
truth, such as the exact tangential acceleration of constant-speed strokes).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from ...signals.inference import pool
from .plan import Claim, Plan

#: columns of a unit's series (one row per unit and rate)
SERIES_COLUMNS = ["unit", "name", "source", "scope", "n_seeds", "rate", "value", "low", "high", "n_pairs"]


def units(table: pd.DataFrame, sources: Mapping[str, str] | None = None) -> pd.DataFrame:
    """``table`` with ``unit`` (its ``family``, else the gesture), ``seed`` (0 when
    absent), ``name`` (the family's or recording's name) and ``source``.

    ``source`` is the table's own, else ``sources[gesture]`` when given, else
    "synthetic" for gestures with rows against the exact ground truth and
    "recorded" for the others; missing values are filled the same way.

    Parameters
    ----------
    table : pandas.DataFrame
        Rows with a ``gesture`` column.
    sources : mapping or None
        ``{gesture: "synthetic" or "recorded"}``.

    Returns
    -------
    pandas.DataFrame
        A copy.
    """
    t = table.copy()
    t["unit"] = t["family"].fillna(t["gesture"]) if "family" in t.columns else t["gesture"]
    t["seed"] = t["seed"].fillna(0) if "seed" in t.columns else 0
    if sources is None:
        exact = set(t.loc[t["reference"] == "exact", "gesture"]) if "reference" in t.columns else set()
        sources = {g: "synthetic" for g in exact}
    inferred = t["gesture"].map(lambda g: sources.get(g, "recorded"))
    t["source"] = t["source"].fillna(inferred) if "source" in t.columns else inferred
    stem = t["unit"].astype(str).str.replace(r"-[0-9.]+mm$", "", regex=True)
    t["name"] = t["name"].fillna(stem) if "name" in t.columns else stem
    return t


def _trusted(rows: pd.DataFrame, plan: Plan) -> pd.Series:
    ok = rows["n_used"] >= plan.min_pairs
    if "ref_sd" in rows:
        ok &= rows["ref_sd"].fillna(np.inf) >= plan.min_reference_sd
    return ok & np.isfinite(rows["pearson"])


def _per_gesture(t: pd.DataFrame, claim: Claim, plan: Plan) -> pd.DataFrame:
    """One row per gesture and rate (or one per gesture for a drop): value, low, high, n_pairs."""
    lo, hi = claim.rates
    if claim.statistic == "kappa_w":
        d = t[np.isclose(t["rate"], lo)]
        # the block bootstrap's interval of the kappa (a table without one: the point)
        low = d["kappa_low"].fillna(d["kappa_w"]) if "kappa_low" in d else d["kappa_w"]
        high = d["kappa_high"].fillna(d["kappa_w"]) if "kappa_high" in d else d["kappa_w"]
        return d.assign(value=d["kappa_w"], low=low, high=high, n_pairs=d["n_used"])
    ok = _trusted(t, plan)
    d = t.assign(value=t["pearson"].where(ok), low=t["ci_low"].where(ok), high=t["ci_high"].where(ok),
                 n_pairs=t["n_used"])
    if claim.statistic == "pearson":
        return d[(d["rate"] >= lo - 1e-9) & (d["rate"] <= hi + 1e-9)]
    rows = []
    for _, g in d.groupby("gesture", sort=False):
        g = g.sort_values("rate")
        r, a, b = (g[c].to_numpy() for c in ("value", "low", "high"))
        starts = np.flatnonzero((g["rate"].to_numpy()[:-1] >= lo - 1e-9) & (g["rate"].to_numpy()[:-1] <= hi + 1e-9))
        drops = r[starts] - r[starts + 1]
        if not len(starts) or not np.isfinite(drops).any():
            k, value, low, high = None, np.nan, np.nan, np.nan
        else:
            k = starts[int(np.nanargmax(drops))]
            value, low, high = r[k] - r[k + 1], a[k] - b[k + 1], b[k] - a[k + 1]
        first = g.iloc[0]
        rows.append({**first.to_dict(), "rate": float(g["rate"].iloc[k]) if k is not None else np.nan,
                     "value": value, "low": low, "high": high, "n_pairs": int(g["n_pairs"].min())})
    return pd.DataFrame(rows, columns=list(d.columns))


def series(table: pd.DataFrame, claim: Claim, plan: Plan, *, method: str, reference: str,
           level: float = 0.95) -> pd.DataFrame:
    """Each unit's value of a claim's statistic at each of its rates, with an interval.

    Parameters
    ----------
    table : pandas.DataFrame
        The correlations (statistics ``pearson``, ``drop``) or the segmentation
        (``kappa_w``), with the columns of :func:`units` or the gesture's tags.
    claim : Claim
    plan : Plan
        For ``min_pairs``, ``min_reference_sd`` and the units' scopes.
    method, reference : str
        The method judged and the reference (the segmentation has only the estimate).
    level : float
        Coverage of a family's t interval over its seeds.

    Returns
    -------
    pandas.DataFrame
        :data:`SERIES_COLUMNS`; a drop has one row per unit (``rate``: where it starts).
    """
    t = units(table)
    t = t[t["method"] == method]
    if claim.statistic != "kappa_w":
        t = t[(t["measure"] == claim.measure) & (t["reference"] == reference)]
    d = _per_gesture(t, claim, plan)
    rows = []
    for unit, g in d.groupby("unit", sort=False):
        first = g.iloc[0]
        base = {"unit": unit, "name": first["name"], "source": first["source"],
                "scope": plan.scope(first["name"], first["source"]), "n_seeds": int(g["seed"].nunique())}
        if base["n_seeds"] == 1:
            rows += [{**base, **{c: r[c] for c in ("rate", "value", "low", "high", "n_pairs")}}
                     for _, r in g.iterrows()]
            continue
        # a drop is one value per seed (where it starts may differ); the others, one per rate
        groups = [(np.nan, g)] if claim.statistic == "drop" else g.groupby("rate", sort=True)
        for key, s in groups:
            p = pool(s["value"], threshold=claim.threshold, level=level, correlation=claim.statistic == "pearson")
            rate = float(s["rate"].median()) if claim.statistic == "drop" else float(key)
            rows.append({**base, "rate": rate, "value": p.value, "low": p.low, "high": p.high,
                         "n_pairs": int(s["n_pairs"].min())})
    return pd.DataFrame(rows, columns=SERIES_COLUMNS)
