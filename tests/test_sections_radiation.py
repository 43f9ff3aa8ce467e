"""Tests of sections.radiation: the Dataset contract of docs/conventions.md "Dataset schema" and input validation.

Truths: the schema in docs/conventions.md ("Dataset schema"); dimensional analysis (Froude
scaling of a section: a ~ rho L^2, b ~ rho L^2 omega at fixed K L); the
netCDF format (a Dataset must survive a file round trip).
"""
import numpy as np
import pytest
import xarray as xr

import sections
from sections import LewisRangeError, Section
from sections.multipole import move_roll_axis

G = 9.81


def test_schema():
    sec = Section.lewis_form(10.0, 4.0, 0.9)
    om = np.array([0.4, 0.8, 1.2])
    ds = sections.radiation(sec, om, method="lewis")
    assert ds.added_mass.dims == ("omega", "influenced_dof", "radiating_dof")
    assert list(ds.influenced_dof.values) == ["Sway", "Heave", "Roll"]
    assert list(ds.radiating_dof.values) == ["Sway", "Heave", "Roll"]
    assert ds.wave_amplitude_ratio.dims == ("omega", "radiating_dof")
    assert ds.added_mass_infinite_frequency.dims == ("influenced_dof", "radiating_dof")
    np.testing.assert_array_equal(ds.omega.values, om)
    np.testing.assert_allclose(ds.wavenumber.values, om**2 / G)
    for key in ("method", "rho", "g", "tolerance", "mapping_terms", "conventions", "roll_axis"):
        assert key in ds.attrs
    assert ds.attrs["method"] == "lewis" and ds.attrs["mapping_terms"] == 2
    assert "kg/m" in ds.added_mass.attrs["units"]
    # heave decoupled from sway and roll by symmetry
    assert np.all(ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Sway") == 0)


def test_vectorised_equals_pointwise():
    sec = Section.lewis_form(10.0, 4.0, 0.9)
    om = np.array([0.3, 0.9, 1.5])
    ds = sections.radiation(sec, om, method="lewis")
    for i, w in enumerate(om):
        one = sections.radiation(sec, w, method="lewis")
        np.testing.assert_allclose(one.added_mass.values[0], ds.added_mass.values[i], rtol=1e-12)
        np.testing.assert_allclose(one.radiation_damping.values[0], ds.radiation_damping.values[i],
                                   rtol=1e-12, atol=1e-9)


def test_froude_scaling():
    """Doubling the section and dividing omega by sqrt(2) keeps K L: a x 4, b x 2 sqrt(2)."""
    small = Section.lewis_form(6.0, 2.5, 0.8)
    big = Section(2 * small.y, 2 * small.z)
    om = np.array([0.7, 1.4])
    a = sections.radiation(small, om, method="lewis")
    b = sections.radiation(big, om / np.sqrt(2), method="lewis")
    for name, factor in (("Sway", 4.0), ("Heave", 4.0)):
        np.testing.assert_allclose(b.added_mass.sel(influenced_dof=name, radiating_dof=name),
                                   factor * a.added_mass.sel(influenced_dof=name, radiating_dof=name),
                                   rtol=1e-9)
        np.testing.assert_allclose(b.radiation_damping.sel(influenced_dof=name, radiating_dof=name),
                                   2 * np.sqrt(2) * a.radiation_damping.sel(influenced_dof=name,
                                                                            radiating_dof=name), rtol=1e-9)
    np.testing.assert_allclose(b.wave_amplitude_ratio.sel(radiating_dof="Heave"),
                               a.wave_amplitude_ratio.sel(radiating_dof="Heave"), rtol=1e-9)


def test_density_scaling():
    sec = Section.semicircle(2.0, n=65)
    a = sections.radiation(sec, 1.0, method="lewis", rho=1000.0)
    b = sections.radiation(sec, 1.0, method="lewis", rho=1025.0)
    np.testing.assert_allclose(b.added_mass.values, 1.025 * a.added_mass.values, rtol=1e-12)
    assert b.attrs["rho"] == 1025.0


def test_netcdf_round_trip(tmp_path):
    """The Dataset (attributes included) can be written to netCDF and read back unchanged."""
    ds = sections.radiation(Section.lewis_form(10.0, 4.0, 0.9), [0.5, 1.0], method="lewis")
    path = tmp_path / "coef.nc"
    ds.to_netcdf(path)
    back = xr.load_dataset(path)
    xr.testing.assert_allclose(back, ds)
    assert back.attrs["method"] == "lewis"


def test_dof_subset():
    ds = sections.radiation(Section.lewis_form(10.0, 4.0, 0.9), [0.5, 1.0], method="lewis", dofs=("Heave",))
    assert list(ds.radiating_dof.values) == ["Heave"]
    full = sections.radiation(Section.lewis_form(10.0, 4.0, 0.9), [0.5, 1.0], method="lewis")
    np.testing.assert_allclose(ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave"),
                               full.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave"), rtol=1e-12)


def test_lewis_out_of_range_raises_or_clips_and_records():
    fine_v = Section.wedge(1.0, 4.0)  # H0 = 0.125, sigma = 0.5 < sigma_min
    with pytest.raises(LewisRangeError):
        sections.radiation(fine_v, 1.0, method="lewis")
    ds = sections.radiation(fine_v, 1.0, method="lewis", clip=True)
    assert ds.attrs["lewis_clipped"] == 1
    assert ds.attrs["sigma_requested"] == pytest.approx(0.5)
    assert ds.attrs["sigma_used"] > 0.5


def test_lewis_records_how_far_the_form_is_from_the_offsets():
    """docs/theory.md §5.10: the Lewis form keeps B, T, A but may miss the shape; the route says by how
    much. A box (sigma = 1) is far from its Lewis form; a Lewis form's own offsets are on it."""
    box = sections.radiation(Section.rectangle(10.0, 4.0), 1.0, method="lewis")
    own = sections.radiation(Section.lewis_form(10.0, 4.0, 0.9, n=201), 1.0, method="lewis")
    assert box.attrs["lewis_contour_deviation"] > 0.03
    assert own.attrs["lewis_contour_deviation"] < 1e-3


def test_auto_prefers_the_close_fit_when_it_is_good():
    """method='auto' documents its choice; a smooth rounded box fits and goes conformal."""
    ds = sections.radiation(Section.rectangle(10.0, 4.0, n=40, bilge_radius=1.0), [0.5, 1.0], method="auto")
    assert ds.attrs["auto_choice"] == "conformal" and ds.attrs["method"] == "auto"
    assert "rms" in ds.attrs["auto_reason"]


def test_auto_falls_back_to_frank_on_a_bulbous_bow_station(validation_dir):
    """KCS station at x = 224.25 m (bulb; the close fit loops, tests/test_sections_conformal.py):
    method='auto' goes to Frank, says why, and returns physical coefficients."""
    import csv

    rows = [r for r in csv.DictReader(open(validation_dir / "kcs_nmri_offsets" / "kcs_offsets_body_plan.csv"))
            if r["station_index"] == "45"]
    y = np.array([float(r["y_half_breadth_m"]) for r in rows])
    z = np.array([float(r["z_above_baseline_m"]) for r in rows])
    sec = Section.from_offsets(y, z, waterline=10.8, name="KCS 45")
    ds = sections.radiation(sec, [0.5, 1.0], method="auto")
    assert ds.attrs["auto_choice"] == "frank"
    assert "conformal fit failed" in ds.attrs["auto_reason"]
    heave = ds.sel(influenced_dof="Heave", radiating_dof="Heave")
    assert np.all(heave.added_mass > 0) and np.all(heave.radiation_damping >= 0)


def test_move_roll_axis_on_dataset():
    ds = sections.radiation(Section.lewis_form(10.0, 4.0, 0.9), [0.5, 1.0], method="lewis")
    moved = move_roll_axis(ds, -1.0)
    a = ds.added_mass.values
    np.testing.assert_allclose(moved.added_mass.values[:, 2, 2],
                               a[:, 2, 2] - (a[:, 0, 2] + a[:, 2, 0]) + a[:, 0, 0], rtol=1e-12)
    assert "z = -1" in moved.attrs["roll_axis"]
    # the roll wave amplitude follows the complex sum Abar4 + z Abar2
    amp = ds.wave_amplitude_ratio.values * np.exp(1j * ds.wave_amplitude_phase.values)
    np.testing.assert_allclose(moved.wave_amplitude_ratio.values[:, 2], np.abs(amp[:, 2] - amp[:, 0]))


@pytest.mark.parametrize("omega, fragment", [
    (0.0, "omega[0]"), (-1.0, "omega[0]"), ([1.0, np.nan], "omega[1]"), ([1.0, np.inf], "omega[1]"),
    (np.ones((2, 2)), "1-D"), ([], "empty"),
])
def test_bad_frequencies(omega, fragment):
    with pytest.raises(ValueError, match=fragment.replace("[", r"\[").replace("]", r"\]")):
        sections.radiation(Section.semicircle(1.0), omega, method="lewis")


def test_bad_method_and_arguments():
    sec = Section.semicircle(1.0)
    with pytest.raises(ValueError, match="unknown method"):
        sections.radiation(sec, 1.0, method="strip")
    with pytest.raises(TypeError, match="sections.Section"):
        sections.radiation(np.zeros((3, 2)), 1.0)
    with pytest.raises(ValueError, match="rho"):
        sections.radiation(sec, 1.0, method="lewis", rho=-1.0)
    with pytest.raises(ValueError, match="dofs"):
        sections.radiation(sec, 1.0, method="lewis", dofs=("Pitch",))
