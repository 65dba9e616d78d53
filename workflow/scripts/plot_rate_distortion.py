"""Concatenate the per-gesture rate-distortion tables, summarise and plot them."""

import os
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.figures import fig_rate_distortion, save  # noqa: E402
from dppla_bench.study import concat_csv, write_csv  # noqa: E402
from dppla_bench.study.analyses.compression_summary import compression_lines, write_compression_summary  # noqa: E402

sm = snakemake  # noqa: F821
df = concat_csv([*sm.input.tables, *sm.input.skeletons])
write_csv(df, sm.output.table)
print("\n".join(compression_lines(write_compression_summary(df, sm.output.summary))), file=sys.stderr)
save(fig_rate_distortion(df)[0], os.path.splitext(sm.output.rate_distortion)[0])
