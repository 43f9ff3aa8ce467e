"""STF sectional excitation (stripcore.excitation) and rao(..., excitation="stf").

Sources of truth (named per test): closed-form Froude–Krylov force of a flat-bottomed wall-sided section
and the identity int phi_3 n_z dl = -(a33 - i b33/omega)/rho (docs/theory.md §5.8: with e^{kz} constant on the
bottom the STF forces equal the relative-motion bracket with d* = T); docs/theory.md §7 checks 10 (long waves)
and 11 (load closure); the ShipX/VERES S175 run (code to code: VERES is an STF code).
"""
import numpy as np
import pytest

import sections
import stripcore
from stripcore import fukuda
from stripcore.coefficients import section_coefficients
from stripcore.errors import CaseError
from stripcore.excitation import stf_excitation

RHO, G = 1025.0, 9.81


def test_wall_sided_box_equals_relative_motion_with_draught_as_smith_depth():
    """Rectangle sections (sharp corners): F_FK = 2 rho g y_w e^{-kT} C_e exactly (the sides have n_z = 0,
    e^{kz} = e^{-kT} on the bottom), and in head seas at zero speed F_D = (-omega^2 a33 + i omega b33) e^{-kT},
    the relative-motion bracket with the Smith depth sigma T = T (docs/theory.md §5.2, §5.8)."""
    B, T = 16.0, 6.0
    secs = [sections.Section.rectangle(B, T), sections.Section.rectangle(0.8 * B, T)]
    x = np.array([-10.0, 10.0])
    om = np.linspace(0.3, 1.4, 7)
    k = om ** 2 / G
    coef = section_coefficients(secs, om, "frank", rho=RHO, g=G, frequencies="exact", keep_potentials=True)
    for mu in (np.pi, 0.75 * np.pi, 0.5 * np.pi):
        mus = np.full(om.size, mu)
        exc = stf_excitation(secs, x, om, k, om, mus, grid=coef.grid, potentials=coef.potentials, rho=RHO, g=G)
        for i, s in enumerate(secs):
            yw = s.half_breadth
            ce = np.sinc(k * yw * np.sin(mu) / np.pi)
            phase = np.exp(-1j * k * x[i] * np.cos(mu))
            fk = 2 * RHO * G * yw * np.exp(-k * T) * ce * phase
            np.testing.assert_allclose(exc.froude_krylov[:, i], fk, rtol=2e-5)
        if mu == np.pi:
            for i in range(2):
                fd = (-om ** 2 * coef.added_mass[i] + 1j * om * coef.damping[i]) * np.exp(-k * T)
                fd = fd * np.exp(1j * k * x[i])
                # the same panellings and potentials as a33, b33: equal to round-off
                assert np.abs(exc.diffraction[:, i] - fd).max() <= 1e-10 * np.abs(fd).max()


@pytest.fixture(scope="module")
def s60():
    return stripcore.hulls.series60(0.70, n_stations=15)


@pytest.mark.parametrize("theory", ["modified"])
def test_stf_long_waves_and_load_closure(s60, theory):
    """docs/theory.md §7 checks 10 and 11 with the STF excitation: lambda/L = 20 gives heave -> 1 and
    pitch/(k zeta) -> |cos mu| (2 % at Fn 0.2), and |Q|, |M| at the bow <= 1e-8 of their maxima in
    every case (the excitation enters the same conservation-form operator)."""
    mus = np.radians([90.0, 135.0, 180.0])
    ds = stripcore.rao(s60, wavelength_over_length=[0.5, 1.0, 1.5, 20.0], wave_direction=mus,
                       froude_number=[0.0, 0.2], section_method="frank", theory=theory, excitation="stf")
    assert ds.attrs["excitation"] == "stf"
    assert float(ds.load_closure.max()) <= 1e-8
    nd = stripcore.nondimensional(ds)
    long = nd.isel(omega=-1)
    np.testing.assert_allclose(long.heave.values, 1.0, atol=0.02)
    np.testing.assert_allclose(long.pitch.values, np.abs(np.cos(mus))[None, :] + 0 * long.pitch.values, atol=0.02)


def test_stf_table_interpolation_error_measured(s60):
    """With many encounter frequencies the potentials are interpolated on the |omega_e| table; the
    interpolation error of the diffraction force is measured at the table midpoints and reported
    (below the coefficient table's 0.1 % tolerance on this hull)."""
    ds = stripcore.rao(s60, wavelength_over_length=np.linspace(0.4, 3.0, 16), wave_direction=np.radians([120, 180]),
                       froude_number=[0.0, 0.2], section_method="frank", excitation="stf", theory="modified")
    assert ds.attrs["section_frequencies"] == "table"
    assert 0.0 < ds.attrs["excitation_table_error"] <= 1e-3


