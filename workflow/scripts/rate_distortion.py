"""Rate-distortion table of one gesture (the stage ``compression``)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.study import GestureKinematics, write_csv  # noqa: E402
from dppla_bench.study.pipeline.stages import STAGES  # noqa: E402

sm = snakemake  # noqa: F821
inputs = {"gesture": load_gesture(sm.input.gesture), "kinematics": GestureKinematics.load(sm.input.kinematics)}
df = STAGES["compression"].run(sm.wildcards.gesture, inputs, dict(sm.params.items()))
print(df.to_string(), file=sys.stderr)
write_csv(df, sm.output.table)
