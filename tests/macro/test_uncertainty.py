"""The headline's uncertainty (macro.uncertainty) and what backs the closures a run used
(macro.backing).

The propagated closure uncertainty is checked against an independent path: the same
perturbations written into closure *files* (κ + w_b σ_λ at the table's nodes), a bundle
built from them by ``closures.Closures.from_spec`` and the case rerun from scratch with its
own step control (benchmarks/macro_uncertainty.py). Tolerance 20 % per dominant band (one
that carries ≥ 5 % of the propagated variance) and for
the total (issue 22). The brute-force runs use rtol 2e-5: at the default rtol their step
decisions differ from the base run's and add noise of the size of the time error (1.5e-5 in
r on this case) to band effects of 3e-6–2e-5; the propagated values do not move with rtol
(they replay the base run's steps): −3.14e-6, −3.06e-6, −3.05e-6 for the φ = 0.3 band at
rtol 2e-3, 2e-4, 2e-5.
"""

import importlib.util
import json
import math

import numpy as np
import pytest
from macro_helpers import ROOT, make_case

from macro import load_case, run_case
from macro.backing import backed_by, closures_used, derived_backed_by
from macro.uncertainty import Band, ErrorField, bands_for

SMALL = {"numerics.cells": 48, "geometry.height_m": 20e-6, "numerics.grading": 8.0,
         "end": {"compression_ratio": 0.8}}


