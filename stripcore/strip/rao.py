"""Orchestration: speeds × headings × frequencies -> the RAO Dataset (docs/conventions.md "Dataset schema", docs/theory.md App. A.3).

:func:`rao` runs these steps, one private function each:

1. :func:`_checked_arguments` — the arguments as arrays, or :class:`~stripcore.errors.RaoInputError`;
2. :func:`_frequency_grid` — :math:`k=\\omega^2/g`, :math:`\\omega_e=\\omega-kU\\cos\\mu` for the whole grid;
3. :func:`_section_coefficients` — :math:`a_{33}, b_{33}` of every station at the needed
   :math:`|\\omega_e|`, computed **once** before any speed/heading loop
   (:func:`stripcore.strip.coefficients.section_coefficients`);
4. :func:`_wave_loads` — the STF sectional wave forces (:mod:`stripcore.strip.excitation`), or none
   for the relative-motion excitation;
5. :func:`stripcore.strip.fukuda.run` — all cases at once: the 2×2 heave–pitch system, shear force and
   bending moment at the output positions, and the closure diagnostic; :func:`_responses` — the
   motions at the output positions;
6. :func:`_rao_dataset` — the Dataset with its coordinates and attributes.
"""
from __future__ import annotations

import difflib
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from sections.guards import check_memory
from sections.radiation import ROUTES, SOLVERS

from .._version import __version__
from .coefficients import OMEGA_FLOOR, section_coefficients
from ..errors import CaseError, RaoInputError  # noqa: F401  (CaseError: importable from here before)
from .excitation import EXCITATIONS, stf_excitation
from .fukuda import THEORIES, StripModel, run
from .waves import froude_number as _froude, omega_from_wavelength, speed_from_froude
from ..options import FREQUENCY_MODES  # noqa: F401  (stripcore.strip.rao.FREQUENCY_MODES)

if TYPE_CHECKING:                   # the annotations only
    import xarray as xr

CONVENTIONS = (
    "SI units. Body axes: origin at midship (half LBP), in the still waterline, on the centreline; "
    "x forward, y to port, z up. Complex amplitudes per unit incident wave amplitude, "
    "x(t) = Re(X exp(+i omega_e t)) with the signed encounter frequency omega_e = omega - k U cos(mu); "
    "phases relative to the incident wave elevation at midship. Heave of G positive up; pitch positive "
    "bow down (right-handed about +y); vertical displacement at x = heave - (x - x_G) pitch. "
    "wave_direction mu = direction of propagation relative to +x: pi head seas, 0 following, "
    "pi/2 beam seas from starboard. Vertical bending moment positive hogging, about an axis in the still "
    "waterline; vertical shear force = d(moment)/dx (docs/theory.md §5.7: minus Q integrated from the stern). "
    "relative_motion = vertical displacement minus the undisturbed wave elevation on the centreline. "
    "Capytaine's exp(-i omega t) convention: stripcore.io.to_capytaine (complex conjugate)."
)

#: Encounter frequencies below this non-dimensional value omega_e sqrt(L/g) are flagged.
LOW_ENCOUNTER_THRESHOLD = 0.5

#: Shortest wave accepted, as a fraction of the hull length: shorter waves are far below any station
#: spacing and section resolution, and their frequencies overflow the hydrodynamics (omega^2 ~ 1/lambda).
MIN_WAVELENGTH_OVER_LENGTH = 1e-3

#: Highest Froude number accepted: beyond, a speed is a slip (knots, mm/s) rather than a ship.
MAX_FROUDE_NUMBER = 10.0




