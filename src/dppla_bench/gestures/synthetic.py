"""Seeded synthetic gestures with exact, noise-free derivatives.

Each generator returns a :class:`Gesture` whose ``dX`` and ``ddX`` come from the
noise-free generator itself (analytic, or from the generator evaluated off the
sample grid), never from differentiating the output.
"""

import numpy as np
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation

from .._validation import check_positive
from ..synthesis.arm import Arm
from ..errors import InputError
from .base import Gesture

#: reach workspace in the shoulder frame (m): centre and half-extent of a box
WORKSPACE_CENTRE = np.array([0.35, -0.10, -0.05])
WORKSPACE_HALF = np.array([0.15, 0.20, 0.20])


def _mj(tau):
    """Minimum-jerk profile (Flash & Hogan) and its first two derivatives in tau."""
    t = np.clip(tau, 0.0, 1.0)
    s = 10 * t**3 - 15 * t**4 + 6 * t**5
    ds = 30 * t**2 - 60 * t**3 + 30 * t**4
    dds = 60 * t - 180 * t**2 + 120 * t**3
    inside = (tau > 0) & (tau < 1)
    return s, np.where(inside, ds, 0.0), np.where(inside, dds, 0.0)


def _timeline(rng, duration, move_s, pause_s, overlap):
    """Reaches of two overlapping minimum-jerk submovements, separated by pauses.

    Returns a list of submovements ``(t0, T, reach_index)`` and the onset and end
    time of each reach.
    """
    subs, onsets, ends = [], [], []
    t = float(rng.uniform(*pause_s))
    k = 0
    while t < duration:
        T1 = float(rng.uniform(*move_s))
        T2 = float(rng.uniform(*move_s))
        t2 = t + float(rng.uniform(*overlap)) * T1
        subs.append((t, T1, k))
        subs.append((t2, T2, k))
        onsets.append(t)
        end = max(t + T1, t2 + T2)
        ends.append(end)
        t = end + float(rng.uniform(*pause_s))
        k += 1
    return subs, np.array(onsets), np.array(ends)


def _bump(tau):
    """Lateral bump ``64 tau^3 (1 - tau)^3`` (0 with zero velocity and acceleration
    at both ends, 1 at mid-movement) and its first two derivatives in tau."""
    t = np.clip(tau, 0.0, 1.0)
    u = t * (1 - t)
    b = 64 * u**3
    du = 1 - 2 * t
    db = 192 * u**2 * du
    ddb = 384 * u * du**2 - 384 * u**2
    inside = (tau > 0) & (tau < 1)
    return b, np.where(inside, db, 0.0), np.where(inside, ddb, 0.0)


def _superpose(t, subs, deltas, start, laterals=None):
    """Sum of minimum-jerk submovements: position, velocity, acceleration.

    Submovement ``k`` moves by ``deltas[k]`` along a path bowed sideways by
    ``laterals[k]`` at mid-movement (none when ``laterals`` is None).
    """
    X = np.tile(start, (len(t), 1)).astype(float)
    dX = np.zeros_like(X)
    ddX = np.zeros_like(X)
    if laterals is None:
        laterals = np.zeros_like(np.asarray(deltas, float))
    for (t0, T, _), D, H in zip(subs, deltas, laterals):
        tau = (t - t0) / T
        s, ds, dds = _mj(tau)
        b, db, ddb = _bump(tau)
        X += s[:, None] * D + b[:, None] * H
        dX += (ds / T)[:, None] * D + (db / T)[:, None] * H
        ddX += (dds / T**2)[:, None] * D + (ddb / T**2)[:, None] * H
    return X, dX, ddX


def _laterals(rng, deltas, bow):
    """Random sideways offsets, perpendicular to each displacement, ``bow`` times its length."""
    out = []
    for D in deltas:
        r = rng.normal(size=3)
        r -= r @ D / max(D @ D, 1e-300) * D
        r /= max(np.linalg.norm(r), 1e-300)
        out.append(r * np.linalg.norm(D) * rng.uniform(*bow))
    return np.array(out)


def _boundaries(onsets, ends, n, fs):
    b = np.round(np.concatenate([onsets, ends]) * fs).astype(np.int64)
    return np.unique(b[(b > 0) & (b < n - 1)])


def _reach_parts(n, fs, rng, move_s, pause_s, overlap, bow):
    duration = (n - 1) / fs
    subs, onsets, ends = _timeline(rng, duration, move_s, pause_s, overlap)
    start = WORKSPACE_CENTRE + rng.uniform(-1, 1, 3) * WORKSPACE_HALF
    points = [start]
    deltas = []
    for _ in subs:  # each submovement goes to a new random point (via, then goal)
        nxt = WORKSPACE_CENTRE + rng.uniform(-1, 1, 3) * WORKSPACE_HALF
        deltas.append(nxt - points[-1])
        points.append(nxt)
    t = np.arange(n) / fs
    deltas = np.array(deltas)
    return t, subs, deltas, _laterals(rng, deltas, bow), start, onsets, ends


