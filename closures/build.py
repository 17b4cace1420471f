"""Builders of the shipped closure tables (``scripts/make_default_closures.py`` runs them).

=================================  ==========================================================
file                               built from
=================================  ==========================================================
``default_bulk_viscosity.h5``      linear-response κᴮ(φ) (``--kappa-b-source``; default thesis
                                   Table 5.6) joined to BD compression κᴾ(φ, Pe) (thesis
                                   Table 6.3 and ``bd_kappa_p.h5``), :func:`closures.join.
                                   build_nohi_kappa`
``default_shear_viscosity.h5``     BD Green–Kubo ηᴮ(φ) (``--eta-b-source``; default thesis
                                   Table 5.12), the no-HI particle shear viscosity
``thesis_hi_bulk_viscosity.h5``    with HI: κᴮ from Tables 5.7 + 6.6, κᴴ from 5.11 + 6.7
                                   (source "thesis tables")
``default_osmotic_pressure.h5``    Carnahan–Starling (analytic)
``default_hindrance.h5``           Richardson–Zaki, n = 5.1 (analytic)
=================================  ==========================================================

A point source is ``thesis:<table>`` (read by :mod:`closures.thesis`) or a JSON file of
results (:func:`closures.join.points_from_json`: φ, value, error, route), so replacing the
thesis's κᴮ by the project's own BD result is one command::

    python scripts/make_default_closures.py \\
        --kappa-b-source benchmarks/results/bd_linear_response_kappaB.json

A compression source is ``thesis:6.3``, a closure table with ``kappa_P`` on (φ, Pe) (such as
``bd_kappa_p.h5``) or a JSON list of ``{phi, pe, value, error}`` records.

What backs each cell
--------------------
Every table built here carries its backing map (:mod:`closures.backing`; the rule of the joins
in :mod:`closures.join`). A source's category: ``thesis:<table>`` → ``thesis-table``; a closure
table → its own (``bd_kappa_p.h5``: source ``bd`` → ``simulation``); a JSON result file → the
project's ``simulation``, unless it says otherwise with a top-level ``"backed_by"`` (one of
the four categories). The analytic tables answer their model's backing
(:meth:`closures.registry.Model.backing`: Carnahan–Starling ``extrapolation`` above φ = 0.55).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from bulkvisc_common.limits import read_text_limited
from bulkvisc_common.provenance import provenance
from closures import join as jn
from closures import models as m
from closures import scaled as sc
from closures import thesis as th
from closures.backing import CATEGORIES, Backer, cell_centres, dominant_backing
from closures.build_records import attach_backing, phi_regions, shear_viscosity_table
from closures.errors import ClosureInputError
from closures.plausibility import read_table
from closures.registry import get_model
from closures.table import ClosureTable

DATA_DIR = Path(__file__).parent / "data"

DEFAULT_KAPPA_B_SOURCE = "thesis:5.6"
#: JSON result files read as sources: at most this size (a regular file; /dev/zero refused)
MAX_SOURCE_BYTES = 64 * 1024 * 1024
DEFAULT_ETA_B_SOURCE = "thesis:5.12"
DEFAULT_COMPRESSION_SOURCES = ("thesis:6.3", str(DATA_DIR / "bd_kappa_p.h5"))
#: project result that replaces Table 5.6 when it lands (the BD linear-response issue)
PROJECT_KAPPA_B_RESULT = "benchmarks/results/bd_linear_response_kappaB.json"

_THESIS_LABELS = {
    "5.6": "thesis Table 5.6: BD Green-Kubo kappa_B, N = 1000, dt = 2e-4",
    "5.12": "thesis Table 5.12: BD Green-Kubo eta_B, N = 1000, dt = 2e-4",
    "6.3": "thesis Table 6.3: BD compression kappa_P, N = 1000, 200 runs "
           "(errors from Tables 6.1, 6.2, 5.1)",
}

NORMALIZATION_KAPPA = ("kappa/eta, interparticle part (excludes the single-particle "
                       "4/3 phi/(1-phi)); Pe = (1/3)<e> b^2/(2D), D = kT/(6 pi eta b), negative "
                       "in compression; Pe > 0 (expansion) carries the Pe -> 0 value")


def _file_digest(path: Path) -> str:
    return "sha256:" + hashlib.sha256(path.read_bytes()).hexdigest()


def _thesis_record(number: str) -> dict[str, Any]:
    p = th.path_of(number)
    return {"table": number, "file": f"tests/data/thesis/{p.name}", "digest": _file_digest(p)}


def load_points(source: str, quantity: str) -> tuple[jn.Scattered, dict[str, Any]]:
    """A φ-only point source: ``thesis:5.6``-style or a JSON file; (points, record)."""
    if source.startswith("thesis:"):
        number = source.split(":", 1)[1]
        pts = th.equilibrium(number)
        label = _THESIS_LABELS.get(number, f"thesis Table {number}")
        route = f"{label} (transcribed, tests/data/thesis)"
        rec = {"source": source, "label": label, "route": route, **_thesis_record(number)}
        return jn.Scattered(pts.phi, pts.value, pts.error, label=label, route=route,
                            category="thesis-table"), rec
    path = Path(source)
    if not path.is_file():
        raise ClosureInputError(f"{quantity} source {source!r} is neither 'thesis:<table>' nor "
                                "an existing JSON file")
    try:
        obj = json.loads(read_text_limited(path, max_bytes=MAX_SOURCE_BYTES,
                                           what=f"{quantity} source", error=ClosureInputError))
    except (OSError, ValueError) as exc:
        raise ClosureInputError(f"{quantity} source {path}: not readable JSON ({exc})") from None
    phi, val, err, route = jn.points_from_json(obj, str(path))
    label = f"{path.name}" + (f" ({route})" if route else "")
    category = _json_category(obj, path)
    rec = {"source": str(path), "label": label, "route": route, "digest": _file_digest(path),
           "backed_by": category}
    return jn.Scattered(phi, val, err, label=label, route=route, category=category), rec


def _json_category(obj: Any, path: Path) -> str:
    """A JSON result file's category: its ``"backed_by"``, else ``simulation``."""
    cat = obj.get("backed_by", "simulation") if isinstance(obj, dict) else "simulation"
    if cat not in CATEGORIES:
        raise ClosureInputError(f"{path}: backed_by={cat!r} is not one of "
                                f"{', '.join(CATEGORIES)}")
    return cat


