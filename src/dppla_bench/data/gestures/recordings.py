"""Real recordings as study gestures.

:func:`read_markers` gives every marker or joint of a C3D, TRC, BVH or Qualisys
(QTM) TSV file in metres; :func:`load_recording` turns one file into a study gesture: the end-point
relative to the shoulder (optionally in a body frame), gaps filled, resampled; or,
with ``endpoint="all"``, the whole posture: every marker or joint relative to the
origin as one ``(n, 3 p)`` trajectory.
"""

from __future__ import annotations

import difflib
import os

import numpy as np

from ...errors import RecordingError
from ...signals.preprocess import fill_gaps, resample
from .base import Gesture
from .bvh import read_bvh
from .c3d import read_c3d
from .markers import Markers
from .qtm import read_qtm
from .trc import read_trc


#: the ``endpoint`` of :func:`load_recording` that means every marker or joint
ALL = "all"

#: file ending -> reader ``(path, units) -> Markers``
READERS = {".c3d": read_c3d, ".trc": read_trc, ".bvh": read_bvh, ".tsv": read_qtm}


def read_markers(path: str | os.PathLike, *, units: str | None = None) -> Markers:
    """Read every marker (C3D, TRC, QTM TSV) or joint (BVH) of a file, in metres.

    Parameters
    ----------
    path : str
    units : str, optional
        Length unit of the file, overriding what it declares (needed for BVH).

    Returns
    -------
    Markers
        Positions by name, and for BVH the joints' rotations.

    Raises
    ------
    RecordingError
        If the file type is unknown or the file cannot be read.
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


def load_recording(path: str | os.PathLike, *, endpoint: str | list[str], origin: str | list[str], rate: float = 120.0,
                   max_gap_s: float = 0.1, units: str | None = None, axes: str | list[str] | None = None,
                   frames: tuple[int, int] | None = None, min_samples: int = 64) -> Gesture:
    """A recording as a study gesture: the end-point in the shoulder frame, metres.

    Parameters
    ----------
    path : str
        C3D, TRC, BVH or QTM TSV (Qualisys Track Manager export, ``.tsv``) file.
    endpoint, origin : str or list of str
        Marker or joint names; a list means the midpoint of those. ``endpoint="all"``
        (:data:`ALL`): every marker or joint of the file (the origin's own included,
        zero when it is one marker), each relative to the origin, in the file's order:
        point ``j`` in columns ``3 j .. 3 j + 2``, its name in ``meta["names"]``.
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

    Returns
    -------
    Gesture
        ``X`` (n, 3) in metres at ``rate`` (``(n, 3 p)`` for ``endpoint="all"``);
        ``meta`` records the source and choices (and ``names``, one per point).

    Raises
    ------
    RecordingError
        If a name is unknown, a gap is too long (:class:`GapError`, naming the marker)
        or too few samples remain.

    Examples
    --------
    The shoulder abduction trial shipped with the project (paths from the
    repository's root): the wrist centre relative to the acromion, resampled from
    100 Hz to 120 Hz.

    >>> g = load_recording("resources/mocap/ABD_NL001_FP03.trc", endpoint="centusrs", origin="ac")
    >>> g.X.shape, g.fs, g.meta["original_rate"]
    ((1906, 3), 120.0, 100.0)
    >>> whole = load_recording("resources/mocap/ABD_NL001_FP03.trc", endpoint="all", origin="ac")
    >>> whole.X.shape, whole.meta["names"][:3]  # the 24 markers, each relative to the acromion
    ((1906, 72), ['EpL', 'EpM', 'rs'])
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
    whole = isinstance(endpoint, str) and endpoint == ALL
    names = list(markers.positions) if whole else None
    points = [(nm, markers.positions[nm]) for nm in names] if whole else [_point(markers, endpoint, "endpoint")[::-1]]
    O, oname = _point(markers, origin, "origin")
    E = [fill_gaps(P[sl], markers.fs, max_gap_s=max_gap_s, channel=name, source=path) for name, P in points]
    O = fill_gaps(O[sl], markers.fs, max_gap_s=max_gap_s, channel=oname, source=path)
    rel = [e - O for e in E]
    if axes is not None:
        R = _frame_rotation(markers, axes, sl, markers.fs, max_gap_s)
        rel = [np.einsum("fji,fj->fi", R, r) for r in rel]
    ename = ALL if whole else points[0][0]
    X = resample(np.concatenate(rel, axis=1), markers.fs, rate)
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
    if whole:
        meta["names"] = names
    return Gesture(X=X, fs=float(rate), meta=meta)
