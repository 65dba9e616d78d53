"""Engine benchmark: time, peak memory and optimality of every method.

Run by the workflow's ``benchmark_engine`` rule (``make bench``) from the
``benchmark`` section of the config. Times are medians of at least ``repeats``
runs (more for short runs) after a warm-up (JIT compile excluded). Peak memory is
the largest resident-set growth seen during a run of its own (sampled every
millisecond from another thread). Exact DPPLA runs at every size; the plain banded
DP (``dppla_unpruned``, the reference of the engine's speed) at the ``sizes`` only,
in the first dimension; ``lower_bound`` at every size; the other methods at the
``sizes``, and at the ``large_sizes`` those whose spec says they scale
(``scales_to_100k``). The error ratio is to the exact optimum.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import partial
from typing import Any, TextIO

import numpy as np
import numpy.typing as npt
import pandas as pd

from ... import figures, methods
from ...data.gestures import make_gesture
from ...keys.selection import budget, interpolation_error, lower_bound, select_targets
from ...methods.costs import cost_args, segment_cost
from ...signals.preprocess import lowpass
from ...utils import atomic_write, machine, time_call

#: the exact method: every error ratio's denominator
REFERENCE = methods.exact_method()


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


def gesture(n: int, d: int, seed: int = 0) -> npt.NDArray[np.float64]:
    """The benchmark gesture: a synthetic one with 0.5 mm noise, low-pass filtered.

    Parameters
    ----------
    n : int
        Number of samples.
    d : int
        Dimension: 3 (a reach), 6 (a pose), or another multiple of 3: ``d / 3`` reaches
        side by side (seeds ``seed, seed + 1, ...``), the size of a whole skeleton
        (43 joints: ``d = 129``).
    seed : int
        Seed of the synthesis.

    Returns
    -------
    ndarray (n, d)
        The filtered samples.
    """
    if d not in (3, 6) and d % 3 == 0:
        return np.ascontiguousarray(np.hstack([gesture(n, 3, seed + j) for j in range(d // 3)]))
    generator = {3: "reach", 6: "pose6d"}[d]
    g = make_gesture(generator, n_samples=n, seed=seed, noise_mm=0.5)
    return lowpass(g.X, g.fs)


def timed(X: npt.NDArray[np.float64], M: int, method: str, repeats: int, min_seconds: float = 0.2,
          **options: Any) -> tuple[Any, float, float]:
    """Targets (the bound for ``lower_bound``), median seconds and peak memory
    growth (MB) of one method.

    Memory is taken on a first run of its own: the sampling thread needs the GIL,
    which slows short runs of many kernel calls. Then at least ``repeats`` runs,
    more (up to 1000) until they add up to ``min_seconds``; a single run longer
    than a second is its own timing.

    Parameters
    ----------
    X : ndarray (n, d)
        The gesture.
    M : int
        The budget.
    method : str
        A name of :data:`dppla_bench.METHODS`, or ``"lower_bound"``.
    repeats : int
        Least number of timed runs.
    min_seconds : float
        Least total time of the timed runs.
    **options
        Options of the method.

    Returns
    -------
    targets : ndarray of int64 or float
        The method's targets (the bound, for ``"lower_bound"``).
    seconds : float
        Median time of a run.
    megabytes : float
        Peak resident-memory growth of the first run.
    """
    if method == "lower_bound":
        run = partial(lower_bound, X, M)
    else:
        run = partial(select_targets, X, M, method, **options)
    return timed_call(run, repeats, min_seconds)


def timed_call(run: Any, repeats: int, min_seconds: float = 0.2) -> tuple[Any, float, float]:
    """:func:`timed` for any call ``run()``: its result, median seconds and peak memory growth (MB).

    Parameters
    ----------
    run : callable
        Called with no argument.
    repeats : int
        Timed calls (one call over a second is not repeated).
    min_seconds : float
        The least total time of the repeats.

    Returns
    -------
    result, seconds, megabytes : object, float, float
    """
    with PeakMemory() as mem:
        t0 = time.perf_counter()
        t = run()
        first = time.perf_counter() - t0
    if repeats == 1 and first > 1.0:
        return t, first, mem.megabytes
    _, seconds = time_call(run, repeats=repeats, min_seconds=min_seconds)
    return t, seconds, mem.megabytes


def warm_up() -> None:
    """Compile every kernel (:func:`dppla_bench.methods.warm_up`), and touch fresh
    memory once (a new virtual machine backs its memory on first touch, about 20 ns
    per page-sized double: a cost no long-running process pays twice)."""
    methods.warm_up()
    np.ones(2**27).sum()


@dataclass(frozen=True)
class Run:
    """One timed run of the benchmark: ``label`` is its row's method, ``method``
    what is called (a name of :data:`dppla_bench.METHODS`, or ``"lower_bound"``)."""

    n: int
    d: int
    rate: float
    label: str
    method: str
    repeats: int
    options: Mapping[str, Any] = field(default_factory=dict)


def plan(cfg: Mapping[str, Any]) -> list[Run]:
    """Every run of the ``benchmark`` config section, in order; within each size,
    dimension and rate the exact reference comes first.

    Parameters
    ----------
    cfg : mapping
        The section: ``sizes``, ``dims``, ``rates``, ``repeats``, optional ``large_sizes``,
        and optional ``wide_sizes``, ``wide_dims``, ``wide_rates``: the exact method alone
        (one run each) at those sizes and dimensions (a whole skeleton: ``d = 129``).

    Returns
    -------
    list of Run
        The runs, in the order of the table's rows.
    """
    out = []
    sizes = [(n, False) for n in cfg["sizes"]] + [(n, True) for n in cfg.get("large_sizes", [])]
    for n, large in sizes:
        others = [m for m in methods.names(scales_to_100k=True if large else None) if m != REFERENCE]
        repeats = 1 if large else cfg["repeats"]
        for d in cfg["dims"]:
            for rate in cfg["rates"]:
                runs = [Run(n, d, rate, REFERENCE, REFERENCE, repeats)]
                if not large and d == cfg["dims"][0]:
                    runs.append(Run(n, d, rate, "dppla_unpruned", REFERENCE, 1, {"prune": False}))
                runs.append(Run(n, d, rate, "lower_bound", "lower_bound", repeats))
                out += runs + [Run(n, d, rate, m, m, repeats) for m in others]
    for n in cfg.get("wide_sizes", []):
        for d in cfg.get("wide_dims", []):
            out += [Run(n, d, rate, REFERENCE, REFERENCE, 1) for rate in cfg.get("wide_rates", cfg["rates"])]
    return out


def run(cfg: Mapping[str, Any], log: TextIO = sys.stderr) -> pd.DataFrame:
    """All rows of the engine benchmark for the ``benchmark`` section of a config.

    Parameters
    ----------
    cfg : mapping
        As in :func:`plan`.
    log : file
        Where progress goes (a line per size, dimension and rate).

    Returns
    -------
    pandas.DataFrame
        One row per run: method, n, d, rate, n_targets, seconds, peak_mb, error, error_ratio.
    """
    warm_up()
    rows, X, ref = [], None, np.nan
    runs = plan(cfg)
    for k, r in enumerate(runs):
        if k == 0 or (r.n, r.d) != (runs[k - 1].n, runs[k - 1].d):
            X = gesture(r.n, r.d)
        M = budget(r.n, r.rate)
        out, sec, mb = timed(X, M, r.method, r.repeats, **r.options)
        err = out if r.method == "lower_bound" else interpolation_error(X, out)
        if r.label == REFERENCE:
            ref = err
        rows.append(_row(r.label, r.n, r.d, r.rate, M, sec, mb, err, ref))
        if k == len(runs) - 1 or runs[k + 1].label == REFERENCE:
            print(f"n={r.n} d={r.d} rate={r.rate}: done", file=log, flush=True)
    return pd.DataFrame(rows)


#: the runs beyond the rates (keys of the config's ``benchmark`` section; the workflow
#: takes these defaults for the keys the config leaves out, :func:`with_extra_runs`):
#: the error-bounded mode of the exact method (the fewest keys within ``bounded_error``,
#: RMS and largest error, linear keys; RMS for the smooth curves at their own sizes), and
#: the exact method on a rough signal (a random walk) at ``walk_rates``
EXTRA_RUNS: dict[str, Any] = {"bounded_sizes": [10000, 30000, 100000], "bounded_error": 0.001,
                              "bounded_kinds": ["rms", "max"], "smooth_bounded_sizes": [30000],
                              "smooth_kinds": ["bezier", "hermite"], "walk_sizes": [100000], "walk_rates": [0.9]}


def with_extra_runs(cfg: Mapping[str, Any]) -> dict[str, Any]:
    """The ``benchmark`` section with defaults for the keys of :data:`EXTRA_RUNS` it lacks:
    those of :data:`EXTRA_RUNS` for a full benchmark (its ``large_sizes`` reach 100000),
    else sizes of the section's own (a small config: the CI's), the largest regular size
    and the large ones for the error-bounded runs, the largest regular size for the
    smooth curves, the large sizes for the random walk.

    Parameters
    ----------
    cfg : mapping
        The config's ``benchmark`` section.

    Returns
    -------
    dict
    """
    large = list(cfg.get("large_sizes", []))
    if max(large, default=0) >= 100_000:
        return {**EXTRA_RUNS, **cfg}
    top = [max(cfg["sizes"])]
    own = {**EXTRA_RUNS, "bounded_sizes": top + large, "smooth_bounded_sizes": top, "walk_sizes": large}
    return {**own, **cfg}


def walk(n: int, seed: int = 0) -> npt.NDArray[np.float64]:
    """The rough benchmark signal: a 3-D Gaussian random walk of 1 mm steps (metres).

    Parameters
    ----------
    n : int
        Samples.
    seed : int

    Returns
    -------
    array (n, 3)
    """
    return np.cumsum(np.random.default_rng(seed).normal(scale=1e-3, size=(n, 3)), axis=0)


def extra_runs(cfg: Mapping[str, Any], log: TextIO = sys.stderr) -> pd.DataFrame:
    """The error-bounded and random-walk rows (:data:`EXTRA_RUNS`; none where the section
    has none of its keys), in the columns of :func:`run`.

    Error-bounded rows (``method`` ``dppla_fewest_<error norm>[_<curve>]``) have no rate (NaN:
    the count is the answer, ``n_targets``) and give the bound (``max_error``, and its
    error norm in the column ``max_error_kind``, the column's name kept); their error ratio
    is to the exact optimum of their count for their curve. The random walk's rows are
    ``dppla_walk`` (their own optimum: ratio 1).

    Parameters
    ----------
    cfg : mapping
        The ``benchmark`` section (:func:`with_extra_runs`).
    log : file
        Where each row is printed as it is measured.

    Returns
    -------
    pandas.DataFrame
    """
    rows = []
    e = cfg.get("bounded_error", 0.001)
    cases = [(n, k, "linear") for n in cfg.get("bounded_sizes", []) for k in cfg.get("bounded_kinds", [])]
    cases += [(n, "rms", c) for n in cfg.get("smooth_bounded_sizes", []) for c in cfg.get("smooth_kinds", [])]
    for n, norm, curve in cases:
        X = gesture(n, 3)
        t, sec, mb = timed_call(partial(select_targets, X, max_error=e, error_norm=norm, curve=curve), 1)
        M = len(t)
        err = interpolation_error(X, t, curve)
        ref = interpolation_error(X, select_targets(X, M, curve=curve), curve)
        label = f"{REFERENCE}_fewest_{norm}" + ("" if curve == "linear" else f"_{curve}")
        rows.append({**_row(label, n, 3, np.nan, M, sec, mb, err, ref), "max_error": e, "max_error_kind": norm})
        print(f"{label} n={n}: {M} keys, {sec:.3g} s", file=log, flush=True)
    for n in cfg.get("walk_sizes", []):
        X = walk(n)
        for rate in cfg.get("walk_rates", []):
            M = budget(n, rate)
            t, sec, mb = timed_call(partial(select_targets, X, M), 1)
            err = interpolation_error(X, t)
            rows.append(_row(f"{REFERENCE}_walk", n, 3, rate, M, sec, mb, err, err))
            print(f"{REFERENCE}_walk n={n} rate={rate}: {sec:.3g} s", file=log, flush=True)
    return pd.DataFrame(rows)


def _row(method, n, d, rate, M, sec, mb, err, ref):
    return {"method": method, "n": n, "d": d, "rate": rate, "n_targets": M, "seconds": sec, "peak_mb": mb,
            "error": err, "error_ratio": err / ref if ref > 0 else 1.0, "reference": "exact"}



#: the regular runs' widest dimension (the config's ``benchmark.dims``); the wide runs
#: (``benchmark.wide_dims``, a whole skeleton) lie above it
REGULAR_MAX_D = 6


def wide_runs(engine: pd.DataFrame) -> pd.DataFrame:
    """The wide runs of an engine table: the exact method's rows at the table's largest
    dimension, when it is above the regular runs' (:data:`REGULAR_MAX_D`).

    Parameters
    ----------
    engine : pandas.DataFrame
        The table ``engine.csv`` (columns ``method`` and ``d`` at least).

    Returns
    -------
    pandas.DataFrame
        Those rows, in the table's order (empty when there are no wide runs).
    """
    d = engine["d"].max()
    return engine[(engine["d"] == d) & (d > REGULAR_MAX_D) & (engine["method"] == REFERENCE)]


def ruptures_comparison(sizes: list[int], rate: float = 0.9, repeats: int = 5,
                        log: TextIO = sys.stderr) -> pd.DataFrame:
    """``ruptures.Dynp`` with a cost class of the same objective, against ours.

    Parameters
    ----------
    sizes : list of int
        Gesture lengths (3-D).
    rate : float
        Compression rate.
    repeats : int
        Least number of timed runs of exact DPPLA (ruptures runs once).
    log : file
        Where progress goes.

    Returns
    -------
    pandas.DataFrame
        Rows as in :func:`run`, plus ``speedup_of_dppla`` (ruptures' time over ours).
    """
    import ruptures as rpt
    from ruptures.base import BaseCost


    class DpplaCost(BaseCost):
        """The DPPLA segment cost: ruptures' segment ``[s, e)`` is our chord ``s -> e``."""

        model = REFERENCE
        min_size = 1

        def __init__(self, X):
            self.cost = segment_cost(cost_args(np.ascontiguousarray(X - X.mean(axis=0))))

        def fit(self, signal):
            self.signal = signal
            return self

        def error(self, start, end):
            return self.cost(start, end)

    rows = []
    for n in sizes:
        X = gesture(n, 3)
        M = budget(n, rate)
        t0 = time.perf_counter()
        algo = rpt.Dynp(custom_cost=DpplaCost(X), min_size=1, jump=1).fit(X[:-1])
        bkps = algo.predict(n_bkps=M - 2)
        sec = time.perf_counter() - t0
        theirs = interpolation_error(X, np.array([0] + list(bkps)))
        t, ours_sec, _ = timed(X, M, REFERENCE, repeats)
        ours = interpolation_error(X, t)
        rows.append({"method": "ruptures.Dynp", "n": n, "d": 3, "rate": rate, "n_targets": M, "seconds": sec,
                     "peak_mb": np.nan, "error": theirs, "error_ratio": theirs / ours, "reference": "exact",
                     "speedup_of_dppla": sec / ours_sec})
        print(f"ruptures n={n}: {sec:.2f} s vs {ours_sec:.4f} s, same optimum: {np.isclose(theirs, ours)}",
              file=log, flush=True)
    return pd.DataFrame(rows)


def benchmark(cfg: Mapping[str, Any], out: str | os.PathLike, log: TextIO = sys.stderr,
              configs: str = "") -> pd.DataFrame:
    """Run the benchmark of a ``benchmark`` config section; write the table and figure.

    Parameters
    ----------
    cfg : mapping
        As in :func:`plan`, plus optional ``ruptures_sizes`` and ``ruptures_rate``, and the
        keys of :data:`EXTRA_RUNS` (:func:`extra_runs`).
    out : path
        The CSV table; the figure goes beside it (``<out>_time``).
    log : file
        Where progress goes.
    configs : str
        The run's config files, recorded in the table's ``configs`` column beside
        the machine's (:func:`dppla_bench.utils.machine`).

    Returns
    -------
    pandas.DataFrame
        The table written.
    """
    df = run(cfg, log)
    extra = extra_runs(cfg, log)
    if not extra.empty:
        df = pd.concat([df, extra], ignore_index=True)
    if cfg.get("ruptures_sizes"):
        ours = max(5, cfg["repeats"])  # ours is cheap: a steadier median
        rup = ruptures_comparison(cfg["ruptures_sizes"], cfg.get("ruptures_rate", 0.9), ours, log=log)
        df = pd.concat([df, rup], ignore_index=True)
    df = df.assign(configs=configs, **machine())
    with atomic_write(out, suffix=".csv") as tmp:
        df.to_csv(tmp, index=False, float_format="%.6g")
    figures.save(figures.fig_engine_time(df)[0], os.path.splitext(out)[0] + "_time")
    print(f"wrote {out} ({len(df)} rows)", file=log)
    return df