def load_compression(source: str) -> tuple[jn.Scattered, dict[str, Any]]:
    """A (φ, Pe) source of κᴾ: ``thesis:6.3``, a closure table with ``kappa_P``, or JSON."""
    if source == "thesis:6.3":
        pts = th.bd_compression_kappa_p()
        label = _THESIS_LABELS["6.3"]
        return (jn.Scattered(pts.phi, pts.value, pts.error, pts.pe, label=label, route=label,
                             category="thesis-table"),
                {"source": source, "label": label, **_thesis_record("6.3"),
                 "error_from": [_thesis_record(n) for n in ("6.1", "6.2", "5.1")]})
    path = Path(source)
    if not path.is_file():
        raise ClosureInputError(f"compression source {source!r} is neither 'thesis:6.3' nor an "
                                "existing file")
    if path.suffix in (".h5", ".hdf5"):
        t = read_table(path)
        if t.axis_names != ("phi", "pe") or "kappa_P" not in t.values or \
                "kappa_P" not in t.errors:
            raise ClosureInputError(f"compression source {path}: needs kappa_P with errors on "
                                    "axes (phi, pe)")
        P, E = np.meshgrid(t.axes["phi"], t.axes["pe"], indexing="ij")
        ok = t.valid
        prov = t.provenance
        params = prov.get("parameters", {}) if isinstance(prov, dict) else {}
        label = (f"{path.name}: project BD compression, N = {params.get('n', '?')}, "
                 f"{params.get('runs', '?')} runs")
        legend, _ = t.backing_legend("kappa_P")
        idx, _, _ = t.backing_lookup("kappa_P", phi=P[ok], pe=E[ok])
        backers = tuple(Backer(legend[i].category, f"{label}" + (
            "" if len(legend) == 1 else f" ({legend[i].backer})")) for i in idx.tolist())
        return (jn.Scattered(P[ok], t.values["kappa_P"][ok], t.errors["kappa_P"][ok], E[ok],
                             label=label, route=t.source, point_backers=backers),
                {"source": str(path.name) if path.parent == DATA_DIR else str(path),
                 "label": label, "table_checksum": t.checksum(),
                 "git_revision": prov.get("git_revision") if isinstance(prov, dict) else None})
    try:
        recs = json.loads(read_text_limited(path, max_bytes=MAX_SOURCE_BYTES,
                                            what="compression source", error=ClosureInputError))
    except (OSError, ValueError) as exc:
        raise ClosureInputError(f"compression source {path}: not readable JSON ({exc})") from None
    if not isinstance(recs, list) or not all(isinstance(r, dict) and {"phi", "pe"} <= set(r)
                                             for r in recs):
        raise ClosureInputError(f"compression source {path}: expected a list of records with "
                                "phi, pe, value, error")
    phi, val, err, _ = jn.points_from_json(recs, str(path))
    pe = [float(r["pe"]) for r in recs]
    category = _json_category(recs, path)
    return (jn.Scattered(phi, val, err, pe, label=path.name, route=path.name,
                         category=category),
            {"source": str(path), "label": path.name, "digest": _file_digest(path),
             "backed_by": category})


