"""Sectional radiation coefficients: the entry points over all section routes.

* :func:`solve` validates the input and returns the arrays of one section, a
  :class:`~sections.solution.SectionSolution` (no Dataset, no xarray: strip
  theory calls it once per station);
* :func:`radiation` is ``radiation_dataset(solve(...))``
  (:func:`sections.dataset.radiation_dataset`), the Dataset of
  docs/conventions.md.

Routes are registered in :data:`SOLVERS` as ``name -> solver(section, omega,
*, rho, g, dofs=None, **options)`` returning a SectionSolution: ``"lewis"``,
``"conformal"`` and ``"auto"`` here, ``"frank"`` by :mod:`sections.frank`.
:data:`ROUTES` holds the Dataset form of each route (``name ->
route(section, omega, *, rho, g, **options)`` returning the Dataset); a
route registered only there is solved through its Dataset
(:func:`_solution_from_dataset`).
"""
from __future__ import annotations

import dataclasses

import numpy as np

from .conformal import fit, fit_best
from .dataset import DOFS, radiation_dataset
from .errors import ConvergenceError, LewisRangeError, MappingFitError, SectionsInputError
from .geometry import Section, count, polyline_distance, real_array, real_scalar
from .guards import check_memory, guard_damping, multipole_memory_estimate
from .lewis import section_lewis_map
from .mapping import ConformalMap
from .multipole import DEFAULT_TOLERANCE, infinite_frequency_added_mass
from .multipole import solve as multipole_solve
from .solution import SectionSolution

#: name -> route function returning the radiation Dataset (see :func:`register`).
ROUTES: dict = {}
#: name -> solver returning a :class:`sections.solution.SectionSolution`:
#: ``solver(section, omega, *, rho, g, dofs=None, **options)`` (see :func:`register_solver`).
SOLVERS: dict = {}
#: name -> {"lenient": options, "coefficients_only": options}: what the generic keywords of
#: :func:`solve` mean for each route (filled by :func:`register_solver`).
PRESETS: dict = {}

DEFAULT_RHO = 1025.0
DEFAULT_G = 9.81


def register(name):
    """Decorator registering a route function (returns the radiation Dataset) under ``name``."""
    def deco(fn):
        ROUTES[name] = fn
        return fn
    return deco


def register_solver(name, *, lenient=None, coefficients_only=None):
    """Decorator registering an array-level solver (returns a SectionSolution) under ``name``.

    Also registers its Dataset form in :data:`ROUTES` unless a route of that
    name is there already.

    Parameters
    ----------
    name : str
    lenient : dict, optional
        The solver options that :func:`solve`'s ``lenient=True`` stands for
        on this route: take the best result where the route would raise,
        recorded in the solution's ``attrs``.
    coefficients_only : dict, optional
        The options that ``coefficients_only=True`` stands for: leave out
        what only the Dataset shows, where that saves time.
    """
    def deco(fn):
        solver = _guarded(name, fn)
        SOLVERS[name] = solver
        PRESETS[name] = {"lenient": {"negative_damping": "zero", **(lenient or {})},
                         "coefficients_only": dict(coefficients_only or {})}
        ROUTES.setdefault(name, _dataset_route(name))
        return solver
    return deco


#: Options every registered solver takes besides its own (handled by the wrapper of :func:`register_solver`).
GENERIC_OPTIONS = ("negative_damping",)


def _guarded(name, fn):
    """``fn`` followed by :func:`sections.guards.guard_damping` (option ``negative_damping``).

    ``negative_damping="raise"`` (default) refuses a negative diagonal damping beyond
    round-off with a :class:`~sections.errors.NegativeDampingError`; ``"zero"`` (the
    ``lenient`` preset of every route) sets it to zero and flags it. Round-off negatives
    are set to zero and flagged either way. A solver that takes ``negative_damping`` itself
    (``auto``, for the route it chooses) gets it passed on.
    """
    import functools
    import inspect

    takes_it = "negative_damping" in inspect.signature(fn).parameters

    @functools.wraps(fn)
    def solver(section, omega, *, rho=DEFAULT_RHO, g=DEFAULT_G, negative_damping="raise", **options):
        if negative_damping not in ("raise", "zero"):
            raise SectionsInputError(f"{name}: negative_damping must be 'raise' or 'zero', got {negative_damping!r}")
        if takes_it:
            options["negative_damping"] = negative_damping
        return guard_damping(fn(section, omega, rho=rho, g=g, **options), negative_damping, caller=name,
                             geometry=section)

    return solver


