"""Concatenate per-gesture tables into the study's tables (one per named input)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.study import concat_csv, write_csv  # noqa: E402

sm = snakemake  # noqa: F821
for key, paths in sm.input.items():
    df = concat_csv(paths)
    write_csv(df, sm.output[key])
    print(f"{key}: {len(df)} rows", file=sys.stderr)
