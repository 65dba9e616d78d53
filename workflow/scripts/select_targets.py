"""Targets of every method at every rate (the stage ``targets``)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import numba  # noqa: E402

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.study.pipeline.stages import STAGES  # noqa: E402

sm = snakemake  # noqa: F821
numba.set_num_threads(max(1, min(int(sm.threads), numba.config.NUMBA_NUM_THREADS)))
sweeps = STAGES["targets"].run(sm.wildcards.gesture, {"gesture": load_gesture(sm.input.gesture)},
                               dict(sm.params.items()))
for (method, res), path in zip(sweeps.items(), sm.output.targets):
    for rate, M, err, sec in zip(res.rates, res.n_targets, res.errors, res.seconds):
        print(f"{method} rate {rate:.2f}: {M} targets, error {err:.6g}, {sec:.3f} s", file=sys.stderr, flush=True)
    res.save(path)