def _dataset_route(name):
    """The Dataset form of ``SOLVERS[name]``: ``radiation_dataset(SOLVERS[name](...))``."""
    def route(section, omega, *, rho, g, **options):
        return radiation_dataset(SOLVERS[name](section, omega, rho=rho, g=g, **options))

    route.__name__ = f"{name}_route"
    route.__doc__ = f"""The radiation Dataset of ``SOLVERS["{name}"]`` (same arguments)."""
    return route


def validate_omega(omega, caller: str = "radiation") -> np.ndarray:
    """Return ``omega`` as a 1-D float array, or raise a clear ``ValueError``.

    Frequencies must be finite and strictly positive [rad/s]; the
    infinite-frequency added mass is a separate output of every route.
    ``caller`` starts the message. A grid whose memory, at the least any
    route needs per frequency, exceeds :func:`sections.guards.memory_limit`
    is refused here, before any copy of it is made (``ResourceLimitError``).
    """
    arr = np.atleast_1d(real_array(omega, "omega", caller))
    if arr.ndim != 1:
        raise SectionsInputError(f"{caller}: omega must be a scalar or 1-D array, got shape {arr.shape}")
    if arr.size == 0:
        raise SectionsInputError(f"{caller}: omega is empty")
    # every route needs at least a multipole solve's memory per frequency: refuse before any copy
    check_memory(multipole_memory_estimate(arr.size), f"omega of {arr.size} frequencies", caller)
    bad = ~np.isfinite(arr) | (arr <= 0)
    if bad.any():
        i = int(np.argmax(bad))
        raise SectionsInputError(f"{caller}: omega[{i}] = {float(arr[i])!r} rad/s; frequencies must be finite and > 0")
    return arr


def _methods():
    return sorted(set(SOLVERS) | set(ROUTES))


def _validated(section, omega, method, rho, g, caller):
    """``omega`` as validated floats after checking section, rho, g and method (messages name ``caller``)."""
    if not isinstance(section, (Section, ConformalMap)):
        raise TypeError(f"{caller}: section must be a sections.Section or ConformalMap, "
                        f"got {type(section).__name__}")
    for name, v in (("rho", rho), ("g", g)):
        if not (np.isfinite(real_scalar(v, name, caller)) and v > 0):
            raise SectionsInputError(f"{caller}: {name} must be positive and finite, got {v!r}")
    omega = validate_omega(omega, caller)
    if method not in SOLVERS and method not in ROUTES:
        raise SectionsInputError(f"{caller}: unknown method {method!r}; available: {_methods()}")
    return omega


def _solver(method):
    """The array-level solver of ``method``: registered, or the adapter over its Dataset route."""
    if method in SOLVERS:
        return SOLVERS[method]
    route = ROUTES[method]

    def solver(section, omega, *, rho, g, dofs=None, negative_damping="raise", **options):
        if dofs is not None:
            options["dofs"] = dofs
        return guard_damping(_solution_from_dataset(route(section, omega, rho=rho, g=g, **options)),
                             negative_damping, caller=str(method), geometry=section)

    return solver


def _run(section, omega, method, rho, g, dofs, options, caller):
    omega = _validated(section, omega, method, rho, g, caller)
    if dofs is not None:
        options["dofs"] = dofs
    solver = _solver(method)
    try:
        return solver(section, omega, rho=float(rho), g=float(g), **options)
    except TypeError:
        _refuse_unknown_options(solver, method, options, caller)
        raise


def _refuse_unknown_options(solver, method, options, caller):
    """ValueError naming the options ``solver`` does not take (a route with ``**options`` checks its own)."""
    import inspect

    params = inspect.signature(solver).parameters
    if any(p.kind is p.VAR_KEYWORD for p in params.values()):
        return
    allowed = sorted({n for n, p in params.items() if p.kind is p.KEYWORD_ONLY and n not in ("rho", "g")}
                     | set(GENERIC_OPTIONS))
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise SectionsInputError(f"{caller}: unknown option(s) {unknown} for method {method!r}; allowed: {allowed}") from None


