"""bulkvisc_common.stats: the inverse-variance mean against numbers worked by hand."""

import math

import pytest

from bulkvisc_common.stats import inverse_variance_mean


def test_agreeing_estimates_keep_the_propagated_error():
    # 1.0 ± 0.1 and 1.1 ± 0.2: w = 100, 25; mean 1.02; χ² = 100·0.02² + 25·0.08² = 0.2 < 1
    m, e, chi2 = inverse_variance_mean([1.0, 1.1], [0.1, 0.2])
    assert m == pytest.approx(1.02, rel=1e-12)
    assert e == pytest.approx(1 / math.sqrt(125), rel=1e-12)
    assert chi2 == pytest.approx(0.2, rel=1e-12)


def test_scattered_estimates_widen_the_error_by_the_birge_factor():
    # 10.0 ± 0.1 and 10.5 ± 0.2: mean 10.1, χ² = 5 for 1 dof → error × √5
    m, e, chi2 = inverse_variance_mean([10.0, 10.5], [0.1, 0.2])
    assert m == pytest.approx(10.1, rel=1e-12) and chi2 == pytest.approx(5.0, rel=1e-12)
    assert e == pytest.approx(math.sqrt(5 / 125), rel=1e-12)


def test_one_estimate_and_refusals():
    assert inverse_variance_mean([3.0], [0.5]) == (3.0, 0.5, None)
    with pytest.raises(ValueError, match="as many errors"):
        inverse_variance_mean([], [])
    with pytest.raises(ValueError, match="as many errors"):
        inverse_variance_mean([1.0, 2.0], [0.1])
    with pytest.raises(ValueError, match="> 0"):
        inverse_variance_mean([1.0, 2.0], [0.1, 0.0])
