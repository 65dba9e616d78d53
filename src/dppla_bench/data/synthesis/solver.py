"""Data-driven synthesis: inverse kinematics of the arm chain from the trajectory
or from the targets alone (the paper's section 5.2).

Measuring the joint error fairly. The chain is redundant (4 joints for a 3-D
end-point) and its joint limits split the postures of one end-point into
configurations (elbow up or down, the upper arm rotated one way or the other), so
two IK runs can follow the same path to well under a millimetre in different
configurations, and their joint-angle difference then measures the IK's choice,
not the targets. Three things keep the comparison about the targets:

- *The warm start keeps its configuration* (:func:`~._ik.solve_sequence`): each
  frame starts from the previous solution; a restart from the fixed postures
  replaces it only when the warm start misses the target by more than
  ``unreachable_tol`` (the frame would count as unreachable) and the restart comes
  closer by more than a tenth of it (of the restarts reaching the target, the one
  nearest the previous posture). Near a target the configuration misses by a few
  millimetres (the wrist too close to the shoulder for the elbow's limit) the arm
  stays in its configuration instead of jumping to another one frame to frame
  (or, between two targets, sweeping the end-point through an interpolation
  between two configurations).
- *Switches are detected and counted* (:func:`configuration_switches`): a step
  between consecutive solved samples whose largest joint change exceeds
  ``switch_deg`` while the end-effector moves less than ``switch_share`` of what
  that joint change would move it at the arm's full reach (``share * reach *
  |dq|``). Counted on the full trajectory's IK (every frame) and on the
  targets' IK (its solved samples: the targets in joint space, every frame of the
  interpolated path in Cartesian space).
- *An aligned joint error* (``joint_rmse_deg_aligned``): the targets' joints
  against a reference that follows the full trajectory like the full IK but is
  re-anchored on the targets' own posture at every target (warm-started from it
  through the segment to the next target, no restarts:
  :meth:`IKSolver.solve_anchored`), so that both share the configuration at each
  target and the difference is that of the path between targets; the segments
  where the targets' IK or the reference switches are excluded
  (``aligned_share``: the share of samples kept). ``joint_rmse_deg`` (against the
  full IK, every sample) is kept as it was defined.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ...signals.validation import check_targets, check_trajectory
from ...errors import InputError
from ...utils import renamed_keywords
from ._ik import forward_sequence, solve_anchored, solve_sequence
from .arm import Arm
from ..geometry import rotation_between

#: joints used for a 3-D end-point (shoulder 3 + elbow 1) and for a 6-D pose (+ forearm, wrist 2)
N_JOINTS = {3: 4, 6: 7}
#: the IK starts from this posture (rad): arm forward, elbow bent
START = np.radians([40.0, 20.0, 0.0, 60.0, 0.0, 0.0, 0.0])
#: postures tried when the warm start does not converge (rad)
RESTARTS = np.radians([
    [40.0, 20.0, 0.0, 60.0, 0.0, 0.0, 0.0],
    [90.0, 45.0, 45.0, 30.0, 0.0, 0.0, 0.0],
    [0.0, 60.0, -45.0, 90.0, 0.0, 0.0, 0.0],
    [120.0, 10.0, -60.0, 120.0, 0.0, 0.0, 0.0],
    [10.0, 90.0, 60.0, 10.0, 0.0, 0.0, 0.0],
    [150.0, 80.0, 0.0, 45.0, 0.0, 0.0, 0.0],
])


class IKSolver:
    """Damped-least-squares IK of :class:`~dppla_bench.data.synthesis.arm.Arm`, warm-started frame to frame.

    Parameters
    ----------
    arm : Arm
    damping : float
        DLS damping (m).
    max_iter : int
        Iterations per frame (ten times that for the first frame).
    tol : float
        Stop when the end-effector error is below this (m).
    unreachable_tol : float
        A frame whose final error exceeds this (m) is counted as unreachable (the
        chain is left at its closest, clamped posture); below it, the warm start's
        configuration is kept (the module docstring).
    length_scale : float
        m/rad of the orientation part of a 6-D pose (docs/design.md 1).
    """

    def __init__(self, arm: Arm | None = None, *, damping: float = 0.02, max_iter: int = 30, tol: float = 1e-5,
                 unreachable_tol: float = 0.01, length_scale: float = 0.1):
        self.arm = arm if arm is not None else Arm()
        self.damping = float(damping)
        self.max_iter = int(max_iter)
        self.tol = float(tol)
        self.unreachable_tol = float(unreachable_tol)
        self.length_scale = float(length_scale)

    def solve(self, P: npt.ArrayLike, q0: npt.ArrayLike | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Joint angles for each row of ``P`` (n, 3 or 6).

        Returns ``(Q, iterations, errors)``.
        """
        P = check_trajectory(P, "P", min_samples=1)
        d = P.shape[1]
        if d not in N_JOINTS:
            raise InputError(f"IK needs 3-D positions or 6-D poses; got {d} dimensions")
        nj = N_JOINTS[d]
        q0 = START[:nj].copy() if q0 is None else np.asarray(q0, float)
        # restarts only for positions: a 6-D pose is often unreachable in orientation
        restarts = np.ascontiguousarray(RESTARTS[:, :nj] if d == 3 else RESTARTS[:0, :nj])
        Q, it, err = solve_sequence(P, q0, self.arm.lengths, self.arm.lower[:nj].copy(),
                                    self.arm.upper[:nj].copy(), self.damping, self.max_iter, self.tol,
                                    self.length_scale, restarts, self.unreachable_tol / 10,
                                    self.unreachable_tol)
        return Q, it, err

    def solve_anchored(self, P: npt.ArrayLike, anchors: npt.ArrayLike,
                       Q_anchors: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Joint angles for each row of ``P``, set to ``Q_anchors`` at the samples ``anchors`` and
        warm-started from there to the next anchor without restarts (the anchor's configuration kept).

        Parameters
        ----------
        P : array (n, 3 or 6)
        anchors : int array (M,)
            Increasing samples, the first 0.
        Q_anchors : array (M, n_joints)
            The posture at each anchor.

        Returns
        -------
        ``(Q, iterations, errors)`` as :meth:`solve` (0 iterations at the anchors).
        """
        P = check_trajectory(P, "P", min_samples=1)
        anchors = np.asarray(anchors, int)
        Qa = np.asarray(Q_anchors, float)
        nj = N_JOINTS[P.shape[1]]
        if anchors.size == 0 or anchors[0] != 0 or Qa.shape != (anchors.size, nj):
            raise InputError(f"anchors must start at sample 0 with one ({nj},) posture each; got "
                             f"{anchors.size} anchors and postures of shape {Qa.shape}")
        mask = np.zeros(P.shape[0], np.bool_)
        mask[anchors] = True
        full = np.zeros((P.shape[0], nj))
        full[anchors] = Qa
        return solve_anchored(P, mask, full, self.arm.lengths, self.arm.lower[:nj].copy(),
                              self.arm.upper[:nj].copy(), self.damping, self.max_iter, self.tol, self.length_scale)

    def forward(self, Q: npt.ArrayLike) -> np.ndarray:
        """End-effector of each row of joint angles (n, 3 or 6)."""
        Q = np.ascontiguousarray(Q, float)
        n_out = {4: 3, 7: 6}[Q.shape[1]]
        return forward_sequence(Q, self.arm.lengths, n_out, self.length_scale)


def configuration_switches(Q: npt.ArrayLike, E: npt.ArrayLike, reach: float, *, switch_deg: float = 30.0,
                           switch_share: float = 0.1) -> np.ndarray:
    """Steps of a solved sequence where the IK switched configuration.

    A step from sample ``i`` to ``i + 1`` is a switch when its largest joint change
    exceeds ``switch_deg`` while the end-effector moves less than ``switch_share *
    reach * |dq|`` (``|dq|`` the joint change's norm in rad): far less than that
    joint change moves it when it is not a change between postures of nearly one
    end-point.

    Parameters
    ----------
    Q : array (n, n_joints)
        Joint angles (rad) of consecutive solved samples.
    E : array (n, 3 or 6)
        Their end-effectors (:meth:`IKSolver.forward`).
    reach : float
        The arm's reach (m).
    switch_deg, switch_share : float

    Returns
    -------
    int array
        The ``i`` of each switching step.

    Examples
    --------
    >>> import numpy as np
    >>> Q = np.radians([[0, 0, 0, 60], [2, 0, 0, 60], [2, 90, 0, 60]])
    >>> E = np.array([[0.0, 0, 0], [0.01, 0, 0], [0.011, 0, 0]])
    >>> configuration_switches(Q, E, 0.56).tolist()
    [1]
    """
    Q = np.asarray(Q, float)
    E = np.asarray(E, float)
    if len(Q) < 2:
        return np.zeros(0, int)
    dQ = np.diff(Q, axis=0)
    jump = np.degrees(np.abs(dQ).max(axis=1))
    moved = np.linalg.norm(np.diff(E, axis=0), axis=1)
    return np.flatnonzero((jump > switch_deg) & (moved < switch_share * reach * np.linalg.norm(dQ, axis=1)))


def fit_scale(P: npt.ArrayLike, arm: Arm, margin: float = 0.95) -> float:
    """Scale factor that brings every position within ``margin`` of the arm's reach.

    Parameters
    ----------
    P : array (n, 3 or 6)
        Positions (or poses) relative to the shoulder.
    arm : Arm
    margin : float
        Share of the arm's reach allowed.

    Returns
    -------
    float
    """
    r = np.linalg.norm(np.asarray(P)[:, :3], axis=1).max()
    return float(min(1.0, margin * arm.reach / r)) if r > 0 else 1.0


def align_rotation(P: npt.ArrayLike, solver: IKSolver) -> tuple[np.ndarray, float]:
    """Rotation taking the mean direction of ``P`` (from the shoulder) onto the
    direction of the arm's start posture: puts a recording given in laboratory axes
    into the arm's frame (x forward, z up).

    Parameters
    ----------
    P : array (n, 3 or 6)
    solver : IKSolver

    Returns
    -------
    R : array (3, 3)
    angle : float
        In degrees.
    """
    u = np.asarray(P, float)[:, :3].mean(axis=0)
    return rotation_between(u, solver.forward(START[None, :4])[0])


@renamed_keywords(kind="interpolation")
def interpolate(values: npt.ArrayLike, targets: npt.ArrayLike, n: int,
                interpolation: str = "linear") -> np.ndarray:
    """Values at the targets interpolated to every sample: linearly, or by a
    minimum-jerk profile on each segment (``interpolation="minjerk"``).

    Parameters
    ----------
    values : array (M, k)
        The values at the targets.
    targets : int array (M,)
    n : int
        Number of samples.
    interpolation : {"linear", "minjerk"}

    Returns
    -------
    array (n, k)
        Equal to ``values`` at the targets.

    Raises
    ------
    InputError
        If ``interpolation`` is unknown.
    """
    targets = np.asarray(targets)
    t = np.arange(n)
    seg = np.clip(np.searchsorted(targets, t, side="right") - 1, 0, len(targets) - 2)
    a, b = targets[seg], targets[seg + 1]
    s = (t - a) / (b - a)
    if interpolation == "minjerk":
        s = 10 * s**3 - 15 * s**4 + 6 * s**5
    elif interpolation != "linear":
        raise InputError(f"interpolation must be 'linear' or 'minjerk'; got {interpolation!r}")
    V = np.asarray(values, float)
    return V[seg] + s[:, None] * (V[seg + 1] - V[seg])


def synthesise(X: npt.ArrayLike, targets: npt.ArrayLike, solver: IKSolver, *, full: tuple | None = None,
               interpolation: str = "linear", space: str = "joint", switch_deg: float = 30.0,
               switch_share: float = 0.1) -> dict:
    """IK driven by the full trajectory and by the targets only.

    Parameters
    ----------
    X : array (n, 3 or 6)
        The (scaled) filtered trajectory.
    targets : int array
    solver : IKSolver
    full : tuple, optional
        ``(Q, iterations, errors)`` of ``solver.solve(X)``, when already computed.
    interpolation : {"linear", "minjerk"}
    space : {"joint", "cartesian"}
        ``"joint"``: IK at the targets only, joint angles interpolated between them;
        ``"cartesian"``: the targets' piecewise-linear path, IK at every frame.
    switch_deg, switch_share : float
        The configuration-switch detector (:func:`configuration_switches`).

    Returns
    -------
    dict
        ``endpoint_rmse_full, endpoint_rmse_targets`` (m), ``joint_rmse_deg``,
        ``iterations_full, iterations_targets``, ``unreachable_full,
        unreachable_targets``, ``switches_full, switches_targets``,
        ``joint_rmse_deg_aligned, aligned_share`` (the module docstring) and the
        arrays ``Q_full, Q_targets, Q_reference, E_targets``.

    Raises
    ------
    InputError
        If ``space`` is unknown (or ``X``, ``targets`` or ``interpolation`` is bad).
    """
    X = check_trajectory(X)
    targets = check_targets(targets, X.shape[0])
    n = X.shape[0]
    Qf, itf, errf = full if full is not None else solver.solve(X)
    if space == "joint":
        Qt_k, itt, errt = solver.solve(X[targets], q0=Qf[0])
        Qt = interpolate(Qt_k, targets, n, interpolation)
        solved = targets  # the samples the targets' IK solved
    elif space == "cartesian":
        path = interpolate(X[targets], targets, n, interpolation)
        Qt, itt, errt = solver.solve(path, q0=Qf[0])
        solved = np.arange(n)
    else:
        raise InputError(f"space must be 'joint' or 'cartesian'; got {space!r}")
    Ef = solver.forward(Qf)
    Et = solver.forward(Qt)
    reach = solver.arm.reach
    opts = {"switch_deg": switch_deg, "switch_share": switch_share}
    sw_full = configuration_switches(Qf, Ef, reach, **opts)
    sw_t = configuration_switches(Qt[solved], Et[solved], reach, **opts)
    # the reference: the full trajectory's IK re-anchored on the targets' posture at each target
    Qr, _, _ = solver.solve_anchored(X, targets, Qt[targets])
    sw_r = configuration_switches(Qr, solver.forward(Qr), reach, **opts)
    is_target = np.zeros(n, bool)
    is_target[targets] = True
    sw_r = sw_r[~is_target[sw_r + 1]]  # a step onto an anchor is the targets', not the reference's
    # the segment (between targets k and k + 1) of each switching step, and its samples
    seg_of = np.clip(np.searchsorted(targets, np.arange(n), side="right") - 1, 0, len(targets) - 2)
    bad = np.zeros(len(targets) - 1, bool)
    bad[seg_of[solved[sw_t]]] = True
    bad[seg_of[sw_r]] = True
    keep = ~bad[seg_of] | is_target
    dq = (Qt - Qr)[keep]
    return {
        "endpoint_rmse_full": float(np.sqrt(np.mean(np.sum((Ef[:, :3] - X[:, :3]) ** 2, axis=1)))),
        "endpoint_rmse_targets": float(np.sqrt(np.mean(np.sum((Et[:, :3] - X[:, :3]) ** 2, axis=1)))),
        "joint_rmse_deg": float(np.degrees(np.sqrt(np.mean((Qt - Qf) ** 2)))),
        "iterations_full": int(itf.sum()),
        "iterations_targets": int(itt.sum()),
        "unreachable_full": int((errf > solver.unreachable_tol).sum()),
        "unreachable_targets": int((errt > solver.unreachable_tol).sum()),
        "switches_full": int(len(sw_full)),
        "switches_targets": int(len(sw_t)),
        "joint_rmse_deg_aligned": float(np.degrees(np.sqrt(np.mean(dq ** 2)))) if len(dq) else float("nan"),
        "aligned_share": float(keep.mean()),
        "Q_full": Qf,
        "Q_targets": Qt,
        "Q_reference": Qr,
        "E_targets": Et,
    }
