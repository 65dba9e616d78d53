"""Differentiation candidates against the exact derivatives of a synthetic gesture (the stage
``differentiation``)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.study import write_csv  # noqa: E402
from dppla_bench.study.pipeline.stages import STAGES  # noqa: E402

sm = snakemake  # noqa: F821
table = STAGES["differentiation"].run(sm.wildcards.gesture, {"gesture": load_gesture(sm.input.gesture)},
                                      dict(sm.params.items()))
write_csv(table, sm.output.table)
