"""Pair-level isotropic stress: Brownian, interparticle-force and rate-of-strain parts.

Derivation (replaces eqs 2.34–2.36/2.38 as printed).  For a pair with separation r = x₂ − x₁
(s = r/a, ρ = r/b) let t_α = tr(R_SU·R_FU⁻¹)_{·α}, the trace of the stresslets of *both*
spheres per unit force on sphere α.  Equal and opposite forces F₂ = −F₁ = f d give, with
micro.hydro's B(s) = (2/3) G (X11P − X12P) = (s/2)(1 − W),

    Σ_β tr S_β = a f·2B(s)            (hydrodynamic part; both spheres)
    − Σ_α x_α·F_α = −r f               (direct virial)
    ⇒ tr S^P_pair = −f (r − 2aB) = −f r W(s)     (reciprocal theorem: r W is the expansion
                                                  relative velocity, eq. 2.35's r + v′)

and, by the exchange symmetry, t₂ = −t₁ = −aB(s) d.  The Brownian stresslet of eq. 2.6 with
the divergence over the whole configuration (∇₁ = −∇_r, ∇₂ = ∇_r) is therefore

    tr S^B_pair = −kT (∇₁·t₁ + ∇₂·t₂) = 2kT a ∇_r·(B d) = 2kT (1/s²) d(s²B)/ds
                = −kT b̂³ (1/ρ²) d(ρ² v′)/dρ · (1/b̂)…   i.e. ∝ (1/ρ²)(ρ²v′)′ = W_thesis (eq. 3.35),

a true divergence (the "2/r" form of eq. 2.38, not the "1/r" of eq. 2.34).  It contains the
*cross* terms (trace on sphere β from the force on sphere α ≠ β): B = (2/3)(XPxa_self −
XPxa_cross), whereas eqs 2.34/2.38 keep only XPxa_self = X11P x11a + X12P x12a.

Averaging with n²/2 ∫ g d³r (per unit volume) and Π = nkT − (1/3) n⟨S^B + S^P⟩ gives, per φ_b,

    Π/nkT − 1 = φ_b [4 W(2b̂) g(2) + ½ I_B[g]],    I_B[v] = ∫₂^∞ v d(ρ²v′),

and for the bulk viscosity (g − 1 = Pe f) κᴮ = −(3/(8b̂)) I_B[f], κᴾ = −(3/b̂) W(2b̂) f(2).

Renormalisation.  For g = 1 the Brownian integrand is a divergence whose flux at infinity,
lim ρ²v′ = −2/b̂³, is the far-field Stokeslet-pressure monopole (B → s⁻²): it is conditionally
convergent and is absorbed by the mean fluid pressure (the ⟨p⟩_f term of eq. 2.12; Brady 1993).
Dropping it (``renormalise=True``) — equivalently, writing the Brownian stress as the stresslet of
the Brownian force −kT∇ln P, whose integrand vanishes where ∇g = 0 — gives Π/nkT = 1 + 4φ_b
for every b̂ (the contact term 4W g(2) and the Brownian term 4(1 − W) add up to 4 identically).
Keeping it gives 1 + 4φ_b − φ_a, φ_a = φ_b/b̂³.  The perturbation f ~ 1/ρ makes I_B[f]
absolutely convergent, so κᴮ is unaffected by the renormalisation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from micro.dilute._operator import Grid, HydroOnGrid, hydro_on_grid, make_grid
from micro.dilute._pairhydro import pair_hydro

__all__ = ["brownian_integral", "brownian_integral_quadrature", "OsmoticPressureResult",
           "osmotic_pressure_equilibrium", "brownian_kernel_variants"]


def brownian_integral(values: np.ndarray, grid: Grid, h: HydroOnGrid) -> float:
    """I_B[v] = ∫₂^R v d(ρ²v′) in flux form (finite volumes: Σ vᵢ Δ(ρ²v′)ᵢ)."""
    S = grid.rho_f**2 * h.vp_f
    return float(np.sum(values * np.diff(S)))


def brownian_integral_quadrature(values: np.ndarray, grid: Grid, h: HydroOnGrid) -> float:
    """I_B[v] = ∫₂^R v w ρ² dρ with the divergence density w = W_thesis from micro.hydro.

    Independent of :func:`brownian_integral` (quadrature of the pointwise divergence instead of
    face fluxes); the two agree to discretisation error.
    """
    return float(np.sum(values * h.wdiv_n * grid.vol))


@dataclass
class OsmoticPressureResult:
    """O(φ_b) osmotic-pressure coefficient C in Π/nkT = 1 + C φ_b (+ O(φ²))."""

    bhat: float | None
    hydrodynamics: str
    contact_term: float        # 4 W(2b̂) g(2)
    brownian_term: float       # ½ I_B[g]
    coefficient: float
    coefficient_quadrature: float
    renormalised: bool
    far_flux: float            # lim ρ²v′ (removed when renormalised)

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def osmotic_pressure_equilibrium(bhat: float | None = None, hydrodynamics: str = "full",
                                 renormalise: bool = True, n_points: int = 3000,
                                 r_max: float = 1e6) -> OsmoticPressureResult:
    """Apply the pair stress routine to the equilibrium g = 1 (ρ > 2): Π/nkT = 1 + C φ_b.

    With ``renormalise=True`` C = 4 for any b̂ (Brady 1993); see the module docstring.
    """
    hyd = pair_hydro(hydrodynamics, bhat)
    eps = 0.05 * (1.0 if hyd.mode == "none" else max((hyd.bhat - 1) / hyd.bhat, 1e-12))
    eps = min(eps, 0.05)
    grid = make_grid(n_points, r_max, eps)
    h = hydro_on_grid(grid, hyd)
    g = np.ones(grid.n)
    contact = 4.0 * h.W_f[0] * 1.0
    ib = brownian_integral(g, grid, h)
    iq = brownian_integral_quadrature(g, grid, h)
    far = 0.0 if hyd.mode == "none" else -2.0 / hyd.bhat**3
    far_R = grid.rho_f[-1] ** 2 * h.vp_f[-1]
    if renormalise:
        # remove the monopole flux: the finite-R flux far_R → far as R → ∞ (exact, B = s⁻²)
        ib -= far_R
        iq -= far_R
    else:
        ib += far - far_R
        iq += far - far_R
    return OsmoticPressureResult(bhat=None if hyd.mode == "none" else hyd.bhat,
                                 hydrodynamics=hyd.mode, contact_term=contact,
                                 brownian_term=0.5 * ib, coefficient=contact + 0.5 * ib,
                                 coefficient_quadrature=contact + 0.5 * iq,
                                 renormalised=renormalise, far_flux=far)


def brownian_kernel_variants(pe: float, bhat: float, **kwargs) -> dict:
    """κᴮ(Pe, b̂) with three Brownian kernels on the same steady f (per φ_b², units of η).

    * ``full``: −kT∇·(R_SU·R_FU⁻¹) over both particles (this package; B = (2/3)(self − cross));
    * ``thesis_2_38``: eq. 2.38 as printed, (1/(2b̂²)) ∫ [d/dρ + 2/ρ](XPxa_self) f ρ² dρ
      (self term only; the thesis's X22P x22a + X21P x21a = −XPxa_self);
    * ``thesis_2_34``: the same with eq. 2.34's 1/ρ in place of 2/ρ.

    Also returns the osmotic-pressure coefficient each kernel would give (only ``full`` gives 4).
    """
    from micro.dilute.steady import steady_compression

    res = steady_compression(pe, bhat=bhat, hydrodynamics="full", richardson=False, **kwargs)
    hyd = pair_hydro("full", bhat)
    eps = res.eps
    grid = make_grid(res.grid_points, res.r_max, eps)
    h = hydro_on_grid(grid, hyd)
    f = res.f
    b = hyd.bhat
    full = -(3.0 / (8.0 * b)) * brownian_integral(f, grid, h)
    M = grid.rho_f**2 * h.xself_f
    k238 = (1.0 / (2.0 * b * b)) * float(np.sum(f * np.diff(M)))
    N = grid.rho_f * h.xself_f
    k234 = (1.0 / (2.0 * b * b)) * float(np.sum(f * grid.rho * np.diff(N)))
    # osmotic coefficient with the self kernel: eq. 2.38's κᴮ corresponds to B → (2/3)XPxa_self,
    # and the renormalised Brownian osmotic term is 4 B(2b̂)/b̂ (= 4(1 − W) for the full kernel)
    self_brownian = 4.0 * (2.0 / 3.0) * h.xself_f[0] / b
    return {"pe": pe, "bhat": b, "kappa_B_full": full, "kappa_B_thesis_2_38": k238,
            "kappa_B_thesis_2_34": k234, "difference_cross_term": full - k238,
            "osmotic_coefficient_full": 4.0,
            "osmotic_coefficient_self_kernel": 4.0 * h.W_f[0] + self_brownian}
