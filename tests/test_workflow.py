"""The workflow end to end on the tiny config, in a temporary copy."""

import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from conftest import PLAN, ROOT
from dppla_bench.methods import SPECS
from workflow_support import copy_workflow, planned_jobs, run_snakemake

pytestmark = pytest.mark.slow


def test_workflow_writes_the_tables_and_figures(tiny_run):
    res = tiny_run / "results"
    corr = pd.read_csv(res / "tables" / "correlations.csv")
    for col in ["gesture", "method", "rate", "n_targets", "measure", "pearson", "spearman", "n_used",
                "ci_low", "ci_high", "n_excluded", "reference"]:
        assert col in corr.columns
    assert set(corr["method"]) == set(SPECS)  # config/test.yaml runs every registered method
    assert set(corr["measure"]) == {"velocity", "acceleration", "curvature", "curvature_given_speed"}
    assert sorted(corr["rate"].unique()) == [0.5, 0.8, 0.95]
    assert set(corr["gesture"]) == {"reach_s1-0.5mm", "reach_s2-0.5mm", "shoulder_abduction"}
    assert set(corr["family"]) == {"reach-0.5mm", "shoulder_abduction"} and set(corr["seed"]) == {0, 1, 2}
    # one row per gesture x method x rate x measure x reference
    assert not corr.duplicated(["gesture", "method", "rate", "measure", "reference"]).any()
    assert len(corr) == len(SPECS) * 3 * (3 + 1) * (2 + 2 + 1)  # seeds: estimated + exact; recording: estimated
    v = corr[(corr.method == "dppla") & (corr.measure == "velocity") & (corr.rate == 0.8)]
    assert (v["pearson"] > 0.9).all()
    err = pd.read_csv(res / "tables" / "errors.csv")
    exact = err[err.method == "dppla"]
    assert (exact["error_ratio"] == 1.0).all()
    assert (err["error_ratio"] >= 1 - 1e-9).all()
    for fig in ["fig3_correlation_vs_rate.png", "fig3_units.png", "verdicts.png", "methods_comparison.png",
                "differentiation.png",
                "fig1_targets/reach_s1-0.5mm.png", "fig2_zscored/shoulder_abduction.svg",
                "fig3_correlation_vs_rate/reach_s1-0.5mm.png", "fig4_segmentation/shoulder_abduction.png", "geometry.png"]:
        assert (res / "figures" / fig).stat().st_size > 1000
    assert "reach-0.5mm" in (res / "verdicts.md").read_text()  # the family
    assert not (res / "figures" / "fig1_targets" / "reach_s2-0.5mm.png").exists()  # figures: first seed only
    verdicts = pd.read_csv(res / "tables" / "verdicts.csv", keep_default_na=False)
    assert set(verdicts["verdict"]) <= {"reproduced", "exceeded", "inconclusive", "contradicted", "n/a"}
    assert verdicts[verdicts["unit"] == "reach-0.5mm"]["n_seeds"].eq(2).all()
    primary = pd.read_csv(res / "tables" / "primary.csv", keep_default_na=False)
    assert list(primary["claim"]) == list(PLAN["claims"])  # one row per claim of the plan, in its order
    summary = (res / "summary.md").read_text()
    head = summary.split("<!-- headline:begin -->")[1].split("<!-- headline:end -->")[0]
    assert head.lstrip().startswith("- **Velocity**") and all(f"**{v}**" in head for v in primary["verdict"])
    assert "Sensitivity (cutoff: 5 values)" in head and "Time-scale law" in head
    sens = pd.read_csv(res / "tables" / "sensitivity.csv", keep_default_na=False)
    assert len(sens) == 5 * len(primary) and set(sens["flipped"].astype(str)) <= {"True", "False"}
    log = (res / "logs" / "select_targets" / "reach_s1-0.5mm.log").read_text()
    assert log.count("dppla rate") == 3 and log.count("uniform rate") == 3


def test_a_config_error_is_reported_before_any_job(tmp_path):
    work = copy_workflow(tmp_path)
    path = work / "config" / "test.yaml"
    good = path.read_text()
    path.write_text(good.replace("rates: [0.50, 0.80, 0.95]", "rates: [0.50, 1.5]"))
    proc = run_snakemake(work, check=False)
    assert proc.returncode != 0
    assert "1.5" in proc.stderr and "rates" in proc.stderr
    assert not (work / "results").exists()
    path.write_text(good.replace("target_curvature:", "target_curvatur:"))
    proc = run_snakemake(work, check=False)
    assert proc.returncode != 0 and "target_curvatur" in proc.stderr
    path.write_text(good)  # a method's option out of its spec's bounds: the schema derived from the specs
    proc = run_snakemake(work, check=False, config=['methods={"dppla_window": {"w": 0.5}}'])
    assert proc.returncode != 0 and "methods.dppla_window.w: 0.5 is less than or equal to the minimum" in proc.stderr
    assert not (work / "results").exists()


