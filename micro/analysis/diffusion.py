"""Long-time self-diffusivity from the mean-square displacement.

Units: MSD in b², τ = t·2D/b² with D = kT/(6πηb).  A free sphere has MSD = 6Dt = 3τ b², so
D∞ˢ/D = (1/3) dMSD/dτ, taken as the least-squares slope over a window of long lags.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .correlation import mean_square_displacement


@dataclass
class DiffusivityResult:
    """D∞ˢ/D with error, the fit window and the MSD curve."""

    d_long: float
    d_long_err: float
    window: tuple[float, float]
    tau: np.ndarray
    msd: np.ndarray

    def to_dict(self, arrays: bool = False) -> dict:
        """JSON-ready dict (MSD arrays only when asked)."""
        d = {"d_long": self.d_long, "d_long_err": self.d_long_err, "window": list(self.window)}
        if arrays:
            d.update(tau=self.tau.tolist(), msd=self.msd.tolist())
        return d


def msd_slope(tau: np.ndarray, msd: np.ndarray, window: tuple[float, float]) -> float:
    """Least-squares slope of MSD(τ) on the window."""
    sel = (tau >= window[0]) & (tau <= window[1])
    if sel.sum() < 2:
        raise ValueError(f"window {window} holds fewer than 2 lags")
    return float(np.polyfit(tau[sel], msd[sel], 1)[0])


def long_time_diffusivity(traj: np.ndarray, dt_sample: float, window=None,
                          groups: int = 8) -> DiffusivityResult:
    """D∞ˢ/D from an unwrapped trajectory (T, N, 3) sampled every ``dt_sample`` (τ units).

    The window defaults to [T/8, T/3] of the run length (lags long compared with the cage
    time when the run is long enough).  The error comes from ``groups`` disjoint groups of
    particles (their displacements are nearly independent).
    """
    traj = np.asarray(traj, float)
    t = traj.shape[0]
    total = (t - 1) * dt_sample
    if window is None:
        window = (total / 8.0, total / 3.0)
    kmax = min(t - 1, int(window[1] / dt_sample) + 1)
    # remove the centre-of-mass drift (it diffuses as 1/N of a sphere)
    traj = traj - traj.mean(axis=1, keepdims=True)
    msd = mean_square_displacement(traj, kmax)
    tau = np.arange(kmax + 1) * dt_sample
    d = msd_slope(tau, msd, window) / 3.0
    n = traj.shape[1]
    g = min(groups, n)
    vals = []
    for part in np.array_split(np.arange(n), g):
        m = mean_square_displacement(traj[:, part], kmax)
        vals.append(msd_slope(tau, m, window) / 3.0)
    err = float(np.std(vals, ddof=1) / math.sqrt(g)) if g > 1 else math.nan
    return DiffusivityResult(d, err, (float(window[0]), float(window[1])), tau, msd)
