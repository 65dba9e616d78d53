"""A job's fixed cost: the CPU time of a job that does nothing but start.

``python benchmarks/startup.py --label after --out results/benchmarks/startup.csv``

Each case runs in a fresh interpreter, ``--repeat`` times: what Snakemake's script
preamble imports (``pickle``, ``snakemake.logging``, ``snakemake.iocontainers``) and
then exactly the top-level imports of the job's script (read from
``workflow/scripts/<rule>.py`` with ``ast``) and those its stage makes when it runs
(the imports inside its ``Stage.run`` in :mod:`dppla_bench.study.pipeline.stages`),
and nothing else: the benchmark follows the scripts and the stages. A ``+ first call``
case adds the job's first call into what it imports only when it works
(:data:`FIRST_CALLS`: pysindy for a differentiation, the numba kernels for a selection).
The selection's is measured *cold*, with an empty numba cache (``NUMBA_CACHE_DIR`` a
fresh folder: every kernel compiled), and *warm*, with the cache of a previous run in
that folder (kernels loaded from disk); the other cases compile nothing (*warm* only).

The machine is shared: the table keeps the child's CPU seconds (user + sys, from
``getrusage``) beside the wall seconds, the median and the least of the repeats,
and the load (:func:`dppla_bench.utils.machine`). Rows of the same label, case and
cache in ``--out`` are replaced, others kept (a before/after comparison).
"""

import argparse
import ast
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from dppla_bench.utils import machine, record_row

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ROOT / "workflow" / "scripts"
#: what Snakemake's script preamble imports before the script's own lines
PREAMBLE = ("import pickle\nfrom snakemake.logging import logger\n"
            "from snakemake.iocontainers import Snakemake\n")
#: a tiny trajectory for the first calls
_X = "import numpy as np\nX = np.cumsum(np.random.default_rng(0).normal(size=(64, 3)), axis=0)\n"
#: each job's first call into what it imports when it works: a tiny differentiation
#: (pysindy, imported on first use), a tiny low-pass (scipy.signal) and a tiny selection
#: (the numba kernels, compiled or loaded from the cache: ``run_method``'s warm-up)
FIRST_CALLS = {
    "estimate_kinematics": _X + ("from dppla_bench.signals.kinematics import derivatives\n"
                                 "derivatives(X, 120.0, 'savgol', window_s=0.1)\n"),
    "make_gesture": _X + ("from dppla_bench.signals.preprocess import lowpass\n"
                          "lowpass(X, 120.0, cutoff_hz=10.0, order=4)\n"),
    "select_targets": _X + ("from dppla_bench.keys.selection import select_targets\n"
                            "select_targets(X, 12, 'dppla')\n"),
}


def script_imports(rule: str) -> str:
    """The top-level import lines of ``workflow/scripts/<rule>.py``."""
    path = SCRIPTS / f"{rule}.py"
    tree = ast.parse(path.read_text(), filename=str(path))
    return "\n".join(ast.unparse(n) for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom)))


def stage_imports(rule: str) -> str:
    """The imports the job's stage makes when it runs (those inside its ``Stage.run``),
    as absolute import lines: a job imports its science when it calls the stage."""
    import inspect
    import textwrap

    from dppla_bench.study.pipeline import stages

    runs = [s.run for s in stages.STAGES.values() if s.rule == rule and s.run is not None]
    lines = []
    for run in runs:
        for node in ast.walk(ast.parse(textwrap.dedent(inspect.getsource(run)))):
            if isinstance(node, ast.ImportFrom) and node.level:
                base = stages.__name__.split(".")[: -node.level]
                module = ".".join(base + ([node.module] if node.module else []))
                lines.append(ast.unparse(ast.ImportFrom(module=module, names=node.names, level=0)))
            elif isinstance(node, (ast.Import, ast.ImportFrom)):
                lines.append(ast.unparse(node))
    return "\n".join(lines)


def job_start(rule: str) -> str:
    """What a job of ``rule`` imports before its work: the preamble, its script's lines,
    its stage's."""
    return "\n".join(filter(None, [PREAMBLE, script_imports(rule), stage_imports(rule)]))


def cases(rules):
    """``(case, code)``: the bare interpreter, the preamble, each job's start."""
    yield "python", "pass"
    yield "snakemake preamble", PREAMBLE
    yield "import dppla_bench", "import dppla_bench"
    yield "import dppla_bench.study.pipeline.stages", "import dppla_bench.study.pipeline.stages"
    for rule in rules:
        yield rule, job_start(rule)
    for rule in rules:
        if rule in FIRST_CALLS:
            yield f"{rule} + first call", job_start(rule) + "\n" + FIRST_CALLS[rule]


def run_child(code: str, env: dict) -> tuple[float, float]:
    """``(cpu seconds, wall seconds)`` of one fresh interpreter running ``code``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise RuntimeError(f"{code!r} failed:\n{p.stderr[-2000:]}")
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), wall


def measure(code: str, cache: str, repeat: int) -> dict:
    """The median and least CPU and wall seconds of ``repeat`` starts, cold or warm."""
    cpu, wall = [], []
    with tempfile.TemporaryDirectory(prefix="numba-cache-") as folder:
        env = {**os.environ, "NUMBA_CACHE_DIR": folder}
        if cache == "warm":
            run_child(code, env)  # fill the caches (numba's and the .pyc files)
        for _ in range(repeat):
            if cache == "cold":  # an empty numba cache for every start
                for f in Path(folder).rglob("*.nb[ic]"):
                    f.unlink()
            c, w = run_child(code, env)
            cpu.append(c)
            wall.append(w)
    return {"cpu_s": round(statistics.median(cpu), 3), "cpu_min_s": round(min(cpu), 3),
            "wall_s": round(statistics.median(wall), 3), "wall_min_s": round(min(wall), 3), "repeats": repeat}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--label", required=True)
    ap.add_argument("--out", default="results/benchmarks/startup.csv")
    ap.add_argument("--rules", nargs="+", default=["estimate_kinematics", "make_gesture", "select_targets"])
    ap.add_argument("--caches", nargs="+", default=["warm", "cold"], choices=["warm", "cold"])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--only", nargs="+", default=None, help="the cases whose name contains one of these")
    a = ap.parse_args(argv)
    for case, code in cases(a.rules):
        if a.only and not any(o in case for o in a.only):
            continue
        for cache in a.caches:
            if cache == "cold" and case != "select_targets + first call":
                continue  # nothing compiled: cold equals warm
            row = {"label": a.label, "case": case, "cache": cache, **measure(code, cache, a.repeat),
                   "imports": code.replace("\n", "; "), **machine()}
            print(json.dumps(row), flush=True)
            record_row(a.out, row, replace={"label": a.label, "case": case, "cache": cache})


if __name__ == "__main__":
    main()
