"""The independent computational routes agree with each other and with published numbers.

Routes: exact bispherical series (X^A), Jeffrey-Onishi recurrence (exact rationals and float64),
Lamb two-sphere solver.  Published/independent numbers are those quoted (with their sources) in
the project's research note shared/notes/two-sphere-functions.md.
"""

from __future__ import annotations

import math
from fractions import Fraction as Fr

import numpy as np
import pytest

from micro.hydro import _bispherical, _lamb, _recurrence

# note section 3.5 (exact values, 10 digits) - independent of this package
XA_TABLE = [
    (2.001, 252.5499158, -251.9047163),
    (2.01, 27.03400787, -26.38828579),
    (2.1, 4.032098876, -3.381198731),
    (2.5, 1.722667097, -1.049751583),
    (3.0, 1.368479602, -0.6701750418),
    (4.0, 1.169470142, -0.4272118572),
    (6.0, 1.067437712, -0.2627159516),
    (10.0, 1.023100760, -0.1525002570),
]


@pytest.mark.parametrize("s,x11,x12", XA_TABLE)
def test_bispherical_matches_published_values(s, x11, x12):
    # tolerance: the published values carry 10 significant digits
    a, b = _bispherical.xa_bispherical_scalar(s)
    assert a == pytest.approx(x11, rel=5e-10)
    assert b == pytest.approx(x12, rel=5e-10)


def test_bispherical_refuses_contact():
    with pytest.raises(ValueError, match="s"):
        _bispherical.xa_bispherical_scalar(2.0)


def test_recurrence_exact_rationals_match_literature():
    c, f = _recurrence.coefficients_exact("A", 11)
    # JO 1984 / Kim & Karrila f_k(lambda=1)
    assert [int(x) for x in f] == [1, 3, 9, 19, 93, 387, 1197, 5331, 19821, 76115, 320173,
                                   1178451]
    # leading pressure-moment coefficients, derived analytically (note 4.2, 5.2):
    # P12 ~ -6 pi s^-2 (Stokeslet pressure), P11 ~ 9 pi s^-3, so c_2 = 1, c_3 = 3/2
    assert c[2] == 1 and c[3] == Fr(3, 2)
    cm, _ = _recurrence.coefficients_exact("M", 6)
    assert cm[3] == 1 and cm[4] == Fr(3, 4)  # Q12 ~ -20 pi s^-3, Q11 ~ -15 pi s^-4
    ce, _ = _recurrence.coefficients_exact("E", 8)
    # T11 ~ -2 pi s^-4: sphere 2 held in sphere 1's sink flow, its Stokeslet pressure at x1
    assert ce[2] == 0 and ce[3] == 0 and ce[4] == Fr(-3, 4) and ce[5] == Fr(-9, 8)
    assert ce[6] == Fr(-107, 16) and ce[8] == Fr(-1839, 64)


@pytest.mark.parametrize("fam", ["A", "M", "E"])
def test_float_recurrence_matches_exact(fam):
    c_exact, _ = _recurrence.coefficients_exact(fam, 16)
    c = _recurrence.coefficients(fam, 40)
    for j in range(2, 17):
        assert c[j] == pytest.approx(float(c_exact[j]), rel=1e-14, abs=1e-300)


def _series(s, fam):
    c = np.asarray(_recurrence.coefficients(fam, 120))
    j = np.arange(c.size)
    terms = c * float(s) ** (-j.astype(float))
    even = terms[j % 2 == 0].sum()
    odd = terms[j % 2 == 1].sum()
    return even, odd


@pytest.mark.parametrize("s", [2.6, 3.0, 4.0, 8.0])
def test_lamb_solver_matches_recurrence_and_bispherical(s):
    """Two independent routes: the Lamb solver vs the JO series (120 terms, converged for
    s >= 2.6 to ~1e-12: terms decay like (2/s)^j) and vs the exact bispherical X^A."""
    out = _lamb.solve_axisymmetric(s)
    x11, x12 = _bispherical.xa_bispherical_scalar(s)
    assert out["X11A"] == pytest.approx(x11, rel=1e-12)
    assert out["X12A"] == pytest.approx(x12, rel=1e-12)
    eA, oA = _series(s, "A")
    eM, oM = _series(s, "M")
    eE, oE = _series(s, "E")
    pi = math.pi
    tol = 1e-10 if s > 2.9 else 2e-8
    assert out["P11"] == pytest.approx(6 * pi * oA, rel=tol)
    assert out["P12"] == pytest.approx(-6 * pi * eA, rel=tol)
    assert out["Q11"] == pytest.approx(-20 * pi * eM, rel=tol)
    assert out["Q12"] == pytest.approx(-20 * pi * oM, rel=tol)
    assert out["T11"] == pytest.approx(8 * pi / 3 * eE, rel=tol)
    assert out["T12"] == pytest.approx(8 * pi / 3 * oE, rel=tol)


def test_lamb_solver_near_contact_against_bispherical():
    # xi = 0.02: N = 169 modes; squeeze problem condition ~1e8, longdouble refinement
    out = _lamb.solve_axisymmetric(2.02)
    x11, x12 = _bispherical.xa_bispherical_scalar(2.02)
    assert out["X11A"] == pytest.approx(x11, rel=1e-11)
    assert out["X12A"] == pytest.approx(x12, rel=1e-11)


