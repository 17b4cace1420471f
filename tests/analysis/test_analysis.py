"""Analysis on synthetic data with known answers."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from micro.analysis import (
    autocorrelation,
    block_error,
    blocking_error,
    green_kubo_tail,
    long_time_diffusivity,
    mean_square_displacement,
    pressure_curve_nohi,
    radial_distribution,
    relaxation_time,
    shear_curve_nohi,
)
from micro.analysis import greenkubo as gk


def test_autocorrelation_fft_equals_direct_sum():
    rng = np.random.default_rng(0)
    x = rng.standard_normal((500, 2))
    c = autocorrelation(x, 50)
    d = x - x.mean(0)
    direct = [np.mean([np.mean(d[: 500 - k, j] * d[k:, j]) for j in range(2)])
              for k in range(51)]
    np.testing.assert_allclose(c, direct, rtol=1e-10, atol=1e-14)


def test_autocorrelation_ar1_known_answer():
    """AR(1) x_{t+1} = a x_t + ε: C_k = a^k/(1−a²); M = 2e5 → relative error ~ 1 % at k ≤ 5."""
    rng = np.random.default_rng(1)
    a, m = 0.8, 200_000
    e = rng.standard_normal(m)
    x = np.empty(m)
    x[0] = e[0] / math.sqrt(1 - a * a)
    for t in range(1, m):
        x[t] = a * x[t - 1] + e[t]
    c = autocorrelation(x, 5)
    np.testing.assert_allclose(c, a ** np.arange(6) / (1 - a * a), rtol=0.06)


def test_block_errors_white_noise():
    rng = np.random.default_rng(2)
    x = rng.standard_normal(2**16)
    true = 1 / math.sqrt(x.size)
    assert block_error(x, 32).err == pytest.approx(true, rel=0.4)
    assert blocking_error(x).err == pytest.approx(true, rel=0.4)


def test_local_curves_match_dilute_module_and_integrals():
    """Local closed forms (eq. 5.14; l = 2 inversion) vs micro.dilute; ∫ = 16/3 and 16/15."""
    t = np.geomspace(1e-3, 1e3, 40)
    np.testing.assert_allclose(gk._local_pressure_curve(t), pressure_curve_nohi(t), rtol=1e-12)
    # partial-fraction terms ~ τ^{-1/2} cancel to τ^{-7/2}: rounding grows as τ³ (1e-7 at 1e3)
    np.testing.assert_allclose(gk._local_shear_curve(t), shear_curve_nohi(t), rtol=1e-6)
    for name, f in (("pressure", gk._local_pressure_curve), ("shear", gk._local_shear_curve)):
        head = quad(lambda u, f=f: 2 * u * f(u * u), 0, 1, limit=200)[0]
        assert head + gk._tail_integral(name, 1.0) == pytest.approx(gk.CURVE_INTEGRALS[name],
                                                                    rel=1e-6)
    # short- and long-time asymptotes
    assert gk._local_shear_curve(1e-8) * math.sqrt(math.pi * 1e-8) == pytest.approx(1.6, rel=1e-3)
    assert gk._local_pressure_curve(1e4) * 1e6 == pytest.approx(16 / (3 * math.sqrt(math.pi)),
                                                                rel=1e-3)
    r = gk._local_shear_curve(2e3) / gk._local_shear_curve(1e3)
    assert r == pytest.approx(2 ** -3.5, rel=0.01)


def test_hi_template_against_the_dilute_inversion_and_its_integral():
    """The tabulated dilute HI curve (greenkubo.pressure_curve_hi) against the direct numerical
    inversion of micro.dilute.temporal at lags between its knots (2·10⁻³: log–log
    interpolation of 8 points a decade); its integral ∫₀^∞ from the piecewise power laws
    against (4/9)κ(s → 0)/ηφ² of the Laplace-domain solver (0.3 %: the held value below
    τ = 10⁻² and the interpolation); the far tail τ^{-3/2} (local exponent of the direct
    inversion at 5·10³–10⁴ within 0.05); and below the no-HI curve at long times."""
    from micro.dilute.temporal import laplace_bulk_viscosity, scaled_pressure_autocorrelation

    b = gk.HI_TEMPLATE_BHAT
    for t in (0.07, 0.45, 3.3, 41.0):
        assert gk.pressure_curve_hi(t) == pytest.approx(
            scaled_pressure_autocorrelation(t, bhat=b), rel=2e-3)
    total = (4.0 / 9.0) * laplace_bulk_viscosity(1e-12, bhat=b).real
    assert gk._tail_integral("pressure_hi", 0.0) == pytest.approx(total, rel=3e-3)
    assert gk.CURVE_INTEGRALS["pressure_hi"] == pytest.approx(total, rel=1e-4)
    p = math.log(scaled_pressure_autocorrelation(1e4, bhat=b)
                 / scaled_pressure_autocorrelation(5e3, bhat=b)) / math.log(2.0)
    assert p == pytest.approx(-1.5, abs=0.05)
    # the τ^{-3/2} extension is continuous and its integral matches the closed form
    assert gk.pressure_curve_hi(1e4 * (1 + 1e-9)) == pytest.approx(gk.pressure_curve_hi(1e4),
                                                                   rel=1e-6)
    x = 3e4
    assert gk._tail_integral("pressure_hi", x) == pytest.approx(
        2 * gk.pressure_curve_hi(x) * x, rel=1e-9)
    assert gk.pressure_curve_hi(100.0) < 0.8 * pressure_curve_nohi(100.0)


@pytest.mark.parametrize("curve,a,s", [("pressure", 1.0, 1.0), ("pressure", 0.8, 0.6),
                                       ("shear", 1.2, 1.5), ("pressure_hi", 1.3, 1.7)])
def test_green_kubo_recovers_synthetic_integral(curve, a, s):
    """Data A f(τ/s) + noise (σ = 0.02 per lag, 16 'blocks'): the integral A s ∫f within 4σ."""
    rng = np.random.default_rng(4)
    dt = 1e-3
    tau = np.arange(0, 3.0 + dt / 2, dt)
    f = gk.CURVES[curve]
    # lag-0 value: the step average of the singular curve over [0, dt] (consistent estimator)
    exact = a * f(np.maximum(tau, 1e-12) / s)
    exact[0] = 2 * a * quad(lambda u: f(u / s), 0, dt)[0] / dt - exact[1]
    blocks = exact + 0.02 * rng.standard_normal((16, tau.size)) * 4
    gr = green_kubo_tail(tau, blocks.mean(0), curve=curve, block_cbar=blocks)
    truth = a * s * gk.CURVE_INTEGRALS[curve]
    assert abs(gr.integral - truth) < 4 * gr.integral_err + 0.01 * truth
    assert gr.window[1] > gr.window[0] > 0


def test_relaxation_time_exponential():
    tau = np.arange(0, 20, 1e-3)
    c = np.exp(-tau / 0.5)
    # ∫₀^T τ e^{-τ/θ} / ∫₀^T e^{-τ/θ} with T = 0.7, θ = 0.5
    th, T = 0.5, 0.7
    num = th**2 * (1 - math.exp(-T / th) * (1 + T / th))
    den = th * (1 - math.exp(-T / th))
    assert relaxation_time(tau, c, 0.7) == pytest.approx(num / den, rel=1e-5)


def test_msd_fft_and_free_diffusion():
    """Random walk with variance Δτ per component per step: MSD = 3τ, D∞/D = 1."""
    rng = np.random.default_rng(5)
    dt = 0.01
    traj = np.cumsum(rng.standard_normal((400, 300, 3)) * math.sqrt(dt), axis=0)
    m = mean_square_displacement(traj, 10)
    direct = [np.mean(np.sum((traj[k:] - traj[: 400 - k]) ** 2, axis=2)) for k in range(11)]
    np.testing.assert_allclose(m, direct, rtol=1e-9, atol=1e-12)
    d = long_time_diffusivity(traj, dt)
    assert d.d_long == pytest.approx(1.0, abs=4 * d.d_long_err + 0.01)


def test_radial_distribution_ideal_gas():
    rng = np.random.default_rng(6)
    L = 20.0
    cfg = [(rng.uniform(0, L, (800, 3)), L) for _ in range(4)]
    g = radial_distribution(cfg, rmax=6.0, dr=0.25)
    sel = g.r > 1.0
    assert np.all(np.abs(g.g[sel] - 1) < 5 * g.g_err[sel] + 0.05)


def test_green_kubo_fixed_timescale_amplitude_fit():
    """With s fixed at the true value the amplitude fit is linear: A ∫f recovered within 4σ."""
    rng = np.random.default_rng(8)
    dt = 1e-3
    tau = np.arange(0, 2.0 + dt / 2, dt)
    f = gk.CURVES["pressure"]
    exact = 0.6 * f(np.maximum(tau, 1e-12))
    exact[0] = 2 * 0.6 * quad(f, 0, dt)[0] / dt - exact[1]
    blocks = exact + 0.1 * rng.standard_normal((12, tau.size))
    gr = green_kubo_tail(tau, blocks.mean(0), curve="pressure", block_cbar=blocks,
                         fix_timescale=1.0)
    assert gr.timescale == 1.0
    assert abs(gr.integral - 0.6 * 16 / 3) < 4 * gr.integral_err + 0.01


def test_d_hat_eq_5_26_continuous_and_normalised():
    from micro.analysis import d_hat_nohi

    def tau_fit(p):
        return 0.17 - 0.4 * np.asarray(p) + 0.6 * np.asarray(p) ** 2

    def d_long(p):
        return 1.0 / (1.0 + 2.0 * np.asarray(p))

    assert d_hat_nohi(0.05, tau_fit, d_long) == pytest.approx(1.0)
    lo, hi = d_hat_nohi([0.35 - 1e-9, 0.35], tau_fit, d_long)
    assert lo == pytest.approx(hi, rel=1e-6)


# ----------------------------------------------------------------------------- finite runs
# An AR(1) pressure series is an Ornstein–Uhlenbeck process sampled at Δτ: its
# autocovariance σ²aᵏ is exact, so the mean-subtraction bias of a run of length T,
# −Var(x̄_r) ≈ −2I/T, and its removal by gk.run_mean_shifts can be measured against it.

def _ar1_runs(runs: int, steps: int, dt: float, tc: float, sig: float, seed: int):
    from scipy.signal import lfilter

    from micro.stokes.results import analyse_pressure_series

    rng = np.random.default_rng(seed)
    a = math.exp(-dt / tc)
    curves, means = [], []
    for _ in range(runs):
        e = rng.standard_normal(steps) * sig * math.sqrt(1 - a * a)
        e[0] = rng.standard_normal() * sig  # a stationary start
        x = 4.0 + lfilter([1.0], [1.0, -a], e)
        out = analyse_pressure_series(x, 0.3, 125, dt, 4, 2.0)  # as production does
        curves.append(out["cbar_pressure"])
        means.append(out["pressure"])
    scale = 125 / (0.3 * float(gk_g0(0.3)))
    lag = np.asarray(out["lag_tau"])
    exact = scale * sig**2 * a ** np.rint(lag / dt)
    return lag, np.array(curves), np.array(means), exact, scale, a


def gk_g0(phi):
    from micro.bd.engine import carnahan_starling_g0

    return carnahan_starling_g0(phi)


def test_run_mean_shifts_remove_the_mean_subtraction_bias():
    """400 AR(1) runs of T = 10 (τ_c = 0.5): about each run's own mean every lag is low by
    Var(x̄_r) = (2/T)Σ(1 − t/T)C (the exact discrete variance of the run mean), measured
    within 3σ of it and more than 5σ from zero; moved to the pooled mean by
    run_mean_shifts the lags are unbiased within 3σ (the bias left, −Var/R, is 0.25 % of
    it).  σ: the scatter of the runs' lag-averaged deviations."""
    dt, tc, sig, steps, R = 0.01, 0.5, 0.02, 1000, 400
    lag, curves, means, exact, scale, a = _ar1_runs(R, steps, dt, tc, sig, 11)
    k = np.arange(steps)
    var_mean = scale * sig**2 * (1 + 2 * np.sum((1 - k[1:] / steps) * a ** k[1:])) / steps
    sel = (lag > 0.5) & (lag < 1.5)
    raw = (curves[:, sel] - exact[sel]).mean(axis=1)
    err = raw.std(ddof=1) / math.sqrt(R)
    assert abs(raw.mean() + var_mean) < 3 * err
    assert raw.mean() < -5 * err
    shifts = gk.run_mean_shifts(means, scale)
    fixed = (curves[:, sel] + shifts[:, None] - exact[sel]).mean(axis=1)
    assert abs(fixed.mean()) < 3 * fixed.std(ddof=1) / math.sqrt(R)
    assert shifts.mean() == pytest.approx(scale * means.var(ddof=0), rel=1e-12)


