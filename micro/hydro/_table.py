"""Loading of the packaged two-sphere tables (written by :mod:`micro.hydro._generate`)."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

DEFAULT_PATH = Path(__file__).parent / "data" / "two_sphere_tables.npz"


@dataclass(frozen=True)
class Table:
    """Arrays of a table file (see :mod:`micro.hydro._generate` for their meaning)."""

    path: str
    u0: float
    h: float
    vals: np.ndarray
    ders: np.ndarray
    lub: np.ndarray
    lub_t: np.ndarray
    s_max: float
    xi_min: float
    far_A: np.ndarray
    far_M: np.ndarray
    far_E: np.ndarray
    far_xa: np.ndarray
    far_y: np.ndarray
    far_w: np.ndarray
    meta: dict
    _vals_t: np.ndarray | None = None  # point-major copies for the kernel
    _ders_t: np.ndarray | None = None

    def kernel_args(self) -> tuple:
        return (self.u0, self.h, self._vals_t, self._ders_t, self.lub, self.lub_t, self.s_max,
                self.xi_min, self.far_A, self.far_M, self.far_E, self.far_xa, self.far_y,
                self.far_w)


@lru_cache(maxsize=4)
def load_table(path: str | os.PathLike | None = None) -> Table:
    """Load (and cache) a table file; default: the packaged ``data/two_sphere_tables.npz``."""
    p = Path(path) if path is not None else DEFAULT_PATH
    if not p.exists():
        raise FileNotFoundError(
            f"two-sphere table {p} not found; generate it with "
            "`python scripts/make_hydro_tables.py` or `python -m micro hydro table --out FILE`")
    with np.load(p, allow_pickle=False) as z:
        def arr(k):
            a = np.ascontiguousarray(z[k], dtype=float)
            a.setflags(write=False)
            return a

        vals, ders = arr("vals"), arr("ders")
        return Table(path=str(p), u0=float(z["u0"]), h=float(z["h"]), vals=vals,
                     ders=ders, lub=arr("lub"), lub_t=arr("lub_t"),
                     s_max=float(z["s_max"]), xi_min=float(z["xi_min"]), far_A=arr("far_A"),
                     far_M=arr("far_M"), far_E=arr("far_E"), far_xa=arr("far_xa"),
                     far_y=arr("far_y"), far_w=arr("far_w"), meta=json.loads(str(z["meta"])),
                     _vals_t=np.ascontiguousarray(vals.T), _ders_t=np.ascontiguousarray(ders.T))
