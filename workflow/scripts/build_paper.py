"""results/paper.pdf from the study's tables and figures (adapter of dppla_bench.study.reporting.paper)."""

import os
import sys
import time

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.study.reporting.paper import build_paper  # noqa: E402

sm = snakemake  # noqa: F821
t0 = time.perf_counter()
figures = {name[len("figure_"):]: path for name, path in sm.input.items() if name.startswith("figure_")}
manuscript = os.path.dirname(next(f for f in sm.input.manuscript if os.path.basename(f) == "main.typ"))
build_paper(sm.wildcards.study, sm.output.pdf, sm.params.config, manuscript=manuscript,
            build_dir=os.path.dirname(sm.output.values), figures=figures, configfiles=sm.params.configfiles,
            run=sm.params.run)
print(f"{sm.output.pdf}: built in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
