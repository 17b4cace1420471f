"""Every closure a user can pick, compared with the thesis table that measures the same quantity.

:data:`CHECKS` is the one list of comparisons, each with its tolerance:

* :class:`WithinErrors` — for closures built from simulation data (the shipped default and HI
  tables, the BD tables): every point must agree within ``k`` combined standard errors,
  z = (closure − thesis)/√(σ_thesis² + σ_closure² + σ_interp²), where σ_closure is the
  table's own stated error (or not, when ``closure_error=False``) and σ_interp the
  interpolation error of the table at the point (|table − the formula it was built from|);
* :class:`Pinned` — for analytic models (and for data a closure deliberately does not follow):
  what they achieve, pinned: the median and the largest relative deviation must stay within
  ``band`` of the stated numbers, so any change of the model is noticed.

``tests/closures/test_closure_vs_thesis.py`` asserts every check; ``scripts/
closure_vs_thesis.py`` writes ``docs/closure_vs_thesis.md`` and the README block from the same
list. Thesis data come from :mod:`closures.thesis` (``tests/data/thesis``).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from closures import models as m
from closures import scaled as sc
from closures import thesis as th
from closures.bundle import DATA_DIR
from closures.registry import get_model
from closures.table import ClosureTable

ROOT = Path(__file__).resolve().parents[1]


# ---------------------------------------------------------------------------------------------
# Tolerances and results
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class WithinErrors:
    """Every point within ``k`` combined standard errors."""

    k: float = 3.0
    closure_error: bool = True

    def text(self) -> str:
        what = "thesis ⊕ closure ⊕ interpolation" if self.closure_error else \
            "thesis ⊕ interpolation"
        return f"|z| ≤ {self.k:g} ({what} errors)"

    def passes(self, r: Result) -> tuple[bool, str]:
        ok = r.max_abs_z <= self.k
        return ok, f"max |z| = {r.max_abs_z:.3g} (allowed {self.k:g})"


@dataclass(frozen=True)
class Pinned:
    """Median and largest relative deviation pinned to ``± band``."""

    median: float
    largest: float
    band: float = 0.005

    def text(self) -> str:
        return (f"pinned: median {self.median:+.3f}, largest {self.largest:+.3f} "
                f"(± {self.band:g})")

    def passes(self, r: Result) -> tuple[bool, str]:
        ok = abs(r.median_rel - self.median) <= self.band and abs(
            r.largest_rel - self.largest) <= self.band
        return ok, (f"median {r.median_rel:+.4f} (pinned {self.median:+.4f}), largest "
                    f"{r.largest_rel:+.4f} (pinned {self.largest:+.4f}), band ± {self.band:g}")


@dataclass
class Result:
    """Deviations of a closure from a thesis table."""

    n: int
    phi: np.ndarray
    pe: np.ndarray | None
    thesis: np.ndarray
    thesis_err: np.ndarray
    closure: np.ndarray
    closure_err: np.ndarray
    interp_err: np.ndarray

    @property
    def rel(self) -> np.ndarray:
        return self.closure / self.thesis - 1.0

    @property
    def z(self) -> np.ndarray:
        return (self.closure - self.thesis) / np.sqrt(self.thesis_err**2 + self.closure_err**2
                                                      + self.interp_err**2)

    @property
    def median_rel(self) -> float:
        return float(np.median(self.rel))

    @property
    def largest_rel(self) -> float:
        """The relative deviation of largest magnitude (signed)."""
        r = self.rel
        return float(r[np.argmax(np.abs(r))])

    @property
    def max_abs_z(self) -> float:
        return float(np.max(np.abs(self.z)))

    def worst(self) -> str:
        i = int(np.argmax(np.abs(self.z)))
        pe = "" if self.pe is None else f", Pe = {self.pe[i]:.4g}"
        return (f"phi = {self.phi[i]:g}{pe}: closure {self.closure[i]:.4g} ± "
                f"{self.closure_err[i]:.2g}, thesis {self.thesis[i]:.4g} ± "
                f"{self.thesis_err[i]:.2g}")


@dataclass(frozen=True)
class Check:
    """One comparison: ``closure`` (as a user picks it) against thesis ``table``."""

    key: str
    closure: str
    quantity: str
    table: str
    tolerance: WithinErrors | Pinned
    run: Callable[[], Result]
    note: str = ""


# ---------------------------------------------------------------------------------------------
# Closure evaluation helpers
# ---------------------------------------------------------------------------------------------

_TABLES: dict[str, ClosureTable] = {}


def _table(name: str) -> ClosureTable:
    if name not in _TABLES:
        _TABLES[name] = ClosureTable.read(DATA_DIR / name)
    return _TABLES[name]


_JOINS: dict[str, Any] = {}


def _join(name: str):
    """The join the shipped table was built from (for its interpolation error)."""
    if not _JOINS:
        from closures import build

        _JOINS["default"] = build.default_bulk_viscosity()[1]
        _, hi = build.thesis_hi_bulk_viscosity()
        _JOINS.update({"hi_kappa_B": hi["kappa_B"], "hi_kappa_H": hi["kappa_H"]})
        _JOINS["shear"] = build.default_shear_viscosity()[1]
    return _JOINS[name]


def _tab(name: str, quantity: str, phi, pe=None):
    t = _table(name)
    coords = {"phi": phi} if pe is None else {"phi": phi, "pe": pe}
    v = t.evaluate(quantity, **coords)
    e = t.evaluate(quantity, kind="errors", **coords) if quantity in t.errors else \
        np.zeros_like(v)
    return v, e


def _result(pts: th.Points, closure, closure_err=None, interp=None, pe=None) -> Result:
    closure = np.asarray(closure, float)
    zeros = np.zeros_like(closure)
    return Result(int(closure.size), pts.phi, pts.pe if pe is None else pe, pts.value,
                  pts.error, closure, zeros if closure_err is None else np.asarray(
                      closure_err, float), zeros if interp is None else np.abs(
                      np.asarray(interp, float)))


def _sub(pts: th.Points, mask: np.ndarray) -> th.Points:
    return th.Points(pts.table, pts.quantity, pts.phi[mask], pts.value[mask], pts.error[mask],
                     None if pts.pe is None else pts.pe[mask],
                     None if pts.row is None else pts.row[mask], pts.notes)


def _steady(pts: th.Points) -> np.ndarray:
    from closures.join import NOHI_STEADY_PE_HAT

    return np.abs(pts.pe) / sc.diffusivity_scale_nohi(pts.phi) >= NOHI_STEADY_PE_HAT


def _model(name: str, phi, pe=None, **params):
    return get_model(name)(phi, pe, **params)


def _pe0(phi):
    return np.full_like(np.asarray(phi, float), -1e-4)


# --- individual comparisons ------------------------------------------------------------------

def _cs_vs(table: str) -> Callable[[], Result]:
    def run():
        pts = th.equilibrium(table)
        return _result(pts, _model("carnahan-starling", pts.phi))
    return run


def _bd_pi0():
    pts = th.equilibrium("5.1")
    t = _table("bd_osmotic_pressure.h5")
    pts = _sub(pts, np.isin(np.round(pts.phi, 6), np.round(t.axes["phi"], 6)))
    v, e = _tab("bd_osmotic_pressure.h5", "Pi0", pts.phi)
    return _result(pts, v, e)


def _default_kappa_b():
    pts = th.equilibrium("5.6")
    v, e = _tab("default_bulk_viscosity.h5", "kappa", pts.phi, _pe0(pts.phi))
    jv, _ = _join("default").evaluate(pts.phi, _pe0(pts.phi))
    return _result(pts, v, e, v - jv)


def _default_kappa_p(steady: bool):
    def run():
        pts = th.bd_compression_kappa_p()
        pts = _sub(pts, _steady(pts) if steady else ~_steady(pts))
        v, e = _tab("default_bulk_viscosity.h5", "kappa", pts.phi, pts.pe)
        jv, _ = _join("default").evaluate(pts.phi, pts.pe)
        return _result(pts, v, e, v - jv)
    return run


def _bd_table_points(steady: bool) -> th.Points:
    t = _table("bd_kappa_p.h5")
    P, E = np.meshgrid(t.axes["phi"], t.axes["pe"], indexing="ij")
    pts = th.Points("bd_kappa_p.h5", "kappa_P", P.ravel(), t.values["kappa_P"].ravel(),
                    t.errors["kappa_P"].ravel(), E.ravel())
    return _sub(pts, _steady(pts) if steady else ~_steady(pts))


def _default_vs_bd(steady: bool):
    def run():
        pts = _bd_table_points(steady)
        v, e = _tab("default_bulk_viscosity.h5", "kappa", pts.phi, pts.pe)
        jv, _ = _join("default").evaluate(pts.phi, pts.pe)
        return _result(pts, v, e, v - jv)
    return run


def _nearest_nodes(axis: np.ndarray, q: np.ndarray) -> np.ndarray:
    """The table's own node for each thesis Pe (−10/6 printed there as −1.66667)."""
    return axis[np.argmin(np.abs(axis[None, :] - q[:, None]), axis=1)]


