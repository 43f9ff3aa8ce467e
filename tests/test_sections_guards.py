"""The guards every section route passes through (sections.guards): negative damping and the memory limit.

Sources of truth: radiation damping is radiated energy, so a diagonal b_jj < 0 is never physical (docs/theory.md
§3.5, the energy balance b = rho g^2 Abar^2 / omega^3 >= 0); the round-off bound and the memory estimates are the
rules stated in the module docstring, checked against the arrays themselves and against the measured peak memory.
"""
from __future__ import annotations

import dataclasses
import resource
import subprocess
import sys
import time

import numpy as np
import pytest

import sections
from sections import Section, guards
from sections.errors import FrankInputError, NegativeDampingError, ResourceLimitError

RHO, G = 1025.0, 9.81


def _solution(b_heave, omega=(1.0, 2.0, 3.0), a_heave=1000.0, method="lewis"):
    """A one-dof heave SectionSolution of the semicircle (area pi/2) with the given damping."""
    om = np.asarray(omega, float)
    a = np.full((om.size, 1, 1), a_heave)
    b = np.asarray(b_heave, float).reshape(om.size, 1, 1)
    return sections.SectionSolution(om, ("Heave",), a, b, method, RHO, G, section=Section.semicircle(1.0))


def test_roundoff_negative_is_zeroed_and_flagged_and_a_real_one_refused():
    """b = -1e-7 S is round-off (bound 1e-6 S, S = max(omega |a|, |b|, rho A omega)): set to zero, flag bit 8;
    b = -1e-3 S is beyond it: NegativeDampingError naming the dof, frequency and rule on one line, or with
    negative_damping="zero" set to zero with flag bit 1. Positive damping passes unchanged."""
    om = np.array([1.0, 2.0, 3.0])
    S = np.maximum(om * 1000.0, RHO * (np.pi / 2) * om)       # the scale of the rule
    sol = guards.guard_damping(_solution([-1e-7 * S[0], 5.0, 7.0]))
    assert sol.damping[0, 0, 0] == 0.0 and sol.damping[1, 0, 0] == 5.0 and sol.damping[2, 0, 0] == 7.0
    assert list(sol.diagnostics["flag"][1]) == [8, 0, 0] and sol.attrs["negative_damping_zeroed"] == 1
    bad = _solution([1.0, -1e-3 * S[1], 2.0])
    with pytest.raises(NegativeDampingError) as err:
        guards.guard_damping(bad)
    msg = str(err.value)
    assert "\n" not in msg and "Heave" in msg and "omega = 2 rad/s" in msg and "[rule: damping >= 0]" in msg
    zeroed = guards.guard_damping(bad, "zero")
    assert zeroed.damping[1, 0, 0] == 0.0 and list(zeroed.diagnostics["flag"][1]) == [0, 1, 0]
    assert (bad.damping[1, 0, 0] < 0)          # the input is not modified
    with pytest.raises(ValueError, match="negative_damping must be"):
        guards.guard_damping(bad, "ignore")


def test_bound_sits_between_measured_roundoff_and_real_failures():
    """The bound 1e-6 S (Frank 1e-5) lies above the round-off negatives measured on the routes (multipoles
    < 1e-9 S; Frank 2e-7 S at its automatic count) and below the real failures (Frank beyond its panel
    resolution, 8e-5 S and more): a flag for the first, a refusal for the second."""
    assert 1e-9 < guards.DAMPING_ROUNDOFF < 8e-5
    from sections.frank.route import FRANK_DAMPING_RESOLUTION
    assert 2e-7 < FRANK_DAMPING_RESOLUTION < 8e-5
    s = Section.semicircle(1.0)
    om = np.sqrt(G * np.array([0.5, 2.0, 20.0]))
    sol = sections.solve(s, om, "frank")
    assert sol.attrs["damping_resolution"] == pytest.approx(max(1e-5, 2e-3 * 1e-3))
    assert guards.damping_roundoff(sol) == sol.attrs["damping_resolution"]