def _bench():
    spec = importlib.util.spec_from_file_location(
        "macro_uncertainty_bench", ROOT / "benchmarks" / "macro_uncertainty.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_propagated_closure_uncertainty_agrees_with_brute_force_tables():
    res = _bench().compare(str(ROOT / "cases" / "squeeze_filtration.yaml"), 0, 1, "fast",
                           overrides={**SMALL, "numerics.rtol": 2e-5})
    # each band that carries >= 5 % of the propagated variance within 20 %. (The φ = 0.5 band
    # carries 1.7 %: its sensitivity, 3e-6, comes from the cake's κ at φ ≈ 0.52 and
    # |Pe| ≲ 1e-3, 12 ± 23 since the measured equilibrium fluid, where a +1σ change is 2× κ:
    # the file perturbation, interpolated in log κ, and the solver's additive one differ
    # beyond linear order there; measured −3.9e-7 against +3.2e-6 on today's bundle. This
    # test passed while that κ was 49 ± 17.)
    total = sum(b["propagated"] ** 2 for b in res["per_band"])
    for b in res["per_band"]:
        share = b["propagated"] ** 2 / total
        print(f"\nband phi {b['phi']:.2f}: propagated {b['propagated']:+.3e}, brute force "
              f"{b['brute_force']:+.3e} (ratio {b['ratio']:.3f}, variance share {share:.3f})")
        if share >= 0.05:
            assert 0.8 <= b["ratio"] <= 1.2
    print(f"total: propagated {res['total']['propagated']:.3e}, brute force "
          f"{res['total']['brute_force']:.3e}")
    assert 0.8 <= res["total"]["ratio"] <= 1.2


def test_bands_are_a_partition_of_unity_over_the_visited_phi():
    phi = np.linspace(0.31, 0.62, 200)
    bands = bands_for(phi, np.ones_like(phi), 0.1)
    assert [b.centre for b in bands] == pytest.approx([0.3, 0.4, 0.5, 0.6, 0.7])
    total = sum(b.weight(phi) for b in bands)
    assert np.allclose(total, 1.0)
    # a band without weight is left out (its sensitivity is not worth a rerun)
    w = np.where(phi < 0.5, 1.0, 0.0)
    assert 0.7 not in [b.centre for b in bands_for(phi, w, 0.1)]


def test_error_field_reproduces_the_tables_errors():
    """σ_λ of the field (bilinear on its grid) against closures.evaluate at random points:
    95 % within 2.5 %, all within 10 % (the worst, 5.7 %, next to a kink of the table's error
    between two grid nodes: φ = 0.52, the last measured κ₀, and, since the cake closures, the
    data ramp 0.50-0.52 and the glass join 0.56-0.58, whose kinks the bilinear field rounds
    off: 95 % at 1.8 %; before them 0.5 % and 5 %)."""
    from closures import default_closures

    case = load_case(make_case("squeeze_filtration", piston={"speed_m_s": 0.2e-6},
                               end={"compression_ratio": 0.8}))
    cl = default_closures()
    field = ErrorField(cl, case.model, (0.3, 0.6), (-0.1, -1e-6))
    rng = np.random.default_rng(3)
    phi = rng.uniform(0.3, 0.6, 200)
    pe = -10 ** rng.uniform(-6, -1, 200)
    _, sk = cl.evaluate("bulk_viscosity", phi, pe)
    _, se = cl.evaluate("shear_viscosity", phi)
    exact = np.sqrt(sk ** 2 + (4 / 3 * se) ** 2)
    got = field.lam(phi, pe)
    d = np.abs(got / exact - 1)
    print(f"\nsigma_lambda: relative difference max {d.max():.2e}, 95 % "
          f"{np.percentile(d, 95):.2e}")
    assert d.max() < 0.10 and np.percentile(d, 95) < 0.025
    assert not field.unquantified.any()


class _EndsBelow:
    """The default closures, but κ refuses φ above ``top`` (a table without a fallback)."""

    def __init__(self, top: float, kappa_errors: bool = True):
        from closures import default_closures

        self.inner, self.top, self.kappa_errors = default_closures(), top, kappa_errors

    def evaluate(self, role, phi, pe=None):
        if role == "bulk_viscosity":
            if np.any(np.asarray(phi) > self.top):
                raise ValueError(f"phi above the table's {self.top}")
            v, e = self.inner.evaluate(role, phi, pe)
            return v, (e if self.kappa_errors else None)
        return self.inner.evaluate(role, phi)


def test_error_field_keeps_a_table_that_ends_below_the_grid():
    """Issue 24 (found by the slow fuzz round): a κ table without a fallback that ends below
    the field's top φ (the grid reaches 1e-3 beyond the visited φ) lost its errors on the
    whole grid, so the thesis-HI-table squeeze reported ±0.76 % instead of ±2.3 %. The rows
    it answers keep the table's errors (the same as the full bundle's there, to 1e-12); the
    rows above are unquantified."""
    from closures import default_closures

    case = load_case(make_case("squeeze_filtration", piston={"speed_m_s": 0.2e-6},
                               end={"compression_ratio": 0.8}))
    full = ErrorField(default_closures(), case.model, (0.3, 0.6), (-0.1, -1e-6))
    cut = ErrorField(_EndsBelow(0.58), case.model, (0.3, 0.6), (-0.1, -1e-6))
    assert cut.has_errors["bulk_viscosity"] is True
    below = cut.phi <= 0.58
    assert below.any() and (~below).any()
    assert np.allclose(cut.sigma_lambda[below], full.sigma_lambda[below], rtol=1e-12, atol=0)
    assert not cut.unquantified[below].any() and cut.unquantified[~below].all()


def test_a_closure_without_errors_is_unquantified_not_zero():
    """A κ closure that gives no error at all (an analytic model) leaves its part unknown:
    every node is unquantified (``unquantified_share`` then says so and a closures_note is
    written), not a zero error."""
    case = load_case(make_case("squeeze_filtration", piston={"speed_m_s": 0.2e-6},
                               end={"compression_ratio": 0.8}))
    field = ErrorField(_EndsBelow(1.0, kappa_errors=False), case.model, (0.3, 0.6),
                       (-0.1, -1e-6))
    assert field.has_errors["bulk_viscosity"] is False
    assert field.unquantified.all() and field.no_errors == ["bulk_viscosity"]


#: the last commit whose shipped default tables are the fluid join (before the cake closures)
FLUID_JOIN_COMMIT = "a9a3d87"


def test_derived_backing_of_the_default_closures(tmp_path):
    """The derivation from the tables' provenance regions (used for a bundle that does not
    answer ``backed_by`` itself): the fluid join records dilute interpolation below φ = 0.05,
    thesis tables to 0.5 (κ) and 0.55 (η_p), the scaled form above; Carnahan–Starling is
    continued above φ = 0.55; Richardson–Zaki is analytic. On the tables of the fluid join
    as built before the cake closures (the shipped default answers ``backed_by`` from its
    maps; its cake provenance has no such regions): the previous shipped tables, from git."""
    import subprocess

    from closures import Closures

    keep = {}
    for name in ("default_bulk_viscosity.h5", "default_shear_viscosity.h5",
                 "default_osmotic_pressure.h5"):
        path = tmp_path / name
        blob = subprocess.run(["git", "-C", str(ROOT), "show", f"{FLUID_JOIN_COMMIT}:closures/"
                               f"data/{name}"], capture_output=True)
        if blob.returncode != 0:
            pytest.skip("the fluid-join tables are not in this checkout's history")
        path.write_bytes(blob.stdout)
        keep[name] = str(path)
    cl = Closures.from_spec({
        "bulk_viscosity": {"table": keep["default_bulk_viscosity.h5"], "quantity": "kappa"},
        "shear_viscosity": {"table": keep["default_shear_viscosity.h5"], "quantity": "eta_p"},
        "osmotic_pressure": {"table": keep["default_osmotic_pressure.h5"], "quantity": "pi"},
        "hindrance": {"model": "richardson-zaki"}, "phi_max": 0.64})
    phi = np.array([0.02, 0.3, 0.45, 0.53, 0.6])
    pe = np.full(phi.size, -1e-3)
    assert list(derived_backed_by(cl, "bulk_viscosity", phi, pe)) == [
        "analytic", "thesis-table", "thesis-table", "extrapolation", "extrapolation"]
    assert list(derived_backed_by(cl, "shear_viscosity", phi)) == [
        "analytic", "thesis-table", "thesis-table", "thesis-table", "extrapolation"]
    assert list(derived_backed_by(cl, "osmotic_pressure", phi)) == [
        "analytic", "analytic", "analytic", "analytic", "extrapolation"]
    assert set(derived_backed_by(cl, "hindrance", phi)) == {"analytic"}


def test_a_bundle_that_answers_backed_by_is_asked():
    class Asked:
        calls = []

        def backed_by(self, role, phi, pe=None):
            self.calls.append((role, pe is None))
            return np.full(np.shape(phi), "simulation")

    b = Asked()
    got = backed_by(b, "bulk_viscosity", np.array([0.3]), np.array([-1.0]))
    assert list(got) == ["simulation"]
    backed_by(b, "hindrance", np.array([0.3]), np.array([-1.0]))
    assert b.calls == [("bulk_viscosity", False), ("hindrance", True)]


def test_run_json_carries_headline_closures_used_and_uncertainty(tmp_path, capsys):
    """The CLI contract of issue 22 on a scaled-down default case: `--json` stdout and
    summary.json carry ``headline`` (name, both values, difference, relative, uncertainty
    of relative, predicted with the same sign convention) and ``closures_used`` per role
    (``backed_by`` shares summing to 1, ``phi_range``, ``pe_range``); the text summary
    starts with the headline and its uncertainty."""
    from macro.cli import main
    from macro.output import human_summary

    sets = [x for k, v in SMALL.items() for x in ("--set", f"{k}={json.dumps(v)}")]
    rc = main(["run", str(ROOT / "cases" / "squeeze_filtration.yaml"), "--out",
               str(tmp_path / "o"), "--json", "--no-progress", *sets])
    out = capsys.readouterr().out
    assert rc == 0
    s = json.loads(out)
    assert s == {**json.loads((tmp_path / "o" / "summary.json").read_text()),
                 "ok": True, "output_dir": s["output_dir"]}
    h = s["headline"]
    assert set(h) >= {"name", "bulk_viscosity", "diffusive_flux", "difference", "relative",
                      "uncertainty", "predicted"}
    assert h["name"] == "peak_load_Pa"
    assert h["relative"] == pytest.approx(h["bulk_viscosity"] / h["diffusive_flux"] - 1)
    assert h["uncertainty"] > 0 and h["uncertainty"] == s["uncertainty"]["relative"]
    assert h["predicted"] < 0 and h["relative"] < 0  # the same sign convention
    parts = s["uncertainty"]["parts"]
    assert h["uncertainty"] == pytest.approx(math.sqrt(sum(v * v for v in parts.values())))
    for role in ("bulk_viscosity", "shear_viscosity", "osmotic_pressure", "hindrance"):
        u = s["closures_used"][role]
        assert sum(u["backed_by"].values()) == pytest.approx(1.0)
        assert u["phi_range"][0] == pytest.approx(0.3, abs=1e-9)
    assert s["closures_used"]["bulk_viscosity"]["pe_range"][0] < 0
    assert {"peclet_scene", "delta_over_ell", "peclet_local_range"} <= set(
        s["dimensionless_groups"])
    text = human_summary(s).splitlines()
    assert text[0].startswith("headline: peak load on the moving filter")
    assert "±" in text[1] and "closures ±" in text[1] and "predicted" in text[1]


def test_effect_share_falls_back_to_a_smaller_step_where_the_replay_fails(tmp_path, capsys,
                                                                        monkeypatch):
    """Where the replay with one category's λ scaled by 1 + 0.1 fails at the run's fixed steps
    (it did for the simulation-backed cake on the default case), the share is measured with
    h = 0.025 instead and recorded in ``effect_shares_steps``; the shares still sum to 1 and
    agree with the h = 0.1 ones of an unperturbed run to first order (5 % of the largest, the
    O(h) difference of two forward steps). Where every step fails, the shares are unknown and
    the note names the steps tried."""
    from macro import uncertainty as mu
    from macro.cli import main
    from macro.errors import RunFailed

    sets = [x for k, v in SMALL.items() for x in ("--set", f"{k}={json.dumps(v)}")]
    case = str(ROOT / "cases" / "squeeze_filtration.yaml")

    def run(out):
        rc = main(["run", case, "--out", str(tmp_path / out), "--json", "--no-progress",
                   *sets])
        assert rc == 0
        return json.loads(capsys.readouterr().out)["uncertainty"]

    ref = run("ref")
    assert ref["effect_shares"] and "effect_shares_steps" not in ref
    victim = max(ref["effect_shares"], key=ref["effect_shares"].get)
    real = mu._Reruns.replay

    def flaky(self, name, scene=None, perturbation=None):
        if isinstance(perturbation, mu.CategoryScaling) and \
                perturbation.category == victim and perturbation.step == mu.CATEGORY_STEP:
            raise RunFailed("Newton/Picard not converged (injected)")
        return real(self, name, scene=scene, perturbation=perturbation)

    monkeypatch.setattr(mu._Reruns, "replay", flaky)
    got = run("fallback")
    assert got["effect_shares_steps"][victim] == pytest.approx(mu.CATEGORY_STEP / 4)
    assert sum(got["effect_shares"].values()) == pytest.approx(1.0)
    for cat, share in ref["effect_shares"].items():
        assert got["effect_shares"][cat] == pytest.approx(share, abs=0.05 * max(
            ref["effect_shares"].values())), cat

    def broken(self, name, scene=None, perturbation=None):
        if isinstance(perturbation, mu.CategoryScaling) and perturbation.category == victim:
            raise RunFailed("Newton/Picard not converged (injected)")
        return real(self, name, scene=scene, perturbation=perturbation)

    monkeypatch.setattr(mu._Reruns, "replay", broken)
    none = run("none")
    assert none["effect_shares"] == {}
    assert "h = 0.1, 0.025, -0.025" in none["effect_shares_note"]


@pytest.mark.parametrize("model", [{"bulk_viscosity": False, "deviatoric_viscosity": False},
                                   {"baseline": False}], ids=["df-only", "bv-only"])
def test_uncertainty_without_both_models_is_not_estimated(model):
    d = make_case("squeeze_filtration", cells=40, piston={"speed_m_s": 0.2e-6},
                  end={"compression_ratio": 0.9}, model=model)
    r = run_case(load_case(d), progress=False, uncertainty="fast")
    assert r.uncertainty is None
    assert r.headline["relative"] is None and r.headline["uncertainty"] is None
    if "baseline" in model:
        assert r.closures_used["bulk_viscosity"]["backed_by"]
    else:
        assert r.closures_used == {}


def test_closures_used_weights_where_the_stress_acted():
    """The shares are of ∫|λ_r ∂z u_p| dz dt: a run whose compression stays below φ = 0.5
    is backed by the thesis tables only; the total weight of κ equals the sum over the
    recorded steps (the histogram loses nothing)."""
    d = make_case("squeeze_filtration", cells=40, piston={"speed_m_s": 0.2e-6},
                  end={"compression_ratio": 0.9})
    r = run_case(load_case(d), progress=False)
    w = r.models["bulk_viscosity"].stress_weights
    used = closures_used(r.models["bulk_viscosity"] and load_case(d).closures, w,
                         r.case.model)
    assert used["bulk_viscosity"]["backed_by"] == {"thesis-table": 1.0}
    assert used["bulk_viscosity"]["phi_range"][1] < 0.5
    cells_w, _, _ = w.cells("bulk_viscosity")
    assert float(np.sum(cells_w)) == pytest.approx(w.total("bulk_viscosity"))
    assert Band(0.4, 0.1).weight(np.array([0.4]))[0] == 1.0


def test_an_unknown_uncertainty_mode_is_refused_before_computing(tmp_path, capsys):
    from macro.cli import main

    d = load_case(make_case("squeeze_filtration", cells=40, piston={"speed_m_s": 0.2e-6},
                            end={"compression_ratio": 0.9}))
    with pytest.raises(ValueError, match="uncertainty='most'; choose one of off, fast, full"):
        run_case(d, progress=False, uncertainty="most")
    rc = main(["run", str(ROOT / "cases" / "squeeze_filtration.yaml"), "--uncertainty", "most",
               "--out", str(tmp_path / "o")])
    assert rc == 2 and "--uncertainty: invalid choice: 'most'" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
