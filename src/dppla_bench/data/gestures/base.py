"""The gesture container and its file format (``.npz`` with JSON metadata)."""

import json
import os
from dataclasses import dataclass, field

import numpy as np

from ...errors import InputError
from ...utils import atomic_write


@dataclass
class Gesture:
    """A sampled trajectory and what is known of it.

    Attributes
    ----------
    X : array (n_samples, n_dims)
        Positions in metres (orientation parts: radians times a length scale).
    fs : float
        Sampling rate in Hz.
    dX, ddX : array (n_samples, n_dims) or None
        Exact noise-free first and second derivatives (synthetic gestures only).
    boundaries : int array or None
        Sample indices of the true stroke boundaries, where known.
    meta : dict
        Provenance: generator, seed, parameters, source file, units, ...
    """

    X: np.ndarray
    fs: float
    dX: np.ndarray | None = None
    ddX: np.ndarray | None = None
    boundaries: np.ndarray | None = None
    meta: dict = field(default_factory=dict)

    @property
    def n_samples(self) -> int:
        """Number of samples."""
        return self.X.shape[0]

    @property
    def n_dims(self) -> int:
        """Number of dimensions."""
        return self.X.shape[1]


def save_gesture(gesture: Gesture, path: str | os.PathLike[str]) -> None:
    """Write a gesture atomically to ``path`` (``.npz``).

    Parameters
    ----------
    gesture : Gesture
    path : str or path-like
        The ``.npz`` file written (replaced whole, never left half-written).
    """
    arrays = {"X": gesture.X, "fs": np.array(gesture.fs)}
    for name in ("dX", "ddX", "boundaries"):
        value = getattr(gesture, name)
        if value is not None:
            arrays[name] = value
    arrays["meta"] = np.array(json.dumps(gesture.meta, sort_keys=True))
    with atomic_write(path, suffix=".npz") as tmp:
        np.savez(tmp, **arrays)


def load_gesture(path: str | os.PathLike[str]) -> Gesture:
    """Read a gesture written by :func:`save_gesture`.

    Parameters
    ----------
    path : str or path-like
        A ``.npz`` file.

    Returns
    -------
    Gesture
        As it was saved.

    Raises
    ------
    InputError
        If the file cannot be read or is not a gesture file.
    """
    try:
        with np.load(path, allow_pickle=False) as z:
            return Gesture(
                X=z["X"],
                fs=float(z["fs"]),
                dX=z["dX"] if "dX" in z else None,
                ddX=z["ddX"] if "ddX" in z else None,
                boundaries=z["boundaries"] if "boundaries" in z else None,
                meta=json.loads(str(z["meta"])),
            )
    except (OSError, KeyError, ValueError) as exc:
        raise InputError(f"{path}: not a gesture file ({exc})") from None
