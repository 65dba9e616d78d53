"""The dppla-bench command, run as a user runs it: a subprocess."""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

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
    r = cli("reconstruct", recording, *ARGS, "--rate", "0.95", "--curve", "bezier", "--frames", "100", "900",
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
    (["targets", "{rec}", *ARGS, "--max-error", "0.01", "--error-norm", "mean"], "invalid choice"),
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
    lines = messages(r.stderr)
    assert len(lines) == 1 and words in lines[0] and "Traceback" not in r.stderr


def test_help_documents_every_option():
    r = cli("targets", "--help")
    assert r.returncode == 0
    for opt in ("--endpoint", "--origin", "--rate", "--max-error", "--error-norm", "--method", "--curve",
                "--units", "--frames", "--out", ".gltf", "examples:"):
        assert opt in r.stdout


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
def test_smooth_keys_written_are_enough_to_rebuild_the_curve(curve, tmp_path):
    """From the CSV alone (values plus handles or tangents), the curve of each segment
    is the library's reconstruction."""
    X = db.make_gesture("reach", n_samples=500, seed=3).X
    np.save(tmp_path / "x.npy", X)
    proc = cli("targets", tmp_path / "x.npy", "--rate", "0.9", "--curve", curve, "--out", tmp_path / "k.csv")
    assert proc.returncode == 0, proc.stderr
    meta, header, rows = read_csv(tmp_path / "k.csv")
    t = rows[:, 0].astype(int)
    P0 = rows[:, 2:5]
    if curve == "bezier":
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
    assert np.allclose(Y, db.reconstruct(X, t, curve), atol=1e-9)
    assert np.isclose(((X - Y) ** 2).sum(), meta["sse"], rtol=1e-6)


def test_error_norm_max_bounds_every_sample(recording, tmp_path):
    out = tmp_path / "keys.json"
    r = cli("targets", recording, *ARGS, "--max-error", "0.002", "--error-norm", "max", "--out", out)
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    X = db.load_recording(str(recording), endpoint="centusrs", origin="ac").X
    t = np.array(doc["rows"])[:, 0].astype(int)
    Y = db.reconstruct(X, t)
    assert np.sqrt(((X - Y) ** 2).sum(axis=1)).max() <= 0.002 and doc["max_error"] <= 0.002
    assert doc["error_norm"] == "max" and doc["certified"] and doc["infeasible_up_to"] == len(t) - 1
    assert len(t) == len(db.select_targets(X, max_error=0.002, error_norm="max"))


def test_whole_posture_to_gltf_and_c3d(data_dir, tmp_path):
    """--endpoint all: one glTF node per joint (CUBICSPLINE for Hermite), and a C3D at the file's rate."""
    from dppla_bench.keys.export import read_gltf_tracks

    bvh = data_dir / "dataset-1_bye_feminine_001.bvh"
    common = ["--endpoint", "all", "--origin", "Hips", "--units", "cm", "--rate", "0.9", "--curve", "hermite"]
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
    assert m.n_frames == src.n_frames  # every frame of the recording, beside the original
    wrist = m.positions["Hand_R"] - src.positions["Hand_R"]  # both in the lab frame
    assert np.abs(wrist).max() < 0.05  # the reconstruction at 90 % compression, within centimetres


# ---- #31: names in every output, strict JSON, C3D frames and frame of reference -------------

def run_main(capsys, *args):
    """The command in this process (``main([...])``): exit status, stdout, stderr lines."""
    from dppla_bench.cli import main

    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, messages(err)


def messages(stderr):
    """The lines of stderr other than the progress lines (which a slow step, as on a loaded
    machine, shows before an error)."""
    return [ln for ln in stderr.splitlines() if ln.strip() and not PROGRESS.fullmatch(ln)]


def strict_json(path):
    def refuse(const):
        raise ValueError(f"not JSON: {const}")
    return json.loads(path.read_text(), parse_constant=refuse)


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
def test_whole_posture_csv_and_json_columns_are_named_after_point_and_axis(curve, recording, tmp_path, capsys):
    common = ["targets", recording, "--endpoint", "all", "--origin", "ac", "--rate", "0.95", "--curve", curve,
              "--frames", "0", "600"]
    assert run_main(capsys, *common, "--out", tmp_path / "k.csv")[0] == 0
    assert run_main(capsys, *common, "--out", tmp_path / "k.json")[0] == 0
    names = db.load_recording(str(recording), endpoint="all", origin="ac").meta["names"]
    xyz = [f"{nm}_{a}" for nm in names for a in "xyz"]
    extra = ([f"p1_{c}" for c in xyz] + [f"p2_{c}" for c in xyz]) if curve == "bezier" else [f"v_{c}" for c in xyz]
    meta, header, rows = read_csv(tmp_path / "k.csv")
    assert header == ["sample", "time_s", *xyz, *extra] and "EpL_x" in header and "x0" not in header
    doc = strict_json(tmp_path / "k.json")  # NaN or Infinity would raise
    assert doc["columns"] == header and len(doc["rows"]) == len(rows) == doc["n_targets"]
    assert doc["frame"] == meta["frame"] == "relative to ac (--origin)"
    last = doc["rows"][-1]
    if curve == "bezier":  # the last key starts no segment: its handles are missing, null in JSON
        assert last[2 + len(xyz):] == [None] * (2 * len(xyz)) and np.isnan(rows[-1, 2 + len(xyz):]).all()
        assert all(v is not None for r in doc["rows"][:-1] for v in r)
    else:
        assert all(v is not None for r in doc["rows"] for v in r)
    assert np.allclose(np.array(doc["rows"][:-1], dtype=float), rows[:-1], rtol=1e-9, atol=1e-12)


def test_single_endpoint_columns_and_strict_json_on_stdout_and_file(recording, tmp_path, capsys):
    code, out, _ = run_main(capsys, "targets", recording, *ARGS, "--rate", "0.9", "--curve", "bezier")
    assert code == 0
    header = [ln for ln in out.splitlines() if not ln.startswith("#")][0].split(",")
    assert header[:5] == ["sample", "time_s", "centusrs_x", "centusrs_y", "centusrs_z"]
    assert header[5] == "p1_centusrs_x" and header[-1] == "p2_centusrs_z"
    assert run_main(capsys, "reconstruct", recording, *ARGS, "--rate", "0.9", "--out", tmp_path / "r.json")[0] == 0
    doc = strict_json(tmp_path / "r.json")
    assert doc["columns"] == ["sample", "time_s", "centusrs_x", "centusrs_y", "centusrs_z"]


def test_arrays_keep_numbered_columns(tmp_path, capsys):
    np.save(tmp_path / "a.npy", db.make_gesture("reach", n_samples=200, seed=2).X)
    code, out, _ = run_main(capsys, "targets", tmp_path / "a.npy", "--rate", "0.9")
    assert code == 0 and "sample,time_s,x0,x1,x2" in out.splitlines()


@pytest.mark.parametrize("fs,frames", [(100.0, None), (120.0, (100, 900))])
def test_reconstruct_c3d_has_every_frame_in_the_lab_frame(fs, frames, recording, tmp_path, capsys):
    """--rate 0 keeps every sample: the C3D is the recording itself, frame for frame, in the
    lab frame (the origin's trajectory added back); --c3d-frame origin relative to the origin."""
    import ezc3d

    sel = ["--frames", *frames] if frames else []
    base = ["reconstruct", recording, "--endpoint", "all", "--origin", "ac", "--rate", "0", "--fs", fs, *sel]
    assert run_main(capsys, *base, "--out", tmp_path / "lab.c3d")[0] == 0
    assert run_main(capsys, *base, "--c3d-frame", "origin", "--out", tmp_path / "rel.c3d")[0] == 0
    src = db.read_markers(str(recording))
    a, b = frames or (0, src.n_frames)
    lab, rel = db.read_markers(tmp_path / "lab.c3d"), db.read_markers(tmp_path / "rel.c3d")
    assert lab.n_frames == rel.n_frames == b - a and lab.fs == rel.fs == src.fs
    assert list(lab.positions) == list(src.positions)
    tol = 1e-4 if fs == src.fs else 2e-3  # float32 mm, or the spline's round trip 100 -> 120 -> 100 Hz
    # past the last sample at --fs (the frame 7.99 s, after 958 / 120 s), the curve continued
    keyed = np.arange(b - a) / src.fs <= (np.floor((b - a - 1) / src.fs * fs + 1e-9)) / fs + 1e-12
    assert keyed.sum() >= b - a - 1
    O = src.positions["ac"][a:b]
    for nm, P in src.positions.items():
        ok = np.isfinite(P[a:b]).all(axis=1) & np.isfinite(O).all(axis=1)  # the file's own gaps are filled
        for out, want in ((lab, P[a:b]), (rel, P[a:b] - O)):
            err = np.abs(out.positions[nm] - want).max(axis=1)
            assert err[ok & keyed].max() < tol and (err[ok & ~keyed] < 0.01).all()
    c = ezc3d.c3d(str(tmp_path / "lab.c3d"))
    assert c["parameters"]["DPPLA_BENCH"]["FRAME"]["value"][0].startswith("lab")
    assert c["header"]["points"]["first_frame"] == a
    assert ezc3d.c3d(str(tmp_path / "rel.c3d"))["parameters"]["DPPLA_BENCH"]["FRAME"]["value"] == ["relative to ac"]


def test_help_states_the_c3d_frame_and_the_units_accepted():
    r = cli("reconstruct", "--help")
    assert r.returncode == 0
    text = " ".join(r.stdout.split())
    assert "--c3d-frame" in text and "lab (default" in text and "every frame" in text
    assert "one of m, dm, cm, mm, in" in text


# ---- #31: every message in the command line's words -----------------------------------------

#: the API's keywords that an error of the command line must not name
API_WORDS = re.compile(r"\b\w+=|frames=\(|max_gap_s|give V|ignoreBadFormatting|n_samples|\bX has\b")


#: a progress line: a step starting ("reading x ...") or its time ("reading x: 2.1 s")
PROGRESS = re.compile(r"dppla-bench: (?!error: |warning: ).*( \.\.\.|: [\d.]+ s| s in all)")


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory, data_dir):
    d = tmp_path_factory.mktemp("bad")
    X = np.cumsum(np.ones((200, 3)), axis=0)
    X[50:120] = np.nan
    np.save(d / "gap.npy", X)
    np.save(d / "short.npy", np.random.default_rng(0).random((8, 3)))
    np.save(d / "cube.npy", np.zeros((4, 4, 4)))
    (d / "empty.csv").write_text("")
    (d / "words.csv").write_text("a,b\nc,d\n")
    (d / "x.txt").write_text("1,2,3\n")
    raw = (data_dir / "markers_analogs.c3d").read_bytes()
    (d / "trunc.c3d").write_bytes(raw[:600])  # ezc3d: "... set ignoreBadFormatting to true ..."
    (d / "noise.c3d").write_bytes(bytes(range(256)) * 2)
    trc = (data_dir / TRC).read_text().splitlines(keepends=True)
    body = [ln.split("\t") for ln in trc[5:]]
    for row in body[300:500]:  # the origin marker missing for 2 s
        i = trc[3].split("\t").index("ac")
        row[i:i + 3] = ["", "", ""]
    (d / "gap.trc").write_text("".join(trc[:5]) + "".join("\t".join(r) for r in body))
    return d