@pytest.mark.parametrize("s", [2.2, 4.0])
def test_reciprocal_theorem_force_in_expansion(s):
    """R_FE^T = R_SU: the force exerted on the fluid by sphere 1 in the expansion problem
    (boundary condition on sphere 1 only) is -(Edot/3) P11 and that of sphere 2 is -(Edot/3) P12
    (d-components); the two sides come from different solves (expansion vs translation)."""
    out = _lamb.solve_axisymmetric(s)
    assert out["FE11"] == pytest.approx(-out["P11"] / 3, rel=1e-10)
    assert out["FE21"] == pytest.approx(-out["P12"] / 3, rel=1e-10)


def test_strain_forces_match_jeffrey_1992_values():
    """X^G from the strain solve vs Jeffrey (1992) values as tabulated by Townsend/Wilson
    (Pecnut scalars file, s = 4: X11G = 0.110027539, |X12G| = 0.255391830; 9 digits)."""
    out = _lamb.solve_axisymmetric(4.0)
    assert out["XG11"] == pytest.approx(0.110027539, rel=1e-8)
    assert abs(out["XG12"]) == pytest.approx(0.255391830, rel=1e-8)


def _lub_value(name, xi):
    from micro.hydro import _basis
    from micro.hydro._table import load_table

    b = _basis.NAMES.index(name)
    return float(_basis.lub_eval(name, load_table().lub[b], np.array([xi]))[0][0])


def _solver_basis(xi):
    from micro.hydro import _basis

    out = _lamb.solve_axisymmetric(2 + xi)
    x11, x12 = _bispherical.xa_bispherical_scalar(2 + xi)
    out.update(X11A=x11, X12A=x12)
    g = _basis.basis_from_raw(np.array([xi]), {k: np.array([v]) for k, v in out.items()})
    return dict(zip(_basis.NAMES[:-1], g[:, 0]))


def test_lubrication_forms_agree_with_solver_in_overlap():
    """Multipole (Lamb) and lubrication routes at xi = 0.012 (N = 215): the lubrication forms
    have exact 1/xi, ln terms and fitted O(1)..O(xi^3 ln) terms; agreement to 1e-8 absolute in
    the regularised quantities (relative 1e-9 for the singular ones)."""
    xi = 0.012
    g = _solver_basis(xi)
    for name, v in g.items():
        assert _lub_value(name, xi) == pytest.approx(v, abs=1e-8), name


@pytest.mark.slow
def test_lubrication_overlap_with_solver_outside_fit_range():
    """xi = 1e-3 lies below the solver samples used for the fits (xi >= 1.5e-3): extrapolated
    lubrication forms vs a fresh solve (N = 724, ~30 s)."""
    xi = 1e-3
    g = _solver_basis(xi)
    for name, v in g.items():
        assert _lub_value(name, xi) == pytest.approx(v, abs=2e-8), name


# Pecnut/Wilson resistance scalars (note 3.6, verbatim rows, 9 digits) at s = 3 and 4:
# (Y11A, Y12A, |Y11B|, |Y12B|, Y11C, Y12C)
PECNUT_Y = {
    3.0: (1.09210175, -0.297175858, 0.0567464848, 0.185388140, 1.01798571, 0.0216646652),
    4.0: (1.04330302, -0.204476858, 0.0203314200, 0.0981522764, 1.00422573, 0.00845802368),
}


@pytest.mark.parametrize("s", [3.0, 4.0])
def test_transverse_solver_against_published_resistances(s):
    out = _lamb.solve_transverse(s)
    y11a, y12a, y11b, y12b, y11c, y12c = PECNUT_Y[s]
    assert out["Y11A"] == pytest.approx(y11a, rel=2e-8)
    assert out["Y12A"] == pytest.approx(y12a, rel=2e-8)
    assert abs(out["Y11B"]) == pytest.approx(y11b, rel=2e-8)
    assert abs(out["Y12B"]) == pytest.approx(y12b, rel=2e-8)
    assert out["Y11C"] == pytest.approx(y11c, rel=2e-8)
    # Y12C is small: Pecnut's absolute accuracy (~3e-10 here; converged in N, checked to N = 60)
    assert out["Y12C"] == pytest.approx(y12c, abs=5e-10)
    # reciprocal theorem: the 4x4 resistance matrix built from separate solves is symmetric
    assert out["asym"] < 1e-12


def test_transverse_mobility_against_wilson_code():
    """Mobility y^a from Wilson's code (Pecnut midfield file, note 3.6): s = 2.1, 3, 4."""
    for s, y11, y12 in ((2.1, 0.974064522, 0.417673571), (3.0, 0.998236742, 0.268565327),
                        (4.0, 0.999716298, 0.195313979)):
        out = _lamb.solve_transverse(s)
        assert out["y11a"] == pytest.approx(y11, rel=1e-8)
        assert out["y12a"] == pytest.approx(y12, rel=1e-8)
