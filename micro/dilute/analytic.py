"""Closed-form no-hydrodynamics results of chapters 2–3 (eqs 2.29–2.30, 3.13–3.23).

Eq. 2.29 is evaluated in a cancellation-free form.  With β = −Pe/2 ≥ 0,
I(r) = ∫_r^∞ σ⁻² e^{−βσ²} dσ and J₄ = ∫_2^∞ σ⁻⁴ e^{−βσ²} dσ, one integration by parts turns the
denominator of eq. 2.29, ¼e^{2Pe} + 2Pe I(2), into 6 J₄ exactly, so

    f_NH(r) = −I(r) / (3 J₄),

which is −8/r at β = 0 and −(4/3) e^{Pe(r²−4)/2}/(r/2)³ as β → ∞ (eq. 2.30).  The printed
erfc form of eq. 2.29 subtracts two O(β) numbers to get an O(1/β) denominator and loses
~log10(β²) digits; here the scaled integrals Ĩ = e^{βr²}I are taken from erfcx when βr² is
moderate and from Gauss–Laguerre quadrature of the smooth remainder when it is large.
"""

from __future__ import annotations

import numpy as np
from scipy.special import erfcx, roots_laguerre

__all__ = [
    "f_nohi_steady",
    "f_contact_nohi_steady",
    "f_nohi_steady_large_pe",
    "kappa_p_nohi_steady",
    "f_nohi_oscillatory",
    "reduced_oscillatory_nohi",
    "f_shear_oscillatory_nohi",
    "f_contact_high_frequency_nohi",
    "f_contact_low_frequency_nohi",
    "f_contact_shear_low_frequency_nohi",
]

_LAG_X, _LAG_W = roots_laguerre(80)


def _scaled_moment(n: int, r: np.ndarray, beta: float) -> np.ndarray:
    """e^{βr²} ∫_r^∞ σ^{-n} e^{−βσ²} dσ for n = 2 or 4 (vectorised in r)."""
    r = np.asarray(r, dtype=float)
    if beta == 0.0:
        return r ** (1 - n) / (n - 1)
    out = np.empty_like(r)
    big = beta * r * r > 25.0
    rs = r[~big]
    i2 = 1.0 / rs - np.sqrt(np.pi * beta) * erfcx(np.sqrt(beta) * rs)
    if n == 2:
        out[~big] = i2
    else:
        out[~big] = 1.0 / (3.0 * rs**3) - (2.0 * beta / 3.0) * i2
    if np.any(big):
        rb = r[big][:, None]
        # σ = r + t, e^{-β(2rt + t²)}; t = u/(2βr)
        t = _LAG_X[None, :] / (2.0 * beta * rb)
        integrand = (rb + t) ** (-n) * np.exp(-beta * t * t)
        out[big] = (integrand * _LAG_W[None, :]).sum(axis=1) / (2.0 * beta * rb[:, 0])
    return out


def _check_pe_steady(pe: float) -> float:
    pe = float(pe)
    if not (np.isfinite(pe) and -1e7 <= pe <= 0.0):
        raise ValueError(f"pe must satisfy -1e7 <= pe <= 0 (compression) (got {pe!r})")
    return pe


def f_nohi_steady(r: np.ndarray | float, pe: float) -> np.ndarray | float:
    """Exact steady f(r) for hard spheres without HI in compression (eq. 2.29), g = 1 + Pe f.

    Parameters
    ----------
    r : array_like
        Centre separation scaled by the sphere radius b, r ≥ 2.
    pe : float
        Pe_b = (1/3)⟨e⟩b²/(2D) ≤ 0, D = kT/6πηb.
    """
    pe = _check_pe_steady(pe)
    rr = np.atleast_1d(np.asarray(r, dtype=float))
    if np.any(rr < 2.0):
        raise ValueError("r must be >= 2 (contact)")
    beta = -0.5 * pe
    itil = _scaled_moment(2, rr, beta)
    j4 = _scaled_moment(4, np.array([2.0]), beta)[0]
    out = -itil * np.exp(-beta * (rr * rr - 4.0)) / (3.0 * j4)
    return float(out[0]) if np.ndim(r) == 0 else out


def f_contact_nohi_steady(pe: float) -> float:
    """f(2) of eq. 2.29: −4 at Pe → 0 and −4/3 as Pe → −∞."""
    return float(f_nohi_steady(2.0, pe))


