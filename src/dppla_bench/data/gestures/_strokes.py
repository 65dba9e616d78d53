"""Drawing strokes that vary shape, size and tempo, each under the power law.

Stroke ``k`` traverses about one cycle of a closed plane curve (ellipse, limacon,
figure-eight or a free smooth curve, each a short Fourier series, so every
derivative is analytic) with its own aspect and tempo. Consecutive strokes meet
with a common point and tangent, and the next stroke's start phase and size are
chosen so that its curvature and parametric speed match the previous stroke's end
as well as they can (see :func:`_place`); over a short window of phase the two
curves are blended by a step whose first three derivatives vanish at its ends, so
the path and its curvature stay smooth. The global phase ``Phi`` runs at
``Phi' = K(Phi) q^(-beta) / |C'(Phi)|``, ``q = sqrt(kappa^2 + floor^2)``: the speed
is ``K q^(-beta)`` exactly, with a gain ``K`` constant within each stroke (set by its
tempo) and blended between strokes. Time as a function of phase is an integral,
inverted at the sample times by :func:`._clock.invert_cumulative`.
"""

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from ...errors import InputError
from ._clock import integrate, invert_cumulative, panel_edges, smooth_step
from ._curves import fourier, signed_curvature, unit_curve
from ._space import WORKSPACE_CENTRE, Generated, Range, check_timing

#: shapes of the varied drawing family
SHAPES = ("ellipse", "limacon", "figure8", "free")
_CANDIDATES = 64  # start phases tried for each stroke
_TURN_AT_END = 0.5  # least turning rate at a stroke's end, as a share of the stroke's median
_FLOOR = 0.4  # default curvature floor of the power law, times 1 / mean size
_MATCH = 3.0  # weight of the turning-rate match against the centre's distance and the size


@dataclass
class _Plan:
    """The strokes of a drawing, in plane coordinates."""

    Z: np.ndarray  # (n_strokes, H + 1, 2) Fourier coefficients, placed
    phi0: np.ndarray  # local phase where each stroke starts
    starts: np.ndarray  # global phase where each stroke starts (n_strokes + 1, last = end)
    gain: np.ndarray  # K of each stroke
    beta: float
    floor: float
    blend: float  # width of a junction window, in radians of phase
    names: tuple = ()  # shape of each stroke

    def curve(self, Phi, order=3):
        """Path ``C`` and its derivatives in ``Phi`` (blended at the junctions)."""
        n = len(self.gain)
        k = np.clip(np.searchsorted(self.starts, Phi, side="right") - 1, 0, n - 1)
        left = (Phi - self.starts[k] < self.blend / 2) & (k >= 1)
        right = (self.starts[k + 1] - Phi < self.blend / 2) & (k + 1 <= n - 1)
        j = np.where(left, k, np.where(right, k + 1, k))
        kl = np.where(left | right, j - 1, k)
        kr = np.where(left | right, j, k)
        u = np.where(left | right, (Phi - self.starts[j]) / self.blend + 0.5, 0.0)
        S = [d / self.blend**i for i, d in enumerate(smooth_step(u))]
        Dl = fourier(self.Z[kl], self.phi0[kl] + Phi - self.starts[kl], order)
        Dr = fourier(self.Z[kr], self.phi0[kr] + Phi - self.starts[kr], order)
        binom = [[1], [1, 1], [1, 2, 1], [1, 3, 3, 1]]
        C = [Dl[r] + sum(binom[r][i] * S[i][:, None] * (Dr[r - i] - Dl[r - i]) for i in range(r + 1))
             for r in range(order + 1)]
        K = self.gain[kl] + S[0] * (self.gain[kr] - self.gain[kl])
        dK = S[1] * (self.gain[kr] - self.gain[kl])
        return C, K, dK

    def rate(self, Phi):
        """Phase rate ``Phi' = G(Phi)`` and ``dG/dPhi``."""
        (_, c1, c2, c3), K, dK = self.curve(Phi)
        sp = np.hypot(c1[:, 0], c1[:, 1])
        cross = c1[:, 0] * c2[:, 1] - c1[:, 1] * c2[:, 0]
        dcross = c1[:, 0] * c3[:, 1] - c1[:, 1] * c3[:, 0]
        along = np.einsum("ij,ij->i", c1, c2) / sp**2  # |C'|' / |C'|
        kappa = np.abs(cross) / sp**3
        dkappa = np.sign(cross) * dcross / sp**3 - 3 * kappa * along
        q = np.hypot(kappa, self.floor)
        G = K * q ** (-self.beta) / sp
        dG = G * (dK / K - self.beta * kappa * dkappa / q**2 - along)
        return G, dG


    def clock(self, t):
        """Phase at the times ``t`` (from 0) and the time of each junction."""
        w = self.blend / 2
        breaks = np.concatenate([self.starts, self.starts[1:-1] - w, self.starts[1:-1] + w])
        edges = panel_edges(breaks, 2 * np.pi / 48)
        Phi, cum = invert_cumulative(lambda x: 1.0 / self.rate(x)[0], edges, t)
        if cum[-1] < np.max(t):
            raise InputError("the drawing's strokes end before the gesture; this is a bug in plan_drawing")
        return Phi, cum[np.searchsorted(edges, self.starts[1:-1])]