@pytest.mark.parametrize("method", ["lewis", "conformal", "frank", "auto"])
def test_every_route_returns_nonnegative_damping_with_a_flag(method):
    """Every route's result goes through the guard: the diagonal damping is >= 0 at every frequency, the
    ``flag`` diagnostic (omega, int) is there, in the Dataset too, with ``flag_meaning`` naming bits 1 and 8
    (Ursell circle, KR from 0.05 to 100, and a Series 60-like V section)."""
    KR = np.array([0.05, 0.5, 1.0, 5.0, 20.0, 100.0])
    for sec in (Section.semicircle(1.0), Section.lewis_form(2.0, 1.0, 0.6)):
        om = np.sqrt(KR * G / max(sec.half_breadth, sec.draft))
        sol = sections.solve(sec, om, method, lenient=True)
        b = np.diagonal(sol.damping, axis1=1, axis2=2)
        assert (b >= 0).all()
        dims, flag = sol.diagnostics["flag"][:2]
        assert dims == ("omega",) and flag.shape == om.shape and flag.dtype.kind == "i"
        assert "bit 1" in sol.attrs["flag_meaning"] and "bit 8" in sol.attrs["flag_meaning"]
    ds = sections.radiation(Section.semicircle(1.0), om, method, lenient=True)
    assert "flag" in ds and ds.flag.dims == ("omega",) and "negative_damping_zeroed" in ds.attrs


def test_conformal_map_roll_of_a_circle_is_not_refused():
    """The roll of a circle about its centre does not radiate (b44 = 0, a44 = 0 to round-off): a given
    ConformalMap has no Section, and the floor rho A omega y_w^2 of the map's own area keeps its round-off
    negatives (1e-30) inside the bound instead of refusing them."""
    circle = sections.ConformalMap(np.array([1.0]))
    sol = sections.solve(circle, [1.0, 3.0], "conformal")
    assert (np.diagonal(sol.damping, axis1=1, axis2=2) >= 0).all()


def test_user_route_registered_with_register_alone_is_guarded():
    """A route that returns its own Dataset (register()) is guarded too: its negative damping beyond round-off
    is refused by solve and radiation, and zeroed with lenient=True."""
    from sections.radiation import ROUTES, register

    def negative_route(section, omega, *, rho, g, dofs=None):
        om = np.asarray(omega, float)
        a = np.full((om.size, 1, 1), 1000.0)
        b = np.full((om.size, 1, 1), -10.0 * om[:, None, None] * 1000.0 * 1e-3)
        return sections.dataset.radiation_dataset(om, a, b, np.zeros((om.size, 1)), rho=rho, g=g,
                                                  method="negative_test", dofs=("Heave",), section=section)

    register("negative_test")(negative_route)
    try:
        with pytest.raises(NegativeDampingError):
            sections.solve(Section.semicircle(1.0), [1.0], "negative_test")
        with pytest.raises(NegativeDampingError):
            sections.radiation(Section.semicircle(1.0), [1.0], "negative_test")
        ds = sections.radiation(Section.semicircle(1.0), [1.0], "negative_test", lenient=True)
        assert float(ds.radiation_damping.values.min()) == 0.0 and int(ds.flag.values[0]) == 1
    finally:
        ROUTES.pop("negative_test")


def test_memory_limit_settings():
    """The limit defaults to 2 GB, takes bytes or sizes with units, refuses nonsense on one line, and an
    environment value that is not a size warns and keeps the default (import must not fail)."""
    assert guards.DEFAULT_MEMORY_LIMIT == 2_000_000_000
    assert guards.parse_bytes("2GB") == 2 * 10**9 and guards.parse_bytes("512 MiB") == 512 * 2**20
    assert guards.parse_bytes(12345) == 12345
    for bad in ("lots", "-1GB", 0, -5, float("nan"), True, [1]):
        with pytest.raises(ValueError, match="memory limit"):
            guards.parse_bytes(bad)
    old = guards.set_memory_limit("1GB")
    try:
        assert guards.memory_limit() == 10**9
    finally:
        guards.set_memory_limit(old)
    code = "import sections.guards as g; print(g.memory_limit())"
    for env, expect in (("3GB", "3000000000"), ("nonsense", "2000000000")):
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             env={**__import__("os").environ, "SECTIONS_MEMORY_LIMIT": env}, timeout=120)
        assert out.returncode == 0 and out.stdout.strip() == expect
        assert ("SECTIONS_MEMORY_LIMIT" in out.stderr) == (env == "nonsense")


