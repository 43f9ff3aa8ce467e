"""Mass distributions (stripcore.mass).

Sources of truth: docs/theory.md §5.6 (int m_s = rho V, int m_s xi = 0, int m_s xi^2 = I_yy with the one
quadrature), §5.10 (pitch restoring gains rho g V (KB - KG)), the documented defaults (k_yy = 0.25 L,
KG = KB) and docs/design.md "Bad input" (total mass and LCG checked against the displacement and LCB).
"""
import numpy as np
import pytest

import stripcore
from stripcore import fukuda
from stripcore.errors import MassError


@pytest.fixture(scope="module")
def hull():
    return stripcore.hulls.series60(0.70)


def test_standard_distribution_consistent(hull):
    """docs/theory.md §5.6 with the trapezoid rule: mass = rho V, LCG = LCB, k_yy = 0.25 L, KG = KB, m_s >= 0."""
    m = hull.mass
    w, x = hull.weights, hull.x
    assert m.kind == "standard"
    assert w @ m.mass_per_length == pytest.approx(hull.rho * hull.volume, rel=1e-13)
    assert m.lcg == pytest.approx(hull.lcb, abs=1e-10 * hull.length)
    assert m.pitch_gyradius == pytest.approx(0.25 * hull.length, rel=1e-12)
    assert m.pitch_inertia == pytest.approx(w @ (m.mass_per_length * (x - m.lcg) ** 2), rel=1e-13)
    assert m.kg == pytest.approx(hull.kb, rel=1e-14)
    assert np.all(m.mass_per_length >= 0)


def test_gyradius_range(hull):
    """A gyradius the positive standard distribution cannot reach is an error that states the range."""
    h = hull.with_mass(pitch_gyradius=0.22 * hull.length)
    assert h.mass.pitch_gyradius == pytest.approx(0.22 * hull.length, rel=1e-12)
    with pytest.raises(MassError, match=r"attainable \[.*\] L"):
        hull.with_mass(pitch_gyradius=0.45 * hull.length, accept_unusual_mass=True)
    with pytest.raises(MassError, match="gyradius-implausible"):
        hull.with_mass(pitch_gyradius=0.45 * hull.length)


def test_user_curve_corrected_exactly_and_gyradius_checked(hull):
    """A weight curve within tolerance is corrected exactly (alpha + beta xi); a contradicting k_yy is an error."""
    w = hull.rho * np.asarray(hull.area) * (1.003 + 0.05 * np.cos(2 * np.pi * hull.x / hull.length) + 0.01 * np.sin(np.pi * hull.x / hull.length))
    w *= 1.003 * hull.rho * hull.volume / (hull.weights @ w)      # 0.3 % heavy: inside the 1 % tolerance
    h = hull.with_mass(mass_per_length=w)
    assert h.mass.kind == "user"
    assert h.mass.mass == pytest.approx(hull.rho * hull.volume, rel=1e-13)
    assert h.mass.lcg == pytest.approx(hull.lcb, abs=1e-10 * hull.length)
    assert abs(h.mass.correction[0]) < 0.01
    with pytest.raises(MassError, match="gyradius-mismatch"):
        hull.with_mass(mass_per_length=w, pitch_gyradius=1.2 * h.mass.pitch_gyradius)
    with pytest.raises(MassError, match="mass-mismatch"):
        hull.with_mass(mass_per_length=1.02 * w)
    with pytest.raises(MassError, match="shape"):
        hull.with_mass(mass_per_length=w[:-1])


def test_kg_enters_pitch_restoring(hull):
    """docs/theory.md §5.10: C = 2 rho g int y_w xi^2 + rho g V (KB - KG); GM_L = KB + BM_L - KG."""
    kg = hull.draft
    h = hull.with_mass(kg=kg)
    model = fukuda.StripModel.from_hull(h)
    expect = h.rho * h.g * h.volume * (h.kb - kg)
    assert model.restoring_correction == pytest.approx(expect, rel=1e-12)
    assert fukuda.StripModel.from_hull(hull).restoring_correction == pytest.approx(0.0, abs=1e-6 * abs(expect))
    hs = h.hydrostatics()
    assert hs.gm_l == pytest.approx(hs.kb + hs.bm_l - kg, rel=1e-13)
    om = np.array([0.6])
    a = np.zeros((1, h.n_stations))
    c = fukuda.coefficients(model, a, a, om, np.zeros(1))
    xi = model.xi
    C0 = 2 * h.rho * h.g * (h.weights @ (h.half_breadth * xi ** 2))
    assert c["C"][0] == pytest.approx(C0 + expect, rel=1e-12)
