"""Figures of the study (the paper's numbering). Each returns ``(fig, axes)``;
matplotlib is imported lazily and uses the non-interactive Agg backend."""

import numpy as np


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import seaborn as sns

    sns.set_theme(style="whitegrid", context="paper")
    return plt, sns


def save(fig, stem):
    """Save a figure as ``stem.png`` and ``stem.svg``, each written atomically;
    fixed metadata keeps the files byte-stable."""
    import matplotlib.pyplot as plt

    from .utils import atomic_write

    for ext, meta in (("png", {"Software": None}), ("svg", {"Date": None, "Creator": None})):
        with atomic_write(f"{stem}.{ext}", suffix=f".{ext}") as tmp:
            fig.savefig(tmp, dpi=130, bbox_inches="tight", metadata=meta, format=ext)
    plt.close(fig)


def fig1_targets(X, targets, title=""):
    """Targets on the trajectory: 3-D view and x-y plane."""
    plt, _ = _plt()
    fig = plt.figure(figsize=(10, 4.5))
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ax2 = fig.add_subplot(1, 2, 2)
    P = X[:, :3] if X.shape[1] >= 3 else np.c_[X, np.zeros((len(X), 3 - X.shape[1]))]
    T = P[targets]
    ax3.plot(*P.T, lw=0.6, color="0.5")
    ax3.plot(*T.T, lw=0.8, color="tab:blue")
    ax3.scatter(*T.T, s=6, color="tab:red")
    ax3.set_xlabel("x (m)")
    ax3.set_ylabel("y (m)")
    ax3.set_zlabel("z (m)")
    ax2.plot(P[:, 0], P[:, 1], lw=0.6, color="0.5", label="filtered trajectory")
    ax2.plot(T[:, 0], T[:, 1], lw=0.8, color="tab:blue", label="piecewise-linear approximation")
    ax2.scatter(T[:, 0], T[:, 1], s=6, color="tab:red", zorder=3, label=f"{len(targets)} targets")
    ax2.set_xlabel("x (m)")
    ax2.set_ylabel("y (m)")
    ax2.set_aspect("equal", adjustable="datalim")
    ax2.legend(loc="best", fontsize=7)
    fig.suptitle(title)
    return fig, (ax3, ax2)


def zscore_log(x):
    """``(log x - mean) / std`` over the finite positive values (NaN elsewhere)."""
    x = np.asarray(x, float)
    ok = np.isfinite(x) & (x > 0)
    out = np.full(x.shape, np.nan)
    lx = np.log(x[ok])
    sd = lx.std()
    out[ok] = (lx - lx.mean()) / (sd if sd > 0 else 1.0)
    return out


def fig2_zscored(t_all, inst, t_tg, tgt, title=""):
    """z-scored logs of target-based (black) vs instantaneous (red) velocity and curvature.

    ``inst`` and ``tgt`` are DataFrames with ``speed`` and ``curvature``.
    """
    plt, _ = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(11, 5.5), sharex=True)
    for ax, col, name in zip(axes, ["speed", "curvature"], ["velocity", "curvature vs inverse target distance"]):
        ax.plot(t_all, zscore_log(inst[col].to_numpy()), color="tab:red", lw=0.7, label="instantaneous")
        ax.plot(t_tg, zscore_log(tgt[col].to_numpy()), color="black", lw=0.9, label="target-based")
        ax.set_ylabel("z-scored log")
        ax.set_title(name, fontsize=9)
        ax.legend(loc="upper right", fontsize=7)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    return fig, axes


MARKERS = {"curvature": "o", "acceleration": "*", "velocity": "s"}


def fig3_correlation(df, title=""):
    """Correlation vs compression rate: one panel per measure, one line per method,
    with the bootstrap band. ``df``: correlation rows of one reference."""
    plt, sns = _plt()
    measures = [m for m in ("curvature", "acceleration", "velocity") if m in set(df["measure"])]
    fig, axes = plt.subplots(1, len(measures), figsize=(4.2 * len(measures), 3.8), sharey=True, squeeze=False)
    axes = axes[0]
    methods = list(dict.fromkeys(df["method"]))
    palette = dict(zip(methods, sns.color_palette("tab10", len(methods))))
    for ax, measure in zip(axes, measures):
        d = df[df["measure"] == measure]
        for m in methods:
            s = d[d["method"] == m].sort_values("rate")
            if s.empty:
                continue
            ax.plot(s["rate"], s["pearson"], marker=MARKERS[measure], ms=4, lw=1.2, color=palette[m], label=m)
            ax.fill_between(s["rate"], s["ci_low"], s["ci_high"], color=palette[m], alpha=0.15, lw=0)
        ax.set_title(measure)
        ax.set_xlabel("compression rate")
        ax.set_ylim(-0.2, 1.02)
    axes[0].set_ylabel("Pearson r")
    axes[-1].legend(loc="lower left", fontsize=7)
    fig.suptitle(title)
    return fig, axes