@pytest.mark.parametrize("frequencies, tolerance", [("exact", 1e-10), ("table", 1e-3)])
def test_stf_integrates_the_potentials_the_coefficients_were_solved_with(s60, frequencies, tolerance):
    """In the long-wave limit of the integrand (k -> 0 at a finite encounter frequency, head seas) the STF
    diffraction force is rho omega omega_e int phi_3 n_z dl = -omega omega_e a33 + i omega b33 (truth: the
    Frank added mass and damping are that pressure integral of the same potentials, docs/theory.md §4.6,
    §5.8). On every Series 60 station, corners included, it equals the coefficient run's a33, b33: to
    round-off with exact frequencies (the same panellings, potentials and Richardson pair), and within the
    measured table tolerance (0.1 %) when both are interpolated from the |omega_e| table."""
    om = np.array([0.4, 0.7, 1.0, 1.4]) if frequencies == "exact" else np.linspace(0.35, 1.5, 25)
    coef = section_coefficients(s60.sections, om, "frank", rho=RHO, g=G, frequencies=frequencies,
                                keep_potentials=True)
    assert coef.frequencies == frequencies
    plain = section_coefficients(s60.sections, om, "frank", rho=RHO, g=G, frequencies=frequencies)
    assert plain.potentials is None
    np.testing.assert_array_equal(coef.added_mass, plain.added_mass)
    model = fukuda.StripModel.from_hull(s60)
    exc = stf_excitation(s60.sections, model.x, om, np.full(om.size, 1e-14), om, np.full(om.size, np.pi),
                         grid=coef.grid, potentials=coef.potentials, rho=RHO, g=G)
    ref = -om[:, None] ** 2 * coef.added_mass.T + 1j * om[:, None] * coef.damping.T
    assert np.abs(exc.diffraction - ref).max() <= tolerance * np.abs(ref).max()
    recorded = [p for p in coef.potentials if p is not None]
    assert exc.panels == [None if p is None else (p[0].panels, p[1].panels) for p in coef.potentials]
    assert all(fine.panels == 2 * coarse.panels for coarse, fine in recorded)
    if frequencies == "table":
        assert 0.0 < exc.table_error <= 1e-3
    with pytest.raises(ValueError, match="potentials"):
        stf_excitation(s60.sections, model.x, om, om ** 2 / G, om, np.full(om.size, np.pi), grid=coef.grid,
                       potentials=None, rho=RHO, g=G)


def test_keep_potentials_is_frank_only_and_shared_by_equal_stations():
    """keep_potentials records one (coarse, fine) pair per station, shared (memoised) by stations of equal
    shape, over the frequencies solved; other methods have no contour potentials (ValueError)."""
    box = sections.Section.rectangle(16.0, 6.0)
    om = np.array([0.5, 0.8, 1.1])
    c = section_coefficients([None, box, box], om, "frank", rho=RHO, g=G, frequencies="exact", keep_potentials=True)
    assert c.potentials[0] is None and c.potentials[1] is c.potentials[2]
    coarse, fine = c.potentials[1]
    assert fine.panels == 2 * coarse.panels and coarse.dofs == ("Heave",)
    np.testing.assert_array_equal(coarse.omega, om)
    assert coarse.potential.shape == (om.size, 1, 2 * coarse.panels)
    with pytest.raises(ValueError, match="keep_potentials"):
        section_coefficients([box], om, "lewis", keep_potentials=True)


def test_stf_needs_frank_and_a_known_name(s60):
    """Bad requests: STF with a section method that has no contour potentials, or an unknown name."""
    with pytest.raises(CaseError, match="section_method='frank'"):
        stripcore.rao(s60, omega=[0.5], section_method="lewis", excitation="stf")
    with pytest.raises(CaseError, match="theory='modified'"):
        stripcore.rao(s60, omega=[0.5], section_method="frank", excitation="stf", theory="ordinary")
    with pytest.raises(CaseError, match="excitation must be one of"):
        stripcore.rao(s60, omega=[0.5], excitation="diffraction")


def test_operator_wave_loads_replace_the_relative_motion_terms(s60):
    """Passing the relative-motion forces themselves as wave_loads (F_FK = 2 rho g y_w zeta*,
    F_D = (-omega omega_e m' + i omega N') zeta*) reproduces the modified theory exactly: its wave flux is
    -F_D/(i omega_e) (docs/theory.md §5.3 rule m' -> m' - i N'/omega_e)."""
    model = fukuda.StripModel.from_hull(s60)
    om = np.array([0.4, 0.6, 0.8])[:, None]
    k = om ** 2 / G
    mu = np.full_like(om, 0.8 * np.pi)
    U = np.full_like(om, 5.0)
    we = om - k * U * np.cos(mu)
    coef = section_coefficients(s60.sections, np.abs(we).ravel(), "lewis", frequencies="exact")
    a, b = coef.added_mass.T, coef.damping.T
    zs = fukuda.wave_factor(model, k, mu)
    yw = model.half_breadth[None, :]
    loads = (2 * RHO * G * yw * zs, (-om * we * a + 1j * om * b) * zs)
    r0 = fukuda.run(model, a, b, om, k, we, mu, U, model.x, theory="modified")
    r1 = fukuda.run(model, a, b, om, k, we, mu, U, model.x, theory="modified", wave_loads=loads)
    for key in ("heave", "pitch", "Q", "M"):
        np.testing.assert_allclose(r1[key], r0[key], rtol=1e-12, atol=1e-12 * np.abs(r0[key]).max())