def _place(rng, name, size, aspect, end, size_range):
    """A stroke's curve through the previous stroke's end point, along its tangent.

    ``end`` is ``(C, C', C'')`` of the previous stroke at its end. The start phase
    (on a randomly offset grid) is chosen so that the turning rate per radian of
    phase, ``kappa |C'|`` (independent of size), matches the previous one, its
    centre stays near the plane's origin and the size that then matches the
    parametric speed ``|C'|`` is near ``size``; the curve is given that size (within
    ``size_range``), so curvature and speed are continuous at the junction.
    """
    point, d1, d2 = end
    before = signed_curvature(d1, d2) * np.hypot(*d1)
    Z = unit_curve(name, rng, aspect)
    if before < 0:  # mirrored: it turns the same way as the previous stroke
        Z[:, 1] *= -1
    phases = rng.uniform(0, 2 * np.pi) + np.linspace(0, 2 * np.pi, _CANDIDATES, endpoint=False)
    C, dC, ddC = fourier(Z[None], phases, 2)
    speed = np.hypot(dC[:, 0], dC[:, 1])
    turn = signed_curvature(dC, ddC) * speed
    scale = np.clip(np.hypot(*d1) / speed, *size_range)
    angle = np.arctan2(d1[1], d1[0]) - np.arctan2(dC[:, 1], dC[:, 0])
    c, s = np.cos(angle), np.sin(angle)
    R = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)
    offset = np.einsum("kij,kj->ki", R, Z[0].real - C) * scale[:, None]  # centre - start point
    with np.errstate(divide="ignore", invalid="ignore"):
        mismatch = np.abs(np.log(turn / before)) + np.abs(np.log(scale * speed / np.hypot(*d1)))
    cost = (np.linalg.norm(point + offset, axis=1) / size + np.abs(np.log(scale / size))
            + _MATCH * np.where(np.isfinite(mismatch), mismatch, 50.0))
    best = int(np.argmin(cost))
    W = Z * scale[best] @ R[best].T
    W[0] += point - R[best] @ C[best] * scale[best]
    return W, phases[best]


def _away_from_inflections(W, phi0, extent, width):
    """The stroke's extent, moved by the least amount (at most ``width``) that puts
    its end where it turns at least :data:`_TURN_AT_END` times its median turning
    rate per radian of phase (``|kappa| |C'|``).

    A junction between a stroke ending at an inflection (a figure-eight's crossing)
    and a convex one would pass through zero curvature within the blend window,
    where the power law's speed bump ``K floor^(-beta)`` would last a few samples.
    Convex curves turn enough everywhere, so only inflecting ones are moved.
    """
    cycle = np.linspace(0.0, 2 * np.pi, 256, endpoint=False)
    _, d1, d2 = fourier(W[None], phi0 + cycle, 2)
    turn = np.abs(signed_curvature(d1, d2)) * np.hypot(d1[:, 0], d1[:, 1])
    shifts = np.linspace(-width, width, 129)
    shifts = shifts[np.argsort(np.abs(shifts), kind="stable")]
    _, e1, e2 = fourier(W[None], phi0 + extent + shifts, 2)
    ok = np.abs(signed_curvature(e1, e2)) * np.hypot(e1[:, 0], e1[:, 1]) >= _TURN_AT_END * np.median(turn)
    return float(extent + (shifts[np.argmax(ok)] if ok.any() else 0.0))


