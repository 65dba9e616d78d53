"""dppla-bench: optimal key postures (targets) of your own recordings, and their reconstruction.

Bad input exits with status 2 and one line naming the problem; progress goes to
stderr once a run has taken more than about 2 seconds.
"""

import argparse
import json
import os
import sys
import threading
import time
from collections.abc import Callable, Sequence

import numpy as np

from .errors import DpplaError, InputError

EXAMPLES = """examples:
  dppla-bench targets "my serve.c3d" --endpoint RWRA --origin RSHO --rate 0.9 --out keys.csv
  dppla-bench targets reach.npy --max-error 0.002 --kind bezier --out keys.json
  dppla-bench targets reach.npy --max-error 0.005 --max-error-kind max --out keys.csv
  dppla-bench targets walk.bvh --endpoint all --origin hip --units cm --rate 0.95 --kind hermite --out keys.gltf
  dppla-bench reconstruct walk.bvh --endpoint rHand --origin rShldr --units cm --rate 0.95 \\
      --kind hermite --frames 100 900 --out recon.csv
  dppla-bench reconstruct "my serve.c3d" --endpoint all --origin RSHO --rate 0.9 --out recon.c3d

Lengths are in metres (recordings are converted; arrays are scaled by --units).
"""
SHEET_EXAMPLE = """example:
  dppla-bench sheet /data/mocap --out config/my_recordings.tsv
  snakemake --cores all --config data_dir=/data/mocap recordings_sheet=config/my_recordings.tsv

Check every row: the guesses take the right side first, and an empty endpoint or origin
(listed on stderr) must be filled in before the study accepts the sheet.
"""
UNIT_M = {"m": 1.0, "cm": 0.01, "mm": 0.001}
RECORDINGS = (".c3d", ".trc", ".bvh")
GLTF = (".gltf", ".glb")


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, status 2 (argparse prints the usage too)
        print(f"dppla-bench: error: {message}", file=sys.stderr)
        sys.exit(2)


def _parser():
    from .keys.error_bounded import MAX_ERROR_KINDS
    from .keys.reconstruct import KINDS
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
        s.add_argument("file", metavar="FILE", help="C3D, TRC or BVH recording, or a .npy/.csv array (n, d)")
        s.add_argument("--endpoint", metavar="E", help="marker or joint followed (recordings; "
                       "comma-separated names: their midpoint; 'all': every marker or joint, the whole posture)")
        s.add_argument("--origin", metavar="O", help="marker or joint subtracted (recordings), e.g. the shoulder")
        mode = s.add_mutually_exclusive_group(required=True)
        mode.add_argument("--rate", metavar="R", type=float,
                          help="compression rate in [0, 1): keep max(3, round((1 - R) n)) keys")
        mode.add_argument("--max-error", metavar="E", type=float,
                          help="error allowed (metres): the fewest keys within it (RMS per sample, or "
                          "the largest error of a sample with --max-error-kind max)")
        s.add_argument("--max-error-kind", metavar="K", default="rms", choices=list(MAX_ERROR_KINDS),
                       help="the error --max-error bounds: rms (per sample, default) or max (the largest "
                       "Euclidean error of a sample; certified the fewest keys for exact linear keys)")
        s.add_argument("--method", metavar="M", default=exact_method(), choices=list(METHODS),
                       help=f"selection method, default {exact_method()} (exact); one of {', '.join(METHODS)}")
        s.add_argument("--kind", metavar="K", default="linear", choices=list(KINDS),
                       help=f"reconstruction between keys, default linear; one of {', '.join(KINDS)}")
        s.add_argument("--units", metavar="U", help="length unit of the file when it declares none "
                       "(BVH) or of an array's values; one of m, cm, mm")
        s.add_argument("--frames", metavar=("A", "B"), nargs=2, type=int,
                       help="use frames A (inclusive) to B (exclusive) only, 0-based")
        s.add_argument("--fs", metavar="HZ", type=float, default=120.0,
                       help="sampling rate: recordings are resampled to it, arrays are taken at it (120)")
        s.add_argument("--max-gap", metavar="S", type=float, default=0.1,
                       help="longest gap (s) filled by cubic interpolation (0.1)")
        outputs = (".csv, .json, or .gltf/.glb (a glTF 2.0 animation: one node per point, LINEAR or "
                   "CUBICSPLINE samplers)" if name == "targets" else
                   ".csv, .json, or .c3d (markers at the recording's rate, beside the original)")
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


class Progress:
    """Prints the current step on stderr once the run has lasted ``after`` seconds."""

    def __init__(self, after=2.0):
        self.t0 = time.perf_counter()
        self.step = "starting"
        self.shown = False
        self._timer = threading.Timer(after, self._show)
        self._timer.daemon = True
        self._timer.start()

    def _show(self):
        self.shown = True
        print(f"dppla-bench: {self.step} ({time.perf_counter() - self.t0:.0f} s)", file=sys.stderr, flush=True)

    def __call__(self, step):
        self.step = step
        if self.shown:
            self._show()

    def done(self):
        self._timer.cancel()
        if self.shown:
            print(f"dppla-bench: done in {time.perf_counter() - self.t0:.1f} s", file=sys.stderr, flush=True)


def _load(args):
    return _load_points(args)[0]


