"""Figures 5-6 of one gesture: targets, IK reconstruction error, wrist paths
(adapter of dppla_bench.study.reporting.plots)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import numpy as np  # noqa: E402

from dppla_bench.figures import save  # noqa: E402
from dppla_bench.study.reporting.plots import synthesis_figures  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
with np.load(sm.input.shown) as z:
    figs = synthesis_figures(sm.wildcards.gesture, dict(z), rate=p.rate, method=p.method[0], fs=p.fs)
for name, fig in figs.items():
    save(fig, sm.output[name][: -len(".png")])
