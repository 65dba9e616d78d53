"""Stage 5: the paper's claims (its figure 3) tested on the correlation table."""

from __future__ import annotations

import pandas as pd

#: the paper's claims (its figure 3), as tests on the exact-DPPLA correlations
CLAIMS = [
    ("velocity", "r close to 1 (>= 0.95) at every rate 0.50-0.95", 0.50, 0.95, 0.95),
    ("acceleration", "r about 0.9 (>= 0.85) up to 0.70", 0.50, 0.70, 0.85),
    ("acceleration", "r falls beyond 0.70 (mean drop >= 0.1)", 0.75, 0.95, None),
    ("curvature", "r about 0.85 (>= 0.80) up to 0.80", 0.50, 0.80, 0.80),
]


def paper_comparison(corr: pd.DataFrame, method: str = "dppla", reference: str = "estimated") -> pd.DataFrame:
    """Whether each claim of the paper holds, per gesture, with what was measured."""
    d = corr[(corr["method"] == method) & (corr["reference"] == reference)]
    rows = []
    for gid, g in d.groupby("gesture", sort=False):
        for measure, claim, lo, hi, thr in CLAIMS:
            m = g[g["measure"] == measure]
            inside = m[(m["rate"] >= lo - 1e-9) & (m["rate"] <= hi + 1e-9)]
            if inside.empty:
                continue
            if thr is not None:
                measured = float(inside["pearson"].min())
                holds = bool(measured >= thr)
                text = f"min r = {measured:.3f} over rates {inside['rate'].min():.2f}-{inside['rate'].max():.2f}"
            else:
                before = m[m["rate"] <= 0.70 + 1e-9]["pearson"].mean()
                measured = float(before - inside["pearson"].mean())
                holds = bool(measured >= 0.1)
                text = f"mean r {before:.3f} up to 0.70, {inside['pearson'].mean():.3f} beyond (drop {measured:.3f})"
            rows.append({"gesture": gid, "measure": measure, "claim": claim, "measured": measured,
                         "holds": holds, "detail": text})
    return pd.DataFrame(rows, columns=["gesture", "measure", "claim", "measured", "holds", "detail"])


def paper_comparison_markdown(table: pd.DataFrame, corr: pd.DataFrame) -> str:
    """A short Markdown verdict of the paper's claims."""
    lines = ["# Paper claims vs this study", "",
             "Exact DPPLA, target-based measures against the instantaneous ones estimated from the",
             "filtered trajectory (Pearson r; velocity and curvature on logs).", ""]
    for gid, g in table.groupby("gesture", sort=False):
        n_ok = int(g["holds"].sum())
        lines.append(f"## {gid}: {n_ok} of {len(g)} claims hold")
        for _, r in g.iterrows():
            mark = "holds" if r["holds"] else "FAILS"
            lines.append(f"- {r['claim']}: **{mark}** ({r['detail']})")
        ex = corr[(corr["gesture"] == gid) & (corr["method"] == "dppla") & (corr["reference"] == "exact")]
        if not ex.empty:
            s = ex.groupby("measure")["pearson"].mean()
            lines.append("- against the exact ground truth instead, mean r: "
                         + ", ".join(f"{k} {v:.3f}" for k, v in s.items()))
        lines.append("")
    return "\n".join(lines) + "\n"
