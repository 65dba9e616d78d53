"""Keys that tools open: glTF 2.0 animations (LINEAR / CUBICSPLINE) and C3D markers.

The trajectory is a synthetic three-joint gesture (d = 9) of 2 s at 120 Hz whose points
stay within 0.6 m of the origin: glTF accessors and Blender's F-curves are float32,
so positions keep ~6e-8 m there and key times ``t / fs`` ~1e-7 s (see the module's
docstring), well inside the issue's 1e-6 m. The files are checked by pygltflib (read
back, its validator) and by the specification's rules written out here; the Khronos
glTF-Validator is not run. The ``.blend`` files (:mod:`dppla_bench.keys.blend`) and the
glTF files imported by ``python -m dppla_bench.keys.blender_import`` are reopened in a
fresh Blender and every F-curve evaluated at every sample's frame
(tests/blender_blend_worker.py).
"""

import base64
import json
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import dppla_bench as db
from dppla_bench.keys import export
from dppla_bench.keys.reconstruct import Keys, make_keys, reconstruct

HERE = Path(__file__).resolve().parent
FS = 120.0
TOL_M = 1e-6  # the bound
CURVES = ("linear", "hermite", "bezier")
NAMES = ["shoulder", "elbow", "wrist"]
# irregular keys, with segments of 1 and 2 samples (the edge cases of the handle fit)
TARGETS = np.array([0, 1, 3, 20, 41, 60, 95, 130, 131, 170, 200, 240])


@pytest.fixture(scope="module")
def X():
    g = db.make_gesture("joints", n_samples=241, seed=1, fs=FS)
    assert g.X.shape == (241, 9) and np.abs(g.X).max() < 0.6
    return g.X


@pytest.fixture(scope="module")
def files(X, tmp_path_factory):
    """One .gltf and one .glb per curve, and a sampled .glb."""
    d = tmp_path_factory.mktemp("gltf")
    out = {}
    for curve in CURVES:
        keys = make_keys(X, TARGETS, curve, fs=FS)
        out[curve] = {ext: export.write_gltf(d / f"{curve}{ext}", keys, NAMES) for ext in (".gltf", ".glb")}
        out[curve]["sampled"] = export.write_gltf(d / f"{curve}_sampled.glb", keys, NAMES, sampled=True)
    return out


def expected(X, curve):
    """``reconstruct`` per point: (p, n, 3)."""
    Y = reconstruct(X, TARGETS, curve, fs=FS)
    return Y.reshape(len(Y), -1, 3).transpose(1, 0, 2)


# ---- an independent reader (pygltflib) and the specification's formulas ----------------

def load_pygltflib(path):
    """The pygltflib document and, per channel: (node name, interpolation, times, output rows)."""
    import pygltflib

    g = pygltflib.GLTF2().load(str(path))
    blob = g.binary_blob() if str(path).endswith(".glb") else g.get_data_from_buffer_uri(g.buffers[0].uri)
    width = {"SCALAR": 1, "VEC3": 3}

    def data(i):
        acc = g.accessors[i]
        view = g.bufferViews[acc.bufferView]
        assert acc.componentType == pygltflib.FLOAT
        start = (view.byteOffset or 0) + (acc.byteOffset or 0)
        A = np.frombuffer(blob, dtype="<f4", count=acc.count * width[acc.type], offset=start)
        return A.reshape(acc.count, width[acc.type]).astype(np.float64)

    anim = g.animations[0]
    out = []
    for ch in anim.channels:
        s = anim.samplers[ch.sampler]
        out.append((g.nodes[ch.target.node].name, s.interpolation, data(s.input)[:, 0], data(s.output)))
    return g, out, blob


def spec_sample(interpolation, times, out, tc):
    """glTF 2.0 Appendix C at times ``tc`` (clamped outside the keys; keys as-is)."""
    tc = np.asarray(tc, dtype=np.float64)
    if interpolation == "CUBICSPLINE":
        a, v, b = out[0::3], out[1::3], out[2::3]
    else:
        v = out
    k = np.clip(np.searchsorted(times, tc, side="right") - 1, 0, len(times) - 2)
    td = times[k + 1] - times[k]
    t = np.clip((tc - times[k]) / td, 0.0, 1.0)[:, None]
    if interpolation == "LINEAR":
        res = (1 - t) * v[k] + t * v[k + 1]
    elif interpolation == "CUBICSPLINE":
        tdc = td[:, None]
        res = ((2 * t**3 - 3 * t**2 + 1) * v[k] + tdc * (t**3 - 2 * t**2 + t) * b[k]
               + (-2 * t**3 + 3 * t**2) * v[k + 1] + tdc * (t**3 - t**2) * a[k + 1])
    else:
        raise AssertionError(interpolation)
    exact = np.searchsorted(times, tc)
    hit = (exact < len(times)) & (times[np.minimum(exact, len(times) - 1)] == tc)
    res[hit] = v[exact[hit]]  # a requested time that is a key: its value as-is
    return res


