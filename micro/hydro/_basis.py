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
 9     Ys    y11a + y12a                regular (pair translating together, torque-free)
 10    Hm    H = y11a - y12a            H0 + O(1/L): from the ln-singular 2x2 resistance
 11    Vm    (1 - W) s^3 / 8            1 + ... ; 1/4 + (5/4) s^-3 far away (W - 1 and the
                                        divergence W_thesis = -8 s^-2 dVm/ds without the
                                        cancellation of 3 (W - 1) + s W' at large s)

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

NAMES = ("Xm", "Xp", "Pm", "Pp", "Qp", "Qm", "Tp", "Tm", "Wn", "Ys", "Hm", "Vm")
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
    """Raw solver values (X11A, X12A, P11, ... T12) -> basis rows 0..7, shape (8, n)."""
    xi = np.asarray(xi, dtype=float)
    out = np.empty((8, xi.size))
    out[0] = xi * (raw["X11A"] - raw["X12A"])
    out[1] = raw["X11A"] + raw["X12A"]
    out[2] = xi * (raw["P11"] - raw["P12"])
    out[3] = raw["P11"] + raw["P12"]
    out[4] = xi * (raw["Q11"] + raw["Q12"])
    out[5] = raw["Q11"] - raw["Q12"]
    out[6] = xi * (raw["T11"] + raw["T12"])
    out[7] = raw["T11"] - raw["T12"]
    return out


def vm_from_basis(xi, Xm, Pm):
    """(1 - W) s^3 / 8 = Pm s^2 / (24 pi Xm) (no cancellation anywhere)."""
    s = 2.0 + xi
    return Pm * s * s / (24 * PI * Xm)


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


# ---------------------------------------------------------------------------------------------
# transverse problem: 2x2 resistance blocks of the mirror subspaces (see _lamb.solve_transverse)
# "-": U2 = -U1, Omega2 = Omega1 (relative sliding 2(U + a Omega) at the gap): every entry has
#      the same logarithmic term 2 pi ln(1/xi) (lubrication: Y^A_11 - Y^A_12 ~ (1/3) L and
#      Y^C_11 + Y^C_12 ~ (1/4) L, rank-one singular part); "+" (U2 = U1, Omega2 = -Omega1):
#      only the torque-rotation entry is singular, 8 pi (Y^C_11 - Y^C_12) ~ (6 pi/5) L (JO 1984:
#      1/5 - 1/20).  Coefficients confirmed by free fits to the solver (to 1e-7).
TRANS_NAMES = ("Rm_FU", "Rm_FO", "Rm_LO", "Rp_FU", "Rp_FO", "Rp_LO")
TRANS_LOGS = (2 * PI, 2 * PI, 2 * PI, 0.0, 0.0, 6 * PI / 5)


def trans_design(xi):
    """Regular design matrix [1, xi L, xi, xi^2 L^2, xi^2 L, xi^2] and its u-derivative."""
    return lub_design(xi, False)


def fit_transverse(name: str, xi: np.ndarray, v: np.ndarray) -> np.ndarray:
    xi = np.asarray(xi, dtype=float)
    y = v - TRANS_LOGS[TRANS_NAMES.index(name)] * -np.log(xi)
    A, _ = trans_design(xi)
    scale = np.max(np.abs(A), axis=0)
    c, *_ = np.linalg.lstsq(A / scale, y, rcond=None)
    return c / scale


def trans_eval(name: str, coef: np.ndarray, xi: np.ndarray):
    """Lubrication form of a transverse resistance entry: (value, d/du)."""
    A, dA = trans_design(xi)
    v = A @ coef
    dv = dA @ coef
    k = TRANS_LOGS[TRANS_NAMES.index(name)]
    return v + k * -np.log(xi), dv - k


def mobility_from_block(a, da, b, db, c, dc):
    """6 pi (R^-1)_00 of [[a, b], [b, c]] and its derivative (same variable as da, db, dc)."""
    det = a * c - b * b
    ddet = da * c + a * dc - 2 * b * db
    m = 6 * PI * c / det
    dm = 6 * PI * (dc / det - c * ddet / det**2)
    return m, dm
