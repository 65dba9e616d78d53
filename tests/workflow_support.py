"""Running the workflow from tests: a temporary copy, the tiny config, job plans."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import DATA_DIR, ROOT

SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
STUDY_TABLES = ["correlations.csv", "paired.csv", "errors.csv", "primary.csv", "verdicts.csv", "comparisons.csv",
                "breakpoints.csv", "drops.csv", "gestures.csv", "differentiation.csv", "segmentation.csv", "synthesis.csv",
                "rate_distortion.csv", "sensitivity.csv", "timescale.csv", "differences.csv", "curves.csv"]


def copy_workflow(dest):
    """A copy of the workflow (not of the data: ``data_dir`` points at the repo's)."""
    dest.mkdir(parents=True, exist_ok=True)
    for name in ("Snakefile", "workflow", "config", "profiles", "paper"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dest / name)
    return dest


def snakemake_command(*extra, config=()):
    """The command line of Snakemake on the tiny config, locally on every core; ``config``
    adds ``--config`` entries."""
    return [SNAKEMAKE, "--cores", "all", *extra, "--configfile", "config/test.yaml",
            "--config", f"data_dir={DATA_DIR}", *config]


def run_snakemake(workdir, *extra, config=(), check=True, timeout=900, env=None):
    """Snakemake on the tiny config in ``workdir`` (:func:`snakemake_command`); ``env``
    replaces the environment (e.g. a ``PYTHONPATH`` to a copy of the package)."""
    cmd = snakemake_command(*extra, config=config)
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout, env=env)
    if check and proc.returncode != 0:
        pytest.fail(f"snakemake failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    return proc


def planned_jobs(workdir, *config):
    """``{rule: count}`` of the jobs a dry run plans (empty: nothing to do)."""
    proc = run_snakemake(workdir, "--dry-run", config=config)
    out = proc.stdout + proc.stderr
    if "Nothing to be done" in out:
        return {}
    table = out[out.index("Job stats:"):].split("total")[0]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)\s*$", table, re.M) if m.group(1) != "all"}


#: the corpus runs (about 420 jobs: minutes on 2 cores) only where DPPLA_CORPUS=1
CORPUS = pytest.mark.skipif(os.environ.get("DPPLA_CORPUS") != "1",
                            reason="the corpus of 105 recordings takes minutes; DPPLA_CORPUS=1 runs it")
#: the corpus: every shipped recording without simulated gaps, cut into overlapping segments
CORPUS_SEGMENT_S, CORPUS_HOP_S = 2.5, 0.8
#: the corpus runs up to the study's tables (per recording, and over the corpus)
CORPUS_TARGET = "results/tables/correlations.csv"
CORPUS_CONFIG = ["recordings_sheet=config/corpus_recordings.tsv", "synthetic=[]"]


def corpus_copy(dest):
    """A copy of the workflow whose config/corpus_recordings.tsv holds the corpus (at
    least 100 recordings); run it with ``config=CORPUS_CONFIG`` on ``CORPUS_TARGET``."""
    from dppla_bench.study.pipeline import sheet

    work = copy_workflow(dest)
    rows = [r for r in sheet.read_sheet(ROOT / "config" / "recordings.tsv") if r["name"] != "tennis_serve_nan"]
    corpus = sheet.segments(rows, CORPUS_SEGMENT_S, CORPUS_HOP_S)
    comment = f"segments of {CORPUS_SEGMENT_S:g} s every {CORPUS_HOP_S:g} s of the shipped recordings"
    (work / "config" / "corpus_recordings.tsv").write_text(sheet.format_sheet(corpus, [comment]))
    return work, [r["name"] for r in corpus]


def check_corpus(work, names):
    """Per-recording tables for every recording, and the corpus tables over all of them."""
    import pandas as pd

    res = work / "results" / "tables"
    missing = [n for n in names if not (res / "gestures" / n / "correlations.csv").is_file()]
    assert not missing, f"no tables for {missing[:5]}"
    assert sorted(pd.read_csv(res / "gestures.csv")["gesture"]) == sorted(names)
    assert set(pd.read_csv(res / "correlations.csv")["gesture"]) == set(names)


def record_corpus(where, names, seconds, test):
    """A row of results/benchmarks/corpus.csv: recordings per minute, with the machine."""
    from dppla_bench.utils import machine, record_row

    record_row(ROOT / "results" / "benchmarks" / "corpus.csv",
               {"test": test, "where": where, "recordings": len(names), "segment_s": CORPUS_SEGMENT_S,
                "seconds": round(seconds, 1), "per_minute": round(len(names) / seconds * 60, 2), **machine()},
               replace={"where": where})
