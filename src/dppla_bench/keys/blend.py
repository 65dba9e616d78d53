"""Keys that Blender opens as they are: a ``.blend`` file of Bezier F-curves.

:func:`write_blend` writes the keys of a reconstruction (:class:`dppla_bench.keys.reconstruct.Keys`)
as a Blender file: one empty per point (``d = 3 p`` dimensions are ``p`` points of
three coordinates), each with an action of three ``location`` F-curves (index 0, 1, 2:
the keys' own x, y, z, unconverted: Blender's axes are the trajectory's, Z up if the
recording's is), in metres (scene unit system metric, scale 1).

Time: key sample ``t`` is keyframe ``t`` (frame numbers are sample indices) and the
scene's rate is the keys' ``fs``: ``render.fps = max(1, round(fs))`` and
``render.fps_base = fps / fs`` (Blender's rate is ``fps / fps_base``), exact for an
integer rate and within float32 (``fps_base`` is stored as float) for a non-integer
one (29.97 Hz: ``fps = 30``, ``fps_base = 1.001001``). ``frame_start``/``frame_end``
are the first and last key.

Curves: Blender's F-curve segment between keyframes ``k`` and ``k + 1`` is the cubic
Bezier of the points ``(f_k, y_k)``, the right handle of ``k``, the left handle of
``k + 1`` and ``(f_{k+1}, y_{k+1})``, in (frame, value). The reconstruction's segment
(:mod:`dppla_bench.keys.reconstruct`) is the Bezier ``X_a, P1, P2, X_b`` in
``s = (t - a) / (b - a)``, linear in time; handles at a third and two thirds of the
interval in frames make Blender's time linear in the Bezier parameter too, so
right handle of ``k`` = ``(f_k + L / 3, P1)`` and left handle of ``k + 1`` =
``(f_{k+1} - L / 3, P2)`` with ``L = f_{k+1} - f_k``, handle types ``FREE``,
interpolation ``BEZIER``: the F-curve is the reconstruction exactly. Bezier keys give
their fitted ``P1, P2``; Hermite keys ``P1 = X_a + L V_a / (3 fs)``,
``P2 = X_b - L V_b / (3 fs)`` (the one-third rule: a cubic Hermite is an exact Bezier);
linear keys get interpolation ``LINEAR`` (handles on the chord, unused). The first
key's left handle and the last key's right handle lie flat outside the keys (unused:
extrapolation is constant).

Precision: Blender stores keyframes and handles as float32: positions keep about
6e-8 m near 1 m from the origin, and a handle's frame ``f + L / 3`` is rounded by up
to ``6e-8 f``, which bends time within the segment: a position error of at most about
``3e-8 f |v| / fs`` m (``|v|`` in m/s), e.g. 5e-7 m at frame 7200 (60 s at 120 Hz)
at 0.3 m/s. Measured in Blender 4.2: 9e-8 m on the 60 s hand recording of
``resources/mocap`` (QTM TSV, 720 keys), 2e-7 m on the tests' 2 s gesture.

``bpy`` (Blender as a Python module, the ``peers`` extra, which ``make`` installs) is
imported only in a subprocess (``python -m dppla_bench.keys._blend_worker``), as the
compression peers do; without it :func:`write_blend` raises :class:`BlenderUnavailable`
saying how to get it.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..utils import NO_BPY
from .export import _check_keys, _check_names, _fail
from .reconstruct import Keys

#: how to get bpy, in every message that lacks it
GET_BPY = 'pip install "dppla-bench[peers]" (Blender 4.2 as a Python module, bpy), or make'
#: Blender's longest object name (bytes)
MAX_NAME_BYTES = 63


class BlenderUnavailable(InputError):
    """``bpy`` cannot be imported by the interpreter that would write the file."""


@dataclass
class BlendCurve:
    """One F-curve as :func:`write_blend` stores it (frames and metres, float64 here).

    Attributes
    ----------
    name : str
        The point (object) name.
    index : int
        ``location`` index: 0, 1, 2 for x, y, z.
    interpolation : {"LINEAR", "BEZIER"}
    co, handle_left, handle_right : arrays (M, 2)
        (frame, value) of the keyframes and of their handles.
    """

    name: str
    index: int
    interpolation: str
    co: np.ndarray
    handle_left: np.ndarray
    handle_right: np.ndarray


def blend_curves(keys: Keys, names: Sequence[str] | None = None, *, units_m: float = 1.0) -> list[BlendCurve]:
    """The F-curves of a reconstruction's keys: three per point (x, y, z), in point order.

    Parameters
    ----------
    keys : Keys
        From :func:`dppla_bench.keys.reconstruct.make_keys`; ``d = 3 p`` dimensions,
        point ``j`` in columns ``3 j .. 3 j + 2``.
    names : sequence of str, optional
        One unique name per point (at most 63 bytes, Blender's limit); default
        ``point_0 .. point_{p-1}``.
    units_m : float
        Metres per unit of the keys.

    Returns
    -------
    list of BlendCurve
        Frames are the key sample indices; handles as in the module docstring.

    Raises
    ------
    InputError
        If the keys are inconsistent or not finite, ``units_m`` is not positive, or the
        names do not match the points or are too long for Blender.
    """
    keys, fs = _check_keys(keys, units_m)
    u = float(units_m)
    t = np.asarray(keys.times, dtype=np.int64)
    d = np.shape(keys.values)[1]
    names = _check_names(names, d // 3)
    for nm in names:
        if len(nm.encode("utf-8")) > MAX_NAME_BYTES:
            _fail(f"names must be at most {MAX_NAME_BYTES} bytes (Blender's limit); got {nm!r}")
    f = t.astype(np.float64)
    L = np.diff(f)[:, None]
    Y = np.asarray(keys.values, dtype=np.float64) * u
    if keys.curve == "bezier":
        H = np.asarray(keys.handles, dtype=np.float64) * u
        P1, P2 = H[:, 0], H[:, 1]
    elif keys.curve == "hermite":
        V = np.asarray(keys.tangents, dtype=np.float64) * u
        P1 = Y[:-1] + L * V[:-1] / (3.0 * fs)
        P2 = Y[1:] - L * V[1:] / (3.0 * fs)
    else:  # the chord's thirds
        P1 = Y[:-1] + (Y[1:] - Y[:-1]) / 3.0
        P2 = Y[:-1] + 2.0 * (Y[1:] - Y[:-1]) / 3.0
    fl = np.r_[f[0] - L[0, 0] / 3.0, f[1:] - L[:, 0] / 3.0]  # left handles' frames
    fr = np.r_[f[:-1] + L[:, 0] / 3.0, f[-1] + L[-1, 0] / 3.0]  # right handles' frames
    yl = np.vstack([Y[:1], P2])  # the first key's left handle: flat
    yr = np.vstack([P1, Y[-1:]])  # the last key's right handle: flat
    ipo = "LINEAR" if keys.curve == "linear" else "BEZIER"
    out = []
    for j, nm in enumerate(names):
        for i in range(3):
            c = 3 * j + i
            out.append(BlendCurve(nm, i, ipo, np.c_[f, Y[:, c]], np.c_[fl, yl[:, c]], np.c_[fr, yr[:, c]]))
    return out


def scene_rate(fs: float) -> tuple[int, float]:
    """Blender's ``(render.fps, render.fps_base)`` for a rate of ``fs`` Hz (``fps / fps_base = fs``).

    Parameters
    ----------
    fs : float

    Returns
    -------
    (int, float)

    Examples
    --------
    >>> scene_rate(120.0)
    (120, 1.0)
    >>> scene_rate(29.97)[0]
    30
    """
    fps = max(1, int(round(float(fs))))
    return fps, fps / float(fs)


def bpy_available(python: str | None = None) -> bool:
    """Whether ``bpy`` can be found, without importing it.

    Parameters
    ----------
    python : str, optional
        Another interpreter (asked in a subprocess); default this one (``find_spec``).

    Returns
    -------
    bool
    """
    if python is None or os.path.realpath(python) == os.path.realpath(sys.executable):
        try:
            return importlib.util.find_spec("bpy") is not None
        except (ImportError, ValueError):
            return False
    code = "import importlib.util, sys; sys.exit(importlib.util.find_spec('bpy') is None)"
    try:
        return subprocess.run([python, "-c", code], capture_output=True, timeout=60).returncode == 0
    except (OSError, subprocess.TimeoutExpired):
        return False


def write_blend(path: str | os.PathLike, keys: Keys, names: Sequence[str] | None = None, *,
                fs: float | None = None, units_m: float = 1.0, name: str = "dppla-bench",
                python: str | None = None, timeout: float = 600.0) -> str:
    """Write a reconstruction's keys as a Blender file of Bezier F-curves (``.blend``).

    One empty per point (named from ``names``, in a collection ``name``), each with an
    action of ``location`` F-curves whose keyframes are the keys (frame = sample index,
    scene rate ``fs``) and whose handles are the ones DPPLA chose (see the module
    docstring). The scene's custom property ``dppla_bench`` (JSON) records the curve,
    rate, units and key samples.

    Parameters
    ----------
    path : str or path-like
        Ends in ``.blend``.
    keys : Keys
        From :func:`dppla_bench.keys.reconstruct.make_keys`; ``d = 3 p`` dimensions.
    names : sequence of str, optional
        One unique object name per point; default ``point_0 .. point_{p-1}``.
    fs : float, optional
        Sampling rate in Hz; default (and, if given, it must equal) ``keys.fs``.
    units_m : float
        Metres per unit of the keys.
    name : str
        Name of the scene, the collection and the prefix of the actions.
    python : str, optional
        Interpreter with ``bpy``; default this one.
    timeout : float
        Seconds before the Blender process is stopped.

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    BlenderUnavailable
        (an :class:`InputError`) if ``bpy`` cannot be imported; the message says how to get it.
    InputError
        If the path's suffix, the keys, ``fs``, ``units_m`` or the names cannot be used,
        or Blender fails.
    """
    path = os.fspath(path)
    if os.path.splitext(path)[1].lower() != ".blend":
        _fail(f"path must end in .blend; got {path!r}")
    if fs is not None and isinstance(keys, Keys) and not (
            isinstance(fs, (int, float, np.floating, np.integer)) and float(fs) == float(keys.fs)):
        _fail(f"fs must equal keys.fs ({keys.fs!r} Hz) or be left out; got {fs!r}")
    curves = blend_curves(keys, names, units_m=units_m)  # checks everything
    if not bpy_available(python):
        raise BlenderUnavailable(f"writing .blend needs bpy, which cannot be imported here: {GET_BPY}")
    fps, fps_base = scene_rate(keys.fs)
    meta = {"name": str(name), "curve": keys.curve, "fs": float(keys.fs), "units": "m",
            "axes": "the keys' own x, y, z (unconverted)", "frame": "sample index",
            "key_samples": [int(v) for v in keys.times], "fps": fps, "fps_base": fps_base}
    target = os.path.abspath(path)
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "curves.npz")
        np.savez(src, names=np.array([c.name for c in curves]), index=np.array([c.index for c in curves]),
                 interpolation=np.array([c.interpolation for c in curves]),
                 co=np.stack([c.co for c in curves]), left=np.stack([c.handle_left for c in curves]),
                 right=np.stack([c.handle_right for c in curves]), meta=np.array(json.dumps(meta)))
        cmd = [python or sys.executable, "-m", "dppla_bench.keys._blend_worker", src, target]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise InputError(f"Blender not run: {exc}") from None
    if proc.returncode == NO_BPY:
        why = (proc.stderr.strip().splitlines() or ["no message"])[-1]
        raise BlenderUnavailable(f"writing .blend needs bpy ({why}): {GET_BPY}")
    if proc.returncode != 0 or not os.path.exists(target):
        tail = (proc.stderr.strip().splitlines() or ["no message"])[-1]
        raise InputError(f"Blender failed writing {path} (exit {proc.returncode}): {tail}")
    return path