# ---- the file itself: pygltflib's validator and the specification's rules ---------------

COMPONENTS = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
TYPES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
PATHS = {"translation": "VEC3", "rotation": "VEC4", "scale": "VEC3", "weights": "SCALAR"}


def _doc_and_blob(path):
    raw = Path(path).read_bytes()
    if raw[:4] == b"glTF":
        n = int.from_bytes(raw[12:16], "little")
        return json.loads(raw[20:20 + n]), raw[20 + n + 8:]
    doc = json.loads(raw)
    return doc, base64.b64decode(doc["buffers"][0]["uri"].split(";base64,", 1)[1])


def spec_problems(doc, blob):
    """The glTF 2.0 rules the files must follow (the schema's required fields and
    enumerations for the parts used, and the rules a schema cannot state)."""
    bad = []
    if doc.get("asset", {}).get("version") != "2.0":
        bad.append("asset.version must be '2.0'")
    nodes, accessors, views = doc.get("nodes", []), doc.get("accessors", []), doc.get("bufferViews", [])
    buffers = doc.get("buffers", [])
    if not (0 <= doc.get("scene", 0) < len(doc.get("scenes", []))):
        bad.append("scene must index scenes")
    for s in doc.get("scenes", []):
        if any(not 0 <= i < len(nodes) for i in s.get("nodes", [])) or len(set(s["nodes"])) != len(s["nodes"]):
            bad.append("scene.nodes must be unique node indices")
    for i, nd in enumerate(nodes):
        if "translation" in nd and len(nd["translation"]) != 3:
            bad.append(f"node {i}: translation must have 3 numbers")
    for i, b in enumerate(buffers):
        if b.get("byteLength", 0) < 1 or b["byteLength"] > len(blob):
            bad.append(f"buffer {i}: byteLength must be >= 1 and within the data")
    for i, v in enumerate(views):
        if not (0 <= v.get("buffer", -1) < len(buffers)) or v.get("byteLength", 0) < 1:
            bad.append(f"bufferView {i}: buffer index and byteLength >= 1 required")
        elif v.get("byteOffset", 0) + v["byteLength"] > buffers[v["buffer"]]["byteLength"]:
            bad.append(f"bufferView {i}: outside its buffer")
    for i, a in enumerate(accessors):
        if a.get("componentType") not in COMPONENTS or a.get("type") not in TYPES or a.get("count", 0) < 1:
            bad.append(f"accessor {i}: componentType, type and count >= 1 required")
            continue
        size = COMPONENTS[a["componentType"]] * TYPES[a["type"]]
        v = views[a["bufferView"]] if 0 <= a.get("bufferView", -1) < len(views) else None
        if v is None or a.get("byteOffset", 0) + size * a["count"] > v["byteLength"]:
            bad.append(f"accessor {i}: bufferView missing or too short")
        for key in ("min", "max"):
            if key in a and len(a[key]) != TYPES[a["type"]]:
                bad.append(f"accessor {i}: {key} must have one value per component")
    for ai, anim in enumerate(doc.get("animations", [])):
        samplers, channels = anim.get("samplers", []), anim.get("channels", [])
        if not samplers or not channels:
            bad.append(f"animation {ai}: samplers and channels required")
        targets = [(c.get("target", {}).get("node"), c.get("target", {}).get("path")) for c in channels]
        if len(set(targets)) != len(targets):
            bad.append(f"animation {ai}: two channels target one node and path")
        for ci, c in enumerate(channels):
            node, path = targets[ci]
            if not (0 <= c.get("sampler", -1) < len(samplers)) or path not in PATHS or not 0 <= node < len(nodes):
                bad.append(f"animation {ai} channel {ci}: sampler, node or path invalid")
                continue
            s = samplers[c["sampler"]]
            if s.get("interpolation", "LINEAR") not in ("LINEAR", "STEP", "CUBICSPLINE"):
                bad.append(f"animation {ai} sampler {c['sampler']}: unknown interpolation")
            inp, out = accessors[s["input"]], accessors[s["output"]]
            if inp["type"] != "SCALAR" or inp["componentType"] != 5126 or "min" not in inp or "max" not in inp:
                bad.append(f"animation {ai}: input accessor must be float SCALAR with min and max")
                continue
            start = views[inp["bufferView"]].get("byteOffset", 0) + inp.get("byteOffset", 0)
            times = np.frombuffer(blob, dtype="<f4", count=inp["count"], offset=start)
            if np.any(np.diff(times) <= 0) or times[0] < 0:
                bad.append(f"animation {ai}: input times must be >= 0 and strictly increasing")
            if [float(times.min())] != inp["min"] or [float(times.max())] != inp["max"]:
                bad.append(f"animation {ai}: input min/max must be the times' own")
            per_key = 3 if s.get("interpolation") == "CUBICSPLINE" else 1
            if out["count"] != per_key * inp["count"] or out["type"] != PATHS[path] or out["componentType"] != 5126:
                bad.append(f"animation {ai} channel {ci}: output must be {per_key} float {PATHS[path]} per key")
    return bad


