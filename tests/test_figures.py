"""The figure functions run, write PNG and SVG, label their axes and clip no data."""

import numpy as np
import pandas as pd
import pytest

from conftest import PLAN
from dppla_bench import figures
from dppla_bench.study.claims import load_plan, units
from dppla_bench.methods import SPECS

RATES = np.round(np.arange(0.50, 0.951, 0.05), 2)
METHODS = list(SPECS)


def _corr(rng):
    """A correlation table: a synthetic family of 5 seeds (estimated and exact rows)
    and two recordings, one with a negative curvature r (as basket_sprint's -0.287)."""
    rows = []
    gestures = [(f"reach-s{s}", "reach", s, ("estimated", "exact")) for s in range(5)]
    gestures += [("basket", None, None, ("estimated",)), ("salsa", None, None, ("estimated",))]
    for gid, fam, seed, refs in gestures:
        for m in METHODS:
            for ref in refs:
                for measure, base in (("velocity", 0.98), ("acceleration", 0.9), ("curvature", 0.8),
                                      ("curvature_given_speed", 0.4)):
                    r = base - 0.3 * (RATES - 0.5) ** 2 + rng.normal(0, 0.02, len(RATES))
                    if gid == "basket" and measure == "curvature":
                        r = np.linspace(0.3, -0.287, len(RATES))
                    for k, rate in enumerate(RATES):
                        rows.append({"gesture": gid, "method": m, "rate": rate,
                                     "n_targets": int((1 - rate) * 2000), "measure": measure,
                                     "reference": ref, "pearson": r[k], "spearman": r[k],
                                     "ci_low": r[k] - 0.03, "ci_high": min(1.0, r[k] + 0.03), "n_used": 100,
                                     "n_excluded": 0, "family": fam or gid,
                                     "seed": seed if seed is not None else 0})
    return pd.DataFrame(rows)


def _within(ax):
    """Every finite y of the axis's lines and bands lies inside its y range."""
    lo, hi = ax.get_ylim()
    ys = [np.asarray(line.get_ydata(), float) for line in ax.get_lines()]
    for coll in ax.collections:
        for path in coll.get_paths():
            ys.append(path.vertices[:, 1])
    ys = np.concatenate([y[np.isfinite(y)] for y in ys]) if ys else np.zeros(0)
    return len(ys) > 0 and ys.min() >= lo and ys.max() <= hi


def _saved(fig, tmp_path, name):
    figures.save(fig, str(tmp_path / name))
    for ext in ("png", "svg"):
        assert (tmp_path / f"{name}.{ext}").stat().st_size > 1000
    assert not list(tmp_path.glob("*.tmp.*"))


def test_fig3_summary_separates_synthetic_and_recorded_and_clips_nothing(rng, tmp_path):
    corr = _corr(rng)
    fig, axes = figures.fig3_summary(units(corr), load_plan(PLAN).levels())
    assert axes.shape == (3, 2)
    assert "synthetic" in axes[0, 0].get_title() and "recording" in axes[0, 1].get_title()
    assert axes[0, 0].get_ylabel() == figures.LABELS["velocity"] and "V_{Tg}" in axes[0, 0].get_ylabel()
    assert axes[-1, 0].get_xlabel() == figures.RATE_LABEL and "1 - M/n" in figures.RATE_LABEL
    for ax in axes.ravel():
        assert _within(ax)
    assert axes[2, 1].get_ylim()[0] < -0.287  # basket's curvature is shown, not cut at -0.2
    labels = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert "reach" in labels and "basket" in labels and "threshold tested" in labels and "paper's level" in labels
    # the threshold tested and the paper's level are drawn over the rates they are claimed for
    lines = {ln.get_label(): ln for ln in axes[1, 0].get_lines()}
    assert list(lines["paper's level"].get_xdata()) == [0.5, 0.7] and list(lines["paper's level"].get_ydata()) == [0.9, 0.9]
    assert list(lines["threshold tested"].get_ydata()) == pytest.approx([0.85, 0.85])
    _saved(fig, tmp_path, "fig3")


def test_fig3_correlation_keeps_exact_dppla_on_top(rng, tmp_path):
    corr = _corr(rng)
    d = corr[(corr["gesture"] == "reach-s0") & (corr["reference"] == "exact")]
    fig, axes = figures.fig3_correlation(d, "reach-s0")
    assert len(axes) == 4 and all(_within(ax) for ax in axes)
    lines = {ln.get_label(): ln for ln in axes[0].get_lines()}
    assert lines["dppla (exact)"].get_zorder() > max(lines[m].get_zorder() for m in METHODS[1:])
    assert lines["dppla (exact)"].get_color() == "black"
    assert axes[3].get_ylabel() == figures.LABELS["curvature_given_speed"]
    _saved(fig, tmp_path, "fig3g")


