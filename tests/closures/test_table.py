"""ClosureTable: HDF5 round trip, exact nodes, interpolation error, refusals, monotonicity."""

import json
import logging

import h5py
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from closures import ClosureTable
from closures import scaled as sc
from closures.table import FORMAT_VERSION


def _kappa_table(n_phi=41, per_decade=10, phi_max=0.5):
    phi = np.geomspace(0.01, phi_max, n_phi)
    pos = np.geomspace(1e-5, 1e4, 9 * per_decade + 1)
    pe = np.concatenate([-pos[::-1], [0.0], pos])
    P, E = np.meshgrid(phi, pe, indexing="ij")
    values = sc.kappa_p_scaled_nohi(P, E)
    return ClosureTable(axes={"phi": phi, "pe": pe}, values={"kappa_P": values},
                        errors={"kappa_P": 0.01 * values}, source="analytic",
                        normalization="kappa_P/eta", provenance={"test": True})


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    path = tmp_path_factory.mktemp("tables") / "kappa.h5"
    table = _kappa_table()
    table.write(path)
    return table, path


def test_round_trip_reproduces_nodes_exactly(written):
    table, path = written
    back = ClosureTable.read(path)
    assert back.quantities == ("kappa_P",) and back.axis_names == ("phi", "pe")
    assert back.provenance == {"test": True} and back.source == "analytic"
    P, E = np.meshgrid(back.axes["phi"], back.axes["pe"], indexing="ij")
    got = back.evaluate("kappa_P", phi=P, pe=E)
    np.testing.assert_allclose(got, table.values["kappa_P"], rtol=1e-13)
    err = back.evaluate("kappa_P", kind="errors", phi=P[3, 4], pe=E[3, 4])
    assert err == pytest.approx(table.errors["kappa_P"][3, 4], rel=1e-12)


def test_dimension_scales_and_attributes_on_disk(written):
    _, path = written
    with h5py.File(path) as f:
        assert f.attrs["format_version"] == FORMAT_VERSION
        assert json.loads(f.attrs["quantities"]) == ["kappa_P"]
        ds = f["values/kappa_P"]
        assert ds.dims[0][0].name == "/axes/phi" and ds.dims[1][0].name == "/axes/pe"


def test_interpolation_error_is_small_and_third_order():
    # Between nodes the error of cubic Hermite interpolation in (log φ, asinh(Pe/Pe_s)) of
    # log κ must fall like h³ (h⁴ on smooth parts, h² where the limiter acts): halving the
    # node spacing must reduce the max error by at least 4, and the default resolution of
    # this test (41 φ nodes, 10 Pe nodes/decade) must be within 2e-4 relative. The range
    # stops below φ = 0.3, where the thesis's D̂(φ) (eq. 6.10) has a kink: tables put a node
    # there (the shipped ones do).
    rng = np.random.default_rng(1)
    phi_q = rng.uniform(0.01, 0.29, 400)
    pe_q = -10 ** rng.uniform(-5, 4, 400)
    exact = sc.kappa_p_scaled_nohi(phi_q, pe_q)
    errors = []
    for n_phi, per_decade in [(21, 5), (41, 10)]:
        t = _kappa_table(n_phi, per_decade, phi_max=0.29)
        errors.append(np.max(np.abs(t.evaluate("kappa_P", phi=phi_q, pe=pe_q) / exact - 1)))
    print(f"max relative interpolation error: {errors[0]:.2e} -> {errors[1]:.2e} "
          f"(ratio {errors[0] / errors[1]:.1f})")
    assert errors[1] < 2e-4
    assert errors[0] / errors[1] > 4.0


def test_out_of_range_raises_naming_the_bound(written):
    table, _ = written
    with pytest.raises(ValueError, match=r"phi=0\.6 is outside the table's upper bound 0\.5"):
        table.evaluate("kappa_P", phi=0.6, pe=-1.0)
    with pytest.raises(ValueError, match="pe=-20000 is outside the table's lower bound"):
        table.evaluate("kappa_P", phi=0.2, pe=-2e4)
    with pytest.raises(ValueError, match="coordinates must be exactly"):
        table.evaluate("kappa_P", phi=0.2)


