"""Where a run's time and memory go: the per-rule table of the jobs' benchmarks.

Every rule of the workflow writes a Snakemake ``benchmark:`` file per job
(``{study}/benchmarks/rules/<rule>/<job>.tsv``: wall seconds, peak resident memory,
CPU seconds). :func:`rule_table` sums them per rule into ``benchmarks/rules.csv``;
``python -m dppla_bench.study.reporting.jobs RESULTS`` writes it (``make reproduce``
does, after the run), and the README and the report quote it.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pandas as pd

from ..pipeline.tables import write_csv

#: columns of the per-rule table
RULE_COLUMNS = ["rule", "jobs", "wall_s", "cpu_s", "max_wall_s", "max_rss_mb", "mean_wall_s"]


def rule_table(results_dir: str | os.PathLike) -> pd.DataFrame:
    """The jobs' benchmarks of one run, summed per rule (the most expensive first).

    Parameters
    ----------
    results_dir : path
        A run's folder (``results``).

    Returns
    -------
    pandas.DataFrame
        :data:`RULE_COLUMNS`: the rule, its jobs, their wall and CPU seconds summed,
        the longest job, the largest peak resident memory of a job (MB) and the mean
        wall time of a job; a last row ``all`` over every rule. Empty when the run
        wrote no benchmark.
    """
    root = Path(results_dir) / "benchmarks" / "rules"
    rows = []
    for path in sorted(root.glob("*/*.tsv")) if root.is_dir() else []:
        b = pd.read_csv(path, sep="\t")
        if b.empty:
            continue
        last = b.iloc[-1]  # a job benchmarked once; with repeats, the last
        rss = pd.to_numeric(last.get("max_rss"), errors="coerce")
        cpu = pd.to_numeric(last.get("cpu_time"), errors="coerce")
        rows.append({"rule": path.parent.name, "s": float(last["s"]), "cpu": float(cpu), "rss": float(rss)})
    if not rows:
        return pd.DataFrame(columns=RULE_COLUMNS)
    jobs = pd.DataFrame(rows)
    g = jobs.groupby("rule")
    table = pd.DataFrame({"jobs": g.size(), "wall_s": g["s"].sum(), "cpu_s": g["cpu"].sum(min_count=1),
                          "max_wall_s": g["s"].max(), "max_rss_mb": g["rss"].max()}).reset_index()
    table["mean_wall_s"] = table["wall_s"] / table["jobs"]
    table = table.sort_values(["wall_s", "rule"], ascending=[False, True])
    total = {"rule": "all", "jobs": int(table["jobs"].sum()), "wall_s": table["wall_s"].sum(),
             "cpu_s": table["cpu_s"].sum(min_count=1), "max_wall_s": table["max_wall_s"].max(),
             "max_rss_mb": table["max_rss_mb"].max(), "mean_wall_s": table["wall_s"].sum() / table["jobs"].sum()}
    table = pd.concat([table, pd.DataFrame([total])], ignore_index=True)
    return table[RULE_COLUMNS].round({"wall_s": 1, "cpu_s": 1, "max_wall_s": 2, "max_rss_mb": 1, "mean_wall_s": 2})


def main(argv: list[str] | None = None) -> int:
    """Write ``RESULTS/benchmarks/rules.csv`` from the jobs' benchmarks.

    Parameters
    ----------
    argv : list of str or None
        ``[RESULTS]`` (default ``results``); None reads ``sys.argv[1:]``.

    Returns
    -------
    int
        0, or 2 for a bad command line.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    if len(argv) > 1:
        print("usage: python -m dppla_bench.study.reporting.jobs [RESULTS]", file=sys.stderr)
        return 2
    results = Path(argv[0] if argv else "results")
    table = rule_table(results)
    out = results / "benchmarks" / "rules.csv"
    write_csv(table, out)
    top = table.iloc[0] if len(table) > 1 else None
    line = f"{top['rule']} {top['wall_s']} s of {table.iloc[-1]['wall_s']} s" if top is not None else "no benchmark"
    print(f"per-rule table: {len(table) - 1} rules ({line}) -> {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
