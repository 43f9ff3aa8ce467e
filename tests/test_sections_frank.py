"""Tests of the Frank close-fit panel method (sections.frank, method="frank").

Each test names its source of truth in its docstring: the converged
semicircle and Lewis tables of docs/theory.md §3.7, analytic limits (§3.7, §7.4),
conservation laws (energy §7.5, reciprocity §7.6, Haskind §7.7), the
explicit irregular frequencies of a rectangle (§4.8), the Ursell (1949)
heave computation and Vugts' (1968) figures in validation/ (SOURCE.md there).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import sections
from sections.errors import NegativeDampingError
from sections import Section, frank
from sections.frank import _kernel, _linalg
from sections.errors import InvalidSectionError

from reference_tables import LEWIS_TEST_VECTOR, SEMICIRCLE_NU33_CONVERGED
from reference_tables import SEMICIRCLE as SEMICIRCLE_TABLE

RHO, G = 1025.0, 9.81
DATA = Path(__file__).parents[1] / "validation" / "section2d_semicircle_ursell_vugts"

# docs/theory.md §3.7 semicircle table, with the converged nu33(2.0) = 0.12075
SEMICIRCLE = SEMICIRCLE_TABLE.copy()
SEMICIRCLE[-1, 2] = SEMICIRCLE_NU33_CONVERGED[2.0]


def _sel(ds, var, i, j):
    return ds[var].sel(influenced_dof=i, radiating_dof=j).values


def _semicircle():
    return Section.semicircle(1.0, n=65)


@pytest.fixture(scope="module")
def semicircle_default():
    sec = _semicircle()
    omega = np.sqrt(G * SEMICIRCLE[:, 0])
    return sec, omega, sections.radiation(sec, omega, method="frank")


def test_semicircle_table_default_accuracy(semicircle_default):
    """Semicircle heave and sway within 0.5 % of docs/theory.md §3.7 (Ursell–Tasai/extrapolated Frank) at the
    default setting (panels='auto', tolerance 1e-3, Richardson N/2N, lid on)."""
    sec, omega, ds = semicircle_default
    A = sec.area
    got = np.stack([
        _sel(ds, "added_mass", "Heave", "Heave") / (RHO * A),
        _sel(ds, "radiation_damping", "Heave", "Heave") / (RHO * A * omega),
        ds.wave_amplitude_ratio.sel(radiating_dof="Heave").values,
        _sel(ds, "added_mass", "Sway", "Sway") / (RHO * A),
        _sel(ds, "radiation_damping", "Sway", "Sway") / (RHO * A * omega),
        ds.wave_amplitude_ratio.sel(radiating_dof="Sway").values,
    ], axis=1)
    err = np.abs(got / SEMICIRCLE[:, 1:] - 1)
    print(f"\nsemicircle, panels {ds.attrs['panels_coarse']}/{ds.attrs['panels']} (+{ds.attrs['lid_panels']} lid): "
          f"max rel. error mu33 nu33 A3 mu22 nu22 A2 = {np.round(err.max(axis=0) * 100, 3)} %")
    assert err.max() < 5e-3
    assert ds.attrs["irregular_frequency_removal"] == 1
    assert ds.attrs["panels"] <= 80          # the automatic count stays moderate here


def test_schema_matches_radiation_dataset(semicircle_default):
    """Route output has the radiation_dataset schema (sections.dataset) plus Frank attributes."""
    sec, omega, ds = semicircle_default
    assert ds.added_mass.dims == ("omega", "influenced_dof", "radiating_dof")
    assert list(ds.influenced_dof.values) == ["Sway", "Heave", "Roll"]
    assert ds.wave_amplitude_ratio.dims == ("omega", "radiating_dof")
    assert ds.added_mass_infinite_frequency.dims == ("influenced_dof", "radiating_dof")
    for key in ("panels", "lid_panels", "irregular_frequency_removal", "tolerance", "method"):
        assert key in ds.attrs
    assert ds.attrs["method"] == "frank"
    assert np.isfinite(ds.added_mass).all() and np.isfinite(ds.radiation_damping).all()


def test_semicircle_roll_about_O_vanishes(semicircle_default):
    """Roll of a semicircle about O is identically zero (normals pass through O; docs/theory.md §3.7)."""
    sec, omega, ds = semicircle_default
    scale = RHO * sec.area * sec.half_breadth**2
    # 1e-5: the PCHIP interpolant of the 65 offsets is a circle only to about that accuracy
    for i, j in (("Roll", "Roll"), ("Sway", "Roll")):
        assert np.abs(_sel(ds, "added_mass", i, j)).max() < 1e-5 * scale
        assert np.abs(_sel(ds, "radiation_damping", i, j) / omega).max() < 1e-5 * scale


def test_semicircle_infinite_frequency_limits(semicircle_default):
    """mu33(inf) = 1 and mu22(inf) = 4/pi^2 (docs/theory.md §3.7, exact)."""
    sec, omega, ds = semicircle_default
    a = ds.added_mass_infinite_frequency / (RHO * sec.area)
    assert float(a.sel(influenced_dof="Heave", radiating_dof="Heave")) == pytest.approx(1.0, rel=1e-3)
    assert float(a.sel(influenced_dof="Sway", radiating_dof="Sway")) == pytest.approx(4 / np.pi**2, rel=2e-3)


def test_first_order_convergence():
    """Flat panels converge like O(1/N) (docs/theory.md §4.6): plain mu33(KR=1) errors halve when N doubles
    and 2 f_2N - f_N recovers the table value (0.6050) to 4 digits."""
    sec = _semicircle()
    f = {}
    for n in (16, 32, 64):
        ds = sections.radiation(sec, np.sqrt(G), method="frank", panels=n, richardson=False)
        f[n] = float(_sel(ds, "added_mass", "Heave", "Heave")[0]) / (RHO * sec.area)
    e = {n: f[n] - 0.6050 for n in f}
    print("\nplain mu33(KR=1):", {n: round(v, 5) for n, v in f.items()})
    assert e[16] > e[32] > e[64] > 0
    for n in (16, 32):
        assert 1.6 < e[n] / e[2 * n] < 2.5
    assert abs(2 * f[64] - f[32] - 0.6050) < 2e-4


def _second_difference_ok(x, y, c=5.0):
    """|second difference|/h^2 <= c (1 + 1/x^2): the coefficients' physical curvature grows like 1/x^2
    toward x -> 0 (logarithmic added mass), an irregular-frequency spike exceeds it many times."""
    d2 = np.abs(np.diff(y, 2)) / np.diff(x)[:-1] ** 2
    ratio = d2 / (c * (1.0 + 1.0 / x[1:-1] ** 2))
    return ratio.max() < 1.0, ratio.max()


def test_semicircle_no_irregular_frequencies_with_lid():
    """With the lid, no trace of the semicircle's irregular frequencies (heave KR ~ 1.82, sway ~ 3.25,
    docs/theory.md §4.8): smooth coefficients (bounded second differences) and b >= 0 up to KR = 6; the minimum
    singular value has no dip. Without the lid the heave dip is there (the test is sensitive)."""
    sec = _semicircle()
    KR = np.linspace(0.2, 6.0, 117)
    omega = np.sqrt(G * KR)
    ds = sections.radiation(sec, omega, method="frank", panels=20, singular_values=True)
    A = sec.area
    for dof in ("Heave", "Sway"):
        mu = _sel(ds, "added_mass", dof, dof) / (RHO * A)
        nu = _sel(ds, "radiation_damping", dof, dof) / (RHO * A * omega)
        assert (nu > 0).all()
        for y in (mu, nu):
            ok, m = _second_difference_ok(KR, y)
            assert ok, (dof, m)
    sv = ds.min_singular_value.values
    for c, k0 in ((0, 1.82), (1, 3.25)):
        near = np.abs(KR - k0) < 0.15
        assert sv[near, c].min() > 0.5 * np.median(sv[:, c])
    plain = frank.solve_panelling(frank.panelling(sec, 40, lid=False), KR[(KR > 1.6) & (KR < 2.1)],
                                  singular_values=True)
    assert plain.sv[:, 0].min() < 0.1 * np.median(sv[:, 0])


def test_rectangle_irregular_frequencies():
    """Rectangle B/T = 2 (docs/theory.md §4.8, explicit interior eigenvalues): without the lid the minimum singular
    value dips at omega^2 B/2g = 1.7127 (symmetric/heave) and 3.1533 (antisymmetric/sway); with the lid
    the coefficients are smooth (bounded second differences) and damping >= 0 over [0.05, 6]; without
    the lid the same smoothness test fails (it is sensitive)."""
    sec = Section.rectangle(2.0, 1.0, n=41)
    x = np.linspace(0.05, 6.0, 239)               # omega^2 B / 2g = K for B = 2
    omega = np.sqrt(G * x)
    plain = frank.solve_panelling(frank.panelling(sec, 32, lid=False), x, singular_values=True)
    for c, x0 in ((0, 1.7127), (1, 3.1533)):
        window = np.abs(x - x0) < 0.4
        i = np.argmin(np.where(window, plain.sv[:, c], np.inf))
        assert abs(x[i] - x0) < 0.02 * x0, (c, x[i])
        assert plain.sv[i, c] < 0.1 * np.median(plain.sv[:, c])
    ds = sections.radiation(sec, omega, method="frank", panels=16, singular_values=True)
    A = sec.area
    for dof in ("Heave", "Sway"):
        a = _sel(ds, "added_mass", dof, dof) / (RHO * A)
        b = _sel(ds, "radiation_damping", dof, dof) / (RHO * A * omega)
        # b >= 0 to 1e-5 rho A omega: the heave damping at omega^2 B/2g = 6 is itself only ~3e-6
        assert (b >= -1e-5).all(), dof
        for y in (a, b):
            ok, m = _second_difference_ok(x, y)
            assert ok, (dof, m)
    assert ds.min_singular_value.values.min() > 0.3 * np.median(ds.min_singular_value.values)
    nolid = sections.radiation(sec, omega, method="frank", panels=16, irregular_frequency_removal=False)
    assert not _second_difference_ok(x, _sel(nolid, "added_mass", "Heave", "Heave") / (RHO * A))[0]
    assert not _second_difference_ok(x, _sel(nolid, "added_mass", "Sway", "Sway") / (RHO * A))[0]
    assert (nolid.flag.values & 4).any()


@pytest.mark.parametrize("name", ["semicircle", "lewis", "rectangle-bilge", "wedge"])
def test_energy_pressure_vs_far_field(name):
    """Damping from the pressure equals rho g^2 A^2/omega^3 from the radiated waves (docs/theory.md §7.5), 1 %."""
    sec = {"semicircle": _semicircle(), "lewis": Section.lewis_form(3.2, 1.0, 0.92),
           "rectangle-bilge": Section.rectangle(20.0, 8.0, bilge_radius=2.0), "wedge": Section.wedge(2.0, 1.2)}[name]
    omega = np.sqrt(G * np.array([0.1, 0.5, 1.0, 2.0]) * 2 / sec.beam)
    ds = sections.radiation(sec, omega, method="frank", panels=24)
    for k, dof in enumerate(("Sway", "Heave", "Roll")):
        b = _sel(ds, "radiation_damping", dof, dof)
        bf = ds.radiation_damping_far_field.sel(radiating_dof=dof).values
        scale = RHO * sec.area * omega * (sec.half_breadth**2 if dof == "Roll" else 1.0)
        assert np.all(np.abs(b - bf) <= 0.01 * np.abs(bf) + 1e-4 * scale), dof
    assert (ds.flag.values == 0).all()


@pytest.mark.parametrize("name", ["lewis", "rectangle-bilge", "chine"])
def test_reciprocity(name):
    """a24 = a42 and b24 = b42 (docs/theory.md §7.6) at the default accuracy, 0.3 % (the collocation operator is
    not exactly symmetric; the asymmetry falls with N: 0.5 %, 0.25 %, 0.07 % at N = 16, 24, 48)."""
    sec = {"lewis": Section.lewis_form(3.2, 1.0, 0.92), "rectangle-bilge": Section.rectangle(20.0, 8.0, bilge_radius=2.0),
           "chine": Section([0.0, 0.8, 1.0, 1.1], [-1.0, -0.7, -0.3, 0.0])}[name]
    omega = np.sqrt(G * np.array([0.2, 0.8, 1.5]) * 2 / sec.beam)
    ds = sections.radiation(sec, omega, method="frank")
    for var in ("added_mass", "radiation_damping"):
        x, y = _sel(ds, var, "Sway", "Roll"), _sel(ds, var, "Roll", "Sway")
        assert np.all(np.abs(x - y) <= 3e-3 * np.maximum(np.abs(x), np.abs(y))), (var, x, y)
    ainf = ds.added_mass_infinite_frequency.values
    assert abs(ainf[0, 2] - ainf[2, 0]) <= 3e-3 * abs(ainf[0, 2])


@pytest.mark.parametrize("name", ["semicircle", "lewis", "rectangle-bilge"])
def test_haskind_vs_direct_diffraction(name):
    """Diffraction force by Haskind (radiation potentials) equals the direct diffraction solve within
    0.3 % of its magnitude (docs/theory.md §4.7, §7.7), and |F_FK + F_D| = rho g A_j/K from the far field (2-D Haskind), 1 %."""
    sec = {"semicircle": _semicircle(), "lewis": Section.lewis_form(3.2, 1.0, 0.92),
           "rectangle-bilge": Section.rectangle(20.0, 8.0, bilge_radius=2.0)}[name]
    omega = np.sqrt(G * np.array([0.1, 0.5, 1.0, 1.5]) * 2 / sec.beam)
    ex = frank.wave_excitation(sec, omega)
    dofs = ["Sway", "Heave"] + (["Roll"] if name != "semicircle" else [])
    for dof in dofs:
        d = ex.diffraction.sel(influenced_dof=dof).values
        h = ex.diffraction_haskind.sel(influenced_dof=dof).values
        # relative to the largest diffraction force of the set: the sway force passes near zero
        assert np.all(np.abs(d - h) <= 3e-3 * np.abs(d).max()), (dof, d, h)
        tot = np.abs(ex.excitation.sel(influenced_dof=dof).values)
        far = ex.excitation_far_field.sel(influenced_dof=dof).values
        assert np.all(np.abs(tot / far - 1) < 1e-2), dof


def test_heave_excitation_long_wave_limit():
    """|F3| -> rho g B zeta_a as K -> 0 (docs/theory.md §7.4): the deviation shrinks with K and is < 0.1 %
    at KB/2 = 1e-4."""
    for sec in (_semicircle(), Section.rectangle(2.0, 1.0, bilge_radius=0.2), Section.lewis_form(3.2, 1.0, 0.92)):
        kb = np.array([1e-3, 1e-4, 1e-5])
        ex = frank.wave_excitation(sec, np.sqrt(G * kb * 2 / sec.beam), panels=16)
        dev = np.abs(np.abs(ex.excitation.sel(influenced_dof="Heave").values) / (RHO * G * sec.beam) - 1)
        assert dev[0] > dev[1] > dev[2]
        assert dev[1] < 1e-3


def test_lewis_test_vector():
    """Lewis form H0 = 1.6, sigma = 0.92 (docs/theory.md §3.7 table, roll about O): within 0.5 %, or one unit
    of the table's last digit (1e-4) for the small roll damping values (the table reads 0.0137 at 1.0
    where Ursell–Tasai, sections.multipole, gives 0.01376: it is not rounded to half a unit)."""
    sec = Section.lewis_form(3.2, 1.0, 0.92, n=81)
    yw, A = sec.half_breadth, sec.area
    x = np.array([0.25, 0.5, 1.0, 1.5])
    omega = np.sqrt(G * x / yw)
    ref = LEWIS_TEST_VECTOR[:, 1:]
    ds = sections.radiation(sec, omega, method="frank")
    got = np.stack([_sel(ds, "added_mass", "Heave", "Heave") / (RHO * A),
                    _sel(ds, "radiation_damping", "Heave", "Heave") / (RHO * A * omega),
                    _sel(ds, "added_mass", "Sway", "Sway") / (RHO * A),
                    _sel(ds, "radiation_damping", "Sway", "Sway") / (RHO * A * omega),
                    _sel(ds, "added_mass", "Roll", "Roll") / (RHO * A * yw**2),
                    _sel(ds, "radiation_damping", "Roll", "Roll") / (RHO * A * yw**2 * omega)], axis=1)
    tol = np.maximum(5e-3 * np.abs(ref), 1e-4)
    print("\nLewis test vector, panels", ds.attrs["panels_coarse"], "/", ds.attrs["panels"],
          "deviation (%):\n", np.round((got / ref - 1) * 100, 3))
    assert np.all(np.abs(got - ref) <= tol)


# ------------------------------------------------------------------------------------ reference files
def _csv(name):
    return np.loadtxt(DATA / name, delimiter=",", skiprows=1)


def test_ursell_1949_heave_file():
    """Ursell (1949) heave (6-multipole computation, validation/.../ursell1949_semicircle_heave_computed.csv):
    a33* within 0.5 % (file trusted to 0.02 %); b33* within 0.5 % plus the file's documented high bias
    above Ka = 1 (+0.05 % at 1 ... +0.50 % at 2.5, SOURCE.md); Abar within 0.5 % plus half that bias."""
    d = _csv("ursell1949_semicircle_heave_computed.csv")[::4]
    ws, Ka, a_ref, b_ref, A_ref = d.T
    sec = _semicircle()
    omega = ws * np.sqrt(G / 1.0)
    ds = sections.radiation(sec, omega, method="frank")
    a = _sel(ds, "added_mass", "Heave", "Heave") / (RHO * sec.area)
    b = _sel(ds, "radiation_damping", "Heave", "Heave") / (RHO * sec.area) * np.sqrt(1.0 / G)
    Ab = ds.wave_amplitude_ratio.sel(radiating_dof="Heave").values
    bias = np.interp(Ka, [0.0, 1.0, 1.5, 2.0, 2.5], [0.0, 5e-4, 1.3e-3, 2.8e-3, 5e-3])
    ea, eb, eA = a / a_ref - 1, b / b_ref - 1, Ab / A_ref - 1
    print(f"\nUrsell file: max |dev| a33* {np.abs(ea).max()*100:.3f} %, b33* {np.abs(eb).max()*100:.3f} % "
          f"(b33* - bias: {np.abs(eb + bias).max()*100:.3f} %), Abar {np.abs(eA).max()*100:.3f} %")
    assert np.all(np.abs(ea) < 5e-3)
    assert np.all(np.abs(eb + bias) < 5e-3)
    assert np.all(np.abs(eA + bias / 2) < 5e-3)


VUGTS = {  # quantity -> (function of the Frank results, analytical tolerance, experimental tolerance)
    "azz": "a33", "bzz": "b33", "axx": "a22", "bxx": "b22", "wz": "A3", "wx": "A2", "fz": "F3", "fx": "F2",
}


@pytest.fixture(scope="module")
def vugts_frank():
    sec = _semicircle()
    ws = np.linspace(0.05, 1.65, 161)
    omega = ws * np.sqrt(G / 1.0)
    ds = sections.radiation(sec, omega, method="frank")
    ex = frank.wave_excitation(sec, omega)
    A, K = sec.area, omega**2 / G
    q = {
        "a33": _sel(ds, "added_mass", "Heave", "Heave") / (RHO * A),
        "b33": _sel(ds, "radiation_damping", "Heave", "Heave") / (RHO * A) * np.sqrt(1 / G),
        "a22": _sel(ds, "added_mass", "Sway", "Sway") / (RHO * A),
        "b22": _sel(ds, "radiation_damping", "Sway", "Sway") / (RHO * A) * np.sqrt(1 / G),
        "A3": ds.wave_amplitude_ratio.sel(radiating_dof="Heave").values,
        "A2": ds.wave_amplitude_ratio.sel(radiating_dof="Sway").values,
        "F3": np.abs(ex.excitation.sel(influenced_dof="Heave").values) / (RHO * G * 2.0),
        "F2": np.abs(ex.excitation.sel(influenced_dof="Sway").values) / (RHO * G * K * A),
    }
    return ws, q


@pytest.mark.parametrize("kind", ["analytical", "experimental"])
def test_vugts_digitised(vugts_frank, kind):
    """Vugts (1968) circle, digitised figures (validation/.../vugts_digitised, SOURCE.md normalisation).
    Tolerance = digitising error: theory curves 4 % of the curve's full scale (+2 % of the value);
    measurements: that plus the measurement's distance from Vugts' own theory curve plus 4 % scatter,
    heave only for omega* >= 0.4 (below it Vugts' finite tank depth, SOURCE.md, puts the measured heave
    added mass up to 1.5 and the damping ~25 % under the theory)."""
    ws, q = vugts_frank
    report = []
    for name, key in VUGTS.items():
        d = _csv(f"vugts_digitised/{name}_{kind}.csv")
        x, ref = d[:, 0], d[:, 1]
        keep = (x >= 0.05) & (x <= 1.65)
        if kind == "experimental" and name in ("azz", "bzz", "wz"):
            keep &= x >= 0.4
        x, ref = x[keep], ref[keep]
        got = np.interp(x, ws, q[key])
        full = np.abs(d[:, 1]).max()
        tol = 0.04 * full + 0.02 * np.abs(ref)
        if kind == "experimental":
            # a measurement may be as far from Frank as it is from Vugts' own theory curve, plus scatter
            th = _csv(f"vugts_digitised/{name}_analytical.csv")
            tol = tol + np.abs(np.interp(x, th[:, 0], th[:, 1]) - ref) + 0.04 * full
        dev = got - ref
        report.append(f"{name}: max|dev| {np.abs(dev).max():.3f} (full scale {full:.2f}), "
                      f"median {np.median(np.abs(dev)):.3f}")
        assert np.all(np.abs(dev) <= tol), (name, x[np.abs(dev) > tol], dev[np.abs(dev) > tol])
    print(f"\nVugts {kind}:\n  " + "\n  ".join(report))


# ------------------------------------------------------------------------------------ robustness
def test_bad_options_raise_value_errors():
    """Documented errors: FrankInputError (a ValueError) for bad options, never NaN or a numba traceback."""
    sec = _semicircle()
    for kw in ({"panels": 2}, {"panels": "many"}, {"panels": 10.5}, {"tolerance": -1.0},
               {"tolerance": float("nan")}, {"waterline_clustering": -1.0}, {"interpolation": "cubic"},
               {"bogus": 1}):
        with pytest.raises(ValueError):
            sections.radiation(sec, 1.0, method="frank", **kw)
    for om in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError):
            sections.radiation(sec, om, method="frank")
    with pytest.raises(ValueError):
        frank.wave_excitation(sec, [1.0, -2.0])


def test_malformed_offsets_give_clear_errors():
    """Malformed offsets fail at Section construction with InvalidSectionError naming the rule
    (the same errors as for the conformal route, sections.geometry)."""
    cases = [([0, 1, 1], [-1, -1]), ([0, 1, np.nan], [-1, -1, 0]), ([0, -1, 1], [-1, -0.5, 0]),
             ([0, 1, 1], [-1, -0.5, 0.5]), ([0.5, 1, 1], [-1, -0.5, 0]), ([0, 1, 1], [-1, -0.5, -0.1]),
             ([0, 1, 1, 1], [-1, -0.5, -0.5, 0]), ([0, 1, 0.8, 1], [-1, -0.5, -0.8, 0]),
             ([0, 1, 0, 1], [-1, -0.6, -0.4, 0])]
    for y, z in cases:
        with pytest.raises(InvalidSectionError):
            sections.radiation(Section(y, z), 1.0, method="frank")


hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402


@st.composite
def ship_sections(draw):
    """Random half-sections: flat bottoms, chines (polygons), bulbs, skegs, tumblehome, V and U forms."""
    yw = draw(st.floats(0.3, 3.0))
    T = draw(st.floats(0.2, 3.0))
    n = draw(st.integers(4, 25))
    t = np.linspace(0.0, 1.0, n)
    power = draw(st.floats(0.15, 3.0))           # U (small) ... V (large) forms
    y = yw * t**(1.0 / power) if draw(st.booleans()) else yw * np.sin(0.5 * np.pi * t) ** (1 / power)
    z = -T * (1.0 - t)
    if draw(st.booleans()):                      # flat bottom
        k = draw(st.integers(1, max(1, n // 3)))
        z[:k + 1] = -T
        y[:k + 1] = np.linspace(0.0, y[k] if y[k] > 0 else 0.3 * yw, k + 1)
    if draw(st.booleans()):                      # bulb near the keel
        c, w, h = draw(st.floats(0.05, 0.5)), draw(st.floats(0.05, 0.3)), draw(st.floats(0.1, 0.8))
        y = y + h * yw * np.exp(-((t - c) / w) ** 2) * (t > 0)
    if draw(st.booleans()):                      # skeg: thin lowest part
        k = draw(st.integers(1, max(1, n // 4)))
        y[1:k + 1] = np.minimum(y[1:k + 1], 0.03 * yw)
    if draw(st.booleans()):                      # tumblehome above the maximum breadth
        f = draw(st.floats(0.0, 0.3))
        y = y * (1.0 - f * np.clip((t - 0.7) / 0.3, 0, 1) ** 2)
    y[0] = 0.0
    y[1:] = np.maximum(y[1:], 1e-3 * yw)
    return y, z


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(ship_sections(), st.booleans())
def test_fuzz_random_sections(yz, lid):
    """Random sections with bulbs, skegs, chines, flat bottoms and tumblehome: results finite, damping >= 0
    always, and no exception other than the documented ValueErrors (docs/design.md 'Bad input'). By default
    a negative damping beyond round-off is a NegativeDampingError and a frequency beyond the panel
    resolution a FrankInputError naming its rule; with the lenient options (negative_damping="zero",
    high_frequency="rule") every such case gives a result, the zeroed damping flagged (bit 1) and the
    frequencies of the high-frequency rule flagged (bit 16)."""
    y, z = yz
    try:
        sec = Section(y, z)
    except InvalidSectionError:
        return
    omega = np.sqrt(G * np.array([0.1, 1.0, 3.0]) * 2 / sec.beam)
    try:
        sections.radiation(sec, omega, method="frank", panels=12, irregular_frequency_removal=lid)
    except NegativeDampingError as err:
        assert "[rule: damping >= 0]" in str(err) and "\n" not in str(err)
    except frank.FrankInputError as err:
        assert "[rule: frank-panel-resolution" in str(err) and "\n" not in str(err)
    ds = sections.radiation(sec, omega, method="frank", panels=12, irregular_frequency_removal=lid,
                            negative_damping="zero", high_frequency="rule")
    for var in ("added_mass", "radiation_damping", "wave_amplitude_ratio", "added_mass_infinite_frequency"):
        assert np.isfinite(ds[var].values).all()
    b = np.stack([_sel(ds, "radiation_damping", d, d) for d in ("Sway", "Heave", "Roll")], axis=1)
    assert (b >= 0).all()
    assert ((ds.flag.values & 16 != 0) == (ds.wavenumber.values > ds.attrs["resolution_wavenumber"])).all()


def test_radiation_potentials_integrate_to_the_coefficients():
    """The contour potentials (both halves) reproduce a - i b/omega = -rho sum phi n_j L (docs/theory.md §0, §4.6)
    of the same panelling, and have the symmetry of their mode (heave even, sway and roll odd)."""
    sec = Section.lewis_form(3.2, 1.0, 0.92)
    omega = np.sqrt(G * np.array([0.3, 1.2]) * 2 / sec.beam)
    pot = frank.radiation_potentials(sec, omega, panels=24)
    ds = sections.radiation(sec, omega, method="frank", panels=24, richardson=False)
    n = {"Sway": pot.normal_y.values, "Heave": pot.normal_z.values, "Roll": pot.n4.values}
    L = pot.length.values
    for j in ("Sway", "Heave", "Roll"):
        for k in ("Sway", "Heave", "Roll"):
            Z = -RHO * (pot.potential.sel(radiating_dof=k).values * n[j] * L).sum(axis=1)
            a = _sel(ds, "added_mass", j, k)
            b = _sel(ds, "radiation_damping", j, k)
            scale = RHO * sec.area * (sec.half_breadth if "Roll" in (j, k) else 1.0) ** (2 if j == k == "Roll" else 1)
            assert np.allclose(Z.real, a, atol=1e-9 * scale) and np.allclose(-Z.imag * omega, b, atol=1e-9 * scale * omega.max())
    phi = pot.potential.values
    assert np.allclose(phi[:, 1, :], phi[:, 1, ::-1]) and np.allclose(phi[:, 0, :], -phi[:, 0, ::-1])
    assert np.allclose(pot.y.values, -pot.y.values[::-1])


@pytest.mark.parametrize("dofs", [("Heave",), ("Sway",), ("Roll",), ("Sway", "Roll"), ("Heave", "Roll")])
def test_dofs_subset_equals_full_solve(dofs):
    """dofs= solves only the symmetry classes asked for (Heave: symmetric; Sway, Roll: antisymmetric) and
    returns only those dofs; the entries equal the full solve's on the same panelling to 1e-12 (the
    classes are independent systems, docs/theory.md §4.5), diagnostics included."""
    sec = Section.rectangle(20.0, 8.0, n=81, bilge_radius=2.0)
    omega = np.sqrt(G * np.array([0.05, 0.5, 1.7, 3.0]) * 2 / sec.beam)
    full = sections.radiation(sec, omega, method="frank", panels=20)
    ds = sections.radiation(sec, omega, method="frank", panels=20, dofs=dofs)
    assert list(ds.influenced_dof.values) == list(ds.radiating_dof.values) == [d for d in frank.DOFS if d in dofs]
    sub = full.sel(influenced_dof=list(ds.influenced_dof.values), radiating_dof=list(ds.radiating_dof.values))
    for var in ("added_mass", "radiation_damping", "wave_amplitude_ratio", "added_mass_infinite_frequency",
                "radiation_damping_far_field"):
        x, y = ds[var].values, sub[var].values
        assert np.abs(x - y).max() <= 1e-12 * np.abs(y).max(), var
    assert (ds.flag.values == sub.flag.values).all()


def test_dofs_automatic_count_and_errors():
    """The automatic panel count considers only the requested dofs: the heave-only count never exceeds
    the full one, and its coefficients equal the full solve's at that count; bad dofs raise ValueError."""
    sec = Section.lewis_form(3.2, 1.0, 0.92)
    omega = np.sqrt(G * np.array([0.25, 1.0, 1.5]) / sec.half_breadth)
    full = sections.radiation(sec, omega, method="frank")
    heave = sections.radiation(sec, omega, method="frank", dofs=("Heave",))
    assert heave.attrs["panels"] <= full.attrs["panels"]
    same = sections.radiation(sec, omega, method="frank", panels=heave.attrs["panels_coarse"])
    x = heave.added_mass.values[:, 0, 0]
    y = same.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    assert np.abs(x - y).max() <= 1e-12 * np.abs(y).max()
    for bad in ((), ("Pitch",), "heave", 3):
        with pytest.raises(ValueError):
            sections.radiation(sec, omega, method="frank", dofs=bad)


