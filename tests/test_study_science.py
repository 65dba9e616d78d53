"""The study's stages as library functions (no Snakemake)."""

import numpy as np
import pandas as pd
import pytest

from dppla_bench.errors import RecordingError
from dppla_bench.signals.correlation import PARTIAL_MEASURE, TimeBlocks, correlate, partial_correlation, seed_for
from dppla_bench.signals.kinematics import target_kinematics
from dppla_bench.study import (
    TargetSweep, analyse_gesture, build_gesture, error_table, estimate_kinematics, figure_targets,
    gesture_entries, load_sweeps, method_options, run_method, timing_table, write_csv,
)

DIFF = {"method": "savgol", "params": {"window_s": 0.2, "polyorder": 3}}
REACH = {"name": "reach", "kind": "reach", "n_samples": 400, "seed": 1, "noise_mm": [0.5, 2.0], "params": {}}


def test_tables_are_plain_byte_stable_csv(tmp_path):
    df = pd.DataFrame({"a": [0.1, 1 / 3], "b": ["x", "y"]})
    write_csv(df, tmp_path / "t.csv")
    assert (tmp_path / "t.csv").read_text() == "a,b\n0.1,x\n0.3333333333,y\n"
    assert [p.name for p in tmp_path.iterdir()] == ["t.csv"]  # no temporary left


def test_gesture_ids_one_per_noise_level_and_the_noise_override():
    rec = {"name": "abd", "file": "x.trc", "endpoint": "a", "origin": "b"}
    e = gesture_entries(synthetic=[REACH], recordings=[rec])
    assert list(e) == ["reach-0.5mm", "reach-2mm", "abd"]
    assert e["reach-2mm"]["noise_mm"] == 2.0 and e["abd"]["type"] == "recording"
    e = gesture_entries(synthetic=[REACH], recordings=[rec], noise_mm=0.0)
    assert list(e) == ["reach-0mm", "abd"]


def test_build_gesture_filters_and_names_a_missing_recording(tmp_path):
    entry = gesture_entries(synthetic=[REACH])["reach-0.5mm"]
    g = build_gesture(entry, fs=120.0, cutoff_hz=10.0, order=4, max_gap_s=0.1)
    assert g.n_samples == 400 and g.meta["filter"] == {"cutoff_hz": 10.0, "order": 4}
    # filtered: the high-frequency noise is gone (second differences shrink)
    raw = build_gesture(entry, fs=120.0, cutoff_hz=59.0, order=1, max_gap_s=0.1)
    assert np.abs(np.diff(g.X, 2, axis=0)).mean() < 0.5 * np.abs(np.diff(raw.X, 2, axis=0)).mean()
    rec = gesture_entries(recordings=[{"name": "abd", "file": "x.trc", "endpoint": "a", "origin": "b"}])["abd"]
    with pytest.raises(RecordingError, match="abd.*not found"):
        build_gesture(rec, fs=120.0, cutoff_hz=10.0, order=4, max_gap_s=0.1, path=tmp_path / "x.trc")


@pytest.fixture(scope="module")
def gesture_and_sweeps():
    entry = gesture_entries(synthetic=[REACH])["reach-0.5mm"]
    g = build_gesture(entry, fs=120.0, cutoff_hz=10.0, order=4, max_gap_s=0.1)
    sweeps = {m: run_method(g, m, [0.5, 0.9], method_options(m, {}, fs=120.0, differentiation=DIFF))
              for m in ("dppla", "uniform", "curvature_extrema")}
    return g, sweeps


def test_target_sweep_round_trip(gesture_and_sweeps, tmp_path):
    _, sweeps = gesture_and_sweeps
    for m, s in sweeps.items():
        s.save(tmp_path / f"{m}.npz")
    back = load_sweeps(sorted(tmp_path.glob("*.npz")))
    assert set(back) == set(sweeps)
    for m, s in sweeps.items():
        b = back[m]
        assert isinstance(b, TargetSweep) and b.method == m
        assert np.array_equal(b.rates, s.rates) and np.array_equal(b.errors, s.errors)
        assert all(np.array_equal(x, y) for x, y in zip(b.targets, s.targets))
        assert [len(t) for t in b.targets] == list(b.n_targets)


def test_method_options_add_the_study_values_only_where_used():
    assert method_options("dppla", None, fs=100.0, differentiation=DIFF) == {}
    o = method_options("curvature_extrema", {"min_separation_s": 0.1}, fs=100.0, differentiation=DIFF)
    assert o == {"min_separation_s": 0.1, "fs": 100.0,
                 "differentiation": {"method": "savgol", "window_s": 0.2, "polyorder": 3}}


