"""Strip-theory equations (stripcore.fukuda) and their checks.

Sources of truth (named per test): docs/theory.md §7 checks 6 (zero-speed symmetry), 10 (long waves),
11 (load closure), 12 (ordinary = modified at V = 0); the explicit coefficient table of §5.4
against the load operator; docs/theory.md Appendix B (test hull TH-1 regression table, 1.5 %).
"""
import numpy as np
import pytest

import sections
import stripcore
from stripcore import fukuda
from stripcore.coefficients import section_coefficients

RHO, G = 1025.0, 9.81


@pytest.fixture(scope="module")
def s60():
    return stripcore.hulls.series60(0.70, n_stations=21)


def _cases(hull, lam, mus, fns):
    L = hull.length
    om = np.sqrt(G * 2 * np.pi / (np.asarray(lam) * L))
    U = np.asarray(fns) * np.sqrt(G * L)
    UU, MM, WW = np.meshgrid(U, mus, om, indexing="ij")
    K = WW ** 2 / G
    WE = WW - K * UU * np.cos(MM)
    return [a.ravel() for a in (WW, K, WE, MM, UU)]


@pytest.fixture(scope="module")
def s60_grid(s60):
    """Series 60 on a grid of speeds x headings x frequencies, coefficients computed once."""
    W, K, WE, MU, U = _cases(s60, np.linspace(0.4, 3.0, 6), np.radians([0, 30, 60, 90, 120, 150, 180]),
                             [0.0, 0.15, 0.3])
    coef = section_coefficients(s60.sections, np.abs(WE), "lewis", frequencies="table")
    return s60, (W, K, WE, MU, U), coef.added_mass.T, coef.damping.T


@pytest.mark.parametrize("theory", ["ordinary", "modified"])
@pytest.mark.parametrize("end_terms", [True, False])
def test_load_closure_every_case(s60_grid, theory, end_terms):
    """docs/theory.md §7 check 11: |Q(x_F)|, |M(x_F)| <= 1e-8 of their maxima, every speed, heading, frequency."""
    hull, (W, K, WE, MU, U), a, b = s60_grid
    model = fukuda.StripModel.from_hull(hull)
    WE = np.where(np.abs(WE) < 1e-3, 1e-3, WE)
    res = fukuda.run(model, a, b, W, K, WE, MU, U, hull.x, theory=theory, end_terms=end_terms)
    Q, M = res["Q"], res["M"]
    assert np.all(np.isfinite(Q)) and np.all(np.isfinite(M))
    assert np.all(np.abs(Q[:, -1]) <= 1e-8 * np.abs(Q).max(axis=1))
    assert np.all(np.abs(M[:, -1]) <= 1e-8 * np.abs(M).max(axis=1))
    assert res["closure"].max() <= 1e-8


def test_closure_with_kg_above_kb_and_user_weights(s60):
    """docs/theory.md §5.10 + check 11: with KG != KB the rho g V (KB - KG) couple keeps the closure exact."""
    w = 1.05 * RHO * np.asarray(s60.area) * (1 + 0.1 * np.cos(np.pi * s60.x / s60.length))
    w *= RHO * s60.volume / (s60.weights @ w)
    hull = s60.with_mass(mass_per_length=w, kg=s60.draft, mass_rtol=0.02)
    ds = stripcore.rao(hull, wavelength_over_length=[0.7, 1.0, 1.5], wave_direction=np.radians([120, 180]),
                       froude_number=[0.0, 0.2])
    assert ds.attrs["max_load_closure"] <= 1e-8
    assert hull.mass.kind == "user"


def test_operator_equals_explicit_coefficient_table(s60_grid):
    """docs/theory.md §5.4/§5.6: the free-end operator gives exactly the explicit coefficient table (both theories)."""
    hull, (W, K, WE, MU, U), a, b = s60_grid
    model = fukuda.StripModel.from_hull(hull)
    WE = np.where(np.abs(WE) < 1e-3, 1e-3, WE)
    for theory in ("ordinary", "modified"):
        for ends in (True, False):
            ops = fukuda.operator(model, a, b, W[:, None], K[:, None], WE[:, None], MU[:, None], U[:, None],
                                  theory=theory, end_terms=ends)
            Z, F = fukuda.system(model, ops, U[:, None])
            Zt = fukuda.impedance(fukuda.coefficients(model, a, b, WE, U, theory=theory, end_terms=ends), WE)
            scale = np.abs(Zt).max(axis=(1, 2))[:, None, None]
            assert np.abs(Z - Zt).max() / scale.min() < 1e-10 or np.all(np.abs(Z - Zt) <= 1e-10 * scale)


