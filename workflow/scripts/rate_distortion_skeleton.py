"""Rate-distortion table of one recording's whole posture (adapter of dppla_bench.compression.rate_distortion)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.compression.rate_distortion import WHOLE, rate_distortion  # noqa: E402
from dppla_bench.study import write_csv  # noqa: E402
from dppla_bench.study.science.gestures import gesture_from_config  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
g = gesture_from_config(p.entry, dict(p.items()), path=sm.input.recording)
df = rate_distortion(g.X, g.fs, gesture=f"{sm.wildcards.skeleton}{WHOLE}", shares=p.shares, schemes=p.schemes,
                     blender=p.blender, blender_ratios=p.blender_ratios, blender_errors=[], max_share=p.max_share)
print(df.to_string(), file=sys.stderr)
write_csv(df, sm.output.table)