# Pinned values: sections.frank.solve_panelling on fixed panellings, from the pre-optimisation solver,
# commit 09e54a6 (before the kernel's speed work: work arrays, class selection, reuse of the node
# exponentials). Dof order Sway, Heave, Roll; Z = (a - i b/omega)/rho.
PINNED = {
    # (section, panels, lid, K index into K_PIN): {quantity: value}
    ("rectangle-bilge", 24, True, 1): {
        "Z22": 161.0527452771838 - 2.4318861437692663j, "Z33": 334.67549296848887 - 311.85282531479555j,
        "Z44": 1930.2572439555533 - 0.8097621733138733j, "Z24": 204.60907125024602 - 1.396681117997118j,
        "ff3": -17.616310166152317 - 1.569062565275122j, "fd3": -1.6523055489351934 + 1.5617205204414388j,
        "fh2": 0.011732306009459683 + 0.7808433356339538j},
    ("rectangle-bilge", 24, True, 3): {
        "Z22": 36.366993923873125 - 127.65137221615268j, "Z33": 154.64290622355242 - 35.69412378361389j,
        "Z44": 1843.613951775804 - 259.0831901843321j, "Z24": 92.88156484649849 - 181.57436343959407j,
        "ff2": 4.060707408827127 + 10.567221112342436j, "fd3": -4.847712983252514 + 5.24177148921697j,
        "fh2": 4.133952999927065 + 1.322399609574775j, "Zinf33": 217.78250435816443, "Zinf44": 1750.2974392841863},
    ("rectangle-bilge", 48, False, 2): {
        "Z22": 202.53038791045938 - 86.77502157979156j, "Z33": 161.8379319853549 - 158.1637101007964j,
        "Z44": 2025.5604122135803 - 65.66773583807309j, "Z24": 264.3331134989324 - 75.31637827333482j,
        "ff4": 1.7966425351654427 + 7.8910442119816535j, "fd3": -4.005224556602879 + 4.986212383685357j,
        "Zinf22": 46.982889018180494},
    ("semicircle", 30, True, 3): {
        "Z22": 0.6055446565226434 - 1.1782874995278696j, "Z33": 0.9651353443058278 - 0.6266057763606472j,
        "ff3": -0.33202127386058566 - 0.7231336178663268j, "fd3": -0.4327913971400691 + 0.7175518664561958j,
        "fh2": 0.2881966634321462 + 0.11963828125391468j, "Zinf33": 1.5963847674884921},
}
K_PIN = np.array([0.005, 0.05, 0.3, 1.0, 3.0])   # K B/2


