"""IK synthesis of one gesture: its table and the reconstructions figures 5-6 show (the stage
``synthesis``)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import numpy as np  # noqa: E402

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.study import load_sweeps, write_csv  # noqa: E402
from dppla_bench.study.pipeline.stages import STAGES  # noqa: E402
from dppla_bench.utils import atomic_write  # noqa: E402

sm = snakemake  # noqa: F821
inputs = {"gesture": load_gesture(sm.input.gesture), "targets": load_sweeps(sm.input.targets)}
table, shown = STAGES["synthesis"].run(sm.wildcards.gesture, inputs, dict(sm.params.items()))
write_csv(table, sm.output.table)
print(table.to_string(), file=sys.stderr)
with atomic_write(sm.output.shown, suffix=".npz") as tmp:
    np.savez(tmp, **shown)