def _as_1d(name, v, *, positive=False, nonneg=False):
    try:
        raw = np.asarray(v) if not isinstance(v, (str, bytes, dict, set)) else None
    except (TypeError, ValueError):             # ragged nested lists
        raw = None
    if raw is None or raw.dtype.kind not in "iuf":
        what = type(v).__name__ if raw is None or raw.dtype.kind != "b" else "booleans"
        raise RaoInputError(f"{name} must be a number or a 1-D array of numbers, got {what} {v!r}"[:200],
                            "not-a-number")
    arr = np.atleast_1d(raw.astype(float, copy=False))
    if arr.ndim != 1 or arr.size == 0:
        raise RaoInputError(f"{name} must be a scalar or a non-empty 1-D array", "shape")
    bad = ~np.isfinite(arr)
    if bad.any():
        raise RaoInputError(f"{name}[{int(np.argmax(bad))}] is not finite", "not-finite")
    if positive and np.any(arr <= 0):
        i = int(np.argmax(arr <= 0))
        raise RaoInputError(f"{name}[{i}] = {arr[i]!r} must be > 0", "not-positive")
    if nonneg and np.any(arr < 0):
        i = int(np.argmax(arr < 0))
        raise RaoInputError(f"{name}[{i}] = {arr[i]!r} must be >= 0 (the ship moves along +x; use the heading "
                        "for following seas)", "negative-speed")
    return arr


