"""Tests of the Ursell–Tasai multipole solution (sections.multipole) and its routes.

Truths, named per test: Ursell's (1949) semicircle heave solution as computed in
validation/section2d_semicircle_ursell_vugts (6 multipoles; damping biased high
above Ka = 1, see its SOURCE.md); the converged semicircle and Lewis tables of
docs/theory.md §3.7; exact limits (mu33(inf) = 1, mu22(inf) = 4/pi^2, roll of a circle
about its centre = 0); the energy relation b = rho g^2 Abar^2 / omega^3; the
Kramers–Kronig relation; reciprocity a24 = a42.
"""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reference_tables import LEWIS_TEST_VECTOR, SEMICIRCLE, SEMICIRCLE_NU33_CONVERGED
from sections import ConvergenceError
from sections.lewis import admissible_range, lewis_map
from sections.multipole import infinite_frequency_added_mass, move_roll_axis, solve

G = 9.81
RHO = 1025.0
CIRCLE = lewis_map(1.0, 1.0, np.pi / 4)  # exact semicircle of radius 1: c = [1, 0, 0]
AREA = np.pi / 2

THEORY_SEMICIRCLE = SEMICIRCLE  # docs/theory.md §3.7 (tests/reference_tables.py)
THEORY_LEWIS = LEWIS_TEST_VECTOR


def _omega(K, length=1.0):
    return np.sqrt(np.asarray(K) * G / length)


def _within(value, table, rel):
    """|value - table| within rel of the table, allowing the table's own 4-decimal rounding."""
    return np.abs(value - table) <= rel * np.abs(table) + 0.5e-4


def test_semicircle_heave_against_ursell_file(validation_dir):
    """a33/(rho A) within 0.2 % of the Ursell file over Ka = 0.05-2.5; b33 within 0.2 % up to
    Ka = 1 (the file's damping runs high above, SOURCE.md)."""
    data = np.genfromtxt(validation_dir / "section2d_semicircle_ursell_vugts" /
                         "ursell1949_semicircle_heave_computed.csv", delimiter=",", names=True)
    sel = data["Ka"] >= 0.05 - 1e-9
    ka = data["Ka"][sel]
    res = solve(CIRCLE, _omega(ka), dofs=("Heave",))
    mu = res.added_mass[:, 0, 0] / (RHO * AREA)
    nu_star = res.damping[:, 0, 0] / (RHO * AREA) / np.sqrt(G)  # b/(rho A) sqrt(R/g)
    assert np.all(np.abs(mu / data["a33_star"][sel] - 1) < 2e-3)
    low = ka <= 1.0 + 1e-9
    assert np.all(np.abs(nu_star[low] / data["b33_star"][sel][low] - 1) < 2e-3)
    # above Ka = 1 the file is biased high by up to +0.5 %: we must lie below it, not on it
    high = ka > 1.5
    assert np.all(nu_star[high] < data["b33_star"][sel][high])
    amp = np.abs(res.wave_amplitude[:, 0])
    assert np.all(np.abs(amp[low] / data["wave_amp_ratio_Abar"][sel][low] - 1) < 2e-3)


