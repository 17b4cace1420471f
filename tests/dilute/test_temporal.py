"""No-HI temporal response functions (eqs 3.27, 3.32, 5.14, 5.23)."""

import numpy as np
import pytest
from scipy.integrate import quad

from micro.dilute import steady_compression
from micro.dilute.temporal import (
    contact_step_response_nohi,
    pressure_autocorrelation_integral_nohi,
    scaled_pressure_autocorrelation_nohi,
    scaled_pressure_autocorrelation_nohi_long,
    scaled_pressure_autocorrelation_nohi_short,
    scaled_shear_autocorrelation_nohi,
    scaled_shear_autocorrelation_nohi_long,
    scaled_shear_autocorrelation_nohi_numerical,
)


def _integral(fun):
    return quad(lambda u: 2 * u * fun(u * u), 0, np.inf, limit=400, epsabs=1e-12)[0]


def test_green_kubo_consistency_with_steady_solver():
    # (9/4) * int C_P dtau = kappa_P(0)/(eta phi^2) = 12 (eqs 3.30, 5.7; not 9/2 of eq. 5.21)
    k0 = steady_compression(0.0, hydrodynamics="none").kappa_P
    assert 2.25 * _integral(scaled_pressure_autocorrelation_nohi) == pytest.approx(k0, rel=1e-7)
    assert pressure_autocorrelation_integral_nohi() == pytest.approx(16 / 3)
    assert pressure_autocorrelation_integral_nohi(2.0) == pytest.approx(
        quad(scaled_pressure_autocorrelation_nohi, 2.0, np.inf)[0], rel=1e-8)
    # shear: eta^P(0) = (9/5)(4/3) = 12/5
    assert 2.25 * _integral(scaled_shear_autocorrelation_nohi) == pytest.approx(12 / 5, rel=1e-8)


def test_asymptotes():
    t = np.array([1e-6, 1e-4])
    rel = np.abs(scaled_pressure_autocorrelation_nohi_short(t)
                 / scaled_pressure_autocorrelation_nohi(t) - 1)
    assert np.all(rel < 2 * np.sqrt(t))
    t = np.array([1e3, 1e4])
    rel = np.abs(scaled_pressure_autocorrelation_nohi_long(t)
                 / scaled_pressure_autocorrelation_nohi(t) - 1)
    assert np.all(rel < 10 / t)
    rel = np.abs(scaled_shear_autocorrelation_nohi_long(t) / scaled_shear_autocorrelation_nohi(t)
                 - 1)
    assert np.all(rel < 30 / t)
    # shear short time (8/5)/sqrt(pi tau)
    assert scaled_shear_autocorrelation_nohi(1e-8) * np.sqrt(np.pi * 1e-8) == pytest.approx(
        1.6, rel=1e-3)


def test_shear_exact_vs_numerical_inverse_laplace():
    for t in (0.01, 0.5, 5.0, 50.0):
        assert scaled_shear_autocorrelation_nohi(t) == pytest.approx(
            scaled_shear_autocorrelation_nohi_numerical(t), rel=1e-9)


def test_step_response_limits():
    assert contact_step_response_nohi(0.0) == 0.0
    t = 1e-6
    assert contact_step_response_nohi(t) == pytest.approx(-4 * np.sqrt(t / np.pi), rel=1e-3)
    assert contact_step_response_nohi(1e6) == pytest.approx(-4 * (1 - 2 / np.sqrt(np.pi * 1e6)),
                                                            rel=1e-6)


def test_invalid_tau():
    with pytest.raises(ValueError):
        scaled_pressure_autocorrelation_nohi(-1.0)


def test_pressure_autocorrelation_by_numerical_inversion():
    from micro.dilute.temporal import scaled_pressure_autocorrelation

    for t in (0.01, 1.0, 100.0):
        assert scaled_pressure_autocorrelation(t, hydrodynamics="none") == pytest.approx(
            scaled_pressure_autocorrelation_nohi(t), rel=1e-4)


def test_pressure_autocorrelation_with_hi_is_finite_at_short_times():
    pytest.importorskip("micro.hydro")
    from micro.dilute.oscillatory import bulk_modulus_high_frequency
    from micro.dilute.temporal import scaled_pressure_autocorrelation

    try:
        c = scaled_pressure_autocorrelation(1e-4, bhat=1 + 1e-6)
    except RuntimeError:
        pytest.skip("micro.hydro table unavailable")
    # C(0+) = (4/9) lim s kappa(s) = (4/9) 3 pi K'(inf)  (K' in kT/a^3 per phi_b^2, bhat ~ 1)
    c0 = 4.0 / 9.0 * 3 * np.pi * bulk_modulus_high_frequency(1 + 1e-6)
    assert c == pytest.approx(c0, rel=0.03)
    assert c < c0