def _bd_kappa_vs_63():
    pts = th.bd_compression_kappa_p()
    t = _table("bd_kappa_p.h5")
    keep = np.isin(np.round(pts.phi, 6), np.round(t.axes["phi"], 6)) & np.array(
        [np.any(np.isclose(t.axes["pe"], q, rtol=1e-4)) for q in pts.pe])
    pts = _sub(pts, keep)
    node = _nearest_nodes(t.axes["pe"], pts.pe)
    v, e = _tab("bd_kappa_p.h5", "kappa_P", pts.phi, node)
    return _result(pts, v, e)


def _bd_pi_vs_61():
    pts = th.bd_compression_pi()
    t = _table("bd_kappa_p.h5")
    keep = np.isin(np.round(pts.phi, 6), np.round(t.axes["phi"], 6)) & np.array(
        [np.any(np.isclose(t.axes["pe"], q, rtol=1e-4)) for q in pts.pe])
    pts = _sub(pts, keep)
    node = _nearest_nodes(t.axes["pe"], pts.pe)
    v, e = _tab("bd_kappa_p.h5", "Pi", pts.phi, node)
    return _result(pts, v, e)


def _pi_from_kappa(kappa, phi, pe):
    """Π/nkT = Π₀ + (4/3)κ(−Pe)/φ (eq. 6.7 solved for Π), Π₀ Carnahan–Starling."""
    return m.osmotic_pressure(phi) + 4.0 / 3.0 * np.asarray(kappa) * (-pe) / phi


