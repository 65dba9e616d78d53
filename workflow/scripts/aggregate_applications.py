"""Concatenate the per-gesture segmentation and synthesis tables."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.study import write_csv  # noqa: E402

sm = snakemake  # noqa: F821
for key in ("segmentation", "synthesis"):
    df = pd.concat([pd.read_csv(p) for p in sm.input[key]], ignore_index=True)
    write_csv(df, sm.output[key])
