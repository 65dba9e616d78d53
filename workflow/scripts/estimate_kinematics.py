"""Instantaneous kinematics of one gesture, estimated once (the stage ``kinematics``)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.study.pipeline.stages import STAGES  # noqa: E402

sm = snakemake  # noqa: F821
kin = STAGES["kinematics"].run(sm.wildcards.gesture, {"gesture": load_gesture(sm.input.gesture)},
                               dict(sm.params.items()))
kin.save(sm.output.kinematics)
print(f"{sm.wildcards.gesture}: {len(kin.estimated)} samples, exact: {kin.exact is not None}", file=sys.stderr)
