"""``python -m micro sd ...``: every sub-command run scaled down, JSON keys and values."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from sd_helpers import random_configuration

from micro.sd.solve import solve


class _Done:
    def __init__(self, rc, out, err):
        self.returncode, self.stdout, self.stderr = rc, out, err


def _run(args, cwd, capsys=None):
    """Run ``python -m micro sd ARGS`` in-process (``micro.cli.main``) from ``cwd``."""
    import os

    from micro.cli import main

    old = os.getcwd()
    os.chdir(cwd)
    try:
        capsys.readouterr()
        rc = main(["sd", *args])
        out = capsys.readouterr()
    finally:
        os.chdir(old)
    return _Done(rc, out.out, out.err)


def test_module_entry_point():
    """The real ``python -m micro sd`` entry point (one subprocess: help text)."""
    p = subprocess.run([sys.executable, "-m", "micro", "sd", "--help"], capture_output=True,
                       text=True)
    assert p.returncode == 0 and "highfreq" in p.stdout


def test_solve_json_matches_api(tmp_path, capsys):
    pos = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 2.5], [2.4, 0.3, 1.0]])
    F = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [0.5, 0.0, 0.0]])
    np.savetxt(tmp_path / "p.txt", pos)
    np.savetxt(tmp_path / "f.txt", F)
    G = np.array([[0.2, 1.0, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, 0.2]])
    p = _run(["solve", "--positions", "p.txt", "--forces", "f.txt", "--strain",
              *map(str, G.ravel()), "--no-lubrication", "--json"], tmp_path, capsys)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert set(d) == {"U", "Omega", "S", "ok", "provenance"} and d["ok"] is True
    r = solve(pos, forces=F, grad=G, lubrication=False)
    assert np.allclose(d["U"], r.U, atol=1e-13)
    assert np.allclose(d["Omega"], r.Omega, atol=1e-13)
    assert np.array(d["S"]).shape == (3, 3, 3)
    assert np.allclose(d["S"], r.S, atol=1e-12)
    # human summary
    p = _run(["solve", "--positions", "p.txt", "--box", "9", "--no-lubrication"], tmp_path, capsys)
    assert p.returncode == 0 and "periodic L = 9" in p.stdout


def test_solve_bad_input_exits_2(tmp_path, capsys):
    (tmp_path / "p.txt").write_text("0 0 0\n1 2\n")
    p = _run(["solve", "--positions", "p.txt", "--json"], tmp_path, capsys)
    assert p.returncode == 2 and "positions" in p.stderr


def test_equilibrium_correlation_and_out(tmp_path, capsys):
    """``--correlation`` adds the scaled pressure autocorrelation C̄ᴾ (lag grid from 0 at the
    step, mean and block error); from it alone the Green–Kubo integral of the result is
    recomputed (the template tail at the fixed time scale 1, eq. 5.14; the error needs the
    blocks, the value only the mean and the fit weights), so the curve is the one κᴮ came
    from.  ``--out`` writes the same object."""
    from micro.analysis.greenkubo import green_kubo_tail
    from micro.bd.engine import carnahan_starling_g0

    pos, L = random_configuration(8, 0.1, 3)
    np.savetxt(tmp_path / "c.txt", pos)
    p = _run(["equilibrium", "--phi", "0.1", "--n", "8", "--steps", "400", "--dt", "1e-3",
              "--blocks", "4", "--positions", "c.txt", "--box", repr(L), "--no-lubrication",
              "--max-lag-tau", "0.05", "--correlation", "--out", "eq.json", "--json"],
             tmp_path, capsys)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert json.loads((tmp_path / "eq.json").read_text()) == d
    lag, c, e = (np.array(d[k]) for k in ("lag_tau", "cbar_pressure", "cbar_pressure_err"))
    assert lag.shape == c.shape == e.shape == (51,)
    assert lag[0] == 0 and np.allclose(np.diff(lag), 1e-3, rtol=1e-12)
    g = green_kubo_tail(lag, c, e, "pressure", tuple(d["gk_pressure"]["window"]),
                        fix_timescale=1.0)
    pref = 2.25 * 0.1**2 * float(carnahan_starling_g0(0.1))
    assert pref * g.integral == pytest.approx(d["kappa_B"], rel=1e-9)
    p = _run(["equilibrium", "--phi", "0.1", "--n", "8", "--steps", "200", "--blocks", "4",
              "--positions", "c.txt", "--box", repr(L), "--no-lubrication", "--max-lag-tau",
              "0.05", "--json"], tmp_path, capsys)
    assert "lag_tau" not in json.loads(p.stdout)  # only on request


def test_highfreq_equilibrium_compress_scaled_down(tmp_path, capsys):
    """highfreq on its BD configurations; equilibrium and compress from a given start."""
    p = _run(["highfreq", "--phi", "0.1", "--n", "8", "--configs", "2", "--seed", "1",
              "--no-lubrication", "--json"], tmp_path, capsys)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    for k in ("kappa_prime_inf", "kappa_H", "eta_prime_inf", "D0s"):
        assert k in d and k + "_err" in d and np.isfinite(d[k])
    pos, L = random_configuration(8, 0.1, 3)
    np.savetxt(tmp_path / "c.txt", pos)
    p = _run(["equilibrium", "--phi", "0.1", "--n", "8", "--steps", "200", "--dt", "1e-3",
              "--blocks", "4", "--positions", "c.txt", "--box", repr(L), "--no-lubrication",
              "--max-lag-tau", "0.05", "--json"], tmp_path, capsys)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    for k in ("pressure", "pressure_err", "kappa_B", "K_inf", "steps_per_s", "pair_pressure",
              "pressure_minus_pair", "pressure_minus_pair_err"):
        assert k in d
    assert math.isfinite(d["pressure"])
    assert abs(d["pressure_minus_pair"] + d["pair_pressure"] - d["pressure"]) < 1e-9
    pos, L = random_configuration(8, 0.12, 4)
    np.savetxt(tmp_path / "s.txt", pos)
    p = _run(["compress", "--pe", "-20", "--n", "8", "--runs", "2", "--phi-targets", "0.125",
              "--phi-start", "0.12", "--window", "0.003", "--positions", "s.txt", "--box",
              repr(L), "--no-lubrication", "--json"], tmp_path, capsys)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert d["pe"] == -20 and len(d["targets"]) == 1
    t = d["targets"][0]
    for k in ("phi", "pressure", "pressure_err", "kappa_B", "kappa_H", "pi0", "pe_fluid"):
        assert k in t
    assert t["kappa_H"] > 4 / 3 * 0.125  # at least the single-sphere part


def test_results_carry_provenance(tmp_path, capsys):
    """Every sd/asd result (stdout object and ``--out`` file alike) carries a provenance record
    naming the command and its resolved options (ARCHITECTURE §3; issue 23: sd/asd results
    carried none)."""
    from micro.cli import main

    for pkg in ("sd", "asd"):
        out = tmp_path / f"{pkg}.json"
        capsys.readouterr()
        assert main([pkg, "highfreq", "--phi", "0.1", "--n", "8", "--configs", "2", "--seed",
                     "1", "--json", "--no-progress", "--out", str(out)]) == 0
        d = json.loads(capsys.readouterr().out)
        prov = d["provenance"]
        assert prov["module"] == f"micro.{pkg} highfreq"
        assert prov["parameters"]["phi"] == 0.1 and prov["parameters"]["seed"] == 1
        assert prov["git_revision"] and prov["version"]
        assert json.loads(out.read_text())["provenance"] == prov