def _load_points(args):
    """The trajectory, a name per point of three columns (None if d is not 3 p), the source's rate."""
    from .signals.preprocess import fill_gaps

    path = args.file
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    ext = os.path.splitext(path)[1].lower()
    if ext in RECORDINGS:
        if not args.endpoint or not args.origin:
            raise InputError(f"{path}: a recording needs --endpoint and --origin")
        from .data.gestures import load_recording

        split = [n.strip() for n in args.endpoint.split(",")], [n.strip() for n in args.origin.split(",")]
        endpoint = "all" if split[0] == ["all"] else split[0]
        g = load_recording(path, endpoint=endpoint, origin=split[1], rate=args.fs, max_gap_s=args.max_gap,
                           units=args.units, frames=args.frames, min_samples=3)
        return g.X, g.meta.get("names", [g.meta["endpoint"]]), float(g.meta["original_rate"])
    if ext not in (".npy", ".csv"):
        raise InputError(f"{path}: unknown file type {ext!r}; use C3D, TRC, BVH, .npy or .csv")
    try:
        X = np.load(path) if ext == ".npy" else _read_csv(path)
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: cannot read the array ({exc})") from None
    X = np.asarray(X, dtype=np.float64)
    if X.ndim == 1:
        X = X[:, None]
    if args.frames is not None:
        a, b = args.frames
        if not 0 <= a < b <= len(X):
            raise InputError(f"{path}: --frames {a} {b} outside the array's 0..{len(X)}")
        X = X[a:b]
    if args.units is not None and args.units not in UNIT_M:
        raise InputError(f"--units must be one of {', '.join(UNIT_M)}; got {args.units!r}")
    X = X * UNIT_M.get(args.units or "m")
    X = fill_gaps(X, args.fs, max_gap_s=args.max_gap, channel="columns", source=path)
    names = [f"point_{j}" for j in range(X.shape[1] // 3)] if X.shape[1] % 3 == 0 else None
    return X, names, float(args.fs)


def _read_csv(path):
    try:
        return np.loadtxt(path, delimiter=",", ndmin=2)
    except ValueError:
        return np.loadtxt(path, delimiter=",", ndmin=2, skiprows=1)  # a header row


def _write(rows, header, meta, out):
    if out is not None and out.lower().endswith(".json"):
        doc = dict(meta, columns=header, rows=rows.tolist())
        with open(out, "w") as fh:
            json.dump(doc, fh, indent=1)
        return
    if out is not None and not out.lower().endswith(".csv"):
        raise InputError(f"--out must end in .csv or .json; got {out!r}")
    fh = open(out, "w") if out else sys.stdout
    try:
        for k, v in meta.items():
            fh.write(f"# {k}: {json.dumps(v)}\n")
        fh.write(",".join(header) + "\n")
        for r in rows:
            fh.write(",".join(f"{int(v)}" if i == 0 else f"{v:.10g}" for i, v in enumerate(r)) + "\n")
    finally:
        if out:
            fh.close()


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
    allowed = GLTF if args.command == "targets" else (".c3d",)
    if ext not in allowed:
        raise InputError(f"--out must end in .csv, .json or {' or '.join(allowed)} for {args.command}; "
                         f"got {args.out!r}")
    if points is None:
        raise InputError(f"--out {ext} needs points of three coordinates (x, y, z); the array has d = {d} columns")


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
    from .keys.selection import budget, choose_keys

    progress(f"reading {args.file}")
    X, points, source_rate = _load_points(args)
    n, d = X.shape
    ext = os.path.splitext(args.out or "")[1].lower()
    _check_out(args, ext, points, d)
    M = budget(n, args.rate) if args.rate is not None else None
    if args.max_error is not None and not args.max_error >= 0:
        raise InputError(f"--max-error must be >= 0; got {args.max_error}")
    progress(f"choosing keys ({args.method}, {args.kind}, {n} samples)")
    targets, info = choose_keys(X, n_targets=M, max_error=args.max_error, method=args.method,
                                kind=args.kind, fs=args.fs, max_error_kind=args.max_error_kind)
    progress("writing")
    meta = {k: info[k] for k in ("kind", "method", "n_targets", "sse", "rms", "max_error", "optimal",
                                 "certified_gap")}
    meta.update({k: info[k] for k in ("max_error_kind", "certified", "infeasible_up_to") if k in info})
    meta.update(n_samples=n, fs=args.fs, units="m")
    names = [f"x{j}" for j in range(d)]
    if args.command == "targets" and ext in GLTF:
        from .keys.export import write_gltf

        write_gltf(args.out, make_keys(X, targets, args.kind, fs=args.fs), points)
        return
    if args.command == "reconstruct" and ext == ".c3d":
        from .keys.export import write_c3d
        from .signals.preprocess import resample

        Y = resample(reconstruct(X, targets, args.kind, fs=args.fs), args.fs, source_rate)
        write_c3d(args.out, Y, points, fs=source_rate, units="mm")
        return
    if args.command == "targets":
        keys = make_keys(X, targets, args.kind, fs=args.fs)
        cols, header = [targets, targets / args.fs, keys.values], ["sample", "time_s", *names]
        if keys.handles is not None:  # a segment's handles on the row of its first key (last row: NaN)
            pad = np.full((1, 2, d), np.nan)
            H = np.concatenate([keys.handles, pad])
            cols += [H[:, 0], H[:, 1]]
            header += [f"p1_{n}" for n in names] + [f"p2_{n}" for n in names]
        if keys.tangents is not None:
            cols.append(keys.tangents)
            header += [f"v_{n}" for n in names]
        rows = np.column_stack(cols)
    else:
        Y = reconstruct(X, targets, args.kind, fs=args.fs)
        rows = np.column_stack([np.arange(n), np.arange(n) / args.fs, Y])
        header = ["sample", "time_s", *names]
        meta["targets"] = targets.tolist()
    _write(rows, header, meta, args.out)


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
        (run_sheet if args.command == "sheet" else run)(args, progress)
    except (DpplaError, OSError) as exc:
        print(f"dppla-bench: error: {exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # a bug: still one line, not a traceback
        print(f"dppla-bench: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1
    finally:
        progress.done()
    return 0


if __name__ == "__main__":
    sys.exit(main())
