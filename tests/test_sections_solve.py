"""Tests of sections.solve: the array-level result of every route and its options.

Truths used: the radiation Dataset is defined as ``radiation_dataset(solve(...))``
(sections/radiation.py), so its values must be the solution's arrays; the
symmetric (heave) and antisymmetric (sway, roll) problems of a symmetric
section are independent (docs/theory.md §3, §4), so a dofs subset must give
the entries of the full solve; the retry options are defined by their
plain counterparts (``clip="retry"`` is ``clip=False`` in range and
``clip=True`` out of range; ``strict="retry"`` is ``strict=False`` with the
convergence recorded).
"""
from __future__ import annotations

import numpy as np
import pytest

import sections
from sections import Section, SectionSolution
from sections.errors import ConvergenceError, LewisRangeError

OMEGA = np.array([0.4, 1.0, 2.0, 3.5])
#: A bulb the close fit cannot follow: method="auto" sends it to Frank.
BULB = Section.from_offsets([0, 0.5, 0.6, 0.3, 0.35, 0.6, 0.8], [-2, -1.9, -1.5, -1.0, -0.6, -0.3, 0])
#: sigma = 0.165 at H0 = 1 is below the Lewis range (sigma_min = 3 pi / 32 = 0.295, docs/theory.md §1.3).
HOLLOW = Section.from_offsets([0.0, 0.05, 0.1, 1.0], [-1.0, -0.9, -0.2, 0.0])

CASES = [
    ("lewis", Section.rectangle(2.0, 1.0, bilge_radius=0.3), {}),
    ("conformal", Section.rectangle(2.0, 1.0, bilge_radius=0.3), {}),
    ("auto", Section.semicircle(1.0), {}),
    ("auto", BULB, {"frank_options": {"panels": 24}}),
    ("frank", Section.semicircle(1.0), {"panels": 24}),
]


def _dataset_values_equal(sol, ds):
    np.testing.assert_array_equal(ds["omega"].values, sol.omega)
    assert tuple(ds["influenced_dof"].values) == sol.dofs
    np.testing.assert_array_equal(ds["added_mass"].values, sol.added_mass)
    np.testing.assert_array_equal(ds["radiation_damping"].values, sol.damping)
    np.testing.assert_array_equal(ds["wave_amplitude_ratio"].values, sol.wave_amplitude_ratio)
    np.testing.assert_array_equal(ds["added_mass_infinite_frequency"].values, sol.added_mass_infinite_frequency)
    for name, (dims, values, *_) in sol.diagnostics.items():
        assert ds[name].dims == tuple(dims)
        np.testing.assert_array_equal(ds[name].values, values)
    assert ds.attrs["method"] == sol.method


@pytest.mark.parametrize("method, section, options", CASES, ids=[f"{m}-{s.name}" for m, s, _ in CASES])
def test_solve_arrays_are_the_radiation_dataset(method, section, options):
    sol = sections.solve(section, OMEGA, method, **options)
    assert isinstance(sol, SectionSolution)
    assert sol.added_mass.shape == (OMEGA.size, 3, 3)
    _dataset_values_equal(sol, sections.radiation(section, OMEGA, method, **options))


def test_auto_records_its_choice_in_the_solution():
    assert sections.solve(Section.semicircle(1.0), OMEGA).attrs["auto_choice"] == "conformal"
    sol = sections.solve(BULB, OMEGA, frank_options={"panels": 24}, dofs=("Heave",))
    assert (sol.method, sol.attrs["auto_choice"], sol.dofs) == ("auto", "frank", ("Heave",))


@pytest.mark.parametrize("method, options", [("lewis", {}), ("conformal", {}), ("frank", {"panels": 24})])
def test_dofs_subset_gives_the_entries_of_the_full_solve(method, options):
    sec = Section.rectangle(2.0, 1.0, bilge_radius=0.3)
    full = sections.solve(sec, OMEGA, method, **options)
    # Frank solves the same panelling; its assembly may reorder sums (round-off)
    exact = method != "frank"
    for subset in (("Heave",), ("Sway", "Roll"), ("Roll",)):
        part = sections.solve(sec, OMEGA, method, dofs=subset, **options)
        assert part.dofs == subset
        idx = [full.index(d) for d in subset]
        for got, ref in ((part.added_mass, full.added_mass[:, idx][:, :, idx]),
                         (part.damping, full.damping[:, idx][:, :, idx]),
                         (part.wave_amplitude_ratio, full.wave_amplitude_ratio[:, idx])):
            if exact:
                np.testing.assert_array_equal(got, ref)
            else:
                np.testing.assert_allclose(got, ref, rtol=1e-10, atol=1e-12 * np.abs(ref).max())


