"""Figures 5-6 of one gesture: targets, IK reconstruction error, wrist paths."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import numpy as np  # noqa: E402

from dppla_bench import figures  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
gid = sm.wildcards.gesture
with np.load(sm.input.shown) as z:
    k = int(np.argmin(np.abs(z["rates"] - float(p.rate))))
    X, tg, E = z["X"], z[f"targets_{k}"], z[f"E_{k}"]
err = np.linalg.norm(E[:, :3] - X[:, :3], axis=1)
fig, _ = figures.fig5_targets_error(len(X), tg, err, p.fs, f"{gid}: {p.method[0]} targets and IK reconstruction error")
figures.save(fig, sm.output.fig5[: -len(".png")])
fig, _ = figures.fig6_wrist(X, tg, E, f"{gid}: wrist trajectory")
figures.save(fig, sm.output.fig6[: -len(".png")])