def fig3_summary(df, method="dppla"):
    """Correlation vs rate of one method across gestures (one line per gesture)."""
    plt, sns = _plt()
    d = df[df["method"] == method]
    g = sns.relplot(data=d, x="rate", y="pearson", hue="gesture", col="measure", kind="line", marker="o",
                    col_order=["curvature", "acceleration", "velocity"], height=3.4, aspect=1.0)
    g.set(ylim=(-0.2, 1.02))
    g.figure.suptitle(f"{method}: correlation vs compression rate, every gesture", y=1.03)
    return g.figure, g.axes


def fig_methods(errors, corr):
    """Methods compared: error ratio to the exact optimum, and each correlation vs rate
    (median over gestures)."""
    plt, sns = _plt()
    fig, axes = plt.subplots(1, 4, figsize=(17, 3.8))
    e = errors.groupby(["method", "rate"], as_index=False)["error_ratio"].median()
    sns.lineplot(data=e, x="rate", y="error_ratio", hue="method", marker="o", ax=axes[0])
    axes[0].set_yscale("log")
    axes[0].set_ylabel("error / optimal error (median)")
    c = corr.groupby(["method", "rate", "measure"], as_index=False)["pearson"].median()
    for ax, measure in zip(axes[1:], ["velocity", "acceleration", "curvature"]):
        sns.lineplot(data=c[c["measure"] == measure], x="rate", y="pearson", hue="method", marker="o", ax=ax,
                     legend=False)
        ax.set_title(f"{measure} (median over gestures)")
        ax.set_ylim(-0.2, 1.02)
    axes[0].legend(fontsize=7)
    return fig, axes


def fig_differentiation(df):
    """Error of each differentiation candidate against the exact ground truth."""
    plt, sns = _plt()
    d = df.copy()
    d["candidate"] = d["method"] + " " + d["params"]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4), sharey=True)
    for ax, col in zip(axes, ["speed_rel_rmse", "acceleration_rel_rmse", "curvature_log_mdae"]):
        sns.barplot(data=d, y="candidate", x=col, hue="noise_mm", ax=ax, orient="h")
        ax.set_xscale("log")
        ax.set_title(col)
    return fig, axes


def fig4_segmentation(X, P, targets, P_tg, title=""):
    """Trajectory in the x-y plane coloured by the 7-level coding of ``P = v kappa``
    (left, every sample) and of ``P_Tg = V_Tg K_Tg`` (right, at the targets)."""
    from matplotlib.collections import LineCollection
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    from .segmentation import LEVELS, quantize

    plt, _ = _plt()
    colours = [c for c, _, _ in LEVELS]
    cmap = ListedColormap(colours)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    for ax, pos, values, name in ((axes[0], np.arange(len(X)), P, "v(t) kappa(t)"),
                                  (axes[1], np.asarray(targets), P_tg, "V_Tg K_Tg")):
        codes = quantize(values)
        pts = X[pos, :2]
        segs = np.stack([pts[:-1], pts[1:]], axis=1)
        c = codes[:-1].astype(float)
        c[c < 0] = np.nan
        lc = LineCollection(segs, cmap=cmap, norm=plt.Normalize(-0.5, 6.5), linewidths=1.6)
        lc.set_array(c)
        ax.plot(X[:, 0], X[:, 1], color="0.85", lw=0.5, zorder=0)
        ax.add_collection(lc)
        ax.set_title(f"coded with {name}", fontsize=9)
        ax.set_xlabel("x (m)")
        ax.set_aspect("equal", adjustable="datalim")
    axes[0].set_ylabel("y (m)")
    handles = [Patch(color=c, label=f"{code} {c}") for c, code, _ in LEVELS]
    axes[1].legend(handles=handles, fontsize=7, loc="best")
    fig.suptitle(title)
    return fig, axes


def fig5_targets_error(n, targets, error, fs, title=""):
    """Targets as vertical bars along the frame axis (top); end-point error of the
    target-driven IK against the original (bottom)."""
    plt, _ = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(11, 4.5), sharex=True, gridspec_kw={"height_ratios": [1, 2]})
    axes[0].vlines(targets, 0, 1, lw=0.5, color="black")
    axes[0].set_yticks([])
    axes[0].set_title(f"{len(targets)} targets", fontsize=9)
    axes[1].plot(np.arange(n), 1000 * np.asarray(error), lw=0.7, color="tab:red")
    axes[1].set_ylabel("reconstruction error (mm)")
    axes[1].set_xlabel("frame")
    fig.suptitle(title)
    return fig, axes


def fig6_wrist(X, targets, E, title=""):
    """Wrist trajectory in 3-D: original, targets interpolated, IK output."""
    plt, _ = _plt()
    fig = plt.figure(figsize=(6.5, 5.5))
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    T = X[targets, :3]
    ax.plot(*X[:, :3].T, lw=0.8, color="0.4", label="original (filtered)")
    ax.plot(*T.T, lw=0.8, color="tab:blue", label="targets interpolated")
    ax.plot(*np.asarray(E)[:, :3].T, lw=0.8, ls="--", color="tab:red", label="IK output")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.legend(fontsize=7)
    fig.suptitle(title)
    return fig, ax
