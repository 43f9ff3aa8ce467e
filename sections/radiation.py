"""Sectional radiation coefficients: the one entry point over all section routes.

``radiation(section, omega, method=...)`` validates the input and dispatches
to a route; each route returns the Dataset built by
:func:`sections.dataset.radiation_dataset`.

Routes are registered in :data:`ROUTES` as ``name -> callable(section, omega,
*, rho, g, **options)``.
"""
from __future__ import annotations

import numpy as np

from .geometry import Section
from .mapping import ConformalMap

#: name -> route function returning the radiation Dataset; filled by the route modules below.
ROUTES: dict = {}
#: name -> solver returning a :class:`sections.solution.SectionSolution`:
#: ``solver(section, omega, *, rho, g, **options)``; filled with :func:`register_solver`.
SOLVERS: dict = {}

DEFAULT_RHO = 1025.0
DEFAULT_G = 9.81


def register(name):
    """Decorator registering a route function under ``name``."""
    def deco(fn):
        ROUTES[name] = fn
        return fn
    return deco


def register_solver(name):
    """Decorator registering an array-level solver (returns a SectionSolution) under ``name``."""
    def deco(fn):
        SOLVERS[name] = fn
        return fn
    return deco


def validate_omega(omega) -> np.ndarray:
    """Return ``omega`` as a 1-D float array, or raise a clear ``ValueError``.

    Frequencies must be finite and strictly positive [rad/s]; the
    infinite-frequency added mass is a separate output of every route.
    """
    arr = np.atleast_1d(np.asarray(omega, dtype=float))
    if arr.ndim != 1:
        raise ValueError(f"radiation: omega must be a scalar or 1-D array, got shape {arr.shape}")
    if arr.size == 0:
        raise ValueError("radiation: omega is empty")
    bad = ~np.isfinite(arr) | (arr <= 0)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"radiation: omega[{i}] = {arr[i]!r} rad/s; frequencies must be finite and > 0")
    return arr


def radiation(section, omega, method: str = "auto", *, rho: float = DEFAULT_RHO,
              g: float = DEFAULT_G, **options):
    """Added mass, radiation damping and radiated waves of a ship section.

    Parameters
    ----------
    section : Section or ConformalMap
        The half-section (offsets), or a mapping for the mapping routes.
    omega : float or array_like
        Radian frequencies [rad/s], > 0. In strip theory pass :math:`|\\omega_e|`.
    method : {"auto", "lewis", "conformal", "frank"}
        ``"auto"`` (default): the close-fit conformal route where the fit is
        good and the multipoles converge, else Frank (:func:`auto_route`; the
        choice is in the ``auto_choice`` attribute). ``"lewis"``: Lewis form of
        the section's :math:`B, T, \\sigma` with the Ursell–Tasai multipoles;
        ``"conformal"``: N-term close-fit mapping of the offsets (docs/theory.md §2.2)
        with the multipoles; ``"frank"``: Frank close-fit panels with
        irregular-frequency removal (:mod:`sections.frank`). Routes are
        registered in :data:`ROUTES`.
    rho : float
        Water density [kg/m³], default 1025.
    g : float
        Gravity [m/s²], default 9.81.
    **options
        Passed to the route (e.g. ``tolerance``, ``n_terms``, ``clip``);
        see :func:`sections.multipole.mapped_radiation`.

    Returns
    -------
    xarray.Dataset
        Dims ``(omega, influenced_dof, radiating_dof)``, dofs
        ``"Sway", "Heave", "Roll"``; variables ``added_mass``,
        ``radiation_damping`` (SI per unit length), ``wave_amplitude_ratio``
        ``(omega, radiating_dof)``, ``added_mass_infinite_frequency``; attributes
        ``method``, ``rho``, ``g``, terms/tolerance and the conventions.

    Examples
    --------
    >>> import numpy as np, sections
    >>> sec = sections.Section.semicircle(1.0)
    >>> ds = sections.radiation(sec, np.sqrt(9.81), method="lewis")   # KR = 1
    >>> mu33 = ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave") / (1025 * np.pi / 2)
    >>> round(float(mu33[0]), 3)
    0.605
    """
    if not isinstance(section, (Section, ConformalMap)):
        raise TypeError(f"radiation: section must be a sections.Section or ConformalMap, got {type(section).__name__}")
    for name, v in (("rho", rho), ("g", g)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"radiation: {name} must be positive and finite, got {v!r}")
    omega = validate_omega(omega)
    if method not in ROUTES:
        raise ValueError(f"radiation: unknown method {method!r}; available: {sorted(ROUTES)}")
    return ROUTES[method](section, omega, rho=float(rho), g=float(g), **options)


