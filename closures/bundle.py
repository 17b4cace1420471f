"""The ``Closures`` bundle: Π(φ), κ(φ, Pe), η_p(φ) and K(φ) for the continuum model.

A bundle is built from a small spec (a dict, e.g. the ``closures:`` block of a macro case)
with one entry per role; each entry names an analytic model (:mod:`closures.registry`) with
its parameters, or a tabulated closure (:class:`closures.table.ClosureTable` file) with an
optional analytic fallback outside the table::

    {"osmotic_pressure": {"model": "carnahan-starling"},
     "bulk_viscosity":   {"table": "kappa.h5", "quantity": "kappa_P",
                          "fallback": {"model": "scaled-nohi"}},
     "shear_viscosity":  {"model": "krieger-dougherty", "phi_max": 0.63},
     "hindrance":        {"model": "richardson-zaki", "exponent": 5.1},
     "phi_max": 0.64}

Roles left out take the shipped defaults (:data:`DEFAULT_SPEC`), whose tables live in the
package (``closures/data``) and were generated from the analytic models by
``scripts/make_default_closures.py``. All values are dimensionless (see
:mod:`closures.models`).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from closures import models as m
from closures.registry import ROLES, get_model
from closures.table import ClosureTable

log = logging.getLogger(__name__)

DATA_DIR = Path(__file__).parent / "data"

#: Shipped defaults: tables generated from the analytic models, which also serve as the
#: explicit fallback outside the tabulated range.
DEFAULT_SPEC: dict[str, Any] = {
    "osmotic_pressure": {"table": "default_osmotic_pressure.h5", "quantity": "pi",
                         "fallback": {"model": "carnahan-starling"}},
    "bulk_viscosity": {"table": "default_bulk_viscosity.h5", "quantity": "kappa",
                       "fallback": {"model": "scaled-nohi"}},
    "shear_viscosity": {"table": "default_shear_viscosity.h5", "quantity": "eta_p",
                        "fallback": {"model": "scaled-shear-nohi"}},
    "hindrance": {"table": "default_hindrance.h5", "quantity": "K",
                  "fallback": {"model": "richardson-zaki", "exponent": 5.1}},
    "phi_max": m.PHI_RCP,
}

#: The analytic models the default tables are generated from (scripts/make_default_closures).
DEFAULT_ANALYTIC_SPEC: dict[str, Any] = {
    role: DEFAULT_SPEC[role]["fallback"] for role in ROLES
} | {"phi_max": m.PHI_RCP}


@dataclass
class _Entry:
    """One role of a bundle: an analytic model, or a table with an optional fallback."""

    role: str
    spec: dict[str, Any]
    model: Any = None
    params: dict[str, Any] | None = None
    table: ClosureTable | None = None
    table_path: Path | None = None
    quantity: str | None = None
    fallback: _Entry | None = None

    @property
    def takes_pe(self) -> bool:
        if self.table is not None:
            return "pe" in self.table.axes
        return bool(self.model.takes_pe)

    def __call__(self, phi: NDArray, pe: NDArray | None = None) -> NDArray:
        if self.table is not None:
            coords = {"phi": phi} if pe is None or "pe" not in self.table.axes else {
                "phi": phi, "pe": pe}
            fb = None
            if self.fallback is not None:
                def fb(**c):
                    return self.fallback(c["phi"], c.get("pe"))
            return self.table.evaluate(self.quantity, fallback=fb, **coords)
        if self.model.takes_pe and not self.model.pe_optional:
            return self.model(phi, pe, **self.params)
        return self.model(phi, None if not self.model.pe_optional else pe, **self.params)

    def describe(self) -> dict[str, Any]:
        if self.table is not None:
            return {"table": str(self.table_path), "quantity": self.quantity,
                    "source": self.table.source, "coverage": self.table.coverage(),
                    "fallback": None if self.fallback is None else self.fallback.describe()}
        return {"model": self.model.name, "params": self.params,
                "reference": self.model.reference}


def _build_entry(role: str, spec: Any, base_dir: Path) -> _Entry:
    where = f"closures.{role}"
    if not isinstance(spec, dict):
        raise ValueError(f"{where} must be a mapping with 'model' or 'table'; got {spec!r}")
    if ("model" in spec) == ("table" in spec):
        raise ValueError(f"{where} needs exactly one of 'model' or 'table'; got keys "
                         f"{sorted(spec)}")
    if "model" in spec:
        model = get_model(str(spec["model"]))
        if role not in model.roles:
            raise ValueError(f"{where}: model {model.name!r} cannot serve as {role}; it serves "
                             f"{list(model.roles) or 'no bundle role'}")
        params = {k: v for k, v in spec.items() if k != "model"}
        try:
            params = model.check_params(params)
        except ValueError as exc:
            raise ValueError(f"{where}: {exc}") from None
        return _Entry(role, dict(spec), model=model, params=params)
    allowed = {"table", "quantity", "fallback"}
    unknown = sorted(set(spec) - allowed)
    if unknown:
        raise ValueError(f"{where}: unknown key(s) {unknown}; allowed {sorted(allowed)}")
    path = Path(spec["table"])
    if not path.is_absolute():
        candidates = [base_dir / path, DATA_DIR / path]
        path = next((c for c in candidates if c.exists()), candidates[0])
    table = ClosureTable.read(path)
    quantity = spec.get("quantity")
    if quantity is None:
        if len(table.quantities) != 1:
            raise ValueError(f"{where}: table {path} has quantities {table.quantities}; "
                             "name one with 'quantity'")
        quantity = table.quantities[0]
    if quantity not in table.quantities:
        raise ValueError(f"{where}.quantity={quantity!r} is not in table {path} "
                         f"({table.quantities})")
    if table.axis_names[0] != "phi":
        raise ValueError(f"{where}: table {path} has axes {table.axis_names}; a bundle table "
                         "needs 'phi' first (map dilute b̂ tables onto φ when assembling)")
    expected_pe = role == "bulk_viscosity"
    if ("pe" in table.axes) != expected_pe:
        raise ValueError(f"{where}: table {path} axes {table.axis_names} do not fit role "
                         f"{role} ({'phi, pe' if expected_pe else 'phi'} expected)")
    fallback = None
    if spec.get("fallback") is not None:
        fallback = _build_entry(role, spec["fallback"], base_dir)
    return _Entry(role, dict(spec), table=table, table_path=path, quantity=quantity,
                  fallback=fallback)


class Closures:
    """Closure bundle used by :mod:`macro`: Π/nkT, κ/η, η_p/η, K(φ).

    Build with :meth:`from_spec` or :func:`default_closures`. Every method takes array-like
    φ (and Pe) and returns float64 arrays; φ must lie in [0, ``phi_max``).
    """

    def __init__(self, entries: dict[str, _Entry], phi_max: float, spec: dict[str, Any]):
        self._entries = entries
        self.phi_max = float(phi_max)
        self.spec = spec

    @classmethod
    def from_spec(cls, spec: dict[str, Any] | None = None,
                  base_dir: str | Path | None = None) -> Closures:
        """Build a bundle; roles missing from ``spec`` take :data:`DEFAULT_SPEC`.

        ``base_dir`` resolves relative table paths (e.g. the folder of the case file); paths
        not found there are looked up among the shipped tables.
        """
        spec = {} if spec is None else dict(spec)
        unknown = sorted(set(spec) - set(ROLES) - {"phi_max"})
        if unknown:
            raise ValueError(f"closures: unknown key(s) {unknown}; allowed "
                             f"{sorted(ROLES) + ['phi_max']}")
        base = Path(base_dir) if base_dir is not None else Path.cwd()
        full = {**DEFAULT_SPEC, **spec}
        phi_max = float(full["phi_max"])
        if not 0.0 < phi_max <= m.PHI_RCP:
            raise ValueError(f"closures.phi_max={phi_max} is outside the allowed range "
                             f"(0, {m.PHI_RCP}]")
        entries = {role: _build_entry(role, full[role], base) for role in ROLES}
        return cls(entries, phi_max, full)

    def _phi(self, phi: ArrayLike) -> NDArray:
        return m._as_phi(phi, self.phi_max)

    def osmotic_pressure(self, phi: ArrayLike) -> NDArray:
        """Osmotic pressure Π/nkT(φ) (compressibility factor)."""
        return self._entries["osmotic_pressure"](self._phi(phi))

    def osmotic_pressure_derivative(self, phi: ArrayLike, step: float = 1e-6) -> NDArray:
        """d(Π/nkT)/dφ: analytic for Carnahan–Starling, else a central difference of width
        2·``step`` (one-sided within ``step`` of the ends of [0, phi_max))."""
        p = self._phi(phi)
        entry = self._entries["osmotic_pressure"]
        if entry.model is not None and entry.model.name == "carnahan-starling":
            return m.osmotic_pressure_derivative(p, entry.params["phi_switch"],
                                                 entry.params["phi_rcp"])
        lo = np.maximum(p - step, 0.0)
        hi = np.minimum(p + step, self.phi_max * (1 - 1e-12))
        return (entry(hi) - entry(lo)) / (hi - lo)

    def bulk_viscosity(self, phi: ArrayLike, pe: ArrayLike) -> NDArray:
        """Interparticle bulk viscosity κ/η(φ, Pe); Pe = (1/3)⟨e⟩b²/(2D), < 0 compression.

        Excludes the single-particle term (:meth:`bulk_viscosity_single_particle`).
        """
        p = self._phi(phi)
        pe_arr = np.asarray(pe, dtype=np.float64)
        p, pe_arr = np.broadcast_arrays(p, pe_arr)
        return self._entries["bulk_viscosity"](p, pe_arr)

    @staticmethod
    def bulk_viscosity_single_particle(phi: ArrayLike) -> NDArray:
        """Single-particle bulk viscosity (4/3)φ/(1 − φ) per η (thesis eq. 2.13, κ_fluid = 0)."""
        return m.single_particle_bulk_viscosity(phi)

    def shear_viscosity(self, phi: ArrayLike) -> NDArray:
        """Particle contribution to the shear viscosity, η_p/η = η_s/η − 1."""
        return self._entries["shear_viscosity"](self._phi(phi))

    def hindrance(self, phi: ArrayLike) -> NDArray:
        """Hindered-settling function K(φ) = U_sed/U_Stokes; the drag factor is R = 1/K."""
        return self._entries["hindrance"](self._phi(phi))

    def coverage(self) -> dict[str, Any]:
        """Tabulated ranges per role (``None`` for analytic entries)."""
        return {role: (e.table.coverage() if e.table is not None else None)
                for role, e in self._entries.items()}

    def describe(self) -> dict[str, Any]:
        """JSON-serialisable description of every role (for run summaries)."""
        return {"phi_max": self.phi_max,
                **{role: e.describe() for role, e in self._entries.items()}}


def default_closures() -> Closures:
    """The shipped default bundle (:data:`DEFAULT_SPEC`)."""
    return Closures.from_spec({})


def shipped_tables() -> list[Path]:
    """Closure tables shipped inside the package."""
    return sorted(DATA_DIR.glob("*.h5"))
