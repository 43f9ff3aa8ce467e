"""The section-coefficient provider (stripcore.coefficients).

Sources of truth: sections.radiation itself (exact mode must equal direct calls), DESIGN.md data flow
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