def test_semicircle_heave_and_sway_against_theory_table():
    """docs/theory.md §3.7 semicircle: heave within 0.2 %, sway within 0.3 %; converged damping
    nu33(2.0) = 0.12075 and nu33(2.5) = 0.07287 (60-multipole and extrapolated Frank)."""
    kr = THEORY_SEMICIRCLE[:, 0]
    om = _omega(kr)
    res = solve(CIRCLE, om)
    mu33 = res.added_mass[:, 1, 1] / (RHO * AREA)
    nu33 = res.damping[:, 1, 1] / (RHO * AREA * om)
    mu22 = res.added_mass[:, 0, 0] / (RHO * AREA)
    nu22 = res.damping[:, 0, 0] / (RHO * AREA * om)
    amp3, amp2 = np.abs(res.wave_amplitude[:, 1]), np.abs(res.wave_amplitude[:, 0])
    t = THEORY_SEMICIRCLE
    assert np.all(_within(mu33, t[:, 1], 2e-3)) and np.all(_within(nu33, t[:, 2], 2e-3))
    assert np.all(_within(amp3, t[:, 3], 2e-3))
    assert np.all(_within(mu22, t[:, 4], 3e-3)) and np.all(_within(nu22, t[:, 5], 3e-3))
    assert np.all(_within(amp2, t[:, 6], 3e-3))
    hi = solve(CIRCLE, _omega([2.0, 2.5]), dofs=("Heave",))
    nu_hi = hi.damping[:, 0, 0] / (RHO * AREA * _omega([2.0, 2.5]))
    np.testing.assert_allclose(nu_hi, [SEMICIRCLE_NU33_CONVERGED[2.0], SEMICIRCLE_NU33_CONVERGED[2.5]], rtol=2e-3)


def test_semicircle_roll_about_centre_vanishes():
    """A circle rolling about its centre displaces no water: a44 = b44 = a24 = 0 (docs/theory.md §3.7)."""
    om = _omega([0.1, 0.5, 1.0, 2.0])
    res = solve(CIRCLE, om)
    ref = RHO * AREA
    for j, k in ((2, 2), (0, 2), (2, 0)):
        assert np.all(np.abs(res.added_mass[:, j, k]) < 1e-10 * ref)
        assert np.all(np.abs(res.damping[:, j, k]) < 1e-10 * ref * om)
    assert np.all(np.abs(res.wave_amplitude[:, 2]) < 1e-10)


def test_infinite_frequency_limits():
    """Semicircle: mu33(inf) = 1 and mu22(inf) = 4/pi^2 (docs/theory.md §3.7), to 1e-4; and the
    finite-frequency heave added mass approaches mu33(inf) at large KR."""
    a_inf = infinite_frequency_added_mass(CIRCLE, rho=RHO) / (RHO * AREA)
    assert a_inf[1, 1] == pytest.approx(1.0, abs=1e-4)
    assert a_inf[0, 0] == pytest.approx(4 / np.pi**2, abs=1e-4)
    assert abs(a_inf[2, 2]) < 1e-10
    far = solve(CIRCLE, _omega([30.0]), dofs=("Heave",), strict=False)
    assert far.added_mass[0, 0, 0] / (RHO * AREA) == pytest.approx(1.0, abs=0.03)


def test_lewis_test_vector_table():
    """docs/theory.md §3.7 Lewis form H0 = 1.6, sigma = 0.92 (roll about O with n4): every
    coefficient within 0.3 % (plus the table's rounding)."""
    m = lewis_map(1.6, 1.0, 0.92)
    kyw = THEORY_LEWIS[:, 0]
    om = _omega(kyw, 1.6)
    res = solve(m, om)
    A, yw = m.area, 1.6
    ours = np.column_stack([
        res.added_mass[:, 1, 1] / (RHO * A), res.damping[:, 1, 1] / (RHO * A * om),
        res.added_mass[:, 0, 0] / (RHO * A), res.damping[:, 0, 0] / (RHO * A * om),
        res.added_mass[:, 2, 2] / (RHO * A * yw**2), res.damping[:, 2, 2] / (RHO * A * yw**2 * om)])
    assert np.all(_within(ours, THEORY_LEWIS[:, 1:], 3e-3)), ours / THEORY_LEWIS[:, 1:] - 1


def test_reciprocity_sway_roll():
    """a24 = a42 and b24 = b42 (docs/theory.md §7 check 6) on a Lewis form."""
    m = lewis_map(1.3, 1.0, 0.85)
    res = solve(m, _omega(np.linspace(0.1, 2.0, 12)), tolerance=5e-5)
    scale_a = np.abs(res.added_mass[:, 0, 2]).max()
    scale_b = np.abs(res.damping[:, 0, 2]).max()
    np.testing.assert_allclose(res.added_mass[:, 0, 2], res.added_mass[:, 2, 0], atol=2e-4 * scale_a)
    np.testing.assert_allclose(res.damping[:, 0, 2], res.damping[:, 2, 0], atol=2e-4 * scale_b)