def rao(hull, omega=None, wave_direction=np.pi, forward_speed=0.0, *, wavelength_over_length=None,
        froude_number=None, x=None, section_method="auto", theory="ordinary", end_terms=True,
        frequencies="auto", section_options=None, progress=None, excitation="relative_motion") -> xr.Dataset:
    """Heave, pitch, motions and vertical loads of ``hull`` in regular waves (strip theory, docs/theory.md §5).

    Parameters
    ----------
    hull : Hull
    omega : array_like, optional
        Wave frequencies [rad/s], > 0. Alternatively ``wavelength_over_length``.
    wave_direction : float or array_like, default pi (head seas)
        Direction of propagation :math:`\\mu` [rad] in :math:`[0, 2\\pi]`.
    forward_speed : float or array_like, default 0
        Ship speed U [m/s], >= 0. Alternatively ``froude_number``.
    wavelength_over_length : array_like, optional
        :math:`\\lambda/L` (deep water), converted to :math:`\\omega`.
    froude_number : array_like, optional
        :math:`F_n=U/\\sqrt{gL}`, converted to U.
    x : array_like, optional
        Output positions [m], midship axes, for motions and loads; default
        the stations. Loads are zero outside the hull; positions more than
        :data:`X_OUTSIDE_LIMIT` L beyond the end stations are refused (a slip).
    section_method : str or callable, default "auto"
        Section route of :func:`sections.radiation` (``"lewis"``,
        ``"conformal"``, ``"frank"``, ``"auto"``) or a provider callable.
        ``"auto"``: the close-fit conformal map with multipoles where a fit
        is accepted, the Frank panel method elsewhere (each station's choice
        in the route's ``auto_choice``); within 0.1 % of Frank's peak loads on
        the Series 60 where Lewis forms are 8 % off.
    theory : {"ordinary", "modified"}
        Ordinary (Korvin-Kroukovsky/Fukuda/Watanabe, Gerritsma–Beukelman) or
        modified (Tasai/Söding) strip theory (docs/theory.md §5.3, §5.8).
    end_terms : bool, default True
        Keep the transom end terms (STF) or drop them (KKJ) (docs/theory.md §5.8).
        ``True`` or ``False`` only (strings such as ``"no"`` are refused).
    frequencies : {"auto", "exact", "table"}
        How the section coefficients are evaluated over :math:`|\\omega_e|`
        (:mod:`stripcore.strip.coefficients`): ``"exact"`` at every distinct
        :math:`|\\omega_e|`, ``"table"`` on a table with a measured interpolation
        error, ``"auto"`` exact when there are no more distinct frequencies than
        table points; the Dataset attribute ``section_frequencies`` reports the choice.
    section_options : dict, optional
        Passed to :func:`sections.solve` (route options).
    progress : callable, optional
        ``progress(done, total)`` during the section solves.
    excitation : {"relative_motion", "stf"}
        ``"relative_motion"`` (default): the wave force of the relative-motion
        hypothesis with the Smith factor and the breadth factor :math:`C_e`
        (docs/theory.md §5.2, §5.5). ``"stf"``: Salvesen–Tuck–Faltinsen's sectional
        Froude–Krylov and diffraction forces integrated over each station's
        contour with the Frank heave potentials (docs/theory.md §5.8,
        :mod:`stripcore.strip.excitation`); needs ``section_method="frank"`` and
        ``theory="modified"`` (STF's coefficients: the ordinary form's speed
        terms do not match STF's speed term of the diffraction force). It
        integrates the heave potentials of the section-coefficient solves
        themselves (the same panellings and frequencies; nothing is solved
        again).

    Returns
    -------
    xarray.Dataset
        Dims ``(forward_speed, wave_direction, omega[, x])``; complex variables
        ``heave`` [m/m], ``pitch`` [rad/m], ``vertical_displacement`` [m/m],
        ``vertical_velocity`` [m/s/m], ``vertical_acceleration`` [m/s²/m],
        ``relative_motion`` [m/m], ``vertical_shear_force`` [N/m],
        ``vertical_bending_moment`` [N m/m]; diagnostics ``load_closure`` and
        ``low_encounter_frequency``; coords ``encounter_omega``,
        ``wavenumber``, ``wavelength``, ``period``, ``froude_number``;
        attributes with the conventions, hull particulars, method and version.

    Raises
    ------
    RaoInputError
        A :class:`~stripcore.errors.CaseError`: bad frequencies, headings (outside :math:`[0,2\\pi]`,
        e.g. degrees), negative speeds, both or neither of a pair of alternatives, bad options: an
        enumeration outside its values (named in the message), a boolean that is not ``True``/``False``,
        a number that is not a number, a hull that is not a :class:`~stripcore.Hull`, positions far
        outside the hull, a hull with GM_L <= 0.
    sections.errors.ResourceLimitError
        A grid whose memory estimate (:func:`grid_memory_estimate`) exceeds the limit of
        :mod:`sections.guards` (2 GB by default, ``SECTIONS_MEMORY_LIMIT``), before anything is allocated.
    """
    t_start = time.perf_counter()
    args = _checked_arguments(hull, omega, wave_direction, forward_speed, wavelength_over_length, froude_number, x,
                              section_method, theory, excitation, section_options, end_terms=end_terms,
                              frequencies=frequencies, progress=progress)
    grid = _frequency_grid(args.speeds, args.headings, args.omega, hull.g)
    coef = _section_coefficients(hull, grid, section_method, excitation, frequencies, progress, section_options)
    model = StripModel.from_hull(hull)
    wave_loads, excitation_attrs = _wave_loads(hull, model, grid, coef, excitation)
    t_strip = time.perf_counter()
    res = run(model, coef.added_mass.T, coef.damping.T, grid.WW.ravel(), grid.KK.ravel(), grid.we_eval,
              grid.MM.ravel(), grid.UU.ravel(), args.x, theory=theory, end_terms=end_terms, wave_loads=wave_loads)
    responses = _responses(res, model, grid, args.x)
    t_strip = time.perf_counter() - t_strip
    attrs = dict(theory=theory, end_terms=int(bool(end_terms)), **excitation_attrs)
    return _rao_dataset(hull, grid, args.x, responses, coef, attrs, strip_seconds=t_strip, t_start=t_start)


@dataclass(frozen=True)
class _Arguments:
    """The checked arguments of :func:`rao`: 1-D float arrays, SI."""

    omega: np.ndarray       # wave frequencies [rad/s]
    headings: np.ndarray    # wave directions mu [rad]
    speeds: np.ndarray      # forward speeds U [m/s]
    x: np.ndarray           # output positions [m], midship axes


def _choice(name, value, allowed):
    """``value`` if it is one of the strings ``allowed``, else :class:`RaoInputError` naming them (and the nearest)."""
    if isinstance(value, str) and value in allowed:
        return value
    near = difflib.get_close_matches(value, list(allowed), n=1) if isinstance(value, str) else []
    hint = f" (did you mean {near[0]!r}?)" if near else ""
    raise RaoInputError(f"{name} must be one of {', '.join(repr(a) for a in allowed)}, got {value!r}{hint}", name)


