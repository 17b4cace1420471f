"""Pair-distribution functions of periodic configurations: radial g(r) and planar g(x, y).

Lengths in units of b (sphere radius; contact at r = 2).  Normalisation: g → 1 at large r for
an ideal gas; g(r) = V/(N(N−1)/2) · (pairs in the shell)/(4π r² dr) averaged over
configurations (each configuration normalised with its own box volume, so compression
snapshots at slightly different φ can be pooled).  The planar section (thesis Fig. 6.1)
counts pairs with |z| < half_thickness in a 2-D grid of (x, y), normalised by the slab
volume of each bin.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def _pairs(pos: np.ndarray, L: float, rmax: float):
    """Minimum-image separation vectors of all pairs closer than rmax (periodic k-d tree)."""
    from scipy.spatial import cKDTree

    pos = np.mod(np.asarray(pos, float), L)
    pos[pos >= L] = 0.0
    rmax = min(rmax, 0.5 * L * 0.999)
    ij = cKDTree(pos, boxsize=L).query_pairs(rmax, output_type="ndarray")
    d = pos[ij[:, 1]] - pos[ij[:, 0]]
    d -= L * np.round(d / L)
    return d, rmax


@dataclass
class RadialDistribution:
    """g(r) on bin centres ``r`` (units b) with per-bin standard error over configurations."""

    r: np.ndarray
    g: np.ndarray
    g_err: np.ndarray
    configurations: int

    def contact_value(self, width: float = 0.04) -> float:
        """g(2⁺): g averaged over 2 ≤ r < 2 + width, extrapolated linearly to r = 2."""
        sel = (self.r >= 2.0) & (self.r < 2.0 + 3 * width)
        if sel.sum() < 2:
            return float(self.g[self.r >= 2.0][0])
        p = np.polyfit(self.r[sel] - 2.0, self.g[sel], 1)
        return float(p[1])

    def to_dict(self) -> dict:
        """JSON-ready dict."""
        return {"r": self.r.tolist(), "g": self.g.tolist(), "g_err": self.g_err.tolist(),
                "configurations": self.configurations}


def radial_distribution(configs, rmax: float = 6.0, dr: float = 0.02) -> RadialDistribution:
    """Radial g(r) averaged over ``configs`` = iterable of (pos (N,3), L)."""
    edges = np.arange(0.0, rmax + 1e-12, dr)
    gs = []
    for pos, L in configs:
        n = len(pos)
        d, rm = _pairs(pos, L, rmax)
        r = np.sqrt((d * d).sum(axis=1))
        h, _ = np.histogram(r, bins=edges)
        shell = 4.0 / 3.0 * np.pi * (edges[1:] ** 3 - edges[:-1] ** 3)
        g = h * L**3 / (0.5 * n * (n - 1) * shell)
        g[edges[1:] > rm] = np.nan
        gs.append(g)
    gs = np.array(gs)
    m = gs.shape[0]
    err = gs.std(axis=0, ddof=1) / np.sqrt(m) if m > 1 else np.full(gs.shape[1], np.nan)
    return RadialDistribution(0.5 * (edges[1:] + edges[:-1]), np.nanmean(gs, axis=0), err, m)


@dataclass
class PlanarDistribution:
    """g(x, y) in the slab |z| < half_thickness (units b); ``x``, ``y`` are bin centres."""

    x: np.ndarray
    y: np.ndarray
    g: np.ndarray
    half_thickness: float
    configurations: int

    def to_dict(self) -> dict:
        """JSON-ready dict."""
        return {"x": self.x.tolist(), "y": self.y.tolist(), "g": self.g.tolist(),
                "half_thickness": self.half_thickness, "configurations": self.configurations}


def planar_distribution(configs, extent: float = 6.0, bin_size: float = 0.1,
                        half_thickness: float = 0.2) -> PlanarDistribution:
    """Planar section of the 3-D pair distribution (thesis Fig. 6.1), isotropy-averaged by
    using all three Cartesian planes (xy, yz, zx) with both pair orientations."""
    edges = np.arange(-extent, extent + 1e-12, bin_size)
    acc = np.zeros((len(edges) - 1, len(edges) - 1))
    m = 0
    for pos, L in configs:
        n = len(pos)
        d, _ = _pairs(pos, L, np.sqrt(2.0) * extent + half_thickness)
        d = np.concatenate([d, -d])
        for a, b, c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
            sel = np.abs(d[:, c]) < half_thickness
            h, _, _ = np.histogram2d(d[sel, a], d[sel, b], bins=[edges, edges])
            vol = bin_size**2 * 2.0 * half_thickness
            acc += h * L**3 / (n * (n - 1) * vol) / 3.0
        m += 1
    c = 0.5 * (edges[1:] + edges[:-1])
    return PlanarDistribution(c, c, acc / max(m, 1), half_thickness, m)
