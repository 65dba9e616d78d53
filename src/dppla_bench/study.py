"""The study's stages as functions (the workflow's scripts are thin adapters).

gesture ids -> build_gesture -> run_method (targets at every rate)
-> analyse_gesture (correlations at every method x rate x measure) -> tables.
"""

import os
import time

import numpy as np
import pandas as pd

from .correlation import MEASURES, correlate, seed_for
from .errors import RecordingError
from .gestures import load_recording, make_gesture
from .kinematics import kinematic_measures, kinematics, target_kinematics
from .preprocess import preprocess
from .selection import budget, interpolation_error, select_targets

CORRELATION_COLUMNS = [
    "gesture", "method", "rate", "n_targets", "measure", "reference",
    "pearson", "spearman", "ci_low", "ci_high", "n_used", "n_excluded",
]


def noise_label(noise_mm):
    """Canonical text of a noise level: 0.5 -> '0.5mm', 2 -> '2mm'."""
    return f"{float(noise_mm):g}mm"


def gesture_entries(config):
    """Every gesture of the study, as ``{id: entry}`` in config order.

    Synthetic gestures get one id per noise level (``reach-0.5mm``); recordings
    keep their name.
    """
    out = {}
    for spec in config.get("synthetic", []):
        for noise in spec.get("noise_mm", [0.0]):
            gid = f"{spec['name']}-{noise_label(noise)}"
            out[gid] = {"type": "synthetic", "spec": spec, "noise_mm": float(noise)}
    for spec in config.get("recordings", []):
        out[spec["name"]] = {"type": "recording", "spec": spec}
    return out


def build_gesture(entry, config):
    """Make or load one gesture and preprocess it (DESIGN.md 1).

    Returns a Gesture whose ``X`` is filtered and ``raw`` is the input.
    """
    fs = float(config["fs"])
    spec = entry["spec"]
    if entry["type"] == "synthetic":
        g = make_gesture(
            spec["kind"], n_samples=int(spec["n_samples"]), seed=int(spec["seed"]),
            noise_mm=entry["noise_mm"], fs=fs, **spec.get("params", {}),
        )
    else:
        path = os.path.join(config["data_dir"], spec["file"])
        if not os.path.isfile(path):
            raise RecordingError(
                f"recording {spec['name']!r}: file {path} not found (data_dir={config['data_dir']!r})"
            )
        g = load_recording(
            path, endpoint=spec["endpoint"], origin=spec["origin"], rate=fs,
            max_gap_s=float(spec.get("max_gap_s") or config["max_gap_s"]), units=spec.get("units"),
            axes=spec.get("axes"), frames=spec.get("frames"),
        )
    filt = config["filter"]
    g.raw = g.X
    g.X = preprocess(g.X, g.fs, cutoff_hz=float(filt["cutoff_hz"]), order=int(filt["order"]))
    g.meta["filter"] = dict(filt)
    return g


def method_options(name, config):
    """Keyword options of a method from the config (plus the study's fs and
    differentiation for curvature extrema)."""
    opts = dict(config["methods"].get(name) or {})
    if name == "curvature_extrema":
        opts.setdefault("fs", float(config["fs"]))
        opts.setdefault("differentiation", differentiation_options(config))
    return opts


def differentiation_options(config):
    d = config["differentiation"]
    return {"method": d["method"], **(d.get("params") or {})}


def _warm_up(method, options):
    """Run the method once on a tiny input, so that JIT compile is not timed."""
    rng = np.random.default_rng(0)
    X = np.cumsum(rng.normal(size=(64, 3)), axis=0)
    select_targets(X, 12, method, **options)


def run_method(gesture, method, rates, options, repeats=1):
    """Targets of one method at every rate, with their error and run time.

    Returns a dict of arrays: ``rates, n_targets, errors, seconds, targets``
    (all targets concatenated) and ``offsets`` into it.
    """
    _warm_up(method, options)
    n = gesture.n_samples
    out = {"rates": np.asarray(rates, float), "n_targets": [], "errors": [], "seconds": [], "targets": []}
    for rate in rates:
        M = budget(n, rate)
        times = []
        for _ in range(max(1, repeats)):
            t0 = time.perf_counter()
            tg = select_targets(gesture.X, M, method, **options)
            times.append(time.perf_counter() - t0)
        out["n_targets"].append(M)
        out["errors"].append(interpolation_error(gesture.X, tg))
        out["seconds"].append(float(np.median(times)))
        out["targets"].append(tg)
    offsets = np.cumsum([0] + [len(t) for t in out["targets"]])
    return {
        "rates": out["rates"],
        "n_targets": np.asarray(out["n_targets"], np.int64),
        "errors": np.asarray(out["errors"]),
        "seconds": np.asarray(out["seconds"]),
        "targets": np.concatenate(out["targets"]),
        "offsets": offsets.astype(np.int64),
    }


