"""Interop with the field's Python libraries: kineticstoolkit and pyomeca.

Named markers move both ways between this package's :class:`Markers` (and the whole-posture
:class:`Gesture`) and

- a `kineticstoolkit <https://kineticstoolkit.uqam.ca>`_ ``TimeSeries``: ``time`` (s) and
  ``data``, one ``(n, 4)`` homogeneous point series ``[x, y, z, 1]`` per marker name, its
  unit in ``info[name]["Unit"]``;
- a `pyomeca <https://github.com/pyomeca/pyomeca>`_ ``Markers`` array: an ``xarray.DataArray``
  of dims ``("axis", "channel", "time")``, axis ``x, y, z`` (and ``ones``), the names in
  the ``channel`` coordinate, the rate in ``attrs["rate"]`` (Hz) and the unit in
  ``attrs["units"]``.

Units: this package works in metres. Whatever comes in is converted to metres from the
unit the object declares (``info[name]["Unit"]``, ``attrs["units"]``), or from ``units=``,
which overrides it; an object declaring no unit, with no ``units=``, is refused (no
guess). What goes out is in metres and says so (``"Unit": "m"``, ``attrs["units"] = "m"``).

Rates: a :class:`Markers` or :class:`Gesture` is uniformly sampled from time 0. From a
``TimeSeries`` the rate is read off ``time`` (each sample within a quarter of a sample
of uniform); from a pyomeca array it is ``attrs["rate"]``, checked against the ``time``
coordinate (less than half a sample of drift over the recording). The time origin and
kineticstoolkit's events are not kept; BVH joint rotations are not exported.

The two libraries are optional (``pip install "dppla-bench[interop]"``): the ``from_*``
functions only read the objects' attributes, the ``to_*`` ones import the library
(kineticstoolkit's import would check its version online: :func:`offline_import` skips that).
:func:`as_array` and :func:`as_gesture` take any of these objects where the API takes
an array or a gesture, e.g. ``db.select_targets(as_array(ts), 12)``.
"""

from __future__ import annotations

import importlib
import sys

from typing import Any

import numpy as np

from ..errors import InputError
from .gestures.base import Gesture
from .gestures.markers import UNITS, Markers

__all__ = ["as_array", "as_gesture", "from_kineticstoolkit", "from_pyomeca", "offline_import", "to_kineticstoolkit",
           "to_pyomeca"]

#: the optional dependencies' extra
EXTRA = 'pip install "dppla-bench[interop]"'


def offline_import(module: str) -> Any:
    """Import a library with no network access: kineticstoolkit's import asks its web site
    whether its version has a warning (through ``requests_cache``); the project does
    nothing over the network, so that module is hidden while the library is imported
    (its check is skipped, as it is offline).

    Parameters
    ----------
    module : str

    Returns
    -------
    module

    Raises
    ------
    ImportError
        If the library is not installed.
    """
    hide = "requests_cache" not in sys.modules
    if hide:
        sys.modules["requests_cache"] = None  # type: ignore[assignment]
    try:
        return importlib.import_module(module)
    finally:
        if hide and sys.modules.get("requests_cache", 0) is None:
            del sys.modules["requests_cache"]


def _require(module: str, caller: str) -> Any:
    """Import an optional library (offline), or an :class:`InputError` naming the extra."""
    try:
        return offline_import(module)
    except ImportError:
        raise InputError(f"{caller} needs the {module} package, which is not installed: {EXTRA}") from None


def _scale(units: str | None, declared: Any, what: str) -> float:
    """Metres per unit: ``units`` if given, else the declared unit."""
    u = units if units is not None else declared
    if u is None:
        raise InputError(f"{what} declares no unit; pass units= ({', '.join(UNITS)})")
    key = str(u).strip().lower()
    if key not in UNITS:
        raise InputError(f"{what}: unknown length unit {u!r}; known: {', '.join(UNITS)}")
    return UNITS[key]