def _check_options(hull, section_method, theory, excitation, section_options, end_terms, frequencies, progress):
    """The options of :func:`rao` (hull, enumerations, booleans, callables), or :class:`RaoInputError`."""
    if not all(hasattr(hull, a) for a in ("x", "sections", "length", "rho", "g", "mass", "draft", "hydrostatics")):
        raise RaoInputError(f"hull must be a stripcore.Hull (stripcore.Hull.from_offsets, stripcore.hulls...), got "
                            f"{type(hull).__name__}", "hull")
    gm_l = hull.hydrostatics().gm_l
    if not gm_l > 0:
        # C33 C55 - C35^2 = (rho g)^2 Awp V GM_L: without it the heave-pitch restoring is not positive
        raise RaoInputError(f"the hull's GM_L = {gm_l:.4g} m is not positive (KG = {hull.mass.kg:.6g} m): no "
                            "heave-pitch restoring", "gm-l-not-positive")
    if not isinstance(end_terms, (bool, np.bool_)):
        raise RaoInputError(f"end_terms must be True or False, got {type(end_terms).__name__} {end_terms!r} "
                            "(a string such as 'false' or 'no' is not read as a boolean)", "not-a-boolean")
    _choice("theory", theory, THEORIES)
    _choice("excitation", excitation, EXCITATIONS)
    _choice("frequencies", frequencies, FREQUENCY_MODES)
    if not callable(section_method):
        _choice("section_method", section_method, tuple(sorted(set(SOLVERS) | set(ROUTES))))
    if progress is not None and not callable(progress):
        raise RaoInputError(f"progress must be a callable progress(done, total) or None, got "
                            f"{type(progress).__name__}", "progress")
    if section_options is not None and not isinstance(section_options, dict):
        raise RaoInputError(f"section_options must be a dict of section-route options (sections.solve), got "
                            f"{type(section_options).__name__}", "section-options")


def _checked_arguments(hull, omega, wave_direction, forward_speed, wavelength_over_length, froude_number, x,
                       section_method, theory, excitation, section_options=None, *, end_terms=True,
                       frequencies="auto", progress=None) -> _Arguments:
    """The arguments of :func:`rao` as arrays, or :class:`~stripcore.errors.RaoInputError` naming the bad one.

    Enumerations must be one of their strings (the message names the allowed ones), booleans must be
    ``True``/``False`` (``"false"`` and ``"no"`` are refused, not read as true), numbers must be numbers.
    """
    _check_options(hull, section_method, theory, excitation, section_options, end_terms, frequencies, progress)
    g, L = hull.g, hull.length
    if (omega is None) == (wavelength_over_length is None):
        raise RaoInputError("give exactly one of omega and wavelength_over_length", "frequencies")
    if omega is None:
        lam = _as_1d("wavelength_over_length", wavelength_over_length, positive=True)
        omega = omega_from_wavelength(lam * L, g)
    omega = _as_1d("omega", omega, positive=True)
    _check_wavelengths(omega, g, L, "wavelength_over_length" if wavelength_over_length is not None else "omega")
    mu = _as_1d("wave_direction", wave_direction)
    if np.any((mu < 0) | (mu > 2 * np.pi + 1e-12)):
        i = int(np.argmax((mu < 0) | (mu > 2 * np.pi + 1e-12)))
        hint = " (it looks like degrees: convert with numpy.radians)" if mu.max() > 2 * np.pi else ""
        raise RaoInputError(f"wave_direction[{i}] = {mu[i]!r} rad is outside [0, 2 pi]{hint}", "heading-range")
    if froude_number is not None:
        if not np.all(np.asarray(forward_speed) == 0.0):
            raise RaoInputError("give forward_speed or froude_number, not both", "speeds")
        U = speed_from_froude(_as_1d("froude_number", froude_number, nonneg=True), L, g)
    else:
        U = _as_1d("forward_speed", forward_speed, nonneg=True)
    fn = _froude(U, L, g)
    if np.any(fn > MAX_FROUDE_NUMBER):
        i = int(np.argmax(fn > MAX_FROUDE_NUMBER))
        raise RaoInputError(f"{'froude_number' if froude_number is not None else 'forward_speed'}[{i}]: Fn = "
                            f"{fn[i]:.4g} (U = {U[i]:.4g} m/s) is above {MAX_FROUDE_NUMBER:g}, far beyond any "
                            "displacement ship (strip theory is a slender-body theory for Fn up to about 0.4); "
                            "a speed in knots or mm/s?", "speed-range")
    if excitation == "stf" and section_method != "frank":
        raise RaoInputError(f"excitation='stf' integrates the Frank heave potentials over the contours: it needs "
                            f"section_method='frank' (got {section_method!r})", "excitation")
    if excitation == "stf" and theory != "modified":
        # STF's speed term of the diffraction force, -(U/i omega_e) dF_D/dx, carries the damping part that the
        # ordinary form leaves out of its radiation terms: mixed, the long-wave limit is lost (pitch/(k zeta)
        # 0.8 instead of 0 in beam seas at Fn 0.2)
        raise RaoInputError("excitation='stf' is Salvesen–Tuck–Faltinsen's and pairs with their coefficients, "
                            "theory='modified' (docs/theory.md §5.8)", "excitation")
    xo = np.asarray(hull.x, float) if x is None else _as_1d("x", x)
    _check_positions(xo, hull)
    n_cases = U.size * mu.size * omega.size
    check_memory(grid_memory_estimate(n_cases, len(hull.sections), xo.size),
                 f"the grid of {U.size} speeds x {mu.size} headings x {omega.size} frequencies (omega) = "
                 f"{n_cases} cases at {xo.size} positions ({len(hull.sections)} stations)", "rao")
    return _Arguments(omega, mu, U, xo)


