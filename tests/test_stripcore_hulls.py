"""Embedded hulls (stripcore.hulls).

Sources of truth: Todd (1963) Series 60 parent particulars as listed in
validation/series60_todd1963_offsets/SOURCE.md (Cb 0.70: Cp 0.710, LCB 0.5 % L fwd);
the Wigley table shared/data/wigley_hulls/hull_definitions.csv (Journee 1992: volumes, Cm);
KCS published particulars (NMRI readhull.txt / SOURCE.md: V 52030 m3, Cb 0.6505, LCB -1.48 % L).
"""
import pytest

from stripcore import hulls


def test_series60_cb070_hydrostatics_vs_todd():
    """Todd (1963) Cb 0.70 parent: Cb and Cp within 0.5 %, LCB within 0.2 % L (41 stations)."""
    h = hulls.series60(0.70, n_stations=41)
    hs = h.hydrostatics()
    assert hs.length == pytest.approx(121.92) and hs.length / hs.beam == pytest.approx(7.0, rel=1e-3)
    assert hs.beam / hs.draft == pytest.approx(2.5, rel=1e-9)
    assert hs.block_coefficient == pytest.approx(0.70, rel=5e-3)
    assert hs.prismatic_coefficient == pytest.approx(0.710, rel=5e-3)
    assert abs(hs.lcb / hs.length - 0.005) <= 0.002
    assert hs.midship_coefficient == pytest.approx(0.986, rel=5e-3)


@pytest.mark.parametrize("cb,cp,lcb", [(0.60, 0.614, -0.015), (0.65, 0.661, -0.005), (0.75, 0.758, 0.015),
                                       (0.80, 0.805, 0.025)])
def test_series60_other_parents(cb, cp, lcb):
    """Todd's other parents (SOURCE.md, nominal values): Cb, Cp within 1 %, LCB within 0.2 % L (41 stations)."""
    hs = hulls.series60(cb, n_stations=41).hydrostatics()
    assert hs.block_coefficient == pytest.approx(cb, rel=1e-2)
    assert hs.prismatic_coefficient == pytest.approx(cp, rel=1e-2)
    assert abs(hs.lcb / hs.length - lcb) <= 0.002


def test_series60_intermediate_cb_between_parents():
    """Interpolated Cb 0.725 lies between the 0.70 and 0.75 parents and says so in its notes."""
    a = hulls.series60(0.70).hydrostatics().block_coefficient
    b = hulls.series60(0.75).hydrostatics().block_coefficient
    h = hulls.series60(0.725)
    c = h.hydrostatics().block_coefficient
    assert a < c < b and abs(c - 0.5 * (a + b)) < 0.01
    assert any("interpolated" in n for n in h.notes)
    with pytest.raises(ValueError):
        hulls.series60(0.85)


@pytest.mark.parametrize("variant", ["I", "II", "III", "IV"])
def test_wigley_volume_and_cm(variant):
    """Journee (1992) table: displaced volume within 0.3 %, Cm to 3 digits (41 stations)."""
    ref = {"I": (0.0946, 0.909), "II": (0.1892, 0.909), "III": (0.0780, 0.667), "IV": (0.1560, 0.667)}[variant]
    h = hulls.wigley(variant)
    hs = h.hydrostatics()
    assert hs.volume == pytest.approx(ref[0], rel=3e-3)
    assert hs.midship_coefficient == pytest.approx(ref[1], abs=1.5e-3)
    assert h.rho == 1000.0 and h.mass.pitch_gyradius == pytest.approx(0.75)


def test_kcs_particulars():
    """KCS (NMRI): V within 0.3 % of 52030 m3, Cb within 0.3 % of 0.6505, LCB within 0.1 % L of -1.48 % L."""
    h = hulls.kcs()
    hs = h.hydrostatics()
    assert hs.volume == pytest.approx(52030.0, rel=3e-3)
    assert hs.block_coefficient == pytest.approx(0.6505, rel=3e-3)
    assert abs(hs.lcb / hs.length + 0.0148) < 1e-3
    assert any("AP" in n for n in h.notes)
    assert h.x[0] == pytest.approx(-6.0 - 115.0)


