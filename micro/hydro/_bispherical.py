"""Exact bispherical-coordinate series for X^A_11 +- X^A_12 of two equal spheres.

Stimson & Jeffery (1926) give the drag on two equal spheres translating together along their
line of centres; Brenner (1961) / Maude (1961) the squeeze (opposing) motion.  With
alpha = arccosh(s/2), m = 2n+1, k_n = n(n+1)/((2n-1)(2n+3)) and E = exp(-m alpha):

    X11 + X12 = (4/3) sinh(alpha) sum_n k_n (2E - 2E^2 + m sinh(2 alpha) E
                                            + m^2 sinh^2(alpha) E) / (1 - E^2 + m sinh(2 alpha) E)
    X11 - X12 = (4/3) sinh(alpha) sum_n k_n (2E + 2E^2 + m^2 sinh^2(alpha) E
                                            + m sinh(2 alpha) E) / (e^{-m alpha} D_m)

where the squeeze denominator D_m = 2 sinh(m alpha) - m sinh(2 alpha) is evaluated by its Taylor
series for small m alpha (it cancels like m(m^2-4) alpha^3 / 3 near contact).  These are the
original formulas multiplied through by exp(-m alpha) so that nothing overflows.  Normalisation
(Jeffrey & Onishi 1984): force exerted BY sphere 1 ON the fluid is
6 pi mu a [X11 (d.U1) + X12 (d.U2)] d.  Used as the oracle of the package's tests.
"""

from __future__ import annotations

import math

import numpy as np


def _squeeze_den(m: int, alpha: float) -> float:
    """2 sinh(m alpha) - m sinh(2 alpha), accurate also when m*alpha is small."""
    x = m * alpha
    if x > 0.5:
        return 2.0 * math.sinh(x) - m * math.sinh(2.0 * alpha)
    # sum_{k>=1} 2 alpha^(2k+1) (m^(2k+1) - m 4^k) / (2k+1)!
    total = 0.0
    a2 = alpha * alpha
    apow = alpha  # alpha^(2k+1)
    mpow = float(m)  # m^(2k+1)
    four = 1.0
    fact = 1.0
    for k in range(1, 40):
        apow *= a2
        mpow *= m * m
        four *= 4.0
        fact *= (2 * k) * (2 * k + 1)
        term = 2.0 * apow * (mpow - m * four) / fact
        total += term
        if abs(term) < 1e-18 * abs(total):
            break
    return total


def xa_bispherical_scalar(s: float) -> tuple[float, float]:
    """(X^A_11, X^A_12) at centre separation s = r/a > 2 from the exact series."""
    if not s > 2.0:
        raise ValueError(f"s must be > 2 for the bispherical series, got s={s!r}")
    alpha = math.acosh(s / 2.0)
    sh = math.sinh(alpha)
    sh2a = math.sinh(2.0 * alpha)
    plus = 0.0
    minus = 0.0
    n = 1
    while True:
        m = 2 * n + 1
        kn = n * (n + 1) / ((2 * n - 1) * (2 * n + 3))
        e = math.exp(-m * alpha)
        num_p = 2 * e - 2 * e * e + m * sh2a * e + m * m * sh * sh * e
        den_p = -math.expm1(-2 * m * alpha) + m * sh2a * e
        tp = kn * num_p / den_p
        num_m = 2 * e + 2 * e * e + m * m * sh * sh * e + m * sh2a * e
        den_m = e * _squeeze_den(m, alpha)
        tm = kn * num_m / den_m
        plus += tp
        minus += tm
        if n > 3 and abs(tm) < 1e-17 * abs(minus) and abs(tp) < 1e-17 * abs(plus):
            break
        n += 1
        if n > 10_000_000:
            raise RuntimeError("bispherical series did not converge")
    plus *= 4.0 / 3.0 * sh
    minus *= 4.0 / 3.0 * sh
    return 0.5 * (plus + minus), 0.5 * (plus - minus)


def xa_bispherical(s) -> tuple[np.ndarray, np.ndarray]:
    """Vectorised wrapper of :func:`xa_bispherical_scalar` (a Python loop; for tables/tests)."""
    s = np.atleast_1d(np.asarray(s, dtype=float))
    out = np.array([xa_bispherical_scalar(float(v)) for v in s.ravel()])
    return out[:, 0].reshape(s.shape), out[:, 1].reshape(s.shape)
