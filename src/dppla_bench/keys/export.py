"""Keys that animation tools open: glTF 2.0 animations and C3D markers.

:func:`write_gltf` writes the keys of a reconstruction (:class:`dppla_bench.keys.reconstruct.Keys`)
as a glTF 2.0 asset: one node per point of the trajectory (``d = 3 p`` dimensions are ``p``
points of three coordinates), each with one ``translation`` channel. Linear keys become
``LINEAR`` samplers; Hermite and Bezier keys become ``CUBICSPLINE`` samplers whose
in- and out-tangents reproduce the reconstruction's cubic on every segment.

glTF's cubic spline (the specification's Appendix C), between keys ``k`` and ``k + 1``
that are ``t_d`` seconds apart, at ``t = (t_c - t_k) / t_d``::

    p(t) = (2t^3 - 3t^2 + 1) v_k + t_d (t^3 - 2t^2 + t) b_k
           + (-2t^3 + 3t^2) v_{k+1} + t_d (t^3 - t^2) a_{k+1}

with ``b_k`` the out-tangent of key ``k`` and ``a_{k+1}`` the in-tangent of key ``k + 1``
(units per second). The reconstruction's segment is the cubic Bezier
``X_a, P1, P2, X_b`` (:mod:`dppla_bench.keys.reconstruct`), a Hermite cubic with end
derivatives ``3 (P1 - X_a)`` and ``3 (X_b - P2)`` per unit parameter, so
``b_k = 3 (P1 - X_a) / t_d`` and ``a_{k+1} = 3 (X_b - P2) / t_d``. For Hermite keys
(``P1 = X_a + L V_a / (3 fs)``) that is ``b_k = V_a``, ``a_{k+1} = V_b``; Bezier keys are
only C0 at a key, so a key's in- and out-tangents differ, which CUBICSPLINE allows.

Precision: glTF accessors are float32, so positions keep about 7 significant digits
(6e-8 m near 1 m from the origin) and key times ``t / fs`` s carry a relative error of
about 6e-8, i.e. a position error near ``|velocity| * duration * 6e-8``. The tangents
are divided by the stored (float32) key interval, so the products ``t_d b_k`` that the
formula uses are the reconstruction's to float32 precision. To stay within 1e-6 m keep
the points within a few metres of the origin and recordings to tens of seconds at
ordinary speeds (subtract a reference point first if needed).

Blender (4.2's glTF importer) keeps the keys of a CUBICSPLINE sampler but drops its
tangents and gives the keys automatic Bezier handles; :func:`apply_gltf_tangents_in_blender`
sets the handles from the file's tangents after the import, which makes Blender's
F-curves the reconstruction's cubics. One line does both and saves a ``.blend`` (with
``bpy``, the ``peers`` extra): ``python -m dppla_bench.keys.blender_import keys.gltf keys.blend``.
:func:`dppla_bench.keys.blend.write_blend` writes the keys as a ``.blend`` directly.

:func:`write_c3d` writes any ``(n, 3 p)`` trajectory (a reconstruction, say) as C3D markers
with ezc3d, readable by :func:`dppla_bench.read_markers`.

The writer needs only the standard library and numpy (``json``, ``struct``, ``base64``):
a ``.gltf`` embeds its buffer as a base64 data URI, a ``.glb`` is the binary container.
What checks it: the tests read the files back with pygltflib (a maintained PyPI
library, the ``test`` extra) and run its validator, check the specification's rules
that a schema cannot state (accessor counts, ``min``/``max`` of the time accessors,
increasing times, three outputs per key for CUBICSPLINE, node and sampler references,
float VEC3 translations), sample the curves by the specification's formulas and
import the files into Blender. The Khronos glTF-Validator is not run.
"""

from __future__ import annotations

import base64
import json
import math
import os
import struct
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NoReturn

import numpy as np
import numpy.typing as npt

from ..errors import InputError
from .reconstruct import CURVES, Keys, evaluate

#: metres per unit, for C3D files
C3D_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}

#: glTF's enumerations used here
FLOAT = 5126
GLB_MAGIC, GLB_JSON, GLB_BIN = 0x46546C67, 0x4E4F534A, 0x004E4942
DATA_URI = "data:application/octet-stream;base64,"

#: glTF Y-up (x, y, z) to Blender Z-up (x, -z, y), as Blender's glTF importer converts
GLTF_TO_BLENDER = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def _fail(message: str) -> NoReturn:
    raise InputError(message)


