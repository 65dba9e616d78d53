"""The per-unit verdicts as Markdown: one table per claim, the domain's units first."""

import numpy as np
import pandas as pd

from .plan import VERDICTS

#: how each verdict is marked in the tables
MARKS = {"reproduced": "**reproduced**", "exceeded": "**exceeded**", "inconclusive": "*inconclusive*",
         "contradicted": "*contradicted*"}


def _num(x, fmt="{:.3f}"):
    return "n/a" if x is None or not np.isfinite(x) else fmt.format(x)


def verdicts_markdown(verdicts: pd.DataFrame, title: str = "Paper claims: verdicts per unit") -> str:
    """Markdown of :func:`dppla_bench.study.claims.unit_verdicts`.

    Each claim gets its reading, the domain's tally against each reference (a unit
    is counted once per reference, so these match the summary's tallies) and a
    table: unit, scope (``domain`` units make the paper's tallies; ``length`` checks,
    ``control`` and ``other`` do not), source, seeds, reference, verdict, the value at
    the worst rate with its interval, and the rates where the unit's claim holds.

    Parameters
    ----------
    verdicts : pandas.DataFrame
        The per-unit verdicts.
    title : str
        The top heading.

    Returns
    -------
    str
    """
    lines = [f"# {title}", "",
             "Each unit's interval at every rate of the claim (a gesture: its bootstrap over blocks of time;",
             "a synthetic family: the t interval over its seeds), uncorrected: **reproduced** when every rate's",
             "interval clears the threshold, **exceeded** when every rate's clears the paper's level plus its",
             "tolerance, *contradicted* when some rate's lies wholly below the threshold, *inconclusive*",
             "otherwise, n/a where a rate has too few pairs or a degenerate truth. `holds at`: the rates of the",
             "whole grid where the unit's interval clears the threshold.", ""]
    for claim, v in verdicts.groupby("claim", sort=False):
        dom = v[v["scope"] == "domain"]
        tally = []
        for ref, d in dom.groupby("reference", sort=False):
            counts = d["verdict"].value_counts()
            tally.append(f"against the {ref} measures, " + ", ".join(f"{k} {counts.get(k, 0)}" for k in VERDICTS))
        lines += [f"## {claim}: {v['reading'].iloc[0]}", "",
                  "Domain tally (units of the domain): " + ("; ".join(tally) or "no unit") + ".", "",
                  "| unit | scope | source | seeds | reference | verdict | worst rate | value [interval] | holds at |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for _, r in v.iterrows():
            mark = MARKS.get(r["verdict"], r["verdict"])
            lines.append(f"| {r['unit']} | {r['scope']} | {r['source']} | {r['n_seeds']} | {r['reference']} | "
                         f"{mark} | {_num(r['at'], '{:.2f}')} | {_num(r['value'])} "
                         f"[{_num(r['low'])}, {_num(r['high'])}] | {r.get('holds_at', '')} |")
        lines.append("")
    return "\n".join(lines) + "\n"