@pytest.mark.parametrize("case", list(PINNED), ids=lambda c: f"{c[0]}-{c[1]}-{'lid' if c[2] else 'nolid'}-{c[3]}")
def test_pinned_fixed_panelling_values(case):
    """A fixed panelling gives the coefficients of the pre-optimisation solver, commit 09e54a6, to 1e-12
    relative (source: those values, printed with repr at that commit): the speed work changed no result."""
    name, n, lid, q = case
    sec = {"rectangle-bilge": Section.rectangle(20.0, 8.0, n=81, bilge_radius=2.0),
           "semicircle": _semicircle()}[name]
    sol = frank.solve_panelling(frank.panelling(sec, n, lid=lid), K_PIN * 2 / sec.beam)
    ix = {"2": 0, "3": 1, "4": 2}
    for key, ref in PINNED[case].items():
        if key.startswith("Zinf"):
            got = sol.Z_inf[ix[key[4]], ix[key[5]]]
        elif key.startswith("Z"):
            got = sol.Z[q, ix[key[1]], ix[key[2]]]
        else:
            got = {"ff": sol.farfield, "fd": sol.fd, "fh": sol.fh}[key[:2]][q, ix[key[2]]]
        assert abs(got - ref) <= 1e-12 * abs(ref), (key, got, ref)
    # the class-restricted solves give the same entries
    heave = frank.solve_panelling(frank.panelling(sec, n, lid=lid), K_PIN * 2 / sec.beam,
                                  classes=frank.CLASS_SYMMETRIC)
    assert abs(heave.Z[q, 1, 1] - PINNED[case]["Z33"]) <= 1e-12 * abs(PINNED[case]["Z33"])
    assert np.all(heave.Z[:, 0, 0] == 0)
    # ... also at infinite frequency (the antisymmetric entries are not solved: zero)
    assert abs(heave.Z_inf[1, 1] - sol.Z_inf[1, 1]) <= 1e-12 * abs(sol.Z_inf[1, 1])
    assert np.all(heave.Z_inf[[0, 0, 2, 2], [0, 2, 0, 2]] == 0)
    skipped = frank.solve_panelling(frank.panelling(sec, n, lid=lid), K_PIN * 2 / sec.beam,
                                    classes=frank.CLASS_SYMMETRIC, infinite_frequency=False)
    assert skipped.Z_inf is None and np.array_equal(skipped.Z, heave.Z)


