"""Tests of sections.geometry.Section: particulars, validation, factories, resampling.

Truths: closed-form areas and centroids of rectangles, triangles and circles;
the rules of the Section docstring for malformed offsets.
"""
import numpy as np
import pytest

from sections import InvalidSectionError, Section, ZeroAreaSectionError


def test_rectangle_particulars_are_exact():
    """B x T box: A = BT, sigma = 1, centroid at T/2 (closed form)."""
    sec = Section.rectangle(8.0, 3.0, n=17)
    assert sec.beam == 8.0 and sec.draft == 3.0 and sec.half_breadth == 4.0
    assert sec.area == pytest.approx(24.0, rel=1e-14)
    assert sec.area_coefficient == pytest.approx(1.0, rel=1e-14)
    assert sec.centroid_depth == pytest.approx(1.5, rel=1e-14)
    assert sec.half_breadth_draft_ratio == pytest.approx(4.0 / 3.0)
    assert sec.arc_length == pytest.approx(7.0)


def test_rectangle_bilge_radius_area():
    """Rounded box: A = BT - 2 (1 - pi/4) r^2 (two quarter-circle bilges), polygon error O(1/n^2)."""
    exact = 2.0 * 0.8 - 2 * (1 - np.pi / 4) * 0.2**2
    coarse = Section.rectangle(2.0, 0.8, n=30, bilge_radius=0.2).area
    fine = Section.rectangle(2.0, 0.8, n=600, bilge_radius=0.2).area
    assert abs(fine - exact) < abs(coarse - exact)
    assert fine == pytest.approx(exact, rel=2e-6)


def test_wedge_and_semicircle():
    """Triangle A = BT/2, centroid T/3; semicircle A -> pi R^2/2, centroid -> 4R/(3 pi)."""
    w = Section.wedge(6.0, 2.0)
    assert w.area == pytest.approx(6.0, rel=1e-14)
    assert w.centroid_depth == pytest.approx(2.0 / 3.0, rel=1e-12)
    c = Section.semicircle(2.0, n=4001)
    assert c.area == pytest.approx(np.pi * 2.0, rel=1e-6)
    assert c.centroid_depth == pytest.approx(8.0 / (3 * np.pi), rel=1e-6)


def test_lewis_form_factory_reproduces_its_parameters():
    """Lewis form with B, T, sigma: the traced polygon converges to the requested values."""
    sec = Section.lewis_form(12.0, 5.0, 0.9, n=801)
    assert sec.beam == pytest.approx(12.0, rel=1e-12)
    assert sec.draft == pytest.approx(5.0, rel=1e-12)
    assert sec.area_coefficient == pytest.approx(0.9, rel=1e-5)


# ---------------------------------------------------------------- malformed offsets
MALFORMED = [
    ("shape", [0.0, 1.0], [-1.0, -0.5, 0.0], None),
    ("too-few-points", [0.0], [0.0], None),
    ("not-finite", [0.0, np.nan, 1.0], [-1.0, -0.5, 0.0], 1),
    ("not-finite", [0.0, 1.0, 1.0], [-1.0, np.inf, 0.0], 1),
    ("negative-half-breadth", [0.0, -0.5, 1.0], [-1.0, -0.5, 0.0], 1),
    ("above-waterline", [0.0, 1.0, 1.0, 1.0], [-1.0, -0.5, 0.3, 0.0], 2),
    ("open-at-centreline", [0.2, 1.0, 1.0], [-1.0, -1.0, 0.0], 0),
    ("open-at-waterline", [0.0, 1.0, 1.0], [-1.0, -1.0, -0.2], 2),
    ("repeated-point", [0.0, 1.0, 1.0, 1.0], [-1.0, -1.0, -1.0, 0.0], 2),
    ("non-monotonic-depth", [0.0, 1.0, 1.2, 1.0], [-1.0, -0.5, -0.7, 0.0], 2),
    ("touches-centreline", [0.0, 1.0, 0.0, 1.0], [-1.0, -0.8, -0.5, 0.0], 2),
    ("zero-waterline-breadth", [0.0, 1.0, 0.0], [-1.0, -0.5, 0.0], 2),
    ("self-intersecting", [0.0, 1.0, 2.0, 0.5, 1.0], [-2.0, -1.0, -1.0, -1.0, 0.0], 3),
]


