"""Steady compression without hydrodynamic interactions vs the exact eq. 2.29 (thesis Fig. 2.9)."""

import mpmath as mp
import numpy as np
import pytest

from micro.dilute import (
    f_contact_nohi_steady,
    f_nohi_steady,
    f_nohi_steady_large_pe,
    linear_response,
    steady_compression,
)

PES = -np.logspace(-5, 4, 28)


def _exact_mp(r, pe):
    """eq. 2.29 in 60-digit arithmetic (printed erfc form), an independent oracle."""
    with mp.workdps(60):
        b = -mp.mpf(pe) / 2
        def itil(x):
            return 1 / x - mp.sqrt(mp.pi * b) * mp.erfc(mp.sqrt(b) * x) * mp.exp(b * x * x)
        j4 = 1 / mp.mpf(24) - 2 * b / 3 * itil(mp.mpf(2))
        return float(-itil(mp.mpf(r)) * mp.exp(-b * (mp.mpf(r) ** 2 - 4)) / (3 * j4))


@pytest.mark.parametrize("pe", [-1e-5, -0.3, -7.0, -250.0, -1e4])
def test_analytic_form_vs_mpmath(pe):
    # cancellation-free form vs 60-digit evaluation of the printed form: 1e-12 (double rounding)
    for r in (2.0, 2.0 + 0.5 / abs(pe) ** 0.5, 3.0):
        assert f_nohi_steady(r, pe) == pytest.approx(_exact_mp(r, pe), rel=1e-11, abs=1e-300)


def test_contact_limits():
    assert f_contact_nohi_steady(0.0) == -4.0
    assert f_contact_nohi_steady(-1e7) == pytest.approx(-4.0 / 3.0, rel=1e-6)


def test_f_contact_matches_eq_2_29_everywhere():
    # issue requirement: 1e-6 over the whole range; the Richardson-extrapolated solver reaches ~1e-8
    errs = []
    for pe in PES:
        res = steady_compression(pe, hydrodynamics="none")
        errs.append(abs(res.f_contact / f_contact_nohi_steady(pe) - 1.0))
    print("max relative error of f(2) over Pe in [-1e4, -1e-5]:", max(errs))
    assert max(errs) < 1e-6


def test_kappa_p_limits():
    # Fig. 2.9: 12 as Pe -> 0, 4 as Pe -> -inf (only kappa_P non-zero without HI)
    # the approach is non-analytic, 12(1 - sqrt(2 pi |Pe|) + ...): compare Pe = 0 with 12 and
    # Pe = -1e-12 with its exact value
    r0 = steady_compression(0.0, hydrodynamics="none")
    assert r0.kappa_P == pytest.approx(12.0, rel=1e-7)
    r0 = steady_compression(-1e-12, hydrodynamics="none")
    assert r0.kappa_P == pytest.approx(-3 * f_contact_nohi_steady(-1e-12), rel=1e-7)
    assert abs(r0.kappa_P / 12 - 1 + np.sqrt(2 * np.pi * 1e-12)) < 1e-8
    assert r0.kappa_B == 0.0 and r0.kappa_E == 0.0
    rinf = steady_compression(-1e4, hydrodynamics="none")
    # approach is 4(1 + 1/(2|Pe|)...); at -1e4 within 1e-4 of 4
    assert rinf.kappa_P == pytest.approx(4.0, rel=1e-4)
    assert rinf.kappa_total == rinf.kappa_P


def test_profile_matches_eq_2_29():
    for pe in (-1e-3, -1.0, -300.0):
        res = steady_compression(pe, hydrodynamics="none", richardson=False,
                                 points_per_decade=160)
        mask = res.r < 2.0 + 20.0 / max(1.0, abs(pe))
        exact = f_nohi_steady(res.r[mask], pe)
        err = np.max(np.abs(res.f[mask] - exact)) / abs(exact[0])
        assert err < 5e-5, (pe, err)


def test_large_pe_limit_eq_2_30():
    r = np.array([2.0, 2.001, 2.01])
    for pe in (-1e2, -1e3, -1e4):
        rel = np.abs(f_nohi_steady_large_pe(r, pe) / f_nohi_steady(r, pe) - 1.0)
        assert np.all(rel < 3.0 / abs(pe))


def test_linear_response_quadrature():
    lr = linear_response(hydrodynamics="none")
    assert lr.f_contact == pytest.approx(-4.0, rel=1e-8)
    assert lr.kappa_P == pytest.approx(12.0, rel=1e-8)
    assert np.allclose(lr.f[::200], -8.0 / lr.r[::200], rtol=1e-6)


def test_convergence_second_order_and_richardson():
    pe = -30.0
    exact = f_contact_nohi_steady(pe)
    rows = []
    for ppd in (10, 20, 40, 80):
        raw = steady_compression(pe, hydrodynamics="none", points_per_decade=ppd,
                                 richardson=False)
        ext = steady_compression(pe, hydrodynamics="none", points_per_decade=ppd)
        rows.append((raw.grid_points, abs(raw.f_contact - exact), abs(ext.f_contact - exact),
                     ext.error_estimate["f_contact"]))
    print("\n  points   raw error     Richardson error   estimate")
    for n, e1, e2, est in rows:
        print(f"  {n:6d}   {e1:.3e}    {e2:.3e}          {est:.3e}")
    orders = [np.log2(rows[i][1] / rows[i + 1][1]) for i in range(len(rows) - 1)]
    assert min(orders) > 1.8          # second order in Δu
    assert rows[-1][2] < 1e-4 * abs(exact)
    # the estimate bounds the raw error of the fine grid within a factor of a few
    assert rows[-1][3] > 0.1 * rows[-1][1]


def test_far_boundary_independence():
    a = steady_compression(-1e-3, hydrodynamics="none", r_max=1e3)
    b = steady_compression(-1e-3, hydrodynamics="none", r_max=1e8)
    assert a.f_contact == pytest.approx(b.f_contact, rel=1e-7)


def test_default_accuracy_and_speed_nohi():
    res = steady_compression(-2.0, hydrodynamics="none")
    assert res.error_estimate["f_contact"] < 1e-4 * abs(res.f_contact)
    assert np.all(np.isfinite(res.f))


@pytest.mark.parametrize("bad", [dict(pe=1.0), dict(pe=-1e9), dict(pe=np.nan),
                                 dict(pe=-1.0, hydrodynamics="partial"),
                                 dict(pe=-1.0, r_max=3.0), dict(pe=-1.0, bhat=0.5)])
def test_invalid_input(bad):
    kw = {"hydrodynamics": "none"} | bad
    if "bhat" in bad:
        kw["hydrodynamics"] = "full"
    with pytest.raises(ValueError):
        steady_compression(**kw)


@pytest.mark.parametrize("call, kwargs, needle", [
    ("oscillatory_response", {"alpha": 1.0, "r_max": 3.0}, "r_max=3.0"),
    ("oscillatory_response", {"alpha": 1.0, "r_max": float("inf")}, "r_max=inf"),
    ("linear_response", {"r_max": 1.0}, "r_max=1.0"),
    ("linear_response", {"n_points": 3}, "n_points=3"),
    ("steady_compression", {"pe": -1.0, "points_per_decade": -1}, "points_per_decade=-1"),
    ("steady_compression", {"pe": -1.0, "n_points": 4}, "n_points=4"),
])
def test_resolution_knobs_out_of_range_are_refused(call, kwargs, needle):
    import micro.dilute as dilute

    with pytest.raises(ValueError, match=needle):
        getattr(dilute, call)(hydrodynamics="none", **kwargs)
