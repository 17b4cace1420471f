"""Numba evaluation kernel of the two-sphere tables, and its plain-NumPy reference.

Both take xi = s - 2 (float64 array, all > 0, validated by the caller) and the arrays of a loaded
table
(:class:`micro.hydro._table.Table`) and return ``(vals, ders)`` of shape (NOUT, n): the functions
listed in :data:`OUT_NAMES` and their derivatives d/ds (NaN for ``W_thesis``).  Three regions:
lubrication forms for xi < xi_min, cubic Hermite interpolation in u = ln(xi) of the basis
functions of :mod:`micro.hydro._basis` for xi_min <= xi <= s_max - 2, and the far-field
Jeffrey-Onishi series for s > s_max.  Normalisations are documented in :mod:`micro.hydro`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

OUT_NAMES = ("G", "x11a", "x12a", "X11A", "X12A", "X11P", "X12P", "X11Q", "X12Q", "T11Q",
             "T12Q", "W", "brownian_pressure", "W_thesis", "XPxa_self", "XPxa_cross", "H", "y11a",
             "y12a", "W_minus_1")
NOUT = len(OUT_NAMES)
PI = math.pi
_G1 = np.array([0.5, 0.0, 3 * PI, 0.0, -3 * PI, 0.0, -PI, 0.0])
_G2 = np.array([9.0 / 20.0, 0.0, -9 * PI / 5, 0.0, 9 * PI / 5, 0.0, 21 * PI / 10, 0.0])
_SING = np.array([True, False, True, False, True, False, True, False])
# table rows (basis functions, see _basis.NAMES) each output needs
ROWS_NEEDED = {
    "G": (0,), "x11a": (0, 1), "x12a": (0, 1), "X11A": (0, 1), "X12A": (0, 1),
    "X11P": (2, 3), "X12P": (2, 3), "X11Q": (4, 5), "X12Q": (4, 5), "T11Q": (6, 7),
    "T12Q": (6, 7), "W": (8, 11), "brownian_pressure": (8, 11), "W_thesis": (8, 11),
    "XPxa_self": (0, 1, 2, 3), "XPxa_cross": (0, 1, 2, 3), "H": (10,), "y11a": (9, 10),
    "y12a": (9, 10), "W_minus_1": (8, 11),
}


_ROWS = np.zeros((NOUT, 12), dtype=np.bool_)
for _k, _name in enumerate(OUT_NAMES):
    for _r in ROWS_NEEDED[_name]:
        _ROWS[_k, _r] = True
_F4 = 1.0 / (4.0 * PI)
_F8 = 1.0 / (8.0 * PI)
_T8 = 3.0 / (8.0 * PI)
TRANS_LOGS = np.array([2 * PI, 2 * PI, 2 * PI, 0.0, 0.0, 6 * PI / 5])


@njit(cache=True, inline="always", error_model="numpy")
def _assemble(s, Xd, dXd, Xs, dXs, Pd, dPd, Ps, dPs, Qs, dQs, Qd, dQd, Ts, dTs, Td, dTd,
              W, dW, Wm1, Wth, PdG, dPdG, Ys, dYs, Hm, dHm, lv, ld):
    """Physical outputs and d/ds from the raw sums/differences (see module docstring)."""
    G = 1.0 / Xd
    dG = -dXd * G * G
    xs = 1.0 / Xs
    dxs = -dXs * xs * xs
    f4 = _F4
    f8 = _F8
    t8 = _T8
    lv[0] = G
    ld[0] = dG
    lv[1] = 0.5 * (xs + G)
    ld[1] = 0.5 * (dxs + dG)
    lv[2] = 0.5 * (xs - G)
    ld[2] = 0.5 * (dxs - dG)
    lv[3] = 0.5 * (Xs + Xd)
    ld[3] = 0.5 * (dXs + dXd)
    lv[4] = 0.5 * (Xs - Xd)
    ld[4] = 0.5 * (dXs - dXd)
    lv[5] = 0.5 * (Ps + Pd) * f4
    ld[5] = 0.5 * (dPs + dPd) * f4
    lv[6] = 0.5 * (Ps - Pd) * f4
    ld[6] = 0.5 * (dPs - dPd) * f4
    lv[7] = -0.5 * (Qs + Qd) * f8
    ld[7] = -0.5 * (dQs + dQd) * f8
    lv[8] = -0.5 * (Qs - Qd) * f8
    ld[8] = -0.5 * (dQs - dQd) * f8
    lv[9] = -0.5 * (Ts + Td) * t8
    ld[9] = -0.5 * (dTs + dTd) * t8
    lv[10] = -0.5 * (Ts - Td) * t8
    ld[10] = -0.5 * (dTs - dTd) * t8
    lv[11] = W
    ld[11] = dW
    lv[12] = -0.5 * s * Wm1
    ld[12] = -0.5 * Wm1 - 0.5 * s * dW
    lv[13] = Wth
    ld[13] = np.nan
    lv[19] = Wm1
    ld[19] = dW
    # X^P x^a combinations without cancellation: self = (Ps' xs + Pd' G)/2, cross = (...-...)/2
    # (PdG = (P11 - P12) G and its derivative come from the caller: d/ds of the product
    # cancels at O(1/xi) near contact and is evaluated from the smooth basis instead)
    lv[14] = 0.5 * (Ps * xs + PdG) * f4
    ld[14] = 0.5 * (dPs * xs + Ps * dxs + dPdG) * f4
    lv[15] = 0.5 * (Ps * xs - PdG) * f4
    ld[15] = 0.5 * (dPs * xs + Ps * dxs - dPdG) * f4
    lv[16] = Hm
    ld[16] = dHm
    lv[17] = 0.5 * (Ys + Hm)
    ld[17] = 0.5 * (dYs + dHm)
    lv[18] = 0.5 * (Ys - Hm)
    ld[18] = 0.5 * (dYs - dHm)


# the far-field branch (s > s_max = 20): the series terms behave like (2/s)^j, so 20 terms give
# 1e-19 relative truncation at s = 20
N_FAR = 20


@njit(cache=True, inline="always", error_model="numpy")
def _horner(x, c):
    """sum_j c_j x^j and its x-derivative."""
    v = 0.0
    dv = 0.0
    for jj in range(c.size - 1, -1, -1):
        dv = dv * x + v
        v = v * x + c[jj]
    return v, dv


@njit(cache=True, error_model="numpy")
def _signed(c, sign):
    n = min(c.size, N_FAR)
    out = np.empty(n)
    for jj in range(n):
        out[jj] = c[jj] if (jj % 2 == 0 or sign > 0) else -c[jj]
    return out



@njit(cache=True, inline="always", error_model="numpy")
def _mob(a, da, b, db, c, dc):
    det = a * c - b * b
    ddet = da * c + a * dc - 2 * b * db
    return 6 * PI * c / det, 6 * PI * (dc / det - c * ddet / (det * det))


@njit(cache=True, error_model="numpy")
def _lub_basis(xi, lub, lubt, g, gu, ent, dent):
    L = -math.log(xi)
    for b in range(8):
        c = lub[b]
        if _SING[b]:
            v = (_G1[b] + _G2[b] * xi * L + c[0] * xi + c[1] * xi * xi * L + c[2] * xi * xi
                 + c[3] * xi**3 * L * L + c[4] * xi**3 * L)
            dv = (_G2[b] * xi * (L - 1.0) + c[0] * xi + c[1] * xi * xi * (2 * L - 1.0)
                  + 2 * c[2] * xi * xi + c[3] * xi**3 * (3 * L * L - 2 * L)
                  + c[4] * xi**3 * (3 * L - 1.0))
        else:
            v = (c[0] + c[1] * xi * L + c[2] * xi + c[3] * xi * xi * L * L
                 + c[4] * xi * xi * L + c[5] * xi * xi)
            dv = (c[1] * xi * (L - 1.0) + c[2] * xi + c[3] * xi * xi * (2 * L * L - 2 * L)
                  + c[4] * xi * xi * (2 * L - 1.0) + 2 * c[5] * xi * xi)
        g[b] = v
        gu[b] = dv
    s = 2.0 + xi
    R = g[2] / (3.0 * PI * s * g[0])
    Ru = R * (gu[2] / g[2] - gu[0] / g[0] - xi / s)
    g[8] = (1.0 - R) * (1.0 + xi) / xi
    gu[8] = -Ru * (1.0 + xi) / xi - (1.0 - R) / xi
    g[11] = R * s**3 / 8.0
    gu[11] = (Ru * s**3 + 3.0 * R * s * s * xi) / 8.0
    for b in range(6):
        c = lubt[b]
        v = (c[0] + c[1] * xi * L + c[2] * xi + c[3] * xi * xi * L * L
             + c[4] * xi * xi * L + c[5] * xi * xi)
        dv = (c[1] * xi * (L - 1.0) + c[2] * xi + c[3] * xi * xi * (2 * L * L - 2 * L)
              + c[4] * xi * xi * (2 * L - 1.0) + 2 * c[5] * xi * xi)
        v += TRANS_LOGS[b] * L
        dv -= TRANS_LOGS[b]
        ent[b] = v
        dent[b] = dv
    g[10], gu[10] = _mob(ent[0], dent[0], ent[1], dent[1], ent[2], dent[2])
    g[9], gu[9] = _mob(ent[3], dent[3], ent[4], dent[4], ent[5], dent[5])


@njit(cache=True, error_model="numpy")
def _eval_chunk(j0, j1, xi_arr, u0, h, tv, td, lub, lubt, s_max, xi_min, farA, farM, farE,
                farxa, fary, farw, sel, want_der, vals, ders, need):
    # tv, td: table values / u-derivatives, shape (n_table, n_basis) (point-major, so that one
    # evaluation touches two adjacent rows: the table does not fit in L2 and is accessed at random)
    nb = tv.shape[1]
    ntab = tv.shape[0]
    nsel = sel.size
    lv = np.empty(NOUT)
    ld = np.empty(NOUT)
    g = np.ones(nb)  # rows not needed stay at 1 (harmless in the assembly)
    gu = np.ones(nb)
    ent = np.empty(6)
    dent = np.empty(6)
    cXd = _signed(farxa, 1.0)
    cXs = _signed(farxa, -1.0)
    cPd = _signed(farA, 1.0)
    cPs = _signed(farA, -1.0)
    cQs = _signed(farM, 1.0)
    cQd = _signed(farM, -1.0)
    cTs = _signed(farE, 1.0)
    cTd = _signed(farE, -1.0)
    cW = _signed(farw, 1.0)
    for j in range(j0, j1):
        xi = xi_arr[j]
        s = 2.0 + xi
        if s > s_max:
            x = 1.0 / s
            v, dv = _horner(0.5 * x, cXd)
            Xd, dXd = v, -0.5 * dv * x * x
            v, dv = _horner(0.5 * x, cXs)
            Xs, dXs = v, -0.5 * dv * x * x
            v, dv = _horner(x, cPd)
            Pd, dPd = 6 * PI * v, -6 * PI * dv * x * x
            v, dv = _horner(x, cPs)
            Ps, dPs = -6 * PI * v, 6 * PI * dv * x * x
            v, dv = _horner(x, cQs)
            Qs, dQs = -20 * PI * v, 20 * PI * dv * x * x
            v, dv = _horner(x, cQd)
            Qd, dQd = -20 * PI * v, 20 * PI * dv * x * x
            v, dv = _horner(x, cTs)
            Ts, dTs = 8 * PI / 3 * v, -8 * PI / 3 * dv * x * x
            v, dv = _horner(x, cTd)
            Td, dTd = 8 * PI / 3 * v, -8 * PI / 3 * dv * x * x
            # W - 1 = -2 x^3 q(x), W_thesis = 2 x^4 q'(x) (series of the table file's far_w)
            q, dq = _horner(x, cW)
            Wm1 = -2.0 * x**3 * q
            W = 1.0 + Wm1
            dW = 2.0 * x**4 * (3.0 * q + x * dq)
            Wth = 2.0 * x**4 * dq
            PdG = Pd / Xd
            dPdG = PdG * (dPd / Pd - dXd / Xd)
            x6 = x**6
            y11 = 1.0 + fary[0] * x6 + fary[1] * x6 * x * x
            dy11 = -(6 * fary[0] * x6 + 8 * fary[1] * x6 * x * x) * x
            y12 = fary[2] * x + fary[3] * x**3 + fary[4] * x6 * x
            dy12 = -(fary[2] * x + 3 * fary[3] * x**3 + 7 * fary[4] * x6 * x) * x
            Ys, dYs = y11 + y12, dy11 + dy12
            Hm, dHm = y11 - y12, dy11 - dy12
        else:
            if xi < xi_min:
                _lub_basis(xi, lub, lubt, g, gu, ent, dent)
            else:
                t = (math.log(xi) - u0) / h
                i = int(math.floor(t))
                if i < 0:
                    i = 0
                if i > ntab - 2:
                    i = ntab - 2
                tau = t - i
                t2 = tau * tau
                t3 = t2 * tau
                h00 = 2 * t3 - 3 * t2 + 1
                h10 = (t3 - 2 * t2 + tau) * h
                h01 = -2 * t3 + 3 * t2
                h11 = (t3 - t2) * h
                d00 = (6 * t2 - 6 * tau) / h
                d10 = 3 * t2 - 4 * tau + 1
                d01 = (-6 * t2 + 6 * tau) / h
                d11 = 3 * t2 - 2 * tau
                for b in range(nb):
                    if not need[b]:
                        continue
                    a0 = tv[i, b]
                    a1 = tv[i + 1, b]
                    b0 = td[i, b]
                    b1 = td[i + 1, b]
                    g[b] = h00 * a0 + h10 * b0 + h01 * a1 + h11 * b1
                    gu[b] = d00 * a0 + d10 * b0 + d01 * a1 + d11 * b1
            ixi = 1.0 / xi
            Xd, dXd = g[0] * ixi, (gu[0] - g[0]) * ixi * ixi
            Xs, dXs = g[1], gu[1] * ixi
            Pd, dPd = g[2] * ixi, (gu[2] - g[2]) * ixi * ixi
            Ps, dPs = g[3], gu[3] * ixi
            Qs, dQs = g[4] * ixi, (gu[4] - g[4]) * ixi * ixi
            Qd, dQd = g[5], gu[5] * ixi
            Ts, dTs = g[6] * ixi, (gu[6] - g[6]) * ixi * ixi
            Td, dTd = g[7], gu[7] * ixi
            if s < 3.0:
                i1 = 1.0 / (1.0 + xi)
                W = g[8] * xi * i1
                dW = (gu[8] + g[8] * i1) * i1
                Wm1 = W - 1.0
                Wth = 3.0 * Wm1 + s * dW
            else:
                i1 = 1.0 / s
                i3 = i1 * i1 * i1
                Wm1 = -8.0 * g[11] * i3
                W = 1.0 + Wm1
                dW = -8.0 * gu[11] * ixi * i3 + 24.0 * g[11] * i3 * i1
                Wth = -8.0 * gu[11] * ixi * i1 * i1
            ig0 = 1.0 / g[0]
            PdG = g[2] * ig0
            dPdG = (gu[2] - g[2] * gu[0] * ig0) * ig0 * ixi
            Ys, dYs = g[9], gu[9] * ixi
            Hm, dHm = g[10], gu[10] * ixi
        _assemble(s, Xd, dXd, Xs, dXs, Pd, dPd, Ps, dPs, Qs, dQs, Qd, dQd, Ts, dTs, Td, dTd,
                  W, dW, Wm1, Wth, PdG, dPdG, Ys, dYs, Hm, dHm, lv, ld)
        for r in range(nsel):
            vals[r, j] = lv[sel[r]]
        if want_der:
            for r in range(nsel):
                ders[r, j] = ld[sel[r]]


CHUNK = 8192


@njit(cache=True, parallel=True, error_model="numpy")
def eval_kernel(xi_arr, u0, h, tv, td, lub, lubt, s_max, xi_min, farA, farM, farE, farxa,
                fary, farw, sel, want_der):
    """Outputs ``sel`` (int64 indices into OUT_NAMES) at xi; derivatives only if ``want_der``.

    Parallel over chunks of CHUNK points (numba threads; NUMBA_NUM_THREADS=1 for serial).
    """
    n = xi_arr.size
    nsel = sel.size
    vals = np.empty((nsel, n))
    ders = np.empty((nsel if want_der else 0, n))
    nchunk = (n + CHUNK - 1) // CHUNK
    nb = tv.shape[1]
    need = np.zeros(nb, dtype=np.bool_)
    for k in range(nsel):
        for r in range(nb):
            if _ROWS[sel[k], r]:
                need[r] = True
    for c in prange(nchunk):
        j0 = c * CHUNK
        j1 = min(n, j0 + CHUNK)
        _eval_chunk(j0, j1, xi_arr, u0, h, tv, td, lub, lubt, s_max, xi_min, farA, farM, farE,
                    farxa, fary, farw, sel, want_der, vals, ders, need)
    return vals, ders


# ----------------------------------------------------------------------------------------
# NumPy reference (same algorithm, vectorised; used by the tests to check the numba kernel)


def _series_np(x, c, sign):
    c = c[:N_FAR]
    j = np.arange(c.size)
    cj = c * sign**j
    v = np.polynomial.polynomial.polyval(x, cj)
    dv = np.polynomial.polynomial.polyval(x, (cj * j)[1:])
    return v, dv


def eval_reference(xi_arr, u0, h, tv, td, lub, lubt, s_max, xi_min, farA, farM, farE, farxa,
                   fary, farw):
    from . import _basis

    tv, td = tv.T, td.T  # back to (n_basis, n_table)
    xi = np.asarray(xi_arr, dtype=float)
    s = 2.0 + xi
    n = s.size
    nb = tv.shape[0]
    g = np.full((nb, n), np.nan)
    gu = np.full((nb, n), np.nan)
    low = xi < xi_min
    far = s > s_max
    mid = ~low & ~far
    if low.any():
        xl = xi[low]
        for b, name in enumerate(_basis.NAMES[:8]):
            g[b, low], gu[b, low] = _basis.lub_eval(name, lub[b], xl)
        tr = [_basis.trans_eval(nm, lubt[b], xl) for b, nm in enumerate(_basis.TRANS_NAMES)]
        g[10, low], gu[10, low] = _basis.mobility_from_block(*tr[0], *tr[1], *tr[2])
        g[9, low], gu[9, low] = _basis.mobility_from_block(*tr[3], *tr[4], *tr[5])
        sl = 2.0 + xl
        R = g[2, low] / (3 * PI * sl * g[0, low])
        Ru = R * (gu[2, low] / g[2, low] - gu[0, low] / g[0, low] - xl / sl)
        g[8, low] = (1 - R) * (1 + xl) / xl
        gu[8, low] = -Ru * (1 + xl) / xl - (1 - R) / xl
        g[11, low] = R * sl**3 / 8
        gu[11, low] = (Ru * sl**3 + 3 * R * sl**2 * xl) / 8
    if mid.any():
        t = (np.log(xi[mid]) - u0) / h
        i = np.clip(np.floor(t).astype(int), 0, tv.shape[1] - 2)
        tau = t - i
        h00 = 2 * tau**3 - 3 * tau**2 + 1
        h10 = (tau**3 - 2 * tau**2 + tau) * h
        h01 = -2 * tau**3 + 3 * tau**2
        h11 = (tau**3 - tau**2) * h
        g[:, mid] = h00 * tv[:, i] + h10 * td[:, i] + h01 * tv[:, i + 1] + h11 * td[:, i + 1]
        gu[:, mid] = ((6 * tau**2 - 6 * tau) / h * tv[:, i] + (3 * tau**2 - 4 * tau + 1)
                      * td[:, i] + (-6 * tau**2 + 6 * tau) / h * tv[:, i + 1]
                      + (3 * tau**2 - 2 * tau) * td[:, i + 1])
    with np.errstate(divide="ignore", invalid="ignore"):
        ixi = 1.0 / xi
        raw = {
            "Xd": (g[0] * ixi, (gu[0] - g[0]) * ixi**2), "Xs": (g[1], gu[1] * ixi),
            "Pd": (g[2] * ixi, (gu[2] - g[2]) * ixi**2), "Ps": (g[3], gu[3] * ixi),
            "Qs": (g[4] * ixi, (gu[4] - g[4]) * ixi**2), "Qd": (g[5], gu[5] * ixi),
            "Ts": (g[6] * ixi, (gu[6] - g[6]) * ixi**2), "Td": (g[7], gu[7] * ixi),
            "W": (g[8] * xi / (1 + xi), gu[8] / (1 + xi) + g[8] / (1 + xi) ** 2),
        }
        wm1 = raw["W"][0] - 1
        wth = 3 * wm1 + s * raw["W"][1]
        big = s >= 3.0
        wm1 = np.where(big, -8 * g[11] / s**3, wm1)
        raw["W"] = (np.where(big, 1 + wm1, raw["W"][0]),
                    np.where(big, -8 * gu[11] * ixi / s**3 + 24 * g[11] / s**4, raw["W"][1]))
        raw["Wm1"] = (wm1, raw["W"][1])
        raw["Wth"] = (np.where(big, -8 * gu[11] * ixi / s**2, wth), raw["W"][1])
        pdg = g[2] / g[0]
        raw["PdG"] = (pdg, pdg * (gu[2] / g[2] - gu[0] / g[0]) * ixi)
        raw["Ys"] = (g[9], gu[9] * ixi)
        raw["Hm"] = (g[10], gu[10] * ixi)
    raw = {k: (np.array(v[0]), np.array(v[1])) for k, v in raw.items()}
    if far.any():
        x = 1.0 / s[far]
        x2 = x * x
        for key, c, half, sgn, pref in (("Xd", farxa, True, 1.0, 1.0),
                                        ("Xs", farxa, True, -1.0, 1.0),
                                        ("Pd", farA, False, 1.0, 6 * PI),
                                        ("Ps", farA, False, -1.0, -6 * PI),
                                        ("Qs", farM, False, 1.0, -20 * PI),
                                        ("Qd", farM, False, -1.0, -20 * PI),
                                        ("Ts", farE, False, 1.0, 8 * PI / 3),
                                        ("Td", farE, False, -1.0, 8 * PI / 3)):
            xx = 0.5 * x if half else x
            v, dv = _series_np(xx, c, sgn)
            raw[key][0][far] = pref * v
            raw[key][1][far] = -pref * dv * x2 * (0.5 if half else 1.0)
        Pd, dPd = raw["Pd"][0][far], raw["Pd"][1][far]
        Xd, dXd = raw["Xd"][0][far], raw["Xd"][1][far]
        q, dq = _series_np(x, farw, 1.0)
        raw["Wm1"][0][far] = -2 * x**3 * q
        raw["W"][0][far] = 1 - 2 * x**3 * q
        raw["W"][1][far] = 2 * x**4 * (3 * q + x * dq)
        raw["Wth"][0][far] = 2 * x**4 * dq
        raw["PdG"][0][far] = Pd / Xd
        raw["PdG"][1][far] = Pd / Xd * (dPd / Pd - dXd / Xd)
        y11 = 1 + fary[0] * x**6 + fary[1] * x**8
        dy11 = -(6 * fary[0] * x**6 + 8 * fary[1] * x**8) * x
        y12 = fary[2] * x + fary[3] * x**3 + fary[4] * x**7
        dy12 = -(fary[2] * x + 3 * fary[3] * x**3 + 7 * fary[4] * x**7) * x
        raw["Ys"][0][far], raw["Ys"][1][far] = y11 + y12, dy11 + dy12
        raw["Hm"][0][far], raw["Hm"][1][far] = y11 - y12, dy11 - dy12
    (Xd, dXd), (Xs, dXs) = raw["Xd"], raw["Xs"]
    (Pd, dPd), (Ps, dPs) = raw["Pd"], raw["Ps"]
    (Qs, dQs), (Qd, dQd) = raw["Qs"], raw["Qd"]
    (Ts, dTs), (Td, dTd) = raw["Ts"], raw["Td"]
    W, dW = raw["W"]
    Wm1 = raw["Wm1"][0]
    Wth = raw["Wth"][0]
    G, dG = 1 / Xd, -dXd / Xd**2
    xs, dxs = 1 / Xs, -dXs / Xs**2
    f4, f8, t8 = 1 / (4 * PI), 1 / (8 * PI), 3 / (8 * PI)
    PdG, dPdG = raw["PdG"]
    Ys, dYs = raw["Ys"]
    Hm, dHm = raw["Hm"]
    vals = np.array([G, (xs + G) / 2, (xs - G) / 2, (Xs + Xd) / 2, (Xs - Xd) / 2,
                     (Ps + Pd) / 2 * f4, (Ps - Pd) / 2 * f4, -(Qs + Qd) / 2 * f8,
                     -(Qs - Qd) / 2 * f8, -(Ts + Td) / 2 * t8, -(Ts - Td) / 2 * t8, W,
                     -s / 2 * Wm1, Wth, (Ps * xs + PdG) / 2 * f4,
                     (Ps * xs - PdG) / 2 * f4, Hm, (Ys + Hm) / 2, (Ys - Hm) / 2, Wm1])
    ders = np.array([dG, (dxs + dG) / 2, (dxs - dG) / 2, (dXs + dXd) / 2, (dXs - dXd) / 2,
                     (dPs + dPd) / 2 * f4, (dPs - dPd) / 2 * f4, -(dQs + dQd) / 2 * f8,
                     -(dQs - dQd) / 2 * f8, -(dTs + dTd) / 2 * t8, -(dTs - dTd) / 2 * t8, dW,
                     -Wm1 / 2 - s / 2 * dW, np.full(n, np.nan),
                     (dPs * xs + Ps * dxs + dPdG) / 2 * f4,
                     (dPs * xs + Ps * dxs - dPdG) / 2 * f4, dHm, (dYs + dHm) / 2,
                     (dYs - dHm) / 2, dW])
    return vals, ders
