"""Jeffrey-Onishi (1984) twin-multipole recurrence for two equal spheres (lambda = 1).

P[n, p, q] is the coefficient of sphere 1's degree-n Lamb pressure harmonic at order
(a1/r)^p (a2/r)^q (JO notation; each reflection swaps the roles of p and q), V the companion
potential coefficient.  With C(n, k) the binomial coefficient, for p + q >= 1:

    P[n,p,q] = sum_{s=1}^{q} C(n+s, n) [ n(2n+1)(2ns-n-s+2) / (2(n+1)(2s-1)(n+s)) P[s, q-s, p-n+1]
                                       - n(2n-1)/(2(n+1)) P[s, q-s, p-n-1] ]
             - sum_{s=s0}^{q} C(n+s, n) n(4n^2-1) / (2(n+1)(2s+1)) V[s, q-s-2, p-n+1]
    V[n,p,q] = P[n,p,q] - 2n/((n+1)(2n+3)) sum_{s=1}^{q} C(n+s, n) P[s, q-s, p-n-1]

(entries with a negative index vanish).  Three families differ in their start values:

* ``"A"`` (translation, X^A and pressure moments P): P[n,0,0] = V[n,0,0] = delta_{1n}, s0 = 1;
* ``"M"`` (axisymmetric strain, X^M and pressure moments Q): delta_{2n}, s0 = 1;
* ``"E"`` (uniform expansion, pressure moments T): all P[n,0,0] = V[n,0,0] = 0 (n >= 1), the
  degree-0 source potential V[0,0,0] = 1 and s0 = 0 (the source reflects only through V).

The recurrence is re-derived in Townsend (2023, Phys. Fluids 35 127126, eqs 5-9) for X^A; the
E-family extension and the mapping of the coefficients onto pressure moments are those of the
project's research note (``two-sphere-functions.md`` sections 4.3, 5.2), verified here against
an independent Lamb-solution solver (:mod:`micro.hydro._lamb`).

The pressure moment of sphere 1 is 4 pi a^2 times the pressure of sphere 2's singularities at
x1 (mean-value theorem), which collapses onto the sums Pi[n, k] = sum_{p+q=k} P[n,p,q]:
c_j = sum_{n=1}^{j-1} Pi[n, j-1-n].  Then (a = mu = 1, s = r/a)

    X^A_11 = sum_k f_{2k} (2s)^{-2k},  X^A_12 = -sum_k f_{2k+1} (2s)^{-2k-1},
    f_k = 2^k sum_q P[1, k-q, q];
    P11 = 6 pi sum_{j odd} c^A_j s^-j,   P12 = -6 pi sum_{j even} c^A_j s^-j,
    Q11 = -20 pi sum_{j even} c^M_j s^-j, Q12 = -20 pi sum_{j odd} c^M_j s^-j,
    T11 = (8 pi / 3) sum_{j even} c^E_j s^-j, T12 = (8 pi / 3) sum_{j odd} c^E_j s^-j,

with P, Q, T the pressure moments int_{S1} p dS in units mu a U, mu a^2 (d.E.d), mu a^2 Edot
(see :mod:`micro.hydro` for the definitions).  Two implementations: a numba kernel in float64
(orders up to a few hundred) and an exact rational one (:func:`coefficients_exact`, orders up to
~25) used for the far-field rationals and the tests.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache
from math import comb

import numpy as np

try:  # numba is a hard dependency of the project, but keep the module importable without it
    from numba import njit
except ImportError:  # pragma: no cover
    def njit(*args, **kwargs):
        def deco(f):
            return f
        return deco if not (len(args) == 1 and callable(args[0])) else args[0]

FAMILIES = ("A", "M", "E")


@njit(cache=True)
def _binom_table(nmax):
    c = np.zeros((nmax + 1, nmax + 1))
    for n in range(nmax + 1):
        c[n, 0] = 1.0
        for k in range(1, n + 1):
            c[n, k] = c[n - 1, k - 1] + c[n - 1, k]
    return c


@njit(cache=True)
def _recurrence_kernel(order, n0, source):
    """Float64 JO recurrence; returns (Pi[n, k], P1[k, q]) with Pi = sum_{p+q=k} P[n,p,q].

    ``n0`` is the degree of the start harmonic (1: A, 2: M), ignored if ``source``.
    Entries with n + p + q > order are not computed (they do not enter c_j for j <= order).
    """
    K = order
    P = np.zeros((K + 2, K + 2, K + 2))
    V = np.zeros((K + 2, K + 2, K + 2))
    C = _binom_table(2 * K + 4)
    s0 = 0 if source else 1
    V0 = np.zeros(K + 2)  # V[0, p, q] only nonzero at (0,0): V0[0] = 1 for the source
    if source:
        V0[0] = 1.0
    else:
        P[n0, 0, 0] = 1.0
        V[n0, 0, 0] = 1.0
    for k in range(1, K + 1):  # k = p + q
        for q in range(0, k + 1):
            p = k - q
            for n in range(1, K + 1 - k):
                acc = 0.0
                accv = 0.0
                for s in range(1, q + 1):
                    cns = C[n + s, n]
                    i1 = p - n + 1
                    if i1 >= 0:
                        acc += cns * n * (2 * n + 1) * (2 * n * s - n - s + 2) / (
                            2.0 * (n + 1) * (2 * s - 1) * (n + s)) * P[s, q - s, i1]
                    i2 = p - n - 1
                    if i2 >= 0:
                        t = cns * P[s, q - s, i2]
                        acc -= n * (2 * n - 1) / (2.0 * (n + 1)) * t
                        accv += t
                for s in range(s0, q - 1):
                    i1 = p - n + 1
                    if i1 >= 0 and q - s - 2 >= 0:
                        if s == 0:
                            vv = V0[0] if (q - 2 == 0 and i1 == 0) else 0.0
                        else:
                            vv = V[s, q - s - 2, i1]
                        acc -= C[n + s, n] * n * (4 * n * n - 1) / (
                            2.0 * (n + 1) * (2 * s + 1)) * vv
                P[n, p, q] = acc
                V[n, p, q] = acc - 2.0 * n / ((n + 1) * (2 * n + 3)) * accv
    Pi = np.zeros((K + 2, K + 2))
    for n in range(1, K + 1):
        for p in range(0, K + 1):
            for q in range(0, K + 1 - p):
                Pi[n, p + q] += P[n, p, q]
    P1 = np.zeros((K + 2, K + 2))
    for k in range(0, K + 1):
        for q in range(0, k + 1):
            P1[k, q] = P[1, k - q, q]
    return Pi, P1


@lru_cache(maxsize=16)
def coefficients(family: str, order: int) -> np.ndarray:
    """Float64 pressure-moment series coefficients c_j (j = 0..order) of a family.

    ``family`` is "A", "M" or "E"; c_j as defined in the module docstring.
    """
    if family not in FAMILIES:
        raise ValueError(f"family must be one of {FAMILIES}, got {family!r}")
    n0 = {"A": 1, "M": 2, "E": 0}[family]
    Pi, _ = _recurrence_kernel(int(order), n0, family == "E")
    c = np.zeros(order + 1)
    for j in range(2, order + 1):
        c[j] = sum(Pi[n, j - 1 - n] for n in range(1, j))
    c.setflags(write=False)
    return c


@lru_cache(maxsize=4)
def xa_coefficients(order: int) -> np.ndarray:
    """f_k (k = 0..order) of X^A for lambda = 1: X11 = sum f_2k (2s)^-2k, X12 = -sum f_2k+1 ..."""
    _, P1 = _recurrence_kernel(int(order) + 1, 1, False)
    f = np.array([2.0**k * P1[k, : k + 1].sum() for k in range(order + 1)])
    f.setflags(write=False)
    return f


def coefficients_exact(family: str, order: int) -> tuple[list[Fraction], list[Fraction]]:
    """Exact rational (c_j, f_k) for j, k <= order (pure Python; order <= ~25 is quick).

    Returns ``(c, f)`` where ``c`` are the pressure-moment coefficients of the family and ``f``
    the sphere-1 degree-1 sums 2^k sum_q P[1,k-q,q] (the X^A coefficients for family "A").
    """
    if family not in FAMILIES:
        raise ValueError(f"family must be one of {FAMILIES}, got {family!r}")
    K = int(order)
    zero = Fraction(0)
    P: dict[tuple[int, int, int], Fraction] = {}
    V: dict[tuple[int, int, int], Fraction] = {}
    if family == "E":
        V[(0, 0, 0)] = Fraction(1)
        s0 = 0
    else:
        n0 = 1 if family == "A" else 2
        P[(n0, 0, 0)] = V[(n0, 0, 0)] = Fraction(1)
        s0 = 1
    for k in range(1, K + 1):
        for q in range(k + 1):
            p = k - q
            for n in range(1, K + 2 - k):
                acc = zero
                accv = zero
                for s in range(1, q + 1):
                    c = comb(n + s, n)
                    if p - n + 1 >= 0:
                        acc += Fraction(c * n * (2 * n + 1) * (2 * n * s - n - s + 2),
                                        2 * (n + 1) * (2 * s - 1) * (n + s)) * P.get(
                            (s, q - s, p - n + 1), zero)
                    if p - n - 1 >= 0:
                        t = c * P.get((s, q - s, p - n - 1), zero)
                        acc -= Fraction(n * (2 * n - 1), 2 * (n + 1)) * t
                        accv += t
                for s in range(s0, q - 1):
                    if p - n + 1 >= 0:
                        acc -= Fraction(comb(n + s, n) * n * (4 * n * n - 1),
                                        2 * (n + 1) * (2 * s + 1)) * V.get(
                            (s, q - s - 2, p - n + 1), zero)
                if acc or accv:
                    P[(n, p, q)] = acc
                    V[(n, p, q)] = acc - Fraction(2 * n, (n + 1) * (2 * n + 3)) * accv
    c = [zero] * (K + 1)
    for j in range(2, K + 1):
        c[j] = sum((P.get((n, p, j - 1 - n - p), zero) for n in range(1, j)
                    for p in range(0, j - n)), zero)
    f = [Fraction(2**kk) * sum((P.get((1, kk - q, q), zero) for q in range(kk + 1)), zero)
         for kk in range(K + 1)]
    return c, f