def _names(names: Any, what: str) -> list[str]:
    """A list of distinct, non-empty marker names."""
    if isinstance(names, str):
        raise InputError(f"{what}: names must be a list of names, not the string {names!r}")
    try:
        out = [str(n) for n in names]
    except TypeError:
        raise InputError(f"{what}: names must be a list of names, not {type(names).__name__}") from None
    if not out or any(not n for n in out):
        raise InputError(f"{what}: names must be non-empty strings ({out!r})")
    dup = sorted({n for n in out if out.count(n) > 1})
    if dup:
        raise InputError(f"{what}: names repeated: {', '.join(dup)}")
    return out


def _select(available: list[str], points: Any, what: str) -> list[str]:
    """The names asked for (all by default), each one present."""
    if points is None:
        return list(available)
    wanted = _names([points] if isinstance(points, str) else points, what)
    missing = [p for p in wanted if p not in available]
    if missing:
        raise InputError(f"{what}: no point named {', '.join(map(repr, missing))}; "
                         f"{len(available)} available (first: {', '.join(available[:5])})")
    return wanted


def _homogeneous(A: np.ndarray, what: str) -> np.ndarray:
    """The x, y, z of an ``(n, 4)`` point series whose fourth column is 1 (or NaN)."""
    w = A[:, 3]
    bad = np.isfinite(w) & (w != 1.0)
    if bad.any():
        raise InputError(f"{what}: not a point series (its fourth coordinate is {w[bad][0]!r} "
                         f"at sample {int(np.flatnonzero(bad)[0])}, not 1)")
    return A[:, :3]


def _rate_from_times(t: np.ndarray, what: str) -> float:
    """The rate of uniform sample times: exact when they are ``t0 + arange(n) / fs``."""
    n = t.shape[0]
    if n < 2:
        raise InputError(f"{what}: {n} sample(s); at least 2 are needed for a rate")
    if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise InputError(f"{what}: the time is not finite and increasing")
    est = (n - 1) / (t[-1] - t[0])
    steps = np.arange(n)
    rel = t - t[0]
    candidates = [float(f"{est:.12g}"), float(est), float(1.0 / (t[1] - t[0]))]
    candidates += [float(np.nextafter(est, est + s)) for s in (1.0, -1.0)]
    for fs in candidates:
        if np.array_equal(steps / fs, rel):
            return fs
    fs = float(f"{est:.12g}")
    off = np.max(np.abs(rel - steps / fs)) * fs
    if off > 0.25:
        raise InputError(f"{what}: the time is not uniformly sampled (a sample {off:.2f} samples off "
                         f"{fs:g} Hz); resample it first")
    return fs


def _check_rate(rate: Any, what: str) -> float:
    try:
        fs = float(rate)
    except (TypeError, ValueError):
        raise InputError(f"{what}: the rate {rate!r} is not a number") from None
    if not np.isfinite(fs) or fs <= 0:
        raise InputError(f"{what}: the rate {rate!r} is not a positive number (Hz)")
    return fs


def _is_timeseries(obj: Any) -> bool:
    return type(obj).__module__.split(".")[0] == "kineticstoolkit" and type(obj).__name__ == "TimeSeries"


def _is_dataarray(obj: Any) -> bool:
    return type(obj).__module__.split(".")[0] == "xarray" and type(obj).__name__ == "DataArray"