def _default_pi(steady: bool):
    def run():
        pts = th.bd_compression_pi()
        pts = _sub(pts, _steady(pts) if steady else ~_steady(pts))
        k, e = _tab("default_bulk_viscosity.h5", "kappa", pts.phi, pts.pe)
        return _result(pts, _pi_from_kappa(k, pts.phi, pts.pe), 4.0 / 3.0 * e * (-pts.pe)
                       / pts.phi)
    return run


def _scaled_nohi(table: str, steady: bool | None = None):
    def run():
        if table == "5.6":
            pts = th.equilibrium("5.6")
            return _result(pts, _model("scaled-nohi", pts.phi, _pe0(pts.phi)))
        if table == "6.1":
            pts = th.bd_compression_pi()
            k = _model("scaled-nohi", pts.phi, pts.pe)
            return _result(pts, _pi_from_kappa(k, pts.phi, pts.pe))
        pts = th.bd_compression_kappa_p()
        if steady is not None:
            pts = _sub(pts, _steady(pts) if steady else ~_steady(pts))
        return _result(pts, _model("scaled-nohi", pts.phi, pts.pe))
    return run


def _hi_zero(part: str):
    def run():
        pts = th.equilibrium("5.7" if part == "kappa_B" else "5.11")
        v, e = _tab("thesis_hi_bulk_viscosity.h5", part, pts.phi, _pe0(pts.phi))
        jv, _ = _join(f"hi_{part}").evaluate(pts.phi, _pe0(pts.phi))
        inside = pts.phi <= _table("thesis_hi_bulk_viscosity.h5").axes["phi"][-1]
        return _result(_sub(pts, inside), v[inside], e[inside], (v - jv)[inside])
    return run


def _hi_comp(part: str):
    def run():
        pts = th.asd_compression_kappa_b() if part == "kappa_B" else \
            th.asd_compression_kappa_h()
        v, e = _tab("thesis_hi_bulk_viscosity.h5", part, pts.phi, pts.pe)
        jv, _ = _join(f"hi_{part}").evaluate(pts.phi, pts.pe)
        return _result(pts, v, e, v - jv)
    return run


def _hi_pi():
    pts = th.asd_compression_pi_minus_1()
    k, e = _tab("thesis_hi_bulk_viscosity.h5", "kappa_B", pts.phi, pts.pe)
    pim1 = _pi_from_kappa(k, pts.phi, pts.pe) - 1.0
    return _result(pts, pim1, 4.0 / 3.0 * e * (-pts.pe) / pts.phi)