def _with_presets(method, options, lenient, coefficients_only, caller="solve"):
    """``options`` completed by the route's presets of the generic keywords (explicit options win; a
    dict-valued option such as auto's ``frank_options`` is completed key by key)."""
    # a route registered with register() alone has no presets of its own: the generic one of lenient
    presets = PRESETS.get(method, {"lenient": {"negative_damping": "zero"}})
    for flag, key in ((lenient, "lenient"), (coefficients_only, "coefficients_only")):
        if not isinstance(flag, bool):
            raise SectionsInputError(f"{caller}: {key} must be True or False, got {flag!r}")
        if flag:
            merged = dict(options)
            for name, value in presets.get(key, {}).items():
                given = options.get(name)
                if isinstance(value, dict) and isinstance(given, dict):
                    merged[name] = {**value, **given}
                elif name not in options or given is None:
                    merged[name] = value
            options = merged
    return options


#: Options of :func:`solve` that leave variables out of the solution: :func:`radiation` refuses them.
SOLVE_ONLY_OPTIONS = ("coefficients_only", "potentials", "infinite_frequency", "far_field")


def _refuse_solve_only(options):
    """ValueError for an option that would leave variables out of the radiation Dataset."""
    frank_options = options.get("frank_options")
    for where, opts in (("", options), ("frank_options: ", frank_options if isinstance(frank_options, dict) else {})):
        bad = [key for key in SOLVE_ONLY_OPTIONS if key in opts]
        if bad:
            raise SectionsInputError(f"radiation: {where}option {bad[0]!r} belongs to sections.solve only (the Dataset "
                             "holds every output of a full solve and no contour potentials)")


def solve(section, omega, method: str = "auto", *, dofs=None, rho: float = DEFAULT_RHO,
          g: float = DEFAULT_G, lenient: bool = False, coefficients_only: bool = False,
          **options) -> SectionSolution:
    """Added mass, radiation damping and radiated waves of a ship section, as arrays.

    Parameters
    ----------
    section : Section or ConformalMap
        The half-section (offsets), or a mapping for the mapping routes.
    omega : float or array_like
        Radian frequencies [rad/s], > 0. In strip theory pass :math:`|\\omega_e|`.
    method : {"auto", "lewis", "conformal", "frank"}
        ``"auto"`` (default): the close-fit conformal route where the fit is
        good and the multipoles converge, else Frank (:func:`auto_solver`;
        the choice is in ``attrs["auto_choice"]``). ``"lewis"``: Lewis form of
        the section's :math:`B, T, \\sigma` with the Ursell–Tasai multipoles;
        ``"conformal"``: N-term close-fit mapping of the offsets
        (docs/theory.md §2.2) with the multipoles; ``"frank"``: Frank
        close-fit panels with irregular-frequency removal
        (:mod:`sections.frank`). Solvers are registered in :data:`SOLVERS`.
    dofs : sequence of {"Sway", "Heave", "Roll"}, optional
        Modes to solve (default all three); the arrays hold only these, in
        that order. Heave alone skips the antisymmetric problem.
    rho : float
        Water density [kg/m³], default 1025.
    g : float
        Gravity [m/s²], default 9.81.
    lenient : bool, default False
        Take the best result the route can give where it would raise, and
        record it: a Lewis :math:`\\sigma` outside the admissible range is
        clipped (``attrs["lewis_clipped"]``), a multipole series that misses
        its tolerance returns its best result (``attrs["converged"] = 0``).
        What strip theory asks for: one bad station must not stop a hull.
        The route's meaning of it is in :data:`PRESETS`.
    coefficients_only : bool, default False
        Leave out what only the Dataset shows where that saves time (Frank:
        the infinite-frequency problem and the far-field diagnostics; the
        solution's fields are then None or absent). Added mass and damping
        are the same either way.
    **options
        Passed to the solver (they override the presets of ``lenient`` and
        ``coefficients_only``). Mapping routes (:func:`mapped_solver`):
        ``tolerance``, ``max_multipoles``, ``clip`` (Lewis; ``"retry"``
        clips only a :math:`\\sigma` outside the Lewis range),
        ``strict`` (``"retry"``: take the best result of a series that
        misses ``tolerance`` and record ``attrs["converged"] = 0``),
        ``n_terms``, ``fit_options``. Auto: ``tolerance``,
        ``frank_options``. Frank: see :mod:`sections.frank`.

    Returns
    -------
    SectionSolution
        ``added_mass``, ``damping`` (n_omega, n_dof, n_dof), the radiated
        wave ratio, the infinite-frequency added mass, per-frequency
        ``diagnostics`` and the ``attrs`` of the Dataset of :func:`radiation`.

    Examples
    --------
    >>> import numpy as np, sections
    >>> sec = sections.Section.semicircle(1.0)
    >>> sol = sections.solve(sec, np.sqrt(9.81), method="lewis", dofs=("Heave",))   # KR = 1
    >>> a33, b33 = sol.coefficient("Heave")
    >>> round(float(a33[0] / (1025 * np.pi / 2)), 3)
    0.605
    """
    options = _with_presets(method, options, lenient, coefficients_only)
    return _run(section, omega, method, rho, g, dofs, options, "solve")