def reach(n, fs, rng, *, move_s=(0.5, 1.1), pause_s=(0.15, 0.6), overlap=(0.3, 0.7), bow=(0.1, 0.3)):
    """Minimum-jerk reaches through a random via point, with pauses (3-D).

    Each reach is two overlapping minimum-jerk submovements (start -> via,
    via -> goal; Flash & Henis superposition), each bowed sideways by a smooth
    bump of ``bow`` times its length, so the path is curved everywhere. Stroke
    boundaries are the onsets and ends of the reaches.
    """
    t, subs, deltas, lat, start, onsets, ends = _reach_parts(n, fs, rng, move_s, pause_s, overlap, bow)
    X, dX, ddX = _superpose(t, subs, deltas, start, lat)
    return X, dX, ddX, _boundaries(onsets, ends, n, fs)


def pose6d(n, fs, rng, *, length_scale=0.1, max_turn=0.5, move_s=(0.5, 1.1), pause_s=(0.15, 0.6),
           overlap=(0.3, 0.7), bow=(0.1, 0.3)):
    """End-point position plus orientation (6-D), with the reach timing.

    The orientation is a rotation vector that moves with the same submovements
    (each turns it by up to ``max_turn`` rad per axis), scaled by
    ``length_scale`` m/rad (docs/design.md 1).
    """
    t, subs, deltas, lat, start, onsets, ends = _reach_parts(n, fs, rng, move_s, pause_s, overlap, bow)
    P, dP, ddP = _superpose(t, subs, deltas, start, lat)
    turns = rng.uniform(-max_turn, max_turn, (len(subs), 3)) * length_scale
    R, dR, ddR = _superpose(t, subs, turns, np.zeros(3))
    bounds = _boundaries(onsets, ends, n, fs)
    return np.hstack([P, R]), np.hstack([dP, dR]), np.hstack([ddP, ddR]), bounds


def _shape(name, a, b, phases):
    """A closed plane curve ``C(phi)`` with ``C'`` and ``C''`` (each (..., 2))."""
    if name == "ellipse":
        def f(p):
            return (np.stack([a * np.cos(p), b * np.sin(p)], -1),
                    np.stack([-a * np.sin(p), b * np.cos(p)], -1),
                    np.stack([-a * np.cos(p), -b * np.sin(p)], -1))
    elif name == "figure8":
        def f(p):
            return (np.stack([a * np.sin(p), 0.5 * b * np.sin(2 * p)], -1),
                    np.stack([a * np.cos(p), b * np.cos(2 * p)], -1),
                    np.stack([-a * np.sin(p), -2 * b * np.sin(2 * p)], -1))
    elif name == "blob":
        p1, p2 = phases

        def f(p):
            r = a * (1 + 0.15 * np.cos(3 * p + p1) + 0.1 * np.cos(2 * p + p2))
            dr = a * (-0.45 * np.sin(3 * p + p1) - 0.2 * np.sin(2 * p + p2))
            ddr = a * (-1.35 * np.cos(3 * p + p1) - 0.4 * np.cos(2 * p + p2))
            c, s = np.cos(p), np.sin(p)
            C = np.stack([r * c, r * s], -1)
            dC = np.stack([dr * c - r * s, dr * s + r * c], -1)
            ddC = np.stack([ddr * c - 2 * dr * s - r * c, ddr * s + 2 * dr * c - r * s], -1)
            return C, dC, ddC
    else:
        raise InputError(f"unknown draw shape {name!r}; known: ellipse, figure8, blob")
    return f


def draw(n, fs, rng, *, shape="ellipse", beta=1.0 / 3.0, period_s=1.2, size=(0.08, 0.16),
         aspect=(0.3, 0.7), kappa_floor=0.0):
    """Drawing movement obeying the power law ``v = K kappa^(-beta)`` in a tilted plane.

    ``beta = 1/3`` is the 2/3 power law; ``beta = 0`` switches it off (constant
    speed). The semi-axes are ``a`` in ``size`` and ``b = a * aspect``. The phase obeys ``phi' = K kappa(phi)^(-beta) / |C'(phi)|``, integrated
    to 1e-12; ``K`` is set for a mean cycle of ``period_s`` seconds. Where the
    curve has inflections (figure8, blob) the law uses ``sqrt(kappa^2 + floor^2)``
    with ``kappa_floor`` defaulting to a fifth of the curve's mean curvature.
    """
    a = float(rng.uniform(*size))
    b = a * float(rng.uniform(*aspect))
    f = _shape(shape, a, b, rng.uniform(0, 2 * np.pi, 2))

    def kappa(p):
        _, d1, d2 = f(p)
        sp = np.hypot(d1[..., 0], d1[..., 1])
        return np.abs(d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]) / sp**3, sp

    grid = np.linspace(0, 2 * np.pi, 4097)
    kg, _ = kappa(grid)
    floor = float(kappa_floor) if kappa_floor else (0.2 * kg.mean() if shape != "ellipse" else 0.0)

    def g_unit(p):
        k, sp = kappa(p)
        return np.sqrt(k**2 + floor**2) ** (-beta) / sp

    inv = 1.0 / g_unit(grid)
    cycle = np.trapezoid(inv, grid)  # time of one cycle for K = 1
    K = cycle / period_s

    def g(p):
        return K * g_unit(p)

    t = np.arange(n) / fs
    sol = solve_ivp(lambda _t, y: g(y), (0.0, t[-1]), [0.0], method="DOP853",
                    t_eval=t, rtol=1e-12, atol=1e-12)
    phi = sol.y[0]
    h = 1e-6
    gp = g(phi)
    dg = (g(phi + h) - g(phi - h)) / (2 * h)
    C, dC, ddC = f(phi)
    v1 = dC * gp[:, None]
    v2 = ddC * (gp**2)[:, None] + dC * (dg * gp)[:, None]
    R = Rotation.random(random_state=rng.integers(2**31)).as_matrix()
    centre = WORKSPACE_CENTRE
    emb = np.zeros((3, 2))
    emb[0, 0] = emb[1, 1] = 1.0
    M = R @ emb
    return centre + C @ M.T, v1 @ M.T, v2 @ M.T, None


