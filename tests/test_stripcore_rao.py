"""rao() orchestration and the result Dataset (stripcore.rao, stripcore.coefficients).

Sources of truth: docs/conventions.md 'Dataset schema' (dims, variables, coords, conventions) and 'Data flow'
(section coefficients once per station, never inside the heading/speed loop); docs/design.md 'Numerics' (table
interpolation error measured, <= 0.1 %) and 'Bad input' (bad headings/speeds rejected); docs/conventions.md motion conventions
(vertical displacement = heave - (x - x_G) pitch; hogging positive: a wave crest amidships in
long head waves hogs the hull).
"""
import numpy as np
import pytest

import stripcore
from stripcore.coefficients import section_coefficients
from stripcore.errors import CaseError


@pytest.fixture(scope="module")
def hull():
    return stripcore.hulls.series60(0.70, n_stations=21)


@pytest.fixture(scope="module")
def ds(hull):
    return stripcore.rao(hull, wavelength_over_length=np.linspace(0.5, 2.5, 5),
                         wave_direction=np.radians([0, 45, 90, 135, 180]), froude_number=[0.0, 0.2],
                         x=np.linspace(-60.96, 60.96, 9))


def test_dataset_structure(ds, hull):
    """docs/conventions.md: dims (forward_speed, wave_direction, omega[, x]), variables, coords and attributes."""
    assert dict(ds.sizes) == {"forward_speed": 2, "wave_direction": 5, "omega": 5, "x": 9}
    for v in ("heave", "pitch"):
        assert ds[v].dims == ("forward_speed", "wave_direction", "omega") and np.iscomplexobj(ds[v])
    for v in ("vertical_displacement", "vertical_acceleration", "relative_motion", "vertical_shear_force",
              "vertical_bending_moment", "vertical_velocity"):
        assert ds[v].dims == ("forward_speed", "wave_direction", "omega", "x")
    for c in ("encounter_omega", "wavenumber", "wavelength", "period", "froude_number"):
        assert c in ds.coords
    np.testing.assert_allclose(ds.froude_number, [0.0, 0.2], atol=1e-15)
    np.testing.assert_allclose(ds.wavelength / hull.length, np.linspace(0.5, 2.5, 5), rtol=1e-12)
    for a in ("conventions", "section_method", "theory", "stripcore_version", "length", "beam", "draft",
              "displacement", "kg", "pitch_gyradius", "lcg"):
        assert a in ds.attrs
    assert "exp(+i omega_e t)" in ds.attrs["conventions"] and "hogging" in ds.attrs["conventions"]
    for v in ds.data_vars:
        assert np.all(np.isfinite(ds[v].values)), v
    assert ds.attrs["max_load_closure"] < 1e-8


def test_motion_kinematics(ds, hull):
    """docs/conventions.md: displacement = heave - (x - x_G) pitch; acceleration = -omega_e^2 displacement."""
    xg = hull.mass.lcg
    x = ds.x.values
    disp = ds.heave.values[..., None] - (x - xg) * ds.pitch.values[..., None]
    np.testing.assert_allclose(ds.vertical_displacement.values, disp, rtol=1e-13, atol=1e-15)
    we = ds.encounter_omega.values[..., None]
    np.testing.assert_allclose(ds.vertical_acceleration.values, -we ** 2 * disp, rtol=1e-12, atol=1e-14)
    wave = np.exp(-1j * ds.wavenumber.values[None, None, :, None] * x
                  * np.cos(ds.wave_direction.values)[None, :, None, None])
    np.testing.assert_allclose(ds.relative_motion.values, disp - wave, rtol=1e-12, atol=1e-14)
    # loads vanish at the free ends (outside or at the ends of the hull)
    assert np.abs(ds.vertical_bending_moment.values[..., -1]).max() < 1e-8 * np.abs(ds.vertical_bending_moment).max()


def test_hogging_positive_with_crest_amidships(hull):
    """docs/conventions.md sign: long head waves, V = 0, crest amidships at t = 0 -> hogging, VBM(0) real part > 0."""
    r = stripcore.rao(hull, wavelength_over_length=[1.5, 2.0, 3.0], wave_direction=np.pi, x=[0.0])
    m = r.vertical_bending_moment.values[0, 0, :, 0]
    assert np.all(m.real > 0) and np.all(np.abs(np.angle(m)) < np.radians(30))


