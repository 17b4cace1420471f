"""Dilute theory with hydrodynamic interactions (needs micro.hydro and its table)."""

from pathlib import Path

import numpy as np
import pytest

from micro.dilute import linear_response, steady_compression


def _hydro_available() -> bool:
    try:
        from micro.hydro import two_sphere_functions

        two_sphere_functions(np.array([2.5]))
        return True
    except Exception:  # noqa: BLE001 - any failure means: not available in this checkout
        return False


pytestmark = pytest.mark.skipif(not _hydro_available(), reason="micro.hydro table unavailable")

B1 = 1.0 + 1e-6


@pytest.mark.parametrize("bhat", [B1, 1.1, 3.0, 1e5])
def test_osmotic_pressure_is_1_plus_4phi_for_any_hydrodynamics(bhat):
    from micro.dilute.stress import osmotic_pressure_equilibrium

    o = osmotic_pressure_equilibrium(bhat=bhat)
    # The flux form (o.coefficient) telescopes to 4W g(2) + 4(1 − W) = 4 for any W, so it is
    # an identity, not a test. The real check is the independent quadrature of the pointwise
    # divergence W_thesis (log-singular at contact; quadrature error < 1e-4).
    assert o.coefficient_quadrature == pytest.approx(4.0, abs=1e-4)


def test_contact_relative_velocity_vanishes_full_hi():
    from micro.dilute._pairhydro import pair_hydro

    # r + v' = rW -> 0 at contact as bhat -> 1 (DESIGN sign check), like (3/2) xi ln(1/xi)
    for d in (1e-6, 1e-9):
        W = pair_hydro("full", 1 + d).evaluate(np.array([2.0]))[1][0]
        xi = 2 * d
        assert W == pytest.approx(1.5 * xi * np.log(1 / xi), rel=0.3)


@pytest.mark.parametrize("bhat", [B1, 1.5])
def test_linear_response_quadrature_vs_solver(bhat):
    lr = linear_response(bhat=bhat)
    fv = steady_compression(0.0, bhat=bhat)
    assert lr.f_contact == pytest.approx(fv.f_contact, rel=1e-6)
    assert lr.kappa_B == pytest.approx(fv.kappa_B, rel=1e-5)
    assert lr.kappa_E == pytest.approx(fv.kappa_E, rel=1e-6)


def test_kernel_comparison_reproduces_thesis_5_348():
    from micro.dilute.stress import brownian_kernel_variants

    v = brownian_kernel_variants(0.0, B1)
    # literal eq. 2.38 (self-only, 2/r) reproduces the thesis's 5.348 (0.3 %); the full
    # configuration-space divergence adds the cross terms (+4.56) -> 9.92, close to SD/ASD ~9
    assert v["kappa_B_thesis_2_38"] == pytest.approx(5.348, rel=5e-3)
    assert v["kappa_B_full"] == pytest.approx(9.92, rel=2e-3)
    # (variants use one grid without Richardson: 1e-4-level discretisation difference)
    assert v["kappa_B_full"] == pytest.approx(steady_compression(0.0, bhat=B1).kappa_B, rel=5e-4)


def test_kappa_p_vanishes_like_delta_log_delta_as_bhat_to_1():
    # κᴾ = −(3/b̂)W(2b̂)f(2) with W(2b̂) ≈ 3δ[ln(1/2δ) + 2.01] (δ = b̂ − 1; micro.hydro's
    # near-contact W): the ratio for δ = 1e-8 vs 1e-6 is 0.01·(ln 5e7 + 2.01)/(ln 5e5 + 2.01)
    # = 0.01305; a purely linear law would give 0.0100. Tolerance 3 % (f(2) changes slightly).
    k6 = steady_compression(-1.0, bhat=1 + 1e-6).kappa_P
    k8 = steady_compression(-1.0, bhat=1 + 1e-8).kappa_P
    expected = 0.01 * (np.log(5e7) + 2.01) / (np.log(5e5) + 2.01)
    assert k8 / k6 == pytest.approx(expected, rel=0.03)


def test_convergence_with_hi_large_pe():
    rows = []
    for ppd in (10, 20, 40, 80):
        r = steady_compression(-1e3, bhat=B1, points_per_decade=ppd)
        rows.append((r.grid_points, r.f_contact, r.kappa_total, r.wall_time_s))
    print("\n  points  f(2)            kappa_total     wall [s]")
    for n, f, k, w in rows:
        print(f"  {n:6d}  {f:.10f}  {k:.10f}  {w:.4f}")
    assert abs(rows[-1][2] - rows[-2][2]) < 1e-6 * rows[-1][2]
    assert abs(rows[1][2] - rows[-1][2]) < 1e-4 * rows[-1][2]   # 1e-4 already at 20/decade


@pytest.mark.parametrize("bhat", [B1, 1e5])
@pytest.mark.parametrize("pe", [-1e-5, -1e4])
def test_corners_finite_and_positive(bhat, pe):
    r = steady_compression(pe, bhat=bhat)
    vals = np.array([r.f_contact, r.kappa_B, r.kappa_P, r.kappa_E])
    assert np.all(np.isfinite(vals)) and np.all(np.isfinite(r.f))
    assert r.kappa_P > 0 and r.kappa_E > 0 and r.kappa_B > -1e-30


def test_far_boundary_independence_hi():
    a = steady_compression(-1e-3, bhat=1.01, r_max=1e4)
    b = steady_compression(-1e-3, bhat=1.01, r_max=1e8)
    assert a.kappa_total == pytest.approx(b.kappa_total, rel=1e-5)


