"""The values the reproduction paper reads: ``values.json`` and the generated tables.

Every number and verdict word of ``paper/`` comes from here, computed from a study's
``results/`` (its tables and ``summary.md``) and its config; the Typst side never
formats a number (every leaf of ``values.json`` is a string or a list of strings).

- The claims come from ``tables/primary.csv`` (one row per claim: the verdict, the
  pooled value at the worst rate, its intervals, the corrected p); the sentence of each
  claim in the results is :func:`dppla_bench.study.reporting.summary.claim_sentence`'s, as
  ``results/summary.md`` prints it, and the abstract's short sentence reads the same
  columns (:func:`abstract_sentence`), so a claim that flips changes the abstract.
- The units of each claim come from ``tables/verdicts.csv``, the baselines from
  ``tables/comparisons.csv``, the sensitivity and the time-scale law from
  ``tables/sensitivity.csv`` and ``tables/timescale.csv`` (full runs only), the
  analysis plan from the config's ``plan`` block (:func:`~dppla_bench.study.claims.load_plan`).

A generated table is a list of rows of strings, the header first; a row whose first
cell starts with :data:`GROUP` is a heading spanning the table.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
import platform
import subprocess
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import partial
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .... import methods
from ....compression import rate_distortion
from ....errors import DpplaError
from ... import claims
from .. import summary
from ...analyses import regime, timescale
from ...pipeline.config import recordings as config_recordings
from ...analyses.sensitivity import sensitivity_line
from . import _words as w

#: packages whose versions the reproducibility section lists
PACKAGES = ("dppla-bench", "numpy", "scipy", "pandas", "numba", "matplotlib", "seaborn", "pysindy", "ezc3d",
            "snakemake", "typst", "pypdf")
#: a table row whose first cell starts with this spans the table (a group heading)
GROUP = "== "
#: how each correction is named in the text
CORRECTIONS = {"holm": "Holm", "bh": "Benjamini-Hochberg", "none": "no"}
#: the statistic of a claim, in words
STATISTIC = {"pearson": "r", "drop": "one-step drop of r", "kappa_w": "weighted kappa"}
#: the statistics of the comparisons with the baselines, as the tables name them
COMPARED = {"velocity": "velocity r", "acceleration": "acceleration r", "curvature": "curvature r",
            "curvature_given_speed": "partial curvature r", "kappa_w": "weighted kappa",
            "f1_target": "boundary F1", "joint_rmse_deg": "joint RMSE (deg)",
            "joint_rmse_deg_aligned": "joint RMSE without configuration switches (deg)",
            "endpoint_rmse_targets": "end-point RMSE (m)"}
#: an outcome of a comparison, in words (the exact method's point of view)
OUTCOME = {"better": "DPPLA better", "worse": "baseline better", "no difference": "no difference", "n/a": "n/a"}
#: the verdict words
VERDICTS = claims.VERDICTS
#: the verdicts where a claim does not hold (the limitations list them)
FAILING = ("inconclusive", "contradicted")


#: what a section of the paper's values gives: its values and its generated table (or None)
Section = tuple[dict[str, Any], "list[list[str]] | None"]


class MissingInput(DpplaError, FileNotFoundError):
    """A table, figure or config the paper needs is not there."""


# -- the study's tables ---------------------------------------------------------------

@dataclass
class Study:
    """The tables, summary and config of one study (loaded once).

    Attributes
    ----------
    results : Path
        The study's folder.
    config : dict
        The study's (validated) config.
    plan : dppla_bench.study.claims.Plan
        Its analysis plan.
    tables : dict
        Name (``primary``, ``verdicts``, ...) -> table; an optional table absent from
        the folder is missing from the dict.
    summary : str
        ``summary.md``.
    method : str
        The method judged (the exact one).
    """

    results: Path
    config: dict[str, Any]
    plan: claims.Plan
    tables: dict[str, pd.DataFrame]
    summary: str
    method: str

    def table(self, name: str) -> pd.DataFrame | None:
        """One table, or None when the study did not write it (or wrote it empty).

        Parameters
        ----------
        name : str

        Returns
        -------
        pandas.DataFrame or None
        """
        t = self.tables.get(name)
        return t if t is not None and len(t) else None


#: columns read as text: the comparisons' rates and the swept values
TEXT_COLUMNS = {"comparisons": {"rates": str}, "sensitivity": {"value": str}, "primary": {"units": str}}
#: the tables the paper cannot do without, and those it reports when present
REQUIRED = ("primary", "verdicts", "comparisons", "gestures")
OPTIONAL = ("breakpoints", "sensitivity", "timescale", "differentiation", "rate_distortion", "segmentation",
            "synthesis", "regime", "differences")


def load_study(results_dir: str | os.PathLike, config: Mapping[str, Any]) -> Study:
    """The tables, summary and plan of a study.

    Parameters
    ----------
    results_dir : path
        The study's folder (``results/``).
    config : mapping
        Its validated config (with the ``plan`` block).

    Returns
    -------
    Study

    Raises
    ------
    MissingInput
        If ``summary.md`` or a table of :data:`REQUIRED` is missing.
    """
    results = Path(results_dir)
    tables: dict[str, pd.DataFrame] = {}
    for name in REQUIRED + OPTIONAL:
        p = results / "tables" / f"{name}.csv"
        if not p.exists():
            if name in REQUIRED:
                raise MissingInput(f"the paper needs {p}")
            continue
        # labels stay as written ("0.80", a preset's name), never parsed as numbers
        tables[name] = claims.read_back(pd.read_csv(p, dtype=TEXT_COLUMNS.get(name)))
    s = results / "summary.md"
    if not s.exists():
        raise MissingInput(f"the paper needs {s}")
    if "plan" not in config:
        raise MissingInput("the paper needs the config's plan block")
    return Study(results=results, config=dict(config), plan=claims.load_plan(config["plan"]), tables=tables,
                 summary=s.read_text(), method=methods.exact_method())


# -- the claims ---------------------------------------------------------------------------

def _title(sentence: str, claim_id: str) -> str:
    """The claim's name as the summary's sentence gives it (``- **Velocity** (...``)."""
    if sentence.startswith("- **") and "**" in sentence[4:]:
        return sentence[4:sentence.index("**", 4)]
    return w.capital(claim_id.replace("_", " "))


def abstract_sentence(row: Mapping[str, Any], title: str, statistic: str) -> str:
    """The abstract's sentence of one claim: what the paper says, the verdict and the pooled value.

    Reads the columns :func:`dppla_bench.study.reporting.summary.claim_sentence` reads, with its
    number formats.

    Parameters
    ----------
    row : mapping
        A row of ``primary.csv``.
    title : str
        The claim's name.
    statistic : str
        The statistic in words (``r``).

    Returns
    -------
    str
    """
    if row["verdict"] == "n/a":
        return f"{title} ({row['paper']}): n/a, as no unit of the domain has it."
    at = f" at rate {w.rate(row['at'])}" if w.finite(row["at"]) else ""
    return (f"{title} ({row['paper']}): {row['verdict']}, pooled {statistic} {w.num(row['value'])}{at}, "
            f"95% interval {w.bracket(row['low'], row['high'])} (corrected p {w.p_value(row['p_adjusted'])}).")


def _unit_cell(r: Mapping[str, Any] | None) -> str:
    """A unit's verdict at its worst rate and its value with the interval, on two lines."""
    if r is None:
        return "\u2013"
    at = f" at {w.rate(r['at'])}" if w.finite(r["at"]) else ""
    if not w.finite(r["value"]):
        return f"{r['verdict']}{at}\nn/a"
    return f"{r['verdict']}{at}\n{w.num(r['value'])} {interval(r['low'], r['high'])}"


def interval(low: Any, high: Any, fmt: str = "{:.3f}") -> str:
    """``[low, high]``, or "no interval" where there is none: a bound missing, or a zero width
    (e.g. a kappa never bootstrapped, the point standing in for both bounds).

    Parameters
    ----------
    low, high : float
    fmt : str

    Returns
    -------
    str
    """
    if not (w.finite(low) and w.finite(high)) or float(high) - float(low) <= 0:
        return "no interval"
    return w.bracket(low, high, fmt)


def unit_table(verdicts: pd.DataFrame, claim_id: str, reference: str) -> list[list[str]]:
    """One claim's units: their verdicts against the primary reference and the exact truth.

    Parameters
    ----------
    verdicts : pandas.DataFrame
        ``verdicts.csv``.
    claim_id : str
    reference : str
        The primary reference (``estimated``).

    Returns
    -------
    list of list of str
        A header and, per scope (domain, controls, other), a :data:`GROUP` row and one
        row per unit: the unit (and its seeds or "recording"), the verdict against
        ``reference`` and against the exact ground truth.
    """
    v = verdicts[verdicts["claim"] == claim_id]
    rows = [["unit", f"against the {reference} measures", "against the exact truth"]]
    names = {"domain": "the domain (the paper's tallies)", "control": "controls", "other": "other units"}
    for scope in ("domain", "control", "other"):
        s = v[v["scope"] == scope]
        if s.empty:
            continue
        rows.append([GROUP + names[scope], "", ""])
        for unit, g in s.groupby("unit", sort=False):
            by_ref = {r["reference"]: r for _, r in g.iterrows()}
            first = g.iloc[0]
            what = ("recording" if first["source"] == "recorded"
                    else w.plural(int(first["n_seeds"]), "seed"))
            rows.append([f"{unit}\n{what}", _unit_cell(by_ref.get(reference)), _unit_cell(by_ref.get("exact"))])
    return rows


def _text(x: Any, empty: str = "") -> str:
    """A text cell of a table ("" or ``empty`` when missing)."""
    return str(x) if isinstance(x, str) and x else empty


def _fall_phrase(row: Mapping[str, Any]) -> str:
    """A drop's shape in words: where the pooled r falls against its plateau ("" when not a drop)."""
    if not w.finite(row.get("plateau")):
        return ""
    if not w.finite(row.get("fall_at")):
        return f"r never falls below its plateau ({w.num(row['plateau'])}) by the drop's threshold"
    return (f"the fall comes at rate {w.rate(row['fall_at'])}: r {w.num(row['fall_value'])} against a plateau of "
            f"{w.num(row['plateau'])} over the rates before, a drop of {w.num(row['fall_drop'])} "
            f"{w.bracket(row['fall_low'], row['fall_high'])}")


def tally_phrase(counts: Mapping[str, int]) -> str:
    """``0 reproduced, 0 exceeded, 1 inconclusive, 1 contradicted and 0 n/a``.

    Parameters
    ----------
    counts : mapping
        ``{verdict: count}``.

    Returns
    -------
    str
    """
    return w.listing([f"{counts.get(v, 0)} {v}" for v in VERDICTS])


def _in_domain(comp: pd.DataFrame, domain: str = "domain") -> pd.DataFrame:
    """The comparisons of one domain (``domain`` or ``controls``; a table without the column: all)."""
    return comp[comp["domain"] == domain] if "domain" in comp else comp


def _compared_row(r: Mapping[str, Any]) -> str:
    if not w.finite(r["p_adjusted"]):
        return (f"{r['baseline']} {w.signed(r['advantage'])} "
                f"(not tested: {w.plural(int(r['n_units']), 'unit')})")
    return (f"{r['baseline']} {w.signed(r['advantage'])} "
            f"{w.bracket(r['corrected_low'], r['corrected_high'], '{:+.3f}')} "
            f"({OUTCOME.get(r['outcome'], r['outcome'])}, corrected p {w.p_value(r['p_adjusted'])})")


def _compared_rows(c: pd.DataFrame) -> str:
    return "; ".join(_compared_row(r) for _, r in c.iterrows())


def _compared(study: Study, statistic: str) -> str:
    """The comparisons of one statistic on the domain, as the table pairs them, and the controls' apart.

    The correlations are paired on the same bootstrap windows of each gesture, per rate
    and averaged over the claim's rates; the applications are paired by gesture (one
    value per gesture and method: no windows, no bootstrap) at the applications' rate.
    """
    comp = study.tables["comparisons"]
    comp = comp[comp["statistic"] == statistic]
    c = _in_domain(comp)
    if c.empty:
        return ""
    name = COMPARED.get(statistic, statistic)
    windows = "paired_on" not in c or (c["paired_on"] == "windows").all()
    groups = [(str(k), g) for k, g in c.groupby("rates", sort=False)]
    said = "; ".join(f"at {'the rates ' if '-' in k else 'rate '}{k}: {_compared_rows(g)}" for k, g in groups)
    if windows:
        out = (f"Paired on the same bootstrap windows of each gesture, exact DPPLA's advantage in {name} "
               f"over each baseline, pooled over the domain's units with its interval corrected within its "
               f"family (one per rate; the claim's rates averaged, one more), is {said}.")
    else:
        out = (f"Paired by gesture (one value per gesture and method: no windows, no bootstrap), exact "
               f"DPPLA's advantage in {name} over each baseline, pooled over the domain's units with its t "
               f"interval over units corrected within the family of its rate, is {said}.")
    ctrl = _in_domain(comp, "controls")
    ctrl = ctrl[ctrl["outcome"] != "n/a"] if len(ctrl) else ctrl
    if len(ctrl):
        by_rate = ctrl.groupby("rates", sort=False)
        out += " On the controls, corrected apart: " + "; ".join(f"at {k}: {_compared_rows(g)}"
                                                                 for k, g in by_rate) + "."
    return out


def _sensitivity_of(study: Study, claim_id: str) -> str:
    s = study.table("sensitivity")
    if s is None:
        return ""
    s = s[s["claim"] == claim_id]
    if s.empty:
        return ""
    flips = s[s["flipped"].astype(str).str.lower() == "true"]
    n = len(s)
    if flips.empty:
        return (f"The verdict is the same at every one of the {w.plural(n, 'value')} of the sensitivity sweeps "
                f"({w.listing(list(dict.fromkeys(s['sweep'])))}).")
    which = w.listing([f"{r['key']} = {r['value']} ({r['verdict']})" for _, r in flips.iterrows()])
    return f"The verdict changes at {len(flips)} of the {n} values of the sensitivity sweeps: {which}."


#: which comparison statistic belongs to which claim (the claim's measure, or the kappa)
def _claim_statistic(c: claims.Claim) -> str | None:
    return {"pearson": c.measure, "kappa_w": "kappa_w"}.get(c.statistic)


def claim_values(study: Study) -> tuple[list[str], dict[str, dict[str, Any]], dict[str, list[list[str]]]]:
    """Every claim as the text states it.

    Parameters
    ----------
    study : Study

    Returns
    -------
    ids : list of str
        The claims, in the order of ``primary.csv``.
    values : dict
        Per claim: ``title, paper, reading, verdict, statistic, value, at, interval,
        corrected, correction, p_adjusted, n_units, units, sentence`` (the summary's),
        ``abstract``, ``tally``, ``tally_exact``, ``units_range``, ``inconclusive_units`` and
        ``contradicted_units`` (with their counts ``n_...``), ``holds_at`` (the rates where
        the corrected lower bound clears the threshold), ``gap_samples``, ``fall`` (a
        drop's shape, or ""), ``comparisons``, ``sensitivity`` and ``table`` (the path of
        its unit table).
    tables : dict
        ``claim_<id>`` -> its unit table (:func:`unit_table`), and ``claims``: the
        claims at a glance (a row each: name, the paper, the reading, the verdict, the
        pooled value with its interval, the corrected p).
    """
    primary, verdicts = study.tables["primary"], study.tables["verdicts"]
    ids, out, tables = [], {}, {}
    for _, row in primary.iterrows():
        cid = str(row["claim"])
        c = study.plan.claims.get(cid)
        md = summary.claim_sentence(row, verdicts)
        title = _title(md, cid)
        stat = STATISTIC.get(c.statistic, "value") if c else "value"
        dom = verdicts[(verdicts["claim"] == cid) & (verdicts["scope"] == "domain")]
        prim = dom[dom["reference"] == row["reference"]]
        exact = dom[dom["reference"] == "exact"]
        counts = prim["verdict"].value_counts().to_dict()
        bad = {v: list(prim.loc[prim["verdict"] == v, "unit"]) for v in FAILING}
        stat_name = _claim_statistic(c) if c else None
        out[cid] = {
            "id": cid, "title": title, "paper": str(row["paper"]), "reading": str(row["reading"]),
            "quote": c.quote if c else str(row["paper"]), "verdict": str(row["verdict"]), "statistic": stat,
            "value": w.num(row["value"]), "at": w.rate(row["at"]), "interval": w.bracket(row["low"], row["high"]),
            "corrected": w.bracket(row["corrected_low"], row["corrected_high"]),
            "correction": CORRECTIONS.get(str(row["correction"]), str(row["correction"])),
            "p_adjusted": w.p_value(row["p_adjusted"]), "n_units": str(int(row["n_units"])),
            "units": str(row["units"]) if isinstance(row["units"], str) and row["units"] else "no unit",
            "sentence": w.plain(md), "abstract": abstract_sentence(row, title, stat),
            "tally": tally_phrase(counts), "n_domain": str(len(prim)),
            "tally_exact": tally_phrase(exact["verdict"].value_counts().to_dict()) if len(exact) else "",
            "n_exact": str(len(exact)), "exact_phrase": w.plural(len(exact), "family", "families"),
            "domain_phrase": w.plural(len(prim), "unit"),
            "units_range": w.span(prim["value"]),
            "inconclusive_units": w.listing(bad["inconclusive"], "no unit"),
            "n_inconclusive_units": str(len(bad["inconclusive"])),
            "contradicted_units": w.listing(bad["contradicted"], "no unit"),
            "n_contradicted_units": str(len(bad["contradicted"])),
            "holds_at": "no rate" if _text(row.get("holds_at"), "none") == "none" else _text(row.get("holds_at")),
            "gap_samples": w.num(row.get("gap_samples"), "{:.1f}"),
            "fall": _fall_phrase(row),
            "comparisons": _compared(study, stat_name) if stat_name else "",
            "sensitivity": _sensitivity_of(study, cid),
            "table": f"/tables/claim_{cid}.csv",
            "rates": (f"{w.rate(c.rates[0])}-{w.rate(c.rates[1])}" if c and c.rates[0] != c.rates[1]
                      else w.rate(c.rates[0]) if c else "n/a"),
        }
        ids.append(cid)
        tables[f"claim_{cid}"] = unit_table(verdicts, cid, str(row["reference"]))
    tables["claims"] = [["claim", "the paper", "read as", "verdict", "pooled [95%] at rate", "corrected p",
                         "holds at"]]
    for cid in ids:
        c = out[cid]
        pooled = f"{c['value']} {c['interval']} at {c['at']}" if c["verdict"] != "n/a" else "\u2013"
        tables["claims"].append([c["title"], c["paper"], c["reading"], c["verdict"], pooled, c["p_adjusted"],
                                 c["holds_at"]])
    return ids, out, tables


def abstract_values(ids: Sequence[str], cl: Mapping[str, Mapping[str, str]]) -> dict[str, Any]:
    """The abstract's tally and its sentence per claim.

    Parameters
    ----------
    ids : sequence of str
    cl : mapping
        :func:`claim_values`' values.

    Returns
    -------
    dict
        ``tally`` (a sentence) and ``sentences`` (one per claim).
    """
    words = [cl[c]["verdict"] for c in ids]
    n = {v: words.count(v) for v in VERDICTS}
    rep = n["reproduced"]
    tally = (f"Of the paper's {w.plural(len(ids), 'claim')}, {rep} {'is' if rep == 1 else 'are'} reproduced, "
             f"{n['exceeded']} exceeded, {n['inconclusive']} inconclusive, {n['contradicted']} contradicted and "
             f"{n['n/a']} n/a.")
    return {"tally": tally, "sentences": [cl[c]["abstract"] for c in ids],
            "counts": {k.replace(" ", "_").replace("/", ""): str(v) for k, v in n.items()}}


# -- the baselines, the sensitivity, the time-scale law ------------------------------------------

def comparison_values(study: Study) -> tuple[dict[str, Any], list[list[str]]]:
    """The exact method against each baseline: counts, the ones a baseline wins, the table.

    Parameters
    ----------
    study : Study

    Returns
    -------
    values : dict
    table : list of list of str
        One group per statistic on the domain, then per statistic on the controls (the
        rows tested: corrected apart), a row per baseline and rate.
    """
    every = study.tables["comparisons"]
    comp, ctrl = _in_domain(every), _in_domain(every, "controls")
    if "domain" not in every:
        ctrl = every.iloc[0:0]
    oc, oc_ctrl = comp["outcome"].value_counts(), ctrl["outcome"].value_counts()
    worse = comp[comp["outcome"] == "worse"]
    better = comp[comp["outcome"] == "better"]

    def named(t: pd.DataFrame) -> list[str]:
        return [f"{COMPARED.get(r['statistic'], r['statistic'])} against {r['baseline']} at "
                f"{'rates' if '-' in str(r['rates']) else 'rate'} {r['rates']} ({w.signed(r['advantage'])}, "
                f"corrected interval {w.bracket(r['corrected_low'], r['corrected_high'], '{:+.3f}')})"
                for _, r in t.iterrows()]

    rows = [["baseline", "rates", "units", "advantage [corrected]", "p", "outcome"]]
    shown = pd.concat([comp, ctrl[ctrl["outcome"] != "n/a"]]) if len(ctrl) else comp
    if "domain" not in shown:
        shown = shown.assign(domain="domain")
    for (dom, stat), g in shown.groupby(["domain", "statistic"], sort=False):
        where = " (controls, corrected apart)" if dom == "controls" else ""
        rows.append([GROUP + COMPARED.get(stat, stat) + where, "", "", "", "", ""])
        for _, r in g.iterrows():
            tested = w.finite(r["p_adjusted"])
            interval = w.bracket(r["corrected_low"], r["corrected_high"], "{:+.3f}") if tested else ""
            rows.append([str(r["baseline"]), str(r["rates"]), str(int(r["n_units"])),
                         f"{w.signed(r['advantage'])} {interval}".strip(),
                         w.p_value(r["p_adjusted"]), OUTCOME.get(r["outcome"], r["outcome"])])
    values = {"n": str(len(comp)), "better": str(int(oc.get("better", 0))), "worse": str(int(oc.get("worse", 0))),
              "no_difference": str(int(oc.get("no difference", 0))), "na": str(int(oc.get("n/a", 0))),
              "baseline_wins": named(worse), "dppla_wins": named(better),
              "baselines": w.listing(list(study.plan.baselines)),
              "statistics": str(comp["statistic"].nunique()),
              "rates": w.listing([w.rate(r) for r in study.plan.comparison_rates]),
              "families": str(len(comp.drop_duplicates(["test_family"]))) if "test_family" in comp else "1",
              "controls_n": str(len(ctrl)), "controls_tested": str(int((ctrl["outcome"] != "n/a").sum())),
              "controls_better": str(int(oc_ctrl.get("better", 0))),
              "controls_worse": str(int(oc_ctrl.get("worse", 0))),
              "controls_wins": named(ctrl[ctrl["outcome"] == "better"]),
              "controls_losses": named(ctrl[ctrl["outcome"] == "worse"])}
    return values, rows


#: abbreviations of the verdicts in the sensitivity table
SHORT = {"reproduced": "R", "exceeded": "E", "inconclusive": "I", "contradicted": "C", "n/a": "n/a"}


def sensitivity_values(study: Study, ids: Sequence[str],
                       titles: Mapping[str, str] | None = None) -> tuple[dict[str, Any], list[list[str]] | None]:
    """How many primary verdicts change over the sensitivity sweeps, and the table.

    Parameters
    ----------
    study : Study
    ids : sequence of str
        The claims (the table's columns).
    titles : mapping or None
        The claims' names (the columns' headers; default the ids).

    Returns
    -------
    values : dict
        ``available`` ("yes"/"no"), ``line`` (the summary's), ``n``, ``flipped``, ``values``, ``sweeps``,
        ``flips`` (a sentence each) and ``sentence``.
    table : list of list of str or None
        A row per swept value, a column per claim (:data:`SHORT`; a changed verdict starred).
    """
    s = study.table("sensitivity")
    if s is None:
        return {"available": "no"}, None
    s = s.assign(flipped=s["flipped"].astype(str).str.lower() == "true")
    primary = study.tables["primary"].set_index("claim")["verdict"]
    titles = titles or {}
    rows = [["value"] + [titles.get(c, c) for c in ids],
            ["the study"] + [SHORT.get(primary.get(c, "n/a"), "n/a") for c in ids]]
    seen = None
    for (sweep, key, value), g in s.groupby(["sweep", "key", "value"], sort=False):
        if (sweep, key) != seen:
            rows.append([f"{GROUP}{sweep} ({key})"] + [""] * len(ids))
            seen = (sweep, key)
        by = g.set_index("claim")
        cells = []
        for c in ids:
            if c not in by.index:
                cells.append("\u2013")
                continue
            r = by.loc[c]
            cells.append(SHORT.get(r["verdict"], r["verdict"]) + ("*" if r["flipped"] else ""))
        rows.append([str(value)] + cells)
    flips = s[s["flipped"]]
    values = {"available": "yes", "line": w.plain(sensitivity_line(s)), "n": str(len(s)),
              "flipped": str(len(flips)), "values": str(s.groupby(["sweep", "value"]).ngroups),
              "sweeps": w.listing(list(dict.fromkeys(s["sweep"]))),
              "flips": [f"{titles.get(r['claim'], r['claim'])} at {r['key']} = {r['value']}: {r['study_verdict']} "
                        f"becomes {r['verdict']}" for _, r in flips.iterrows()]}
    values["sentence"] = (f"Over the {values['values']} values, {values['flipped']} of the {values['n']} primary "
                          "verdicts differ from the study's" + (f": {'; '.join(values['flips'])}." if len(flips)
                                                              else "."))
    return values, rows


def timescale_values(study: Study) -> tuple[dict[str, Any], list[list[str]] | None]:
    """The acceleration breakpoint as a time-scale law.

    Parameters
    ----------
    study : Study

    Returns
    -------
    values : dict
        ``available``, ``line`` (the summary's), ``gap_mean``, ``gap_cv`` (and in seconds and
        samples ``gap_s_cv``, ``gap_samples_cv``), ``rate_mean``, ``rate_cv``, ``censored``
        (``never``), ``uncensored``, ``n``, ``max_cv``, ``collapses`` ("yes"/"no"), ``outcome``,
        ``last_rate``, ``delta``, ``strokes``, ``rates_hz``.
    table : list of list of str or None
        Per stroke duration and sampling rate (seeds averaged).
    """
    t = study.table("timescale")
    if t is None:
        return {"available": "no"}, None
    block = study.config.get("timescale") or {}
    max_cv = float(block.get("max_cv", 0.25))
    c = timescale.collapse(t, max_cv)
    outcome = {"collapses": "collapses to one value", "does not collapse": "does not collapse",
               "inconclusive": "is not tested (too few uncensored reaches)"}.get(c["outcome"], "is not judged")
    values = {"available": "yes", "line": w.plain(timescale.timescale_line(t, max_cv)),
              "gap_mean": w.num(c["gap_over_stroke_mean"], "{:.2f}"), "gap_cv": w.num(c["gap_over_stroke_cv"], "{:.2f}"),
              "gap_s_cv": w.num(c["gap_s_cv"], "{:.2f}"), "gap_samples_cv": w.num(c["gap_samples_cv"], "{:.2f}"),
              "rate_mean": w.num(c["rate_mean"], "{:.2f}"), "rate_cv": w.num(c["rate_cv"], "{:.2f}"),
              "never": str(c["censored"]), "censored": str(c["censored"]), "uncensored": str(c["uncensored"]),
              "n": str(c["n"]), "max_cv": f"{max_cv:g}", "collapses": "yes" if c["outcome"] == "collapses" else "no",
              "outcome": outcome, "last_rate": w.num(c["last_rate"], "{:.2f}"),
              "delta": f"{float(block.get('delta', 0.1)):g}",
              "strokes": w.listing([f"{x:g}" for x in sorted(set(t["stroke_s"]))]),
              "rates_hz": w.listing([f"{x:g}" for x in sorted(set(t["fs"]))])}
    rows = [["stroke (s)", "fs (Hz)", "gestures", f"breakpoint (plateau - {values['delta']})", "gap / stroke"]]
    for (stroke, fs), g in t.groupby(["stroke_s", "fs"], sort=True):
        below = g["rate_below"].dropna()
        rows.append([f"{stroke:g}", f"{fs:g}", str(len(g)),
                     w.span(below, "{:.2f}") if len(below) else "censored",
                     w.span(g["gap_over_stroke_below"], "{:.2f}") if len(below) else "\u2013"])
    return values, rows


def breakpoint_values(study: Study) -> dict[str, str]:
    """The exact method's acceleration breakpoints (primary reference), as the summary states them.

    Parameters
    ----------
    study : Study

    Returns
    -------
    dict
    """
    b = study.table("breakpoints")
    if b is None:
        return {"available": "no"}
    b = b[(b["method"] == study.method) & (b["reference"] == study.plan.reference)]
    if b.empty:
        return {"available": "no"}
    never = int(b["rate_below"].isna().sum())
    threshold = w.num(b["threshold"].iloc[0], "{:g}")
    fall = (f"never falls below {threshold} ({never} of {len(b)} gestures)" if never == len(b) else
            f"first falls below {threshold} at rates {w.span(b['rate_below'], '{:.2f}')} ({never} of "
            f"{len(b)} gestures never do)")
    return {"available": "yes", "threshold": threshold, "fall": fall,
            "first_below": w.span(b["rate_below"], "{:.2f}"), "never": str(never), "n": str(len(b)),
            "drop": w.span(b["drop"]), "gap": w.span(b["gap_over_stroke_drop"], "{:.2f}")}


# -- the applications ------------------------------------------------------------------------

def segmentation_values(study: Study) -> dict[str, str]:
    """The segmentation of the exact method at the applications' rate, over the domain's gestures.

    Parameters
    ----------
    study : Study

    Returns
    -------
    dict
    """
    s = study.table("segmentation")
    if s is None:
        return {"available": "no"}
    s = claims.units(s)
    s = s[(s["method"] == study.method) & np.isclose(s["rate"], study.plan.applications_rate)]
    s = s[[study.plan.scope(n, src) == "domain" for n, src in zip(s["name"], s["source"])]]
    if s.empty:
        return {"available": "no"}
    known = s[s["n_boundaries"].fillna(0) > 0] if "n_boundaries" in s else s.iloc[0:0]
    return {"available": "yes", "rate": w.rate(study.plan.applications_rate), "n_gestures": str(len(s)),
            "kappa": w.span(s["kappa_w"]), "share_same": w.span(s["share_same"]),
            "n_known": str(len(known)), "f1_target": w.span(known["f1_target"]) if len(known) else "n/a",
            "f1_instantaneous": w.span(known["f1_instantaneous"]) if len(known) else "n/a",
            "f1_velocity": w.span(known["f1_velocity"]) if len(known) else "n/a",
            "comparisons_kappa": _compared(study, "kappa_w"), "comparisons_f1": _compared(study, "f1_target")}


def synthesis_values(study: Study) -> tuple[dict[str, str], list[list[str]] | None]:
    """The synthesis (IK driven by the targets): medians over gestures per method and rate.

    Parameters
    ----------
    study : Study

    Returns
    -------
    values : dict
    table : list of list of str or None
    """
    s = study.table("synthesis")
    if s is None:
        return {"available": "no"}, None
    s = s.assign(saved=1.0 - s["iterations_targets"] / s["iterations_full"])
    agg = s.groupby(["method", "rate"], sort=False).agg(
        rmse=("endpoint_rmse_targets", "median"), rmse_max=("endpoint_rmse_targets", "max"),
        joint=("joint_rmse_deg", "median"), saved=("saved", "median"),
        **({"aligned": ("joint_rmse_deg_aligned", "median")} if "joint_rmse_deg_aligned" in s else {}))
    rows = [["method", "rate", "end-point RMSE, mm (max)", "joint RMSE, deg", "without switches, deg",
             "IK work saved"]]
    for (m, r), a in agg.iterrows():
        rows.append([str(m), w.rate(r), f"{w.mm(a.rmse)} ({w.mm(a.rmse_max)})", w.num(a.joint, "{:.2f}"),
                     w.num(getattr(a, "aligned", float("nan")), "{:.2f}"), w.percent(a.saved)])
    m = study.method if study.method in set(s["method"]) else str(s["method"].iloc[0])
    d = agg.loc[m]
    rates = sorted(d.index)
    lo, hi = rates[0], rates[-1]
    at_hi = agg.xs(hi, level="rate")["rmse"]
    values = {"available": "yes", "n_gestures": str(int(s["gesture"].nunique())),
              "gestures": w.listing(list(dict.fromkeys(s["gesture"]))),
              "methods": w.listing(list(dict.fromkeys(s["method"]))),
              "rate_low": w.rate(lo), "rate_high": w.rate(hi), "rmse_low": w.mm(d.loc[lo, "rmse"]),
              "rmse_high": w.mm(d.loc[hi, "rmse"]), "rmse_full": w.mm(s["endpoint_rmse_full"].median(), 3),
              "saved_low": w.percent(d.loc[lo, "saved"]), "saved_high": w.percent(d.loc[hi, "saved"]),
              "best_high": str(at_hi.idxmin()), "best_high_rmse": w.mm(at_hi.min()),
              "comparisons_joint": _compared(study, "joint_rmse_deg"),
              "comparisons_aligned": _compared(study, "joint_rmse_deg_aligned"),
              "comparisons_endpoint": _compared(study, "endpoint_rmse_targets")}
    return values, rows


def _scheme_label(name: str) -> str:
    """A scheme's label from the registry (an unknown one keeps its table name)."""
    s = rate_distortion.scheme_of(name)
    return s.title(name) if s is not None else name


def _dppla(name: str) -> bool:
    """Whether a table's scheme is one of DPPLA's (the registry's origin)."""
    s = rate_distortion.scheme_of(name)
    return s is not None and s.origin == rate_distortion.DPPLA


def compression_values(study: Study) -> tuple[dict[str, str], list[list[str]] | None]:
    """The rate-distortion benchmark: median RMSE over gestures per scheme at the config's shares.

    Reads only ``gesture, scheme, share, rmse, status``: columns added to the table change nothing.

    Parameters
    ----------
    study : Study

    Returns
    -------
    values : dict
    table : list of list of str or None
    """
    rd = study.table("rate_distortion")
    if rd is None:
        return {"available": "no"}, None
    shares = sorted(float(x) for x in (study.config.get("rate_distortion") or {}).get("shares", [0.05, 0.2]))
    status = rd["status"].astype(str)
    ok = rd[(status == "ok") | status.str.startswith("Blender")]
    ok = ok[np.isfinite(ok["rmse"].astype(float))]
    med: dict[tuple[str, float], float] = {}
    for scheme, g in ok.groupby("scheme", sort=False):
        for x in shares:
            near = g[np.abs(g["share"] - x) <= 0.1 * x]
            if near.empty:
                continue
            near = near.loc[np.abs(near["share"] - x).groupby(near["gesture"]).idxmin()]
            med[(scheme, x)] = float(near["rmse"].median())
    registry = rate_distortion.SCHEMES | rate_distortion.BLENDER
    schemes = [s for s in registry if any((s, x) in med for x in shares)]
    schemes += [s for s in dict.fromkeys(ok["scheme"]) if s not in schemes and any((s, x) in med for x in shares)]
    if not schemes:
        return {"available": "no"}, None
    rows = [["scheme"] + [w.share(x) for x in shares]]
    rows += [[_scheme_label(s)] + [w.mm(med[(s, x)], 3) if (s, x) in med else "\u2013" for x in shares]
             for s in schemes]
    blender = rd[rd["scheme"].astype(str).map(rate_distortion.is_blender)]
    bl = str(blender["status"].iloc[0]) if len(blender) else "not in the table"
    values = {"available": "yes", "n_gestures": str(int(rd["gesture"].nunique())),
              "gestures": w.listing(list(dict.fromkeys(rd["gesture"]))), "shares": w.listing([w.share(x) for x in shares]),
              "blender": bl if bl.startswith("Blender") else f"not run ({bl})", "n_schemes": str(len(schemes))}
    both = [x for x in shares if ("dppla_linear", x) in med and ("dppla_bezier", x) in med]
    if both:
        ref = min(both, key=lambda x: abs(np.log(x / 0.1)))
        peers = {s: med[(s, ref)] for s in schemes if (s, ref) in med and not _dppla(s)}
        best = min((s for s in schemes if (s, ref) in med), key=lambda s: med[(s, ref)])
        values.update({"share": w.share(ref), "linear": w.mm(med[("dppla_linear", ref)], 3),
                       "bezier": w.mm(med[("dppla_bezier", ref)], 3),
                       "hermite": w.mm(med.get(("dppla_hermite", ref), np.nan), 3),
                       "factor": w.num(med[("dppla_linear", ref)] / med[("dppla_bezier", ref)], "{:.1f}"),
                       "best": _scheme_label(best), "best_rmse": w.mm(med[(best, ref)], 3)})
        if peers:
            bp = min(peers, key=peers.get)
            values.update({"best_peer": _scheme_label(bp), "best_peer_rmse": w.mm(peers[bp], 3)})
            values["dppla_best"] = "yes" if _dppla(best) else "no"
    return values, rows


def differentiation_values(study: Study) -> tuple[dict[str, str], list[list[str]] | None]:
    """The differentiation candidates against the synthetic ground truth (medians over gestures).

    Parameters
    ----------
    study : Study

    Returns
    -------
    values : dict
    table : list of list of str or None
    """
    d = study.table("differentiation")
    if d is None:
        return {"available": "no"}, None
    d = d.assign(params=d["params"].fillna("{}").astype(str))
    agg = d.groupby(["method", "params"], sort=False).agg(
        speed=("speed_rel_rmse", "median"), acc=("acceleration_rel_rmse", "median"),
        curv=("curvature_log_mdae", "median"), cutoff=("cutoff_hz", "median"),
        chosen=("chosen", lambda c: bool((c.astype(str).str.lower() == "true").any())))

    def label(method: str, params: str) -> str:
        q = json.loads(params) if params.strip() else {}
        inner = ", ".join(f"{k} {v}" for k, v in sorted(q.items()))
        return f"{method} ({inner})" if inner else method

    rows = [["candidate", "speed", "acceleration", "log curvature", "cut-off (Hz)"]]
    chosen = "n/a"
    for (m, prm), a in agg.iterrows():
        name = label(str(m), prm)
        if a.chosen:
            chosen = name
        rows.append([name + (" (chosen)" if a.chosen else ""), w.num(a.speed), w.num(a.acc), w.num(a.curv),
                     w.num(a.cutoff, "{:.1f}")])
    return {"available": "yes", "n_gestures": str(int(d["gesture"].nunique())), "chosen": chosen,
            "filter_cutoff": w.num(d["filter_cutoff_hz"].median(), "{:.1f}") if "filter_cutoff_hz" in d else "n/a"}, rows


# -- the plan, the design and the units ---------------------------------------------------------

def plan_values(study: Study) -> tuple[dict[str, Any], list[list[str]]]:
    """The analysis plan and the design as the config states them.

    Parameters
    ----------
    study : Study

    Returns
    -------
    values : dict
    table : list of list of str
        A row per claim: what the paper says, how it is read, its statistic.
    """
    p, conf = study.plan, study.config
    rates = [float(r) for r in conf.get("rates", [])]
    b, f = conf.get("bootstrap") or {}, conf.get("filter") or {}
    d = conf.get("differentiation") or {}
    syn, rec = conf.get("synthetic") or [], config_recordings(conf)
    seg, sy = conf.get("segmentation") or {}, conf.get("synthesis") or {}
    ts = conf.get("timescale") or {}
    params = ", ".join(f"{k} {v}" for k, v in (d.get("params") or {}).items())
    noise = conf.get("synthetic_noise_mm")
    values = {
        "alpha": f"{p.alpha:g}", "one_sided": f"{p.alpha / 2:g}", "correction": CORRECTIONS.get(p.correction, p.correction),
        "reference": p.reference, "min_pairs": str(p.min_pairs), "min_reference_sd": f"{p.min_reference_sd:g}",
        "baselines": w.listing(list(p.baselines)), "families": w.listing(list(p.families), "no family"),
        "recordings": w.listing(list(p.recordings), "no recording"),
        "controls": w.listing(list(p.controls), "no control"),
        "lengths": w.listing([f"{f} (of {sib})" for f, sib in p.lengths.items()], "none"),
        "applications_rate": w.rate(p.applications_rate),
        "n_claims": str(len(p.claims)), "claims": w.listing([c.id for c in p.claims.values()]),
        "fs": w.num(conf.get("fs"), "{:g}"), "rates": ", ".join(w.rate(r) for r in rates),
        "n_rates": str(len(rates)), "rate_min": w.rate(min(rates)) if rates else "n/a",
        "rate_max": w.rate(max(rates)) if rates else "n/a",
        "cutoff": w.num(f.get("cutoff_hz"), "{:g}"), "order": str(f.get("order", "n/a")),
        "bootstrap_n": str(b.get("n_resamples", "n/a")), "bootstrap_block": w.num(b.get("block_s"), "{:g}"),
        "level": w.percent(b.get("level")) if w.finite(b.get("level")) else "n/a",
        "differentiation": f"{d.get('method', 'n/a')}" + (f" ({params})" if params else ""),
        "target_curvature": str(conf.get("target_curvature", "n/a")),
        "methods": w.listing(list(conf.get("methods") or [])), "n_methods": str(len(conf.get("methods") or [])),
        "method": study.method,
        "families_all": w.listing([s["name"] for s in syn], "no family"), "n_families": str(len(syn)),
        "seeds": w.listing(sorted({str(len(s.get("seeds", []))) for s in syn}), "0", "or"),
        "n_samples": w.listing(sorted({str(int(s.get("n_samples", 0))) for s in syn}, key=int), "n/a", "or"),
        "noise": (w.listing([f"{x:g}" for x in (noise if isinstance(noise, list) else [noise])], "n/a")
                  if noise is not None else
                  w.listing(sorted({f"{x:g}" for s in syn for x in (s.get("noise_mm") or [])}), "n/a")),
        "recordings_all": w.listing([r["name"] for r in rec], "no recording"), "n_recordings": str(len(rec)),
        "n_levels": str(seg.get("n_levels", "n/a")), "tolerance_s": w.num(seg.get("tolerance_s"), "{:g}"),
        "synthesis_rates": w.listing([w.rate(r) for r in sy.get("rates", [])], "n/a"),
        "synthesis_space": str(sy.get("space", "n/a")), "damping": w.num(sy.get("damping"), "{:g}"),
        "synthesis_interpolation": str(sy.get("interpolation", "n/a")),
        "figure_rate": w.rate((conf.get("figures") or {}).get("rate")),
        "sensitivity_sweeps": w.listing(list((conf.get("sensitivity") or {}).get("sweeps", [])), "no sweep"),
        "timescale_strokes": w.listing([f"{x:g}" for x in ts.get("strokes_s", [])], "n/a"),
        "timescale_rates": w.listing([f"{x:g}" for x in ts.get("rates_hz", [])], "n/a"),
    }
    rows = [["claim", "the paper", "read as"]]
    for c in p.claims.values():
        rows.append([c.id, c.paper, c.describe()])
    return values, rows


def study_values(study: Study) -> dict[str, str]:
    """The units judged: the domain's families and recordings, the controls, the others.

    Parameters
    ----------
    study : Study

    Returns
    -------
    dict
    """
    v = study.tables["verdicts"].drop_duplicates("unit")
    g = study.tables["gestures"]
    dom = v[v["scope"] == "domain"]
    fam, rec = dom[dom["source"] == "synthetic"], dom[dom["source"] == "recorded"]
    return {"n_gestures": str(g["gesture"].nunique()), "n_units": str(len(v)), "n_domain": str(len(dom)),
            "domain_families": w.listing(list(fam["unit"]), "no family"),
            "domain_recordings": w.listing(list(rec["unit"]), "no recording"),
            "n_domain_families": str(len(fam)), "n_domain_recordings": str(len(rec)),
            "controls": w.listing(list(v.loc[v["scope"] == "control", "unit"]), "none judged"),
            "others": w.listing(list(v.loc[v["scope"] == "other", "unit"]), "no other unit"),
            "domain_phrase": (f"{w.plural(len(dom), 'unit')} of 3-D arm and hand end-points "
                              f"({w.plural(len(fam), 'synthetic family', 'synthetic families')} with exact "
                              f"derivatives and {w.plural(len(rec), 'motion-capture recording')})"),
            "n_synthetic_gestures": str(int((g["source"] == "synthetic").sum())),
            "n_recorded_gestures": str(int((g["source"] == "recorded").sum()))}


def limitation_values(study: Study, ids: Sequence[str], cl: Mapping[str, Mapping[str, str]],
                      comp: Mapping[str, Any], sens: Mapping[str, Any], ts: Mapping[str, Any]) -> dict[str, list[str]]:
    """The limitations: every claim that does not hold (inconclusive, contradicted or n/a),
    every finding against the method.

    Parameters
    ----------
    study : Study
    ids : sequence of str
    cl : mapping
        :func:`claim_values`' values.
    comp, sens, ts : mapping
        :func:`comparison_values`, :func:`sensitivity_values` and :func:`timescale_values`' values.

    Returns
    -------
    dict
        ``failing`` and ``against`` (lists of sentences, never empty).
    """
    not_rep = [f"{cl[c]['title']} ({cl[c]['paper']}): {cl[c]['verdict']}; pooled {cl[c]['statistic']} "
               f"{cl[c]['value']} at rate {cl[c]['at']}, 95% interval {cl[c]['interval']}, corrected p "
               f"{cl[c]['p_adjusted']}." if cl[c]["verdict"] != "n/a" else
               f"{cl[c]['title']} ({cl[c]['paper']}): n/a, no unit of the domain has it."
               for c in ids if cl[c]["verdict"] in (*FAILING, "n/a")]
    against = []
    for c in ids:
        for v in FAILING:
            if int(cl[c][f"n_{v}_units"]):
                against.append(f"{cl[c]['title']}: {v} on {cl[c][f'n_{v}_units']} of the "
                               f"{cl[c]['n_domain']} units of the domain ({cl[c][f'{v}_units']}).")
    against += [f"A baseline does better: {x}." for x in comp["baseline_wins"]]
    b = summary.beyond(study.table("differences"))
    if b is not None and b["baseline_ahead"]:
        against.append(f"Beyond the planned comparisons' rates ({b['span']}; exploratory, pooled over the domain's "
                       f"units with a 95% t interval, not corrected), a baseline's r is above the exact method's: "
                       f"{'; '.join(b['baseline_ahead'])}.")
    if sens.get("available") == "yes" and int(sens["flipped"]):
        against.append(f"{sens['flipped']} of the {sens['n']} primary verdicts of the sensitivity sweeps differ "
                       f"from the study's: {'; '.join(sens['flips'])}.")
    if ts.get("available") == "yes" and ts["outcome"] == "does not collapse":
        against.append(f"The acceleration breakpoint does not collapse to one value in strokes: over the "
                       f"{ts['uncensored']} reaches that fall ({ts['censored']} censored), the mean target gap "
                       f"there is {ts['gap_mean']} strokes with a coefficient of variation of {ts['gap_cv']} "
                       f"(criterion {ts['max_cv']}).")
    return {"failing": not_rep or ["Every claim of the paper is reproduced or exceeded."],
            "against": against or ["No finding of the study goes against the method."]}


# -- the reproducibility --------------------------------------------------------------------------

def _git(args: Sequence[str], cwd: Path) -> str | None:
    try:
        out = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, timeout=10, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None


def _cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "CPU model not reported"


def _memory() -> str:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                return f"{int(line.split()[1]) / 1024 ** 2:.1f} GiB RAM"
    except (OSError, ValueError):
        pass
    return "RAM not reported"


def config_digest(config: Mapping[str, Any]) -> str:
    """SHA-256 of the effective config (canonical JSON: sorted keys, no spaces).

    Parameters
    ----------
    config : mapping

    Returns
    -------
    str
        64 hex digits.
    """
    text = json.dumps(config, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def recorded_run(results_dir: str | os.PathLike) -> dict[str, str]:
    """The last successful ``make reproduce`` recorded in ``benchmarks/runs.csv`` (empty when none).

    Parameters
    ----------
    results_dir : path

    Returns
    -------
    dict
        ``name, seconds, cores`` as strings.
    """
    p = Path(results_dir) / "benchmarks" / "runs.csv"
    if not p.exists():
        return {}
    r = pd.read_csv(p)
    r = r[(r["returncode"] == 0) & r["name"].astype(str).str.startswith("reproduce")] if len(r) else r
    if r.empty:
        return {}
    last = r.iloc[-1]
    return {"name": str(last["name"]), "seconds": f"{float(last['seconds']):.1f}", "cores": str(int(last["cores"]))}


def _log_span(results: Path) -> float:
    """Seconds from the first log written to the last (the study's jobs, as their logs date them)."""
    logs = [p.stat().st_mtime for p in (results / "logs").rglob("*.log")] if (results / "logs").is_dir() else []
    return max(logs) - min(logs) if len(logs) > 1 else np.nan


def repro_values(results: Path, config: Mapping[str, Any], *, configfiles: Sequence[str | os.PathLike] = (),
                 repo: str | os.PathLike | None = None, run: Mapping[str, str] | None = None) -> dict[str, str]:
    """Commit, config digest, package versions, machine and the run's wall time.

    Parameters
    ----------
    results : Path
        The study's folder.
    config : mapping
        The effective config.
    configfiles : sequence of path
        The config files the run read (their digests are listed).
    repo : path or None
        Where to ask git; None: the workflow's folder, else the package's source tree.
    run : mapping or None
        :func:`recorded_run` (None: read it from ``results``).

    Returns
    -------
    dict
    """
    import dppla_bench

    tries = [Path(repo)] if repo is not None else [Path.cwd(), Path(dppla_bench.__file__).resolve().parent]
    commit, dirty = None, None
    for where in tries:
        if where.is_dir() and (commit := _git(["rev-parse", "HEAD"], where)):
            dirty = _git(["status", "--porcelain", "--untracked-files=no"], where)
            break
    versions = []
    for p in PACKAGES:
        try:
            versions.append(f"{p} {metadata.version(p)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{p} (not installed)")
    files = []
    for f in configfiles:
        p = Path(f)
        files.append(f"{p.as_posix()} ({hashlib.sha256(p.read_bytes()).hexdigest()[:16]})" if p.exists()
                     else p.as_posix())
    run = recorded_run(results) if run is None else run
    timings = results / "benchmarks" / "study_timings.csv"
    span = _log_span(results)
    out = {"commit": commit[:12] if commit else "not a git checkout",
           "dirty": ("no" if dirty == "" else "yes") if commit else "not known",
           "config_files": w.listing(files, "the config passed to the build"),
           "config_sha256": config_digest(config),
           "python": platform.python_version(), "packages": ", ".join(versions),
           "machine": f"{platform.system()} {platform.release()} ({platform.machine()}), {_cpu()}, "
                      f"{os.cpu_count()} logical cores, {_memory()}",
           "wall_time": (f"{w.seconds(float(run['seconds']))} on {run['cores']} cores (make reproduce, "
                         "benchmarks/runs.csv)") if run else "not recorded (the study was not run by make reproduce)",
           "job_span": w.seconds(span) if w.finite(span) else "not recorded",
           "selection_time": (w.seconds(pd.read_csv(timings)["seconds"].sum()) if timings.exists()
                              else "not recorded")}
    return out


# -- everything -----------------------------------------------------------------------------------

def paper_values(study: Study, *, figures: Mapping[str, Mapping[str, str]], configfiles: Sequence[str] = (),
                 repo: str | os.PathLike | None = None,
                 run: Mapping[str, str] | None = None) -> tuple[dict[str, Any], dict[str, list[list[str]]]]:
    """Every value the manuscript reads, and the generated tables.

    Parameters
    ----------
    study : Study
        :func:`load_study`.
    figures : mapping
        Key -> what the text knows of the figure (:func:`dppla_bench.study.reporting.paper.build.figure_values`).
    configfiles : sequence of str
        The config files of the run.
    repo : path or None
        Where git is asked for the commit.
    run : mapping or None
        The recorded run (:func:`recorded_run`).

    Returns
    -------
    values : dict
        Nested; every leaf a string or a list of strings. Top-level keys: ``meta``,
        ``plan``, ``study``, ``claim_ids``, ``claims``, ``abstract``, ``comparisons``,
        ``sensitivity``, ``timescale``, ``breakpoints``, ``segmentation``,
        ``synthesis``, ``compression``, ``differentiation``, ``limits``, ``figures``,
        ``files``, ``repro``.
    tables : dict
        Name -> rows (header first), written as ``tables/<name>.csv``.
    """
    ids, cl, tabs = claim_values(study)
    values: dict[str, Any] = {
        "meta": {"title": "Optimal key samples of gestures, re-measured",
                 "subtitle": "A reproduction of DPPLA's target-based kinematics, compression, segmentation "
                             "and synthesis",
                 "authors": "dppla-bench"},
        "claim_ids": ids, "claims": cl, "abstract": abstract_values(ids, cl),
    }
    sections: dict[str, Callable[[], Section]] = {
        name: partial(section, study) for name, section in SECTIONS.items()}
    sections["sensitivity"] = partial(sensitivity_values, study, ids, {c: cl[c]["title"] for c in ids})
    for name, section in sections.items():
        values[name], rows = section()
        if rows is not None:
            tabs[name] = rows
    values["limits"] = limitation_values(study, ids, cl, values["comparisons"], values["sensitivity"],
                                         values["timescale"])
    values["figures"] = {k: dict(v) for k, v in figures.items()}
    values["files"] = {k: f"/tables/{k}.csv" for k in tabs}
    values["repro"] = repro_values(study.results, study.config, configfiles=configfiles, repo=repo, run=run)
    return values, tabs


def regime_values(study: Study) -> Section:
    """The regime: each recording's length, source rate, role and median stroke, and what
    length does to the statistics (the summary's lines on ``tables/regime.csv``).

    Parameters
    ----------
    study : Study

    Returns
    -------
    values : dict
        ``available``, ``lines`` (the summary's sentences), ``n``, ``n_long``.
    table : list of list of str or None
        One row per recording.
    """
    t = study.table("regime")
    if t is None:
        return {"available": "no"}, None
    rec = t[t["kind"] == "recording"].drop_duplicates("unit")
    rows = [["recording", "role", "length (s)", "source (Hz)", "median stroke (s)", "flags"]]
    for r in rec.itertuples():
        rows.append([str(r.unit), str(r.role), w.num(r.length_s, "{:.1f}"), w.num(r.source_hz, "{:g}"),
                     w.num(r.stroke_s, "{:.2f}"),
                     "\u2013" if _text(r.flags, "none") in ("", "none") else _text(r.flags)])
    long_ = t.loc[t["kind"] == "window", "unit"].nunique()
    lines = [w.plain(s[2:] if s.startswith("- ") else s) for s in regime.regime_lines(t)]
    return {"available": "yes", "lines": lines or ["No recording is long enough for windows."],
            "n": str(len(rec)), "n_long": str(long_)}, rows


def _no_table(values: Callable[[Study], dict[str, str]]) -> Callable[[Study], Section]:
    """A section of values only (no generated table)."""
    def section(study: Study) -> Section:
        return values(study), None
    section.__doc__ = values.__doc__
    return section


#: the paper's sections of values, each ``study -> (values, rows or None)``: the name is the
#: key of ``values.json`` and of its generated table (``tables/<name>.csv``); the claims,
#: the abstract, the sensitivity (it reads the claims' titles) and the limitations (they
#: read the other sections) are made around this loop by :func:`paper_values`
SECTIONS: dict[str, Callable[[Study], Section]] = {
    "plan": plan_values,
    "study": _no_table(study_values),
    "comparisons": comparison_values,
    "timescale": timescale_values,
    "breakpoints": _no_table(breakpoint_values),
    "segmentation": _no_table(segmentation_values),
    "synthesis": synthesis_values,
    "compression": compression_values,
    "differentiation": differentiation_values,
    "regime": regime_values,
}


def write_tables(tables: Mapping[str, Sequence[Sequence[str]]], out_dir: str | os.PathLike) -> list[Path]:
    """Write each table as ``out_dir/<name>.csv`` (strings, header first).

    Parameters
    ----------
    tables : mapping
        Name -> rows.
    out_dir : path

    Returns
    -------
    list of Path
        The files written.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, rows in tables.items():
        p = out / f"{name}.csv"
        with open(p, "w", newline="") as fh:
            csv.writer(fh, lineterminator="\n").writerows(rows)
        paths.append(p)
    return paths
