"""Closed plane curves as short Fourier series (every derivative analytic).

``C(phi) = Re sum_m Z_m exp(i m phi)``, ``m = 0..H``: the ellipse, limacon,
figure-eight and free smooth curves of the varied drawing family (:mod:`._strokes`).
"""

import numpy as np

_H = 3  # highest harmonic of a stroke's curve
_CONVEX = 0.15  # a free curve's least curvature, as a share of its largest (convex, no flat spot)


def unit_curve(name, rng, aspect):
    """Fourier coefficients ``Z`` (H + 1, 2) of a curve of semi-axis 1:
    ``C(phi) = Re sum_m Z_m exp(i m phi)``."""
    Z = np.zeros((_H + 1, 2), complex)
    if name == "figure8":
        Z[1, 0], Z[2, 1] = -1j, -0.5j * aspect
        return Z
    Z[1, 0], Z[1, 1] = 1.0, -1j * aspect
    if name == "limacon":  # r = 1 + e cos(phi), squashed by the aspect: convex for e < 1/2
        e = float(rng.uniform(0.15, 0.35))
        Z[0, 0] = Z[2, 0] = 0.5 * e
        Z[2, 1] = -0.5j * aspect * e
    elif name == "free":
        for _ in range(20):
            W = Z.copy()
            W[2:] += (rng.normal(size=(2, 2)) + 1j * rng.normal(size=(2, 2))) * np.array([[0.12], [0.05]])
            _, d1, d2 = fourier(W[None], np.linspace(0, 2 * np.pi, 257), 2)
            speed = np.hypot(d1[:, 0], d1[:, 1])
            k = signed_curvature(d1, d2)
            if speed.min() > 0.5 * speed.mean() and k.max() < 2 / aspect**2 and k.min() > _CONVEX * k.max():
                return W
    return Z


def fourier(Z, phase, order):
    """``[C, C', ..., C^(order)]`` of curves ``Z`` ((len, H + 1, 2), or (1, H + 1, 2)
    for one curve) at ``phase`` (len,)."""
    m = np.arange(Z.shape[1])
    e = np.exp(1j * np.outer(phase, m))
    Z = np.broadcast_to(Z, (len(phase),) + Z.shape[1:])
    return [np.real(np.einsum("lm,lmc->lc", (1j * m) ** r * e, Z)) for r in range(order + 1)]


def signed_curvature(d1, d2):
    """Signed curvature of a plane curve from its first two derivatives."""
    return (d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]) / np.hypot(d1[..., 0], d1[..., 1]) ** 3