def test_explicit_fallback_is_used_only_outside_and_logged(written, caplog):
    caplog.set_level(logging.INFO, logger="closures")
    table, _ = written
    phi = np.array([0.2, 0.6])
    got = table.evaluate("kappa_P", phi=phi, pe=-1.0,
                         fallback=lambda phi, pe: sc.kappa_p_scaled_nohi(phi, pe))
    np.testing.assert_allclose(got, sc.kappa_p_scaled_nohi(phi, -1.0), rtol=1e-4)
    assert "use the fallback" in caplog.text


def test_invalid_nodes_are_refused(tmp_path):
    t = _kappa_table(11, 2)
    valid = np.ones_like(t.valid)
    valid[5, 10] = False
    masked = ClosureTable(axes=t.axes, values=t.values, valid=valid, source="bd")
    phi0, pe0 = masked.axes["phi"][5], masked.axes["pe"][10]
    with pytest.raises(ValueError, match="invalid"):
        masked.evaluate("kappa_P", phi=phi0 + 1e-6, pe=pe0)
    # the next cell along φ has all four corners valid but its PCHIP slopes use the masked
    # node: it must be refused too, not silently contaminated by the fill value
    phi_next = 0.5 * (masked.axes["phi"][6] + masked.axes["phi"][7])
    with pytest.raises(ValueError, match="invalid"):
        masked.evaluate("kappa_P", phi=phi_next, pe=pe0)
    # two cells away the interpolant is the unmasked table's
    phi_far = 0.5 * (masked.axes["phi"][8] + masked.axes["phi"][9])
    assert masked.evaluate("kappa_P", phi=phi_far, pe=pe0) == pytest.approx(
        t.evaluate("kappa_P", phi=phi_far, pe=pe0), rel=1e-12)
    masked.write(tmp_path / "m.h5")
    assert not ClosureTable.read(tmp_path / "m.h5").valid[5, 10]


def test_refuses_missing_attribute_and_newer_version(written, tmp_path):
    _, path = written
    import shutil

    for mutate, message in [(lambda f: f.attrs.__delitem__("normalization"),
                             r"lacks required attribute\(s\) \['normalization'\]"),
                            (lambda f: f.attrs.__setitem__("format_version", FORMAT_VERSION + 1),
                             "newer than this reader")]:
        bad = tmp_path / "bad.h5"
        shutil.copy(path, bad)
        with h5py.File(bad, "r+") as f:
            mutate(f)
        with pytest.raises(ValueError, match=message):
            ClosureTable.read(bad)
    (tmp_path / "junk.h5").write_text("not hdf5")
    with pytest.raises(ValueError, match="not a readable HDF5"):
        ClosureTable.read(tmp_path / "junk.h5")


def test_constructor_validation():
    with pytest.raises(ValueError, match="strictly increasing"):
        ClosureTable(axes={"phi": [0.1, 0.1, 0.2]}, values={"q": [1, 2, 3]})
    with pytest.raises(ValueError, match="second axis must be 'pe'"):
        ClosureTable(axes={"pe": [0, 1], "phi": [0.1, 0.2]}, values={"q": np.ones((2, 2))})
    with pytest.raises(ValueError, match="shape"):
        ClosureTable(axes={"phi": [0.1, 0.2]}, values={"q": [1, 2, 3]})


def test_write_is_atomic_on_failure(tmp_path, monkeypatch):
    t = _kappa_table(5, 1)
    path = tmp_path / "t.h5"
    t.write(path)
    before = path.read_bytes()

    def boom(*a, **k):
        raise RuntimeError("disk full")

    monkeypatch.setattr(h5py.Group, "create_dataset", boom)
    with pytest.raises(RuntimeError):
        t.write(path)
    assert path.read_bytes() == before  # old file intact
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


@settings(max_examples=50, deadline=None)
@given(a=st.floats(min_value=0.01, max_value=0.5), b=st.floats(min_value=0.01, max_value=0.5),
       pe=st.floats(min_value=-1e4, max_value=-1e-5))
def test_interpolant_is_monotone_where_data_are(a, b, pe):
    table = _TABLE
    lo, hi = min(a, b), max(a, b)
    # κᴾ increases with φ at fixed Pe on this range: PCHIP must not create a wiggle
    assert table.evaluate("kappa_P", phi=lo, pe=pe) <= table.evaluate("kappa_P", phi=hi,
                                                                      pe=pe) * (1 + 1e-12)


_TABLE = _kappa_table(21, 5)