REC, BVH = f"{{data}}/{TRC}", "{data}/60_01_scaled.bvh"
CASES = [  # (arguments, the option (or words) the message must name)
    (["targets", REC, *ARGS, "--rate", "0.5", "--units", "furlong"], "--units"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--units", "yd"], "--units"),
    (["targets", BVH, "--endpoint", "rHand", "--origin", "rShldr", "--rate", "0.5"], "--units"),
    (["targets", REC, *ARGS, "--rate", "0.5", "--frames", "5", "99999"], "--frames"),
    (["targets", REC, *ARGS, "--rate", "0.5", "--frames", "5", "2"], "--frames"),
    (["targets", REC, *ARGS, "--rate", "0.5", "--frames", "-3", "10"], "--frames"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--frames", "5", "2"], "--frames"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--frames", "2", "50"], "--frames"),
    (["targets", "{bad}/gap.npy", "--rate", "0.5"], "--max-gap"),
    (["targets", "{bad}/gap.trc", *ARGS, "--rate", "0.5"], "--max-gap"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--max-gap", "-1"], "--max-gap"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--max-gap", "inf"], "--max-gap"),
    (["targets", "{bad}/short.npy", "--rate", "0.1", "--curve", "hermite"], "--curve"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--fs", "1e7"], "--fs"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--fs", "0"], "--fs"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--fs", "nan"], "--fs"),
    (["targets", REC, *ARGS, "--rate", "0.5", "--fs", "1e7"], "--fs"),
    (["targets", "{bad}/short.npy", "--rate", "1.5"], "--rate"),
    (["targets", "{bad}/short.npy", "--rate", "nan"], "--rate"),
    (["targets", "{bad}/short.npy", "--max-error", "-1"], "--max-error"),
    (["targets", "{bad}/short.npy", "--max-error", "inf"], "--max-error"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--out", "{bad}/k.txt"], "--out"),
    (["targets", "{bad}/short.npy", "--rate", "0.5", "--out", "{bad}/k.c3d"], "--out"),
    (["reconstruct", "{bad}/short.npy", "--rate", "0.5", "--out", "{bad}/k.glb"], "--out"),
    (["targets", "{bad}/empty.csv", "--rate", "0.5"], "empty"),
    (["targets", "{bad}/words.csv", "--rate", "0.5"], "cannot read the array"),
    (["targets", "{bad}/cube.npy", "--rate", "0.5"], "2-D"),
    (["targets", "{bad}/x.txt", "--rate", "0.5"], "unknown file type"),
    (["targets", "{bad}/trunc.c3d", "--endpoint", "a", "--origin", "b", "--rate", "0.5"], "C3D"),
    (["targets", "{bad}/noise.c3d", "--endpoint", "a", "--origin", "b", "--rate", "0.5"], "C3D"),
    (["targets", REC, "--endpoint", "nowhere", "--origin", "ac", "--rate", "0.5"], "nowhere"),
    (["targets", REC, "--rate", "0.5"], "--endpoint and --origin"),
    (["targets", "{bad}/missing.c3d", *ARGS, "--rate", "0.5"], "no such file"),
    (["targets", REC, *ARGS], "--rate --max-error"),
    (["targets", REC, *ARGS, "--rate", "0.5", "--method", "magic"], "--method"),
    (["targets", REC, *ARGS, "--rate", "0.5", "--curve", "spline"], "--curve"),
    (["targets", REC, *ARGS, "--rate", "0.5", "--fs", "fast"], "--fs"),
    (["reconstruct", REC, *ARGS, "--rate", "0.5", "--c3d-frame", "world"], "--c3d-frame"),
    (["sheet", "{bad}/nowhere"], "nowhere"),
    (["sheet", "{data}", "--max-gap", "-1"], "--max-gap"),
    (["bake"], "invalid choice"),
]


