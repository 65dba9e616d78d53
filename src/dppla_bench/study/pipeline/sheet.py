"""The recordings sheet: one TSV row per recording, validated by a schema.

The study's recordings come from the sheet named by the config key
``recordings_sheet`` (``config/recordings.tsv``), as in other Snakemake workflows'
``config/samples.tsv``: a header line of column names, one row per recording,
``#`` comment lines, an empty cell for an unset value, and ``a;b`` for a list (the
midpoint of two markers; the three markers of a body frame). Each row is checked
against ``workflow/schemas/recordings.schema.yaml``, and an error names the
sheet's line, the recording and the column. :func:`entry` turns a row into the
same recording entry as one written in the config's ``recordings:`` list, so
that where a recording is listed changes nothing downstream.

:func:`draft` writes a first sheet for a folder of recordings (``dppla-bench
sheet DIR``): it reads each file's marker or joint names, its rate and frame
count, and guesses the end-point (wrist or hand) and the origin (shoulder),
right side first, listing what it could not guess.
"""

from __future__ import annotations

import copy
import csv
import difflib
import io
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import jsonschema
import numpy as np
import yaml

from ...errors import DpplaError, InputError

#: the sheet's columns, in the order a written sheet has them
COLUMNS = ("name", "file", "endpoint", "origin", "units", "axes", "stretch", "max_gap_s", "role", "compress",
           "skeleton", "reason", "rate", "frames", "subject", "licence")
#: the roles of a recording in the analysis plan (:func:`dppla_bench.study.claims.plan.load_plan`): a unit
#: of the domain (the paper's tallies), a control, a stress case (judged on its own, outside the
#: tallies), another unit (a check, e.g. simulated gaps, outside the tallies), or excluded (not run)
ROLES = ("domain", "control", "stress", "other", "excluded")
#: the values of an empty cell (the schema's defaults; a drafted sheet writes them)
DEFAULTS = {"role": "domain", "compress": "yes", "skeleton": "no"}
#: columns a sheet must have (a name may be left empty: the file's name is taken)
REQUIRED = ("file", "endpoint", "origin")
#: columns whose cells may hold a list (``a;b``)
LISTS = ("endpoint", "origin", "axes")
#: a row's column -> the key of the config's recording entry (the study reads these)
ENTRY = {"name": "name", "file": "file", "endpoint": "endpoint", "origin": "origin", "units": "units",
         "axes": "axes", "stretch": "frames", "max_gap_s": "max_gap_s"}
#: recordings the readers know (``.tsv``: a Qualisys Track Manager export)
SUFFIXES = (".c3d", ".trc", ".bvh", ".tsv")
SEPARATOR = ";"


@lru_cache(maxsize=1)
def schema_path() -> Path:
    """``workflow/schemas/recordings.schema.yaml`` of the project (beside the package's
    ``src/``), or of the working directory (a copy of the workflow).

    Returns
    -------
    Path

    Raises
    ------
    InputError
        If neither holds it.
    """
    rel = Path("workflow", "schemas", "recordings.schema.yaml")
    for root in (Path(__file__).resolve().parents[4], Path.cwd()):
        if (root / rel).is_file():
            return root / rel
    raise InputError(f"the sheet's schema {rel} was found neither beside the package nor in {Path.cwd()}")


@lru_cache(maxsize=4)
def _schema(path: str) -> dict[str, Any]:
    with open(path) as fh:
        return yaml.safe_load(fh)


def load_schema(path: str | os.PathLike | None = None) -> dict[str, Any]:
    """The JSON Schema of one typed row.

    Parameters
    ----------
    path : path-like, optional
        Default :func:`schema_path`.

    Returns
    -------
    dict
    """
    return copy.deepcopy(_schema(os.fspath(path or schema_path())))


def _where(source: str, line: int, name: str | None, column: str) -> str:
    who = f" ({name})" if name else ""
    return f"{source}, line {line}{who}, column {column}"


def _number(text: str, kind: type, where: str) -> float | int:
    try:
        return kind(text)
    except ValueError:
        what = "an integer" if kind is int else "a number"
        raise InputError(f"{where}: {text!r} is not {what}") from None


