"""Long validations against the thesis tables (``pytest -m slow``; minutes to an hour).

Run lengths are stated in each test; tolerances are combined standard errors (ours from
blocks/realisations, the thesis's from its tables) times a stated factor.
"""

import math

import numpy as np
import pytest
from bd_helpers import thesis_table

from micro.analysis import pressure_curve_nohi
from micro.bd import (
    carnahan_starling_pressure,
    compression_run,
    dense_state,
    equilibrium_run,
    pe_from_table_row,
)

pytestmark = pytest.mark.slow
def _row(name, **kw):
    return next(r for r in thesis_table(name) if all(abs(r[k] - v) < 1e-9 for k, v in kw.items()))


@pytest.mark.parametrize("phi", [0.1, 0.3, 0.45])
def test_pressure_vs_table_5_1(phi):
    """Π₀ at Δτ = 2e-4, N = 500, τ = 20 (1e5 steps): within 3 combined standard errors."""
    row = _row("table5_1_bd_osmotic_pressure.csv", phi=phi)
    r = equilibrium_run(phi, 500, 2e-4, 100_000, seed=11, blocks=10, progress=False)
    err = math.hypot(r.pressure_err, row["err"])
    assert abs(r.pressure - row["Pi0_over_nkT"]) < 3 * err


def test_pressure_dt_extrapolation_to_carnahan_starling():
    """Π₀(Δτ) at φ = 0.3 for Δτ = 2e-4 … 2e-3 (N = 500, τ = 8 each), fit Π₀(0) + a√Δτ:
    the Δτ → 0 limit agrees with Carnahan–Starling within 3σ ⊕ 0.5 %, and the bias at the
    thesis step is negative (BD below CS, thesis §5.3.1)."""
    phi = 0.3
    st, _ = dense_state(500, phi, np.random.default_rng(1), equilibrate_tau=3.0, progress=False)
    dts = np.array([2e-4, 5e-4, 1e-3, 2e-3])
    p, e = [], []
    for dt in dts:
        r = equilibrium_run(phi, 500, dt, int(8 / dt), seed=2, initial_state=st, blocks=10,
                            progress=False)
        p.append(r.pressure)
        e.append(r.pressure_err)
    A = np.column_stack([np.ones_like(dts), np.sqrt(dts)]) / np.array(e)[:, None]
    coef, *_ = np.linalg.lstsq(A, np.array(p) / np.array(e), rcond=None)
    cov = np.linalg.inv(A.T @ A)
    cs = float(carnahan_starling_pressure(phi))
    assert abs(coef[0] - cs) < 3 * math.sqrt(cov[0, 0]) + 0.005 * cs
    assert coef[1] < 0


def test_scaled_pressure_autocorrelation_collapses_on_eq_5_14():
    """φ = 0.05, N = 1000, τ = 20: C̄ᴾ(τ) at 0.002 ≤ τ ≤ 0.02 equals eq. 5.14 within
    4 standard errors ⊕ 5 %."""
    r = equilibrium_run(0.05, 1000, 2e-4, 100_000, seed=3, blocks=10, max_lag_tau=0.05,
                        progress=False)
    sel = (r.lag_tau >= 0.002) & (r.lag_tau <= 0.02)
    th = pressure_curve_nohi(r.lag_tau[sel])
    assert np.all(np.abs(r.cbar_pressure[sel] - th) < 4 * r.cbar_pressure_err[sel] + 0.05 * th)


@pytest.mark.parametrize("phi", [0.2])
def test_green_kubo_vs_tables_5_6_and_5_12(phi):
    """κᴮ and ηᴮ at φ = 0.2: N = 1000, Δτ = 2e-4, τ = 60 (3e5 steps, ≈ 3 CPU-minutes;
    the thesis used τ = 4000).  Tails: dilute time scale (s = 1), automatic window for the
    pressure, (0.25, 1.0) for the shear (the automatic window ends at τ ≈ 0.3 in runs this
    short, where the BD shear correlation still lies above the dilute curve, and the slower
    dilute tail then overestimates ηᴮ by ≈ 40 %).  Tolerance 3 combined standard errors
    ⊕ 10 % (tail-fit systematics of such a short run)."""
    k = _row("table5_6_bd_greenkubo_bulk_viscosity.csv", phi=phi)
    s = _row("table5_12_bd_greenkubo_shear_viscosity.csv", phi=phi)
    r = equilibrium_run(phi, 1000, 2e-4, 300_000, seed=5, blocks=12, progress=False,
                        gk_window_shear=(0.25, 1.0))
    assert abs(r.kappa_B - k["kappaB_over_eta"]) < (3 * math.hypot(r.kappa_B_err, k["err"])
                                                    + 0.1 * k["kappaB_over_eta"])
    assert abs(r.eta_B - s["etaB_over_eta"]) < (3 * math.hypot(r.eta_B_err, s["err"])
                                                + 0.1 * s["etaB_over_eta"])


@pytest.mark.parametrize("row,phis", [(1000, [0.1, 0.3]), (10, [0.1, 0.3])])
def test_compression_vs_tables_6_1_and_6_3(row, phis):
    """Π and κᴾ at −6Pe = 1000 and 10 (Pe = −166.7, −1.667): N = 1000, 8 realisations.

    Tolerance: 3 × (our standard error ⊕ Table 6.2 error/√200) ⊕ 3 % (our Π₀ is
    Carnahan–Starling, the thesis's its Table 5.1; this matters at low |Pe| only)."""
    res = compression_run(pe_from_table_row(row), 1000, 8, phis, seed=9, progress=False)
    for t in res.targets:
        pi = _row("table6_1_bd_compression_Pi.csv", minus6Pe=row, phi=t.phi)["Pi_over_nkT"]
        er = _row("table6_2_bd_compression_Pi_err.csv", minus6Pe=row,
                  phi=t.phi)["Pi_over_nkT_err"]
        kp = _row("table6_3_bd_compression_kappaP.csv", minus6Pe=row,
                  phi=t.phi)["kappaP_over_eta"]
        tol = 3 * math.hypot(t.pressure_err, er / math.sqrt(200)) + 0.03 * pi
        assert abs(t.pressure - pi) < tol
        assert abs(t.kappa_P - kp) < tol * 0.75 * t.phi / abs(res.pe) + 0.03 * kp
