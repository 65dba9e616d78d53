"""Correlations, errors and timings of one gesture (adapter of dppla_bench.study)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.gestures import load_gesture  # noqa: E402
from dppla_bench.study import analyse_gesture, error_table, load_results, write_csv  # noqa: E402

sm = snakemake  # noqa: F821
gid = sm.wildcards.gesture
g = load_gesture(sm.input.gesture)
results = load_results(sm.input.targets)
write_csv(analyse_gesture(gid, g, results, sm.config), sm.output.correlations)
write_csv(error_table(gid, results), sm.output.errors)
timings = pd.DataFrame(
    [
        {"gesture": gid, "method": m, "rate": round(float(r), 2), "n_samples": g.n_samples, "seconds": s}
        for m, res in results.items()
        for r, s in zip(res["rates"], res["seconds"])
    ]
)
write_csv(timings, sm.output.timings)