def test_frank_panel_count_beyond_the_limit_is_refused_at_once():
    """panels=20000 would need about 1.2 TB (450 bytes per panel pair): refused within a second, before any
    allocation, with the panel count, the estimate and the limit in one line; a lowered limit refuses a
    count that the default allows."""
    s = Section.semicircle(1.0)
    t0 = time.perf_counter()
    with pytest.raises(ResourceLimitError) as err:
        sections.solve(s, 1.0, "frank", panels=20000)
    assert time.perf_counter() - t0 < 1.0
    msg = str(err.value)
    assert "\n" not in msg and "20000 body panels" in msg and "GB" in msg and "memory limit of 2 GB" in msg
    assert isinstance(err.value, FrankInputError) and isinstance(err.value, ValueError)
    old = guards.set_memory_limit(10_000_000)
    try:
        with pytest.raises(ResourceLimitError, match="200 body panels"):
            sections.solve(s, 1.0, "frank", panels=200, dofs=("Heave",))
    finally:
        guards.set_memory_limit(old)


def test_frequency_grid_beyond_the_limit_is_refused_at_once():
    """Ten million frequencies on the multipole routes (2 kB each) or the Frank route exceed 2 GB: refused
    within a second with the number of frequencies."""
    om = np.linspace(0.1, 3.0, 10_000_000)
    for method in ("lewis", "frank"):
        t0 = time.perf_counter()
        with pytest.raises(ResourceLimitError, match="10000000 frequencies"):
            sections.solve(Section.semicircle(1.0), om, method, panels=16) if method == "frank" else \
                sections.solve(Section.semicircle(1.0), om, method)
        assert time.perf_counter() - t0 < 1.5


def test_frank_memory_estimate_bounds_the_measured_peak():
    """The estimate is an upper bound of the measured peak memory growth of a Frank solve (a child process,
    600 body panels without Richardson: growth of the peak resident set below the estimate; the peak of the
    warm-up compilation before it makes a lower bound meaningless)."""
    code = ("import resource, numpy as np, sections\n"
            "s = sections.Section.semicircle(1.0, n=65)\n"
            "sections.solve(s, [1.0], 'frank', panels=8, richardson=False, dofs=('Heave',))\n"
            "r0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss\n"
            "sections.solve(s, [1.0, 2.0], 'frank', panels=600, richardson=False, dofs=('Heave',),"
            " coefficients_only=True)\n"
            "print((resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - r0) * 1024)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    grown = float(out.stdout.strip())
    fine, coarse = guards.frank_panels_upper_bound(600, richardson=False)
    estimate = guards.frank_memory_estimate(fine, coarse, 2)
    assert grown < estimate


@pytest.mark.parametrize("method", ["lewis", "conformal", "frank", "auto"])
def test_a_frequency_grid_beyond_the_memory_limit_is_refused_on_every_route(method):
    """Source of truth: sections.guards (every route needs at least a multipole solve's 2 kB per
    frequency, so 10^7 frequencies, 20 GB, exceed the 2 GB default): refused before any copy of the
    grid is made, naming the count and the limit."""
    from sections.errors import ResourceLimitError
    omega = np.linspace(0.1, 3.0, 10**7)
    with pytest.raises(ResourceLimitError, match=r"omega of 10000000 frequencies needs about 20 GB, above the memory limit"):
        sections.solve(sections.Section.semicircle(1.0), omega, method)
