"""Seeded synthetic gestures with exact, noise-free derivatives.

Each generator returns a :class:`Gesture` whose ``dX`` and ``ddX`` come from the
noise-free generator itself (analytic, or from the generator evaluated off the
sample grid), never from differentiating the output; the tests check them against
finite differences of the positions (tests/test_data_gestures_derivatives.py).
Reaches and drawings can be traversed at constant speed
(``timing="constant_speed"``): the same paths, with speed carrying no geometry.
"""

from typing import Any

import numpy as np

from ...signals.validation import check_positive
from ..synthesis.arm import Arm
from ...errors import InputError
from ...utils import renamed_keywords
from ._clock import invert_cumulative, panel_edges, smooth_step
from ._drawing import draw
from ._minjerk import _boundaries, _reach_parts, _superpose, _timeline
from ._space import WORKSPACE_CENTRE, WORKSPACE_HALF, Generated, Range, check_timing
from ._strokes import draw_varied
from .base import Gesture

__all__ = ["GENERATORS", "WORKSPACE_CENTRE", "WORKSPACE_HALF", "make_gesture"]


def _ramp_arc(u):
    """Arc length of the unit ramp ``S`` of :func:`._clock.smooth_step`:
    ``int_0^u S = 7 u^5 - 14 u^6 + 10 u^7 - 5 u^8 / 2`` (``1/2`` at ``u = 1``)."""
    u = np.clip(u, 0.0, 1.0)
    return u**5 * (7 - 14 * u + 10 * u**2 - 2.5 * u**3)


def _speed_profile(t, a, b, ramp):
    """Speed share ``rho``, its time derivative and its integral from ``a`` on the
    window ``[a, b]``: 0 at both ends, smooth-step ramps of ``ramp`` s, 1 between."""
    up, down = (t - a) / ramp, (b - t) / ramp
    su, sd = smooth_step(up)[:2], smooth_step(down)[:2]
    rho = np.where(up < 1, su[0], np.where(down < 1, sd[0], 1.0))
    drho = np.where(up < 1, su[1] / ramp, np.where(down < 1, -sd[1] / ramp, 0.0))
    total = (b - a) - ramp  # int_a^b rho
    area = np.where(up < 1, ramp * _ramp_arc(up),
                    np.where(down < 1, total - ramp * _ramp_arc(down), ramp / 2 + (t - a - ramp)))
    return rho, drho, area, total


def _constant_speed(t, subs, deltas, lat, start, onsets, ends, ramp):
    """Reaches along their own paths at one constant speed, back to back, without rests.

    Reach ``k`` (natural path of length ``L_k``) owns a window ``[a_k, b_k]``
    of ``L_k / c + ramp`` seconds, the windows following one another from
    ``a_0 = 0`` with no pause between them, and ``c`` (one speed for the whole
    gesture) set so that they span the natural reaches' time, pauses included
    (the same reaches, the same duration). Within its window the reach runs along
    its path with speed ``c rho(t)``: ``rho`` rises from 0 to 1 by the smooth step
    of :func:`._clock.smooth_step` over ``ramp`` seconds, stays 1 (the
    constant-speed part) and falls back to 0 over the last ``ramp`` seconds. The
    sample at time ``t`` sits where the path's arc length is ``c int_a^t rho``,
    found by inverting the arc length of the natural path (time ``tau(t)``). By
    the chain rule ``Y' = c rho T`` and ``Y'' = c rho' T + (c rho)^2 kappa N`` with
    the natural path's tangent ``T = X'/|X'|`` and curvature vector
    ``kappa N = (X'' - T (T.X''))/|X'|^2`` at ``tau``. The speed is 0 only at the
    junctions ``a_k`` (each a single instant, where the path turns a corner), and
    between the ramps it is ``c`` everywhere.
    """
    X = np.empty((len(t), 3))
    dX = np.zeros_like(X)
    ddX = np.zeros_like(X)
    parts, p0 = [], start.astype(float)
    for k, (t0, t1) in enumerate(zip(onsets, ends)):
        mine = [j for j, s in enumerate(subs) if s[2] == k]
        ks, kd, kl = [subs[j] for j in mine], deltas[mine], lat[mine]

        def speed(tt, ks=ks, kd=kd, p0=p0, kl=kl):
            return np.linalg.norm(_superpose(tt, ks, kd, p0, kl)[1], axis=1)

        edges = panel_edges([t0, t1] + [s[0] for s in ks] + [min(s[0] + s[1], t1) for s in ks], 0.02)
        length = invert_cumulative(speed, edges, np.zeros(0))[1][-1]
        parts.append((ks, kd, kl, p0, speed, edges, length))
        p0 = p0 + kd.sum(axis=0)
    lengths = np.array([part[-1] for part in parts])
    c = lengths.sum() / (max(ends[-1], t[-1]) - len(parts) * ramp)
    if not c > 0 or np.any(lengths / c < ramp):
        raise InputError(f"ramp_s={ramp!r} leaves a reach no constant-speed part; shorten it")
    cuts = np.concatenate([[0.0], np.cumsum(lengths / c + ramp)])
    for k, (ks, kd, kl, p0, speed, edges, length) in enumerate(parts):
        a, b = cuts[k], cuts[k + 1]
        idx = np.flatnonzero((t >= a) & (t < b)) if k < len(parts) - 1 else np.flatnonzero(t >= a)
        rho, drho, area, _ = _speed_profile(t[idx], a, b, ramp)
        tau, _ = invert_cumulative(speed, edges, np.clip(c * area, 0.0, length))
        P, d1, d2 = _superpose(tau, ks, kd, p0, kl)
        sp = np.linalg.norm(d1, axis=1)
        T = np.zeros_like(d1)
        T[sp > 0] = d1[sp > 0] / sp[sp > 0, None]
        # within a nanometre of either end of the path tau is too ill-conditioned for
        # kappa N (which grows as s^(-2/3) there); (c rho)^2 kappa N is below 1e-8 m/s^2
        s_along = c * area
        moving = (sp > 0) & (np.minimum(s_along, length - s_along) > 1e-9)
        kN = np.zeros_like(d1)
        kN[moving] = (d2[moving] - T[moving] * np.einsum("ij,ij->i", T[moving], d2[moving])[:, None]) \
            / (sp[moving] ** 2)[:, None]
        X[idx] = P
        dX[idx] = (c * rho)[:, None] * T
        ddX[idx] = (c * drho)[:, None] * T + ((c * rho) ** 2)[:, None] * kN
    return X, dX, ddX, cuts[1:-1]


