"""Scaled bulk-viscosity closures: eq. 2.29 exactly, dilute limits, monotonicity."""

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from closures import scaled as sc


def _f2_eq229(pe: float) -> float:
    """Eq. 2.29 at r = 2 as printed, in 50-digit arithmetic (independent of the rewrite)."""
    with mp.workdps(50):
        pe = mp.mpf(pe)
        root = mp.sqrt(-2 * mp.pi * pe)
        erfc = mp.erfc(mp.sqrt(-2 * pe))
        num = -mp.e ** (2 * pe) + root * erfc
        den = (pe + mp.mpf(1) / 4) * mp.e ** (2 * pe) - pe * root * erfc
        return float(num / den)


@pytest.mark.parametrize("pe", list(-np.geomspace(1e-5, 1e4, 37)))
def test_contact_value_matches_printed_eq_2_29(pe):
    # the erfcx/asymptotic rewrite must agree with the printed formula to 1e-11 relative
    assert sc.contact_perturbation_nohi(pe) == pytest.approx(_f2_eq229(pe), rel=1e-11)


def test_dilute_nohi_limits():
    # issue 2 / Fig. 2.9: κᴾ/ηφ² → 12 at Pe → 0 and → 4 at Pe → −∞ (f = −8/r; large-|Pe| form)
    phi = 1e-8  # g₀ = 1 + 2.5φ, negligible here
    assert sc.kappa_p_scaled_nohi(phi, -1e-14) / phi**2 == pytest.approx(12.0, rel=1e-6)
    # the approach is non-analytic, 12(1 − √(2π|Pe|)) (h = 1 − √π x erfcx x, x = √(2|Pe|))
    for pe in (1e-8, 1e-6):
        assert sc.dilute_kappa_p_nohi(-pe) == pytest.approx(12 * (1 - np.sqrt(2 * np.pi * pe)),
                                                            rel=5 * pe**0.5 * 1e-2 + 1e-9)
    assert sc.kappa_p_scaled_nohi(phi, -1e9) / phi**2 == pytest.approx(4.0, rel=1e-6)
    # approach to the high-Pe limit: f(2) = −4/3 (1 − 3/(16|Pe|)·...) -> deviation ∝ 1/|Pe|
    dev = [sc.dilute_kappa_p_nohi(-p) - 4.0 for p in (1e3, 1e4)]
    assert dev[0] / dev[1] == pytest.approx(10.0, rel=0.01)


def test_dilute_hi_limits_named_constants():
    phi = 1e-6
    lin = sc.kappa_b_scaled_hi(phi, -1e-3, pe_dependence="linear-response") / phi**2
    assert lin == pytest.approx(sc.KAPPA_B_DILUTE_LINEAR_HI, rel=1e-5)
    kh = sc.kappa_h_scaled_hi(phi, -1e-3, pe_dependence="linear-response") / phi**2
    assert kh == pytest.approx(sc.KAPPA_E_DILUTE_LINEAR_HI, rel=1e-5)
    kh_hi = sc.kappa_h_scaled_hi(phi, -1e3, pe_dependence="high-pe") / phi**2
    assert kh_hi == pytest.approx(sc.KAPPA_E_DILUTE_HIGH_PE_HI, rel=1e-5)
    assert sc.kappa_b_scaled_hi(phi, -1e3, pe_dependence="high-pe") == 0.0


def test_expansion_policy():
    assert sc.contact_perturbation_nohi(0.5) == -4.0
    with pytest.raises(ValueError, match="pe=0.5"):
        sc.contact_perturbation_nohi(0.5, expansion="error")


def test_scalings_are_continuous():
    for f, s in ((sc.diffusivity_scale_nohi, 0.30), (sc.diffusivity_scale_hi, 0.35)):
        assert f(s - 1e-9) == pytest.approx(f(s + 1e-9), abs=1e-6)
        assert f(0.6) < 1.0


@settings(max_examples=60, deadline=None)
@given(pe1=st.floats(min_value=-1e4, max_value=0.0), pe2=st.floats(min_value=-1e4, max_value=0),
       phi=st.floats(min_value=1e-4, max_value=0.63))
def test_nohi_bulk_viscosity_positive_and_compression_thinning(pe1, pe2, phi):
    lo, hi = min(pe1, pe2), max(pe1, pe2)
    k_lo, k_hi = sc.kappa_p_scaled_nohi(phi, lo), sc.kappa_p_scaled_nohi(phi, hi)
    assert 0 < k_lo <= k_hi * (1 + 1e-12)  # κ decreases as compression gets stronger
    assert 4 * (1 - 1e-12) <= sc.dilute_kappa_p_nohi(lo) <= 12 * (1 + 1e-12)