def _check_wavelengths(omega, g, L, name):
    """:class:`RaoInputError` if a wave is shorter than :data:`MIN_WAVELENGTH_OVER_LENGTH` of the hull length."""
    lam_over_L = 2 * np.pi * g / (omega * omega) / L
    bad = ~(lam_over_L >= MIN_WAVELENGTH_OVER_LENGTH)
    if bad.any():
        i = int(np.argmax(bad))
        raise RaoInputError(f"{name}[{i}]: a wave of lambda/L = {lam_over_L[i]:.3g} (omega = {omega[i]:.4g} rad/s) is "
                            f"shorter than {MIN_WAVELENGTH_OVER_LENGTH:g} L: far below any station spacing and "
                            "section resolution (strip theory is used for lambda/L from about 0.1)", "wavelength-range")


def grid_memory_estimate(n_cases, n_stations, n_x) -> float:
    """Upper bound [bytes] of the peak memory of :func:`rao` for ``n_cases`` (speed, heading, frequency) cases.

    Per case: the section coefficients of every station and the strip-theory arrays (about 400 bytes per
    station), the complex responses at the output positions (about 200 bytes per position) and the grid
    (2000 bytes). Measured peaks (tracemalloc, 21 stations): 7.7 kB per case at 1 position, 8.4 kB at 21,
    17.9 kB at 101; the bound gives 10.6, 14.6 and 30.6 kB.
    """
    return float(n_cases) * (400.0 * n_stations + 200.0 * n_x + 2000.0)


#: Output positions may lie this far (a fraction of L) beyond the end stations (motions of a point
#: off the hull); farther is a slip (mm, x from the AP, x/L given as metres).
X_OUTSIDE_LIMIT = 0.5


