"""Oscillatory linear response without HI vs the exact eqs 3.13–3.23."""

import numpy as np
import pytest

from micro.dilute.analytic import (
    f_contact_high_frequency_nohi,
    f_contact_low_frequency_nohi,
    f_contact_shear_low_frequency_nohi,
    f_nohi_oscillatory,
    f_shear_oscillatory_nohi,
    reduced_oscillatory_nohi,
)
from micro.dilute.oscillatory import oscillatory_response

ALPHAS = np.logspace(-4, 4, 17)


def test_reduced_functions_match_eqs_3_15_3_16():
    worst = 0.0
    for a in ALPHAS:
        r = oscillatory_response(a, hydrodynamics="none")
        kr, ki = reduced_oscillatory_nohi(a)
        worst = max(worst, abs(r.reduced_real / kr - 1), abs(r.reduced_imag / ki - 1))
        assert r.kappa_zero == pytest.approx(12.0, rel=1e-7)
    print("max relative error of reduced functions:", worst)
    assert worst < 1e-6


def test_profile_matches_eq_3_13():
    a = 3.0
    r = oscillatory_response(a, hydrodynamics="none", richardson=False, points_per_decade=160)
    m = r.r < 12.0
    exact = f_nohi_oscillatory(r.r[m], a)
    assert np.max(np.abs(r.f[m] - exact)) < 1e-4 * abs(exact[0])


def test_kappa_imag_peak_at_quarter():
    # d/dbeta [beta/(1+2beta+2beta^2)] = 0 at beta = 1/sqrt2 -> alpha = 1/4 (thesis: "near 0.25")
    al = np.linspace(0.15, 0.35, 41)
    ki = [oscillatory_response(a, hydrodynamics="none").reduced_imag for a in al]
    assert al[int(np.argmax(ki))] == pytest.approx(0.25, abs=0.006)


def test_high_and_low_frequency_asymptotes():
    for a in (1e3, 1e4):
        f = oscillatory_response(a, hydrodynamics="none").f_contact
        # corrected eq. 3.23: f(2) -> -(1 - i) sqrt(2/alpha), relative error O(alpha^-1/2)
        assert abs(f / f_contact_high_frequency_nohi(a) - 1) < 1.5 / np.sqrt(a)
    for a in (1e-4, 1e-3):
        f = f_nohi_oscillatory(2.0, a)
        assert abs(f - f_contact_low_frequency_nohi(a)) < 40 * a**2 * 4


def test_modulus_diverges_as_sqrt_alpha_without_hi():
    k1 = oscillatory_response(1e4, hydrodynamics="none").modulus
    k2 = oscillatory_response(1e6, hydrodynamics="none").modulus
    assert k2 / k1 == pytest.approx(10.0, rel=0.02)


def test_shear_solution_eq_3_19_solves_eq_3_18():
    # independent check of the printed closed form: residual of the ODE and of the BC
    a = 0.7
    r = np.linspace(2.0, 8.0, 6001)
    f = f_shear_oscillatory_nohi(r, a)
    h = r[1] - r[0]
    fp = np.gradient(f, h, edge_order=2)
    fpp = np.gradient(fp, h, edge_order=2)
    res = fpp + 2 / r * fp - 6 * f / r**2 - 1j * a * f
    assert np.max(np.abs(res[5:-5])) < 1e-5
    assert fp[0] == pytest.approx(-2.0, abs=1e-5)
    assert f_shear_oscillatory_nohi(2.0, 0.0) == pytest.approx(4.0 / 3.0)
    for al in (1e-3, 1e-2):
        exact = f_shear_oscillatory_nohi(2.0, al)
        assert abs(exact - f_contact_shear_low_frequency_nohi(al)) < 30 * al**3
    assert abs(f_shear_oscillatory_nohi(2.0, 1e6) / f_contact_high_frequency_nohi(1e6, shear=True)
               - 1) < 2e-3


def test_corners_finite():
    for a in (0.0, 1e-4, 1e4, 1e8):
        r = oscillatory_response(a, hydrodynamics="none")
        assert np.isfinite(r.kappa_real) and np.isfinite(r.kappa_imag)


def test_invalid_alpha():
    with pytest.raises(ValueError):
        oscillatory_response(-1.0, hydrodynamics="none")