def test_analysis_tables(gesture_and_sweeps):
    g, sweeps = gesture_and_sweeps
    kin = estimate_kinematics(g, differentiation=DIFF)
    boot = {"n_resamples": 20, "block_s": 0.5, "level": 0.95}
    a = analyse_gesture("reach-0.5mm", g, kin, sweeps, target_curvature="mean", bootstrap=boot, seed=3,
                        baselines=("uniform",))
    corr = a.correlations
    assert len(corr) == 3 * 2 * (3 + 1) * 2  # methods x rates x (measures + partial) x (estimated, exact)
    assert not corr.duplicated(["method", "rate", "measure", "reference"]).any()
    v = corr[(corr.method == "dppla") & (corr.measure == "velocity") & (corr.rate == 0.5)]
    assert (v["pearson"] > 0.9).all() and (v["ci_low"] <= v["ci_high"]).all()
    again = analyse_gesture("reach-0.5mm", g, kin, sweeps, target_curvature="mean", bootstrap=boot, seed=3,
                            baselines=("uniform",))
    pd.testing.assert_frame_equal(corr, again.correlations)  # seeded
    pd.testing.assert_frame_equal(a.paired, again.paired)
    # every row is the statistic on the target-based and instantaneous values, seeded by its key
    tg = sweeps["uniform"].at(1)
    tk = target_kinematics(g.X, tg, g.fs)
    ex = kin.exact
    row = corr[(corr.method == "uniform") & (corr.rate == 0.9) & (corr.reference == "exact")].set_index("measure")
    blocks = TimeBlocks.draw(g.n_samples / g.fs, 0.5, 20, seed_for(3, "reach-0.5mm", "blocks"))
    direct, rp = partial_correlation(tk["curvature"].to_numpy(), ex["curvature"].to_numpy()[tg],
                                     ex["speed"].to_numpy()[tg], log=True, times=tg / g.fs, blocks=blocks)
    assert row.loc[PARTIAL_MEASURE, ["pearson", "ci_low"]].tolist() == [direct["pearson"], direct["ci_low"]]
    plain, ru = correlate(tk["speed"].to_numpy(), ex["speed"].to_numpy()[tg], log=True, times=tg / g.fs,
                          blocks=blocks)
    assert row.loc["velocity", ["pearson", "ci_high"]].tolist() == [plain["pearson"], plain["ci_high"]]
    # the paired difference: dppla's and uniform's replicates on the same windows
    td = sweeps["dppla"].at(1)
    tkd = target_kinematics(g.X, td, g.fs)
    mine, rd = correlate(tkd["speed"].to_numpy(), ex["speed"].to_numpy()[td], log=True, times=td / g.fs,
                         blocks=blocks)
    p = a.paired.set_index(["rate", "measure", "reference"]).loc[(0.9, "velocity", "exact")]
    assert p["baseline"] == "uniform" and p["diff"] == pytest.approx(mine["pearson"] - plain["pearson"])
    assert p["diff_low"] == pytest.approx(np.quantile(rd - ru, 0.025))
    # the drop: uniform's r from rate 0.5 to 0.9 on the same windows (paired replicates)
    t0 = sweeps["uniform"].at(0)
    tk0 = target_kinematics(g.X, t0, g.fs)
    first_rate, r0 = correlate(tk0["speed"].to_numpy(), ex["speed"].to_numpy()[t0], log=True, times=t0 / g.fs,
                               blocks=blocks)
    drop = a.drops.set_index(["method", "measure", "reference"]).loc[("uniform", "velocity", "exact")]
    assert (drop["rate_from"], drop["rate_to"]) == (0.5, 0.9)
    assert drop["drop"] == pytest.approx(first_rate["pearson"] - plain["pearson"])
    assert drop["drop_low"] == pytest.approx(np.quantile(r0 - ru, 0.025))
    assert drop["drop_high"] == pytest.approx(np.quantile(r0 - ru, 0.975))
    assert len(a.drops) == 3 * 1 * (3 + 1) * 2  # methods x rate steps x (measures + partial) x references
    pd.testing.assert_frame_equal(a.drops, again.drops)
    first = corr.index[corr["measure"] == PARTIAL_MEASURE].min()
    assert (corr.loc[first:, "measure"] == PARTIAL_MEASURE).all()  # the partial rows after the plain ones
    err = error_table("reach-0.5mm", sweeps)
    assert (err[err.method == "dppla"]["error_ratio"] == 1.0).all()
    assert (err["error_ratio"] >= 1.0).all()
    tim = timing_table("reach-0.5mm", g.n_samples, sweeps)
    assert len(tim) == 6 and (tim["seconds"] > 0).all()


def test_figure_targets_prefer_exact_dppla_at_the_nearest_rate(gesture_and_sweeps):
    _, sweeps = gesture_and_sweeps
    tg, rate = figure_targets(sweeps, 0.88)
    assert rate == 0.9 and np.array_equal(tg, sweeps["dppla"].at(1))
    tg, rate = figure_targets({"uniform": sweeps["uniform"]}, 0.5)
    assert np.array_equal(tg, sweeps["uniform"].at(0))