def _check_positions(xo, hull):
    """Output positions within :data:`X_OUTSIDE_LIMIT` L of the end stations, or :class:`RaoInputError`."""
    L, xa, xf = float(hull.length), float(hull.x[0]), float(hull.x[-1])
    lo, hi = xa - X_OUTSIDE_LIMIT * L, xf + X_OUTSIDE_LIMIT * L
    bad = (xo < lo) | (xo > hi)
    if bad.any():
        i = int(np.argmax(bad))
        raise RaoInputError(f"x[{i}] = {xo[i]:.6g} m lies {abs(xo[i]) / L:.3g} L from midship, beyond the hull "
                            f"(stations {xa:.6g} ... {xf:.6g} m, midship axes; positions may reach "
                            f"{X_OUTSIDE_LIMIT:g} L beyond the ends): typed in mm, measured from the AP, or x/L "
                            "given as metres?", "x-outside-hull")


@dataclass(frozen=True)
class _Grid:
    """Every (speed, heading, frequency) case: arrays of shape ``(n_speed, n_heading, n_omega)``."""

    speeds: np.ndarray      # (n_speed,) forward speeds U [m/s]
    headings: np.ndarray    # (n_heading,) wave directions mu [rad]
    omega: np.ndarray       # (n_omega,) wave frequencies [rad/s]
    k: np.ndarray           # (n_omega,) deep-water wavenumbers [rad/m]
    UU: np.ndarray          # speed U [m/s]
    MM: np.ndarray          # heading mu [rad]
    WW: np.ndarray          # wave frequency omega [rad/s]
    KK: np.ndarray          # wavenumber k [rad/m]
    WE: np.ndarray          # signed encounter frequency omega_e [rad/s]
    we_eval: np.ndarray     # (n_cases,) omega_e kept off zero by OMEGA_FLOOR, where the equations are evaluated

    @property
    def shape(self):
        return self.WE.shape


def _frequency_grid(U, mu, omega, g) -> _Grid:
    """:math:`k=\\omega^2/g` and :math:`\\omega_e=\\omega-kU\\cos\\mu` of every case (docs/theory.md §5.1)."""
    k = omega ** 2 / g
    UU, MM, WW = np.meshgrid(U, mu, omega, indexing="ij")
    KK = WW ** 2 / g
    WE = WW - KK * UU * np.cos(MM)
    we_eval = np.where(np.abs(WE) < OMEGA_FLOOR, np.where(WE < 0, -OMEGA_FLOOR, OMEGA_FLOOR), WE).ravel()
    return _Grid(U, mu, omega, k, UU, MM, WW, KK, WE, we_eval)


def _section_coefficients(hull, grid, section_method, excitation, frequencies, progress, section_options):
    """Heave added mass and damping of every station at every :math:`|\\omega_e|` of the grid, solved once;
    with the STF excitation also the heave potentials of the same solves, which it integrates."""
    return section_coefficients(hull.sections, np.abs(grid.WE).ravel(), section_method, rho=hull.rho, g=hull.g,
                                frequencies=frequencies, progress=progress, keep_potentials=excitation == "stf",
                                **(section_options or {}))


def _wave_loads(hull, model, grid, coef, excitation):
    """The sectional wave forces :func:`~stripcore.strip.fukuda.run` is given, and their attributes.

    ``None`` for the relative-motion excitation (:mod:`stripcore.strip.fukuda` forms it from the
    coefficients); STF's Froude–Krylov and diffraction forces otherwise.
    """
    attrs = {"excitation": excitation}
    if excitation != "stf":
        return None, attrs
    exc = stf_excitation(hull.sections, model.x, grid.WW.ravel(), grid.KK.ravel(), grid.we_eval, grid.MM.ravel(),
                         grid=coef.grid, potentials=coef.potentials, rho=hull.rho, g=hull.g)
    attrs.update(excitation_table_error=exc.table_error, excitation_seconds=exc.seconds)
    return (exc.froude_krylov, exc.diffraction), attrs


