"""Cake closures from the BD compression ensemble (issue 20 item 4; closures.ensemble,
closures.cake, closures.build_cake).

The builder on a fixture (two seed blocks of a production job, tests/data/closures_cake) and
on a synthetic ensemble with a known answer; the shipped default tables: Π₀ against the
mixture equation of state below the glass after the step bias, continuity at every join, the
values the issue asks to be backed by simulation (with their errors), the spec and ensemble
files being what the builder makes.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from closures import ClosureTable, default_closures
from closures import build as bld
from closures import build_cake as bc
from closures import cake as ck
from closures import ensemble as en
from closures import models as m
from closures.bundle import DATA_DIR, DEFAULT_SPEC
from closures.errors import ClosureInputError
from tests.fuzz.harness import ROOT

FIXTURE = ROOT / "tests" / "data" / "closures_cake"


@pytest.fixture(scope="module")
def join():
    kb, _ = bld.load_points("thesis:5.6", "kappa_B")
    comps = [bld.load_compression(s)[0] for s in bld.DEFAULT_COMPRESSION_SOURCES]
    from closures import join as jn

    return jn.build_nohi_kappa(kb, comps)


@pytest.fixture(scope="module")
def built():
    return bld.build_all()


# --------------------------------------------------------------------------------------------
# Reading, merging, the bias, the smooth form
# --------------------------------------------------------------------------------------------

def test_seed_blocks_merge_into_one_group(tmp_path):
    groups = en.load_campaign([FIXTURE])
    assert len(groups) == 1
    g = groups[0]
    assert (g.polydispersity, g.pe, g.n) == (0.1, -0.01, 1000)
    assert len(g.runs) == 4 and len(g.jobs) == 2
    assert g.b3_ratio == pytest.approx(1.03, rel=1e-12)  # uniform diameters, S = 0.1
    assert g.pe_closure == pytest.approx(-0.0103, rel=1e-12)
    # merging is independent of the file order and of how the realisations are split
    again = en.load_campaign(sorted(FIXTURE.glob("*.json"), reverse=True))[0]
    np.testing.assert_array_equal(g.bins()["z"], again.bins()["z"])
    # the production job's own per-realisation φ_J (phi_jam_fit.per_run)
    assert g.phi_jam()[2] == 4 and 0.645 < g.phi_jam()[0] < 0.655
    # an unfinished job (.json.tmp) is no output; a job given twice is refused
    (tmp_path / "x.json.tmp").write_text("")
    assert len(en.load_campaign([tmp_path, FIXTURE])[0].runs) == 4
    with pytest.raises(ClosureInputError, match="given twice"):
        en.load_campaign([FIXTURE, *FIXTURE.glob("*b0a.json")])
    (tmp_path / "bad.json").write_text(json.dumps({"pe": -1.0}))
    with pytest.raises(ClosureInputError, match="bad.json: not a `micro bd compress"):
        en.load_campaign([tmp_path / "bad.json"])


def test_crystallised_states_are_excluded(tmp_path):
    # a job whose output says crystallised keeps only the bins below the last bond-order
    # point without a crystal-like realisation (here 0.52: the crystal appeared by 0.54)
    job = json.loads((FIXTURE / "jam_s0.1_pe-0.01_N1000_b0a.json").read_text())
    job["crystallised"] = True
    for o in job["order"]:
        o["crystallised_runs"] = 1 if o["phi"] > 0.53 else 0
    (tmp_path / "cr.json").write_text(json.dumps(job))
    g = en.load_campaign([tmp_path / "cr.json"])[0]
    limit = max(o["phi"] for o in job["order"] if o["phi"] <= 0.53)
    assert all(r.phi.max() < limit for r in g.runs)
    assert all(r.phi.max() > limit - 2 * en.BIN_WIDTH for r in g.runs)
    assert g.jobs[0]["kept_below_phi"] == limit
    assert all(r.phi_jam is None for r in g.runs)  # no φ_J from a crystallised history


def test_fit_step_bias_recovers_an_exact_series():
    # runs that follow the correction exactly, Z = Z0/(1 + Z0 k sqrt(dt)/6): the fit gives Z0
    # and k to rounding, chi2 = 0, and a corrected row is Z0 again
    dt = np.array([5e-5, 1e-4, 2e-4, 5e-4])
    z0, k = 14.6, 1.35
    z = z0 / (1 + z0 * k * np.sqrt(dt) / 6)
    f = en.fit_step_bias(dt, z, 0.01 * z)
    assert f["z0"] == pytest.approx(z0, rel=1e-10) and f["k"] == pytest.approx(k, rel=1e-9)
    assert f["chi2"] < 1e-16 and f["dof"] == 2 and f["k_err"] > 0
    np.testing.assert_allclose(en.bias_corrected(z, dt, k), z0, rtol=1e-12)
    with pytest.raises(ClosureInputError, match=">= 3"):
        en.fit_step_bias(dt[:2], z[:2], z[:2])
    with pytest.raises(ClosureInputError, match="> 0"):
        en.fit_step_bias(dt, -z, z)


def _fit_rows(rows):
    """en.fit_step_bias of one committed series (rows of dt, pressure, pressure_err)."""
    return en.fit_step_bias(*zip(*((r["dt"], r["pressure"], r["pressure_err"]) for r in rows)))


def _step_series():
    """(φ, dt, Z, error) of every committed S = 0.1 step series, by source."""
    out = []
    for p in json.loads((ROOT / "benchmarks/results/bd_poly_pressure.json").read_text())[
            "points"]:
        if p["polydispersity"] == 0.1 and p["phi"] == 0.5:
            out.append(("bd_poly_pressure", p["phi"], p["rows"]))
    for folder in ("bd_dense_eos", "bd_dense_eos_repeat"):
        for f in sorted((ROOT / "benchmarks/results" / folder).glob("*.json")):
            for p in json.loads(f.read_text())["points"]:
                out.append((f.name, p["phi"], p["rows"]))
    for p in json.loads((ROOT / "benchmarks/results/bd_jamming_step_bias.json").read_text())[
            "points"]:
        out.append(("bd_jamming_step_bias", p["phi"], p["rows"]))
    return out


def _pooled_by_hand(values, errors):
    """Inverse-variance mean of independent states, its error Birge-scaled (written out here,
    not through en.pool_states)."""
    v, e = np.asarray(values, float), np.asarray(errors, float)
    w = 1 / e**2
    m = np.sum(w * v) / np.sum(w)
    birge = max(1.0, np.sqrt(np.sum(w * (v - m) ** 2) / (v.size - 1))) if v.size > 1 else 1.0
    return float(m), float(np.sqrt(1 / np.sum(w)) * birge)


def _series_by_phi(series):
    by = {}
    for src, phi, rows in series:
        by.setdefault(round(phi, 3), []).append((src, phi, rows))
    return [by[k] for k in sorted(by)]


def test_pool_states_is_the_weighted_mean_with_the_states_scatter():
    fits = [{"z0": 10.0, "z0_err": 0.1, "k": 1.4, "k_err": 0.1},
            {"z0": 10.5, "z0_err": 0.2, "k": 1.5, "k_err": 0.1}]
    q = en.pool_states(fits)
    m, e = _pooled_by_hand([10.0, 10.5], [0.1, 0.2])
    assert q["z0"] == pytest.approx(10.1, rel=1e-12) and q["z0"] == pytest.approx(m)
    # χ² = 100·0.01 + 25·0.16 = 5 for 1 dof: the error widens by √5
    assert q["z0_chi2"] == pytest.approx(5.0) and q["z0_err"] == pytest.approx(e)
    assert q["z0_err"] == pytest.approx(np.sqrt(1 / 125) * np.sqrt(5))
    assert q["k"] == pytest.approx(1.45) and q["k_err"] == pytest.approx(0.1 / np.sqrt(2))
    one = en.pool_states(fits[:1])
    assert one["z0"] == 10.0 and one["z0_err"] == 0.1 and one["states"] == 1
    with pytest.raises(ClosureInputError, match="at least one"):
        en.pool_states([])
    with pytest.raises(ClosureInputError, match="k_err must be > 0"):
        en.pool_states([{**fits[0], "k_err": 0.0}])


def test_step_bias_nodes_are_the_committed_step_series():
    # BIAS_K_NODES are fit_step_bias of the committed series (the independent states of one
    # φ pooled, Birge-scaled), to the printed digits
    groups = _series_by_phi(_step_series())
    assert len(groups) == len(en.BIAS_K_NODES)
    for states, (x, k, e) in zip(groups, en.BIAS_K_NODES):
        fits = [_fit_rows(rows) for _, _, rows in states]
        pk, pe = _pooled_by_hand([f["k"] for f in fits], [f["k_err"] for f in fits])
        src = [s[0] for s in states]
        assert x == pytest.approx(states[0][1], abs=5e-3), src
        assert k == pytest.approx(pk, abs=6e-4) and e == pytest.approx(pe, abs=6e-4), src


def test_bias_correction_reproduces_the_step_series():
    # every run of the committed step series in the production range (c_eff <= 0.06),
    # corrected with the shipped k(phi) as the builder applies it (its own dt and Z, the sign),
    # lies within 2 sigma of its series' dt -> 0 pressure (row ⊕ Z0 ⊕ the k(phi) systematic).
    # Since k was fitted to these rows, this checks the interpolation and the formula, not k.
    n = 0
    for src, phi, rows in _step_series():
        f = _fit_rows(rows)
        for r in rows:
            c = np.sqrt(r["dt"]) * r["pressure"] / 6
            if c > 0.06:
                continue
            k = en.STEP_BIAS.k(phi)
            z0 = float(en.bias_corrected(r["pressure"], r["dt"], k))
            dk = float(en.StepBias(1.0).k(phi) - k)
            sig = np.sqrt((r["pressure_err"] / (1 - k * c)) ** 2 + f["z0_err"] ** 2
                          + (z0 * dk * c) ** 2)
            assert abs(z0 - f["z0"]) <= 2 * sig, (src, phi, r)
            n += 1
    assert n >= 12


def test_equation_of_state_nodes_are_the_committed_equilibrium_runs():
    # EOS_CORRECTION_NODES: Z0/Z_BMCSL - 1 of fit_step_bias over each committed dense
    # equilibrium series (bd_dense_eos), to the printed digits; the φ = 0.5 series of
    # bd_poly_pressure, below φ0 where δ = 0, agrees with BMCSL within its error
    groups = _series_by_phi([s for s in _step_series() if s[0].startswith("eos_")])
    (p5,) = [s for s in _step_series() if s[0] == "bd_poly_pressure"]
    f5 = _fit_rows(p5[2])
    assert abs(f5["z0"] - m.bmcsl_pressure(0.5, 0.1)) < f5["z0_err"]
    nodes = ck.EOS_CORRECTION_NODES[0.1]
    assert len(groups) == len(nodes)
    for states, (x, d, e) in zip(groups, nodes):
        phi = states[0][1]
        fits = [_fit_rows(rows) for _, _, rows in states]
        z0, z0e = _pooled_by_hand([f["z0"] for f in fits], [f["z0_err"] for f in fits])
        pb = float(m.bmcsl_pressure(phi, 0.1))
        src = [s[0] for s in states]
        assert x == pytest.approx(phi, abs=1e-9), src
        assert d == pytest.approx(z0 / pb - 1, abs=6e-5), src
        assert e == pytest.approx(z0e / pb, abs=6e-5), src


def test_equation_of_state_correction_is_smooth_and_fits_its_nodes():
    eq = ck.EquationOfState(0.1, "uniform")
    fit = eq.fit()
    # every node within 2σ of the fitted form (measured: 1.4σ at most, χ² 3.8 for 2 dof)
    for x, d, e in ck.EOS_CORRECTION_NODES[0.1]:
        assert abs(float(eq.correction(x)[0]) - d) < 2.0 * e, (x, d)
    assert fit["chi2"] / fit["dof"] < 3.0
    assert fit["a"] > 2.5 * fit["a_err"]  # the departure from BMCSL is resolved
    # Z and its slope continuous at φ0 = 0.50 (the macro model's diffusive flux uses dΠ/dφ):
    # one-sided slopes of Z/Z_BMCSL - 1 at φ0 vanish to O(h)
    h = 1e-4
    x0 = ck.EOS_CORRECTION_PHI0
    rel = lambda p: float(eq(np.array([p]))[0][0] / m.bmcsl_pressure(p, 0.1) - 1)  # noqa: E731
    assert rel(x0) == 0.0 and abs(rel(x0 + h) / h) < 10 * h * fit["a"]
    # BMCSL itself where nothing was measured: other S, and below φ0
    np.testing.assert_array_equal(ck.EquationOfState(0.0, "uniform")(np.array([0.55]))[0],
                                  m.bmcsl_pressure(np.array([0.55]), 0.0))
    assert float(eq(np.array([0.45]))[1][0]) == 0.0


def test_smooth_form_describes_the_fixture():
    g = en.load_campaign([FIXTURE])[0]
    b = en.fit_branch(g)
    assert b.chi2 / b.dof < 1.5  # measured 1.02 (module docstring of closures.ensemble)
    assert g.phi_end < b.phi_jam < 0.67
    phi, z, _ = g.points()
    zf, ez = b(phi)
    # every realisation's bin within 4 scatter widths of the form (one history each)
    bins = g.bins()
    rel = np.interp(np.floor(phi / en.BIN_WIDTH + 1e-9), bins["bin"], bins["rel_sd_pooled"])
    assert np.max(np.abs(z - zf) / (rel * z)) < 4.0
    # the bias bounds (k(φ) ± σ_k) move the form in the right direction
    lo, hi = en.fit_branch(g, en.StepBias(-1.0)), en.fit_branch(g, en.StepBias(1.0))
    assert np.all(hi(np.array([0.5, 0.6]))[0] > lo(np.array([0.5, 0.6]))[0])


def test_bmcsl_is_the_engines_equation_of_state():
    from micro.bd.sizes import bmcsl_pressure, size_radii

    phi = np.linspace(0.05, 0.62, 12)
    for s, dist in ((0.1, "uniform"), (0.2, "gaussian"), (0.0, "uniform")):
        radii = size_radii(1000, s, dist) if s else None
        np.testing.assert_allclose(m.bmcsl_pressure(phi, s, dist), bmcsl_pressure(phi, radii),
                                   rtol=3e-4 if dist == "gaussian" else 1e-12)
    # Carnahan–Starling where the thesis's default uses it (it switches to a free-volume
    # form above φ = 0.55, thesis §5.3.1; BMCSL does not)
    cs = phi <= m.PHI_CS_SWITCH
    np.testing.assert_allclose(m.bmcsl_pressure(phi[cs], 0.0), m.osmotic_pressure(phi[cs]),
                               rtol=1e-12)
    # the lognormal moments ⟨bᵏ⟩ = (1 + S²)^(k(k−1)/2): against the engine's sample
    radii = size_radii(20000, 0.1, "lognormal")
    np.testing.assert_allclose(m.bmcsl_pressure(phi, 0.1, "lognormal"),
                               bmcsl_pressure(phi, radii), rtol=2e-4)


# --------------------------------------------------------------------------------------------
# A synthetic ensemble with a known answer
# --------------------------------------------------------------------------------------------

_P = (0.28, 0.60, 2.0, 0.0)


def _z_true(phi, phi_j):
    return m.free_volume_pressure(phi, phi_j, *_P)


def _synthetic_job(path, pe, phi_j, seed, runs=4, end=None):
    """A compress output whose realisations follow Z_true(φ) (raw, with the step bias of the
    shipped k(φ) put back: Z_raw = Z/(1 + k√Δτ Z/6); the adaptive step of the campaign,
    Δτ = min(2e-4, (6c/Z)²), c = 0.05) with 0.4 % scatter per bin."""
    rng = np.random.default_rng(seed)
    end = end or phi_j - 0.02
    phi = np.arange(0.4025, end, 0.005)
    dt = np.minimum(2e-4, (0.3 / _z_true(phi, phi_j)) ** 2)
    traj = []
    for k in range(runs):
        z = _z_true(phi, phi_j) * (1 + 0.004 * rng.standard_normal(phi.size))
        raw = z / (1 + en.STEP_BIAS.k(phi) * np.sqrt(dt) * z / 6)
        traj.append({"run": k, "phi": phi.tolist(), "pressure": raw.tolist(),
                     "dt": dt.tolist()})
    path.write_text(json.dumps({
        "pe": pe, "n": 1000, "seed": seed, "polydispersity": 0.1,
        "size_distribution": "uniform", "crystallised": False, "order": [],
        "size_moments": {"b1": 1.0, "b2": 1.01, "b3": 1.03}, "trajectory_runs": traj,
        "phi_jam_fit": {"per_run": [phi_j] * runs}}))


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory, join):
    d = tmp_path_factory.mktemp("synthetic")
    _synthetic_job(d / "slow.json", -1e-3, 0.655, 1)
    _synthetic_job(d / "fast.json", -1e-2, 0.645, 2)
    groups = en.load_campaign([d])
    return ck.build_cake(groups, 0.1, join)


def test_synthetic_quasi_static_pressure_is_the_slowest_branch(synthetic):
    pi0 = synthetic.pi0
    assert pi0.phi_jam == pytest.approx(0.655, abs=2e-3)
    phi = np.array([pi0.phi_b, 0.60, 0.62, 0.63])
    v, e = pi0(phi)
    truth = _z_true(phi, 0.655)
    assert np.all(np.abs(v - truth) <= 3 * e)
    assert np.all(e / v < 0.02)
    # below φ_a it is the equilibrium fluid exactly: BMCSL up to 0.5, then the measured
    # correction (ck.EquationOfState)
    low = np.array([0.3, 0.45, 0.5, 0.53, pi0.phi_a])
    np.testing.assert_array_equal(pi0(low)[0], ck.EquationOfState(0.1, "uniform")(low)[0])
    np.testing.assert_array_equal(pi0(low[:3])[0], m.bmcsl_pressure(low[:3], 0.1))


def test_synthetic_kappa_is_the_known_excess(synthetic):
    # in the glass (w = 1) the anchor at the fast rate is (3/4)φ(Z_fast − Z_slow)/|Pe_v|,
    # Pe_v = −1e-2·1.03 (volume-equivalent radius), and the table passes through it
    kap = synthetic.kappa
    phi = np.array([0.58, 0.60, 0.62])
    an = kap.anchors(phi)
    truth = 0.75 * phi * (_z_true(phi, 0.645) - _z_true(phi, 0.655)) / 1.03e-2
    k = int(np.argmin(np.abs(an.pe + 1.03e-2)))
    assert np.all(np.abs(an.value[k] - truth) <= 3 * an.error[k])
    assert np.all(an.data_share[k] > 0.9)  # the data dominate the prior (kept, weighted)
    val, err = kap.grid(phi, np.array([-1.03e-2]))
    np.testing.assert_allclose(val[:, 0], an.value[k], rtol=1e-9)
    # at the slowest rate in the glass Π₀ is its own pressure: its excess measures nothing,
    # so the data get no weight there and the table is the prior (an extrapolation)
    assert np.all(an.data_share[0] < 1e-12)
    slow = np.array([an.pe[0]])
    np.testing.assert_allclose(kap.grid(phi, slow)[0][:, 0], kap.prior(phi, slow)[0],
                               rtol=1e-9)


def test_synthetic_joins_are_continuous(synthetic, join):
    # Π₀ and dΠ₀/dφ at the blend ends; κ and dκ/dφ at φ_c = 0.5 against the fluid join
    pi0, kap = synthetic.pi0, synthetic.kappa
    h = 1e-6
    for x in (pi0.phi_a, pi0.phi_b):
        left = pi0(np.array([x - 2 * h, x - h, x]))[0]
        right = pi0(np.array([x, x + h, x + 2 * h]))[0]
        assert right[0] == pytest.approx(left[-1], rel=1e-12)
        sl, sr = (left[2] - left[1]) / h, (right[1] - right[0]) / h
        assert sl == pytest.approx(sr, rel=2e-3)
    pe = np.array([-1e-3, -1e-2, -0.1, -1.0, -100.0, 0.0])
    at = kap.grid(np.array([ck.PHI_C, ck.PHI_C + 1e-5]), pe)[0]
    jv = join.grid(np.array([ck.PHI_C - 1e-5, ck.PHI_C]), pe)[0]
    np.testing.assert_allclose(at[0], jv[1], rtol=1e-9)
    np.testing.assert_allclose((at[1] - at[0]) / 1e-5, (jv[1] - jv[0]) / 1e-5, rtol=0.02)


def test_no_rate_reaching_the_glass_is_refused(tmp_path, join):
    _synthetic_job(tmp_path / "short.json", -1e-2, 0.645, 3, end=0.55)
    with pytest.raises(ClosureInputError, match="no compression rate .* reaches phi = 0.6"):
        ck.build_cake(en.load_campaign([tmp_path]), 0.1, join)


def test_a_slowest_rate_with_few_realisations_does_not_define_pi0(tmp_path, join):
    """Π₀ (every rate's reference in the glass) needs ck.MIN_PI0_RUNS realisations: a slower
    rate with two is listed as unused and gives neither Π₀ nor κ anchors; the next slowest
    with four is the Π₀ rate; with only the two-realisation rate reaching the glass the
    build is refused, naming the rule."""
    _synthetic_job(tmp_path / "slowest.json", -1e-4, 0.660, 5, runs=2)
    _synthetic_job(tmp_path / "slow.json", -1e-3, 0.655, 1)
    _synthetic_job(tmp_path / "fast.json", -1e-2, 0.645, 2)
    cake = ck.build_cake(en.load_campaign([tmp_path]), 0.1, join)
    assert cake.pi0.phi_jam == pytest.approx(0.655, abs=2e-3)
    assert [r.pe for r in cake.rates] == [r.pe for r in cake.rates if abs(r.pe) > 5e-4]
    assert any("fewer than 4 realisations, not the Pi0 rate" in u for u in cake.unused)
    only = tmp_path / "only"
    only.mkdir()
    _synthetic_job(only / "slowest.json", -1e-4, 0.660, 5, runs=2)
    _synthetic_job(only / "short.json", -1e-2, 0.645, 3, end=0.55)
    with pytest.raises(ClosureInputError, match="has 4 realisations for Pi0"):
        ck.build_cake(en.load_campaign([only]), 0.1, join)


class _ConstantStepBias:
    """A k independent of φ, in the interface of en.StepBias (the closures' former k)."""

    def __init__(self, k):
        self._k = k

    def k(self, phi):
        return np.full(np.shape(phi), self._k)


def test_the_slowest_rate_offset_was_the_step_bias_and_the_equation_of_state():
    """The measurement behind k(φ) and :class:`ck.EquationOfState`, on the committed campaign:
    below the glass (0.52 – 0.56) the N = 500 realisations at Pe = −1e-4, corrected with the
    former constant k = 1.6, sit +1.3 % above BMCSL (every bin +0.7 … +1.8 %; their viscous
    excess, (4/3)κ|Pe|/φ, is ≈ 0.1 %). With the measured k(φ) and against the measured
    equilibrium fluid they agree: every bin within 3σ (σ = the realisations' scatter / √n ⊕
    the k systematic ⊕ the EOS error; one bin of eight at 2.4σ with three realisations) and
    the mean offset within ±0.3 %."""
    groups, _ = bc.read_ensemble()
    (g,) = [g for g in groups if g.polydispersity == 0.1 and abs(g.pe + 1e-4) < 1e-9]
    b = g.bins()
    sel = (b["phi"] >= 0.52) & (b["phi"] <= ck.PHI_A)
    assert sel.sum() >= 6
    phi, z = b["phi"][sel], b["z"][sel]
    ze, ee = ck.EquationOfState(0.1, "uniform")(phi)
    dk = en.StepBias(1.0).k(phi) - en.STEP_BIAS.k(phi)
    sig = np.sqrt((b["rel_sd_pooled"][sel] * z) ** 2 / b["runs"][sel]
                  + (dk * b["c_eff"][sel] * z) ** 2 + ee ** 2)
    assert np.all(np.abs(z - ze) < 3 * sig), (z - ze) / sig
    assert abs(np.mean(z / ze - 1)) < 0.003
    # the former treatment (a constant k = 1.6, BMCSL), binned as the builder bins
    bo = g.bins(_ConstantStepBias(1.6))
    so = (bo["phi"] >= 0.52) & (bo["phi"] <= ck.PHI_A)
    old = bo["z"][so] / m.bmcsl_pressure(bo["phi"][so], 0.1) - 1
    assert np.all(old > 0.005) and np.mean(old) > 0.01


# --------------------------------------------------------------------------------------------
# The shipped default
# --------------------------------------------------------------------------------------------

def _pi0_record():
    return ClosureTable.read(DATA_DIR / "default_osmotic_pressure.h5").provenance


def test_shipped_tables_reproduce_the_slowest_rate_below_the_glass():
    # Below the glass (φ ≤ φ_a) Π₀ is the equilibrium fluid (ck.EquationOfState: BMCSL with
    # the project's measured correction) and the slowest compression's
    # pressure is Π₀ + (4/3)κ|Pe_v|/φ (thesis eq. 6.7). From φ_c + 0.02 to φ_a the table's
    # κ there comes from these data: every bin within 2σ of the sum (σ = the realisations'
    # pooled scatter / √n ⊕ the bias systematic σ_k(φ)·c_eff·Z ⊕ the table's κ error term ⊕
    # the EOS error),
    # with the excess itself resolved (> 2σ). Below φ_c the table keeps the fluid join
    # (Table 5.6, the project's BD, Table 6.3), whose excess the data put lower; the RMS
    # relative difference at 0.45 – 0.50 is recorded as the prior's systematic (prior_rel).
    # Every rate is held to the first; the second ("resolved") needs a rate whose excess the
    # runs resolve: at the two slowest (Pe = -1e-4, -1e-3) the excess below the glass is a
    # fraction of a per cent, at most 2.4σ (as the plan predicted for |Pe| <= 1e-3), so it
    # is asked of the three slowest, and at least one (-1e-2) must resolve it.
    groups, _ = bc.read_ensemble()
    c = default_closures()
    rec = ClosureTable.read(DATA_DIR / "default_bulk_viscosity.h5").provenance["cake"]
    resolved = []
    for rate in rec["rates"][:3]:   # the three slowest: their excess below the glass is small
        grp = next(g for g in groups if g.pe_closure == rate["pe_closure"])
        b = grp.bins()
        sel = (b["phi"] >= ck.PHI_C + ck.DATA_RAMP) & (b["phi"] <= _pi0_record()[
            "quasi_static"]["phi_a"])
        assert sel.sum() >= 6
        phi, z = b["phi"][sel], b["z"][sel]
        pe = grp.pe_closure
        k, ke = c.evaluate("bulk_viscosity", phi, np.full(phi.size, pe))
        excess = 4.0 / 3.0 * k * abs(pe) / phi
        dk = en.StepBias(1.0).k(phi) - en.STEP_BIAS.k(phi)
        sig = np.sqrt((b["rel_sd_pooled"][sel] * z) ** 2 / b["runs"][sel]
                      + (dk * b["c_eff"][sel] * z) ** 2 + (4.0 / 3.0 * ke * abs(pe) / phi) ** 2)
        ze, ee = ck.EquationOfState(0.1, "uniform")(phi)
        sig = np.hypot(sig, ee)
        dev = (z - ze - excess) / sig
        assert np.max(np.abs(dev)) < 2.0, (pe, dev)
        resolved.append(bool(np.all(excess > 2.0 * sig)))
    assert any(resolved), resolved
    d = [(q["data"] - q["join"]) / q["join"] for q in rec["prior_overlap"]]
    assert rec["prior_rel"] == pytest.approx(float(np.sqrt(np.mean(np.square(d)))), rel=1e-12)


def test_shipped_tables_are_continuous_at_the_joins():
    c = default_closures()
    rec = _pi0_record()["quasi_static"]
    h = 1e-5
    for x in (rec["phi_a"], rec["phi_b"]):
        p = np.array([x - 2 * h, x - h, x + h, x + 2 * h])
        v = c.osmotic_pressure(p)
        assert v[2] - v[1] == pytest.approx((v[1] - v[0]) * 2, rel=0.02)  # no jump
        assert (v[3] - v[2]) == pytest.approx(v[1] - v[0], rel=0.02)      # no kink
    for pe in (-1e-3, -1e-2, -0.1, -1.0):
        p = np.array([0.5 - 2 * h, 0.5 - h, 0.5 + h, 0.5 + 2 * h])
        v = c.bulk_viscosity(p, np.full(4, pe))
        assert v[2] - v[1] == pytest.approx((v[1] - v[0]) * 2, rel=0.05), pe
    # φ_max is the divergence of Π₀: the slowest rate's φ_J
    assert c.phi_max == pytest.approx(rec["phi_J"], rel=1e-12)
    assert DEFAULT_SPEC["phi_max"] == c.phi_max
    assert c.osmotic_pressure(c.phi_max * (1 - 1e-7)) > 1e5


def test_default_spec_and_ensemble_are_what_the_builder_makes(built):
    spec = json.loads((DATA_DIR / "default_spec.json").read_text())
    assert spec["default"] == json.loads(json.dumps(built["_specs"]["default"]["spec"]))
    assert spec["monodisperse"] == json.loads(json.dumps(
        built["_specs"]["monodisperse"]["spec"]))
    # the ensemble file is the campaign's jobs merged: checked where the jobs are at hand
    # (the lead's checkout; BULKVISC_CAMPAIGN_DIR elsewhere)
    folder = os.environ.get("BULKVISC_CAMPAIGN_DIR", str(ROOT / bc.DEFAULT_CAMPAIGN))
    shipped = json.loads(bc.ENSEMBLE_FILE.read_text())
    files = [os.path.join(folder, j["file"]) for g in shipped["groups"] for j in g["jobs"]]
    if not all(os.path.isfile(f) for f in files):
        pytest.skip(f"the campaign's job outputs are not in {folder}")
    again = en.ensemble_record(en.load_campaign(files))
    assert json.loads(json.dumps(again)) == shipped


def test_documented_campaign_command_runs_on_the_fixture(tmp_path):
    """docs/closures.md: ``python scripts/make_default_closures.py --campaign
    benchmarks/results/bd_jamming`` — here on the fixture, into a scratch folder."""
    doc = (ROOT / "docs" / "closures.md").read_text()
    assert "python scripts/make_default_closures.py --campaign benchmarks/results/bd_jamming" \
        in doc
    out = tmp_path / "data"
    out.mkdir()
    env = {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg"}
    proc = subprocess.run([sys.executable, "scripts/make_default_closures.py", "--campaign",
                           str(FIXTURE), "--out", str(out), "--no-figures"], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert "jam_s0.1_pe-0.01_N1000_b0a, jam_s0.1_pe-0.01_N1000_b0b" in proc.stdout
    ens = json.loads((out / "bd_jamming_ensemble.json").read_text())
    assert [len(g["runs"]) for g in ens["groups"]] == [4]
    spec = json.loads((out / "default_spec.json").read_text())
    t = ClosureTable.read(out / "default_osmotic_pressure.h5")
    assert spec["default"]["phi_max"] == pytest.approx(
        t.provenance["quasi_static"]["phi_J"], rel=1e-12)
    assert spec["monodisperse"]["phi_max"] == m.PHI_RCP  # no S = 0 data: the fluid set