@pytest.mark.parametrize("curve", CURVES)
@pytest.mark.parametrize("ext", [".gltf", ".glb", "sampled"])
def test_gltf_passes_pygltflib_and_the_specification_rules(files, curve, ext):
    from pygltflib import validator

    g, _, _ = load_pygltflib(files[curve][ext])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "provisional function"
        assert validator.validate(g, warning=True) == []
    doc, blob = _doc_and_blob(files[curve][ext])
    assert spec_problems(doc, blob) == []
    # and the checks have teeth: a broken document fails them
    doc["asset"]["version"] = "1.0"
    doc["accessors"][1]["min"] = [0.0]
    doc["animations"][0]["channels"][1]["target"] = doc["animations"][0]["channels"][0]["target"]
    doc["animations"][0]["samplers"][0]["interpolation"] = "BEZIER"
    found = spec_problems(doc, blob)
    for what in ("asset.version", "accessor 1: min", "animation 0: two channels", "animation 0 sampler 0: unknown"):
        assert any(m.startswith(what) for m in found), (what, found)


@pytest.mark.parametrize("curve", CURVES)
def test_gltf_nodes_channels_and_tangents(files, curve):
    g, channels, _ = load_pygltflib(files[curve][".gltf"])
    assert g.asset.version == "2.0" and g.scene == 0
    assert [g.nodes[i].name for i in g.scenes[0].nodes] == NAMES
    assert all(n.mesh is None for n in g.nodes)  # empties
    for _, ipo, times, out in channels:
        assert ipo == ("LINEAR" if curve == "linear" else "CUBICSPLINE")
        np.testing.assert_array_equal(times, (TARGETS / FS).astype(np.float32))
        if ipo == "CUBICSPLINE":  # first in-tangent and last out-tangent SHOULD be zero
            assert not out[0].any() and not out[-1].any()
    buf = g.buffers[0]
    assert buf.uri.startswith("data:application/octet-stream;base64,")
    assert buf.byteLength == sum(v.byteLength for v in g.bufferViews)


# ---- round trip: the file's curves are the reconstruction ---------------------------------

@pytest.mark.parametrize("curve", CURVES)
@pytest.mark.parametrize("ext", [".gltf", ".glb"])
def test_gltf_round_trip_is_the_reconstruction(files, X, curve, ext):
    _, channels, _ = load_pygltflib(files[curve][ext])
    Y = expected(X, curve)
    tc = np.arange(len(X)) / FS  # every sample's time, as a player asks for it
    for j, (name, ipo, times, out) in enumerate(channels):
        assert name == NAMES[j]
        err = np.abs(spec_sample(ipo, times, out, tc) - Y[j]).max()
        assert err < TOL_M, (curve, name, err)
    # the module's own reader sees the same
    for tr, (name, ipo, times, out) in zip(export.read_gltf_tracks(files[curve][ext]), channels):
        assert (tr.name, tr.interpolation) == (name, ipo)
        np.testing.assert_array_equal(tr.times, times)
        np.testing.assert_array_equal(tr.values, out[1::3] if ipo == "CUBICSPLINE" else out)


@pytest.mark.parametrize("curve", CURVES)
def test_sampled_gltf_is_the_reconstruction_at_every_sample(files, X, curve):
    _, channels, _ = load_pygltflib(files[curve]["sampled"])
    Y = expected(X, curve)
    for j, (name, ipo, times, out) in enumerate(channels):
        assert ipo == "LINEAR" and len(times) == len(X)
        assert np.abs(spec_sample(ipo, times, out, np.arange(len(X)) / FS) - Y[j]).max() < TOL_M


