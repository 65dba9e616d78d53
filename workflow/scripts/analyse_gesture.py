"""Correlations, errors, timings, segmentation and the gesture's row of one gesture
(the stage ``analysis``)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.study import GestureKinematics, load_sweeps, write_csv  # noqa: E402
from dppla_bench.study.pipeline.stages import STAGES  # noqa: E402

sm = snakemake  # noqa: F821
inputs = {"gesture": load_gesture(sm.input.gesture), "kinematics": GestureKinematics.load(sm.input.kinematics),
          "targets": load_sweeps(sm.input.targets)}
for name, table in STAGES["analysis"].run(sm.wildcards.gesture, inputs, dict(sm.params.items())).items():
    write_csv(table, sm.output[name])
