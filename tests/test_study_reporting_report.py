"""The CI benchmark report from small synthetic tables: what its tables say."""

import dataclasses

import numpy as np
import pandas as pd

from dppla_bench.study.reporting import report
from dppla_bench.methods import SPECS, names


def _tables(md):
    """``{heading line: rows}`` of every Markdown table, rows as ``{column: cell}``."""
    out, lines = {}, md.splitlines() + [""]
    for k, line in enumerate(lines[:-1]):
        if line.startswith("|") and lines[k + 1].startswith("|---"):
            head = [c.strip() for c in line.strip("|").split("|")]
            rows = []
            for row in lines[k + 2:]:
                if not row.startswith("|"):
                    break
                rows.append(dict(zip(head, (c.strip() for c in row.strip("|").split("|")))))
            title = next(x for x in reversed(lines[:k]) if x.strip() and not x.startswith("|"))
            out.setdefault(title, []).append(rows)
    return out


def _engine(methods, rng):
    rows = []
    for n in (100, 200, 400):
        for rate in (0.5, 0.9):
            for m in methods:
                rows.append({"method": m, "n": n, "d": 3, "rate": rate, "n_targets": int((1 - rate) * n),
                             "seconds": float(rng.uniform(0.01, 1.0)), "peak_mb": float(rng.uniform(1, 50)),
                             "error": 1.0, "error_ratio": 1.0 if m in ("dppla", "dppla_unpruned")
                             else float(1 + rng.uniform(0, 0.1)), "reference": "exact"})
    return pd.DataFrame(rows)


def test_exact_over_plain_is_the_ratio_of_their_seconds(rng):
    e = _engine(["dppla", "dppla_unpruned", "lower_bound", "uniform"], rng)
    md = "\n".join(report.engine_markdown(e))
    title = next(t for t in _tables(md) if t.startswith("Exact DPPLA against the plain banded DP"))
    pivot, long = _tables(md)[title]
    sec = e.set_index(["method", "n", "rate"])["seconds"]
    for row in pivot:
        n = int(row["n"])
        for rate in (0.5, 0.9):
            want = sec[("dppla", n, rate)] / sec[("dppla_unpruned", n, rate)]
            assert np.isclose(float(row[f"exact/plain @{rate:.2f}"]), want, rtol=1e-3)
    assert len(pivot) == 3 and len(long) == 6
    assert not any(t.startswith("Exact DPPLA against") for t in _tables(
        "\n".join(report.engine_markdown(e[e["method"] != "dppla_unpruned"]))))  # no plain DP: no section


def test_relaxed_summary_lists_the_relaxed_methods_of_the_specs(rng, monkeypatch):
    toy = dataclasses.replace(SPECS["dppla_window"], name="toy_relaxed")
    monkeypatch.setitem(SPECS, "toy_relaxed", toy)
    e = _engine(["dppla", "lower_bound", "uniform", "douglas_peucker", *names("relaxed")], rng)
    line = next(x for x in report.engine_markdown(e) if x.startswith("Worst error ratio"))
    listed = dict(part.rsplit(" ", 1) for part in line.split(": ", 1)[1].split(", "))
    assert sorted(listed) == sorted(names("relaxed")) and "toy_relaxed" in listed
    worst = e.groupby("method")["error_ratio"].max()
    assert all(np.isclose(float(v), worst[k], atol=1e-6) for k, v in listed.items())


def test_largest_sizes_only_and_memory_per_method(rng):
    e = _engine(["dppla", "uniform"], rng)
    md = report.engine_markdown(e)
    assert "### n = 200, d = 3" in md and "### n = 400, d = 3" in md and "### n = 100, d = 3" not in md
    (mem,) = _tables("\n".join(md))["Peak memory growth (MB, largest over rates and dimensions):"]
    for row in mem:
        mine = e[(e["method"] == row["method"]) & (e["n"] == 400)]
        assert float(row["MB @n=400"]) == round(mine["peak_mb"].max())


def test_benchmark_markdown_summarises_exact_dppla_only(rng):
    corr = pd.DataFrame({"gesture": ["g"] * 4, "measure": ["velocity"] * 4, "reference": "estimated",
                         "method": ["dppla", "dppla", "uniform", "uniform"], "pearson": [0.9, 0.7, 0.1, 0.1]})
    verdicts = pd.DataFrame({"claim": ["c", "c", "c"], "reference": "estimated",
                             "verdict": ["holds", "fails", "holds"],
                             "unit": ["a", "b", "c"], "method": ["dppla", "dppla", "uniform"]})
    md = report.benchmark_markdown(_engine(["dppla", "uniform"], rng), corr, verdicts)
    t = _tables(md)
    (c,) = t["## Correlations (exact DPPLA, mean Pearson r over rates)"]
    assert c == [{"gesture": "g", "velocity": "0.8"}]
    (v,) = t["## Paper claims (two-sided verdicts, exact DPPLA)"]
    assert v == [{"claim": "c", "reference": "estimated", "fails": "1", "holds": "1"}]


def test_a_wide_run_of_its_own_size_has_its_own_table(rng):
    """The whole-skeleton runs (d = 129, sizes of their own) leave the per-size tables and
    the memory table to the regular runs."""
    e = _engine(["dppla", "uniform"], rng)
    wide = pd.DataFrame([{"method": "dppla", "n": 1000, "d": 129, "rate": 0.9, "n_targets": 100, "seconds": 0.5,
                          "peak_mb": 3.0, "error": 1.0, "error_ratio": 1.0, "reference": "exact"}])
    md = "\n".join(report.engine_markdown(pd.concat([e, wide], ignore_index=True)))
    assert "### n = 400, d = 3" in md and "### n = 1000" not in md
    (table,) = _tables(md)["Exact DPPLA at d = 129 (a whole skeleton's dimension; one run each):"]
    assert table[0]["n"] == "1000"
    (mem,) = _tables(md)["Peak memory growth (MB, largest over rates and dimensions):"]
    assert "MB @n=1000" not in mem[0]
