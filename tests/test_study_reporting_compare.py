"""The speed comparison of two commits (make compare, make ci-report): the statistics, and
a case that a commit predates reported for that case instead of a crash."""

import subprocess

import pytest

from dppla_bench.study.reporting import compare

FAKE = '''"""A stand-in package: the public calls the benchmark cases make."""
import time
import types

import numpy as np


def make_gesture(kind, n_samples, seed=0, noise_mm=0.0):
    return types.SimpleNamespace(X=np.zeros((n_samples, 3)))


def budget(n, rate):
    return max(3, round((1 - rate) * n))


def select_targets(X, M{kind}):
    time.sleep({pause})
    return np.arange(M)
'''


def _commit(repo, text, message):
    pkg = repo / "src" / "dppla_bench"
    pkg.mkdir(parents=True, exist_ok=True)
    (pkg / "__init__.py").write_text(text)
    subprocess.run(["git", "add", "-A"], cwd=repo, check=True)
    subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", message], cwd=repo,
                   check=True)


@pytest.fixture
def repo(tmp_path):
    repo = tmp_path / "repo"
    repo.mkdir()
    subprocess.run(["git", "init", "-q"], cwd=repo, check=True)
    _commit(repo, FAKE.format(kind="", pause="0.001"), "base: no smooth keys")
    return repo


def test_verdicts_flag_only_significant_changes_beyond_the_factor():
    base = [1.0, 1.01, 0.99, 1.02, 0.98]
    assert compare.verdict(base, [x * 1.5 for x in base])["verdict"] == "slower"
    assert compare.verdict(base, [x / 1.5 for x in base])["verdict"] == "faster"
    assert compare.verdict(base, [x * 1.1 for x in base])["verdict"] == "changed"  # significant, within 1.2x
    v = compare.verdict(base, [1.3, 0.9, 1.6, 1.0, 1.4])  # slower on the median, but the runs overlap
    assert v["verdict"] == "same" and v["low"] <= 1.0 <= v["high"]


def test_a_case_the_base_predates_is_reported_for_that_case(repo, tmp_path, capsys):
    _commit(repo, FAKE.format(kind=", kind='linear'", pause="0.001"), "head: smooth keys")
    out = tmp_path / "compare.csv"
    assert compare.main(["--repo", str(repo), "--cases", "engine,smooth", "--repeats", "3", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    engine = next(line for line in text.splitlines() if line.startswith("| engine"))
    smooth = next(line for line in text.splitlines() if line.startswith("| smooth"))
    assert "no significant change" in engine or "changed" in engine
    assert "not run on base: TypeError" in smooth and "kind" in smooth
    assert "3 runs of each case on each commit" in text
    assert "| engine |" in text and out.read_text().count("\n") == 3  # the header and a row per case
    listed = subprocess.run(["git", "worktree", "list"], cwd=repo, capture_output=True, text=True).stdout
    assert len(listed.strip().splitlines()) == 1  # the worktrees are gone


def test_a_regression_is_flagged(repo, capsys, tmp_path):
    _commit(repo, FAKE.format(kind="", pause="0.01"), "head: ten times slower")
    compare.main(["--repo", str(repo), "--cases", "engine", "--repeats", "5", "--out", str(tmp_path / "c.csv")])
    engine = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("| engine"))
    assert "**slower** (beyond 1.2x, significant)" in engine


def test_no_parent_is_said_not_crashed(repo, capsys, tmp_path):
    assert compare.main(["--repo", str(repo), "--cases", "engine", "--out", str(tmp_path / "c.csv")]) == 0
    assert "not compared" in capsys.readouterr().out