def reach(n: int, fs: float, rng: np.random.Generator, *, move_s: Range = (0.5, 1.1),
          pause_s: Range = (0.15, 0.6), overlap: Range = (0.3, 0.7), bow: Range = (0.1, 0.3),
          timing: str = "natural", ramp_s: float = 0.05) -> Generated:
    """Minimum-jerk reaches through a random via point, with pauses (3-D).

    Each reach is two overlapping minimum-jerk submovements (start -> via,
    via -> goal; Flash & Henis superposition), each bowed sideways by a smooth
    bump of ``bow`` times its length, so the path is curved everywhere. Stroke
    boundaries are the onsets and ends of the reaches.

    ``timing="constant_speed"`` is the control in which speed carries no geometry:
    the same reaches along the same paths, back to back without pauses, at one
    speed ``c`` for the whole gesture, reached and left by smooth-step ramps of
    ``ramp_s`` seconds at each junction (see :func:`_constant_speed`). Speed is
    then a function of the time from the nearest junction alone: no sample rests
    (the speed is 0 only at the junction instants), it never steps, and between
    the ramps it is ``c`` whatever the curvature. Its boundaries are the junctions.
    Acceleration carries the geometry instead, ``c^2 kappa``, sharp bends of the
    natural paths included (where the natural timing slows down). The paths bend
    most at their ends, where the ramps slow the control down, so the ramps are
    short: over five seeds the Spearman correlation of the exact speed with the
    exact curvature is -0.14 to -0.22 with ramps of 0.05 s, against -0.34 to
    -0.44 with 0.15 s and -0.62 to -0.79 for the natural timing.

    Parameters
    ----------
    n : int
        Number of samples.
    fs : float
        Sampling rate in Hz.
    rng : numpy.random.Generator
    move_s, pause_s, overlap : (float, float)
        Ranges of the movement and pause durations (s) and of the submovements' overlap.
    bow : (float, float)
        Range of the sideways bump, as a share of the submovement's length.
    timing : {"natural", "constant_speed"}
    ramp_s : float
        Duration of the control's speed ramps at each junction (s); only with
        ``timing="constant_speed"``.

    Returns
    -------
    X, dX, ddX : array (n, 3)
    boundaries : int array
        Onsets and ends of the reaches (natural), or the junctions (control).

    Raises
    ------
    InputError
        If ``timing`` is unknown, or ``ramp_s`` is not positive or leaves a reach
        no constant-speed part.
    """
    t, subs, deltas, lat, start, onsets, ends = _reach_parts(n, fs, rng, move_s, pause_s, overlap, bow)
    if check_timing(timing) == "constant_speed":
        X, dX, ddX, cuts = _constant_speed(t, subs, deltas, lat, start, onsets, ends,
                                           check_positive(ramp_s, "ramp_s"))
        b = np.round(cuts * fs).astype(np.int64)
        return X, dX, ddX, b[(b > 0) & (b < n - 1)]
    X, dX, ddX = _superpose(t, subs, deltas, start, lat)
    return X, dX, ddX, _boundaries(onsets, ends, n, fs)


