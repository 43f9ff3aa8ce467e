"""The section-coefficient provider (stripcore.coefficients).

Sources of truth: sections.radiation itself (exact mode must equal direct calls), docs/design.md data flow
(zero-area stations are hull ends with zero coefficients; Lewis out of range -> clipped and recorded).
"""
import numpy as np
import pytest

import sections
from stripcore.coefficients import OMEGA_FLOOR, section_coefficients


def test_exact_mode_equals_direct_calls_and_ends_are_zero():
    """Exact mode = sections.radiation at the distinct |omega_e|; None stations give zeros."""
    s1 = sections.Section.lewis_form(10.0, 4.0, 0.8)
    s2 = sections.Section.rectangle(8.0, 3.0)
    om = np.array([0.9, 0.5, -0.9, 1.3, 0.5])
    c = section_coefficients([None, s1, s2, None], om, "lewis", frequencies="exact")
    assert c.frequencies == "exact" and c.n_solved == 3
    for i, s in ((1, s1), (2, s2)):
        ds = sections.radiation(s, np.abs(om), method="lewis")
        a = ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
        b = ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
        np.testing.assert_allclose(c.added_mass[i], a, rtol=1e-12)
        np.testing.assert_allclose(c.damping[i], b, rtol=1e-12)
    assert np.all(c.added_mass[[0, 3]] == 0) and np.all(c.damping[[0, 3]] == 0)


def test_lewis_range_clipped_and_recorded():
    """A section outside the Lewis range is retried with clip=True and listed in ``clipped``."""
    bulb = sections.Section([0.0, 3.0, 3.0, 0.6, 0.6], [-6.0, -6.0, -4.0, -3.5, 0.0])
    with pytest.raises(sections.LewisRangeError):
        sections.radiation(bulb, [1.0], method="lewis")
    c = section_coefficients([bulb], [1.0], "lewis")
    assert c.clipped == [0] and np.all(np.isfinite(c.added_mass))


def test_zero_frequency_clamped():
    """|omega_e| = 0 is evaluated at the floor (finite), never passed as 0 to a solver."""
    s = sections.Section.semicircle(2.0)
    c = section_coefficients([s], [0.0, 1.0], "lewis")
    assert c.omega[0] == OMEGA_FLOOR and np.all(np.isfinite(c.added_mass))
    with pytest.raises(ValueError):
        section_coefficients([s], [1.0], "lewis", frequencies="dense")


@pytest.mark.parametrize("frequencies", ["exact", "table"])
def test_identical_stations_are_solved_once(frequencies):
    """A box-like hull repeats one section: the provider solves each distinct shape once per
    frequency set and gives every station the same coefficients (counted with a callable
    provider; truth: the section problem depends on the shape only)."""
    calls = []

    def provider(section, omega):
        calls.append(section.beam)
        ds = sections.radiation(section, omega, method="lewis", dofs=("Heave",))
        return (ds.added_mass.values[:, 0, 0], ds.radiation_damping.values[:, 0, 0])

    box = sections.Section.rectangle(10.0, 4.0, n=9, bilge_radius=1.0)
    other = sections.Section.rectangle(8.0, 4.0, n=9, bilge_radius=1.0)
    stations = [None, box, box, box, other, box, None]
    om = np.linspace(0.2, 2.0, 60 if frequencies == "table" else 7)
    res = section_coefficients(stations, om, method=provider, frequencies=frequencies, table_points=8)
    np.testing.assert_array_equal(res.added_mass[1], res.added_mass[5])
    np.testing.assert_array_equal(res.damping[2], res.damping[3])
    assert not np.allclose(res.added_mass[4], res.added_mass[1])
    if frequencies == "exact":
        assert len(calls) == 2  # one per distinct shape
    else:
        # per table level: one solve over the grid and its midpoints per distinct shape among
        # the probed stations (2: box, other); the unprobed box stations reuse the probe's
        # final-grid values
        levels, n = 1, 8
        while n < res.n_solved:
            n, levels = 2 * n - 1, levels + 1
        assert len(calls) == 2 * levels