@pytest.mark.parametrize("rule, y, z, index", MALFORMED, ids=[m[0] for m in MALFORMED])
def test_malformed_sections_name_rule_and_point(rule, y, z, index):
    """Each malformed section raises a ValueError subclass naming its rule and point."""
    with pytest.raises(InvalidSectionError) as info:
        Section(y, z, name="station 7")
    err = info.value
    assert isinstance(err, ValueError)
    assert err.rule == rule
    if index is not None:
        assert err.index == index
        assert f"point {index}" in str(err)
    assert "station 7" in str(err)
    assert f"[rule: {err.rule}]" in str(err)


def test_backtracking_along_a_horizontal_run_is_self_intersection():
    """With the depth non-decreasing, a contour can only overlap itself along a horizontal run
    that turns back (out to y=2 and back to y=1 at the same depth): that is caught."""
    with pytest.raises(InvalidSectionError) as info:
        Section([0.0, 2.0, 1.0, 1.5], [-1.0, -1.0, -1.0, 0.0])
    assert info.value.rule == "self-intersecting"
    assert info.value.index == 2
    Section([0.0, 1.0, 2.0, 2.0], [-1.0, -1.0, -1.0, 0.0])  # a straight run is fine


def test_straight_sides_are_not_crossings():
    """Collinear offsets (a wedge side through 41 points, p = q = 1 superellipse) are valid:
    orientation tests within round-off of zero must not report a crossing."""
    s = np.linspace(0.0, 1.0, 41)
    for beam, draft in ((2.0, 1.0), (37.3, 11.1), (1e-3, 7e-4)):
        Section(0.5 * beam * s, -draft * (1 - s))


def test_zero_area_is_its_own_error():
    """A flat plate on the waterline is a hull end: ZeroAreaSectionError (an InvalidSectionError)."""
    with pytest.raises(ZeroAreaSectionError):
        Section([0.0, 1.0], [0.0, 0.0])
    with pytest.raises(ZeroAreaSectionError):
        Section([0.0, 0.0], [0.0, 0.0])


def test_from_offsets_cuts_at_waterline_and_drops_profile_points():
    """Offsets above the baseline with a cut-up stern: leading y = 0 points and the part above
    the waterline are removed; the cut is interpolated linearly."""
    y = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0]
    z = [0.0, 0.5, 1.0, 1.5, 2.5, 4.0]
    sec = Section.from_offsets(y, z, waterline=3.0)
    np.testing.assert_allclose(sec.y, [0.0, 1.0, 2.0, 2.0])
    np.testing.assert_allclose(sec.z, [-2.0, -1.5, -0.5, 0.0])
    with pytest.raises(ZeroAreaSectionError):
        Section.from_offsets([0.0, 1.0], [3.5, 4.0], waterline=3.0)
    # a flat of bottom given by its half-width gets a keel point on the centreline
    flat = Section.from_offsets([1.5, 2.0, 2.0], [0.0, 1.0, 2.0], waterline=2.0)
    np.testing.assert_allclose(flat.y, [0.0, 1.5, 2.0, 2.0])
    np.testing.assert_allclose(flat.z, [-2.0, -2.0, -1.0, 0.0])


def test_factories_reject_bad_dimensions():
    for call in (lambda: Section.rectangle(-1.0, 1.0), lambda: Section.semicircle(0.0),
                 lambda: Section.wedge(1.0, np.nan), lambda: Section.rectangle(2.0, 1.0, bilge_radius=1.5),
                 lambda: Section.semicircle(1.0, n=2)):
        with pytest.raises(ValueError):
            call()


