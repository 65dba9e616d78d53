"""The sensitivity table: every value's primary verdicts beside the study's (adapter)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.study import concat_csv, write_csv  # noqa: E402
from dppla_bench.study.analyses.sensitivity import flips  # noqa: E402

sm = snakemake  # noqa: F821
table = flips(concat_csv(sm.input.tables), pd.read_csv(sm.input.primary))
write_csv(table, sm.output.table)
print(f"{int(table['flipped'].sum())} of {len(table)} verdicts differ from the study's", file=sys.stderr)
