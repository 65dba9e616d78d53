"""Correlations, errors and timings of one gesture (adapter of dppla_bench.study)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.gestures import load_gesture  # noqa: E402
from dppla_bench.study import analyse_gesture, error_table, load_sweeps, timing_table, write_csv  # noqa: E402

sm = snakemake  # noqa: F821
gid = sm.wildcards.gesture
g = load_gesture(sm.input.gesture)
sweeps = load_sweeps(sm.input.targets)
p = sm.params
corr = analyse_gesture(gid, g, sweeps, differentiation=p.differentiation, target_curvature=p.target_curvature,
                       bootstrap=p.bootstrap, seed=p.seed)
write_csv(corr, sm.output.correlations)
write_csv(error_table(gid, sweeps), sm.output.errors)
write_csv(timing_table(gid, g.n_samples, sweeps), sm.output.timings)
