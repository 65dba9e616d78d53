"""Real recordings: C3D (ezc3d), TRC and BVH (with forward kinematics).

:func:`read_markers` gives every marker or joint of a file in metres;
:func:`load_recording` turns one file into a study gesture: the end-point
relative to the shoulder (optionally in a body frame), gaps filled, resampled.
"""

import difflib
import os
from dataclasses import dataclass

import numpy as np

from ..errors import RecordingError
from ..preprocess import fill_gaps, resample
from .base import Gesture

#: length units the readers understand, in metres
UNITS = {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "dm": 0.1, "in": 0.0254}


@dataclass
class Markers:
    """Positions (n_frames, 3) in metres by name, the frame rate, and for BVH the
    world rotation (n_frames, 3, 3) of every joint."""

    positions: dict
    fs: float
    source: str
    rotations: dict | None = None

    @property
    def n_frames(self):
        return next(iter(self.positions.values())).shape[0] if self.positions else 0


def _scale(units, path, declared=None):
    u = units if units is not None else declared
    if u is None:
        raise RecordingError(f"{path}: the file does not declare its units; pass units= ({', '.join(UNITS)})")
    u = str(u).strip().lower()
    if u not in UNITS:
        raise RecordingError(f"{path}: unknown length unit {u!r}; known: {', '.join(UNITS)}")
    return UNITS[u]


def _read_c3d(path, units, timeout_s=120):
    """C3D through ezc3d, run in a subprocess so that a corrupt file cannot crash
    (or hang) the caller: a crash or a time-out becomes a RecordingError."""
    import json
    import subprocess
    import sys
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "points.npz")
        try:
            proc = subprocess.run(
                [sys.executable, "-m", "dppla_bench.gestures._c3d_worker", str(path), out],
                capture_output=True, text=True, timeout=timeout_s,
            )
        except subprocess.TimeoutExpired:
            raise RecordingError(f"{path}: reading the C3D file took more than {timeout_s} s") from None
        if proc.returncode != 0:
            why = proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else f"exit code {proc.returncode}"
            if proc.returncode < 0:
                why = f"the reader crashed (signal {-proc.returncode})"
            raise RecordingError(f"{path}: not a readable C3D file ({why})")
        with np.load(out, allow_pickle=False) as z:
            data = z["points"]
            meta = json.loads(str(z["meta"]))
    labels, fs, declared = meta["labels"], meta["rate"], meta["units"]
    if data.ndim != 3 or data.shape[0] < 3 or data.shape[1] != len(labels) or data.shape[2] < 2:
        raise RecordingError(f"{path}: C3D point block of shape {data.shape} does not match {len(labels)} labels")
    if not np.isfinite(fs) or fs <= 0:
        raise RecordingError(f"{path}: invalid point rate {fs}")
    k = _scale(units, path, declared)
    pos = {lab: data[:3, i, :].T * k for i, lab in enumerate(labels)}
    return Markers(pos, fs, path)


def _read_trc(path, units):
    try:
        with open(path, encoding="utf-8", errors="strict") as fh:
            lines = fh.read().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise RecordingError(f"{path}: cannot read TRC file ({exc})") from None
    if len(lines) < 6 or not lines[0].startswith("PathFileType"):
        raise RecordingError(f"{path}: not a TRC file (no PathFileType header)")
    keys = lines[1].rstrip("\t").split("\t")
    vals = lines[2].rstrip("\t").split("\t")
    header = dict(zip(keys, vals))
    try:
        fs = float(header["DataRate"])
        n_markers = int(header["NumMarkers"])
    except (KeyError, ValueError) as exc:
        raise RecordingError(f"{path}: bad TRC header ({exc})") from None
    names = [s for s in lines[3].split("\t")[2:] if s.strip()]
    if len(names) != n_markers:
        raise RecordingError(f"{path}: header says {n_markers} markers, the name row has {len(names)}")
    rows = []
    for ln, line in enumerate(lines[5:], start=6):
        if not line.strip():
            continue
        parts = line.rstrip("\t").split("\t")
        try:
            vals = [float(p) if p.strip() else np.nan for p in parts]
        except ValueError:
            raise RecordingError(f"{path}: line {ln} is not numeric") from None
        if len(vals) < 2 + 3 * n_markers:
            vals += [np.nan] * (2 + 3 * n_markers - len(vals))
        rows.append(vals[: 2 + 3 * n_markers])
    if len(rows) < 2:
        raise RecordingError(f"{path}: no data rows")
    A = np.asarray(rows)
    if np.any(~np.isfinite(A[:, 1])) or np.any(np.diff(A[:, 1]) <= 0):
        bad = np.flatnonzero(~(np.diff(A[:, 1]) > 0))
        raise RecordingError(f"{path}: the Time column is not increasing (at data row {bad[0] + 1 if len(bad) else '?'})")
    if not np.isfinite(fs) or fs <= 0:
        raise RecordingError(f"{path}: invalid DataRate {header.get('DataRate')!r}")
    k = _scale(units, path, header.get("Units"))
    pos = {name: A[:, 2 + 3 * i: 5 + 3 * i] * k for i, name in enumerate(names)}
    return Markers(pos, fs, path)


