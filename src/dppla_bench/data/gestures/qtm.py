"""Qualisys Track Manager (QTM) TSV exports of 3D data: an own parser with strict checks.

A QTM export starts with ``KEY<TAB>value`` header lines (``NO_OF_FRAMES``,
``NO_OF_MARKERS``, ``FREQUENCY``, ``MARKER_NAMES`` with one name per cell, ...),
optionally followed by a column header line (``Frame  Time  <name> X  <name> Y ...``)
and then one data row per frame: the frame number and time when exported, then
``x y z`` per marker, in millimetres (QTM's unit for 3D data). A missing marker is
read as a gap whether it is written ``nan`` (as in the shipped export), as empty
cells, or as ``0 0 0`` (older QTM versions).
"""

from __future__ import annotations

import math
import re

import numpy as np

from ...errors import RecordingError
from .markers import Markers, unit_scale

#: the unit QTM writes 3D positions in (its TSV export declares none)
QTM_UNITS = "mm"
#: header keys a 3D export must have
REQUIRED = ("NO_OF_MARKERS", "FREQUENCY", "MARKER_NAMES")
_KEY = re.compile(r"[A-Z][A-Z0-9_]*")


def _header(path: str, lines: list[str]) -> tuple[dict[str, list[str]], int]:
    """The ``KEY<TAB>values`` lines at the top, and the index of the first other line."""
    header: dict[str, list[str]] = {}
    i = 0
    for i, line in enumerate(lines):
        key, _, rest = line.partition("\t")
        if not _KEY.fullmatch(key):
            break
        if key in header:
            raise RecordingError(f"{path}: QTM header line {i + 1}: {key} given twice")
        header[key] = rest.split("\t") if rest else []
    else:
        i = len(lines)
    if "NO_OF_FRAMES" not in header and "MARKER_NAMES" not in header:
        raise RecordingError(f"{path}: not a Qualisys (QTM) TSV export (no NO_OF_FRAMES or MARKER_NAMES header line)")
    missing = [k for k in REQUIRED if k not in header]
    if missing:
        raise RecordingError(f"{path}: QTM header has no {' and no '.join(missing)} line")
    return header, i


def _single(path: str, header: dict[str, list[str]], key: str, kind: type) -> float | int:
    vals = [v for v in header[key] if v.strip()]
    try:
        if len(vals) != 1:
            raise ValueError
        x = kind(vals[0].strip())
    except ValueError:
        raise RecordingError(f"{path}: QTM header {key} is {' '.join(header[key])!r}, not one "
                             f"{'integer' if kind is int else 'number'}") from None
    return x


def _cell(text: str) -> float:
    t = text.strip()
    return float(t) if t else math.nan