def _join_map(table: ClosureTable, joins: dict[str, list[jn.Join]]) -> ClosureTable:
    """Attach the map of joined quantities: ``{quantity: [joins whose terms add up to it]}``."""
    phi_c, pe_c = cell_centres(table)
    legend: list[Backer] = []
    cells = {q: dominant_backing([t for j in js for t in j.terms(phi_c, pe_c)], legend)[0]
             for q, js in joins.items()}
    return attach_backing(table, legend, cells)


def keep_numbers(new: ClosureTable, old: ClosureTable, name: str) -> ClosureTable:
    """``new`` with the axes, values, errors, mask and ``pe_scale`` of ``old`` bit for bit,
    when ``new`` reproduces them within round-off (axes 1e-14, values and errors 1e-7
    relative: the least-squares joins converge ~1e-9 apart between SciPy releases, NumPy's
    logspace differs in the last bit; the tolerances of tests/closures/test_bundle.py), and
    ``old`` means the same (quantities, source, normalization, roles). Else
    :class:`ClosureInputError` naming every difference: then the builder or its data changed
    and the table must be rebuilt (without ``--keep-shipped-numbers``)."""
    why = []
    for attr in ("axis_names", "quantities", "source", "normalization", "roles"):
        if getattr(new, attr) != getattr(old, attr):
            why.append(f"{attr} {getattr(old, attr)!r} -> {getattr(new, attr)!r}")
    if not why:
        pairs = [(f"axis {a}", old.axes[a], new.axes[a], 1e-14) for a in new.axes]
        pairs += [(f"values {q}", old.values[q], new.values[q], 1e-7) for q in new.quantities]
        pairs += [(f"errors {q}", old.errors.get(q), new.errors.get(q), 1e-7)
                  for q in set(new.errors) | set(old.errors)]
        for what, a, b, rtol in pairs:
            if a is None or b is None or a.shape != b.shape:
                why.append(f"{what}: present in one table only or reshaped")
            elif not np.allclose(a, b, rtol=rtol, atol=0):
                rel = np.max(np.abs(a - b) / np.maximum(np.abs(a), 1e-300))
                why.append(f"{what}: differs by {rel:.3g} relative (> {rtol:g})")
        if not np.array_equal(old.valid, new.valid):
            why.append("valid mask differs")
    if why:
        raise ClosureInputError(f"--keep-shipped-numbers: {name}: the builder no longer makes "
                                "the shipped numbers (" + "; ".join(why) + "); rebuild without "
                                "the option")
    return ClosureTable(
        axes=old.axes, values=old.values, errors=old.errors, valid=old.valid,
        source=new.source, normalization=new.normalization, pe_scale=old.pe_scale,
        roles=new.roles, backing=new.backing,
        provenance={**new.provenance, "numbers_kept": {
            "from_checksum": old.checksum(), "why": "the builder reproduces them within "
            "round-off; kept bit for bit so that only what is new (the backing map) changes"}})