def test_solve_builds_no_dataset(monkeypatch):
    """Strip theory calls solve once per station: the mapped routes never assemble a Dataset."""
    import sys

    rad = sys.modules["sections.radiation"]   # the module (sections.radiation is the function)

    def forbidden(*args, **kwargs):
        raise AssertionError("solve built a Dataset")

    monkeypatch.setattr(rad, "radiation_dataset", forbidden)
    for method in ("lewis", "conformal", "auto"):
        sol = sections.solve(Section.semicircle(1.0), OMEGA, method, dofs=("Heave",))
        assert isinstance(sol.added_mass, np.ndarray)


def test_clip_retry_is_unclipped_in_range_and_clipped_outside():
    sec = Section.rectangle(2.0, 1.0, bilge_radius=0.3)
    plain = sections.solve(sec, OMEGA, "lewis")
    retry = sections.solve(sec, OMEGA, "lewis", clip="retry")
    np.testing.assert_array_equal(retry.added_mass, plain.added_mass)
    assert not retry.attrs["lewis_clipped"]
    with pytest.raises(LewisRangeError):
        sections.solve(HOLLOW, OMEGA, "lewis")
    clipped = sections.solve(HOLLOW, OMEGA, "lewis", clip=True, strict=False)
    retry = sections.solve(HOLLOW, OMEGA, "lewis", clip="retry", strict=False)
    np.testing.assert_array_equal(retry.added_mass, clipped.added_mass)
    np.testing.assert_array_equal(retry.damping, clipped.damping)
    assert retry.attrs["lewis_clipped"] and retry.attrs["sigma_used"] != retry.attrs["sigma_requested"]
    assert int(sections.radiation(HOLLOW, OMEGA, "lewis", clip="retry", strict=False).attrs["lewis_clipped"]) == 1


def test_strict_retry_takes_the_best_result_and_records_it():
    sec = Section.semicircle(1.0)
    opts = {"tolerance": 1e-9, "max_multipoles": 8}       # 8 multipoles cannot reach 1e-9
    with pytest.raises(ConvergenceError):
        sections.solve(sec, OMEGA, "conformal", **opts)
    best = sections.solve(sec, OMEGA, "conformal", strict=False, **opts)
    retry = sections.solve(sec, OMEGA, "conformal", strict="retry", **opts)
    np.testing.assert_array_equal(retry.added_mass, best.added_mass)
    np.testing.assert_array_equal(retry.damping, best.damping)
    assert retry.attrs["converged"] == 0 and "converged" not in best.attrs
    ok = sections.solve(sec, OMEGA, "lewis", strict="retry")
    np.testing.assert_array_equal(ok.added_mass, sections.solve(sec, OMEGA, "lewis").added_mass)
    assert ok.attrs["converged"] == 1


def test_lenient_is_each_routes_own_best_result_options():
    """lenient=True stands for the options each route registered (PRESETS): on the Lewis route it equals the
    explicit clip="retry", strict="retry" solve bit for bit (a second path), also where the plain solve raises
    (HOLLOW is below the Lewis range, docs/theory.md §1.3); explicit options win over the presets; on Frank
    and auto it changes nothing within the frequencies the routes resolve. Every route's lenient also sets
    negative_damping="zero" (sections.guards), Frank's high_frequency="rule"."""
    from sections.radiation import PRESETS
    assert PRESETS["lewis"]["lenient"] == {"clip": "retry", "strict": "retry", "negative_damping": "zero"}
    assert PRESETS["frank"]["lenient"] == {"high_frequency": "rule", "negative_damping": "zero"}
    assert PRESETS["auto"]["lenient"] == {"frank_options": {"high_frequency": "rule"}, "negative_damping": "zero"}
    with pytest.raises(LewisRangeError):
        sections.solve(HOLLOW, OMEGA, "lewis")
    lenient = sections.solve(HOLLOW, OMEGA, "lewis", lenient=True)
    explicit = sections.solve(HOLLOW, OMEGA, "lewis", clip="retry", strict="retry")
    np.testing.assert_array_equal(lenient.added_mass, explicit.added_mass)
    np.testing.assert_array_equal(lenient.damping, explicit.damping)
    assert lenient.attrs["lewis_clipped"] and lenient.attrs["converged"] in (0, 1)
    with pytest.raises(LewisRangeError):
        sections.solve(HOLLOW, OMEGA, "lewis", lenient=True, clip=False)
    for method, opts in (("frank", {"panels": 24}), ("auto", {})):
        a = sections.solve(Section.semicircle(1.0), OMEGA, method, lenient=True, **opts)
        b = sections.solve(Section.semicircle(1.0), OMEGA, method, **opts)
        np.testing.assert_array_equal(a.added_mass, b.added_mass)