def f_nohi_steady_large_pe(r: np.ndarray | float, pe: float) -> np.ndarray | float:
    """Large-|Pe| limit of eq. 2.29 (eq. 2.30): −(4/3) e^{Pe(r²−4)/2}/(r/2)³.

    Relative error O(1/|Pe|) near contact.
    """
    pe = _check_pe_steady(pe)
    r = np.asarray(r, dtype=float)
    return -(4.0 / 3.0) * np.exp(0.5 * pe * (r * r - 4.0)) / (r / 2.0) ** 3


def kappa_p_nohi_steady(pe: float) -> float:
    """κᴾ/(ηφ_b²) = −3 f(2) for hard spheres without HI (Fig. 2.9): 12 → 4."""
    return -3.0 * f_contact_nohi_steady(pe)


# ---------------------------------------------------------------------------------------------
# oscillatory (linear response), eqs 3.13–3.23
# ---------------------------------------------------------------------------------------------
def _check_alpha(alpha) -> np.ndarray:
    a = np.asarray(alpha, dtype=float)
    if np.any(~np.isfinite(a)) or np.any(a < 0):
        raise ValueError("alpha must be finite and >= 0; allowed [0, inf)")
    return a


def f_nohi_oscillatory(r, alpha):
    """Complex f(r, α) without HI (eq. 3.13): −(8/r) e^{z₀(1 − r/2)}/(1 + z₀), z₀ = 2√(iα)."""
    a = _check_alpha(alpha)
    z0 = 2.0 * np.sqrt(1j * a)
    r = np.asarray(r, dtype=float)
    return -(8.0 / r) * np.exp(z0 * (1.0 - r / 2.0)) / (1.0 + z0)


def reduced_oscillatory_nohi(alpha):
    """(κ′_r, κ″_r) of eqs 3.15–3.16: ((1+β), β)/(1 + 2β + 2β²), β = √(2α)."""
    a = _check_alpha(alpha)
    b = np.sqrt(2.0 * a)
    d = 1.0 + 2.0 * b + 2.0 * b * b
    return (1.0 + b) / d, b / d


def f_shear_oscillatory_nohi(r, alpha):
    """Complex f(r, α) of the no-HI shear problem (eq. 3.19), z = r√(iα), z₀ = 2√(iα)."""
    a = _check_alpha(alpha)
    r = np.asarray(r, dtype=float)
    k = np.sqrt(1j * a)
    z = r * k
    z0 = 2.0 * k
    num = 1.0 + z + z * z / 3.0
    den = 1.0 + z0 + 4.0 * z0**2 / 9.0 + z0**3 / 9.0
    return (32.0 / 3.0) / r**3 * num / den * np.exp(z0 - z)


def f_contact_high_frequency_nohi(alpha, shear: bool = False):
    """High-frequency boundary-layer limit at contact (eq. 3.23, corrected).

    f(2, α) → −2/√(iα) = −(1 − i)√(2/α) (bulk; eq. 3.23 prints −(1 − i)√(2α), which has the
    wrong power: the boundary-layer solution −(2/√(iα))e^{−(r−2)√(iα)} printed just above it gives
    √(2/α)); shear: +(1 − i)√(2/α).  Relative error O(α^{-1/2}).
    """
    a = _check_alpha(alpha)
    val = -2.0 / np.sqrt(1j * a)
    return -val if shear else val


def f_contact_low_frequency_nohi(alpha):
    """Small-α series of f(2, α) (eq. 3.17), error O(α²)."""
    a = _check_alpha(alpha)
    x = np.sqrt(2.0 * a)
    return -4.0 * (1.0 - x + 2.0 * x**3 - 1j * (x - 4.0 * a + 2.0 * x**3))


def f_contact_shear_low_frequency_nohi(alpha):
    """Small-α series of the shear f(2, α) (eq. 3.21), error O(α³)."""
    a = _check_alpha(alpha)
    y = 2.0 * a
    return (4.0 / 3.0) * (1.0 - (16.0 / 81.0) * y**2 + (4.0 / 27.0) * y**2.5
                          - 1j * ((2.0 / 9.0) * y - (4.0 / 27.0) * y**2.5))
