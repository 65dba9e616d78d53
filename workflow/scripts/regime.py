"""tables/regime.csv (adapter of dppla_bench.study.analyses.regime)."""

import os
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.data.gestures import load_gesture  # noqa: E402
from dppla_bench.methods import exact_method  # noqa: E402
from dppla_bench.study import GestureKinematics, write_csv  # noqa: E402
from dppla_bench.study.analyses.regime import long_units, median_stroke, regime_table, window_statistics  # noqa: E402
from dppla_bench.study.claims import load_plan  # noqa: E402
from dppla_bench.study.science.segmentation import _velocity_boundaries  # noqa: E402
from dppla_bench.study.science.targets import TargetSweep  # noqa: E402

sm = snakemake  # noqa: F821
plan, reg = sm.params.plan, sm.params.regime
t = {k: pd.read_csv(sm.input[k]) for k in ("verdicts", "correlations", "segmentation", "gestures")}
p = load_plan(plan)
name = lambda path: os.path.splitext(os.path.basename(path))[0]  # noqa: E731
gestures = {name(f): f for f in sm.input.recordings}
kinematics = {name(f): f for f in sm.input.kinematics}
targets = {os.path.basename(os.path.dirname(f)): f for f in sm.input.targets}
g = t["gestures"].drop_duplicates("gesture").set_index("gesture")
lengths = {n: float(g.loc[n, "n_samples"]) / float(g.loc[n, "fs"]) for n in gestures if n in g.index}
longs = set(long_units(p, lengths, float(reg["long_s"])))
strokes, windows = {}, {}
for n, path in gestures.items():
    ges, kin = load_gesture(path), GestureKinematics.load(kinematics[n])
    strokes[n] = median_stroke(ges.n_samples, ges.fs, _velocity_boundaries(kin, ges.fs, sm.params.segmentation))
    if n in longs:
        windows[n] = window_statistics(ges, kin, TargetSweep.load(targets[n]), p, reg["windows_s"],
                                       target_curvature=sm.params.target_curvature)
        print(f"{n}: {len(windows[n])} window rows", file=sys.stderr)
table = regime_table(t["verdicts"], t["correlations"], t["segmentation"], t["gestures"], plan,
                     long_s=float(reg["long_s"]), method=exact_method(), strokes=strokes, windows=windows)
write_csv(table, sm.output.table)