def pose6d(n: int, fs: float, rng: np.random.Generator, *, length_scale: float = 0.1, max_turn: float = 0.5,
           move_s: Range = (0.5, 1.1), pause_s: Range = (0.15, 0.6), overlap: Range = (0.3, 0.7),
           bow: Range = (0.1, 0.3)) -> Generated:
    """End-point position plus orientation (6-D), with the reach timing.

    The orientation is a rotation vector that moves with the same submovements
    (each turns it by up to ``max_turn`` rad per axis), scaled by
    ``length_scale`` m/rad (docs/design.md 1).

    Parameters
    ----------
    n, fs, rng, move_s, pause_s, overlap
        As in :func:`reach`.
    length_scale : float
        Metres per radian of the orientation columns.
    max_turn : float
        Largest turn per submovement and axis (rad).
    bow : (float, float)
        As ``move_s``: the sideways bump of :func:`reach`.

    Returns
    -------
    X, dX, ddX : array (n, 6)
    boundaries : int array
        Those of the reaches.
    """
    t, subs, deltas, lat, start, onsets, ends = _reach_parts(n, fs, rng, move_s, pause_s, overlap, bow)
    P, dP, ddP = _superpose(t, subs, deltas, start, lat)
    turns = rng.uniform(-max_turn, max_turn, (len(subs), 3)) * length_scale
    R, dR, ddR = _superpose(t, subs, turns, np.zeros(3))
    bounds = _boundaries(onsets, ends, n, fs)
    return np.hstack([P, R]), np.hstack([dP, dR]), np.hstack([ddP, ddR]), bounds


def joints(n: int, fs: float, rng: np.random.Generator, *, move_s: Range = (0.5, 1.1),
           pause_s: Range = (0.15, 0.6), overlap: Range = (0.3, 0.7)) -> Generated:
    """Elbow, wrist and hand positions (9-D) from smooth joint-space movements.

    Shoulder and elbow angles move by minimum-jerk submovements within the arm's
    limits; positions from the arm's forward kinematics, derivatives from the
    generator evaluated at ``t +- h`` (fourth-order, h = 1 ms).

    Parameters
    ----------
    n, fs, rng, move_s, pause_s, overlap
        As in :func:`reach`.

    Returns
    -------
    X, dX, ddX : array (n, 9)
    boundaries : int array
        Onsets and ends of the joint movements.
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
GENERATORS = {"reach": reach, "draw": draw, "draw_varied": draw_varied, "pose6d": pose6d, "joints": joints}


@renamed_keywords(kind="generator")
def make_gesture(generator: str, *, n_samples: int = 10000, seed: int = 0, noise_mm: float = 0.0,
                 fs: float = 120.0, **params: Any) -> Gesture:
    """A seeded synthetic gesture with its exact ground truth.

    Parameters
    ----------
    generator : {"reach", "draw", "draw_varied", "pose6d", "joints"}
        The generator's name in :data:`GENERATORS` (it is ``meta["generator"]``).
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

    Raises
    ------
    InputError
        If ``generator`` is unknown, ``n_samples < 16``, ``fs <= 0``, ``noise_mm < 0`` or
        ``params`` does not fit the generator.
    """
    if generator not in GENERATORS:
        raise InputError(f"unknown gesture generator {generator!r}; known: {sorted(GENERATORS)}")
    if isinstance(n_samples, bool) or not isinstance(n_samples, (int, np.integer)) or n_samples < 16:
        raise InputError(f"n_samples must be an integer >= 16; got {n_samples!r}")
    fs = check_positive(fs, "fs")
    noise = float(noise_mm)
    if not np.isfinite(noise) or noise < 0:
        raise InputError(f"noise_mm must be >= 0; got {noise_mm!r}")
    rng = np.random.default_rng(seed)
    try:
        X, dX, ddX, bounds = GENERATORS[generator](int(n_samples), fs, rng, **params)
    except TypeError as exc:
        raise InputError(f"gesture {generator!r}: {exc}") from None
    X = X + rng.normal(scale=noise / 1000.0, size=X.shape)
    meta = {"generator": generator, "seed": int(seed), "noise_mm": noise,
            "params": {k: params[k] for k in sorted(params)},
            "units": "m", "source": "synthetic"}
    return Gesture(X=X, fs=fs, dX=dX, ddX=ddX, boundaries=bounds, meta=meta)