# ---------------------------------------------------------------- resampling
def test_resample_keeps_corners_ends_and_shape():
    """Linear resampling of a polygon keeps its corners, so area and particulars are exact."""
    box = Section.rectangle(10.0, 4.0, n=3)
    new = box.resample(40)
    assert new.n_points >= 39
    assert np.any(np.isclose(new.y, 5.0) & np.isclose(new.z, -4.0))  # the corner
    assert new.area == pytest.approx(box.area, rel=1e-12)
    assert new.y[0] == 0.0 and new.z[-1] == 0.0


def test_resample_clusters_toward_waterline_and_bilge():
    """With the default clustering, the points are denser near the waterline and the bilge
    than at mid-bottom (density law of Section.resample)."""
    sec = Section.rectangle(10.0, 4.0, n=3).resample(60)
    pts = np.column_stack([sec.y, sec.z])
    step = np.hypot(*np.diff(pts, axis=0).T)
    mid = np.argmin(np.abs(sec.y[:-1] - 2.5) + np.abs(sec.z[:-1] + 4.0))
    corner = np.argmin(np.hypot(sec.y[:-1] - 5.0, sec.z[:-1] + 4.0))
    assert step[-1] < step[mid] and step[corner] < step[mid]
    uniform = Section.rectangle(10.0, 4.0, n=3).resample(60, waterline_clustering=0, bilge_clustering=0)
    ustep = np.hypot(np.diff(uniform.y), np.diff(uniform.z))
    assert ustep.max() / ustep.min() < 1.7  # corner snapping moves one node at most


def test_resample_pchip_improves_sparse_smooth_offsets():
    """Sparse offsets of a circle: the shape-preserving cubic recovers the area better than
    straight lines between the offsets (truth: pi R^2 / 2)."""
    sparse = Section.semicircle(1.0, n=7)
    lin = sparse.resample(200, interpolation="linear")
    cub = sparse.resample(200, interpolation="pchip")
    exact = np.pi / 2
    assert abs(cub.area - exact) < 0.3 * abs(lin.area - exact)


def test_resample_rejects_bad_arguments():
    sec = Section.semicircle(1.0)
    for kwargs in ({"n_points": 1}, {"n_points": 10.5}, {"n_points": 10, "interpolation": "spline"},
                   {"n_points": 10, "waterline_clustering": -1}):
        with pytest.raises(ValueError):
            sec.resample(**kwargs)


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from sections.geometry import _segments_intersect  # noqa: E402


@settings(max_examples=300, deadline=None)
@given(steps=st.lists(st.tuples(st.floats(-2.0, 2.0), st.sampled_from([0.0, 0.0, 0.5, 1.0])),
                      min_size=3, max_size=25))
def test_linear_self_intersection_rule_agrees_with_brute_force(steps):
    """Second method: a section accepted by the linear-time rule (monotone depth, no backtracking
    along horizontal runs) has no pair of crossing segments by the O(n^2) orientation test."""
    y = [0.0]
    z = [-10.0]
    for dy, dz in steps:
        y.append(max(y[-1] + dy, 0.1))
        z.append(min(z[-1] + dz, 0.0))
    z[-1] = 0.0
    try:
        sec = Section(y, z)
    except InvalidSectionError:
        return
    pts = np.column_stack([sec.y, sec.z])
    hit = _segments_intersect(pts, pts)
    assert not np.any(np.triu(hit, k=2))


def _pchip_cases(rng, n=300):
    """Random PCHIP data: 2-11 nodes, every third set monotone, every fifth with a repeated value."""
    for trial in range(n):
        x = np.unique(rng.uniform(0.0, 10.0, rng.integers(2, 12)))
        if x.size < 2:
            continue
        y = rng.normal(size=x.size)
        if trial % 3 == 0:
            y = np.cumsum(np.abs(y))                   # monotone data
        if trial % 5 == 0:
            y[rng.integers(0, x.size)] = y[0]          # a repeated value (zero secant)
        yield x, y


