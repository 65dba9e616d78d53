"""Correlations, errors, timings, segmentation and the gesture's row of one gesture
(adapter of dppla_bench.study)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.study import (  # noqa: E402
    GestureKinematics, analyse_gesture, error_table, gesture_row, load_sweeps, segment_gesture, timing_table,
    write_csv,
)
from dppla_bench.study.science.correlations import tag  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
gid = sm.wildcards.gesture
g = load_gesture(sm.input.gesture)
kin = GestureKinematics.load(sm.input.kinematics)
sweeps = load_sweeps(sm.input.targets)
a = analyse_gesture(gid, g, kin, sweeps, target_curvature=p.target_curvature, bootstrap=p.bootstrap, seed=p.seed,
                    baselines=p.baselines)
write_csv(tag(a.correlations, p.entry), sm.output.correlations)
write_csv(tag(a.paired, p.entry), sm.output.paired)
write_csv(error_table(gid, sweeps), sm.output.errors)
write_csv(timing_table(gid, g.n_samples, sweeps), sm.output.timings)
seg = segment_gesture(gid, g, kin, sweeps, segmentation=p.segmentation, target_curvature=p.target_curvature)
write_csv(tag(seg, p.entry), sm.output.segmentation)
write_csv(tag(pd.DataFrame([gesture_row(gid, g, kin, segmentation=p.segmentation)]), p.entry), sm.output.info)
