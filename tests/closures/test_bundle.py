"""Closures bundle: spec handling, shipped defaults vs their analytic models, refusals."""

import logging

import numpy as np
import pytest

from closures import Closures, ClosureTable, default_closures, get_model, shipped_tables
from closures.bundle import DEFAULT_ANALYTIC_SPEC


def _analytic(role, *args):
    spec = dict(DEFAULT_ANALYTIC_SPEC[role])
    return get_model(spec.pop("model"))(*args, **spec)


def test_shipped_tables_exist_and_are_readable():
    names = {p.name for p in shipped_tables()}
    assert {"default_osmotic_pressure.h5", "default_bulk_viscosity.h5",
            "default_shear_viscosity.h5", "default_hindrance.h5"} <= names


def test_default_tables_reproduce_their_analytic_models():
    # Interpolation error of the shipped tables over 20000 random points of the whole range:
    # < 1e-3 relative (measured 3.6e-4 for κ, ≤ 1.7e-4 for the others when generated).
    c = default_closures()
    rng = np.random.default_rng(0)
    phi = rng.uniform(1e-4, 0.638, 20000)
    pe = -np.sign(rng.uniform(-0.2, 1, 20000)) * 10 ** rng.uniform(-5, 4, 20000)
    checks = [(c.osmotic_pressure(phi), _analytic("osmotic_pressure", phi)),
              (c.shear_viscosity(phi), _analytic("shear_viscosity", phi)),
              (c.hindrance(phi), _analytic("hindrance", phi)),
              (c.bulk_viscosity(phi, pe), _analytic("bulk_viscosity", phi, pe))]
    for got, exact in checks:
        assert np.max(np.abs(got / exact - 1)) < 1e-3


def test_default_bundle_falls_back_outside_tables(caplog):
    caplog.set_level(logging.WARNING, logger="closures")
    c = default_closures()
    # φ = 0.639 lies above the tables (0.638) but below phi_max: explicit analytic fallback
    k = c.bulk_viscosity(0.639, -1.0)
    assert k == pytest.approx(_analytic("bulk_viscosity", 0.639, -1.0), rel=1e-12)
    assert "fallback" in caplog.text
    with pytest.raises(ValueError, match="phi=0.64"):
        c.osmotic_pressure(0.64)


def test_spec_with_models_and_a_user_table(tmp_path):
    phi = np.linspace(0.05, 0.5, 10)
    pe = np.array([-100.0, -1.0, 0.0])
    P, E = np.meshgrid(phi, pe, indexing="ij")
    ClosureTable(axes={"phi": phi, "pe": pe}, values={"kappa": 1.0 + P + 0 * E},
                 source="bd", normalization="kappa/eta").write(tmp_path / "k.h5")
    c = Closures.from_spec({"bulk_viscosity": {"table": "k.h5"},
                            "hindrance": {"model": "richardson-zaki", "exponent": 4.65},
                            "shear_viscosity": {"model": "constant", "value": 2.0}},
                           base_dir=tmp_path)
    assert c.bulk_viscosity(0.2, -10.0) == pytest.approx(1.2, rel=1e-12)
    assert c.hindrance(0.3) == pytest.approx(0.7**4.65)
    assert c.shear_viscosity([0.1, 0.2]).tolist() == [2.0, 2.0]
    with pytest.raises(ValueError, match="outside the table"):  # no fallback asked for
        c.bulk_viscosity(0.6, -1.0)
    assert c.describe()["bulk_viscosity"]["source"] == "bd"


def test_osmotic_derivative_for_tables_matches_analytic():
    c = default_closures()
    phi = np.array([0.05, 0.3, 0.5, 0.6])
    from closures.models import osmotic_pressure_derivative

    np.testing.assert_allclose(c.osmotic_pressure_derivative(phi),
                               osmotic_pressure_derivative(phi), rtol=2e-3)


@pytest.mark.parametrize("spec, message", [
    ({"bulk_viscosity": {"model": "carnahan-starling"}}, "cannot serve as bulk_viscosity"),
    ({"hindrance": {"model": "richardson-zaki", "exponant": 5}}, "no parameter"),
    ({"viscosity": {"model": "constant"}}, "unknown key"),
    ({"hindrance": {"model": "nope"}}, "unknown closure model"),
    ({"hindrance": {"table": "missing.h5"}}, "does not exist"),
    ({"phi_max": 0.7}, "phi_max=0.7"),
    ({"hindrance": {"model": "happel", "table": "x.h5"}}, "exactly one"),
])
def test_bad_specs_are_refused(spec, message):
    with pytest.raises(ValueError, match=message):
        Closures.from_spec(spec)
