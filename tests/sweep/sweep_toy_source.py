"""A tiny, fast sweep source for runner tests (resume, corruption, failures, executors).

The value at (φ, Pe) is the mean of ``runs`` draws of ``φ·Pe + ε`` (ε standard normal) from the
point's own seed, with its standard error; ``fail_pe`` lists Pe values whose points raise, and
``sleep_s`` slows every point so that a sweep can be interrupted part-way.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from micro.sweep import SweepSource


class ToySource(SweepSource):
    name = "toy"
    model_version = "toy-1"
    ref = "sweep_toy_source:TOY"

    def validate_grid(self, grid, chk):
        g = chk.mapping(grid, "grid", required=("phi", "pe"))
        if g is None:
            return None
        out = {}
        for k in ("phi", "pe"):
            if k in g:
                v = chk.axis(g[k], f"grid.{k}")
                if v is not None:
                    out[k] = v
        return out if len(out) == 2 else None

    def validate_numerics(self, numerics, chk):
        m = chk.mapping(numerics, "numerics", required=("runs",),
                        optional=("sleep_s", "fail_pe"))
        if m is None:
            return None
        out = {"runs": chk.number(m.get("runs"), "numerics.runs", lo=2, integer=True),
               "sleep_s": chk.number(m.get("sleep_s", 0.0), "numerics.sleep_s", lo=0.0),
               "fail_pe": [float(x) for x in m.get("fail_pe", [])]}
        return None if out["runs"] is None or out["sleep_s"] is None else out

    def point_params(self, spec):
        for phi in spec.grid["phi"]:
            for pe in spec.grid["pe"]:
                yield {"phi": phi, "pe": pe}

    def compute(self, params: dict[str, Any], numerics: dict[str, Any], seed: int):
        time.sleep(numerics["sleep_s"])
        if params["pe"] in numerics["fail_pe"]:
            raise RuntimeError(f"injected failure at pe={params['pe']}")
        x = params["phi"] * params["pe"] + np.random.default_rng(seed).standard_normal(
            numerics["runs"])
        return {"value": float(x.mean()), "value_err": float(x.std(ddof=1) / np.sqrt(x.size))}

    def assemble(self, spec, records):
        from micro.sweep import point_key
        phi, pe = np.asarray(spec.grid["phi"]), np.asarray(spec.grid["pe"])
        v = np.full((phi.size, pe.size), np.nan)
        e = np.full_like(v, np.nan)
        for i, a in enumerate(phi):
            for j, b in enumerate(pe):
                r = records.get(point_key(self.name, {"phi": float(a), "pe": float(b)},
                                          spec.numerics, self.model_version))
                if r is not None:
                    v[i, j], e[i, j] = r["value"], r["value_err"]
        return {"axes": {"phi": phi, "pe": pe}, "values": {"value": v},
                "errors": {"value": e}, "valid": np.isfinite(v), "source": "analytic",
                "normalization": "toy: phi*pe + N(0,1) noise"}


TOY = ToySource()