@pytest.mark.parametrize("args,names", CASES, ids=[f"{i}" for i in range(len(CASES))])
def test_every_error_speaks_the_command_line(args, names, bad_files, data_dir, capsys):
    args = [a.format(data=data_dir, bad=bad_files) for a in map(str, args)]
    try:
        code, _, err = run_main(capsys, *args)
    except SystemExit as exc:  # argparse's own errors
        code, err = exc.code, messages(capsys.readouterr().err)
    assert code == 2, err
    err = [ln for ln in err if not PROGRESS.fullmatch(ln)]  # a slow read (C3D) shows its step first
    assert len(err) == 1 and err[0].startswith("dppla-bench: error: "), err
    assert names in err[0], err[0]
    assert not API_WORDS.search(err[0].replace(str(bad_files), "").replace(str(data_dir), "")), err[0]


def test_library_errors_keep_the_api_words(data_dir):
    """The library's own messages are unchanged for API users; the command line rephrases them."""
    from dppla_bench.cli import cli_message
    from dppla_bench.signals.preprocess import fill_gaps

    X = np.ones((200, 3))
    X[50:120] = np.nan
    calls = [
        lambda: db.load_recording(str(data_dir / TRC), endpoint="centusrs", origin="ac", frames=(5, 99999)),
        lambda: db.read_markers(data_dir / "60_01_scaled.bvh"),
        lambda: fill_gaps(X, 120.0, max_gap_s=0.1),
        lambda: db.reconstruct(np.random.default_rng(0).random((8, 3)), np.array([0, 4, 7]), "hermite"),
    ]
    for call in calls:
        with pytest.raises(db.DpplaError) as info:
            call()
        api = str(info.value)
        assert API_WORDS.search(api), api  # the API's words for API users
        assert not API_WORDS.search(cli_message(api)) and "--" in cli_message(api), cli_message(api)


