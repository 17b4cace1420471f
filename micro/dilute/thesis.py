"""Recomputation of the thesis's dilute-theory constants (ch. 2–3) and what they depend on.

:func:`thesis_constants` recomputes every number the thesis quotes and returns, for each, the
thesis value, the value with the Brownian kernel derived here (full-configuration divergence,
:mod:`micro.dilute.stress`) and, where the kernel matters, the value with the literal
self-only kernel of eq. 2.38 — which is what reproduces the thesis (κᴮ = 5.35 vs 5.348,
K′(∞) = 0.58 vs 0.56, the thinning/thickening minimum near |Pe| ≈ 0.6).
"""

from __future__ import annotations

import numpy as np

from micro.dilute.oscillatory import bulk_modulus_high_frequency, oscillatory_response
from micro.dilute.steady import steady_compression
from micro.dilute.stress import brownian_kernel_variants, osmotic_pressure_equilibrium

__all__ = ["thesis_constants", "kappa_p_peak_bhat", "thesis_kernel_total",
           "bulk_modulus_high_frequency_self_kernel"]

BHAT_FULL = 1.0 + 1e-6


def thesis_kernel_total(pe: float, bhat: float = BHAT_FULL) -> float:
    """κᴮ + κᴾ + κᴱ with κᴮ from the literal eq. 2.38 (self-only) kernel."""
    r = steady_compression(pe, bhat=bhat)
    v = brownian_kernel_variants(pe, bhat)
    return r.kappa_total - r.kappa_B + v["kappa_B_thesis_2_38"]


def bulk_modulus_high_frequency_self_kernel(bhat: float = BHAT_FULL, n_points: int = 8000,
                                            r_max: float = 1e4) -> float:
    """K′(∞)a³/kT per φ_b² if κᴮ used eq. 2.38's self kernel: −(1/(6πb̂²))∫ w d(ρ²XPxa_self)."""
    from scipy.integrate import simpson

    from micro.dilute._pairhydro import pair_hydro

    hyd = pair_hydro("full", bhat)
    eps = 0.05 * (bhat - 1.0) / bhat
    u = np.linspace(np.log(eps), np.log(r_max - 2.0 + eps), n_points)
    x = np.exp(u) - eps
    x[0] = 0.0
    rho = 2.0 + x
    d = hyd.evaluate_all(rho)
    dM = np.gradient(rho**2 * d["XPxa_self"], u, edge_order=2)
    return float(-simpson(d["W_thesis"] * dM, x=u) / (6.0 * np.pi * bhat**3))


def kappa_p_peak_bhat(pe: float) -> float:
    """b̂ at which κᴾ(b̂) is largest (the thesis's 1.2–1.244 where the coefficients fall away)."""
    from scipy.optimize import minimize_scalar

    res = minimize_scalar(lambda lb: -steady_compression(pe, bhat=1.0 + np.exp(lb)).kappa_P,
                          bounds=(np.log(0.05), np.log(1.0)), method="bounded",
                          options={"xatol": 1e-4})
    return float(1.0 + np.exp(res.x))


def _min_of(fun, lo, hi):
    from scipy.optimize import minimize_scalar

    r = minimize_scalar(lambda lp: fun(-np.exp(lp)), bounds=(np.log(lo), np.log(hi)),
                        method="bounded", options={"xatol": 1e-4})
    return float(np.exp(r.x)), float(r.fun)


def _crossing(fun, lo, hi):
    from scipy.optimize import brentq

    return float(np.exp(brentq(lambda lp: fun(-np.exp(lp)), np.log(lo), np.log(hi),
                               xtol=1e-6)))


