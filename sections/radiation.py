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

#: name -> route function; filled by the route modules below.
ROUTES: dict = {}

DEFAULT_RHO = 1025.0
DEFAULT_G = 9.81


def register(name):
    """Decorator registering a route function under ``name``."""
    def deco(fn):
        ROUTES[name] = fn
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


def radiation(section, omega, method: str = "conformal", *, rho: float = DEFAULT_RHO,
              g: float = DEFAULT_G, **options):
    """Added mass, radiation damping and radiated waves of a ship section.

    Parameters
    ----------
    section : Section or ConformalMap
        The half-section (offsets), or a mapping for the mapping routes.
    omega : float or array_like
        Radian frequencies [rad/s], > 0. In strip theory pass :math:`|\\omega_e|`.
    method : {"lewis", "conformal", ...}
        ``"lewis"``: Lewis form of the section's :math:`B, T, \\sigma` with the
        Ursell–Tasai multipoles; ``"conformal"``: N-term close-fit mapping of
        the offsets (THEORY §2.2) with the multipoles. Further routes
        register themselves in :data:`ROUTES`.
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


__all__ = ["radiation", "ROUTES", "register", "validate_omega", "DEFAULT_RHO", "DEFAULT_G"]