def targets_at(result, k):
    """Targets of rate number ``k`` of a :func:`run_method` result."""
    return result["targets"][result["offsets"][k]: result["offsets"][k + 1]]


def instantaneous(gesture, config):
    """Instantaneous kinematics: ``{"estimated": df, "exact": df or None}``."""
    d = differentiation_options(config)
    est = kinematics(gesture.X, gesture.fs, **d)
    exact = None
    if gesture.dX is not None:
        sp, acc, curv = kinematic_measures(gesture.dX, gesture.ddX)
        exact = pd.DataFrame({"speed": sp, "acceleration": acc, "curvature": curv})
    return {"estimated": est, "exact": exact}


def analyse_gesture(gid, gesture, results, config):
    """Correlation rows for every method x rate x measure x reference of a gesture.

    ``results`` maps method name -> :func:`run_method` result.
    """
    inst = instantaneous(gesture, config)
    boot = config["bootstrap"]
    rows = []
    for method, res in results.items():
        for k, rate in enumerate(res["rates"]):
            tg = targets_at(res, k)
            tk = target_kinematics(gesture.X, tg, gesture.fs, curvature=config["target_curvature"])
            for measure, (col, log) in MEASURES.items():
                for ref, df in inst.items():
                    if df is None:
                        continue
                    c = correlate(
                        tk[col].to_numpy(), df[col].to_numpy()[tg], log=log,
                        n_resamples=int(boot["n_resamples"]), block=int(boot["block"]),
                        level=float(boot["level"]),
                        seed=seed_for(config["seed"], gid, method, f"{rate:.2f}", measure, ref),
                    )
                    rows.append({"gesture": gid, "method": method, "rate": round(float(rate), 2),
                                 "n_targets": int(res["n_targets"][k]), "measure": measure,
                                 "reference": ref, **c})
    return pd.DataFrame(rows, columns=CORRELATION_COLUMNS)


def error_table(gid, results):
    """Interpolation error of every method and rate, and its ratio to exact DPPLA."""
    rows = []
    exact = results.get("dppla")
    for method, res in results.items():
        for k, rate in enumerate(res["rates"]):
            e = float(res["errors"][k])
            ref = float(exact["errors"][k]) if exact is not None else np.nan
            rows.append({"gesture": gid, "method": method, "rate": round(float(rate), 2),
                         "n_targets": int(res["n_targets"][k]), "error": e,
                         "error_ratio": e / ref if ref > 0 else (1.0 if e == 0 else np.inf)})
    return pd.DataFrame(rows)


def segment_gesture(gid, gesture, results, config):
    """Segmentation agreement and boundary scores for every method and rate.

    The instantaneous product ``P = v * kappa`` and the target-based ``P_Tg`` are
    coded on equal-frequency levels at the targets; boundaries come from the peaks
    of each coding and from the classical velocity baseline, scored against the
    true stroke boundaries where the gesture has them.
    """
    from .segmentation import agreement, boundary_scores, product_boundaries, velocity_boundaries

    cfg = config["segmentation"]
    nl = int(cfg["n_levels"])
    inst = instantaneous(gesture, config)["estimated"]
    P = (inst["speed"] * inst["curvature"]).to_numpy()
    truth = gesture.boundaries
    base = {}
    if truth is not None:
        dX, _ = derivatives_of(gesture, config)
        found = {
            "instantaneous": product_boundaries(np.arange(gesture.n_samples), P, gesture.fs, n_levels=nl,
                                                min_duration_s=float(cfg["min_duration_s"])),
            "velocity": velocity_boundaries(inst["speed"].to_numpy(), dX, gesture.fs,
                                            threshold=float(cfg["velocity_threshold"]),
                                            angle_deg=float(cfg["angle_deg"]),
                                            min_duration_s=float(cfg["min_duration_s"])),
        }
        for src, b in found.items():
            sc = boundary_scores(b, truth, gesture.fs, float(cfg["tolerance_s"]))
            base.update({f"{k}_{src}": sc[k] for k in ("precision", "recall", "f1")})
    rows = []
    for method, res in results.items():
        for k, rate in enumerate(res["rates"]):
            tg = targets_at(res, k)
            tk = target_kinematics(gesture.X, tg, gesture.fs, curvature=config["target_curvature"])
            Ptg = (tk["speed"] * tk["curvature"]).to_numpy()
            row = {"gesture": gid, "method": method, "rate": round(float(rate), 2),
                   "n_targets": int(res["n_targets"][k]), **agreement(P[tg], Ptg, nl)}
            if truth is not None:
                b = product_boundaries(tg, Ptg, gesture.fs, n_levels=nl, min_duration_s=float(cfg["min_duration_s"]))
                sc = boundary_scores(b, truth, gesture.fs, float(cfg["tolerance_s"]))
                row.update({f"{k2}_target": sc[k2] for k2 in ("precision", "recall", "f1")})
                row.update(base)
                row["n_boundaries"] = len(truth)
            rows.append(row)
    return pd.DataFrame(rows, columns=SEGMENTATION_COLUMNS)


