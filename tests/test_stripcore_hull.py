"""Hull, hydrostatics and quadrature (stripcore.hull, stripcore.quadrature).

Sources of truth: closed-form hydrostatics of a rectangular box barge (V = LBT, KB = T/2,
BM_L = L^2/(12 T), all coefficients 1, S = L(B + 2T)); exactness of the trapezoid rule for
piecewise-linear integrands; docs/conventions.md axes (AP -> midship conversion).
"""
import numpy as np
import pytest

import sections
import stripcore
from stripcore.errors import OffsetsError
from stripcore.quadrature import cut_integrals, station_positions, trapezoid_weights


def box(L=100.0, B=16.0, T=5.0, n=11, **kw):
    x = np.linspace(-L / 2, L / 2, n)
    secs = [sections.Section.rectangle(B, T, n=21) for _ in x]
    return stripcore.Hull.from_sections(x, secs, length=L, **kw)


def test_box_barge_hydrostatics_closed_form():
    """Closed form of a box barge: V = LBT, LCB = LCF = 0, KB = T/2, BM_L = L^2/(12T), C* = 1."""
    L, B, T = 100.0, 16.0, 5.0
    hs = box(L, B, T).hydrostatics()
    assert hs.volume == pytest.approx(L * B * T, rel=1e-12)
    assert hs.displacement == pytest.approx(1025 * L * B * T, rel=1e-12)
    assert abs(hs.lcb) < 1e-9 and abs(hs.lcf) < 1e-9
    assert hs.kb == pytest.approx(T / 2, rel=1e-12)
    assert hs.bm_l == pytest.approx(L ** 2 / (12 * T), rel=0.025)   # trapezoid on 11 stations: +2 %
    for c in (hs.block_coefficient, hs.prismatic_coefficient, hs.midship_coefficient, hs.waterplane_coefficient):
        assert c == pytest.approx(1.0, rel=1e-12)
    assert hs.wetted_surface == pytest.approx(L * (B + 2 * T), rel=1e-12)
    assert hs.gm_l == pytest.approx(hs.bm_l, rel=1e-12)   # KG = KB by default
    assert "Cb" in hs.table() and "BM_L" in hs.table()


def test_bm_l_trapezoid_value():
    """BM_L of the box: trapezoid of x^2 on 11 stations has the known O(h^2) excess (it is the rule used)."""
    L, T = 100.0, 5.0
    x = np.linspace(-50, 50, 11)
    il = trapezoid_weights(x) @ (16.0 * x ** 2)
    assert box(L, 16.0, T).hydrostatics().bm_l == pytest.approx(il / (L * 16 * T), rel=1e-12)


def test_ap_origin_converted_and_noted():
    """docs/conventions.md: offsets from the AP are converted to midship axes on entry, and the hull says so."""
    L = 100.0
    x = np.linspace(0, L, 11)
    secs = [sections.Section.rectangle(16.0, 5.0) for _ in x]
    h = stripcore.Hull.from_sections(x, secs, length=L, x_origin="AP")
    np.testing.assert_allclose(h.x, x - L / 2)
    assert any("AP" in n for n in h.notes)