def test_fs_is_bounded_before_any_allocation(tmp_path):
    np.save(tmp_path / "a.npy", np.zeros((10, 3)))
    r = cli("targets", tmp_path / "a.npy", "--rate", "0.5", "--fs", "1e7", "--curve", "hermite")
    assert r.returncode == 2 and messages(r.stderr) == [
        "dppla-bench: error: --fs must be a rate in Hz above 0 and at most 10000; got 1e+07"]


def test_empty_csv_gives_one_line_without_numpys_warning(tmp_path):
    (tmp_path / "e.csv").write_text("")
    r = cli("targets", tmp_path / "e.csv", "--rate", "0.5")
    lines = messages(r.stderr)
    assert r.returncode == 2 and len(lines) == 1 and "empty" in lines[0]
    assert "Warning" not in r.stderr and "loadtxt" not in r.stderr


def test_third_party_warnings_become_one_line(monkeypatch, capsys, tmp_path):
    import warnings

    from dppla_bench import cli as cli_module

    def run(args, progress):
        for _ in range(3):  # the same place: shown once
            warnings.warn("a library's\n   two-line warning", RuntimeWarning)
    monkeypatch.setattr(cli_module, "run", run)
    np.save(tmp_path / "a.npy", np.zeros((10, 3)))
    code, _, err = run_main(capsys, "targets", tmp_path / "a.npy", "--rate", "0.5")
    assert code == 0 and err == ["dppla-bench: warning: a library's two-line warning"]


