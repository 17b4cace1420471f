"""Temporal response of the dilute no-HI pair theory (thesis §3.4, eqs 3.27, 3.31–3.32, 5.14,
5.22–5.23).

Time scales (reconciled)
------------------------
Chapter 3 scales time by the relative diffusive time, τ = t·2D/b², with r scaled by b and
D the single-sphere diffusivity (D = kT/6πηb for hard spheres of radius b without hydrodynamic
interactions).  Chapter 5 states that eq. 5.14 is written "using the time-scale for simulations
τ = t(2D/b²)" and it is *the same function* as eq. 3.32: both are the scaled pressure
autocorrelation in τ = t·2D/b².  The two scalings agree because

* ch. 3 (eq. 3.31) normalises by N/φ_b and ch. 5 (eq. 5.22) by N/(φ g₀(2;φ)); in the dilute
  limit g₀ → 1 and φ → φ_b, so the functions coincide;
* both Green–Kubo forms (eqs 3.30 and 5.7) carry the prefactor 9/4 with dτ = (2D/b²)dt, so
  ∫₀^∞ C̄ᴾ dτ = (4/9)·κᴾ(0)/(ηφ_b²) = (4/9)·12 = 16/3 (checked in the tests).

Eq. 5.21 of the thesis writes the prefactor as 9/2; that is inconsistent with eqs 5.7 and 5.20
by a factor of 2 (it would correspond to the time unit b²/D, not b²/2D) and is not used here.

Derivation used here: κᴾ(s)/(ηφ_b²) = −3 f(2, s) = 12/(1 + 2√s) (eqs 3.13–3.14 with iα → s),
C̄ᴾ = (4/9) L⁻¹{κ/(ηφ_b²)} (eq. 3.31) and L⁻¹{1/(√s + a)} = 1/√(πτ) − a·erfcx(a√τ) give eq. 3.32,
C̄ᴾ(τ) = (4/3)[2/√(πτ) − erfcx(√τ/2)]   (erfcx(x) = e^{x²} erfc(x), stable for large τ).

For shear (eqs 3.18–3.20): η^P(s)/(ηφ_b²) = (9/5) f_s(2, s) with
f_s(2,s) = (4/3)(9 + 9z + 3z²)/(9 + 9z + 4z² + z³), z = 2√s, so C̄ˢ = (4/9)(9/5) L⁻¹{f_s(2,s)}.
The thesis inverted this numerically; here it is inverted exactly by partial fractions in √s
(roots of the cubic) and cross-checked with mpmath's Talbot inversion
(:func:`scaled_shear_autocorrelation_nohi_numerical`).  ∫₀^∞ C̄ˢ dτ = (4/9)(12/5) = 16/15.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from scipy.special import erfcx

__all__ = [
    "contact_step_response_nohi",
    "scaled_pressure_autocorrelation_nohi",
    "scaled_pressure_autocorrelation_nohi_short",
    "scaled_pressure_autocorrelation_nohi_long",
    "scaled_shear_autocorrelation_nohi",
    "scaled_shear_autocorrelation_nohi_numerical",
    "scaled_shear_autocorrelation_nohi_long",
    "shear_contact_laplace_nohi",
    "pressure_autocorrelation_integral_nohi",
    "TemporalResult",
    "laplace_bulk_viscosity",
    "scaled_pressure_autocorrelation",
]


def _tau_array(tau: np.ndarray | float, name: str = "tau") -> np.ndarray:
    t = np.asarray(tau, dtype=float)
    if np.any(~np.isfinite(t)) or np.any(t <= 0.0):
        raise ValueError(f"{name} must be finite and > 0 (got min {np.min(t)!r}); allowed (0, inf)")
    return t


def scaled_pressure_autocorrelation_nohi(tau: np.ndarray | float) -> np.ndarray | float:
    """Scaled pressure autocorrelation C̄ᴾ_NH(τ) of hard spheres without HI (eq. 3.32 = eq. 5.14).

    Parameters
    ----------
    tau : array_like
        Time in the simulation/dilute scaling τ = t·2D/b² (D = kT/6πηb), τ > 0.

    Returns
    -------
    ndarray or float
        C̄ᴾ(τ) = ⟨δΠ̄(0)δΠ̄(τ)⟩ N/(φ g₀(2;φ)) with Π̄ = Π/(nkT):
        (4/3)[2/√(πτ) − e^{τ/4} erfc(√(τ/4))].  Its integral over τ is 16/3, so that the
        Green–Kubo relation κᴾ/η = (9/4) φ² g₀ ∫ C̄ᴾ dτ gives 12 φ² at φ → 0.
    """
    t = _tau_array(tau)
    out = (4.0 / 3.0) * (2.0 / np.sqrt(np.pi * t) - erfcx(0.5 * np.sqrt(t)))
    return float(out) if np.ndim(tau) == 0 else out


def scaled_pressure_autocorrelation_nohi_short(tau: np.ndarray | float) -> np.ndarray | float:
    """Short-time asymptote of C̄ᴾ_NH: (4/3)(2/√(πτ) − 1) (τ → 0; relative error O(√τ))."""
    t = _tau_array(tau)
    out = (4.0 / 3.0) * (2.0 / np.sqrt(np.pi * t) - 1.0)
    return float(out) if np.ndim(tau) == 0 else out


def scaled_pressure_autocorrelation_nohi_long(tau: np.ndarray | float) -> np.ndarray | float:
    """Long-time tail of C̄ᴾ_NH: (16/(3√π)) τ^{-3/2} (τ → ∞; relative error O(1/τ))."""
    t = _tau_array(tau)
    out = 16.0 / (3.0 * np.sqrt(np.pi)) * t ** (-1.5)
    return float(out) if np.ndim(tau) == 0 else out


def pressure_autocorrelation_integral_nohi(tau_min: float = 0.0) -> float:
    """∫_{tau_min}^∞ C̄ᴾ_NH dτ (= 16/3 for tau_min = 0, the Laplace transform at s = 0).

    For tau_min > 0 the head ∫_0^{tau_min} is integrated adaptively (τ = u² removes the
    1/√τ singularity) and subtracted; a helper for Green–Kubo tail corrections.
    """
    if tau_min < 0 or not np.isfinite(tau_min):
        raise ValueError(f"tau_min must be finite and >= 0 (got {tau_min!r})")
    total = 16.0 / 3.0
    if tau_min == 0.0:
        return total
    from scipy.integrate import quad

    # integrand with the 1/sqrt singularity removed by τ = u²
    head, _ = quad(lambda u: 2 * u * scaled_pressure_autocorrelation_nohi(u * u),
                   0.0, np.sqrt(tau_min), limit=200, epsabs=1e-13, epsrel=1e-12)
    return total - head


def contact_step_response_nohi(tau: np.ndarray | float) -> np.ndarray | float:
    """Contact perturbation f(2, τ) after a step in compression, no HI, linear response (eq. 3.27).

    g(2, τ) = 1 + Pe f(2, τ), f(2, τ) = −4[1 − e^{τ/4} erfc(√(τ/4))], τ = t·2D/b².
    Behaves as −(4/√π)√τ at short times and approaches −4 as −4(1 − 2/√(πτ)).
    """
    t = np.asarray(tau, dtype=float)
    if np.any(t < 0) or np.any(~np.isfinite(t)):
        raise ValueError("tau must be finite and >= 0; allowed [0, inf)")
    out = -4.0 * (1.0 - erfcx(0.5 * np.sqrt(t)))
    return float(out) if np.ndim(tau) == 0 else out


# ---------------------------------------------------------------------------------------------
# shear counterpart
# ---------------------------------------------------------------------------------------------
_SHEAR_DEN = np.array([1.0, 4.0, 9.0, 9.0])  # z³ + 4z² + 9z + 9 (z = 2√s)
_SHEAR_NUM = (4.0 / 3.0) * np.array([3.0, 9.0, 9.0])  # (4/3)(3z² + 9z + 9)


def shear_contact_laplace_nohi(s: complex | np.ndarray) -> complex | np.ndarray:
    """f_s(2, s) of the no-HI shear problem (eq. 3.19 at r = 2, iα → s).

    f_s(2,s) = (4/3)(1 + z + z²/3)/(1 + z + 4z²/9 + z³/9) with z = 2√s; f_s(2,0) = 4/3.
    """
    z = 2.0 * np.sqrt(np.asarray(s, dtype=complex))
    return np.polyval(_SHEAR_NUM, z) / np.polyval(_SHEAR_DEN, z)


def _shear_partial_fractions():
    roots = np.roots(_SHEAR_DEN)
    dden = np.polyder(_SHEAR_DEN)
    residues = np.polyval(_SHEAR_NUM, roots) / np.polyval(dden, roots)
    return roots, residues


def scaled_shear_autocorrelation_nohi(tau: np.ndarray | float) -> np.ndarray | float:
    """Scaled shear-stress autocorrelation C̄ˢ_NH(τ), hard spheres without HI (eq. 5.23).

    C̄ˢ = ⟨Σ̄_xy(0)Σ̄_xy(τ)⟩ N/(φ g₀) = (4/9)·(9/5)·L⁻¹{f_s(2, s)}(τ), τ = t·2D/b².
    Exact inversion: f_s(2,s) = Σ_k c_k/(z − z_k) (z = 2√s, z_k the three roots of
    z³ + 4z² + 9z + 9), and L⁻¹{1/(2√s − z_k)} = ½[1/√(πτ) + q erfcx(−q√τ)], q = z_k/2.
    Short time: (8/5)/√(πτ); long time ∝ τ^{-7/2}; ∫₀^∞ C̄ˢ dτ = 16/15 (η^P(0) = 12/5 φ²).
    """
    t = _tau_array(tau)
    roots, res = _shear_partial_fractions()
    st = np.sqrt(t)[..., None]
    q = roots / 2.0
    terms = res * 0.5 * (1.0 / np.sqrt(np.pi * st**2) + q * erfcx(-q * st))
    out = (4.0 / 5.0) * np.real(np.sum(terms, axis=-1))
    return float(out) if np.ndim(tau) == 0 else out


def scaled_shear_autocorrelation_nohi_long(tau: np.ndarray | float) -> np.ndarray | float:
    """Long-time tail of C̄ˢ_NH: c τ^{-7/2} (τ → ∞; relative error O(1/τ)).

    The first non-analytic term of f_s(2, s) at small s is c₅ z⁵ = 32 c₅ s^{5/2} (z = 2√s,
    c₅ from the Taylor series of the rational function), and L⁻¹{s^{5/2}} = τ^{-7/2}/Γ(−5/2).
    """
    t = _tau_array(tau)
    # coefficient of s^{5/2} in f_s(2,s): obtained from the series in z = 2√s
    c = _shear_small_s_coefficient(5)
    from math import gamma

    out = (4.0 / 5.0) * c * 2.0**5 * t ** (-3.5) / gamma(-2.5)
    return float(out) if np.ndim(tau) == 0 else out


def _shear_small_s_coefficient(k: int) -> float:
    """Coefficient of z^k in the Taylor series of f_s(2) in z = 2√s."""
    num = _SHEAR_NUM[::-1]  # ascending
    den = _SHEAR_DEN[::-1]
    n = k + 1
    c = np.zeros(n)
    for j in range(n):
        acc = num[j] if j < len(num) else 0.0
        for i in range(1, min(j, len(den) - 1) + 1):
            acc -= den[i] * c[j - i]
        c[j] = acc / den[0]
    return float(c[k])


def scaled_shear_autocorrelation_nohi_numerical(tau: float, dps: int = 30) -> float:
    """C̄ˢ_NH(τ) by numerical inverse Laplace transform (mpmath Talbot), as the thesis did.

    Independent check of :func:`scaled_shear_autocorrelation_nohi` (agreement ~1e-12).
    """
    import mpmath as mp

    if not (np.isfinite(tau) and tau > 0):
        raise ValueError(f"tau must be finite and > 0 (got {tau!r})")
    with mp.workdps(dps):
        def fs(s):
            z = 2 * mp.sqrt(s)
            return (mp.mpf(4) / 3) * (9 + 9 * z + 3 * z**2) / (9 + 9 * z + 4 * z**2 + z**3)

        val = mp.invertlaplace(fs, tau, method="talbot")
    return float((4.0 / 5.0) * val)


@dataclass
class TemporalResult:
    """Tabulated temporal response functions (dimensionless, τ = t·2D/b²)."""

    tau: np.ndarray
    pressure_autocorrelation: np.ndarray
    shear_autocorrelation: np.ndarray
    contact_step_response: np.ndarray

    def to_dict(self) -> dict:
        return {k: np.asarray(v).tolist() for k, v in asdict(self).items()}


def temporal_response_nohi(tau: np.ndarray) -> TemporalResult:
    """All no-HI temporal functions on one τ grid (for figures and the CLI)."""
    t = _tau_array(tau)
    return TemporalResult(tau=t,
                          pressure_autocorrelation=np.atleast_1d(
                              scaled_pressure_autocorrelation_nohi(t)),
                          shear_autocorrelation=np.atleast_1d(scaled_shear_autocorrelation_nohi(t)),
                          contact_step_response=np.atleast_1d(contact_step_response_nohi(t)))


# ---------------------------------------------------------------------------------------------
# any hydrodynamics: numerical inversion of the solver's Laplace-domain bulk viscosity
# ---------------------------------------------------------------------------------------------
def laplace_bulk_viscosity(s: complex, bhat: float | None = None, hydrodynamics: str = "full",
                           n_points: int = 1400, r_max: float = 1e6,
                           eps: float | None = None, richardson: bool = True) -> complex:
    """κᴮ(s) + κᴾ(s) per φ_b² (units of η): eq. 3.4 with iα → s (complex, |arg s| < π).

    The same finite-volume operator as :func:`micro.dilute.oscillatory_response` with the
    reaction −s and the far-field flux of f ∝ e^{−√s ρ}/ρ.  The α-independent κᴱ is excluded
    (it is instantaneous: a δ(τ) in the autocorrelation).
    """
    from micro.dilute._operator import assemble, hydro_on_grid, make_grid, solve_tridiagonal
    from micro.dilute._pairhydro import pair_hydro

    if richardson:
        k1 = laplace_bulk_viscosity(s, bhat, hydrodynamics, n_points, r_max, eps, False)
        k2 = laplace_bulk_viscosity(s, bhat, hydrodynamics, 2 * n_points - 1, r_max, eps, False)
        return (4.0 * k2 - k1) / 3.0
    hyd = pair_hydro(hydrodynamics, bhat)
    if eps is None:
        eps = 5e-6 if hyd.mode == "none" else 0.05 * min((hyd.bhat - 1.0) / hyd.bhat, 1e-4)
    grid = make_grid(n_points, r_max, eps)
    h = hydro_on_grid(grid, hyd)
    s = complex(s)
    gamma = -(np.sqrt(s) + 1.0 / grid.rho_f[-1])
    lower, diag, upper, rhs = assemble(grid, h, 0.0, complex(gamma))
    f = solve_tridiagonal(lower, diag - s * grid.vol, upper, rhs.astype(complex))
    b = hyd.prefactor_bhat
    k = -(3.0 / b) * h.W_f[0] * f[0]
    if hyd.mode == "full":
        S = grid.rho_f**2 * h.vp_f
        k += -(3.0 / (8.0 * b)) * np.sum(f * np.diff(S))
    return complex(k)


def scaled_pressure_autocorrelation(tau: float, bhat: float | None = None,
                                    hydrodynamics: str = "full", dps: int = 15,
                                    n_points: int = 1400) -> float:
    """C̄ᴾ(τ) = (4/9) L⁻¹{(κᴮ + κᴾ)(s)/ηφ_b²}(τ) (eq. 3.31) for any b̂, numerical inversion.

    mpmath's de Hoog method at 15 digits (the transform is known to double precision only;
    Talbot/Cohen at higher working precision amplify that noise): ~1e-5 relative accuracy,
    measured against eq. 3.32 without HI.

    Without HI it reproduces eq. 3.32 (tested); with HI it stays finite as τ → 0
    (§3.5), tending to (4/9) lim s(κᴮ+κᴾ)(s) = (4/9)·3π b̂² K′(∞) (per the K′ normalisation of
    :mod:`micro.dilute.oscillatory`).  τ = t·2D/b² with D the single-sphere diffusivity.
    """
    import mpmath as mp

    if not (np.isfinite(tau) and tau > 0):
        raise ValueError(f"tau must be finite and > 0 (got {tau!r})")

    def fun(s):
        return mp.mpc(laplace_bulk_viscosity(complex(s), bhat=bhat, hydrodynamics=hydrodynamics,
                                             n_points=n_points))

    with mp.workdps(dps):
        val = mp.invertlaplace(fun, tau, method="dehoog")
    return float((4.0 / 9.0) * mp.re(val))