def test_trapezoid_cut_integrals_exact_for_linear():
    """cut_integrals is exact for a linear integrand (trapezoid rule) at any cut, and at x_F is the full rule."""
    x = np.array([-3.0, -1.0, 0.5, 2.0, 4.0])
    f = 2.0 + 0.5 * x
    cuts = np.array([-3.0, -2.2, 0.0, 1.3, 4.0])
    I0, I1, fc = cut_integrals(f, x, cuts)
    F0 = lambda c: 2 * (c + 3) + 0.25 * (c ** 2 - 9)                       # noqa: E731
    F1 = lambda c: c * F0(c) - ((c ** 2 - 9) + 0.5 / 3 * (c ** 3 + 27))   # noqa: E731
    np.testing.assert_allclose(I0, F0(cuts), rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(fc, 2 + 0.5 * cuts, rtol=1e-13)
    assert I0[-1] == pytest.approx(trapezoid_weights(x) @ f, rel=1e-14)
    # first moment about the cut: exact at the stations (cuts 0, 4 are not all stations; check the end)
    assert I1[-1] == pytest.approx(4.0 * (trapezoid_weights(x) @ f) - trapezoid_weights(x) @ (x * f), rel=1e-13)
    assert np.all(np.isfinite(I1)) and I1[0] == 0.0 and F1(-3.0) == pytest.approx(0.0)


def test_station_positions_denser_toward_ends():
    """Stations cluster toward the ends (end spacing < midship spacing), ends exact."""
    x = station_positions(21, -50.0, 50.0)
    h = np.diff(x)
    assert x[0] == -50 and x[-1] == 50 and h[0] < 0.6 * h[10] and np.all(h > 0)
    with pytest.raises(ValueError):
        station_positions(2, 0, 1)


def test_resample_keeps_volume_and_clusters():
    """Resampled Series 60: volume within 0.5 % of the table hull, stations denser at the ends."""
    h = stripcore.hulls.series60(0.70)
    r = h.resample(31)
    assert r.n_stations == 31
    assert r.volume == pytest.approx(h.volume, rel=5e-3)
    d = np.diff(r.x)
    assert d[0] < d[15]


def test_bad_hull_inputs_name_station():
    """docs/design.md 'Bad input': unsorted, duplicated, interior zero-area stations raise OffsetsError naming the station."""
    s = sections.Section.rectangle(10.0, 4.0)
    with pytest.raises(OffsetsError, match=r"station 2 .*unsorted-x"):
        stripcore.Hull.from_sections([0.0, 2.0, 1.0, 3.0], [s, s, s, s], length=3.0)
    with pytest.raises(OffsetsError, match=r"station 2 .*duplicated-station"):
        stripcore.Hull.from_sections([0.0, 1.0, 1.0, 3.0], [s, s, s, s], length=3.0)
    with pytest.raises(OffsetsError, match=r"station 1 .*zero-area-inside-hull"):
        stripcore.Hull.from_sections([0.0, 1.0, 2.0, 3.0], [s, None, s, s], length=3.0)
    with pytest.raises(OffsetsError, match="missing-stations"):
        stripcore.Hull.from_sections([0.0, 1.0], [s, s], length=1.0)
    h = stripcore.Hull.from_sections([0.0, 1.0, 2.0, 3.0], [None, s, s, None], length=3.0)
    assert h.area[0] == 0 and h.area[-1] == 0 and h.smith_depth[0] == 0


# ----------------------------------------------------------------------------- dense stations, progress
from stripcore.hull import hull as hull_module  # noqa: E402


def semicircle(r, n):
    """Half of a circle of radius r (keel to waterline), n points: area pi r^2 / 2, beam 2 r, draft r."""
    t = np.linspace(0.0, 0.5 * np.pi, n)
    return sections.Section(r * np.sin(t), -r * np.cos(t))


def test_dense_stations_are_resampled_with_a_note():
    """A CAD export with 42,000 points per station is bounded to MAX_STATION_POINTS points per station (noted in
    hull.notes); the resampled contour lies on the given one, so area (pi r^2/2 for a semicircle), beam and draft
    stay those of the dense polyline to the chord error of MAX_STATION_POINTS points (< 1e-5)."""
    limit = hull_module.MAX_STATION_POINTS
    x = np.linspace(-50.0, 50.0, 5)
    r = 6.0 * (1.0 - 0.5 * (2 * x / 100.0) ** 2)
    dense = [semicircle(ri, 42000) for ri in r]
    h = stripcore.Hull.from_sections(x, dense, length=100.0)
    assert all(s.n_points <= limit for s in h.sections)
    for s, ri in zip(h.sections, r):
        assert s.area == pytest.approx(0.5 * np.pi * ri ** 2, rel=1e-5)
        assert s.half_breadth == pytest.approx(ri, rel=1e-12) and s.draft == pytest.approx(ri, rel=1e-12)
        rad = np.hypot(np.asarray(s.y), np.asarray(s.z))       # every new point on the circle (chord sag only)
        assert np.all(np.abs(rad - ri) <= ri * (1 - np.cos(0.25 * np.pi / 41999)) + 1e-12)
    note = [n for n in h.notes if "MAX_STATION_POINTS" in n]
    assert len(note) == 1 and "42000" in note[0] and str(limit) in note[0]
    # derived hulls carry the note once and do not resample again
    assert [n for n in h.with_mass(pitch_gyradius=25.0).notes if "MAX_STATION_POINTS" in n] == note


def test_stations_within_the_limit_are_untouched():
    """Stations with MAX_STATION_POINTS points or fewer are the very Section objects given, and no note is added."""
    limit = hull_module.MAX_STATION_POINTS
    secs = [semicircle(5.0, limit), semicircle(6.0, 21), semicircle(5.0, limit)]
    h = stripcore.Hull.from_sections([-10.0, 0.0, 10.0], secs, length=20.0)
    assert all(a is b for a, b in zip(h.sections, secs))
    assert not any("MAX_STATION_POINTS" in n for n in h.notes)


class FakeTerminal:
    """A stream that says it is a terminal and records what is written."""

    def __init__(self, tty=True):
        self.text, self.tty = "", tty

    def isatty(self):
        return self.tty

    def write(self, s):
        self.text += s

    def flush(self):
        pass


def test_progress_only_on_a_terminal_and_after_the_delay(monkeypatch):
    """Progress is written to a terminal once the work has run longer than PROGRESS_DELAY, and its line is cleared
    at the end; nothing is written to a stream that is not a terminal, or before the delay."""
    term, pipe = FakeTerminal(), FakeTerminal(tty=False)
    monkeypatch.setattr(hull_module, "PROGRESS_DELAY", 3600.0)
    p = hull_module._Progress("work", 10, stream=term)
    p.update(5)
    p.close()
    assert term.text == ""
    monkeypatch.setattr(hull_module, "PROGRESS_DELAY", -1.0)
    for stream in (term, pipe):
        p = hull_module._Progress("work", 10, stream=stream)
        p.update(4)
        p.update(10)
        p.close()
    assert pipe.text == ""
    assert "\rwork: 4/10" in term.text and "\rwork: 10/10" in term.text and term.text.endswith("\r")
    # Hull.resample reports its stations on stderr
    monkeypatch.setattr(hull_module.sys, "stderr", term)
    term.text = ""
    stripcore.hulls.series60(0.7).resample(9)
    assert "resampling: 9/9" in term.text


def test_station_counts_are_whole_numbers_within_the_bounds():
    """check_station_count: whole numbers from 3 to MAX_STATIONS pass unchanged (21.0 -> 21); 2, 3.7, True, nan
    and MAX_STATIONS + 1 are refused naming the caller; Hull.resample applies it."""
    check = hull_module.check_station_count
    assert check(3) == 3 and check(21.0) == 21 and check(np.int64(41)) == 41
    assert check(hull_module.MAX_STATIONS) == hull_module.MAX_STATIONS
    for bad in (2, 3.7, True, float("nan"), hull_module.MAX_STATIONS + 1, "21"):
        with pytest.raises(ValueError, match="who"):
            check(bad, "who")
    with pytest.raises(ValueError, match="Hull.resample"):
        stripcore.hulls.series60(0.7).resample(4.5)
