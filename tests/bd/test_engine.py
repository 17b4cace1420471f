"""Kernel vs NumPy reference, pair lists, overlap-freedom, Brownian statistics, validation."""

import math

import numpy as np
import pytest

from micro.bd import _kernels as K
from micro.bd._reference import reference_step
from micro.bd.engine import BDEngine, BDState, box_length, sphere_volume_fraction
from micro.bd.initial import dense_state, random_state


def _lattice_state(n, phi):
    L = box_length(n, phi)
    m = int(math.ceil(n ** (1 / 3)))
    g = (np.arange(m) + 0.5) * L / m
    pos = np.array(np.meshgrid(g, g, g, indexing="ij")).reshape(3, -1).T[:n].copy()
    return BDState(pos, L)


@pytest.mark.parametrize("arm,pe", [("overlap", 0.0), ("contact", 0.0), ("overlap", -0.5),
                                    ("overlap", 0.5)])
def test_kernel_matches_reference(arm, pe):
    """Same algorithm, same pair order (N < 64): agreement to rounding, step by step."""
    rng = np.random.default_rng(3)
    n = 27
    st = _lattice_state(n, 0.3)
    x, L = st.pos.copy(), st.L
    eng = BDEngine(st, dt=2e-3, pe=pe, arm=arm)
    collided = 0
    for _ in range(60):
        z = rng.standard_normal((1, n, 3))
        m, box, _ = eng.run(z)
        x, L, mr, _ = reference_step(x, L, z[0], 2e-3, pe=pe, arm=arm)
        np.testing.assert_allclose(m[0], mr, rtol=1e-9, atol=1e-13)
        assert box[0] == pytest.approx(L, rel=1e-14)
        collided += mr[0] > 0
    d = x - st.pos
    d -= L * np.round(d / L)
    assert np.abs(d).max() < 1e-9
    assert collided > 10  # the comparison exercised collisions


def test_cell_list_equals_all_pairs():
    rng = np.random.default_rng(0)
    n, L, rc = 600, 20.0, 2.4
    pos = rng.uniform(0, L, (n, 3))
    cap = 20000
    a = (np.empty(cap, np.int64), np.empty(cap, np.int64))
    na = K.build_pairs(pos, L, rc, *a)
    i, j = np.triu_indices(n, 1)
    d = pos[j] - pos[i]
    d -= L * np.round(d / L)
    sel = (d * d).sum(1) < rc * rc
    assert na == sel.sum()
    assert set(zip(a[0][:na], a[1][:na])) == set(zip(i[sel], j[sel]))


def test_overlap_free_after_dense_steps():
    rng = np.random.default_rng(5)
    st, info = dense_state(250, 0.45, rng, equilibrate_tau=0.2, progress=False)
    assert info.min_separation >= 2.0 * (1 - 1e-12)
    eng = BDEngine(st, dt=2e-4)
    eng.run(rng.standard_normal((300, 250, 3)))
    assert st.min_separation() >= 2.0 * (1 - 1e-12)
    assert st.phi == pytest.approx(0.45, rel=1e-12)


def test_brownian_displacement_variance():
    """Free spheres: variance per component Δτ·b² per step (τ = t·2D/b²).

    M = 3·2000 samples of a k-step displacement: the sample variance has relative standard
    deviation √(2/M) ≈ 1.8 %; tolerance 5 σ.
    """
    rng = np.random.default_rng(11)
    st = random_state(2000, 1e-4, rng)
    eng = BDEngine(st, dt=1e-3)
    u0 = st.unwrapped.copy()
    eng.run(rng.standard_normal((20, 2000, 3)))
    var = np.var(st.unwrapped - u0)
    m = 3 * 2000
    assert var == pytest.approx(20 * 1e-3, rel=5 * math.sqrt(2 / m))


def test_affine_compression_follows_eq_6_2():
    """φ(τ) = φ₀ (1 + PeΔτ)^{-3k}, i.e. exp(−3Peτ) as Δτ → 0 (eq. 6.2)."""
    rng = np.random.default_rng(2)
    st = random_state(200, 0.01, rng)
    phi0 = st.phi
    eng = BDEngine(st, dt=1e-3, pe=-1.0)
    _, box, _ = eng.run(rng.standard_normal((500, 200, 3)))
    assert sphere_volume_fraction(200, box[-1]) == pytest.approx(phi0 * (1 - 1e-3) ** -1500,
                                                                  rel=1e-10)


def test_invalid_inputs():
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="phi"):
        dense_state(100, 0.7, rng)
    st = random_state(100, 0.05, rng)
    with pytest.raises(ValueError, match="dt"):
        BDEngine(st, dt=0.5)
    with pytest.raises(ValueError, match="too small"):
        BDEngine(_lattice_state(4, 0.3), dt=1e-4)
    with pytest.raises(ValueError, match="n ="):
        random_state(1, 0.05, rng)