def _responses(res, model, grid, xo):
    """Motions and loads of :func:`~stripcore.strip.fukuda.run`'s result on the grid and the positions ``xo``."""
    shape = grid.shape
    heave = res["heave"].reshape(shape)
    pitch = res["pitch"].reshape(shape)
    disp = heave[..., None] - (xo - model.x_g) * pitch[..., None]
    iwe = 1j * grid.we_eval.reshape(shape)[..., None]
    wave_at_x = np.exp(-1j * grid.KK[..., None] * xo * np.cos(grid.MM[..., None]))
    return {
        "heave": heave,
        "pitch": pitch,
        "vertical_displacement": disp,
        "vertical_velocity": iwe * disp,
        "vertical_acceleration": iwe ** 2 * disp,
        "relative_motion": disp - wave_at_x,
        "Q": res["Q"].reshape(shape + (xo.size,)),
        "M": res["M"].reshape(shape + (xo.size,)),
        "closure": res["closure"].reshape(shape),
    }


def _labels(hull, stations) -> str:
    """The labels of the stations ``stations`` (indices), comma separated, or ``"none"``."""
    return ", ".join(str(hull.labels[i]) for i in stations) or "none"


def _rao_dataset(hull, grid, xo, r, coef, attrs, *, strip_seconds, t_start) -> xr.Dataset:
    """The RAO Dataset (docs/conventions.md "Dataset schema") of the responses ``r`` on the grid."""
    g, rho, L = hull.g, hull.rho, hull.length
    U, mu, omega, k, WE = grid.speeds, grid.headings, grid.omega, grid.k, grid.WE
    hs = hull.hydrostatics()
    lam = 2 * np.pi / k
    dims3 = ("forward_speed", "wave_direction", "omega")
    dims4 = dims3 + ("x",)
    import xarray as xr            # here: the case-file checks and the command line do not load xarray
    ds = xr.Dataset(
        {
            "heave": (dims3, r["heave"], {"units": "m/m", "long_name": "heave of G (up) per unit wave amplitude"}),
            "pitch": (dims3, r["pitch"],
                      {"units": "rad/m", "long_name": "pitch (bow down) per unit wave amplitude"}),
            "vertical_displacement": (dims4, r["vertical_displacement"],
                                      {"units": "m/m", "long_name": "vertical displacement at x"}),
            "vertical_velocity": (dims4, r["vertical_velocity"],
                                  {"units": "(m/s)/m", "long_name": "vertical velocity at x"}),
            "vertical_acceleration": (dims4, r["vertical_acceleration"],
                                      {"units": "(m/s2)/m", "long_name": "vertical acceleration at x"}),
            "relative_motion": (dims4, r["relative_motion"],
                                {"units": "m/m", "long_name": "vertical motion relative to the undisturbed wave"}),
            "vertical_shear_force": (dims4, -r["Q"], {"units": "N/m", "long_name": "vertical shear force, "
                                                 "hogging-consistent sign (= -Q of docs/theory.md §5.7)"}),
            "vertical_bending_moment": (dims4, -r["M"], {"units": "N m/m", "long_name": "vertical bending moment, "
                                                    "hogging positive (= -M of docs/theory.md §5.7)"}),
            "load_closure": (dims3, r["closure"],
                             {"units": "1", "long_name": "max(|Q(x_F)|/max|Q|, |M(x_F)|/max|M|), ~1e-14 expected"}),
            "low_encounter_frequency": (dims3, np.abs(WE) * np.sqrt(L / g) < LOW_ENCOUNTER_THRESHOLD,
                                        {"long_name": f"|omega_e| sqrt(L/g) < {LOW_ENCOUNTER_THRESHOLD}: strip "
                                         "theory unreliable (2-D heave added mass diverges as omega_e -> 0)"}),
        },
        coords={
            "forward_speed": ("forward_speed", U, {"units": "m/s"}),
            "wave_direction": ("wave_direction", mu, {"units": "rad", "long_name": "direction of propagation, "
                                                      "pi = head seas"}),
            "omega": ("omega", omega, {"units": "rad/s", "long_name": "wave frequency"}),
            "x": ("x", xo, {"units": "m", "long_name": "position from midship, + forward"}),
            "encounter_omega": (dims3, WE, {"units": "rad/s", "long_name": "signed encounter frequency"}),
            "wavenumber": ("omega", k, {"units": "rad/m"}),
            "wavelength": ("omega", lam, {"units": "m"}),
            "period": ("omega", 2 * np.pi / omega, {"units": "s"}),
            "froude_number": ("forward_speed", _froude(U, L, g), {"units": "1"}),
        },
        attrs={
            "title": f"strip-theory RAOs of {hull.name}",
            "conventions": CONVENTIONS,
            "time_convention": "exp(+i omega_e t)",
            **attrs,
            "section_method": coef.method,
            "section_frequencies": coef.frequencies,
            "section_table_error": coef.table_error,
            "section_frequencies_solved": coef.n_solved,
            "lewis_clipped_stations": ", ".join(str(hull.labels[i]) for i in coef.clipped) or "none",
            "section_unconverged_stations": ", ".join(str(hull.labels[i]) for i in coef.unconverged) or "none",
            "section_negative_damping_stations": _labels(hull, coef.negative_damping),
            "section_roundoff_damping_stations": _labels(hull, coef.roundoff_damping),
            "section_high_frequency_stations": _labels(hull, coef.high_frequency),
            "section_table_fallback": coef.fallback or "none",
            "section_seconds": coef.seconds,
            "strip_seconds": strip_seconds,
            "total_seconds": time.perf_counter() - t_start,
            "hull_name": hull.name,
            "hull_source": str(hull.source),
            "hull_notes": "; ".join(hull.notes),
            "n_stations": hull.n_stations,
            "stations_x": np.asarray(hull.x),
            "rho": rho, "g": g, "length": L, "beam": hs.beam, "draft": hs.draft,
            "displacement": hs.displacement, "volume": hs.volume, "lcb": hs.lcb, "lcf": hs.lcf, "kb": hs.kb,
            "gm_l": hs.gm_l, "block_coefficient": hs.block_coefficient,
            "lcg": hull.mass.lcg, "kg": hull.mass.kg, "pitch_gyradius": hull.mass.pitch_gyradius,
            "mass_distribution": hull.mass.kind,
            "stripcore_version": __version__,
            "max_load_closure": float(r["closure"].max()),
        },
    )
    return ds