def test_fig_methods_and_geometry(rng, tmp_path):
    corr = _corr(rng)
    errors = corr[["gesture", "method", "rate", "n_targets"]].drop_duplicates()
    errors = errors.assign(error=1.0, error_ratio=np.where(errors["method"] == "dppla", 1.0,
                                                           1.0 + rng.uniform(0, 2, len(errors))))
    fig, axes = figures.fig_methods(errors, units(corr.drop(columns="family")), load_plan(PLAN).levels())
    assert "synthetic" in axes[0, 1].get_title() and "recorded" in axes[1, 1].get_title()
    assert axes.shape == (2, 4) and "error" in axes[0, 0].get_ylabel()
    for ax in axes[:, 1:].ravel():
        assert _within(ax)
        top = max(ax.get_lines(), key=lambda ln: ln.get_zorder())
        assert top.get_label() == "dppla (exact)"
    _saved(fig, tmp_path, "methods")
    fig, axes = figures.fig_geometry(units(corr))
    assert axes.shape == (2, 2) and all(_within(ax) for ax in axes.ravel())
    assert "given" in axes[0, 1].get_title() and "exact" in axes[1, 0].get_ylabel()
    _saved(fig, tmp_path, "geometry")


def test_per_gesture_figures(tmp_path):
    from dppla_bench.data.gestures import make_gesture
    from dppla_bench.signals.kinematics import kinematic_measures, target_kinematics
    from dppla_bench.keys.selection import budget, select_targets

    g = make_gesture("draw_varied", n_samples=2400, seed=1, noise_mm=0.2)
    tg = select_targets(g.X, budget(g.n_samples, 0.8))
    sp, _, k = kinematic_measures(g.dX, g.ddX)
    inst = pd.DataFrame({"speed": sp, "curvature": k})
    tk = target_kinematics(g.X, tg, g.fs)
    t = np.arange(g.n_samples) / g.fs
    fig, axes = figures.fig4_segmentation(g.X, sp * k, tg, (tk["speed"] * tk["curvature"]).to_numpy(), "f4",
                                          fs=g.fs, boundaries=g.boundaries, window_s=(0.0, 10.0))
    assert "time" in axes[-1].get_xlabel()
    assert "V_{Tg}" in axes[2].get_ylabel() and "kappa" in axes[1].get_ylabel()
    dashed = [ln for ln in axes[1].get_lines() if ln.get_linestyle() == "--"]
    assert len(dashed) == int(np.sum(g.boundaries / g.fs <= 10.0)) > 3
    assert axes[0].get_xlim()[1] < 11.0  # the window, not the whole gesture
    _saved(fig, tmp_path, "fig4")
    fig, axes = figures.fig2_zscored(t, inst, tg / g.fs, tk, "f2", window_s=(0, 8))
    assert "time" in axes[-1].get_xlabel() and "log" in axes[0].get_ylabel()
    _saved(fig, tmp_path, "fig2")
    fig, _ = figures.fig1_targets(g.X, tg, "f1")
    _saved(fig, tmp_path, "fig1")
    fig, axes = figures.fig5_targets_error(g.n_samples, tg, np.abs(np.sin(t)) * 1e-3, g.fs, "f5")
    assert "mm" in axes[1].get_ylabel()
    _saved(fig, tmp_path, "fig5")
    fig, ax = figures.fig6_wrist(g.X, tg, g.X + 1e-3, "f6")
    assert ax.get_xlabel() == "x (m)"
    _saved(fig, tmp_path, "fig6")


def test_fig_differentiation(tmp_path):
    df = pd.DataFrame({"method": ["savgol", "savgol", "spline", "spline"],
                       "params": ['{"w": 1}'] * 2 + ["{}"] * 2,
                       "noise_mm": [0.5, 2.0, 0.5, 2.0], "speed_rel_rmse": [0.01, 0.02, 0.03, 0.05],
                       "acceleration_rel_rmse": [0.1, 0.2, 0.3, 0.5],
                       "curvature_log_mdae": [0.1, 0.2, 0.2, 0.4]})
    fig, axes = figures.fig_differentiation(df)
    assert "kappa" in axes[2].get_xlabel()
    _saved(fig, tmp_path, "diff")


@pytest.mark.parametrize("stem", ["a", "b"])
def test_save_is_byte_stable(rng, tmp_path, stem):
    corr = _corr(np.random.default_rng(0))
    for name in ("one", "two"):
        fig, _ = figures.fig3_summary(units(corr))
        figures.save(fig, str(tmp_path / f"{stem}{name}"))
    for ext in ("png", "svg"):
        assert (tmp_path / f"{stem}one.{ext}").read_bytes() == (tmp_path / f"{stem}two.{ext}").read_bytes()


