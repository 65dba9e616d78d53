"""Input checks shared by the public functions (one place, clear messages).

Every check of an array, a number, an integer, a choice or a rate raises
:class:`~dppla_bench.errors.InputError` with a message that names the argument
and says what it must be; the other layers call these instead of checking
on their own (the method specs' options, the budget, the curve).
"""

from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from ..errors import InputError


def check_trajectory(X: npt.ArrayLike, name: str = "X", min_samples: int = 2) -> npt.NDArray[np.float64]:
    """Return ``X`` as a C-contiguous float64 ``(n, d)`` array, or raise InputError.

    Parameters
    ----------
    X : array-like (n_samples, n_dims)
        Finite values.
    name : str
        The argument's name in the messages.
    min_samples : int
        Fewest samples accepted.

    Returns
    -------
    numpy.ndarray
        ``X`` as float64, C-contiguous.

    Raises
    ------
    InputError
        If ``X`` is not numeric, not 2-D, has no dimension, too few samples or a
        non-finite value (the message gives the first sample).
    """
    try:
        A = np.asarray(X, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must be a numeric array: {exc}") from None
    if A.ndim == 1:
        raise InputError(
            f"{name} must be 2-D (n_samples, n_dims); got 1-D of length {A.shape[0]}: "
            f"use {name}[:, None] for a single channel"
        )
    if A.ndim != 2:
        raise InputError(f"{name} must be 2-D (n_samples, n_dims); got shape {A.shape}")
    if A.shape[1] < 1:
        raise InputError(f"{name} has no dimensions (shape {A.shape})")
    if A.shape[0] < min_samples:
        raise InputError(f"{name} has {A.shape[0]} samples; at least {min_samples} are needed")
    bad = ~np.isfinite(A)
    if bad.any():
        rows = np.flatnonzero(bad.any(axis=1))
        raise InputError(
            f"{name} has {int(bad.sum())} non-finite values (NaN or inf), first at sample "
            f"{rows[0]}; fill gaps first (dppla_bench.fill_gaps)"
        )
    return np.ascontiguousarray(A)


def check_n_targets(n_targets: int, n_samples: int) -> int:
    """Check a target budget against the number of samples.

    Parameters
    ----------
    n_targets : int
        The budget ``M``, ``2 <= M <= n_samples``.
    n_samples : int

    Returns
    -------
    int
        ``n_targets`` as a Python int.

    Raises
    ------
    InputError
        If it is not an integer, below 2 or above ``n_samples``.
    """
    if isinstance(n_targets, bool) or not isinstance(n_targets, (int, np.integer)):
        raise InputError(f"n_targets must be an integer; got {n_targets!r}")
    n_targets = int(n_targets)
    if n_targets < 2:
        raise InputError(f"n_targets must be at least 2 (both end-points); got {n_targets}")
    if n_targets > n_samples:
        raise InputError(f"n_targets={n_targets} exceeds the number of samples ({n_samples})")
    return n_targets


def check_targets(targets: npt.ArrayLike, n_samples: int) -> npt.NDArray[np.int64]:
    """Check a target index array: sorted, unique, in range, both end-points.

    Parameters
    ----------
    targets : array-like of int
        Sample indices.
    n_samples : int
        Length of the trajectory they index.

    Returns
    -------
    numpy.ndarray of int64
        The indices, C-contiguous.

    Raises
    ------
    InputError
        If they are not 1-D integers starting at 0, ending at ``n_samples - 1``
        and strictly increasing.
    """
    t = np.asarray(targets)
    if t.ndim != 1 or t.size < 2:
        raise InputError(f"targets must be a 1-D array of at least 2 indices; got shape {t.shape}")
    if not np.issubdtype(t.dtype, np.integer):
        if not np.all(np.isfinite(t)) or np.any(t != np.round(t)):
            raise InputError("targets must be integer sample indices")
    t = t.astype(np.int64)
    if t[0] != 0 or t[-1] != n_samples - 1:
        raise InputError(
            f"targets must start at 0 and end at n_samples - 1 = {n_samples - 1}; "
            f"got {t[0]} .. {t[-1]}"
        )
    if np.any(np.diff(t) <= 0):
        raise InputError("targets must be strictly increasing")
    return np.ascontiguousarray(t)


def _bounds(minimum, exclusive_minimum, maximum, exclusive_maximum):
    """The allowed range in words: ``"in [0, 1)"``, ``"> 1"``, ``">= 0"`` or ``""``."""
    low = ("[", minimum) if minimum is not None else ("(", exclusive_minimum)
    high = ("]", maximum) if maximum is not None else (")", exclusive_maximum)
    if low[1] is not None and high[1] is not None:
        return f"in {low[0]}{low[1]:g}, {high[1]:g}{high[0]}"
    if low[1] is not None:
        return f"{'>=' if low[0] == '[' else '>'} {low[1]:g}"
    if high[1] is not None:
        return f"{'<=' if high[0] == ']' else '<'} {high[1]:g}"
    return ""


def _within(v, minimum, exclusive_minimum, maximum, exclusive_maximum):
    return ((minimum is None or v >= minimum) and (exclusive_minimum is None or v > exclusive_minimum)
            and (maximum is None or v <= maximum) and (exclusive_maximum is None or v < exclusive_maximum))


def check_number(value: Any, name: str, *, minimum: float | None = None,
                 exclusive_minimum: float | None = None, maximum: float | None = None,
                 exclusive_maximum: float | None = None) -> float:
    """A finite number within optional bounds, as a float.

    Parameters
    ----------
    value : object
        The value given (a bool or a string is not a number here).
    name : str
        The argument's name in the message.
    minimum, exclusive_minimum, maximum, exclusive_maximum : float, optional
        Bounds: ``value >= minimum``, ``> exclusive_minimum``, ``<= maximum``, ``< exclusive_maximum``.

    Returns
    -------
    float
        ``float(value)``.

    Raises
    ------
    InputError
        If ``value`` is not a finite number within the bounds; the message names
        the argument and the range, e.g. ``rate must be a finite number in [0, 1); got 1.5``.
    """
    bounds = (minimum, exclusive_minimum, maximum, exclusive_maximum)
    v = None
    if not isinstance(value, (bool, np.bool_, str, bytes)):
        try:
            v = float(value)
        except (TypeError, ValueError):
            pass
    if v is None or not np.isfinite(v) or not _within(v, *bounds):
        words = _bounds(*bounds)
        raise InputError(f"{name} must be a finite number{' ' + words if words else ''}; got {value!r}")
    return v


def check_integer(value: Any, name: str, *, minimum: int | None = None, maximum: int | None = None) -> int:
    """An integer (Python or numpy, not a bool) within optional bounds.

    Parameters
    ----------
    value, name
        The value given and the argument's name, as in :func:`check_number`.
    minimum, maximum : int, optional
        Inclusive bounds.

    Returns
    -------
    int
        ``int(value)``.

    Raises
    ------
    InputError
        If ``value`` is not an integer within the bounds (``n_samples must be an
        integer >= 3; got 2``).
    """
    ok = not isinstance(value, (bool, np.bool_)) and isinstance(value, (int, np.integer))
    if not ok or not _within(value, minimum, None, maximum, None):
        words = _bounds(minimum, None, maximum, None)
        raise InputError(f"{name} must be an integer{' ' + words if words else ''}; got {value!r}")
    return int(value)


def check_choice(value: Any, name: str, choices: Sequence[Any]) -> Any:
    """One of a fixed set of values.

    Parameters
    ----------
    value, name
        The value given and the argument's name, as in :func:`check_number`.
    choices : sequence
        The allowed values.

    Returns
    -------
    object
        ``value`` itself.

    Raises
    ------
    InputError
        If ``value`` is not one of ``choices`` (``curve must be one of linear,
        bezier, hermite; got 'spline'``).
    """
    try:
        known = value in choices
    except TypeError:  # an unhashable value in a set or dict of choices
        known = False
    if not known:
        raise InputError(f"{name} must be one of {', '.join(map(str, choices))}; got {value!r}")
    return value


def check_type(value: Any, name: str, kind: type) -> Any:
    """A value of one Python type (a bool, a str, a dict ...).

    Parameters
    ----------
    value, name
        The value given and the argument's name, as in :func:`check_number`.
    kind : type
        The type it must have.

    Returns
    -------
    object
        ``value``, unchanged: an instance of ``kind``.

    Raises
    ------
    InputError
        If ``value`` is not an instance of ``kind`` (``prune must be a bool; got 'yes'``).
    """
    if not isinstance(value, kind):
        raise InputError(f"{name} must be a {kind.__name__}; got {value!r}")
    return value


def check_positive(value: Any, name: str) -> float:
    """A finite, strictly positive number (a sampling rate, a time ...).

    Parameters
    ----------
    value, name
        The value given and the argument's name, as in :func:`check_number`.

    Returns
    -------
    float
        The value, > 0.

    Raises
    ------
    InputError
        If ``value`` is not a finite number > 0.
    """
    return check_number(value, name, exclusive_minimum=0)


def check_rate(rate: Any, name: str = "rate") -> float:
    """A compression rate: the share of samples left out, a finite number in ``[0, 1)``.

    Parameters
    ----------
    rate : object
        The rate given: ``0`` keeps every sample, ``0.95`` one in twenty.
    name : str
        Its name in the message (``rate must be a finite number in [0, 1); got 1.5``).

    Returns
    -------
    float
        The rate as a float.

    Raises
    ------
    InputError
        If the rate is out of ``[0, 1)`` or not a number.
    """
    return check_number(rate, name, minimum=0, exclusive_maximum=1)