def radiation(section, omega, method: str = "auto", *, rho: float = DEFAULT_RHO,
              g: float = DEFAULT_G, lenient: bool = False, **options):
    """Added mass, radiation damping and radiated waves of a ship section, as a Dataset.

    ``radiation_dataset(solve(section, omega, method, rho=rho, g=g,
    **options))``: the parameters are those of :func:`solve` (``dofs`` among
    the options), except those that leave variables out of the Dataset
    (:data:`SOLVE_ONLY_OPTIONS`: ``coefficients_only``, ``potentials``,
    ``infinite_frequency``, ``far_field``), which raise a ``ValueError``.

    Returns
    -------
    xarray.Dataset
        Dims ``(omega, influenced_dof, radiating_dof)``, dofs
        ``"Sway", "Heave", "Roll"``; variables ``added_mass``,
        ``radiation_damping`` (SI per unit length), ``wave_amplitude_ratio``
        ``(omega, radiating_dof)``, ``added_mass_infinite_frequency``, the
        route's diagnostics; attributes ``method``, ``rho``, ``g``,
        terms/tolerance and the conventions (docs/conventions.md).

    Examples
    --------
    >>> import numpy as np, sections
    >>> sec = sections.Section.semicircle(1.0)
    >>> ds = sections.radiation(sec, np.sqrt(9.81), method="lewis")   # KR = 1
    >>> mu33 = ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave") / (1025 * np.pi / 2)
    >>> round(float(mu33[0]), 3)
    0.605
    """
    omega = _validated(section, omega, method, rho, g, "radiation")
    _refuse_solve_only(options)
    options = _with_presets(method, options, lenient, False, "radiation")
    if method not in SOLVERS:   # a route registered with register() alone: its Dataset, damping guarded
        return radiation_dataset(_solver(method)(section, omega, rho=float(rho), g=float(g), **options))
    # every route's Dataset form is radiation_dataset of its (guarded) solver (register_solver)
    return ROUTES[method](section, omega, rho=float(rho), g=float(g), **options)


# --------------------------------------------------------------------------- mapping routes
def _contour_deviation(mapping, section):
    """Largest distance of the offsets from the mapped contour, over max(y_w, T).

    A Lewis form matches B, T and A by construction but may misrepresent the
    shape (bulbs, V forms); docs/theory.md §5.10 asks to check the contour distance.
    """
    y, d = mapping.contour(np.linspace(0.0, 0.5 * np.pi, 1025))
    dist = polyline_distance(section.y, section.depth, y, d)
    return float(dist.max() / max(section.half_breadth, section.draft))


def _retry_option(name, value, plain):
    """``value`` of option ``name`` as ``"retry"`` or a bool (``plain``: the accepted non-retry values)."""
    if isinstance(value, str):
        if value != "retry":
            raise SectionsInputError(f"solve: {name} must be {plain} or 'retry', got {value!r}")
        return value
    return bool(value)