def test_hermite_tangents_are_the_keys_derivatives_and_bezier_tangents_differ(X):
    keys = make_keys(X, TARGETS, "hermite", fs=FS)
    for j, tr in enumerate(export.gltf_tracks(keys, NAMES)):  # b_k = V_k, a_k = V_k
        V = keys.tangents[:, 3 * j:3 * j + 3]
        np.testing.assert_allclose(tr.out_tangents[:-1], V[:-1], rtol=1e-4, atol=1e-9)
        np.testing.assert_allclose(tr.in_tangents[1:], V[1:], rtol=1e-4, atol=1e-9)
    b = export.gltf_tracks(make_keys(X, TARGETS, "bezier", fs=FS), NAMES)
    inner = slice(1, -1)  # C0 only: a key's in- and out-tangents differ
    assert max(np.abs(tr.in_tangents[inner] - tr.out_tangents[inner]).max() for tr in b) > 1e-3


def test_units_are_converted_to_metres(X, tmp_path):
    keys_mm = make_keys(X * 1000.0, TARGETS, "bezier", fs=FS)
    path = export.write_gltf(tmp_path / "mm.glb", keys_mm, units_m=0.001)
    Y = expected(X, "bezier")
    for j, tr in enumerate(export.read_gltf_tracks(path)):
        out = np.stack([tr.in_tangents, tr.values, tr.out_tangents], axis=1).reshape(-1, 3)
        assert tr.name == f"point_{j}"
        got = spec_sample(tr.interpolation, tr.times, out, np.arange(len(X)) / FS)
        assert np.abs(got - Y[j]).max() < TOL_M


# ---- Blender -------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def blender(files, X, tmp_path_factory):
    """Every file imported into headless Blender (one process), sampled at every frame."""
    out = tmp_path_factory.mktemp("blender") / "sampled.npz"
    order = [(k, e) for k in CURVES for e in (".gltf", ".glb", "sampled")]
    paths = [str(files[k][e]) for k, e in order]
    cmd = [sys.executable, str(HERE / "blender_gltf_worker.py"), str(out), str(FS), str(len(X)), *paths]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if proc.returncode == 3:
        pytest.skip(f"bpy (Blender as a Python module, the 'peers' extra) cannot be imported: {proc.stderr.strip()}")
    assert proc.returncode == 0, proc.stderr[-2000:]
    with np.load(out) as z:
        return {ke: {w: z[f"{w}_{i}"] for w in ("raw", "fixed", "world", "info", "n_fixed")}
                for i, ke in enumerate(order)} | {"version": str(z["version"])}


@pytest.mark.parametrize("curve", CURVES)
@pytest.mark.parametrize("ext", [".gltf", ".glb", "sampled"])
def test_blender_import_is_the_reconstruction(blender, X, curve, ext):
    got = blender[curve, ext]
    Y = expected(X, curve)
    assert all(" EMPTY " in s for s in got["info"]), got["info"]  # nodes come in as empties
    raw = float(np.abs(got["raw"] - Y).max())
    fixed = float(np.abs(got["fixed"] - Y).max())
    world = float(np.abs(got["world"] - Y).max())
    print(f"Blender {blender['version']} {curve} {ext}: importer alone {raw:.3g} m, "
          f"with apply_gltf_tangents_in_blender {fixed:.3g} m (scene {world:.3g} m)")
    assert fixed < TOL_M and world < TOL_M
    if curve == "linear" or ext == "sampled":
        assert raw < TOL_M and int(got["n_fixed"]) == 0  # LINEAR samplers come in exact
    else:
        assert int(got["n_fixed"]) == 3 * len(NAMES)
        assert raw > 10 * TOL_M  # the importer alone drops the tangents (what the fix-up is for)


# ---- .blend: Blender's own F-curves (write_blend) and the glTF route (blender_import) --------

RATE_29 = 29.97  # a non-integer rate: fps 30, fps_base 30 / 29.97


def bezier_2d(curve, frames):
    """An independent evaluation of Blender's F-curve model: the segment's 2-D cubic Bezier
    (frame, value) solved for the Bezier parameter at each frame (bisection)."""
    f, y = curve.co[:, 0], curve.co[:, 1]
    k = np.clip(np.searchsorted(f, frames, side="right") - 1, 0, len(f) - 2)
    P = [np.c_[f[k], y[k]], curve.handle_right[k], curve.handle_left[k + 1], np.c_[f[k + 1], y[k + 1]]]
    lo, hi = np.zeros(len(frames)), np.ones(len(frames))
    for _ in range(60):
        u = (lo + hi) / 2
        x = sum(w * p[:, 0] for w, p in zip(((1 - u) ** 3, 3 * (1 - u) ** 2 * u, 3 * (1 - u) * u**2, u**3), P))
        lo, hi = np.where(x < frames, u, lo), np.where(x < frames, hi, u)
    u = (lo + hi) / 2
    if curve.interpolation == "LINEAR":
        s = (frames - f[k]) / (f[k + 1] - f[k])
        return (1 - s) * y[k] + s * y[k + 1]
    return sum(w * p[:, 1] for w, p in zip(((1 - u) ** 3, 3 * (1 - u) ** 2 * u, 3 * (1 - u) * u**2, u**3), P))