def _rot(axis, deg):
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    R = np.zeros(a.shape + (3, 3))
    i = "XYZ".index(axis)
    j, k = (i + 1) % 3, (i + 2) % 3
    R[..., i, i] = 1.0
    R[..., j, j] = c
    R[..., k, k] = c
    R[..., j, k] = -s
    R[..., k, j] = s
    return R


def parse_bvh(text, path="<bvh>"):
    """Parse a BVH text: joints ``(name, parent, offset, channels)``, frames, frame time."""
    tok = text.split()
    joints = []
    stack = []
    i = 0
    try:
        if tok[0] != "HIERARCHY":
            raise RecordingError(f"{path}: not a BVH file (no HIERARCHY)")
        i = 1
        pending = None
        while tok[i] != "MOTION":
            t = tok[i]
            if t in ("ROOT", "JOINT"):
                pending = (tok[i + 1], stack[-1] if stack else -1)
                i += 2
            elif t == "End":
                pending = ("__end__", stack[-1] if stack else -1)
                i += 2
            elif t == "{":
                if pending is None:
                    raise RecordingError(f"{path}: unexpected '{{' in the hierarchy")
                joints.append({"name": pending[0], "parent": pending[1], "offset": np.zeros(3), "channels": []})
                stack.append(len(joints) - 1)
                pending = None
                i += 1
            elif t == "}":
                if not stack:
                    raise RecordingError(f"{path}: unbalanced '}}' in the hierarchy")
                stack.pop()
                i += 1
            elif t == "OFFSET":
                joints[stack[-1]]["offset"] = np.array([float(v) for v in tok[i + 1: i + 4]])
                i += 4
            elif t == "CHANNELS":
                nch = int(tok[i + 1])
                joints[stack[-1]]["channels"] = tok[i + 2: i + 2 + nch]
                i += 2 + nch
            else:
                raise RecordingError(f"{path}: unexpected token {t!r} in the hierarchy")
        if stack:
            raise RecordingError(f"{path}: the hierarchy is not closed")
        if tok[i + 1] != "Frames:" or tok[i + 3] != "Frame" or tok[i + 4] != "Time:":
            raise RecordingError(f"{path}: bad MOTION header")
        n_frames = int(tok[i + 2])
        dt = float(tok[i + 5])
        values = np.array(tok[i + 6:], dtype=float)
    except RecordingError:
        raise
    except (IndexError, ValueError) as exc:
        raise RecordingError(f"{path}: malformed BVH ({type(exc).__name__}: {exc})") from None
    n_ch = sum(len(j["channels"]) for j in joints)
    for j in joints:
        for c in j["channels"]:
            if c not in ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"):
                raise RecordingError(f"{path}: joint {j['name']!r} has an unknown channel {c!r}")
    if n_ch == 0 or n_frames < 2 or values.size != n_frames * n_ch:
        raise RecordingError(
            f"{path}: MOTION holds {values.size} values, expected {n_frames} frames x {n_ch} channels"
        )
    if not np.isfinite(dt) or dt <= 0 or not np.all(np.isfinite(values)):
        raise RecordingError(f"{path}: invalid frame time or non-finite channel values")
    return joints, values.reshape(n_frames, n_ch), dt


def bvh_forward_kinematics(joints, motion):
    """World positions (F, 3) and rotations (F, 3, 3) of every named joint.

    Rotation channels are applied in their listed order (intrinsic); a joint with
    position channels uses them as its translation in place of its OFFSET.
    """
    F = motion.shape[0]
    pos, rot = [], []
    col = 0
    for j in joints:
        R = np.broadcast_to(np.eye(3), (F, 3, 3)).copy()
        t = np.broadcast_to(j["offset"], (F, 3)).copy()
        has_pos = False
        for c in j["channels"]:
            v = motion[:, col]
            col += 1
            if c.endswith("position"):
                if not has_pos:
                    t[:] = 0.0
                    has_pos = True
                t[:, "XYZ".index(c[0])] = v
            else:
                R = R @ _rot(c[0], v)
        p = j["parent"]
        if p < 0:
            pos.append(t)
            rot.append(R)
        else:
            pos.append(pos[p] + np.einsum("fij,fj->fi", rot[p], t))
            rot.append(rot[p] @ R)
    names = [j["name"] for j in joints]
    P = {n: pos[k] for k, n in enumerate(names) if n != "__end__"}
    Rw = {n: rot[k] for k, n in enumerate(names) if n != "__end__"}
    return P, Rw


