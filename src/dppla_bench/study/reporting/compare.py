"""Speed of one commit against another, measured in the same run (as ``asv continuous``).

``python -m dppla_bench.study.reporting.compare --base HEAD^1 --head HEAD`` (``make compare``;
``make ci-report`` runs it for HEAD against its first parent) checks each commit out in
a git worktree of its own, then times the same cases on both with this Python, each
tree's own package first on ``PYTHONPATH`` (and, for the study, its own workflow):

- ``engine``: exact DPPLA (``select_targets``) on the benchmark's 3-D reach;
- ``smooth``: the optimal Bezier keys (``select_targets(..., curve="bezier")``, or ``kind=``
  on a tree older than the keyword);
- ``tiny study``: ``snakemake --cores 2`` on ``config/test.yaml`` up to its tables
  (``results/tables/correlations.csv``), from an empty folder.

Each case runs ``repeats`` times per commit in fresh processes, the two commits
alternating (base, head, head, base, ...) so that a drift of the machine's load falls
on both. The ratio is head's median over base's, with a 95% bootstrap interval (the
two samples resampled); a change counts as significant when the interval excludes 1
and the two-sided Mann-Whitney U test gives p < 0.05, and is flagged beyond a factor
of :data:`FACTOR` (asv's rule, at 1.2 here). A case that fails on a commit (a module
or an option it predates) is reported as such for that case. The table goes to
stdout (Markdown) and ``results/benchmarks/compare.csv`` (with the machine).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ...utils import machine, record_row

#: a change beyond this factor, when significant, is flagged
FACTOR = 1.2
#: significance level of the Mann-Whitney test; coverage of the ratio's interval
ALPHA = 0.05

#: the library cases, run in one process per commit and repeat: each prints its median time
MICRO = r"""
import json, statistics, sys, time
out = {}
try:
    import dppla_bench as db
except Exception as exc:
    print(json.dumps({"engine": repr(exc), "smooth": repr(exc)})); sys.exit(0)

def gesture(n):
    return db.make_gesture("reach", n_samples=n, seed=0, noise_mm=0.5).X

def timed(call):
    call()  # compile and warm the caches
    times = []
    while len(times) < 3 or (sum(times) < 0.5 and len(times) < 50):
        t0 = time.perf_counter()
        call()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)

def engine():
    X = gesture(20000)
    return lambda: db.select_targets(X, db.budget(len(X), 0.8))

def smooth():
    X = gesture(2000)
    M = db.budget(len(X), 0.9)
    try:  # the keyword curve=; a tree before #27 has kind= only
        db.select_targets(X[:50], 5, curve="bezier")
    except Exception:
        return lambda: db.select_targets(X, M, kind="bezier")
    return lambda: db.select_targets(X, M, curve="bezier")

cases = {"engine": engine, "smooth": smooth}
for name in sys.argv[1:]:
    try:
        out[name] = timed(cases[name]())
    except Exception as exc:
        out[name] = f"{type(exc).__name__}: {exc}"
print(json.dumps(out))
"""


#: compiles a tree's kernels (numba caches them beside its sources) before anything is timed
WARM_UP = r"""
import dppla_bench as db
X = db.make_gesture("reach", n_samples=300, seed=0, noise_mm=0.5).X
db.select_targets(X, db.budget(300, 0.8))
try:
    from dppla_bench import methods
    methods.warm_up()
except (ImportError, AttributeError):
    pass