# ---------------------------------------------------------------------------------------------
# Tables
# ---------------------------------------------------------------------------------------------

def default_bulk_viscosity(kappa_b_source: str = DEFAULT_KAPPA_B_SOURCE,
                           compression_sources: tuple[str, ...] | list[str] =
                           DEFAULT_COMPRESSION_SOURCES) -> tuple[ClosureTable, jn.Join]:
    """The default κ/η(φ, Pe) without HI (:func:`closures.join.build_nohi_kappa`)."""
    kb, kb_rec = load_points(kappa_b_source, "kappa_B")
    comps, comp_recs = zip(*(load_compression(s) for s in compression_sources))
    join = jn.build_nohi_kappa(kb, list(comps))
    data_phi = np.concatenate([kb.phi, *[c.phi for c in join.used]])
    phi = jn.phi_grid(data_phi)
    pe = jn.pe_grid()
    val, err = join.grid(phi, pe)
    pending = kappa_b_source == DEFAULT_KAPPA_B_SOURCE
    prov = provenance(
        "closures.build.default_bulk_viscosity",
        {"kappa_b_source": kappa_b_source, "compression_sources": list(compression_sources)},
        generator="scripts/make_default_closures.py",
        linear_response=kb_rec, compression=list(comp_recs),
        linear_response_status=(
            "thesis Table 5.6 with its errors, standing in until the project's settled BD "
            f"linear-response kappa_B ({PROJECT_KAPPA_B_RESULT}) lands; rebuild with "
            f"--kappa-b-source {PROJECT_KAPPA_B_RESULT}") if pending else "project result",
        join=join.record,
        phi_regions=phi_regions(phi, float(min(kb.phi.min(), min(f.phi for f in join.fits))),
                             float(min(kb.phi.max(), max(f.phi for f in join.fits)))),
        model="joined BD closure (closures.join.build_nohi_kappa)")
    table = ClosureTable(axes={"phi": phi, "pe": pe}, values={"kappa": val},
                         errors={"kappa": err}, source="bd+thesis",
                         normalization=NORMALIZATION_KAPPA, provenance=prov)
    return _join_map(table, {"kappa": [join]}), join


def _shear_model(phi):
    return m.brownian_shear_viscosity_nohi(phi)


def default_shear_viscosity(eta_b_source: str = DEFAULT_ETA_B_SOURCE
                            ) -> tuple[ClosureTable, jn.Parameter]:
    """The default η_p/η(φ) without HI: the BD Green–Kubo ηᴮ, continued as
    :class:`closures.join.Parameter` (exact (12/5)φ² as φ → 0, Brady's (12/5)φ²g₀/D∞ˢ
    divergence above the last measured φ)."""
    eb, eb_rec = load_points(eta_b_source, "eta_B")
    par = jn.Parameter("eta_B", eb.phi, eb.value, eb.error, _shear_model, jn._phi2g0,
                       dilute_ratio=1.0, notes=[eb.label], node_backers=eb.backers(),
                       label="eta_B", continuation="Brady's (12/5) phi^2 g0/D_inf^s")
    phi = jn.phi_grid(eb.phi)
    val, err = par(phi)
    prov = provenance(
        "closures.build.default_shear_viscosity", {"eta_b_source": eta_b_source},
        generator="scripts/make_default_closures.py", green_kubo=eb_rec,
        parameter=par.record(), phi_regions=phi_regions(phi, float(eb.phi[0]),
                                                     float(eb.phi[-1])),
        meaning="eta_p = eta^B: the particle (Brownian + collisional) shear viscosity of hard "
                "spheres without HI, the same stress whose trace gives the default kappa; no "
                "hydrodynamic part (eta'_inf - 1), which needs HI",
        model="BD Green-Kubo eta_B")
    return shear_viscosity_table(phi, val, err, prov, par), par


