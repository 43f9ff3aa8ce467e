"""Tests of sections.conformal: the N-term close-fit conformal mapping (docs/theory.md §2).

Every test names its source of truth in its docstring. Distances from offsets
to a fitted contour are recomputed here by dense sampling of the contour
(independently of the fitter's own angle search), and the shape checks
(simple contour, quadrant) are re-implemented here.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import sections
from sections import MappingFitError, Section
from sections.conformal import fit, fit_best, minimum_offsets

VALIDATION = Path(__file__).parents[1] / "validation"
REASONS = {"not-univalent", "residual", "coefficients-not-decaying", "too-few-offsets", "not-converged"}


# --------------------------------------------------------------------------- helpers
def dense_contour(mapping, n=20001):
    theta = np.linspace(0.0, 0.5 * np.pi, n)
    return mapping.contour(theta)


def offset_distances(mapping, section):
    """Distance of every offset of ``section`` from the traced contour.

    The contour is sampled at 4001 angles and each offset projected onto the
    nearest chord (chord error ~ h²/8R, below 1e-7 of the size here).
    """
    y, d = dense_contour(mapping, 4001)
    ay, ad, ey, ed = y[:-1], d[:-1], np.diff(y), np.diff(d)
    len2 = np.maximum(ey * ey + ed * ed, 1e-300)
    out = []
    for a, b in zip(np.asarray(section.y), np.asarray(section.depth)):
        t = np.clip(((a - ay) * ey + (b - ad) * ed) / len2, 0.0, 1.0)
        out.append(np.sqrt(((ay + t * ey - a) ** 2 + (ad + t * ed - b) ** 2).min()))
    return np.array(out)


def is_simple_quadrant_curve(y, d, tol):
    """True if the traced half-contour stays in y>=0, d>=0 and does not cross itself."""
    if (y[1:] < -tol).any() or (d[:-1] < -tol).any():
        return False
    p = np.column_stack([y, d])
    a, b = p[:-1], p[1:]

    def orient(o, s, t):
        return (s[..., 0] - o[..., 0]) * (t[..., 1] - o[..., 1]) - (s[..., 1] - o[..., 1]) * (t[..., 0] - o[..., 0])

    A, B = a[:, None], b[:, None]
    C, D = a[None, :], b[None, :]
    hit = (orient(C, D, A) * orient(C, D, B) < 0) & (orient(A, B, C) * orient(A, B, D) < 0)
    return not np.triu(hit, k=2).any()


def assert_good_map(m, section, *, rms_limit, max_limit, area_limit):
    """Checks, against the section itself, that a returned map is not garbage."""
    size = max(section.half_breadth, section.draft)
    # beam and draught exact to round-off (docs/theory.md §2.1 identities)
    assert m.half_breadth == pytest.approx(section.half_breadth, rel=1e-12, abs=1e-14 * size)
    assert m.draft == pytest.approx(section.draft, rel=1e-12, abs=1e-14 * size)
    # univalence: root test (docs/theory.md §2.1) and an independent look at the traced contour
    assert m.is_univalent()
    assert m.max_root_modulus() <= 1.0
    y, d = dense_contour(m, 721)
    assert is_simple_quadrant_curve(y, d, 1e-9 * size)
    # residual measured here, not taken from the fitter
    dist = offset_distances(m, section)
    assert np.sqrt(np.mean(dist ** 2)) <= rms_limit * size
    assert dist.max() <= max_limit * size
    assert abs(m.area / section.area - 1.0) <= area_limit
    info = m.info
    for key in ("method", "n_terms", "rms_residual", "relative_rms_residual", "area_error", "iterations",
                "max_root_modulus", "start"):
        assert key in info
    assert info["method"] == "conformal"


def series60_station(station, draft=1.0, beam_over_draft=2.5):
    """Series 60 Cb 0.70 station from Todd's table (validation/series60_todd1963_offsets/SOURCE.md).

    y = (fraction of the waterline's max) x (max row, fraction of B/2) x B/2;
    waterlines are fractions of the draught above the baseline; the Tan column
    is the flat of bottom at the baseline. Cut at the design waterline (1.00 T).
    """
    path = VALIDATION / "series60_todd1963_offsets" / "series60_cb070_4212W_offsets_fraction.csv"
    lines = [ln for ln in path.read_text().splitlines() if ln and not ln.startswith("#")]
    header = lines[0].split(",")
    wl_cols = [i for i, h in enumerate(header) if h.startswith("wl_")]
    heights = np.array([float(header[i].split("_")[1].split("(")[0]) for i in wl_cols])
    rows = {ln.split(",")[0]: ln.split(",") for ln in lines[1:]}
    row_max = np.array([float(rows["max_halfbreadth_frac_of_B2"][i]) for i in wl_cols])
    frac = np.array([float(rows[station][i]) for i in wl_cols])
    half_beam = 0.5 * beam_over_draft * draft
    y = np.concatenate([[0.0], frac * row_max * half_beam])
    z = np.concatenate([[0.0], heights * draft])
    return Section.from_offsets(y, z, waterline=draft, name=f"Series 60 Cb 0.70 station {station}")


def kcs_station(index, draft=10.8):
    """KCS body-plan station (validation/kcs_nmri_offsets, z above baseline, x from AP)."""
    path = VALIDATION / "kcs_nmri_offsets" / "kcs_offsets_body_plan.csv"
    data = np.genfromtxt(path, delimiter=",", skip_header=1)
    rows = data[data[:, 0] == index]
    x = rows[0, 1]
    return x, Section.from_offsets(rows[:, 3], rows[:, 4], waterline=draft,
                                   name=f"KCS station {index} (x = {x:g} m from AP)")


# --------------------------------------------------------------------------- docs/theory.md §2.2 table
#: docs/theory.md §2.2 rounded-rectangle table (rms offset error per N); an independent
#: implementation, 30 offsets of unknown spacing: compared loosely.
THEORY_RMS = {2: 7.7e-3, 3: 4.8e-3, 4: 2.3e-3, 6: 1.7e-3, 8: 8.0e-4, 10: 3.1e-4}


def test_rounded_rectangle_convergence_table():
    """Rounded rectangle y_w=1, T=0.8, bilge radius 0.2, 30 offsets: docs/theory.md §2.2 table and §7 check 2.

    rms error falls with N and agrees with the table within ±40 % (it depends
    on the offset spacing); the area is within 0.1 % of the exact area
    2(y_w T - (1 - π/4) r²) for N >= 6.
    """
    sec = Section.rectangle(2.0, 0.8, n=30, bilge_radius=0.2)
    exact_area = 2.0 * (1.0 * 0.8 - (1.0 - np.pi / 4.0) * 0.2 ** 2)
    rms = []
    for n, ref in THEORY_RMS.items():
        m = fit(sec, n)
        assert_good_map(m, sec, rms_limit=0.01, max_limit=0.04, area_limit=0.01)
        r = np.sqrt(np.mean(offset_distances(m, sec) ** 2))
        assert m.info["rms_residual"] == pytest.approx(r, rel=1e-3)
        assert 0.6 * ref <= r <= 1.4 * ref, (n, r, ref)
        if n >= 6:
            assert abs(m.area / exact_area - 1.0) < 1e-3
        rms.append(r)
    assert np.all(np.diff(rms) < 0), rms


def test_both_starts_reach_the_same_fit_on_a_smooth_section():
    """Uniqueness of the least-squares fixed point on a smooth section (docs/theory.md §2.2 step 1: either start)."""
    sec = Section.rectangle(2.0, 0.8, n=30, bilge_radius=0.2)
    a = fit(sec, 8, start="lewis")
    b = fit(sec, 8, start="arc-length")
    assert a.info["start"] == "lewis" and b.info["start"] == "arc-length"
    np.testing.assert_allclose(a.coefficients, b.coefficients, atol=1e-7)


# --------------------------------------------------------------------------- Lewis round trip
def test_lewis_form_round_trip_test_vector():
    """Fit to the Lewis form H0 = 1.6, σ = 0.92 recovers docs/theory.md §1.2's test vector.

    a1 = 0.211898, a3 = -0.081775, M/T = 1.415776 (6 digits) with N = 2, and
    with N = 6 and 10 the same plus higher terms ~ 0: the Lewis form is an
    exact member of every N-term family.
    """
    draft = 1.0
    sec = Section.lewis_form(2 * 1.6 * draft, draft, 0.92, n=41)
    for n in (2, 6, 10):
        for start in ("lewis", "arc-length"):
            m = fit(sec, n, start=start)
            a = m.normalised_coefficients
            assert a[1] == pytest.approx(0.211898, abs=2e-6)
            assert a[2] == pytest.approx(-0.081775, abs=2e-6)
            assert m.scale / draft == pytest.approx(1.415776, abs=2e-6)
            assert np.abs(a[3:]).max(initial=0.0) < 1e-8
            assert m.info["relative_rms_residual"] < 1e-10
            assert_good_map(m, sec, rms_limit=1e-9, max_limit=1e-9, area_limit=2e-3)


@pytest.mark.parametrize("beam, draft, sigma", [(2.0, 1.0, 0.6), (0.4, 1.0, 0.55), (3.0, 1.0, 0.9),
                                                (1.0, 1.0, np.pi / 4)])
def test_lewis_forms_recovered(beam, draft, sigma):
    """Fit to Lewis forms reproduces sections.lewis.coefficients (closed form, docs/theory.md §1.2) with higher terms ~ 0."""
    from sections.lewis import coefficients

    sec = Section.lewis_form(beam, draft, sigma, n=41)
    ref = coefficients(beam / 2 / draft, sigma)
    m = fit(sec, 8)
    a = m.normalised_coefficients
    assert a[1] == pytest.approx(ref.a1, abs=1e-9)
    assert a[2] == pytest.approx(ref.a3, abs=1e-9)
    assert np.abs(a[3:]).max() < 1e-8


def test_semicircle_is_the_identity_map():
    """A semicircle of radius R maps with c0 = R and all other coefficients 0 (docs/theory.md §1.2, semicircle)."""
    sec = Section.semicircle(2.5, n=25)
    m = fit(sec, 10)
    assert m.scale == pytest.approx(2.5, rel=1e-12)
    assert np.abs(m.coefficients[1:]).max() < 1e-10


# --------------------------------------------------------------------------- exactness and univalence
@pytest.mark.parametrize("factory", [
    lambda: Section.rectangle(2.0, 0.8, n=30, bilge_radius=0.2),
    lambda: Section.rectangle(1.0, 2.0, n=41),
    lambda: Section.wedge(1.0, 1.0),
    lambda: Section.rectangle(8.0, 0.5, n=41, bilge_radius=0.1),
])
@pytest.mark.parametrize("n_terms", [3, 6, 10])
def test_beam_draught_exact_and_univalent(factory, n_terms):
    """y_w and T equal the section's to round-off (constraints of docs/theory.md §2.2) and the map is univalent (§2.1).

    Either a good map comes back or MappingFitError with a documented reason.
    """
    sec = factory()
    try:
        m = fit_best(sec, (n_terms,))
    except MappingFitError as exc:
        assert exc.reason in REASONS
        return
    assert_good_map(m, sec, rms_limit=0.01, max_limit=0.04, area_limit=0.02)
    # a few ulps of the size: the sums of N+1 coefficients, nothing more
    size = max(sec.half_breadth, sec.draft)
    assert abs(m.half_breadth - sec.half_breadth) <= 2e-15 * size
    assert abs(m.draft - sec.draft) <= 2e-15 * size


# --------------------------------------------------------------------------- Series 60
@pytest.mark.parametrize("station", ["2", "10", "18"])
def test_series60_stations_fit(station):
    """Series 60 Cb 0.70 stations 2, 10, 18 (Todd 1963 offsets) fit univalently with a small residual.

    Truth: the offsets themselves. The 7 tabulated offsets (flat bottom point
    plus 6 waterlines) are fewer than 2N+4, so the section is resampled with
    pchip; the given offsets must lie within 1 % of max(y_w, T) of the map.
    """
    sec = series60_station(station)
    assert sec.n_points < minimum_offsets(10)
    m = fit(sec, 10)
    assert m.info["resampled"] and m.info["n_offsets"] >= minimum_offsets(10)
    assert m.info["n_offsets_input"] == sec.n_points
    assert_good_map(m, sec, rms_limit=0.005, max_limit=0.01, area_limit=0.01)
    best = fit_best(sec)
    assert_good_map(best, sec, rms_limit=0.005, max_limit=0.01, area_limit=0.01)
    assert best.info["rms_residual"] <= m.info["rms_residual"] * (1 + 1e-9)


# --------------------------------------------------------------------------- KCS bulbous bow
KCS_BOW = [43, 44, 45, 46, 47]   # x = 218.5 ... 228.85 m from AP (FP at 230 m): the bulb region


def test_kcs_bow_stations_are_the_bulb_stations():
    """The chosen KCS stations lie forward of x = 215 m and aft of the FP, and carry a bulb (readhull.txt layout)."""
    for idx in KCS_BOW:
        x, sec = kcs_station(idx)
        assert 215.0 <= x < 230.0
        assert sec.max_half_breadth > 1.2 * sec.half_breadth   # wider below the waterline: a bulb


@pytest.mark.parametrize("index", KCS_BOW)
def test_kcs_bow_fit_or_documented_failure(index):
    """KCS bulbous-bow stations (NMRI offsets) either fit well or raise MappingFitError — never garbage.

    Truth: the offsets. A returned map must be univalent, keep y_w and T,
    lie within 4 % of max(y_w, T) of every offset (1 % rms) and keep the area
    within 2 %; a failure must carry a documented reason and name the station.
    """
    _, sec = kcs_station(index)
    try:
        m = fit_best(sec)
    except MappingFitError as exc:
        assert exc.reason in REASONS
        assert sec.name in str(exc)
        assert len(exc.attempts) == 10
        return
    assert_good_map(m, sec, rms_limit=0.01, max_limit=0.04, area_limit=0.02)


# --------------------------------------------------------------------------- failure modes, options
def test_not_converged_raises_with_section_name_and_numbers():
    """Iteration cap reached -> MappingFitError("not-converged") naming the section (docs/theory.md §2.3: detect, never return a bad fit)."""
    sec = Section.rectangle(2.0, 0.8, n=30, bilge_radius=0.2)
    with pytest.raises(MappingFitError) as err:
        fit(sec, 10, max_iterations=2)
    assert err.value.reason == "not-converged"
    assert "rectangle" in str(err.value) and "2 sweeps" in str(err.value)
    assert err.value.info["iterations"] == 2


def test_residual_threshold_rejects_a_poor_fit():
    """A Lewis-type 2-term map of a square-bilged box misses the corner by ~6 % of its size -> "residual".

    Truth: the box corner at (1, 1) is 0.057 m from the best 2-term contour
    (measured here), far above the documented 4 % maximum deviation.
    """
    sec = Section.rectangle(2.0, 1.0, n=41)
    with pytest.raises(MappingFitError) as err:
        fit(sec, 2)
    assert err.value.reason == "residual"
    assert "rectangle" in str(err.value)
    relaxed = fit(sec, 2, max_relative_rms=0.05, max_relative_deviation=0.1)
    assert offset_distances(relaxed, sec).max() > 0.04


def test_sparse_section_is_resampled_and_recorded():
    """Fewer than 2N+4 offsets -> pchip resampling to at least 2N+4, recorded in info (docs/theory.md §2.2 input)."""
    theta = np.linspace(0, np.pi / 2, 6)
    sec = Section(np.sin(theta), -0.8 * np.cos(theta), name="sparse ellipse")
    m = fit(sec, 8)
    assert m.info["resampled"] is True
    assert m.info["n_offsets"] >= minimum_offsets(8)
    assert m.info["n_offsets_input"] == 6
    # an ellipse is the 1-term map c0 = (a+b)/2, c1 = (a-b)/2: the given offsets stay close
    assert m.info["input_rms_residual"] < 1e-3


def test_area_weight_reduces_area_error():
    """The weighted linearised area row (docs/theory.md §2.2 step 2, option) drives the map area to the section area."""
    sec = Section.rectangle(2.0, 0.8, n=30, bilge_radius=0.2)
    plain = fit(sec, 4)
    weighted = fit(sec, 4, area_weight=10.0)
    assert abs(weighted.info["area_error"]) < 0.1 * abs(plain.info["area_error"])
    assert abs(weighted.area / sec.area - 1) < 1e-4
    assert weighted.info["relative_rms_residual"] < 1.2 * plain.info["relative_rms_residual"]


def test_fit_best_rule_and_attempt_record():
    """fit_best returns the accepted attempt with the lowest rms (documented rule) and records all attempts."""
    sec = series60_station("18")
    m = fit_best(sec, (4, 6, 8))
    att = m.info["attempts"]
    assert len(att) == 6
    accepted = [a for a in att if a["status"] == "accepted"]
    assert accepted
    best = min(a["relative_rms_residual"] for a in accepted)
    assert m.info["relative_rms_residual"] == pytest.approx(best, rel=1e-7)   # ties within 1e-8
    # the same fit on its own, with the same (once-resampled) offsets
    again = fit(sec, m.info["n_terms"], start=m.info["start"], resample=m.info["n_offsets"])
    np.testing.assert_allclose(again.coefficients, m.coefficients, rtol=0, atol=1e-12)


def test_invalid_arguments():
    """Bad arguments raise TypeError/ValueError, not a numerical failure (docs/design.md Bad input)."""
    sec = Section.semicircle(1.0)
    with pytest.raises(TypeError):
        fit(np.zeros((3, 2)), 4)
    with pytest.raises(ValueError):
        fit(sec, 0)
    with pytest.raises(ValueError):
        fit(sec, 4, start="nearest")
    with pytest.raises(ValueError):
        fit(sec, 4, tolerance=-1.0)
    with pytest.raises(ValueError):
        fit_best(sec, ())


# --------------------------------------------------------------------------- property test
@st.composite
def smooth_sections(draw):
    """Superellipse-like half-sections |y/a|^p + |d/T|^p = 1 with a smooth radial ripple.

    p in [1.3, 8] spans V-shaped to boxy sections; H0 = a/T in [0.3, 3].
    """
    a = draw(st.floats(0.3, 3.0))
    p = draw(st.floats(1.3, 8.0))
    amp = draw(st.floats(0.0, 0.04))
    k = draw(st.integers(2, 6))
    n = draw(st.integers(12, 60))
    phi = np.linspace(0.0, 0.5 * np.pi, n)
    r = 1.0 + amp * np.sin(k * phi) ** 2
    y = a * r * np.sin(phi) ** (2.0 / p)
    d = r * np.cos(phi) ** (2.0 / p)
    y[0] = 0.0
    d[-1] = 0.0
    assume(np.all(np.diff(d) <= 0))   # Section: the keel is the deepest point
    try:
        return Section(y, -d, name=f"superellipse a={a:.3g} p={p:.3g} ripple={amp:.3g}x{k}")
    except sections.InvalidSectionError:
        assume(False)


@settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(sec=smooth_sections(), n_terms=st.sampled_from([2, 4, 6, 8, 10, 12]),
       start=st.sampled_from(["lewis", "arc-length"]))
def test_property_returned_maps_are_univalent_and_exact(sec, n_terms, start):
    """Any map fit() returns is univalent with exact y_w, T and small residual; otherwise a documented error.

    Truth: docs/theory.md §2.1 (univalence test, identities) and the offsets.
    """
    try:
        m = fit(sec, n_terms, start=start)
    except MappingFitError as exc:
        assert exc.reason in REASONS
        return
    assert_good_map(m, sec, rms_limit=0.0101, max_limit=0.0401, area_limit=0.0201)


def test_densely_digitised_offsets_are_resampled_for_the_fit():
    """A CAD export with 42,000 points per station (an ellipse, which an N-term map represents exactly,
    docs/theory.md §2.1) is fitted on MAX_FIT_OFFSETS points along its polyline, with a note, in seconds and
    without the 52 GiB of K x 4K distances; the map matches the fit of a 200-point digitisation of the same
    ellipse (the independent, sparse input) to 1e-6 of the beam, and the added mass to 1e-6."""
    import time

    from sections.conformal import MAX_FIT_OFFSETS, fit

    def ellipse(n):
        t = np.linspace(0.0, np.pi / 2, n)
        return sections.Section(1.2 * np.sin(t), -0.8 * np.cos(t))

    dense, sparse = ellipse(42_000), ellipse(200)
    t0 = time.perf_counter()
    m = fit(dense, 4)
    assert time.perf_counter() - t0 < 30.0
    assert m.info["resampled"] and m.info["n_offsets"] == MAX_FIT_OFFSETS and m.info["n_offsets_input"] == 42_000
    assert "resampled to" in m.info["note"]
    ref = fit(sparse, 4)
    assert np.abs(m.coefficients - ref.coefficients).max() < 1e-6 * 2.4
    om = [0.5, 1.5]
    a = sections.solve(dense, om, "conformal", dofs=("Heave",)).coefficient("Heave")[0]
    a_ref = sections.solve(sparse, om, "conformal", dofs=("Heave",)).coefficient("Heave")[0]
    np.testing.assert_allclose(a, a_ref, rtol=1e-6)
    with pytest.raises(ValueError, match="resample must be at most"):
        fit(sparse, 4, resample=MAX_FIT_OFFSETS + 1)


# --------------------------------------------------------------------------- kernels and the early stop
def _basis_and_map(n_terms=8, seed=3):
    """A smooth univalent map: c_0 = 1 and small decaying coefficients (|a| <= 0.08 / n)."""
    from sections.conformal import _Basis
    rng = np.random.default_rng(seed)
    c = np.zeros(n_terms + 1)
    c[0] = 1.0
    c[1] = 0.15
    c[2:] = rng.uniform(-0.08, 0.08, n_terms - 1) / np.arange(2, n_terms + 1)
    m = sections.ConformalMap(c)
    assert m.is_univalent()
    return _Basis(n_terms), m


def test_kernel_contour_is_the_mapping_contour():
    """The kernel contour equals ConformalMap.contour (the series of docs/theory.md §2.1) to round-off."""
    from sections.conformal import _contour
    b, m = _basis_and_map()
    theta = np.linspace(0.0, 0.5 * np.pi, 301)
    y, d = _contour(m.coefficients, theta, b)
    yr, dr = m.contour(theta)
    np.testing.assert_allclose(y, yr, rtol=0, atol=1e-14)
    np.testing.assert_allclose(d, dr, rtol=0, atol=1e-14)


def test_angle_step_finds_the_nearest_contour_points():
    """Offsets moved off the contour along its normal: the angle step returns, to 1e-9 rad, the angle
    they were moved from (the nearest point, since the offset is 2 % of the size off a smooth contour
    whose radius of curvature is much larger), endpoints exact at 0 and pi/2, angles non-decreasing."""
    from sections.conformal import _angle_step
    b, m = _basis_and_map()
    truth = np.linspace(0.0, 0.5 * np.pi, 41)
    y, d = m.contour(truth)
    dy, dd = m.contour_derivative(truth)
    g = np.hypot(dy, dd)
    ny, nd = dd / g, -dy / g            # a unit normal
    yk, dk = y + 0.02 * ny, d + 0.02 * nd
    yk[0], dk[-1] = 0.0, 0.0
    start = np.clip(truth + 0.05 * np.sin(7 * truth), 0.0, 0.5 * np.pi)   # a poor guess
    th = _angle_step(m.coefficients, start, yk, dk, b, steps=30)
    assert th[0] == 0.0 and th[-1] == 0.5 * np.pi
    assert np.all(np.diff(th) >= 0.0)
    np.testing.assert_allclose(th[1:-1], truth[1:-1], rtol=0, atol=1e-9)


def test_coefficient_step_is_the_constrained_least_squares_optimum():
    """The plain coefficient step (mu = 1) keeps sum c = y_w and sum (-1)^n c = T to round-off and equals
    the solution of the KKT system of the constrained least-squares problem (docs/theory.md §2.2),
    assembled here independently with Lagrange multipliers and solved by numpy."""
    from sections.conformal import _coefficient_step
    b, m = _basis_and_map(6)
    n1 = m.coefficients.size
    theta = np.linspace(0.0, 0.5 * np.pi, 25)
    rng = np.random.default_rng(11)
    yk, dk = m.contour(theta)
    yk = yk + rng.normal(0, 0.01, yk.size)
    dk = dk + rng.normal(0, 0.01, dk.size)
    yw, t = 1.3, 0.9
    c = _coefficient_step(m.coefficients, theta, yk, dk, yw, t, 1.0, b, 1.0, 0.0)
    assert c.sum() == pytest.approx(yw, abs=1e-13)
    assert (((-1.0) ** np.arange(n1)) * c).sum() == pytest.approx(t, abs=1e-13)
    n = np.arange(n1)
    k = 2 * n - 1
    th = theta[1:-1]
    s = np.vstack([np.sin(np.outer(th, k)) * (-1.0) ** (n + 1), np.cos(np.outer(th, k)) * (-1.0) ** n])
    r = np.concatenate([yk[1:-1], dk[1:-1]])
    a = np.vstack([np.ones(n1), (-1.0) ** n])
    kkt = np.block([[s.T @ s, a.T], [a, np.zeros((2, 2))]])
    sol = np.linalg.solve(kkt, np.concatenate([s.T @ r, [yw, t]]))
    np.testing.assert_allclose(c, sol[:n1], rtol=0, atol=1e-10)


def test_least_squares_kernel_and_rank_deficiency():
    """The QR least squares equals numpy's lstsq on a full-rank matrix (to 1e-12) and refuses (NaN) a
    matrix with two equal columns, which has no unique solution."""
    from sections import _conformal_kernels as kern
    rng = np.random.default_rng(5)
    a = rng.normal(size=(30, 7))
    r = rng.normal(size=30)
    u = kern._least_squares(a.copy(), r.copy())
    np.testing.assert_allclose(u, np.linalg.lstsq(a, r, rcond=None)[0], rtol=0, atol=1e-12)
    a[:, 3] = a[:, 5]
    assert np.isnan(kern._least_squares(a.copy(), r.copy())).all()


def test_self_crossing_kernel():
    """A figure-eight polyline crosses itself at the segments built to cross, a quarter circle does not,
    and on random polylines the kernel finds the same first crossing pair as a brute-force segment test
    written here (proper crossings, non-adjacent segments, row-major order)."""
    from sections import _conformal_kernels as kern
    t = np.linspace(0.0, 0.5 * np.pi, 50)
    assert kern.first_self_crossing(np.cos(t), np.sin(t)) == (-1, -1)
    # segments 0 (0,0)-(2,2) and 2 (2,0)-(0,2) cross at (1,1)
    assert kern.first_self_crossing(np.array([0.0, 2.0, 2.0, 0.0]), np.array([0.0, 2.0, 0.0, 2.0])) == (0, 2)

    def brute(y, d):
        def orient(o, s, q):
            return (s[0] - o[0]) * (q[1] - o[1]) - (s[1] - o[1]) * (q[0] - o[0])
        p = list(zip(y, d))
        for i in range(len(p) - 1):
            for j in range(i + 2, len(p) - 1):
                if (orient(p[j], p[j + 1], p[i]) * orient(p[j], p[j + 1], p[i + 1]) < 0
                        and orient(p[i], p[i + 1], p[j]) * orient(p[i], p[i + 1], p[j + 1]) < 0):
                    return i, j
        return -1, -1
    rng = np.random.default_rng(2)
    for _ in range(50):
        y, d = rng.uniform(0, 1, 8), rng.uniform(0, 1, 8)
        assert kern.first_self_crossing(y, d) == brute(y, d)


def test_polyline_distance_kernel():
    """Distances from the polyline (0,0)-(1,0)-(1,1): analytic for points beside a segment, beyond an end
    and at a corner."""
    from sections import _conformal_kernels as kern
    yk, dk = np.array([0.0, 1.0, 1.0]), np.array([0.0, 0.0, 1.0])
    py = np.array([0.5, -1.0, 2.0, 1.5, 0.5])
    pd = np.array([0.3, 0.0, 2.0, 0.5, 0.5])
    expect = np.array([0.3, 1.0, np.sqrt(2.0), 0.5, 0.5])
    np.testing.assert_allclose(kern.polyline_distance(py, pd, yk, dk), expect, rtol=0, atol=1e-15)


@pytest.mark.parametrize("station", ["2", "5", "10", "15", "18"])
def test_fit_best_early_stop_returns_the_exhaustive_choice(station):
    """The search that ends at an accepted fit with the most terms returns the same map as the search
    through every attempt (the documented rule: lowest rms among accepted fits); on these Series 60
    stations the 12-term fits are accepted, so the two starts of N = 12 decide."""
    sec = series60_station(station)
    quick = fit_best(sec)
    full = fit_best(sec, exhaustive=True)
    assert len(full.info["attempts"]) == 10
    assert (quick.n_terms, quick.info["start"]) == (full.n_terms, full.info["start"])
    np.testing.assert_array_equal(quick.coefficients, full.coefficients)
    assert quick.n_terms == 12
    assert len(quick.info["attempts"]) == 2 and "ended" in quick.info["selection"]


def test_fit_best_searches_on_when_the_shape_is_fitted_to_round_off():
    """A Lewis form is a 2-term map: every term count fits it to round-off, so the early stop does not
    apply, all 10 attempts run and the tie goes to the fewest accepted terms (the documented rule)."""
    sec = Section.lewis_form(2.0, 1.0, 0.85, n=41)
    m = fit_best(sec)
    att = m.info["attempts"]
    assert len(att) == 10
    assert m.info["relative_rms_residual"] < 1e-9
    assert m.n_terms == min(a["n_terms"] for a in att if a["status"] == "accepted")
