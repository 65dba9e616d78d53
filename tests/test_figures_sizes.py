"""Every figure is readable at the size it is shown (#31): drawn on small synthetic inputs
and saved as the workflow saves it (:func:`dppla_bench.figures.save`, 300 dpi, cropped
tight), its PNG is at most 3000 x 3000 pixels, every axis that shows data has an x and a y
label (or shares one with its column or row), and every labelled line is in a legend."""

from __future__ import annotations

import functools
import struct

import numpy as np
import pandas as pd
import pytest

from conftest import PLAN
from dppla_bench import figures
from dppla_bench.methods import SPECS

MAX_PX = 3000
RATES = np.round(np.arange(0.50, 0.951, 0.05), 2)
METHODS = list(SPECS)
MEASURES = (("velocity", 0.98), ("acceleration", 0.9), ("curvature", 0.8), ("curvature_given_speed", 0.4))


def _corr(seed: int = 0) -> pd.DataFrame:
    """A correlation table: a synthetic family of 3 seeds (estimated and exact rows), two recordings."""
    rng = np.random.default_rng(seed)
    gestures = [(f"reach-s{s}", "reach", s, "synthetic", ("estimated", "exact")) for s in range(3)]
    gestures += [(g, g, 0, "recorded", ("estimated",)) for g in ("basket", "salsa")]
    rows = []
    for gid, fam, seed_, source, refs in gestures:
        for m in METHODS:
            for ref in refs:
                for measure, base in MEASURES:
                    r = base - 0.3 * (RATES - 0.5) ** 2 + rng.normal(0, 0.02, len(RATES))
                    for k, rate in enumerate(RATES):
                        rows.append({"gesture": gid, "family": fam, "seed": seed_, "source": source, "name": fam,
                                     "method": m, "rate": rate, "n_targets": int((1 - rate) * 2000),
                                     "measure": measure, "reference": ref, "pearson": r[k], "spearman": r[k],
                                     "ci_low": r[k] - 0.03, "ci_high": min(1.0, r[k] + 0.03), "n_used": 100,
                                     "n_excluded": 0})
    return pd.DataFrame(rows)


@functools.lru_cache(maxsize=1)
def _gesture():
    from dppla_bench.data.gestures import make_gesture
    from dppla_bench.keys.selection import budget, select_targets
    from dppla_bench.signals.kinematics import kinematic_measures, target_kinematics

    g = make_gesture("draw_varied", n_samples=1200, seed=1, noise_mm=0.2)
    tg = select_targets(g.X, budget(g.n_samples, 0.8))
    sp, _, k = kinematic_measures(g.dX, g.ddX)
    return g, tg, sp, k, target_kinematics(g.X, tg, g.fs)


def _rate_distortion(n_gestures: int = 10) -> pd.DataFrame:
    """A rate-distortion table of ``n_gestures`` gestures (the full study's count) and every registered scheme."""
    from dppla_bench.compression.rate_distortion import BLENDER, SCHEMES

    schemes = [*SCHEMES, *BLENDER]
    rows = [{"gesture": f"gesture_{g}", "scheme": s, "share": x, "rmse": 1e-4 * (k + 1) / x, "status": "ok",
             "origin": SCHEMES[s].origin if s in SCHEMES else "peer"}
            for g in range(n_gestures) for k, s in enumerate(schemes) for x in (0.05, 0.1, 0.2, 0.3)]
    return pd.DataFrame(rows)


def _sweep() -> pd.DataFrame:
    """A noise sweep's summary: the synthetic family's r falls with the noise, the recordings' does not."""
    c = _corr()
    parts = []
    for v in (0.0, 0.5, 1.0, 2.0):
        t = c.copy()
        t.loc[t["source"] == "synthetic", "pearson"] -= 0.01 * v
        t.insert(0, "synthetic_noise_mm", v)
        parts.append(t)
    return pd.concat(parts, ignore_index=True)


def _bench() -> pd.DataFrame:
    rows = [{"method": m, "n": n, "d": 3, "rate": rate, "n_targets": int((1 - rate) * n), "seconds": 1e-6 * n * (k + 1),
             "peak_mb": 1.0, "error": 1.0, "error_ratio": 1.0}
            for k, m in enumerate(["dppla", "dppla_unpruned", "lower_bound", "uniform", "douglas_peucker"])
            for n in (250, 1000, 5000) for rate in (0.5, 0.8, 0.9, 0.95)]
    return pd.DataFrame(rows)


def _stroke_gaps() -> pd.DataFrame:
    rows = []
    for unit, source, stroke in (("reach", "synthetic", 0.4), ("basket", "recorded", 0.6)):
        for rate in RATES:
            gap = 1.0 / (1 - rate) / 120 / stroke
            r = 0.99 - 0.05 * gap
            rows.append({"unit": unit, "source": source, "scope": "domain", "rate": rate, "stroke_s": stroke,
                         "gap_over_stroke": gap, "pearson": r, "below": r < 0.95, "threshold": 0.95})
    return pd.DataFrame(rows)


