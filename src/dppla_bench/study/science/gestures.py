"""The study's gestures, made or read, then preprocessed (docs/design.md 1)."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import Any

from ...errors import RecordingError
from ...data.gestures import Gesture, load_recording, make_gesture
from ...signals.preprocess import lowpass


def noise_label(noise_mm: float) -> str:
    """Canonical text of a noise level: 0.5 -> '0.5mm', 2 -> '2mm'.

    Parameters
    ----------
    noise_mm : float

    Returns
    -------
    str
    """
    return f"{float(noise_mm):g}mm"


def gesture_entries(*, synthetic: Sequence[Mapping[str, Any]] = (), recordings: Sequence[Mapping[str, Any]] = (),
                    noise_mm: float | None = None) -> dict[str, dict[str, Any]]:
    """Every gesture of the study, as ``{id: entry}`` in config order.

    Parameters
    ----------
    synthetic, recordings : sequences of mappings
        The config's ``synthetic`` and ``recordings`` entries. A synthetic entry
        with ``seeds: [...]`` is a family: one gesture per seed and noise level.
    noise_mm : float, optional
        When given, every synthetic gesture is made at this one noise level
        instead of its own ``noise_mm`` list (the noise sweep).

    Returns
    -------
    dict
        Ids ``name-<noise>mm`` (one seed) or ``name_s<seed>-<noise>mm`` (a family);
        recordings keep their name. Each entry: ``type``, ``spec``, ``family``
        (``name-<noise>mm``, or the recording's name), ``seed``, ``source``
        (synthetic / recorded), ``primary`` (the first seed of a family and every
        recording: the gestures shown in per-gesture figures and synthesised), and
        ``noise_mm`` for synthetic gestures.
    """
    out: dict[str, dict[str, Any]] = {}
    for spec in synthetic:
        levels = [noise_mm] if noise_mm is not None else spec.get("noise_mm", [0.0])
        seeds = spec.get("seeds") or [spec.get("seed", 0)]
        for noise in levels:
            fam = f"{spec['name']}-{noise_label(noise)}"
            for k, seed in enumerate(seeds):
                gid = fam if not spec.get("seeds") else f"{spec['name']}_s{seed}-{noise_label(noise)}"
                one = {k: v for k, v in spec.items() if k != "seeds"} | {"seed": int(seed)}
                out[gid] = {"type": "synthetic", "spec": one, "noise_mm": float(noise),
                            "family": fam, "seed": int(seed), "source": "synthetic", "primary": k == 0}
    for spec in recordings:
        out[spec["name"]] = {"type": "recording", "spec": dict(spec), "family": spec["name"], "seed": 0,
                             "source": "recorded", "primary": True}
    return out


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

    Raises
    ------
    RecordingError
        If a recording's file is missing or unusable.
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


def gesture_from_config(entry: Mapping[str, Any], conf: Mapping[str, Any], *,
                        path: str | os.PathLike | None = None) -> Gesture:
    """One gesture as a run's config makes it: the one place that reads ``fs``, the
    ``filter`` block and ``max_gap_s`` for :func:`build_gesture`.

    Parameters
    ----------
    entry : mapping
        One value of :func:`gesture_entries`.
    conf : mapping
        A run's config, or any mapping with its ``fs``, ``filter`` (``cutoff_hz``,
        ``order``) and ``max_gap_s`` (a rule's params, for instance).
    path : path-like, optional
        The recording's file (required for recordings).

    Returns
    -------
    Gesture

    Raises
    ------
    RecordingError
        If a recording's file is missing or unusable.
    """
    block = conf["filter"]
    return build_gesture(entry, fs=float(conf["fs"]), cutoff_hz=block["cutoff_hz"], order=block["order"],
                         max_gap_s=conf["max_gap_s"], path=path)
