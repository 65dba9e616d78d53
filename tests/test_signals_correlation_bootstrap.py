"""The bootstrap over blocks of time: its replicates, its coverage, the paired differences."""

import numpy as np
import pytest

from dppla_bench.errors import InputError
from dppla_bench.signals.correlation import TimeBlocks, correlate, difference, partial_correlation


def _ar_pairs(rng, n, rho, phi):
    """A bivariate AR(1): both series of coefficient phi, innovations of correlation rho,
    so that corr(x_t, y_t) = rho exactly."""
    e = rng.multivariate_normal([0, 0], [[1, rho], [rho, 1]], size=n)
    x = np.zeros((n, 2))
    for t in range(n):
        x[t] = (phi * x[t - 1] if t else 0) + e[t]
    return x


def test_replicates_equal_a_direct_resample_of_the_windows():
    rng = np.random.default_rng(3)
    times = np.sort(rng.uniform(0, 10, 200))
    x = rng.normal(size=200)
    y = x + rng.normal(size=200)
    blocks = TimeBlocks.draw(10.0, 1.5, 5, seed=1)
    _, reps = correlate(x, y, log=False, times=times, blocks=blocks)
    for b in range(5):  # the slow obvious way: gather the pairs of each window, compute r
        idx = np.concatenate([np.flatnonzero((times >= s) & (times < s + blocks.length)) for s in blocks.starts[b]])
        assert reps[b] == pytest.approx(np.corrcoef(x[idx], y[idx])[0, 1], abs=1e-10)


def test_the_nominal_95_interval_covers_the_truth_in_at_least_90_of_200_replicates():
    rho, hits = 0.6, 0
    for rep in range(200):
        z = _ar_pairs(np.random.default_rng(rep), 600, rho, phi=0.8)
        times = np.arange(600) / 20.0  # 30 s at 20 pairs per second; autocorrelation ~0.25 s
        c, _ = correlate(z[:, 0], z[:, 1], log=False, times=times,
                         blocks=TimeBlocks.draw(30.0, 1.0, 500, seed=rep))
        hits += c["ci_low"] <= rho <= c["ci_high"]
    assert hits >= 180, f"coverage {hits / 200:.3f}"


def test_with_four_blocks_the_interval_under_covers_as_the_docs_say():
    """A short recording (4 s of one-second blocks, as basket_sprint's 4-6) leaves the
    bootstrap few blocks to draw: the nominal 95% interval covers in about 84% of 200
    replicates (docs/study.md states it; 30 s covers 94.5%). The floor guards the number said."""
    rho, hits = 0.6, 0
    for rep in range(200):
        z = _ar_pairs(np.random.default_rng(rep), 80, rho, phi=0.8)
        c, _ = correlate(z[:, 0], z[:, 1], log=False, times=np.arange(80) / 20.0,
                         blocks=TimeBlocks.draw(4.0, 1.0, 500, seed=rep))
        hits += c["ci_low"] <= rho <= c["ci_high"]
    assert 0.78 <= hits / 200 < 0.95, f"coverage {hits / 200:.3f}"


def test_paired_differences_see_what_independent_intervals_hide():
    rng = np.random.default_rng(0)
    n = 400
    times = np.arange(n) / 20.0
    truth = rng.normal(size=n).cumsum()
    a = truth + rng.normal(scale=0.5, size=n)   # a better estimate of the truth
    b = truth + rng.normal(scale=0.8, size=n)
    blocks = TimeBlocks.draw(20.0, 1.0, 500, seed=2)
    ca, ra = correlate(a, truth, log=False, times=times, blocks=blocks)
    cb, rb = correlate(b, truth, log=False, times=times, blocks=blocks)
    d = difference(ca["pearson"], cb["pearson"], ra, rb)
    assert d["diff"] == pytest.approx(ca["pearson"] - cb["pearson"]) and d["diff_low"] > 0  # a wins
    assert ca["ci_low"] < cb["ci_high"]  # while the two intervals overlap


def test_partial_correlation_replicates_and_bad_input():
    rng = np.random.default_rng(1)
    z = rng.normal(size=300)
    x, y = z + rng.normal(size=300), z + rng.normal(size=300)
    times = np.arange(300) / 30.0
    c, reps = partial_correlation(np.exp(x), np.exp(y), np.exp(z), times=times,
                                  blocks=TimeBlocks.draw(10.0, 1.0, 200, seed=0))
    assert abs(c["pearson"]) < 0.2 and c["ci_low"] < 0 < c["ci_high"] and reps.shape == (200,)
    with pytest.raises(InputError, match="times"):
        correlate(x, y, log=False, blocks=TimeBlocks.draw(10.0, 1.0, 10, seed=0))
    with pytest.raises(InputError, match="block_s"):
        TimeBlocks.draw(10.0, 0.0, 10, seed=0)
    with pytest.raises(InputError, match="same length"):
        correlate(x, y[:-1], log=False)


@pytest.mark.parametrize("m", [1, 2, 6, 17])
def test_window_sums_are_numpys_to_the_last_bit(m):
    rng = np.random.default_rng(m)
    blocks = TimeBlocks.draw(40.0, 1.0, 300, seed=m)
    t = np.sort(rng.uniform(0.0, 40.0, 3000))
    V = rng.standard_normal((3000, m)) ** 3
    P = np.vstack([np.zeros((1, m)), np.cumsum(V, axis=0)])
    lo = np.searchsorted(t, blocks.starts, side="left")
    hi = np.searchsorted(t, blocks.starts + blocks.length, side="left")
    np.testing.assert_array_equal(blocks.sums(t, V), (P[hi] - P[lo]).sum(axis=1))
