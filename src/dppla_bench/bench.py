"""Engine benchmark: time, peak memory and optimality of every method.

``python -m dppla_bench.bench --config config/config.yaml --out results/benchmarks/engine.csv``

Times are medians of at least ``repeats`` runs (more for short runs) after a
warm-up (JIT compile excluded). Peak memory is the largest resident-set growth
seen during a run of its own (sampled every millisecond from another thread). Exact DPPLA runs
at every size; the plain banded DP (``dppla_unpruned``, the reference of the
engine's speed) at the ``sizes`` only, in the first dimension; ``lower_bound`` at
every size. The error ratio is to the exact optimum.
"""

import argparse
import os
import sys
import threading
import time
from functools import partial

import numpy as np
import pandas as pd

from .gestures import make_gesture
from .preprocess import lowpass
from .methods import _engine
from .methods._common import cost_args
from .selection import METHODS, budget, interpolation_error, lower_bound, select_targets



def _rss():
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


class PeakMemory:
    """Largest RSS growth over the baseline while the context runs (bytes)."""

    def __enter__(self):
        self.base = _rss()
        self.peak = self.base
        self._stop = threading.Event()
        self._t = threading.Thread(target=self._watch, daemon=True)
        self._t.start()
        return self

    def _watch(self):
        while not self._stop.is_set():
            self.peak = max(self.peak, _rss())
            time.sleep(0.001)

    def __exit__(self, *exc):
        self._stop.set()
        self._t.join()
        self.peak = max(self.peak, _rss())

    @property
    def megabytes(self):
        return (self.peak - self.base) / 1e6


def gesture(n, d, seed=0):
    kind = {3: "reach", 6: "pose6d"}[d]
    g = make_gesture(kind, n_samples=n, seed=seed, noise_mm=0.5)
    return lowpass(g.X, g.fs)


def timed(X, M, method, repeats, min_seconds=0.2, **options):
    """Targets (the bound for ``lower_bound``), median seconds and peak memory
    growth (MB) of one method.

    Memory is taken on a first run of its own: the sampling thread needs the GIL,
    which slows short runs of many kernel calls. Then at least ``repeats`` runs,
    more (up to 1000) until they add up to ``min_seconds``; a single run longer
    than a second is its own timing.
    """
    if method == "lower_bound":
        run = partial(lower_bound, X, M)
    else:
        run = partial(select_targets, X, M, method, **options)
    with PeakMemory() as mem:
        t0 = time.perf_counter()
        t = run()
        first = time.perf_counter() - t0
    if repeats == 1 and first > 1.0:
        return t, first, mem.megabytes
    times = []
    while len(times) < repeats or (sum(times) < min_seconds and len(times) < 1000):
        t0 = time.perf_counter()
        run()
        times.append(time.perf_counter() - t0)
    return t, float(np.median(times)), mem.megabytes


def warm_up():
    """Compile every kernel, and touch fresh memory once (a new virtual machine
    backs its memory on first touch, about 20 ns per page-sized double: a cost no
    long-running process pays twice)."""
    X = gesture(300, 3)
    for m in METHODS:
        select_targets(X, 40, m)
    select_targets(X, 40, "dppla", prune=False)
    lower_bound(X, 40)
    Xc = np.ascontiguousarray(X - X.mean(axis=0))
    _engine.solve(cost_args(Xc), 40, 300)
    np.ones(2**27).sum()


def run(cfg, log=sys.stderr):
    """All rows of the engine benchmark for the ``benchmark`` section of a config."""
    warm_up()
    rows = []
    sizes = [(n, False) for n in cfg["sizes"]] + [(n, True) for n in cfg.get("large_sizes", [])]
    for n, large in sizes:
        for d in cfg["dims"]:
            X = gesture(n, d)
            repeats = 1 if large else cfg["repeats"]
            for rate in cfg["rates"]:
                M = budget(n, rate)
                t, sec, mb = timed(X, M, "dppla", repeats)
                ref = interpolation_error(X, t)
                rows.append(_row("dppla", n, d, rate, M, sec, mb, ref, ref))
                if not large and d == cfg["dims"][0]:
                    t, sec, mb = timed(X, M, "dppla", 1, prune=False)
                    err = interpolation_error(X, t)
                    rows.append(_row("dppla_unpruned", n, d, rate, M, sec, mb, err, ref))
                bound, sec, mb = timed(X, M, "lower_bound", repeats)
                rows.append(_row("lower_bound", n, d, rate, M, sec, mb, bound, ref))
                for method in METHODS:
                    if method != "dppla":
                        t, sec, mb = timed(X, M, method, repeats)
                        rows.append(_row(method, n, d, rate, M, sec, mb, interpolation_error(X, t), ref))
                print(f"n={n} d={d} rate={rate}: done", file=log, flush=True)
    return pd.DataFrame(rows)


