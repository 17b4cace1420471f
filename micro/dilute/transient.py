"""Unsteady pair equation (eq. 2.26) by the method of lines, and the appendix-A Laplace solutions.

With g = 1 + Pe f the finite-volume semi-discretisation of :mod:`micro.dilute._operator` gives
the linear ODE system  vol·ḟ = L f − c + 3 Pe vol f,  f(0) = 0 (equilibrium start), integrated by
a stiff BDF/Radau integrator (scipy ``solve_ivp`` with the exact sparse tridiagonal Jacobian).

* Compression (Pe < 0): f relaxes to the steady state of :func:`steady_compression`; in linear
  response without HI f(2, t) follows eq. 3.27.
* Expansion (Pe > 0): no steady state; g(2, t) → 0 and the depleted region grows like e^{Pe t}
  (profiles collapse in ρ/e^{Pe t}, §2.3.1).  The far boundary is then a Dirichlet f = 0 placed
  far beyond 2e^{Pe t_max}.  For Pe ≫ 1 the contact value is NOT e^{−4Pe²t} (eqs A-14/A-15 and
  §2.3.1): A-14 uses U(a, b, x) ~ x^{−a}, valid only for |a| ≪ x, but the times of interest
  (τ_A ~ 1/(4Pe)) need s ~ 4Pe ~ x₀.  The correct limit is the planar wall layer
  g_T = g_yy − 2g_y, g_y = 2g at y = 0 (y = Pe(ρ − 2), T = Pe²t), whose exact solution is
  g(2, t) = G(Pe²t), G(T) = (2T + 1) erfc(√T) − 2√(T/π) e^{−T} ~ e^{−T}/(√π T^{3/2})
  (:func:`expansion_contact_large_pe`; the MOL solution at Pe = 100 agrees to O(1/Pe)).

Appendix A (no HI, a = b, g = 1 + f_A, τ_A = |Pe| t, Laplace variable s conjugate to τ_A), derived
again here and agreeing with the printed A-22 (compression); for expansion the printed Hermite-form
A-11 is replaced by the equivalent Kummer-U form derived from the same equation:

    compression: F_A(2,s) = U(a, 3/2, x₀) / (s a U(a+1, 5/2, x₀)),      a = (s+3)/2, x₀ = 2|Pe|
    expansion:   F_A(2,s) = −U(s/2, 3/2, x₀) / (s[U(s/2, 3/2, x₀) + (s/2) U(s/2+1, 5/2, x₀)])

(both reduce to eqs A-14/A-25 for |Pe| ≫ 1 and to f_A(2, ∞) = −1 / eq. A-23), and
f(2, t) = f_A(2, |Pe| t)/Pe.  Inverted with mpmath's Talbot contour.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse
from scipy.integrate import solve_ivp

from micro.dilute._operator import (
    assemble,
    far_gamma_steady,
    hydro_on_grid,
    make_grid,
    solve_tridiagonal,
)
from micro.dilute._pairhydro import pair_hydro
from micro.dilute.steady import default_eps

__all__ = ["TransientResult", "transient_compression", "contact_laplace_nohi",
           "transient_contact_nohi_laplace", "expansion_contact_large_pe"]


def expansion_contact_large_pe(t, pe: float) -> np.ndarray:
    """g(2, t) in expansion for Pe ≫ 1 without HI: G(Pe²t) (relative error O(1/Pe)).

    G(T) = e^{−T}[(2T + 1) erfcx(√T) − 2√(T/π)] (inverse Laplace transform of
    (√(1+s) − 1)²/s², the planar wall layer), ~ e^{−T}/(√π T^{3/2}) as T → ∞; replaces the
    thesis's e^{−4Pe²t} (eq. A-15), see the module docstring.
    """
    from scipy.special import erfcx

    tt = np.asarray(t, dtype=float)
    if pe <= 0 or np.any(tt < 0):
        raise ValueError("pe must be > 0 and t >= 0 (expansion)")
    T = pe * pe * tt
    return np.exp(-T) * ((2 * T + 1) * erfcx(np.sqrt(T)) - 2 * np.sqrt(T / np.pi))


@dataclass
class TransientResult:
    """Transient solution: f(2, t) (g = 1 + Pe f) and optionally profiles f(ρ, t)."""

    pe: float
    bhat: float | None
    hydrodynamics: str
    t: np.ndarray
    f_contact: np.ndarray
    grid_points: int
    wall_time_s: float
    method: str
    r: np.ndarray = field(default=None, repr=False)
    f: np.ndarray = field(default=None, repr=False)   # shape (len(t), n)

    @property
    def g_contact(self) -> np.ndarray:
        return 1.0 + self.pe * self.f_contact

    def to_dict(self, arrays: bool = False) -> dict:
        d = {"pe": self.pe, "bhat": self.bhat, "hydrodynamics": self.hydrodynamics,
             "t": np.asarray(self.t).tolist(), "f_contact": np.asarray(self.f_contact).tolist(),
             "g_contact": np.asarray(self.g_contact).tolist(), "grid_points": self.grid_points,
             "wall_time_s": self.wall_time_s, "method": self.method}
        if arrays:
            d["r"] = np.asarray(self.r).tolist()
            d["f"] = np.asarray(self.f).tolist()
        return d


def transient_compression(pe: float, t, bhat: float | None = None, hydrodynamics: str = "full",
                          n_points: int | None = None, r_max: float | None = None,
                          eps: float | None = None, points_per_decade: float = 40.0,
                          rtol: float = 1e-8, atol: float = 1e-9, method: str = "Radau",
                          keep_profiles: bool = False, richardson: bool = True,
                          flux: str = "central") -> TransientResult:
    """Integrate eq. 2.26 from equilibrium (f = 0 at t = 0) with Pe switched on at t = 0⁺.

    Parameters
    ----------
    pe : float
        Pe_b, −1e4 ≤ pe ≤ 1e2, pe ≠ 0 (both signs; Pe > 0 is expansion).
    t : array_like
        Output times (units b²/2D), > 0.
    bhat, hydrodynamics
        As in :func:`steady_compression`.
    n_points, r_max, eps, points_per_decade
        Grid (default r_max: min(1e6, max(50, 2 + 60√t_max)) in compression,
        400·e^{Pe t_max} in expansion, ≤ 1e12).
    rtol, atol, method
        Passed to ``scipy.integrate.solve_ivp`` (stiff methods; "Radau", L-stable at all
        orders, is the default: BDF is up to 10× slower at large |Pe|, where the advection
        eigenvalues are far from the real axis).  ``method="laplace"`` instead inverts the
        Laplace transform of the same semi-discrete system, (sV − L)F = c/s, with mpmath's de
        Hoog algorithm (contact value only, ~1e-6 relative; much faster at |Pe| ≳ 1e3, where
        the MOL needs thousands of steps).
    flux : {"central", "sg"}
        Face fluxes (see :func:`micro.dilute.steady_compression`); the exponentially fitted
        one adds a numerical diffusion ~Pe ρ²Δu/2 that, in expansion, does not decay in the
        co-moving variable ρ/e^{Pe t}, and is first order in the HI outer region.
    richardson : bool
        Repeat on the nested grid with half the spacing and extrapolate f(2, t) (the spatial
        error is O(Δu²); profiles are those of the fine grid).
    """
    t0 = time.perf_counter()
    pe = float(pe)
    if not (np.isfinite(pe) and -1e4 <= pe <= 1e2 and pe != 0.0):
        raise ValueError(f"pe must satisfy -1e4 <= pe <= 1e2 and pe != 0 (got {pe!r})")
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    if tt.size == 0 or np.any(~np.isfinite(tt)) or np.any(tt <= 0):
        raise ValueError("t must be a non-empty list of finite times > 0")
    if method not in ("BDF", "Radau", "laplace"):
        raise ValueError(f"method must be 'BDF', 'Radau' or 'laplace' (got {method!r})")
    order = np.argsort(tt)
    ts = tt[order]
    hyd = pair_hydro(hydrodynamics, bhat)
    expansion = pe > 0
    if r_max is None:
        # compression: nothing propagates beyond ~√t (diffusion) or the boundary layer, and
        # a far boundary with huge advection speeds |Pe|R makes the system needlessly stiff
        r_max = (min(1e6, max(50.0, 2.0 + 60.0 * np.sqrt(ts[-1]))) if not expansion
                 else max(1e3, 400.0 * np.exp(pe * ts[-1])))
    if r_max > 1e12:
        raise ValueError(f"expansion up to Pe*t = {pe * ts[-1]:.3g} needs r_max = {r_max:.3g} "
                         "> 1e12; reduce t (allowed Pe*t_max <= ~21)")
    eps = default_eps(pe, hyd) if eps is None else float(eps)
    eps = min(eps, 0.05 * np.sqrt(ts[0]))     # resolve the early diffusive layer √t
    if n_points is None:
        n_points = int(max(64, np.ceil(points_per_decade * np.log10((r_max - 2 + eps) / eps))))
    runs = [n_points, 2 * n_points - 1] if richardson else [n_points]
    Ys = [_mol(m, r_max, eps, hyd, pe, expansion, ts, method, rtol, atol, flux) for m in runs]
    inv = np.empty_like(order)
    inv[order] = np.arange(order.size)
    grid, Y = Ys[-1]
    Y = Y[inv]
    fc = Y[:, 0].copy()
    if richardson:
        fc = (4.0 * fc - Ys[0][1][inv][:, 0]) / 3.0
    return TransientResult(pe=pe, bhat=None if hyd.mode == "none" else hyd.bhat,
                           hydrodynamics=hyd.mode, t=tt, f_contact=fc,
                           grid_points=grid.n, wall_time_s=time.perf_counter() - t0,
                           method=f"MOL-{method}", r=grid.rho if keep_profiles else None,
                           f=Y if keep_profiles else None)


def _mol(n_points, r_max, eps, hyd, pe, expansion, ts, method, rtol, atol, flux):
    if method == "laplace":
        return _laplace_contact(n_points, r_max, eps, hyd, pe, expansion, ts, flux)
    grid = make_grid(n_points, r_max, eps)
    h = hydro_on_grid(grid, hyd)
    gamma = far_gamma_steady(pe, r_max) if not expansion else -1.0 / r_max
    # expansion: central fluxes — the exponentially fitted (upwind-like) flux adds a numerical
    # diffusion ~Pe ρ²Δu/2 that does not decay in the co-moving variable ρ/e^{Pe t}
    lower, diag, upper, rhs = assemble(grid, h, pe, gamma, flux=flux)
    vol = grid.vol
    diag = diag + 3.0 * pe * vol
    n = grid.n
    A = sparse.diags([lower[1:] / vol[1:], diag / vol, upper[:-1] / vol[:-1]], [-1, 0, 1],
                     format="csr")
    c = -rhs / vol
    if expansion:   # Dirichlet f(R) = 0
        A = A.tolil()
        A[n - 1, :] = 0.0
        A = A.tocsr()
        c[-1] = 0.0

    def rhs_fun(_t, y):
        return A @ y + c

    sol = solve_ivp(rhs_fun, (0.0, ts[-1]), np.zeros(n), method=method, t_eval=ts,
                    jac=A, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"transient integration failed: {sol.message}")
    return grid, sol.y.T


def _laplace_contact(n_points, r_max, eps, hyd, pe, expansion, ts, flux):
    """f(2, t) of the semi-discrete system by numerical inversion (see ``method='laplace'``)."""
    import mpmath as mp

    grid = make_grid(n_points, r_max, eps)
    h = hydro_on_grid(grid, hyd)
    gamma = far_gamma_steady(pe, r_max) if not expansion else -1.0 / r_max
    lower, diag, upper, rhs = assemble(grid, h, pe, gamma, flux=flux)
    vol = grid.vol
    diag = diag + 3.0 * pe * vol
    lower = lower.astype(complex)
    upper = upper.astype(complex)
    rhs_c = rhs.astype(complex)
    if expansion:   # Dirichlet f(R) = 0
        lower[-1] = 0.0
        rhs_c[-1] = 0.0

    def contact(s):
        s = complex(s)
        d = diag - s * vol
        if expansion:
            d = d.copy()
            d[-1] = 1.0
        f = solve_tridiagonal(lower, d, upper, rhs_c / s)
        return mp.mpc(f[0])

    out = np.empty((ts.size, grid.n))
    out[:] = np.nan
    with mp.workdps(15):
        for i, t in enumerate(ts):
            out[i, 0] = float(mp.re(mp.invertlaplace(contact, float(t), method="dehoog")))
    return grid, out


# ---------------------------------------------------------------------------------------------
# appendix A: Laplace-domain no-HI solutions
# ---------------------------------------------------------------------------------------------
def contact_laplace_nohi(s, pe: float):
    """F_A(2, s): Laplace transform (in τ_A = |Pe| t) of f_A(2, τ_A), g = 1 + f_A (app. A).

    ``s`` may be an mpmath (complex) number; see the module docstring for the formulas.
    """
    import mpmath as mp

    x0 = 2 * abs(mp.mpf(pe))
    if pe < 0:
        a = (s + 3) / 2
        return mp.hyperu(a, 1.5, x0) / (s * a * mp.hyperu(a + 1, 2.5, x0))
    u0 = mp.hyperu(s / 2, 1.5, x0)
    return -u0 / (s * (u0 + (s / 2) * mp.hyperu(s / 2 + 1, 2.5, x0)))


def transient_contact_nohi_laplace(t, pe: float, dps: int = 25) -> np.ndarray:
    """f(2, t) (g = 1 + Pe f) without HI from the numerical inverse of the app.-A transforms."""
    import mpmath as mp

    pe = float(pe)
    if not (np.isfinite(pe) and pe != 0.0 and abs(pe) <= 1e3):
        raise ValueError(f"pe must be finite, non-zero, |pe| <= 1e3 (got {pe!r})")
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    out = np.empty(tt.size)
    with mp.workdps(dps):
        for i, ti in enumerate(tt):
            tau = abs(pe) * ti
            val = mp.invertlaplace(lambda s: contact_laplace_nohi(s, pe), tau, method="talbot")
            out[i] = float(mp.re(val)) / pe
    return out