def _hi_b_m0(p):
    return sc.kappa_b_scaled_hi(p, np.zeros_like(p), "linear-response")


def _hi_h_m0(p):
    return sc.kappa_h_scaled_hi(p, np.zeros_like(p), "linear-response")


def _hi_h_minf(p):
    return sc.kappa_h_scaled_hi(p, np.full_like(p, -1e4), "high-pe")


def thesis_hi_bulk_viscosity() -> tuple[ClosureTable, dict[str, jn.Join]]:
    """κ/η(φ, Pe) with HI from the thesis's ASDB-nf tables.

    κᴮ: Table 5.7 (Pe → 0) and 6.6 (compression; errors from 6.5), κ∞ = 0.
    κᴴ: Table 5.11 (κ′∞, Pe → 0) and 6.7 minus the single-particle (4/3)φ (errors 6.8).
    ``kappa`` = κᴮ + κᴴ (interparticle; the single-particle (4/3)φ/(1 − φ) is the bundle's
    :meth:`~closures.Closures.bulk_viscosity_single_particle`).
    """
    z57, c66 = th.equilibrium("5.7"), th.asd_compression_kappa_b()
    z511, c67 = th.equilibrium("5.11"), th.asd_compression_kappa_h()
    jb = jn.build_hi_part(
        "kappa_B", jn.Scattered(z57.phi, z57.value, z57.error, label="thesis Table 5.7",
                                category="thesis-table"),
        jn.Scattered(c66.phi, c66.value, c66.error, c66.pe, label="thesis Table 6.6",
                     category="thesis-table"),
        plateau=False, m0=_hi_b_m0, minf=None, m_alt=jn._phi2g0, dilute0=1.0,
        dilute_inf=None)
    jh = jn.build_hi_part(
        "kappa_H", jn.Scattered(z511.phi, z511.value, z511.error, label="thesis Table 5.11",
                                category="thesis-table"),
        jn.Scattered(c67.phi, c67.value, c67.error, c67.pe, label="thesis Table 6.7",
                     category="thesis-table"),
        plateau=True, m0=_hi_h_m0, minf=_hi_h_minf, m_alt=jn._phi2g0, dilute0=1.0,
        dilute_inf=1.0)
    data_phi = np.concatenate([z57.phi, z511.phi, c66.phi])
    phi = jn.phi_grid(data_phi)
    pe = jn.pe_grid()
    prov = provenance(
        "closures.build.thesis_hi_bulk_viscosity", {},
        generator="scripts/make_default_closures.py",
        backed_by="thesis tables: ASDB-nf N = 1000 (Tables 5.7, 5.11) and ASD N = 100 "
                  "compression (Tables 6.6, 6.7), with their errors (6.6 from 6.5, 6.7 from "
                  "6.8); replace by the project's ASD tables through the same format",
        inputs=[_thesis_record(n) for n in ("5.7", "5.11", "6.4", "6.5", "6.6", "6.7",
                                            "6.8")],
        kappa_B=jb.record, kappa_H=jh.record,
        phi_regions=phi_regions(phi, 0.1, 0.5),
        dilute_limits={"kappa_B/phi^2": sc.KAPPA_B_DILUTE_LINEAR_HI,
                       "kappa_H0/phi^2": sc.KAPPA_E_DILUTE_LINEAR_HI,
                       "kappa_Hinf/phi^2": sc.KAPPA_E_DILUTE_HIGH_PE_HI,
                       "source": "micro.dilute recomputed constants (closures.scaled)"},
        model="thesis ASD tables joined (closures.join.build_hi_part)")
    table = kappa_sum_table(phi, pe, jb, jh, source="thesis tables",
                            kappa_h_note="hydrodynamic, interparticle", provenance=prov)
    return table, {"kappa_B": jb, "kappa_H": jh}