def test_round_off_on_a_wall_does_not_change_the_solution():
    """Wall nodes one ulp off the wall's abscissa (y = 10 -+ 2e-15 m, what a spline through the
    offsets returns) give the solution of the exact wall, to round-off. Truth: the Green function
    and its panel integrals are continuous in the abscissa difference X (docs/theory.md §4.3). Regression:
    a panel from a node on a field point's vertical to one an ulp inside was given the X > 0
    representation while its inner node carried the X < 0 branch of ln u and E1 (that puts the sway
    diffraction force of the rectangle off by 1-70 %); nodes within 1e-10 (relative)
    of a field point's vertical are put on it, and the side follows the snapped X."""
    base = Section.rectangle(20.0, 8.0, bilge_radius=2.0)
    K = np.array([0.01, 0.05, 0.1, 0.15])
    for n in (24, 48):
        pm = frank.panelling(base, n, lid=True, interpolation="linear")
        wall = np.flatnonzero(pm.nodes.real == 10.0)
        assert wall.size >= 4
        exact = frank.solve_panelling(pm, K, classes=frank.CLASS_ALL)
        lo, hi = np.nextafter(10.0, 0.0), np.nextafter(10.0, 20.0)
        patterns = ({wall[3]: hi}, {wall[3]: lo}, {wall[-9]: lo, wall[-5]: hi, wall[-4]: lo},
                    {k: (lo if j % 2 else hi) for j, k in enumerate(wall[1:-1])})
        for pattern in patterns:   # one node outside / inside the wall, a spline's pattern, alternating
            nodes = pm.nodes.copy()
            for k, y in pattern.items():
                nodes[k] = complex(y, nodes[k].imag)
            noisy = frank.solve_panelling(frank.Panelling(pm.section, nodes, pm.n_body, pm.n_lid), K,
                                          classes=frank.CLASS_ALL)
            for name in ("Z", "fd", "fh", "farfield"):
                a, b = getattr(exact, name), getattr(noisy, name)
                np.testing.assert_allclose(b, a, rtol=0, atol=1e-9 * np.abs(a).max(), err_msg=name)