def _energy_error(res, om):
    amp = np.abs(res.wave_amplitude)
    b_far = RHO * G**2 * amp**2 / om[:, None] ** 3
    b = np.diagonal(res.damping, axis1=1, axis2=2)
    return np.abs(b - b_far) / np.maximum(b_far, 1e-12 * b_far.max())


@pytest.mark.parametrize("h0, sigma", [(1.0, np.pi / 4), (1.6, 0.92), (0.5, 0.7), (2.5, 0.98), (1.2, 0.6)])
def test_energy_relation(h0, sigma):
    """Damping from the pressure integral equals rho g^2 Abar^2/omega^3 (two-sided radiation,
    docs/theory.md §3.5) within 0.5 %, heave, sway and (where it radiates) roll."""
    m = lewis_map(h0, 1.0, sigma)
    om = _omega(np.linspace(0.05, 2.5, 15), h0)
    res = solve(m, om)
    err = _energy_error(res, om)
    radiating = np.abs(res.wave_amplitude) > 1e-6
    assert np.all(err[radiating] < 5e-3)


def test_kramers_kronig_semicircle_heave():
    """a(w) = a(inf) + (2/pi) PV int_0^inf b(w')/(w'^2 - w^2) dw' with a(inf) = rho pi R^2/2
    reproduces mu33 = 0.8782, 0.6448, 0.6050, 0.7265 at KR = 0.25, 0.5, 1, 2 (docs/theory.md §7 check 8)
    within 0.5 %."""
    # b on a Gauss-Legendre grid in omega up to KR = 40, plus a power-law tail
    w_max = _omega(40.0)
    edges = np.concatenate([[1e-6], np.geomspace(0.05, w_max, 40)])
    xg, wg = np.polynomial.legendre.leggauss(12)
    nodes = np.concatenate([0.5 * (b - a) * xg + 0.5 * (a + b) for a, b in zip(edges[:-1], edges[1:])])
    weights = np.concatenate([0.5 * (b - a) * wg for a, b in zip(edges[:-1], edges[1:])])
    b = solve(CIRCLE, nodes, dofs=("Heave",), strict=False).damping[:, 0, 0]
    # tail: b ~ C w^-p fitted on the last decade
    last = nodes > 0.5 * w_max
    p, logc = np.polyfit(np.log(nodes[last]), np.log(b[last]), 1)
    a_inf = RHO * AREA
    kr = np.array([0.25, 0.5, 1.0, 2.0])
    expected = np.array([0.8782, 0.6448, 0.6050, 0.7265])
    for w0, mu in zip(_omega(kr), expected):
        b0 = solve(CIRCLE, [w0], dofs=("Heave",)).damping[0, 0, 0]
        # subtract the pole: PV int_0^W dw/(w^2 - w0^2) = ln((W - w0)/(W + w0)) / (2 w0)
        regular = np.sum(weights * (b - b0) / (nodes**2 - w0**2))
        pv_const = b0 * np.log((w_max - w0) / (w_max + w0)) / (2 * w0)
        tail_nodes = np.geomspace(w_max, 1e3 * w_max, 2000)
        tail = np.trapezoid(np.exp(logc) * tail_nodes**p / (tail_nodes**2 - w0**2), tail_nodes)
        a = a_inf + 2 / np.pi * (regular + pv_const + tail)
        assert a / (RHO * AREA) == pytest.approx(mu, rel=5e-3)


