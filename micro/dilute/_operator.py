"""Finite-volume discretisation of the radial pair Smoluchowski operator (shared by all solvers).

Every dilute problem of chapters 2–3 has the conservative form (ρ = r/b, ρ ≥ 2)

    (1/ρ²) dK/dρ + λ f = 0,      K = ρ² (G f′ − Pe ρ W f − v′),     v′ = ρ (W − 1),

with λ = 3 Pe for steady compression (eq. 2.27), λ = −iα for oscillation (eq. 3.4) and
∂f/∂t = (1/ρ²)K′ + 3 Pe f for the transient (eq. 2.26 with g = 1 + Pe f).  The contact no-flux
condition G f′ = 2W(1 + Pe f) (2 + v′ = 2W) is exactly K(2) = 8, for every Pe and α.

Grid: nodes uniform in u = ln(ρ − 2 + ε) between ln ε and ln(R − 2 + ε) (thesis eq. 3.52; the
same stretching resolves the compression boundary layer of eq. 2.39 when ε ≲ 1/|Pe| and the
lubrication layer when ε ≲ (b̂ − 1)).  Control volumes between mid-points in u; the flux through a
face is either central, J = (G/h)(f_{i+1} − f_i) − V(f_i + f_{i+1})/2 (second order; the
default), or the Scharfetter–Gummel (exponentially fitted) form
J = (G/h)[B(P) f_{i+1} − B(−P) f_i], B(P) = P/(eᴾ − 1), P = Pe ρ W h / G, exact for locally
constant coefficients and monotone, but only first order where P is large and f is not small.  The
source (ρ²v′)′ is integrated exactly (face values).  Far boundary: the flux through ρ = R is
that of the exact no-HI far-field solution, f′/f = γ (steady: f ∝ ∫_ρ^∞ σ⁻² e^{Pe σ²/2} dσ;
oscillatory: f ∝ e^{−√(iα) ρ}/ρ), so R only has to be large enough that G, W ≈ 1 there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_banded

from micro.dilute._pairhydro import PairHydro
from micro.dilute.analytic import _scaled_moment


@dataclass(frozen=True)
class Grid:
    """Stretched radial grid: nodes ``rho`` (N), faces ``rho_f`` (N + 1, first = 2, last = R)."""

    rho: np.ndarray
    rho_f: np.ndarray
    eps: float

    @property
    def n(self) -> int:
        return self.rho.size

    @property
    def vol(self) -> np.ndarray:
        return (self.rho_f[1:] ** 3 - self.rho_f[:-1] ** 3) / 3.0


def check_grid_knobs(n_points: int, r_max: float) -> None:
    """The resolution knobs every dilute solver shares: n_points >= 8, 10 <= r_max <= 1e12."""
    if not n_points >= 8:
        raise ValueError(f"n_points={n_points!r} is outside the allowed range [8, inf)")
    if not (np.isfinite(r_max) and 10.0 <= r_max <= 1e12):
        raise ValueError(f"r_max={r_max!r} is outside the allowed range [10, 1e12]")


def make_grid(n_points: int, r_max: float, eps: float) -> Grid:
    """Nodes uniform in u = ln(ρ − 2 + ε) on [2, r_max]; faces at mid-points in u."""
    check_grid_knobs(n_points, r_max)
    if not (0 < eps < 1e3):
        raise ValueError(f"eps must be in (0, 1e3) (got {eps!r})")
    u = np.linspace(np.log(eps), np.log(r_max - 2.0 + eps), n_points)
    x = np.exp(u) - eps
    x[0] = 0.0
    x[-1] = r_max - 2.0
    uf = 0.5 * (u[1:] + u[:-1])
    xf = np.concatenate([[0.0], np.exp(uf) - eps, [r_max - 2.0]])
    return Grid(rho=2.0 + x, rho_f=2.0 + xf, eps=eps)


def refine(grid_n: int) -> int:
    """Point count of the nested grid with half the spacing in u."""
    return 2 * grid_n - 1


@dataclass
class HydroOnGrid:
    """G, W, v′, XPxa_self on faces and W, Π, w = (1/ρ²)(ρ²v′)′ on nodes (cached)."""

    G_f: np.ndarray
    W_f: np.ndarray
    vp_f: np.ndarray
    W_n: np.ndarray
    Pi_n: np.ndarray
    xself_f: np.ndarray
    wdiv_n: np.ndarray


_CACHE: dict = {}


def hydro_on_grid(grid: Grid, hyd: PairHydro) -> HydroOnGrid:
    key = (hyd.mode, hyd.bhat, grid.n, float(grid.rho_f[-1]), grid.eps)
    hit = _CACHE.get(key)
    if hit is not None:
        return hit
    pts = np.concatenate([grid.rho_f, grid.rho])
    d = hyd.evaluate_all(pts)
    G, W, Pi = d["G"], d["W"], d["Pi"]
    nf = grid.rho_f.size
    out = HydroOnGrid(G_f=G[:nf], W_f=W[:nf], vp_f=grid.rho_f * d["Wm1"][:nf],
                      W_n=W[nf:], Pi_n=Pi[nf:], xself_f=d["XPxa_self"][:nf],
                      wdiv_n=d["W_thesis"][nf:])
    if len(_CACHE) > 64:
        _CACHE.clear()
    _CACHE[key] = out
    return out


def bernoulli(p: np.ndarray) -> np.ndarray:
    """B(P) = P/(eᴾ − 1), with B(0) = 1, stable for large |P|."""
    p = np.asarray(p, dtype=float)
    out = np.empty_like(p)
    small = np.abs(p) < 1e-8
    out[small] = 1.0 - 0.5 * p[small]
    big = p > 700.0
    out[big] = p[big] * np.exp(-np.minimum(p[big], 1e300))
    rest = ~(small | big)
    out[rest] = p[rest] / np.expm1(p[rest])
    return out


def far_gamma_steady(pe: float, r: float) -> float:
    """f′/f at ρ = R for the exact no-HI far field of steady compression (pe ≤ 0).

    f ∝ I(ρ) = ∫_ρ^∞ σ⁻² e^{Pe σ²/2} dσ, so f′/f = −1/(R² Ĩ(R)) with
    Ĩ(R) = e^{βR²} I(R) = 1/R − √(πβ) erfcx(√β R), β = −Pe/2 (→ −1/R as Pe → 0).
    """
    beta = -0.5 * pe
    if beta <= 0.0:
        return -1.0 / r
    return -1.0 / (r * r * float(_scaled_moment(2, np.array([float(r)]), beta)[0]))


def assemble(grid: Grid, h: HydroOnGrid, pe: float, gamma_far: complex | None,
             dirichlet_far: bool = False, flux: str = "sg"):
    """Banded operator of K′ (without the λ term) and its constant part.

    Returns (lower, diag, upper, rhs) such that the finite-volume balance of CV i is
    lower_i f_{i−1} + diag_i f_i + upper_i f_{i+1} − rhs_i = K_{i+½} − K_{i−½}; add λ·vol_i to
    the diagonal for the steady/oscillatory problem.
    """
    rf = grid.rho_f
    rho = grid.rho
    hgt = np.diff(rho)
    rfi = rf[1:-1]
    G = h.G_f[1:-1]
    V = pe * rfi * h.W_f[1:-1]
    P = V * hgt / G
    coef = rfi**2 * G / hgt
    if flux == "sg":
        a = coef * bernoulli(P)        # multiplies f_{i+1}
        c = coef * bernoulli(-P)       # multiplies f_i
    elif flux == "central":            # second order, no numerical diffusion (transients)
        a = coef * (1.0 - 0.5 * P)
        c = coef * (1.0 + 0.5 * P)
    else:
        raise ValueError(f"flux must be 'sg' or 'central' (got {flux!r})")
    s = rfi**2 * h.vp_f[1:-1]      # K_{i+1/2} = a f_{i+1} - c f_i - s
    n = grid.n
    dtype = complex if np.iscomplexobj(gamma_far) else float
    lower = np.zeros(n, dtype=dtype)
    diag = np.zeros(n, dtype=dtype)
    upper = np.zeros(n, dtype=dtype)
    rhs = np.zeros(n, dtype=dtype)
    # face i+1/2 (i = 0..n-2) contributes +K to CV i and -K to CV i+1
    upper[:-1] += a
    diag[:-1] -= c
    rhs[:-1] += s
    diag[1:] -= a
    lower[1:] += c
    rhs[1:] -= s
    # contact face: K(2) = 8  ->  -K(2) in CV 0
    rhs[0] += 8.0
    # far face
    R = rf[-1]
    if dirichlet_far:
        pass  # handled by the caller (row replaced)
    else:
        kR = R**2 * (h.G_f[-1] * gamma_far - pe * R * h.W_f[-1])
        diag[-1] += kR
        rhs[-1] += R**2 * h.vp_f[-1]
    return lower, diag, upper, rhs


def solve_tridiagonal(lower, diag, upper, rhs):
    n = diag.size
    ab = np.zeros((3, n), dtype=np.result_type(lower, diag, upper, rhs))
    ab[0, 1:] = upper[:-1]
    ab[1] = diag
    ab[2, :-1] = lower[1:]
    return solve_banded((1, 1), ab, rhs, check_finite=False)
