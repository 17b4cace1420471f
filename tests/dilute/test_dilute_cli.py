"""CLI: --json prints exactly one JSON object with the documented keys."""

import json

import pytest

from micro.dilute.cli import main


def _json(capsys, argv):
    assert main(argv) == 0
    out = capsys.readouterr().out
    return json.loads(out)


def test_steady_json(capsys):
    d = _json(capsys, ["steady", "--hydrodynamics", "none", "--pe", "-1", "--json"])
    for k in ("bhat", "pe", "f_contact", "kappa_B", "kappa_P", "kappa_E", "kappa_total",
              "grid_points", "wall_time_s"):
        assert k in d
    assert d["kappa_P"] == pytest.approx(-3 * d["f_contact"])


def test_oscillatory_and_transient_json(capsys):
    d = _json(capsys, ["oscillatory", "--hydrodynamics", "none", "--alpha", "0.25", "--json"])
    for k in ("kappa_real", "kappa_imag", "reduced_real", "reduced_imag", "modulus"):
        assert k in d
    assert d["reduced_real"] == pytest.approx(0.5, rel=1e-6)
    d = _json(capsys, ["transient", "--hydrodynamics", "none", "--pe", "-1", "--t", "0.1", "1",
                       "--json"])
    assert len(d["t"]) == len(d["f_contact"]) == 2


def test_bad_input_exit_code(capsys):
    assert main(["steady", "--hydrodynamics", "none", "--pe", "5"]) == 2
    assert "pe must satisfy" in capsys.readouterr().err
