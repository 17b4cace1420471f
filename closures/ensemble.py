"""The BD compression ensemble of the cake campaign: reading, merging and smoothing.

Input: the outputs of ``micro bd compress --json`` of the production campaign
``benchmarks/campaigns/bd_jamming.yaml`` (one file per seed-block job,
``benchmarks/results/bd_jamming/<job>.json``). Each holds, per realisation, the pressure
Z = Π/nkT in φ bins of width 0.005 (time-weighted means over the bin, with the bin's mean φ and
mean step Δτ: ``trajectory_runs``), the jamming density of each realisation
(``phi_jam_fit.per_run``), whether any stored state crystallised (``crystallised``, and the bond
order every Δφ = 0.02, ``order``) and the size moments of the radii.

Merging (:func:`load_campaign`)
-------------------------------
Realisations are pooled per (polydispersity S, Pe, N) across jobs (seed blocks); a job counted
twice (the same id) is refused. States that crystallised are excluded by default (issue 20):
a job whose output says ``crystallised`` keeps only the bins that lie entirely below the last
stored bond-order φ with no crystal-like realisation (the crystal appeared somewhere in the
next Δφ = 0.02, so nothing above that φ is kept).

The step-size bias (measured in docs/bd.md)
------------------------------------------
The engine's pressure is low by a relative −k·c_eff, c_eff = √Δτ·Z/6 (the step's Brownian
displacement over the free-volume gap 6⟨b⟩/Z). Every realisation's bin is corrected as
Z/(1 − k·c_eff) with its own Δτ and Z (:func:`bias_corrected`); equivalently 1/Z_raw =
1/Z + (k/6)√Δτ, so k is six times the slope of 1/Z against √Δτ at fixed state. k depends on
the state (:class:`StepBias`, :data:`BIAS_K_NODES`): 1.32–1.49 in the dense equilibrium
fluid (φ = 0.50–0.56, step series Δτ = 5e-5 … 1e-3 of ``benchmarks/bd_poly_pressure.py``,
the φ = 0.52–0.56 ones the ``bd_dense_eos`` campaign's, two states per φ pooled) and
1.84–1.96 in the compressed glass (φ = 0.58, 0.61, the adaptive-step series of
``benchmarks/bd_jamming_step_bias.py``, refitted in this convention), linear in φ between the
nodes and held beyond them; measured for S = 0.1 and applied to the equal-sphere (S = 0) runs
too, where no step series exists. (The constant k = 1.6 used before this measurement — the glass
series fitted as Z₀(1 − k c) with c from Z₀, which differs from this convention at second
order — over-corrected the dense fluid by 0.1–0.3·c_eff, up to 1 % of Z at φ 0.52, and
under-corrected the glass by ≈ 0.3·c_eff ≈ 1.5 %; with BMCSL ≈ 1 % low at φ 0.54–0.56
(:class:`closures.cake.EquationOfState`) this was the offset of the slowest compressions over
the equation of state: benchmarks/CAMPAIGNS.md, bd_jamming.) The uncertainty of k is carried by
rebuilding with k(φ) ± its node errors (``StepBias(±1)``), not as a statistical error, because
it is common to every bin and rate.

Smoothing one rate (:func:`fit_branch`)
--------------------------------------
Near jamming the free-volume form Z ≈ Cφ/(φ_J − φ) holds (docs/bd.md); over the whole
compression, from the fluid at φ = 0.40 to the last bin, the measured Z of every rate is
described by

    Z(φ) = φ / [(φ_J − φ) P(φ)],     P = p₀ + p₁x + p₂x² + p₃x³,  x = φ − 0.55,

fitted (φ_J and the pᵢ, weighted least squares) to every realisation's corrected bins, each
weighted by the realisation-to-realisation scatter at its φ (the relative standard deviation
over realisations, pooled over five neighbouring bins). P stays near 1/C: 0.28 in the fluid at
0.45 (where Z follows the equilibrium curve), 0.3 near jamming. Measured on the Pe = −1e-2,
S = 0.1 job (4 realisations, φ = 0.40 – 0.63): χ²/dof = 1.03 with the cubic, 1.76 or more with
a quadratic or with φ_J fixed to the local free-volume fit on Z ≥ 30 (that fit assumes P
constant over its window, where P changes by 9 %; it gives 0.6498, the global form 0.6461, the
window Z ≥ 60 0.6483: the divergence lies 0.015 – 0.02 beyond the last bin, and its location is
uncertain by this spread, which the tables state). Realisations are correlated along φ (one
history each), so the fit's covariance understates the error: the error of Z(φ) is the larger
of the fit's (scaled by the Birge ratio when χ²/dof > 1) and the jackknife over realisations.

Radius convention for polydisperse spheres (derived)
----------------------------------------------------
The engine measures lengths in the mean radius ⟨b⟩ and time in ⟨b⟩²/2D(⟨b⟩), so its
Pe = (1/3)e⟨b⟩²/(2D(⟨b⟩)) = πη⟨b⟩³e/kT, and φ = n(4π/3)⟨b³⟩. The excess stress nkT·ΔZ = −κe
then gives κ/η = nπ⟨b⟩³ΔZ/|Pe| = (3/4)φ(⟨b⟩³/⟨b³⟩)ΔZ/|Pe|, not the (3/4)φΔZ/|Pe| of equal
spheres that ``micro bd compress`` prints in ``targets`` (3 % too large at S = 0.1). The closures
use the **volume-equivalent radius** b_v = ⟨b³⟩^{1/3}, with which φ = n(4π/3)b_v³, Z = Π/nkT and
κ/η = (3/4)φΔZ/|Pe_v| hold exactly as for equal spheres, with Pe_v = πηb_v³e/kT =
Pe·⟨b³⟩/⟨b⟩³ (:attr:`Group.pe_closure`). A macro case of a polydisperse suspension then gives
b_v as its particle radius (1.0099⟨b⟩ at S = 0.1, uniform diameters).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from bulkvisc_common.limits import read_text_limited
from bulkvisc_common.stats import inverse_variance_mean
from closures.errors import ClosureInputError

__all__ = ["BIAS_K_NODES", "StepBias", "STEP_BIAS", "BIN_WIDTH", "Run", "Group", "Branch",
           "read_job", "load_campaign", "bias_corrected", "fit_step_bias", "pool_states",
           "fit_branch",
           "ensemble_record", "groups_from_record", "ENSEMBLE_FORMAT"]

#: the step-bias coefficient k of the pressure (relative bias −k·c_eff, module docstring) of
#: the S = 0.1 mixture, measured: (φ, k, standard error), each :func:`fit_step_bias` of runs
#: at several steps from one state (two independent states pooled by :func:`pool_states` at
#: 0.52–0.56). 0.50: benchmarks/results/bd_poly_pressure.json (N = 500, τ = 8 at each of
#: Δτ = 1e-4 … 1e-3); 0.52–0.56: benchmarks/results/bd_dense_eos/ and bd_dense_eos_repeat/
#: (N = 1000, τ = 40 at each of Δτ = 5e-5 … 5e-4, 50 τ equilibrated); 0.58, 0.61:
#: benchmarks/results/bd_jamming_step_bias.json (N = 500, compressed states, τ = 2 at
#: c = 0.025 – 0.1). ``tests/closures/test_cake.py`` refits them from those files.
BIAS_K_NODES: tuple[tuple[float, float, float], ...] = (
    (0.50, 1.3170, 0.1458),
    (0.52, 1.4249, 0.0732),
    (0.54, 1.4756, 0.0543),
    (0.56, 1.4909, 0.0530),
    (0.5802, 1.8414, 0.1126),
    (0.6101, 1.9563, 0.1412),
)
#: φ bin width of the trajectories
BIN_WIDTH = 0.005
#: centre of the polynomial P(φ) of the smoothing form
PHI_REF = 0.55
#: degree of P
P_DEGREE = 3
#: format tag of the merged-ensemble record (closures/data/bd_jamming_ensemble.json)
ENSEMBLE_FORMAT = "bd-jamming-ensemble/1"
#: largest job output read (a regular file)
MAX_JOB_BYTES = 32 * 1024 * 1024


@dataclass(frozen=True)
class StepBias:
    """k(φ) of the step bias: the measured nodes (:data:`BIAS_K_NODES`), linear in φ between
    them and held beyond, shifted by ``shift`` node errors (±1: the bounds the closures carry
    as the bias systematic)."""

    shift: float = 0.0

    def k(self, phi: np.ndarray | float) -> np.ndarray:
        x, k, e = (np.array(c, float) for c in zip(*BIAS_K_NODES))
        phi = np.asarray(phi, float)
        return np.interp(phi, x, k) + self.shift * np.interp(phi, x, e)

    def record(self) -> dict[str, Any]:
        return {"shift_sigma": self.shift, "nodes_phi_k_err": [list(n) for n in BIAS_K_NODES],
                "rule": "Z/(1 - k(phi) c_eff), c_eff = sqrt(dt) Z/6, k linear in phi between "
                        "the nodes, held beyond (closures.ensemble)"}


#: the central step-bias model
STEP_BIAS = StepBias()


def fit_step_bias(dt: Sequence[float], z: Sequence[float],
                  z_err: Sequence[float]) -> dict[str, float]:
    """k and the Δτ → 0 pressure of one state from runs at several steps: the weighted line
    1/Z_raw = 1/Z₀ + (k/6)√Δτ (the correction of :func:`bias_corrected` solved for Z₀; weights
    from the runs' errors, σ(1/Z) = σ_Z/Z²).

    Returns ``z0``, ``z0_err``, ``k``, ``k_err`` (from the fit's covariance) and ``chi2``,
    ``dof``; :class:`ClosureInputError` for fewer than 3 steps or a non-positive Z or error."""
    x = np.sqrt(np.asarray(dt, float))
    z = np.asarray(z, float)
    e = np.asarray(z_err, float)
    if x.size < 3 or z.shape != x.shape or e.shape != x.shape:
        raise ClosureInputError(f"fit_step_bias needs the same number (>= 3) of steps, "
                                f"pressures and errors; got {x.size}, {z.size}, {e.size}")
    if not (np.all(z > 0) and np.all(e > 0) and np.all(x > 0)):
        raise ClosureInputError("fit_step_bias: every step, pressure and error must be > 0")
    y, s = 1.0 / z, e / z ** 2
    a = np.column_stack([np.ones_like(x), x]) / s[:, None]
    coef, *_ = np.linalg.lstsq(a, y / s, rcond=None)
    cov = np.linalg.inv(a.T @ a)
    chi2 = float(np.sum((a @ coef - y / s) ** 2))
    return {"z0": float(1.0 / coef[0]), "z0_err": float(np.sqrt(cov[0, 0]) / coef[0] ** 2),
            "k": float(6.0 * coef[1]), "k_err": float(6.0 * np.sqrt(cov[1, 1])),
            "chi2": chi2, "dof": int(x.size - 2)}


def pool_states(fits: Sequence[dict[str, float]]) -> dict[str, float]:
    """Independent states of one φ (each a :func:`fit_step_bias` result) pooled: Z₀ and k
    each by :func:`bulkvisc_common.stats.inverse_variance_mean` (weighted mean, its error
    √(1/Σw) widened by the Birge factor max(1, √(χ²/dof)) of the states about the mean).
    One state is returned as it is. Keys ``z0``, ``z0_err``, ``k``, ``k_err``, ``states``,
    ``z0_chi2``, ``k_chi2`` (χ² of the states about the mean)."""
    if not fits:
        raise ClosureInputError("pool_states needs at least one fitted state")
    out: dict[str, float] = {"states": len(fits)}
    for key in ("z0", "k"):
        e = [f[key + "_err"] for f in fits]
        if not all(x > 0 for x in e):
            raise ClosureInputError(f"pool_states: every {key}_err must be > 0")
        m, err, chi2_dof = inverse_variance_mean([f[key] for f in fits], e)
        out[key], out[key + "_err"] = m, err
        out[key + "_chi2"] = 0.0 if chi2_dof is None else chi2_dof * (len(fits) - 1)
    return out


def bias_corrected(z: np.ndarray, dt: np.ndarray, k: np.ndarray | float) -> np.ndarray:
    """Z/(1 − k·c_eff), c_eff = √Δτ·Z/6: the step-size bias removed (module docstring); ``k``
    a number or one per Z (:meth:`StepBias.k` at the bins' φ)."""
    z = np.asarray(z, float)
    c = np.sqrt(np.asarray(dt, float)) * z / 6.0
    return z / (1.0 - np.asarray(k, float) * c)


@dataclass
class Run:
    """One realisation: the mean φ, Z = Π/nkT (raw, biased) and Δτ of each of its bins."""

    job: str
    run: int
    phi: np.ndarray
    pressure: np.ndarray
    dt: np.ndarray
    phi_jam: float | None = None

    def record(self) -> dict[str, Any]:
        return {"job": self.job, "run": self.run, "phi_jam": self.phi_jam,
                "phi": [float(f"{x:.9g}") for x in self.phi],
                "pressure": [float(f"{x:.9g}") for x in self.pressure],
                "dt": [float(f"{x:.9g}") for x in self.dt]}


@dataclass
class Group:
    """The realisations of one (polydispersity, Pe, N), pooled over jobs."""

    polydispersity: float
    pe: float
    n: int
    moments: dict[str, float]
    runs: list[Run] = field(default_factory=list)
    jobs: list[dict[str, Any]] = field(default_factory=list)

    @property
    def key(self) -> tuple[float, float, int]:
        return (self.polydispersity, self.pe, self.n)

    @property
    def label(self) -> str:
        return (f"S = {self.polydispersity:g}, Pe = {self.pe:g}, N = {self.n}, "
                f"{len(self.runs)} realisations ({len(self.jobs)} jobs)")

    @property
    def b3_ratio(self) -> float:
        """⟨b³⟩/⟨b⟩³ (1 for equal spheres)."""
        return float(self.moments["b3"] / self.moments["b1"] ** 3)

    @property
    def pe_closure(self) -> float:
        """Pe on the volume-equivalent radius, Pe·⟨b³⟩/⟨b⟩³ (module docstring)."""
        return self.pe * self.b3_ratio

    def points(self, bias: StepBias = STEP_BIAS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every realisation's bins: (φ, corrected Z, realisation index)."""
        phi = np.concatenate([r.phi for r in self.runs])
        z = np.concatenate([bias_corrected(r.pressure, r.dt, bias.k(r.phi)) for r in self.runs])
        idx = np.concatenate([np.full(r.phi.size, i) for i, r in enumerate(self.runs)])
        return phi, z, idx

    def bins(self, bias: StepBias = STEP_BIAS, min_runs: int = 2) -> dict[str, np.ndarray]:
        """Merged bins (at least ``min_runs`` realisations): mean φ, mean corrected Z, its
        standard error over realisations, the pooled relative scatter of one realisation
        (five neighbouring bins), the number of realisations and the mean c_eff."""
        phi, z, idx = self.points(bias)
        cut = np.floor(phi / BIN_WIDTH + 1e-9).astype(int)
        out: dict[str, list] = {n: [] for n in ("bin", "phi", "z", "sem", "rel_sd", "runs",
                                                "c_eff")}
        dts = np.concatenate([r.dt for r in self.runs])
        for b in np.unique(cut):
            s = cut == b
            if s.sum() < min_runs:
                continue
            zs = z[s]
            out["bin"].append(b)
            out["phi"].append(phi[s].mean())
            out["z"].append(zs.mean())
            sd = zs.std(ddof=1)
            out["sem"].append(sd / np.sqrt(s.sum()))
            out["rel_sd"].append(sd / zs.mean())
            out["runs"].append(int(s.sum()))
            out["c_eff"].append(float(np.mean(np.sqrt(dts[s]) * zs / 6.0)))
        res = {n: np.asarray(v, float) for n, v in out.items()}
        rel = res["rel_sd"]
        res["rel_sd_pooled"] = np.array([np.sqrt(np.mean(rel[max(0, i - 2):i + 3] ** 2))
                                         for i in range(rel.size)])
        return res

    def phi_jam(self) -> tuple[float, float, int]:
        """(mean, standard error, count) of the realisations' free-volume φ_J (Z ≥ 30 fit)."""
        v = np.array([r.phi_jam for r in self.runs if r.phi_jam is not None], float)
        if v.size == 0:
            return float("nan"), float("nan"), 0
        err = v.std(ddof=1) / np.sqrt(v.size) if v.size > 1 else float("nan")
        return float(v.mean()), float(err), int(v.size)

    @property
    def phi_end(self) -> float:
        """Median over realisations of the last bin's φ (where the data stop)."""
        return float(np.median([r.phi[-1] for r in self.runs]))


def _num(obj: dict, key: str, where: str) -> float:
    v = obj.get(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
        raise ClosureInputError(f"{where}: {key!r} must be a finite number; got {v!r}")
    return float(v)


def _crystal_limit(out: dict, where: str) -> float | None:
    """φ above which a crystallised job's bins are dropped (None: keep all)."""
    if not out.get("crystallised"):
        return None
    order = out.get("order")
    if not isinstance(order, list) or not order:
        return 0.0  # says crystallised without saying where: keep nothing
    clean = 0.0
    for o in sorted((o for o in order if isinstance(o, dict) and "phi" in o),
                    key=lambda o: o["phi"]):
        if int(o.get("crystallised_runs", 0) or 0) > 0:
            return clean
        clean = float(o["phi"])
    return clean


def read_job(path: str | Path) -> tuple[dict[str, Any], list[Run], dict[str, Any]]:
    """One ``micro bd compress --json`` output: (group description, realisations, job record).

    :class:`ClosureInputError` naming the file and the key when it is not such an output."""
    path = Path(path)
    where = str(path)
    text = read_text_limited(path, max_bytes=MAX_JOB_BYTES, what="compression job output",
                             error=ClosureInputError)
    try:
        out = json.loads(text)
    except ValueError as exc:
        raise ClosureInputError(f"{where}: not JSON ({exc})") from None
    if not isinstance(out, dict) or not isinstance(out.get("trajectory_runs"), list):
        raise ClosureInputError(f"{where}: not a `micro bd compress --json` output with "
                                "'trajectory_runs'")
    pe = _num(out, "pe", where)
    n = int(_num(out, "n", where))
    s = float(out.get("polydispersity") or 0.0)
    mom = out.get("size_moments") or {"b1": 1.0, "b2": 1.0, "b3": 1.0}
    moments = {k: _num(mom, k, f"{where} size_moments") for k in ("b1", "b2", "b3")}
    job = path.name[:-5] if path.name.endswith(".json") else path.name
    per_run = (out.get("phi_jam_fit") or {}).get("per_run") or []
    limit = _crystal_limit(out, where)
    runs = []
    for k, r in enumerate(out["trajectory_runs"]):
        try:
            phi, z, dt = (np.asarray(r[key], float) for key in ("phi", "pressure", "dt"))
        except (KeyError, TypeError, ValueError):
            raise ClosureInputError(f"{where}: trajectory_runs[{k}] needs lists phi, pressure, "
                                    "dt") from None
        if not (phi.shape == z.shape == dt.shape) or phi.ndim != 1 or not np.all(
                np.isfinite(phi) & np.isfinite(z) & np.isfinite(dt)) or np.any(dt <= 0) \
                or np.any(z <= 0) or np.any(np.diff(phi) <= 0):
            raise ClosureInputError(f"{where}: trajectory_runs[{k}] must hold equal-length "
                                    "finite lists, phi increasing, pressure and dt > 0")
        if limit is not None:
            keep = (np.floor(phi / BIN_WIDTH + 1e-9) + 1) * BIN_WIDTH <= limit + 1e-12
            phi, z, dt = phi[keep], z[keep], dt[keep]
        if phi.size == 0:
            continue
        pj = per_run[k] if k < len(per_run) else None
        pj = float(pj) if isinstance(pj, (int, float)) and np.isfinite(pj) and \
            limit is None else None
        runs.append(Run(job, int(r.get("run", k)), phi, z, dt, pj))
    digest = "sha256:" + hashlib.sha256(text.encode()).hexdigest()
    rec = {"job": job, "file": path.name, "digest": digest, "runs": len(out["trajectory_runs"]),
           "seed": out.get("seed"), "crystallised": bool(out.get("crystallised")),
           "kept_below_phi": limit,
           "phi_jam_zmin_x2": (out.get("phi_jam_fit") or {}).get("phi_jam_zmin_x2")}
    desc = {"polydispersity": round(s, 12), "pe": pe, "n": n, "moments": moments}
    return desc, runs, rec


def load_campaign(paths: Iterable[str | Path]) -> list[Group]:
    """Groups (S, Pe, N) of the job outputs ``paths`` (files, or folders whose ``*.json`` are
    read; unfinished ``*.json.tmp`` files are not outputs), sorted by S, then |Pe|."""
    files: list[Path] = []
    for p in paths:
        p = Path(p)
        if p.is_dir():
            files += sorted(p.glob("*.json"))
        elif p.is_file():
            files.append(p)
        else:
            raise ClosureInputError(f"campaign input {str(p)!r} is neither a job output nor a "
                                    "folder of them")
    groups: dict[tuple, Group] = {}
    seen: dict[str, str] = {}
    for f in files:
        desc, runs, rec = read_job(f)
        if rec["job"] in seen:
            raise ClosureInputError(f"job {rec['job']} given twice ({seen[rec['job']]}, {f})")
        seen[rec["job"]] = str(f)
        key = (desc["polydispersity"], desc["pe"], desc["n"])
        g = groups.setdefault(key, Group(desc["polydispersity"], desc["pe"], desc["n"],
                                         desc["moments"]))
        if not np.allclose([g.moments[k] for k in ("b1", "b2", "b3")],
                           [desc["moments"][k] for k in ("b1", "b2", "b3")], rtol=1e-9):
            raise ClosureInputError(f"{f}: size moments differ from the other jobs of "
                                    f"{g.label}")
        g.runs += runs
        g.jobs.append(rec)
    for g in groups.values():  # the same ensemble whatever the order of the inputs
        g.runs.sort(key=lambda r: (r.job, r.run))
        g.jobs.sort(key=lambda j: j["job"])
    return sorted(groups.values(), key=lambda g: (g.polydispersity, abs(g.pe), g.n))


def ensemble_record(groups: Sequence[Group]) -> dict[str, Any]:
    """The merged ensemble as JSON (what the builder reads; closures/data)."""
    return {"format": ENSEMBLE_FORMAT,
            "bias": STEP_BIAS.record(),
            "radius_convention": "volume-equivalent radius <b^3>^(1/3): Pe_closure = "
                                 "Pe <b^3>/<b>^3 (closures.ensemble)",
            "groups": [{"polydispersity": g.polydispersity, "pe": g.pe, "n": g.n,
                        "moments": g.moments, "jobs": g.jobs,
                        "runs": [r.record() for r in g.runs]} for g in groups]}


def groups_from_record(obj: Any, where: str = "ensemble") -> list[Group]:
    """Groups from :func:`ensemble_record`'s JSON."""
    if not isinstance(obj, dict) or obj.get("format") != ENSEMBLE_FORMAT:
        raise ClosureInputError(f"{where}: not a {ENSEMBLE_FORMAT} record")
    out = []
    for g in obj["groups"]:
        grp = Group(float(g["polydispersity"]), float(g["pe"]), int(g["n"]),
                    {k: float(v) for k, v in g["moments"].items()}, jobs=list(g["jobs"]))
        for r in g["runs"]:
            grp.runs.append(Run(r["job"], int(r["run"]), np.asarray(r["phi"], float),
                                np.asarray(r["pressure"], float), np.asarray(r["dt"], float),
                                r.get("phi_jam")))
        out.append(grp)
    return out


# ---------------------------------------------------------------------------------------------
# The smooth form of one rate
# ---------------------------------------------------------------------------------------------

def _form(x: np.ndarray, phi: np.ndarray) -> np.ndarray:
    pj, coef = x[0], x[1:]
    return phi / ((pj - phi) * np.polyval(coef[::-1], phi - PHI_REF))


@dataclass
class Branch:
    """Z(φ) of one rate: the fitted form, its covariance and the jackknife."""

    group: Group
    bias: StepBias
    params: np.ndarray
    cov: np.ndarray
    jack: np.ndarray          # (n_runs, n_params) leave-one-realisation-out parameters
    chi2: float
    dof: int
    phi_lo: float
    phi_hi: float

    @property
    def phi_jam(self) -> float:
        return float(self.params[0])

    @property
    def phi_jam_err(self) -> float:
        return float(np.sqrt(self.cov[0, 0]))

    def inverse(self, phi: np.ndarray) -> np.ndarray:
        """1/Z of the form, (φ_J − φ)P(φ)/φ: continuous through φ_J (negative beyond)."""
        phi = np.asarray(phi, float)
        return (self.params[0] - phi) * np.polyval(self.params[1:][::-1], phi - PHI_REF) / phi

    def __call__(self, phi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Z, standard error) at φ < φ_J: the larger of the fit's error and the jackknife's."""
        phi = np.asarray(phi, float)
        z = _form(self.params, phi)
        eps = 1e-7
        grad = np.empty((self.params.size, phi.size))
        for i in range(self.params.size):
            d = np.zeros_like(self.params)
            d[i] = eps * max(1.0, abs(self.params[i]))
            grad[i] = (_form(self.params + d, phi) - _form(self.params - d, phi)) / (2 * d[i])
        var_fit = np.einsum("ip,ij,jp->p", grad, self.cov, grad)
        n = self.jack.shape[0]
        if n >= 2:
            zj = np.array([_form(p, phi) for p in self.jack])
            var_jack = (n - 1) / n * np.sum((zj - zj.mean(axis=0)) ** 2, axis=0)
        else:
            var_jack = np.zeros_like(z)
        return z, np.sqrt(np.maximum(var_fit, var_jack))

    def record(self) -> dict[str, Any]:
        return {"group": self.group.label, "bias_shift_sigma": self.bias.shift,
                "phi_J": self.phi_jam,
                "phi_J_err": self.phi_jam_err,
                "P_coefficients": self.params[1:].tolist(), "P_centre": PHI_REF,
                "chi2": self.chi2, "dof": self.dof, "phi_range": [self.phi_lo, self.phi_hi],
                "form": "Z = phi/((phi_J - phi) P(phi - 0.55)), P cubic"}


def _fit(phi, z, sig, start):
    def res(x):
        return (_form(x, phi) - z) / sig

    sol = least_squares(res, start, x_scale="jac", method="lm")
    return sol


def fit_branch(group: Group, bias: StepBias = STEP_BIAS, phi_lo: float = 0.40) -> Branch:
    """The smooth form of one rate fitted to its realisations' corrected bins at φ ≥ ``phi_lo``
    (module docstring); :class:`ClosureInputError` for fewer than 2 realisations or 8 bins."""
    if len(group.runs) < 2:
        raise ClosureInputError(f"{group.label}: at least 2 realisations are needed for the "
                                "scatter that weights the fit")
    bins = group.bins(bias)
    phi, z, idx = group.points(bias)
    sel = phi >= phi_lo
    if np.unique(np.floor(phi[sel] / BIN_WIDTH + 1e-9)).size < 8:
        raise ClosureInputError(f"{group.label}: fewer than 8 bins above phi = {phi_lo:g}")
    cut = np.floor(phi / BIN_WIDTH + 1e-9).astype(int)
    rel = np.interp(cut, bins["bin"], bins["rel_sd_pooled"]) if bins["bin"].size else \
        np.full(phi.size, 0.01)
    sig = np.maximum(rel, 1e-4) * z
    phi, z, idx, sig = phi[sel], z[sel], idx[sel], sig[sel]
    pj0 = max(float(phi.max()) + 0.01, group.phi_jam()[0] if group.phi_jam()[2] else 0.0)
    start = np.array([pj0, 0.28] + [0.0] * P_DEGREE)
    sol = _fit(phi, z, sig, start)
    chi2 = float(np.sum(sol.fun ** 2))
    dof = max(int(phi.size - start.size), 1)
    jac = sol.jac
    try:
        cov = np.linalg.inv(jac.T @ jac)
    except np.linalg.LinAlgError:
        cov = np.linalg.pinv(jac.T @ jac)
    cov = cov * max(1.0, chi2 / dof)
    jack = []
    for r in np.unique(idx):
        keep = idx != r
        if np.unique(np.floor(phi[keep] / BIN_WIDTH + 1e-9)).size >= 8:
            jack.append(_fit(phi[keep], z[keep], sig[keep], sol.x).x)
    if not np.all(np.isfinite(sol.x)) or sol.x[0] <= phi.max():
        raise ClosureInputError(f"{group.label}: the smoothing fit failed (phi_J = "
                                f"{sol.x[0]:.4g} not beyond the data)")
    return Branch(group, bias, sol.x, cov, np.asarray(jack).reshape(-1, start.size), chi2, dof,
                  float(phi.min()), float(phi.max()))
