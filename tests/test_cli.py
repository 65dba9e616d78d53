"""The dppla-bench command, run as a user runs it: a subprocess."""

import json
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import dppla_bench as db

TRC = "ABD_NL001_FP03.trc"
ARGS = ["--endpoint", "centusrs", "--origin", "ac"]


def cli(*args, cwd=None):
    exe = shutil.which("dppla-bench", path=os.path.dirname(sys.executable))
    cmd = [exe] if exe else [sys.executable, "-m", "dppla_bench.cli"]
    return subprocess.run([*cmd, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=600)


@pytest.fixture
def recording(tmp_path, data_dir):
    path = tmp_path / "my recording file.trc"  # a name with spaces
    shutil.copy(data_dir / TRC, path)
    return path


def read_csv(path):
    meta = {}
    with open(path) as fh:
        lines = fh.read().splitlines()
    for line in lines:
        if line.startswith("# "):
            k, v = line[2:].split(": ", 1)
            meta[k] = json.loads(v)
    body = [ln for ln in lines if not ln.startswith("#")]
    return meta, body[0].split(","), np.array([[float(v) for v in ln.split(",")] for ln in body[1:]])


def test_targets_of_a_recording_match_the_library(recording, tmp_path):
    out = tmp_path / "keys out.csv"
    r = cli("targets", recording, *ARGS, "--rate", "0.9", "--out", out)
    assert r.returncode == 0, r.stderr
    meta, header, rows = read_csv(out)
    X = db.load_recording(str(recording), endpoint="centusrs", origin="ac").X
    t = db.select_targets(X, db.budget(len(X), 0.9))
    assert header[:2] == ["sample", "time_s"] and np.array_equal(rows[:, 0].astype(int), t)
    assert np.allclose(rows[:, 1], t / 120.0) and np.allclose(rows[:, 2:], X[t], atol=1e-9)
    assert np.isclose(meta["sse"], db.interpolation_error(X, t), rtol=1e-8)
    assert meta["optimal"] and meta["certified_gap"] == 0.0 and meta["n_targets"] == len(t)


def test_max_error_json_and_reconstruct(recording, tmp_path):
    out = tmp_path / "keys.json"
    r = cli("targets", recording, *ARGS, "--max-error", "0.002", "--method", "dppla_nested", "--out", out)
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    assert doc["rms"] <= 0.002 and doc["columns"][:2] == ["sample", "time_s"]
    assert doc["certified_gap"] is not None and doc["certified_gap"] >= -1e-9
    out = tmp_path / "recon.csv"
    r = cli("reconstruct", recording, *ARGS, "--rate", "0.95", "--kind", "bezier", "--frames", "100", "900",
            "--out", out)
    assert r.returncode == 0, r.stderr
    meta, _, rows = read_csv(out)
    X = db.load_recording(str(recording), endpoint="centusrs", origin="ac", frames=(100, 900)).X
    assert rows.shape == (len(X), 2 + X.shape[1])
    assert np.isclose(((rows[:, 2:] - X) ** 2).sum(), meta["sse"], rtol=1e-6)
    assert np.allclose(rows[meta["targets"], 2:], X[meta["targets"]], atol=1e-9)


def test_arrays_npy_and_csv(tmp_path):
    g = db.make_gesture("reach", n_samples=300, seed=1, noise_mm=0.5)
    np.save(tmp_path / "a b.npy", g.X * 1000)
    np.savetxt(tmp_path / "a.csv", g.X, delimiter=",", header="x,y,z", comments="")
    r1 = cli("targets", tmp_path / "a b.npy", "--rate", "0.9", "--units", "mm", "--out", tmp_path / "1.csv")
    r2 = cli("targets", tmp_path / "a.csv", "--rate", "0.9", "--out", tmp_path / "2.csv")
    assert r1.returncode == 0 and r2.returncode == 0, r1.stderr + r2.stderr
    a, b = read_csv(tmp_path / "1.csv")[2], read_csv(tmp_path / "2.csv")[2]
    assert np.array_equal(a[:, 0], b[:, 0]) and np.allclose(a[:, 2:], b[:, 2:], atol=1e-9)


@pytest.mark.parametrize("args,words", [
    (["targets", "{dir}/missing file.c3d", *ARGS, "--rate", "0.5"], "no such file"),
    (["targets", "{rec}", "--endpoint", "nowhere", "--origin", "ac", "--rate", "0.5"], "nowhere"),
    (["targets", "{rec}", *ARGS, "--rate", "1.5"], "rate must be a finite number in"),
    (["targets", "{rec}", *ARGS], "one of the arguments --rate --max-error is required"),
    (["targets", "{rec}", *ARGS, "--rate", "0.5", "--max-error", "0.1"], "not allowed with"),
    (["targets", "{rec}", "--rate", "0.5"], "needs --endpoint and --origin"),
    (["targets", "{gap}", "--rate", "0.5"], "gap"),
    (["targets", "{rec}", *ARGS, "--rate", "0.5", "--method", "magic"], "invalid choice"),
    (["targets", "{rec}", *ARGS, "--max-error", "0.01", "--max-error-kind", "mean"], "invalid choice"),
    (["targets", "{rec}", *ARGS, "--rate", "0.5", "--out", "{dir}/k.c3d"], "--out must end in .csv, .json or"),
    (["reconstruct", "{rec}", *ARGS, "--rate", "0.5", "--out", "{dir}/k.gltf"], "or .c3d for reconstruct"),
    (["targets", "{gap}", "--rate", "0.5", "--max-gap", "1", "--out", "{dir}/k.glb"], "three coordinates"),
])
def test_bad_input_exits_2_with_one_line(args, words, recording, tmp_path):
    X = np.cumsum(np.ones((200, 2)), axis=0)
    X[50:120] = np.nan  # a gap of 70 samples, far over 0.1 s
    np.save(tmp_path / "gap.npy", X)
    args = [a.format(dir=tmp_path, rec=recording, gap=tmp_path / "gap.npy") for a in args]
    r = cli(*args)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0] and "Traceback" not in r.stderr


