"""Sectional heave added mass and damping of every station: the one section-coefficient provider.

The engine needs :math:`m'(x)=a_{33}` and :math:`N'(x)=b_{33}` at each station
at the encounter frequencies :math:`|\\omega_e|` of a run (docs/theory.md §5.1). They
depend on :math:`|\\omega_e|` only, so they are computed **once per station**
before the speed/heading loop and reused (docs/design.md):

* ``frequencies="exact"``: at every distinct :math:`|\\omega_e|` of the run;
* ``frequencies="table"``: on a table geometric in :math:`\\omega`, then a
  cubic spline (default) or a monotone cubic (PCHIP, ``interpolation="pchip"``)
  in :math:`\\ln\\omega` (docs/theory.md §5.10). The
  interpolation error is **measured** at the midpoints of the table on three
  stations (quarter points and midship) and the table is refined until it is
  below ``table_tolerance`` (default 0.1 %) of each station's largest value;
* ``frequencies="auto"`` (default): exact when there are no more distinct
  frequencies than table points, else the table. A table that still misses
  ``table_tolerance`` after 8× refinement (high speed: the coefficients of
  :math:`|\\omega_e|` far beyond the frequencies of the waves, a Frank
  high-frequency rule or a station near an irregular frequency) falls back to
  exact evaluation at the needed frequencies, recorded in ``fallback`` and
  announced by a :class:`TableFallbackWarning`; with ``frequencies="table"``
  the same happens unless ``table_fallback=False``, which raises. In
  ``"auto"`` a table that would have to be refined to as many points as the
  run has distinct frequencies is given up for exact evaluation at once
  (cheaper and exact; recorded in ``fallback``, no warning).

Negative damping never passes silently: every station's solve goes through
the damping guard of :mod:`sections.guards` (with ``lenient=True`` a negative
diagonal damping is set to zero), and the stations where that happened are
listed in ``negative_damping`` (beyond round-off, ``flag`` bit 1) and
``roundoff_damping`` (within round-off, bit 8); the stations where the Frank
route's high-frequency rule gave coefficients (bit 16) in ``high_frequency``.
Interpolated values are held to :math:`b_{33}\\ge0` as well (a spline can
undershoot next to a zero).

Every station is one :func:`sections.solve` call (any route: ``"lewis"``,
``"conformal"``, ``"frank"``, ``"auto"``), heave alone, with ``lenient=True``
(a Lewis form outside the admissible range is clipped, a multipole series
that misses its tolerance gives its best result; both recorded per station)
and ``coefficients_only=True``. A callable may be given instead of a name:
``provider(section, omega) -> (a33, b33)`` (arrays over ``omega``), e.g. for a
user's own section code.

With ``keep_potentials=True`` (method ``"frank"`` only) the heave radiation
potentials of the panellings of every station's solve are kept
(:class:`sections.frank.ContourPotentials`, attribute ``potentials``): the STF
excitation (:func:`stripcore.strip.excitation.stf_excitation`) integrates
exactly the potentials the coefficients were solved with.
"""
from __future__ import annotations

import time
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline, PchipInterpolator

import sections
from sections.dataset import DOFS  # noqa: F401  (importable from here before the package layout)
from sections.errors import ConvergenceError, LewisRangeError  # noqa: F401  (likewise)

#: Default relative interpolation tolerance of the frequency table.
TABLE_TOLERANCE = 1e-3
#: Default number of table points.
TABLE_POINTS = 12
#: Smallest frequency passed to a section solver [rad/s] (|omega_e| = 0 is clamped here and flagged).
OMEGA_FLOOR = 1e-3
#: ``flag`` bits of a section solution (sections.guards): negative damping beyond / within round-off set to
#: zero, and the Frank high-frequency rule.
_FLAG_NEGATIVE, _FLAG_ROUNDOFF, _FLAG_HIGH_FREQUENCY = 1, 8, 16


class TableFallbackWarning(UserWarning):
    """The frequency table missed its tolerance; the coefficients were evaluated exactly instead."""