def test_the_figures_draw_the_threshold_tested_beside_the_paper_level_and_colour_every_verdict(rng, tmp_path):
    from dppla_bench.figures._style import VERDICT_COLOURS
    from dppla_bench.study.claims import VERDICTS, domain_curves

    plan = load_plan(PLAN)
    corr = _corr(rng)
    paired = pd.DataFrame(columns=["gesture", "baseline", "rate", "measure", "reference", "diff"])
    curves, diffs = domain_curves(corr, paired, plan, methods=("dppla", "uniform"))
    fig, axes = figures.fig3_domain(curves, diffs, {"velocity": "inconclusive"}, plan.levels())
    vel = plan.claims["velocity"]
    lines = {line.get_label(): line for line in axes[0, 0].get_lines()}
    assert np.allclose(lines["threshold tested"].get_ydata(), vel.threshold)  # 0.95, the test
    assert np.allclose(lines["paper's level"].get_ydata(), vel.level)  # 1.0, the paper's words
    assert "inconclusive" in axes[0, 0].get_title(loc="left") and _within(axes[0, 0])
    assert set(VERDICT_COLOURS) == set(VERDICTS)
    primary = pd.DataFrame({"claim": list(VERDICTS), "verdict": list(VERDICTS), "value": 0.9, "low": 0.85,
                            "high": 0.95, "corrected_low": 0.8, "corrected_high": 0.97, "threshold": 0.9})
    comp = pd.DataFrame({"statistic": ["velocity"], "baseline": ["uniform"], "advantage": [0.01],
                         "corrected_low": [0.0], "corrected_high": [0.02], "outcome": ["better"]})
    fig, axes = figures.fig_forest(primary, comp)
    texts = {t.get_text(): t.get_color() for t in axes[0].texts}
    for v in VERDICTS:
        assert texts[v] == VERDICT_COLOURS[v]
    assert "threshold tested" in [t.get_text() for t in axes[0].get_legend().get_texts()]
    _saved(fig, tmp_path, "forest")
    # per rate: one row per statistic and baseline, an interval per rate; the controls and
    # the claims' rates averaged are not drawn
    per = pd.DataFrame([{"domain": d, "test_family": f, "rates": r, "statistic": "velocity", "baseline": "uniform",
                         "advantage": 0.01, "corrected_low": 0.0, "corrected_high": 0.02, "outcome": "better"}
                        for d, f, r in (("domain", "rate 0.80", "0.80"), ("domain", "rate 0.90", "0.90"),
                                        ("domain", "rate 0.95", "0.95"), ("domain", "claims' rates", "0.50-0.95"),
                                        ("controls", "rate 0.90", "0.90"))])
    fig, axes = figures.fig_forest(primary, per)
    assert [t.get_text() for t in axes[1].get_yticklabels()] == ["velocity vs uniform"]
    assert len([ln for ln in axes[1].get_lines() if ln.get_marker() == "o"]) == 3
    assert [t.get_text() for t in axes[1].get_legend().get_texts()] == ["rate 0.80", "rate 0.90", "rate 0.95"]


def test_the_forest_spans_the_advantages_and_an_interval_beyond_ends_in_an_arrow():
    """Two units and a Holm level give F1 an interval of +-80: the shared r/kappa/F1 axis
    spans the advantages (within [-2, 2]) and marks the clipped ends; the aligned joint
    error, in degrees, has a panel of its own."""
    primary = pd.DataFrame({"claim": ["velocity"], "verdict": ["reproduced"], "value": 0.97, "low": 0.96,
                            "high": 0.98, "corrected_low": 0.955, "corrected_high": 0.985, "threshold": 0.95})
    comp = pd.DataFrame({"statistic": ["velocity", "f1_target", "joint_rmse_deg_aligned"],
                         "baseline": "uniform", "advantage": [0.05, -0.3, 4.7],
                         "corrected_low": [0.01, -80.0, -0.6], "corrected_high": [0.09, 80.0, 10.0],
                         "outcome": "no difference"})
    fig, axes = figures.fig_forest(primary, comp)
    lo, hi = axes[1].get_xlim()
    assert -2.0 <= lo < -0.3 and 0.05 < hi <= 2.0  # the advantages and zero, padded; never +-80
    assert {t.get_text() for t in axes[1].get_yticklabels()} == {"velocity vs uniform", "f1_target vs uniform"}
    arrows = [ln for ln in axes[1].get_lines() if ln.get_marker() in ("<", ">")]
    assert sorted(ln.get_marker() for ln in arrows) == ["<", ">"]
    assert {float(ln.get_xdata()[0]) for ln in arrows} == {lo, hi}
    assert [t.get_text() for t in axes[2].get_yticklabels()] == ["joint_rmse_deg_aligned vs uniform"]
