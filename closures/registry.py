"""Named analytic closure models, as used by the ``Closures`` bundle and the CLI.

Each :class:`Model` has a name, the bundle roles it can fill, whether it depends on Pe, its
keyword parameters with defaults, and a function returning its value (and, for the CLI, named
components). Values are dimensionless as in :mod:`closures.models`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from closures import models as m
from closures import scaled as sc

ROLES = ("osmotic_pressure", "bulk_viscosity", "shear_viscosity", "hindrance")


@dataclass(frozen=True)
class Model:
    """An analytic closure: ``value(phi, pe=None, **params)``."""

    name: str
    roles: tuple[str, ...]
    takes_pe: bool
    description: str
    reference: str
    function: Callable[..., Any]
    params: dict[str, Any] = field(default_factory=dict)
    components: Callable[..., dict[str, Any]] | None = None
    pe_optional: bool = False

    def check_params(self, params: dict[str, Any]) -> dict[str, Any]:
        unknown = sorted(set(params) - set(self.params))
        if unknown:
            raise ValueError(f"model {self.name!r} has no parameter(s) {unknown}; allowed: "
                             f"{sorted(self.params) or 'none'}")
        return {**self.params, **params}

    def __call__(self, phi, pe=None, **params) -> np.ndarray:
        p = self.check_params(params)
        if self.pe_optional:
            return self.function(phi, pe, **p)
        if self.takes_pe:
            if pe is None:
                raise ValueError(f"model {self.name!r} needs pe (the Péclet number)")
            return self.function(phi, pe, **p)
        if pe is not None:
            raise ValueError(f"model {self.name!r} does not depend on pe; omit it")
        return self.function(phi, **p)


def _cs_components(phi, phi_switch=m.PHI_CS_SWITCH, phi_rcp=m.PHI_RCP):
    return {"g0": m.contact_value(phi, phi_switch, phi_rcp),
            "pi0": m.osmotic_pressure(phi, phi_switch, phi_rcp),
            "dpi0_dphi": m.osmotic_pressure_derivative(phi, phi_switch, phi_rcp)}


def _hi_components(phi, pe, pe_dependence="table", phi_rcp=m.PHI_RCP,
                   constants="recomputed"):
    return {"kappa_B": sc.kappa_b_scaled_hi(phi, pe, pe_dependence, phi_rcp,
                                            constants=constants),
            "kappa_H": sc.kappa_h_scaled_hi(phi, pe, pe_dependence, phi_rcp,
                                            constants=constants)}


def _nohi_components(phi, pe, phi_rcp=m.PHI_RCP, expansion="linear-response"):
    d_hat = sc.diffusivity_scale_nohi(phi, phi_rcp)
    return {"d_hat": d_hat, "pe_hat": np.asarray(pe, dtype=float) / d_hat,
            "f_contact_dilute": sc.contact_perturbation_nohi(np.asarray(pe) / d_hat,
                                                             expansion)}


def _constant(phi, pe=None, value=0.0):
    p = np.asarray(phi, dtype=np.float64)
    if not np.isfinite(value):
        raise ValueError(f"value={value} must be finite")
    return np.full(np.broadcast_shapes(p.shape, np.shape(pe) if pe is not None else ()),
                   float(value))


def _shear_particle_kd(phi, phi_max=m.PHI_RCP, intrinsic_viscosity=2.5):
    return m.krieger_dougherty(phi, phi_max, intrinsic_viscosity) - 1.0


def _shear_particle_hf(phi, phi_rcp=m.PHI_RCP):
    return m.high_frequency_shear_viscosity(phi, phi_rcp) - 1.0


def _shear_particle_hf_brownian(phi, phi_rcp=m.PHI_RCP):
    return (m.high_frequency_shear_viscosity(phi, phi_rcp) - 1.0
            + m.brownian_shear_viscosity_nohi(phi, phi_rcp))


_MODELS = [
    Model("carnahan-starling", ("osmotic_pressure",), False,
          "hard-sphere osmotic pressure Pi0/nkT = 1 + 4 phi g0 (C1 continuation to rcp)",
          "thesis eqs. 5.11-5.12; Carnahan & Starling 1969", m.osmotic_pressure,
          {"phi_switch": m.PHI_CS_SWITCH, "phi_rcp": m.PHI_RCP}, _cs_components),
    Model("contact-value", (), False, "pair distribution at contact g0(2; phi)",
          "thesis eq. 5.12", m.contact_value,
          {"phi_switch": m.PHI_CS_SWITCH, "phi_rcp": m.PHI_RCP}),
    Model("long-time-diffusivity-nohi", (), False, "D_inf^s/D = 1/(1 + 2 phi g0), no HI",
          "Brady 1994; thesis eq. 6.10", m.long_time_self_diffusivity_nohi,
          {"phi_rcp": m.PHI_RCP}),
    Model("short-time-diffusivity", (), False, "D_0^s/D with HI",
          "Banchio & Naegele 2008 fit", m.short_time_self_diffusivity, {"phi_rcp": m.PHI_RCP}),
    Model("richardson-zaki", ("hindrance",), False, "K = (1 - phi)^n",
          "Richardson & Zaki 1954", m.hindrance_richardson_zaki, {"exponent": 5.1}),
    Model("happel", ("hindrance",), False, "Happel cell-model hindrance function",
          "Happel 1958", m.hindrance_happel, {}),
    Model("high-frequency-shear", (), False, "eta'_inf/eta (relative, includes the solvent)",
          "Lionberger & Russel 1994", m.high_frequency_shear_viscosity, {"phi_rcp": m.PHI_RCP}),
    Model("krieger-dougherty", ("shear_viscosity",), False,
          "particle shear viscosity eta_p/eta = (1 - phi/phi_m)^(-[eta] phi_m) - 1",
          "Krieger & Dougherty 1959", _shear_particle_kd,
          {"phi_max": m.PHI_RCP, "intrinsic_viscosity": 2.5}),
    Model("high-frequency-particle", ("shear_viscosity",), False,
          "particle shear viscosity eta'_inf/eta - 1", "Lionberger & Russel 1994",
          _shear_particle_hf, {"phi_rcp": m.PHI_RCP}),
    Model("scaled-shear-nohi", ("shear_viscosity",), False,
          "eta'_inf/eta - 1 + (12/5) phi^2 g0/D_inf^s (Brownian part scaled as Brady 1993)",
          "Lionberger & Russel 1994; Brady 1993; thesis Fig. 5.12",
          _shear_particle_hf_brownian, {"phi_rcp": m.PHI_RCP}),
    Model("brownian-shear-nohi", (), False, "eta^B/eta = (12/5) phi^2 g0 / D_inf^s",
          "Brady 1993", m.brownian_shear_viscosity_nohi, {"phi_rcp": m.PHI_RCP}),
    Model("single-particle-bulk", (), False, "(kappa/eta + 4/3 phi)/(1 - phi)",
          "thesis eq. 2.13", m.single_particle_bulk_viscosity, {"fluid_bulk_viscosity": 0.0}),
    Model("taylor-bubbles", (), False, "[kappa_p/eta phi + 4/3 (1 - phi)]/phi",
          "thesis eqs. 2.17-2.19; Taylor 1954", m.bubble_bulk_viscosity,
          {"bubble_bulk_viscosity_": 0.0}),
    Model("dilute-nohi", (), True, "dilute kappa_P/(eta phi_b^2) = -3 f(2; Pe), no HI",
          "thesis eq. 2.29", lambda phi, pe, expansion="linear-response":
          np.broadcast_to(sc.dilute_kappa_p_nohi(pe, expansion),
                          np.broadcast_shapes(np.shape(phi), np.shape(pe))).copy(),
          {"expansion": "linear-response"}),
    Model("scaled-nohi", ("bulk_viscosity",), True,
          "kappa_P/eta = phi^2 g0/D_hat kappa_hat(Pe/D_hat), hard spheres without HI",
          "thesis eqs. 2.29, 6.10-6.11", sc.kappa_p_scaled_nohi,
          {"phi_rcp": m.PHI_RCP, "expansion": "linear-response"}, _nohi_components),
    Model("scaled-hi", ("bulk_viscosity",), True,
          "kappa_B + kappa_H per eta with hydrodynamic interactions",
          "thesis eqs. 5.32, 5.44, 6.16-6.17", sc.kappa_total_scaled_hi,
          {"pe_dependence": "table", "phi_rcp": m.PHI_RCP, "constants": "recomputed"},
          _hi_components),
    Model("constant", ("bulk_viscosity", "shear_viscosity"), True,
          "a constant value (for verification runs)", "-", _constant, {"value": 0.0},
          pe_optional=True),
]

MODELS: dict[str, Model] = {model.name: model for model in _MODELS}


def get_model(name: str) -> Model:
    """Look up a model by name; ``ValueError`` listing the names when unknown."""
    try:
        return MODELS[name]
    except KeyError:
        raise ValueError(f"unknown closure model {name!r}; known: {sorted(MODELS)}") from None
