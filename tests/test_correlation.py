"""Correlations and the block bootstrap on data with a known answer."""

import numpy as np
import pytest

from dppla_bench.correlation import correlate, paired_values, seed_for


def test_perfect_log_relation_and_exclusions():
    x = np.exp(np.linspace(-2, 2, 200))
    y = 3 * x**0.5
    x[[3, 50]] = 0.0
    y[7] = np.nan
    c = correlate(x, y, log=True, n_resamples=100, seed=1)
    assert np.isclose(c["pearson"], 1.0) and np.isclose(c["spearman"], 1.0)
    assert c["n_excluded"] == 3 and c["n_used"] == 197
    assert c["ci_low"] > 0.999


def test_signed_correlation_keeps_negative_values():
    x = np.linspace(-1, 1, 100)
    c = correlate(x, -2 * x, log=False, n_resamples=0)
    assert np.isclose(c["pearson"], -1.0) and c["n_excluded"] == 0 and np.isnan(c["ci_low"])


def test_bootstrap_interval_covers_the_true_correlation():
    rho = 0.6
    hits = 0
    for seed in range(40):
        rng = np.random.default_rng(seed)
        z = rng.multivariate_normal([0, 0], [[1, rho], [rho, 1]], size=400)
        c = correlate(z[:, 0], z[:, 1], log=False, n_resamples=300, block=5, seed=seed)
        hits += c["ci_low"] <= rho <= c["ci_high"]
    assert hits >= 34  # nominal 95%: at least 85% of 40 intervals


def test_bootstrap_is_seeded():
    rng = np.random.default_rng(0)
    x, y = rng.normal(size=(2, 300))
    a = correlate(x, y, log=False, seed=5)
    b = correlate(x, y, log=False, seed=5)
    assert a == b
    assert seed_for(1, "g", "m") == seed_for(1, "g", "m") != seed_for(1, "g", "n")


def test_too_few_values_give_nan_not_an_error():
    c = correlate([1.0, 2.0], [1.0, 3.0], log=True)
    assert np.isnan(c["pearson"]) and c["n_used"] == 2


def test_mismatched_inputs():
    with pytest.raises(ValueError, match="same length"):
        paired_values(np.ones(3), np.ones(4), log=False)