def kappa_sum_table(phi: np.ndarray, pe: np.ndarray, jb: jn.Join, jh: jn.Join, *,
                    source: str, kappa_h_note: str, provenance: dict) -> ClosureTable:
    """κ/η = κᴮ + κᴴ on the (φ, Pe) grid from the two joins (with HI), the errors of the two
    parts independent (added in quadrature), and the join map of each quantity
    (:func:`_join_map`). ``kappa_h_note`` says what κᴴ is in the normalisation string."""
    vb, eb = jb.grid(phi, pe)
    vh, eh = jh.grid(phi, pe)
    table = ClosureTable(
        axes={"phi": phi, "pe": pe},
        values={"kappa": vb + vh, "kappa_B": vb, "kappa_H": vh},
        errors={"kappa": np.hypot(eb, eh), "kappa_B": eb, "kappa_H": eh},
        source=source,
        normalization=NORMALIZATION_KAPPA + f"; kappa = kappa_B (Brownian) + kappa_H "
                      f"({kappa_h_note}), hydrodynamic interactions included",
        provenance=provenance)
    return _join_map(table, {"kappa": [jb, jh], "kappa_B": [jb], "kappa_H": [jh]})


def _analytic_table(role: str, model_name: str, params: dict, quantity: str, start: float,
                    normalization: str) -> ClosureTable:
    model = get_model(model_name)
    p = model.check_params(params)
    phi = jn.phi_grid([], start=start, n_top=60)
    table = ClosureTable(axes={"phi": phi}, values={quantity: model(phi, **p)},
                        source="analytic", normalization=normalization,
                        provenance=provenance("closures.build", {"model": model_name,
                                                                 "params": p},
                                              generator="scripts/make_default_closures.py",
                                              model=model_name, params=p,
                                              reference=model.reference, role=role))
    (phi_c,) = cell_centres(table)
    codes, legend = model.backing(phi_c, p)
    return attach_backing(table, list(legend), {quantity: codes})


def default_osmotic_pressure() -> ClosureTable:
    """Carnahan–Starling Π/nkT (C¹ continuation above 0.55) on the default φ grid."""
    return _analytic_table("osmotic_pressure", "carnahan-starling", {}, "pi", 0.0,
                           "Pi/(n k T)")


def default_hindrance() -> ClosureTable:
    """Richardson–Zaki K = (1 − φ)^5.1 on the default φ grid."""
    return _analytic_table("hindrance", "richardson-zaki", {"exponent": 5.1}, "K", 0.0,
                           "K = U_sed/U_Stokes; drag R = 1/K")


def build_all(kappa_b_source: str = DEFAULT_KAPPA_B_SOURCE,
              eta_b_source: str = DEFAULT_ETA_B_SOURCE,
              compression_sources=DEFAULT_COMPRESSION_SOURCES,
              ensemble: str | Path | None = None) -> dict[str, Any]:
    """Every table this module builds, keyed by file name; the joins (key ``_joins``), the
    cake pieces (``_cake``: polydispersity → :class:`closures.cake.CakeSet` or None) and the
    bundle specs (``_specs``: ``default``, ``monodisperse``, with a summary of what built them).

    ``ensemble`` (default the shipped ``closures/data/bd_jamming_ensemble.json``; the script
    rewrites it from the campaign's job outputs first): the BD compression ensemble of the cake
    tables (:mod:`closures.build_cake`): ``default_*`` for S = 0.1, ``monodisperse_*`` for
    S = 0. Without the file (``ensemble=False``-like: a missing path) the fluid tables are the
    defaults, as before the campaign."""
    from closures import build_cake as bc

    kappa, join = default_bulk_viscosity(kappa_b_source, compression_sources)
    shear, _ = default_shear_viscosity(eta_b_source)
    hi, hi_joins = thesis_hi_bulk_viscosity()
    pi = default_osmotic_pressure()
    eta_b = load_points(eta_b_source, "eta_B")
    out: dict[str, Any] = {"default_hindrance.h5": default_hindrance(),
                           "thesis_hi_bulk_viscosity.h5": hi,
                           "_joins": {"default_bulk_viscosity": join,
                                      **{f"hi_{k}": v for k, v in hi_joins.items()}},
                           "_cake": {}, "_specs": {}}
    path = Path(ensemble) if ensemble is not None else bc.ENSEMBLE_FILE
    groups, rec = bc.read_ensemble(path) if path.is_file() else ([], {"groups": []})
    rec = {"file": path.name if path.parent == DATA_DIR else str(path),
           **({"digest": _file_digest(path)} if path.is_file() else {"missing": True}),
           **{k: v for k, v in rec.items() if k != "groups"}}
    for prefix, s in (("default", bc.DEFAULT_POLYDISPERSITY), ("monodisperse", 0.0)):
        tables, spec, cake = bc.build_cake_tables(groups, rec, kappa, eta_b, shear, pi, join,
                                                  polydispersity=s, prefix=prefix)
        out.update(tables)
        out["_cake"][s] = cake
        out["_specs"][prefix] = spec
    return out


