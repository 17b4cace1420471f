"""The smooth "basis" quantities that the tables store, and their lubrication forms.

All in the raw normalisation of the solver (a = mu = 1, force/pressure moment exerted as in
:mod:`micro.hydro`): X^A_11, X^A_12 (JO), pressure moments P, Q, T = int_{S1} p dS over
mu a U, mu a^2 (d.E.d), mu a^2 Edot.  With xi = s - 2, L = ln(1/xi), u = ln(xi):

 index name  definition                 near contact (exact leading terms)
 0     Xm    xi (X11A - X12A)           1/2 + (9/20) xi L + ...
 1     Xp    X11A + X12A                0.6451414 + ...            (regular)
 2     Pm    xi (P11 - P12)             3 pi - (9 pi/5) xi L + ...
 3     Pp    P11 + P12                  -1.950674 + ...            (regular)
 4     Qp    xi (Q11 + Q12)             -3 pi + (9 pi/5) xi L + ...
 5     Qm    Q11 - Q12                  5.349250 + ...             (regular)
 6     Tp    xi (T11 + T12)             -pi + (21 pi/10) xi L + ...
 7     Tm    T11 - T12                  -1.212975 + ...            (regular)
 8     Wn    W (1 + xi) / xi            (3/2) L + 3.015 + ...      (W: relative-velocity function)

Each is an analytic, O(1)-conditioned function of u on the whole range, which is what makes a
uniform-in-u table accurate from contact to far field.  Lubrication forms below the table use
the exact first two singular coefficients (sections 3.3, 4.4-4.5, 5.3 of the research note;
re-derived there by lubrication bookkeeping) and least-squares fitted higher terms:

 singular  g = G1 + G2 xi L + c0 xi + c1 xi^2 L + c2 xi^2 + c3 xi^3 L^2 + c4 xi^3 L
 regular   g = c0 + c1 xi L + c2 xi + c3 xi^2 L^2 + c4 xi^2 L + c5 xi^2
"""

from __future__ import annotations

import math

import numpy as np

NAMES = ("Xm", "Xp", "Pm", "Pp", "Qp", "Qm", "Tp", "Tm", "Wn")
NB = len(NAMES)
PI = math.pi
# exact singular coefficients (G1, G2) of the singular combinations; None for regular ones
SINGULAR = {
    "Xm": (0.5, 9.0 / 20.0),
    "Pm": (3 * PI, -9 * PI / 5),
    "Qp": (-3 * PI, 9 * PI / 5),
    "Tp": (-PI, 21 * PI / 10),
}
NFIT = 6  # coefficient slots per basis function in the lubrication table


def basis_from_raw(xi: np.ndarray, raw: dict[str, np.ndarray]) -> np.ndarray:
    """Raw solver values (X11A, X12A, P11, ... T12) -> basis array of shape (NB-1, n) (no Wn)."""
    xi = np.asarray(xi, dtype=float)
    out = np.empty((NB - 1, xi.size))
    out[0] = xi * (raw["X11A"] - raw["X12A"])
    out[1] = raw["X11A"] + raw["X12A"]
    out[2] = xi * (raw["P11"] - raw["P12"])
    out[3] = raw["P11"] + raw["P12"]
    out[4] = xi * (raw["Q11"] + raw["Q12"])
    out[5] = raw["Q11"] - raw["Q12"]
    out[6] = xi * (raw["T11"] + raw["T12"])
    out[7] = raw["T11"] - raw["T12"]
    return out


def wn_from_basis(xi, Xm, Pm):
    """W (1+xi)/xi from the basis: W = 1 - G (P11 - P12) / (3 pi s), G (P11-P12) = Pm/Xm.

    Computed as [1 - Pm/(3 pi s Xm)] (1+xi)/xi; callers wanting full accuracy near contact
    should use values of Pm/Xm accurate to ~1e-12 (solver, lubrication forms).
    """
    s = 2.0 + xi
    return (1.0 - Pm / (3 * PI * s * Xm)) * (1.0 + xi) / xi


def lub_design(xi: np.ndarray, singular: bool) -> tuple[np.ndarray, np.ndarray]:
    """Design matrix of the fitted lubrication terms and its u-derivative (xi d/dxi)."""
    xi = np.asarray(xi, dtype=float)
    L = -np.log(xi)
    if singular:
        cols = [xi, xi**2 * L, xi**2, xi**3 * L**2, xi**3 * L]
        # xi d/dxi of each (dL/dxi = -1/xi)
        dcols = [xi, xi**2 * (2 * L - 1), 2 * xi**2, xi**3 * (3 * L**2 - 2 * L),
                 xi**3 * (3 * L - 1)]
    else:
        cols = [np.ones_like(xi), xi * L, xi, xi**2 * L**2, xi**2 * L, xi**2]
        dcols = [np.zeros_like(xi), xi * (L - 1), xi, xi**2 * (2 * L**2 - 2 * L),
                 xi**2 * (2 * L - 1), 2 * xi**2]
    return np.array(cols).T, np.array(dcols).T


def lub_eval(name: str, coef: np.ndarray, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lubrication form of basis function ``name``: (value, d value / du) at xi."""
    xi = np.asarray(xi, dtype=float)
    if name in SINGULAR:
        G1, G2 = SINGULAR[name]
        L = -np.log(xi)
        A, dA = lub_design(xi, True)
        v = G1 + G2 * xi * L + A @ coef[:5]
        dv = G2 * xi * (L - 1) + dA @ coef[:5]
    else:
        A, dA = lub_design(xi, False)
        v = A @ coef[:6]
        dv = dA @ coef[:6]
    return v, dv


def fit_lubrication(name: str, xi: np.ndarray, g: np.ndarray) -> np.ndarray:
    """Least-squares coefficients (length NFIT, zero padded) of the lubrication form."""
    xi = np.asarray(xi, dtype=float)
    if name in SINGULAR:
        G1, G2 = SINGULAR[name]
        y = g - G1 - G2 * xi * (-np.log(xi))
        A, _ = lub_design(xi, True)
    else:
        y = g
        A, _ = lub_design(xi, False)
    scale = np.max(np.abs(A), axis=0)
    c, *_ = np.linalg.lstsq(A / scale, y, rcond=None)
    c = c / scale
    out = np.zeros(NFIT)
    out[: c.size] = c
    return out
