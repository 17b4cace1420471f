"""Results of the Brownian Stokesian runs shared by micro.sd and micro.asd: the equilibrium
and compression result fields, the analysis of a per-step pressure series (Π₀, C̄ᴾ,
Green–Kubo κᴮ, K′∞) and the compression-run tail (window averages per target φ, the
averages over realisations).

Normalisations (as ``micro.bd``; thesis §5.4, §6.5): Π/(nkT) per step; C̄ = C N/(φ g₀);
κᴮ/η = (9/4)Nφ∫C dτ with the analytic tail; K′∞b³/kT = (3φN/4π)C(0⁺); compression
κᴮ/η = −(3/4)φ(Πᴮ − Π₀)/Pe with Π₀ Carnahan–Starling; κᴴ/η = Σ tr Sᴱ/(3V⟨e⟩).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import ClassVar

import numpy as np

from bulkvisc_common.jsonio import to_jsonable
from micro.analysis import autocorrelation, green_kubo_tail, mean_of_runs
from micro.bd.engine import carnahan_starling_g0, carnahan_starling_pressure

__all__ = ["StokesianEquilibriumResult", "StokesianCompressionResult", "CompressionTarget",
           "finite_json", "analyse_pressure_series", "compression_targets",
           "average_targets", "compress_through_targets"]


def _c0_plus(c: np.ndarray, k: int = 4) -> float:
    """Linear extrapolation of C at lags 1…k to lag 0."""
    x = np.arange(1, k + 1, dtype=float)
    a, b = np.polyfit(x, c[1:k + 1], 1)
    return float(b)



@dataclass
class StokesianEquilibriumResult:
    """Fields shared by the equilibrium results of Brownian SD and ASDB-nf (keys as
    ``micro.bd``'s equilibrium result where the quantity is the same; per η, Π/nkT, lengths
    in a, τ in a²/2D). ``kappa_H`` etc. come from the ``highfreq_every`` samples."""

    phi: float
    n: int
    dt: float
    steps: int
    seed: int
    pressure: float
    pressure_err: float
    pressure_cs: float
    steps_per_s: float
    wall_time_s: float
    production_tau: float
    blocks: int
    rejected_steps: int
    resolved_overlaps: int
    n_mid: int
    kappa_B: float | None = None
    kappa_B_err: float | None = None
    K_inf: float | None = None
    K_inf_err: float | None = None
    cbar0_plus: float | None = None
    kappa_H: float | None = None
    kappa_H_err: float | None = None
    kappa_prime_inf: float | None = None
    kappa_prime_inf_err: float | None = None
    eta_prime_inf: float | None = None
    eta_prime_inf_err: float | None = None
    D0s: float | None = None
    D0s_err: float | None = None
    gk_pressure: dict | None = None
    lag_tau: np.ndarray | None = field(default=None, repr=False)
    cbar_pressure: np.ndarray | None = field(default=None, repr=False)
    cbar_pressure_err: np.ndarray | None = field(default=None, repr=False)

    #: array fields: left out of ``to_dict()``, or exported as lists with ``arrays=True``
    _ARRAYS: ClassVar[tuple[str, ...]] = ("lag_tau", "cbar_pressure", "cbar_pressure_err")
    #: fields never exported
    _HIDDEN: ClassVar[tuple[str, ...]] = ()

    def to_dict(self, arrays: bool = False) -> dict:
        """Strict-JSON-ready dict (non-finite → None); ``arrays`` adds the correlation."""
        skip = set(self._ARRAYS) | set(self._HIDDEN)
        d = {k: v for k, v in self.__dict__.items() if k not in skip}
        if arrays:
            for k in self._ARRAYS:
                v = getattr(self, k)
                d[k] = None if v is None else np.asarray(v).tolist()
        return finite_json(to_jsonable(d))



def finite_json(d):
    """``d`` (nested dicts and lists) with non-finite floats replaced by None (strict JSON)."""
    if isinstance(d, dict):
        return {k: finite_json(v) for k, v in d.items()}
    if isinstance(d, list):
        return [finite_json(v) for v in d]
    if isinstance(d, float) and not math.isfinite(d):
        return None
    return d



def analyse_pressure_series(pres: np.ndarray, phi: float, n: int, dt: float, blocks: int,
                            max_lag_tau: float) -> dict:
    """Π₀ with block error, C̄ᴾ, Green–Kubo κᴮ and K′∞ from a per-step pressure series.

    C̄ᴾ is taken about the run's own mean, so every lag is low by the variance of that mean,
    ≈ 2I/T for a run of length T (:func:`micro.analysis.greenkubo.run_mean_shifts`, which
    removes it when independent runs are pooled); the κᴮ of one run carries that bias."""
    bl = np.array_split(np.arange(pres.size), blocks)
    bm = np.array([pres[b].mean() for b in bl])
    out: dict = {"pressure": float(pres.mean()),
                 "pressure_err": float(bm.std(ddof=1) / math.sqrt(blocks))}
    blen = min(len(b) for b in bl)
    kmax = min(int(round(max_lag_tau / dt)), blen // 2)
    if kmax < 8:
        return out
    g0 = float(carnahan_starling_g0(phi))
    scale = n / (phi * g0)
    mu = pres.mean()
    cb = np.array([autocorrelation(pres[b], kmax, mean=mu) for b in bl]) * scale
    c0 = np.array([_c0_plus(c) for c in cb])
    cb[:, 0] = c0
    lag = np.arange(kmax + 1) * dt
    cm = cb.mean(axis=0)
    ce = cb.std(axis=0, ddof=1) / math.sqrt(blocks)
    pref = 2.25 * phi**2 * g0
    try:
        gp = green_kubo_tail(lag, cm, ce, "pressure", None, cb, fix_timescale=1.0)
        out.update(kappa_B=pref * gp.integral, kappa_B_err=pref * gp.integral_err,
                   gk_pressure=gp.to_dict())
    except ValueError:
        pass
    kfac = 3.0 * phi**2 * g0 / (4.0 * math.pi)  # (3φN/4π)·C(0⁺), C = C̄ φ g₀ / N
    out.update(K_inf=kfac * float(c0.mean()),
               K_inf_err=kfac * float(c0.std(ddof=1) / math.sqrt(blocks)),
               cbar0_plus=float(c0.mean()), lag_tau=lag, cbar_pressure=cm,
               cbar_pressure_err=ce)
    return out


# --------------------------------------------------------------------------- compression



@dataclass
class CompressionTarget:
    """Averages at one requested volume fraction (over realisations)."""

    phi: float
    pressure: float
    pressure_err: float
    kappa_B: float
    kappa_B_err: float
    kappa_H: float
    kappa_H_err: float
    pi0: float
    pe_fluid: float
    runs_used: int
    steps_averaged: float


@dataclass
class StokesianCompressionResult:
    """Fields shared by the compression results of Brownian SD and ASDB-nf; ``to_dict()``
    gives the CLI JSON."""

    pe: float
    n: int
    runs: int
    seed: int
    dt: float
    phi_start: float
    window: float
    targets: list
    wall_time_s: float
    steps: int
    steps_per_s: float
    rejected_steps: int
    resolved_overlaps: int
    stopped: list = field(default_factory=list)

    def to_dict(self) -> dict:
        d = {k: v for k, v in self.__dict__.items() if k != "targets"}
        d["targets"] = [asdict(t) for t in self.targets]
        return finite_json(to_jsonable(d))



def compression_targets(pe: float, runs: int, phi_targets, phi_start: float,
                        window: float) -> list[float]:
    """Check a compression request (shared by SD and ASDB-nf) and return the sorted target
    volume fractions; a ``ValueError`` naming the parameter and its allowed range."""
    if not np.isfinite(pe) or abs(pe) < 1e-3:
        raise ValueError(f"pe = {pe!r}; need |pe| >= 1e-3 (use the equilibrium run for 0)")
    if int(runs) != runs or runs < 1:
        raise ValueError(f"runs = {runs!r}; need an integer >= 1")
    targets = sorted(float(x) for x in np.atleast_1d(phi_targets))
    for x in targets:
        if not (0.0 < x <= 0.55):
            raise ValueError(f"phi target {x!r} outside the allowed range (0, 0.55]")
        if pe < 0 and x - window <= phi_start:
            raise ValueError(f"phi target {x} must exceed phi_start + window = "
                             f"{phi_start + window}")
    return targets


def average_targets(pe: float, targets: list[float], allm: np.ndarray,
                    allc: np.ndarray) -> list[CompressionTarget]:
    """Per-target averages over realisations: ``allm`` (runs, targets, 2) holds each
    realisation's mean Πᴮ/nkT and κᴴ/η in the window, ``allc`` its sample counts; κᴮ/η =
    −(3/4)φ(Πᴮ − Π₀)/Pe with the Carnahan–Starling Π₀ (thesis eq. 6.7); standard errors."""
    out = []
    for t, pt in enumerate(targets):
        mp = mean_of_runs(allm[:, t, 0])
        mh = mean_of_runs(allm[:, t, 1])
        p0 = float(carnahan_starling_pressure(pt))
        out.append(CompressionTarget(
            phi=pt, pressure=mp.mean, pressure_err=mp.err, kappa_B=-0.75 * pt * (mp.mean - p0) / pe,
            kappa_B_err=abs(0.75 * pt * mp.err / pe), kappa_H=mh.mean, kappa_H_err=mh.err,
            pi0=p0, pe_fluid=float(pe / (1.0 - pt)), runs_used=mp.n,
            steps_averaged=float(allc[:, t].mean())))
    return out


def compress_through_targets(engine, targets: list[float], window: float, compress: bool,
                             eps: float, volume, errors: tuple) -> tuple:
    """Step ``engine`` (``phi``, ``step()`` → a record with ``pressure`` and
    ``trace_hydro``) until φ has passed every target window |φ − φ_t| ≤ w (rising for
    ``compress``, falling otherwise), averaging Πᴮ/nkT and κᴴ/η = Σ tr Sᴱ/(3V·3ε) over the
    steps inside each window (ε = Pe/(3π) the imposed rate, ``volume(engine)`` the cell
    volume).  A step that raises one of ``errors`` stops the realisation, keeping what it had.

    Returns (means (T, 2) with NaN where a window got no step, counts (T,), steps, the stop
    message or None)."""
    lo, hi = min(targets) - window, max(targets) + window
    sums = np.zeros((len(targets), 2))
    cnts = np.zeros(len(targets))
    steps = 0
    stopped = None
    while True:
        phi = engine.phi
        if (compress and phi > hi) or ((not compress) and phi < lo):
            break
        try:
            rec = engine.step()
        except errors as exc:
            stopped = f"phi = {engine.phi:.4f}: {exc}"
            break
        steps += 1
        ph = engine.phi
        kh = rec.trace_hydro / (3.0 * volume(engine) * 3.0 * eps)
        for t, pt in enumerate(targets):
            if abs(ph - pt) <= window:
                sums[t, 0] += rec.pressure
                sums[t, 1] += kh
                cnts[t] += 1
    with np.errstate(invalid="ignore", divide="ignore"):
        means = np.where(cnts[:, None] > 0, sums / np.maximum(cnts, 1)[:, None], np.nan)
    return means, cnts, steps, stopped