def parse_cell(column: str, text: str, where: str) -> Any:
    """The typed value of one cell (before the schema's checks).

    Parameters
    ----------
    column : str
        One of :data:`COLUMNS`.
    text : str
        The cell, as written.
    where : str
        Named in errors (the sheet, line, recording and column).

    Returns
    -------
    object
        None for an empty cell; a list for ``a;b`` in a list column; ``[start, stop]``
        for a stretch ``start:stop``; numbers for ``max_gap_s``, ``rate``, ``frames``.

    Raises
    ------
    InputError
        If the cell cannot be read as its column's type.
    """
    text = text.strip()
    if not text:
        return None
    if column in LISTS and SEPARATOR in text:
        parts = [p.strip() for p in text.split(SEPARATOR)]
        if not all(parts):
            raise InputError(f"{where}: empty name in the list {text!r} (names separated by {SEPARATOR!r})")
        return parts
    if column == "stretch":
        m = re.fullmatch(r"(\d+)\s*:\s*(\d+)", text)
        if not m:
            raise InputError(f"{where}: {text!r} is not start:stop (frames, 0-based, stop excluded)")
        start, stop = int(m[1]), int(m[2])
        if start >= stop:
            raise InputError(f"{where}: {text!r} is empty (start must be below stop)")
        return [start, stop]
    if column in DEFAULTS:
        return text.lower()
    if column in ("max_gap_s", "rate"):
        return _number(text, float, where)
    if column == "frames":
        return _number(text, int, where)
    return text


def default_name(file: str) -> str:
    """A gesture name from a file's path: its stem, other characters than letters,
    digits and ``_`` replaced by ``_``.

    Parameters
    ----------
    file : str

    Returns
    -------
    str

    Examples
    --------
    >>> default_name("trial 01/60-09_scaled.bvh")
    'trial_01_60_09_scaled'
    """
    stem = os.path.splitext(file)[0]
    return re.sub(r"[^A-Za-z0-9_]", "_", stem).strip("_") or "recording"


def _schema_error(exc: jsonschema.ValidationError, row: Mapping[str, Any], schema: Mapping[str, Any],
                  source: str, line: int) -> InputError:
    path = list(exc.absolute_path)
    if path:
        column = str(path[0])
    elif exc.validator == "required":
        column = re.findall(r"'(\w+)'", exc.message)[0]
    else:
        column = "?"
    where = _where(source, line, row.get("name"), column)
    about = schema.get("properties", {}).get(column, {}).get("description", "")
    if exc.validator == "required":
        return InputError(f"{where}: empty, and every row needs one ({about})")
    if exc.validator in ("oneOf", "anyOf"):
        return InputError(f"{where}: {row.get(column)!r} is not valid ({about})")
    return InputError(f"{where}: {exc.message} ({about})")


def _rows(text: str, source: str) -> Iterable[tuple[int, list[str]]]:
    for line, cells in enumerate(csv.reader(io.StringIO(text), delimiter="\t"), start=1):
        if not cells or not "".join(cells).strip() or cells[0].lstrip().startswith("#"):
            continue
        yield line, cells