def test_zero_speed_symmetry_and_theories_coincide(s60_grid):
    """docs/theory.md §7 check 6 (d = D, e = E at V = 0) and check 12 (ordinary = modified at V = 0)."""
    hull, (W, K, WE, MU, U), a, b = s60_grid
    model = fukuda.StripModel.from_hull(hull)
    z = U == 0
    co = fukuda.coefficients(model, a[z], b[z], WE[z], U[z], theory="ordinary")
    cm = fukuda.coefficients(model, a[z], b[z], WE[z], U[z], theory="modified")
    np.testing.assert_allclose(co["d"], co["D"], rtol=1e-13)
    np.testing.assert_allclose(co["e"], co["E"], rtol=1e-13)
    for k in ("a", "b", "c", "d", "e", "g", "A", "B", "C", "D", "E", "G"):
        np.testing.assert_allclose(co[k], cm[k], rtol=1e-12, atol=1e-12 * np.abs(co[k]).max())
    # with speed the symmetry is broken (the check can fail)
    s = U > 0
    cs = fukuda.coefficients(model, a[s], b[s], WE[s], U[s], theory="ordinary")
    assert np.abs(cs["e"] - cs["E"]).max() > 1e-3 * np.abs(cs["E"]).max()


def test_fore_aft_symmetric_hull_damping_coupling_antisymmetric():
    """docs/theory.md §7 check 6: fore-aft symmetric hull, ordinary theory, e = -E at any speed (with V > 0)."""
    hull = stripcore.hulls.wigley("I", n_stations=21)
    model = fukuda.StripModel.from_hull(hull)
    om = np.array([4.0, 5.0, 6.0])
    coef = section_coefficients(hull.sections, om, "lewis")
    a, b = coef.added_mass.T, coef.damping.T
    V = np.full(3, 1.0)
    c = fukuda.coefficients(model, a, b, om, V, theory="ordinary")
    c0 = fukuda.coefficients(model, a, b, om, 0 * V, theory="ordinary")
    np.testing.assert_allclose(c0["e"], c0["E"], rtol=1e-10, atol=1e-12 * np.abs(c0["E"]).max())
    # hull symmetric: E(V=0) = int N' xi ~ 0; the speed parts are equal and opposite
    assert np.abs(c["e"] + c["E"]).max() <= 1e-8 * np.abs(c["e"]).max()
    assert np.abs(c["e"]).max() > 0


@pytest.mark.parametrize("theory", ["ordinary", "modified"])
def test_long_wave_limits(s60, theory):
    """docs/theory.md §7 check 10 / §5.9: lambda/L = 20, headings 90-180 deg, Fn 0-0.3: heave -> 1,
    pitch/(k zeta) -> |cos mu|, shear and moment -> 0 (and keep falling as lambda grows: lambda/L = 160)."""
    mus = np.radians([90, 120, 135, 150, 180])
    ds = stripcore.rao(s60, wavelength_over_length=[20.0, 160.0], wave_direction=mus,
                       froude_number=[0.0, 0.1, 0.2, 0.3], theory=theory)
    nd = stripcore.nondimensional(ds)
    h = nd.heave.values[..., 0]
    p = nd.pitch.values[..., 0]
    assert np.abs(h - 1).max() < 0.01
    assert np.abs(p - np.abs(np.cos(mus))[None, :]).max() < 0.04
    # zero speed is much closer (O(k) deviations only)
    assert np.abs(h[0] - 1).max() < 0.003 and np.abs(p[0] - np.abs(np.cos(mus))).max() < 0.003
    m = nd.vertical_bending_moment.values.max(axis=-1)
    q = nd.vertical_shear_force.values.max(axis=-1)
    assert m[..., 0].max() < 5e-4 and q[..., 0].max() < 1.5e-3      # peaks near lambda/L = 1 are ~0.02 / ~0.05
    assert np.all(m[..., 1] < 0.6 * m[..., 0]) and np.all(q[..., 1] < 0.6 * q[..., 0])


# --------------------------------------------------------------------------- TH-1 (docs/theory.md Appendix B)
TH1 = np.array([
    [3.00, 0, 1.447, 0.9091, 0.9383, 0.01213, 0.00360], [2.00, 0, 1.772, 0.7958, 0.8602, 0.02356, 0.00697],
    [1.50, 0, 2.047, 0.6496, 0.7568, 0.03541, 0.01042], [1.25, 0, 2.242, 0.5185, 0.6610, 0.04370, 0.01278],
    [1.00, 0, 2.507, 0.3181, 0.5057, 0.05213, 0.01507], [0.80, 0, 2.802, 0.1140, 0.3113, 0.05391, 0.01531],
    [0.60, 0, 3.236, 0.1711, 0.0599, 0.03871, 0.01046], [3.00, 6.26, 1.866, 0.9991, 1.0252, 0.00962, 0.00299],
    [2.00, 6.26, 2.400, 0.9808, 1.0505, 0.01833, 0.00583], [1.50, 6.26, 2.884, 0.9827, 1.0999, 0.02572, 0.00863],
    [1.25, 6.26, 3.247, 1.0474, 1.1797, 0.02875, 0.01065], [1.00, 6.26, 3.762, 0.9349, 1.1691, 0.04542, 0.01690],
    [0.80, 6.26, 4.372, 0.0837, 0.2275, 0.05767, 0.01714], [0.60, 6.26, 5.329, 0.0446, 0.0152, 0.02809, 0.00715]])