def _lewis_mapping(section, clip):
    """Lewis map of ``section``; ``clip="retry"`` clips only when sigma is out of range (§1.3)."""
    if clip == "retry":
        try:
            return section_lewis_map(section, clip=False)
        except LewisRangeError:
            return section_lewis_map(section, clip=True)
    return section_lewis_map(section, clip=clip)


def _mapping_for(section, method, clip, n_terms, fit_options):
    """The conformal map a mapping route works on, and attributes describing it."""
    if isinstance(section, ConformalMap):
        return section, {"mapping": "given"}
    if method == "lewis":
        mapping = _lewis_mapping(section, clip)
        return mapping, {"mapping": "lewis", "lewis_clipped": mapping.info["clipped"],
                         "sigma_requested": mapping.info["sigma_requested"],
                         "sigma_used": mapping.info["sigma"],
                         "lewis_contour_deviation": _contour_deviation(mapping, section)}
    mapping = fit_best(section, **fit_options) if n_terms is None else fit(section, n_terms, **fit_options)
    info = {"mapping": "conformal"}
    for key in ("rms_residual", "relative_rms_residual", "area_error", "iterations", "start"):
        if key in mapping.info:
            info[f"fit_{key}"] = mapping.info[key]
    return mapping, info


def _energy_balance_error(omega, res, amp, rho, g):
    """Relative gap between pressure and far-field damping (docs/theory.md §3.5), per mode."""
    b_far = rho * g**2 * amp**2 / omega[:, None] ** 3
    b_diag = np.diagonal(res.damping, axis1=1, axis2=2)
    scale = np.maximum(np.maximum(np.abs(b_far), np.abs(b_diag)),
                       1e-300 + 1e-13 * np.abs(b_diag).max(initial=0.0))
    return (b_diag - b_far) / scale


def _mapped_diagnostics(omega, res, amp, rho, g):
    """``name -> (dims, array, attrs)`` of the multipole solve's per-frequency checks."""
    dims = ("omega", "radiating_dof")
    return {
        "wave_amplitude_phase": (dims, np.angle(res.wave_amplitude),
                                 {"units": "rad", "long_name": "phase of the radiated wave "
                                  "(+y side) relative to the motion"}),
        "boundary_residual": (dims, res.residual,
                              {"long_name": "relative rms misfit of the body condition"}),
        "multipoles": (dims, res.multipoles),
        "energy_balance_error": (dims, _energy_balance_error(omega, res, amp, rho, g),
                                 {"long_name": "(b_pressure - rho g^2 Abar^2/omega^3) / b, "
                                  "docs/theory.md §3.5 energy check"}),
    }


