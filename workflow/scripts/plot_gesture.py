"""Figures 1-3 of one gesture."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from dppla_bench import figures  # noqa: E402
from dppla_bench.gestures import load_gesture  # noqa: E402
from dppla_bench.study import instantaneous, load_result, targets_at  # noqa: E402
from dppla_bench.kinematics import target_kinematics  # noqa: E402

sm = snakemake  # noqa: F821
gid = sm.wildcards.gesture
g = load_gesture(sm.input.gesture)
rate = float(sm.config["figures"]["rate"])
res = {p.split("/")[-1][: -len(".npz")]: load_result(p) for p in sm.input.targets}
main = res["dppla"] if "dppla" in res else next(iter(res.values()))
k = int(np.argmin(np.abs(main["rates"] - rate)))
tg = targets_at(main, k)
fig, _ = figures.fig1_targets(g.X, tg, f"{gid}: {len(tg)} targets at rate {rate:.2f}")
figures.save(fig, sm.output.fig1[: -len(".png")])
inst = instantaneous(g, sm.config)["estimated"]
tk = target_kinematics(g.X, tg, g.fs, curvature=sm.config["target_curvature"])
t = np.arange(g.n_samples) / g.fs
fig, _ = figures.fig2_zscored(t, inst, tg / g.fs, tk, f"{gid}, rate {rate:.2f}")
figures.save(fig, sm.output.fig2[: -len(".png")])
corr = pd.read_csv(sm.input.correlations)
fig, _ = figures.fig3_correlation(corr[corr["reference"] == "estimated"], f"{gid}: correlation vs compression rate")
figures.save(fig, sm.output.fig3[: -len(".png")])
