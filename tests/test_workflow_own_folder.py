"""The README's "Study a folder of your own recordings", as a new user follows it: three shipped
recordings of three formats copied under names of their own into a temporary folder, the sheet
that `dppla-bench sheet` drafts for it (valid unedited), then Snakemake with that folder and
sheet: no planned job names a shipped recording, and the run ends with verdicts on the user's."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from conftest import DATA_DIR
from dppla_bench.study.pipeline import sheet
from workflow_support import SNAKEMAKE, copy_workflow

#: shipped recording -> the user's own file name (three formats: C3D, TRC, BVH)
OWN = {"kinematics_tennis_serve.c3d": "serve_take1.c3d", "ABD_NL001_FP03.trc": "abduction_a.trc",
       "60_09_scaled.bvh": "dance/salsa_take.bvh"}
SHIPPED = ("tennis_serve", "basket_sprint", "box_handling", "shoulder_abduction", "wave_bye", "salsa_09",
           "salsa_01", "hdm05_gestures", "karate_kata", "breakdance", "hand_reaches")
CLI = str(Path(sys.executable).with_name("dppla-bench"))


@pytest.fixture(scope="module")
def own(tmp_path_factory):
    """The workflow's copy, the user's folder and the drafted sheet (README: `dppla-bench sheet DIR --out`)."""
    work = copy_workflow(tmp_path_factory.mktemp("own") / "work")
    data = work.parent / "mocap"
    for src, dst in OWN.items():
        (data / dst).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(DATA_DIR / src, data / dst)
    proc = subprocess.run([CLI, "sheet", str(data), "--out", "config/mine.tsv"], cwd=work, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return work, data


#: the README's command (its own-folder recipe), on the tiny study's settings
def readme_command(data, *extra):
    return [SNAKEMAKE, "--cores", "all", *extra, "--configfile", "config/test.yaml", "--config",
            f"data_dir={data}", "recordings_sheet=config/mine.tsv", "synthetic=[]"]


def test_the_drafted_sheet_passes_the_schema_unedited_and_writes_its_defaults(own):
    work, _ = own
    rows = sheet.read_sheet(work / "config" / "mine.tsv")
    assert sorted(r["file"] for r in rows) == sorted(OWN.values())
    assert all(r["role"] == "domain" and r["compress"] == "yes" and r["skeleton"] == "no" for r in rows)
    text = (work / "config" / "mine.tsv").read_text()
    assert "\tdomain\tyes\tno\t" in text  # the defaults written, not left empty
    serve = next(r for r in rows if r["file"] == "serve_take1.c3d")
    assert isinstance(serve["endpoint"], list)  # a midpoint, written a;b


def test_a_dry_run_with_the_users_sheet_plans_no_job_naming_a_shipped_recording(own):
    work, data = own
    proc = subprocess.run(readme_command(data, "-n"), cwd=work, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = proc.stdout + proc.stderr
    named = sorted({s for s in SHIPPED if re.search(rf"\b{s}\b", out)})
    assert not named, named
    assert "serve_take1" in out and "abduction_a" in out and "dance_salsa_take" in out


@pytest.mark.slow
def test_the_readme_recipe_ends_with_verdicts_on_the_users_recordings(own):
    work, data = own
    targets = ["results/tables/verdicts.csv", "results/tables/regime.csv"]
    proc = subprocess.run(readme_command(data, *targets), cwd=work, capture_output=True, text=True, timeout=3000)
    assert proc.returncode == 0, proc.stderr[-4000:]
    v = pd.read_csv(work / targets[0])
    mine = {r["name"] for r in sheet.read_sheet(work / "config" / "mine.tsv")}
    judged = v[v["source"] == "recorded"]
    assert set(judged["unit"]) == mine and set(judged["scope"]) == {"domain"}
    regime = pd.read_csv(work / targets[1])
    assert set(regime.loc[regime["kind"] == "recording", "unit"]) == mine
