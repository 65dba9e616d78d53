"""Peers: Blender's Decimate (when installed), its absence, uniform keys + spline."""

import importlib.util

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.compression.peers import blender_decimate, uniform_spline
from dppla_bench.compression.peers.spline import uniform_times
from dppla_bench.compression.rate_distortion import keys_within, rate_distortion
from dppla_bench.keys.reconstruct import stored_floats

HAS_BPY = importlib.util.find_spec("bpy") is not None


def test_without_bpy_a_clear_result_not_a_crash(tmp_path, monkeypatch):
    (tmp_path / "bpy.py").write_text("raise ImportError('no Blender here')\n")
    monkeypatch.setenv("PYTHONPATH", str(tmp_path))
    res = blender_decimate(np.cumsum(np.ones((50, 3)), axis=0), ratio=0.5)
    assert not res.available and "Blender not available" in res.message and "no Blender here" in res.message
    assert res.reconstruction is None and res.stored_floats == 0
    df = rate_distortion(np.cumsum(np.ones((50, 3)), axis=0), schemes=["dppla_linear"], blender_ratios=[0.5])
    row = df[df["scheme"] == "blender_ratio"].iloc[0]
    assert "Blender not available" in row["status"] and np.isnan(row["rmse"])


@pytest.mark.skipif(not HAS_BPY, reason="the optional 'peers' extra (bpy) is not installed")
def test_blender_keys_handles_and_reconstruction():
    g = db.make_gesture("reach", n_samples=400, seed=0, noise_mm=0.0)
    res = blender_decimate(g.X, mode="ratio", ratio=0.9)
    assert res.available, res.message
    assert res.n_keys == [40, 40, 40] and res.stored_floats == 6 * 120
    for j, k in enumerate(res.keys):
        assert k.shape == (40, 6) and k[0, 0] == 0 and k[-1, 0] == 399
        # keys are interpolated (float32 storage, mm scale); handles bracket their key
        assert np.allclose(res.reconstruction[k[:, 0].astype(int), j], k[:, 1], atol=1e-6)
        assert np.all(k[:, 2] <= k[:, 0]) and np.all(k[:, 4] >= k[:, 0])
    loose = blender_decimate(g.X, mode="error", max_error=1e-3)
    tight = blender_decimate(g.X, mode="error", max_error=1e-5)
    assert sum(loose.n_keys) < sum(tight.n_keys)
    assert ((g.X - tight.reconstruction) ** 2).sum() <= ((g.X - loose.reconstruction) ** 2).sum()


def test_uniform_spline_and_budgets():
    t = np.arange(200) / 50.0
    X = np.c_[np.sin(t), t**3]
    times, Y = uniform_spline(X, 20)
    assert np.array_equal(times, uniform_times(200, 20)) and np.allclose(Y[times], X[times])
    assert np.abs(Y[:, 1] - X[:, 1]).max() < 1e-9  # a cubic is reproduced exactly
    for curve in ("linear", "bezier", "hermite"):
        assert keys_within(curve, 7, 10_000, 3) == 0  # not even the two end keys
        for budget in (40, 333, 1001):
            M = keys_within(curve, budget, 10_000, 3)
            assert stored_floats(curve, M, 3) <= budget < stored_floats(curve, M + 1, 3)
    assert keys_within("spline", 61, 1000, 3) == 20


def test_rate_distortion_counts_floats_honestly():
    g = db.make_gesture("draw", n_samples=300, seed=1, noise_mm=0.5)
    n, d = g.X.shape
    df = rate_distortion(g.X, g.fs, shares=(0.05, 0.2, 0.5), blender=False)
    assert set(df["scheme"]) == {"dppla_linear", "dppla_bezier", "dppla_hermite", "douglas_peucker",
                                 "curvature_extrema", "uniform_spline"}
    for _, r in df.iterrows():
        curve = {"dppla_bezier": "bezier", "dppla_hermite": "hermite"}.get(r["scheme"], "linear")
        expected = stored_floats(curve, r["n_keys"], d, uniform_times=r["scheme"] == "uniform_spline")
        assert r["stored_floats"] == expected <= n * d and np.isclose(r["share"], expected / (n * d))
        assert np.isclose(r["rmse"], np.sqrt(r["sse"] / n))
    # the exact linear optimum beats Douglas-Peucker at the same budget
    lin = df[df["scheme"] == "dppla_linear"].set_index("n_keys")["sse"]
    dp = df[df["scheme"] == "douglas_peucker"].set_index("n_keys")["sse"]
    assert np.all(lin <= dp * (1 + 1e-9))
