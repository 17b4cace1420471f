"""Pair hydrodynamics seen by the dilute solvers: G(s), W(s), Π(s) and the prefactor b̂.

The Smoluchowski operator needs only three scalar functions of s = r·b̂ (r scaled by b):

* G(s) = x^a_11 − x^a_12, radial relative mobility (relative diffusivity 2D·G);
* W(s), the relative velocity of two force-free spheres in uniform expansion,
  (U₂ − U₁)·d = (Ė r/3) W(s); the thesis's disturbance velocity is v′ = ρ (W − 1) with ρ = r/b
  (so r + v′ = ρW and 2 + v′(2b̂) = 2W(2b̂));
* Π(s), the pressure moment of a force-free sphere of the pair in expansion,
  ∫_{S₁} p dS = ηa²Ė Π(s) (notes §6: Π = T11 + T12 + G (P11 − P12)²/(18π)); in micro.hydro's
  normalisation (4πa X^P = ∫p dS/(ηU), trace = η(8π/3)a³Ė[2 + T11Q + T12Q] for held spheres)
  Π = −(8π/3)[T11Q + T12Q − (1/3) G (X11P − X12P)²] — the bracket is exactly the integrand
  (T^Q_12 + T^Q_22)′ − ¼ b̂ (X^P_22 − X^P_21) v′ of eq. 2.38 (its 1/ξ and ln ξ singularities
  cancel), so κᴱ below coincides with the thesis's κᴱ.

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
        d = self.evaluate_all(rho)
        return d["G"], d["W"], d["Pi"]

    def evaluate_all(self, rho: np.ndarray) -> dict[str, np.ndarray]:
        """G, W, Π, the divergence density w = (1/ρ²)(ρ²v′)′ (``W_thesis``, eq. 3.35) and the
        literal eq.-2.38 kernel ``XPxa_self`` = X11P x11a + X12P x12a at ρ."""
        rho = np.asarray(rho, dtype=float)
        if self.mode == "none":
            one = np.ones_like(rho)
            zero = np.zeros_like(rho)
            return {"G": one, "W": one.copy(), "Wm1": zero.copy(), "Pi": zero,
                    "W_thesis": zero.copy(), "XPxa_self": zero.copy()}
        return _full_hydro(rho * self.bhat)


def _full_hydro(s: np.ndarray) -> dict[str, np.ndarray]:
    try:
        from micro.hydro import two_sphere_functions
    except ImportError as exc:  # pragma: no cover - depends on the parallel hydro work
        raise RuntimeError(
            "hydrodynamics='full' needs micro.hydro.two_sphere_functions, which is not "
            "importable; use hydrodynamics='none'") from exc
    names = ("G", "X11P", "X12P", "T11Q", "T12Q", "W", "W_minus_1", "W_thesis", "XPxa_self")
    try:
        fn = two_sphere_functions(s, names=names)
    except FileNotFoundError as exc:  # pragma: no cover - table not generated yet
        raise RuntimeError(f"micro.hydro table missing: {exc}") from exc
    G = np.asarray(fn.G, dtype=float)
    dxp = np.asarray(fn.X11P, dtype=float) - np.asarray(fn.X12P, dtype=float)
    tq = np.asarray(fn.T11Q, dtype=float) + np.asarray(fn.T12Q, dtype=float)
    with np.errstate(invalid="ignore"):
        bracket = tq - G * dxp * dxp / 3.0
    Pi = -(8.0 * np.pi / 3.0) * bracket
    # W − 1 and W_thesis = 3(W − 1) + s W′ come from micro.hydro directly: it evaluates them
    # without the cancellation of W ≈ 1 (far-field series above s = 20), which is what the
    # flux ρ²v′ = ρ³(W − 1) needs
    return {"G": G, "W": np.asarray(fn.W, dtype=float),
            "Wm1": np.asarray(fn.W_minus_1, dtype=float), "Pi": Pi,
            "W_thesis": np.asarray(fn.W_thesis, dtype=float),
            "XPxa_self": np.asarray(fn.XPxa_self, dtype=float)}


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
