"""Pooling over units, and the corrections, against textbook answers."""

import numpy as np
import pytest
from scipy import stats

from dppla_bench.errors import InputError
from dppla_bench.signals.inference import adjust, corrected_levels, fisher_z, pool


def test_pool_of_differences_is_the_t_interval():
    v = np.array([0.1, 0.3, 0.2, 0.4, 0.25])
    p = pool(v, threshold=0.0, level=0.95, correlation=False)
    se = v.std(ddof=1) / np.sqrt(len(v))
    q = stats.t.ppf(0.975, len(v) - 1)
    assert p.value == pytest.approx(v.mean()) and p.n_units == 5
    assert (p.low, p.high) == pytest.approx((v.mean() - q * se, v.mean() + q * se))
    assert p.p == pytest.approx(stats.ttest_1samp(v, 0.0, alternative="greater").pvalue)


def test_pool_of_correlations_works_on_fisher_z():
    r = np.array([0.9, 0.95, 0.8, 0.85])
    p = pool(r, threshold=0.5, level=0.9)
    z = np.arctanh(r)
    se = z.std(ddof=1) / 2
    q = stats.t.ppf(0.95, 3)
    assert p.value == pytest.approx(np.tanh(z.mean()))
    assert (p.low, p.high) == pytest.approx((np.tanh(z.mean() - q * se), np.tanh(z.mean() + q * se)))
    assert p.low < p.value < p.high < 1
    assert np.isfinite(fisher_z(1.0)) and fisher_z(1.0) > 5


def test_pool_of_one_unit_uses_its_own_interval_and_none_is_nan():
    p = pool([0.9], threshold=0.8, single=(0.85, 0.95))
    assert (p.low, p.high, p.n_units, p.p) == (0.85, 0.95, 1, 0.0)
    assert pool([0.9], threshold=0.9, single=(0.85, 0.95)).p == 0.5
    assert np.isnan(pool([np.nan], threshold=0.0).value)
    with pytest.raises(InputError, match="level"):
        pool([1.0, 2.0], threshold=0.0, level=1.5)


def test_holm_and_benjamini_hochberg_on_a_textbook_example():
    p = np.array([0.01, 0.04, 0.03, 0.005, np.nan])
    holm = adjust(p, "holm")
    # sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1, made monotone
    assert holm[:4] == pytest.approx([0.03, 0.06, 0.06, 0.02]) and np.isnan(holm[4])
    bh = adjust(p, "bh")
    assert bh[:4] == pytest.approx([0.02, 0.04, 0.04, 0.02])
    assert (adjust(p, "none")[:4] == p[:4]).all()
    with pytest.raises(InputError, match="correction"):
        adjust(p, "bonferonni")
    assert corrected_levels([0.01, np.nan], 0.05, "none")[0] == 0.95


def test_holm_intervals_exclude_zero_exactly_when_holm_rejects():
    rng = np.random.default_rng(4)
    samples = [rng.normal(loc=mu, size=8) for mu in (0.0, 0.3, 0.8, 1.2, 2.0, 0.1)]
    one = [pool(x, threshold=0.0, correlation=False).p for x in samples]
    p = np.array([2 * min(q, 1 - q) for q in one])
    reject = adjust(p, "holm") < 0.05
    levels = corrected_levels(p, 0.05, "holm")
    for x, r, lev in zip(samples, reject, levels):
        q = pool(x, threshold=0.0, level=lev, correlation=False)
        assert (q.low > 0 or q.high < 0) == bool(r)
    assert levels.max() == pytest.approx(1 - 0.05 / 6)  # the first step is Bonferroni's


def _holm_brute_force(p, a):
    """Holm's definition: reject rank j when every rank i <= j has p(i) <= a / (m - i + 1)."""
    order = np.argsort(p, kind="stable")
    m, reject = len(p), np.zeros(len(p), bool)
    for i, k in enumerate(order):
        if p[k] > a / (m - i):
            break
        reject[k] = True
    return reject


def test_holm_levels_of_one_sided_p_values_match_holm_at_half_alpha():
    """One-sided p values are tested at alpha / 2 and its steps: an interval's lower bound
    clears the threshold exactly when the one-sided Holm of the definition rejects."""
    rng = np.random.default_rng(11)
    for trial in range(200):
        m = int(rng.integers(2, 7))
        samples = [rng.normal(loc=mu, size=int(rng.integers(4, 12))) for mu in rng.uniform(-0.5, 1.5, m)]
        p = np.array([pool(x, threshold=0.0, correlation=False).p for x in samples])
        truth = _holm_brute_force(p, 0.05 / 2)
        levels = corrected_levels(p, 0.05, "holm", one_sided=True)
        for x, r, lev in zip(samples, truth, levels):
            assert (pool(x, threshold=0.0, level=lev, correlation=False).low > 0) == bool(r)
        assert ((adjust(p, "holm") <= 0.05 / 2) == truth).all()


def test_one_sided_holm_does_not_step_down_on_a_p_value_between_the_two_sided_and_one_sided_steps():
    # m = 2: the first step tests at 0.025 / 2 = 0.0125 one-sided; 0.02 is rejected two-sided only
    p = np.array([0.02, 0.5])
    assert corrected_levels(p, 0.05, "holm", one_sided=True) == pytest.approx([0.975, 0.975])
    assert corrected_levels(p, 0.05, "holm") == pytest.approx([0.975, 0.95])
