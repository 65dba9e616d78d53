"""IK synthesis table and figures 5-6 of one gesture."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import numpy as np  # noqa: E402

from dppla_bench import figures  # noqa: E402
from dppla_bench.gestures import load_gesture  # noqa: E402
from dppla_bench.study import load_results, synthesise_gesture, write_csv  # noqa: E402

sm = snakemake  # noqa: F821
gid = sm.wildcards.gesture
g = load_gesture(sm.input.gesture)
res = load_results(sm.input.targets)
table, shown = synthesise_gesture(gid, g, res, sm.config)
write_csv(table, sm.output.table)
print(table.to_string(), file=sys.stderr)
X, tg, E = shown["X"], shown["targets"], shown["E"]
err = np.linalg.norm(E[:, :3] - X[:, :3], axis=1)
method = sm.config["synthesis"]["methods"][0]
fig, _ = figures.fig5_targets_error(len(X), tg, err, g.fs, f"{gid}: {method} targets and IK reconstruction error")
figures.save(fig, sm.output.fig5[: -len(".png")])
fig, _ = figures.fig6_wrist(X, tg, E, f"{gid}: wrist trajectory")
figures.save(fig, sm.output.fig6[: -len(".png")])