def _contour_deviation(mapping, section):
    """Largest distance of the offsets from the mapped contour, over max(y_w, T).

    A Lewis form matches B, T and A by construction but may misrepresent the
    shape (bulbs, V forms); docs/theory.md §5.10 asks to check the contour distance.
    """
    from .geometry import polyline_distance

    y, d = mapping.contour(np.linspace(0.0, 0.5 * np.pi, 1025))
    dist = polyline_distance(section.y, section.depth, y, d)
    return float(dist.max() / max(section.half_breadth, section.draft))


def _mapping_for(section, method, clip, n_terms, fit_options):
    """The conformal map a mapping route works on, and attributes describing it."""
    from . import conformal, lewis

    if isinstance(section, ConformalMap):
        return section, {"mapping": "given"}
    if method == "lewis":
        mapping = lewis.section_lewis_map(section, clip=clip)
        return mapping, {"mapping": "lewis", "lewis_clipped": mapping.info["clipped"],
                         "sigma_requested": mapping.info["sigma_requested"],
                         "sigma_used": mapping.info["sigma"],
                         "lewis_contour_deviation": _contour_deviation(mapping, section)}
    if n_terms is None:
        mapping = conformal.fit_best(section, **fit_options)
    else:
        mapping = conformal.fit(section, n_terms, **fit_options)
    info = {"mapping": "conformal"}
    for key in ("rms_residual", "relative_rms_residual", "area_error", "iterations", "start"):
        if key in mapping.info:
            info[f"fit_{key}"] = mapping.info[key]
    return mapping, info


def _mapped_route(method):
    def route(section, omega, *, rho, g, tolerance=None, max_multipoles=64, dofs=None,
              clip=False, n_terms=None, fit_options=None, strict=True):
        from . import multipole
        from .dataset import DOFS, radiation_dataset

        tolerance = multipole.DEFAULT_TOLERANCE if tolerance is None else float(tolerance)
        mapping, info = _mapping_for(section, method, clip, n_terms, dict(fit_options or {}))
        res = multipole.solve(mapping, omega, g=g, rho=rho, tolerance=tolerance,
                              max_multipoles=max_multipoles, strict=strict, dofs=dofs or DOFS)
        a_inf = multipole.infinite_frequency_added_mass(mapping, rho=rho, dofs=res.dofs)
        amp = np.abs(res.wave_amplitude)
        b_far = rho * g**2 * amp**2 / omega[:, None] ** 3
        b_diag = np.diagonal(res.damping, axis1=1, axis2=2)
        scale = np.maximum(np.maximum(np.abs(b_far), np.abs(b_diag)),
                           1e-300 + 1e-13 * np.abs(b_diag).max(initial=0.0))
        energy = (b_diag - b_far) / scale
        diagnostics = {
            "wave_amplitude_phase": (("omega", "radiating_dof"), np.angle(res.wave_amplitude)),
            "boundary_residual": (("omega", "radiating_dof"), res.residual),
            "multipoles": (("omega", "radiating_dof"), res.multipoles),
            "energy_balance_error": (("omega", "radiating_dof"), energy),
        }
        attrs = {"solver": "Ursell-Tasai multipoles (least squares, exact at the waterline)",
                 "mapping_terms": mapping.n_terms, "mapping_coefficients": mapping.coefficients,
                 "tolerance": tolerance, "max_boundary_residual": float(res.residual.max()),
                 "multipoles_max": int(res.multipoles.max()), **info}
        ds = radiation_dataset(omega, res.added_mass, res.damping, amp, rho=rho, g=g,
                               method=method, section=section if isinstance(section, Section) else None,
                               added_mass_infinite_frequency=a_inf, diagnostics=diagnostics,
                               attrs=attrs, dofs=res.dofs)
        ds["wave_amplitude_phase"].attrs.update(units="rad", long_name="phase of the radiated wave "
                                                "(+y side) relative to the motion")
        ds["boundary_residual"].attrs.update(long_name="relative rms misfit of the body condition")
        ds["energy_balance_error"].attrs.update(
            long_name="(b_pressure - rho g^2 Abar^2/omega^3) / b, docs/theory.md §3.5 energy check")
        return ds

    route.__name__ = f"{method}_route"
    route.__doc__ = f"""Route ``method="{method}"``: {'Lewis form of (B, T, sigma)' if method == 'lewis'
        else 'N-term close-fit map of the offsets (sections.conformal)'} + Ursell–Tasai multipoles.

    Options: ``tolerance`` (body-condition misfit, default
    :data:`sections.multipole.DEFAULT_TOLERANCE`), ``max_multipoles`` (64),
    ``dofs`` (subset of Sway/Heave/Roll), ``strict`` (raise if the tolerance is
    not met), ``clip`` (Lewis: clip sigma into range, recorded in the attributes),
    ``n_terms`` (conformal: fixed term count instead of the best of several),
    ``fit_options`` (conformal: passed to the fit).
    """
    return route


