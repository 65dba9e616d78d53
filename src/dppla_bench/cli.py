"""dppla-bench: optimal key postures (targets) of your own recordings, and their reconstruction.

Bad input exits with status 2 and one line naming the problem (and the option to
change); progress goes to stderr once a run has taken more than about 2 seconds, each
step with the time it took.
"""

import argparse
import math
import os
import re
import sys
import threading
import time
import warnings
from collections.abc import Callable, Sequence

import numpy as np

from .errors import DpplaError, InputError

EXAMPLES = """examples:
  dppla-bench targets "my serve.c3d" --endpoint RWRA --origin RSHO --rate 0.9 --out keys.csv
  dppla-bench targets reach.npy --max-error 0.002 --curve bezier --out keys.json
  dppla-bench targets reach.npy --max-error 0.005 --error-norm max --out keys.csv
  dppla-bench targets walk.bvh --endpoint all --origin hip --units cm --rate 0.95 --curve hermite --out keys.gltf
  dppla-bench targets walk.bvh --endpoint all --origin hip --units cm --rate 0.95 --curve bezier --out keys.blend
  dppla-bench targets trial.tsv --endpoint hand_right --origin right_shoulder --rate 0.9 --out keys.csv
  dppla-bench reconstruct walk.bvh --endpoint rHand --origin rShldr --units cm --rate 0.95 \\
      --curve hermite --frames 100 900 --out recon.csv
  dppla-bench reconstruct "my serve.c3d" --endpoint all --origin RSHO --rate 0.9 --out recon.c3d

Lengths are in metres (recordings are converted; arrays are scaled by --units).
A .blend (Blender F-curves, the handles DPPLA chose) and the glTF route into Blender with
the tangents Blender 4.2's importer drops need bpy (pip install "dppla-bench[peers]", or make):
  python -m dppla_bench.keys.blender_import keys.gltf keys.blend
"""
SHEET_EXAMPLE = """example:
  dppla-bench sheet /data/mocap --out config/my_recordings.tsv
  snakemake --cores all --config data_dir=/data/mocap recordings_sheet=config/my_recordings.tsv

Check every row: the guesses take the right side first, and an empty endpoint or origin
(listed on stderr) must be filled in before the study accepts the sheet.
"""
#: --units: metres per unit (the recordings' readers accept the same)
UNIT_M = {"m": 1.0, "dm": 0.1, "cm": 0.01, "mm": 0.001, "in": 0.0254}
#: --fs above this is refused before anything is read or allocated (motion capture: up to a few kHz)
FS_MAX = 10_000.0
#: --max-gap above this (seconds) is refused
MAX_GAP_MAX = 60.0
#: frame numbers above this (--frames) are refused
FRAMES_MAX = 10**9
RECORDINGS = (".c3d", ".trc", ".bvh", ".tsv")
GLTF = (".gltf", ".glb")
BLEND = (".blend",)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, status 2 (argparse prints the usage too)
        print(f"dppla-bench: error: {message}", file=sys.stderr)
        sys.exit(2)


