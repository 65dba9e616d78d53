"""Figures of one gesture (the paper's 1, 2, 4, 5 and 6)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pandas as pd

from ._style import COLUMN_IN, FigAxes, plt_sns


def _window(t, window_s):
    """Mask of the samples within ``window_s = (start, stop)`` seconds (all when None)."""
    t = np.asarray(t, float)
    if window_s is None:
        return np.ones(len(t), bool)
    return (t >= window_s[0]) & (t <= window_s[1])


def fig1_targets(X: npt.ArrayLike, targets: npt.ArrayLike, title: str = "") -> FigAxes:
    """Targets on the trajectory: 3-D view and x-y plane.

    Parameters
    ----------
    X : array (n_samples, >= 2)
    targets : int array
    title : str

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : (Axes3D, Axes)
    """
    plt, _ = plt_sns()
    fig = plt.figure(figsize=(COLUMN_IN * 2, 3.0))
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ax2 = fig.add_subplot(1, 2, 2)
    P = X[:, :3] if X.shape[1] >= 3 else np.c_[X, np.zeros((len(X), 3 - X.shape[1]))]
    T = P[targets]
    ax3.plot(*P.T, lw=0.5, color="0.55")
    ax3.plot(*T.T, lw=0.7, color="tab:blue")
    ax3.scatter(*T.T, s=3, color="tab:red")
    for ax, name in zip((ax3, ax3, ax3), "xyz"):
        getattr(ax, f"set_{name}label")(f"{name} (m)")
    ax2.plot(P[:, 0], P[:, 1], lw=0.5, color="0.55", label="filtered trajectory")
    ax2.plot(T[:, 0], T[:, 1], lw=0.7, color="tab:blue", label="piecewise-linear approximation")
    ax2.scatter(T[:, 0], T[:, 1], s=3, color="tab:red", zorder=3, label=f"{len(targets)} targets")
    ax2.set_xlabel("x (m)")
    ax2.set_ylabel("y (m)")
    ax2.set_aspect("equal", adjustable="datalim")
    fig.legend(*ax2.get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.5, 0.02), ncol=3,
               frameon=False)
    fig.suptitle(title)
    return fig, (ax3, ax2)


def zscore_log(x: npt.ArrayLike) -> np.ndarray:
    """``(log x - mean) / std`` over the finite positive values (NaN elsewhere).

    Parameters
    ----------
    x : array

    Returns
    -------
    float array
    """
    x = np.asarray(x, float)
    ok = np.isfinite(x) & (x > 0)
    out = np.full(x.shape, np.nan)
    lx = np.log(x[ok])
    sd = lx.std()
    out[ok] = (lx - lx.mean()) / (sd if sd > 0 else 1.0)
    return out


def fig2_zscored(t_all: npt.ArrayLike, inst: pd.DataFrame, t_tg: npt.ArrayLike, tgt: pd.DataFrame,
                 title: str = "", *, window_s: tuple[float, float] | None = None) -> FigAxes:
    """z-scored logs of target-based (black) vs instantaneous (red) velocity and
    curvature over time (the paper's figure 2).

    Parameters
    ----------
    t_all, t_tg : array
        Times (s) of every sample and of the targets.
    inst, tgt : pandas.DataFrame
        ``speed`` and ``curvature`` at those times.
    title : str
    window_s : (float, float) or None
        The time shown (the z-scores use the whole gesture).

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : array (2,) of Axes
    """
    plt, _ = plt_sns()
    fig, axes = plt.subplots(2, 1, figsize=(COLUMN_IN, 3.4), sharex=True)
    wa, wt = _window(t_all, window_s), _window(t_tg, window_s)
    for ax, col, name, sym in zip(axes, ["speed", "curvature"], ["velocity", "curvature"],
                                  [(r"V_{Tg}", "v"), (r"K_{Tg}", r"\kappa")]):
        ax.plot(np.asarray(t_all)[wa], zscore_log(inst[col].to_numpy())[wa], color="tab:red", lw=0.6,
                label=f"instantaneous ${sym[1]}$")
        ax.plot(np.asarray(t_tg)[wt], zscore_log(tgt[col].to_numpy())[wt], color="black", lw=0.8,
                label=f"target-based ${sym[0]}$")
        ax.set_ylabel(rf"z-scored $\log {sym[1]}$, $\log {sym[0]}$")
        ax.set_title(name)
        ax.legend(loc="upper right", ncol=2, frameon=True, framealpha=0.8)
    axes[-1].set_xlabel("time $t$ (s)")
    fig.suptitle(title)
    fig.tight_layout()
    return fig, axes


def fig4_segmentation(X: npt.ArrayLike, P: npt.ArrayLike, targets: npt.ArrayLike, P_tg: npt.ArrayLike,
                      title: str = "", *, fs: float = 120.0, boundaries: npt.ArrayLike | None = None,
                      window_s: tuple[float, float] | None = (0.0, 20.0), n_levels: int = 7,
                      moving: npt.ArrayLike | None = None) -> FigAxes:
    """The 7-level codings the segmentation statistic compares, as time series (the
    paper's figure 4, without overlapping paths).

    Top: the coordinates of ``X`` with the targets; middle: the level of
    ``P = v kappa`` at the targets; bottom: the level of ``P_Tg = V_Tg K_Tg`` at the
    targets. Both are coded by :func:`dppla_bench.signals.segmentation.codings` at
    the targets ``moving`` keeps (all when None): the septile edges, the samples
    and the codes of the weighted kappa of the segmentation table. Stretches
    ``moving`` leaves out are shaded grey; known stroke boundaries are dashed in
    every panel. ``window_s`` is the stretch shown, in seconds (None: all); the
    levels are those of the whole gesture.

    Parameters
    ----------
    X : array (n_samples, n_dims)
    P : array (n_samples,)
    targets : int array
    P_tg : array (n_targets,)
    title : str
    fs : float
        Sampling rate in Hz.
    boundaries : int array or None
    window_s : (float, float) or None
    n_levels : int
    moving : bool array (n_samples,) or None
        The samples the statistic compares
        (:func:`dppla_bench.study.science.segmentation.moving_samples`).

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : array (3,) of Axes
    """
    from ..signals.segmentation import LEVELS, codings

    plt, _ = plt_sns()
    X = np.asarray(X, float)
    targets = np.asarray(targets, np.int64)
    t = np.arange(len(X)) / fs
    ws, wt = _window(t, window_s), _window(targets / fs, window_s)
    keep = None if moving is None else np.asarray(moving, bool)[targets]
    coded = codings(np.asarray(P, float)[targets], P_tg, keep, n_levels)
    colours = [c for c, _, _ in LEVELS][:n_levels]
    fig, axes = plt.subplots(3, 1, figsize=(COLUMN_IN, 4.2), sharex=True,
                             gridspec_kw={"height_ratios": [1.2, 1, 1]})
    for k, name in enumerate("xyz"[: min(3, X.shape[1])]):
        axes[0].plot(t[ws], X[ws, k], lw=0.7, label=name)
    axes[0].plot(targets[wt] / fs, X[targets[wt], 0], ".", ms=2, color="black", label="targets")
    axes[0].set_ylabel("position (m)")
    axes[0].legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=4, frameon=False)
    for ax, codes, name in ((axes[1], coded[0], r"$v\,\kappa$"), (axes[2], coded[1], r"$V_{Tg}\,K_{Tg}$")):
        w = wt & (codes >= 0)
        ax.step(targets[wt] / fs, np.where(codes[wt] >= 0, codes[wt], np.nan), where="post", lw=0.5,
                color="0.6")  # broken where a target is not coded
        ax.scatter(targets[w] / fs, codes[w], c=[colours[c] for c in codes[w]], s=4, zorder=3, linewidths=0)
        ax.set_yticks(range(n_levels))
        ax.set_yticklabels([code for _, code, _ in LEVELS][:n_levels])
        ax.set_ylim(-0.6, n_levels - 0.4)
        ax.set_ylabel(f"level of {name}")
    if moving is not None:
        for lo, hi in _runs(~np.asarray(moving, bool) & ws):
            for ax in axes:
                ax.axvspan(t[lo], t[hi - 1], color="0.85", lw=0, zorder=0)
    for ax in axes:
        for b in (np.asarray(boundaries) / fs if boundaries is not None else []):
            if window_s is None or window_s[0] <= b <= window_s[1]:
                ax.axvline(b, color="tab:purple", ls="--", lw=0.5, zorder=1)
    notes = ([] if moving is None else ["grey: at rest, not coded"]) + (
        [] if boundaries is None else ["dashed: stroke boundaries"])
    axes[-1].set_xlabel("time $t$ (s)" + ("\n" + "; ".join(notes) if notes else ""))
    fig.suptitle(title)
    fig.tight_layout()
    return fig, axes


def _runs(mask):
    """``(start, stop)`` of each run of True in a bool array (stop exclusive)."""
    m = np.r_[False, np.asarray(mask, bool), False].astype(np.int8)
    d = np.flatnonzero(np.diff(m))
    return list(zip(d[::2], d[1::2]))


def fig5_targets_error(n: int, targets: npt.ArrayLike, error: npt.ArrayLike, fs: float,
                       title: str = "") -> FigAxes:
    """Targets as vertical bars along the frame axis (top); end-point error of the
    target-driven IK against the original (bottom).

    Parameters
    ----------
    n : int
        Number of frames.
    targets : int array
    error : array (n,)
        End-point error (m).
    fs : float
        Sampling rate in Hz.
    title : str

    Returns
    -------
    (fig, axes) : the figure and its two stacked axes (array (2,) of Axes).
    """
    plt, _ = plt_sns()
    fig, axes = plt.subplots(2, 1, figsize=(COLUMN_IN, 2.8), sharex=True,
                             gridspec_kw={"height_ratios": [1, 2]})
    axes[0].vlines(targets, 0, 1, lw=0.3, color="black")
    axes[0].set_yticks([])
    axes[0].set_ylabel("targets")
    axes[0].set_title(f"{len(targets)} targets (a bar each)")
    axes[1].plot(np.arange(n), 1000 * np.asarray(error), lw=0.6, color="tab:red")
    axes[1].set_ylabel("reconstruction error (mm)")
    axes[1].set_xlabel(f"frame ({fs:g} Hz)")
    fig.suptitle(title)
    fig.tight_layout()
    return fig, axes


def fig6_wrist(X: npt.ArrayLike, targets: npt.ArrayLike, E: npt.ArrayLike, title: str = "") -> FigAxes:
    """Wrist trajectory in 3-D: original, targets interpolated, IK output.

    Parameters
    ----------
    X : array (n_samples, >= 3)
    targets : int array
    E : array (n_samples, 3)
        The IK output's end-point path.
    title : str

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : Axes3D
    """
    plt, _ = plt_sns()
    fig = plt.figure(figsize=(COLUMN_IN, 3.2))
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    T = X[targets, :3]
    ax.plot(*X[:, :3].T, lw=0.6, color="0.4", label="original (filtered)")
    ax.plot(*T.T, lw=0.6, color="tab:blue", label="targets interpolated")
    ax.plot(*np.asarray(E)[:, :3].T, lw=0.6, ls="--", color="tab:red", label="IK output")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    fig.legend(*ax.get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.5, 0.05), ncol=3,
               frameon=False)
    fig.suptitle(title)
    return fig, ax
