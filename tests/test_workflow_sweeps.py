"""Sweeps through the workflow: shared work, separate results, clear errors."""

import pandas as pd
import pytest
import yaml

from conftest import ROOT
from dppla_bench.methods import SPECS
from workflow_support import copy_workflow, planned_jobs, run_snakemake

pytestmark = pytest.mark.slow


def write_sweep(work, name, parameters):
    path = work / "config" / "sweeps" / f"{name}.yaml"
    path.write_text(yaml.safe_dump({"description": "test", "parameters": parameters}, sort_keys=False))


@pytest.mark.parametrize("name", sorted(p.stem for p in (ROOT / "config" / "sweeps").glob("*.yaml")))
def test_every_shipped_sweep_plans_a_run_per_value(tmp_path, name):
    work = copy_workflow(tmp_path)
    runs = yaml.safe_load((work / "config" / "sweeps" / f"{name}.yaml").read_text())["parameters"]
    (values,) = runs.values()
    jobs = planned_jobs(work, f"sweep={name}")
    assert jobs["aggregate_tables"] == len(values) and jobs["summarise_sweep"] == 1
    assert jobs["select_targets"] >= 1 and "plot_gesture" not in jobs  # tables, not per-gesture figures


def test_a_correlation_only_sweep_shares_the_targets_and_keeps_every_result(tmp_path):
    work = copy_workflow(tmp_path)
    write_sweep(work, "boot", {"bootstrap.n_resamples": [10, 30]})
    jobs = planned_jobs(work, "sweep=boot")
    # gestures, kinematics, targets and synthesis (every seed) once (first value); correlations per value
    assert jobs["make_gesture"] == 3 and jobs["select_targets"] == 3 and jobs["synthesise_gesture"] == 3
    assert jobs["estimate_kinematics"] == 3  # one differentiation, shared by every value
    assert jobs["analyse_gesture"] == 6 and jobs["aggregate_tables"] == 2
    run_snakemake(work, config=["sweep=boot"])
    assert not (work / "results" / "tables").exists()  # the main study is not touched
    table = pd.read_csv(work / "results" / "sweeps" / "boot" / "summary.csv")
    assert list(table.columns[:2]) == ["bootstrap.n_resamples", "gesture"] and "family" in table
    assert set(table["bootstrap.n_resamples"]) == {10, 30}
    key = ["gesture", "method", "rate", "measure", "reference"]
    a, b = (table[table["bootstrap.n_resamples"] == v].set_index(key).sort_index() for v in (10, 30))
    # every method x 3 rates x (3 measures + partial) x (reach seeds: estimated + exact; recording)
    assert len(a) == len(b) == len(SPECS) * 3 * (3 + 1) * (2 + 2 + 1)
    assert (a["pearson"] == b["pearson"]).all()  # same targets, same estimate
    assert (a["ci_low"] != b["ci_low"]).any()  # the interval is what changed
    assert (work / "results" / "sweeps" / "boot" / "summary.png").stat().st_size > 5000
    assert planned_jobs(work, "sweep=boot") == {}


@pytest.mark.parametrize("parameters,message", [
    ({"filter.cutof_hz": [6.0]}, "did you mean 'filter.cutoff_hz'"),
    ({"filter.cutoff_hz": [6.0, -2.0]}, "filter.cutoff_hz=-2.0 is rejected"),
    ({"filter.cutoff_hz": []}, "has no values"),
])
def test_a_bad_sweep_file_is_reported_before_any_job(tmp_path, parameters, message):
    work = copy_workflow(tmp_path)
    write_sweep(work, "bad", parameters)
    proc = run_snakemake(work, config=["sweep=bad"], check=False)
    assert proc.returncode != 0 and message in proc.stderr and "bad.yaml" in proc.stderr
    assert not (work / "results").exists()
