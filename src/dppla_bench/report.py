"""The CI benchmark report: a Markdown summary of the engine and of the study."""

import numpy as np
import pandas as pd


def _table(df, floatfmt="{:.4g}"):
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        cells = [floatfmt.format(v) if isinstance(v, (float, np.floating)) else str(v) for v in r]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def benchmark_markdown(engine, correlations, comparison, rate_distortion=None):
    """Markdown text from the engine benchmark and the study tables."""
    out = ["# dppla-bench: benchmark report", ""]
    e = engine[engine["method"] != "ruptures.Dynp"]
    out += ["## Engine", "",
            "Median seconds (JIT excluded) and error ratio to the exact optimum (or to the certified "
            "lower bound where exact DPPLA was not run), at the largest sizes:", ""]
    for n in sorted(e["n"].unique())[-2:]:
        d = e[(e["n"] == n) & (e["d"] == e["d"].min())]
        piv = d.pivot_table(index="method", columns="rate", values=["seconds", "error_ratio"], aggfunc="first")
        piv.columns = [f"{a} @{b:.2f}" for a, b in piv.columns]
        out += [f"### n = {n}, d = {int(d['d'].iloc[0])}", "", _table(piv.reset_index()), ""]
    worst = e[e["method"].isin(["dppla_window", "dppla_reduced", "dppla_nested"])]
    if not worst.empty:
        w = worst.groupby("method")["error_ratio"].max()
        out += ["Worst error ratio of the relaxed variants over every size and rate: "
                + ", ".join(f"{k} {v:.4f}" for k, v in w.items()), ""]
    if "dppla" in set(e["method"]):
        mem = e[e["method"].isin(["dppla", "dppla_unpruned"])]["peak_mb"].max()
        out += [f"Peak memory growth of exact DPPLA: {mem:.0f} MB.", ""]
    r = engine[engine["method"] == "ruptures.Dynp"]
    if not r.empty:
        out += ["ruptures.Dynp with the same objective: "
                + "; ".join(f"n={int(x.n)}: {x.seconds:.2f} s, {x.speedup_of_dppla:.0f}x slower, "
                            f"error ratio {x.error_ratio:.6f}" for x in r.itertuples()), ""]
    c = correlations[(correlations["reference"] == "estimated") & (correlations["method"] == "dppla")]
    piv = c.pivot_table(index="gesture", columns="measure", values="pearson", aggfunc="mean")
    out += ["## Correlations (exact DPPLA, mean Pearson r over rates)", "", _table(piv.reset_index()), ""]
    out += ["## Paper claims (two-sided verdicts, exact DPPLA)", ""]
    v = comparison[comparison["method"] == "dppla"] if "method" in comparison else comparison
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


def write_benchmark_report(engine_csv, correlations_csv, verdicts_csv, path, rate_distortion_csv=None):
    """Write the report from the tables' paths; returns its text."""
    from .utils import write_text

    rd = pd.read_csv(rate_distortion_csv) if rate_distortion_csv else None
    text = benchmark_markdown(pd.read_csv(engine_csv), pd.read_csv(correlations_csv), pd.read_csv(verdicts_csv), rd)
    write_text(path, text)
    return text
