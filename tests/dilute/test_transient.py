"""Method-of-lines transient vs eq. 3.27 and the appendix-A Laplace inversions (no HI)."""

import numpy as np
import pytest

from micro.dilute.temporal import contact_step_response_nohi
from micro.dilute.transient import (
    expansion_contact_large_pe,
    transient_compression,
    transient_contact_nohi_laplace,
)


def test_linear_response_step_eq_3_27():
    # |Pe| so small that its non-linear (sqrt|Pe|) correction is below the tolerance at t <= 20
    t = np.array([0.01, 0.3, 3.0, 20.0])
    r = transient_compression(-1e-10, t, hydrodynamics="none")
    assert np.allclose(r.f_contact, contact_step_response_nohi(t), rtol=2e-6)


@pytest.mark.parametrize("pe", [-1.5, 0.7])
def test_appendix_a_laplace_inversion(pe):
    t = np.array([0.05, 1.0]) / abs(pe)
    lap = transient_contact_nohi_laplace(t, pe, dps=20)
    mol = transient_compression(pe, t, hydrodynamics="none")
    print(pe, mol.f_contact, lap)
    assert np.allclose(mol.f_contact, lap, rtol=1e-6)


def test_compression_reaches_steady_state():
    from micro.dilute import f_contact_nohi_steady

    r = transient_compression(-5.0, [4.0], hydrodynamics="none")
    assert r.f_contact[0] == pytest.approx(f_contact_nohi_steady(-5.0), rel=1e-6)


def test_expansion_contact_decay_and_collapse():
    # Pe >> 1: the planar wall-layer solution G(Pe^2 t), to O(1/Pe); the thesis's
    # exp(-4 Pe^2 t) (eq. A-15) is refuted: at 4 Pe^2 t = 8 it is 30x too small
    pe = 50.0
    t = np.array([0.25, 1.0, 8.0]) / (4 * pe**2)
    r = transient_compression(pe, t, hydrodynamics="none")
    assert np.allclose(r.g_contact, expansion_contact_large_pe(t, pe), rtol=3.0 / pe)
    assert r.g_contact[-1] / np.exp(-8.0) > 20.0
    # collapse of the depleted region in rho/exp(Pe t) at long times (sec. 2.3.1)
    pe = 1.0
    ts = np.array([3.0, 9.0])
    r = transient_compression(pe, ts, hydrodynamics="none", keep_profiles=True,
                              richardson=False, points_per_decade=120)
    g = 1 + pe * r.f
    x = np.linspace(0.3, 3.0, 10)
    prof = [np.interp(x, r.r / np.exp(pe * ti), gi) for ti, gi in zip(ts, g)]
    # g varies from 0.04 to 0.93 over this range; the collapse defect is discretisation-limited
    assert np.max(np.abs(prof[0] - prof[1])) < 0.01
    assert r.g_contact[-1] < 1e-6 < r.g_contact[0] < 1e-2


def test_mol_vs_laplace_inversion_of_the_same_system():
    # two independent time treatments of the same semi-discrete operator (no HI, both signs)
    for pe, t in ((-30.0, [0.003, 0.05]), (2.0, [0.05, 0.5])):
        a = transient_compression(pe, t, hydrodynamics="none")
        b = transient_compression(pe, t, hydrodynamics="none", method="laplace")
        assert np.allclose(a.f_contact, b.f_contact, rtol=1e-6)


def test_bad_transient_input():
    with pytest.raises(ValueError):
        transient_compression(0.0, [1.0], hydrodynamics="none")
    with pytest.raises(ValueError):
        transient_compression(-1.0, [-1.0], hydrodynamics="none")
    with pytest.raises(ValueError):
        transient_compression(5.0, [100.0], hydrodynamics="none")   # needs r_max > 1e12