# ------------------------------------------------------------------------------------------------
# Real LU + Sherman-Morrison solve of the kernel (rank-one imaginary part)
# ------------------------------------------------------------------------------------------------
def _independent_system_matrices(pm, K):
    """Symmetric / antisymmetric system matrices assembled entry by entry with the point-wise
    closed-form panel integrals of sections.green (independent of the kernel's assembly)."""
    from sections.green import panel_integrals

    n, nb = pm.n_panels, pm.n_body
    P = np.zeros((2, n, n), complex)
    D = np.zeros((2, n, n), complex)
    for i in range(n):
        p, nc = pm.midpoints[i], pm.normals[i]
        for m in range(2):
            for j in range(n):
                qa, qb = pm.nodes[j], pm.nodes[j + 1]
                if m:
                    qa, qb = -np.conj(qa), -np.conj(qb)
                P[m, i, j], D[m, i, j] = panel_integrals(p, nc, qa, qb, K, m == 0 and i == j)
    body = (np.arange(n) < nb)[:, None]
    return [np.where(body, (D[0] + s * D[1]) / (2 * np.pi), np.eye(n) - K * (P[0] + s * P[1]) / (2 * np.pi))
            for s in (1.0, -1.0)]


@pytest.mark.parametrize("lid", [True, False])
def test_system_matrices_have_rank_one_imaginary_part(lid):
    # docs/theory.md §4.1: Im G = 2 pi e^{K(z + zeta)} cos K(y - eta) is separable, so the imaginary part of
    # both system matrices (body and lid rows, split panels included) is an outer product; the kernel
    # relies on it (real LU + Sherman-Morrison) and must reproduce the complex matrices.
    sec = Section.rectangle(2.0, 1.0, bilge_radius=0.2)
    pm = frank.panelling(sec, 10, lid=lid)
    Ks = np.array([0.05, 1.3, 4.0])
    M = _kernel._solve_all(Ks, *_kernel._kernel_args(pm), True, frank.CLASS_ALL)[1]
    M = M.reshape(Ks.size, 2, pm.n_panels, pm.n_panels)     # the kernel stacks the classes per K
    for q, K in enumerate(Ks):
        for c, A in enumerate(_independent_system_matrices(pm, K)):
            s = np.linalg.svd(A.imag, compute_uv=False)
            assert s[1] <= 1e-12 * s[0]
            assert np.abs(M[q, c] - A).max() <= 1e-12 * np.abs(A).max()