def parse_sheet(text: str, source: str = "sheet",
                schema: Mapping[str, Any] | None = None) -> list[dict[str, Any]]:
    """The typed, validated rows of a sheet's text.

    Parameters
    ----------
    text : str
        The TSV text.
    source : str
        Named in errors (the sheet's path).
    schema : mapping, optional
        The row schema (default :func:`load_schema`).

    Returns
    -------
    list of dict
        One per row: every column of :data:`COLUMNS` (None where empty) and
        ``line``, the row's 1-based line in the file.

    Raises
    ------
    InputError
        Naming the line, the recording and the column: an unknown or missing
        column, a cell of the wrong type, a value the schema rejects, a name used
        twice, a sheet without rows.
    """
    schema = load_schema() if schema is None else schema
    rows = _rows(text, source)
    try:
        head_line, header = next(rows)
    except StopIteration:
        raise InputError(f"{source}: no header line (columns {', '.join(COLUMNS)})") from None
    header = [h.strip() for h in header]
    for col in header:
        if col not in COLUMNS:
            close = difflib.get_close_matches(col, COLUMNS, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise InputError(f"{source}, line {head_line}: unknown column {col!r}{hint} "
                             f"(columns: {', '.join(COLUMNS)})")
    missing = [c for c in REQUIRED if c not in header]
    if missing or len(set(header)) != len(header):
        what = f"no column {', '.join(missing)}" if missing else "a column named twice"
        raise InputError(f"{source}, line {head_line}: {what} (the header names {', '.join(header)})")
    validator = jsonschema.Draft202012Validator(schema)
    out, seen = [], {}
    for line, cells in rows:
        if len(cells) > len(header):
            raise InputError(f"{source}, line {line}: {len(cells)} cells for {len(header)} columns "
                             "(a tab inside a value?)")
        raw = dict(zip(header, cells + [""] * (len(header) - len(cells))))
        name = raw.get("name", "").strip() or None
        row = {c: parse_cell(c, raw.get(c, ""), _where(source, line, name, c)) for c in COLUMNS}
        if row["name"] is None and row["file"] is not None:
            row["name"] = default_name(row["file"])
        row.update({c: v for c, v in DEFAULTS.items() if row[c] is None})
        typed = {k: v for k, v in row.items() if v is not None or k not in REQUIRED + ("name",)}
        errors = sorted(validator.iter_errors(typed), key=lambda e: [str(p) for p in e.absolute_path])
        if errors:
            raise _schema_error(errors[0], typed, schema, source, line)
        if row["name"] in seen:
            raise InputError(f"{_where(source, line, row['name'], 'name')}: the name is also on line "
                             f"{seen[row['name']]} (names must be unique)")
        seen[row["name"]] = line
        out.append(row | {"line": line})
    if not out:
        raise InputError(f"{source}: no recordings (only a header line)")
    return out


@lru_cache(maxsize=8)
def _read(path: str, shown: str, mtime_ns: int, size: int, schema: str) -> tuple[dict[str, Any], ...]:
    with open(path, newline="") as fh:
        text = fh.read()
    return tuple(parse_sheet(text, shown, _schema(schema)))


def read_sheet(path: str | os.PathLike) -> list[dict[str, Any]]:
    """The typed, validated rows of a sheet file (:func:`parse_sheet`), read once
    while the file is unchanged.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    list of dict
        As :func:`parse_sheet` (do not change the values in place: they are shared).

    Raises
    ------
    InputError
        If the file is missing, or as :func:`parse_sheet`.
    """
    path = os.fspath(path)
    try:
        st = os.stat(path)
    except OSError:
        raise InputError(f"recordings_sheet: {path} not found") from None
    rows = _read(os.path.abspath(path), path, st.st_mtime_ns, st.st_size, str(schema_path()))
    return [dict(r) for r in rows]  # the values are shared: entry() copies them


def entry(row: Mapping[str, Any]) -> dict[str, Any]:
    """The config's recording entry of a row (``stretch`` is the entry's ``frames``).

    Parameters
    ----------
    row : mapping
        A typed row.

    Returns
    -------
    dict
        ``name, file, endpoint, origin, units, axes, frames, max_gap_s``: the entry a
        ``recordings:`` item of the config becomes once validated.
    """
    return {key: copy.deepcopy(row.get(col)) for col, key in ENTRY.items()}


def _cell(value: Any) -> str:
    """A typed value as a sheet's cell (str): None empty, lists joined by ``;``,
    numbers in their shortest form."""
    if value is None:
        return ""
    if isinstance(value, (list, tuple)):
        return SEPARATOR.join(map(str, value))
    if isinstance(value, float):
        return f"{value:.10g}"
    return str(value)


def format_sheet(rows: Sequence[Mapping[str, Any]], comments: Sequence[str] = ()) -> str:
    """A sheet's text: comment lines, the header, one line per row.

    Parameters
    ----------
    rows : sequence of mappings
        Typed rows (the stretch as ``[start, stop]``).
    comments : sequence of str
        Written first, each after ``# ``.

    Returns
    -------
    str
    """
    out = io.StringIO()
    for c in comments:
        out.write(f"# {c}\n" if c else "#\n")
    w = csv.writer(out, delimiter="\t", lineterminator="\n")
    w.writerow(COLUMNS)
    for r in rows:
        cells = [_cell(r.get(c)) for c in COLUMNS]
        if r.get("stretch") is not None:
            cells[COLUMNS.index("stretch")] = "{}:{}".format(*r["stretch"])
        w.writerow(cells)
    return out.getvalue()


def segments(rows: Sequence[Mapping[str, Any]], length_s: float,
             hop_s: float | None = None) -> list[dict[str, Any]]:
    """Rows cutting each recording into segments: a corpus of short recordings.

    Parameters
    ----------
    rows : sequence of mappings
        Typed rows with a ``rate`` and ``frames`` (or a ``stretch``, whose frames are
        cut).
    length_s : float
        Length of a segment (s).
    hop_s : float, optional
        From one segment's start to the next (default ``length_s``: no overlap).

    Returns
    -------
    list of dict
        One row per segment, ``<name>_<k>`` with its ``stretch``, the other columns
        kept (no ``line``).

    Raises
    ------
    InputError
        If a row has no rate or no frames.

    Examples
    --------
    >>> rows = [{"name": "a", "rate": 10.0, "frames": 50, "stretch": None}]
    >>> [r["stretch"] for r in segments(rows, 2.0, 1.5)]
    [[0, 20], [15, 35], [30, 50]]
    """
    out = []
    for r in rows:
        if not r.get("rate") or not (r.get("frames") or r.get("stretch")):
            raise InputError(f"recording {r.get('name')!r}: segments need its rate and frames")
        start, stop = r["stretch"] if r.get("stretch") else (0, r["frames"])
        n, hop = round(length_s * r["rate"]), round((hop_s or length_s) * r["rate"])
        for k, a in enumerate(range(start, stop - n + 1, hop)):
            seg = {c: copy.deepcopy(v) for c, v in r.items() if c != "line"}
            out.append(seg | {"name": f"{r['name']}_{k:02d}", "stretch": [a, a + n]})
    return out


# -- drafting a sheet from a folder ------------------------------------------------------

#: end-point names (regular expressions on the name without its subject prefix, in upper
#: case, without separators), best first; a group of two means their midpoint. ``{S}`` is
#: the side's letter, ``{W}`` its word. The wrist markers, the styloids (r radial, u ulnar;
#: ISB's RS and US), then wrist and hand joints or markers.
ENDPOINT_SIDED: tuple[tuple[str, ...], ...] = (
    ("{S}WRA", "{S}WRB"), ("{S}STYLR(AD)?", "{S}STYLU(LN)?"), ("{S}RS", "{S}US"),
    ("{S}WRI(ST)?|WRIST{S}|{W}WRIST|WRIST{W}",), ("{S}HAND|HAND{S}|{W}HAND|HAND{W}",),
)
#: end-point names that name no side (tried after the right side, before the left)
ENDPOINT_NEUTRAL: tuple[tuple[str, ...], ...] = (
    ("STYLR(AD)?", "STYLU(LN)?"), ("RS", "US"), ("WRIST",), ("HAND",),
)
#: origin names, as :data:`ENDPOINT_SIDED`: acromion markers, shoulder markers, then the
#: upper-arm joint (a skeleton's "shoulder" joint is often the clavicle's) and shoulder joints
ORIGIN_SIDED: tuple[tuple[str, ...], ...] = (
    ("{S}ACRO[A-Z]*|ACRO[A-Z]*{S}|{W}ACROMION",), ("{S}SHO",), ("{S}AC",),
    ("UPPERARM{S}|{S}UPPERARM|{W}UPPERARM|{W}ARM",),
    ("{S}SHLDR|{S}SHOULDER|SHOULDER{S}|{W}SHOULDER|SHOULDER{W}",),
)
ORIGIN_NEUTRAL: tuple[tuple[str, ...], ...] = (("ACRO(TIP|MION)?",), ("AC",), ("SHOULDER",))
#: the sides, right first
SIDES = ({"S": "R", "W": "RIGHT"}, {"S": "L", "W": "LEFT"})


def _norm(name: str) -> str:
    """A name as compared: without its subject prefix (``Derrick:``), in upper case,
    without separators (``Hand_R`` -> ``HANDR``)."""
    return re.sub(r"[^A-Z0-9]", "", name.rsplit(":", 1)[-1].upper())


def _groups(role: str) -> Iterable[tuple[str, ...]]:
    sided, neutral = {"endpoint": (ENDPOINT_SIDED, ENDPOINT_NEUTRAL),
                      "origin": (ORIGIN_SIDED, ORIGIN_NEUTRAL)}[role]
    for side in SIDES:
        yield from (tuple(p.format(**side) for p in g) for g in sided)
        if side is SIDES[0]:
            yield from neutral


def guess_marker(names: Sequence[str], role: str) -> str | list[str] | None:
    """The end-point (``role="endpoint"``: wrist or hand) or origin (``"origin"``:
    shoulder) among a recording's marker or joint names, right side first.

    Parameters
    ----------
    names : sequence of str
        The names in the file (subject prefixes such as ``Derrick:`` allowed).
    role : {"endpoint", "origin"}

    Returns
    -------
    str, list of str or None
        One name, the two names whose midpoint is meant (a wrist marker pair, the
        two styloids), or None when no name fits.

    Examples
    --------
    >>> guess_marker(["Derrick:RSHO", "Derrick:RWRA", "Derrick:RWRB", "Derrick:LWRA"], "endpoint")
    ['Derrick:RWRA', 'Derrick:RWRB']
    >>> guess_marker(["hip", "rCollar", "rShldr", "rHand", "lShldr"], "origin")
    'rShldr'
    >>> guess_marker(["BodyL:HandL", "BodyL:AcromionL"], "origin")
    'BodyL:AcromionL'
    >>> guess_marker(["a", "b"], "origin") is None
    True
    """
    normed = [_norm(n) for n in names]
    for group in _groups(role):
        found = []
        for pattern in group:
            rx = re.compile(pattern)
            hit = next((n for n, m in zip(names, normed) if rx.fullmatch(m) and n not in found), None)
            if hit is None:
                break
            found.append(hit)
        else:
            return found[0] if len(found) == 1 else found
    return None


#: shoulder-to-hand distances (m) taken as plausible when guessing a BVH file's unit
#: (generic skeletons have short arms: 0.24 m in the shipped BVH files)
ARM_M = (0.1, 1.2)
#: units tried, in this order (metric first: 24 could be cm or inches)
UNIT_ORDER = ("m", "cm", "mm", "in", "dm")


def guess_units(distance: float) -> str | None:
    """The first unit of :data:`UNIT_ORDER` that makes a median end-point-to-origin
    distance an arm's (within :data:`ARM_M`).

    Parameters
    ----------
    distance : float
        The distance in the file's own numbers.

    Returns
    -------
    str or None
        None when no unit does.

    Examples
    --------
    >>> guess_units(23.9), guess_units(0.24), guess_units(610.0), guess_units(1e6)
    ('cm', 'm', 'mm', None)
    """
    from ...data.gestures.markers import UNITS

    return next((u for u in UNIT_ORDER if ARM_M[0] <= distance * UNITS[u] <= ARM_M[1]), None)


@dataclass
class Draft:
    """A drafted sheet: its rows, and per file what could not be guessed or needs a look."""

    rows: list[dict[str, Any]] = field(default_factory=list)
    unguessed: dict[str, str] = field(default_factory=dict)
    notes: dict[str, list[str]] = field(default_factory=dict)


def _point(positions, spec):
    names = [spec] if isinstance(spec, str) else spec
    return np.mean([positions[n] for n in names], axis=0)


def _longest_gap(x: np.ndarray) -> int:
    bad = np.isnan(x).any(axis=1)
    if not bad.any():
        return 0
    edges = np.diff(np.concatenate([[0], bad.astype(np.int8), [0]]))
    return int((np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1)).max())