def plan_drawing(duration: float, rng: np.random.Generator, *, shapes: Sequence[str] = SHAPES,
                 beta: float = 1.0 / 3.0, period_s: Range = (0.8, 1.6), size: Range = (0.05, 0.12),
                 aspect: Range = (0.35, 0.9), cycles: Range = (0.75, 1.25),
                 blend: float = 0.3, kappa_floor: float | None = None) -> tuple[_Plan, np.ndarray]:
    """Draw the strokes of a varied drawing lasting at least ``duration`` seconds.

    Parameters
    ----------
    duration : float
        Seconds to cover.
    rng : numpy.random.Generator
    shapes : sequence of str
        Shapes to draw from, uniformly (subset of :data:`SHAPES`).
    beta : float
        Power-law exponent (``v = K q^(-beta)``); 0 gives constant speed per stroke.
    period_s, size, aspect, cycles : (low, high)
        Uniform ranges of a stroke's time per cycle (its tempo), semi-axis in m
        (the size drawn is a target: the size that keeps the speed continuous at the
        junction is used, clipped to this range), minor/major axis ratio, and number
        of cycles traversed.
    blend : float
        Width of the junction window, in cycles (at most ``cycles[0] / 2``). The
        blended curve's curvature departs from the two strokes' by about their
        mismatch whatever the width; a wider window spreads it over more time.
    kappa_floor : float or None
        Floor of the curvature in the power law, 1/m (default ``0.4 / mean(size)``:
        through a figure-eight's inflection the speed bump ``K floor^(-beta)`` then
        lasts about ten samples at 120 Hz, not two).

    Returns
    -------
    plan : _Plan
    tilt : array (3, 3)
        Rotation of the drawing plane.

    Raises
    ------
    InputError
        If a shape is unknown, a range is not ``0 < low <= high``, ``beta < 0`` or
        ``blend`` is out of range.

    Every random draw is independent of ``beta``, so the constant-speed control
    (``beta = 0``) traverses the same path.
    """
    unknown = sorted(set(shapes) - set(SHAPES))
    if unknown or not len(shapes):
        raise InputError(f"shapes must be a non-empty subset of {SHAPES}; got {list(shapes)!r}")
    for name, rng_ in (("period_s", period_s), ("size", size), ("aspect", aspect), ("cycles", cycles)):
        lo, hi = (float(v) for v in rng_)
        if not 0 < lo <= hi:
            raise InputError(f"{name} must be a range (low, high) with 0 < low <= high; got {rng_!r}")
    if not 0 < blend <= 0.5 * float(cycles[0]) or not beta >= 0:
        raise InputError(f"need beta >= 0 and 0 < blend <= cycles[0] / 2; got beta={beta!r}, blend={blend!r}")
    tilt = Rotation.random(random_state=rng.integers(2**31)).as_matrix()
    floor = float(kappa_floor) if kappa_floor else _FLOOR / float(np.mean(size))
    Zs, phi0, extent, periods, names = [], [], [], [], []
    end = [np.zeros(2), np.array([1.0, 0.0]), np.array([0.0, 1.0 / np.mean(size)])]  # C, C', C'' at a start

    width = 2 * np.pi * float(blend)

    def add():
        name = shapes[int(rng.integers(len(shapes)))]
        W, p = _place(rng, name, float(rng.uniform(*size)), float(rng.uniform(*aspect)), end, size)
        ext = _away_from_inflections(W, p, 2 * np.pi * float(rng.uniform(*cycles)), width)
        Zs.append(W)
        names.append(name)
        phi0.append(p)
        extent.append(ext)
        periods.append(float(rng.uniform(*period_s)))
        end[:] = (v[0] for v in fourier(W[None], np.array([p + ext]), 2))
        return periods[-1] * ext / (2 * np.pi)

    total = 0.0
    while total < duration:
        total += add()
    add(), add()  # two strokes to spare: blending shifts the stroke durations a little
    starts = np.concatenate([[0.0], np.cumsum(extent)])
    plan = _Plan(np.array(Zs), np.array(phi0), starts, np.ones(len(Zs)), float(beta), floor, width,
                 tuple(names))
    gain = []
    for k in range(len(Zs)):  # K_k from the stroke's own curve: its duration is period * cycles
        single = _Plan(plan.Z[k:k + 1], plan.phi0[k:k + 1], np.array([0.0, extent[k]]), np.ones(1),
                       float(beta), floor, width)
        edges = np.linspace(0.0, extent[k], 49)
        gain.append(integrate(lambda x: 1.0 / single.rate(x)[0], edges[:-1], edges[1:]).sum()
                    / (periods[k] * extent[k] / (2 * np.pi)))
    plan.gain = np.array(gain)
    return plan, tilt


def draw_varied(n: int, fs: float, rng: np.random.Generator, *, timing: str = "natural",
                beta: float = 1.0 / 3.0, **params: Any) -> Generated:
    """A drawing whose strokes vary shape, size and tempo, under ``v = K kappa^(-beta)``.

    Parameters
    ----------
    n, fs, rng
        As in :func:`dppla_bench.data.gestures._drawing.draw`.
    timing : {"natural", "constant_speed"}
        The power law with exponent ``beta`` (0 switches it off), or the same path
        with each stroke at its mean speed (``beta = 0``).
    beta : float
    **params
        Those of :func:`plan_drawing`.

    Returns
    -------
    X, dX, ddX : array (n, 3)
    boundaries : int array
        The junctions of the strokes.
    """
    beta = 0.0 if check_timing(timing) == "constant_speed" else beta
    t = np.arange(n) / fs
    plan, tilt = plan_drawing(t[-1], rng, beta=beta, **params)
    Phi, t_junction = plan.clock(t)
    (C, c1, c2, _), _, _ = plan.curve(Phi)
    G, dG = plan.rate(Phi)
    M = tilt[:, :2]
    X = WORKSPACE_CENTRE + C @ M.T
    dX = (c1 * G[:, None]) @ M.T
    ddX = (c2 * (G**2)[:, None] + c1 * (dG * G)[:, None]) @ M.T
    b = np.round(t_junction * fs).astype(np.int64)
    return X, dX, ddX, b[(b > 0) & (b < n - 1)]
