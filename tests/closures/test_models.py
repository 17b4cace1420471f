"""Analytic closure models: exact values, continuity, domains, monotonicity (hypothesis)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from closures import models as m

PHI = st.floats(min_value=0.0, max_value=0.635)


def test_carnahan_starling_reference_values():
    # Issue 2: Π₀/nkT = 1.5213, 3.9738, 13.000 at φ = 0.1, 0.3, 0.5 (to 1e-4); the CS closed
    # form (1 + φ + φ² − φ³)/(1 − φ)³ is the independent check to round-off.
    phi = np.array([0.1, 0.3, 0.5])
    z = m.osmotic_pressure(phi)
    np.testing.assert_allclose(z, [1.5213, 3.9738, 13.000], atol=1e-4)
    np.testing.assert_allclose(z, (1 + phi + phi**2 - phi**3) / (1 - phi) ** 3, rtol=1e-14)


def test_contact_value_is_c1_through_switch_and_diverges_at_rcp():
    s, eps = m.PHI_CS_SWITCH, 1e-7
    below, above = m.contact_value(s - eps), m.contact_value(s + eps)
    assert abs(above - below) < 1e-5  # continuity: jump below the O(eps) change
    d_below = m.contact_value_derivative(s - eps)
    d_above = m.contact_value_derivative(s + eps)
    assert abs(d_above - d_below) / d_below < 1e-5
    # slope from finite differences on either side agrees with the analytic derivative
    h = 1e-6
    fd = (m.contact_value(s + 2 * h) - m.contact_value(s + h)) / h
    assert fd == pytest.approx(float(d_above), rel=1e-4)
    # finite below rcp, growing like 1/(φ_rcp − φ)
    g1, g2 = m.contact_value(m.PHI_RCP - 1e-3), m.contact_value(m.PHI_RCP - 1e-4)
    assert np.isfinite(g2) and g2 / g1 == pytest.approx(10.0, rel=0.05)


def test_osmotic_derivative_matches_finite_difference():
    phi = np.array([0.01, 0.2, 0.45, 0.56, 0.62])
    h = 1e-6
    fd = (m.osmotic_pressure(phi + h) - m.osmotic_pressure(phi - h)) / (2 * h)
    np.testing.assert_allclose(m.osmotic_pressure_derivative(phi), fd, rtol=1e-6)


@pytest.mark.parametrize("func", [m.contact_value, m.osmotic_pressure,
                                  m.long_time_self_diffusivity_nohi,
                                  m.short_time_self_diffusivity,
                                  m.high_frequency_shear_viscosity, m.krieger_dougherty,
                                  m.brownian_shear_viscosity_nohi])
@pytest.mark.parametrize("bad", [-0.01, 0.64, 0.9, np.nan])
def test_packing_models_refuse_phi_outside_domain(func, bad):
    with pytest.raises(ValueError, match="phi"):
        func(bad)


@pytest.mark.parametrize("func", [m.hindrance_richardson_zaki, m.hindrance_happel,
                                  m.single_particle_bulk_viscosity])
@pytest.mark.parametrize("bad", [-0.1, 1.0, 1.5])
def test_unit_interval_models_refuse_phi_outside_domain(func, bad):
    with pytest.raises(ValueError, match="phi"):
        func(bad)


def test_bubble_model_refuses_zero_phi_and_matches_taylor_limit():
    with pytest.raises(ValueError, match="phi=0"):
        m.bubble_bulk_viscosity(0.0)
    phi = 1e-4  # κ_eff ≈ κ_p + (4/3)η/φ (eq. 2.19)
    assert m.bubble_bulk_viscosity(phi, 2.0) == pytest.approx(2.0 + 4 / 3 / phi, rel=1e-3)


def test_dilute_limits_of_transport_models():
    phi = 1e-5  # first-order coefficients from the exact two-sphere results
    assert (1 - m.short_time_self_diffusivity(phi)) / phi == pytest.approx(1.8315, rel=1e-4)
    assert (m.high_frequency_shear_viscosity(phi) - 1) / phi == pytest.approx(2.5, rel=1e-4)
    assert (m.krieger_dougherty(phi) - 1) / phi == pytest.approx(2.5, rel=1e-4)
    assert (1 - m.hindrance_richardson_zaki(phi, 6.55)) / phi == pytest.approx(6.55, rel=1e-4)
    assert (1 - m.long_time_self_diffusivity_nohi(phi)) / phi == pytest.approx(2.0, rel=1e-4)
    # second order of η′∞: 5.0 φ² (Beenakker 1984)
    phi = 1e-3
    c2 = (m.high_frequency_shear_viscosity(phi) - 1 - 2.5 * phi) / phi**2
    assert c2 == pytest.approx(5.0, rel=0.01)
    # single-particle bulk viscosity to O(φ): κ + (κ + 4/3 η)φ (eq. 2.13)
    assert m.single_particle_bulk_viscosity(1e-6, 0.5) == pytest.approx(
        0.5 + (0.5 + 4 / 3) * 1e-6, rel=1e-9)


@settings(max_examples=60, deadline=None)
@given(a=PHI, b=PHI)
def test_equation_of_state_positive_and_monotone(a, b):
    lo, hi = min(a, b), max(a, b)
    for f in (m.contact_value, m.osmotic_pressure):
        assert f(lo) > 0 and f(lo) <= f(hi)
    assert m.osmotic_pressure_derivative(lo) > 0
    d_lo, d_hi = m.long_time_self_diffusivity_nohi(lo), m.long_time_self_diffusivity_nohi(hi)
    assert 0 < d_hi <= d_lo <= 1


@settings(max_examples=60, deadline=None)
@given(a=PHI, b=PHI, n=st.floats(min_value=1.0, max_value=8.0))
def test_transport_models_positive_and_monotone(a, b, n):
    lo, hi = min(a, b), max(a, b)
    for f in (m.hindrance_happel, lambda p: m.hindrance_richardson_zaki(p, n),
              m.short_time_self_diffusivity):
        assert 0 < f(hi) <= f(lo) <= 1
    for f in (m.high_frequency_shear_viscosity, m.krieger_dougherty):
        assert 1 <= f(lo) <= f(hi)
