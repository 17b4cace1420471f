"""`macro needs`: the (phi, Pe) region a scene visits -> a sweep spec -> a table the case runs on.
"""

from __future__ import annotations

import concurrent.futures as cf
import json
import subprocess
import sys

import numpy as np
import pytest
import yaml
from sweep_helpers import ROOT, subprocess_env

from closures import Closures
from closures.scaled import kappa_p_scaled_nohi
from macro import needs as nd
from micro import sweep as sw

SHIPPED = ROOT / "cases" / "squeeze_filtration.yaml"


# -- region and grid construction (synthetic visits) -------------------------------------------

def test_region_grid_and_spec_roundtrip(tmp_path):
    rng = np.random.default_rng(1)
    visits = np.column_stack([rng.uniform(0.31, 0.62, 500), -rng.uniform(1e-4, 3.0, 500)])
    reg = nd.region_from_visits(visits, "dilute", phi_margin=0.02, pe_margin=0.25)
    assert reg.phi[0] == pytest.approx(visits[:, 0].min() - 0.02)
    assert reg.phi[1] == pytest.approx(min(0.635, visits[:, 0].max() + 0.02))
    assert reg.pe[0] == pytest.approx(1.25 * visits[:, 1].min())
    assert reg.pe[1] == pytest.approx(visits[:, 1].max() / 1.25)
    spec = nd.build_spec(reg, "dilute", "low", table="t.h5", name="t")
    assert 0.55 in spec["grid"]["phi"]                       # kink/switch points are nodes
    ok, msg = nd.region_contains(spec["grid"], visits)
    assert ok, msg
    loaded = sw.load_spec(spec, base_dir=tmp_path)           # the contract with micro.sweep
    assert loaded.grid["phi"] == sorted(spec["grid"]["phi"])
    with pytest.raises(ValueError, match="exceeds the bd sweep's limit"):
        nd.build_spec(reg, "bd", "low", table="b.h5", name="b")
    vb = visits[visits[:, 0] < 0.58]
    rb = nd.region_from_visits(vb, "bd")
    bd = nd.build_spec(rb, "bd", "low", table="b.h5", name="b")
    assert sw.load_spec(bd, base_dir=tmp_path).source == "bd"
    assert nd.region_contains(bd["grid"], vb)[0]
    # a region reaching Pe = 0: the dilute grid ends at 0, BD stops at -|Pe|max * floor
    v0 = np.vstack([visits, [[0.4, 0.0], [0.4, 1e-13]]])
    r0 = nd.region_from_visits(v0, "dilute")
    assert r0.pe[1] == 0.0 and r0.expansion_visits == 1
    g0 = nd.build_spec(r0, "dilute", "low", table="t.h5", name="t")["grid"]
    assert g0["pe"][-1] == 0.0 and nd.region_contains(g0, v0)[0]
    assert not nd.region_contains({"phi": [0.35, 0.6], "pe": [-3, 0]}, visits)[0]
    with pytest.raises(ValueError, match="above the dilute sweep's limit"):
        nd.region_from_visits([[0.639, -1.0]], "dilute")
    rc = nd.region_from_visits(visits, "bd")                 # visits up to 0.62 > 0.6
    assert rc.phi[1] == 0.6
    gc = nd.build_spec(rc, "bd", "low", table="b.h5", name="b")["grid"]
    assert not nd.region_contains(gc, visits)[0]             # reported, not hidden
    with pytest.raises(ValueError, match="never compresses"):
        nd.region_from_visits([[0.3, 0.0]], "dilute")


