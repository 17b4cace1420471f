"""Cake closures (φ 0.5 → jamming) from the BD compression ensemble (issue 20 item 4).

Two objects, each built from the smooth branches Z_k(φ) of the measured compression rates
Pe_k (:func:`closures.ensemble.fit_branch`; k = 1 the slowest):

:class:`QuasiStaticPressure` — Π₀(φ)
    The quasi-static limit. Below the glass the slow compressions follow the equilibrium
    equation of state of the mixture (BMCSL; Carnahan–Starling for equal spheres; checked by
    ``tests/closures/test_cake.py`` on the campaign's slowest rate after the step bias); above
    it Π depends on the rate and diverges at φ_J(Pe), which rises as the compression slows
    (S = 0.1: 0.591 at Pe = −1, 0.635 at −0.1, 0.650 at −1e-2, 0.655 at −1e-3). Π₀ is the
    equation of state up to φ_a and the slowest rate's branch Z₁ above φ_b, joined by a C²
    blend (quintic smoothstep w(φ), so Π₀ and its slope dΠ₀/dφ — the compressibility the
    macro model's diffusive flux uses — are continuous):

        Π₀ = (1 − w) Π_EOS + w Z₁,      w = 0 below φ_a, 1 above φ_b.

    Its divergence is Z₁'s, at φ_J of the slowest rate: the ``phi_max`` of the bundle. Errors:
    w·(Z₁'s error ⊕ the step-bias systematic (k(φ) ± σ_k,
    :class:`closures.ensemble.StepBias`) ⊕, beyond the slowest rate's last bin, the spread
    of its divergence |Δφ_J|/(φ_J − φ), Δφ_J the difference between the fitted form's φ_J
    and the realisations' free-volume fits on Z ≥ 30).

:class:`CakeBulkViscosity` — κ(φ, Pe) for φ ≥ φ_c (0.5)
    κ = prior × a correction factor through anchors at the simulated rates. The prior is the
    fluid join (:func:`closures.join.build_nohi_kappa`: Table 5.6 at Pe → 0, BD and Table 6.3
    at high rate, the scaled form above φ = 0.52) at a φ' stretched above
    :data:`PHI_STRETCH` so that its divergence (0.64 in the join) sits at φ_J; its error is the
    join's ⊕ ``prior_rel``·value, ``prior_rel`` the measured RMS relative difference between
    the campaign's excess and the join at φ = 0.45 – 0.50 (ramped in over φ_c … φ_c + 0.02).
    The anchor of rate k at each φ node is the inverse-variance mean of the prior and the data

        κ_k(φ) = (3/4)φ [Z_k(φ) − Π₀(φ)]/|Pe_k|

    (thesis eq. 6.7, ARCHITECTURE §2; Pe < 0 in compression, on the volume-equivalent radius,
    :mod:`closures.ensemble`; Z_k beyond its own φ_J held at a cap,
    :meth:`CakeBulkViscosity.z_rate`), the error scaled by the Birge ratio where they
    disagree. The data weight ramps in over φ_c … φ_c + 0.02 (the table equals the join at φ_c
    in value and slope) and, for the slowest rate, falls as (1 − w)²: where Π₀ *is* that
    rate's pressure its excess is zero by construction and measures nothing, so there (the
    glass) κ at the slowest rate and below is the prior, an extrapolation. The data of faster
    rates carry an extra error w·κ_prior(Pe₁)|Pe₁|/|Pe_k|, the slowest rate's own viscous
    pressure that Π₀ contains. So at moderate φ and small |Pe|, where the excess (a fraction
    of a per cent of Π at |Pe| ≤ 1e-2 in the glass) is below the resolution, κ is the prior;
    where the excess is resolved the data carry it. In Pe, ln(anchor/prior) is interpolated
    between the anchors (PCHIP in ln|Pe|), faded below the slowest with the join's crossover
    shape (Pe → 0 is the prior's linear response) and held above the fastest.
    κ is stored as at least :data:`KAPPA_FLOOR`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.interpolate import PchipInterpolator

from closures import join as jn
from closures import models as m
from closures.backing import Backer
from closures.ensemble import Branch, Group, StepBias, fit_branch
from closures.errors import ClosureInputError

__all__ = ["smoothstep", "EquationOfState", "QuasiStaticPressure", "CakeBulkViscosity",
           "CakeSet", "build_cake", "KAPPA_FLOOR", "Z_CAP", "PHI_C"]

#: where the cake construction starts (below: the fluid closures, unchanged)
PHI_C = 0.50
#: the blend of Π₀ from the equilibrium EOS to the slowest compression: around the colloidal
#: glass transition φ_g ≈ 0.58 (Pusey & van Megen 1987), the densest φ with an equilibrium
#: fluid to be the quasi-static limit (module docstring)
PHI_A, PHI_B = 0.56, 0.58
#: width of the ramp in which the campaign's data enter the κ anchors
DATA_RAMP = 0.02
#: realisations the Π₀ rate needs at the least (its glass EOS is every rate's reference):
#: with two, the N = 500 realisations at Pe = −1e-4 looked 0.4–1.7 % off the equation of
#: state below the glass (up to 3.3σ of their own scatter, which one degree of freedom per bin
#: underestimates); the offset turned out to be the constant step-bias k and BMCSL, both since
#: measured (closures.ensemble.StepBias, EquationOfState), but two realisations are too few
#: to tell such a systematic from scatter
MIN_PI0_RUNS = 4
#: the equilibrium EOS of the S = 0.1 mixture (uniform diameters) measured by the project's BD
#: where the dense fluid leaves BMCSL: (φ, Z₀/Z_BMCSL − 1, standard error), Z₀ the Δτ → 0
#: pressure of :func:`closures.ensemble.fit_step_bias` over runs at four steps from one state,
#: two independent states per φ pooled by :func:`closures.ensemble.pool_states`
#: (benchmarks/results/bd_dense_eos/ and bd_dense_eos_repeat/: N = 1000, τ = 40 per step, 50 τ
#: equilibrated; ``tests/closures/test_cake.py`` refits them from those files). At φ ≤ 0.5
#: the project's BD agrees with BMCSL (docs/bd.md: φ 0.3, 0.4, 0.5 at S = 0.1 and 0.2; at
#: 0.5, S = 0.1, +0.03 ± 0.67 % by the same fit), so δ = 0 there.
EOS_CORRECTION_NODES: dict[float, tuple[tuple[float, float, float], ...]] = {
    0.1: ((0.52, 0.0002, 0.0014),
          (0.54, 0.0076, 0.0036),
          (0.56, 0.0115, 0.0027)),
}
#: the correction's form, δ = a·(φ − φ₀)^p above φ₀ (0 below: BMCSL verified there); p = 2
#: keeps Z and dZ/dφ continuous at φ₀
EOS_CORRECTION_PHI0, EOS_CORRECTION_POWER = 0.50, 2
#: smallest stored κ/η (module docstring)
KAPPA_FLOOR = 1e-6
#: the join's relative error as a prior when no overlap with the data measures it
PRIOR_REL_DEFAULT = 0.5
#: a rate's Z beyond its own φ_J is held near this cap (compressions at that rate cannot get
#: there; the table stays finite and stiff)
Z_CAP = 1e7


@dataclass(frozen=True)
class EquationOfState:
    """The equilibrium fluid's Z(φ) below the glass: BMCSL (Carnahan–Starling for S = 0) times
    1 + δ(φ), δ = a·(φ − φ₀)², φ₀ = 0.50, fitted (weighted least squares; the error of a
    scaled by the Birge ratio when χ²/dof > 1) to the project's equilibrium BD where it is
    measured (:data:`EOS_CORRECTION_NODES`, S = 0.1); δ = 0 below φ₀ and for other S (BMCSL
    as printed). Z and dZ/dφ are continuous at φ₀. Its error is at least the nodes' own
    (:meth:`correction`). Beyond the last node (0.56) the form is
    continued into the glass blend (:data:`PHI_A` … :data:`PHI_B`), where its weight falls
    to zero.

    Measured (docs/bd.md; two states per φ pooled): δ = +0.02 ± 0.14 %, +0.76 ± 0.36 %,
    +1.15 ± 0.27 % at φ = 0.52, 0.54, 0.56 — the metastable fluid's pressure rising above the
    analytic equation past freezing, as simulations of equal spheres show (Speedy, J. Phys.
    Condens. Matter 9, 8591 (1997); Kolafa, Labík & Malijevský, Phys. Chem. Chem. Phys. 6,
    2335 (2004)). The fit: a = 3.2 ± 0.7, χ² = 1.1 for 2 dof, every node within 0.8σ; p = 1
    leaves 0.52 at 1.9σ (χ² 5.0), p = 3 fits about as well (χ² 1.3) but bends later. (From
    the first state per φ alone, the sixth sitting's nodes: a = 4.2 ± 1.4, χ² 3.8.)"""

    polydispersity: float
    distribution: str

    @property
    def nodes(self) -> tuple[tuple[float, float, float], ...]:
        for s, nodes in EOS_CORRECTION_NODES.items():
            if abs(s - self.polydispersity) < 1e-9 and self.distribution == "uniform":
                return nodes
        return ()

    def fit(self) -> dict[str, float]:
        """a, its error, χ² and dof of δ = a·(φ − φ₀)^p over the nodes (a = 0 without)."""
        if not self.nodes:
            return {"a": 0.0, "a_err": 0.0, "chi2": 0.0, "dof": 0}
        x, d, e = (np.array(c, float) for c in zip(*self.nodes))
        f = np.maximum(x - EOS_CORRECTION_PHI0, 0.0) ** EOS_CORRECTION_POWER
        w = 1.0 / e ** 2
        a = float(np.sum(w * f * d) / np.sum(w * f * f))
        chi2 = float(np.sum(w * (d - a * f) ** 2))
        dof = max(x.size - 1, 1)
        a_err = float(np.sqrt(1.0 / np.sum(w * f * f)) * max(1.0, np.sqrt(chi2 / dof)))
        return {"a": a, "a_err": a_err, "chi2": chi2, "dof": dof}

    def correction(self, phi: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """(δ(φ), its standard error): the larger of the fit's and the nodes' own errors
        interpolated linearly in φ (0 at φ₀, held beyond the last node) — the form pins δ
        to 0 at φ₀, so near φ₀ its own error would be smaller than what was measured."""
        f = self.fit()
        phi = np.asarray(phi, float)
        x = np.maximum(phi - EOS_CORRECTION_PHI0, 0.0) ** EOS_CORRECTION_POWER
        if not self.nodes:
            return f["a"] * x, f["a_err"] * x
        nx = [EOS_CORRECTION_PHI0] + [n[0] for n in self.nodes]
        ne = [0.0] + [n[2] for n in self.nodes]
        return f["a"] * x, np.maximum(f["a_err"] * x, np.interp(phi, nx, ne))

    def __call__(self, phi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Z, standard error) of the equilibrium fluid."""
        z = m.bmcsl_pressure(phi, self.polydispersity, self.distribution)
        d, de = self.correction(phi)
        return z * (1.0 + d), z * de

    def record(self) -> dict[str, Any]:
        return {"base": "carnahan-starling" if self.polydispersity == 0 else "bmcsl",
                "correction": "Z = Z_base (1 + delta), delta = a (phi - phi0)^p above phi0",
                "phi0": EOS_CORRECTION_PHI0, "p": EOS_CORRECTION_POWER,
                "nodes_phi_delta_err": [list(n) for n in self.nodes], **self.fit()}


def smoothstep(x: np.ndarray) -> np.ndarray:
    """Quintic smoothstep 6t⁵ − 15t⁴ + 10t³ of t = clip(x, 0, 1): C² at both ends."""
    t = np.clip(np.asarray(x, float), 0.0, 1.0)
    return t * t * t * (t * (6.0 * t - 15.0) + 10.0)


def _branch_label(g: Group) -> str:
    jobs = ", ".join(j["job"] for j in g.jobs)
    return (f"bd_jamming S = {g.polydispersity:g}, Pe = {g.pe:g}, N = {g.n}, "
            f"{len(g.runs)} realisations (jobs {jobs})")


@dataclass
class RateBranches:
    """One rate: its branch at the measured step bias k(φ) and at its bounds k(φ) ± σ_k(φ)."""

    group: Group
    central: Branch
    low: Branch
    high: Branch

    @property
    def pe(self) -> float:
        return self.group.pe_closure

    @property
    def phi_end(self) -> float:
        return self.group.phi_end

    def divergence_spread(self) -> float:
        """|Δφ_J|: fitted form vs the realisations' free-volume fits, ⊕ the fit's own error."""
        local, _, n = self.group.phi_jam()
        d = abs(self.central.phi_jam - local) if n else 0.0
        return float(np.hypot(d, self.central.phi_jam_err))

    def z(self, phi: np.ndarray, branch: Branch | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(Z, statistical error) of the central (or given) branch for φ < its φ_J."""
        return (branch or self.central)(phi)

    @classmethod
    def of(cls, group: Group, phi_lo: float) -> RateBranches:
        return cls(group, *(fit_branch(group, StepBias(shift), phi_lo) for shift in
                            (0.0, -1.0, 1.0)))


class QuasiStaticPressure:
    """Π₀(φ) (module docstring)."""

    def __init__(self, slow: RateBranches, polydispersity: float, distribution: str,
                 phi_a: float, phi_b: float) -> None:
        if not PHI_C <= phi_a < phi_b < slow.central.phi_jam:
            raise ClosureInputError(f"blend {phi_a:g} .. {phi_b:g} must satisfy {PHI_C:g} <= "
                                    f"phi_a < phi_b < phi_J = {slow.central.phi_jam:.4g}")
        self.slow = slow
        self.polydispersity = polydispersity
        self.distribution = distribution
        self.equilibrium = EquationOfState(polydispersity, distribution)
        self.phi_a, self.phi_b = float(phi_a), float(phi_b)

    @property
    def phi_jam(self) -> float:
        return self.slow.central.phi_jam

    def eos(self, phi: np.ndarray) -> np.ndarray:
        """Z of the equilibrium fluid (:class:`EquationOfState`)."""
        return self.equilibrium(phi)[0]

    def weight(self, phi: np.ndarray) -> np.ndarray:
        return smoothstep((np.asarray(phi, float) - self.phi_a) / (self.phi_b - self.phi_a))

    def with_branch(self, phi: np.ndarray, branch: Branch) -> np.ndarray:
        """Π₀ with another branch of the slowest rate (the bias bounds)."""
        phi = np.asarray(phi, float)
        w = self.weight(phi)
        zb = np.where(w > 0, branch(np.where(w > 0, phi, 0.5))[0], 0.0)
        return (1.0 - w) * self.eos(phi) + w * zb

    def __call__(self, phi: Sequence[float] | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Π₀/nkT, standard error) at φ < φ_J."""
        phi = np.asarray(phi, float)
        if np.any(phi >= self.phi_jam):
            raise ClosureInputError(f"phi = {phi.max():g} is at or beyond phi_J = "
                                    f"{self.phi_jam:.5g} of the quasi-static pressure")
        w = self.weight(phi)
        safe = np.where(w > 0, phi, 0.5)
        zb, eb = self.slow.z(safe)
        ze, ee = self.equilibrium(phi)
        val = (1.0 - w) * ze + w * np.where(w > 0, zb, 0.0)
        sys = 0.5 * np.abs(self.slow.z(safe, self.slow.high)[0]
                           - self.slow.z(safe, self.slow.low)[0])
        beyond = phi > self.slow.phi_end
        div = np.where(beyond, zb * self.slow.divergence_spread()
                       / np.maximum(self.phi_jam - phi, 1e-12), 0.0)
        err = w * np.sqrt(eb ** 2 + sys ** 2 + div ** 2)
        return val, np.hypot((1.0 - w) * ee, np.where(w > 0, err, 0.0))

    def phi_at(self, z: float) -> float:
        """φ where Π₀ = z (above φ_b)."""
        from scipy.optimize import brentq

        lo = self.phi_b
        return float(brentq(lambda p: self(np.array([p]))[0][0] - z, lo,
                            self.phi_jam * (1 - 1e-12), xtol=1e-14))

    def backers(self, phi: np.ndarray) -> list[Backer]:
        eos = ("Carnahan-Starling" if self.polydispersity == 0 else
               f"BMCSL mixture EOS, S = {self.polydispersity:g} ({self.distribution})")
        a = Backer("analytic", f"Pi0: {eos} (the equilibrium fluid; the project's BD agrees "
                               "at phi <= 0.5 after the step bias, docs/bd.md)")
        nodes = self.equilibrium.nodes
        e = Backer("simulation", f"Pi0: {eos} x (1 + delta), delta fitted to the project's "
                                 f"equilibrium BD at phi = "
                                 f"{', '.join(f'{n[0]:g}' for n in nodes)} (bd_dense_eos)")
        lo_sim = (nodes[0][0] + nodes[1][0]) / 2 if len(nodes) > 1 else np.inf
        s = Backer("simulation", f"Pi0: {_branch_label(self.slow.group)}, bias-corrected, "
                                 "smooth free-volume form")
        x = Backer("extrapolation", f"Pi0: the slowest rate's form continued beyond its last "
                                    f"bin (phi = {self.slow.phi_end:.4g}) to its divergence "
                                    f"at phi_J = {self.phi_jam:.5g}")
        w = self.weight(phi)
        return [(e if p >= lo_sim else a) if wi < 0.5 else (x if p > self.slow.phi_end else s)
                for p, wi in zip(np.asarray(phi, float), w)]

    def record(self) -> dict[str, Any]:
        local, local_err, n = self.slow.group.phi_jam()
        return {"form": "Pi0 = (1 - w) Pi_EOS + w Z_slow, w = smoothstep5((phi - phi_a)/"
                        "(phi_b - phi_a))",
                "eos": self.equilibrium.record(), "polydispersity": self.polydispersity,
                "distribution": self.distribution, "phi_a": self.phi_a, "phi_b": self.phi_b,
                "slowest_rate": self.slow.central.record(),
                "bias_bounds": [self.slow.low.record(), self.slow.high.record()],
                "phi_J": self.phi_jam, "phi_J_local_free_volume": local,
                "phi_J_local_err": local_err, "phi_J_local_runs": n,
                "phi_J_spread": self.slow.divergence_spread(),
                "phi_end": self.slow.phi_end}


@dataclass
class Anchors:
    """κ anchors on a φ grid: one row per rate (sorted by |Pe|)."""

    pe: np.ndarray            # (K,) closure Pe (negative)
    value: np.ndarray         # (K, n_phi) combined κ
    error: np.ndarray         # (K, n_phi)
    data_share: np.ndarray    # (K, n_phi) the data's share of the weight
    beyond_data: np.ndarray   # (K, n_phi) φ beyond the rate's last bin
    data: np.ndarray          # (K, n_phi) the campaign's own κ_k
    data_error: np.ndarray
    prior: np.ndarray         # (K, n_phi) the prior (:meth:`CakeBulkViscosity.prior`)
    tension: np.ndarray       # (K, n_phi) |data − prior| / combined σ
    labels: list[str] = field(default_factory=list)


#: above this φ the prior's (the fluid join's) φ axis is stretched so that its divergence,
#: at φ_rcp = 0.64 in the join, sits at the ensemble's φ_J (:meth:`CakeBulkViscosity.prior`)
PHI_STRETCH = 0.55


class CakeBulkViscosity:
    """κ(φ, Pe) for φ ≥ :data:`PHI_C` (module docstring)."""

    def __init__(self, pi0: QuasiStaticPressure, rates: Sequence[RateBranches], join: jn.Join
                 ) -> None:
        self.pi0 = pi0
        self.rates = sorted(rates, key=lambda r: abs(r.pe))
        self.join = join
        self.prior_rel, self.prior_overlap = self._prior_systematic()

    def stretch(self, phi: np.ndarray) -> np.ndarray:
        """φ' of the prior: φ below :data:`PHI_STRETCH`; above it mapped linearly so that
        φ_J ↦ 0.64 (the join's divergence), capped just below 0.64."""
        phi = np.asarray(phi, float)
        pj = self.pi0.phi_jam
        mapped = PHI_STRETCH + (phi - PHI_STRETCH) * (m.PHI_RCP - PHI_STRETCH) / (
            pj - PHI_STRETCH)
        return np.where(phi <= PHI_STRETCH, phi,
                        np.minimum(mapped, m.PHI_RCP * (1.0 - 1e-9)))

    def prior(self, phi: np.ndarray, pe: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(κ, error) of the prior at scattered (φ, Pe): the fluid join (Table 5.6 / the
        project's BD / Table 6.3, the scaled form above φ = 0.52) at the stretched φ'
        (:meth:`stretch`), its error ⊕ :attr:`prior_rel` of its value. Backed by no data
        above φ = 0.52 (an extrapolation)."""
        v, e = self.join.evaluate(self.stretch(phi), pe)
        return v, np.hypot(e, self._ramp(phi) * self.prior_rel * v)

    @staticmethod
    def _ramp(phi: np.ndarray) -> np.ndarray:
        """0 at φ_c, 1 from φ_c + :data:`DATA_RAMP`: the systematic :attr:`prior_rel` enters
        with the data (the table's error is continuous at φ_c)."""
        return smoothstep((np.asarray(phi, float) - PHI_C) / DATA_RAMP)

    def _prior_systematic(self) -> tuple[float, list[dict[str, float]]]:
        """The fluid join's relative error as a prior for this ensemble: the RMS relative
        difference between the campaign's κ_k = (3/4)φ(Z_k − Π_EOS)/|Pe_k| and the join where
        the data are resolved (relative error ≤ 30 %), φ = 0.45 – 0.50 (below φ_c, so the join
        is the table there); :data:`PRIOR_REL_DEFAULT` without such points."""
        phi = np.linspace(0.45, PHI_C, 11)
        eos = self.pi0.eos(phi)
        pts = []
        for r in self.rates:
            fac = 0.75 * phi / abs(r.pe)
            z, ez = r.z(phi)
            kd, ed = fac * (z - eos), fac * ez
            jv, _ = self.join.evaluate(phi, np.full(phi.size, r.pe))
            for ph, a, ea, b in zip(phi, kd, ed, jv):
                if a > 0 and ea <= 0.3 * a:
                    pts.append({"phi": float(ph), "pe": r.pe, "data": float(a),
                                "data_err": float(ea), "join": float(b)})
        if not pts:
            return PRIOR_REL_DEFAULT, []
        d = np.array([(q["data"] - q["join"]) / q["join"] for q in pts])
        return float(np.sqrt(np.mean(d ** 2))), pts

    def z_rate(self, r: RateBranches, phi: np.ndarray, branch: Branch | None = None
               ) -> np.ndarray:
        """Z of a rate for every φ: the branch where it is finite, held near :data:`Z_CAP`
        beyond its φ_J (1/Z_eff = u⁺ + 1/Z_CAP, u⁺ a smooth max(1/Z, 0))."""
        u = (branch or r.central).inverse(phi)
        uc = 1.0 / Z_CAP
        eps = 1e-3 * uc
        up = 0.5 * (u + np.sqrt(u * u + eps * eps))
        return 1.0 / (up + uc)

    def _rate_error(self, r: RateBranches, phi: np.ndarray, z: np.ndarray) -> np.ndarray:
        inside = np.minimum(phi, min(r.phi_end, r.central.phi_jam - 1e-6))
        zi, ei = r.z(inside)
        rel = ei / zi
        beyond = phi > r.phi_end
        d = r.divergence_spread()
        rel_div = np.where(beyond, d / np.maximum(r.central.phi_jam - phi, d), 0.0)
        return z * np.hypot(rel, rel_div)

    def anchors(self, phi: np.ndarray) -> Anchors:
        """Per rate k and φ: the data κ_k = (3/4)φ(Z_k − Π₀)/|Pe_k| combined with the prior
        (inverse-variance weights; the data's weight ramps in over φ_c … φ_c + 0.02, and for
        the slowest rate falls as (1 − w)², because where Π₀ is that rate's own pressure its
        excess over Π₀ is zero by construction and measures nothing)."""
        phi = np.asarray(phi, float)
        p0, e0 = self.pi0(phi)
        w = self.pi0.weight(phi)
        # the slowest rate's excess is measured against the equilibrium fluid below the glass
        e_eq = (1.0 - w) * self.pi0.equilibrium(phi)[1]
        v = smoothstep((phi - PHI_C) / DATA_RAMP)
        slow = self.rates[0]
        p0_lo = self.pi0.with_branch(phi, slow.low)
        p0_hi = self.pi0.with_branch(phi, slow.high)
        # the slowest rate's own viscous pressure, contained in Π₀ = Z₁ in the glass (prior)
        k1, _ = self.prior(phi, np.full(phi.size, slow.pe))
        rows: dict[str, list] = {k: [] for k in ("value", "error", "data_share", "beyond",
                                                 "data", "data_error", "prior", "tension")}
        for k, r in enumerate(self.rates):
            fac = 0.75 * phi / abs(r.pe)
            z = self.z_rate(r, phi)
            ez = self._rate_error(r, phi, z)
            sys = 0.5 * np.abs((self.z_rate(r, phi, r.high) - p0_hi)
                               - (self.z_rate(r, phi, r.low) - p0_lo))
            kd = fac * (z - p0)
            hidden = w * k1 * abs(slow.pe) / abs(r.pe) if k > 0 else np.zeros(phi.size)
            ed = np.sqrt((fac * ez) ** 2 + (fac * (e0 if k > 0 else e_eq)) ** 2
                         + (fac * sys) ** 2 + hidden ** 2)
            kp, ep = self.prior(phi, np.full(phi.size, r.pe))
            wd = v ** 2 / ed ** 2 * ((1.0 - w) ** 2 if k == 0 else 1.0)
            wp = 1.0 / ep ** 2
            tot = wd + wp
            val = (wd * kd + wp * kp) / tot
            err = 1.0 / np.sqrt(tot)
            tension = np.where(wd / tot > 1e-3, np.abs(kd - kp) / np.hypot(ed, ep), 0.0)
            err = err * np.maximum(1.0, tension)
            rows["value"].append(val)
            rows["error"].append(err)
            rows["data_share"].append(wd / tot)
            rows["beyond"].append(phi > r.phi_end)
            rows["data"].append(kd)
            rows["data_error"].append(ed)
            rows["prior"].append(kp)
            rows["tension"].append(tension)
        arr = {k: np.array(v_) for k, v_ in rows.items()}
        return Anchors(np.array([r.pe for r in self.rates]), arr["value"], arr["error"],
                       arr["data_share"], arr["beyond"], arr["data"], arr["data_error"],
                       arr["prior"], arr["tension"],
                       [_branch_label(r.group) for r in self.rates])

    def grid(self, phi: np.ndarray, pe: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(κ/η, standard error) on the tensor grid φ (≥ φ_c) × Pe: the prior times a
        correction factor through the anchors (module docstring). Between the measured rates
        the log of the factor and its relative error are interpolated (PCHIP in ln|Pe|);
        below the slowest the log factor fades with the join's crossover shape
        s(|Pe|)/s(|Pe₁|), s(x) = x/(x + p_c), so Pe → 0 is the prior's linear response; above
        the fastest it is held, its error growing by the factor's own size per decade."""
        phi, pe = np.asarray(phi, float), np.asarray(pe, float)
        an = self.anchors(phi)
        pv, perr = self.join.grid(self.stretch(phi), pe)
        prel = np.hypot(perr / pv, self._ramp(phi)[:, None] * self.prior_rel)
        logf = np.log(np.maximum(an.value, KAPPA_FLOOR) / an.prior)      # (K, n_phi)
        rel = an.error / np.maximum(an.value, KAPPA_FLOOR)
        x_an = np.log(np.abs(an.pe))
        comp = pe < 0
        xq = np.log(np.abs(np.where(comp, pe, -1.0)))
        inside = comp & (xq >= x_an[0]) & (xq <= x_an[-1])
        above = comp & (xq > x_an[-1])
        from closures import scaled as sc

        pcs = jn.NOHI_CROSSOVER * sc.diffusivity_scale_nohi(self.stretch(phi))
        val = np.empty((phi.size, pe.size))
        err = np.empty_like(val)
        for i in range(phi.size):
            g = np.where(comp, _cross_ratio(np.abs(pe), abs(an.pe[0]), pcs[i]), 0.0)
            lq = logf[0, i] * g
            rq = np.hypot(rel[0, i] * g, prel[i] * (1.0 - g))
            if len(self.rates) >= 2:
                lq[inside] = PchipInterpolator(x_an, logf[:, i])(xq[inside])
                rq[inside] = np.interp(xq[inside], x_an, rel[:, i])
            else:
                rq[inside] = rel[0, i]
            per = abs(logf[-1, i]) / np.log(10.0) * an.data_share[-1, i]
            lq[above] = logf[-1, i]
            rq[above] = np.hypot(np.maximum(rel[-1, i], prel[i, above]),
                                 per * (xq[above] - x_an[-1]))
            val[i] = pv[i] * np.exp(lq)
            err[i] = val[i] * rq
        return np.maximum(val, KAPPA_FLOOR), err

    def record(self, phi: np.ndarray) -> dict[str, Any]:
        an = self.anchors(phi)
        out = []
        for k, lab in enumerate(an.labels):
            out.append({"rate": lab, "pe_closure": float(an.pe[k]),
                        "phi_end": self.rates[k].phi_end,
                        "phi_J": self.rates[k].central.phi_jam,
                        "largest_tension": float(np.max(an.tension[k])),
                        "largest_data_share": float(np.max(an.data_share[k])),
                        "branch": self.rates[k].central.record()})
        return {"form": "kappa = prior + correction through the anchors kappa_k = "
                        "combine(3/4 phi (Z_k - Pi0)/|Pe_k|, prior); prior = the fluid join "
                        "at phi' (stretched above 0.55 so that phi_J -> 0.64); correction*|Pe| "
                        "PCHIP in ln|Pe| between anchors, faded below, held above",
                "phi_c": PHI_C, "data_ramp": DATA_RAMP, "kappa_floor": KAPPA_FLOOR,
                "phi_stretch": PHI_STRETCH, "prior_rel": self.prior_rel,
                "prior_overlap": self.prior_overlap,
                "z_cap": Z_CAP, "rates": out}


def _cross_ratio(x: np.ndarray, x1: float, pc: float) -> np.ndarray:
    """s(x)/s(x₁) with s(x) = x/(x + p_c), clipped to 1 above x₁."""
    return np.minimum(x * (x1 + pc) / (x1 * (x + pc)), 1.0)


@dataclass
class CakeSet:
    """The pieces the tables are made of, for one polydispersity."""

    polydispersity: float
    distribution: str
    pi0: QuasiStaticPressure
    kappa: CakeBulkViscosity
    rates: list[RateBranches]
    unused: list[str]


def build_cake(groups: Sequence[Group], polydispersity: float, join: jn.Join, *,
               distribution: str = "uniform", phi_a: float = PHI_A, phi_b: float = PHI_B,
               phi_fit_lo: float = 0.40, min_reach: float = 0.60) -> CakeSet:
    """The cake pieces of one polydispersity from the campaign's groups.

    Per Pe the group with the largest N is used (others listed as unused). The slowest rate
    whose data reach ``min_reach`` (the glass, where Π₀ needs it) with at least
    :data:`MIN_PI0_RUNS` realisations gives Π₀; every usable rate (≥ 2 realisations, ≥ 8
    bins above ``phi_fit_lo``) at least as fast gives κ anchors (a slower one has no Π₀
    below its own pressure to be measured against). Refused (:class:`ClosureInputError`)
    when no rate reaches ``min_reach``, or none that does has :data:`MIN_PI0_RUNS`."""
    mine = [g for g in groups if abs(g.polydispersity - polydispersity) < 1e-9]
    by_pe: dict[float, Group] = {}
    unused = []
    for g in sorted(mine, key=lambda g: -g.n):
        if g.pe in by_pe:
            unused.append(f"{g.label}: a larger N exists at this Pe")
            continue
        if len(g.runs) < 2:
            unused.append(f"{g.label}: fewer than 2 realisations")
            continue
        by_pe[g.pe] = g
    rates = []
    for pe in sorted(by_pe, key=abs):
        try:
            rates.append(RateBranches.of(by_pe[pe], phi_fit_lo))
        except ClosureInputError as exc:
            unused.append(str(exc))
    reach = [r for r in rates if r.phi_end >= min_reach]
    if not reach:
        raise ClosureInputError(f"S = {polydispersity:g}: no compression rate of the campaign "
                                f"reaches phi = {min_reach:g} (rates: "
                                f"{', '.join(f'{r.group.pe:g}' for r in rates) or 'none'})")
    for r in [r for r in reach if len(r.group.runs) < MIN_PI0_RUNS]:
        unused.append(f"{r.group.label}: fewer than {MIN_PI0_RUNS} realisations, not the Pi0 "
                      "rate (and no kappa anchors if slower than the Pi0 rate)")
    reach = [r for r in reach if len(r.group.runs) >= MIN_PI0_RUNS]
    if not reach:
        raise ClosureInputError(f"S = {polydispersity:g}: no compression rate that reaches phi "
                                f"= {min_reach:g} has {MIN_PI0_RUNS} realisations for Pi0")
    slow = reach[0]
    rates = [r for r in rates if abs(r.pe) >= abs(slow.pe)]
    pi0 = QuasiStaticPressure(slow, polydispersity, distribution, phi_a, phi_b)
    return CakeSet(polydispersity, distribution, pi0, CakeBulkViscosity(pi0, rates, join),
                   rates, unused)