@dataclass
class Track:
    """One node's translation keys as glTF stores them.

    Attributes
    ----------
    name : str
        Node name.
    interpolation : {"LINEAR", "CUBICSPLINE"}
    times : array (M,)
        Key times in seconds (float32 values, as stored).
    values : array (M, 3)
        Positions in metres.
    in_tangents, out_tangents : array (M, 3) or None
        CUBICSPLINE tangents ``a_k``, ``b_k`` in metres per second; None for LINEAR.
    """

    name: str
    interpolation: str
    times: np.ndarray
    values: np.ndarray
    in_tangents: np.ndarray | None = None
    out_tangents: np.ndarray | None = None


def _check_keys(keys: Keys, units_m: float) -> tuple[Keys, float]:
    if not isinstance(keys, Keys):
        _fail(f"keys must be a dppla_bench.keys.reconstruct.Keys (from make_keys); got {type(keys).__name__}")
    if keys.curve not in CURVES:
        _fail(f"keys.curve must be one of {', '.join(CURVES)}; got {keys.curve!r}")
    fs = float(keys.fs)
    if not (math.isfinite(fs) and fs > 0):
        _fail(f"keys.fs must be a positive finite rate in Hz; got {keys.fs!r}")
    if isinstance(units_m, bool) or not (math.isfinite(float(units_m)) and float(units_m) > 0):
        _fail(f"units_m must be a positive finite number of metres per unit; got {units_m!r}")
    t = np.asarray(keys.times)
    if t.ndim != 1 or t.size < 2 or not np.issubdtype(t.dtype, np.integer) or np.any(np.diff(t) <= 0):
        _fail("keys.times must be at least 2 strictly increasing integer sample indices; "
              f"got {t.dtype} array of shape {t.shape}")
    if t[0] < 0:
        _fail(f"keys.times must be >= 0; got first {int(t[0])}")
    V = np.asarray(keys.values, dtype=np.float64)
    M = t.size
    if V.ndim != 2 or V.shape[0] != M:
        _fail(f"keys.values must have shape ({M}, d) for {M} key times; got {V.shape}")
    if V.shape[1] == 0 or V.shape[1] % 3:
        _fail(f"keys.values must have d = 3 p columns (p points of x, y, z); got d = {V.shape[1]}")
    named = [("keys.values", V)]
    if keys.curve == "bezier":
        if keys.handles is None or np.shape(keys.handles) != (M - 1, 2, V.shape[1]):
            _fail(f"keys.handles must have shape ({M - 1}, 2, {V.shape[1]}) for Bezier keys; "
                  f"got {None if keys.handles is None else np.shape(keys.handles)}")
        named.append(("keys.handles", np.asarray(keys.handles, dtype=np.float64)))
    if keys.curve == "hermite":
        if keys.tangents is None or np.shape(keys.tangents) != V.shape:
            _fail(f"keys.tangents must have shape {V.shape} for Hermite keys; "
                  f"got {None if keys.tangents is None else np.shape(keys.tangents)}")
        named.append(("keys.tangents", np.asarray(keys.tangents, dtype=np.float64)))
    for what, A in named:
        bad = ~np.isfinite(A)
        if bad.any():
            _fail(f"{what} has {int(bad.sum())} non-finite values (NaN or inf); fill gaps before making keys")
    return keys, fs


def _check_names(names: Sequence[str] | None, p: int, what: str = "names") -> list[str]:
    if names is None:
        return [f"point_{j}" for j in range(p)]
    if isinstance(names, str):
        _fail(f"{what} must be a sequence of {p} strings, not one string {names!r}")
    names = list(names)
    if len(names) != p:
        _fail(f"{what} must give one name per point: {p} points (d = {3 * p}); got {len(names)} names")
    for nm in names:
        if not isinstance(nm, str) or not nm.strip():
            _fail(f"{what} must be non-empty strings; got {nm!r}")
    if len(set(names)) != p:
        dup = sorted({nm for nm in names if names.count(nm) > 1})
        _fail(f"{what} must be unique; repeated: {', '.join(dup)}")
    return names


