"""The compression verdicts: the best DPPLA scheme against every peer and against Blender.

Read from the rate-distortion table (:func:`dppla_bench.compression.rate_distortion.rate_distortion`):

- **against the peers**, per gesture and share of the raw floats: the best DPPLA row
  within the share (origin ``DPPLA``, knots not evenly spaced) against the peers' least
  RMSE, least largest Euclidean error and least largest channel error within the share,
  each peer credited with its own most favourable row (the peers: Blender's Decimate,
  Douglas-Peucker, curvature extrema, uniform keys with a spline, the least-squares
  spline on evenly spaced knots, FITPACK; and every DPPLA row whose knots came out
  evenly spaced, which is the peer's choice). The DPPLA row is the least-RMSE one at or
  below all three peer values when there is one, else the one whose worst ratio is
  largest. A ratio is peer / DPPLA: above 1, DPPLA wins;
- **against Blender**, per gesture and Blender setting up to ``max_share``: Blender's
  errors over those of the best DPPLA row within Blender's own floats (the least-RMSE
  row with all three ratios at least ``margin``, else the one whose worst ratio is
  largest).

:func:`compression_lines` says it in Markdown, for the summary and the README.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ...compression.rate_distortion import DPPLA, SCHEMES, is_blender
from ..pipeline.tables import write_csv

#: the errors compared, as columns of the rate-distortion table
ERRORS: tuple[str, ...] = ("rmse", "max_euclid", "max_channel")
#: the shares of the raw floats the verdicts are given at
SHARES: tuple[float, ...] = (0.02, 0.05, 0.1, 0.2, 0.3)
#: the issue's margin over Blender
MARGIN = 10.0
_EPS = 1e-9


def _pools(sub: pd.DataFrame, share: float) -> tuple[pd.DataFrame, pd.DataFrame]:
    ok = sub[np.isfinite(sub["rmse"]) & (sub["share"] > 0) & (sub["share"] <= share + _EPS)]
    even = ok["even"].astype(bool)
    dppla = ok[(ok["origin"] == DPPLA) & ~even]
    peers = ok[(ok["origin"] == "peer") | ((ok["origin"] == DPPLA) & even)]
    return dppla, peers


def _pick(dppla: pd.DataFrame, others: dict[str, float], margin: float) -> pd.Series:
    """The least-RMSE DPPLA row with every ratio >= margin, else the one with the largest worst ratio."""
    ratios = pd.concat([others[e] / dppla[e].where(dppla[e] > 0, np.nan) for e in ERRORS], axis=1).fillna(np.inf)
    worst = ratios.min(axis=1)
    good = dppla[worst >= margin * (1 - 1e-12)]
    return good.loc[good["rmse"].idxmin()] if len(good) else dppla.loc[worst.idxmax()]


def _verdict(gesture, comparison, share, best, others, by, margin):
    row = {"gesture": gesture, "comparison": comparison, "share": share, "dppla_scheme": best["scheme"],
           "dppla_setting": best["setting"], "dppla_share": best["share"]}
    for e in ERRORS:
        row[f"dppla_{e}"] = best[e]
    for e in ERRORS:
        row[f"other_{e}"], row[f"other_{e}_by"] = others[e], by[e]
    for e in ERRORS:
        row[f"{e}_ratio"] = others[e] / best[e] if best[e] > 0 else np.inf
    row["margin"] = margin
    row["goal"] = bool(min(row[f"{e}_ratio"] for e in ERRORS) >= margin * (1 - 1e-12))
    return row


def compression_summary(rd: pd.DataFrame, shares: Sequence[float] = SHARES, *, max_share: float = 0.31,
                        margin: float = MARGIN) -> pd.DataFrame:
    """The verdicts of the rate-distortion table: the best DPPLA scheme against the peers and Blender.

    Parameters
    ----------
    rd : pandas.DataFrame
        A rate-distortion table (columns of :data:`dppla_bench.compression.rate_distortion.COLUMNS`).
    shares : sequence of float
        The shares of the raw floats compared with the peers.
    max_share : float
        Blender's settings compared up to this share.
    margin : float
        The margin over Blender the goal asks for.

    Returns
    -------
    pandas.DataFrame
        One row per gesture and share (``comparison`` ``"peers"``) and per gesture and
        Blender setting (``comparison`` ``"blender ratio=0.95"``...): the DPPLA row
        (``dppla_scheme``, ``dppla_setting``, ``dppla_share``, ``dppla_rmse``,
        ``dppla_max_euclid``, ``dppla_max_channel``), the other side's errors and who
        has them (``other_<error>``, ``other_<error>_by``), the ratios other / DPPLA
        (``<error>_ratio``), the margin asked (1 for the peers) and ``goal`` (every
        ratio at or above it).
    """
    out = []
    for g, sub in rd.reset_index(drop=True).groupby("gesture", sort=False):
        for s in shares:
            dppla, peers = _pools(sub, s)
            if dppla.empty or peers.empty:
                continue
            others = {e: float(peers[e].min()) for e in ERRORS}
            by = {e: str(peers.loc[peers[e].idxmin(), "scheme"]) for e in ERRORS}
            out.append(_verdict(g, "peers", s, _pick(dppla, others, 1.0), others, by, 1.0))
        blender = sub[sub["scheme"].map(is_blender) & np.isfinite(sub["rmse"])
                      & (sub["share"] <= max_share + _EPS)]
        for _, b in blender.sort_values("share").iterrows():
            dppla, _ = _pools(sub, float(b["share"]))
            if dppla.empty:
                continue
            others = {e: float(b[e]) for e in ERRORS}
            by = dict.fromkeys(ERRORS, f"{b['scheme']} {b['setting']}")
            out.append(_verdict(g, f"blender {b['setting']}", float(b["share"]), _pick(dppla, others, margin),
                                others, by, margin))
    return pd.DataFrame(out)


def write_compression_summary(rd: pd.DataFrame, path: str | os.PathLike, **options: float) -> pd.DataFrame:
    """Write :func:`compression_summary` of a rate-distortion table as CSV.

    Parameters
    ----------
    rd : pandas.DataFrame
        The rate-distortion table.
    path : str or path-like
        The CSV written (atomically).
    **options
        Options of :func:`compression_summary`.

    Returns
    -------
    pandas.DataFrame
        The summary.
    """
    summary = compression_summary(rd, **options)
    write_csv(summary, path)
    return summary


def _fmt(v: float) -> str:
    return f"{v:.3g}"


def _range(values: pd.Series) -> str:
    return f"{values.min():.1f}x to {values.max():.1f}x" if len(values) else "none"


def _peer_name(scheme: str) -> str:
    """A peer's name; a DPPLA scheme among the peers is one whose knots came out evenly spaced."""
    own = scheme in SCHEMES and SCHEMES[scheme].origin == DPPLA
    return f"{scheme} (evenly spaced knots)" if own else scheme