def test_tolerance_controls_the_error():
    """Tightening the tolerance converges the coefficients (truth: the 64-multipole solution):
    on the semicircle the coefficient error stays below the misfit tolerance (module notes)."""
    om = _omega([0.3, 1.0, 2.0])
    ref = solve(CIRCLE, om, min_multipoles=64, max_multipoles=64, strict=False)
    default = solve(CIRCLE, om)
    loose = solve(CIRCLE, om, tolerance=3e-3)
    for res, bound in ((default, 2e-4), (loose, 3e-3)):
        for j in range(3):
            if j == 2:
                continue
            err_a = np.abs(res.added_mass[:, j, j] / ref.added_mass[:, j, j] - 1)
            err_b = np.abs(res.damping[:, j, j] / ref.damping[:, j, j] - 1)
            assert err_a.max() < bound and err_b.max() < bound
    assert np.all(default.residual <= 2e-4)
    assert np.all(loose.multipoles <= default.multipoles)


def test_unreachable_tolerance_raises():
    """strict=True fails loudly instead of returning an unconverged answer (docs/design.md Numerics)."""
    with pytest.raises(ConvergenceError, match="misfit"):
        solve(CIRCLE, _omega([2.0]), tolerance=1e-9, max_multipoles=12)
    res = solve(CIRCLE, _omega([2.0]), tolerance=1e-9, max_multipoles=12, strict=False)
    assert np.all(res.residual[:, :2] > 1e-9) and np.all(np.isfinite(res.added_mass))


def test_move_roll_axis_matches_the_circle_identity_and_inverts():
    """For a circle n4 = 0 about O, so about a point z_R: a44 = z_R^2 a22, a24 = z_R a22
    (geometry: n4^R = n4 + z_R n2); moving back restores the original."""
    res = solve(CIRCLE, _omega([0.5, 1.0]))
    moved = move_roll_axis(res.added_mass, -0.3)
    np.testing.assert_allclose(moved[:, 2, 2], 0.09 * res.added_mass[:, 0, 0], rtol=1e-9)
    np.testing.assert_allclose(moved[:, 0, 2], -0.3 * res.added_mass[:, 0, 0], rtol=1e-9)
    np.testing.assert_allclose(move_roll_axis(moved, 0.3), res.added_mass, atol=1e-9 * RHO)


def test_unvalent_map_is_rejected():
    from sections.mapping import ConformalMap

    looped = ConformalMap([1.0, 0.0, -0.5])  # a3 = -0.5 < -1/3: looped Lewis form
    with pytest.raises(ValueError, match="not one-to-one"):
        solve(looped, [1.0])


@settings(max_examples=40, deadline=None)
@given(h0=st.floats(0.3, 3.0), frac=st.floats(0.05, 0.95), kt=st.floats(0.01, 3.0))
def test_random_lewis_forms_are_physical(h0, frac, kt):
    """Random admissible Lewis forms (away from the cusps): finite coefficients, added mass > 0,
    damping >= 0, energy relation within 0.5 %, reciprocity (hypothesis property test)."""
    smin, smax = admissible_range(h0)
    sigma = smin + (min(smax, 1.05) - smin) * frac
    m = lewis_map(h0, 1.0, sigma)
    om = _omega([kt])
    res = solve(m, om, strict=False)
    assert np.all(np.isfinite(res.added_mass)) and np.all(np.isfinite(res.damping))
    assert res.added_mass[0, 1, 1] > 0 and res.added_mass[0, 0, 0] > 0
    assert np.all(np.diagonal(res.damping[0]) >= -1e-12 * np.abs(res.damping).max())
    if res.residual.max() <= 2e-4:
        radiating = np.abs(res.wave_amplitude) > 1e-4
        assert np.all(_energy_error(res, om)[radiating] < 5e-3)
        scale = np.abs(res.added_mass[0, 0, 0]) + abs(res.added_mass[0, 2, 2])
        assert abs(res.added_mass[0, 0, 2] - res.added_mass[0, 2, 0]) < 1e-3 * scale