"""


@dataclass(frozen=True)
class Case:
    """One benchmark case: its name, what it times, and how (``micro``: in :data:`MICRO`;
    ``study``: the tiny study's workflow)."""

    name: str
    what: str
    kind: str


CASES = (
    Case("engine", "exact DPPLA, 3-D reach, n = 20000, rate 0.8", "micro"),
    Case("smooth", "Bezier keys, 3-D reach, n = 2000, rate 0.9", "micro"),
    Case("tiny study", "snakemake --cores 2, config/test.yaml, up to results/tables/correlations.csv",
         "study"),
)
#: what the tiny study's run copies from a tree
WORKFLOW = ("Snakefile", "workflow", "config", "profiles")


def _git(*args: str, cwd: str | os.PathLike = ".") -> str:
    proc = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(proc.stderr.strip() or f"git {' '.join(args)} failed")
    return proc.stdout.strip()


class Tree:
    """A commit checked out in a worktree of its own (or, for ``"."``, the working tree as it is)."""

    def __init__(self, rev: str, repo: str | os.PathLike, scratch: Path):
        self.rev, self.repo = rev, Path(repo).resolve()
        if rev == ".":
            self.commit, self.path, self.worktree = "working tree", self.repo, False
        else:
            self.commit = _git("rev-parse", "--short", f"{rev}^{{commit}}", cwd=self.repo)
            self.path = scratch / f"tree-{self.commit}"
            _git("worktree", "add", "--detach", "--quiet", str(self.path), self.commit, cwd=self.repo)
            self.worktree = True
        self.label = f"{rev} ({self.commit})" if rev != "." else "the working tree"

    def env(self) -> dict[str, str]:
        env = dict(os.environ)
        env["PYTHONPATH"] = str(self.path / "src")
        env.pop("PYTHONHASHSEED", None)
        return env

    def remove(self) -> None:
        if self.worktree:
            subprocess.run(["git", "worktree", "remove", "--force", str(self.path)], cwd=self.repo,
                           capture_output=True)


def _last_line(text: str) -> str:
    lines = [ln for ln in text.strip().splitlines() if ln.strip()]
    return lines[-1][:200] if lines else "no message"


def _run_micro(tree: Tree, names: Sequence[str]) -> dict[str, float | str]:
    """One process of :data:`MICRO` in a tree: seconds per case, or why it failed."""
    env = tree.env() | {"NUMBA_NUM_THREADS": "1"}
    proc = subprocess.run([sys.executable, "-c", MICRO, *names], env=env, cwd=tree.path, capture_output=True,
                          text=True, timeout=900)
    if proc.returncode != 0:
        return dict.fromkeys(names, _last_line(proc.stderr))
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _run_study(tree: Tree, scratch: Path, cores: int = 2) -> float | str:
    """The tiny study up to its tables in a fresh copy of a tree's workflow: wall seconds,
    or why it failed."""
    work = scratch / f"study-{tree.commit.replace(' ', '_')}"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    for name in WORKFLOW:
        src = tree.path / name
        if not src.exists():
            return f"the tree has no {name}"
        (shutil.copytree if src.is_dir() else shutil.copy)(src, work / name)
    snakemake = str(Path(sys.executable).with_name("snakemake"))
    cmd = [snakemake, "results/tables/correlations.csv", "--cores", str(cores),
           "--configfile", "config/test.yaml", "--config", f"data_dir={tree.path / 'resources' / 'mocap'}"]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=work, env=tree.env(), capture_output=True, text=True, timeout=1800)
    seconds = time.perf_counter() - t0
    shutil.rmtree(work, ignore_errors=True)
    if proc.returncode != 0:
        errors = [ln for ln in proc.stderr.splitlines() if "Error" in ln or "error" in ln]
        return f"snakemake failed: {(errors or [_last_line(proc.stderr)])[0][:200]}"
    return seconds