def _units():
    from dppla_bench.study.claims import units

    return units(_corr())


def _domain():
    from dppla_bench.study.claims import domain_curves, load_plan, units

    plan = load_plan(PLAN)
    paired = pd.DataFrame(columns=["gesture", "baseline", "rate", "measure", "reference", "diff"])
    curves, diffs = domain_curves(units(_corr()), paired, plan, methods=("dppla", "uniform"))
    return curves, diffs, {"velocity": "reproduced", "curvature": "inconclusive"}, plan.levels()


def _forest():
    from dppla_bench.study.claims import VERDICTS

    primary = pd.DataFrame({"claim": list(VERDICTS), "verdict": list(VERDICTS), "value": 0.9, "low": 0.85,
                            "high": 0.95, "corrected_low": 0.8, "corrected_high": 0.97, "threshold": 0.9})
    comp = pd.DataFrame({"statistic": ["velocity"], "baseline": ["uniform"], "advantage": [0.01],
                         "corrected_low": [0.0], "corrected_high": [0.02], "outcome": ["better"]})
    return primary, comp


def _levels():
    from dppla_bench.study.claims import load_plan

    return load_plan(PLAN).levels()


def _errors():
    from dppla_bench.study.claims import units

    corr = _corr()
    e = corr[["gesture", "method", "rate", "n_targets"]].drop_duplicates()
    e = e.assign(error=1.0, error_ratio=np.where(e["method"] == "dppla", 1.0, 1.5))
    return e, units(corr)


def _differentiation():
    return pd.DataFrame({"method": ["savgol", "savgol", "spline", "spline"],
                         "params": ['{"w": 1}'] * 2 + ["{}"] * 2, "noise_mm": [0.5, 2.0, 0.5, 2.0],
                         "speed_rel_rmse": [0.01, 0.02, 0.03, 0.05], "acceleration_rel_rmse": [0.1, 0.2, 0.3, 0.5],
                         "curvature_log_mdae": [0.1, 0.2, 0.2, 0.4]})


def _fig4():
    g, tg, sp, k, tk = _gesture()
    return figures.fig4_segmentation(g.X, sp * k, tg, (tk["speed"] * tk["curvature"]).to_numpy(), "f4", fs=g.fs,
                                     boundaries=g.boundaries, window_s=(0.0, 8.0))


def _fig2():
    g, tg, sp, k, tk = _gesture()
    t = np.arange(g.n_samples) / g.fs
    return figures.fig2_zscored(t, pd.DataFrame({"speed": sp, "curvature": k}), tg / g.fs, tk, "f2", window_s=(0, 8))


def _fig5():
    g, tg, *_ = _gesture()
    return figures.fig5_targets_error(g.n_samples, tg, np.abs(np.sin(np.arange(g.n_samples) / g.fs)) * 1e-3, g.fs,
                                      "f5")


#: every figure function of dppla_bench.figures, drawn on small inputs
DRAW = {
    "fig1_targets": lambda: figures.fig1_targets(_gesture()[0].X, _gesture()[1], "f1"),
    "fig2_zscored": _fig2,
    "fig3_summary": lambda: figures.fig3_summary(_units(), _levels()),
    "fig3_correlation": lambda: figures.fig3_correlation(
        _corr().query("gesture == 'reach-s0' and reference == 'exact'"), "reach-s0", _levels()),
    "fig3_domain": lambda: figures.fig3_domain(*_domain()),
    "fig4_segmentation": _fig4,
    "fig5_targets_error": _fig5,
    "fig6_wrist": lambda: figures.fig6_wrist(_gesture()[0].X, _gesture()[1], _gesture()[0].X + 1e-3, "f6"),
    "fig_differentiation": lambda: figures.fig_differentiation(_differentiation()),
    "fig_engine_time": lambda: figures.fig_engine_time(_bench()),
    "fig_forest": lambda: figures.fig_forest(*_forest()),
    "fig_geometry": lambda: figures.fig_geometry(_units()),
    "fig_methods": lambda: figures.fig_methods(*_errors(), _levels()),
    "fig_rate_distortion": lambda: figures.fig_rate_distortion(_rate_distortion()),
    "fig_rate_distortion_grid": lambda: figures.fig_rate_distortion_grid(_rate_distortion()),
    "fig_stroke_gaps": lambda: figures.fig_stroke_gaps(_stroke_gaps()),
    "fig_sweep": lambda: figures.fig_sweep(_sweep(), "synthetic_noise_mm", rates=[0.8, 0.95]),
}