def _check_case_flow(tmp_path, case_path, fidelity="low"):
    """`python -m macro needs` -> spec contains every visit of the run's own record -> sweep
    -> the case copy runs on the assembled table."""
    from macro import load_case, run_case

    out, case_out, vis = tmp_path / "need.yaml", tmp_path / "case_table.yaml", tmp_path / "v.npy"
    cp = subprocess.run([sys.executable, "-m", "macro", "needs", str(case_path), "--out",
                         str(out), "--case-out", str(case_out), "--fidelity", fidelity,
                         "--visits-out", str(vis), "--json"], cwd=ROOT, env=subprocess_env(),
                        capture_output=True, text=True, timeout=600)
    assert cp.returncode == 0, cp.stderr
    summary = json.loads(cp.stdout)
    visited = np.load(vis)                                   # the run's own record
    assert visited.shape[0] > 100 and visited.shape[1] == 2
    assert summary["region"]["n_visits"] == visited.shape[0]
    spec = sw.load_spec(out)
    comp = visited[visited[:, 1] <= 0.0]
    g = spec.grid
    assert comp[:, 0].min() >= min(g["phi"]) and comp[:, 0].max() <= max(g["phi"])
    assert comp[:, 1].min() >= min(g["pe"]) and comp[:, 1].max() <= max(g["pe"])
    assert summary["contains_all_visits"]
    with cf.ThreadPoolExecutor(2) as ex:
        rep = sw.run_sweep(spec, ex, progress=False)
    assert rep.points_failed == 0
    # the table reproduces the analytic closure the cheap run used, at every visit
    c = Closures.from_spec({"bulk_viscosity": {"table": str(spec.table), "quantity": "kappa_P"}})
    rel = np.abs(c.bulk_viscosity(comp[:, 0], comp[:, 1]) / kappa_p_scaled_nohi(*comp.T) - 1)
    case2 = load_case(case_out)
    assert case2.closures_spec["bulk_viscosity"]["table"] == "need.h5"
    case2.model = {**case2.model, "baseline": False}
    run = run_case(case2, record_visits=True, progress=False)
    assert run.complete
    return visited, rel, run


def test_needs_on_shortened_shipped_case(tmp_path):
    """The shipped squeeze case, coarsened (80 cells) and stopped at 98 % of the gap so it runs
    in seconds: the written spec covers every visit, and the case runs on the table.

    The table (low fidelity) reproduces the analytic scaled-nohi closure at the visits to 3 %
    (measured 2.9 % on the full case; the largest errors sit just above the D_hat kink at
    phi = 0.3, between the phi nodes 0.3 and 0.4 of the low-fidelity grid).  A BD spec for
    the same visits cannot reach Pe = 0 (BD needs |Pe| >= 1e-3) and reports the gap."""
    raw = yaml.safe_load(SHIPPED.read_text())
    raw["numerics"].update(cells=80, n_outputs=2)
    raw["end"] = {"compression_ratio": 0.98}
    case = tmp_path / "quick.yaml"
    case.write_text(yaml.safe_dump(raw))
    visited, rel, run = _check_case_flow(tmp_path, case)
    assert rel.max() < 0.03, rel.max()
    grid = sw.load_spec(tmp_path / "need.yaml").grid
    assert nd.region_contains(grid, run.visited)[0]          # the rerun stayed inside too
    region = nd.region_from_visits(visited, "bd")
    bd = nd.build_spec(region, "bd", "low", table="b.h5", name="b", numerics={"n": 64})
    assert bd["fidelity"] == "custom" and sw.load_spec(bd, base_dir=tmp_path).source == "bd"
    assert max(bd["grid"]["pe"]) <= -1e-3 and not nd.region_contains(bd["grid"], visited)[0]


@pytest.mark.slow
def test_needs_on_shipped_case_full(tmp_path):
    """The shipped case unmodified (about a minute on a loaded 2-core machine)."""
    _, rel, run = _check_case_flow(tmp_path, SHIPPED)
    assert rel.max() < 0.03, rel.max()


def test_case_stops_when_table_misses_its_region(tmp_path):
    """A case whose table does not cover its region stops with a message naming the region and
    the commands that fill it (the check is macro's; the table here is a real sweep's)."""
    from macro import ClosureCoverageError, load_case, run_case

    spec = sw.load_spec({"source": "dilute", "grid": {"phi": [0.35, 0.6], "pe": [-0.1, 0.0]},
                         "numerics": {"hydrodynamics": "none", "r_max": 1000.0},
                         "output": {"table": "narrow.h5"}}, base_dir=tmp_path)
    with cf.ThreadPoolExecutor(1) as ex:
        sw.run_sweep(spec, ex, progress=False)
    raw = yaml.safe_load(SHIPPED.read_text())
    raw["closures"] = {"bulk_viscosity": {"table": "narrow.h5", "quantity": "kappa_P"}}
    raw["model"]["baseline"] = False
    (tmp_path / "case.yaml").write_text(yaml.safe_dump(raw))
    with pytest.raises(ClosureCoverageError) as exc:
        run_case(load_case(tmp_path / "case.yaml"), progress=False)
    msg = str(exc.value)
    assert "phi in [0.3" in msg and "macro needs" in msg and "micro sweep" in msg