def test_progress_lines_give_each_steps_own_time():
    import io
    import time

    from dppla_bench.cli import Progress

    buf = io.StringIO()
    p = Progress(after=0.0, stream=buf)
    p("reading")
    time.sleep(0.3)
    p("choosing keys")
    time.sleep(0.05)  # the timer fired long before: every step is shown as it starts and ends
    p("writing")
    p.done()
    lines = buf.getvalue().splitlines()
    steps = dict(re.fullmatch(r"dppla-bench: (.*): ([\d.]+) s", ln).groups() for ln in lines
                 if re.fullmatch(r"dppla-bench: (.*): ([\d.]+) s", ln))
    assert float(steps["reading"]) >= 0.3 and float(steps["choosing keys"]) < 0.3  # its own, not since the start
    assert "dppla-bench: writing ..." in lines and re.fullmatch(r"dppla-bench: done: [\d.]+ s in all", lines[-1])


# ---- #31: a plain install runs every subcommand ---------------------------------------------

def test_every_subcommand_runs_with_only_the_base_dependencies(data_dir, tmp_path):
    """A plain ``pip install .``, simulated: every module of a distribution outside the base
    dependencies of pyproject.toml (and theirs) fails to import, as it would be missing;
    `sheet`, `targets` and `reconstruct` still run (jsonschema, which `sheet` needs, was an extra)."""
    import tomllib
    from importlib import metadata

    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name

    root = Path(__file__).resolve().parents[1]
    project = tomllib.loads((root / "pyproject.toml").read_text())["project"]
    base, todo = set(), [Requirement(r).name for r in project["dependencies"]]
    while todo:  # the base dependencies and theirs (without extras)
        name = canonicalize_name(todo.pop())
        if name in base:
            continue
        base.add(name)
        for req in metadata.requires(name) or []:
            r = Requirement(req)
            if r.marker is None or r.marker.evaluate({"extra": ""}):
                todo.append(r.name)
    keep = base | {"dppla-bench", "pip", "setuptools", "wheel"}
    blocked = sorted(m for m, ds in metadata.packages_distributions().items()
                     if not any(canonicalize_name(d) in keep for d in ds))
    assert {"snakemake", "pytest", "pygltflib"} <= set(blocked) and "jsonschema" not in blocked
    code = f"""
import importlib.abc, sys
BLOCKED = set({blocked!r})
class Missing(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ModuleNotFoundError(f"No module named {{name!r}}", name=name)
sys.meta_path.insert(0, Missing())
import numpy as np
from dppla_bench.cli import main
np.save({str(tmp_path / 'a.npy')!r}, np.cumsum(np.ones((100, 3)), axis=0))
runs = [["--help"], ["targets", "--help"], ["reconstruct", "--help"], ["sheet", "--help"],
        ["sheet", {str(data_dir)!r}, "--out", {str(tmp_path / 's.tsv')!r}],
        ["targets", {str(data_dir / TRC)!r}, "--endpoint", "all", "--origin", "ac", "--rate", "0.95",
         "--curve", "hermite", "--out", {str(tmp_path / 'k.gltf')!r}],
        ["targets", {str(tmp_path / 'a.npy')!r}, "--max-error", "0.01", "--curve", "bezier",
         "--out", {str(tmp_path / 'k.json')!r}],
        ["reconstruct", {str(data_dir / TRC)!r}, "--endpoint", "centusrs", "--origin", "ac", "--rate", "0.9",
         "--frames", "0", "300", "--out", {str(tmp_path / 'r.c3d')!r}]]
for args in runs:
    try:
        code = main(args)
    except SystemExit as exc:
        code = exc.code
    assert code == 0, (args, code)
assert "jsonschema" in sys.modules and not BLOCKED & {{m.split(".")[0] for m in sys.modules}}
"""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert (tmp_path / "s.tsv").is_file() and (tmp_path / "r.c3d").is_file() and (tmp_path / "k.gltf").is_file()


