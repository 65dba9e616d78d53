"""Synthetic generators tested against their own positions (issue #28, point 1).

Every family's exact ``dX`` and ``ddX`` must be the derivatives of its own exact
positions ``X`` (noise 0) at every sample, stroke junctions included: central
finite differences of ``X`` (and of ``dX`` for ``ddX``) on a fine sampling of the
same seeded gesture must agree with them to the finite-difference error, and at
the study's 120 Hz the trajectories must be resolved (no acceleration spike a
few samples wide). The constant-speed controls must leave speed without the
rest/move contrast and without the curvature coupling of the natural timing.
"""

import numpy as np
import pytest
from scipy.stats import spearmanr

from dppla_bench.data.gestures import make_gesture
from dppla_bench.signals.kinematics import kinematic_measures

#: every family: the generators of the config schema, each shape of ``draw`` and each timing
FAMILIES = {
    "reach": ("reach", {}),
    "reach_cs": ("reach", {"timing": "constant_speed"}),
    "draw": ("draw", {}),
    "draw_figure8": ("draw", {"shape": "figure8"}),
    "draw_blob": ("draw", {"shape": "blob"}),
    "draw_cs": ("draw", {"timing": "constant_speed"}),
    "draw_varied": ("draw_varied", {}),
    "draw_varied_cs": ("draw_varied", {"timing": "constant_speed"}),
    "draw_varied_beta025": ("draw_varied", {"beta": 0.25}),
    "pose6d": ("pose6d", {}),
    "joints": ("joints", {}),
}


def fd_errors(g):
    """Largest errors of the exact derivatives against central differences, each
    relative to the 99th percentile of the derivative's magnitude (per coordinate):
    ``X'`` against ``D1 X``, ``X''`` against ``D2 X`` and against ``D1 X'``."""
    h = 1.0 / g.fs
    X, V, A = g.X, g.dX, g.ddX
    d1 = (X[2:] - X[:-2]) / (2 * h)
    d2 = (X[2:] - 2 * X[1:-1] + X[:-2]) / h**2
    dv = (V[2:] - V[:-2]) / (2 * h)
    sv, sa = np.quantile(np.abs(V), 0.99), np.quantile(np.abs(A), 0.99)
    return (np.abs(d1 - V[1:-1]).max() / sv, np.abs(d2 - A[1:-1]).max() / sa,
            np.abs(dv - A[1:-1]).max() / sa)


@pytest.mark.parametrize("name", sorted(FAMILIES))
def test_exact_derivatives_are_the_derivatives_of_the_positions(name):
    """At 1200 and 2400 Hz (the same seeded gesture, 3 s), everywhere.

    Central differences err by ``h^2 X'''/6`` (first) and ``h^2 X''''/12`` (second),
    and by ``O(h)`` at the minimum-jerk submovements' jerk steps. At 2400 Hz the
    first derivative must agree to 2e-3 and the second to 3e-2 of their typical
    sizes (a junction spike or a wrong formula is of order 1), and the error must
    shrink with ``h`` (by 3x from 1200 Hz: ``O(h^2)``) unless it is already at the
    floor of 5e-3 set by the jerk steps and the clocks' rounding. The reach control
    at four times those rates: its speed ramps of 0.05 s are the sharpest feature of
    any family, and its errors reach the ``O(h^2)`` regime only there (second
    derivative 3.1e-2, 1.3e-2 and 4.8e-3 of its size at 2400, 4800 and 9600 Hz).
    """
    generator, params = FAMILIES[name]
    rates = (4800.0, 9600.0) if name == "reach_cs" else (1200.0, 2400.0)
    coarse, fine = (make_gesture(generator, n_samples=int(3 * fs) + 1, seed=2, fs=fs, **params)
                    for fs in rates)
    assert np.allclose(fine.X[::2], coarse.X, atol=1e-9)  # the same trajectory
    e_coarse, e_fine = fd_errors(coarse), fd_errors(fine)
    assert e_fine[0] < 2e-3, e_fine
    assert e_fine[1] < 3e-2 and e_fine[2] < 3e-2, e_fine
    for ec, ef in zip(e_coarse, e_fine):
        assert ef < 5e-3 or ec / ef > 3.0, (e_coarse, e_fine)