def draft_row(path: str | os.PathLike, file: str,
              max_gap_s: float = 0.1) -> tuple[dict[str, Any], str | None, list[str]]:
    """One drafted row for a recording.

    Parameters
    ----------
    path : path-like
        The file.
    file : str
        Its path inside the folder (the row's ``file``).
    max_gap_s : float
        Longer gaps in the guessed markers are noted (the study's default 0.1 s).

    Returns
    -------
    row : dict
        Typed row: name, file, the guessed endpoint and origin (None if not
        guessed), units (BVH: guessed from the arm's length), rate and frames as read.
    unguessed : str or None
        What could not be guessed, or None.
    notes : list of str
        Guesses to check (a BVH unit, gaps in the markers).
    """
    from ...data.gestures import read_markers

    suffix = os.path.splitext(file)[1].lower()
    markers = read_markers(path, units="m" if suffix == ".bvh" else None)
    names = list(markers.positions)
    row: dict[str, Any] = dict.fromkeys(COLUMNS) | DEFAULTS
    row.update(name=default_name(file), file=file, rate=round(float(markers.fs), 3), frames=markers.n_frames)
    row["endpoint"], row["origin"] = guess_marker(names, "endpoint"), guess_marker(names, "origin")
    missing = [role for role in ("endpoint", "origin") if row[role] is None]
    notes: list[str] = []
    if missing:
        shown = ", ".join(names[:12]) + (f", ... ({len(names)} names)" if len(names) > 12 else "")
        return row, f"no {' and no '.join(missing)} among {shown}", notes
    e, o = _point(markers.positions, row["endpoint"]), _point(markers.positions, row["origin"])
    if suffix == ".bvh":
        dist = float(np.nanmedian(np.linalg.norm(e - o, axis=1)))
        row["units"] = guess_units(dist)
        if row["units"] is None:
            return row, (f"no units (BVH declares none): the end-point's median distance to the origin, "
                         f"{dist:.3g} in the file's numbers, is no arm's in m, cm, mm or in"), notes
        notes.append(f"units {row['units']} guessed from the end-point's median distance to the origin "
                     f"({dist:.3g} in the file's numbers)")
        chest = [n for n in names if n.lower() == "chest"]
        if chest:
            row["axes"] = chest[0]
    gap = max(_longest_gap(e), _longest_gap(o))
    if gap > max_gap_s * markers.fs:
        notes.append(f"gaps of up to {gap} frames ({gap / markers.fs:.2f} s) in the end-point or origin: "
                     "set stretch or max_gap_s")
    return row, None, notes