def _bisect_singular_real_part(pm, c, a, b):
    """K in [a, b] where det Re M_c changes sign (M_c the class-c system matrix), to round-off."""
    args = _kernel._kernel_args(pm)

    def det(K):
        return np.linalg.det(_kernel._solve_all(np.array([K]), *args, True, frank.CLASS_ALL)[1][c].real)

    fa = det(a)
    assert np.sign(fa) != np.sign(det(b))
    for _ in range(60):
        m = 0.5 * (a + b)
        fm = det(m)
        if np.sign(fm) == np.sign(fa):
            a, fa = m, fm
        else:
            b = m
    return a


def _assert_same_solution(s, ref, rtol):
    for name in ("Z", "farfield", "fk", "fd", "fh", "phi"):
        x, r = getattr(s, name), getattr(ref, name)
        assert np.abs(x - r).max() <= rtol * np.abs(r).max(), name


def test_forced_fallback_paths_equal_the_complex_lu():
    sec = Section.rectangle(20.0, 8.0, n=81, bilge_radius=2.0)
    K = np.concatenate([np.linspace(0.01, 0.6, 7), frank.irregular_wavenumbers(sec, 2) * (1 + 1e-4)])
    for lid in (True, False):
        pm = frank.panelling(sec, 24, lid=lid)
        ref = frank.solve_panelling(pm, K, potentials=True, _first_path=2)     # complex LU throughout
        assert (ref.solve_path == 2).all()
        for first in (0, 1):
            s = frank.solve_panelling(pm, K, potentials=True, _first_path=first)
            assert (s.solve_path == first).all()
            _assert_same_solution(s, ref, 1e-11)
    # a residual tolerance nothing meets: every class falls through to the complex LU
    out = _kernel._solve_all(K, *_kernel._kernel_args(pm), False, frank.CLASS_ALL, 0, 0.0)
    assert (out[-1] == 2).all()          # the solve paths
    np.testing.assert_allclose(out[0], ref.Z, rtol=0, atol=1e-12 * np.abs(ref.Z).max())


@pytest.mark.parametrize("c, bracket", [(0, (1.5045, 1.53)), (1, (3.0786, 3.1))])
def test_guard_catches_a_singular_real_part(c, bracket):
    # Re M is singular at isolated wave numbers (a standing-wave problem of the real part): there the
    # residual guard must reject the plain real split and the shifted one give the complex-LU answer.
    sec = Section.rectangle(2.0, 1.0, bilge_radius=0.2)
    pm = frank.panelling(sec, 12, lid=True)
    Ks = _bisect_singular_real_part(pm, c, *bracket)
    K = np.array([Ks, Ks * (1 - 1e-7), Ks * (1 + 0.05)])
    s = frank.solve_panelling(pm, K, potentials=True)
    assert s.solve_path[0, c] == 1 and s.solve_path[1, c] == 1
    assert s.solve_path[2, c] == 0
    _assert_same_solution(s, frank.solve_panelling(pm, K, potentials=True, _first_path=2), 1e-12)