@dataclass
class SectionCoefficients:
    """Result of :func:`section_coefficients`.

    Attributes
    ----------
    omega : ndarray, shape (n_omega,)
        The frequencies asked for [rad/s].
    added_mass, damping : ndarray, shape (n_stations, n_omega)
        :math:`a_{33}` [kg/m] and :math:`b_{33}` [kg/(m s)]; zero at zero-area stations.
    method : str
        Section method.
    frequencies : str
        ``"exact"`` or ``"table"``.
    table_error : float
        Measured relative interpolation error (0 for exact).
    n_solved : int
        Number of frequencies solved per station.
    clipped : list of int
        Stations where the Lewis sigma was clipped into range.
    unconverged : list of int
        Stations where the multipole series missed its tolerance and the
        best (``strict=False``) result was used (e.g. Lewis forms clipped to a cusp).
    seconds : float
        Wall time spent in the section solver.
    grid : ndarray
        The frequencies actually solved: the distinct ones (exact) or the table.
    fallback : str
        Empty, or why the table was given up for exact evaluation (its
        measured error and size); ``frequencies`` is then ``"exact"``.
    negative_damping, roundoff_damping, high_frequency : list of int
        Stations whose solve set a negative damping beyond / within round-off
        to zero, and stations where the Frank high-frequency rule gave the
        coefficients (see the module docstring).
    potentials : list or None
        With ``keep_potentials=True``: per station ``None`` (zero-area end) or
        the tuple ``(coarse, fine)`` of :class:`sections.frank.ContourPotentials`
        (heave potentials per unit velocity of the :math:`N` and :math:`2N`
        panellings whose Richardson combination gave ``added_mass`` and
        ``damping``), at the frequencies that station was solved at, in
        ascending order (their ``omega``): ``grid``, and on the stations that
        measured the table error (and the stations of the same shape) also
        the table midpoints :math:`\\sqrt{\\omega_j\\omega_{j+1}}`. None
        otherwise.
    """

    omega: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    method: str
    frequencies: str
    table_error: float = 0.0
    n_solved: int = 0
    clipped: list = field(default_factory=list)
    seconds: float = 0.0
    unconverged: list = field(default_factory=list)
    grid: np.ndarray = None
    potentials: list = None
    fallback: str = ""
    negative_damping: list = field(default_factory=list)
    roundoff_damping: list = field(default_factory=list)
    high_frequency: list = field(default_factory=list)


def _solve_station(section, omega, method, rho, g, options, keep_potentials=False):
    """``(a33, b33, potentials, clipped, unconverged)`` of one station over ``omega``.

    One :func:`sections.solve` call, heave alone, ``lenient`` (a Lewis form out of range is clipped, a
    multipole series that misses its tolerance gives its best result: both recorded, so one station does
    not stop the hull) and ``coefficients_only``; ``potentials`` None unless kept.
    """
    if callable(method):
        a, b = _provided(method, section, omega)
        return a, b, None, False, False, 0
    # strip theory of vertical motions needs heave only; the route options may override these
    opts = {"dofs": ("Heave",), "lenient": True, "coefficients_only": True, **options}
    if keep_potentials:
        opts["potentials"] = True
    sol = sections.solve(section, omega, method, rho=rho, g=g, **opts)
    a, b = sol.coefficient("Heave")
    flag = sol.diagnostics.get("flag")
    bits = int(np.bitwise_or.reduce(np.asarray(flag[1], dtype=np.int64))) if flag is not None else 0
    return (np.asarray(a, float), np.asarray(b, float), sol.potentials,
            bool(sol.attrs.get("lewis_clipped", 0)), not sol.attrs.get("converged", 1), bits)


