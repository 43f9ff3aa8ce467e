"""DTMB 5512 heave and pitch in head waves against the tank tests.

Source of truth: Irvine, Longo & Stern (2008), J. Ship Research 52(2) — IIHR
measurements, digitised (validation/dtmb5512_irvine2008_iihr/, amplitude ±0.005).
Threshold (validation/README.md): heave/ζ and pitch/(kζ) within 0.1 (absolute) of the measurements for
λ/L >= 0.8 at Fn 0 and 0.28. Two formulations, both with Frank sections:

* Salvesen–Tuck–Faltinsen's complete strip theory — modified (STF) coefficients
  with the STF excitation (exact Froude–Krylov and diffraction from the contour
  potentials, docs/theory.md §5.8, recommended there for bulbous sections and transom
  sterns at speed): meets the threshold at all four curves (heave at Fn 0.28,
  λ/L 0.846: 0.256 against 0.356, |dev| 0.0997 — a margin of 3e-4, inside the
  ±0.019 that the ±0.5 % digitisation of f_e is worth there; converged in the
  Frank tolerance: 0.2563 at 2e-3, 1e-3 and 5e-4);
* the ordinary form with the relative-motion excitation (the engine's defaults):
  heave at Fn 0.28 misses (0.116), kept as a strict xfail with the findings of
  validation/dtmb5512_sensitivity.py.
"""
import pytest

from validation import dtmb5512


@pytest.fixture(scope="module")
def comparison():
    return dtmb5512.compare(speeds=(0.0, 0.28))


@pytest.mark.parametrize("label", [
    "heave Fn 0",
    "pitch Fn 0",
    pytest.param("heave Fn 0.28", marks=pytest.mark.xfail(
        strict=True,
        reason="strip-theory limitation, not an input or engine error (validation/dtmb5512_sensitivity.py): "
               "heave/zeta at Fn 0.28, lambda/L 0.846 is 0.240 against 0.356 measured (|dev| 0.116 > 0.1; "
               "0.111 modified) on the steep flank next to the computed heave cancellation (minimum 0.04 at "
               "lambda/L 0.76, measured >= 0.11); transom end terms, sonar-dome loop, KG, stations, "
               "frank/auto and STF excitation change it by <= 0.01, k_yy 0.25 L gives 0.102; the same "
               "flank deficit appears at every speed incl. Fn 0, where 3-D Capytaine fills the minimum; "
               "+-0.5 % digitisation in f_e is +-0.019 here; threshold not loosened")),
    "pitch Fn 0.28",
])
def test_dtmb5512_within_0p1_of_measurements(comparison, label):
    """Irvine et al. (2008) measured heave/pitch: |stripcore - measured| <= 0.1 for lambda/L >= 0.8."""
    c = comparison.curve(label)
    assert c.mask.sum() >= 4                       # the comparison covers the measured points
    assert c.max_abs <= dtmb5512.THRESHOLD_ABS, f"{label}: max |dev| {c.max_abs:.3f}"


@pytest.fixture(scope="module")
def comparison_stf():
    return dtmb5512.compare(speeds=(0.0, 0.28), theory="modified", excitation="stf")


@pytest.mark.parametrize("label", ["heave Fn 0", "pitch Fn 0", "heave Fn 0.28", "pitch Fn 0.28"])
def test_dtmb5512_stf_formulation_within_0p1_of_measurements(comparison_stf, label):
    """Irvine et al. (2008) measured heave/pitch against STF's strip theory (modified coefficients and STF
    excitation): |stripcore - measured| <= 0.1 for lambda/L >= 0.8 (module docstring for the margins)."""
    c = comparison_stf.curve(label)
    assert c.mask.sum() >= 4
    assert c.max_abs <= dtmb5512.THRESHOLD_ABS, f"{label}: max |dev| {c.max_abs:.4f}"


def test_dtmb5512_hull_matches_mesh_hydrostatics():
    """SOURCE.md of the mesh: volume below the DWL 0.08311 m^3 (sections), Cb 0.506 (B 0.408 m)."""
    h = dtmb5512.hull()
    assert h.volume == pytest.approx(0.08311, rel=5e-3)
    assert h.draft == pytest.approx(0.132)
    assert abs(h.lcb) < 0.005 * h.length


def test_sensitivity_variants_start_from_the_validation_hull():
    """validation/dtmb5512_sensitivity.py varies one input at a time from the hull of dtmb5512.hull().

    Independent figures (SOURCE.md notes, from the station CSV): the detached dome loop has areas
    0.0032, 0.0021, 0.0007 m^2 at x = 1.525, 1.530, 1.535 m (trapezoid over 1.520-1.540: 3.0e-5 m^3);
    the mesh displaces 86.0 kg of fresh water at T = 0.135 m.
    """
    import numpy as np

    from validation import dtmb5512_sensitivity as sens

    h0, h1 = dtmb5512.hull(), sens.build_hull()
    assert np.array_equal(h0.x, h1.x)
    assert np.array_equal(np.asarray(h0.area), np.asarray(h1.area))
    assert sens.build_hull(dome_loop=True).volume - h0.volume == pytest.approx(3.0e-5, rel=0.05)
    assert sens.build_hull(draft=0.135).volume * dtmb5512.RHO == pytest.approx(86.0, abs=0.05)
    assert sens.build_hull(x_aft=-1.515).x[0] == pytest.approx(-1.51)