def test_nondimensional(ds):
    """docs/theory.md §6: heave/zeta, pitch/(k zeta), Q/(rho g B L), M/(rho g B L^2)."""
    nd = stripcore.nondimensional(ds)
    rho, g, B, L = (ds.attrs[k] for k in ("rho", "g", "beam", "length"))
    np.testing.assert_allclose(nd.pitch, np.abs(ds.pitch) / ds.wavenumber)
    np.testing.assert_allclose(nd.vertical_bending_moment, np.abs(ds.vertical_bending_moment) / (rho * g * B * L * L))
    peak = nd.vertical_bending_moment.sel(x=0.0, method="nearest").isel(forward_speed=0, wave_direction=-1).max()
    assert 0.005 < float(peak) < 0.04          # docs/theory.md §6: 0.01-0.03 typical near lambda/L = 1
    # every variable is a ratio of like quantities (dimensional analysis): units "1", not the RAO's m/m, N/m...
    assert {nd[v].attrs["units"] for v in nd.data_vars} == {"1"}


def test_section_solves_once_per_station(hull):
    """docs/design.md data flow: the provider is called once per immersed station, whatever the speeds/headings."""
    calls = []

    def provider(section, omega):
        calls.append(omega.size)
        a = 1025 * section.area * (1 + 0 * omega)
        return a, 0.1 * a * omega

    n = int(hull.present.sum())
    for nmu, nU in ((1, 1), (4, 3)):
        calls.clear()
        r = stripcore.rao(hull, wavelength_over_length=np.linspace(0.5, 2, 4), wave_direction=np.linspace(0.5, 3, nmu),
                          forward_speed=np.linspace(0, 5, nU), section_method=provider, frequencies="exact")
        assert len(calls) == n and set(calls) == {np.unique(np.abs(r.encounter_omega.values)).size}
    # table mode: one solve per station; the three probe stations solve the table and its
    # midpoints in that one call (2 n_table - 1 frequencies)
    calls.clear()
    r = stripcore.rao(hull, wavelength_over_length=np.linspace(0.5, 2, 4), wave_direction=np.linspace(0.5, 3, 4),
                      forward_speed=np.linspace(0, 5, 3), section_method=provider, frequencies="table")
    n_table = int(r.attrs["section_frequencies_solved"])
    assert len(calls) == n
    assert sorted(calls).count(2 * n_table - 1) == 3 and set(calls) == {n_table, 2 * n_table - 1}


def test_table_interpolation_error_measured_and_small(hull):
    """Coefficients on a dense table with measured interpolation error <= 0.1 %; results match exact."""
    W = np.sqrt(9.81 * 2 * np.pi / (np.linspace(0.4, 3, 40) * hull.length))
    we = np.abs(W[None, :] + W[None, :] ** 2 / 9.81 * np.array([0.0, 3.0, 6.0])[:, None]).ravel()
    t = section_coefficients(hull.sections, we, "lewis", frequencies="table")
    e = section_coefficients(hull.sections, we, "lewis", frequencies="exact")
    assert t.frequencies == "table" and 0 < t.table_error <= 1e-3
    sc_a = np.abs(e.added_mass).max(axis=1, keepdims=True) + 1e-300
    sc_b = np.abs(e.damping).max(axis=1, keepdims=True) + 1e-300
    assert (np.abs(t.damping - e.damping) / sc_b).max() < 2e-3
    assert (np.abs(t.added_mass - e.added_mass) / sc_a).max() < 2e-3


def test_bad_requests_rejected(hull):
    """docs/design.md "Bad input": out-of-range headings (e.g. degrees) and negative speeds are rejected with a clear message."""
    with pytest.raises(CaseError, match="degrees"):
        stripcore.rao(hull, omega=[0.5], wave_direction=180.0)
    with pytest.raises(CaseError, match="negative-speed"):
        stripcore.rao(hull, omega=[0.5], forward_speed=-1.0)
    with pytest.raises(CaseError, match="not-positive"):
        stripcore.rao(hull, omega=[0.0, 0.5])
    with pytest.raises(CaseError, match="exactly one"):
        stripcore.rao(hull, omega=[0.5], wavelength_over_length=[1.0])
    with pytest.raises(CaseError, match="theory"):
        stripcore.rao(hull, omega=[0.5], theory="gerritsma")
    with pytest.raises(CaseError, match="not-finite"):
        stripcore.rao(hull, omega=[0.5], forward_speed=np.nan)