def _scaled_hi(table: str, constants: str, pe_dependence: str):
    def run():
        kw = {"pe_dependence": pe_dependence, "constants": constants}
        if table in ("5.7", "5.11"):
            pts = th.equilibrium(table)
            pts = _sub(pts, pts.phi < 0.6)
            pe = np.zeros_like(pts.phi)
            part = sc.kappa_b_scaled_hi if table == "5.7" else sc.kappa_h_scaled_hi
            return _result(pts, part(pts.phi, pe, **kw))
        if table == "6.4":
            pts = th.asd_compression_pi_minus_1()
            k = sc.kappa_b_scaled_hi(pts.phi, pts.pe, **kw)
            return _result(pts, _pi_from_kappa(k, pts.phi, pts.pe) - 1.0)
        pts = th.asd_compression_kappa_b() if table == "6.6" else th.asd_compression_kappa_h()
        part = sc.kappa_b_scaled_hi if table == "6.6" else sc.kappa_h_scaled_hi
        return _result(pts, part(pts.phi, pts.pe, **kw))
    return run


#: from this φ the default (S = 0.1) η_p table is the project's BD of the mixture
#: (:data:`closures.build_cake.CAKE_ETA_B_NODES`), not Table 5.12
SHEAR_OWN_FROM = 0.5


def _default_shear(dense: bool):
    """The default η_p table against Table 5.12: below :data:`SHEAR_OWN_FROM`, where it is
    built from the table (interpolation error: its difference from the fluid join of the
    table alone); from there on, the project's S = 0.1 nodes against the equal-sphere table
    (no interpolation error: the difference is the measurement)."""
    def run():
        pts = th.equilibrium("5.12")
        pts = _sub(pts, (pts.phi >= SHEAR_OWN_FROM - 1e-9) if dense else
                   (pts.phi < SHEAR_OWN_FROM - 1e-9))
        v, e = _tab("default_shear_viscosity.h5", "eta_p", pts.phi)
        if dense:
            return _result(pts, v, e)
        jv, _ = _join("shear")(pts.phi)
        return _result(pts, v, e, v - jv)
    return run


def _shear_model(name: str):
    def run():
        pts = th.equilibrium("5.12")
        return _result(pts, _model(name, pts.phi))
    return run


def project_greenkubo_runs() -> list[dict[str, Any]]:
    """The project's BD Green–Kubo runs (``benchmarks/results/bd_greenkubo_*.json``)."""
    out = []
    for path in sorted((ROOT / "benchmarks" / "results").glob("bd_greenkubo_phi*_N*_tau*.json")):
        rec = json.loads(path.read_text())
        out.append({"file": path.name, "phi": float(rec["phi"]), "eta_B": rec["eta_B"],
                    "eta_B_err": rec["eta_B_err"], "kappa_B": rec["kappa_B"],
                    "kappa_B_err": rec["kappa_B_err"],
                    "tau": rec.get("production_tau")})
    return out


def _project_eta_b():
    runs = [r for r in project_greenkubo_runs() if (r["tau"] or 0) >= 400]
    ref = th.equilibrium("5.12")
    pts = th.Points("5.12", "etaB_over_eta", np.array([r["phi"] for r in runs]),
                    np.array([ref.at(r["phi"])[0] for r in runs]),
                    np.array([ref.at(r["phi"])[1] for r in runs]))
    return _result(pts, [r["eta_B"] for r in runs], [r["eta_B_err"] for r in runs])


# ---------------------------------------------------------------------------------------------
# The list
# ---------------------------------------------------------------------------------------------

_D = "default"
_HI = "thesis_hi_bulk_viscosity.h5"

