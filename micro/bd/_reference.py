"""Plain NumPy reference of the BD step (small N; used to test :mod:`micro.bd._kernels`).

Same algorithm and conventions as the numba kernel (see its module docstring), written for
clarity: all pairs in lexicographic order (i < j), Gauss–Seidel sweeps until no pair overlaps.
For N < 64 the kernel visits listed pairs in the same order, so both agree to rounding.
"""

from __future__ import annotations

import numpy as np

OVERLAP_TOL = 1e-12


def reference_step(pos: np.ndarray, L: float, noise: np.ndarray, dt: float, pe: float = 0.0,
                   arm: str = "contact", max_sweeps: int = 100_000):
    """One step: affine scaling by 1 + Pe·Δτ, Brownian kick √Δτ·noise, overlap resolution.

    Parameters
    ----------
    pos : (N, 3) positions in [0, L) (units b); not modified.
    L : box side (units b).
    noise : (N, 3) standard normal numbers.
    dt : step Δτ in units b²/(2D).
    pe : Péclet number (negative compresses).
    arm : "contact" (moment arm 2, default) or "overlap" (arm r).

    Returns
    -------
    pos : new positions (wrapped into [0, L)); L : new box side;
    moment : (6,) collision moment Σ_pairs δ r_s n n (xx, yy, zz, xy, xz, yz);
    sweeps : number of sweeps that found overlaps.
    """
    f = 1.0 + pe * dt
    x = np.array(pos, dtype=float) * f
    L = L * f
    x += np.sqrt(dt) * np.asarray(noise, dtype=float)
    x = np.mod(x, L)
    n = x.shape[0]
    moment = np.zeros(6)
    sweeps = 0
    iu, ju = np.triu_indices(n, 1)
    while True:
        found = 0
        for i, j in zip(iu, ju):
            d = x[j] - x[i]
            d -= L * np.floor(d / L + 0.5)
            r2 = float(d @ d)
            if r2 < 4.0 * (1.0 - OVERLAP_TOL):
                found += 1
                r = np.sqrt(r2)
                nvec = d / r
                delta = 2.0 - r
                x[i] -= 0.5 * delta * nvec
                x[j] += 0.5 * delta * nvec
                w = delta * (r if arm == "overlap" else 2.0)
                moment += w * np.array([nvec[0] ** 2, nvec[1] ** 2, nvec[2] ** 2,
                                        nvec[0] * nvec[1], nvec[0] * nvec[2],
                                        nvec[1] * nvec[2]])
        if found == 0:
            break
        sweeps += 1
        if sweeps >= max_sweeps:
            raise RuntimeError("overlaps not resolved")
    x = np.mod(x, L)
    x[x >= L] = 0.0
    return x, L, moment, sweeps