def joints(n, fs, rng, *, move_s=(0.5, 1.1), pause_s=(0.15, 0.6), overlap=(0.3, 0.7)):
    """Elbow, wrist and hand positions (9-D) from smooth joint-space movements.

    Shoulder and elbow angles move by minimum-jerk submovements within the arm's
    limits; positions from the arm's forward kinematics, derivatives from the
    generator evaluated at ``t +- h`` (fourth-order, h = 1 ms).
    """
    arm = Arm()
    duration = (n - 1) / fs
    subs, onsets, ends = _timeline(rng, duration, move_s, pause_s, overlap)
    lo = np.radians([0.0, 0.0, -40.0, 20.0])
    hi = np.radians([100.0, 60.0, 40.0, 120.0])
    q = [rng.uniform(lo, hi)]
    deltas = []
    for _ in subs:
        nxt = rng.uniform(lo, hi)
        deltas.append(nxt - q[-1])
        q.append(nxt)
    deltas = np.array(deltas)

    def pos(tt):
        Q, _, _ = _superpose(tt, subs, deltas, q[0])
        return arm.joints(Q).reshape(len(tt), 9)

    t = np.arange(n) / fs
    hstep = 1e-3
    f = [pos(t + k * hstep) for k in (-2, -1, 0, 1, 2)]
    dX = (-f[4] + 8 * f[3] - 8 * f[1] + f[0]) / (12 * hstep)
    ddX = (-f[4] + 16 * f[3] - 30 * f[2] + 16 * f[1] - f[0]) / (12 * hstep**2)
    return f[2], dX, ddX, _boundaries(onsets, ends, n, fs)


#: generator name -> function(n, fs, rng, **params)
GENERATORS = {"reach": reach, "draw": draw, "pose6d": pose6d, "joints": joints}


def make_gesture(kind, *, n_samples=10000, seed=0, noise_mm=0.0, fs=120.0, **params):
    """A seeded synthetic gesture with its exact ground truth.

    Parameters
    ----------
    kind : {"reach", "draw", "pose6d", "joints"}
    n_samples : int
        Number of samples (default 10000, the paper's scale).
    seed : int
        Seed of everything random (the noise included).
    noise_mm : float
        Standard deviation of white Gaussian noise added to every coordinate, mm.
    fs : float
        Sampling rate in Hz.
    **params
        Options of the generator (see its function).

    Returns
    -------
    Gesture
        ``X`` with noise; ``dX``, ``ddX`` exact and noise-free; ``boundaries``.
    """
    if kind not in GENERATORS:
        raise InputError(f"unknown gesture kind {kind!r}; known: {sorted(GENERATORS)}")
    if isinstance(n_samples, bool) or not isinstance(n_samples, (int, np.integer)) or n_samples < 16:
        raise InputError(f"n_samples must be an integer >= 16; got {n_samples!r}")
    fs = check_positive(fs, "fs")
    noise = float(noise_mm)
    if not np.isfinite(noise) or noise < 0:
        raise InputError(f"noise_mm must be >= 0; got {noise_mm!r}")
    rng = np.random.default_rng(seed)
    try:
        X, dX, ddX, bounds = GENERATORS[kind](int(n_samples), fs, rng, **params)
    except TypeError as exc:
        raise InputError(f"gesture {kind!r}: {exc}") from None
    X = X + rng.normal(scale=noise / 1000.0, size=X.shape)
    meta = {"kind": kind, "seed": int(seed), "noise_mm": noise, "params": {k: params[k] for k in sorted(params)},
            "units": "m", "source": "synthetic"}
    return Gesture(X=X, fs=fs, dX=dX, ddX=ddX, boundaries=bounds, meta=meta)
