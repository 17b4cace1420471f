"""Steady compression of the dilute pair microstructure and its O(φ_b²) bulk viscosity (ch. 2).

Problem (eq. 2.27 with its boundary conditions), ρ = r/b ≥ 2, g = 1 + Pe f:

    (1/ρ²)(ρ² G f′)′ − Pe (1/ρ²)(ρ³ W f)′ + 3 Pe f = (1/ρ²)(ρ² v′)′,   v′ = ρ(W − 1),
    G f′ = 2W (1 + Pe f) at ρ = 2,   f → 0 as ρ → ∞,

solved on the stretched finite-volume grid of :mod:`micro.dilute._operator` (tridiagonal,
banded LU), with one Richardson step between nested grids (error estimate = |fine − coarse|/3).

Stress (derived, see :mod:`micro.dilute.stress`), per φ_b² in units of η:

    κᴾ = −(3/b̂) W(2b̂) f(2)
    κᴮ = −(3/(8b̂)) ∫₂^∞ f d(ρ² v′)                 (= (3/(4b̂²)) ∫ f (1/ρ²)(ρ²q)′ ρ² dρ, q = ρ²…)
    κᴱ = −(3/(4π b̂³)) ∫₂^∞ Π(b̂ρ) (1 + Pe f) ρ² dρ

(b̂ → 1 in the prefactors without HI, where only κᴾ = −3f(2) survives).  The Brownian kernel is
the full-configuration divergence −kT ∇·(R_SU·R_FU⁻¹) of eq. 2.6 (both particles' coordinates),
which for the pair is kT (1/s²) d/ds[s³(1 − W)] — it contains G(P11 − P12), i.e. the cross terms
that eqs 2.34/2.38 omit, and has the 2/r (divergence) form.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from micro.dilute._operator import (
    Grid,
    assemble,
    check_grid_knobs,
    far_gamma_steady,
    hydro_on_grid,
    make_grid,
    refine,
    solve_tridiagonal,
)
from micro.dilute._pairhydro import PairHydro, pair_hydro

__all__ = [
    "SteadyCompressionResult",
    "steady_compression",
    "linear_response",
    "LinearResponseResult",
    "default_eps",
    "kappa_curve",
]

PE_MIN = -1e5


@dataclass
class SteadyCompressionResult:
    """Steady compression solution.

    Attributes
    ----------
    pe, bhat : float
        Pe_b (≤ 0) and b̂ (None without HI).
    hydrodynamics : str
    f_contact : float
        f(2) with g = 1 + Pe_b f.
    kappa_B, kappa_P, kappa_E, kappa_total : float
        O(φ_b²) coefficients per φ_b² in units of η (eq. 2.38, re-derived).
    error_estimate : dict
        |fine − coarse|/3 for each scalar: the error estimate of the *fine-grid* value, hence a
        conservative bound for the reported extrapolated value (measured: the extrapolated
        error is 10²–10⁴ times smaller, see benchmarks/dilute_steady.results.txt).
    grid_points : int
        Nodes of the finest grid.
    wall_time_s : float
    r, f : ndarray
        Grid ρ = r/b and f on the finest grid (not extrapolated).
    """

    pe: float
    bhat: float | None
    hydrodynamics: str
    f_contact: float
    kappa_B: float
    kappa_P: float
    kappa_E: float
    kappa_total: float
    grid_points: int
    wall_time_s: float
    r_max: float
    eps: float
    error_estimate: dict = field(default_factory=dict)
    r: np.ndarray = field(default=None, repr=False)
    f: np.ndarray = field(default=None, repr=False)

    def to_dict(self, arrays: bool = False) -> dict:
        d = {k: getattr(self, k) for k in (
            "pe", "bhat", "hydrodynamics", "f_contact", "kappa_B", "kappa_P", "kappa_E",
            "kappa_total", "grid_points", "wall_time_s", "r_max", "eps", "error_estimate")}
        if arrays:
            d["r"] = np.asarray(self.r).tolist()
            d["f"] = np.asarray(self.f).tolist()
        return d


def default_eps(pe: float, hyd: PairHydro, alpha: float = 0.0) -> float:
    """Stretching parameter ε of u = ln(ρ − 2 + ε): a fraction of the smallest physical length.

    Lengths: the compression boundary layer 1/(2|Pe|) (eq. 2.39's ε = −1/Pe), the oscillatory
    layer 1/√α (eq. 3.52), and with HI the lubrication length (b̂ − 1)/b̂ (ξ at contact / 2b̂).
    """
    scales = [1.0]
    if pe != 0.0:
        scales.append(1.0 / (2.0 * abs(pe)))
    if alpha > 0.0:
        scales.append(1.0 / np.sqrt(alpha))
    if hyd.mode == "full":
        scales.append(max((hyd.bhat - 1.0) / hyd.bhat, 1e-12))
    return 0.05 * min(scales)


def _default_points(eps: float, r_max: float, per_decade: float) -> int:
    decades = np.log10((r_max - 2.0 + eps) / eps)
    return int(max(64, np.ceil(per_decade * decades)))


def _check_pe(pe: float) -> float:
    pe = float(pe)
    if not (np.isfinite(pe) and PE_MIN <= pe <= 0.0):
        raise ValueError(f"pe must satisfy {PE_MIN:g} <= pe <= 0 (steady state exists only "
                         f"in compression) (got {pe!r})")
    return pe


def _solve_on(grid: Grid, hyd: PairHydro, pe: float, flux: str = "central"):
    h = hydro_on_grid(grid, hyd)
    lower, diag, upper, rhs = assemble(grid, h, pe, far_gamma_steady(pe, grid.rho_f[-1]),
                                       flux=flux)
    diag = diag + 3.0 * pe * grid.vol
    f = solve_tridiagonal(lower, diag, upper, rhs)
    return f, h


def _coefficients(grid: Grid, h, hyd: PairHydro, pe: float, f: np.ndarray) -> dict:
    b = hyd.prefactor_bhat
    kp = -(3.0 / b) * h.W_f[0] * f[0]
    if hyd.mode == "none":
        kb = 0.0
        ke = 0.0
    else:
        S = grid.rho_f**2 * h.vp_f          # ρ² v′ on faces (contact = 8(W_c − 1))
        kb = -(3.0 / (8.0 * b)) * float(np.sum(f * np.diff(S)))
        ke = -(3.0 / (4.0 * np.pi * b**3)) * float(np.sum(h.Pi_n * (1.0 + pe * f) * grid.vol))
    return {"f_contact": float(f[0]), "kappa_B": float(kb), "kappa_P": float(kp),
            "kappa_E": float(ke)}


def steady_compression(pe: float, bhat: float | None = None, hydrodynamics: str = "full",
                       n_points: int | None = None, r_max: float = 1e6,
                       eps: float | None = None, points_per_decade: float = 40.0,
                       richardson: bool = True, keep_profile: bool = True,
                       flux: str = "central") -> SteadyCompressionResult:
    """Solve the steady compression problem (eq. 2.27) and return f(2), κᴮ, κᴾ, κᴱ.

    Parameters
    ----------
    pe : float
        Pe_b = (1/3)⟨e⟩b²/(2D) in [−1e5, 0] (0 = linear response).
    bhat : float, optional
        b/a (required for ``hydrodynamics="full"``; 1 + 1e-9 .. 1e7).
    hydrodynamics : {"full", "none"}
        ``"none"``: hard spheres of radius b without HI, D = kT/6πηb.
    n_points : int, optional
        Nodes of the coarse grid (default from ``points_per_decade`` decades of ρ − 2 + ε).
    r_max : float
        Far boundary R (ρ units); the far flux is the exact no-HI far-field one.
    eps : float, optional
        Stretching ε of u = ln(ρ − 2 + ε) (default :func:`default_eps`).
    richardson : bool
        Solve also on the nested grid with half the spacing and extrapolate (4th order).
    flux : {"central", "sg"}
        Face fluxes: second-order central (default) or exponentially fitted
        Scharfetter–Gummel.  SG is monotone but only first order where the cell Péclet number
        is large and f is not negligible — the 1/ρ outer region of the HI problem at large
        |Pe| (measured: error halves per doubling); central converges at second order there and
        shows no oscillation because the boundary layers are resolved.

    Returns
    -------
    SteadyCompressionResult
    """
    t0 = time.perf_counter()
    pe = _check_pe(pe)
    hyd = pair_hydro(hydrodynamics, bhat)
    check_grid_knobs(8 if n_points is None else n_points, r_max)
    if not points_per_decade > 0:
        raise ValueError(f"points_per_decade={points_per_decade!r} must be > 0")
    eps = default_eps(pe, hyd) if eps is None else float(eps)
    n = _default_points(eps, r_max, points_per_decade) if n_points is None else int(n_points)
    g1 = make_grid(n, r_max, eps)
    f1, h1 = _solve_on(g1, hyd, pe, flux)
    c1 = _coefficients(g1, h1, hyd, pe, f1)
    grid, f = g1, f1
    err = {}
    if richardson:
        g2 = make_grid(refine(n), r_max, eps)
        f2, h2 = _solve_on(g2, hyd, pe, flux)
        c2 = _coefficients(g2, h2, hyd, pe, f2)
        c = {k: (4.0 * c2[k] - c1[k]) / 3.0 for k in c1}
        err = {k: abs(c2[k] - c1[k]) / 3.0 for k in c1}
        grid, f = g2, f2
    else:
        c = c1
    total = c["kappa_B"] + c["kappa_P"] + c["kappa_E"]
    err["kappa_total"] = float(sum(err.get(k, 0.0) for k in ("kappa_B", "kappa_P", "kappa_E")))
    return SteadyCompressionResult(
        pe=pe, bhat=None if hyd.mode == "none" else hyd.bhat, hydrodynamics=hyd.mode,
        f_contact=c["f_contact"], kappa_B=c["kappa_B"], kappa_P=c["kappa_P"],
        kappa_E=c["kappa_E"], kappa_total=total, grid_points=grid.n,
        wall_time_s=time.perf_counter() - t0, r_max=float(r_max), eps=float(eps),
        error_estimate=err, r=grid.rho if keep_profile else None,
        f=f if keep_profile else None)


def kappa_curve(pe_values, bhat: float | None = None, hydrodynamics: str = "full",
                **kwargs) -> list[SteadyCompressionResult]:
    """Steady solutions for a sequence of Pe (progress bar on a terminal)."""
    from tqdm import tqdm

    return [steady_compression(p, bhat=bhat, hydrodynamics=hydrodynamics, keep_profile=False,
                               **kwargs)
            for p in tqdm(list(pe_values), disable=None, desc="kappa(Pe)", leave=False)]


# ---------------------------------------------------------------------------------------------
# linear response (eq. 2.28)
# ---------------------------------------------------------------------------------------------
@dataclass
class LinearResponseResult:
    """Linear-response (|Pe| → 0) microstructure and coefficients (eq. 2.28)."""

    bhat: float | None
    hydrodynamics: str
    f_contact: float
    kappa_B: float
    kappa_P: float
    kappa_E: float
    kappa_total: float
    r: np.ndarray = field(repr=False, default=None)
    f: np.ndarray = field(repr=False, default=None)

    def to_dict(self) -> dict:
        return {k: getattr(self, k) for k in ("bhat", "hydrodynamics", "f_contact", "kappa_B",
                                               "kappa_P", "kappa_E", "kappa_total")}


def linear_response(bhat: float | None = None, hydrodynamics: str = "full",
                    n_points: int = 4000, r_max: float = 1e8,
                    eps: float | None = None) -> LinearResponseResult:
    """Quadrature solution f(r) = −∫_r^∞ (8/ρ² + v′)/G dρ (eq. 2.28) and its coefficients.

    Independent of the finite-volume solver: cumulative trapezoid/Simpson in u = ln(ρ − 2 + ε)
    with the analytic tail of the integrand beyond ``r_max`` (8/ρ² + v′ → (8 − 2/b̂³)/ρ²,
    G → 1 − 3/(2b̂ρ)).  κᴱ uses g = 1 (Pe → 0).
    """
    from scipy.integrate import cumulative_simpson

    check_grid_knobs(n_points, r_max)
    if n_points < 64:
        raise ValueError(f"n_points={n_points} is outside the allowed range [64, inf) for the "
                         "quadrature")
    hyd = pair_hydro(hydrodynamics, bhat)
    eps = default_eps(0.0, hyd) if eps is None else float(eps)
    u = np.linspace(np.log(eps), np.log(r_max - 2.0 + eps), n_points)
    x = np.exp(u) - eps
    x[0] = 0.0
    rho = 2.0 + x
    d = hyd.evaluate_all(rho)
    G, W, Pi = d["G"], d["W"], d["Pi"]
    vp = rho * d["Wm1"]
    integrand = (8.0 / rho**2 + vp) / G * (x + eps)      # d/du
    # tail: ∫_R^∞ (c/ρ²)(1 + 3/(2b̂ρ)) dρ with c = R²(8/R² + v′(R))
    R = rho[-1]
    c = R**2 * (8.0 / R**2 + vp[-1])
    bb = hyd.prefactor_bhat if hyd.mode == "full" else np.inf
    tail = c * (1.0 / R + 3.0 / (4.0 * bb * R**2))
    cum = cumulative_simpson(integrand, x=u, initial=0.0)
    f = -(cum[-1] - cum + tail)
    b = hyd.prefactor_bhat
    kp = -(3.0 / b) * W[0] * f[0]
    if hyd.mode == "none":
        kb = ke = 0.0
    else:
        S = rho**2 * vp
        dS = np.gradient(S, u)
        kb = -(3.0 / (8.0 * b)) * float(_simpson(f * dS, u))
        ke = -(3.0 / (4.0 * np.pi * b**3)) * float(_simpson(Pi * rho**2 * (x + eps), u))
    return LinearResponseResult(bhat=None if hyd.mode == "none" else hyd.bhat,
                                hydrodynamics=hyd.mode, f_contact=float(f[0]), kappa_B=kb,
                                kappa_P=float(kp), kappa_E=ke, kappa_total=kb + kp + ke,
                                r=rho, f=f)


def _simpson(y, x):
    from scipy.integrate import simpson

    return simpson(y, x=x)
