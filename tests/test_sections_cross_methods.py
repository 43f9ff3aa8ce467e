"""Two independent 2-D methods on the same shapes: Frank panels vs Ursell–Tasai multipoles.

Truth: each method checks the other (docs/theory.md §7 check 3). They share nothing but
the geometry: Frank panels the offsets traced from the map (sections.frank), the
multipoles work on the map itself (sections.multipole). Agreement within 0.5 %
on heave, sway, roll and the sway–roll coupling is the criterion (validation/README.md).
"""
import numpy as np
import pytest

import sections
from sections import InvalidSectionError
from sections.conformal import fit
from sections.lewis import admissible_range, lewis_map

G = 9.81
RHO = 1025.0
ENTRIES = [("Heave", "Heave"), ("Sway", "Sway"), ("Roll", "Roll"), ("Sway", "Roll"), ("Roll", "Sway")]


def _scales(mapping):
    """Natural scales rho A, rho A y_w, rho A y_w^2 of the entries."""
    a, yw = mapping.area, mapping.half_breadth
    return {("Heave", "Heave"): RHO * a, ("Sway", "Sway"): RHO * a, ("Roll", "Roll"): RHO * a * yw**2,
            ("Sway", "Roll"): RHO * a * yw, ("Roll", "Sway"): RHO * a * yw}


def _compare(mapping, kyw, n_offsets=121, section=None):
    omega = np.sqrt(np.asarray(kyw) * G / mapping.half_breadth)
    sec = mapping.to_section(n_offsets) if section is None else section
    ut = sections.radiation(mapping, omega, method="lewis" if mapping.n_terms == 2 else "conformal",
                            tolerance=5e-5)
    fr = sections.radiation(sec, omega, method="frank")
    worst = 0.0
    for (i, j), scale in _scales(mapping).items():
        for var, s in (("added_mass", scale), ("radiation_damping", scale * omega)):
            u = ut[var].sel(influenced_dof=i, radiating_dof=j).values
            f = fr[var].sel(influenced_dof=i, radiating_dof=j).values
            # relative to the value, or to 5 % of its natural scale when the entry is small
            err = np.abs(f - u) / np.maximum(np.abs(u), 0.05 * s)
            worst = max(worst, float(err.max()))
    return worst


def test_lewis_test_vector():
    """H0 = 1.6, sigma = 0.92 at K y_w = 0.25, 0.5, 1, 1.5 (docs/theory.md §3.7): within 0.5 %."""
    assert _compare(lewis_map(1.6, 1.0, 0.92), [0.25, 0.5, 1.0, 1.5]) < 5e-3


def _random_lewis_forms(count, seed=2026):
    rng = np.random.default_rng(seed)
    maps = []
    while len(maps) < count:
        h0 = rng.uniform(0.4, 2.5)
        smin, smax = admissible_range(h0)
        sigma = rng.uniform(smin + 0.1 * (smax - smin), min(smax - 0.1 * (smax - smin), 1.0))
        m = lewis_map(h0, 1.0, sigma)
        try:
            m.to_section(121)  # ship-like: the keel is the deepest point
        except InvalidSectionError:
            continue
        maps.append(m)
    return maps


@pytest.mark.parametrize("index", range(20))
def test_twenty_random_lewis_forms(index):
    """Twenty random admissible Lewis forms (seeded), K y_w = 0.3, 1.0, 2.0: within 0.5 %."""
    mapping = _random_lewis_forms(20)[index]
    assert _compare(mapping, [0.3, 1.0, 2.0]) < 5e-3


def test_rounded_rectangle_ten_term_map():
    """docs/theory.md §2.2: Ursell–Tasai on the 10-term map of the rounded rectangle (y_w = 1, T = 0.8,
    bilge radius 0.2, 30 offsets) and Frank on the exact rounded rectangle agree within 0.5 % at
    omega^2 y_w/g = 0.5 and 1 (docs/theory.md: 0.3 %; the difference includes the fit's own error)."""
    mapping = fit(sections.Section.rectangle(2.0, 0.8, n=30, bilge_radius=0.2), 10)
    exact = sections.Section.rectangle(2.0, 0.8, n=201, bilge_radius=0.2)
    assert _compare(mapping, [0.5, 1.0], section=exact) < 5e-3


def test_infinite_frequency_added_mass_two_methods():
    """a_jk(inf): closed form / least squares on the map (multipole) vs Frank with G = ln(r/r1)
    on its offsets, Lewis test vector: heave and sway within 0.1 %, roll and coupling 0.5 %."""
    mapping = lewis_map(1.6, 1.0, 0.92)
    ut = sections.radiation(mapping, [1.0], method="lewis").added_mass_infinite_frequency.values
    fr = sections.radiation(mapping.to_section(121), [1.0], method="frank").added_mass_infinite_frequency.values
    np.testing.assert_allclose(fr[1, 1], ut[1, 1], rtol=1e-3)
    np.testing.assert_allclose(fr[0, 0], ut[0, 0], rtol=1e-3)
    np.testing.assert_allclose(fr[[0, 2, 2], [2, 0, 2]], ut[[0, 2, 2], [2, 0, 2]], rtol=5e-3)
