"""Tests of sections.lewis (docs/theory.md §1).

Truths: the §1.2 test vector (H0 = 1.6, sigma = 0.92); the semicircle
(a1 = a3 = 0, M = R); the identities of §1.1 for y_w, T, A; the analytic range
limits of §1.3 (cusp a3 = -1/3 at sigma_max, |a1| + 3 a3 = 1 at sigma_min).
"""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sections import LewisRangeError, Section
from sections.lewis import admissible_range, coefficients, lewis_map, section_lewis_map


def test_theory_test_vector():
    """H0 = 1.6, sigma = 0.92 -> a1 = 0.211898, a3 = -0.081775, M/T = 1.415776 (docs/theory.md §1.2)."""
    lc = coefficients(1.6, 0.92)
    assert lc.a1 == pytest.approx(0.211898, abs=5e-7)
    assert lc.a3 == pytest.approx(-0.081775, abs=5e-7)
    assert lc.scale_over_draft == pytest.approx(1.415776, abs=5e-7)
    assert not lc.clipped


def test_semicircle():
    lc = coefficients(1.0, np.pi / 4)
    assert abs(lc.a1) < 1e-15 and abs(lc.a3) < 1e-15
    m = lewis_map(3.0, 3.0, np.pi / 4)
    assert m.scale == pytest.approx(3.0, rel=1e-15)


@settings(max_examples=200, deadline=None)
@given(h0=st.floats(0.2, 5.0), frac=st.floats(0.0, 1.0))
def test_round_trip_reproduces_half_breadth_draft_area(h0, frac):
    """Inside the admissible range the map reproduces y_w, T and A to round-off (§1.1)."""
    smin, smax = admissible_range(h0)
    sigma = smin + (smax - smin) * (0.001 + 0.998 * frac)
    m = lewis_map(h0 * 2.0, 2.0, sigma)
    assert m.half_breadth == pytest.approx(h0 * 2.0, rel=1e-12)
    assert m.draft == pytest.approx(2.0, rel=1e-12)
    assert m.area == pytest.approx(sigma * 2 * h0 * 2.0 * 2.0, rel=1e-11)
    assert m.is_univalent(1e-9)


@pytest.mark.parametrize("h0", [0.3, 0.8, 1.0, 1.6, 3.0])
def test_range_limits(h0):
    """At sigma_max the double root gives the bilge cusp a3 = -1/3; at sigma_min the map is
    tangent at the waterline or keel, |a1| + 3 a3 = 1 (docs/theory.md §1.3). Both are on the edge of
    univalence: max |lambda| = 1."""
    smin, smax = admissible_range(h0)
    top = coefficients(h0, smax)
    assert top.a3 == pytest.approx(-1.0 / 3.0, abs=1e-7)
    bottom = coefficients(h0, smin)
    assert abs(bottom.a1) + 3 * bottom.a3 == pytest.approx(1.0, abs=1e-9)
    for s in (smin, smax):
        assert lewis_map(h0, 1.0, s).max_root_modulus() == pytest.approx(1.0, abs=1e-6)
    # just inside: univalent; just outside: raises
    assert lewis_map(h0, 1.0, smin * 1.01).is_univalent()
    with pytest.raises(LewisRangeError, match="outside the admissible range"):
        coefficients(h0, smax * 1.01)
    with pytest.raises(LewisRangeError):
        coefficients(h0, smin * 0.99)


def test_sigma_min_values():
    """sigma_min = 3 pi/32 at H0 = 1, tending to 3 pi/16 for H0 -> 0 or infinity (§1.3)."""
    assert admissible_range(1.0)[0] == pytest.approx(3 * np.pi / 32)
    assert admissible_range(1e-6)[0] == pytest.approx(3 * np.pi / 16, rel=1e-5)
    assert admissible_range(1e6)[0] == pytest.approx(3 * np.pi / 16, rel=1e-5)


def test_clip_records_what_it_did():
    """clip=True moves sigma just inside the range, keeps B and T, and says so."""
    smin, smax = admissible_range(0.4)
    m = lewis_map(0.4, 1.0, 0.5 * smin, clip=True)
    assert m.info["clipped"] is True
    assert m.info["sigma_requested"] == pytest.approx(0.5 * smin)
    assert smin < m.info["sigma"] < 1.01 * smin
    assert m.half_breadth == pytest.approx(0.4) and m.draft == pytest.approx(1.0)
    assert m.area_coefficient == pytest.approx(m.info["sigma"], rel=1e-10)
    assert m.is_univalent()


def test_fine_v_section_is_out_of_range():
    """A V-shaped fore-body section (triangle, sigma = 0.5) with H0 = 0.2 lies below
    sigma_min = 3 pi/32 (2 - 0.2) = 0.530 and is not a Lewis form, as docs/theory.md §1.3 warns;
    with H0 = 0.4 (sigma_min = 0.471) it is."""
    tri = Section.wedge(0.4, 1.0)  # H0 = 0.2, sigma = 0.5
    with pytest.raises(LewisRangeError):
        section_lewis_map(tri)
    assert section_lewis_map(tri, clip=True).info["clipped"]
    assert section_lewis_map(Section.wedge(0.8, 1.0)).info["clipped"] is False


def test_bad_arguments():
    with pytest.raises(ValueError):
        admissible_range(-1.0)
    with pytest.raises(LewisRangeError):
        coefficients(1.0, np.nan)
    with pytest.raises(ValueError):
        lewis_map(0.0, 1.0, 0.8)
