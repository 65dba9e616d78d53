"""Rate-distortion: reconstruction error against the numbers each scheme stores.

The rate is the count of stored floats as a share of the raw ``n d``; every scheme is
counted honestly: key and knot times, values and coefficients, plus Bezier handles
(``2 d`` per segment) or Hermite tangents (``d`` per key); evenly spaced keys or knots
store no times; Blender stores a frame, a value and two 2-D handles per key and
channel. The distortion is given three ways, in the units of X: the RMS error per
sample ``sqrt(SSE / n)``, the largest Euclidean error of a sample (``max_euclid``) and
the largest error of one coordinate (``max_channel``).

Schemes (:data:`SCHEMES`) are of two families: ``"DPPLA"`` (the DPPLA dynamic program
chooses the keys or the knot density) and ``"peer"`` (what compressors already use:
Blender's Decimate, Douglas-Peucker, curvature extrema, uniform keys with a spline, the
least-squares spline on evenly spaced knots, FITPACK's adaptive knots). Keyed schemes
run at the largest key count within each float budget, including the budgets Blender's
points used, so that the comparison is at equal stored floats; the budget schemes (the
splines) run at every budget up to ``max_share`` of the raw floats. A DPPLA row whose
knots came out evenly spaced is marked ``even``: the peer's choice, not the dynamic
program's, so :func:`compression_summary` counts it as a peer.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import partial
from typing import Any

import numpy as np
import numpy.typing as npt
import pandas as pd

from ..errors import InputError
from .peers import blender_decimate, blender_decimate_many, fitpack, fitpack_channels, uniform_lsq, uniform_spline
from ..keys.allocation import per_channel_keys
from ..keys.reconstruct import derivative, reconstruct, reconstruction_errors, stored_floats
from ..keys.selection import select_targets
from ..keys.spline_keys import density_spline, density_table, dppla_knot_spline, knots_of
from ..keys.splines import Fit, evaluate_spline, lp_refit
from ..methods import exact_method
from ..utils import warn_renamed


#: the origin of the schemes whose keys or knot density the DPPLA dynamic program chooses
DPPLA = "DPPLA"


@dataclass
class Context:
    """One trajectory under compression, with what the schemes share between budgets.

    Attributes
    ----------
    X : array (n, d)
    V : array (n, d) or None
        The Hermite derivative (units per second).
    fs : float
        Sampling rate (Hz).
    cache : dict
        The density splines' cost tables and FITPACK's fits, by scheme and budget.
    """

    X: np.ndarray
    V: np.ndarray | None
    fs: float
    cache: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Scheme:
    """A compression scheme of the table: how it runs and how every output names it.

    The registry (:data:`SCHEMES`, and :data:`BLENDER` for Blender's rows) is the one
    place a scheme is said: the config schema's enums, the figures' styles, the
    paper's rows and the README's explanations are all read from it.

    Attributes
    ----------
    origin : {"DPPLA", "peer"}
        Whose scheme it is: DPPLA's own, or a peer it is compared with.
    form : str
        What the scheme fits and stores. Keyed schemes: their curve (``"linear"``,
        ``"bezier"``, ``"hermite"``), or ``"spline"`` (uniform keys and a cubic spline);
        ``"budget"`` for a scheme run at a float budget (``run``); ``"blender"`` for
        Blender's Decimate.
    method : str or None
        The keyed schemes' selection method.
    run : callable or None
        ``run(context, budget) -> Fit`` of a budget scheme.
    label : str
        Its name in figures and tables (the code's own name where empty).
    about : str
        What the code means, in one sentence (the README's and the docs' explanation).
    style : (int, str, str) or None
        The figures' colour index, line style and marker (a spare style where None).
    needs : tuple of str
        What it needs beyond the base install (``"bpy"``: Blender as a Python module).
    """

    origin: str
    form: str
    method: str | None = None
    run: Callable[[Context, float], Fit] | None = None
    label: str = ""
    about: str = ""
    style: tuple[int, str, str] | None = None
    needs: tuple[str, ...] = ()

    @property
    def kind(self) -> str:
        """The old name of :attr:`form` (deprecated)."""
        warn_renamed("Scheme.kind", "Scheme.form")
        return self.form

    def title(self, name: str) -> str:
        """The scheme's label, or its code's words where it has none.

        Parameters
        ----------
        name : str
            Its key in the registry.

        Returns
        -------
        str
        """
        return self.label or name.replace("_", " ")


#: the density splines' options in the study: a coarser boundary grid and a shorter
#: refinement than the library's defaults (a fifth of the time; on the eight gestures the verdicts
#: are the same and the RMSE ratios to the best peer 3 % lower); with many groups (a skeleton's
#: points) a coarser grid still (one segmentation per group and multiplier)
DENSITY_OPTIONS: dict[str, Any] = {"sweeps": 1, "min_step": 4.0, "grid": 150, "many_groups": 8, "grid_many": 60}


def _density(ctx, budget, *, k, per_channel=False, group_size=None, p=2.0):
    key = ("table", k, per_channel, group_size)
    if key not in ctx.cache:
        ctx.cache[key] = density_table(ctx.X, k=k, per_channel=per_channel, group_size=group_size)
    n = len(ctx.X)
    o = DENSITY_OPTIONS
    grid = o["grid"] if len(ctx.cache[key].channels) < o["many_groups"] else o["grid_many"]
    res = density_spline(ctx.X, budget, k=k, per_channel=per_channel, group_size=group_size, table=ctx.cache[key],
                         grid_step=max(1, n // grid), sweeps=o["sweeps"], min_step=o["min_step"])
    fit = res.fit()
    if p != 2.0:  # the same knots, coefficients of the least L_p norm of each group's per-sample error
        Y = np.empty_like(ctx.X)
        for b, c, ch in zip(res.boundaries, res.counts, res.channels):
            Y[:, ch] = evaluate_spline(lp_refit(ctx.X[:, ch], knots_of(b, c), k=k, p=p)[0], n)
        fit = Fit(Y, fit.stored_floats, fit.n_keys, fit.setting, fit.even)
    return fit


def _fitpack(ctx, budget, *, which):
    key = ("fitpack", budget)
    if key not in ctx.cache:
        ctx.cache[key] = fitpack(ctx.X, budget)
    return ctx.cache[key][which]


def _spline_schemes() -> dict[str, Scheme]:
    dp = {}
    for k in (3, 5):
        deg = {3: "cubic", 5: "quintic"}[k]
        dp[f"dppla_density{k}"] = Scheme(
            DPPLA, "budget", run=partial(_density, k=k), label=f"DPPLA knot density, {deg}",
            about=f"a least-squares {deg} spline whose knot density along time the DPPLA dynamic program "
                  "chooses, the knots shared by every channel")
        dp[f"dppla_density{k}_pc"] = Scheme(
            DPPLA, "budget", run=partial(_density, k=k, per_channel=True), label=f"DPPLA knot density, {deg}, per channel",
            about=f"as dppla_density{k}, with knots of its own for each channel (pc: per channel) and the float "
                  "budget split between the channels")
    dp["dppla_density5_l4"] = Scheme(
        DPPLA, "budget", run=partial(_density, k=5, p=4.0), label="DPPLA knot density, quintic, L4",
        about="dppla_density5's knots with coefficients of the least L4 norm of the per-sample error (l4), "
              "which trades RMSE for a smaller largest error")
    for k in (3, 5):  # per point of three coordinates: a skeleton's joints
        deg = {3: "cubic", 5: "quintic"}[k]
        dp[f"dppla_density{k}_pp"] = Scheme(
            DPPLA, "budget", run=partial(_density, k=k, group_size=3), label=f"DPPLA knot density, {deg}, per point",
            about=f"as dppla_density{k}, with knots of their own for each point of three coordinates (pp: per "
                  "point, a skeleton's joint or marker)")
    dp["dppla_density5_pp_l4"] = Scheme(
        DPPLA, "budget", run=partial(_density, k=5, group_size=3, p=4.0), label="DPPLA knot density, quintic, per point, L4",
        about="dppla_density5_pp's knots with the coefficients of least L4 error norm")
    dp["dppla_knots3"] = Scheme(
        DPPLA, "budget", run=lambda c, b: dppla_knot_spline(c.X, b), label="DPPLA knots, cubic",
        about="a least-squares cubic spline on knots placed at DPPLA's optimal targets")
    for curve in ("linear", "bezier"):
        dp[f"dppla_{curve}_pc"] = Scheme(
            DPPLA, "budget",
            run=partial(lambda c, b, curve: per_channel_keys(c.X, b, curve=curve, fs=c.fs), curve=curve),
            label=f"DPPLA {curve} keys, per channel",
            about=f"DPPLA's {curve} keys chosen for each channel alone, the float budget split between the channels")
    peers = {f"uniform_lsq{k}": Scheme(
        "peer", "budget", run=partial(lambda c, b, k: uniform_lsq(c.X, b, k=k), k=k),
        label=f"uniform knots, {'cubic' if k == 3 else 'quintic'} LSQ",
        about=f"the least-squares spline of degree {k} on evenly spaced knots") for k in (3, 5)}
    peers["fitpack"] = Scheme("peer", "budget", run=partial(_fitpack, which=0), label="FITPACK smoothing spline",
                              about="FITPACK's smoothing spline (scipy's splprep), whose knots it adds where the "
                                    "error is largest")
    peers["fitpack_lsq"] = Scheme("peer", "budget", run=partial(_fitpack, which=1), label="FITPACK knots, LSQ",
                                  about="the least-squares cubic spline on FITPACK's adaptive knots")
    peers["fitpack_channels"] = Scheme("peer", "budget", run=lambda c, b: fitpack_channels(c.X, b),
                                       label="FITPACK per channel",
                                       about="FITPACK's smoothing spline fitted to each channel alone")
    return dp | peers


#: scheme name -> :class:`Scheme`: the keyed schemes of before, then the splines and
#: per-channel keys (DPPLA) and the spline peers
SCHEMES: dict[str, Scheme] = {
    "dppla_linear": Scheme(DPPLA, "linear", exact_method(), label="DPPLA, linear", style=(0, "-", "o"),
                           about="DPPLA's optimal keys joined by straight lines (the paper's targets)"),
    "dppla_bezier": Scheme(DPPLA, "bezier", exact_method(), label="DPPLA, Bezier", style=(1, "-", "s"),
                           about="DPPLA's optimal keys joined by cubic Bezier segments whose handles it fits"),
    "dppla_hermite": Scheme(DPPLA, "hermite", exact_method(), label="DPPLA, Hermite", style=(2, "-", "^"),
                            about="DPPLA's optimal keys joined by cubic Hermite segments with the measured "
                                  "velocity as tangents"),
    "douglas_peucker": Scheme("peer", "linear", "douglas_peucker", label="Douglas-Peucker", style=(3, "--", "v"),
                              about="Douglas-Peucker's greedy keys joined by straight lines"),
    "curvature_extrema": Scheme("peer", "linear", "curvature_extrema", label="curvature extrema",
                                style=(4, "--", "x"), about="the curvature's extrema as keys, joined by straight lines"),
    "uniform_spline": Scheme("peer", "spline", "uniform", label="uniform keys + spline", style=(5, "--", "d"),
                             about="evenly spaced keys through which a cubic spline passes"),
} | _spline_schemes()

#: Blender's Decimate rows (run where bpy imports; ``rate_distortion.blender``)
BLENDER: dict[str, Scheme] = {
    f"blender_{mode}": Scheme("peer", "blender", label=f"Blender Decimate ({mode})", style=(k, ":", mk),
                              needs=("bpy",),
                              about=f"Blender's F-curve Decimate in its {mode} mode, one F-curve per channel")
    for mode, k, mk in (("ratio", 6, "P"), ("error", 7, "*"))
}


def scheme_of(name: str) -> Scheme | None:
    """A table's scheme by its name (a runnable scheme or a Blender row), or None.

    Parameters
    ----------
    name : str

    Returns
    -------
    Scheme or None
    """
    return SCHEMES.get(name) or BLENDER.get(name)


def is_blender(name: str) -> bool:
    """Whether a table's scheme is one of Blender's rows.

    Parameters
    ----------
    name : str

    Returns
    -------
    bool
    """
    return name in BLENDER


COLUMNS = ["gesture", "scheme", "setting", "n_keys", "stored_floats", "share", "sse", "rmse", "status",
           "max_euclid", "max_channel", "origin", "even"]


#: the suffix of a whole-posture gesture's label (``salsa_09:all``)
WHOLE = ":all"


def keys_within(form: str, budget: float, n: int, d: int) -> int:
    """The most keys whose stored floats fit in ``budget``.

    Parameters
    ----------
    form : {"linear", "bezier", "hermite", "spline"}
        A keyed scheme's :attr:`Scheme.form`.
    budget : float
        Stored floats allowed.
    n, d : int
        Samples and dimensions of the trajectory (at most ``n`` keys).

    Returns
    -------
    int
        The key count, 0 if fewer than 2 fit.
    """
    per = {"linear": 1 + d, "bezier": 1 + 3 * d, "hermite": 1 + 2 * d, "spline": d}[form]
    M = int((budget + (2 * d if form == "bezier" else 0)) // per)
    M = min(M, n)
    while M >= 2 and _floats(form, M, d) > budget:
        M -= 1
    return M if M >= 2 else 0


def _floats(form, M, d):
    if form == "spline":
        return stored_floats("linear", M, d, uniform_times=True)
    return stored_floats(form, M, d)


def _keyed(X, V, fs, scheme, M):
    s = SCHEMES[scheme]
    if s.form == "spline":
        t, Y = uniform_spline(X, M)
        return len(t), Y
    if s.form == "linear":  # the methods at their default rate (curvature_extrema: 120 Hz), as before
        t = select_targets(X, M, s.method)
    else:
        t = select_targets(X, M, s.method, curve=s.form, V=V, fs=fs)
    return M, reconstruct(X, t, s.form, V=V, fs=fs)


def _row(gesture, scheme, setting, n_keys, floats, X, Y, status="ok", origin="peer", even=False):
    n, d = X.shape
    e = reconstruction_errors(X, Y) if Y is not None else dict.fromkeys(("sse", "rmse", "max_euclid", "max_channel"),
                                                                        np.nan)
    return [gesture, scheme, setting, n_keys, floats, floats / (n * d), e["sse"], e["rmse"], status,
            e["max_euclid"], e["max_channel"], origin, bool(even)]


def _blender_rows(X, gesture, ratios, errors, python):
    rows = []
    settings = [("ratio", r) for r in ratios] + [("error", e) for e in errors]
    for (mode, value), res in zip(settings, blender_decimate_many(X, settings, python=python)):
        name = f"blender_{mode}"
        if not res.available:
            rows.append([gesture, name, f"{mode}={value:g}", 0, 0, np.nan, np.nan, np.nan, res.message,
                         np.nan, np.nan, "peer", False])
            continue
        rows.append(_row(gesture, name, f"{mode}={value:g}", sum(res.n_keys), res.stored_floats, X,
                         res.reconstruction, res.message))
    return rows


def rate_distortion(X: npt.ArrayLike, fs: float = 120.0, *, gesture: str = "",
                    shares: Sequence[float] = (0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5),
                    schemes: Sequence[str] = tuple(s for s, v in SCHEMES.items() if v.form != "budget"),
                    blender_ratios: Sequence[float] = (0.9, 0.95, 0.98, 0.99, 0.995),
                    blender_errors: Sequence[float] = (), blender: bool = True,
                    blender_python: str | None = None, V: npt.ArrayLike | None = None,
                    max_share: float = 0.31, budgets: Sequence[float] = ()) -> pd.DataFrame:
    """The rate-distortion table of one trajectory.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    fs : float
        Sampling rate (Hz), for the Hermite derivative.
    gesture : str
        Label written in the table.
    shares : sequence of float
        Float budgets as shares of ``n d``; Blender's own shares (up to 1) are added.
    schemes : sequence of str
        Keys of :data:`SCHEMES` (default: the keyed ones).
    blender_ratios, blender_errors : sequence of float
        Blender Decimate settings: shares of keys removed; error margins (units of X).
    blender : bool
        Run Blender (a row says so when it is not available).
    blender_python : str or None
        The Python that has ``bpy`` (default: this one).
    V : array, optional
        Hermite derivative (units per second); default the study's estimate.
    max_share : float
        The budget schemes run at the budgets up to this share of ``n d``.
    budgets : sequence of float
        More float budgets (e.g. those of Blender's rows of another call).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`COLUMNS`, one row per scheme and budget.

    Raises
    ------
    InputError
        If a scheme is unknown.
    """
    X = np.asarray(X, dtype=np.float64)
    unknown = set(schemes) - set(SCHEMES)
    if unknown:
        raise InputError(f"unknown schemes {sorted(unknown)}; known: {sorted(SCHEMES)}")
    n, d = X.shape
    rows = _blender_rows(X, gesture, blender_ratios, blender_errors, blender_python) if blender else []
    # budgets above the raw n d are not compression: keyed schemes are not run there
    wanted = {float(s) * n * d for s in shares} | {float(r[4]) for r in rows} | {float(b) for b in budgets}
    budgets = sorted(b for b in wanted if 0 < b <= n * d)
    if any(SCHEMES[s].form == "hermite" for s in schemes):
        V = derivative(X, V, fs)
    ctx = Context(X, V, fs)
    for scheme in schemes:
        s = SCHEMES[scheme]
        if s.form == "budget":
            rows += _budget_rows(ctx, gesture, scheme, [b for b in budgets if b <= max_share * n * d])
            continue
        done = set()
        for budget in budgets:
            M = keys_within(s.form, budget, n, d)
            if M == 0 or M in done:
                continue
            done.add(M)
            m, Y = _keyed(X, V, fs, scheme, M)
            rows.append(_row(gesture, scheme, f"M={m}", m, _floats(s.form, m, d), X, Y, origin=s.origin,
                             even=s.form == "spline"))
    return pd.DataFrame(rows, columns=COLUMNS)


def _budget_rows(ctx, gesture, scheme, budgets):
    s = SCHEMES[scheme]
    rows = []
    for budget in budgets:
        try:
            fit = s.run(ctx, float(np.floor(budget)))
        except InputError:  # the budget is below the scheme's smallest model
            continue
        rows.append(_row(gesture, scheme, fit.setting, fit.n_keys, fit.stored_floats, ctx.X, fit.reconstruction,
                         origin=s.origin, even=fit.even))
    return rows


def blender_comparison(X: npt.ArrayLike, fs: float = 120.0, *, ratios: Sequence[float] = (0.8, 0.95),
                       blender_python: str | None = None) -> pd.DataFrame:
    """Blender's ratio mode against DPPLA at equal keys and at equal stored floats.

    One row per ratio: Blender's keys per channel, floats and SSE; linear DPPLA with as
    many keys as a Blender channel; linear, Bezier and Hermite DPPLA within Blender's
    float budget (not run when that budget exceeds the raw ``n d``). SSE in units of X^2.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    fs : float
        Sampling rate (Hz), for the Hermite derivative.
    ratios : sequence of float
        Blender's shares of keys removed.
    blender_python : str or None
        As in :func:`rate_distortion`.

    Returns
    -------
    pandas.DataFrame
        One row per ratio (a ``status`` column; only that when Blender is not available).
    """
    X = np.asarray(X, dtype=np.float64)
    n, d = X.shape
    V = derivative(X, None, fs)
    rows = []
    for ratio in ratios:
        res = blender_decimate(X, mode="ratio", ratio=ratio, python=blender_python)
        if not res.available:
            rows.append({"ratio": ratio, "status": res.message})
            continue
        k = max(res.n_keys)
        row = {"ratio": ratio, "blender_keys": k, "blender_floats": res.stored_floats,
               "blender_sse": float(((X - res.reconstruction) ** 2).sum()),
               "linear_equal_keys_sse": float(((X - _keyed(X, V, fs, "dppla_linear", k)[1]) ** 2).sum())}
        for scheme in ("dppla_linear", "dppla_bezier", "dppla_hermite"):
            M = keys_within(SCHEMES[scheme].form, res.stored_floats, n, d) if res.stored_floats <= n * d else 0
            sse = float(((X - _keyed(X, V, fs, scheme, M)[1]) ** 2).sum()) if M else np.nan
            row[f"{scheme}_keys"], row[f"{scheme}_sse"] = M, sse
        row["status"] = res.message
        rows.append(row)
    return pd.DataFrame(rows)