def ratio_interval(base: Sequence[float], head: Sequence[float], n_boot: int = 4000,
                   seed: int = 0) -> tuple[float, float, float]:
    """Head's median over base's, and its bootstrap interval (level ``1 - ALPHA``).

    Parameters
    ----------
    base, head : sequences of float
        The times of each commit.
    n_boot : int
        Resamples.
    seed : int

    Returns
    -------
    ratio, low, high : float

    Examples
    --------
    >>> r, lo, hi = ratio_interval([1.0, 1.1, 0.9, 1.0, 1.05], [2.0, 2.1, 1.9, 2.0, 2.2])
    >>> round(r, 2), lo > 1.5, hi < 2.6
    (2.0, True, True)
    """
    b, h = np.asarray(base, float), np.asarray(head, float)
    rng = np.random.default_rng(seed)
    rb = np.median(rng.choice(b, (n_boot, len(b))), axis=1)
    rh = np.median(rng.choice(h, (n_boot, len(h))), axis=1)
    lo, hi = np.quantile(rh / rb, [ALPHA / 2, 1 - ALPHA / 2])
    return float(np.median(h) / np.median(b)), float(lo), float(hi)


def verdict(base: Sequence[float], head: Sequence[float], factor: float = FACTOR) -> dict[str, Any]:
    """The comparison of one case: ratio, interval, Mann-Whitney p and what it means.

    Parameters
    ----------
    base, head : sequences of float
    factor : float
        A significant change beyond it is flagged.

    Returns
    -------
    dict
        ``ratio, low, high, p, significant`` and ``verdict``: ``slower`` (a
        significant regression beyond ``factor``), ``faster`` (the same, below
        ``1 / factor``), ``changed`` (significant, within the factor) or ``same``.

    Examples
    --------
    >>> verdict([1.0, 1.02, 0.98, 1.01, 0.99], [1.5, 1.52, 1.49, 1.51, 1.55])["verdict"]
    'slower'
    >>> verdict([1.0, 1.02, 0.98, 1.01, 0.99], [1.01, 0.97, 1.03, 1.0, 0.99])["verdict"]
    'same'
    """
    from scipy.stats import mannwhitneyu

    ratio, lo, hi = ratio_interval(base, head)
    p = float(mannwhitneyu(head, base, alternative="two-sided").pvalue)
    significant = p < ALPHA and not lo <= 1.0 <= hi
    if significant and ratio > factor:
        word = "slower"
    elif significant and ratio < 1 / factor:
        word = "faster"
    else:
        word = "changed" if significant else "same"
    return {"ratio": ratio, "low": lo, "high": hi, "p": p, "significant": significant, "verdict": word}


WORDS = {"slower": f"**slower** (beyond {FACTOR}x, significant)",
         "faster": f"**faster** (beyond {FACTOR}x, significant)",
         "changed": f"changed (significant, within {FACTOR}x)", "same": "no significant change"}


def _measure(base: Tree, head: Tree, cases: Sequence[Case], repeats: int, scratch: Path,
            log: Callable[[str], None]) -> dict[str, dict[str, list]]:
    """Times of every case on both trees, alternating: ``{case: {"base": [...], "head": [...]}}``
    (a string where a run failed)."""
    times: dict[str, dict[str, list]] = {c.name: {"base": [], "head": []} for c in cases}
    micro = [c.name for c in cases if c.kind == "micro"]
    for tree in (base, head):  # compile each tree's kernels into its own cache, untimed
        subprocess.run([sys.executable, "-c", WARM_UP], env=tree.env(), cwd=tree.path, capture_output=True,
                       timeout=1800)
        log(f"compare: {tree.label} warmed up")
    for r in range(repeats):
        order = (("base", base), ("head", head)) if r % 2 == 0 else (("head", head), ("base", base))
        for side, tree in order:
            if micro:
                for name, value in _run_micro(tree, micro).items():
                    times[name][side].append(value)
            for c in cases:
                if c.kind == "study":
                    times[c.name][side].append(_run_study(tree, scratch))
            log(f"compare: repeat {r + 1}/{repeats} on {side} {tree.label} done")
    return times