def test_large_bhat_scalings():
    a, b = steady_compression(0.0, bhat=100.0), steady_compression(0.0, bhat=1000.0)
    slopes = [np.log10(b.kappa_B / a.kappa_B), np.log10(b.kappa_P / a.kappa_P),
              np.log10(b.kappa_E / a.kappa_E)]
    assert np.allclose(slopes, [-7, -1, -9], atol=0.01)


def test_oscillatory_hi_limits():
    from micro.dilute.oscillatory import bulk_modulus_high_frequency, oscillatory_response

    r0 = oscillatory_response(0.0, bhat=B1)
    assert r0.kappa_zero == pytest.approx(steady_compression(0.0, bhat=B1).kappa_B
                                          + steady_compression(0.0, bhat=B1).kappa_P, rel=1e-6)
    hi = oscillatory_response(1e6, bhat=B1)
    kinf = bulk_modulus_high_frequency(B1)
    assert hi.modulus == pytest.approx(kinf, rel=3e-3)   # O(ln(alpha)/alpha) inner-layer term
    assert hi.kappa_real == pytest.approx(r0.kappa_E, rel=1e-4)   # kappa' -> kappa_E
    for a in (1e-4, 1e4):
        r = oscillatory_response(a, bhat=1e5)
        assert np.isfinite(r.kappa_real) and np.isfinite(r.kappa_imag)


def test_transient_hi_reaches_steady_state():
    from micro.dilute.transient import transient_compression

    tr = transient_compression(-5.0, [6.0], bhat=1.01)
    st = steady_compression(-5.0, bhat=1.01)
    assert tr.f_contact[0] == pytest.approx(st.f_contact, rel=1e-5)


def test_shipped_table_matches_solver():
    from closures import ClosureTable

    path = Path(__file__).resolve().parents[2] / "closures" / "data" / "dilute_kappa.h5"
    t = ClosureTable.read(path)
    b, pe = t.axes["bhat"][10], t.axes["pe"][20]
    r = steady_compression(pe, bhat=b)
    assert float(t.evaluate("kappa_total", bhat=b, pe=pe)) == pytest.approx(r.kappa_total,
                                                                             rel=1e-9)
    r = steady_compression(-0.3, bhat=1.05)
    assert float(t.evaluate("kappa_total", bhat=1.05, pe=-0.3)) == pytest.approx(
        r.kappa_total, rel=2e-3)


@pytest.mark.slow
def test_thesis_constants_full():
    from micro.dilute.thesis import thesis_constants

    d = thesis_constants()
    assert d["kappa_P_peak_bhat"]["pe0"] == pytest.approx(1.244, abs=2e-3)
    assert d["kappa_P_peak_bhat"]["pe_inf"] == pytest.approx(1.2, abs=1e-2)
    assert d["K_inf"]["thesis_kernel"] == pytest.approx(0.56, rel=0.05)
    assert d["thickening_minimum_thesis_kernel"]["abs_pe"] == pytest.approx(0.61, rel=0.1)
    assert d["kappa_imag_reduced_peak_alpha"]["full_hi"] == pytest.approx(0.25, rel=0.05)


def test_high_frequency_asymptotics_with_hi():
    from micro.dilute.oscillatory import (
        f_contact_high_frequency_full_hi,
        f_contact_high_frequency_mild_hi,
        oscillatory_response,
    )

    # eq. 3.43 (1/alpha << delta << 1) with the accurate c0 = 5.0309 of micro.hydro: the
    # relative error shrinks as delta -> 0 (O(delta ln delta) lubrication corrections)
    e3 = abs(oscillatory_response(1e6, bhat=1 + 1e-3).f_contact
             / f_contact_high_frequency_mild_hi(1e6, 1 + 1e-3, c0=5.0309) - 1)
    e4 = abs(oscillatory_response(1e8, bhat=1 + 1e-4).f_contact
             / f_contact_high_frequency_mild_hi(1e8, 1 + 1e-4, c0=5.0309) - 1)
    assert e4 < e3 < 0.02
    # eqs 3.50-3.51 (delta << 1/alpha << 1): Re(alpha f(2)) -> -3 pi/2 and
    # Im(alpha f(2)) grows by 3 ln 10 per decade (the O(1) constant is not meaningful: the
    # thesis treats W as constant in the layer)
    f4 = oscillatory_response(1e4, bhat=1 + 1e-9).f_contact * 1e4
    f5 = oscillatory_response(1e5, bhat=1 + 1e-9).f_contact * 1e5
    assert abs(f5.real / (-1.5 * np.pi) - 1) < abs(f4.real / (-1.5 * np.pi) - 1) < 0.03
    assert (f5.imag - f4.imag) == pytest.approx(3 * np.log(10), rel=0.05)
    assert f_contact_high_frequency_full_hi(1e4).real * 1e4 == pytest.approx(-1.5 * np.pi)


@pytest.mark.slow
@pytest.mark.parametrize("bhat", [B1, 1e5])
@pytest.mark.parametrize("pe", [-1e4, -1e-5, 1e2])
def test_transient_corners(bhat, pe):
    from micro.dilute.transient import transient_compression

    t = [1e-4, 1e-3] if abs(pe) >= 1 else [0.1, 10.0]
    r = transient_compression(pe, t, bhat=bhat, method="laplace" if pe == -1e4 else "Radau")
    assert np.all(np.isfinite(r.f_contact))
    assert np.all(r.g_contact >= -1e-9)