def from_kineticstoolkit(ts: Any, points: str | list[str] | None = None, *, units: str | None = None,
                         source: str = "kineticstoolkit TimeSeries") -> Markers:
    """Named points of a kineticstoolkit ``TimeSeries`` as :class:`Markers`, in metres.

    Parameters
    ----------
    ts : kineticstoolkit.TimeSeries
        ``time`` uniformly sampled (s); each point an ``(n, 4)`` series ``[x, y, z, 1]``
        in ``ts.data`` (a NaN row: the point missing), its unit in ``ts.info[name]["Unit"]``
        (``kineticstoolkit.read_c3d`` writes ``"m"``).
    points : str or list of str, optional
        The points taken, in this order; default every key of ``ts.data`` in its order
        (each must then be a point series).
    units : str, optional
        Length unit of the points (a key of :data:`~dppla_bench.data.gestures.markers.UNITS`),
        overriding what ``info`` declares; needed when it declares none.
    source : str
        Recorded as the markers' ``source``.

    Returns
    -------
    Markers
        The positions ``(n, 3)`` by name in metres; ``fs`` from ``ts.time`` (exactly the
        rate when the times are ``t0 + arange(n) / fs``). The time origin is dropped.

    Raises
    ------
    InputError
        If ``ts`` is not a TimeSeries, a point is missing or not an ``(n, 4)`` point
        series, the time is not uniform, or no unit is known.

    Examples
    --------
    >>> ktk = offline_import("kineticstoolkit")
    >>> points = ktk.read_c3d("resources/mocap/CMU_85_12.c3d", convert_point_unit=True)["Points"]
    >>> m = from_kineticstoolkit(points)
    >>> m.fs, list(m.positions)[:2]
    (120.0, ['Male:LFWT', 'Male:RFWT'])
    """
    if not (hasattr(ts, "time") and isinstance(getattr(ts, "data", None), dict)):
        raise InputError(f"from_kineticstoolkit takes a kineticstoolkit TimeSeries, not {type(ts).__name__}")
    t = np.asarray(ts.time, dtype=float)
    if t.ndim != 1:
        raise InputError(f"{source}: time of shape {t.shape}, not (n,)")
    names = _select([str(k) for k in ts.data], points, source)
    if not names:
        raise InputError(f"{source}: no data (ts.data is empty)")
    fs = _rate_from_times(t, source)
    info = getattr(ts, "info", None) or {}
    positions = {}
    for name in names:
        A = np.asarray(ts.data[name], dtype=float)
        if A.ndim != 2 or A.shape != (t.shape[0], 4):
            raise InputError(f"{source}: {name!r} of shape {A.shape} is not an ({t.shape[0]}, 4) point series; "
                             "pass points= to choose the points")
        k = _scale(units, (info.get(name) or {}).get("Unit"), f"{source}: point {name!r}")
        xyz = _homogeneous(A, f"{source}: {name!r}")
        positions[name] = xyz * k if k != 1.0 else xyz.copy()
    return Markers(positions, fs, source)


