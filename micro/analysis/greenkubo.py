"""Green–Kubo transport coefficients with the analytic no-HI long-time tails (thesis §5.3).

Normalisation (Brownian dynamics without HI, units b and τ = t·2D/b²):

* stress fluctuations in units nkT, C(τ) = ⟨δΠ̄(0)δΠ̄(τ)⟩ or ⟨Σ̄_xy(0)Σ̄_xy(τ)⟩;
* κᴮ/η = (9/4) N φ ∫₀^∞ Cᴾ dτ (eq. 5.7) and ηᴮ/η = (9/4) N φ ∫₀^∞ Cˢ dτ (eq. 5.15);
* scaled correlations C̄ = C N/(φ g₀(2; φ)) (eqs. 5.22-5.23), so κᴮ/η = (9/4) φ² g₀ ∫ C̄ᴾ dτ.

(Eq. 5.21 of the thesis prints 9/2 instead of 9/4; with the closed form below, ∫ C̄ᴾ = 16/3,
and only 9/4 reproduces the dilute limit κ/η = 12φ²g₀ of eq. 5.20, so 9/4 is used.)

Analytic dilute curves (the fit templates for the tails):

* pressure, eq. 5.14: f_P(τ) = (4/3)[2/√(πτ) − e^{τ/4}erfc(√τ/2)]; Laplace transform
  (16/3)/(1 + 2√s); f_P = −(16/3) d/dτ erfcx(√τ/2), hence ∫_x^∞ f_P = (16/3) erfcx(√x/2);
* shear: Laplace transform (16/5)(4q² + 6q + 3)/(8q³ + 16q² + 18q + 9), q = √s (the l = 2
  problem with the modified spherical Bessel function k₂; short time (8/5)/√(πτ), ∫ = 16/15,
  tail ∝ τ^{-7/2}); inverted exactly by partial fractions in q.

If :mod:`micro.dilute.temporal` is importable its functions are used (they are the project's
reference implementations); the local closed forms here are tested against them.

Tail fit: on a window [τ_a, τ_b] the data C̄ are fitted by A·f(τ/s) (amplitude A, time
scale s — the temporal scaling 1/D̂ of eqs. 5.18 and 5.26), then

    ∫₀^∞ C̄ ≈ ∫₀^{τ_b} C̄ (trapezoid on the data) + A s ∫_{τ_b/s}^∞ f.

The trapezoid with the k = 0 point weighted ½ is the consistent estimator for step-averaged
stresses (the per-step stress is a time average over the step), so the τ^{-1/2} singularity
at τ → 0 needs no special treatment.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import quad
from scipy.optimize import least_squares
from scipy.special import erfcx

# ----------------------------------------------------------------------------- analytic curves


def _local_pressure_curve(tau):
    t = np.asarray(tau, float)
    return (4.0 / 3.0) * (2.0 / np.sqrt(np.pi * t) - erfcx(0.5 * np.sqrt(t)))


def _local_pressure_tail_integral(x):
    """∫_x^∞ f_P(u) du = (16/3) erfcx(√x/2)."""
    return (16.0 / 3.0) * erfcx(0.5 * np.sqrt(np.asarray(x, float)))


_SHEAR_NUM = np.array([4.0, 6.0, 3.0]) * (16.0 / 5.0)  # in q = √s, highest power first
_SHEAR_DEN = np.array([8.0, 16.0, 18.0, 9.0])


def _shear_poles():
    roots = np.roots(_SHEAR_DEN)
    dden = np.polyder(_SHEAR_DEN)
    res = np.polyval(_SHEAR_NUM, roots) / np.polyval(dden, roots)
    return roots, res


def _inv_laplace_sqrt_pole(a, t):
    """L⁻¹{1/(√s − a)}(t) = 1/√(πt) + a e^{a²t} erfc(−a√t) (complex a allowed)."""
    from scipy.special import wofz

    st = np.sqrt(t)
    return 1.0 / np.sqrt(np.pi * t) + a * wofz(-1j * a * st)


def _local_shear_curve(tau):
    t = np.asarray(tau, float)
    roots, res = _shear_poles()
    out = np.zeros_like(t, dtype=complex)
    for a, c in zip(roots, res):
        out = out + c * _inv_laplace_sqrt_pole(a, t)
    return np.real(out)


def pressure_curve_nohi(tau):
    """Scaled no-HI pressure autocorrelation C̄ᴾ(τ), eq. 5.14 (τ = t·2D/b² > 0)."""
    try:
        from micro.dilute.temporal import scaled_pressure_autocorrelation_nohi as f
    except ImportError:  # pragma: no cover - dilute part absent
        return _local_pressure_curve(tau)
    return np.asarray(f(np.asarray(tau, float)), float)


def shear_curve_nohi(tau):
    """Scaled no-HI shear-stress autocorrelation C̄ˢ(τ) (eq. 5.23's analytic curve)."""
    try:
        from micro.dilute.temporal import scaled_shear_autocorrelation_nohi as f
    except ImportError:  # pragma: no cover
        return _local_shear_curve(tau)
    return np.asarray(f(np.asarray(tau, float)), float)


def _tail_integral(curve: str, x: float) -> float:
    """∫_x^∞ of the analytic curve (per unit amplitude and time scale)."""
    if curve == "pressure":
        return float(_local_pressure_tail_integral(x))
    if curve == "pressure_hi":
        return _hi_tail_integral(float(x))
    f = shear_curve_nohi
    val, _ = quad(lambda u: float(f(u)), x, max(x, 1.0) * 50, limit=400)
    # beyond 50·max(x,1) the τ^{-7/2} tail: ∫ c u^{-7/2} = (2/5) c u^{-5/2}
    u1 = max(x, 1.0) * 50
    c = float(f(u1)) * u1**3.5
    return val + 0.4 * c * u1**-2.5


# ----------------------------------------------------------------------------- dilute HI curve

#: b̂ = b/a of the dilute HI template: the hard-sphere limit (the curve moves by < 2·10⁻³
#: between b̂ − 1 = 10⁻³ and 10⁻⁵ at τ ≥ 0.1, measured)
HI_TEMPLATE_BHAT = 1.0 + 1e-5
#: lags of the tabulated HI template (log-spaced; τ = t·2D/a²)
HI_TEMPLATE_TAU = np.geomspace(1e-2, 1e4, 49)


@functools.lru_cache(maxsize=1)
def _hi_table() -> tuple[np.ndarray, np.ndarray]:
    """(ln τ, ln C̄ᴾ_HI) on :data:`HI_TEMPLATE_TAU` (≈ 5 s: one numerical Laplace inversion a
    point)."""
    from micro.dilute.temporal import scaled_pressure_autocorrelation

    c = np.array([scaled_pressure_autocorrelation(float(t), bhat=HI_TEMPLATE_BHAT)
                  for t in HI_TEMPLATE_TAU])
    return np.log(HI_TEMPLATE_TAU), np.log(c)


def pressure_curve_hi(tau):
    """Scaled dilute pressure autocorrelation with full hydrodynamic interactions, C̄ᴾ_HI(τ).

    The pair-level curve of §3.5 (:func:`micro.dilute.temporal.scaled_pressure_autocorrelation`,
    b̂ → 1), tabulated on :data:`HI_TEMPLATE_TAU` and interpolated linearly in (ln τ, ln C̄);
    beyond τ = 10⁴ the τ^{-3/2} tail through the last point (every transform with a √s
    term at small s decays so; the table's local exponent is −1.52 at τ = 5·10³–10⁴); below
    τ = 10⁻² held at its first value (C̄_HI stays finite as τ → 0, §3.5; only the fit
    windows, τ ≥ 0.05, use the curve).  Same normalisation and units as
    :func:`pressure_curve_nohi` (τ = t·2D/a²), its integral (4/9)κ(s → 0)/ηφ² = 4.4095
    against the no-HI 16/3.  The template for the tail of ASDB-nf / SD pressure
    autocorrelations (the thesis fits the dilute curves with a rescaled time, §5.4)."""
    lt, lc = _hi_table()
    t = np.asarray(tau, float)
    tt = np.atleast_1d(t)
    out = np.exp(np.interp(np.log(np.maximum(tt, HI_TEMPLATE_TAU[0])), lt, lc))
    far = tt > HI_TEMPLATE_TAU[-1]
    out[far] = math.exp(lc[-1]) * (tt[far] / HI_TEMPLATE_TAU[-1]) ** -1.5
    return out.reshape(t.shape)[()]


def _hi_tail_integral(x: float) -> float:
    """∫_x^∞ C̄ᴾ_HI: the log–log interpolant integrated exactly piece by piece (a power law on
    each interval) to τ = 10⁴, plus 2C̄(τ_end)τ_end for the τ^{-3/2} tail beyond."""
    lt, lc = _hi_table()
    t_end = float(HI_TEMPLATE_TAU[-1])
    tail = 2.0 * math.exp(lc[-1]) * t_end
    if x >= t_end:
        return 2.0 * math.exp(lc[-1]) * t_end**1.5 / math.sqrt(x)
    lx = math.log(max(x, HI_TEMPLATE_TAU[0]))
    total = 0.0
    if x < HI_TEMPLATE_TAU[0]:  # the held first value below the table
        total += math.exp(lc[0]) * (HI_TEMPLATE_TAU[0] - x)
    k = int(np.searchsorted(lt, lx, side="right")) - 1
    knots_t = np.concatenate([[lx], lt[k + 1:]])
    knots_c = np.interp(knots_t, lt, lc)
    for (a, b), (ca, cb) in zip(zip(knots_t[:-1], knots_t[1:]), zip(knots_c[:-1], knots_c[1:])):
        p = (cb - ca) / (b - a) if b > a else 0.0  # C ∝ τ^p on [e^a, e^b]
        q = p + 1.0
        if abs(q) < 1e-12:
            total += math.exp(ca - p * a) * (b - a)
        else:
            total += math.exp(ca - p * a) * (math.exp(q * b) - math.exp(q * a)) / q
    return total + tail


CURVES = {"pressure": pressure_curve_nohi, "shear": shear_curve_nohi,
          "pressure_hi": pressure_curve_hi}
#: ∫₀^∞ of the analytic curves (the HI one: (4/9)κ(s → 0)/ηφ², micro.dilute.temporal)
CURVE_INTEGRALS = {"pressure": 16.0 / 3.0, "shear": 16.0 / 15.0, "pressure_hi": 4.4095}


# ----------------------------------------------------------------------------- Green–Kubo


@dataclass
class GreenKuboResult:
    """Green–Kubo integral of a scaled autocorrelation with a fitted analytic tail.

    Attributes
    ----------
    integral : ∫₀^∞ C̄ dτ (data up to τ_b + fitted tail).
    integral_err : standard error (from blocks/runs with the same window and time scale).
    data_part, tail_part : the two contributions.
    window : (τ_a, τ_b) of the tail fit.
    amplitude, timescale : fitted A and s of A·f(τ/s).
    curve : "pressure" or "shear".
    """

    integral: float
    integral_err: float
    data_part: float
    tail_part: float
    window: tuple[float, float]
    amplitude: float
    timescale: float
    curve: str
    block_integrals: list = field(default_factory=list)

    def to_dict(self) -> dict:
        """JSON-ready dict."""
        d = dict(self.__dict__)
        d["window"] = list(self.window)
        return d


def trapezoid_from_zero(c: np.ndarray, dt: float, kmax: int) -> float:
    """Δτ (C₀/2 + C₁ + … + C_{kmax−1} + C_{kmax}/2)."""
    c = np.asarray(c, float)
    if kmax <= 0:
        return 0.0
    return float(dt * (0.5 * c[0] + c[1:kmax].sum() + 0.5 * c[kmax]))


def choose_window(tau: np.ndarray, cbar: np.ndarray, err: np.ndarray, snr: float = 2.0,
                  ratio: float = 4.0, tau_min: float = 0.05,
                  tau_b_min: float = 0.2) -> tuple[float, float]:
    """Automatic fit window: τ_b is where the data turn into noise, τ_a = τ_b/ratio.

    C̄ and its error are averaged in logarithmic bins (20 per decade) for τ > tau_min; τ_b is
    the start of the first bin whose mean C̄ is below snr × (mean error of the bin), but not
    less than ``tau_b_min``; the last lag if no bin qualifies."""
    tau = np.asarray(tau, float)
    cbar = np.asarray(cbar, float)
    err = np.asarray(err, float)
    tb = float(tau[-1])
    if tau[-1] > tau_min:
        edges = np.geomspace(tau_min, tau[-1], max(2, int(20 * np.log10(tau[-1] / tau_min)) + 1))
        for lo, hi in zip(edges[:-1], edges[1:]):
            sel = (tau >= lo) & (tau < hi)
            if sel.sum() == 0:
                continue
            if cbar[sel].mean() < snr * err[sel].mean():
                tb = float(lo)
                break
    tb = min(max(tb, tau_b_min), float(tau[-1]))
    return max(tb / ratio, min(tau_min, tb / 2)), tb


#: bounds of the tail fit: amplitude A and time scale s of A·f(τ/s)
FIT_BOUNDS = {"amplitude": (0.3, 3.0), "timescale": (0.2, 5.0)}


def fit_tail(tau, cbar, err, window, curve: str = "pressure", fix_timescale: float | None = None,
             fix_amplitude: float | None = None) -> tuple[float, float]:
    """Weighted least-squares fit of A·f(τ/s) to C̄ on ``window``; returns (A, s).

    A and s are bounded by :data:`FIT_BOUNDS` (the thesis's scaled curves have A ≈ 1 and
    1/s = D̂ between ≈ 0.3 and 2), which keeps short, noisy runs from producing absurd tails.
    """
    f = CURVES[curve]
    tau = np.asarray(tau, float)
    sel = (tau >= window[0]) & (tau <= window[1])
    if sel.sum() < 3:
        raise ValueError(f"fit window {window} contains fewer than 3 lags")
    t, y = tau[sel], np.asarray(cbar, float)[sel]
    w = 1.0 / np.maximum(np.asarray(err, float)[sel], 1e-12 * np.abs(y).max() + 1e-300)

    def model(p):
        a, ls = p
        return a * f(t / math.exp(ls))

    if fix_timescale is not None:
        s = float(fix_timescale)
        g = f(t / s)
        a = float(np.sum(w**2 * g * y) / np.sum(w**2 * g * g))
        return (a if fix_amplitude is None else float(fix_amplitude)), s
    (alo, ahi), (slo, shi) = FIT_BOUNDS["amplitude"], FIT_BOUNDS["timescale"]
    if fix_amplitude is not None:
        a0 = float(fix_amplitude)
        r = least_squares(lambda p: (a0 * f(t / math.exp(p[0])) - y) * w, [0.0],
                          bounds=([math.log(slo)], [math.log(shi)]))
        return a0, float(math.exp(r.x[0]))
    r = least_squares(lambda p: (model(p) - y) * w, [1.0, 0.0],
                      bounds=([alo, math.log(slo)], [ahi, math.log(shi)]))
    return float(r.x[0]), float(math.exp(r.x[1]))


def green_kubo_tail(tau: np.ndarray, cbar: np.ndarray, err: np.ndarray | None = None,
                    curve: str = "pressure", window: tuple[float, float] | None = None,
                    block_cbar: np.ndarray | None = None, fix_amplitude: float | None = None,
                    fix_timescale: float | None = None) -> GreenKuboResult:
    """∫₀^∞ C̄ dτ from data on a uniform lag grid ``tau`` (tau[0] = 0) plus a fitted tail.

    Parameters
    ----------
    tau : lags (uniform, starting at 0).
    cbar : scaled autocorrelation C̄ on ``tau``.
    err : its standard error per lag (default: from ``block_cbar``).
    curve : "pressure" (eq. 5.14) or "shear" analytic template.
    window : fit window (τ_a, τ_b); default :func:`choose_window`.
    block_cbar : (B, lags) per-block (or per-run) C̄ for the error bar: each block is
        integrated with the same window and time scale, its amplitude refitted (linear).
    fix_amplitude : fix A (e.g. 1 for the pure scaled-time fit) and fit s only.
    fix_timescale : fix s (e.g. 1, the dilute time scale) and fit A only (linear).
    """
    tau = np.asarray(tau, float)
    cbar = np.asarray(cbar, float)
    if tau[0] != 0.0:
        raise ValueError("tau must start at 0")
    dt = float(tau[1] - tau[0])
    if err is None:
        if block_cbar is None:
            raise ValueError("give err or block_cbar")
        b = np.asarray(block_cbar)
        err = b.std(axis=0, ddof=1) / math.sqrt(b.shape[0])
    if window is None:
        window = choose_window(tau, cbar, err)
    a, s = fit_tail(tau, cbar, err, window, curve, fix_amplitude=fix_amplitude,
                    fix_timescale=fix_timescale)
    kb = int(round(window[1] / dt))
    kb = min(kb, len(tau) - 1)
    tb = kb * dt
    data = trapezoid_from_zero(cbar, dt, kb)
    ti = _tail_integral(curve, tb / s)
    tail = a * s * ti
    blocks = []
    if block_cbar is not None:
        for cb in np.asarray(block_cbar):
            ab, _ = fit_tail(tau, cb, err, window, curve, fix_timescale=s)
            blocks.append(trapezoid_from_zero(cb, dt, kb) + ab * s * ti)
    ierr = float(np.std(blocks, ddof=1) / math.sqrt(len(blocks))) if len(blocks) > 1 else math.nan
    return GreenKuboResult(integral=data + tail, integral_err=ierr, data_part=data,
                           tail_part=float(tail), window=(float(window[0]), float(tb)),
                           amplitude=a, timescale=s, curve=curve, block_integrals=blocks)


def relaxation_time(tau: np.ndarray, c: np.ndarray, T: float, tail: tuple | None = None,
                    curve: str = "pressure") -> float:
    """τ_κ(T) = ∫₀^T τ C dτ / ∫₀^T C dτ (eqs. 5.24–5.25), trapezoid on the data.

    If T exceeds the data or ``tail = (A, s, τ_b)`` is given, the part beyond τ_b uses the
    fitted analytic tail A·f(τ/s) (as for the thesis's τ_κ(200))."""
    tau = np.asarray(tau, float)
    c = np.asarray(c, float)
    dt = float(tau[1] - tau[0])
    if tail is None:
        k = int(round(T / dt))
        if k >= len(tau):
            raise ValueError(f"T = {T} beyond the data (τ_max = {tau[-1]}); give a tail")
        num = trapezoid_from_zero(tau * c, dt, k)
        den = trapezoid_from_zero(c, dt, k)
        return num / den
    a, s, tb = tail
    kb = min(int(round(tb / dt)), len(tau) - 1)
    tb = kb * dt
    num = trapezoid_from_zero(tau * c, dt, kb)
    den = trapezoid_from_zero(c, dt, kb)
    if T > tb:
        f = CURVES[curve]
        u = np.geomspace(tb, T, 4000)
        g = a * f(u / s)
        num += float(np.trapezoid(u * g, u))
        den += float(np.trapezoid(g, u))
    return num / den


# ----------------------------------------------------------------------------- finite runs


def run_mean_shifts(run_means, scale: float) -> np.ndarray:
    """Per-run shifts that undo the mean-subtraction bias of each run's autocorrelation.

    Each production run (``micro.stokes.results.analyse_pressure_series``,
    ``micro.bd.equilibrium``) correlates its pressure about its own mean x̄_r.  For a
    stationary series with autocovariance C(t) over a run of length T,

        Var(x̄_r) = (2/T) ∫₀^T (1 − t/T) C(t) dt ≈ 2I/T,   I = ∫₀^∞ C dt,

    and for an origin inside the run Cov(x_i, x̄_r) ≈ Var(x̄_r), so the all-origins estimator
    about x̄_r has E[Ĉ(t)] = C(t) − 2 Cov + Var = C(t) − Var(x̄_r): every lag is low by
    ≈ 2I/T (derived here; the thesis does not discuss it).  With a fixed lag window L the
    data integral is low by 2IL/T and a tail amplitude fitted on the window is low too.

    About the pooled mean x̄ of R runs instead, each block's estimator is, exactly,
    Ĉ_r(t) + (x̄_r − x̄)(ā + b̄ − 2x̄_r) + (x̄_r − x̄)², with ā, b̄ the means of the block's
    first and last (m − k) points.  Over a run's equal blocks ā + b̄ − 2x̄_r averages to
    zero (and its covariance with x̄_r cancels at leading order), so the correction is the
    last term: the shift scale·(x̄_r − x̄)², with expectation Var(x̄_r)(1 − 1/R) — the bias
    left is −Var(x̄_r)/R.

    Parameters
    ----------
    run_means : (R,) the runs' mean pressures (units of the series, e.g. Π/nkT), R ≥ 2.
    scale : factor from the series' units to those of the correlation (C̄ = C N/(φ g₀)).

    Returns
    -------
    (R,) shifts to add to each run's C̄ at every lag.
    """
    m = np.asarray(run_means, float)
    if m.ndim != 1 or m.size < 2:
        raise ValueError(f"run_means: need a 1-D array of at least 2 runs, got shape {m.shape}")
    if not np.all(np.isfinite(m)):
        raise ValueError("run_means: not all finite")
    return float(scale) * (m - m.mean()) ** 2


def helfand_integral(run_means, run_length: float, scale: float) -> tuple[float, float]:
    """The Green–Kubo integral in Helfand's (Einstein) form from independent runs of one
    length: I_T = T·Var(x̄_r)/2 · scale = ∫₀^T (1 − t/T) C̄(t) dt, with no tail model.

    Var is the unbiased variance of the R run means; its error is the χ² one,
    I_T·√(2/(R − 1)) (Gaussian run means).  ``run_length`` T is in the units of the lag
    (τ); ``scale`` as in :func:`run_mean_shifts`.  I_T is below ∫₀^∞ C̄ by the part of the
    integral the triangle weight 1 − t/T loses; compare it with :func:`triangle_integral`
    of a model, not with the model's ∫₀^∞."""
    m = np.asarray(run_means, float)
    if m.ndim != 1 or m.size < 2:
        raise ValueError(f"run_means: need a 1-D array of at least 2 runs, got shape {m.shape}")
    if not run_length > 0:
        raise ValueError(f"run_length = {run_length}: must be > 0")
    val = 0.5 * float(run_length) * float(scale) * float(m.var(ddof=1))
    return val, val * math.sqrt(2.0 / (m.size - 1))


def triangle_integral(tau: np.ndarray, cbar: np.ndarray, T: float,
                      tail: tuple | None = None, curve: str = "pressure") -> float:
    """∫₀^T (1 − t/T) C̄(t) dt: the data (trapezoid) to τ_b, then the fitted tail
    ``tail = (A, s, τ_b)``, A·f(t/s), from τ_b to T — what a model predicts for
    :func:`helfand_integral`.  Without a tail the data must reach T."""
    tau = np.asarray(tau, float)
    c = np.asarray(cbar, float)
    dt = float(tau[1] - tau[0])
    w = np.clip(1.0 - tau / T, 0.0, None)
    if tail is None:
        k = int(round(T / dt))
        if k >= len(tau):
            raise ValueError(f"T = {T} beyond the data (τ_max = {tau[-1]}); give a tail")
        return trapezoid_from_zero(w * c, dt, k)
    a, s, tb = tail
    kb = min(int(round(tb / dt)), len(tau) - 1)
    tb = kb * dt
    out = trapezoid_from_zero(w * c, dt, min(kb, int(round(T / dt))))
    if T > tb:
        f = CURVES[curve]
        u = np.geomspace(tb, T, 4000)
        out += float(np.trapezoid(a * f(u / s) * (1.0 - u / T), u))
    return out


def d_hat_nohi(phi, tau_fit, d_long, phi_c: float = 0.35, phi_ref: float = 0.05):
    """Characteristic diffusivity D̂_NH(φ) of the temporal scaling, eq. 5.26.

    D̂ = τ_fit(φ_ref)/τ_fit(φ) for φ < φ_c, and D∞(φ) τ_fit(φ_ref)/(D∞(φ_c) τ_fit(φ_c)) for
    φ ≥ φ_c (continuous at φ_c), with ``tau_fit`` a callable fit of τ_κ(φ) (eq. 5.25; the
    thesis's polynomial is not printed) and ``d_long`` a callable D∞ˢ(φ)/D.  The scaled time
    is τ̂ = D̂ τ, i.e. the tail time scale s = 1/D̂ of :func:`green_kubo_tail`.
    """
    phi = np.asarray(phi, float)
    low = tau_fit(phi_ref) / np.asarray(tau_fit(phi), float)
    high = np.asarray(d_long(phi), float) * tau_fit(phi_ref) / (d_long(phi_c) * tau_fit(phi_c))
    return np.where(phi < phi_c, low, high)
