"""Make or load one gesture and preprocess it (adapter of dppla_bench.study)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.gestures import save_gesture  # noqa: E402
from dppla_bench.study import build_gesture  # noqa: E402

g = build_gesture(snakemake.params.entry, snakemake.config)  # noqa: F821
print(f"{snakemake.wildcards.gesture}: {g.n_samples} samples x {g.n_dims} dims at {g.fs} Hz", file=sys.stderr)  # noqa: F821
save_gesture(g, snakemake.output.gesture)  # noqa: F821