def _row(method, n, d, rate, M, sec, mb, err, ref):
    return {"method": method, "n": n, "d": d, "rate": rate, "n_targets": M, "seconds": sec, "peak_mb": mb,
            "error": err, "error_ratio": err / ref if ref > 0 else 1.0, "reference": "exact"}


def ruptures_comparison(sizes, rate=0.9, repeats=5, log=sys.stderr):
    """``ruptures.Dynp`` with a cost class of the same objective, against ours."""
    import ruptures as rpt
    from ruptures.base import BaseCost

    from ._kernels.costs import LINEAR, empty_derivatives, prefix, seg_cost

    class DpplaCost(BaseCost):
        """The DPPLA segment cost: ruptures' segment ``[s, e)`` is our chord ``s -> e``."""

        model = "dppla"
        min_size = 1

        def __init__(self, X):
            self.Xc = np.ascontiguousarray(X - X.mean(axis=0))
            self.S = prefix(LINEAR, self.Xc)
            self.V = empty_derivatives(self.Xc.shape[1])

        def fit(self, signal):
            self.signal = signal
            return self

        def error(self, start, end):
            return seg_cost(LINEAR, self.Xc, self.S, self.V, start, end)

    rows = []
    for n in sizes:
        X = gesture(n, 3)
        M = budget(n, rate)
        t0 = time.perf_counter()
        algo = rpt.Dynp(custom_cost=DpplaCost(X), min_size=1, jump=1).fit(X[:-1])
        bkps = algo.predict(n_bkps=M - 2)
        sec = time.perf_counter() - t0
        theirs = interpolation_error(X, np.array([0] + list(bkps)))
        t, ours_sec, _ = timed(X, M, "dppla", repeats)
        ours = interpolation_error(X, t)
        rows.append({"method": "ruptures.Dynp", "n": n, "d": 3, "rate": rate, "n_targets": M, "seconds": sec,
                     "peak_mb": np.nan, "error": theirs, "error_ratio": theirs / ours, "reference": "exact",
                     "speedup_of_dppla": sec / ours_sec})
        print(f"ruptures n={n}: {sec:.2f} s vs {ours_sec:.4f} s, same optimum: {np.isclose(theirs, ours)}",
              file=log, flush=True)
    return pd.DataFrame(rows)


def time_figure(df, path):
    """Time against n (log-log), one line per method, one panel per rate."""
    from . import figures

    plt, sns = figures._style.plt_sns()
    d = df[(df["d"] == df["d"].min()) & ~df["method"].isin(["ruptures.Dynp", "lower_bound"])]
    g = sns.relplot(data=d, x="n", y="seconds", hue="method", col="rate", kind="line", marker="o",
                    height=3.4, aspect=1.0)
    g.set(xscale="log", yscale="log")
    g.figure.suptitle("engine time vs n (median of repeats, JIT excluded)", y=1.03)
    figures.save(g.figure, path)


def benchmark(cfg, out, log=sys.stderr):
    """Run the benchmark of a ``benchmark`` config section; write the table and figure."""
    df = run(cfg, log)
    if cfg.get("ruptures_sizes"):
        ours = max(5, cfg["repeats"])  # ours is cheap: a steadier median
        rup = ruptures_comparison(cfg["ruptures_sizes"], cfg.get("ruptures_rate", 0.9), ours, log=log)
        df = pd.concat([df, rup], ignore_index=True)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    df.to_csv(out + ".tmp", index=False, float_format="%.6g")
    os.replace(out + ".tmp", out)
    time_figure(df, os.path.splitext(out)[0] + "_time")
    print(f"wrote {out} ({len(df)} rows)", file=log)
    return df


def main(argv=None):
    import yaml

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--out", default="results/benchmarks/engine.csv")
    p.add_argument("--threads", type=int, default=1, help="numba threads (default 1: one core)")
    a = p.parse_args(argv)
    import numba

    numba.set_num_threads(max(1, min(a.threads, numba.config.NUMBA_NUM_THREADS)))
    with open(a.config) as fh:
        benchmark(yaml.safe_load(fh)["benchmark"], a.out)


if __name__ == "__main__":
    main()
