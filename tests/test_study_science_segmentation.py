"""The segmentation application per gesture: the readings, the gate, the kappa interval, the figure."""

import numpy as np
import pandas as pd
import pytest

from dppla_bench import figures
from dppla_bench.data.gestures import make_gesture
from dppla_bench.signals.kinematics import target_kinematics
from dppla_bench.signals.preprocess import lowpass
from dppla_bench.signals.segmentation import codings
from dppla_bench.study.science.kinematics import estimate_kinematics
from dppla_bench.study.science.segmentation import SEGMENTATION_COLUMNS, moving_samples, segment_gesture
from dppla_bench.study.science.targets import run_method

SEG = {"n_levels": 7, "min_duration_s": 0.2, "tolerance_s": 0.1, "velocity_threshold": 0.1, "angle_deg": 45.0,
       "gate": "moving", "gate_speed": 0.1}
BOOT = {"n_resamples": 200, "block_s": 1.0, "level": 0.95}
DIFF = {"method": "savgol", "params": {"window_s": 0.1, "polyorder": 3}}


@pytest.fixture(scope="module")
def reach():
    g = make_gesture("reach", n_samples=1500, seed=1, noise_mm=0.5)
    g.X = lowpass(g.X, g.fs)
    kin = estimate_kinematics(g, differentiation=DIFF)
    sweeps = {m: run_method(g, m, [0.5, 0.8], {}) for m in ("dppla", "uniform")}
    return g, kin, sweeps


def _run(reach, seg=SEG, boot=BOOT, seed=3):
    g, kin, sweeps = reach
    return segment_gesture("reach", g, kin, sweeps, segmentation=seg, target_curvature="mean",
                           bootstrap=boot, seed=seed)


def test_columns_and_readings(reach):
    d = _run(reach)
    assert list(d.columns) == SEGMENTATION_COLUMNS and len(d) == 4
    assert SEGMENTATION_COLUMNS[:18] == [
        "gesture", "method", "rate", "n_targets", "share_same", "kappa_w", "spearman", "n_used",
        "precision_target", "recall_target", "f1_target", "precision_instantaneous", "recall_instantaneous",
        "f1_instantaneous", "precision_velocity", "recall_velocity", "f1_velocity", "n_boundaries"]
    # the primary reading is the gated one; the gate leaves out the pauses
    np.testing.assert_array_equal(d["kappa_w"], d["kappa_w_gated"])
    np.testing.assert_array_equal(d["n_used"], d["n_gated"])
    assert (d["n_gated"] < d["n_all"]).all() and (d["n_all"] == d["n_targets"] - 2).all()
    # evenly spaced keys: the product is chord / arc, against v kappa; the turning proxy is not
    u = d[d["method"] == "uniform"]
    assert (u["spearman_all"] < -0.8).all() and (u["kappa_w_all"] < -0.3).all()
    assert (u["kappa_w_turning"] > 0.6).all()
    # DPPLA's product follows its key density (the identity's 2 / dt)
    assert (d.loc[d["method"] == "dppla", "spearman_product_density"] > 0.7).all()
    every = _run(reach, SEG | {"gate": "all"})
    np.testing.assert_array_equal(every["kappa_w"], every["kappa_w_all"])
    np.testing.assert_array_equal(every["kappa_w_gated"], d["kappa_w_gated"])
    with pytest.raises(ValueError):
        _run(reach, SEG | {"gate": "sometimes"})


def test_kappa_interval(reach):
    d = _run(reach)
    assert (d["kappa_low"] <= d["kappa_w"]).all() and (d["kappa_w"] <= d["kappa_high"]).all()
    assert (d["kappa_high"] - d["kappa_low"] > 0).all()
    pd.testing.assert_frame_equal(d, _run(reach))  # deterministic with the seed
    assert not np.array_equal(d["kappa_low"], _run(reach, seed=4)["kappa_low"])
    for boot in (None, BOOT | {"n_resamples": 0}):
        n = _run(reach, boot=boot)
        assert n["kappa_low"].isna().all() and n["kappa_high"].isna().all()
        np.testing.assert_array_equal(n["kappa_w"], d["kappa_w"])


def test_figure_codes_what_the_statistic_codes(reach):
    g, kin, sweeps = reach
    d = _run(reach, boot=None)
    tg = sweeps["dppla"].at(1)
    tk = target_kinematics(g.X, tg, g.fs)
    P_tg = (tk["speed"] * tk["curvature"]).to_numpy()
    m = moving_samples(kin, SEG)
    fig, axes = figures.fig4_segmentation(g.X, kin.product(), tg, P_tg, "f4", fs=g.fs,
                                          boundaries=g.boundaries, window_s=None, moving=m)
    shown = [ax.collections[0].get_offsets() for ax in axes[1:]]
    ci, ct = codings(kin.product()[tg], P_tg, m[tg])
    ok = ci >= 0
    for off, codes in zip(shown, (ci, ct)):
        np.testing.assert_allclose(off[:, 0], tg[ok] / g.fs)
        np.testing.assert_array_equal(off[:, 1], codes[ok])
    row = d[(d["method"] == "dppla") & (d["rate"] == 0.8)].iloc[0]
    assert len(shown[0]) == row["n_used"]
    assert np.isclose(np.mean(shown[0][:, 1] == shown[1][:, 1]), row["share_same"])
    assert "grey" in axes[-1].get_xlabel()
    import matplotlib.pyplot as plt

    plt.close(fig)