def mapped_solver(method):
    """The solver of a mapping route (``"lewis"`` or ``"conformal"``): map, then multipoles (§3)."""
    def solver(section, omega, *, rho, g, tolerance=None, max_multipoles=64, dofs=None,
               clip=False, n_terms=None, fit_options=None, strict=True) -> SectionSolution:
        tolerance = DEFAULT_TOLERANCE if tolerance is None else real_scalar(tolerance, "tolerance", method)
        max_multipoles = count(max_multipoles, "max_multipoles", 1, method)
        clip = _retry_option("clip", clip, "True, False")
        strict = _retry_option("strict", strict, "True, False")
        check_memory(multipole_memory_estimate(omega.size), f"a multipole solve of {omega.size} frequencies",
                     method)
        mapping, info = _mapping_for(section, method, clip, n_terms, dict(fit_options or {}))
        try:
            res = multipole_solve(mapping, omega, g=g, rho=rho, tolerance=tolerance, max_multipoles=max_multipoles,
                                  strict=strict is True, dofs=DOFS if dofs is None else dofs)
        except ConvergenceError as err:     # name the section the series was solved for
            what = repr(section) if isinstance(section, Section) else "the given conformal map"
            raise ConvergenceError(f"{method} route, {what}: {err}") from None
        if strict == "retry":
            info["converged"] = int(not np.any(res.residual > tolerance))
        a_inf = infinite_frequency_added_mass(mapping, rho=rho, dofs=res.dofs)
        amp = np.abs(res.wave_amplitude)
        attrs = {"solver": "Ursell-Tasai multipoles (least squares, exact at the waterline)",
                 "mapping_terms": mapping.n_terms, "mapping_coefficients": mapping.coefficients,
                 "tolerance": tolerance, "max_boundary_residual": float(res.residual.max()),
                 "multipoles_max": int(res.multipoles.max()), **info}
        return SectionSolution(omega, res.dofs, res.added_mass, res.damping, method, rho, g,
                               wave_amplitude_ratio=amp, added_mass_infinite_frequency=a_inf,
                               diagnostics=_mapped_diagnostics(omega, res, amp, rho, g), attrs=attrs,
                               section=section if isinstance(section, Section) else None)

    solver.__name__ = f"{method}_solver"
    solver.__doc__ = f"""Solver ``method="{method}"``: {'Lewis form of (B, T, sigma)' if method == 'lewis'
        else 'N-term close-fit map of the offsets (sections.conformal)'} + Ursell–Tasai multipoles.

    Options
    -------
    tolerance : float
        Body-condition misfit (default :data:`sections.multipole.DEFAULT_TOLERANCE`).
    max_multipoles : int
        Top of the multipole ladder (64).
    dofs : sequence of str
        Subset of Sway/Heave/Roll.
    strict : True, False or "retry"
        True: raise :class:`~sections.errors.ConvergenceError` if the
        tolerance is not met; False: return the best result; ``"retry"``:
        the result of ``strict=True`` when it converges, else the best
        result with ``attrs["converged"] = 0`` (1 when it converged).
    clip : True, False or "retry"
        Lewis: True clips sigma into the admissible range (docs/theory.md
        §1.3), False raises :class:`~sections.errors.LewisRangeError` outside
        it, ``"retry"`` maps unclipped and clips only a sigma outside the
        range; ``attrs["lewis_clipped"]`` records whether it was clipped.
        Ignored by the conformal route.
    n_terms : int
        Conformal: fixed term count instead of the best of several.
    fit_options : dict
        Conformal: passed to the fit.
    """
    return solver


register_solver("lewis", lenient={"clip": "retry", "strict": "retry"})(mapped_solver("lewis"))
register_solver("conformal", lenient={"strict": "retry"})(mapped_solver("conformal"))

# --------------------------------------------------------------------------- auto
#: ``method="auto"`` takes the conformal route only if the close fit is this good
#: (relative to max(y_w, T)): rms distance of the offsets, and largest distance of the
#: contour from the offset polyline. Looser fits go to Frank, which uses the offsets.
AUTO_MAX_RELATIVE_RMS = 0.005
AUTO_MAX_RELATIVE_DEVIATION = 0.02


def _as_auto(solution, section, **attrs):
    """``solution`` relabelled ``method="auto"`` with the choice recorded in its attributes."""
    return dataclasses.replace(solution, method="auto", section=solution.section if section is None else section,
                               attrs={**solution.attrs, "method": "auto", **attrs})


def _loose_fit_reason(mapping, section):
    """Why a close fit is too loose for hydrodynamics (rules 2 of :func:`auto_solver`), or None."""
    rms = mapping.info.get("relative_rms_residual", 0.0)
    deviation = mapping.info.get("max_contour_deviation", 0.0) / max(section.half_breadth, section.draft)
    if rms > AUTO_MAX_RELATIVE_RMS or deviation > AUTO_MAX_RELATIVE_DEVIATION:
        return (f"close fit too loose for hydrodynamics (rms {rms:.2%}, contour deviation "
                f"{deviation:.2%} of max(y_w, T))")
    return None


