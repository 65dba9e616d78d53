"""The sensitivity of the primary verdicts to filtering, noise and differentiation.

For every value of the shipped sweeps (``config/sweeps/``: the low-pass cut-off, the
noise level of the synthetic gestures, the differentiation), the primary endpoints
are recomputed on the domain's gestures with that value: the gestures made and
filtered, their kinematics estimated, the exact method's targets selected, the
correlations and the segmentation computed and the claims judged, all by the
study's own functions, in one job per sweep (what a value does not change is made
once). The bootstrap is left out (the primary endpoints pool the units with a t
interval; a domain of a single unit keeps a short bootstrap) and the per-seed work
is coarsened to the first seeds of each family (``sensitivity.seeds``). The table
says which verdicts differ from the study's.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import pandas as pd

from ...methods import exact_method
from .. import claims
from ..pipeline.stages import entries, run_gesture

#: columns of the sensitivity table
SENSITIVITY_COLUMNS = ["sweep", "key", "value", "claim", "verdict", "study_verdict", "flipped", "at", "pooled",
                       "low", "high", "p_adjusted", "n_units"]


def domain_entries(conf: Mapping[str, Any], seeds: int | None = None) -> dict[str, dict[str, Any]]:
    """The gestures of a run's config that belong to its plan's domain.

    Parameters
    ----------
    conf : mapping
        A run's config.
    seeds : int, optional
        Keep only the first ``seeds`` seeds of each synthetic family (all by default).

    Returns
    -------
    dict
        ``{gesture id: entry}``.
    """
    plan = claims.load_plan(conf["plan"])
    out, kept = {}, {}
    for g, e in entries(conf).items():
        if plan.scope(e["spec"]["name"], e["source"]) != "domain":
            continue
        n = kept.get(e["family"], 0)
        if seeds is not None and e["type"] == "synthetic" and n >= seeds:
            continue
        kept[e["family"]] = n + 1
        out[g] = e
    return out


def one_method(conf: Mapping[str, Any], method: str, *, n_resamples: int | None = None) -> dict[str, Any]:
    """A run's config narrowed to one selection method (no baseline), and its bootstrap's
    resamples set: what the primary endpoints of that method read.

    Parameters
    ----------
    conf : mapping
        A run's config.
    method : str
        A method of ``conf["methods"]``.
    n_resamples : int, optional
        The bootstrap's resamples (the config's own by default).

    Returns
    -------
    dict
    """
    boot = dict(conf["bootstrap"]) if n_resamples is None else dict(conf["bootstrap"], n_resamples=int(n_resamples))
    return {**conf, "methods": {method: conf["methods"][method]}, "bootstrap": boot,
            "plan": {**conf["plan"], "baselines": []}}


def primary_of(conf: Mapping[str, Any], *, n_resamples: int = 0, seeds: int | None = None,
               cache: dict[str, Any] | None = None) -> pd.DataFrame:
    """The primary endpoints of one config, recomputed on its domain's gestures.

    Each gesture goes through the study's own stages in process
    (:func:`~dppla_bench.study.pipeline.stages.run_gesture`), for the exact method only.

    Parameters
    ----------
    conf : mapping
        A run's whole config (the value of a sweep applied).
    n_resamples : int
        Bootstrap resamples per correlation (the pooled endpoints need none; a
        domain of one unit uses them).
    seeds : int, optional
        The first seeds of each family only (the per-seed work coarsened).
    cache : dict, optional
        The stages' results already made for another value (keyed by everything they
        depend on), reused and filled.

    Returns
    -------
    pandas.DataFrame
        :data:`dppla_bench.study.claims.PRIMARY_COLUMNS`.
    """
    cache = {} if cache is None else cache
    method = exact_method()
    narrow = one_method(conf, method, n_resamples=n_resamples)
    corr, seg = [], []
    for gid in domain_entries(conf, seeds):
        tables = run_gesture(narrow, gid, upto="analysis", cache=cache)["analysis"]
        corr.append(tables["correlations"])
        seg.append(tables["segmentation"])
    plan = claims.load_plan(conf["plan"])
    return claims.primary_endpoints(pd.concat(corr, ignore_index=True), pd.concat(seg, ignore_index=True), plan,
                                    method=method)


def sensitivity_rows(values: Sequence[Mapping[str, Any]], *, sweep: str, n_resamples: int = 0,
                     seeds: int | None = None) -> pd.DataFrame:
    """The primary verdicts of every value of one sweep, one row per value and claim.

    The values are run one after the other in one process, so that what a value
    does not change (a recording in the noise sweep, the gestures and targets in the
    differentiation sweep) is made once.

    Parameters
    ----------
    values : sequence of mapping
        ``{"labels": {key: label}, "config": the run's config}`` per value.
    sweep : str
        The sweep's name.
    n_resamples, seeds
        As in :func:`primary_of`.

    Returns
    -------
    pandas.DataFrame
        :data:`SENSITIVITY_COLUMNS` (``study_verdict``, ``flipped`` left empty:
        :func:`flips` fills them).
    """
    cache: dict[str, Any] = {}
    parts = []
    for v in values:
        p = primary_of(v["config"], n_resamples=n_resamples, seeds=seeds, cache=cache)
        parts.append(pd.DataFrame({
            "sweep": sweep, "key": ", ".join(v["labels"]), "value": ", ".join(str(x) for x in v["labels"].values()),
            "claim": p["claim"], "verdict": p["verdict"], "study_verdict": "", "flipped": False, "at": p["at"],
            "pooled": p["value"], "low": p["corrected_low"], "high": p["corrected_high"],
            "p_adjusted": p["p_adjusted"], "n_units": p["n_units"]}, columns=SENSITIVITY_COLUMNS))
    return pd.concat(parts, ignore_index=True)


def flips(table: pd.DataFrame, primary: pd.DataFrame) -> pd.DataFrame:
    """The sensitivity table with the study's own verdict beside each value's.

    Parameters
    ----------
    table : pandas.DataFrame
        Rows of :func:`sensitivity_rows`.
    primary : pandas.DataFrame
        The study's primary endpoints.

    Returns
    -------
    pandas.DataFrame
    """
    study = claims.read_back(primary).set_index("claim")["verdict"]
    t = claims.read_back(table)
    t["study_verdict"] = t["claim"].map(study).fillna("")
    t["flipped"] = t["verdict"] != t["study_verdict"]
    return t


def sensitivity_line(table: pd.DataFrame) -> str:
    """One line for the summary: how many verdicts flip, and which.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`flips` of every value.

    Returns
    -------
    str
    """
    if table.empty:
        return "- Sensitivity: not computed."
    n_values = table.groupby(["sweep", "value"]).ngroups
    flipped = table[table["flipped"]]
    which = "; ".join(f"{r['claim']} at {r['key']}={r['value']} ({r['study_verdict']} -> {r['verdict']})"
                      for _, r in flipped.iterrows()) or "none"
    sweeps = ", ".join(dict.fromkeys(table["sweep"]))
    return (f"- Sensitivity ({sweeps}: {n_values} values): {len(flipped)} of {len(table)} primary verdicts differ "
            f"from the study's: {which}.")