def thesis_constants(quick: bool = False) -> dict:
    """All quoted dilute-theory numbers: thesis value vs recomputed (see module docstring)."""
    b = BHAT_FULL
    out: dict = {}
    r0 = steady_compression(0.0, bhat=b)
    rinf = steady_compression(-1e4, bhat=b)
    v0 = brownian_kernel_variants(0.0, b)
    out["kappa_B_pe0"] = {"thesis": [5.348, 5.247], "full_kernel": r0.kappa_B,
                          "thesis_kernel_2_38": v0["kappa_B_thesis_2_38"],
                          "thesis_kernel_2_34": v0["kappa_B_thesis_2_34"],
                          "cross_term": v0["difference_cross_term"],
                          "simulations_phi_0.05_0.1": "ASDB-nf 9.16, 8.67; SD 9.6, 8.3"}
    out["kappa_E_pe0"] = {"thesis": 1.57, "value": r0.kappa_E}
    # b̂ → 1: values at b̂ − 1 = 1e-6, 1e-8, 1e-9 (κᴮ, κᴱ, f(2) converge like (b̂ − 1) ln(b̂ − 1))
    lim = {}
    for d in (1e-6, 1e-8, 1e-9):
        a, c = steady_compression(0.0, bhat=1 + d), steady_compression(-1e4, bhat=1 + d)
        lim[f"{d:g}"] = {"pe0": [a.f_contact, a.kappa_B, a.kappa_P, a.kappa_E],
                         "pe_-1e4": [c.f_contact, c.kappa_B, c.kappa_P, c.kappa_E,
                                     c.kappa_total]}
    out["bhat_to_1"] = {"columns": "f_contact, kappa_B, kappa_P, kappa_E[, total]",
                        "values": lim}
    out["f_contact_pe0"] = {"value": r0.f_contact}
    out["f_contact_pe_inf"] = {"thesis": -2.75, "value": rinf.f_contact, "pe": -1e4}
    out["kappa_total_pe_inf"] = {"thesis": 5.03, "value": rinf.kappa_total,
                                 "kappa_E": rinf.kappa_E, "pe": -1e4}
    out["nohi_kappa_P"] = {"thesis": [12.0, 4.0],
                           "value": [steady_compression(0.0, hydrodynamics="none").kappa_P,
                                     steady_compression(-1e4, hydrodynamics="none").kappa_P]}
    # thinning/thickening: minimum of the total with the thesis kernel; kappa_B = kappa_E crossing
    pmin, tmin = _min_of(thesis_kernel_total, 0.05, 10.0)
    out["thickening_minimum_thesis_kernel"] = {"thesis_abs_pe": 0.61, "abs_pe": pmin,
                                              "total": tmin}

    def diff_full(pe):
        r = steady_compression(pe, bhat=b)
        return r.kappa_B - r.kappa_E

    def diff_self(pe):
        r = steady_compression(pe, bhat=b)
        return brownian_kernel_variants(pe, b)["kappa_B_thesis_2_38"] - r.kappa_E

    out["kappa_B_equals_kappa_E"] = {"abs_pe_full_kernel": _crossing(diff_full, 0.05, 10.0),
                                     "abs_pe_thesis_kernel": _crossing(diff_self, 0.01, 10.0)}
    totals = [steady_compression(-p, bhat=b).kappa_total for p in np.logspace(-3, 4, 15)]
    out["total_monotone_full_kernel"] = bool(np.all(np.diff(totals) < 0))
    if not quick:
        out["kappa_P_peak_bhat"] = {"thesis": [1.244, 1.2],
                                    "pe0": kappa_p_peak_bhat(0.0),
                                    "pe_inf": kappa_p_peak_bhat(-1e4)}
    # large-bhat scalings (log-log slopes between bhat = 100 and 1000, Pe -> 0)
    ra, rb = steady_compression(0.0, bhat=100.0), steady_compression(0.0, bhat=1000.0)
    out["large_bhat_slopes"] = {"thesis": [-7, -1, -9],
                                "value": [float(np.log10(rb.kappa_B / ra.kappa_B)),
                                          float(np.log10(rb.kappa_P / ra.kappa_P)),
                                          float(np.log10(rb.kappa_E / ra.kappa_E))]}
    out["K_inf"] = {"thesis": 0.56, "full_kernel": bulk_modulus_high_frequency(b),
                    "thesis_kernel": bulk_modulus_high_frequency_self_kernel(b),
                    "numerical_alpha_1e6": oscillatory_response(1e6, bhat=b).modulus,
                    "simulation_ASDB_phi_0.05": 0.0026 / 0.05**2}
    from scipy.optimize import minimize_scalar

    pk = minimize_scalar(lambda a: -oscillatory_response(a, bhat=b).reduced_imag,
                         bounds=(0.05, 1.0), method="bounded", options={"xatol": 1e-4})
    out["kappa_imag_reduced_peak_alpha"] = {"thesis": 0.25, "full_hi": float(pk.x),
                                            "no_hi_exact": 0.25}
    out["osmotic_pressure_coefficient"] = {
        "expected": 4.0,
        "bhat_1+1e-6": osmotic_pressure_equilibrium(bhat=b).coefficient,
        "bhat_1e5": osmotic_pressure_equilibrium(bhat=1e5).coefficient,
        "none": osmotic_pressure_equilibrium(hydrodynamics="none").coefficient,
        "self_kernel_bhat_1+1e-6": v0["osmotic_coefficient_self_kernel"]}
    return out