def test_route_options_that_strip_theory_sets_are_refused_or_merged():
    """docs/design.md "Bad input": section options are merged over strip theory's own (no TypeError); the
    potentials and a dofs set without heave are refused with one line, as is a section_options that is not a
    dict in rao()."""
    import stripcore
    from stripcore.errors import CaseError

    sec = [sections.Section.semicircle(5.0)]
    om = np.array([0.5, 1.0])
    a = section_coefficients(sec, om, "lewis", frequencies="exact", lenient=False).added_mass
    b = section_coefficients(sec, om, "lewis", frequencies="exact").added_mass
    np.testing.assert_array_equal(a, b)
    with pytest.raises(ValueError, match="'potentials' is not a route option here"):
        section_coefficients(sec, om, "frank", potentials=True)
    with pytest.raises(ValueError, match="leaves out 'Heave'"):
        section_coefficients(sec, om, "lewis", dofs=("Sway",))
    hull = stripcore.hulls.series60(0.70, n_stations=11)
    with pytest.raises(CaseError, match="section_options must be a dict"):
        stripcore.rao(hull, omega=[0.6], section_options="lid")


def test_table_that_misses_its_tolerance_falls_back_to_exact_evaluation():
    """A table that cannot meet its tolerance (a provider with a step in b33 at 1 rad/s, which no spline in
    ln omega interpolates to 0.1 %) no longer raises: the coefficients are evaluated exactly at the needed
    frequencies (truth: the provider itself at those frequencies), ``fallback`` says why and a
    TableFallbackWarning is issued after 8x refinement (frequencies="table"); with "auto" the table is given
    up once it would need as many points as the run has frequencies (no warning); table_fallback=False keeps
    the RuntimeError for frequencies="table"."""
    from stripcore.strip.coefficients import TableFallbackWarning

    def stepped(section, omega):
        return 1000.0 + 0.0 * omega, np.where(omega < 1.0, 100.0, 300.0)

    s = sections.Section.semicircle(2.0)
    om = np.linspace(0.3, 3.0, 40)
    with pytest.warns(TableFallbackWarning, match="evaluated exactly"):
        c = section_coefficients([s, s], om, stepped, frequencies="table")
    assert c.frequencies == "exact" and "exceeds" in c.fallback and c.table_error == 0.0
    np.testing.assert_array_equal(c.damping[0], stepped(s, om)[1])
    auto = section_coefficients([s], om, stepped)          # 12 -> 23 points; 45 would exceed the 40 needed
    assert auto.frequencies == "exact" and auto.n_solved == om.size and "fewer than a refined" in auto.fallback
    np.testing.assert_array_equal(auto.damping[0], stepped(s, om)[1])
    with pytest.raises(RuntimeError, match="exceeds"):
        section_coefficients([s], om, stepped, frequencies="table", table_fallback=False)
    with pytest.raises(ValueError, match="table_fallback"):
        section_coefficients([s], om, stepped, table_fallback="no")


def test_provider_output_is_checked():
    """A provider callable is held to the rules of the routes: NaN or a wrong length is a ValueError naming
    the section and frequency, a negative b33 beyond 1e-6 of max(omega |a|, rho A omega) too; round-off
    negatives are set to zero (b33 >= 0)."""
    s = sections.Section.semicircle(2.0)
    om = np.array([0.5, 1.0])
    with pytest.raises(ValueError, match="not-finite"):
        section_coefficients([s], om, lambda sec, w: (w * 0 + 1.0, np.array([1.0, np.nan])))
    with pytest.raises(ValueError, match="must return two arrays"):
        section_coefficients([s], om, lambda sec, w: (np.ones(3), np.ones(3)))
    with pytest.raises(ValueError, match="damping >= 0"):
        section_coefficients([s], om, lambda sec, w: (w * 0 + 1.0, -w * 1e3))
    c = section_coefficients([s], om, lambda sec, w: (w * 0 + 1.0, -1e-9 * w))
    assert (c.damping == 0.0).all()


def test_negative_damping_and_high_frequency_rule_are_recorded_per_station():
    """At encounter frequencies far above the waves' (KR up to 1000), the Frank route's high-frequency rule and
    the damping guard act per station and are listed (``high_frequency``, ``roundoff_damping``), the
    damping is >= 0 everywhere and nothing is NaN; at ordinary frequencies the lists are empty."""
    s = sections.Section.semicircle(1.0)
    om = np.sqrt(9.81 * np.array([0.5, 2.0, 200.0, 1000.0]))
    c = section_coefficients([None, s], om, "frank", frequencies="exact")
    assert c.high_frequency == [1] and c.negative_damping == []
    assert np.isfinite(c.added_mass).all() and (c.damping >= 0).all()
    low = section_coefficients([s], om[:2], "frank", frequencies="exact")
    assert low.high_frequency == [] and low.negative_damping == []
    lew = section_coefficients([s], om, "conformal", frequencies="exact")
    assert (lew.damping >= 0).all() and lew.negative_damping == []
