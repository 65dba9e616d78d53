"""The workflow when things go wrong: a killed run, a failing recording."""

import os
import signal
import subprocess
import time

import pytest

from conftest import DATA_DIR
from workflow_support import SNAKEMAKE, STUDY_TABLES, copy_workflow, run_snakemake

pytestmark = pytest.mark.slow


def test_a_second_run_killed_and_resumed_gives_byte_identical_tables(tiny_run, tmp_path):
    """The same config in another folder gives the tables of the tiny study's run, byte
    for byte, although the run is killed mid-job and resumed; and the killed job's
    temporary files are gone. The kill comes in the first gesture's target selection,
    so nearly all of the study is computed again: this is also the check that the same
    config gives the same tables."""
    ref = tiny_run
    work = copy_workflow(tmp_path / "killed")
    cmd = [SNAKEMAKE, "--cores", "all", "--configfile", "config/test.yaml", "--config", f"data_dir={DATA_DIR}"]
    proc = subprocess.Popen(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    log = work / "results" / "logs" / "select_targets" / "reach_s1-0.5mm.log"
    deadline = time.time() + 300
    while time.time() < deadline and not (log.exists() and "dppla rate" in log.read_text()):
        time.sleep(0.05)
    assert proc.poll() is None, "the run ended before it could be killed"
    os.killpg(proc.pid, signal.SIGKILL)  # mid-job: targets of some methods written, not all
    proc.wait()
    assert not (work / "results" / "tables" / "correlations.csv").exists()
    run_snakemake(work, "--unlock")
    run_snakemake(work)  # the default profile has rerun-incomplete
    differ = [name for name in STUDY_TABLES
              if (work / "results" / "tables" / name).read_bytes() != (ref / "results" / "tables" / name).read_bytes()]
    assert differ == [], f"tables differ after the resumed run: {differ}"
    assert not list((work / "results").rglob("*.tmp*"))


def test_a_failing_recording_fails_its_jobs_only(tmp_path):
    work = copy_workflow(tmp_path)
    sheet = work / "config" / "test_recordings.tsv"
    sheet.write_text(sheet.read_text().replace("\tcentusrs\t", "\tcentusr\t"))
    # the study's correlation table (it needs every gesture) and the per-gesture tables of a synthetic one
    per = work / "results" / "tables" / "gestures" / "reach_s1-0.5mm"
    names = ("correlations.csv", "segmentation.csv", "synthesis.csv")
    proc = run_snakemake(work, "--keep-going", "results/tables/correlations.csv",
                         *(str((per / n).relative_to(work)) for n in names), check=False)
    assert proc.returncode != 0
    log = (work / "results" / "logs" / "make_gesture" / "shoulder_abduction.log").read_text()
    assert "no marker or joint named 'centusr'" in log and "centusrs" in log
    for name in names:
        assert (per / name).exists()
    assert (work / "results" / "tables" / "gestures" / "reach_s2-0.5mm" / "correlations.csv").exists()
    assert not (work / "results" / "tables" / "correlations.csv").exists()
    assert not (work / "results" / "gestures" / "shoulder_abduction.npz").exists()