def test_help_documents_every_option():
    r = cli("targets", "--help")
    assert r.returncode == 0
    for opt in ("--endpoint", "--origin", "--rate", "--max-error", "--max-error-kind", "--method", "--kind",
                "--units", "--frames", "--out", ".gltf", "examples:"):
        assert opt in r.stdout


@pytest.mark.parametrize("kind", ["bezier", "hermite"])
def test_smooth_keys_written_are_enough_to_rebuild_the_curve(kind, tmp_path):
    """From the CSV alone (values plus handles or tangents), the curve of each segment
    is the library's reconstruction."""
    X = db.make_gesture("reach", n_samples=500, seed=3).X
    np.save(tmp_path / "x.npy", X)
    proc = cli("targets", tmp_path / "x.npy", "--rate", "0.9", "--kind", kind, "--out", tmp_path / "k.csv")
    assert proc.returncode == 0, proc.stderr
    meta, header, rows = read_csv(tmp_path / "k.csv")
    t = rows[:, 0].astype(int)
    P0 = rows[:, 2:5]
    if kind == "bezier":
        P1, P2 = rows[:-1, 5:8], rows[:-1, 8:11]
    else:
        V = rows[:, 5:8] / meta["fs"]  # per sample
        L = np.diff(t)[:, None]
        P1, P2 = P0[:-1] + L * V[:-1] / 3, P0[1:] - L * V[1:] / 3
    Y = np.empty_like(X)
    for k, (a, b) in enumerate(zip(t[:-1], t[1:])):
        s = ((np.arange(a, b + 1) - a) / (b - a))[:, None]
        Y[a:b + 1] = ((1 - s) ** 3 * P0[k] + 3 * (1 - s) ** 2 * s * P1[k] + 3 * (1 - s) * s**2 * P2[k]
                      + s**3 * P0[k + 1])
    assert np.allclose(Y, db.reconstruct(X, t, kind), atol=1e-9)
    assert np.isclose(((X - Y) ** 2).sum(), meta["sse"], rtol=1e-6)


def test_max_error_kind_max_bounds_every_sample(recording, tmp_path):
    out = tmp_path / "keys.json"
    r = cli("targets", recording, *ARGS, "--max-error", "0.002", "--max-error-kind", "max", "--out", out)
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    X = db.load_recording(str(recording), endpoint="centusrs", origin="ac").X
    t = np.array(doc["rows"])[:, 0].astype(int)
    Y = db.reconstruct(X, t)
    assert np.sqrt(((X - Y) ** 2).sum(axis=1)).max() <= 0.002 and doc["max_error"] <= 0.002
    assert doc["max_error_kind"] == "max" and doc["certified"] and doc["infeasible_up_to"] == len(t) - 1
    assert len(t) == len(db.select_targets(X, max_error=0.002, max_error_kind="max"))


def test_whole_posture_to_gltf_and_c3d(data_dir, tmp_path):
    """--endpoint all: one glTF node per joint (CUBICSPLINE for Hermite), and a C3D at the file's rate."""
    from dppla_bench.keys.export import read_gltf_tracks

    bvh = data_dir / "dataset-1_bye_feminine_001.bvh"
    common = ["--endpoint", "all", "--origin", "Hips", "--units", "cm", "--rate", "0.9", "--kind", "hermite"]
    r = cli("targets", bvh, *common, "--out", tmp_path / "keys.gltf")
    assert r.returncode == 0, r.stderr
    g = db.load_recording(str(bvh), endpoint="all", origin="Hips", units="cm")
    tracks = read_gltf_tracks(tmp_path / "keys.gltf")
    assert [tr.name for tr in tracks] == g.meta["names"] and len(tracks) == 22
    M = db.budget(len(g.X), 0.9)
    assert all(tr.interpolation == "CUBICSPLINE" and len(tr.times) == M for tr in tracks)
    r = cli("reconstruct", bvh, *common, "--out", tmp_path / "recon.c3d")
    assert r.returncode == 0, r.stderr
    m = db.read_markers(tmp_path / "recon.c3d")
    assert list(m.positions) == g.meta["names"] and abs(m.fs - g.meta["original_rate"]) < 1e-3
    src = db.read_markers(bvh, units="cm")
    assert abs(m.n_frames - src.n_frames) <= 1  # the recording's own frames, beside the original
    wrist = m.positions["Hand_R"] - (src.positions["Hand_R"] - src.positions["Hips"])[: m.n_frames]
    assert np.abs(wrist).max() < 0.05  # the reconstruction at 90 % compression, within centimetres
