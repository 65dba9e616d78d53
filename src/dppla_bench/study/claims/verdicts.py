"""Verdicts: per unit (the tallies), per claim over the domain (the primary endpoints),
and the exact method against each baseline (the paired comparisons).

- A **unit's verdict** reads its interval at every rate of the claim
  (:meth:`~.plan.Claim.verdict`, :meth:`~.plan.Claim.combine`): n/a if any rate is
  n/a, exceeded if every rate exceeds, reproduced if every rate reproduces (or
  exceeds), contradicted if some rate's interval lies wholly below the threshold,
  inconclusive otherwise (an intersection-union test: the claim holds at every rate
  or it does not). Uncorrected: the tallies describe.
- A claim's **primary endpoint** pools its domain's units (a generator counts once)
  at each rate: the pooled value with a t interval over units, and the one-sided p
  value of ``statistic <= level - tolerance``; the claim's p is the largest over its
  rates, its value the one at that (worst) rate. The p values of the claims are
  corrected together (one-sided Holm at ``alpha / 2`` by default), each claim's
  intervals widened to the matching level, and the verdict is read off those
  corrected intervals at every rate of the claim, as a unit's is. Beside it: the
  rates of the whole grid where the claim holds, the gap between targets at the
  worst rate and, for a drop, where the fall happens against its plateau.
- The **secondary endpoints** repeat the primary ones on subsets of the units
  (recordings only, synthetic only, leave one unit out, the length checks).
- A **comparison** is the paired difference exact - baseline (or baseline - exact
  for an error, so that positive always favours the exact method), per unit and
  pooled over the units: the correlations on the same bootstrap windows, at each
  rate of ``plan.comparison_rates`` and averaged over each claim's rates; the
  applications by gesture (no windows) at ``plan.applications_rate``; on the
  domain's units and, apart, on the controls'. Corrected within its family (one
  per domain and rate, one per domain over the claims' rates), its outcome is
  ``better``, ``worse`` or ``no difference``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace

import numpy as np
import pandas as pd

from ...signals.inference import adjust, corrected_levels, pool
from .plan import HOLDS, VERDICTS, Claim, Plan
from .units import SERIES_COLUMNS, series, units

VERDICT_COLUMNS = [
    "unit", "name", "scope", "source", "n_seeds", "claim", "reference", "reading", "verdict", "at", "value",
    "low", "high", "n_pairs", "holds_at",
]
PRIMARY_COLUMNS = [
    "claim", "paper", "reading", "reference", "verdict", "n_units", "units", "at", "value", "low", "high",
    "corrected_low", "corrected_high", "p", "p_adjusted", "correction", "level", "threshold", "holds_at",
    "gap_samples",
    "fall_at", "plateau", "fall_value", "fall_drop", "fall_low", "fall_high",
]
#: the secondary tables: the primary endpoints on a subset of the units (its name first)
SECONDARY_COLUMNS = ["subset", *PRIMARY_COLUMNS]
COMPARISON_COLUMNS = [
    "domain", "test_family", "statistic", "baseline", "reference", "rates", "paired_on", "n_units", "advantage", "low",
    "high", "corrected_low", "corrected_high", "p", "p_adjusted", "outcome",
]
#: which way each application statistic is better (an error is better when lower)
HIGHER_IS_BETTER = {"kappa_w": True, "f1_target": True, "share_same": True, "joint_rmse_deg": False,
                    "joint_rmse_deg_aligned": False, "endpoint_rmse_targets": False}


def rate_ranges(rates: Sequence[float], grid: Sequence[float]) -> str:
    """The rates of ``grid`` in ``rates`` as runs of neighbours, e.g. ``0.50-0.90, 0.95``.

    Parameters
    ----------
    rates : sequence of float
        The rates where something holds.
    grid : sequence of float
        Every rate of the study, in order (a run joins neighbours of the grid).

    Returns
    -------
    str
        ``"none"`` when no rate holds.
    """
    g = sorted(float(r) for r in grid)
    on = [any(np.isclose(r, x) for x in rates) for r in g]
    runs, k = [], 0
    while k < len(g):
        if not on[k]:
            k += 1
            continue
        j = k
        while j + 1 < len(g) and on[j + 1]:
            j += 1
        runs.append(f"{g[k]:.2f}" if j == k else f"{g[k]:.2f}-{g[j]:.2f}")
        k = j + 1
    return ", ".join(runs) or "none"


def _unit_verdict(claim: Claim, s: pd.DataFrame) -> dict:
    verdict = claim.combine([claim.verdict(lo, hi) for lo, hi in zip(s["low"], s["high"])])
    worst = s.loc[s["low"].idxmin()] if s["low"].notna().any() else s.iloc[0]
    return {"verdict": verdict, "at": worst["rate"], "value": worst["value"], "low": worst["low"],
            "high": worst["high"], "n_pairs": int(s["n_pairs"].min()) if s["n_pairs"].notna().any() else 0}


def _claim_series(claim: Claim, corr: pd.DataFrame, seg: pd.DataFrame | None, plan: Plan, method: str,
                  reference: str, level: float) -> pd.DataFrame:
    if claim.statistic == "kappa_w":
        if seg is None or reference != plan.reference:
            return pd.DataFrame(columns=SERIES_COLUMNS)
        return series(seg, claim, plan, method=method, reference=reference, level=level)
    return series(corr, claim, plan, method=method, reference=reference, level=level)


def _grid(table: pd.DataFrame | None) -> list[float]:
    """The rates of a table, in order."""
    if table is None or not len(table) or "rate" not in table:
        return []
    return sorted({round(float(r), 4) for r in table["rate"].dropna()})


def _grid_series(claim: Claim, corr: pd.DataFrame, seg: pd.DataFrame | None, plan: Plan, method: str,
                 reference: str, level: float) -> tuple[pd.DataFrame, list[float]]:
    """Each unit's statistic at every rate of the study's grid, and the grid.

    A drop is the one-step drop from each rate of the grid to the next (``rate``:
    where it starts); a kappa, the codings' agreement at each rate of the
    segmentation table.
    """
    if claim.statistic == "kappa_w":
        grid = _grid(seg)
        parts = [_claim_series(replace(claim, rates=(r, r)), corr, seg, plan, method, reference, level)
                 for r in grid]
    elif claim.statistic == "drop":
        grid = _grid(corr)
        parts = [_claim_series(replace(claim, rates=(r, r)), corr, seg, plan, method, reference, level)
                 for r in grid[:-1]]
    else:
        grid = _grid(corr)
        parts = [_claim_series(replace(claim, rates=(grid[0], grid[-1])), corr, seg, plan, method, reference,
                               level)] if grid else []
    parts = [p for p in parts if len(p)]
    out = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=SERIES_COLUMNS)
    return out, grid


def unit_verdicts(corr: pd.DataFrame, seg: pd.DataFrame | None, plan: Plan, *, method: str,
                  references: tuple[str, ...] = ("estimated", "exact"), level: float = 0.95) -> pd.DataFrame:
    """Every unit's verdict of every claim, against each reference.

    Parameters
    ----------
    corr, seg : pandas.DataFrame
        The study's correlation and segmentation tables (``seg`` may be None).
    plan : Plan
    method : str
        The method judged (the exact one).
    references : tuple of str
    level : float
        Coverage of a family's interval over its seeds.

    Returns
    -------
    pandas.DataFrame
        :data:`VERDICT_COLUMNS`, the domain's units first, then the length checks;
        ``holds_at``: the rates of the study's grid where the unit's own interval
        clears the claim's threshold (:func:`rate_ranges`).
    """
    rows = []
    for claim in plan.claims.values():
        for ref in references:
            s_all = _claim_series(claim, corr, seg, plan, method, ref, level)
            if not len(s_all):
                continue
            g_all, grid = _grid_series(claim, corr, seg, plan, method, ref, level)
            for unit, s in s_all.groupby("unit", sort=False):
                first = s.iloc[0]
                g = g_all[g_all["unit"] == unit]
                holds = [r for r, lo, hi in zip(g["rate"], g["low"], g["high"]) if claim.verdict(lo, hi) in HOLDS]
                rows.append({"unit": unit, **{c: first[c] for c in ("name", "scope", "source", "n_seeds")},
                             "claim": claim.id, "reference": ref, "reading": claim.describe(),
                             **_unit_verdict(claim, s), "holds_at": rate_ranges(holds, grid)})
    out = pd.DataFrame(rows, columns=VERDICT_COLUMNS)
    order = {"domain": 0, "length": 1, "control": 2, "other": 3}
    return out.sort_values("scope", key=lambda c: c.map(order), kind="stable").reset_index(drop=True)


def _pool_rows(s: pd.DataFrame, claim: Claim, level: float, by_rate: bool) -> pd.DataFrame:
    """The units pooled at each rate (or, for a claim's drop, all together)."""
    rows = []
    groups = s.groupby("rate", sort=True) if by_rate else [(np.nan, s)]
    for rate, g in groups:
        single = (float(g["low"].iloc[0]), float(g["high"].iloc[0])) if len(g) == 1 else None
        p = pool(g["value"], threshold=claim.threshold, level=level, correlation=claim.statistic == "pearson",
                 single=single)
        rows.append({"at": rate if by_rate else float(g["rate"].median()), "value": p.value,
                     "low": p.low, "high": p.high, "p": p.p, "n_units": p.n_units})
    return pd.DataFrame(rows, columns=["at", "value", "low", "high", "p", "n_units"])


def _fall(curve: pd.DataFrame, claim: Claim, level: float) -> dict:
    """Where the pooled r first falls below its plateau by more than the drop's threshold.

    The plateau before rate ``k`` of the grid is the median pooled r over the rates
    before it; the fall is the first ``k`` whose pooled r is below that plateau less
    ``claim.threshold``. ``fall_drop`` pools each unit's own plateau (the median of
    its r over the same rates) less its r at the fall, with a t interval over units.
    """
    out = dict.fromkeys(("fall_at", "plateau", "fall_value", "fall_drop", "fall_low", "fall_high"), np.nan)
    if not len(curve):
        return out
    pooled = _pool_rows(curve, replace(claim, statistic="pearson"), level, by_rate=True)
    rates, r = pooled["at"].to_numpy(float), pooled["value"].to_numpy(float)
    out["plateau"] = float(np.nanmedian(r)) if np.isfinite(r).any() else np.nan
    for k in range(1, len(r)):
        before = r[:k][np.isfinite(r[:k])]
        if len(before) and np.isfinite(r[k]) and r[k] < np.median(before) - claim.threshold:
            wide = curve.pivot_table(index="unit", columns="rate", values="value", aggfunc="mean",
                                     dropna=False).reindex(columns=rates)
            drops = wide[list(rates[:k])].median(axis=1) - wide[rates[k]]
            p = pool(drops, threshold=claim.threshold, level=level, correlation=False)
            out.update(fall_at=float(rates[k]), plateau=float(np.median(before)), fall_value=float(r[k]),
                       fall_drop=p.value, fall_low=p.low, fall_high=p.high)
            break
    return out


def _gap_samples(corr: pd.DataFrame, gestures: pd.DataFrame | None, method: str, rate: float,
                 kept: set) -> float:
    """The median over the kept units' gestures of the mean gap between targets (samples) at a rate."""
    if gestures is None or "n_samples" not in gestures or not np.isfinite(rate) or "n_targets" not in corr:
        return np.nan
    t = units(corr)
    t = t[(t["method"] == method) & np.isclose(t["rate"], rate) & t["unit"].isin(kept)]
    t = t.drop_duplicates("gesture")
    n = t["gesture"].map(gestures.drop_duplicates("gesture").set_index("gesture")["n_samples"])
    gap = (n.astype(float) - 1) / (t["n_targets"].astype(float) - 1)
    gap = gap[np.isfinite(gap)]
    return float(np.median(gap)) if len(gap) else np.nan


def _frames(corr: pd.DataFrame, seg: pd.DataFrame | None, plan: Plan, method: str) -> dict[str, dict]:
    """Per claim, every unit's series: over the claim's rates, over the grid and (a drop) r over the grid."""
    level = 1 - plan.alpha
    out = {}
    for claim in plan.claims.values():
        own = _claim_series(claim, corr, seg, plan, method, plan.reference, level)
        grid, rates = _grid_series(claim, corr, seg, plan, method, plan.reference, level)
        curve = pd.DataFrame(columns=SERIES_COLUMNS)
        if claim.statistic == "drop" and rates:
            curve = _claim_series(replace(claim, statistic="pearson", rates=(rates[0], rates[-1])), corr, seg,
                                  plan, method, plan.reference, level)
        out[claim.id] = {"own": own, "grid": grid, "rates": rates, "curve": curve}
    return out


#: which units a table judges: a mask of a series' rows
Keep = Callable[[pd.DataFrame], "pd.Series[bool]"]


def _in_domain(s: pd.DataFrame) -> pd.Series:
    return s["scope"] == "domain"


def _judge(frames: Mapping[str, dict], corr: pd.DataFrame, gestures: pd.DataFrame | None, plan: Plan,
           method: str, keep: Keep) -> pd.DataFrame:
    level = 1 - plan.alpha
    rows, kept = [], {}
    for claim in plan.claims.values():
        f = frames[claim.id]
        s = f["own"][keep(f["own"])] if len(f["own"]) else f["own"]
        row = {"claim": claim.id, "paper": claim.paper, "reading": claim.describe(), "reference": plan.reference,
               "correction": plan.correction, "threshold": claim.threshold,
               "units": ", ".join(dict.fromkeys(s["unit"])) if len(s) else ""}
        if not len(s):
            rows.append({**row, "verdict": "n/a", "n_units": 0, "p": np.nan, "holds_at": "none"})
            continue
        at = _pool_rows(s, claim, level, by_rate=claim.statistic != "drop")
        k = int(at["p"].fillna(np.inf).idxmax()) if at["p"].notna().any() else 0
        kept[claim.id] = (s, k)
        row.update({"n_units": int(at["n_units"].min()), "at": at["at"].iloc[k], "value": at["value"].iloc[k],
                    "low": at["low"].iloc[k], "high": at["high"].iloc[k],
                    "p": float(at["p"].max()) if at["p"].notna().all() else np.nan})
        rows.append(row)
    out = pd.DataFrame(rows).reindex(columns=PRIMARY_COLUMNS)
    # one-sided tests at alpha / 2: the corrected two-sided intervals at the matching levels
    out["p_adjusted"] = adjust(out["p"], plan.correction)
    out["level"] = corrected_levels(out["p"], plan.alpha, plan.correction, one_sided=True)
    out["verdict"] = out["verdict"].astype(object)
    out["holds_at"] = out["holds_at"].astype(object)
    for i, r in out.iterrows():
        if r["claim"] not in kept:
            continue
        claim, f = plan.claims[r["claim"]], frames[r["claim"]]
        s, k = kept[r["claim"]]
        wide = _pool_rows(s, claim, float(r["level"]), by_rate=claim.statistic != "drop")
        out.loc[i, ["corrected_low", "corrected_high"]] = [wide["low"].iloc[k], wide["high"].iloc[k]]
        out.at[i, "verdict"] = claim.combine([claim.verdict(lo, hi) for lo, hi in zip(wide["low"], wide["high"])])
        g = f["grid"][keep(f["grid"])] if len(f["grid"]) else f["grid"]
        on_grid = _pool_rows(g, claim, float(r["level"]), by_rate=True) if len(g) else g
        holds = [a for a, lo, hi in zip(on_grid["at"], on_grid["low"], on_grid["high"])
                 if claim.verdict(lo, hi) in HOLDS] if len(g) else []
        out.at[i, "holds_at"] = rate_ranges(holds, f["rates"] if claim.statistic != "drop" else f["rates"][:-1])
        units_kept = set(s["unit"])
        out.loc[i, "gap_samples"] = _gap_samples(corr, gestures, method, float(r["at"]), units_kept)
        if claim.statistic == "drop":
            c = f["curve"][keep(f["curve"])] if len(f["curve"]) else f["curve"]
            fall = _fall(c, claim, level)
            out.loc[i, list(fall)] = list(fall.values())
    return out


def primary_endpoints(corr: pd.DataFrame, seg: pd.DataFrame | None, plan: Plan, *, method: str,
                      gestures: pd.DataFrame | None = None) -> pd.DataFrame:
    """Each claim judged on its domain: the pooled statistic at its worst rate, corrected.

    The claim's p value is the largest over its rates (the worst rate); the p values
    of the claims are corrected together (one-sided, :func:`corrected_levels`), and
    the verdict is read off the corrected intervals at every rate of the claim
    (:meth:`Claim.verdict`, :meth:`Claim.combine`).

    Parameters
    ----------
    corr, seg : pandas.DataFrame
        As in :func:`unit_verdicts`.
    plan : Plan
    method : str
        The method judged.
    gestures : pandas.DataFrame, optional
        ``tables/gestures.csv`` (``n_samples``), for the gap between targets.

    Returns
    -------
    pandas.DataFrame
        :data:`PRIMARY_COLUMNS`, one row per claim: besides the verdict, ``holds_at``
        (the rates of the whole grid where the corrected lower bound clears the
        threshold; for a drop, the rates it starts from), ``gap_samples`` (the median
        over the domain's gestures of the mean gap between targets, in samples, at
        the worst rate; NaN without ``gestures``) and, for a drop, its shape:
        ``fall_at`` (the first rate whose pooled r is below the plateau, the median r
        of the rates before, by more than the drop's threshold), ``plateau``,
        ``fall_value`` (r there) and ``fall_drop`` [``fall_low``, ``fall_high``] (the
        units' plateau less their r there, 95% over units).
    """
    return _judge(_frames(corr, seg, plan, method), corr, gestures, plan, method, _in_domain)


def secondary_endpoints(corr: pd.DataFrame, seg: pd.DataFrame | None, plan: Plan, *, method: str,
                        gestures: pd.DataFrame | None = None) -> pd.DataFrame:
    """The primary endpoints on subsets of the units: is a verdict carried by a few?

    Subsets: the domain's recordings only, its synthetic families only, the domain
    without each of its units in turn (leave one unit out), and the domain with each
    length check in place of its sibling (when the study has it). Each subset is
    corrected on its own.

    Parameters
    ----------
    corr, seg, plan, method, gestures
        As in :func:`primary_endpoints`.

    Returns
    -------
    pandas.DataFrame
        :data:`SECONDARY_COLUMNS`: per subset, the rows of :func:`primary_endpoints`.
    """
    frames = _frames(corr, seg, plan, method)
    own = [f["own"] for f in frames.values() if len(f["own"])]
    seen = pd.concat(own, ignore_index=True) if own else pd.DataFrame(columns=SERIES_COLUMNS)
    dom = seen[seen["scope"] == "domain"].drop_duplicates("unit")
    subsets: list[tuple[str, Keep]] = [
        ("recordings", lambda s: (s["scope"] == "domain") & (s["source"] == "recorded")),
        ("synthetic", lambda s: (s["scope"] == "domain") & (s["source"] == "synthetic")),
    ]
    for u in dom["unit"]:
        subsets.append((f"without {u}", lambda s, u=u: (s["scope"] == "domain") & (s["unit"] != u)))
    checked = set(seen.loc[seen["scope"] == "length", "name"])
    for fam, sibling in plan.lengths.items():
        if fam not in checked:  # not in this study
            continue
        subsets.append((f"{fam} for {sibling}",
                        lambda s, f=fam, b=sibling: ((s["scope"] == "domain") & (s["name"] != b))
                        | ((s["scope"] == "length") & (s["name"] == f))))
    parts = [_judge(frames, corr, gestures, plan, method, keep).assign(subset=name) for name, keep in subsets]
    if not parts:
        return pd.DataFrame(columns=SECONDARY_COLUMNS)
    return pd.concat(parts, ignore_index=True).reindex(columns=SECONDARY_COLUMNS)


#: the comparisons' domains: the label in the table and the units' scope
COMPARISON_DOMAINS = {"domain": "domain", "controls": "control"}
#: the family of the rows averaged over each claim's own rates
CLAIMS_RATES = "claims' rates"


def _in_scope(t: pd.DataFrame, plan: Plan, scope: str) -> pd.DataFrame:
    return t[np.array([plan.scope(n, s) == scope for n, s in zip(t["name"], t["source"])], dtype=bool)]


def _advantage(paired: pd.DataFrame, statistic: str, rates: tuple[float, float], plan: Plan,
               scope: str = "domain") -> pd.DataFrame:
    """Per unit and baseline: the mean over the rates of the paired difference (exact - baseline)."""
    d = units(paired)
    d = d[(d["measure"] == statistic) & (d["reference"] == plan.reference)
          & (d["rate"] >= rates[0] - 1e-9) & (d["rate"] <= rates[1] + 1e-9)]
    d = _in_scope(d, plan, scope)
    per_gesture = d.groupby(["baseline", "unit", "gesture"], sort=False)["diff"].mean().reset_index()
    return per_gesture.groupby(["baseline", "unit"], sort=False)["diff"].mean().reset_index()


def _application_advantage(table: pd.DataFrame, statistic: str, plan: Plan, method: str,
                           scope: str = "domain") -> pd.DataFrame:
    """Per unit and baseline, at the applications' rate: the advantage, by gesture (no windows)."""
    t = units(table)
    t = t[np.isclose(t["rate"], plan.applications_rate)]
    t = _in_scope(t, plan, scope)
    mine = t[t["method"] == method].set_index("gesture")[statistic]
    sign = 1.0 if HIGHER_IS_BETTER[statistic] else -1.0
    rows = []
    units_of = t.drop_duplicates("gesture").set_index("gesture")["unit"]
    for base in plan.baselines:
        theirs = t[t["method"] == base].set_index("gesture")[statistic]
        both = (mine - theirs).dropna() * sign
        for g, v in both.items():
            rows.append({"baseline": base, "unit": units_of[g], "gesture": g, "diff": v})
    if statistic == "f1_target" and "f1_velocity" in t:  # the classical velocity segmentation
        m = t[t["method"] == method].set_index("gesture")
        for g, v in (m["f1_target"] - m["f1_velocity"]).dropna().items():
            rows.append({"baseline": "velocity_segmentation", "unit": m.loc[g, "unit"], "gesture": g,
                         "diff": v})
    d = pd.DataFrame(rows, columns=["baseline", "unit", "gesture", "diff"])
    return d.groupby(["baseline", "unit"], sort=False)["diff"].mean().reset_index()


def _tested(d: pd.DataFrame, baselines: Sequence[str]) -> list[tuple[str, np.ndarray]]:
    """Each baseline's per-unit differences: every baseline of the plan (none: no units), then any other."""
    names = list(dict.fromkeys([*baselines, *d["baseline"]]))
    return [(b, d.loc[d["baseline"] == b, "diff"].to_numpy(float)) for b in names]


def comparisons(paired: pd.DataFrame, seg: pd.DataFrame | None, synth: pd.DataFrame | None, plan: Plan, *,
                method: str) -> pd.DataFrame:
    """The exact method against each baseline, per rate, on the domain and on the controls, corrected.

    Each row is one test: a statistic, a baseline, a rate (or a claim's rates) and a
    domain. Per unit the paired difference (exact - baseline; an error's sign turned,
    so that positive favours the exact method) is pooled over the units with a t
    interval and a two-sided t test (fewer than two units: n/a).

    - Correlations (each pearson claim's measure and the partial curvature) are
      paired on the same bootstrap windows of a gesture (``paired.csv``), at every
      rate of ``plan.comparison_rates`` (``test_family`` ``rate 0.90``) and, averaged
      over each claim's own rates per unit, in the family of tests ``claims' rates``.
    - The applications (segmentation, synthesis) are paired by gesture at
      ``plan.applications_rate``, with no windows (one value per gesture and method),
      in the family of that rate.
    - ``domain``: ``domain`` (the units of the domain) or ``controls`` (the units of
      ``plan.controls``, reported apart).
    - An application statistic and baseline of ``plan.not_compared`` are no test and
      are left out, from the table and from the correction of their family.

    The correction (``plan.correction``) runs within each family of tests, ``(domain,
    test_family)``: one per rate and one over the claims' rates, the controls' families
    apart from the domain's; each interval is widened to its family's corrected level.

    Parameters
    ----------
    paired : pandas.DataFrame
        The paired differences of the correlations (``tables/paired.csv``).
    seg, synth : pandas.DataFrame or None
        The segmentation and synthesis tables.
    plan : Plan
    method : str
        The exact method.

    Returns
    -------
    pandas.DataFrame
        :data:`COMPARISON_COLUMNS`; ``paired_on`` is ``windows`` (the correlations)
        or ``gestures`` (the applications).
    """
    level = 1 - plan.alpha
    pearson = [c for c in plan.claims.values() if c.statistic == "pearson"]
    curv = next((c for c in pearson if c.measure == "curvature"), None)
    stats_ = [(c.measure, c.rates) for c in pearson]
    if curv is not None:
        stats_.append(("curvature_given_speed", curv.rates))
    measures = list(dict.fromkeys(s for s, _ in stats_))
    app_rate = f"{plan.applications_rate:.2f}"
    rows = []
    for label, scope in COMPARISON_DOMAINS.items():
        parts = []
        for rate in plan.comparison_rates:
            for statistic in measures:
                parts.append((f"rate {rate:.2f}", statistic, f"{rate:.2f}", "windows",
                              _advantage(paired, statistic, (rate, rate), plan, scope)))
        for statistic, rates in stats_:
            parts.append((CLAIMS_RATES, statistic, f"{rates[0]:.2f}-{rates[1]:.2f}", "windows",
                          _advantage(paired, statistic, rates, plan, scope)))
        for table, names in ((seg, plan.segmentation), (synth, plan.synthesis)):
            for statistic in names if table is not None and len(table) else ():
                parts.append((f"rate {app_rate}", statistic, app_rate, "gestures",
                              _application_advantage(table, statistic, plan, method, scope)))
        for family, statistic, rates, on, d in parts:
            # an empty part is dropped, but the domain's correlations keep a row at every comparison rate
            if d.empty and not (label == "domain" and on == "windows" and family != CLAIMS_RATES):
                continue
            for base, values in _tested(d, plan.baselines):
                if on == "gestures" and base in plan.not_compared.get(statistic, ()):
                    continue  # no test of the method (the plan says why)
                p = pool(values, threshold=0.0, level=level, correlation=False)
                two_sided = 2 * min(p.p, 1 - p.p) if np.isfinite(p.p) else np.nan
                rows.append({"domain": label, "test_family": family, "statistic": statistic, "baseline": base,
                             "reference": plan.reference, "rates": rates, "paired_on": on,
                             "n_units": p.n_units,
                             "advantage": p.value, "low": p.low, "high": p.high, "p": two_sided,
                             "_values": values})
    out = pd.DataFrame(rows)
    if out.empty:
        return pd.DataFrame(columns=COMPARISON_COLUMNS)
    out["corrected_low"] = np.nan
    out["corrected_high"] = np.nan
    out["p_adjusted"] = np.nan
    for _, idx in out.groupby(["domain", "test_family"], sort=False).groups.items():
        f = out.loc[idx]
        levels = corrected_levels(f["p"], plan.alpha, plan.correction)
        bounds = [pool(v, threshold=0.0, level=float(w), correlation=False)
                  for v, w in zip(f["_values"], levels)]
        out.loc[idx, "corrected_low"] = [b.low for b in bounds]
        out.loc[idx, "corrected_high"] = [b.high for b in bounds]
        out.loc[idx, "p_adjusted"] = adjust(f["p"], plan.correction)
    out = out.drop(columns="_values")
    out["outcome"] = np.where(~np.isfinite(out["p_adjusted"].astype(float)), "n/a",
                              np.where(out["p_adjusted"] >= plan.alpha, "no difference",
                                       np.where(out["advantage"] > 0, "better", "worse")))
    return out.reindex(columns=COMPARISON_COLUMNS)


def tallies(verdicts: pd.DataFrame, scope: str = "domain",
            reference: str | None = None) -> Mapping[str, Mapping[str, int]]:
    """``{claim: {verdict: count}}`` of the units of one scope.

    Parameters
    ----------
    verdicts : pandas.DataFrame
        :func:`unit_verdicts`.
    scope : str
    reference : str, optional
        Only this reference.

    Returns
    -------
    dict
    """
    v = verdicts[verdicts["scope"] == scope]
    if reference is not None:
        v = v[v["reference"] == reference]
    out = {}
    for claim, g in v.groupby("claim", sort=False):
        c = g["verdict"].value_counts()
        out[claim] = {k: int(c.get(k, 0)) for k in VERDICTS}
    return out


#: columns of the domain's curves (:func:`domain_curves`)
CURVE_COLUMNS = ["method", "measure", "rate", "value", "low", "high", "n_units"]


def domain_curves(corr: pd.DataFrame, paired: pd.DataFrame, plan: Plan, *,
                  methods: tuple[str, ...]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Each method's correlation pooled over the domain at every rate, and the paired differences.

    Parameters
    ----------
    corr, paired : pandas.DataFrame
        The study's correlation and paired-difference tables.
    plan : Plan
    methods : tuple of str
        The methods drawn (the exact one and the baselines).

    Returns
    -------
    curves : pandas.DataFrame
        :data:`CURVE_COLUMNS`: per method, measure and rate, the pooled r with its 95%
        t interval over units.
    differences : pandas.DataFrame
        The same columns for ``r(exact) - r(baseline)`` (``method`` is the baseline).
    """
    level = 1 - plan.alpha
    pearson = {c.measure: c for c in plan.claims.values() if c.statistic == "pearson"}
    if "curvature" in pearson:
        pearson["curvature_given_speed"] = replace(pearson["curvature"], measure="curvature_given_speed")
    rates = (float(corr["rate"].min()), float(corr["rate"].max())) if len(corr) else (0.0, 1.0)
    rows, diffs = [], []
    for measure, claim in pearson.items():
        whole = replace(claim, rates=rates)
        for m in methods:
            s = series(corr, whole, plan, method=m, reference=plan.reference, level=level)
            s = s[s["scope"] == "domain"]
            for rate, g in s.groupby("rate", sort=True):
                p = pool(g["value"], threshold=claim.threshold, level=level,
                         single=(float(g["low"].iloc[0]), float(g["high"].iloc[0])) if len(g) == 1 else None)
                rows.append({"method": m, "measure": measure, "rate": rate, "value": p.value, "low": p.low,
                             "high": p.high, "n_units": p.n_units})
        d = units(paired)
        d = d[(d["measure"] == measure) & (d["reference"] == plan.reference)]
        d = d.assign(scope=[plan.scope(n, s) for n, s in zip(d["name"], d["source"])])
        d = d[d["scope"] == "domain"].groupby(["baseline", "rate", "unit"], sort=False)["diff"].mean()
        for (base, rate), g in d.reset_index().groupby(["baseline", "rate"], sort=True):
            p = pool(g["diff"], threshold=0.0, level=level, correlation=False)
            diffs.append({"method": base, "measure": measure, "rate": rate, "value": p.value, "low": p.low,
                          "high": p.high, "n_units": p.n_units})
    return pd.DataFrame(rows, columns=CURVE_COLUMNS), pd.DataFrame(diffs, columns=CURVE_COLUMNS)


def read_back(table: pd.DataFrame) -> pd.DataFrame:
    """A verdict table as read from its CSV: "n/a" verdicts and outcomes restored.

    ``pandas.read_csv`` reads the text "n/a" as a missing value; the verdict and
    outcome columns are words, never missing, and ``holds_at`` is text ("none" where
    the claim holds at no rate).

    Parameters
    ----------
    table : pandas.DataFrame

    Returns
    -------
    pandas.DataFrame
        A copy.
    """
    t = table.copy()
    for col in ("verdict", "outcome", "study_verdict"):
        if col in t:
            t[col] = t[col].fillna("n/a").astype(str)
    if "holds_at" in t:
        t["holds_at"] = t["holds_at"].fillna("none").astype(str)
    return t
