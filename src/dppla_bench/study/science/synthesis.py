"""The paper's synthesis application, per gesture: the arm's inverse kinematics driven by
the whole trajectory and by the targets alone.

The joint error is measured fairly (the design: :mod:`dppla_bench.data.synthesis.solver`):
the IK's warm start keeps its configuration unless another one reaches a target it
misses; configuration switches (a joint jump above ``synthesis.switch_deg`` while the
end-effector moves less than ``synthesis.switch_share`` of what that jump moves it at
full reach) are counted for the full trajectory's IK and the targets' IK
(``switches_full``, ``switches_targets``); ``joint_rmse_deg_aligned`` compares the
targets' joints with the full trajectory's IK re-anchored on the targets' posture at
every target, the segments with a switch excluded (``aligned_share`` of the samples
kept). The new columns follow the former ones. The stage tags the table with the
gesture's family, seed, source and name (:func:`~dppla_bench.study.science.correlations.tag`)
like the other per-gesture tables, so that its synthetic gestures are units of the
comparisons.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from ...errors import InputError
from ...data.gestures import Gesture
from ...data.synthesis import IKSolver, align_rotation, fit_scale, synthesise
from .targets import TargetSweep

SYNTHESIS_COLUMNS = [
    "gesture", "method", "rate", "n_targets", "scale", "align_deg", "n_samples", "endpoint_rmse_full",
    "endpoint_rmse_targets", "joint_rmse_deg", "iterations_full", "iterations_targets",
    "unreachable_full", "unreachable_targets", "switches_full", "switches_targets", "joint_rmse_deg_aligned",
    "aligned_share",
]


def synthesis_inputs(gesture: Gesture, synthesis: Mapping[str, Any]) -> tuple[np.ndarray, float, float, IKSolver]:
    """What the arm follows, as configured.

    Parameters
    ----------
    gesture : Gesture
        A 3-D or 6-D gesture.
    synthesis : mapping
        The config's synthesis block.

    Returns
    -------
    X : array (n_samples, n_dims)
        The trajectory, aligned and scaled.
    scale : float
    angle : float
        The alignment angle (deg).
    solver : IKSolver

    Raises
    ------
    InputError
        If the gesture is not 3-D or 6-D, or it must be shrunk and ``scale`` is ``"reject"``.
    """
    cfg = synthesis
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


def synthesise_gesture(gid: str, gesture: Gesture, sweeps: Mapping[str, TargetSweep], *,
                       synthesis: Mapping[str, Any]) -> tuple[pd.DataFrame, dict[str, np.ndarray]]:
    """IK synthesis from the full trajectory and from the targets, per method and rate.

    Parameters
    ----------
    gid, gesture, sweeps
        The gesture's id, the gesture and ``{method: TargetSweep}``.
    synthesis : mapping
        The config's synthesis block (``methods``, ``rates``, IK options).

    Returns
    -------
    table : DataFrame
        One row per method and synthesised rate (:data:`SYNTHESIS_COLUMNS`).
    shown : dict of arrays
        For figures 5-6, the first synthesis method at every synthesised rate:
        ``X`` (the arm's trajectory), ``rates``, and per rate ``targets_<k>`` and
        ``E_<k>`` (the end-effector path driven by the targets).
    """
    cfg = synthesis
    X, scale, angle, solver = synthesis_inputs(gesture, cfg)
    full = solver.solve(X)
    rows = []
    wanted = [round(float(r), 6) for r in cfg["rates"]]
    shown: dict[str, Any] = {"X": X, "rates": []}
    for method in cfg["methods"]:
        res = sweeps[method]
        for k, rate in enumerate(res.rates):
            if round(float(rate), 6) not in wanted:
                continue
            tg = res.at(k)
            r = synthesise(X, tg, solver, full=full, interpolation=cfg["interpolation"], space=cfg["space"],
                           switch_deg=float(cfg.get("switch_deg", 30.0)),
                           switch_share=float(cfg.get("switch_share", 0.1)))
            rows.append({"gesture": gid, "method": method, "rate": round(float(rate), 2),
                         "n_targets": int(res.n_targets[k]), "scale": scale, "align_deg": angle,
                         **{c: r[c] for c in SYNTHESIS_COLUMNS[7:]}, "n_samples": len(X)})
            if method == cfg["methods"][0]:
                i = len(shown["rates"])
                shown["rates"].append(float(rate))
                shown[f"targets_{i}"] = tg
                shown[f"E_{i}"] = r["E_targets"]
    shown["rates"] = np.asarray(shown["rates"])
    return pd.DataFrame(rows, columns=SYNTHESIS_COLUMNS), shown
