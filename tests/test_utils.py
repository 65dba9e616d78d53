"""dppla_bench.utils: atomic writes that leave nothing behind, even after a kill."""

import subprocess
import sys

import pytest

from dppla_bench.utils import atomic_write, write_text

KILLED_MID_WRITE = r"""
import os, signal, sys
from dppla_bench.utils import atomic_write
with atomic_write(sys.argv[1], suffix=".npz") as tmp:
    open(tmp, "w").write("half")
    os.kill(os.getpid(), signal.SIGKILL)  # no finally runs
"""


def test_a_write_killed_before_its_rename_is_cleared_by_the_next_write_of_that_file(tmp_path):
    dest = tmp_path / "targets" / "dppla.npz"
    write_text(dest, "old")
    proc = subprocess.run([sys.executable, "-c", KILLED_MID_WRITE, str(dest)], capture_output=True)
    assert proc.returncode == -9, proc.stderr
    assert dest.read_text() == "old"  # the reader still sees the previous file
    assert [p.name for p in dest.parent.iterdir()] != ["dppla.npz"]  # the killed writer's leftover
    with atomic_write(dest, suffix=".npz") as tmp:
        assert tmp.endswith(".npz")
        with open(tmp, "w") as fh:
            fh.write("new")
    assert dest.read_text() == "new"
    assert [p.name for p in dest.parent.iterdir()] == ["dppla.npz"]


def test_an_error_keeps_the_previous_file_and_no_temporary(tmp_path):
    dest = tmp_path / "table.csv"
    write_text(dest, "old")
    with pytest.raises(RuntimeError), atomic_write(dest, suffix=".csv") as tmp:
        open(tmp, "w").write("half")
        raise RuntimeError("failed mid-write")
    assert dest.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["table.csv"]


def test_the_temporary_name_ends_as_the_writer_needs(tmp_path):
    with atomic_write(tmp_path / "figure.png", suffix=".png") as a:
        assert a.endswith("figure.png") and a.count(".png") == 1
        open(a, "w").close()
    with atomic_write(tmp_path / "arrays", suffix=".npz") as b:
        assert b.endswith(".npz")  # numpy.savez would otherwise append its own
        open(b, "w").close()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["arrays", "figure.png"]