def th1_hull():
    """TH-1: L 100 m, B(x) = 16 (1 - (2x/L)^2), T 6 m, Lewis sigma 0.85, 81 stations, m_s = rho A, KG = KB."""
    L, T = 100.0, 6.0
    x = np.linspace(-50, 50, 81)
    B = 16 * (1 - (2 * x / L) ** 2)
    secs = [sections.Section.lewis_form(b, T, 0.85, n=201) if b > 0 else None for b in B]
    hull = stripcore.Hull.from_sections(x, secs, length=L, draft=T)
    return hull.with_mass(mass_per_length=RHO * np.asarray(hull.area))


def test_th1_regression_table():
    """docs/theory.md Appendix B: TH-1 (ordinary theory, head seas, Lewis + Ursell-Tasai) within 1.5 %."""
    hull = th1_hull()
    emb = stripcore.hulls.th1()
    assert emb.volume == pytest.approx(hull.volume, rel=1e-14) and np.array_equal(emb.x, hull.x)
    assert abs(hull.mass.pitch_gyradius / hull.length - 1 / np.sqrt(20)) < 1e-3
    L, Bm = 100.0, 16.0
    for V in (0.0, 6.26):
        rows = TH1[TH1[:, 1] == V]
        ds = stripcore.rao(hull, wavelength_over_length=rows[:, 0], wave_direction=np.pi, forward_speed=V,
                           x=[-25.0, 0.0], theory="ordinary", section_method="lewis")
        we = ds.encounter_omega.values[0, 0] * np.sqrt(L / G)
        h = np.abs(ds.heave.values[0, 0])
        p = np.abs(ds.pitch.values[0, 0]) / ds.wavenumber.values
        q = np.abs(ds.vertical_shear_force.values[0, 0, :, 0]) / (RHO * G * Bm * L)
        m = np.abs(ds.vertical_bending_moment.values[0, 0, :, 1]) / (RHO * G * Bm * L ** 2)
        for got, col in ((we, 2), (h, 3), (p, 4), (q, 5), (m, 6)):
            np.testing.assert_allclose(got, rows[:, col], rtol=0.015)
        assert ds.attrs["max_load_closure"] < 1e-10


def test_timman_newman_modified_not_ordinary():
    """docs/theory.md §5.8 / check 6: fore-aft symmetric hull with pointed ends, the speed parts of the heave-pitch
    coupling impedances are equal and opposite for the modified set; the ordinary set lacks the
    (V/omega_e^2) int N' terms and breaks it."""
    hull = stripcore.hulls.wigley("I", n_stations=41)
    model = fukuda.StripModel.from_hull(hull)
    om = np.array([4.0, 6.0, 8.0])
    coef = section_coefficients(hull.sections, om, "lewis")
    a, b = coef.added_mass.T, coef.damping.T
    out = {}
    for th in ("ordinary", "modified"):
        Z0 = fukuda.impedance(fukuda.coefficients(model, a, b, om, 0 * om, theory=th), om)
        Z1 = fukuda.impedance(fukuda.coefficients(model, a, b, om, 0 * om + 1.5, theory=th), om)
        d = Z1 - Z0
        out[th] = np.abs(d[:, 0, 1] + d[:, 1, 0]) / np.abs(d[:, 0, 1])
    assert out["modified"].max() < 1e-10
    assert out["ordinary"].min() > 0.1


@pytest.mark.parametrize("theory", ["ordinary", "modified"])
def test_blunt_ends_closure_and_end_term_option(theory):
    """docs/theory.md §5.8/§5.7: with blunt ends (box barge, m' != 0 at x_A and x_F) the end terms matter; the loads
    close to round-off both with them (STF) and without them (KKJ), and the two options differ at speed only."""
    x = np.linspace(-50, 50, 21)
    hull = stripcore.Hull.from_sections(x, [sections.Section.rectangle(16.0, 6.0) for _ in x], length=100.0)
    kw = dict(wavelength_over_length=[0.8, 1.2, 2.0], wave_direction=np.radians([120, 180]), theory=theory)
    out = {}
    for ends in (True, False):
        for U in (0.0, 6.0):
            ds = stripcore.rao(hull, forward_speed=U, end_terms=ends, **kw)
            assert ds.attrs["max_load_closure"] <= 1e-8
            out[ends, U] = ds.heave.values
    np.testing.assert_allclose(out[True, 0.0], out[False, 0.0], rtol=1e-12)
    assert np.abs(out[True, 6.0] - out[False, 6.0]).max() > 1e-3
