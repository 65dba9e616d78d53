"""The README's measured numbers are generated, never typed: they match docs/summary.md."""

import pandas as pd

from conftest import ROOT
from dppla_bench.study.reporting import readme
from dppla_bench.study.analyses.compression_summary import compression_lines


def test_readme_block_is_the_committed_summary():
    text = (ROOT / "README.md").read_text()
    assert readme.check_readme(text, (ROOT / "docs" / "summary.md").read_text()) == []


MACHINE = {"node": "ci-7", "cpus": 2, "platform": "Linux-6.1-x86_64-with-glibc2.36", "when": "2026-12-17T20:00:00Z"}


def test_measured_lines_come_from_the_tables():
    runs = pd.DataFrame({"name": ["reproduce", "sweep noise config/test.yaml", "reproduce"], "command": "x",
                         "cores": 2, "seconds": [700.0, 95.0, 540.0], "returncode": [0, 0, 0], **MACHINE})
    on = "on ci-7 (2 CPUs, Linux-6.1-x86_64-with-glibc2.36), 2026-12-17"
    assert readme.run_times(runs) == [f"- `make reproduce` (the whole study, 2 cores): 9.0 min wall-clock, {on}."]
    assert readme.sweep_times(runs) == [f"- `make sweep NAME=noise CONFIG=config/test.yaml`: 95 s, {on}."]
    old = runs.drop(columns=list(MACHINE))  # a table written before the machine was recorded
    assert readme.run_times(old)[0].endswith("min wall-clock, on a machine not recorded.")
    assert ("tables/compression_summary.csv", compression_lines) in readme.SOURCES  # the peers and Blender
    corpus = pd.DataFrame([{"test": "pytest tests/test_workflow_corpus.py", "where": "locally", "recordings": 108,
                            "segment_s": 2.5, "seconds": 300.0, "per_minute": 21.6, **MACHINE}])
    assert readme.corpus(corpus) == [f"- `pytest tests/test_workflow_corpus.py` (108 recordings of 2.5 s, locally): 21.6 "
                                     f"recordings per minute (300 s), {on}."]


def test_only_what_make_reproduce_writes_is_in_the_measured_block(tmp_path):
    """Sweeps, the SLURM test, the corpus and the engine benchmark go to the other block,
    whatever results/ holds."""
    from dppla_bench.study.reporting.summary import HEADLINE

    (tmp_path / "benchmarks").mkdir()
    (tmp_path / "summary.md").write_text(f"# Summary\n\n{HEADLINE[0]}\n- Gestures: 1\n{HEADLINE[1]}\n")
    pd.DataFrame({"name": ["reproduce", "sweep noise config/test.yaml"], "command": "x", "cores": 2,
                  "seconds": [600.0, 95.0], "returncode": 0, **MACHINE}).to_csv(tmp_path / "benchmarks" / "runs.csv")
    pd.DataFrame({"metric": ["slurm_wall_s", "local_wall_s", "slurm_over_local", *MACHINE],
                  "value": [190, 70, 2.7, *MACHINE.values()]}).to_csv(tmp_path / "benchmarks" / "slurm.csv")
    pd.DataFrame({"method": "dppla", "n": [1000, 10000, 10000, 5000], "d": [3, 3, 3, 129],
                  "rate": [0.8, 0.5, 0.8, 0.9], "seconds": [0.01, 0.2, 0.1, 0.4], "configs": "config/config.yaml",
                  **MACHINE}).to_csv(
        tmp_path / "benchmarks" / "engine.csv")
    text = readme.build(str(tmp_path))
    measured, other = readme.measured_section(text), readme._other_section(text)
    assert "make reproduce" in measured and "10.0 min" in measured
    assert "sweep" not in measured and "SLURM" not in measured and "engine" not in measured
    assert "`make sweep NAME=noise CONFIG=config/test.yaml`: 95 s, on ci-7" in other
    assert "the tiny study in 190 s through `--profile profiles/slurm`" in other
    assert "`make bench` (the engine benchmark" in other and "0.2 s at rate 0.5, 0.1 s at rate 0.8; at d = 129 (a whole skeleton): 0.4 s at n = 5000, rate 0.9" in other
    readme_text = (ROOT / "README.md").read_text()
    assert readme.check_readme(readme.update_readme(readme_text, text), text) == []


def test_the_bpy_wheels_are_where_pypi_has_them():
    from dppla_bench.compression.peers.wheels import bpy_wheel

    assert bpy_wheel("linux", "x86_64", ("glibc", "2.28"), python=(3, 11)) is None
    assert bpy_wheel("darwin", "arm64", mac="14.2", python=(3, 11)) is None
    assert bpy_wheel("win32", "AMD64", python=(3, 11)) is None
    assert "glibc >= 2.28" in bpy_wheel("linux", "x86_64", ("glibc", "2.17"), python=(3, 11))
    assert "musl" in bpy_wheel("linux", "x86_64", ("musl", "1.2"), python=(3, 11)) or \
        "glibc" in bpy_wheel("linux", "x86_64", ("musl", "1.2"), python=(3, 11))
    assert "Python 3.11 only" in bpy_wheel("linux", "x86_64", ("glibc", "2.36"), python=(3, 12))
    readme_text = (ROOT / "README.md").read_text()
    assert "bpy==4.2.23" in readme_text and '"Blender not available"' in readme_text


def test_library_example_runs():
    """The README's Python example is executed as written (a renamed function fails here)."""
    text = (ROOT / "README.md").read_text()
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    db = namespace["db"]
    X, targets, M = namespace["X"], namespace["targets"], namespace["M"]
    assert len(targets) == M and targets[0] == 0 and targets[-1] == len(X) - 1
    assert db.lower_bound(X, M) <= db.interpolation_error(X, targets) * (1 + 1e-9)


def test_makefile_targets_parse():
    """Every make target the README names parses (a broken Makefile fails CI after 0 s)."""
    import shutil
    import subprocess

    make = shutil.which("make")
    assert make, "make is needed: the README's quick start runs it"
    for target in ("reproduce", "test", "bench", "readme", "report", "ci-report", "compare"):
        proc = subprocess.run([make, "-n", "-C", str(ROOT), target], capture_output=True, text=True)
        assert proc.returncode == 0, f"make -n {target}: {proc.stderr}"


def test_a_measurement_table_keeps_its_old_rows_when_a_column_is_added(tmp_path):
    from dppla_bench.utils import machine, record_row

    path = tmp_path / "runs.csv"
    path.write_text("name,command,cores,seconds,returncode\nreproduce,x,2,450.0,0\n")  # before the machine
    record_row(path, {"name": "sweep noise config/test.yaml", "seconds": 95.0, "returncode": 0, **machine()})
    record_row(path, {"name": "reproduce", "seconds": 400.0, "returncode": 0, **machine()},
               replace={"name": "reproduce"})
    runs = pd.read_csv(path)
    assert list(runs["name"]) == ["sweep noise config/test.yaml", "reproduce"]
    assert runs["node"].notna().all() and set(runs.columns) >= {"cores", "node", "cpus", "platform", "when"}
