"""Blender's F-curve Decimate (``bpy.ops.graph.decimate``) as a peer, run headless.

Each channel becomes a Bezier F-curve with one key per sample; Blender's greedy
decimation removes keys (``ratio`` mode: the share of keys removed; ``error`` mode: the
largest error allowed) and refits the handles. ``bpy`` is the optional extra ``peers``;
it runs in a subprocess, so a missing or crashing Blender gives a result saying so.
Blender stores F-curves in float32: values are sent scaled (default: metres to
millimetres) so that the storage precision is far below any error measured.
"""

import os
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from ...signals.validation import check_trajectory
from ...utils import NO_BPY
from ...errors import InputError

#: floats Blender stores per key and channel: frame, value, two 2-D handles
FLOATS_PER_KEY = 6


@dataclass
class BlenderResult:
    """What Blender kept.

    Attributes
    ----------
    available : bool
        False when Blender could not be run (``message`` says why).
    message : str
    keys : list of arrays (k_j, 6)
        Per channel: frame (= sample index), value, left handle (frame, value),
        right handle (frame, value), in the units of X.
    reconstruction : array (n, d) or None
        The F-curves evaluated at every sample.
    """

    available: bool
    message: str
    keys: list = field(default_factory=list)
    reconstruction: np.ndarray | None = None

    @property
    def n_keys(self):
        """Keys per channel."""
        return [len(k) for k in self.keys]

    @property
    def stored_floats(self):
        """Honest count: frame, value and two 2-D handles per key per channel."""
        return FLOATS_PER_KEY * sum(self.n_keys)


def blender_decimate(X: npt.ArrayLike, *, mode: str = "ratio", ratio: float = 0.5,
                     max_error: float = 1e-3, scale: float = 1000.0, timeout: float = 1800.0,
                     python: str | None = None) -> BlenderResult:
    """Decimate each channel of ``X`` with Blender.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    mode : {"ratio", "error"}
        ``"ratio"``: remove the share ``ratio`` of the keys of each channel;
        ``"error"``: remove keys while the error stays below ``max_error`` (units of X).
    ratio : float
        In ``(0, 1)``.
    max_error : float
        Blender's ``remove_error_margin``, in the units of X.
    scale : float
        Values are multiplied by this inside Blender (float32 storage).
    timeout : float
        Seconds before the Blender process is stopped.
    python : str, optional
        Interpreter with ``bpy`` installed; default this one.

    Returns
    -------
    BlenderResult
        ``available`` False (and why, in ``message``) when Blender cannot be run.
    """
    setting = (mode, ratio if mode == "ratio" else max_error)
    return blender_decimate_many(X, [setting], scale=scale, timeout=timeout, python=python)[0]


def blender_decimate_many(X: npt.ArrayLike, settings: list[tuple[str, float]], *, scale: float = 1000.0,
                          timeout: float = 1800.0, python: str | None = None) -> list[BlenderResult]:
    """:func:`blender_decimate` at several settings in one Blender process.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    settings : list of (str, float)
        ``(mode, value)``: ``("ratio", share removed)`` or ``("error", margin in units of X)``.
    scale, timeout, python
        As in :func:`blender_decimate`.

    Returns
    -------
    list of BlenderResult
        One per setting, in order.

    Raises
    ------
    InputError
        If a mode is unknown or a value out of range.
    """
    X = check_trajectory(X)
    for mode, value in settings:
        if mode not in ("ratio", "error"):
            raise InputError(f"mode must be 'ratio' or 'error'; got {mode!r}")
        if mode == "ratio" and not 0.0 < float(value) < 1.0:
            raise InputError(f"ratio must be in (0, 1); got {value!r}")
        if mode == "error" and not float(value) > 0.0:
            raise InputError(f"max_error must be > 0; got {value!r}")
    factors = [float(v) if m == "ratio" else 0.5 for m, v in settings]
    margins = [float(v) * scale if m == "error" else 1.0 for m, v in settings]
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = os.path.join(tmp, "in.npz"), os.path.join(tmp, "out.npz")
        np.savez(src, X=X * scale, modes=np.array([m for m, _ in settings]), factors=np.array(factors),
                 margins=np.array(margins))
        cmd = [python or sys.executable, "-m", "dppla_bench.compression.peers._blender_worker", src, dst]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        except (OSError, subprocess.TimeoutExpired) as exc:
            return [BlenderResult(False, f"Blender not run: {exc}") for _ in settings]
        if proc.returncode == NO_BPY:
            why = f"Blender not available (install the 'peers' extra): {proc.stderr.strip()}"
            return [BlenderResult(False, why) for _ in settings]
        if proc.returncode != 0 or not os.path.exists(dst):
            tail = (proc.stderr.strip().splitlines() or ["no message"])[-1]
            return [BlenderResult(False, f"Blender failed (exit {proc.returncode}): {tail}") for _ in settings]
        out = []
        with np.load(dst) as z:
            version = str(z["version"])
            for i in range(len(settings)):
                keys = [z[f"s{i}_keys{j}"] / scale for j in range(X.shape[1])]
                for k in keys:
                    k[:, [0, 2, 4]] *= scale  # frames are not scaled
                out.append(BlenderResult(True, f"Blender {version}", keys, z[f"s{i}_Y"] / scale))
    return out
