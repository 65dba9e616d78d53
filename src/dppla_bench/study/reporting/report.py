"""The CI benchmark report: a Markdown summary of the engine and of the study."""

import os

import numpy as np
import pandas as pd

from ... import methods


def _table(df, floatfmt="{:.4g}"):
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        cells = [floatfmt.format(v) if isinstance(v, (float, np.floating)) else str(v) for v in r]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _pivot(d, values, index="n", columns="rate"):
    piv = d.pivot_table(index=index, columns=columns, values=values, aggfunc="first")
    piv.columns = [f"{values} @{c:.2f}" for c in piv.columns]
    return piv.reset_index()


def engine_markdown(engine: pd.DataFrame) -> list[str]:
    """The engine part of the report: exact against the plain DP, every method at the
    largest sizes, peak memory, the lower bound and ruptures.

    Parameters
    ----------
    engine : pandas.DataFrame
        The engine benchmark's table (``results/benchmarks/engine.csv``).

    Returns
    -------
    list of str
        Markdown lines.
    """
    from .bench import wide_runs  # the benchmark's module, only where its table is read

    out = ["## Engine", ""]
    e = engine[engine["method"] != "ruptures.Dynp"]
    d0 = e[e["d"] == e["d"].min()]
    exact = d0[d0["method"] == methods.exact_method()].set_index(["n", "rate"])["seconds"]
    plain = d0[d0["method"] == "dppla_unpruned"].set_index(["n", "rate"])["seconds"]
    if not plain.empty:
        r = pd.DataFrame({"exact_s": exact, "plain_dp_s": plain}).dropna().reset_index()
        r["exact/plain"] = r["exact_s"] / r["plain_dp_s"]
        out += [f"Exact DPPLA against the plain banded DP (d = {int(d0['d'].iloc[0])}; median seconds, "
                "JIT excluded; below 1 means exact is faster):", "",
                _table(_pivot(r, "exact/plain")), "", _table(r), ""]
    out += ["Median seconds and error ratio to the exact optimum, at the largest sizes:", ""]
    for n in sorted(d0.loc[d0["rate"].notna(), "n"].unique())[-2:]:  # the wide and error-bounded runs: own sizes
        d = d0[d0["n"] == n]
        piv = d.pivot_table(index="method", columns="rate", values=["seconds", "error_ratio"],
                            aggfunc="first")
        piv.columns = [f"{a} @{b:.2f}" for a, b in piv.columns]
        out += [f"### n = {n}, d = {int(d['d'].iloc[0])}", "", _table(piv.reset_index()), ""]
    wide = wide_runs(e)
    if not wide.empty:
        out += [f"Exact DPPLA at d = {int(wide['d'].iloc[0])} (a whole skeleton's dimension; one run each):", "",
                _table(wide[["n", "rate", "n_targets", "seconds", "peak_mb"]]), ""]
    worst = e[e["method"].isin(methods.names("relaxed"))]  # the relaxed variants, from the specs
    if not worst.empty:
        w = worst.groupby("method")["error_ratio"].max()
        out += ["Worst error ratio of the relaxed variants over every size, rate and dimension: "
                + ", ".join(f"{k} {v:.6f}" for k, v in w.items()), ""]
    mem = e[e["n"].isin(d0["n"].unique())].pivot_table(index="method", columns="n", values="peak_mb", aggfunc="max")
    mem.columns = [f"MB @n={c}" for c in mem.columns]
    out += ["Peak memory growth (MB, largest over rates and dimensions):", "",
            _table(mem.reset_index(), "{:.0f}"), ""]
    lb = d0[d0["method"] == "lower_bound"]
    if not lb.empty:
        out += ["`lower_bound` (seconds; its ratio to the optimum, 1 where it certifies it):", "",
                _table(_pivot(lb, "seconds").merge(_pivot(lb, "error_ratio"), on="n")), ""]
    r = engine[engine["method"] == "ruptures.Dynp"]
    if not r.empty:
        out += ["ruptures.Dynp with the same objective: "
                + "; ".join(f"n={int(x.n)}, M={int(x.n_targets)}: {x.seconds:.2f} s, "
                            f"{x.speedup_of_dppla:.0f}x slower than exact DPPLA, "
                            f"error ratio {x.error_ratio:.6f}" for x in r.itertuples()), ""]
    return out


def benchmark_markdown(engine: pd.DataFrame, correlations: pd.DataFrame, comparison: pd.DataFrame,
                       rate_distortion: pd.DataFrame | None = None) -> str:
    """Markdown text from the engine benchmark and the study tables.

    Parameters
    ----------
    engine : pandas.DataFrame
        As in :func:`engine_markdown`.
    correlations, comparison : pandas.DataFrame
        The study's correlations and paper-claim verdicts tables.
    rate_distortion : pandas.DataFrame, optional
        The compression table; without it, no compression section.

    Returns
    -------
    str
        The whole report, ending in a newline.
    """
    out = ["# dppla-bench: benchmark report", ""] + engine_markdown(engine)
    c = correlations[(correlations["reference"] == "estimated") & (correlations["method"] == methods.exact_method())]
    piv = c.pivot_table(index="gesture", columns="measure", values="pearson", aggfunc="mean")
    out += ["## Correlations (exact DPPLA, mean Pearson r over rates)", "", _table(piv.reset_index()), ""]
    out += ["## Paper claims (two-sided verdicts, exact DPPLA)", ""]
    v = comparison[comparison["method"] == methods.exact_method()] if "method" in comparison else comparison
    piv = v.pivot_table(index=["claim", "reference"], columns="verdict", values="unit", aggfunc="count",
                        fill_value=0)
    out += [_table(piv.reset_index()), ""]
    if rate_distortion is not None:
        rd = rate_distortion[rate_distortion["rmse"].notna()]
        for share in (0.05, 0.2):
            within = rd[(rd["share"] > 0) & (rd["share"] <= share + 1e-9)]
            if within.empty:
                continue
            best = within.groupby(["gesture", "scheme"])["rmse"].min().unstack("scheme")
            out += [f"## Compression: RMSE (mm) within {share:.0%} of the raw floats", "",
                    _table((best * 1000).reset_index()), ""]
    return "\n".join(out) + "\n"


def write_benchmark_report(engine_csv: str | os.PathLike, correlations_csv: str | os.PathLike,
                           verdicts_csv: str | os.PathLike, path: str | os.PathLike,
                           rate_distortion_csv: str | os.PathLike | None = None) -> str:
    """Write the report from the tables' paths; returns its text.

    Parameters
    ----------
    engine_csv, correlations_csv, verdicts_csv, rate_distortion_csv : path
        The tables of :func:`benchmark_markdown` (the last optional).
    path : path
        Where the Markdown goes.

    Returns
    -------
    str
        The report's text.
    """
    from ...utils import write_text

    rd = pd.read_csv(rate_distortion_csv) if rate_distortion_csv else None
    text = benchmark_markdown(pd.read_csv(engine_csv), pd.read_csv(correlations_csv), pd.read_csv(verdicts_csv), rd)
    write_text(path, text)
    return text
