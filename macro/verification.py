"""Closure bundles with simple analytic forms, for verification against exact solutions.

They implement the `Closures` contract of closures.bundle (the methods macro uses), so
the solver runs on them unchanged. Dimensionless as in the contract: Π/nkT, κ/η, η_p/η, K.
"""

from __future__ import annotations

from typing import Any

import numpy as np


class LinearClosures:
    """Π linearised in the specific volume e = 1/φ (small-strain consolidation):

        Π̂(φ) ≡ Π/(kT/V_p) = φZ = Π̂₀ + M (1/φ₀ − 1/φ),

    with constant hindrance K, constant bulk viscosity κ/η and zero η_p. In the material
    coordinate the diffusive-flux model (κ = 0) is then exactly the heat equation
    ∂τe = K M ∂ω²e (Terzaghi consolidation), and with κ > 0 the velocity problem at fixed φ has
    constant coefficients (exact exponentials).
    """

    def __init__(self, phi0: float, pi0: float = 1.0, modulus: float = 1.0, K: float = 0.5,
                 kappa: float = 0.0, phi_max: float = 0.64):
        self.phi0, self.pi0, self.M, self.K, self.kappa = phi0, pi0, modulus, K, kappa
        self.phi_max = phi_max

    def _pi_hat(self, phi):
        return self.pi0 + self.M * (1.0 / self.phi0 - 1.0 / phi)

    def osmotic_pressure(self, phi):
        phi = np.asarray(phi, float)
        return self._pi_hat(phi) / phi

    def osmotic_pressure_derivative(self, phi):
        phi = np.asarray(phi, float)
        # Z = Π̂/φ ⇒ Z' = Π̂'/φ − Π̂/φ², Π̂' = M/φ²
        return self.M / phi**3 - self._pi_hat(phi) / phi**2

    def hindrance(self, phi):
        return np.full_like(np.asarray(phi, float), self.K)

    def bulk_viscosity(self, phi, pe):
        return np.full_like(np.asarray(phi, float), self.kappa)

    def bulk_viscosity_single_particle(self, phi):
        phi = np.asarray(phi, float)
        return 4.0 / 3.0 * phi / (1.0 - phi)

    def shear_viscosity(self, phi):
        return np.zeros_like(np.asarray(phi, float))

    def describe(self) -> dict[str, Any]:
        return {"model": "linear-verification", "pi0": self.pi0, "modulus": self.M,
                "K": self.K, "kappa": self.kappa, "phi0": self.phi0, "phi_max": self.phi_max}


def terzaghi_degree(Tv: np.ndarray, terms: int = 400) -> np.ndarray:
    """Degree of consolidation U(T_v) = 1 − (8/π²) Σ exp(−(2i−1)²π²T_v/4)/(2i−1)², one
    drained face (layer thickness = drainage length)."""
    Tv = np.atleast_1d(np.asarray(Tv, float))
    m = 2 * np.arange(1, terms + 1) - 1
    return 1.0 - 8.0 / np.pi**2 * np.sum(
        np.exp(-(m[None, :] ** 2) * np.pi**2 * Tv[:, None] / 4.0) / m[None, :] ** 2, axis=1)