def _provided(provider, section, omega):
    """``(a33, b33)`` of a provider callable, checked: arrays over ``omega``, finite, damping >= 0 beyond round-off.

    A user's section code is held to the rules of the routes: a wrong shape or a NaN is a
    ValueError naming the section and the frequency; a negative damping beyond the round-off
    bound of :mod:`sections.guards` (1e-6 of :math:`\\max(\\omega|a|, \\rho A\\omega)`) too, one
    within it is set to zero.
    """
    name = getattr(provider, "__name__", "provider")
    a, b = provider(section, omega)
    try:
        a = np.broadcast_to(np.asarray(a, float), omega.shape).copy()
        b = np.broadcast_to(np.asarray(b, float), omega.shape).copy()
    except (TypeError, ValueError):
        raise ValueError(f"section_coefficients: {name}({section!r}, omega) must return two arrays of "
                         f"{omega.size} numbers (a33, b33)") from None
    bad = ~(np.isfinite(a) & np.isfinite(b))
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"section_coefficients: {name} returned a33 = {a[i]!r}, b33 = {b[i]!r} at omega = "
                         f"{omega[i]:.6g} rad/s for {section!r} [rule: not-finite]")
    scale = np.maximum(omega * np.abs(a), 1025.0 * section.area * omega)
    beyond = b < -1e-6 * scale
    if beyond.any():
        i = int(np.argmax(beyond))
        raise ValueError(f"section_coefficients: {name} returned negative damping b33 = {b[i]:.4g} at omega = "
                         f"{omega[i]:.6g} rad/s for {section!r} [rule: damping >= 0]")
    return a, np.maximum(b, 0.0)


def _shape_key(section):
    """Identity of a station shape (equal offsets give equal coefficients)."""
    return section.y.tobytes(), section.z.tobytes()


def _memoised_solver(hull_sections, method, rho, g, options, clipped, unconverged, keep_potentials=False,
                     flags=None):
    """Station solver that solves each distinct (section shape, frequencies) pair once.

    Parallel-middle-body hulls and boxes repeat the same section at many
    stations; their coefficients are identical, so they are solved once and
    shared (the clipped/unconverged records, and the ``flag`` bits OR-ed into ``flags[i]``, are kept
    per station). ``solve(i, freqs)``
    returns ``(a33, b33, potentials)`` (potentials None unless ``keep_potentials``;
    shared, like the coefficients, by the stations of one shape).
    """
    memo = {}

    def solve(i, freqs):
        sec = hull_sections[i]
        key = _shape_key(sec) + (np.asarray(freqs, float).tobytes(),)
        if key not in memo:
            memo[key] = _solve_station(sec, freqs, method, rho, g, options, keep_potentials)
        a, b, pots, was_clipped, was_unconverged, bits = memo[key]
        if flags is not None:
            flags[i] = flags.get(i, 0) | bits
        if was_clipped:
            clipped.append(i)
        if was_unconverged:
            unconverged.append(i)
        return a, b, pots

    return solve