ROUTES["lewis"] = _mapped_route("lewis")
ROUTES["conformal"] = _mapped_route("conformal")

#: ``method="auto"`` takes the conformal route only if the close fit is this good
#: (relative to max(y_w, T)): rms distance of the offsets, and largest distance of the
#: contour from the offset polyline. Looser fits go to Frank, which uses the offsets.
AUTO_MAX_RELATIVE_RMS = 0.005
AUTO_MAX_RELATIVE_DEVIATION = 0.02


def auto_route(section, omega, *, rho, g, tolerance=None, dofs=None, frank_options=None):
    """Route ``method="auto"``: conformal where the close fit is valid and converged, else Frank.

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
    dict) go to the Frank route when it is chosen.
    """
    from . import conformal
    from .errors import ConvergenceError, MappingFitError

    if isinstance(section, ConformalMap):  # a given map: nothing to choose
        ds = ROUTES["conformal"](section, omega, rho=rho, g=g, tolerance=tolerance, dofs=dofs)
        ds.attrs.update(method="auto", auto_choice="conformal", auto_reason="a conformal map was given")
        return ds
    reason = None
    try:
        mapping = conformal.fit_best(section)
        rms = mapping.info.get("relative_rms_residual", 0.0)
        size = max(section.half_breadth, section.draft)
        deviation = mapping.info.get("max_contour_deviation", 0.0) / size
        if rms > AUTO_MAX_RELATIVE_RMS or deviation > AUTO_MAX_RELATIVE_DEVIATION:
            reason = (f"close fit too loose for hydrodynamics (rms {rms:.2%}, contour deviation "
                      f"{deviation:.2%} of max(y_w, T))")
        else:
            ds = ROUTES["conformal"](mapping, omega, rho=rho, g=g, tolerance=tolerance, dofs=dofs)
            ds.attrs.update(method="auto", auto_choice="conformal",
                            auto_reason=f"close fit valid (rms {rms:.2%}) and multipoles converged",
                            beam=section.beam, draft=section.draft, area=section.area,
                            area_coefficient=section.area_coefficient, mapping="conformal")
            return ds
    except MappingFitError as err:
        reason = f"conformal fit failed ({err.reason}): {err}"
    except ConvergenceError as err:
        reason = f"multipoles did not converge: {err}"
    if "frank" not in ROUTES:  # pragma: no cover - frank registers on import of sections
        raise RuntimeError(f"method='auto' needs the Frank route for this section ({reason})")
    frank_options = dict(frank_options or {})
    if dofs is not None:
        frank_options["dofs"] = dofs
    ds = ROUTES["frank"](section, omega, rho=rho, g=g, **frank_options)
    ds.attrs.update(method="auto", auto_choice="frank", auto_reason=reason)
    return ds


ROUTES["auto"] = auto_route


__all__ = ["radiation", "ROUTES", "SOLVERS", "register", "register_solver", "validate_omega", "DEFAULT_RHO", "DEFAULT_G"]