def _table(base: Tree, head: Tree, cases: Sequence[Case], times: dict[str, dict[str, list]],
          repeats: int) -> tuple[str, list[dict[str, Any]]]:
    """The Markdown report and its rows."""
    m = machine()
    lines = [f"## Speed: {head.label} against {base.label}",
             "",
             f"{repeats} runs of each case on each commit, alternating, in one run on {m['node']} "
             f"({m['cpus']} CPUs, load {m['load']}, {m['platform']}). Ratio: head's median time over base's, "
             "with a 95% bootstrap interval; "
             f"significant: the interval excludes 1 and Mann-Whitney's two-sided p < {ALPHA}.",
             "",
             "| case | what | base median (s) | head median (s) | head / base | 95% interval | p | verdict |",
             "|---|---|---|---|---|---|---|---|"]
    rows = []
    for c in cases:
        t = times[c.name]
        failed = {side: next((v for v in t[side] if isinstance(v, str)), None) for side in ("base", "head")}
        row = {"case": c.name, "what": c.what, "base": base.commit, "head": head.commit, "repeats": repeats,
               **m}
        if failed["base"] or failed["head"]:
            why = "; ".join(f"not run on {side}: {msg}" for side, msg in failed.items() if msg)
            lines.append(f"| {c.name} | {c.what} | | | | | | {why} |")
            rows.append(row | {"verdict": why})
            continue
        v = verdict(t["base"], t["head"])
        mb, mh = float(np.median(t["base"])), float(np.median(t["head"]))
        lines.append(f"| {c.name} | {c.what} | {mb:.4g} | {mh:.4g} | {v['ratio']:.2f} "
                     f"| {v['low']:.2f}-{v['high']:.2f} | {v['p']:.3f} | {WORDS[v['verdict']]} |")
        rows.append(row | {"base_median_s": mb, "head_median_s": mh, **v,
                           "base_s": " ".join(f"{x:.5g}" for x in t["base"]),
                           "head_s": " ".join(f"{x:.5g}" for x in t["head"])})
    return "\n".join(lines) + "\n", rows


def main(argv: Sequence[str] | None = None) -> int:
    """Compare two commits' speed; print the Markdown table.

    Parameters
    ----------
    argv : sequence of str, optional

    Returns
    -------
    int
        0, also when a case could not run on a commit (the table says so); 2 when a
        revision is unknown.
    """
    p = argparse.ArgumentParser(prog="python -m dppla_bench.study.reporting.compare",
                                description=__doc__.splitlines()[0])
    p.add_argument("--base", default="HEAD^1", help="the commit compared against (default HEAD^1)")
    p.add_argument("--head", default="HEAD",
                   help="the commit measured (default HEAD; '.': the working tree as it is)")
    p.add_argument("--repeats", type=int, default=5, help="runs of each case on each commit (default 5)")
    p.add_argument("--cases", default=",".join(c.name for c in CASES),
                   help=f"comma-separated, of: {', '.join(c.name for c in CASES)}")
    p.add_argument("--repo", default=".", help="the git repository (default .)")
    p.add_argument("--out", default="results/benchmarks/compare.csv", help="the table of times (CSV)")
    args = p.parse_args(argv)
    names = [n.strip() for n in args.cases.split(",") if n.strip()]
    cases = [c for c in CASES if c.name in names]
    if len(cases) != len(names) or args.repeats < 2:
        p.error(f"--cases must name cases of {[c.name for c in CASES]} and --repeats be at least 2")

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    with tempfile.TemporaryDirectory(prefix="dppla-compare-") as tmp:
        scratch, trees = Path(tmp), []
        try:
            for rev in (args.base, args.head):
                try:
                    trees.append(Tree(rev, args.repo, scratch))
                except RuntimeError as exc:
                    print(f"## Speed: not compared\n\n{rev}: {exc} (a shallow clone, or the first commit?)\n")
                    return 0 if rev == args.base else 2
            base, head = trees
            times = _measure(base, head, cases, args.repeats, scratch, log)
        finally:
            for t in trees:
                t.remove()
    text, rows = _table(base, head, cases, times, args.repeats)
    for row in rows:
        record_row(args.out, row, replace={"case": row["case"], "base": row["base"], "head": row["head"]})
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
