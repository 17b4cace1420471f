"""Numba kernels of the hard-sphere Brownian-dynamics engine (private).

Units: lengths in the sphere radius b, time τ = t·2D/b² with D = kT/(6πηb).  With this time
unit the Brownian displacement of one sphere in a step Δτ has variance Δτ·b² per Cartesian
component (2DΔt = Δτ b²), so the relative coordinate of a pair diffuses with unit diffusivity.

All kernels take plain arrays and scalars; the public wrappers in :mod:`micro.bd.engine`
validate the input.  A NumPy reference of the same algorithm is in :mod:`micro.bd._reference`
and the two are compared in ``tests/bd``.

Algorithm per step (Foss & Brady 2000 "potential-free" algorithm, thesis §5.3 and §6.2):

1. affine scaling x → f·x, L → f·L with f = 1 + Pe·Δτ (Pe < 0 compresses);
2. Brownian displacement √Δτ·ξ, ξ ~ N(0, 1) per component (pre-drawn by the caller);
3. overlap resolution: sweeps over the Verlet pair list, each overlapping pair (r < 2) is moved
   apart symmetrically along its line of centres to contact (each sphere by (2 − r)/2); sweeps
   repeat until a sweep finds no overlap (Gauss–Seidel projection);
4. collision moment of the step, M_ab = Σ_pairs δ · r_s · n_a n_b with δ = 2 − r the overlap,
   n the unit vector of the minimum-image separation and r_s the separation used for the
   moment arm (r_s = r, the pre-resolution separation, ``arm_mode`` 0; r_s = 2, contact, 1 — the
   default of the public API).
   Since Σ_i x_i ⊗ Δx_i^HS = Σ_pairs (δ/2) r_s n n over a pair, the particle stress of eq. 5.9
   is Σ^P/(nkT) = −I − M/(N Δτ), and Π/(nkT) = 1 + tr(M)/(3NΔτ).

The Verlet list holds pairs with r < r_c = 2 + skin and is rebuilt (cell list, O(N), or all
pairs for small boxes) whenever a pair not in the list could have come within contact:
with d_max the largest displacement since the build and L_b the box length at the build, the
list is valid while (L/L_b)·r_c − 2 d_max > 2 (the affine factor is included through L/L_b).
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: JIT options for every kernel (one place; no parallel, no cache by default).
JIT = {"cache": False, "nogil": True, "fastmath": False}

#: Relative tolerance for overlap: a pair overlaps when r² < 4(1 − OVERLAP_TOL).
OVERLAP_TOL = 1e-12

# status codes returned by run_steps
OK = 0
ERR_NOT_RESOLVED = 1
ERR_PAIR_OVERFLOW = 2
ERR_BOX_TOO_SMALL = 3


@njit(**JIT)
def _min_image(d: float, L: float) -> float:
    if d > 0.5 * L:
        d -= L * np.floor(d / L + 0.5)
    elif d < -0.5 * L:
        d -= L * np.floor(d / L + 0.5)
    return d


@njit(**JIT)
def wrap_positions(pos, L):
    """Wrap positions into [0, L) in place."""
    n = pos.shape[0]
    for i in range(n):
        for a in range(3):
            x = pos[i, a]
            if x < 0.0 or x >= L:
                x -= L * np.floor(x / L)
                if x >= L or x < 0.0:
                    x = 0.0
                pos[i, a] = x


@njit(**JIT)
def build_pairs(pos, L, rc, pi, pj):
    """Fill ``pi, pj`` with all pairs (i < j) with minimum-image distance < rc.

    Uses a cell list when at least three cells of side ≥ rc fit along the box, else loops
    over all pairs.  Returns the number of pairs, or -1 if the arrays overflowed, or -2 if the
    box is too small for a unique minimum image (L ≤ 2 rc).
    """
    n = pos.shape[0]
    if L <= 2.0 * rc:
        return -2
    cap = pi.shape[0]
    rc2 = rc * rc
    npair = 0
    nc = int(np.floor(L / rc))
    if nc < 3 or n < 64:
        for i in range(n):
            for j in range(i + 1, n):
                dx = _min_image(pos[j, 0] - pos[i, 0], L)
                dy = _min_image(pos[j, 1] - pos[i, 1], L)
                dz = _min_image(pos[j, 2] - pos[i, 2], L)
                if dx * dx + dy * dy + dz * dz < rc2:
                    if npair >= cap:
                        return -1
                    pi[npair] = i
                    pj[npair] = j
                    npair += 1
        return npair
    head = -np.ones(nc * nc * nc, dtype=np.int64)
    nxt = np.empty(n, dtype=np.int64)
    cell = np.empty(n, dtype=np.int64)
    scale = nc / L
    for i in range(n):
        cx = int(pos[i, 0] * scale)
        cy = int(pos[i, 1] * scale)
        cz = int(pos[i, 2] * scale)
        cx = min(max(cx, 0), nc - 1)
        cy = min(max(cy, 0), nc - 1)
        cz = min(max(cz, 0), nc - 1)
        c = (cx * nc + cy) * nc + cz
        cell[i] = c
        nxt[i] = head[c]
        head[c] = i
    for i in range(n):
        c = cell[i]
        cz = c % nc
        cy = (c // nc) % nc
        cx = c // (nc * nc)
        for ox in range(-1, 2):
            gx = (cx + ox) % nc
            for oy in range(-1, 2):
                gy = (cy + oy) % nc
                for oz in range(-1, 2):
                    gz = (cz + oz) % nc
                    j = head[(gx * nc + gy) * nc + gz]
                    while j >= 0:
                        if j > i:
                            dx = _min_image(pos[j, 0] - pos[i, 0], L)
                            dy = _min_image(pos[j, 1] - pos[i, 1], L)
                            dz = _min_image(pos[j, 2] - pos[i, 2], L)
                            if dx * dx + dy * dy + dz * dz < rc2:
                                if npair >= cap:
                                    return -1
                                pi[npair] = i
                                pj[npair] = j
                                npair += 1
                        j = nxt[j]
    return npair


@njit(**JIT)
def resolve_overlaps(pos, unwrapped, L, pi, pj, npair, max_sweeps, arm_mode, moment):
    """Gauss–Seidel potential-free overlap resolution over the pair list.

    Adds the collision moment (see module docstring) to ``moment`` (length 6: xx, yy, zz, xy,
    xz, yz).  Returns the number of sweeps that found overlaps, or -1 if overlaps remain after
    ``max_sweeps`` sweeps.  After the first sweep a pair is examined only if one of its spheres
    moved in the previous sweep or earlier in the current one; the skipped pairs cannot
    overlap, so the result is identical to full sweeps (and to :mod:`._reference`).
    """
    lim = 4.0 * (1.0 - OVERLAP_TOL)
    n = pos.shape[0]
    prev = np.ones(n, dtype=np.bool_)
    cur = np.zeros(n, dtype=np.bool_)
    sweeps = 0
    while True:
        found = 0
        for k in range(npair):
            i = pi[k]
            j = pj[k]
            if not (prev[i] or prev[j] or cur[i] or cur[j]):
                continue
            dx = _min_image(pos[j, 0] - pos[i, 0], L)
            dy = _min_image(pos[j, 1] - pos[i, 1], L)
            dz = _min_image(pos[j, 2] - pos[i, 2], L)
            r2 = dx * dx + dy * dy + dz * dz
            if r2 < lim:
                found += 1
                cur[i] = True
                cur[j] = True
                r = np.sqrt(r2)
                if r < 1e-300:
                    # coincident centres: separate along x (measure-zero event)
                    dx, dy, dz, r = 1e-300, 0.0, 0.0, 1e-300
                nx = dx / r
                ny = dy / r
                nz = dz / r
                delta = 2.0 - r
                h = 0.5 * delta
                pos[i, 0] -= h * nx
                pos[i, 1] -= h * ny
                pos[i, 2] -= h * nz
                pos[j, 0] += h * nx
                pos[j, 1] += h * ny
                pos[j, 2] += h * nz
                unwrapped[i, 0] -= h * nx
                unwrapped[i, 1] -= h * ny
                unwrapped[i, 2] -= h * nz
                unwrapped[j, 0] += h * nx
                unwrapped[j, 1] += h * ny
                unwrapped[j, 2] += h * nz
                arm = r if arm_mode == 0 else 2.0
                w = delta * arm
                moment[0] += w * nx * nx
                moment[1] += w * ny * ny
                moment[2] += w * nz * nz
                moment[3] += w * nx * ny
                moment[4] += w * nx * nz
                moment[5] += w * ny * nz
        if found == 0:
            return sweeps
        sweeps += 1
        if sweeps >= max_sweeps:
            return -1
        for i in range(n):
            prev[i] = cur[i]
            cur[i] = False


@njit(**JIT)
def _max_disp(pos, ref, L, Lb):
    """Largest minimum-image displacement of pos from ref (ref stored as fractions of Lb)."""
    n = pos.shape[0]
    dmax2 = 0.0
    for i in range(n):
        d2 = 0.0
        for a in range(3):
            d = _min_image(pos[i, a] - ref[i, a] * L, L)
            d2 += d * d
        if d2 > dmax2:
            dmax2 = d2
    return np.sqrt(dmax2)


@njit(**JIT)
def _list_valid(pos, ref, L, Lb, rc):
    if Lb <= 0.0:
        return False
    dmax = _max_disp(pos, ref, L, Lb)
    return (L / Lb) * rc - 2.0 * dmax > 2.0


@njit(**JIT)
def run_steps(pos, unwrapped, L, noise, sigma, fscale, rc, skin_state, ref, pi, pj, npair_arr,
              max_sweeps, arm_mode, moments, box, sweeps_out):
    """Advance ``noise.shape[0]`` steps in place.

    Parameters
    ----------
    pos : (N, 3) float64, positions in [0, L) (units b), modified in place.
    unwrapped : (N, 3) float64, cumulative non-affine displacement (for the MSD).
    L : float, box length at the start (units b).
    noise : (K, N, 3) float64, standard normal numbers, one set per step.
    sigma : float, Brownian displacement scale √Δτ.
    fscale : float, affine factor per step 1 + Pe·Δτ (1 at equilibrium).
    rc : float, Verlet radius 2 + skin.
    skin_state : (1,) float64, box length L_b at the last list build (updated).
    ref : (N, 3) float64, positions at the last build as fractions of L_b (updated).
    pi, pj, npair_arr : the pair list and its length (length-1 int64 array, updated).
    max_sweeps, arm_mode : see :func:`resolve_overlaps`.
    moments : (K, 6) float64, out: collision moment of each step.
    box : (K,) float64, out: box length after each step.
    sweeps_out : (K,) int32, out: overlap sweeps per step.

    Returns
    -------
    (status, L, rebuilds): status 0 on success, else an ERR_* code with the number of steps
    completed in ``rebuilds`` replaced by the failing step index.
    """
    n = pos.shape[0]
    K = noise.shape[0]
    rebuilds = 0
    mom = np.zeros(6)
    for s in range(K):
        if fscale != 1.0:
            for i in range(n):
                pos[i, 0] *= fscale
                pos[i, 1] *= fscale
                pos[i, 2] *= fscale
            L *= fscale
        for i in range(n):
            for a in range(3):
                d = sigma * noise[s, i, a]
                pos[i, a] += d
                unwrapped[i, a] += d
        wrap_positions(pos, L)
        for a in range(6):
            mom[a] = 0.0
        total_sweeps = 0
        force = False
        while True:
            if force or not _list_valid(pos, ref, L, skin_state[0], rc):
                npair = build_pairs(pos, L, rc, pi, pj)
                if npair == -1:
                    return ERR_PAIR_OVERFLOW, L, s
                if npair == -2:
                    return ERR_BOX_TOO_SMALL, L, s
                npair_arr[0] = npair
                skin_state[0] = L
                for i in range(n):
                    for a in range(3):
                        ref[i, a] = pos[i, a] / L
                rebuilds += 1
            sw = resolve_overlaps(pos, unwrapped, L, pi, pj, npair_arr[0], max_sweeps,
                                  arm_mode, mom)
            if sw < 0:
                return ERR_NOT_RESOLVED, L, s
            total_sweeps += sw
            wrap_positions(pos, L)
            if _list_valid(pos, ref, L, skin_state[0], rc):
                break
            # collisions pushed a sphere beyond the list margin: rebuild and resolve again
            force = True
        for a in range(6):
            moments[s, a] = mom[a]
        box[s] = L
        sweeps_out[s] = total_sweeps
    return OK, L, rebuilds
