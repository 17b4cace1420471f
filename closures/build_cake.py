"""Tables of the cake closures (φ 0.5 → jamming) from the BD ensemble, and the default spec.

``scripts/make_default_closures.py`` runs :func:`build_cake_tables` through
:func:`closures.build.build_all`. From the campaign's job outputs
(``--campaign benchmarks/results/bd_jamming``) it first writes the merged ensemble
``closures/data/bd_jamming_ensemble.json`` (every realisation's bins, the jobs with their
digests: :func:`closures.ensemble.ensemble_record`); the tables are built from that file, so
they can be rebuilt and checked (``tests/closures/test_bundle.py``) without the job outputs.

=====================================  ======================================================
file                                   what
=====================================  ======================================================
``default_osmotic_pressure.h5``        Π₀/nkT for S = 0.1 (uniform diameters): BMCSL below
                                       φ_a, the slowest compression's branch above φ_b
                                       (:class:`closures.cake.QuasiStaticPressure`), to
                                       Π₀ = :data:`Z_TOP`, just below φ_J
``default_bulk_viscosity.h5``          κ/η(φ, Pe): the fluid join at φ ≤ 0.5, the cake
                                       construction above (:class:`closures.cake.
                                       CakeBulkViscosity`)
``default_shear_viscosity.h5``         η_p/η = ηᴮ: Table 5.12 below φ = 0.5, the project's
                                       BD of the S = 0.1 mixture at 0.50–0.56
                                       (:data:`CAKE_ETA_B_NODES`), continued above by Brady's
                                       (12/5)φ²g₀/D∞ˢ with g₀ diverging at φ_J
``monodisperse_*.h5``                  the same for S = 0 where its data reach the glass
                                       without crystallising; else the fluid closures with
                                       Carnahan–Starling (the previous default)
``default_spec.json``                  the default bundle spec: these tables, fallbacks that
                                       continue them (the free-volume form of Π₀, scaled
                                       closures with φ_rcp = φ_J) and ``phi_max`` = φ_J
=====================================  ======================================================

Why S = 0.1 is the default: the shipped cases are colloidal silica, which is 5–10 %
polydisperse and does not crystallise; the monodisperse BD crystallises above φ ≈ 0.52 (the
thesis's runs and this campaign's S = 0 runs say so), so equal spheres have no disordered
cake to describe above it. ``closures.bundle.MONODISPERSE_SPEC`` selects the other set.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from bulkvisc_common.limits import read_text_limited
from bulkvisc_common.provenance import provenance
from closures import cake as ck
from closures import ensemble as en
from closures import join as jn
from closures import models as m
from closures.backing import Backer, cell_centres, dominant_backing
from closures.build_records import attach_backing, phi_regions, shear_viscosity_table
from closures.errors import ClosureInputError
from closures.table import ClosureTable

DATA_DIR = Path(__file__).parent / "data"
ENSEMBLE_FILE = DATA_DIR / "bd_jamming_ensemble.json"
DEFAULT_SPEC_FILE = DATA_DIR / "default_spec.json"
#: the campaign's output folder, relative to the repository root
DEFAULT_CAMPAIGN = "benchmarks/results/bd_jamming"
#: the default polydispersity and size distribution (module docstring)
DEFAULT_POLYDISPERSITY = 0.1
DEFAULT_DISTRIBUTION = "uniform"
#: a cell within this distance in ln|Pe| of a simulated rate (a quarter decade) counts as at
#: that rate for the backing map
NEAR_RATE = 0.25 * np.log(10.0)
#: the tables end where Π₀/nkT reaches this (a fraction 1e-5 … 1e-6 below φ_J)
Z_TOP = 1e5

NORMALIZATION_KAPPA = ("kappa/eta, interparticle part (excludes the single-particle "
                       "4/3 phi/(1-phi)); Pe = (1/3)<e> b^2/(2D), D = kT/(6 pi eta b), negative "
                       "in compression, b the volume-equivalent radius <b^3>^(1/3) for "
                       "polydisperse spheres; Pe > 0 (expansion) carries the Pe -> 0 value")


def read_ensemble(path: str | Path = ENSEMBLE_FILE) -> tuple[list[en.Group], dict[str, Any]]:
    """(groups, record) of a merged-ensemble file."""
    path = Path(path)
    obj = json.loads(read_text_limited(path, max_bytes=64 * 1024 * 1024,
                                       what="BD ensemble", error=ClosureInputError))
    return en.groups_from_record(obj, str(path)), obj


def cake_phi_nodes(pi0: ck.QuasiStaticPressure, n_top: int = 80) -> np.ndarray:
    """φ nodes above φ_c: every 0.0025 to 0.60, then clustered geometrically toward φ_J
    (where Π₀ = :data:`Z_TOP`)."""
    top = pi0.phi_at(Z_TOP)
    pj = pi0.phi_jam
    mid = np.linspace(ck.PHI_C, 0.60, 41)
    near = pj - np.geomspace(pj - 0.60, pj - top, n_top)
    extra = [x for x in (pi0.phi_a, pi0.phi_b, 0.52, 0.55, 0.58, 0.62) if x < top]
    return np.unique(np.concatenate([mid, near, extra]).round(12))


# ---------------------------------------------------------------------------------------------
# Π₀
# ---------------------------------------------------------------------------------------------

def osmotic_table(cake: ck.CakeSet, rec: dict[str, Any]) -> ClosureTable:
    """Π₀/nkT(φ) from φ = 0 to Π₀ = :data:`Z_TOP`."""
    pi0 = cake.pi0
    low = jn.phi_grid([], start=0.0, n_top=2)
    phi = np.unique(np.concatenate([low[low < ck.PHI_C], cake_phi_nodes(pi0)]))
    val, err = pi0(phi)
    prov = provenance("closures.build_cake.osmotic_table",
                      {"polydispersity": cake.polydispersity,
                       "distribution": cake.distribution},
                      generator="scripts/make_default_closures.py", ensemble=rec,
                      quasi_static=pi0.record(), unused=cake.unused,
                      model="Pi0: equilibrium EOS joined (C2) to the slowest BD compression")
    table = ClosureTable(axes={"phi": phi}, values={"pi": val}, errors={"pi": err},
                         source="bd+analytic", normalization="Pi/(n k T), n the number density",
                         provenance=prov)
    (pc,) = cell_centres(table)
    codes, legend = dominant_backing([(np.ones(pc.size), pi0.backers(pc))])
    return attach_backing(table, legend, {"pi": codes})


# ---------------------------------------------------------------------------------------------
# κ
# ---------------------------------------------------------------------------------------------

def _kappa_high_codes(kappa: ck.CakeBulkViscosity, phi_c: np.ndarray, pe_c: np.ndarray,
                      legend: list[Backer]) -> np.ndarray:
    """Backing codes of the cells above φ_c (rules in docs/closures.md): a cell is backed by
    a rate's simulation where that rate's anchor (the nearest in ln|Pe| between the slowest
    and the fastest rate) takes at least half its weight from the data; beyond the measured
    rates, where the held data correction does; else by the prior: the fluid join's own map
    up to φ = 0.52 (its measured nodes), an extrapolation above."""
    an = kappa.anchors(phi_c)
    low = phi_c <= 0.52
    join_codes = np.zeros((phi_c.size, pe_c.size), dtype=np.uint8)
    if np.any(low):
        join_codes[low] = dominant_backing(kappa.join.terms(phi_c[low], pe_c), legend)[0]

    def code(b: Backer) -> int:
        if b not in legend:
            legend.append(b)
        return legend.index(b)

    sim = [code(Backer("simulation", f"kappa: {lab}, excess over Pi0")) for lab in an.labels]
    ext = [code(Backer("extrapolation", f"kappa: {lab}, its form continued beyond its last "
                                         f"bin (phi = {r.phi_end:.4g})"))
           for lab, r in zip(an.labels, kappa.rates)]
    below = code(Backer("extrapolation", "kappa below the slowest simulated rate "
                                         f"(Pe = {an.pe[0]:.3g}): its correction to the prior "
                                         "faded with the join's crossover shape"))
    above = code(Backer("extrapolation", "kappa above the fastest simulated rate "
                                         f"(Pe = {an.pe[-1]:.3g}): its correction to the prior "
                                         "held"))
    prior = code(Backer("extrapolation", "kappa: the fluid join's scaled form (thesis eq. "
                                         "6.10/6.11, ratio frozen above phi = 0.52), its phi "
                                         f"axis stretched above {ck.PHI_STRETCH:g} to diverge "
                                         f"at phi_J = {kappa.pi0.phi_jam:.5g}; backed by no "
                                         "data"))
    x_an = np.log(np.abs(an.pe))
    out = np.empty((phi_c.size, pe_c.size), dtype=np.uint8)
    for j, pe in enumerate(pe_c):
        x = np.log(abs(pe)) if pe < 0 else -np.inf
        if x < x_an[0] - NEAR_RATE:
            k, where = 0, "below"
        elif x > x_an[-1] + NEAR_RATE:
            k, where = len(x_an) - 1, "above"
        else:
            k, where = int(np.argmin(np.abs(x_an - x))), "inside"
        for i in range(phi_c.size):
            if an.data_share[k, i] >= 0.5:
                if where == "inside":
                    out[i, j] = ext[k] if an.beyond_data[k, i] else sim[k]
                else:
                    out[i, j] = below if where == "below" else above
            elif phi_c[i] <= 0.52:
                out[i, j] = join_codes[i, j]
            else:
                out[i, j] = prior
    return out


def kappa_table(cake: ck.CakeSet, fluid_table: ClosureTable, rec: dict[str, Any]
                ) -> ClosureTable:
    """κ/η(φ, Pe): ``fluid_table`` (the join, its nodes and map) at φ ≤ φ_c, the cake above."""
    low = fluid_table.axes["phi"]
    low = low[low <= ck.PHI_C]
    pe = fluid_table.axes["pe"]
    high = cake_phi_nodes(cake.pi0)
    high = high[high > ck.PHI_C]
    n_low = low.size
    vl = fluid_table.values["kappa"][:n_low]
    el = fluid_table.errors["kappa"][:n_low]
    vh, eh = cake.kappa.grid(high, pe)
    phi = np.concatenate([low, high])
    prov = provenance("closures.build_cake.kappa_table",
                      {"polydispersity": cake.polydispersity},
                      generator="scripts/make_default_closures.py", ensemble=rec,
                      fluid_join=fluid_table.provenance, quasi_static=cake.pi0.record(),
                      cake=cake.kappa.record(high), unused=cake.unused,
                      model="joined BD closure below phi_c; the cake excess above "
                            "(closures.cake.CakeBulkViscosity)")
    table = ClosureTable(axes={"phi": phi, "pe": pe},
                         values={"kappa": np.vstack([vl, vh])},
                         errors={"kappa": np.vstack([el, eh])}, source="bd+thesis",
                         normalization=NORMALIZATION_KAPPA, provenance=prov)
    phi_c, pe_c = cell_centres(table)
    legend: list[Backer] = []
    lo = phi_c < ck.PHI_C
    codes_lo = dominant_backing(cake.kappa.join.terms(phi_c[lo], pe_c), legend)[0]
    codes_hi = _kappa_high_codes(cake.kappa, phi_c[~lo], pe_c, legend)
    return attach_backing(table, legend, {"kappa": np.vstack([codes_lo, codes_hi])})


# ---------------------------------------------------------------------------------------------
# η_p
# ---------------------------------------------------------------------------------------------

#: Green–Kubo ηᴮ/η of the cake mixture measured by the project's BD in the dense fluid, per
#: polydispersity S (uniform diameters): (φ, ηᴮ/η, standard error), the converged runs of one
#: φ pooled by :func:`bulkvisc_common.stats.inverse_variance_mean`, the error widened by the
#: tail-model systematic (benchmarks/results/bd_shear_dense/, N = 1000, after 50 τ of
#: equilibration, Δτ = 2e-4; the longest runs at each φ, 800 τ (two runs a φ at 0.52–0.56,
#: one at 0.50); ``benchmarks/bd_shear_dense_analysis.py``, whose summary and these nodes
#: ``tests/analysis/test_bd_shear_dense_analysis.py`` recomputes from the runs). The same
#: protocol on equal spheres is the check against Table 5.12: 0.87 ± 0.11 and 0.96 ± 0.06 of
#: it at φ 0.45, 0.50 (400 τ) and 0.87 ± 0.08 at 0.52 (800 τ; the 400 τ runs there gave
#: 0.72–0.80, so shorter runs are superseded). For the mixture the 800 τ runs equal the 400 τ
#: ones at 0.52 and 0.56 and are 1.21× them at 0.55. Below the first node the equal-sphere
#: Table 5.12 stands in for the mixture, which equals the equal spheres within errors at
#: φ 0.50–0.52.
CAKE_ETA_B_NODES: dict[float, tuple[tuple[float, float, float], ...]] = {
    0.1: ((0.5, 8.878, 0.98),
          (0.52, 14.496, 0.621),
          (0.55, 49.864, 2.804),
          (0.56, 84.505, 11.133)),
}
#: where the nodes come from (for the provenance and the backing map)
CAKE_ETA_B_SOURCE = ("project BD Green-Kubo eta_B of the S = {s:g} mixture (bd_shear_dense, "
                     "N = 1000, 800 tau a run at phi 0.50-0.56)")


def cake_eta_points(eb: jn.Scattered, eb_rec: dict[str, Any], polydispersity: float
                    ) -> tuple[jn.Scattered, dict[str, Any]]:
    """The ηᴮ points of the cake table for ``polydispersity``: the project's dense-fluid
    nodes (:data:`CAKE_ETA_B_NODES`, backed by ``simulation``) where it has them, the fluid
    source ``eb`` (Table 5.12 by default) below the first node; ``eb`` unchanged for an S
    without nodes."""
    nodes = next((v for k, v in CAKE_ETA_B_NODES.items()
                  if abs(k - polydispersity) < 1e-9), None)
    if not nodes:
        return eb, eb_rec
    first = min(n[0] for n in nodes)
    base = eb.where(eb.phi < first - 1e-9)
    what = CAKE_ETA_B_SOURCE.format(s=polydispersity)
    phi = np.concatenate([base.phi, [n[0] for n in nodes]])
    val = np.concatenate([base.value, [n[1] for n in nodes]])
    err = np.concatenate([base.error, [n[2] for n in nodes]])
    backers = (*base.backers(), *(Backer("simulation", f"{what} at phi = {n[0]:g}")
                                  for n in nodes))
    pts = jn.Scattered(phi, val, err, label=f"{eb.label} below phi = {first:g}; {what}",
                       route=eb.route, point_backers=backers)
    rec = {**eb_rec, "cake_nodes": {"polydispersity": polydispersity,
                                    "nodes": [list(n) for n in nodes], "source": what,
                                    "runs": "benchmarks/results/bd_shear_dense",
                                    "fluid_source_below": first}}
    return pts, rec


def shear_table(eb: jn.Scattered, eb_rec: dict[str, Any], phi_rcp: float, top: float,
                name: str) -> tuple[ClosureTable, jn.Parameter]:
    """η_p/η = ηᴮ continued by Brady's form with g₀ diverging at ``phi_rcp`` (= φ_J), on a grid
    to ``top``. No campaign measures the shear stress of the glass: above the last ηᴮ point
    the values are an extrapolation and backed as one."""
    def model(p):
        return m.brownian_shear_viscosity_nohi(p, phi_rcp)

    def alt(p):
        return np.asarray(p, float) ** 2 * m.contact_value(p, phi_rcp=phi_rcp)

    par = jn.Parameter("eta_B", eb.phi, eb.value, eb.error, model, alt, dilute_ratio=1.0,
                       notes=[eb.label], node_backers=eb.backers(), label="eta_B",
                       continuation=f"Brady's (12/5) phi^2 g0/D_inf^s, g0 diverging at "
                                    f"phi_J = {phi_rcp:.5g}")
    base = jn.phi_grid(eb.phi)
    base = base[base < 0.55]
    phi = np.unique(np.concatenate([base, np.linspace(0.55, 0.60, 21),
                                    phi_rcp - np.geomspace(phi_rcp - 0.60, phi_rcp - top, 60),
                                    eb.phi]).round(12))
    val, err = par(phi)
    prov = provenance(
        "closures.build_cake.shear_table", {"phi_rcp": phi_rcp, "top": top},
        generator="scripts/make_default_closures.py", green_kubo=eb_rec, parameter=par.record(),
        phi_regions=phi_regions(phi, float(eb.phi[0]), float(eb.phi[-1])),
        meaning="eta_p = eta^B: the particle (Brownian + collisional) shear viscosity without "
                "HI; no campaign measures it above the last eta^B point: extrapolated there, "
                "with g0 diverging at the jamming density of the osmotic pressure",
        model=name)
    return shear_viscosity_table(phi, val, err, prov, par), par


# ---------------------------------------------------------------------------------------------
# The set and the default spec
# ---------------------------------------------------------------------------------------------

def spec_for(prefix: str, cake: ck.CakeSet | None) -> dict[str, Any]:
    """The bundle spec of a table set (``prefix``: ``default`` or ``monodisperse``)."""
    if cake is None:
        return {"osmotic_pressure": {"table": f"{prefix}_osmotic_pressure.h5", "quantity": "pi",
                                     "fallback": {"model": "carnahan-starling"}},
                "bulk_viscosity": {"table": f"{prefix}_bulk_viscosity.h5", "quantity": "kappa",
                                   "fallback": {"model": "scaled-nohi"}},
                "shear_viscosity": {"table": f"{prefix}_shear_viscosity.h5",
                                    "quantity": "eta_p",
                                    "fallback": {"model": "brownian-shear-nohi"}},
                "hindrance": {"table": "default_hindrance.h5", "quantity": "K",
                              "fallback": {"model": "richardson-zaki", "exponent": 5.1}},
                "phi_max": m.PHI_RCP}
    b = cake.pi0.slow.central
    coef = dict(zip(("p0", "p1", "p2", "p3"), (float(x) for x in b.params[1:])))
    pj = float(b.phi_jam)
    return {"osmotic_pressure": {"table": f"{prefix}_osmotic_pressure.h5", "quantity": "pi",
                                 "fallback": {"model": "free-volume", "phi_j": pj, **coef,
                                              "phi_from": float(cake.pi0.phi_b)}},
            "bulk_viscosity": {"table": f"{prefix}_bulk_viscosity.h5", "quantity": "kappa",
                               "fallback": {"model": "scaled-nohi", "phi_rcp": pj}},
            "shear_viscosity": {"table": f"{prefix}_shear_viscosity.h5", "quantity": "eta_p",
                                "fallback": {"model": "brownian-shear-nohi", "phi_rcp": pj}},
            "hindrance": {"table": "default_hindrance.h5", "quantity": "K",
                          "fallback": {"model": "richardson-zaki", "exponent": 5.1}},
            "phi_max": pj}


def build_cake_tables(groups: list[en.Group], rec: dict[str, Any], fluid_kappa: ClosureTable,
                      eta_b: tuple[jn.Scattered, dict[str, Any]], fluid_shear: ClosureTable,
                      fluid_pi: ClosureTable, join: jn.Join, *,
                      polydispersity: float, prefix: str, phi_a: float = ck.PHI_A,
                      phi_b: float = ck.PHI_B) -> tuple[dict[str, ClosureTable], dict[str, Any],
                                                    ck.CakeSet | None]:
    """The three tables of one polydispersity and their spec; with no campaign rate reaching
    the glass for it (e.g. S = 0, which crystallises), the fluid tables (Carnahan–Starling, the
    join, ηᴮ to φ_rcp = 0.64) under the same names, and the spec of the previous default."""
    summary = {"groups": [g.label for g in groups if abs(g.polydispersity - polydispersity)
                          < 1e-9]}
    try:
        cake = ck.build_cake(groups, polydispersity, join, phi_a=phi_a, phi_b=phi_b)
    except ClosureInputError as exc:
        summary["not_built"] = str(exc)
        tables = {f"{prefix}_osmotic_pressure.h5": fluid_pi,
                  f"{prefix}_bulk_viscosity.h5": fluid_kappa,
                  f"{prefix}_shear_viscosity.h5": fluid_shear}
        return tables, {"spec": spec_for(prefix, None), "summary": summary}, None
    rec_small = {k: v for k, v in rec.items() if k != "groups"}
    rec_small["jobs"] = [j for g in groups for j in g.jobs
                         if abs(g.polydispersity - polydispersity) < 1e-9]
    pi_t = osmotic_table(cake, rec_small)
    kappa_t = kappa_table(cake, fluid_kappa, rec_small)
    top = float(pi_t.axes["phi"][-1])
    eta_cake = cake_eta_points(*eta_b, polydispersity)
    shear_t, _ = shear_table(*eta_cake, cake.pi0.phi_jam, top,
                             f"BD Green-Kubo eta_B, g0 diverging at phi_J (S = "
                             f"{polydispersity:g})")
    summary.update(phi_J=cake.pi0.phi_jam, rates=[r.group.label for r in cake.rates],
                   pi0_from=cake.pi0.slow.group.label, unused=cake.unused)
    return ({f"{prefix}_osmotic_pressure.h5": pi_t, f"{prefix}_bulk_viscosity.h5": kappa_t,
             f"{prefix}_shear_viscosity.h5": shear_t},
            {"spec": spec_for(prefix, cake), "summary": summary}, cake)
