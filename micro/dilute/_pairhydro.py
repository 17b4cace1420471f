"""Pair hydrodynamics seen by the dilute solvers: G(s), W(s), Π(s) and the prefactor b̂.

The Smoluchowski operator needs only three scalar functions of s = r·b̂ (r scaled by b):

* G(s) = x^a_11 − x^a_12, radial relative mobility (relative diffusivity 2D·G);
* W(s), the relative velocity of two force-free spheres in uniform expansion,
  (U₂ − U₁)·d = (Ė r/3) W(s); the thesis's disturbance velocity is v′ = ρ (W − 1) with ρ = r/b
  (so r + v′ = ρW and 2 + v′(2b̂) = 2W(2b̂));
* Π(s), the pressure moment of a force-free sphere of the pair in expansion,
  ∫_{S₁} p dS = ηa²Ė Π(s) (notes §6: Π = T11 + T12 + G (P11 − P12)²/(18π)).

Without hydrodynamic interactions G = W = 1, Π = 0 and the sphere radius is b (a = b).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["PairHydro", "pair_hydro", "HYDRO_MODES"]

HYDRO_MODES = ("full", "none")


@dataclass(frozen=True)
class PairHydro:
    """Evaluator of G, W, Π at scaled separations ρ = r/b (ρ ≥ 2).

    Attributes
    ----------
    mode : "full" or "none"
    bhat : float
        b/a used to map ρ → s = b̂ρ (``inf`` for ``mode="none"``).
    prefactor_bhat : float
        The b̂ in the coefficient prefactors (κᴾ ∝ 1/b̂, κᴮ ∝ 1/b̂, κᴱ ∝ 1/b̂³); 1 without HI,
        where a = b and D = kT/6πηb.
    """

    mode: str
    bhat: float

    @property
    def prefactor_bhat(self) -> float:
        return 1.0 if self.mode == "none" else float(self.bhat)

    def evaluate(self, rho: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return (G, W, Π) at ρ (array)."""
        rho = np.asarray(rho, dtype=float)
        if self.mode == "none":
            one = np.ones_like(rho)
            return one, one.copy(), np.zeros_like(rho)
        return _full_hydro(rho * self.bhat)


def _full_hydro(s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    try:
        from micro.hydro import two_sphere_functions
    except ImportError as exc:  # pragma: no cover - depends on the parallel hydro work
        raise RuntimeError(
            "hydrodynamics='full' needs micro.hydro.two_sphere_functions, which is not "
            "importable yet; use hydrodynamics='none'") from exc
    fn = two_sphere_functions(s, derivatives=False)
    G = np.asarray(fn.G, dtype=float)
    W = np.asarray(fn.W, dtype=float)
    Pi = _expansion_pressure_moment(fn, G)
    return G, W, Pi


def _expansion_pressure_moment(fn, G):
    for name in ("expansion_pressure", "pressure_moment_expansion", "Pi", "PI"):
        if hasattr(fn, name):
            return np.asarray(getattr(fn, name), dtype=float)
    raise RuntimeError("micro.hydro result has no expansion pressure moment attribute")


def pair_hydro(hydrodynamics: str, bhat: float | None) -> PairHydro:
    """Validate the (hydrodynamics, bhat) pair and build the evaluator."""
    if hydrodynamics not in HYDRO_MODES:
        raise ValueError(f"hydrodynamics must be one of {HYDRO_MODES} (got {hydrodynamics!r})")
    if hydrodynamics == "none":
        return PairHydro("none", float("inf"))
    if bhat is None:
        raise ValueError("bhat is required with hydrodynamics='full' (allowed 1 + 1e-9 .. 1e7)")
    bhat = float(bhat)
    if not (np.isfinite(bhat) and 1.0 + 1e-9 <= bhat <= 1e7):
        raise ValueError(f"bhat must satisfy 1 + 1e-9 <= bhat <= 1e7 (got {bhat!r})")
    return PairHydro("full", bhat)
