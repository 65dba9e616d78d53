"""Where the plain banded DP stops beating the pruned engine (prints a table).

``python benchmarks/crossover.py``: best of several runs of both on the benchmark
gesture and on a random walk, for small sizes and the benchmark's rates.
"""

import time

import numpy as np

from dppla_bench.study.reporting.bench import gesture
from dppla_bench.methods import _engine, dppla
from dppla_bench.methods._common import cost_args
from dppla_bench.keys.selection import budget


def best_time(f, repeats):
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def main(sizes=(30, 60, 120, 240, 480, 1000, 2000), rates=(0.5, 0.8, 0.9, 0.95)):
    rng = np.random.default_rng(0)
    print("signal n rate M plain_ms engine_ms ratio model_picks_plain")
    for name in ("gesture", "walk"):
        for n in sizes:
            X = gesture(n, 3) if name == "gesture" else np.cumsum(rng.normal(size=(n, 3)), axis=0)
            args = cost_args(np.ascontiguousarray(X - X.mean(0)))
            for rate in rates:
                M = budget(n, rate)
                if M >= n:
                    continue
                dppla.plain(args, M, n)
                _engine.solve(args, M, n)
                reps = max(3, int(2000 / n))
                tp = best_time(lambda: dppla.plain(args, M, n), reps)
                te = best_time(lambda: _engine.solve(args, M, n), reps)
                pick = _engine.plain_is_faster(n, M, n)
                print(f"{name} {n} {rate} {M} {tp * 1e3:.3f} {te * 1e3:.3f} {te / tp:.2f} {pick}", flush=True)


if __name__ == "__main__":
    main()