@pytest.mark.parametrize("curve", CURVES)
def test_blend_curves_are_the_reconstruction_and_carry_dpplas_handles(X, curve):
    """Without Blender: the F-curves' keys and handles, evaluated as Blender's 2-D Beziers."""
    from dppla_bench.keys.blend import blend_curves

    keys = make_keys(X, TARGETS, curve, fs=FS)
    curves = blend_curves(keys, NAMES)
    assert [(c.name, c.index) for c in curves] == [(nm, i) for nm in NAMES for i in range(3)]
    Y, frames = expected(X, curve), np.arange(len(X), dtype=float)
    L = np.diff(TARGETS)
    for c in curves:
        j = NAMES.index(c.name)
        assert c.interpolation == ("LINEAR" if curve == "linear" else "BEZIER")
        assert np.array_equal(c.co[:, 0], TARGETS) and np.array_equal(c.co[:, 1], keys.values[:, 3 * j + c.index])
        assert np.allclose(c.handle_right[:-1, 0] - TARGETS[:-1], L / 3) and np.allclose(
            TARGETS[1:] - c.handle_left[1:, 0], L / 3)  # time linear in the Bezier parameter
        if curve == "bezier":  # the handles DPPLA chose, as they are
            assert np.array_equal(c.handle_right[:-1, 1], keys.handles[:, 0, 3 * j + c.index])
            assert np.array_equal(c.handle_left[1:, 1], keys.handles[:, 1, 3 * j + c.index])
        if curve == "hermite":  # the one-third rule
            v = keys.tangents[:, 3 * j + c.index]
            assert np.allclose(c.handle_right[:-1, 1], c.co[:-1, 1] + L * v[:-1] / (3 * FS), rtol=0, atol=1e-15)
            assert np.allclose(c.handle_left[1:, 1], c.co[1:, 1] - L * v[1:] / (3 * FS), rtol=0, atol=1e-15)
        assert np.abs(bezier_2d(c, frames) - Y[j, :, c.index]).max() < 1e-12