def test_snakefmt_check():
    snakefmt = Path(sys.executable).with_name("snakefmt")
    files = [str(ROOT / "Snakefile"), *map(str, sorted((ROOT / "workflow" / "rules").glob("*.smk")))]
    proc = subprocess.run([str(snakefmt), "--check", *files], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_snakemake_lint(tmp_path):
    """No lint applies but the conda/container one: this workflow installs with pip
    into one pinned environment (see the README)."""
    work = copy_workflow(tmp_path)
    proc = run_snakemake(work, "--lint", check=False)
    out = proc.stdout + proc.stderr
    lints = [line.strip() for line in out.splitlines() if line.startswith("    * ")]
    assert lints, out  # the linter ran
    others = [x for x in lints if not x.startswith("* Specify a conda environment or container")]
    assert not others, out


def test_html_report(tiny_run):
    proc = run_snakemake(tiny_run, "--report", "results/report.html", check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    html = (tiny_run / "results" / "report.html").read_text(errors="replace")
    assert len(html) > 100_000
    for category in ("Correlations", "Engine", "Segmentation", "Synthesis", "Paper comparison", "Kinematics"):
        assert category in html


def test_cluster_generic_executor_runs_each_job_as_its_own_process(tiny_run, tmp_path):
    """Jobs submitted through a (local) cluster executor give the same tables: one
    gesture's chain of the correlation stage (its gesture, kinematics, targets and
    analysis, four jobs, each in a process of its own and reading only files)."""
    work = copy_workflow(tmp_path)
    per = Path("results") / "tables" / "gestures" / "reach_s1-0.5mm"
    tables = [per / "correlations.csv", per / "errors.csv"]
    proc = run_snakemake(work, "--profile", "profiles/cluster-local", *map(str, tables))
    assert proc.stderr.count("with external jobid") == 4 and "4 of 4 steps (100%) done" in proc.stderr, \
        proc.stderr[-2000:]
    for name in tables:
        assert (work / name).read_bytes() == (tiny_run / name).read_bytes(), name


FIGURE_RULES = {"plot_gesture", "plot_synthesis"}
#: the paper reads the tables, the figures and the whole config (its digest is printed)
PAPER_RULES = {"build_paper"}


@pytest.mark.parametrize("change,expected", [
    ((), set()),
    (("filter={cutoff_hz: 6.0}",), None),
    # the segmentation is aggregated with the correlations: the synthesis is not touched
    # the sensitivity's bootstrap is its own: its sweeps are not rerun, only compared again with the study
    # (and what reads the correlations' intervals: the regime, the stroke gaps and their figure)
    (('bootstrap={"n_resamples": 20}',), {"analyse_gesture", "aggregate_tables", "judge_claims", "aggregate_sensitivity",
                                          "write_summary", "plot_summary", "plot_gesture", "regime", "stroke_gaps",
                                          "plot_stroke_gaps"} | PAPER_RULES),
    (("figures={rate: 0.5}",), FIGURE_RULES | PAPER_RULES),
])
def test_a_changed_config_key_reruns_exactly_what_depends_on_it(tiny_run, change, expected):
    jobs = planned_jobs(tiny_run, *change)
    if expected is None:  # the filter: every gesture and everything after it
        assert jobs["make_gesture"] == 3 and jobs["select_targets"] == 3 and jobs["analyse_gesture"] == 3
    else:
        assert set(jobs) == expected, jobs


def test_a_nested_command_line_value_is_typed_by_the_schema(tiny_run):
    proc = run_snakemake(tiny_run, "--dry-run", config=['bootstrap={"n_resamples": 20, "level": 0.9}'])
    assert proc.returncode == 0 and "is not of type" not in proc.stderr


def _make_recipe(target):
    """The command lines of ``target``'s recipe in the Makefile."""
    lines = (ROOT / "Makefile").read_text().split(f"\n{target}:", 1)[1].split("\n\n", 1)[0].splitlines()[1:]
    return [ln.strip() for ln in lines if ln.startswith("\t")]


def test_after_make_reproduce_an_unchanged_rerun_plans_nothing(tiny_run, tmp_path):
    """``make reproduce``'s steps on the tiny study (the timed run, which appends its wall
    time to ``runs.csv``; the per-rule table; the paper rebuilt to quote that time, inside
    the workflow), then an unchanged dry run: nothing is planned, the paper included."""
    import shutil

    recipe = _make_recipe("reproduce")
    assert [ln.split()[0] for ln in recipe] == ["$(TIMED)", "$(BIN)/python", "$(BIN)/snakemake"], recipe
    assert recipe[-1].endswith("results/paper.pdf"), "make reproduce must end in the workflow's paper rule"
    work = shutil.copytree(tiny_run, tmp_path / "work", symlinks=True)
    from workflow_support import snakemake_command

    timed = [sys.executable, "-m", "dppla_bench.study.pipeline.timed", "results/benchmarks/runs.csv", "reproduce",
             "--", *snakemake_command()]
    subprocess.run(timed, cwd=work, check=True, capture_output=True, timeout=900)
    subprocess.run([sys.executable, "-m", "dppla_bench.study.reporting.jobs", "results"], cwd=work, check=True,
                   capture_output=True, timeout=300)
    paper = work / "results" / "paper.pdf"
    before = paper.stat().st_mtime_ns
    run_snakemake(work, "results/paper.pdf")
    assert paper.stat().st_mtime_ns > before, "the new wall time must reach the paper"
    assert planned_jobs(work) == {}
