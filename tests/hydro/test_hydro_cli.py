"""CLI of micro.hydro: ``python -m micro hydro eval/figure`` (table regeneration is not run)."""

from __future__ import annotations

import json

import pytest

from micro.hydro import cli, two_sphere_functions


def test_eval_json_one_object(capsys):
    assert cli.main(["eval", "--s", "2.0", "2.5", "7", "--json"]) == 0
    out = capsys.readouterr().out
    d = json.loads(out)  # exactly one JSON object
    assert list(d) == list(cli.EVAL_KEYS)
    assert d["s"] == [2.0, 2.5, 7.0]
    assert all(len(v) == 3 for v in d.values())
    assert d["X11A"][0] is None  # +inf at contact is not JSON
    f = two_sphere_functions([2.5, 7.0])
    assert d["G"][1:] == pytest.approx(list(f.G), rel=1e-15)
    assert d["T12Q"][1:] == pytest.approx(list(f.T12Q), rel=1e-15)


def test_eval_human_and_refusal(capsys):
    assert cli.main(["eval", "--s", "3", "--all"]) == 0
    assert "brownian_pressure" in capsys.readouterr().out
    assert cli.main(["eval", "--s", "1.9"]) == 2
    assert "s must be" in capsys.readouterr().err


def test_figure(tmp_path):
    out = tmp_path / "fig.png"
    assert cli.main(["figure", "--out", str(out)]) == 0
    assert out.stat().st_size > 10_000


def test_table_regrid_from_stored_samples(tmp_path):
    """`table --reuse` re-grids from the packaged samples (the solver step is not rerun)."""
    from micro.hydro._table import DEFAULT_PATH

    out = tmp_path / "t.npz"
    assert cli.main(["table", "--out", str(out), "--reuse", str(DEFAULT_PATH), "--h", "0.02",
                     "--json"]) == 0
    f = two_sphere_functions([2.05, 3.0, 9.0], table=str(out))
    g = two_sphere_functions([2.05, 3.0, 9.0])
    assert f.T11Q == pytest.approx(g.T11Q, rel=1e-7)  # h = 0.02 vs 0.005: ~5e-8 interp.
