"""Make or load one gesture and preprocess it (the stage ``gesture`` of dppla_bench.study.pipeline.stages)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.data.gestures import save_gesture  # noqa: E402
from dppla_bench.study.pipeline.stages import STAGES  # noqa: E402

sm = snakemake  # noqa: F821
g = STAGES["gesture"].run(sm.wildcards.gesture, {"recording": sm.input.recording or None}, dict(sm.params.items()))
print(f"{sm.wildcards.gesture}: {g.n_samples} samples x {g.n_dims} dims at {g.fs} Hz", file=sys.stderr)
save_gesture(g, sm.output.gesture)
