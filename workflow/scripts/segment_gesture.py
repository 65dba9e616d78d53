"""Segmentation table and figure 4 of one gesture."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench import figures  # noqa: E402
from dppla_bench.gestures import load_gesture  # noqa: E402
from dppla_bench.kinematics import target_kinematics  # noqa: E402
from dppla_bench.study import figure_targets, instantaneous, load_results, segment_gesture, write_csv  # noqa: E402

sm = snakemake  # noqa: F821
gid = sm.wildcards.gesture
g = load_gesture(sm.input.gesture)
res = load_results(sm.input.targets)
write_csv(segment_gesture(gid, g, res, sm.config), sm.output.table)
tg, rate = figure_targets(res, sm.config)
inst = instantaneous(g, sm.config)["estimated"]
tk = target_kinematics(g.X, tg, g.fs, curvature=sm.config["target_curvature"])
fig, _ = figures.fig4_segmentation(
    g.X, (inst["speed"] * inst["curvature"]).to_numpy(), tg, (tk["speed"] * tk["curvature"]).to_numpy(),
    f"{gid}: 7-level coding, rate {rate:.2f}",
)
figures.save(fig, sm.output.fig4[: -len(".png")])