# ---------------------------------------------------------------------------------------------
# The join, shown
# ---------------------------------------------------------------------------------------------

def plot_join(join: jn.Join, path: str | Path, title: str, *, dilute_shape: bool = False
              ) -> Path:
    """One panel per measured φ: the joined κ(Pe) with its error band, the data (filled: used
    in the fit; open: not used), the Pe → 0 value at the left edge and, without HI, the
    dilute-shape alternative."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bulkvisc_common.atomic import atomic_output

    phis = [f.phi for f in join.fits]
    ncol = 3
    nrow = int(np.ceil(len(phis) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.0 * nrow), squeeze=False)
    pe_min = 1e-5
    x = np.geomspace(pe_min, 1e3, 300)
    markers = "os^vD"
    for ax, phi in zip(axes.ravel(), phis):
        v, e = join.grid(np.array([phi]), -x)
        v, e = v[0], e[0]
        ax.fill_between(x, v - e, v + e, color="C0", alpha=0.2, lw=0)
        ax.plot(x, v, color="C0", lw=1.5, label="joined table")
        if dilute_shape:
            k0, _ = join.k0(np.array([phi]))
            ki, _ = join.kinf(np.array([phi]))
            s = jn.dilute_shape_nohi(-x / sc.diffusivity_scale_nohi(phi))
            ax.plot(x, ki + (k0 - ki) * s, color="C3", lw=1, ls="--",
                    label="dilute √|Pe| shape")
        for k, d in enumerate(join.data):
            sel = np.isclose(d.phi, phi, atol=1e-9)
            if not np.any(sel):
                continue
            if d.pe is None:
                ax.errorbar([pe_min], d.value[sel], d.error[sel], fmt="D", color="k", ms=5,
                            capsize=2, label=f"Pe → 0: {d.label.split(':')[0]}")
                continue
            used = next((u for u in join.used if u.label == d.label), None)
            mk = markers[k % len(markers)]
            for pe_, val_, err_ in zip(d.pe[sel], d.value[sel], d.error[sel]):
                is_used = used is not None and np.any(
                    np.isclose(used.phi, phi, atol=1e-9) & np.isclose(used.pe, pe_))
                ax.errorbar([-pe_], [val_], [err_], fmt=mk, color=f"C{k + 1}", ms=4,
                            capsize=2, mfc=f"C{k + 1}" if is_used else "none")
            ax.plot([], [], mk, color=f"C{k + 1}", label=d.label.split(":")[0])
        ax.set_xscale("log")
        ax.set_title(f"φ = {phi:g}", fontsize=9)
        ax.set_xlabel("−Pe (compression)", fontsize=8)
        ax.set_ylabel(f"{join.quantity.replace('kappa', 'κ')}/η", fontsize=8)
        lo = np.nanmin(v - e)
        hi = np.nanmax(v + e)
        ax.set_ylim(max(0.0, lo - 0.3 * (hi - lo)), hi + 0.3 * (hi - lo))
        ax.tick_params(labelsize=7)
    for ax in axes.ravel()[len(phis):]:
        ax.axis("off")
    axes.ravel()[0].legend(fontsize=6, loc="best")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_output(path, keep_suffix=True) as tmp:
        fig.savefig(tmp, dpi=100)
    plt.close(fig)
    return path