def draft(folder: str | os.PathLike, *, recursive: bool = True, max_gap_s: float = 0.1) -> Draft:
    """A first sheet for every C3D, TRC and BVH file of a folder.

    Parameters
    ----------
    folder : path-like
        The folder (the study's ``data_dir``); the rows' files are relative to it.
    recursive : bool
        Also look in subfolders.
    max_gap_s : float
        As in :func:`draft_row`.

    Returns
    -------
    Draft
        Rows in file order (names made unique), what could not be guessed (by
        file), and notes.

    Raises
    ------
    InputError
        If the folder is missing or holds no recordings.
    """
    root = Path(folder)
    if not root.is_dir():
        raise InputError(f"{folder}: no such folder")
    found = sorted(p for p in (root.rglob("*") if recursive else root.iterdir())
                   if p.is_file() and p.suffix.lower() in SUFFIXES)
    if not found:
        raise InputError(f"{folder}: no C3D, TRC or BVH files{' (subfolders included)' if recursive else ''}")
    out, names = Draft(), set()
    for p in found:
        rel = p.relative_to(root).as_posix()
        try:
            row, unguessed, notes = draft_row(p, rel, max_gap_s)
        except DpplaError as exc:
            out.unguessed[rel] = f"not readable: {exc}"
            continue
        base, k = row["name"], 2
        while row["name"] in names:
            row["name"], k = f"{base}_{k}", k + 1
        names.add(row["name"])
        out.rows.append(row)
        if unguessed:
            out.unguessed[rel] = unguessed
        if notes:
            out.notes[rel] = notes
    return out