def gltf_tracks(keys: Keys, names: Sequence[str] | None = None, *, units_m: float = 1.0) -> list[Track]:
    """The glTF translation tracks of a reconstruction's keys, one per point.

    Parameters
    ----------
    keys : Keys
        From :func:`dppla_bench.keys.reconstruct.make_keys` (or ``reconstruct(..., return_keys=True)``);
        ``keys.values`` has ``d = 3 p`` columns, point ``j`` in columns ``3 j .. 3 j + 2``.
    names : sequence of str, optional
        One unique name per point; default ``point_0 .. point_{p-1}``.
    units_m : float
        Metres per unit of the keys (1 for metres, 0.001 for millimetres).

    Returns
    -------
    list of Track
        Times ``t / fs`` rounded to float32 (as stored); values and tangents in metres
        (per second), in float64: the writer rounds them to float32.

    Raises
    ------
    InputError
        If the keys are inconsistent or not finite, ``units_m`` is not positive, or the
        names do not match the points.
    """
    keys, fs = _check_keys(keys, units_m)
    u = float(units_m)
    t = np.asarray(keys.times, dtype=np.int64)
    M, d = len(t), np.shape(keys.values)[1]
    names = _check_names(names, d // 3)
    times = (t / fs).astype(np.float32).astype(np.float64)
    Y = np.asarray(keys.values, dtype=np.float64) * u
    a = b = None
    if keys.curve != "linear":
        td = np.diff(times)[:, None]  # the interval the spec formula will use (stored times)
        if keys.curve == "bezier":
            H = np.asarray(keys.handles, dtype=np.float64) * u
            out_d, in_d = 3.0 * (H[:, 0] - Y[:-1]), 3.0 * (Y[1:] - H[:, 1])  # per unit parameter
        else:
            L = (np.diff(t) / (3.0 * fs))[:, None]
            V = np.asarray(keys.tangents, dtype=np.float64) * u
            out_d, in_d = 3.0 * L * V[:-1], 3.0 * L * V[1:]  # 3 (P1 - X_a), 3 (X_b - P2)
        a, b = np.zeros((M, d)), np.zeros((M, d))  # a_1 and b_M stay 0 (the spec's SHOULD)
        b[:-1], a[1:] = out_d / td, in_d / td
    interpolation = "LINEAR" if keys.curve == "linear" else "CUBICSPLINE"
    cols = [slice(3 * j, 3 * j + 3) for j in range(d // 3)]
    return [Track(nm, interpolation, times, Y[:, c], None if a is None else a[:, c], None if b is None else b[:, c])
            for nm, c in zip(names, cols)]


def _gltf_document(tracks: list[Track], meta: dict) -> tuple[dict, bytes]:
    """The glTF JSON (without the buffer's uri) and its binary buffer."""
    blob, views, accessors = bytearray(), [], []

    def add(A: np.ndarray, element: str) -> int:
        A32 = np.ascontiguousarray(A, dtype="<f4")
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": A32.nbytes})
        blob.extend(A32.tobytes())  # float32 only: every offset stays 4-byte aligned
        rows = A32.reshape(len(A32), -1)
        accessors.append({"bufferView": len(views) - 1, "componentType": FLOAT, "count": len(rows),
                          "type": element, "min": [float(v) for v in rows.min(axis=0)],
                          "max": [float(v) for v in rows.max(axis=0)]})  # exact: float32 values
        return len(accessors) - 1

    t_acc = add(tracks[0].times, "SCALAR")  # one input accessor shared by every sampler
    nodes, samplers, channels = [], [], []
    for j, tr in enumerate(tracks):
        if tr.interpolation == "CUBICSPLINE":  # per key: in-tangent, value, out-tangent
            out = np.stack([tr.in_tangents, tr.values, tr.out_tangents], axis=1).reshape(-1, 3)
        else:
            out = tr.values
        samplers.append({"input": t_acc, "interpolation": tr.interpolation, "output": add(out, "VEC3")})
        channels.append({"sampler": j, "target": {"node": j, "path": "translation"}})
        first = [float(v) for v in np.asarray(tr.values[0], dtype=np.float32)]
        nodes.append({"name": tr.name, "translation": first})
    doc = {
        "asset": {"version": "2.0", "generator": "dppla-bench export", "extras": {"dppla_bench": meta}},
        "scene": 0,
        "scenes": [{"name": meta.get("name", "dppla-bench"), "nodes": list(range(len(tracks)))}],
        "nodes": nodes,
        "animations": [{"name": meta.get("name", "dppla-bench"), "samplers": samplers, "channels": channels}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": views,
        "accessors": accessors,
    }
    return doc, bytes(blob)


def write_gltf(path: str | os.PathLike, keys: Keys, names: Sequence[str] | None = None, *,
               fs: float | None = None, units_m: float = 1.0, name: str = "dppla-bench",
               sampled: bool = False) -> str:
    """Write a reconstruction's keys as a glTF 2.0 animation (``.gltf`` or ``.glb``).

    One node per point (named from ``names``), all in the default scene, each with a
    ``translation`` channel: ``LINEAR`` for linear keys, ``CUBICSPLINE`` with the
    segment tangents for Hermite and Bezier keys (see the module docstring). Times are in
    seconds (sample ``t`` at ``t / fs``), positions in metres, glTF's Y-up axes taken
    as the trajectory's own (x, y, z): Blender's importer shows glTF (x, y, z) as its
    (x, -z, y). A ``.gltf`` embeds its buffer as base64; a ``.glb`` is binary.

    Parameters
    ----------
    path : str or path-like
        Ends in ``.gltf`` or ``.glb``.
    keys : Keys
        From :func:`dppla_bench.keys.reconstruct.make_keys`; ``d = 3 p`` dimensions.
    names : sequence of str, optional
        One unique node name per point; default ``point_0 .. point_{p-1}``.
    fs : float, optional
        Sampling rate in Hz; default (and, if given, it must equal) ``keys.fs``.
    units_m : float
        Metres per unit of the keys.
    name : str
        Name of the scene and the animation.
    sampled : bool
        Instead of the keys, write the reconstruction at every sample as ``LINEAR``
        keys (:func:`dppla_bench.keys.reconstruct.evaluate`): exact in any tool, Blender's
        importer included, but as large as the recording.

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    InputError
        (a ``ValueError``) if the path's suffix, the keys, ``fs``, ``units_m`` or the
        names cannot be used.
    """
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in (".gltf", ".glb"):
        _fail(f"path must end in .gltf or .glb; got {path!r}")
    if fs is not None:
        if isinstance(keys, Keys) and not (isinstance(fs, (int, float, np.floating, np.integer))
                                           and float(fs) == float(keys.fs)):
            _fail(f"fs must equal keys.fs ({keys.fs!r} Hz) or be left out; got {fs!r}")
    if not isinstance(sampled, bool):
        _fail(f"sampled must be True or False; got {sampled!r}")
    tracks = gltf_tracks(keys, names, units_m=units_m)  # checks everything
    meta = {"name": str(name), "curve": keys.curve, "fs": float(keys.fs), "units": "m",
            "key_samples": [int(v) for v in keys.times], "sampled": sampled}
    if sampled:
        if keys.times[0] != 0:
            _fail(f"sampled=True needs keys.times to start at sample 0; got {int(keys.times[0])}")
        every = Keys("linear", np.arange(int(keys.times[-1]) + 1), evaluate(keys), None, None, keys.fs)
        tracks = gltf_tracks(every, names, units_m=units_m)
    doc, blob = _gltf_document(tracks, meta)
    if ext == ".gltf":
        doc["buffers"][0]["uri"] = DATA_URI + base64.b64encode(blob).decode("ascii")
        with open(path, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=1, allow_nan=False)
        return path
    js = json.dumps(doc, separators=(",", ":"), allow_nan=False).encode("utf-8")
    js += b" " * (-len(js) % 4)
    bn = blob + b"\0" * (-len(blob) % 4)
    total = 12 + 8 + len(js) + 8 + len(bn)
    with open(path, "wb") as fh:
        fh.write(struct.pack("<III", GLB_MAGIC, 2, total))
        fh.write(struct.pack("<II", len(js), GLB_JSON) + js)
        fh.write(struct.pack("<II", len(bn), GLB_BIN) + bn)
    return path


def read_gltf_tracks(path: str | os.PathLike) -> list[Track]:
    """The translation tracks of a glTF file written by :func:`write_gltf`.

    Needs only numpy and the standard library (so it also runs in Blender's Python).

    Parameters
    ----------
    path : str or path-like
        A ``.gltf`` with an embedded (base64) buffer, or a ``.glb``.

    Returns
    -------
    list of Track
        One per translation channel of the first animation, in channel order.

    Raises
    ------
    InputError
        If the file is not such a glTF file.
    """
    path = os.fspath(path)
    with open(path, "rb") as fh:
        raw = fh.read()
    if raw[:4] == b"glTF":
        n_js = struct.unpack_from("<I", raw, 12)[0]
        doc = json.loads(raw[20:20 + n_js])
        blob = raw[20 + n_js + 8:]
    else:
        doc = json.loads(raw)
        uri = doc.get("buffers", [{}])[0].get("uri", "")
        if not uri.startswith("data:") or ";base64," not in uri:
            _fail(f"{path}: buffer 0 is not an embedded base64 data URI")
        blob = base64.b64decode(uri.split(";base64,", 1)[1])

    def data(i: int, width: int) -> np.ndarray:
        acc = doc["accessors"][i]
        view = doc["bufferViews"][acc["bufferView"]]
        if acc["componentType"] != FLOAT or view.get("byteStride", 4 * width) != 4 * width:
            _fail(f"{path}: accessor {i} is not tightly packed float32")
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        A = np.frombuffer(blob, dtype="<f4", count=acc["count"] * width, offset=start)
        return A.astype(np.float64).reshape(acc["count"], width)

    if not doc.get("animations"):
        _fail(f"{path}: no animation")
    anim = doc["animations"][0]
    out = []
    for ch in anim["channels"]:
        if ch["target"].get("path") != "translation":
            continue
        s = anim["samplers"][ch["sampler"]]
        ipo = s.get("interpolation", "LINEAR")
        times, vals = data(s["input"], 1)[:, 0], data(s["output"], 3)
        node = doc["nodes"][ch["target"]["node"]]
        nm = node.get("name", f"node_{ch['target']['node']}")
        if ipo == "CUBICSPLINE":
            out.append(Track(nm, ipo, times, vals[1::3], vals[0::3], vals[2::3]))
        else:
            out.append(Track(nm, ipo, times, vals))
    return out


def apply_gltf_tangents_in_blender(path: str | os.PathLike, objects: dict | None = None) -> int:
    """Give Blender's imported F-curves the CUBICSPLINE tangents of ``path``.

    Blender's glTF importer (io_scene_gltf2 4.2) keeps a CUBICSPLINE sampler's keys but
    not its tangents: it makes Bezier keys with automatic handles. Call this in a
    Blender (``bpy``) session right after ``bpy.ops.import_scene.gltf(filepath=path)``:
    every key of the ``location`` F-curves of the imported objects gets free handles at a
    third of its neighbouring intervals, placed on the file's tangents (converted like
    the importer converts positions: Y-up to Z-up, Blender's unit scale), so that each
    F-curve segment is the file's cubic exactly (in time, since the handles' frames are
    at thirds). LINEAR tracks are left as imported (already exact).

    Parameters
    ----------
    path : str or path-like
        The glTF file that was imported (written by :func:`write_gltf`).
    objects : dict, optional
        Node name to Blender object; default ``bpy.data.objects[name]``.

    Returns
    -------
    int
        The number of F-curves changed.

    Raises
    ------
    InputError
        If an object or its F-curves do not match the file.

    Notes
    -----
    The importer maps seconds to frames by ``fps * fps_base`` while Blender's rate is
    ``fps / fps_base``: at a non-integer rate (29.97 Hz: ``fps = 30``,
    ``fps_base = 1.001``) the keys land 0.2 % late. Import with ``fps_base = 1``.
    """
    import bpy  # only inside Blender

    scene = bpy.context.scene
    u = 1.0 / scene.unit_settings.scale_length
    changed = 0
    for tr in read_gltf_tracks(path):
        if tr.interpolation != "CUBICSPLINE":
            continue
        obj = (objects or {}).get(tr.name) or bpy.data.objects.get(tr.name)
        action = blender_action(obj)
        if action is None:
            _fail(f"{path}: no animated Blender object named {tr.name!r}")
        td = np.diff(tr.times)[:, None]
        rise_out = (td * tr.out_tangents[:-1] / 3.0) @ GLTF_TO_BLENDER.T * u  # P1 - X_a
        rise_in = (td * tr.in_tangents[1:] / 3.0) @ GLTF_TO_BLENDER.T * u  # X_b - P2
        for i in range(3):
            fc = action.fcurves.find("location", index=i)
            if fc is None or len(fc.keyframe_points) != len(tr.times):
                _fail(f"{path}: object {tr.name!r} has no location[{i}] F-curve of {len(tr.times)} keys")
            kps = fc.keyframe_points
            co = np.empty(2 * len(kps), dtype=np.float32)
            kps.foreach_get("co", co)
            f, y = co[0::2].astype(np.float64), co[1::2].astype(np.float64)
            df = np.diff(f)
            left = np.c_[f - np.r_[df[:1], df] / 3.0, y - np.r_[rise_in[:1, i], rise_in[:, i]]]
            right = np.c_[f + np.r_[df, df[-1:]] / 3.0, y + np.r_[rise_out[:, i], rise_out[-1:, i]]]
            left[0, 1], right[-1, 1] = y[0], y[-1]  # outside the key range: flat, unused
            for k, kp in enumerate(kps):
                kp.interpolation = "BEZIER"
                kp.handle_left_type = kp.handle_right_type = "FREE"
                kp.handle_left = left[k]
                kp.handle_right = right[k]
            fc.update()
            changed += 1
    return changed


def blender_action(obj: Any) -> Any:
    """A Blender object's active action, or the first action in its NLA strips (in Blender only).

    Parameters
    ----------
    obj : bpy.types.Object or None

    Returns
    -------
    bpy.types.Action or None
        None when the object is None or has no animation.
    """
    if obj is None or obj.animation_data is None:
        return None
    if obj.animation_data.action is not None:
        return obj.animation_data.action
    for track in obj.animation_data.nla_tracks:
        for strip in track.strips:
            if strip.action is not None:
                return strip.action
    return None


def write_c3d(path: str | os.PathLike, X: npt.ArrayLike, names: Sequence[str] | None = None, *,
              fs: float, units: str = "m", frame: str | None = None, first_frame: int = 0) -> str:
    """Write a trajectory ``(n, 3 p)`` in metres as C3D markers (ezc3d): every one of its
    ``n`` samples is a frame.

    Parameters
    ----------
    path : str or path-like
        Ends in ``.c3d``.
    X : array (n_samples, 3 p)
        Positions in metres, point ``j`` in columns ``3 j .. 3 j + 2``; finite.
    names : sequence of str, optional
        One unique marker label per point; default ``point_0 ..``.
    fs : float
        The point rate in Hz (POINT:RATE).
    units : {"m", "cm", "mm"}
        The unit written (POINT:UNITS); values are converted from metres to it.
    frame : str, optional
        The frame of reference of the positions, stated in the file: every marker's
        POINT:DESCRIPTIONS and the parameter DPPLA_BENCH:FRAME (e.g. ``"lab"`` or
        ``"relative to RSHO"``). Default: nothing stated.
    first_frame : int
        The file's first frame number (0-based, the header's first frame), e.g. the
        start of the stretch of a recording the trajectory covers.

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    InputError
        (a ``ValueError``) if an argument cannot be used.

    Notes
    -----
    C3D stores float32: a value ``x`` comes back within about ``6e-8 |x|``.
    """
    import ezc3d

    path = os.fspath(path)
    if not path.endswith(".c3d"):  # ezc3d appends ".c3d" to anything else
        _fail(f"path must end in .c3d (lower case); got {path!r}")
    if units not in C3D_UNITS:
        _fail(f"units must be one of {', '.join(C3D_UNITS)}; got {units!r}")
    if isinstance(fs, bool) or not isinstance(fs, (int, float, np.integer, np.floating)) \
            or not (math.isfinite(float(fs)) and float(fs) > 0):
        _fail(f"fs must be a positive finite rate in Hz; got {fs!r}")
    try:
        A = np.asarray(X, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"X must be a numeric array: {exc}") from None
    if A.ndim != 2 or A.shape[0] < 1 or A.shape[1] == 0 or A.shape[1] % 3:
        _fail(f"X must be 2-D (n_samples, 3 p) with p >= 1 points; got shape {A.shape}")
    bad = ~np.isfinite(A)
    if bad.any():
        _fail(f"X has {int(bad.sum())} non-finite values (NaN or inf), first at sample "
              f"{int(np.flatnonzero(bad.any(axis=1))[0])}; C3D gaps are not written, fill them first")
    if frame is not None and (not isinstance(frame, str) or not frame.strip()):
        _fail(f"frame must be a non-empty string or None; got {frame!r}")
    if isinstance(first_frame, bool) or not isinstance(first_frame, (int, np.integer)) or first_frame < 0:
        _fail(f"first_frame must be an integer >= 0; got {first_frame!r}")
    p = A.shape[1] // 3
    labels = _check_names(names, p)
    pts = np.ones((4, p, A.shape[0]))
    pts[:3] = (A / C3D_UNITS[units]).reshape(A.shape[0], p, 3).transpose(2, 1, 0)
    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = np.array([float(fs)])
    c["parameters"]["POINT"]["LABELS"]["value"] = labels
    c["parameters"]["POINT"]["UNITS"]["value"] = [units]
    c["data"]["points"] = pts
    if frame is not None:
        c.add_parameter("POINT", "DESCRIPTIONS", [frame] * p)
        c.add_parameter("DPPLA_BENCH", "FRAME", [frame])
    c["header"]["points"]["first_frame"] = int(first_frame)
    c.write(path)
    return path


# ---- tables: CSV and JSON --------------------------------------------------------------------

#: the axis suffixes of a point's three columns
AXES = ("x", "y", "z")


def column_names(names: Sequence[str] | None, d: int) -> list[str]:
    """A column name per dimension: ``NAME_x, NAME_y, NAME_z`` per point, or ``x0 .. x{d-1}``.

    Parameters
    ----------
    names : sequence of str or None
        One name per point of three columns (``d = 3 p``); None: the columns are numbered.
    d : int
        Number of columns.

    Returns
    -------
    list of str

    Examples
    --------
    >>> column_names(["LWRI", "RWRI"], 6)
    ['LWRI_x', 'LWRI_y', 'LWRI_z', 'RWRI_x', 'RWRI_y', 'RWRI_z']
    >>> column_names(None, 2)
    ['x0', 'x1']
    """
    if names is None:
        return [f"x{j}" for j in range(d)]
    if d % 3:
        _fail(f"names need d = 3 p columns (p points of x, y, z); got d = {d}")
    return [f"{nm}_{a}" for nm in _check_names(names, d // 3) for a in AXES]


def _json_value(v: Any) -> Any:
    """``v`` with every non-finite float (NaN, inf) as None: JSON's null."""
    if isinstance(v, dict):
        return {k: _json_value(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_json_value(x) for x in v]
    if isinstance(v, np.ndarray):
        return _json_value(v.tolist())
    if isinstance(v, (np.integer, np.bool_)):
        return v.item()
    if isinstance(v, (float, np.floating)):
        return float(v) if math.isfinite(v) else None
    return v


def write_table(path: str | os.PathLike | None, rows: npt.ArrayLike, columns: Sequence[str],
                meta: dict | None = None, *, stream: Any = None) -> None:
    """Write rows of numbers as CSV or JSON (by ``path``'s suffix; CSV on ``stream`` if no path).

    The JSON is strict (RFC 8259): ``{**meta, "columns": [...], "rows": [[...], ...]}``
    with every missing value (NaN) or infinite value as ``null``. The CSV starts with one
    ``# key: value`` comment line per ``meta`` entry (the value as JSON), then the header
    row; the first column is written as an integer, missing values as ``nan``.

    Parameters
    ----------
    path : str, path-like or None
        Ends in ``.csv`` or ``.json``; None writes CSV to ``stream``.
    rows : array (n, len(columns))
    columns : sequence of str
    meta : dict, optional
    stream : file object, optional
        Where CSV goes when ``path`` is None (default ``sys.stdout``).

    Raises
    ------
    InputError
        If the suffix is neither, or the rows do not match the columns.
    """
    import sys

    R = np.asarray(rows, dtype=np.float64)
    columns = list(columns)
    if R.ndim != 2 or R.shape[1] != len(columns):
        _fail(f"rows must have shape (n, {len(columns)}) for {len(columns)} columns; got {R.shape}")
    meta = dict(meta or {})
    ext = os.path.splitext(os.fspath(path))[1].lower() if path is not None else ".csv"
    if ext == ".json":
        doc = _json_value(dict(meta, columns=columns, rows=R.tolist()))
        with open(path, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=1, allow_nan=False)
        return
    if ext != ".csv":
        _fail(f"path must end in .csv or .json; got {path!r}")
    fh = open(path, "w", encoding="utf-8") if path is not None else (stream or sys.stdout)
    try:
        for k, v in meta.items():
            fh.write(f"# {k}: {json.dumps(_json_value(v), allow_nan=False)}\n")
        fh.write(",".join(columns) + "\n")
        for r in R:
            fh.write(",".join(f"{int(v)}" if i == 0 and math.isfinite(v) else f"{v:.10g}"
                              for i, v in enumerate(r)) + "\n")
    finally:
        if path is not None:
            fh.close()
