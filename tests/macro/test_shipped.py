"""Every shipped case runs from the command docs/macro.md shows, and the default case's
headline numbers are pinned.

Default tier: the default case (cases/squeeze_filtration.yaml) exactly as documented, its
numbers compared with the pinned ones; every other case through the same command, scaled
down with ``--set`` (a short end, a coarse step tolerance: the command path, the outputs and
the text summary, not the accuracy). Slow tier: every case unmodified, pinned numbers.

Pinned numbers: measured with the shipped closures (``closures.default_closures()``) on the
code of this commit. (The banded solve with Newton in K moved them by 3e-9 relative, the
Newton tolerance: the same fixed point.) The tolerance is 2e-4 relative for each model's
value, the level at which the step-size control's decisions can differ between machines
(time-step error ~1e-4 at ``rtol`` 2e-3), and 3 % of the BV − DF difference itself, which is
what the project exists to compute: a regression in the physics moves them by more.
"""

import json
import math

import h5py
import pytest
from macro_helpers import ROOT

from macro.cli import main

CASES = sorted((ROOT / "cases").glob("*.yaml"))

#: (key, bulk viscosity, diffusive flux): shipped cases with the shipped closures
PINNED = {
    "squeeze_filtration": [("peak_load_Pa", 0.9993288219296128, 1.0095137803041219),
                           ("front_width_m", 6.654415758166883e-06, 6.557872433007894e-06),
                           ("time_to_90pct_final_load_s", 94.34331061955741,
                            94.30311442602296)],
}

#: a short end per case for the scaled-down default-tier runs
SHORT_END = {
    "compaction": "{time_s: 30.0}",
    "compaction_centrifuge": "{time_s: 0.5}",
    "constant_rate_filtration": "{compression_ratio: 0.97}",
    "loaded_consolidation": "{time_s: 30.0}",
    "pressure_filtration": "{time_s: 5.0}",
    "squeeze_filtration_hi": "{compression_ratio: 0.97}",
    "squeeze_filtration_hi_table": "{compression_ratio: 0.97}",
    "squeeze_filtration_hi_project": "{compression_ratio: 0.97}",
    "squeeze_large_particles": "{compression_ratio: 0.97}",
    "squeeze_near_packing": "{compression_ratio: 0.995}",
    "squeeze_ramp_table": "{time_s: 25.0}",
}


def test_every_shipped_case_runs_in_the_default_tier():
    """Each case in cases/ is the default case or has a short end here (so it runs below)."""
    missing = [c.stem for c in CASES if c.stem != "squeeze_filtration" and c.stem not in SHORT_END]
    assert not missing, f"add a short end for {missing} to SHORT_END"


def _run(case, out, *extra, capsys):
    rc = main(["run", str(case), "--out", str(out), "--json", "--no-progress", *extra])
    captured = capsys.readouterr()
    summary = json.loads(captured.out)  # exactly one JSON object
    return rc, summary, captured.err


def _check_outputs(out, summary):
    for name in ("results.h5", "summary.json", "profiles.png", "timeseries.png"):
        assert (out / name).is_file(), name
    assert not list(out.rglob("*.tmp*"))
    with h5py.File(out / "results.h5") as f:
        assert f.attrs["complete"]
        for model in summary["models"]:
            assert f[f"{model}/series/t"].attrs["units"] == "s"
    assert json.loads((out / "summary.json").read_text())["complete"] is True


def _check_pinned(name, summary):
    for key, bv, df in PINNED.get(name, []):
        got_bv = summary["models"]["bulk_viscosity"][key]
        got_df = summary["models"]["diffusive_flux"][key]
        print(f"{name}: {key} BV {got_bv!r} (pinned {bv!r}), DF {got_df!r} (pinned {df!r})")
        assert got_bv == pytest.approx(bv, rel=2e-4)
        assert got_df == pytest.approx(df, rel=2e-4)
        assert got_bv - got_df == pytest.approx(bv - df, rel=0.03)


def test_default_case_from_the_documented_command_and_its_pinned_numbers(tmp_path, capsys):
    """`python -m macro run cases/squeeze_filtration.yaml` as docs/macro.md shows it."""
    case = ROOT / "cases" / "squeeze_filtration.yaml"
    out = tmp_path / "squeeze_filtration"
    rc, summary, err = _run(case, out, capsys=capsys)
    assert rc == 0, err
    assert summary["ok"] is True and summary["complete"] is True
    _check_outputs(out, summary)
    _check_pinned("squeeze_filtration", summary)
    load = summary["differences"]["peak_load_Pa"]
    print(f"default case: peak load BV - DF {load['difference']:.4g} Pa "
          f"({100 * load['relative']:+.3f} %)")
    assert not load["below_noise"]
    # the headline (issue 22): ± its uncertainty (the documented command's default
    # --uncertainty fast), what backs it, and the README's record of it
    h, unc = summary["headline"], summary["uncertainty"]
    print(f"default case headline: {100 * h['relative']:+.4f} % ± {100 * h['uncertainty']:.4f} "
          f"% (closures {100 * unc['parts']['closures']:.4f}, time "
          f"{100 * unc['parts']['time']:.4f}, space {100 * unc['parts']['space']:.5f} %); "
          f"effect shares {unc['effect_shares']}; {unc['cost']['reruns']} reruns "
          f"{unc['cost']['cpu_s']:.1f} s CPU")
    assert h["name"] == "peak_load_Pa" and h["relative"] == load["relative"]
    assert h["resolved"] and h["predicted"] < 0 and h["relative"] < 0
    assert unc["effect_shares"]["extrapolation"] > 0.1
    assert any("extrapolated closure values carry" in w for w in summary["warnings"])
    record = {r["case"]: r for r in json.loads(
        (ROOT / "benchmarks" / "results" / "macro_headlines.json").read_text())["records"]}
    rec = record["squeeze_filtration"]["headline"]
    assert h["relative"] == pytest.approx(rec["relative"], rel=0.03)
    assert h["uncertainty"] == pytest.approx(rec["uncertainty"], rel=0.05)


@pytest.mark.parametrize("case", [c for c in CASES if c.stem in SHORT_END],
                         ids=lambda c: c.stem)
def test_shipped_case_runs_from_the_documented_command(case, tmp_path, capsys):
    """The documented command, scaled down: --set end=<short>, a coarse rtol, 3 outputs. The
    text summary (the formatting that crashed on a missing cake height) is produced too."""
    from macro.output import human_summary

    out = tmp_path / case.stem
    rc, summary, err = _run(case, out, "--set", f"end={SHORT_END[case.stem]}",
                            "--set", "numerics.rtol=0.02", "--set", "numerics.n_outputs=3",
                            "--set", "numerics.time_error_tolerance=1.0", capsys=capsys)
    assert rc == 0, err
    assert summary["ok"] is True
    _check_outputs(out, summary)
    text = human_summary(summary)
    assert "differences (bulk viscosity - diffusive flux)" in text
    for m in summary["models"].values():
        assert m["mass_balance_error"] < 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.stem)
def test_shipped_case_unmodified(case, tmp_path, capsys):
    """Every shipped case exactly as documented (minutes each on a loaded machine)."""
    out = tmp_path / case.stem
    rc, summary, err = _run(case, out, capsys=capsys)
    assert rc == 0, err
    _check_outputs(out, summary)
    _check_pinned(case.stem, summary)
    for m in summary["models"].values():
        assert m["time_error"]["estimate"] < m["time_error"]["tolerance"]
        assert math.isfinite(m["max_phi"]) and m["max_phi"] < 0.64