def test_following_seas_zero_encounter_frequency_flagged(hull):
    """docs/theory.md §5.1: omega_e -> 0 in following seas is flagged, results stay finite (no silent NaN)."""
    U = 5.0
    om0 = 9.81 / U                                   # omega_e = omega - omega^2 U / g = 0
    r = stripcore.rao(hull, omega=[0.5 * om0, om0, 1.3 * om0], wave_direction=0.0, forward_speed=U)
    assert r.low_encounter_frequency.values[0, 0, 1]
    assert r.encounter_omega.values[0, 0, 2] < 0
    for v in r.data_vars:
        assert np.all(np.isfinite(r[v].values))


def test_lewis_out_of_range_station_is_clipped_and_recorded():
    """Lewis route outside the Lewis range -> clip=True, recorded in the attributes."""
    h = stripcore.hulls.series60(0.70)
    r = stripcore.rao(h, wavelength_over_length=[1.0], wave_direction=np.pi, section_method="lewis")
    assert r.attrs["lewis_clipped_stations"] != "none"


def test_booleans_and_enumerations_strict(hull):
    """docs/design.md "Bad input": end_terms must be True/False (the strings "no"/"false" are refused, not read
    as true); every enumerated option names its allowed values; non-numbers and non-hulls are refused."""
    for bad in ("no", "false", 1, None):
        with pytest.raises(CaseError, match="not-a-boolean"):
            stripcore.rao(hull, omega=[0.5], end_terms=bad)
    for name, bad, allowed in (("theory", "modifed", "'ordinary', 'modified'"),
                               ("frequencies", "tables", "'auto', 'exact', 'table'"),
                               ("excitation", "STF", "'relative_motion', 'stf'"),
                               ("section_method", "lewiss", "'lewis'")):
        with pytest.raises(CaseError) as ei:
            stripcore.rao(hull, omega=[0.5], **{name: bad})
        assert name in str(ei.value) and allowed in str(ei.value)
    for kw in (dict(omega="abc"), dict(omega=[0.5], wave_direction=[True]), dict(omega=[[0.5], [0.6, 0.7]])):
        with pytest.raises(CaseError, match="not-a-number"):
            stripcore.rao(hull, **kw)
    with pytest.raises(CaseError, match="hull must be a stripcore.Hull"):
        stripcore.rao("hull.csv", omega=[0.5])
    with pytest.raises(CaseError, match="progress"):
        stripcore.rao(hull, omega=[0.5], progress=3)


def test_frequencies_mode_reported(hull):
    """frequencies="exact" / "table" is what section_frequencies reports; end_terms=False is recorded as 0."""
    om = np.linspace(0.4, 1.2, 5)
    e = stripcore.rao(hull, omega=om, frequencies="exact", end_terms=False)
    t = stripcore.rao(hull, omega=om, frequencies="table", end_terms=np.bool_(False))
    assert e.attrs["section_frequencies"] == "exact" and t.attrs["section_frequencies"] == "table"
    assert e.attrs["end_terms"] == 0 and t.attrs["end_terms"] == 0


def test_hull_without_pitch_stability_refused(hull):
    """rao() refuses a hull whose GM_L <= 0 (its mass replaced after construction): the heave-pitch restoring
    C33 C55 - C35^2 = (rho g)^2 Awp V GM_L would not be positive."""
    import copy
    import dataclasses
    h = copy.copy(hull)
    h.mass = dataclasses.replace(hull.mass, kg=2 * (hull.kb + hull.hydrostatics().bm_l))
    with pytest.raises(CaseError, match="gm-l-not-positive"):
        stripcore.rao(h, omega=[0.5])


def test_positions_far_outside_the_hull_refused(hull):
    """x = 1000 m on a 122 m ship (mm, or from the AP) is refused; positions up to 0.5 L beyond the end
    stations are motions of points off the hull and run, with zero loads outside the hull."""
    with pytest.raises(CaseError, match="x-outside-hull"):
        stripcore.rao(hull, omega=[0.5], x=[0.0, 1000.0])
    L = hull.length
    r = stripcore.rao(hull, omega=[0.5], x=[hull.x[0] - 0.49 * L, hull.x[-1] + 0.49 * L])
    assert np.all(r.vertical_bending_moment.values == 0) and np.all(r.vertical_shear_force.values == 0)