def section_coefficients(hull_sections, omega, method="lewis", *, rho=1025.0, g=9.81, frequencies="auto",
                         table_points=TABLE_POINTS, table_tolerance=TABLE_TOLERANCE, interpolation="spline",
                         progress=None, keep_potentials=False, table_fallback=True,
                         **options) -> SectionCoefficients:
    """Heave :math:`a_{33}, b_{33}` of every station at the frequencies ``omega``.

    Parameters
    ----------
    hull_sections : sequence of sections.Section or None
        Station sections; None (zero-area end) gives zero coefficients.
    omega : array_like
        Frequencies :math:`|\\omega_e|` [rad/s], >= 0 (values below
        :data:`OMEGA_FLOOR` are evaluated at the floor; the caller flags them).
    method : str or callable
        Section route of :func:`sections.solve`, or
        ``provider(section, omega) -> (a33, b33)``.
    rho, g : float
        Density [kg/m³], gravity [m/s²].
    frequencies : {"auto", "exact", "table"}
        See the module docstring.
    table_points : int
        Initial table size.
    table_tolerance : float
        Largest accepted measured relative interpolation error.
    interpolation : {"spline", "pchip"}
        Interpolant of the table in :math:`\\ln\\omega`.
    progress : callable, optional
        ``progress(done, total)`` after each station.
    keep_potentials : bool, default False
        Method ``"frank"`` only: keep the heave radiation potentials of every
        station's panellings (attribute ``potentials``; for
        :func:`stripcore.strip.excitation.stf_excitation`). The coefficients
        are the same either way.
    table_fallback : bool, default True
        A table that misses ``table_tolerance`` after 8× refinement falls
        back to exact evaluation (``fallback``, a :class:`TableFallbackWarning`);
        False raises a ``RuntimeError`` instead (``frequencies="table"`` only:
        ``"auto"`` always falls back).
    **options
        Route options passed to :func:`sections.solve` (they may override its
        ``dofs``, ``lenient`` and ``coefficients_only``).

    Returns
    -------
    SectionCoefficients
    """
    t0 = time.perf_counter()
    om = np.maximum(np.abs(np.asarray(omega, float)).ravel(), OMEGA_FLOOR)
    uniq = np.unique(om)
    _check_arguments(method, frequencies, interpolation, keep_potentials, options)
    interp = CubicSpline if interpolation == "spline" else PchipInterpolator
    present = [i for i, s in enumerate(hull_sections) if s is not None]
    if not isinstance(table_fallback, bool):
        raise ValueError(f"section_coefficients: table_fallback must be True or False, got {table_fallback!r}")
    clipped, unconverged, flags = [], [], {}
    solve = _memoised_solver(hull_sections, method, rho, g, options, clipped, unconverged, bool(keep_potentials),
                             flags)
    fallback = ""
    if frequencies == "table" or (frequencies == "auto" and uniq.size > table_points):
        # frequencies="auto": a table that would need as many points as the run has frequencies is given up
        grid, err, probed = _measured_table(hull_sections, present, uniq, solve, interp, int(table_points),
                                            table_tolerance, uniq.size if frequencies == "auto" else 0)
        kind = "table"
        if err > table_tolerance:
            fallback = (f"frequency-table interpolation error {err:.2e} exceeds {table_tolerance:.1e} with "
                        f"{grid.size} points; evaluated exactly at the {uniq.size} frequencies needed")
            if frequencies == "table" and not table_fallback:
                raise RuntimeError(f"section_coefficients: {fallback.split(';')[0]}; use frequencies='exact'")
            if grid.size >= 8 * int(table_points):
                # the table missed its tolerance at its largest size: worth a warning
                warnings.warn(f"section_coefficients: {fallback}", TableFallbackWarning, stacklevel=2)
            else:
                # frequencies="auto": the next table would have had as many points as the run needs
                fallback += " (fewer than a refined table)"
            grid, err, probed, kind = uniq, 0.0, {}, "exact"
    else:
        grid, err, probed, kind = uniq, 0.0, {}, "exact"
    a, b, pots = _station_coefficients(hull_sections, present, om, grid, kind, solve, interp, probed, progress,
                                       bool(keep_potentials))
    name = method if isinstance(method, str) else getattr(method, "__name__", "callable")

    def stations(bit):
        return sorted(i for i, bits in flags.items() if bits & bit)

    return SectionCoefficients(om, a, b, name, kind, float(err), grid.size, sorted(set(clipped)),
                               time.perf_counter() - t0, sorted(set(unconverged)), grid, pots, fallback,
                               stations(_FLAG_NEGATIVE), stations(_FLAG_ROUNDOFF), stations(_FLAG_HIGH_FREQUENCY))