def from_pyomeca(markers: Any, points: str | list[str] | None = None, *, units: str | None = None,
                 source: str = "pyomeca Markers") -> Markers:
    """A pyomeca ``Markers`` array (``xarray.DataArray``) as :class:`Markers`, in metres.

    Parameters
    ----------
    markers : xarray.DataArray
        Dims ``("axis", "channel", "time")`` (any order), axis ``x, y, z`` with or without
        ``ones``, the names in the ``channel`` coordinate, the rate in ``attrs["rate"]``
        (Hz) and the unit in ``attrs["units"]`` (``Markers.from_c3d`` writes both;
        ``Markers.from_trc`` only the rate).
    points : str or list of str, optional
        The channels taken, in this order; default all, in their order.
    units : str, optional
        Length unit, overriding ``attrs["units"]``; needed when it is absent.
    source : str
        Recorded as the markers' ``source``.

    Returns
    -------
    Markers
        The positions ``(n, 3)`` by name in metres at ``attrs["rate"]``.

    Raises
    ------
    InputError
        If the dims or axis are wrong, the channels unnamed, the rate missing or
        disagreeing with the ``time`` coordinate, or no unit known.

    Examples
    --------
    >>> from pyomeca import Markers as PyoMarkers
    >>> pm = PyoMarkers.from_trc("resources/mocap/ABD_NL001_FP03.trc",
    ...                          pandas_kwargs={"sep": "\\t"}, trailing_columns=1)
    >>> m = from_pyomeca(pm, units="m")
    >>> m.fs, list(m.positions)[:3]
    (100.0, ['EpL', 'EpM', 'rs'])
    """
    if not (hasattr(markers, "dims") and hasattr(markers, "coords") and hasattr(markers, "attrs")):
        raise InputError(f"from_pyomeca takes a pyomeca Markers xarray.DataArray, not {type(markers).__name__}")
    dims = tuple(str(d) for d in markers.dims)
    if sorted(dims) != ["axis", "channel", "time"]:
        raise InputError(f"{source}: dims {dims}, not ('axis', 'channel', 'time')")
    arr = markers.transpose("axis", "channel", "time")
    values = np.asarray(arr.values, dtype=float)
    if values.shape[0] not in (3, 4):
        raise InputError(f"{source}: {values.shape[0]} axis rows, not x, y, z (and ones)")
    if "axis" in arr.coords:
        labels = [str(a) for a in arr.coords["axis"].values]
        if labels[:3] != ["x", "y", "z"]:
            raise InputError(f"{source}: axis {labels}, not x, y, z (and ones)")
    if "channel" not in arr.coords:
        raise InputError(f"{source}: the channels have no names (no 'channel' coordinate)")
    available = _names([str(c) for c in arr.coords["channel"].values], source)
    names = _select(available, points, source)
    n = values.shape[2]
    if "rate" not in arr.attrs:
        raise InputError(f"{source}: no sampling rate (attrs['rate'] missing)")
    fs = _check_rate(arr.attrs["rate"], source)
    if n < 2:
        raise InputError(f"{source}: {n} frame(s); at least 2 are needed")
    if "time" in arr.coords:
        t = np.asarray(arr.coords["time"].values, dtype=float)
        if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
            raise InputError(f"{source}: the time coordinate is not finite and increasing")
        drift = abs((t[-1] - t[0]) * fs - (n - 1))
        if drift > 0.5:
            raise InputError(f"{source}: attrs['rate'] = {fs:g} Hz disagrees with the time coordinate "
                             f"({(n - 1) / (t[-1] - t[0]):.6g} Hz: {drift:.1f} samples of drift)")
    k = _scale(units, arr.attrs.get("units"), source)
    positions = {}
    for name in names:
        j = available.index(name)
        if values.shape[0] == 4:
            xyz = _homogeneous(values[:, j, :].T, f"{source}: {name!r}")
        else:
            xyz = values[:, j, :].T
        positions[name] = xyz * k if k != 1.0 else xyz.copy()
    return Markers(positions, fs, source)


def _points(data: Any, names: Any, fs: Any, times: Any, caller: str):
    """``(names, P (n, p, 3), fs or None, t (n,))`` of what the ``to_*`` functions take."""
    if isinstance(data, Markers):
        if fs is not None or times is not None:
            raise InputError(f"{caller}: Markers carry their rate; fs= and times= are not taken")
        chosen = _select(list(data.positions), names, caller)
        if not chosen:
            raise InputError(f"{caller}: the markers have no points")
        P = np.stack([np.asarray(data.positions[c], dtype=float) for c in chosen], axis=1)
        fs = _check_rate(data.fs, caller)
        return chosen, P, fs, np.arange(P.shape[0]) / fs
    if isinstance(data, Gesture):
        if fs is not None or times is not None:
            raise InputError(f"{caller}: a Gesture carries its rate; fs= and times= are not taken")
        if names is None:
            names = data.meta.get("names")
        if names is None:
            raise InputError(f"{caller}: the gesture has no meta['names']; pass names= (one per 3 columns)")
        fs = data.fs
        X = data.X
    elif hasattr(data, "values") and hasattr(data, "times") and hasattr(data, "curve") and hasattr(data, "fs"):
        # dppla_bench.keys.reconstruct.Keys: the key postures at their times
        if fs is not None or times is not None:
            raise InputError(f"{caller}: Keys carry their times; fs= and times= are not taken")
        if names is None:
            raise InputError(f"{caller}: pass names= (one per 3 columns of the keys)")
        X = data.values
        times = np.asarray(data.times, dtype=float) / _check_rate(data.fs, caller)
    else:
        if names is None:
            raise InputError(f"{caller}: pass names= (one per 3 columns) with an array")
        X = data
    X = np.asarray(X, dtype=float)
    names = _names(names, caller)
    if X.ndim != 2 or X.shape[1] != 3 * len(names) or X.shape[0] < 1:
        raise InputError(f"{caller}: an array of shape {X.shape} is not (n, 3 x {len(names)} names)")
    if (fs is None) == (times is None):
        raise InputError(f"{caller}: give exactly one of fs= (Hz) and times= (s)")
    if fs is not None:
        fs = _check_rate(fs, caller)
        t = np.arange(X.shape[0]) / fs
    else:
        t = np.asarray(times, dtype=float)
        if t.shape != (X.shape[0],):
            raise InputError(f"{caller}: times of shape {t.shape} for {X.shape[0]} samples")
        if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
            raise InputError(f"{caller}: times are not finite and increasing")
    return names, X.reshape(X.shape[0], len(names), 3), fs, t


