"""The package command lines as a user types them: dispatch, and negative Péclet numbers."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("pe", ["-1e4", "-1e-5", "-0.5"])
def test_micro_dilute_accepts_negative_pe_in_any_notation(pe):
    out = _run("-m", "micro", "dilute", "steady", "--hydrodynamics", "none", "--pe", pe,
               "--json")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result["pe"] == float(pe)
    # no HI: κᴾ = −3 f(2) lies between its limits 4 (Pe → −∞) and 12 (Pe → 0)
    assert 4.0 < result["kappa_P"] < 12.0


def test_console_dispatch_reaches_every_package():
    from bulkvisc_cli import main

    assert main(["closures", "eval", "--model", "happel", "--phi", "0.2"]) == 0
    assert main(["micro", "--help"]) == 0
    assert main(["nope"]) == 2
    out = _run("-m", "macro", "validate", str(ROOT / "cases" / "squeeze_filtration.yaml"),
               "--json")
    assert out.returncode == 0 and json.loads(out.stdout)