@pytest.fixture(scope="module")
def blends(X, files, tmp_path_factory):
    """.blend files of every curve (write_blend at 120 Hz, Hermite and Bezier at 29.97 Hz too) and
    the glTF files through ``python -m dppla_bench.keys.blender_import``, reopened in a fresh
    Blender (one process) and evaluated at every sample's frame."""
    from dppla_bench.keys.blend import bpy_available, write_blend

    if not bpy_available():
        pytest.skip("bpy (Blender as a Python module, the 'peers' extra: pip install \"dppla-bench[peers]\" "
                    "or make) cannot be imported")
    d = tmp_path_factory.mktemp("blend")
    made = {}
    for curve in CURVES:
        made[curve, FS] = write_blend(d / f"{curve}.blend", make_keys(X, TARGETS, curve, fs=FS), NAMES)
    for curve in ("bezier", "hermite"):
        made[curve, RATE_29] = write_blend(d / f"{curve}_29.blend", make_keys(X, TARGETS, curve, fs=RATE_29), NAMES)
    imports = {}
    for curve, ext in [(k, ".glb") for k in CURVES] + [("bezier", ".gltf")]:
        out = d / f"{curve}_from{ext}.blend"
        proc = subprocess.run([sys.executable, "-m", "dppla_bench.keys.blender_import", str(files[curve][ext]),
                               str(out)], capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr[-2000:]
        imports[curve, ext] = (out, proc.stdout.strip().splitlines()[-1])
    order = list(made) + list(imports)
    paths = [str(made[o]) for o in made] + [str(imports[o][0]) for o in imports]
    frames = d / "frames.npy"
    np.save(frames, np.arange(len(X), dtype=float))
    out = d / "sampled.npz"
    proc = subprocess.run([sys.executable, str(HERE / "blender_blend_worker.py"), str(out), str(frames), *paths],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    with np.load(out) as z:
        res = {o: {k[:-len(f"_{i}")]: z[k] for k in z.files if k.endswith(f"_{i}")} for i, o in enumerate(order)}
        version = str(z["version"])
    for o in imports:
        res[o]["said"] = imports[o][1]
    return res | {"version": version}


def by_name(got):
    """The sampled curves in NAMES order: (p, n, 3)."""
    names = list(got["names"])
    return got["curves"][[names.index(nm) for nm in NAMES]], got["world"][[names.index(nm) for nm in NAMES]]


@pytest.mark.parametrize("curve", CURVES)
def test_blend_reopened_in_blender_is_the_reconstruction(blends, X, curve):
    got = blends[curve, FS]
    curves, world = by_name(got)
    Y = expected(X, curve)
    err, err_world = float(np.abs(curves - Y).max()), float(np.abs(world - Y).max())
    print(f"Blender {blends['version']} .blend {curve}: F-curves {err:.3g} m, scene {err_world:.3g} m")
    assert err < TOL_M and err_world < TOL_M
    assert sorted(got["names"]) == sorted(NAMES)
    assert list(got["types"]) == [f"{'LINEAR' if curve == 'linear' else 'BEZIER'} FREE FREE"]
    assert int(got["fps"]) == 120 and float(got["fps_base"]) == 1.0 and float(got["scale_length"]) == 1.0
    assert list(got["frame_range"]) == [TARGETS[0], TARGETS[-1]]
    meta = json.loads(str(got["meta"]))
    assert meta["curve"] == curve and meta["key_samples"] == TARGETS.tolist() and meta["units"] == "m"
    # the stored keyframes and handles are blend_curves' to float32
    from dppla_bench.keys.blend import blend_curves

    want = {(c.name, c.index): np.c_[c.co, c.handle_left, c.handle_right]
            for c in blend_curves(make_keys(X, TARGETS, curve, fs=FS), NAMES)}
    stored = got["keyframes"].reshape(len(NAMES), 3, len(TARGETS), 6)
    for j, nm in enumerate(sorted(NAMES)):
        for i in range(3):
            assert np.array_equal(stored[j, i], want[nm, i].astype(np.float32).astype(np.float64))


@pytest.mark.parametrize("curve", ["bezier", "hermite"])
def test_blend_at_a_non_integer_rate(blends, X, curve):
    """29.97 Hz: fps 30 and fps_base 30 / 29.97 (Blender's rate fps / fps_base); frame = sample."""
    got = blends[curve, RATE_29]
    Y = reconstruct(X, TARGETS, curve, fs=RATE_29)
    Y = Y.reshape(len(Y), -1, 3).transpose(1, 0, 2)
    curves, _ = by_name(got)
    err = float(np.abs(curves - Y).max())
    print(f"Blender {blends['version']} .blend {curve} at {RATE_29} Hz: {err:.3g} m")
    assert err < TOL_M
    assert int(got["fps"]) == 30 and abs(30 / float(got["fps_base"]) - RATE_29) < 1e-5


@pytest.mark.parametrize("curve, ext", [(k, ".glb") for k in CURVES] + [("bezier", ".gltf")])
def test_gltf_through_blender_import_is_the_reconstruction(blends, X, curve, ext):
    """``python -m dppla_bench.keys.blender_import keys.gltf keys.blend``: the tangents applied."""
    got = blends[curve, ext]
    curves, _ = by_name(got)
    err = float(np.abs(curves @ export.GLTF_TO_BLENDER - expected(X, curve)).max())  # Z-up back to Y-up
    print(f"Blender {blends['version']} glTF {curve} {ext} via blender_import: {err:.3g} m ({got['said']})")
    assert err < TOL_M
    n = 0 if curve == "linear" else 3 * len(NAMES)
    assert got["said"].endswith(f"{len(NAMES)} objects, {n} F-curves given the file's CUBICSPLINE tangents")


def test_blend_and_blender_import_without_bpy_say_how_to_get_it(X, tmp_path, monkeypatch, capsys):
    from dppla_bench.keys import blend, blender_import

    monkeypatch.setattr(blend, "bpy_available", lambda python=None: False)
    with pytest.raises(blend.BlenderUnavailable, match=r'needs bpy.*pip install "dppla-bench\[peers\]".*or make'):
        blend.write_blend(tmp_path / "k.blend", make_keys(X, TARGETS, "bezier", fs=FS), NAMES)
    assert not (tmp_path / "k.blend").exists()
    gl = export.write_gltf(tmp_path / "k.glb", make_keys(X, TARGETS, "bezier", fs=FS), NAMES)
    monkeypatch.setitem(sys.modules, "bpy", None)  # import bpy fails
    assert blender_import.main([gl, str(tmp_path / "k.blend")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'pip install "dppla-bench[peers]"' in err[0], err


def test_write_blend_bad_input_names_the_argument(X, tmp_path):
    from dppla_bench.keys.blend import write_blend

    keys = make_keys(X, TARGETS, "hermite", fs=FS)
    for call, message in [
        (lambda: write_blend(tmp_path / "k.gltf", keys, NAMES), r"path must end in .blend"),
        (lambda: write_blend(tmp_path / "k.blend", keys, ["a", "b"]), r"names .*3 points .*got 2"),
        (lambda: write_blend(tmp_path / "k.blend", keys, ["a" * 64, "b", "c"]), r"at most 63 bytes"),
        (lambda: write_blend(tmp_path / "k.blend", keys, NAMES, fs=100.0), r"fs must equal keys.fs"),
        (lambda: write_blend(tmp_path / "k.blend", Keys("hermite", keys.times, keys.values, None, None, FS)),
         r"keys.tangents must have shape"),
    ]:
        with pytest.raises(db.InputError, match=message):
            call()
    assert not (tmp_path / "k.blend").exists()


# ---- C3D -----------------------------------------------------------------------------------

@pytest.mark.parametrize("units", ["m", "mm"])
def test_c3d_round_trip(X, tmp_path, units):
    import ezc3d

    Y = reconstruct(X, TARGETS, "hermite", fs=FS)
    path = export.write_c3d(str(tmp_path / "recon.c3d"), Y, NAMES, fs=FS, units=units)
    c = ezc3d.c3d(path)
    pt = c["parameters"]["POINT"]
    assert [s.strip() for s in pt["LABELS"]["value"]] == NAMES
    assert float(pt["RATE"]["value"][0]) == FS and pt["UNITS"]["value"] == [units]
    data = c["data"]["points"]
    assert data.shape == (4, len(NAMES), len(Y))
    back = data[:3].transpose(2, 1, 0).reshape(len(Y), -1) * export.C3D_UNITS[units]
    f32 = np.abs(Y).max() * 2.0**-23  # float32 storage
    assert np.abs(back - Y).max() <= f32
    m = db.read_markers(path)
    assert m.fs == FS and list(m.positions) == NAMES
    for j, nm in enumerate(NAMES):
        assert np.abs(m.positions[nm] - Y[:, 3 * j:3 * j + 3]).max() <= f32


def test_c3d_default_names(X, tmp_path):
    path = export.write_c3d(str(tmp_path / "x.c3d"), X[:, :6], fs=100)
    m = db.read_markers(path)
    assert list(m.positions) == ["point_0", "point_1"] and m.fs == 100.0


def test_c3d_writes_every_frame_and_states_its_frame_of_reference(X, tmp_path):
    import ezc3d

    path = export.write_c3d(str(tmp_path / "lab.c3d"), X[:97], NAMES, fs=FS, units="mm",
                            frame="lab (the recording's laboratory frame)", first_frame=40)
    c = ezc3d.c3d(path)
    assert c["data"]["points"].shape == (4, 3, 97) and db.read_markers(path).n_frames == 97
    assert c["header"]["points"]["first_frame"] == 40 and c["header"]["points"]["last_frame"] == 136
    assert c["parameters"]["DPPLA_BENCH"]["FRAME"]["value"] == ["lab (the recording's laboratory frame)"]
    assert c["parameters"]["POINT"]["DESCRIPTIONS"]["value"] == ["lab (the recording's laboratory frame)"] * 3
    plain = ezc3d.c3d(export.write_c3d(str(tmp_path / "plain.c3d"), X, NAMES, fs=FS))
    assert "DPPLA_BENCH" not in plain["parameters"] and plain["data"]["points"].shape[2] == len(X)


# ---- tables (CSV, JSON) ---------------------------------------------------------------------

def _strict(text):
    def refuse(const):
        raise ValueError(f"not JSON: {const}")
    return json.loads(text, parse_constant=refuse)


def test_column_names_per_point_and_axis():
    assert export.column_names(["LWRI", "RWRI"], 6) == ["LWRI_x", "LWRI_y", "LWRI_z", "RWRI_x", "RWRI_y", "RWRI_z"]
    assert export.column_names(None, 4) == ["x0", "x1", "x2", "x3"]
    with pytest.raises(db.InputError, match="one name per point"):
        export.column_names(["a"], 6)
    with pytest.raises(db.InputError, match="d = 3 p"):
        export.column_names(["a"], 4)


def test_json_table_is_strict_with_null_for_missing_values(tmp_path):
    rows = np.array([[0, 0.0, 1.5, np.nan], [7, 0.5, np.inf, -np.inf]])
    meta = {"sse": np.float64(0.25), "gap": float("nan"), "n": np.int64(3), "keys": np.array([0, 7])}
    export.write_table(tmp_path / "t.json", rows, ["sample", "time_s", "a_x", "a_y"], meta)
    doc = _strict((tmp_path / "t.json").read_text())  # NaN / Infinity would raise
    assert doc["columns"] == ["sample", "time_s", "a_x", "a_y"]
    assert doc["rows"] == [[0.0, 0.0, 1.5, None], [7.0, 0.5, None, None]]
    assert doc["sse"] == 0.25 and doc["gap"] is None and doc["n"] == 3 and doc["keys"] == [0, 7]


def test_csv_table_header_meta_and_values(tmp_path):
    rows = np.array([[0, 0.0, 1.25, np.nan], [7, 7 / 120, -2.0, 3.0]])
    export.write_table(tmp_path / "t.csv", rows, ["sample", "time_s", "a_x", "a_y"], {"gap": float("nan")})
    lines = (tmp_path / "t.csv").read_text().splitlines()
    assert lines[0] == "# gap: null" and lines[1] == "sample,time_s,a_x,a_y"
    assert lines[2] == "0,0,1.25,nan" and lines[3].startswith("7,0.05833333333,-2,3")
    back = np.genfromtxt(tmp_path / "t.csv", delimiter=",", skip_header=2)
    assert np.allclose(back, rows, equal_nan=True, rtol=1e-9)
    with pytest.raises(db.InputError, match="rows must have shape"):
        export.write_table(tmp_path / "u.csv", rows, ["sample", "a"])
    with pytest.raises(db.InputError, match="path must end in .csv or .json"):
        export.write_table(tmp_path / "u.txt", rows, ["sample", "time_s", "a_x", "a_y"])
    assert not (tmp_path / "u.csv").exists() and not (tmp_path / "u.txt").exists()


# ---- bad input -------------------------------------------------------------------------------

def test_bad_input_names_the_argument(X, tmp_path):
    keys = make_keys(X, TARGETS, "bezier", fs=FS)
    gl = tmp_path / "k.gltf"
    cases = [
        (lambda: export.write_gltf(gl, keys, ["a", "b"]), r"names .*3 points .*got 2"),
        (lambda: export.write_gltf(gl, keys, ["a", "a", "b"]), r"names must be unique"),
        (lambda: export.write_c3d(str(tmp_path / "a.c3d"), X, ["a"], fs=FS), r"names .*3 points .*got 1"),
        (lambda: export.write_gltf(gl, Keys("spline", keys.times, keys.values, None, None, FS)),
         r"keys.curve must be one of linear, bezier, hermite; got 'spline'"),
        (lambda: export.write_gltf(gl, Keys("linear", keys.times, np.where(keys.values > 0.1, np.nan,
                                                                           keys.values), None, None, FS)),
         r"keys.values has \d+ non-finite"),
        (lambda: export.write_gltf(gl, Keys("hermite", keys.times, keys.values, None,
                                            np.full_like(keys.values, np.inf), FS)), r"keys.tangents has"),
        (lambda: export.write_gltf(gl, Keys("bezier", keys.times, keys.values, None, None, FS)),
         r"keys.handles must have shape"),
        (lambda: export.write_gltf(gl, Keys("linear", keys.times, keys.values[:, :4], None, None, FS)),
         r"keys.values must have d = 3 p"),
        (lambda: export.write_gltf(gl, keys, fs=100.0), r"fs must equal keys.fs"),
        (lambda: export.write_gltf(gl, keys, units_m=0), r"units_m must be"),
        (lambda: export.write_gltf(tmp_path / "k.fbx", keys), r"path must end in .gltf or .glb"),
        (lambda: export.write_gltf(gl, X), r"keys must be a dppla_bench.keys.reconstruct.Keys"),
        (lambda: export.write_c3d(str(tmp_path / "a.c3d"), np.where(X > 0.3, np.inf, X), fs=FS),
         r"X has \d+ non-finite values"),
        (lambda: export.write_c3d(str(tmp_path / "a.c3d"), X[:, :4], fs=FS), r"X must be 2-D \(n_samples, 3 p\)"),
        (lambda: export.write_c3d(str(tmp_path / "a.c3d"), X, fs=-1), r"fs must be a positive"),
        (lambda: export.write_c3d(str(tmp_path / "a.c3d"), X, fs=FS, units="in"), r"units must be one of m, cm, mm"),
        (lambda: export.write_c3d(str(tmp_path / "a.trc"), X, fs=FS), r"path must end in .c3d"),
        (lambda: export.write_c3d(str(tmp_path / "a.c3d"), X, fs=FS, frame=""), r"frame must be a non-empty"),
        (lambda: export.write_c3d(str(tmp_path / "a.c3d"), X, fs=FS, first_frame=-1), r"first_frame must be"),
    ]
    for call, message in cases:
        with pytest.raises(db.InputError, match=message):
            call()
    assert not gl.exists()  # nothing written on bad input