def to_kineticstoolkit(data: Any, names: list[str] | None = None, *, fs: float | None = None,
                       times: Any = None) -> Any:
    """Named points as a kineticstoolkit ``TimeSeries`` (metres, ``(n, 4)`` point series).

    Parameters
    ----------
    data : Markers, Gesture, Keys or array (n, 3 p)
        :class:`Markers` (their rate; ``names`` chooses points), a whole-posture
        :class:`Gesture` (``meta["names"]`` unless ``names``; its ``fs``), the
        :class:`~dppla_bench.keys.reconstruct.Keys` of a reconstruction (their values at
        ``times / fs``), or an array such as ``db.reconstruct(...)``: point ``j`` in
        columns ``3 j .. 3 j + 2``, in metres.
    names : list of str, optional
        One per point; required with an array or Keys.
    fs : float, optional
        Array only: the rate (Hz); sample ``i`` at ``i / fs``.
    times : array (n,), optional
        Array only, instead of ``fs``: each sample's time (s), increasing (e.g. the keys'
        ``targets / fs``).

    Returns
    -------
    kineticstoolkit.TimeSeries
        ``data[name]`` an ``(n, 4)`` ``[x, y, z, 1]`` series, ``info[name]["Unit"] = "m"``.

    Raises
    ------
    InputError
        If kineticstoolkit is missing (naming the extra), or names, shape and times disagree.

    Examples
    --------
    >>> import numpy as np
    >>> ts = to_kineticstoolkit(np.zeros((5, 6)), ["hand", "elbow"], fs=100.0)
    >>> ts.data["hand"].shape, float(ts.get_sample_rate()), ts.info["hand"]
    ((5, 4), 100.0, {'Unit': 'm'})
    """
    chosen, P, _, t = _points(data, names, fs, times, "to_kineticstoolkit")
    ktk = _require("kineticstoolkit", "to_kineticstoolkit")
    ones = np.ones((P.shape[0], 1))
    info: dict[str, dict[str, Any]] = {"Time": {"Unit": "s"}}
    series = {}
    for j, name in enumerate(chosen):
        series[name] = np.concatenate([P[:, j, :], ones], axis=1)
        info[name] = {"Unit": "m"}
    return ktk.TimeSeries(time=t, data=series, info=info)


def to_pyomeca(data: Any, names: list[str] | None = None, *, fs: float | None = None, times: Any = None) -> Any:
    """Named points as a pyomeca ``Markers`` array (``xarray.DataArray``, metres).

    Parameters
    ----------
    data, names, fs, times
        As in :func:`to_kineticstoolkit`.

    Returns
    -------
    xarray.DataArray
        ``pyomeca.Markers``: dims ``("axis", "channel", "time")``, axis ``x, y, z, ones``,
        ``attrs["units"] = "m"`` and, when uniformly sampled (not with ``times=``),
        ``attrs["rate"]``.

    Raises
    ------
    InputError
        If pyomeca is missing (naming the extra), or names, shape and times disagree.

    Examples
    --------
    >>> import numpy as np
    >>> pm = to_pyomeca(np.zeros((5, 3)), ["hand"], fs=100.0)
    >>> pm.dims, pm.attrs["rate"]
    (('axis', 'channel', 'time'), 100.0)
    """
    chosen, P, rate, t = _points(data, names, fs, times, "to_pyomeca")
    pyomeca = _require("pyomeca", "to_pyomeca")
    attrs: dict[str, Any] = {"units": "m"}
    if rate is not None:
        attrs["rate"] = rate
    values = np.transpose(P, (2, 1, 0))  # (3, p, n); pyomeca adds the ones row
    return pyomeca.Markers(values, channels=chosen, time=t, attrs=attrs)