def test_real_lapack_wrappers():
    from sections.frank._linalg import lu_factor_real, lu_solve_real, work_arrays

    rng = np.random.default_rng(3)
    n = 9
    A = rng.standard_normal((n, n))
    B = rng.standard_normal((4, n))
    ipiv, ints, trans = work_arrays(n)
    LU = A.copy()
    assert lu_factor_real(LU, ipiv, ints) == 0
    X = B.copy()
    assert lu_solve_real(LU, X, 4, ipiv, ints, trans) == 0
    np.testing.assert_allclose(A @ X.T, B.T, atol=1e-12)
    S = np.zeros((n, n))
    S[:, 1:] = A[:, 1:]
    S[:, 0] = S[:, 1]                        # exactly singular
    assert lu_factor_real(S, ipiv, ints) > 0


@pytest.mark.parametrize("lid", [True, False])
def test_wave_numbers_outside_the_table_range(lid):
    # K |w| beyond the table (|u| >= 50) and below it (|u| < 1e-8), rows and split points alike
    # (including split points at w = 0, u = 0): g_fast's series / asymptotic branches, finite results
    sec = Section.semicircle(1.0, n=65)
    pm = frank.panelling(sec, 24, lid=lid)
    K = np.array([1e-9, 1e-7, 40.0, 80.0, 200.0])
    s = frank.solve_panelling(pm, K, potentials=True)
    for name in ("Z", "farfield", "fk", "fd", "fh", "phi"):
        assert np.isfinite(getattr(s, name)).all(), name
    ref = frank.solve_panelling(pm, K, potentials=True, _first_path=2)
    _assert_same_solution(s, ref, 1e-10)


def test_small_unblocked_lu_equals_lapack_dgetrf():
    """_linalg._small_getrf (systems up to SMALL_LU unknowns) gives LAPACK dgetrf's factors and pivots
    (truth: LAPACK through sections.frank._linalg) on random matrices, and dgetrf's info on a singular one."""
    import numba

    from sections.frank._linalg import _dgetrf

    @numba.njit
    def lapack(a, ipiv, ints):
        ints[0] = a.shape[0]
        ints[2] = 0
        _dgetrf(ints, a, ipiv)

    rng = np.random.default_rng(11)
    for n in (1, 2, 7, 30, frank.SMALL_LU):
        a = rng.normal(size=(n, n))
        out = []
        for f in (lapack, _linalg._small_getrf):
            m, piv, ints = a.copy(), np.zeros(n, np.int32), np.zeros(4, np.int32)
            f(m, piv, ints)
            out.append((m, piv, ints[2]))
        np.testing.assert_array_equal(out[0][1], out[1][1])
        np.testing.assert_allclose(out[1][0], out[0][0], rtol=0, atol=1e-12 * np.abs(out[0][0]).max())
        assert out[0][2] == out[1][2] == 0
    a = rng.normal(size=(6, 6))
    a[:, 3] = 0.0                       # C column 3 = Fortran row 3: singular
    for f in (lapack, _linalg._small_getrf):
        piv, ints = np.zeros(6, np.int32), np.zeros(4, np.int32)
        f(a.copy(), piv, ints)
        assert ints[2] > 0


def test_frank_coefficients_are_the_route_without_the_dataset():
    """frank_coefficients returns exactly the added mass and damping of sections.radiation(method='frank')
    (truth: the Dataset route, same numerics), for all dofs and for a dofs subset."""
    sec = Section.rectangle(20.0, 8.0, bilge_radius=2.0)
    omega = np.sqrt(G * np.array([0.2, 0.8, 1.5]) * 2 / sec.beam)
    for dofs in (None, ("Heave",), ("Roll", "Sway")):
        opts = {} if dofs is None else {"dofs": dofs}
        a, b = frank.frank_coefficients(sec, omega, rho=1025.0, g=G, **opts)
        ds = sections.radiation(sec, omega, method="frank", rho=1025.0, g=G, **opts)
        np.testing.assert_array_equal(a, ds.added_mass.values)
        np.testing.assert_array_equal(b, ds.radiation_damping.values)
    with pytest.raises(frank.FrankInputError):
        frank.frank_coefficients(sec, omega, panels=2)


def test_frank_coefficients_keeps_the_potentials_of_both_panellings():
    """return_potentials=True adds, without changing a and b, the potentials of the coarse N and fine 2N
    panellings on the whole contour; each equals radiation_potentials on that panelling (truth: the public
    route, all dofs solved there) to round-off, with the same geometry (the rectangle with a bilge has no
    corners, so the fine panelling of the pair, which doubles the coarse pieces, is panelling(section, 2N))."""
    sec = Section.rectangle(20.0, 8.0, bilge_radius=2.0)
    omega = np.sqrt(G * np.array([0.2, 0.8, 1.5]) * 2 / sec.beam)
    for dofs in (("Heave",), None):
        opts = {} if dofs is None else {"dofs": dofs}
        a, b = frank.frank_coefficients(sec, omega, rho=RHO, g=G, **opts)
        a2, b2, pots = frank.frank_coefficients(sec, omega, rho=RHO, g=G, return_potentials=True, **opts)
        np.testing.assert_array_equal(a, a2)
        np.testing.assert_array_equal(b, b2)
        coarse, fine = pots
        assert fine.panels == 2 * coarse.panels
        for pot in pots:
            ds = frank.radiation_potentials(sec, omega, g=G, panels=pot.panels)
            for name in ("y", "z", "normal_y", "normal_z", "length"):
                np.testing.assert_array_equal(getattr(pot, name), ds[name].values)
            ref = ds.potential.sel(radiating_dof=list(pot.dofs)).values
            assert np.abs(pot.potential - ref).max() <= 1e-12 * np.abs(ref).max()
    _, _, pots = frank.frank_coefficients(sec, omega, richardson=False, return_potentials=True)
    assert len(pots) == 1