def png_size(path) -> tuple[int, int]:
    """``(width, height)`` in pixels, from the PNG's IHDR chunk."""
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR"
    return struct.unpack(">II", head[16:24])


def _shows_data(ax) -> bool:
    return ax.get_visible() and bool(ax.get_lines() or ax.collections or ax.patches or ax.images)


def _overlap(a, b) -> bool:
    return min(a[1], b[1]) - max(a[0], b[0]) > 0.25 * min(a[1] - a[0], b[1] - b[0])


def _named_ticks(axis) -> bool:
    """A categorical axis: its tick labels are names (the claims, the candidates), which label it."""
    texts = [t.get_text().replace("\u2212", "-").strip() for t in axis.get_ticklabels()]
    texts = [t for t in texts if t]

    def number(t):
        try:
            float(t.strip("$").replace("\\mathdefault{", "").replace("}", "").replace("^", "e"))
            return True
        except ValueError:
            return False

    return bool(texts) and not any(number(t) for t in texts)


def _unlabelled(fig) -> list[str]:
    """The axes showing data with no x label in their column or no y label in their row (an axis
    whose ticks are names labels itself)."""
    fig.canvas.draw()
    shown = [ax for ax in fig.axes if _shows_data(ax)]
    missing = []
    for ax in shown:
        p = ax.get_position()
        column = [o for o in shown if _overlap((p.x0, p.x1), (o.get_position().x0, o.get_position().x1))]
        row = [o for o in shown if _overlap((p.y0, p.y1), (o.get_position().y0, o.get_position().y1))]
        name = ax.get_title() or ax.get_title(loc="left") or f"axes at {p.x0:.2f},{p.y0:.2f}"
        if not any(o.get_xlabel().strip() for o in column) and not _named_ticks(ax.xaxis):
            missing.append(f"{name}: x")
        if not any(o.get_ylabel().strip() for o in row) and not _named_ticks(ax.yaxis):
            missing.append(f"{name}: y")
    return missing


def _legend_texts(fig) -> set[str]:
    legends = [*fig.legends, *(ax.get_legend() for ax in fig.axes if ax.get_legend() is not None)]
    return {t.get_text() for leg in legends for t in leg.get_texts()}


def _unexplained(fig) -> list[str]:
    """Labels of lines drawn that no legend names (matplotlib's own, ``_child0`` etc., excepted)."""
    texts = _legend_texts(fig)
    labels = {ln.get_label() for ax in fig.axes if ax.get_visible() for ln in ax.get_lines()}
    return sorted(lab for lab in labels if lab and not lab.startswith("_") and lab not in texts)


def test_every_figure_function_is_drawn_here():
    names = {n for n in figures.__all__ if n.startswith("fig")}
    assert names == set(DRAW), "a figure function without a size test (add it to DRAW)"


@pytest.mark.parametrize("name", sorted(DRAW))
def test_each_figure_is_at_most_3000_px_and_labels_its_axes(name, tmp_path):
    fig, _ = DRAW[name]()
    problems = _unlabelled(fig)
    unexplained = _unexplained(fig)
    figures.save(fig, str(tmp_path / name))
    w, h = png_size(tmp_path / f"{name}.png")
    assert w <= MAX_PX and h <= MAX_PX, f"{name}: {w} x {h} px at the saved dpi"
    assert not problems, f"{name}: axes without a label: {problems}"
    assert not unexplained, f"{name}: lines in no legend: {unexplained}"


def test_the_rate_distortion_figure_of_ten_gestures_is_a_grid_not_a_row(tmp_path):
    fig, axes = figures.fig_rate_distortion(_rate_distortion(10))
    assert axes.shape == (3, 4) and sum(ax.get_visible() for ax in axes.flat) == 10
    figures.save(fig, str(tmp_path / "rd"))
    w, h = png_size(tmp_path / "rd.png")
    assert w <= 2400 and h <= MAX_PX  # a page wide (7 in at 300 dpi), however many gestures


def test_the_sweep_figure_labels_every_panel_and_explains_the_flat_recordings():
    fig, axes = figures.fig_sweep(_sweep(), "synthetic_noise_mm", rates=[0.8, 0.95])
    assert all(ax.get_ylabel() for ax in axes) and all("noise" in ax.get_xlabel() for ax in axes)
    title = fig.legends[0].get_title().get_text()
    assert "recordings" in title and "no noise added" in title
    texts = _legend_texts(fig)
    assert any("basket (recording)" in t for t in texts) and any(t.startswith("reach,") for t in texts)
    recorded = [ln for ln in axes[0].get_lines() if "(recording)" in ln.get_label()]
    assert recorded and all(ln.get_marker() in (None, "None", "") for ln in recorded)