def test_mass_options_accepted_by_embedded_hulls():
    """Every embedded hull accepts pitch_gyradius= and kg=."""
    for make in (lambda **k: hulls.series60(0.7, **k), lambda **k: hulls.wigley("III", **k),
                 lambda **k: hulls.kcs(**k)):
        h0 = make()
        h = make(pitch_gyradius=0.24 * h0.length, kg=h0.draft)
        assert h.mass.pitch_gyradius == pytest.approx(0.24 * h0.length, rel=1e-9)
        assert h.mass.kg == pytest.approx(h0.draft)
        assert h.hydrostatics().gm_l == pytest.approx(h0.hydrostatics().gm_l - (h0.draft - h0.kb), rel=1e-9)


@pytest.mark.parametrize("cb", [0.70, 0.72])
def test_series60_with_n_stations_equals_the_resampled_table_hull(cb):
    """series60(n_stations=N) builds the hull at the resampled stations directly from the offsets
    grid; truth: the second route, the hull at the table's own stations resampled with Hull.resample
    (same stations, sections, notes, masses and hydrostatics, exactly)."""
    import numpy as np

    direct = hulls.series60(cb, n_stations=21, kg=6.0)
    ref = hulls.series60(cb, kg=6.0).resample(21)
    np.testing.assert_array_equal(direct.x, ref.x)
    for a, b in zip(direct.sections, ref.sections):
        assert (a is None) == (b is None)
        if a is not None:
            np.testing.assert_array_equal(a.y, b.y)
            np.testing.assert_array_equal(a.z, b.z)
    assert direct.notes == ref.notes and direct.name == ref.name and direct.file == ref.file
    assert direct.source == ref.source
    if cb == 0.70:                  # a parent: the source is the table file (a path, not a file object)
        assert direct.source.endswith(".csv") and not direct.source.startswith("<")
    np.testing.assert_array_equal(direct.mass.mass_per_length, ref.mass.mass_per_length)
    hd, hr = direct.hydrostatics().as_dict(), ref.hydrostatics().as_dict()
    assert hd.keys() == hr.keys() and {"displacement", "lcb", "gm_l"} <= set(hd)
    for key in hd:
        assert hd[key] == hr[key], key


@pytest.mark.parametrize("call, words", [
    (lambda: hulls.series60("x"), ["block_coefficient", "'x'"]),
    (lambda: hulls.series60(0.7, beam=0.0), ["beam"]),
    (lambda: hulls.series60(0.7, length=float("nan")), ["length"]),
    (lambda: hulls.series60(0.7, n_stations=2.5), ["n_stations", "2.5"]),
    (lambda: hulls.series60(0.7, n_stations=True), ["n_stations"]),
    (lambda: hulls.wigley(length=0.0), ["wigley", "length"]),
    (lambda: hulls.wigley(beam=float("nan")), ["wigley", "beam"]),
    (lambda: hulls.wigley(n_stations=2), ["wigley", "n_stations"]),
    (lambda: hulls.wigley(points=1), ["wigley", "points"]),
    (lambda: hulls.kcs(scale=0.0), ["kcs", "scale"]),
    (lambda: hulls.kcs(scale=-2.0), ["kcs", "scale"]),
    (lambda: hulls.kcs(n_stations=3.5), ["kcs", "n_stations"]),
])
def test_embedded_hull_arguments_are_checked(call, words):
    """Embedded hulls refuse bad dimensions, scales and station counts with a ValueError naming the function and
    the argument (a station count of 2.5 is not truncated to 2, a zero scale does not divide by zero)."""
    with pytest.raises(ValueError) as ei:
        call()
    assert all(w in str(ei.value) for w in words), str(ei.value)


def test_whole_float_station_counts_are_accepted():
    """n_stations = 21.0 is the whole number 21: the same hull as n_stations = 21."""
    a, b = hulls.series60(0.7, n_stations=21), hulls.series60(0.7, n_stations=21.0)
    assert a.n_stations == b.n_stations == 21 and a.volume == b.volume


def test_embedded_hull_argument_errors_are_hull_input_errors():
    """Source of truth: docs/design.md (Bad input: stripcore's input errors are HullInputError subclasses
    of ValueError with a rule): an out-of-range block coefficient or an unknown Wigley variant."""
    from stripcore.errors import HullInputError
    with pytest.raises(HullInputError, match=r"block_coefficient must be in \[0.60, 0.80\], got 0.95"):
        hulls.series60(0.95)
    with pytest.raises(HullInputError, match="variant must be one of"):
        hulls.wigley("V")
