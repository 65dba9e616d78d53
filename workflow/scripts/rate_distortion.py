"""Rate-distortion table of one gesture (adapter of dppla_bench.compression.rate_distortion)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.study import GestureKinematics, write_csv  # noqa: E402
from dppla_bench.compression.rate_distortion import rate_distortion  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
g = load_gesture(sm.input.gesture)
df = rate_distortion(g.X, g.fs, gesture=sm.wildcards.gesture, shares=p.shares, schemes=p.schemes, blender=p.blender,
                     blender_ratios=p.blender_ratios, blender_errors=p.blender_errors,
                     V=GestureKinematics.load(sm.input.kinematics).dX, max_share=p.max_share)
print(df.to_string(), file=sys.stderr)
write_csv(df, sm.output.table)