def auto_solver(section, omega, *, rho, g, tolerance=None, dofs=None, frank_options=None,
                negative_damping="raise") -> SectionSolution:
    """Solver ``method="auto"``: conformal where the close fit is valid and converged, else Frank.

    The rule, in order (the choice and its reason are recorded in the
    attributes ``auto_choice`` and ``auto_reason``):

    1. fit the N-term close-fit map (:func:`sections.conformal.fit_best`);
       a :class:`~sections.errors.MappingFitError` (looped map, poor fit, no
       decay) sends the section to Frank;
    2. a fit whose rms offset distance exceeds :data:`AUTO_MAX_RELATIVE_RMS`
       or whose contour strays more than :data:`AUTO_MAX_RELATIVE_DEVIATION`
       from the offsets (both relative to max(y_w, T)) goes to Frank — a map
       that misrepresents the shape gives wrong added mass however well the
       multipoles converge (docs/theory.md §5.10);
    3. the multipoles must reach ``tolerance`` (strict); a
       :class:`~sections.errors.ConvergenceError` goes to Frank;
    4. otherwise the conformal result stands: it has no irregular frequencies.

    ``tolerance`` is the multipole misfit tolerance; ``frank_options`` (a
    dict) go to the Frank solver when it is chosen; ``negative_damping``
    (see :func:`register_solver`) goes to the route chosen.
    """
    conformal = SOLVERS["conformal"]
    if isinstance(section, ConformalMap):  # a given map: nothing to choose
        sol = conformal(section, omega, rho=rho, g=g, tolerance=tolerance, dofs=dofs,
                        negative_damping=negative_damping)
        return _as_auto(sol, None, auto_choice="conformal", auto_reason="a conformal map was given")
    try:
        mapping = fit_best(section)
        reason = _loose_fit_reason(mapping, section)
        if reason is None:
            sol = conformal(mapping, omega, rho=rho, g=g, tolerance=tolerance, dofs=dofs,
                            negative_damping=negative_damping)
            rms = mapping.info.get("relative_rms_residual", 0.0)
            return _as_auto(sol, section, auto_choice="conformal", mapping="conformal",
                            auto_reason=f"close fit valid (rms {rms:.2%}) and multipoles converged")
    except MappingFitError as err:
        reason = f"conformal fit failed ({err.reason}): {err}"
    except ConvergenceError as err:
        reason = f"multipoles did not converge: {err}"
    if "frank" not in SOLVERS and "frank" not in ROUTES:  # pragma: no cover - frank registers on import
        raise RuntimeError(f"method='auto' needs the Frank route for this section ({reason})")
    frank_options = dict(frank_options or {})
    frank_options.setdefault("negative_damping", negative_damping)
    if dofs is not None:
        frank_options["dofs"] = dofs
    sol = _solver("frank")(section, omega, rho=rho, g=g, **frank_options)
    return _as_auto(sol, None, auto_choice="frank", auto_reason=reason)


auto_solver = register_solver("auto", lenient={"frank_options": {"high_frequency": "rule"}},
                              coefficients_only={"frank_options": {"infinite_frequency": False,
                                                                   "far_field": False}})(auto_solver)


# --------------------------------------------------------------------------- Dataset adapter
auto_route = ROUTES["auto"]

_DATASET_COORDS = ("omega", "wavenumber", "influenced_dof", "radiating_dof")
_DATASET_ARRAYS = ("added_mass", "radiation_damping", "wave_amplitude_ratio", "added_mass_infinite_frequency")


def _solution_from_dataset(ds) -> SectionSolution:
    """The SectionSolution of a radiation Dataset, for routes registered only in :data:`ROUTES`.

    A route registered with :func:`register` alone (e.g. a user's own code
    that returns the Dataset) is solved through this adapter;
    ``radiation_dataset`` of the result is identical to ``ds``.
    """
    a_inf = ds.get("added_mass_infinite_frequency")
    diagnostics = {name: (var.dims, var.values, dict(var.attrs)) for name, var in ds.data_vars.items()
                   if name not in _DATASET_ARRAYS}
    coords = {name: ds[name].values for name in ds.coords if name not in _DATASET_COORDS}
    return SectionSolution(ds["omega"].values, tuple(str(d) for d in ds["influenced_dof"].values),
                           ds["added_mass"].values, ds["radiation_damping"].values, ds.attrs["method"],
                           ds.attrs["rho"], ds.attrs["g"], wave_amplitude_ratio=ds["wave_amplitude_ratio"].values,
                           added_mass_infinite_frequency=None if a_inf is None else a_inf.values,
                           diagnostics=diagnostics, attrs=dict(ds.attrs), coords=coords)


__all__ = ["solve", "radiation", "ROUTES", "SOLVERS", "PRESETS", "SOLVE_ONLY_OPTIONS", "register", "register_solver", "validate_omega",
           "mapped_solver", "auto_solver", "auto_route", "AUTO_MAX_RELATIVE_RMS", "AUTO_MAX_RELATIVE_DEVIATION",
           "DEFAULT_RHO", "DEFAULT_G"]
