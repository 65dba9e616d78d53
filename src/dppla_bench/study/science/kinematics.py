"""A gesture's instantaneous kinematics, estimated once per differentiation setting.

The estimate (the filtered trajectory differentiated as configured) and, for a
synthetic gesture, the exact ground truth. One job writes them
(``{study}/kinematics/{gesture}.npz``); the analysis, the segmentation, the
figures and the compression benchmark read that file instead of differentiating
again.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from ...data.gestures import Gesture
from ...signals.kinematics import (
    LINEAR_TIME, cutoff_hz, derivative_gain, derivatives, kinematic_measures, kinematics,
)
from ...utils import atomic_write

#: the per-sample measures of a reference, in the order of every table
MEASURE_COLUMNS = ("speed", "acceleration", "curvature")


@dataclass(frozen=True)
class GestureKinematics:
    """Instantaneous kinematics of one gesture.

    Attributes
    ----------
    dX, ddX : arrays (n_samples, n_dims)
        The estimated first and second derivatives (units of X per second, per
        second squared).
    estimated : pandas.DataFrame
        ``speed``, ``acceleration`` (tangential) and ``curvature`` from ``dX, ddX``.
    exact : pandas.DataFrame or None
        The same from the exact derivatives (synthetic gestures only).
    """

    dX: np.ndarray
    ddX: np.ndarray
    estimated: pd.DataFrame
    exact: pd.DataFrame | None

    def references(self) -> dict[str, pd.DataFrame | None]:
        """``{"estimated": df, "exact": df or None}``, the references of every correlation.

        Returns
        -------
        dict
        """
        return {"estimated": self.estimated, "exact": self.exact}

    def product(self) -> np.ndarray:
        """``v kappa`` at every sample (the estimate): what the segmentation codes.

        Returns
        -------
        numpy.ndarray (n_samples,)
        """
        return (self.estimated["speed"] * self.estimated["curvature"]).to_numpy()

    def save(self, path: str | os.PathLike) -> None:
        """Write to ``.npz`` atomically.

        Parameters
        ----------
        path : str or path-like
        """
        arrays = {"dX": self.dX, "ddX": self.ddX}
        arrays.update({f"estimated_{c}": self.estimated[c].to_numpy() for c in MEASURE_COLUMNS})
        if self.exact is not None:
            arrays.update({f"exact_{c}": self.exact[c].to_numpy() for c in MEASURE_COLUMNS})
        with atomic_write(path, suffix=".npz") as tmp:
            np.savez(tmp, **arrays)

    @classmethod
    def load(cls, path: str | os.PathLike) -> GestureKinematics:
        """Read a file written by :meth:`save`.

        Parameters
        ----------
        path : str or path-like

        Returns
        -------
        GestureKinematics
        """
        with np.load(path, allow_pickle=False) as z:
            frames = {}
            for ref in ("estimated", "exact"):
                if f"{ref}_speed" in z:
                    frames[ref] = pd.DataFrame({c: z[f"{ref}_{c}"] for c in MEASURE_COLUMNS})
            return cls(dX=z["dX"], ddX=z["ddX"], estimated=frames["estimated"], exact=frames.get("exact"))


def estimate_kinematics(gesture: Gesture, *, differentiation: Mapping[str, Any]) -> GestureKinematics:
    """Differentiate the gesture as configured; the exact measures where it has them.

    Parameters
    ----------
    gesture : Gesture
        The preprocessed gesture.
    differentiation : mapping
        The config's differentiation block (``method``, ``params``).

    Returns
    -------
    GestureKinematics
    """
    # imported here: the targets import the methods (numba), which a kinematics job needs not
    from .targets import differentiation_options

    d = differentiation_options(differentiation)
    dX, ddX = derivatives(gesture.X, gesture.fs, d.pop("method"), **d)
    estimated = pd.DataFrame(dict(zip(MEASURE_COLUMNS, kinematic_measures(dX, ddX))))
    exact = None
    if gesture.dX is not None:
        exact = pd.DataFrame(dict(zip(MEASURE_COLUMNS, kinematic_measures(gesture.dX, gesture.ddX))))
    return GestureKinematics(dX=np.asarray(dX), ddX=np.asarray(ddX), estimated=estimated, exact=exact)


#: frequencies of the frequency responses (Hz)
_FREQUENCIES = np.arange(0.5, 30.01, 0.25)


def evaluate_differentiation(gid: str, gesture: Gesture, candidates: Sequence[Mapping[str, Any]],
                             edge_s: float = 0.1) -> pd.DataFrame:
    """Error of each differentiation candidate against the exact derivatives.

    Rows: ``gesture, noise_mm, method, params, speed_rel_rmse,
    acceleration_rel_rmse, curvature_log_mdae, speed_log_r, curvature_log_r``
    (samples within ``edge_s`` of either end left out). The candidates' frequency
    responses, which depend only on the sampling rate, are :func:`choose_differentiation`'s.

    Parameters
    ----------
    gid : str
    gesture : Gesture
        With exact derivatives.
    candidates : sequence of mapping
        ``{"method", "params"}`` each.
    edge_s : float

    Returns
    -------
    pandas.DataFrame
    """
    sp0, acc0, k0 = kinematic_measures(gesture.dX, gesture.ddX)
    e = int(round(edge_s * gesture.fs))
    sl = slice(e, gesture.n_samples - e)
    rows = []
    for cand in candidates:
        params = dict(cand.get("params") or {})
        df = kinematics(gesture.X, gesture.fs, method=cand["method"], **params)
        sp, acc, k = (df[c].to_numpy()[sl] for c in ("speed", "acceleration", "curvature"))
        t_sp, t_acc, t_k = sp0[sl], acc0[sl], k0[sl]
        ok = np.isfinite(k) & np.isfinite(t_k) & (k > 0) & (t_k > 0)
        lv = (sp > 0) & (t_sp > 0)
        rows.append({
            "gesture": gid, "noise_mm": float(gesture.meta.get("noise_mm", np.nan)),
            "method": cand["method"], "params": json.dumps(params, sort_keys=True),
            "speed_rel_rmse": float(np.sqrt(np.mean((sp - t_sp) ** 2)) / np.sqrt(np.mean(t_sp**2))),
            "acceleration_rel_rmse": float(np.sqrt(np.mean((acc - t_acc) ** 2)) / np.sqrt(np.mean(t_acc**2))),
            "curvature_log_mdae": float(np.median(np.abs(np.log(k[ok]) - np.log(t_k[ok])))),
            "speed_log_r": float(np.corrcoef(np.log(sp[lv]), np.log(t_sp[lv]))[0, 1]),
            "curvature_log_r": float(np.corrcoef(np.log(k[ok]), np.log(t_k[ok]))[0, 1]),
            "fs": float(gesture.fs),
        })
    return pd.DataFrame(rows)


#: the error columns the choice ranks the candidates on
_ERRORS = ("speed_rel_rmse", "acceleration_rel_rmse", "curvature_log_mdae")


def filter_cutoff(fs: float, cutoff: float, order: int) -> float:
    """The -3 dB frequency of the zero-phase position filter (below its nominal cut-off:
    filtering forwards and backwards squares the gain).

    Parameters
    ----------
    fs, cutoff : float
        Sampling rate and the filter's nominal cut-off (Hz).
    order : int

    Returns
    -------
    float
    """
    from ...signals.preprocess import lowpass  # imported here: scipy.signal costs a second

    freqs = _FREQUENCIES[_FREQUENCIES < fs / 2]
    t = np.arange(int(round(20.0 * fs))) / fs
    edge = int(round(2.0 * fs))
    gains = []
    for f in freqs:
        x = np.sin(2 * np.pi * f * t)
        y = lowpass(np.c_[x], fs, cutoff_hz=cutoff, order=order)[:, 0]
        gains.append(np.sqrt(np.mean(y[edge:-edge] ** 2) / np.mean(x[edge:-edge] ** 2)))
    return cutoff_hz(np.asarray(gains), freqs)


def choose_differentiation(table: pd.DataFrame, *, filter_block: Mapping[str, Any]) -> pd.DataFrame:
    """The differentiation chosen by the study's stated criterion, marked in the table.

    The criterion: among the candidates whose derivative passes at least the band
    of the position filter (``cutoff_hz >= filter_cutoff_hz`` on every gesture, so
    that the instantaneous reference is not low-passed more than the signal the
    targets are chosen on) and whose cost grows linearly with the samples (a
    fixed-width filter, :data:`dppla_bench.signals.kinematics.LINEAR_TIME`: the
    study differentiates gestures of 10000 samples, every value of its sweeps and
    the curvature-extrema baseline at every rate), the one whose errors against the
    exact derivatives rank best on average (the mean over gestures of its rank in
    each of speed, tangential acceleration and log-curvature error).

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`evaluate_differentiation` rows of every synthetic gesture.
    filter_block : mapping
        The config's ``filter`` block (``cutoff_hz``, ``order``): the position filter.

    Returns
    -------
    pandas.DataFrame
        The table with the frequency responses, ``cutoff_hz`` (where the
        candidate's derivative falls 3 dB below the ideal one, at the gesture's
        rate) beside ``filter_cutoff_hz`` (the position filter's -3 dB frequency,
        :func:`filter_cutoff`), and ``passes_filter_band``, ``linear_time``,
        ``mean_rank`` and ``chosen`` (one candidate, or none when none qualifies).
    """
    t = table.copy()
    t["candidate"] = t["method"] + " " + t["params"]
    cut, filt = {}, {}
    for (cand, fs), g in t.groupby(["candidate", "fs"], sort=False):
        freqs = _FREQUENCIES[_FREQUENCIES < fs / 2]
        params = json.loads(g["params"].iloc[0])
        cut[cand, fs] = cutoff_hz(derivative_gain(g["method"].iloc[0], fs, freqs, **params), freqs)
        if fs not in filt:
            filt[fs] = filter_cutoff(fs, float(filter_block["cutoff_hz"]), int(filter_block["order"]))
    t["cutoff_hz"] = [cut[c, f] for c, f in zip(t["candidate"], t["fs"])]
    t["filter_cutoff_hz"] = t["fs"].map(filt)
    t["passes_filter_band"] = t.groupby("candidate")["cutoff_hz"].transform("min") >= t["filter_cutoff_hz"].max()
    ranks = t.groupby("gesture")[list(_ERRORS)].rank(method="average").mean(axis=1)
    t["mean_rank"] = ranks.groupby(t["candidate"]).transform("mean")
    t["linear_time"] = t["method"].map(LINEAR_TIME).fillna(False).astype(bool)
    ok = t[t["passes_filter_band"] & t["linear_time"]]
    best = ok.loc[ok["mean_rank"].idxmin(), "candidate"] if len(ok) else None
    t["chosen"] = t["candidate"] == best
    return t.drop(columns="candidate")


def differentiation_line(table: pd.DataFrame, differentiation: Mapping[str, Any]) -> str:
    """One line for the summary: the configured differentiation against the criterion's choice.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`choose_differentiation`'s table.
    differentiation : mapping
        The config's differentiation block.

    Returns
    -------
    str
    """
    t = table.assign(candidate=table["method"] + " " + table["params"])
    mine = f"{differentiation['method']} {json.dumps(dict(differentiation.get('params') or {}), sort_keys=True)}"
    chosen = t.loc[t["chosen"].astype(bool), "candidate"]
    best = chosen.iloc[0] if len(chosen) else "none"
    cut = t[t["candidate"] == mine]["cutoff_hz"]
    keeps = f"keeps {cut.min():.1f} Hz" if len(cut) else "is not among the candidates"
    agree = "the criterion's choice" if best == mine else f"not the criterion's choice ({best})"
    band = t[t["passes_filter_band"].astype(bool)]
    top = band.loc[band["mean_rank"].idxmin()] if len(band) else None
    slow = (f"; {top['candidate']} ranks better ({top['mean_rank']:.2f} against "
            f"{t.loc[t['candidate'] == best, 'mean_rank'].min():.2f}) but its cost grows faster than the samples"
            if top is not None and top["candidate"] != best and not bool(top["linear_time"]) else "")
    return (f"- Differentiation of the reference: {mine} {keeps} at -3 dB against the position filter's "
            f"{t['filter_cutoff_hz'].max():.2f} Hz; it is {agree} (the least error rank among the linear-time "
            f"candidates that keep the filter's band{slow}; `tables/differentiation.csv`).")
