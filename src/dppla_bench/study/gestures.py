"""Stage 1: the study's gestures, made or read, then preprocessed (docs/design.md 1)."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import Any

from ..errors import RecordingError
from ..gestures import Gesture, load_recording, make_gesture
from ..preprocess import lowpass


def noise_label(noise_mm: float) -> str:
    """Canonical text of a noise level: 0.5 -> '0.5mm', 2 -> '2mm'."""
    return f"{float(noise_mm):g}mm"


def gesture_entries(*, synthetic: Sequence[Mapping[str, Any]] = (), recordings: Sequence[Mapping[str, Any]] = (),
                    noise_mm: float | None = None) -> dict[str, dict[str, Any]]:
    """Every gesture of the study, as ``{id: entry}`` in config order.

    Parameters
    ----------
    synthetic, recordings : sequences of mappings
        The config's ``synthetic`` and ``recordings`` entries.
    noise_mm : float, optional
        When given, every synthetic gesture is made at this one noise level
        instead of its own ``noise_mm`` list (the noise sweep).

    Returns
    -------
    dict
        Synthetic gestures get one id per noise level (``reach-0.5mm``),
        recordings keep their name; each entry is ``{"type", "spec"[, "noise_mm"]}``.
    """
    out: dict[str, dict[str, Any]] = {}
    for spec in synthetic:
        levels = [noise_mm] if noise_mm is not None else spec.get("noise_mm", [0.0])
        for noise in levels:
            out[f"{spec['name']}-{noise_label(noise)}"] = {"type": "synthetic", "spec": dict(spec),
                                                          "noise_mm": float(noise)}
    for spec in recordings:
        out[spec["name"]] = {"type": "recording", "spec": dict(spec)}
    return out


def family(entry: Mapping[str, Any]) -> str:
    """The gesture's family: the synthetic entry's name, or the recording's."""
    return str(entry["spec"]["name"])


def build_gesture(entry: Mapping[str, Any], *, fs: float, cutoff_hz: float, order: int, max_gap_s: float,
                  path: str | os.PathLike | None = None) -> Gesture:
    """Make or load one gesture and low-pass it.

    Parameters
    ----------
    entry : mapping
        One value of :func:`gesture_entries`.
    fs : float
        Study sampling rate (Hz); recordings are resampled to it.
    cutoff_hz, order : float, int
        The zero-phase Butterworth low-pass.
    max_gap_s : float
        Longest gap filled in a recording, unless its entry sets its own.
    path : path-like, optional
        The recording's file (required for recordings).

    Returns
    -------
    Gesture
        ``X`` filtered; ``meta["filter"]`` records the filter.
    """
    spec = entry["spec"]
    if entry["type"] == "synthetic":
        g = make_gesture(spec["kind"], n_samples=int(spec["n_samples"]), seed=int(spec["seed"]),
                         noise_mm=entry["noise_mm"], fs=float(fs), **spec.get("params", {}))
    else:
        if path is None or not os.path.isfile(path):
            raise RecordingError(f"recording {spec['name']!r}: file {path} not found")
        g = load_recording(
            os.fspath(path), endpoint=spec["endpoint"], origin=spec["origin"], rate=float(fs),
            max_gap_s=float(spec.get("max_gap_s") or max_gap_s), units=spec.get("units"),
            axes=spec.get("axes"), frames=spec.get("frames"),
        )
    g.X = lowpass(g.X, g.fs, cutoff_hz=float(cutoff_hz), order=int(order))
    g.meta["filter"] = {"cutoff_hz": cutoff_hz, "order": order}
    return g