def test_helfand_integral_is_the_triangle_weighted_integral():
    """The same AR(1) runs: T·Var(x̄_r)/2 within 3 of its χ² errors of the exact discrete
    Σ(1 − t/T)C Δτ (with the k = 0 term halved, the trapezoid's weight); triangle_integral
    of the exact curve to T and of the curve to τ_b plus its exact continuation reproduce
    that sum to the trapezoid's O(Δτ²)."""
    dt, tc, sig, steps, R = 0.01, 0.5, 0.02, 1000, 400
    lag, curves, means, exact, scale, a = _ar1_runs(R, steps, dt, tc, sig, 12)
    T = steps * dt
    val, err = gk.helfand_integral(means, T, scale)
    k = np.arange(steps)
    truth = scale * sig**2 * dt * (0.5 + np.sum((1 - k[1:] / steps) * a ** k[1:]))
    assert abs(val - truth) < 3 * err
    assert err == pytest.approx(val * math.sqrt(2 / (R - 1)))
    # triangle_integral: data only (a curve reaching T) and data + a tail
    tau = np.arange(0, 12.0 + dt / 2, dt)
    c = np.exp(-tau / tc)
    exact_tri = tc - tc**2 / T * (1 - math.exp(-T / tc))
    assert gk.triangle_integral(tau, c, T) == pytest.approx(exact_tri, rel=1e-4)
    with pytest.raises(ValueError, match="beyond the data"):
        gk.triangle_integral(tau[:200], c[:200], T)
    # the dilute HI template (finite at τ = 0) as data to τ_b = 1 and as the tail beyond
    A, s = 0.8, 1.3
    tau = np.arange(0, 2.0 + dt / 2, dt)
    cur = A * gk.pressure_curve_hi(np.maximum(tau, 1e-12) / s)
    got = gk.triangle_integral(tau, cur, 20.0, (A, s, 1.0), "pressure_hi")
    u = np.linspace(0.0, 20.0, 400001)
    ref = np.trapezoid(A * gk.pressure_curve_hi(np.maximum(u, 1e-12) / s) * (1 - u / 20.0), u)
    assert got == pytest.approx(ref, rel=2e-3)  # the trapezoid, and the 4000-point tail grid


def test_finite_run_refusals():
    with pytest.raises(ValueError, match="run_means"):
        gk.run_mean_shifts([3.9], 1.0)
    with pytest.raises(ValueError, match="run_means"):
        gk.run_mean_shifts([3.9, float("nan")], 1.0)
    with pytest.raises(ValueError, match="run_length"):
        gk.helfand_integral([3.9, 4.0], 0.0, 1.0)