def test_coefficients_only_keeps_the_coefficients_and_drops_the_rest():
    """coefficients_only=True gives the added mass and damping of the full solve bit for bit (truth: the full
    solve) and, on Frank, leaves out the infinite-frequency added mass and the far-field outputs; the mapping
    routes, for which they cost nothing, keep them."""
    sec = Section.rectangle(2.0, 1.0, bilge_radius=0.3)
    for method, opts in (("frank", {"panels": 24}), ("lewis", {}), ("conformal", {})):
        full = sections.solve(sec, OMEGA, method, dofs=("Heave",), **opts)
        lean = sections.solve(sec, OMEGA, method, dofs=("Heave",), coefficients_only=True, **opts)
        np.testing.assert_array_equal(lean.added_mass, full.added_mass)
        np.testing.assert_array_equal(lean.damping, full.damping)
        if method == "frank":
            assert lean.added_mass_infinite_frequency is None and lean.wave_amplitude_ratio is None
            assert full.added_mass_infinite_frequency is not None
        else:
            np.testing.assert_array_equal(lean.added_mass_infinite_frequency, full.added_mass_infinite_frequency)


@pytest.mark.parametrize("kwargs, fragment", [
    ({"omega": [1.0, -2.0]}, "solve: omega[1] = "),
    ({"omega": []}, "solve: omega is empty"),
    ({"rho": 0.0}, "solve: rho must be positive"),
    ({"g": np.nan}, "solve: g must be positive"),
    ({"method": "panel"}, "solve: unknown method 'panel'; available: ['auto', 'conformal', 'frank', 'lewis']"),
    ({"method": "lewis", "clip": "yes"}, "solve: clip must be True, False or 'retry', got 'yes'"),
    ({"method": "lewis", "strict": "no"}, "solve: strict must be True, False or 'retry', got 'no'"),
    ({"method": "lewis", "lenient": "yes"}, "solve: lenient must be True or False, got 'yes'"),
    ({"method": "frank", "coefficients_only": 1}, "solve: coefficients_only must be True or False, got 1"),
])
def test_solve_rejects_bad_input_with_one_clear_line(kwargs, fragment):
    kwargs = {"omega": OMEGA, **kwargs}
    with pytest.raises(ValueError) as info:
        sections.solve(Section.semicircle(1.0), **kwargs)
    assert fragment in str(info.value)
    with pytest.raises(TypeError, match="solve: section must be a sections.Section"):
        sections.solve([0.0, 1.0], OMEGA)


def test_section_lewis_form_is_the_lewis_factory():
    a = Section.lewis_form(2.0, 1.0, 0.85, n=31)
    b = sections.lewis.lewis_form(2.0, 1.0, 0.85, n=31)
    assert a == b and a.name == "Lewis form"
    assert abs(a.area_coefficient - 0.85) < 2e-3


def test_unknown_and_solve_only_options_are_named():
    """docs/design.md "Bad input": an option a route does not take is a ValueError naming it (not a
    TypeError), and radiation() refuses the options that would leave variables out of its Dataset, also
    inside auto's frank_options."""
    sec = Section.semicircle(1.0)
    for method in ("lewis", "conformal", "auto"):
        with pytest.raises(ValueError, match=r"solve: unknown option\(s\) \['bogus'\] for method"):
            sections.solve(sec, OMEGA, method, bogus=1)
    with pytest.raises(ValueError, match="frank_options: option 'far_field' belongs to sections.solve only"):
        sections.radiation(BULB, OMEGA, "auto", frank_options={"far_field": False})
    with pytest.raises(ValueError, match="option 'coefficients_only' belongs to sections.solve only"):
        sections.radiation(sec, OMEGA, "lewis", coefficients_only=True)
    lean = sections.solve(BULB, OMEGA, "auto", dofs=("Heave",), coefficients_only=True, frank_options={"panels": 24})
    full = sections.solve(BULB, OMEGA, "auto", dofs=("Heave",), frank_options={"panels": 24})
    assert lean.attrs["auto_choice"] == "frank" and lean.added_mass_infinite_frequency is None
    np.testing.assert_array_equal(lean.added_mass, full.added_mass)
    assert lean.attrs["panels"] == full.attrs["panels"] == 48      # the user's frank_options kept


@pytest.mark.parametrize("call, words", [
    (lambda: sections.solve(sections.Section.semicircle(1.0), [0.0]), "omega[0] = 0.0"),
    (lambda: sections.solve(sections.Section.semicircle(1.0), [1.0], "frnak"), "unknown method 'frnak'"),
    (lambda: sections.solve(sections.Section.semicircle(1.0), [1.0], dofs=["Pitch"]), "['Pitch']"),
    (lambda: sections.solve(sections.Section.semicircle(1.0), [1.0], rho=-1025.0), "rho"),
    (lambda: sections.Section.semicircle(-1.0), "Section.semicircle: radius"),
    (lambda: sections.Section.rectangle(0.0, 1.0), "Section.rectangle: beam"),
])
def test_argument_errors_are_sections_input_errors(call, words):
    """Source of truth: docs/design.md (Bad input: every input error of sections is a SectionsInputError,
    a ValueError, whose message names the function and the argument)."""
    with pytest.raises(sections.SectionsInputError) as info:
        call()
    assert isinstance(info.value, ValueError) and words in str(info.value)
