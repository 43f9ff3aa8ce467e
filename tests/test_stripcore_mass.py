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


def test_gm_l_not_positive_is_always_refused(hull):
    """GM_L = KB + BM_L - KG <= 0 is refused even with accept_unusual_mass; just below the limit it is kept.
    The limit is the hydrostatics' own KB + BM_L, and there the restoring determinant
    C33 C55 - C35^2 = (rho g)^2 Awp V GM_L (docs/theory.md §5.10 with I_L about the LCF) stays positive."""
    hs = hull.hydrostatics()
    limit = hs.kb + hs.bm_l
    with pytest.raises(MassError, match="gm-l-not-positive"):
        hull.with_mass(kg=1.001 * limit, accept_unusual_mass=True)
    h = hull.with_mass(kg=0.99 * limit, accept_unusual_mass=True)
    gm = h.hydrostatics().gm_l
    assert gm == pytest.approx(0.01 * limit, rel=1e-9)
    model = fukuda.StripModel.from_hull(h)
    a = np.zeros((1, h.n_stations))
    c = fukuda.coefficients(model, a, a, np.array([0.6]), np.zeros(1))
    det = c["c"][0] * c["C"][0] - c["g"][0] * c["G"][0]
    rg = h.rho * h.g
    assert det == pytest.approx(rg ** 2 * hs.waterplane_area * h.volume * gm, rel=1e-9)
    assert c["C"][0] > 0


def test_kg_unit_slip_named(hull):
    """KG typed in mm (6500 on a 7 m draught) or cm: refused naming the value, the draught, the height rule
    and the slip; KG below the keel names the baseline."""
    with pytest.raises(MassError) as ei:
        hull.with_mass(kg=6500.0)
    msg = str(ei.value)
    assert ei.value.rule == "kg-implausible" and "KG = 6500 m" in msg and f"T = {hull.draft:.4g} m" in msg
    assert "typed in mm" in msg and "6.5 m would be plausible" in msg and "accept_unusual_mass" in msg
    assert "933 times the draught" in msg                       # 6500 / 6.967
    assert "typed in cm" in str(pytest.raises(MassError, hull.with_mass, kg=650.0).value)
    assert "keel" in str(pytest.raises(MassError, hull.with_mass, kg=-1.0).value)


def test_kg_height_rule():
    """The upper KG limit is max(2 H, 3 T), H = max(largest z of the offsets, T): a hull whose sections stop
    at the waterline (Wigley, no offsets grid) has H = T, the Series 60 table reaches 1.5 T."""
    from stripcore.hull.mass import hull_height
    w = stripcore.hulls.wigley("I", n_stations=21)
    assert hull_height(w) == w.draft
    s60 = stripcore.hulls.series60(0.70)
    assert hull_height(s60) == pytest.approx(float(np.max(s60.offsets.z)))
    assert hull_height(s60) == pytest.approx(1.5 * s60.draft, rel=1e-9)
    T = w.draft
    assert w.with_mass(kg=2.99 * T).mass.kg == pytest.approx(2.99 * T)
    with pytest.raises(MassError, match="kg-implausible"):
        w.with_mass(kg=3.01 * T)
    assert w.with_mass(kg=3.01 * T, accept_unusual_mass=True).mass.kg == pytest.approx(3.01 * T)
    with pytest.raises(MassError, match="kg-implausible"):
        w.with_mass(kg=0.09 * T)


def test_gyradius_unit_slips_named(hull):
    """k_yy typed in mm (30480 for 0.25 L) and the ratio 0.25 given as metres are refused naming the slip."""
    e = pytest.raises(MassError, hull.with_mass, pitch_gyradius=30480.0).value
    assert e.rule == "gyradius-implausible" and "typed in mm" in str(e) and "30.48 m" in str(e)
    e = pytest.raises(MassError, hull.with_mass, pitch_gyradius=0.25).value
    assert "pitch_gyradius_over_length = 0.25" in str(e)


def test_weight_curve_and_lcg_slips_named(hull):
    """A weight curve in t/m (1/1000 of the kg/m displacement) and an LCG measured from the AP are named."""
    w = hull.rho * np.asarray(hull.area)
    e = pytest.raises(MassError, hull.with_mass, mass_per_length=w / 1000).value
    assert e.rule == "mass-mismatch" and "t/m" in str(e)
    e = pytest.raises(MassError, hull.with_mass, lcg=hull.lcb + 0.5 * hull.length).value
    assert e.rule == "lcg-mismatch" and "from the AP" in str(e)


def test_mass_arguments_must_be_numbers(hull):
    """Strings, booleans and NaN are refused as KG, and accept_unusual_mass must be a boolean."""
    for bad, rule in (("six", "not-a-number"), (True, "not-a-number"), (float("nan"), "not-finite")):
        with pytest.raises(MassError, match=rule):
            hull.with_mass(kg=bad)
    with pytest.raises(MassError, match="not-a-boolean"):
        hull.with_mass(accept_unusual_mass="yes")
    assert hull.with_mass(kg=np.float64(6.0)).mass.kg == 6.0