CHECKS: list[Check] = [
    # osmotic pressure
    Check("cs/5.1", "carnahan-starling (monodisperse Π)", "Π₀/nkT", "5.1",
          Pinned(+0.0294, +0.1509), _cs_vs("5.1"),
          "BD's finite time step biases its Π₀ low (thesis §5.3.1)"),
    Check("cs/5.2", "carnahan-starling (monodisperse Π)", "Π₀/nkT", "5.2",
          Pinned(-0.0041, -0.1024), _cs_vs("5.2")),
    Check("bd-pi0/5.1", "bd_osmotic_pressure.h5", "Π₀/nkT", "5.1", WithinErrors(3.0),
          _bd_pi0, "project BD, N = 500, same Δτ as the thesis"),
    # bulk viscosity without HI
    Check("default/5.6", f"{_D} κ (bulk_viscosity)", "κᴮ/η at Pe = −1e-4", "5.6",
          WithinErrors(1.0, closure_error=False), _default_kappa_b,
          "the join passes through the linear-response κᴮ it is built from"),
    Check("default/6.3-steady", f"{_D} κ", "κᴾ/η, |P̂e| ≥ 10", "6.3", WithinErrors(3.0),
          _default_kappa_p(True), "compression data the join is fitted to"),
    Check("default/6.3-low", f"{_D} κ", "κᴾ/η, |P̂e| < 10", "6.3",
          Pinned(+0.1640, +5.5572, band=0.05), _default_kappa_p(False),
          "not used: non-steady / finite-cell at low rates (thesis §6.4.1); errors 0.3–2.4× "
          "the value"),
    Check("default/bd-steady", f"{_D} κ", "κᴾ/η, |P̂e| ≥ 10", "bd_kappa_p.h5",
          WithinErrors(3.0), _default_vs_bd(True), "project BD, N = 500, 4 runs"),
    Check("default/bd-low", f"{_D} κ", "κᴾ/η, Pe = −1.67", "bd_kappa_p.h5",
          Pinned(+0.1611, +0.3587, band=0.01), _default_vs_bd(False),
          "not used (|P̂e| < 10)"),
    Check("default/6.1-steady", f"{_D} κ + CS Π₀", "Π/nkT in compression, |P̂e| ≥ 10", "6.1",
          WithinErrors(3.0), _default_pi(True)),
    Check("scaled-nohi/5.6", "scaled-nohi", "κᴮ/η at Pe = −1e-4", "5.6",
          Pinned(+1.2323, +2.1752, band=0.005), _scaled_nohi("5.6"),
          "the issue-12 table: dilute 12φ² scaled with D̂"),
    Check("scaled-nohi/6.3-steady", "scaled-nohi", "κᴾ/η, |P̂e| ≥ 10", "6.3",
          Pinned(-0.0468, -0.2043, band=0.005), _scaled_nohi("6.3", True),
          "the regime the thesis fitted it to"),
    Check("scaled-nohi/6.3-all", "scaled-nohi", "κᴾ/η, all rows", "6.3",
          Pinned(+0.0862, +11.8270, band=0.02), _scaled_nohi("6.3", None)),
    Check("scaled-nohi/6.1", "scaled-nohi + CS Π₀", "Π/nkT in compression", "6.1",
          Pinned(+0.0505, +0.5530, band=0.005), _scaled_nohi("6.1")),
    Check("bd-kappa/6.3", "bd_kappa_p.h5", "κᴾ/η", "6.3", WithinErrors(3.0),
          _bd_kappa_vs_63, "project BD vs thesis BD at common (φ, Pe)"),
    Check("bd-pi/6.1", "bd_kappa_p.h5 (Pi)", "Π/nkT in compression", "6.1",
          WithinErrors(3.0), _bd_pi_vs_61),
    # bulk viscosity with HI
    Check("hi/5.7", f"{_HI} (kappa_B)", "κᴮ/η at Pe = −1e-4", "5.7", WithinErrors(3.0),
          _hi_zero("kappa_B")),
    Check("hi/5.11", f"{_HI} (kappa_H)", "κ′∞/η (κᴴ at Pe → 0)", "5.11", WithinErrors(3.0),
          _hi_zero("kappa_H")),
    Check("hi/6.6", f"{_HI} (kappa_B)", "κᴮ/η in compression", "6.6", WithinErrors(3.0),
          _hi_comp("kappa_B"), "errors of 6.6 derived from 6.5"),
    Check("hi/6.7", f"{_HI} (kappa_H)", "κᴴ/η − (4/3)φ in compression", "6.7",
          WithinErrors(3.0), _hi_comp("kappa_H")),
    Check("hi/6.4", f"{_HI} (kappa_B) + CS Π₀", "Πᴮ/nkT − 1 in compression", "6.4",
          WithinErrors(3.0), _hi_pi),
    Check("scaled-hi/5.7", "scaled-hi (recomputed, table)", "κᴮ/η at Pe = 0", "5.7",
          Pinned(+1.4696, +2.3811, band=0.005), _scaled_hi("5.7", "recomputed", "table"),
          "κᴮ(0) = 9.92 scaled with φ²g₀/(D₀ˢD̂_H)"),
    Check("scaled-hi-thesis/5.7", "scaled-hi (thesis constants, linear-response)",
          "κᴮ/η at Pe = 0", "5.7", Pinned(+0.3314, +0.8227, band=0.005),
          _scaled_hi("5.7", "thesis", "linear-response"), "κᴮ(0) = 5.348 as printed"),
    Check("scaled-hi/5.11", "scaled-hi (recomputed, table)", "κ′∞/η (κᴴ at Pe = 0)", "5.11",
          Pinned(-0.1194, -0.2035, band=0.005), _scaled_hi("5.11", "recomputed", "table")),
    Check("scaled-hi-thesis/5.11", "scaled-hi (thesis constants, linear-response)",
          "κ′∞/η (κᴴ at Pe = 0)", "5.11", Pinned(-0.1268, -0.2102, band=0.005),
          _scaled_hi("5.11", "thesis", "linear-response")),
    Check("scaled-hi/6.6", "scaled-hi (recomputed, table)", "κᴮ/η in compression", "6.6",
          Pinned(+0.6272, +15.9485, band=0.05), _scaled_hi("6.6", "recomputed", "table")),
    Check("scaled-hi/6.7", "scaled-hi (recomputed, table)", "κᴴ/η − (4/3)φ in compression",
          "6.7", Pinned(+0.1043, +1.8760, band=0.005),
          _scaled_hi("6.7", "recomputed", "table")),
    Check("scaled-hi/6.4", "scaled-hi (recomputed, table) + CS Π₀", "Πᴮ/nkT − 1", "6.4",
          Pinned(+0.2664, +0.9497, band=0.005), _scaled_hi("6.4", "recomputed", "table")),
    # shear viscosity
    Check("default-shear/5.12", f"{_D} η_p (shear_viscosity), φ < 0.5", "ηᴮ/η", "5.12",
          WithinErrors(1.0), _default_shear(False), "the table passes through Table 5.12"),
    Check("default-shear-dense/5.12", f"{_D} η_p, φ ≥ 0.5 (project BD, S = 0.1)", "ηᴮ/η",
          "5.12", Pinned(-0.1635, -0.2167, band=0.005), _default_shear(True),
          "the S = 0.1 mixture's own BD (bd_shear_dense, 800 τ runs at 0.52–0.56) against the "
          "equal-sphere table; the same protocol on equal spheres gives 0.96 ± 0.06 of it at "
          "φ 0.50 and 0.87 ± 0.08 at 0.52 (docs/bd.md)"),
    Check("brownian-shear-nohi/5.12", "brownian-shear-nohi", "ηᴮ/η", "5.12",
          Pinned(+1.0211, +2.2702, band=0.005), _shear_model("brownian-shear-nohi")),
    Check("scaled-shear-nohi/5.12", "scaled-shear-nohi", "η_p/η (vs the no-HI ηᴮ)", "5.12",
          Pinned(+4.0281, +23.3426, band=0.005), _shear_model("scaled-shear-nohi"),
          "includes the hydrodynamic η′∞ − 1, absent without HI"),
    Check("project-bd/5.12", "project BD Green–Kubo runs (τ = 400)", "ηᴮ/η", "5.12",
          Pinned(+0.1091, +0.1451, band=0.005), _project_eta_b,
          "benchmarks/results/bd_greenkubo_*_tau400.json; not a closure, the check of the "
          "source"),
]

#: closures a user can pick that no thesis table measures
NOT_MEASURED = [
    ("bmcsl, free-volume (osmotic_pressure)",
     "polydisperse Π₀ and the fitted cake branch: the thesis has equal spheres only (BMCSL at "
     "S = 0 is Carnahan–Starling); checked against the project's polydisperse BD in "
     "tests/closures/test_cake.py and docs/bd.md"),
    ("richardson-zaki, happel (hindrance)", "K(φ): the thesis has no sedimentation table"),
    ("krieger-dougherty, high-frequency-particle (shear_viscosity)",
     "η_s/η − 1 with HI: Table 5.13 gives only its Brownian part"),
    ("constant", "verification only"),
]


def run_all() -> list[tuple[Check, Result, bool, str]]:
    """Every check: (check, result, passes, message)."""
    out = []
    for c in CHECKS:
        r = c.run()
        ok, msg = c.tolerance.passes(r)
        out.append((c, r, ok, msg))
    return out
