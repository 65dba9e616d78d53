"""The acceleration breakpoint as a time-scale law (adapter of dppla_bench.study.analyses.timescale)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.study import write_csv  # noqa: E402
from dppla_bench.study.analyses.timescale import timescale_table  # noqa: E402

sm = snakemake  # noqa: F821
p = dict(sm.params.items())
ts = p.pop("timescale")
p["methods"] = {p.pop("exact_method"): p.pop("exact_options")}
# `rates` is the law's own grid (timescale.rates), not the study's
table = timescale_table(p, strokes_s=ts["strokes_s"], rates_hz=ts["rates_hz"], seeds=ts["seeds"],
                        duration_s=ts["duration_s"], noise_mm=ts["noise_mm"], rates=p["rates"],
                        delta=ts["delta"], plateau_rates=ts["plateau_rates"], fall=ts["fall"])
write_csv(table, sm.output.table)
print(table.to_string(), file=sys.stderr)
