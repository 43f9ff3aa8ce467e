"""Wave kinematics (stripcore.waves) and the oblique-wave breadth factor.

Sources of truth: docs/theory.md §5.1-5.2 (omega_e = omega - k U cos mu, Smith factor exp(-k sigma T),
Ce = sin(k y_w sin mu)/(k y_w sin mu)); the Froude-Krylov force on a wall-sided box in closed form /
by direct quadrature of the incident-wave pressure; beam-sea symmetry (pitch = 0 for a fore-aft
symmetric hull at zero speed).
"""
import numpy as np
import pytest
from scipy.integrate import quad

import sections
import stripcore
from stripcore import waves

G = 9.81


def test_wavenumber_and_encounter_frequency_signs():
    """docs/theory.md §5.1: deep water k = omega^2/g; head seas omega_e = omega + kU; following seas can be < 0."""
    om = np.array([0.3, 0.6, 1.0])
    k = waves.wavenumber(om)
    np.testing.assert_allclose(k, om ** 2 / G, rtol=1e-15)
    np.testing.assert_allclose(waves.encounter_frequency(om, np.pi, 5.0), om + k * 5.0, rtol=1e-14)
    we = waves.encounter_frequency(om, 0.0, 10.0)
    assert we[-1] < 0 < we[0]                               # sign kept in following seas
    np.testing.assert_allclose(waves.encounter_frequency(om, np.pi / 2, 10.0), om, rtol=1e-14)
    np.testing.assert_allclose(waves.omega_from_wavelength(waves.wavelength(om)), om, rtol=1e-14)
    kh = waves.wavenumber(om, depth=10.0)
    np.testing.assert_allclose(G * kh * np.tanh(kh * 10.0), om ** 2, rtol=1e-12)
    assert waves.froude_number(waves.speed_from_froude(0.2, 100.0), 100.0) == pytest.approx(0.2)


@pytest.mark.parametrize("mu_deg", [90, 120, 150, 180])
def test_breadth_and_smith_factor_vs_box_froude_krylov(mu_deg):
    """Wall-sided box B x T: direct quadrature of rho g e^{kz} e^{-iky sin mu} over the bottom equals
    rho g B exp(-k d*) Ce with d* = sigma T = T (exact for wall-sided sections, docs/theory.md §5.2)."""
    B, T, mu = 16.0, 6.0, np.radians(mu_deg)
    sec = sections.Section.rectangle(B, T)
    d_star = sec.area / sec.beam
    for k in (0.01, 0.05, 0.2, 0.6):
        re = quad(lambda y: np.cos(k * y * np.sin(mu)), -B / 2, B / 2, epsabs=1e-13)[0]
        im = quad(lambda y: -np.sin(k * y * np.sin(mu)), 0, B / 2, epsabs=1e-13)[0] \
            + quad(lambda y: -np.sin(k * y * np.sin(mu)), -B / 2, 0, epsabs=1e-13)[0]
        exact = np.exp(-k * T) * (re + 1j * im)             # pressure / (rho g zeta) at the bottom, integrated
        ours = B * waves.smith_factor(k, d_star) * waves.breadth_factor(k, B / 2, mu)
        assert abs(ours - exact) <= 1e-12 * abs(exact) + 1e-14
    assert waves.breadth_factor(0.3, 0.0, mu) == 1.0 and waves.breadth_factor(0.3, 5.0, np.pi) == 1.0


def box_hull(L=100.0, B=16.0, T=6.0, n=41):
    x = np.linspace(-L / 2, L / 2, n)
    return stripcore.Hull.from_sections(x, [sections.Section.rectangle(B, T, n=21) for _ in x], length=L)


def zero_provider(section, omega):
    """No hydrodynamic coefficients: isolates the Froude-Krylov/hydrostatic excitation."""
    return np.zeros_like(omega), np.zeros_like(omega)


@pytest.mark.parametrize("mu_deg", [90, 135, 180])
def test_box_barge_excitation_closed_form(mu_deg):
    """Box barge without hydrodynamics at V = 0: heave RAO = rho g B e^{-kT} Ce I(k) / (c - omega^2 rho V),
    I = int e^{-ikx cos mu} dx = L sinc(kL cos mu / 2); pitch from the matching closed form."""
    L, B, T = 100.0, 16.0, 6.0
    hull = box_hull(L, B, T, n=401)
    mu = np.radians(mu_deg)
    lam = np.array([0.8, 1.5, 3.0]) * L
    om = np.sqrt(2 * np.pi * G / lam)
    ds = stripcore.rao(hull, omega=om, wave_direction=mu, section_method=zero_provider)
    k = om ** 2 / G
    rho = hull.rho
    kc = k * np.cos(mu)
    ce = np.sinc(k * B / 2 * np.sin(mu) / np.pi)
    I0 = L * np.sinc(kc * L / 2 / np.pi)
    small = np.abs(kc * L) < 1e-4
    kk = np.where(small, 1.0, kc)
    I1 = np.where(small, 1j * kc * L ** 3 / 12,       # int x e^{-i kc x} dx over [-L/2, L/2]
                  1j * (L * np.cos(kk * L / 2) / kk - 2 * np.sin(kk * L / 2) / kk ** 2))
    f = rho * G * B * np.exp(-k * T) * ce
    heave = f * I0 / (rho * G * B * L - om ** 2 * rho * L * B * T)
    inertia = hull.mass.pitch_inertia
    C55 = rho * G * B * float(hull.weights @ hull.x ** 2)
    pitch = -f * I1 / (C55 - om ** 2 * inertia)
    np.testing.assert_allclose(ds.heave.values[0, 0], heave, rtol=2e-4, atol=1e-12)
    np.testing.assert_allclose(ds.pitch.values[0, 0], pitch, rtol=2e-4, atol=1e-9 * np.abs(k).max())


def test_beam_seas_pitch_vanishes():
    """Beam seas, V = 0: pitch ~ 0 (fore-aft symmetric Wigley: to round-off; Series 60: small)."""
    lam = np.linspace(0.4, 3.0, 6)
    w = stripcore.hulls.wigley("I", n_stations=21)
    nd = stripcore.nondimensional(stripcore.rao(w, wavelength_over_length=lam, wave_direction=np.pi / 2))
    assert nd.pitch.values.max() < 1e-9 and nd.heave.values.max() > 0.5
    s = stripcore.hulls.series60(0.7, n_stations=21)
    nd = stripcore.nondimensional(stripcore.rao(s, wavelength_over_length=lam, wave_direction=[np.pi / 2, np.pi]))
    assert nd.pitch.values[0, 0].max() < 0.1 < nd.pitch.values[0, 1].max()