def nondimensional(ds: xr.Dataset) -> xr.Dataset:
    """Customary non-dimensional amplitudes (docs/theory.md §6).

    Returns a Dataset of real magnitudes: ``heave`` :math:`|\\hat z|/\\zeta_a`,
    ``pitch`` :math:`|\\hat\\theta|/(k\\zeta_a)`, ``vertical_shear_force``
    :math:`|Q|/(\\rho gBL\\zeta_a)`, ``vertical_bending_moment``
    :math:`|M|/(\\rho gBL^2\\zeta_a)`, with B, L, rho, g from the attributes.
    """
    rho, g, B, L = (float(ds.attrs[a]) for a in ("rho", "g", "beam", "length"))
    import xarray as xr
    out = xr.Dataset({
        "heave": np.abs(ds.heave),
        "pitch": np.abs(ds.pitch) / ds.wavenumber,
        "vertical_shear_force": np.abs(ds.vertical_shear_force) / (rho * g * B * L),
        "vertical_bending_moment": np.abs(ds.vertical_bending_moment) / (rho * g * B * L ** 2),
    })
    out["wavelength_over_length"] = ds.wavelength / L
    names = {"heave": "|heave|/zeta_a", "pitch": "|pitch|/(k zeta_a)", "vertical_shear_force": "|Q|/(rho g B L zeta_a)",
             "vertical_bending_moment": "|M|/(rho g B L^2 zeta_a)", "wavelength_over_length": "lambda/L"}
    for name, long_name in names.items():
        out[name].attrs = {"units": "1", "long_name": long_name}     # ratios of like quantities
    out.attrs = dict(ds.attrs)
    return out


__all__ = ["rao", "nondimensional", "CONVENTIONS", "LOW_ENCOUNTER_THRESHOLD", "FREQUENCY_MODES", "X_OUTSIDE_LIMIT",
           "grid_memory_estimate"]