@pytest.mark.parametrize("dofs", [("Heave",), ("Sway", "Roll"), ("Roll",)])
def test_solve_frank_arrays_equal_the_radiation_dataset(dofs):
    """solve_frank with a dofs subset gives the entries of sections.radiation(method="frank") solved for all
    dofs on the same panelling (truth: the full solve through the Dataset route; the symmetry classes are
    independent systems, docs/theory.md §4.5), to 1e-12 of each variable's largest value, with the same
    diagnostics and attributes; with infinite_frequency=False and far_field=False those outputs are absent
    and the coefficients are unchanged bit for bit (only the damping guard's flag diagnostic remains)."""
    sec = Section.lewis_form(12.0, 5.0, 0.85)
    omega = np.sqrt(G * np.array([0.1, 0.6, 1.3, 2.4]) * 2 / sec.beam)
    full = sections.radiation(sec, omega, method="frank", panels=18, singular_values=True)
    sol = frank.solve_frank(sec, omega, rho=RHO, g=G, dofs=dofs, panels=18, singular_values=True)
    from sections.radiation import SOLVERS
    assert SOLVERS["frank"] is frank.solve_frank
    assert sol.method == "frank" and sol.dofs == dofs and sol.section is not None and sol.potentials is None
    sub = full.sel(influenced_dof=list(dofs), radiating_dof=list(dofs))
    for name, x in (("added_mass", sol.added_mass), ("radiation_damping", sol.damping),
                    ("wave_amplitude_ratio", sol.wave_amplitude_ratio),
                    ("added_mass_infinite_frequency", sol.added_mass_infinite_frequency),
                    ("radiation_damping_far_field", sol.diagnostics["radiation_damping_far_field"][1])):
        y = sub[name].values
        assert x.shape == y.shape, name
        assert np.abs(x - y).max() <= 1e-12 * np.abs(y).max(), name
    assert (sol.diagnostics["flag"][1] == full.flag.values).all()
    dims, sv = sol.diagnostics["min_singular_value"]
    assert dims == ("omega", "symmetry_class")
    solved = 0 if dofs == ("Heave",) else 1           # the class of the subset; the other is nan
    assert np.abs(sv[:, solved] - full.min_singular_value.values[:, solved]).max() <= 1e-10 * sv[:, solved].max()
    assert np.isnan(sv[:, 1 - solved]).all()
    for key in ("panels", "panels_coarse", "lid_panels", "tolerance", "richardson", "flag_meaning"):
        assert sol.attrs[key] == full.attrs[key], key
    lean = frank.solve_frank(sec, omega, rho=RHO, g=G, dofs=dofs, panels=18, infinite_frequency=False,
                             far_field=False)
    assert lean.wave_amplitude_ratio is None and lean.added_mass_infinite_frequency is None
    # only the damping guard's record stays (sections.guards): the far-field diagnostics are left out
    assert set(lean.diagnostics) == {"flag"} and not lean.diagnostics["flag"][1].any()
    np.testing.assert_array_equal(lean.added_mass, sol.added_mass)
    np.testing.assert_array_equal(lean.damping, sol.damping)
    a, b = frank.frank_coefficients(sec, omega, rho=RHO, g=G, dofs=dofs, panels=18)
    np.testing.assert_array_equal(a, lean.added_mass)
    np.testing.assert_array_equal(b, lean.damping)
    with pytest.raises(ValueError, match="'far_field' belongs to sections.solve only"):
        sections.radiation(sec, omega, method="frank", far_field=False)
    with pytest.raises(frank.FrankInputError):
        frank.solve_frank(sec, omega, rho=-1.0)


def test_frequencies_beyond_the_panel_resolution_are_refused_or_take_the_high_frequency_rule():
    """Beyond K l_w = 1 (l_w the waterline panel of the coarse panelling) the Frank damping is no longer
    resolved (measured: negative beyond round-off from K l_w = 1.8-3). Strictly that is one line naming the
    frequency, the panel and the rule; with high_frequency="rule" (lenient) the added mass follows
    a_inf + (a_l - a_inf) K_l / K, which matches the multipole route (an independent method without panels,
    docs/theory.md §3) within 0.2 % at KR = 500, 1000 and 10^4 on the semicircle, the damping is >= 0 and
    below 1e-4 rho A omega (the multipoles give < 1e-6), and those frequencies carry flag bit 16. The
    excitation and the potentials have no such rule and stay refused."""
    sec = _semicircle()
    KR = np.array([1.0, 500.0, 1000.0, 1e4])
    omega = np.sqrt(G * KR)
    with pytest.raises(frank.FrankInputError) as err:
        sections.solve(sec, omega, "frank", dofs=("Heave",))
    msg = str(err.value)
    assert "\n" not in msg and "[rule: frank-panel-resolution" in msg and "omega = 70.0357 rad/s" in msg
    sol = sections.solve(sec, omega, "frank", dofs=("Heave",), lenient=True)
    ref = sections.solve(sec, omega, "conformal", dofs=("Heave",), lenient=True)
    a, b = sol.coefficient("Heave")
    a_ref, _ = ref.coefficient("Heave")
    assert np.all(np.abs(a / a_ref - 1) < 2e-3)
    assert np.all(b >= 0) and np.all(b[1:] < 1e-4 * RHO * sec.area * omega[1:])
    flag = sol.diagnostics["flag"][1]
    assert list(flag & 16) == [0, 16, 16, 16] and sol.attrs["high_frequency_rule"] == 3
    assert sol.attrs["resolution_wavenumber"] < KR[1] and sol.attrs["resolution_wavenumber"] > KR[0]
    with pytest.raises(frank.FrankInputError, match="coefficients only"):
        sections.solve(sec, omega, "frank", dofs=("Heave",), lenient=True, potentials=True)
    with pytest.raises(frank.FrankInputError, match="frank-panel-resolution"):
        frank.wave_excitation(sec, omega)


def test_low_frequency_limit():
    """Below K max(y_w, T) = 1e-10 the logarithmic wave term cancels in double precision (the semicircle is
    27 % off at 1e-16): one line naming the rule; at 1e-9 the Frank added mass still equals the multipole
    value (the independent route) within the route's default tolerance 2e-3 (measured 6e-4)."""
    sec = _semicircle()
    with pytest.raises(frank.FrankInputError) as err:
        sections.solve(sec, np.sqrt(G * 1e-12), "frank", dofs=("Heave",), lenient=True)
    assert "[rule: frank-low-frequency]" in str(err.value) and "\n" not in str(err.value)
    om = np.sqrt(G * 1e-9)
    a = sections.solve(sec, om, "frank", dofs=("Heave",)).coefficient("Heave")[0]
    a_ref = sections.solve(sec, om, "conformal", dofs=("Heave",)).coefficient("Heave")[0]
    assert abs(a[0] / a_ref[0] - 1) < 2e-3


def test_bad_arrays_and_values_give_one_line():
    """NaN, inf, strings, None, complex, ragged or empty arrays and non-integer panel counts reach no numpy,
    numba or LAPACK code: each is a ValueError (FrankInputError for the route's own options) on one line
    naming the argument."""
    sec = _semicircle()
    cases = [(lambda v: frank.frank_coefficients(sec, v), "omega"),
             (lambda v: frank.wave_excitation(sec, v), "omega"),
             (lambda v: frank.solve_panelling(frank.panelling(sec, 16), v), "K"),
             (lambda v: frank.choose_panel_count(sec, v), "K"),
             (lambda v: sections.solve(sec, 1.0, "frank", panels=v), "panels"),
             (lambda v: frank.panelling(sec, v), "panels")]
    for fn, name in cases:
        values = [float("nan"), float("inf"), "abc", [1j, 2.0], [[0.5], [1.0, 2.0]], -1.0]
        values += [2.5, [16]] if name == "panels" else [None, []]
        for v in values:
            with pytest.raises(ValueError) as err:
                fn(v)
            assert "\n" not in str(err.value) and name in str(err.value), (name, v, str(err.value))


def test_an_interrupt_inside_the_kernel_is_not_reported_as_a_solver_failure(monkeypatch):
    """Source of truth: Python's interrupt semantics (Ctrl-C must stop the run, not become a
    FrankSolveError "could not be solved"): an error raised while handling a KeyboardInterrupt,
    as a compiled kernel may raise it, is re-raised as the KeyboardInterrupt; any other error
    still names the section."""
    from sections.frank import solution
    pm = frank.panelling(Section.semicircle(1.0), 16)

    def interrupted(*args):
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as e:
            raise SystemError("error return without exception set") from e

    monkeypatch.setattr(solution, "_solve_all", interrupted)
    with pytest.raises(KeyboardInterrupt):
        solution.solve_panelling(pm, [1.0])

    def broken(*args):
        raise SystemError("kernel fault")

    monkeypatch.setattr(solution, "_solve_all", broken)
    with pytest.raises(frank.FrankSolveError, match="could not be solved: kernel fault"):
        solution.solve_panelling(pm, [1.0])
