"""Segmentation table of one gesture (adapter of dppla_bench.study.segment_gesture)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.gestures import load_gesture  # noqa: E402
from dppla_bench.study import load_sweeps, segment_gesture, write_csv  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
table = segment_gesture(sm.wildcards.gesture, load_gesture(sm.input.gesture), load_sweeps(sm.input.targets),
                        segmentation=p.segmentation, differentiation=p.differentiation,
                        target_curvature=p.target_curvature)
write_csv(table, sm.output.table)
