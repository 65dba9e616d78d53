"""The per-rule table: the jobs' Snakemake benchmarks summed per rule."""

import pandas as pd
import pytest

from dppla_bench.study.reporting.jobs import RULE_COLUMNS, main, rule_table

HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def _bench(root, rule, job, s, rss, cpu):
    path = root / "benchmarks" / "rules" / rule / f"{job}.tsv"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + f"{s}\t0:00:01\t{rss}\t0\t0\t0\t0\t0\t50\t{cpu}\n")


def test_the_jobs_are_summed_per_rule_with_a_total(tmp_path):
    _bench(tmp_path, "select_targets", "a", 2.0, 300.0, 3.5)
    _bench(tmp_path, "select_targets", "b", 4.0, 500.0, 6.5)
    _bench(tmp_path, "make_gesture", "a", 1.0, 200.0, 0.9)
    t = rule_table(tmp_path)
    assert list(t.columns) == RULE_COLUMNS
    assert list(t["rule"]) == ["select_targets", "make_gesture", "all"]
    st = t.iloc[0]
    assert (st["jobs"], st["wall_s"], st["cpu_s"], st["max_wall_s"], st["max_rss_mb"], st["mean_wall_s"]) == \
        (2, 6.0, 10.0, 4.0, 500.0, 3.0)
    total = t.iloc[-1]
    assert total["jobs"] == 3 and total["wall_s"] == 7.0 and total["max_rss_mb"] == 500.0


def test_a_run_without_benchmarks_gives_an_empty_table(tmp_path):
    assert rule_table(tmp_path).empty


def test_the_command_writes_the_table_and_refuses_extra_arguments(tmp_path, capsys):
    _bench(tmp_path, "timescale", "all", 10.0, 800.0, 9.0)
    assert main([str(tmp_path)]) == 0
    written = pd.read_csv(tmp_path / "benchmarks" / "rules.csv")
    assert list(written["rule"]) == ["timescale", "all"]
    assert "timescale 10.0 s" in capsys.readouterr().err
    assert main(["a", "b"]) == 2


def test_the_summary_line_names_the_costliest_rules_and_the_largest_memory(tmp_path):
    from dppla_bench.study.reporting.readme import rule_times

    _bench(tmp_path, "select_targets", "a", 2.0, 300.0, 3.5)
    _bench(tmp_path, "plot_gesture", "a", 9.0, 900.0, 8.0)
    (line,) = rule_times(rule_table(tmp_path))
    assert "2 jobs, 11 job-seconds" in line and line.index("plot_gesture") < line.index("select_targets")
    assert line.endswith("900 MB (plot_gesture).")
    assert rule_times(rule_table(tmp_path / "nothing")) == []