def _markers(obj: Any, points: Any, units: str | None, caller: str) -> Markers | None:
    """A kineticstoolkit or pyomeca object (or Markers) as Markers; None for anything else."""
    if isinstance(obj, Markers):
        if units is not None:
            raise InputError(f"{caller}: Markers are in metres; units= is not taken")
        chosen = _select(list(obj.positions), points, caller)
        return Markers({c: obj.positions[c] for c in chosen}, obj.fs, obj.source)
    if _is_timeseries(obj):
        return from_kineticstoolkit(obj, points, units=units)
    if _is_dataarray(obj):
        return from_pyomeca(obj, points, units=units)
    return None


def as_array(obj: Any, points: str | list[str] | None = None, *, units: str | None = None) -> np.ndarray:
    """Any trajectory as the ``(n, d)`` array the API takes (metres for points).

    Parameters
    ----------
    obj : array, Gesture, Markers, kineticstoolkit.TimeSeries or pyomeca Markers
        An array is returned as a float array, a gesture as its ``X``; named points
        as ``(n, 3 p)``, point ``j`` in columns ``3 j .. 3 j + 2`` (the layout of
        ``load_recording(..., endpoint="all")``).
    points : str or list of str, optional
        Named points only: the points taken, in this order (default all).
    units : str, optional
        kineticstoolkit and pyomeca only: as in :func:`from_kineticstoolkit`.

    Returns
    -------
    array (n, d)

    Raises
    ------
    InputError
        As the ``from_*`` functions; ``points`` or ``units`` with an array or gesture;
        anything else that is not an array of numbers.

    Examples
    --------
    >>> import numpy as np
    >>> as_array([[0.0, 1.0], [2.0, 3.0]]).shape
    (2, 2)
    """
    m = _markers(obj, points, units, "as_array")
    if m is not None:
        return np.concatenate([m.positions[c] for c in m.positions], axis=1)
    if points is not None or units is not None:
        raise InputError(f"as_array: points= and units= are for named points, not a {type(obj).__name__}")
    if isinstance(obj, Gesture):
        return obj.X
    try:
        return np.asarray(obj, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"as_array: a {type(obj).__name__} is not an array of numbers, a gesture "
                         "or named points") from None


def as_gesture(obj: Any, points: str | list[str] | None = None, *, units: str | None = None) -> Gesture:
    """Named points as a whole-posture :class:`Gesture`: ``X (n, 3 p)``, ``fs``, ``meta["names"]``.

    Parameters
    ----------
    obj : Gesture, Markers, kineticstoolkit.TimeSeries or pyomeca Markers
        A gesture is returned as it is.
    points, units
        As in :func:`as_array`.

    Returns
    -------
    Gesture
        The points in the laboratory frame, in metres, at their own rate (not resampled,
        no origin subtracted, gaps kept); ``meta``: ``source``, ``names``, ``units``,
        ``original_rate``.

    Raises
    ------
    InputError
        As the ``from_*`` functions, or for an object that has no names.
    """
    if isinstance(obj, Gesture):
        if points is not None or units is not None:
            raise InputError("as_gesture: points= and units= are not taken with a Gesture")
        return obj
    m = _markers(obj, points, units, "as_gesture")
    if m is None:
        raise InputError(f"as_gesture takes named points (Markers, a kineticstoolkit TimeSeries, "
                         f"a pyomeca Markers array), not {type(obj).__name__}")
    X = np.concatenate([m.positions[c] for c in m.positions], axis=1)
    meta = {"source": m.source, "names": list(m.positions), "units": "m", "original_rate": m.fs}
    return Gesture(X=X, fs=float(m.fs), meta=meta)
