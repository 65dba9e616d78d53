"""Time of the optimal smooth keys (``select_targets(..., curve=...)``) on the benchmark gesture.

``python benchmarks/smooth_keys.py --label after --out results/benchmarks/smooth_keys.csv``

Each case (curve, method, n, rate) runs in a subprocess of its own, after a warm-up
on a small problem (JIT compile excluded), so that its peak memory (the child's
peak resident set, MB) is its own; a case over ``--timeout`` seconds is recorded as
such. Seconds are the median of the runs that fit in about a second (one run for
long cases). Rows of the same label in ``--out`` are replaced, others kept, so the
file holds a before/after comparison. The column ``kind`` is the curve (its name kept, so that
earlier files still merge).
"""

import argparse
import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

COLUMNS = ["label", "kind", "method", "n", "rate", "M", "seconds", "peak_mb", "sse", "status"]

CHILD = r"""
import json, resource, statistics, sys, time
import numpy as np
from dppla_bench.study.reporting.bench import gesture
from dppla_bench.keys.selection import budget, interpolation_error, select_targets
curve, method, n, rate = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
select_targets(gesture(300, 3), budget(300, rate), method, curve=curve)  # compile / load the caches
X = gesture(n, 3)
M = budget(n, rate)
times = []
while not times or (sum(times) < 1.0 and len(times) < 7):
    t0 = time.perf_counter()
    t = select_targets(X, M, method, curve=curve)
    times.append(time.perf_counter() - t0)
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e3
print(json.dumps({"M": M, "seconds": statistics.median(times), "peak_mb": peak,
                  "sse": interpolation_error(X, t, curve)}))
"""


def run_case(curve, method, n, rate, timeout):
    cmd = [sys.executable, "-c", CHILD, curve, method, str(n), str(rate)]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"status": f"over {timeout:g} s"}
    if p.returncode != 0:
        return {"status": p.stderr.strip().splitlines()[-1][:200]}
    return {**json.loads(p.stdout.strip().splitlines()[-1]), "status": "ok"}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--label", required=True)
    ap.add_argument("--out", default="results/benchmarks/smooth_keys.csv")
    ap.add_argument("--curves", "--kinds", dest="curves", nargs="+", default=["bezier"])  # --kinds: old name
    ap.add_argument("--methods", nargs="+", default=["dppla"])
    ap.add_argument("--sizes", nargs="+", type=int, default=[2000, 10000, 100000])
    ap.add_argument("--rates", nargs="+", type=float, default=[0.8, 0.95])
    ap.add_argument("--timeout", type=float, default=900.0)
    a = ap.parse_args(argv)
    out = Path(a.out)
    rows = []
    for curve in a.curves:
        for method in a.methods:
            for n in a.sizes:
                for rate in a.rates:
                    r = {"label": a.label, "kind": curve, "method": method, "n": n, "rate": rate,
                         **run_case(curve, method, n, rate, a.timeout)}
                    print(json.dumps(r), flush=True)
                    rows.append(r)
    new = pd.DataFrame(rows).reindex(columns=COLUMNS)
    if out.exists():
        old = pd.read_csv(out)
        new = pd.concat([old[old["label"] != a.label], new], ignore_index=True)
    out.parent.mkdir(parents=True, exist_ok=True)
    new.to_csv(out, index=False)


if __name__ == "__main__":
    main()