def test_pchip_matches_scipy_pchip_interpolator():
    """geometry.pchip is scipy's PchipInterpolator (second implementation as the truth), incl. flat
    runs, sign changes (zero derivatives) and two-point pieces."""
    from scipy.interpolate import PchipInterpolator

    from sections.geometry import pchip

    rng = np.random.default_rng(7)
    for x, y in _pchip_cases(rng):
        xi = np.linspace(x[0], x[-1], 41)
        np.testing.assert_allclose(pchip(x, (y,), xi)[0], PchipInterpolator(x, y)(xi), rtol=0, atol=1e-13)


def test_pchip_interpolates_and_preserves_shape():
    """geometry.pchip is a shape-preserving Hermite cubic (Fritsch & Carlson 1980): it passes
    through the nodes, is monotone on every interval where the data are, and stays within the
    data of each interval; several ordinates give the results of one at a time."""
    from sections.geometry import pchip

    rng = np.random.default_rng(7)
    for x, y in _pchip_cases(rng):
        np.testing.assert_allclose(pchip(x, (y,), x)[0], y, rtol=0, atol=1e-13)
        for a, b, ya, yb in zip(x[:-1], x[1:], y[:-1], y[1:]):
            v = pchip(x, (y,), np.linspace(a, b, 17))[0]
            lo, hi = min(ya, yb), max(ya, yb)
            assert np.all(v >= lo - 1e-12) and np.all(v <= hi + 1e-12)
            dv = np.diff(v) * np.sign(yb - ya)
            assert np.all(dv >= -1e-12)
        z = rng.normal(size=x.size)
        xi = np.linspace(x[0], x[-1], 41)
        both = pchip(x, (y, z), xi)
        np.testing.assert_array_equal(both[1], pchip(x, (z,), xi)[0])


def test_offsets_that_are_not_real_numbers_give_one_line():
    """Strings, None, complex numbers, booleans and ragged lists as offsets are an InvalidSectionError with rule
    ``not-a-number`` naming the array, before any numerics (no numpy message); the same in from_offsets, and a
    waterline that is not a number."""
    z = [-1.0, -0.5, 0.0]
    for bad in ("abc", None, [0.0, 1j, 1.0], [True, False, True], [[0.0], [1.0, 2.0], [3.0]]):
        for args in ((bad, z), ([0.0, 0.5, 1.0], bad)):
            with pytest.raises(InvalidSectionError) as err:
                Section(*args, name="st 3")
            assert err.value.rule == "not-a-number" and "\n" not in str(err.value) and "st 3" in str(err.value)
        with pytest.raises(InvalidSectionError, match="not-a-number"):
            Section.from_offsets(bad, [0.0, 0.5, 1.0], waterline=1.0)
    with pytest.raises(InvalidSectionError, match="waterline"):
        Section.from_offsets([0.0, 1.0], [0.0, 1.0], waterline="high")
    for bad in (float("nan"), float("inf"), "x", None, 2.5, True):
        with pytest.raises(ValueError, match="n_points must be an integer"):
            Section.semicircle(1.0).resample(bad)
        with pytest.raises(ValueError, match="radius must be a positive"):
            Section.semicircle(bad if bad != 2.5 else -2.5)


def test_resample_of_dense_offsets_is_bounded_and_keeps_the_shape():
    """Resampling 42,000 offsets bins their turning angles (4000 bins) instead of a 42,000 x 2001 Gaussian
    table: it takes well under a second and the new points lie on the given polyline (distance < 1e-9 of the
    size) with the ends exact; a section of fewer than 4000 offsets takes the unbinned path unchanged."""
    import time

    t = np.linspace(0.0, np.pi / 2, 42_000)
    dense = Section(np.sin(t), -0.8 * np.cos(t))
    t0 = time.perf_counter()
    r = dense.resample(101)
    assert time.perf_counter() - t0 < 2.0
    from sections.geometry import polyline_distance
    assert polyline_distance(r.y, r.z, dense.y, dense.z).max() < 1e-9
    assert r.y[0] == 0.0 and r.z[-1] == 0.0 and r.n_points == 101
