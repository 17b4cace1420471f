"""Case-building helpers for the macro tests (a unique module name: every test folder has
its own conftest.py, so `from conftest import ...` could pick another part's)."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

WATER = {"solvent_viscosity_Pa_s": 8.9e-4, "temperature_K": 298.15}


def make_case(scene: str, phi0: float = 0.3, a: float = 0.5e-6, H: float = 20e-6,
              cells: int = 60, **blocks) -> dict:
    """A case dict with water at 298 K; ``blocks`` override/add top-level blocks."""
    d = {"scene": scene,
         "suspension": {"particle_radius_m": a, "phi0": phi0, **WATER},
         "geometry": {"height_m": H},
         "numerics": {"cells": cells}}
    for k, v in blocks.items():
        if isinstance(v, dict) and isinstance(d.get(k), dict):
            d[k] = {**d[k], **v}
        else:
            d[k] = v
    return d