def _read_bvh(path, units):
    try:
        with open(path, encoding="utf-8", errors="strict") as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise RecordingError(f"{path}: cannot read BVH file ({exc})") from None
    joints, motion, dt = parse_bvh(text, path)
    P, R = bvh_forward_kinematics(joints, motion)
    k = _scale(units, path)
    return Markers({n: p * k for n, p in P.items()}, 1.0 / dt, path, rotations=R)


READERS = {".c3d": _read_c3d, ".trc": _read_trc, ".bvh": _read_bvh}


def read_markers(path, *, units=None):
    """Read every marker (C3D, TRC) or joint (BVH) of a file, in metres.

    Parameters
    ----------
    path : str
    units : str, optional
        Length unit of the file, overriding what it declares (needed for BVH).
    """
    path = str(path)
    if not os.path.isfile(path):
        raise RecordingError(f"{path}: file not found")
    ext = os.path.splitext(path)[1].lower()
    if ext not in READERS:
        raise RecordingError(f"{path}: unknown format {ext!r}; known: {', '.join(READERS)}")
    return READERS[ext](path, units)


def _point(markers, spec, role):
    names = [spec] if isinstance(spec, str) else list(spec)
    if not names:
        raise RecordingError(f"{markers.source}: no {role} marker given")
    out = []
    for name in names:
        if name not in markers.positions:
            close = difflib.get_close_matches(name, list(markers.positions), n=3, cutoff=0.4)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise RecordingError(f"{markers.source}: no marker or joint named {name!r} ({role}){hint}")
        out.append(markers.positions[name])
    return np.mean(out, axis=0), "+".join(names)


def _frame_rotation(markers, axes, sl, fs, max_gap_s):
    """Rotations (F, 3, 3) of a body frame: a BVH joint, or three markers (a, b, c)."""
    if isinstance(axes, str):
        if markers.rotations is None or axes not in markers.rotations:
            raise RecordingError(f"{markers.source}: axes={axes!r} must name a BVH joint")
        return markers.rotations[axes][sl]
    if len(axes) != 3:
        raise RecordingError(f"{markers.source}: axes must be a joint name or three marker names")
    a, b, c = (fill_gaps(_point(markers, m, "axes")[0][sl], fs, max_gap_s=max_gap_s, channel=m,
                         source=markers.source) for m in axes)
    x = b - a
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    z = np.cross(x, c - a)
    z /= np.linalg.norm(z, axis=1, keepdims=True)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=-1)


def load_recording(path, *, endpoint, origin, rate=120.0, max_gap_s=0.1, units=None, axes=None,
                   frames=None, min_samples=64):
    """A recording as a study gesture: the end-point in the shoulder frame, metres.

    Parameters
    ----------
    path : str
        C3D, TRC or BVH file.
    endpoint, origin : str or list of str
        Marker or joint names; a list means the midpoint of those.
    rate : float
        Study sampling rate (Hz); the recording is resampled to it.
    max_gap_s : float
        Longest gap filled (cubic); a longer one is an error naming the frames.
    units : str, optional
        Length unit of the file, when it declares none (BVH) or declares it wrongly.
    axes : str or list of 3 str, optional
        Express the end-point in a body frame: a BVH joint's world rotation, or a
        frame from three markers ``(a, b, c)`` (x along ``a -> b``, z normal to the
        plane of the three). Default: the laboratory axes.
    frames : (start, stop), optional
        Use only these frames (0-based, stop exclusive): the explicit choice of a
        usable stretch of a recording with long gaps.
    min_samples : int
        Fewer samples than this after resampling is an error.
    """
    markers = read_markers(path, units=units)
    n = markers.n_frames
    if frames is not None:
        start, stop = int(frames[0]), int(frames[1])
        if not (0 <= start < stop <= n):
            raise RecordingError(f"{path}: frames=({start}, {stop}) outside the recording's 0..{n}")
        sl = slice(start, stop)
    else:
        sl = slice(0, n)
    E, ename = _point(markers, endpoint, "endpoint")
    O, oname = _point(markers, origin, "origin")
    E = fill_gaps(E[sl], markers.fs, max_gap_s=max_gap_s, channel=ename, source=path)
    O = fill_gaps(O[sl], markers.fs, max_gap_s=max_gap_s, channel=oname, source=path)
    rel = E - O
    if axes is not None:
        R = _frame_rotation(markers, axes, sl, markers.fs, max_gap_s)
        rel = np.einsum("fji,fj->fi", R, rel)
    X = resample(rel, markers.fs, rate)
    if X.shape[0] < min_samples:
        raise RecordingError(f"{path}: only {X.shape[0]} samples at {rate} Hz; at least {min_samples} needed")
    meta = {
        "source": os.path.basename(path),
        "endpoint": ename,
        "origin": oname,
        "axes": axes,
        "frames": [sl.start, sl.stop],
        "original_rate": markers.fs,
        "units": "m",
    }
    return Gesture(X=X, fs=float(rate), meta=meta)