#: the study's families at its 120 Hz (config/config.yaml ``synthetic:``). Not
#: reach_cs: at constant speed its |a| is c^2 kappa, and the natural reach paths
#: bend sharply (radius ~1 mm) where the via-point submovements hand over.
RESOLVED = ["reach", "draw_varied", "draw_varied_cs", "pose6d", "joints"]


@pytest.mark.parametrize("name", RESOLVED)
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_resolved_at_the_study_rate_without_spikes(name, seed):
    """At 120 Hz (3000 samples): the largest acceleration is within 3x its 99th
    percentile, and a central difference of ``X'`` matches ``X''`` to 0.3 of it.
    Before the fix ``draw_varied`` reached 10-40x (e.g. 348 against 8.8 m/s^2)
    with discrepancies of 10-40x."""
    generator, params = FAMILIES[name]
    g = make_gesture(generator, n_samples=3000, seed=seed, **params)
    a = np.linalg.norm(g.ddX, axis=1)
    p99 = np.quantile(a, 0.99)
    assert a.max() < 3 * p99
    h = 1.0 / g.fs
    dv = (g.dX[2:] - g.dX[:-2]) / (2 * h)
    assert np.linalg.norm(dv - g.ddX[1:-1], axis=1).max() < 0.3 * p99


def speed_geometry(g):
    """How much speed says about the movement, from the exact derivatives.

    Returns
    -------
    rest : float
        Share of samples below 5% of the median speed.
    jump : float
        Largest one-sample change of speed over the median speed.
    coupling : float
        Spearman correlation of speed and curvature over the moving samples (not
        at rest by the above; the natural timings make it about -0.6 to -0.8).
    """
    v, _, k = kinematic_measures(g.dX, g.ddX)
    med = np.median(v)
    moving = v >= 0.05 * med
    return np.mean(v < 0.05 * med), np.abs(np.diff(v)).max() / med, spearmanr(v[moving], k[moving])[0]


@pytest.mark.parametrize("generator", ["reach", "draw_varied"])
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_controls_speed_carries_no_geometry(generator, seed):
    """The constant-speed controls (reach_cs, draw_varied_cs): almost no rest,
    speed changes smoothly (no step from rest to the cruise speed) and is not
    coupled to curvature; the natural timing fails all of it for the reach."""
    const = make_gesture(generator, n_samples=3000, seed=seed, timing="constant_speed")
    rest, jump, coupling = speed_geometry(const)
    # a step from rest to the cruise speed in one sample is a jump of about 1; the reach
    # control's smooth ramps of 0.05 s take 6 samples at 120 Hz (at most 0.37 in one)
    assert rest < 0.06 and jump < 0.4 and abs(coupling) < 0.3, (rest, jump, coupling)
    n_rest, _, n_coupling = speed_geometry(make_gesture(generator, n_samples=3000, seed=seed))
    assert n_coupling < -0.55  # the measure sees the natural timing's coupling
    if generator == "reach":
        assert n_rest > 0.2  # and its pauses
        # the paths bend most at their ends, where the ramps slow the control: ramps
        # of 0.15 s (the control before) kept more of the natural coupling (-0.26 to -0.36)
        _, _, slow = speed_geometry(make_gesture(generator, n_samples=3000, seed=seed, timing="constant_speed",
                                                 ramp_s=0.15))
        assert slow < coupling - 0.1, (slow, coupling)


def test_constant_speed_reach_ramps_and_cruises():
    """Within each reach's window the speed rises from 0 at the junction, is
    constant between the ramps and falls back to 0 at the next junction."""
    g = make_gesture("reach", n_samples=3000, seed=4, timing="constant_speed")
    v = np.linalg.norm(g.dX, axis=1)
    edges = np.concatenate([[0], g.boundaries, [len(v)]])
    ramp = int(np.ceil(0.05 * g.fs)) + 1
    for a, b in zip(edges[:-2], edges[1:-1]):
        cruise = v[a + ramp: b - ramp]
        assert len(cruise) > 10 and np.ptp(cruise) < 1e-9 * cruise.mean()
        assert v[b] < 1e-2 * cruise.mean()  # stops only at the junction, for an instant
        assert np.all(v[a + 1: b] > 0)