def test_qualisys_tsv_recording_targets(data_dir, tmp_path, capsys):
    """A Qualisys (QTM) TSV export is a recording like C3D, TRC and BVH."""
    tsv = data_dir / "DFKI_hand_embodiment_recording.tsv"
    code, _, err = run_main(capsys, "targets", tsv, "--endpoint", "hand_right", "--origin", "right_shoulder",
                            "--rate", "0.9", "--out", tmp_path / "k.csv")
    assert code == 0, err
    meta, header, rows = read_csv(tmp_path / "k.csv")
    X = db.load_recording(str(tsv), endpoint="hand_right", origin="right_shoulder").X
    assert header == ["sample", "time_s", "hand_right_x", "hand_right_y", "hand_right_z"]
    assert meta["n_targets"] == len(rows) == db.budget(len(X), 0.9) and meta["n_samples"] == len(X)
    assert np.allclose(rows[:, 2:], X[rows[:, 0].astype(int)], rtol=0, atol=1e-9)


def test_blend_without_bpy_is_one_line_saying_how_to_get_it(recording, tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "bpy", None)  # bpy cannot be imported
    code, out, err = run_main(capsys, "targets", recording, *ARGS, "--rate", "0.9", "--out", tmp_path / "k.blend")
    assert code == 2 and out == "" and len(err) == 1, err
    assert 'needs bpy' in err[0] and 'pip install "dppla-bench[peers]"' in err[0] and "make" in err[0]
    assert not (tmp_path / "k.blend").exists()


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
def test_targets_to_blend_is_the_reconstruction_in_blender(recording, tmp_path, curve):
    """--out keys.blend: reopened in a fresh Blender, each F-curve at every sample is reconstruct's."""
    from dppla_bench.keys.blend import bpy_available

    if not bpy_available():
        pytest.skip("bpy (Blender as a Python module: pip install \"dppla-bench[peers]\" or make) cannot be imported")
    out = tmp_path / "k.blend"
    r = cli("targets", recording, *ARGS, "--rate", "0.9", "--curve", curve, "--out", out)
    assert r.returncode == 0, r.stderr
    X = db.load_recording(str(recording), endpoint="centusrs", origin="ac").X
    frames = tmp_path / "frames.npy"
    np.save(frames, np.arange(len(X), dtype=float))
    worker = Path(__file__).resolve().parent / "blender_blend_worker.py"
    proc = subprocess.run([sys.executable, str(worker), str(tmp_path / "s.npz"), str(frames), str(out)],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    with np.load(tmp_path / "s.npz") as z:
        names, curves, meta = list(z["names_0"]), z["curves_0"], json.loads(str(z["meta_0"]))
    t = np.array(meta["key_samples"])
    assert names == ["centusrs"] and meta["curve"] == curve and len(t) == db.budget(len(X), 0.9)
    Y = db.reconstruct(X, t, curve)
    err = float(np.abs(curves[0] - Y).max())
    print(f"dppla-bench targets --curve {curve} --out k.blend: {err:.3g} m")
    assert err < 1e-6


# ---- #27: --curve and --error-norm; the old --kind and --max-error-kind still work ----------

def test_the_old_flags_still_work_and_say_the_new_ones(tmp_path, capsys):
    X = db.make_gesture("reach", n_samples=300, seed=2).X
    np.save(tmp_path / "a.npy", X)
    a = tmp_path / "a.npy"
    code, new, err = run_main(capsys, "targets", a, "--max-error", "0.003", "--curve", "bezier", "--error-norm", "max")
    assert code == 0 and err == []
    code, old, err = run_main(capsys, "targets", a, "--max-error", "0.003", "--kind", "bezier",
                              "--max-error-kind", "max")
    assert code == 0 and old == new
    assert err == ["dppla-bench: --kind is deprecated; use --curve",
                   "dppla-bench: --max-error-kind is deprecated; use --error-norm"]
    assert "# curve: \"bezier\"" in new and "# error_norm: \"max\"" in new
    code, _, err = run_main(capsys, "reconstruct", a, "--rate", "0.9", "--kind", "hermite", "--curve", "hermite")
    assert code == 2 and err == ["dppla-bench: error: give --curve only (--kind is its old name); got both"]


def test_the_help_shows_the_new_flags_only(capsys):
    from dppla_bench.cli import main

    with pytest.raises(SystemExit):
        main(["targets", "--help"])
    text = capsys.readouterr().out
    assert "--curve C" in text and "--error-norm N" in text
    assert "--kind" not in text and "--max-error-kind" not in text
