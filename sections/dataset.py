"""Assembly of the sectional-coefficient :class:`xarray.Dataset` (the edge of the 2-D solvers).

Every section route (Lewis, conformal, Frank) returns plain arrays; this
module turns them into the Dataset of docs/conventions.md "Dataset schema", with units, conventions and
provenance in the attributes. Attribute values are restricted to str, int,
float (and 1-D numeric arrays) so that the Dataset can be written to netCDF.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ._version import __version__
from .geometry import SectionsInputError
from .solution import SectionSolution

if TYPE_CHECKING:                   # the annotations only
    import xarray as xr

#: Degrees of freedom of a 2-D section, in this order.
DOFS = ("Sway", "Heave", "Roll")

CONVENTIONS = (
    "Section axes: y to port (half-section y>=0), z up, origin at the waterline centre O. "
    "Sway +y, heave +z, roll right-handed about +x with n4 = y*nz - z*ny, about O "
    "(sections.multipole.move_roll_axis moves it). Time factor exp(+i omega t): "
    "radiation force = -added_mass*acceleration - radiation_damping*velocity. "
    "Coefficients are per unit length of section."
)

_UNITS_ADDED_MASS = "Sway/Heave rows x Sway/Heave cols: kg/m; Roll x Sway/Heave: kg; Roll x Roll: kg m"
_UNITS_DAMPING = "Sway/Heave x Sway/Heave: kg/(m s); Roll x Sway/Heave: kg/s; Roll x Roll: kg m/s"


def select_dofs(dofs, error=None, prefix="dofs"):
    """The requested dofs as a list in :data:`DOFS` order (``None``: all three).

    Parameters
    ----------
    dofs : str, sequence of str or None
        A subset of ``("Sway", "Heave", "Roll")``.
    error : type, optional
        ``ValueError`` subclass raised for anything else (default :class:`SectionsInputError`).
    prefix : str
        Start of the error message (names the caller).
    """
    error = SectionsInputError if error is None else error
    if dofs is None:
        return list(DOFS)
    if isinstance(dofs, str):
        dofs = (dofs,)
    try:
        dofs = list(dofs)
    except TypeError:
        raise error(f"{prefix} must be a non-empty subset of {DOFS}, got {dofs!r}") from None
    if not dofs or any(not isinstance(d, str) or d not in DOFS for d in dofs):
        raise error(f"{prefix} must be a non-empty subset of {DOFS}, got {dofs!r}")
    return [d for d in DOFS if d in dofs]


def _clean_attrs(attrs):
    out = {}
    for k, v in attrs.items():
        if v is None:
            continue
        if isinstance(v, (bool, np.bool_)):
            out[k] = int(v)
        elif isinstance(v, (int, float, str, np.integer, np.floating)):
            out[k] = v
        elif isinstance(v, (list, tuple, np.ndarray)):
            arr = np.asarray(v)
            out[k] = arr if arr.dtype.kind in "iuf" else ", ".join(map(str, arr.ravel()))
        else:
            out[k] = str(v)
    return out


def radiation_dataset(omega, added_mass=None, radiation_damping=None, wave_amplitude_ratio=None, *, rho=None,
                      g=None, method=None, section=None, added_mass_infinite_frequency=None,
                      diagnostics=None, attrs=None, dofs=DOFS, coords=None) -> xr.Dataset:
    """Build the radiation Dataset of one section.

    Called with a :class:`sections.solution.SectionSolution` alone,
    ``radiation_dataset(solution)``, it takes every field from it; otherwise
    from the arrays and keywords below.

    Parameters
    ----------
    omega : ndarray, shape (n,), or SectionSolution
        Radian frequencies [rad/s], or a whole solution.
    added_mass, radiation_damping : ndarray, shape (n, nd, nd)
        :math:`a_{jk}`, :math:`b_{jk}` with j = influenced, k = radiating dof,
        in the order of ``dofs``, SI per unit length.
    wave_amplitude_ratio : ndarray, shape (n, nd), or None
        :math:`\\bar A_k`: radiated wave amplitude (on one side) per unit motion
        amplitude [m/m, and m/rad for roll]; None leaves the variable out.
    rho, g : float
        Water density [kg/m³] and gravity [m/s²] used.
    method : str
        Name of the route (``"lewis"``, ``"conformal"``, ``"frank"``).
    section : Section, optional
        Its particulars are copied into the attributes.
    added_mass_infinite_frequency : ndarray, shape (nd, nd), optional
    diagnostics : dict of name -> (dims, array) or (dims, array, attrs), optional
        Extra per-frequency variables (residuals, energy checks...), with
        their variable attributes when given.
    attrs : dict, optional
        Extra attributes (terms, panels, tolerance...).
    dofs : sequence of str
        The dofs of the arrays (default all three, :data:`DOFS`); a route
        asked for fewer modes returns a smaller Dataset.
    coords : dict of name -> values, optional
        Coordinates of further dims of the diagnostics (e.g. ``symmetry_class``).

    Returns
    -------
    xarray.Dataset
        Dims ``(omega, influenced_dof, radiating_dof)``; coordinate
        ``wavenumber`` :math:`K=\\omega^2/g` along ``omega``.
    """
    if isinstance(omega, SectionSolution):
        sol = omega
        return radiation_dataset(sol.omega, sol.added_mass, sol.damping, sol.wave_amplitude_ratio, rho=sol.rho,
                                 g=sol.g, method=sol.method, section=sol.section,
                                 added_mass_infinite_frequency=sol.added_mass_infinite_frequency,
                                 diagnostics=sol.diagnostics, attrs=sol.attrs, dofs=sol.dofs, coords=sol.coords)
    omega = np.asarray(omega, dtype=float)
    all_coords = {
        "omega": ("omega", omega, {"units": "rad/s", "long_name": "radian frequency"}),
        "wavenumber": ("omega", omega**2 / g, {"units": "rad/m", "long_name": "deep-water wave number K"}),
        "influenced_dof": ("influenced_dof", list(dofs)),
        "radiating_dof": ("radiating_dof", list(dofs)),
    }
    data = {
        "added_mass": (("omega", "influenced_dof", "radiating_dof"), np.asarray(added_mass, float),
                       {"units": _UNITS_ADDED_MASS, "long_name": "sectional added mass a_jk"}),
        "radiation_damping": (("omega", "influenced_dof", "radiating_dof"),
                              np.asarray(radiation_damping, float),
                              {"units": _UNITS_DAMPING, "long_name": "sectional radiation damping b_jk"}),
    }
    if wave_amplitude_ratio is not None:
        data["wave_amplitude_ratio"] = (("omega", "radiating_dof"), np.asarray(wave_amplitude_ratio, float),
                                        {"units": "m/m (Roll: m/rad)",
                                         "long_name": "radiated wave amplitude per unit motion amplitude"})
    if added_mass_infinite_frequency is not None:
        data["added_mass_infinite_frequency"] = (
            ("influenced_dof", "radiating_dof"), np.asarray(added_mass_infinite_frequency, float),
            {"units": _UNITS_ADDED_MASS, "long_name": "sectional added mass as omega -> infinity"})
    for name, (dims, arr, *var_attrs) in (diagnostics or {}).items():
        data[name] = (dims, np.asarray(arr), *var_attrs)
    for name, values in (coords or {}).items():
        all_coords[name] = (name, values)
    all_attrs = {"method": method, "rho": float(rho), "g": float(g), "conventions": CONVENTIONS,
                 "roll_axis": "waterline centre O (y=0, z=0)"}
    if section is not None:
        all_attrs.update({"beam": section.beam, "draft": section.draft, "area": section.area,
                          "area_coefficient": section.area_coefficient})
    all_attrs["sections_version"] = __version__
    all_attrs.update(attrs or {})
    import xarray as xr            # here: importing sections (and the command line) does not load xarray
    return xr.Dataset(data, coords=all_coords, attrs=_clean_attrs(all_attrs))


__all__ = ["DOFS", "CONVENTIONS", "radiation_dataset", "select_dofs"]
