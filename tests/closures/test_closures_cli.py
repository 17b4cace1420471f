"""closures CLI: exact JSON for eval, errors, show, plot, list."""

import json
import subprocess
import sys

import pytest

from closures.cli import main


def test_eval_carnahan_starling_json(capsys):
    assert main(["eval", "--model", "carnahan-starling", "--phi", "0.1", "0.3", "0.5",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["model"] == "carnahan-starling" and out["phi"] == [0.1, 0.3, 0.5]
    assert out["value"] == pytest.approx([1.5213, 3.9738, 13.000], abs=1e-4)
    assert out["pi0"] == out["value"] and len(out["g0"]) == 3


def test_eval_pe_model_and_errors(capsys):
    assert main(["eval", "--model", "scaled-nohi", "--phi", "1e-6", "--pe", "-1e-14", "-1e9",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [v / 1e-12 for v in out["value"]] == pytest.approx([12.0, 4.0], rel=1e-4)
    assert main(["eval", "--model", "carnahan-starling", "--phi", "0.7"]) == 2
    assert "phi=0.7" in capsys.readouterr().err
    assert main(["eval", "--model", "scaled-nohi", "--phi", "0.1"]) == 2
    assert "needs pe" in capsys.readouterr().err


def test_show_list_and_plot(tmp_path, capsys):
    from closures.bundle import DATA_DIR

    assert main(["show", str(DATA_DIR / "default_bulk_viscosity.h5"), "--json"]) == 0
    desc = json.loads(capsys.readouterr().out)
    assert desc["axes"]["pe"]["min"] == -1e4 and desc["provenance"]["model"] == "scaled-nohi"
    assert main(["list", "--json"]) == 0
    assert "carnahan-starling" in {m["name"] for m in json.loads(capsys.readouterr().out)[
        "models"]}
    png = tmp_path / "k.png"
    assert main(["plot", str(DATA_DIR / "default_bulk_viscosity.h5"), "--out", str(png)]) == 0
    assert png.stat().st_size > 10_000
    assert main(["plot", "--model", "carnahan-starling", "--out", str(tmp_path / "c.png")]) == 0


def test_module_and_console_entry_points():
    out = subprocess.run([sys.executable, "-m", "closures", "eval", "--model", "happel",
                          "--phi", "0.2", "--json"], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout)["model"] == "happel"
    from bulkvisc_cli import main as dispatch

    assert dispatch(["closures", "eval", "--model", "happel", "--phi", "0.2"]) == 0
    assert dispatch(["nope"]) == 2