SEGMENTATION_COLUMNS = [
    "gesture", "method", "rate", "n_targets", "share_same", "kappa_w", "spearman", "n_used",
    "precision_target", "recall_target", "f1_target", "precision_instantaneous", "recall_instantaneous",
    "f1_instantaneous", "precision_velocity", "recall_velocity", "f1_velocity", "n_boundaries",
]


def derivatives_of(gesture, config):
    """Estimated first and second derivatives of a gesture with the study's options."""
    from .kinematics import derivatives

    d = differentiation_options(config)
    method = d.pop("method")
    return derivatives(gesture.X, gesture.fs, method, **d)


def synthesis_inputs(gesture, config):
    """The trajectory the arm follows (scaled as configured) and the solver."""
    from .errors import InputError
    from .synthesis import IKSolver, align_rotation, fit_scale

    cfg = config["synthesis"]
    solver = IKSolver(damping=cfg["damping"], max_iter=cfg["max_iter"], tol=cfg["tol"],
                      unreachable_tol=cfg["unreachable_tol"], length_scale=cfg["length_scale"])
    X = np.array(gesture.X, float)
    if X.shape[1] not in (3, 6):
        raise InputError(f"synthesis needs a 3-D or 6-D gesture; this one has {X.shape[1]} dimensions")
    angle = 0.0
    if cfg["align"] and gesture.meta.get("source") != "synthetic":
        R, angle = align_rotation(X, solver)
        X[:, :3] = X[:, :3] @ R.T
    scale = fit_scale(X, solver.arm, float(cfg["margin"]))
    if cfg["scale"] == "reject" and scale < 1.0:
        raise InputError(
            f"the gesture reaches {np.linalg.norm(X[:, :3], axis=1).max():.3f} m from the shoulder, beyond "
            f"the arm ({solver.arm.reach:.3f} m); set synthesis.scale to 'fit' to scale it"
        )
    if cfg["scale"] == "none":
        scale = 1.0
    X[:, :3] *= scale
    return X, scale, angle, solver


def synthesise_gesture(gid, gesture, results, config):
    """IK synthesis from the full trajectory and from the targets, per method and rate.

    Returns the table and, for figures 5 and 6, the exact-DPPLA result at the
    figure rate (``X``, targets, end-effector path).
    """
    from .synthesis import synthesise

    cfg = config["synthesis"]
    X, scale, angle, solver = synthesis_inputs(gesture, config)
    full = solver.solve(X)
    rows = []
    shown = None
    wanted = [round(float(r), 6) for r in cfg["rates"]]
    for method in cfg["methods"]:
        res = results[method]
        for k, rate in enumerate(res["rates"]):
            if round(float(rate), 6) not in wanted:
                continue
            tg = targets_at(res, k)
            r = synthesise(X, tg, solver, full=full, interpolation=cfg["interpolation"], space=cfg["space"])
            rows.append({"gesture": gid, "method": method, "rate": round(float(rate), 2),
                         "n_targets": int(res["n_targets"][k]), "scale": scale, "align_deg": angle,
                         **{c: r[c] for c in SYNTHESIS_COLUMNS[7:]}, "n_samples": len(X)})
            if method == cfg["methods"][0] and abs(rate - config["figures"]["rate"]) < 1e-9:
                shown = {"X": X, "targets": tg, "E": r["E_targets"]}
    return pd.DataFrame(rows, columns=SYNTHESIS_COLUMNS), shown


SYNTHESIS_COLUMNS = [
    "gesture", "method", "rate", "n_targets", "scale", "align_deg", "n_samples", "endpoint_rmse_full",
    "endpoint_rmse_targets", "joint_rmse_deg", "iterations_full", "iterations_targets",
    "unreachable_full", "unreachable_targets",
]


