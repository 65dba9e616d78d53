"""Helpers every layer uses: atomic file writes, timing after a warm-up, the
machine a measurement was made on, recorded beside it (:func:`machine`, :func:`record_row`),
and the old names of renamed keywords (:func:`renamed_keywords`)."""

from __future__ import annotations

import csv
import datetime
import functools
import inspect
import os
import platform
import statistics
import sys
import time
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

from .errors import InputError

F = TypeVar("F", bound=Callable[..., Any])


@contextmanager
def atomic_write(path: str | os.PathLike, suffix: str = "") -> Iterator[str]:
    """Yield a temporary path beside ``path``; on success it replaces ``path``.

    A reader never sees a half-written file, and a crash leaves the previous
    file (or none) in place: the temporary file is removed on any error. Its name
    is the destination's own (``.tmp-<name>``), so that a writer killed before it
    could clean up (``SIGKILL`` runs no ``finally``) leaves a file the next write
    of the same destination replaces: a rerun of the interrupted job leaves nothing
    behind. One destination has one writer at a time (a workflow's output has one
    job).

    Parameters
    ----------
    path : str or path-like
        Final destination; its directory is created if needed.
    suffix : str
        Ending of the temporary name when the destination's name lacks it (e.g.
        ``".npz"``, so that numpy does not append its own).

    Yields
    ------
    str
        The temporary path to write.
    """
    directory, name = os.path.split(os.path.abspath(os.fspath(path)))
    os.makedirs(directory, exist_ok=True)
    tmp = os.path.join(directory, f".tmp-{name}" + ("" if name.endswith(suffix) else suffix))
    if os.path.lexists(tmp):  # a killed writer's
        os.remove(tmp)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_text(path: str | os.PathLike, text: str) -> None:
    """Write a text file atomically (see :func:`atomic_write`).

    Parameters
    ----------
    path : str or path-like
    text : str
    """
    with atomic_write(path) as tmp, open(tmp, "w") as fh:
        fh.write(text)


def time_call(fn: Callable[..., Any], *args: Any, repeats: int = 1, min_seconds: float = 0.0,
              warm_up: Callable[[], Any] | None = None, **kwargs: Any) -> tuple[Any, float]:
    """Call ``fn(*args, **kwargs)`` and time it (JIT compile excluded by a warm-up).

    The one timing helper of the package: the study's selection times and the
    engine benchmark's both come from it.

    Parameters
    ----------
    fn : callable
    *args, **kwargs
        Its arguments.
    repeats : int
        Least number of timed calls; the median time is returned.
    min_seconds : float
        More calls (up to 1000) until the timed calls add up to this.
    warm_up : callable, optional
        Called once before timing (e.g. the same function on a tiny input, so
        that numba's compile or cache load is not timed).

    Returns
    -------
    result : object
        What the last call returned.
    seconds : float
        Median wall time of the timed calls.
    """
    if warm_up is not None:
        warm_up()
    times: list[float] = []
    result = None
    while len(times) < max(1, int(repeats)) or (sum(times) < min_seconds and len(times) < 1000):
        t0 = time.perf_counter()
        result = fn(*args, **kwargs)
        times.append(time.perf_counter() - t0)
    return result, float(statistics.median(times))


#: the columns of :func:`machine`, recorded beside every measured time
MACHINE_COLUMNS = ("node", "cpus", "platform", "when", "load")


def machine() -> dict[str, Any]:
    """Where and when a measurement is made.

    Returns
    -------
    dict
        ``node`` (the host name), ``cpus`` (``os.cpu_count()``), ``platform``
        (``platform.platform()``), ``when`` (UTC, ISO 8601 to the second) and ``load``
        (the load average of the last 5 minutes: other work on a shared machine).
    """
    now = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0)
    load = round(os.getloadavg()[1], 1) if hasattr(os, "getloadavg") else None
    return {"node": platform.node(), "cpus": os.cpu_count(), "platform": platform.platform(),
            "when": now.isoformat().replace("+00:00", "Z"), "load": load}


