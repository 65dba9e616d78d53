"""Test the paper's claims on the correlation table."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.study import paper_comparison, paper_comparison_markdown, write_csv  # noqa: E402
from dppla_bench.utils import write_text  # noqa: E402

sm = snakemake  # noqa: F821
corr = pd.read_csv(sm.input.correlations)
table = paper_comparison(corr)
write_csv(table, sm.output.table)
write_text(sm.output.summary, paper_comparison_markdown(table, corr))