def _losses(rows: pd.DataFrame, unit: float, unit_name: str) -> list[str]:
    out = []
    for r in rows.itertuples():
        what = [f"{e.replace('_', ' ')} {_peer_name(getattr(r, f'other_{e}_by'))} {_fmt(getattr(r, f'other_{e}') * unit)} vs "
                f"{_fmt(getattr(r, f'dppla_{e}') * unit)} {unit_name} ({1 / getattr(r, f'{e}_ratio'):.2f}x)"
                for e in ERRORS if getattr(r, f"{e}_ratio") < r.margin * (1 - 1e-12)]
        out.append(f"{r.gesture} at {r.share:.0%} ({r.dppla_scheme} {r.dppla_setting}): " + "; ".join(what))
    return out


def compression_lines(summary: pd.DataFrame, *, unit: float = 1000.0, unit_name: str = "mm") -> list[str]:
    """Markdown bullets of the compression verdicts, for the summary and the README.

    Parameters
    ----------
    summary : pandas.DataFrame
        :func:`compression_summary` (or the CSV it wrote).
    unit, unit_name : float, str
        Errors are multiplied by ``unit`` and given in ``unit_name`` (X in metres: mm).

    Returns
    -------
    list of str
        One bullet on the peers (where the best DPPLA scheme is at or below every peer's
        RMSE and largest errors, and where a peer still wins, by how much), one on
        Blender (the margins, and where they are under the goal's); none when the
        summary is empty.
    """
    if summary.empty:
        return []
    peers = summary[summary["comparison"] == "peers"]
    blender = summary[summary["comparison"] != "peers"]
    out = []
    if len(peers):
        n_g = peers["gesture"].nunique()
        lost = peers[~peers["goal"].astype(bool)]
        line = (f"- Compression against the peers (uniform and FITPACK splines, Douglas-Peucker, Blender, evenly "
                f"spaced knots; {n_g} gestures, shares {', '.join(f'{s:.0%}' for s in sorted(peers['share'].unique()))} "
                f"of the raw floats): the best DPPLA scheme is at or below every peer's RMSE, largest Euclidean and "
                f"largest channel error in {int(peers['goal'].sum())} of {len(peers)} cases (RMSE ratio "
                f"{_range(peers['rmse_ratio'])}).")
        if len(lost):
            line += " A peer still wins: " + "; ".join(_losses(lost, unit, unit_name)) + "."
        out.append(line)
    if len(blender):
        low = blender[~blender["goal"].astype(bool)]
        margin = float(blender["margin"].iloc[0])
        line = (f"- Compression against Blender's Decimate (per channel, {len(blender)} settings up to "
                f"{blender['share'].max():.0%} of the raw floats, the best DPPLA scheme within Blender's floats): "
                f"Blender's RMSE is {_range(blender['rmse_ratio'])} the DPPLA scheme's, its largest Euclidean error "
                f"{_range(blender['max_euclid_ratio'])}, its largest channel error "
                f"{_range(blender['max_channel_ratio'])}; at least {margin:g}x on all three in "
                f"{int(blender['goal'].sum())} of {len(blender)}.")
        if len(low):
            line += f" Under {margin:g}x: " + "; ".join(
                f"{r.gesture} {r.comparison[len('blender '):]} (RMSE {r.rmse_ratio:.1f}x, largest error "
                f"{r.max_euclid_ratio:.1f}x, channel {r.max_channel_ratio:.1f}x)" for r in low.itertuples()) + "."
        out.append(line)
    return out
