"""Figures 1-4 of one gesture at the figure rate (adapter of dppla_bench.study.reporting.plots)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.figures import save  # noqa: E402
from dppla_bench.study import GestureKinematics, load_sweeps  # noqa: E402
from dppla_bench.study.reporting.plots import gesture_figures  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
figs = gesture_figures(sm.wildcards.gesture, load_gesture(sm.input.gesture),
                       GestureKinematics.load(sm.input.kinematics), load_sweeps(sm.input.targets),
                       pd.read_csv(sm.input.correlations), rate=p.rate, target_curvature=p.target_curvature,
                       plan=p.plan, segmentation=p.segmentation)
for name, fig in figs.items():
    save(fig, sm.output[name][: -len(".png")])