def _parser():
    from .keys.error_bounded import ERROR_NORMS
    from .keys.reconstruct import CURVES
    from .keys.selection import METHODS
    from .methods import exact_method

    p = _Parser(prog="dppla-bench", description=__doc__.splitlines()[0], epilog=EXAMPLES,
                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True, metavar="{targets,reconstruct,sheet}")
    keys = ("write the keys (targets): sample, time, position, and the Bezier handles p1, p2 (on the "
            "row of the segment's first key) or the Hermite tangents v (units per second)")
    for name, what in (("targets", keys),
                       ("reconstruct", "write the reconstruction at every sample")):
        s = sub.add_parser(name, help=what, description=what, epilog=EXAMPLES,
                           formatter_class=argparse.RawDescriptionHelpFormatter)
        s.add_argument("file", metavar="FILE", help="C3D, TRC, BVH or Qualisys (QTM) TSV recording, "
                       "or a .npy/.csv array (n, d)")
        s.add_argument("--endpoint", metavar="E", help="marker or joint followed (recordings; "
                       "names separated by ';' as in the sheet, e.g. 'RWRA;RWRB': their midpoint; 'all': every marker or joint, the whole posture)")
        s.add_argument("--origin", metavar="O", help="marker or joint subtracted (recordings), e.g. the shoulder")
        mode = s.add_mutually_exclusive_group(required=True)
        mode.add_argument("--rate", metavar="R", type=float,
                          help="compression rate in [0, 1): keep max(3, round((1 - R) n)) keys")
        mode.add_argument("--max-error", metavar="E", type=float,
                          help="error allowed (metres): the fewest keys within it (RMS per sample, or "
                          "the largest error of a sample with --error-norm max)")
        s.add_argument("--error-norm", metavar="N", choices=list(ERROR_NORMS),
                       help="the error --max-error bounds: rms (per sample, default) or max (the largest "
                       "Euclidean error of a sample; certified the fewest keys for exact linear keys)")
        s.add_argument("--max-error-kind", choices=list(ERROR_NORMS), help=argparse.SUPPRESS)  # old --error-norm
        s.add_argument("--method", metavar="M", default=exact_method(), choices=list(METHODS),
                       help=f"selection method, default {exact_method()} (exact); one of {', '.join(METHODS)}")
        s.add_argument("--curve", metavar="C", choices=list(CURVES),
                       help=f"the curve between keys, default linear; one of {', '.join(CURVES)}")
        s.add_argument("--kind", choices=list(CURVES), help=argparse.SUPPRESS)  # the old name of --curve
        s.add_argument("--units", metavar="U", choices=list(UNIT_M),
                       help="length unit of the file when it declares none (BVH) or declares it wrongly, "
                       f"or of an array's values (default m); one of {', '.join(UNIT_M)}")
        s.add_argument("--frames", metavar=("A", "B"), nargs=2, type=int,
                       help="use frames A (inclusive) to B (exclusive) only, 0-based, A < B")
        s.add_argument("--fs", metavar="HZ", type=float, default=120.0,
                       help="sampling rate: recordings are resampled to it, arrays are taken at it "
                       f"(120; at most {FS_MAX:g})")
        s.add_argument("--max-gap", metavar="S", type=float, default=0.1,
                       help=f"longest gap (s) filled by cubic interpolation (0.1; 0 to {MAX_GAP_MAX:g})")
        if name == "targets":
            outputs = (".csv or .json (columns named after the point and axis, e.g. LWRI_x; a missing "
                       "value is nan in CSV, null in JSON), or .gltf/.glb (a glTF 2.0 animation: one node "
                       "per point, LINEAR or CUBICSPLINE samplers; into Blender with its tangents: python -m "
                       "dppla_bench.keys.blender_import keys.gltf keys.blend), or .blend (Blender F-curves, "
                       "one empty per point, the Bezier handles DPPLA chose, frame = sample, scene rate --fs, "
                       "the keys' own axes; needs bpy: pip install \"dppla-bench[peers]\" or make)")
        else:
            outputs = (".csv or .json (the positions relative to --origin, at --fs), or .c3d (markers at "
                       "the recording's rate, every frame of the recording or of --frames, beside the "
                       "original; in the frame of --c3d-frame)")
            s.add_argument("--c3d-frame", choices=("lab", "origin"), default="lab",
                           help="frame of reference of a .c3d output: lab (default: the origin's own "
                           "trajectory added back, the recording's laboratory frame) or origin (relative "
                           "to --origin, as keyed); stated in the file (POINT:DESCRIPTIONS, DPPLA_BENCH:FRAME)")
        s.add_argument("--out", metavar="PATH", help=f"output {outputs} (default: CSV on stdout)")
    what = ("draft a recordings sheet (TSV, the study's recordings_sheet) for every C3D, TRC and BVH "
            "file of a folder: end-point and origin guessed from the marker or joint names, rate and "
            "frames read; lists what it could not guess")
    s = sub.add_parser("sheet", help=what, description=what, epilog=SHEET_EXAMPLE,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("folder", metavar="DIR", help="the folder of recordings (the study's data_dir)")
    s.add_argument("--out", metavar="PATH", help="the sheet (default: stdout)")
    s.add_argument("--no-recursive", dest="recursive", action="store_false", help="skip subfolders")
    s.add_argument("--max-gap", metavar="S", type=float, default=0.1,
                   help="longer gaps (s) in the guessed markers are noted (0.1, the study's max_gap_s)")
    return p


#: the old flags still accepted: (old, new, its attribute now, the default)
_RENAMED_FLAGS = (("--kind", "--curve", "curve", "linear"),
                  ("--max-error-kind", "--error-norm", "error_norm", "rms"))


def _renamed_flags(args):
    """An old flag's value under its new name (one line on stderr says so); both given is an error."""
    for old, new, dest, default in _RENAMED_FLAGS:
        was = getattr(args, old[2:].replace("-", "_"))
        if was is not None:
            if getattr(args, dest) is not None:
                raise InputError(f"give {new} only ({old} is its old name); got both")
            print(f"dppla-bench: {old} is deprecated; use {new}", file=sys.stderr)
            setattr(args, dest, was)
        elif getattr(args, dest) is None:
            setattr(args, dest, default)


def _check_args(args):
    """Every numeric option within its bounds, before anything is read or allocated."""
    def number(flag, v, lo, hi, lo_open=False, what=None):
        if v is None:
            return
        ok = math.isfinite(v) and (v > lo if lo_open else v >= lo) and v <= hi
        if not ok:
            raise InputError(f"{flag} must be {what or f'a number from {lo:g} to {hi:g}'}; got {v:g}")

    number("--max-gap", args.max_gap, 0.0, MAX_GAP_MAX, what=f"a number of seconds from 0 to {MAX_GAP_MAX:g}")
    if args.command == "sheet":
        return
    _renamed_flags(args)
    number("--fs", args.fs, 0.0, FS_MAX, lo_open=True, what=f"a rate in Hz above 0 and at most {FS_MAX:g}")
    if args.rate is not None and not (math.isfinite(args.rate) and 0 <= args.rate < 1):
        raise InputError(f"--rate must be a finite number in [0, 1) (the share of samples dropped); "
                         f"got {args.rate:g}")
    number("--max-error", args.max_error, 0.0, math.inf, what="a finite number of metres >= 0")
    if args.max_error is not None and not math.isfinite(args.max_error):
        raise InputError(f"--max-error must be a finite number of metres >= 0; got {args.max_error:g}")
    if args.frames is not None:
        a, b = args.frames
        if not 0 <= a < b <= FRAMES_MAX:
            raise InputError(f"--frames A B needs 0 <= A < B (A inclusive, B exclusive); got {a} {b}")


#: library (API) wording -> the command line's, applied to every error message shown
_CLI_WORDS = [
    (re.compile(r"; pass units= \(([^)]*)\)"), r"; give --units (one of \1)"),
    (re.compile(r"unknown length unit ('[^']*'); known:"), r"unknown length unit \1 (--units); known:"),
    (re.compile(r"frames=\((\d+), (\d+)\) outside the recording's 0\.\.(\d+)"),
     r"--frames \1 \2 outside the recording's frames 0..\3 (B at most \3)"),
    (re.compile(r"longer than max_gap_s=([^ ]+) s; choose a usable stretch with frames=\(start, stop\) "
                r"or raise max_gap_s"),
     r"longer than --max-gap \1 s; choose a usable stretch with --frames A B or raise --max-gap"),
    (re.compile(r"^X has (\d+) samples: the Hermite derivative estimate at fs=([^ ]+) Hz \(([^)]*)\) "
                r"needs at least (\d+); give V, the derivative$"),
     r"\1 samples: --curve hermite estimates the derivative at --fs \2 Hz (\3) and needs at least \4; "
     r"use --curve linear or bezier, a longer stretch (--frames) or a lower --fs"),
    (re.compile(r"The format is not standard\. If you want to ignore this error, set ignoreBadFormatting to "
                r"true:"), "The format is not standard C3D:"),
    (re.compile(r"\s*If you want to ignore this error, set ignoreBadFormatting to true:?"), ":"),
    (re.compile(r"^(.*): only (\d+) samples at ([^ ]+) Hz; at least (\d+) needed$"),
     r"\1: only \2 samples at --fs \3 Hz; at least \4 needed (a longer --frames stretch or a higher --fs)"),
    (re.compile(r"^n_samples must be an integer >= 3; got (\d+)$"),
     r"the input has \1 samples; at least 3 are needed"),
]


def cli_message(message: str) -> str:
    """An error message of the library in the command line's words (its options, not
    the API's keywords); one line.

    Parameters
    ----------
    message : str

    Returns
    -------
    str

    Examples
    --------
    >>> cli_message("walk.bvh: the file does not declare its units; pass units= (m, mm)")
    'walk.bvh: the file does not declare its units; give --units (one of m, mm)'
    """
    text = " ".join(str(message).split())
    for pattern, repl in _CLI_WORDS:
        text = pattern.sub(repl, text)
    return text


class Progress:
    """Steps on stderr once the run has lasted ``after`` seconds: each step when it starts
    (``reading x.c3d ...``) and, when the next one starts, the time it took (``reading
    x.c3d: 3.1 s``); at the end the total (``done: 12.4 s in all``)."""

    def __init__(self, after=2.0, stream=None):
        self.t0 = self.t_step = time.perf_counter()
        self.step = "starting"
        self.shown = False
        self.stream = stream
        self._done = []  # (step, seconds) of the steps finished before the first line
        self._lock = threading.Lock()
        self._timer = threading.Timer(after, self._show)
        self._timer.daemon = True
        self._timer.start()

    def _print(self, line):
        print(f"dppla-bench: {line}", file=self.stream or sys.stderr, flush=True)

    def _show(self):
        with self._lock:
            if self.shown:
                return
            self.shown = True
            for step, dt in self._done:
                self._print(f"{step}: {dt:.1f} s")
            self._print(f"{self.step} ...")

    def _finish_step(self):
        now = time.perf_counter()
        if self.step != "starting":
            if self.shown:
                self._print(f"{self.step}: {now - self.t_step:.1f} s")
            else:
                self._done.append((self.step, now - self.t_step))
        self.t_step = now

    def __call__(self, step):
        with self._lock:
            self._finish_step()
            self.step = step
            if self.shown:
                self._print(f"{step} ...")

    def done(self, quiet=False):
        """End: the last step's time and the total (nothing if ``quiet``, as before an error)."""
        self._timer.cancel()
        with self._lock:
            ended, self._ended = getattr(self, "_ended", False), True
            if self.shown and not quiet and not ended:
                self._finish_step()
                self._print(f"done: {time.perf_counter() - self.t0:.1f} s in all")


def _load(args):
    return _load_points(args)[0]


def _origin_track(args, origin, frames):
    """The origin's own trajectory at the recording's rate over ``frames`` (gaps filled as
    the loader fills them): what ``--c3d-frame lab`` adds back."""
    from .data.gestures import read_markers
    from .signals.preprocess import fill_gaps

    m = read_markers(args.file, units=args.units)
    O = np.mean([m.positions[nm] for nm in origin], axis=0)
    return fill_gaps(O[frames[0]:frames[1]], m.fs, max_gap_s=args.max_gap, channel="+".join(origin),
                     source=args.file)


def _load_points(args):
    """The trajectory, a name per point of three columns (None if d is not 3 p), the source's rate,
    and the source's frames used (start, stop) and origin names (None for an array)."""
    from .signals.preprocess import fill_gaps

    path = args.file
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    ext = os.path.splitext(path)[1].lower()
    if ext in RECORDINGS:
        if not args.endpoint or not args.origin:
            raise InputError(f"{path}: a recording needs --endpoint and --origin")
        from .data.gestures import load_recording

        split = [n.strip() for n in args.endpoint.split(";")], [n.strip() for n in args.origin.split(";")]  # as the sheet
        endpoint = "all" if split[0] == ["all"] else split[0]
        g = load_recording(path, endpoint=endpoint, origin=split[1], rate=args.fs, max_gap_s=args.max_gap,
                           units=args.units, frames=args.frames, min_samples=3)
        names = g.meta.get("names", [g.meta["endpoint"]])
        return g.X, names, float(g.meta["original_rate"]), (tuple(g.meta["frames"]), split[1])
    if ext not in (".npy", ".csv"):
        raise InputError(f"{path}: unknown file type {ext!r}; use C3D, TRC, BVH, QTM TSV, .npy or .csv")
    try:
        X = np.load(path, allow_pickle=False) if ext == ".npy" else _read_csv(path)
        X = np.asarray(X, dtype=np.float64)
    except (OSError, ValueError, TypeError) as exc:
        raise InputError(f"{path}: cannot read the array ({cli_message(str(exc).splitlines()[0])})") from None
    if X.ndim == 1:
        X = X[:, None]
    if X.ndim != 2 or X.size == 0:
        raise InputError(f"{path}: the array must be 2-D (samples, dimensions) and not empty; got shape {X.shape}")
    if args.frames is not None:
        a, b = args.frames
        if not b <= len(X):
            raise InputError(f"{path}: --frames {a} {b} outside the array's rows 0..{len(X)} (B at most {len(X)})")
        X = X[a:b]
    X = X * UNIT_M[args.units or "m"]
    X = fill_gaps(X, args.fs, max_gap_s=args.max_gap, channel="columns", source=path)
    names = [f"point_{j}" for j in range(X.shape[1] // 3)] if X.shape[1] % 3 == 0 else None
    return X, names, float(args.fs), None


def _read_csv(path):
    with warnings.catch_warnings():  # numpy's "input contained no data": an empty array, refused after
        warnings.simplefilter("ignore", UserWarning)
        try:
            return np.loadtxt(path, delimiter=",", ndmin=2)
        except ValueError:
            return np.loadtxt(path, delimiter=",", ndmin=2, skiprows=1)  # a header row


def _write(rows, header, meta, out):
    from .keys.export import write_table

    if out is not None and os.path.splitext(out)[1].lower() not in (".csv", ".json"):
        raise InputError(f"--out must end in .csv or .json; got {out!r}")
    write_table(out, rows, header, meta, stream=sys.stdout)


def run_sheet(args: argparse.Namespace, progress: Callable[[str], None]) -> None:
    """Draft a recordings sheet (``sheet DIR``): the TSV on stdout or ``--out``, what
    could not be guessed and what to check on stderr.

    Parameters
    ----------
    args : argparse.Namespace
    progress : callable
    """
    from .study.pipeline import sheet

    progress(f"reading the recordings of {args.folder}")
    d = sheet.draft(args.folder, recursive=args.recursive, max_gap_s=args.max_gap)
    comments = [f"drafted by dppla-bench sheet {args.folder}: {len(d.rows)} recordings; check every guess",
                "(right side first); fill in each empty endpoint or origin; columns and syntax:",
                "workflow/schemas/recordings.schema.yaml"]
    comments += [f"not guessed: {f}: {why}" for f, why in d.unguessed.items()]
    text = sheet.format_sheet(d.rows, comments)
    if args.out:
        from .utils import write_text

        write_text(args.out, text)
    else:
        sys.stdout.write(text)
    for f, why in d.unguessed.items():
        print(f"dppla-bench: not guessed: {f}: {why}", file=sys.stderr)
    for f, notes in d.notes.items():
        for note in notes:
            print(f"dppla-bench: check: {f}: {note}", file=sys.stderr)
    print(f"dppla-bench: {len(d.rows)} rows, {len(d.unguessed)} files not guessed"
          + (f"; wrote {args.out}" if args.out else ""), file=sys.stderr)


def _check_out(args, ext, points, d):
    """The output's type fits the command and the trajectory (checked before any work)."""
    if args.out is None or ext in (".csv", ".json"):
        return
    allowed = GLTF + BLEND if args.command == "targets" else (".c3d",)
    if ext not in allowed:
        raise InputError(f"--out must end in .csv, .json or {' or '.join(allowed)} for {args.command}; "
                         f"got {args.out!r}")
    if points is None:
        raise InputError(f"--out {ext} needs points of three coordinates (x, y, z); the array has d = {d} columns")
    if ext in BLEND:
        from .keys.blend import GET_BPY, BlenderUnavailable, bpy_available

        if not bpy_available():
            raise BlenderUnavailable(f"--out {ext} needs bpy (Blender as a Python module), which cannot be "
                                     f"imported here: {GET_BPY}")


def run(args: argparse.Namespace, progress: Callable[[str], None]) -> None:
    """Run one parsed ``targets`` or ``reconstruct`` command and write its output.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (see ``dppla-bench --help``).
    progress : callable
        Called with one short line per stage.

    Raises
    ------
    InputError
        If ``--max-error`` is negative or the input cannot be used.
    """
    from .keys.reconstruct import make_keys, reconstruct
    from .keys.selection import budget, choose_targets
    from .methods import kernels_cached

    progress(f"reading {args.file}")
    X, points, source_rate, source = _load_points(args)
    n, d = X.shape
    ext = os.path.splitext(args.out or "")[1].lower()
    _check_out(args, ext, points, d)
    if n < 3:
        raise InputError(f"{args.file}: {n} samples; at least 3 are needed")
    M = budget(n, args.rate) if args.rate is not None else None
    if kernels_cached() is False:  # a first run: numba compiles the kernels, once
        print("dppla-bench: compiling the selection kernels, once (up to a minute or two; cached for later "
              "runs) ...", file=sys.stderr, flush=True)
    progress(f"choosing keys ({args.method}, {args.curve}, {n} samples)")
    targets, info = choose_targets(X, n_targets=M, max_error=args.max_error, method=args.method,
                                   curve=args.curve, fs=args.fs, error_norm=args.error_norm)
    c3d = args.command == "reconstruct" and ext == ".c3d"
    progress("reconstructing" if c3d else f"writing {args.out} (Blender)" if ext in BLEND else "writing")
    meta = {k: info[k] for k in ("curve", "method", "n_targets", "sse", "rms", "max_error", "optimal",
                                 "certified_gap")}
    meta.update({k: info[k] for k in ("error_norm", "certified", "infeasible_up_to") if k in info})
    meta.update(n_samples=n, fs=args.fs, units="m")
    if source is not None:
        meta["frame"] = f"relative to {'+'.join(source[1])} (--origin)"
    from .keys.export import column_names

    names = column_names(points if source is not None else None, d)  # recordings: NAME_x; arrays: x0 ..
    if args.command == "targets" and ext in GLTF:
        from .keys.export import write_gltf

        write_gltf(args.out, make_keys(X, targets, args.curve, fs=args.fs), points)
        return
    if args.command == "targets" and ext in BLEND:
        from .keys.blend import write_blend

        write_blend(args.out, make_keys(X, targets, args.curve, fs=args.fs), points)
        return
    if c3d:
        from .keys.export import write_c3d

        Y = reconstruct(X, targets, args.curve, fs=args.fs)
        if source is None:  # an array: its own samples and frame
            write_c3d(args.out, Y, points, fs=source_rate, units="mm", frame="the array's own")
            return
        (start, stop), origin = source
        progress(f"resampling to the recording's {stop - start} frames at {source_rate:g} Hz")
        Y = _at_source_frames(Y, args.fs, source_rate, stop - start)
        if args.c3d_frame == "lab":
            progress(f"adding back the trajectory of the origin {'+'.join(origin)} (reading {args.file} again)")
            Y = Y + np.tile(_origin_track(args, origin, (start, stop)), len(points))
            frame = "lab (the recording's laboratory frame)"
        else:
            frame = f"relative to {'+'.join(origin)}"
        progress(f"writing {args.out}")
        write_c3d(args.out, Y, points, fs=source_rate, units="mm", frame=frame, first_frame=start)
        return
    if args.command == "targets":
        keys = make_keys(X, targets, args.curve, fs=args.fs)
        cols, header = [targets, targets / args.fs, keys.values], ["sample", "time_s", *names]
        if keys.handles is not None:  # a segment's handles on the row of its first key (last row: missing: nan in CSV, null in JSON)
            pad = np.full((1, 2, d), np.nan)
            H = np.concatenate([keys.handles, pad])
            cols += [H[:, 0], H[:, 1]]
            header += [f"p1_{n}" for n in names] + [f"p2_{n}" for n in names]
        if keys.tangents is not None:
            cols.append(keys.tangents)
            header += [f"v_{n}" for n in names]
        rows = np.column_stack(cols)
    else:
        Y = reconstruct(X, targets, args.curve, fs=args.fs)
        rows = np.column_stack([np.arange(n), np.arange(n) / args.fs, Y])
        header = ["sample", "time_s", *names]
        meta["targets"] = targets.tolist()
    _write(rows, header, meta, args.out)


def _at_source_frames(Y, fs, source_rate, n_frames):
    """The reconstruction ``Y`` (at ``fs``) at each of the recording's ``n_frames`` frames
    (at ``source_rate``): the cubic spline through its samples, as the loader resampled
    the recording (continued past the last sample for the last frame, less than one
    sample at ``fs`` away)."""
    if abs(fs - source_rate) < 1e-9 * fs and len(Y) == n_frames:
        return Y
    from scipy.interpolate import CubicSpline

    return CubicSpline(np.arange(len(Y)) / fs, Y, axis=0)(np.arange(n_frames) / source_rate)


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    """A third-party warning as one line on stderr, without its source line."""
    text = " ".join(str(message).split())
    print(f"dppla-bench: warning: {cli_message(text)}", file=sys.stderr, flush=True)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``dppla-bench`` command.

    Parameters
    ----------
    argv : sequence of str or None
        The arguments; None reads ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0 success, 2 bad input (one line on stderr), 1 internal error.
    """
    progress = Progress()
    try:
        args = _parser().parse_args(argv)
    except SystemExit:
        progress.done()
        raise
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("default")
            warnings.showwarning = _one_line_warning
            _check_args(args)
            (run_sheet if args.command == "sheet" else run)(args, progress)
    except (DpplaError, OSError) as exc:
        progress.done(quiet=True)
        print(f"dppla-bench: error: {cli_message(exc)}", file=sys.stderr)
        return 2
    except MemoryError:
        progress.done(quiet=True)
        print("dppla-bench: error: not enough memory for this input; lower --fs or use a shorter "
              "stretch (--frames A B)", file=sys.stderr)
        return 2
    except Exception as exc:  # a bug: still one line, not a traceback
        progress.done(quiet=True)
        print(f"dppla-bench: internal error: {type(exc).__name__}: {cli_message(exc)}", file=sys.stderr)
        return 1
    finally:
        progress.done()
    return 0


if __name__ == "__main__":
    sys.exit(main())