def test_huge_grid_refused_before_allocating(hull):
    """A grid whose memory estimate exceeds the sections.guards limit is refused at once with the estimate
    (10^8 frequencies: about 10^8 x 21 stations x 400 bytes, far above 2 GB), and the estimate bounds the
    measured peak of a small run (tracemalloc)."""
    import time
    import tracemalloc
    from sections.errors import ResourceLimitError
    from stripcore.strip.rao import grid_memory_estimate
    t = time.perf_counter()
    with pytest.raises(ResourceLimitError, match="memory-limit") as ei:
        stripcore.rao(hull, omega=np.broadcast_to(0.5, 10 ** 8))
    assert time.perf_counter() - t < 5 and "GB" in str(ei.value) and "frequencies" in str(ei.value)
    om = np.linspace(0.3, 2.0, 2000)
    stripcore.rao(hull, omega=om[:5], x=[0.0, 10.0])
    tracemalloc.start()
    stripcore.rao(hull, omega=om, wave_direction=[np.pi, 2.5], x=[0.0, 10.0])
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < grid_memory_estimate(2 * om.size, hull.n_stations, 2)


def test_rao_names_the_stations_whose_damping_the_routes_flagged():
    """Source of truth: docs/conventions.md (RAO attributes): the stations listed in
    ``section_roundoff_damping_stations`` are exactly those where the section route zeroed a round-off
    negative damping (``flag`` bit 8 of sections.solve at the encounter frequencies of the run); at
    Fn 5 in head seas the encounter frequencies reach KR in the hundreds, where the Lewis series gives
    round-off negatives (measured), at Fn 0.2 none; the RAO holds no NaN either way."""
    import sections
    hull = stripcore.hulls.series60(0.7, n_stations=11)
    lam = np.linspace(0.3, 2.5, 8)
    slow = stripcore.rao(hull, wavelength_over_length=lam, froude_number=[0.2], section_method="lewis")
    assert slow.attrs["section_roundoff_damping_stations"] == "none"
    fast = stripcore.rao(hull, wavelength_over_length=lam, froude_number=[5.0], section_method="lewis")
    we = np.unique(np.abs(fast.encounter_omega.values))
    flagged = []
    for i, sec in enumerate(hull.sections):
        if sec is None:
            continue
        sol = sections.solve(sec, we, "lewis", dofs=["Heave"], lenient=True)
        if np.any(np.asarray(sol.diagnostics["flag"][1]) & 8):    # (dims, values, attrs)
            flagged.append(str(hull.labels[i]))
    assert flagged, "the premise: Fn 5 reaches round-off damping on some station"
    assert fast.attrs["section_roundoff_damping_stations"] == ", ".join(flagged)
    for ds in (slow, fast):
        assert all(np.isfinite(ds[v].values).all() for v in ds.data_vars)


def test_waves_far_shorter_than_the_stations_and_absurd_speeds_are_refused(hull):
    """Source of truth: the scales of strip theory (docs/theory.md §5): a wave of lambda/L < 1e-3 is far
    below any station spacing (its omega^2 overflows the hydrodynamics at lambda/L ~ 1e-195, found by the
    fuzz test), and Fn > 10 is no displacement ship (a speed typed in the wrong unit). Both are refused
    before any computation, naming the argument; lambda/L = 1e-3 itself and Fn = 5 run, free of NaN."""
    for kwargs, rule in ((dict(wavelength_over_length=[6.59e-195]), "wavelength-range"),
                         (dict(wavelength_over_length=[1.0, 1e-6]), r"wavelength_over_length\[1\]"),
                         (dict(omega=[0.5, 1e4]), r"omega\[1\]"),
                         (dict(omega=[0.5], froude_number=[20.0]), "speed-range"),
                         (dict(omega=[0.5], forward_speed=[1e3]), r"forward_speed\[0\]")):
        with pytest.raises(CaseError, match=rule):
            stripcore.rao(hull, **kwargs)
    ok = stripcore.rao(hull, wavelength_over_length=[1e-3, 1.0], froude_number=[5.0], section_method="lewis")
    assert all(np.isfinite(ok[v].values).all() for v in ok.data_vars)