def read_qtm(path: str, units: str | None) -> Markers:
    """Every marker of a QTM TSV export of 3D data, in metres.

    Parameters
    ----------
    path : str
    units : str or None
        Overrides QTM's unit for 3D data, millimetres (:data:`QTM_UNITS`).

    Returns
    -------
    Markers
        Positions by marker name, in the file's order; a marker missing in a frame
        (``nan``, an empty cell or ``0 0 0``) is NaN there.

    Raises
    ------
    RecordingError
        If the file is not a QTM export of 3D data or is malformed: a header key
        missing or not a number (``NO_OF_MARKERS``, ``FREQUENCY``), a marker count
        other than the names', columns that do not match the markers, a cell that is
        not a number, fewer or more rows than ``NO_OF_FRAMES`` (a truncated file),
        frame numbers or times that do not follow the frequency. The one-line
        message names the file and, for a bad row, its line.

    Examples
    --------
    The DFKI reaching recording shipped with the project (path from the
    repository's root): 21 markers at 100 Hz, in metres.

    >>> m = read_qtm("resources/mocap/DFKI_hand_embodiment_recording.tsv", None)
    >>> m.n_frames, m.fs, list(m.positions)[:3]
    (6000, 100.0, ['hand_top', 'hand_left', 'hand_right'])
    """
    try:
        with open(path, encoding="utf-8-sig", errors="strict") as fh:
            lines = fh.read().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise RecordingError(f"{path}: cannot read QTM TSV file ({exc})") from None
    header, first = _header(path, lines)
    included = " ".join(header.get("DATA_INCLUDED", ["3D"])).strip()
    if included.upper() != "3D":
        raise RecordingError(f"{path}: QTM export of {included!r} data; only 3D marker exports are read")
    n_markers = _single(path, header, "NO_OF_MARKERS", int)
    fs = _single(path, header, "FREQUENCY", float)
    if not (math.isfinite(fs) and fs > 0):
        raise RecordingError(f"{path}: QTM header FREQUENCY {fs!r} is not a positive rate")
    names = [s.strip() for s in header["MARKER_NAMES"]]
    while names and not names[-1]:
        names.pop()
    if n_markers < 1 or len(names) != n_markers:
        raise RecordingError(f"{path}: QTM header says NO_OF_MARKERS {n_markers}, MARKER_NAMES has {len(names)} names")
    if "" in names or len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise RecordingError(f"{path}: QTM MARKER_NAMES has {'an empty name' if '' in names else 'duplicates'}"
                             f"{': ' + ', '.join(dup) if dup else ''}")
    n_frames = _single(path, header, "NO_OF_FRAMES", int) if "NO_OF_FRAMES" in header else None

    # the column header line (QTM 2.x and later), else the data start at once
    lead = 0  # columns before the markers: Frame and/or Time
    time_col = frame_col = None
    body = first
    if first < len(lines) and lines[first].strip():
        cols = [c.strip() for c in lines[first].split("\t")]
        try:
            _cell(cols[0])
        except ValueError:  # a column header line
            body = first + 1
            lead = next((j for j, c in enumerate(cols) if c.endswith(" X")), len(cols))
            extra = [c.lower() for c in cols[:lead]]
            frame_col = extra.index("frame") if "frame" in extra else None
            time_col = extra.index("time") if "time" in extra else None
            want = [f"{nm} {ax}" for nm in names for ax in "XYZ"]
            got = [c for c in cols[lead:] if c]
            if got != want:
                bad = next((f"{g!r} where {w!r} was expected" for g, w in zip(got, want) if g != w),
                           f"{len(got)} marker columns for {n_markers} markers ({3 * n_markers} expected)")
                raise RecordingError(f"{path}: QTM column header line {first + 1}: {bad}")
    width = None if body == first else lead + 3 * n_markers

    rows = []
    for ln, line in enumerate(lines[body:], start=body + 1):
        if not line.strip():
            continue
        parts = line.split("\t")
        if width is None:  # no column header: Frame and Time are there when two extra columns are
            if len(parts) in (3 * n_markers + 2, 3 * n_markers + 3):
                width, lead, frame_col, time_col = 3 * n_markers + 2, 2, 0, 1
            else:
                width = 3 * n_markers
        if len(parts) == width + 1 and not parts[-1].strip():  # a trailing tab
            parts = parts[:-1]
        if len(parts) != width:
            raise RecordingError(f"{path}: line {ln} has {len(parts)} columns, {width} expected "
                                 f"({n_markers} markers{' after Frame and Time' if lead else ''}; truncated?)")
        try:
            vals = [_cell(p) for p in parts]
        except ValueError:
            j = next(j for j, p in enumerate(parts) if not _is_number(p))
            what = (f"marker {names[(j - lead) // 3]} {'XYZ'[(j - lead) % 3]}" if j >= lead
                    else ("Frame" if j == frame_col else "Time" if j == time_col else f"column {j + 1}"))
            raise RecordingError(f"{path}: line {ln}, {what}: {parts[j].strip()!r} is not a number") from None
        rows.append(vals)
    if n_frames is not None and len(rows) != n_frames:
        raise RecordingError(f"{path}: QTM header says NO_OF_FRAMES {n_frames}, the file has {len(rows)} data rows"
                             f"{' (truncated?)' if len(rows) < n_frames else ''}")
    if len(rows) < 2:
        raise RecordingError(f"{path}: no data rows" if not rows else f"{path}: only one data row")
    A = np.asarray(rows, dtype=float)
    if np.isinf(A).any():
        r, c = np.argwhere(np.isinf(A))[0]
        raise RecordingError(f"{path}: line {body + 1 + int(r)}: an infinite value in column {int(c) + 1}")
    if frame_col is not None:
        step = np.diff(A[:, frame_col])
        if not np.isfinite(A[:, frame_col]).all() or np.any(step != 1):
            k = int(np.flatnonzero(~(step == 1))[0]) if np.any(~(step == 1)) else 0
            raise RecordingError(f"{path}: the Frame column does not count up by one (at data row {k + 2})")
    if time_col is not None:
        t = A[:, time_col]
        dt = np.diff(t)
        # QTM rounds times to 5 decimals: allow that, and a rate written with few digits
        ok = np.isfinite(dt) & (np.abs(dt * fs - 1.0) <= max(2e-5 * fs, 1e-3))
        if not np.isfinite(t).all() or not ok.all():
            k = int(np.flatnonzero(~ok)[0]) if not ok.all() else 0
            raise RecordingError(f"{path}: the Time column does not step by 1/FREQUENCY = {1.0 / fs:.6g} s "
                                 f"(at data row {k + 2})")
    k = unit_scale(units, path, QTM_UNITS)
    P = A[:, lead:]
    pos = {}
    for i, name in enumerate(names):
        X = P[:, 3 * i: 3 * i + 3] * k
        X[(X == 0).all(axis=1)] = np.nan  # older QTM writes a missing marker as 0 0 0
        pos[name] = X
    return Markers(pos, fs, path)


def _is_number(text: str) -> bool:
    try:
        _cell(text)
    except ValueError:
        return False
    return True