def write_csv(df, path, float_format="%.10g"):
    """Write a table atomically, with a fixed float format (byte-stable)."""
    os.makedirs(os.path.dirname(os.path.abspath(path)) or ".", exist_ok=True)
    tmp = f"{path}.tmp"
    df.to_csv(tmp, index=False, float_format=float_format, lineterminator="\n")
    os.replace(tmp, path)


def save_result(result, path):
    tmp = f"{path}.tmp.npz"
    np.savez(tmp, **result)
    os.replace(tmp, path)


def load_result(path):
    with np.load(path) as z:
        return {k: z[k] for k in z.files}


def load_results(paths):
    """``{method: result}`` from target files named ``.../{method}.npz``."""
    return {os.path.splitext(os.path.basename(str(p)))[0]: load_result(p) for p in paths}


def figure_targets(results, config):
    """Targets shown in the per-gesture figures: exact DPPLA (else the first method)
    at ``figures.rate``. Returns ``(targets, rate)``."""
    main = results["dppla"] if "dppla" in results else next(iter(results.values()))
    k = int(np.argmin(np.abs(main["rates"] - float(config["figures"]["rate"]))))
    return targets_at(main, k), float(main["rates"][k])


def evaluate_differentiation(gid, gesture, candidates, edge_s=0.1):
    """Error of each differentiation candidate against the exact derivatives.

    Rows: ``gesture, noise_mm, method, params, speed_rel_rmse,
    acceleration_rel_rmse, curvature_log_mdae, speed_log_r, curvature_log_r``
    (samples within ``edge_s`` of either end left out).
    """
    import json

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
        })
    return pd.DataFrame(rows)


#: the paper's claims (its figure 3), as tests on the exact-DPPLA correlations
CLAIMS = [
    ("velocity", "r close to 1 (>= 0.95) at every rate 0.50-0.95", 0.50, 0.95, 0.95),
    ("acceleration", "r about 0.9 (>= 0.85) up to 0.70", 0.50, 0.70, 0.85),
    ("acceleration", "r falls beyond 0.70 (mean drop >= 0.1)", 0.75, 0.95, None),
    ("curvature", "r about 0.85 (>= 0.80) up to 0.80", 0.50, 0.80, 0.80),
]


def paper_comparison(corr, method="dppla", reference="estimated"):
    """Whether each claim of the paper holds, per gesture, with what was measured."""
    d = corr[(corr["method"] == method) & (corr["reference"] == reference)]
    rows = []
    for gid, g in d.groupby("gesture", sort=False):
        for measure, claim, lo, hi, thr in CLAIMS:
            m = g[g["measure"] == measure]
            inside = m[(m["rate"] >= lo - 1e-9) & (m["rate"] <= hi + 1e-9)]
            if inside.empty:
                continue
            if thr is not None:
                measured = float(inside["pearson"].min())
                holds = bool(measured >= thr)
                text = f"min r = {measured:.3f} over rates {inside['rate'].min():.2f}-{inside['rate'].max():.2f}"
            else:
                before = m[m["rate"] <= 0.70 + 1e-9]["pearson"].mean()
                measured = float(before - inside["pearson"].mean())
                holds = bool(measured >= 0.1)
                text = f"mean r {before:.3f} up to 0.70, {inside['pearson'].mean():.3f} beyond (drop {measured:.3f})"
            rows.append({"gesture": gid, "measure": measure, "claim": claim, "measured": measured,
                         "holds": holds, "detail": text})
    return pd.DataFrame(rows, columns=["gesture", "measure", "claim", "measured", "holds", "detail"])


def paper_comparison_markdown(table, corr):
    """A short Markdown verdict of the paper's claims."""
    lines = ["# Paper claims vs this study", "",
             "Exact DPPLA, target-based measures against the instantaneous ones estimated from the",
             "filtered trajectory (Pearson r; velocity and curvature on logs).", ""]
    for gid, g in table.groupby("gesture", sort=False):
        n_ok = int(g["holds"].sum())
        lines.append(f"## {gid}: {n_ok} of {len(g)} claims hold")
        for _, r in g.iterrows():
            mark = "holds" if r["holds"] else "FAILS"
            lines.append(f"- {r['claim']}: **{mark}** ({r['detail']})")
        ex = corr[(corr["gesture"] == gid) & (corr["method"] == "dppla") & (corr["reference"] == "exact")]
        if not ex.empty:
            s = ex.groupby("measure")["pearson"].mean()
            lines.append("- against the exact ground truth instead, mean r: "
                         + ", ".join(f"{k} {v:.3f}" for k, v in s.items()))
        lines.append("")
    return "\n".join(lines) + "\n"