def midship_probe(present):
    """The probe station at midship: the middle one of the immersed stations ``present``."""
    return present[len(present) // 2]


def probe_stations(present):
    """The stations whose table interpolation error is measured: quarter points and midship."""
    return sorted({present[len(present) // 4], midship_probe(present), present[(3 * len(present)) // 4]})


def table_midpoints(grid):
    """The geometric midpoints of the frequency table, where its interpolation error is measured."""
    return np.sqrt(grid[:-1] * grid[1:])


def _check_arguments(method, frequencies, interpolation, keep_potentials, options):
    """ValueError naming the bad argument of :func:`section_coefficients`."""
    if frequencies not in ("auto", "exact", "table"):
        raise ValueError(f"section_coefficients: frequencies must be 'auto', 'exact' or 'table', got {frequencies!r}")
    if interpolation not in ("spline", "pchip"):
        raise ValueError(f"section_coefficients: interpolation must be 'spline' or 'pchip', got {interpolation!r}")
    if keep_potentials and method != "frank":
        raise ValueError(f"section_coefficients: keep_potentials needs method='frank' (the contour potentials "
                         f"of the Frank panels), got {method!r}")
    if "potentials" in options:
        raise ValueError("section_coefficients: 'potentials' is not a route option here; keep_potentials=True "
                         "keeps the potentials of the coefficient run")
    dofs = options.get("dofs")
    if dofs is not None and "Heave" not in (dofs if not isinstance(dofs, str) else (dofs,)):
        raise ValueError(f"section_coefficients: dofs={dofs!r} leaves out 'Heave', which strip theory needs")


def _measured_table(hull_sections, present, uniq, solve, interp, table_points, table_tolerance, give_up_at=0):
    """The frequency table and its measured interpolation error (docs/theory.md §5.11).

    A table geometric in :math:`\\omega` over the run's :math:`|\\omega_e|`, refined
    (:math:`n\\to2n-1`) until the interpolant in :math:`\\ln\\omega` of the probe stations (quarter points
    and midship) is within ``table_tolerance`` of their largest value at the table midpoints. Returns
    ``(grid, error, probed)`` (the error may exceed the tolerance after 8× refinement, or when the next
    table would have ``give_up_at`` points or more, where exact evaluation is cheaper: the caller decides);
    ``probed`` maps each probe's shape to its ``(a, b, potentials)`` on the final
    table (potentials over the sorted table and midpoints: the STF excitation measures its own
    interpolation error there).
    """
    lo, hi = uniq[0], uniq[-1]
    if hi <= lo * (1 + 1e-12):
        hi = lo * 1.01
    n = table_points
    probe = probe_stations(present)
    while True:
        grid = np.geomspace(lo, hi, n)
        mid = table_midpoints(grid)
        err = 0.0
        probed = {}
        for i in probe:
            # one solve over the table and its midpoints: the section route's per-call work
            # (panel-count choice, panellings, fits) is done once for both
            both = np.concatenate([grid, mid])
            order = np.argsort(both)
            a_both, b_both = np.empty_like(both), np.empty_like(both)
            a_both[order], b_both[order], p_both = solve(i, both[order])
            ag, bg, am, bm = a_both[:n], b_both[:n], a_both[n:], b_both[n:]
            probed[_shape_key(hull_sections[i])] = (ag, bg, p_both)
            lg, lm = np.log(grid), np.log(mid)
            ea = np.abs(interp(lg, ag)(lm) - am).max() / np.abs(ag).max()
            eb = np.abs(interp(lg, bg)(lm) - bm).max() / max(np.abs(bg).max(), 1e-300)
            err = max(err, ea, eb)
        if err <= table_tolerance or n >= 8 * table_points or (give_up_at and 2 * n - 1 >= give_up_at):
            break
        n = 2 * n - 1
    # past the last refinement the caller falls back to exact evaluation (or raises, on request)
    return grid, err, probed


def _station_coefficients(hull_sections, present, om, grid, kind, solve, interp, probed, progress,
                          keep_potentials):
    """``(a, b, potentials)`` of every station at ``om``: solved on ``grid`` and picked (exact) or
    interpolated in :math:`\\ln\\omega` (table); zero at the ends."""
    n_st = len(hull_sections)
    a = np.zeros((n_st, om.size))
    b = np.zeros((n_st, om.size))
    pots = [None] * n_st if keep_potentials else None
    pos = np.searchsorted(grid, om) if kind == "exact" else None
    lg, lo_ = np.log(grid), np.log(om)
    for done, i in enumerate(present):
        key = _shape_key(hull_sections[i])
        if key in probed:         # this shape was solved on the final table while measuring the error
            ag, bg, pi = probed[key]
        else:
            ag, bg, pi = solve(i, grid)
        if kind == "exact":
            a[i], b[i] = ag[pos], bg[pos]
        else:
            a[i] = interp(lg, ag)(lo_)
            # damping is >= 0 (the solves are guarded); a spline next to a zero can undershoot it
            b[i] = np.maximum(interp(lg, bg)(lo_), 0.0)
        if keep_potentials:
            pots[i] = pi
        if progress:
            progress(done + 1, len(present))
    return a, b, pots


__all__ = ["SectionCoefficients", "TableFallbackWarning", "section_coefficients", "probe_stations", "midship_probe", "table_midpoints", "TABLE_TOLERANCE", "TABLE_POINTS", "OMEGA_FLOOR"]
