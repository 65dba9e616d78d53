"""The targets of every method at every compression rate."""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from ...data.gestures import Gesture
from ...methods import SPECS, exact_method
from ...keys.selection import budget, interpolation_error, select_targets
from ...utils import atomic_write, time_call


@dataclass(frozen=True)
class TargetSweep:
    """One method's targets of one gesture at every rate of the study.

    Attributes
    ----------
    method : str
    rates : array (R,)
        Compression rates, in the order run.
    n_targets, errors, seconds : arrays (R,)
        Budget, interpolation error and selection time (after a warm-up) per rate.
    targets : tuple of R int64 arrays
        The targets at each rate.
    """

    method: str
    rates: np.ndarray
    n_targets: np.ndarray
    errors: np.ndarray
    seconds: np.ndarray
    targets: tuple[np.ndarray, ...]

    def at(self, k: int) -> np.ndarray:
        """Targets of rate number ``k``."""
        return self.targets[k]

    def index(self, rate: float) -> int:
        """Number of the rate nearest ``rate``."""
        return int(np.argmin(np.abs(self.rates - float(rate))))

    def save(self, path: str | os.PathLike) -> None:
        """Write to ``.npz`` atomically (targets concatenated, with offsets)."""
        offsets = np.cumsum([0] + [len(t) for t in self.targets]).astype(np.int64)
        with atomic_write(path, suffix=".npz") as tmp:
            np.savez(tmp, method=np.array(self.method), rates=self.rates, n_targets=self.n_targets,
                     errors=self.errors, seconds=self.seconds,
                     targets=np.concatenate(self.targets).astype(np.int64), offsets=offsets)

    @classmethod
    def load(cls, path: str | os.PathLike) -> TargetSweep:
        """Read a file written by :meth:`save`."""
        with np.load(path, allow_pickle=False) as z:
            off = z["offsets"]
            tg = z["targets"]
            return cls(method=str(z["method"]), rates=z["rates"], n_targets=z["n_targets"], errors=z["errors"],
                       seconds=z["seconds"], targets=tuple(tg[off[k]: off[k + 1]] for k in range(len(off) - 1)))


def load_sweeps(paths: Iterable[str | os.PathLike]) -> dict[str, TargetSweep]:
    """``{method: TargetSweep}`` from target files, in the given order.

    Parameters
    ----------
    paths : iterable of str or path-like

    Returns
    -------
    dict
    """
    out = {}
    for p in paths:
        s = TargetSweep.load(p)
        out[s.method] = s
    return out


def method_options(name: str, options: Mapping[str, Any] | None, *, fs: float,
                   differentiation: Mapping[str, Any]) -> dict[str, Any]:
    """Keyword options of a method: its config block, plus the study's values its
    spec asks for (``study_inputs``: ``fs``, the differentiation).

    Parameters
    ----------
    name : str
        The method.
    options : mapping or None
        Its config block.
    fs : float
        The study's sampling rate.
    differentiation : mapping
        The config's differentiation block.

    Returns
    -------
    dict
    """
    opts = dict(options or {})
    study = {"fs": lambda: float(fs), "differentiation": lambda: differentiation_options(differentiation)}
    for key in SPECS[name].study_inputs:
        opts.setdefault(key, study[key]())
    return opts


def differentiation_options(differentiation: Mapping[str, Any]) -> dict[str, Any]:
    """``{"method": ..., **params}`` from the config's differentiation block.

    Parameters
    ----------
    differentiation : mapping

    Returns
    -------
    dict
    """
    return {"method": differentiation["method"], **(differentiation.get("params") or {})}


def _warm_up(method: str, options: Mapping[str, Any]) -> None:
    """One run on a tiny input, so that JIT compile is not timed."""
    rng = np.random.default_rng(0)
    select_targets(np.cumsum(rng.normal(size=(64, 3)), axis=0), 12, method, **options)


def run_method(gesture: Gesture, method: str, rates: Sequence[float], options: Mapping[str, Any]) -> TargetSweep:
    """Targets of one method at every rate, with their error and run time.

    Parameters
    ----------
    gesture : Gesture
    method : str
    rates : sequence of float
        Compression rates.
    options : mapping
        The method's keyword options (:func:`method_options`).

    Returns
    -------
    TargetSweep
    """
    _warm_up(method, options)
    n = gesture.n_samples
    out: dict[str, list] = {"n": [], "e": [], "s": [], "t": []}
    for rate in rates:
        M = budget(n, rate)
        tg, sec = time_call(select_targets, gesture.X, M, method, **options)
        out["n"].append(M)
        out["e"].append(interpolation_error(gesture.X, tg))
        out["s"].append(sec)
        out["t"].append(tg)
    return TargetSweep(method=method, rates=np.asarray(rates, float), n_targets=np.asarray(out["n"], np.int64),
                       errors=np.asarray(out["e"]), seconds=np.asarray(out["s"]), targets=tuple(out["t"]))


def figure_targets(sweeps: Mapping[str, TargetSweep], rate: float) -> tuple[npt.NDArray[np.int64], float]:
    """Targets shown in the per-gesture figures: exact DPPLA (else the first
    method) at the rate nearest ``rate``.

    Parameters
    ----------
    sweeps : mapping
        ``{method: TargetSweep}``.
    rate : float

    Returns
    -------
    targets : int array
    rate : float
        The rate used.
    """
    exact = exact_method()
    main = sweeps[exact] if exact in sweeps else next(iter(sweeps.values()))
    k = main.index(rate)
    return main.at(k), float(main.rates[k])
