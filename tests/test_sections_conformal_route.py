"""The conformal route of sections.radiation: N-term close-fit map + Ursell–Tasai.

Truths: a second method on the same shape (the Lewis route on a Lewis form's
own offsets — the fit must find the same map); the energy relation; Todd's
Series 60 offsets (validation/series60_todd1963_offsets) as real hull input;
physical bounds (added mass > 0, damping >= 0) in a property test.
"""
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import sections
from sections import MappingFitError, Section
from sections.lewis import lewis_map

G = 9.81


def _diag(ds, var, dof):
    return ds[var].sel(influenced_dof=dof, radiating_dof=dof).values


def test_conformal_route_recovers_the_lewis_solution():
    """61 offsets of a Lewis form, fitted with 10 terms, give the coefficients of the exact
    Lewis map (0.2 %): the fit recovers a1, a3 and zero higher terms."""
    mapping = lewis_map(8.0, 6.0, 0.9)
    sec = mapping.to_section(61)
    om = np.sqrt(np.array([0.2, 0.6, 1.2, 2.0]) * G / 8.0)
    lew = sections.radiation(mapping, om, method="lewis")
    con = sections.radiation(sec, om, method="conformal", n_terms=10)
    assert con.attrs["mapping_terms"] == 10 and con.attrs["method"] == "conformal"
    for dof in ("Heave", "Sway", "Roll"):
        for var in ("added_mass", "radiation_damping"):
            np.testing.assert_allclose(_diag(con, var, dof), _diag(lew, var, dof), rtol=2e-3)


def _series60_station(validation_dir, station, beam=10.0, draft=4.0):
    """Station of Todd's Cb 0.70 parent (B/T = 2.5), half-breadths from the fraction table."""
    path = validation_dir / "series60_todd1963_offsets" / "series60_cb070_4212W_offsets_fraction.csv"
    rows = [line.rstrip("\n").split(",") for line in path.read_text().splitlines()
            if line and not line.startswith("#")]
    header = rows[0]
    wl = np.array([float(re.match(r"wl_([0-9.]+)", h).group(1)) for h in header[1:-1]])
    table = {r[0]: np.array([float(v) if v else 0.0 for v in r[1:len(header) - 1]]) for r in rows[1:]}
    maxrow = table["max_halfbreadth_frac_of_B2"]
    frac = table[station]
    y = frac * maxrow * beam / 2
    z = wl * draft
    return Section.from_offsets(y, z, waterline=draft, name=f"S60 station {station}")


@pytest.mark.parametrize("station", ["2", "10", "18"])
def test_series60_stations(validation_dir, station):
    """Real offsets (Todd 1963): the route fits, solves, and passes the energy check (0.5 %);
    midship (station 10) the close fit and the Lewis form agree within 3 % in heave — both
    represent an almost rectangular section well (Lewis: B, T, sigma exact)."""
    sec = _series60_station(validation_dir, station)
    om = np.sqrt(np.array([0.1, 0.5, 1.0, 1.5]) * G / sec.half_breadth)
    ds = sections.radiation(sec, om, method="conformal")
    assert ds.attrs["fit_relative_rms_residual"] < 0.01
    for dof in ("Heave", "Sway"):
        assert np.all(_diag(ds, "added_mass", dof) > 0)
        assert np.all(_diag(ds, "radiation_damping", dof) >= 0)
    radiating = ds.wave_amplitude_ratio.values > 1e-4
    assert np.all(np.abs(ds.energy_balance_error.values[radiating]) < 5e-3)
    if station == "10":
        lew = sections.radiation(sec, om, method="lewis")
        np.testing.assert_allclose(_diag(ds, "added_mass", "Heave"), _diag(lew, "added_mass", "Heave"),
                                   rtol=0.03)


@st.composite
def convex_sections(draw):
    """Convex half-sections y = (B/2) (1 - (d/T)^p)^(1/q), p, q >= 1 (superellipse family)."""
    beam = draw(st.floats(2.0, 40.0))
    draft = draw(st.floats(1.0, 15.0))
    p = draw(st.floats(1.0, 8.0))
    q = draw(st.floats(1.0, 8.0))
    s = np.linspace(0.0, 1.0, 41)
    d = draft * (1 - s)
    y = 0.5 * beam * np.clip(1 - (d / draft) ** p, 0.0, 1.0) ** (1 / q)
    kb = draw(st.floats(0.05, 2.5))
    return Section(y, -d, name=f"superellipse p={p:.2f} q={q:.2f}"), np.sqrt(kb * G / (0.5 * beam))


@settings(max_examples=30, deadline=None)
@given(case=convex_sections())
def test_random_convex_sections_are_physical(case):
    """Random convex sections through the conformal route: either a documented MappingFitError,
    or finite coefficients with added mass > 0 and damping >= 0 within the solver's accuracy
    (hypothesis property test; truth: positivity of the radiated energy)."""
    sec, omega = case
    try:
        ds = sections.radiation(sec, omega, method="conformal", strict=False)
    except MappingFitError as err:
        assert err.reason in ("not-univalent", "residual", "coefficients-not-decaying",
                              "too-few-offsets", "not-converged")
        return
    for var in ("added_mass", "radiation_damping", "wave_amplitude_ratio"):
        assert np.all(np.isfinite(ds[var].values))
    # damping >= 0 up to the solver's accuracy: the complex coefficient a - i b/omega is
    # resolved to about the misfit (module notes of sections.multipole), so a damping that is
    # physically ~0 (heave of a deep thin section, e^{-KT} ~ 1e-12) may come out at
    # -misfit * omega * a; anything more negative is a real failure.
    misfit = np.maximum(ds.boundary_residual.values[0], 2e-4)
    for j, dof in enumerate(("Sway", "Heave", "Roll")):
        a = _diag(ds, "added_mass", dof)[0]
        if dof != "Roll":
            assert a > 0
        assert _diag(ds, "radiation_damping", dof)[0] >= -5 * misfit[j] * omega * abs(a)