def record_row(path: str | os.PathLike, row: dict[str, Any], replace: dict[str, Any] | None = None) -> None:
    """Add one row to a CSV table of measurements (atomically), keeping its other rows.

    Columns new to the table are added (empty in the older rows), so a table written
    before a column existed stays readable.

    Parameters
    ----------
    path : path-like
        The table (created with ``row``'s columns if missing).
    row : dict
        Column -> value.
    replace : dict, optional
        Rows whose columns have these values are dropped first (the previous
        measurement of the same thing).
    """
    rows: list[dict[str, Any]] = []
    columns: list[str] = []
    if os.path.exists(path):
        with open(path, newline="") as fh:
            reader = csv.DictReader(fh)
            columns = list(reader.fieldnames or [])
            rows = list(reader)
    if replace:
        rows = [r for r in rows if any(str(r.get(k)) != str(v) for k, v in replace.items())]
    columns += [c for c in row if c not in columns]
    with atomic_write(path, suffix=".csv") as tmp, open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=columns, lineterminator="\n")
        w.writeheader()
        w.writerows(rows + [row])


def renamed_keywords(**renames: str) -> Callable[[F], F]:
    """A decorator that still accepts the old names of renamed keywords.

    ``@renamed_keywords(kind="curve")`` lets ``f(..., kind=v)`` call
    ``f(..., curve=v)`` with a :class:`DeprecationWarning` that names the new
    keyword; giving both the old and the new name (by keyword, or the new one by
    position) raises :class:`~dppla_bench.errors.InputError`.

    Parameters
    ----------
    **renames : str
        ``old=new``: each old keyword and the parameter of the function it now is.

    Returns
    -------
    callable
        The decorator; the function it wraps keeps its name, signature and docstring.

    Raises
    ------
    InputError
        At a call, when a keyword is given under its old and its new name.

    Examples
    --------
    >>> @renamed_keywords(kind="curve")
    ... def shape(curve="linear"):
    ...     return curve
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     shape(kind="bezier"), str(w[0].message)
    ('bezier', 'shape: the keyword kind= is deprecated; use curve= instead')
    """
    def decorate(fn: F) -> F:
        params = list(inspect.signature(fn).parameters.values())
        position = {p.name: i for i, p in enumerate(params)
                    if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)}

        @functools.wraps(fn)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            for old, new in renames.items():
                if old not in kwargs:
                    continue
                if new in kwargs or position.get(new, len(args)) < len(args):
                    raise InputError(f"{fn.__name__}: give {new}= only ({old}= is its old name); got both")
                warn_renamed(f"{fn.__name__}: the keyword {old}=", f"{new}=")
                kwargs[new] = kwargs.pop(old)
            return fn(*args, **kwargs)

        return wrapper  # type: ignore[return-value]

    return decorate


def warn_renamed(old: str, new: str, stacklevel: int = 3) -> None:
    """Warn (:class:`DeprecationWarning`) that ``old`` is deprecated and ``new`` is its name now.

    Parameters
    ----------
    old, new : str
        What the caller used and what to use instead, as the message says them
        (``"select_targets: the keyword kind="``, ``"curve="``).
    stacklevel : int
        As in :func:`warnings.warn`; the default points at the caller of the function
        that calls this one.
    """
    warnings.warn(f"{old} is deprecated; use {new} instead", DeprecationWarning, stacklevel=stacklevel)


#: the exit status of a Blender worker (``python -m ..._blend_worker``,
#: ``..._blender_worker``) when ``bpy`` cannot be imported; the reason is on its stderr
NO_BPY = 3


def bpy_importable() -> bool:
    """Whether ``bpy`` (Blender as a Python module, the optional extra) imports; if not,
    the reason (an ImportError, or a broken native module: its type and message) is
    written to stderr, for the process that runs the worker.

    Returns
    -------
    bool
    """
    try:
        import bpy  # noqa: F401
    except Exception as exc:
        print(f"{type(exc).__name__}: {exc}", file=sys.stderr)
        return False
    return True
