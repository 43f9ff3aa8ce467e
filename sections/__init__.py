"""sections: 2-D frequency-domain hydrodynamics of ship cross-sections.

One cross-section in, added mass, damping and radiated waves out:

* :class:`Section` — half-section offsets, validation, particulars, factories
  (``Section.lewis_form`` is :func:`sections.lewis.lewis_form`);
* :func:`solve` — ``solve(section, omega, method="auto", *, dofs=None, rho,
  g, **options)``: the arrays of one section, a :class:`SectionSolution`
  (added mass, damping, radiated wave ratio, infinite-frequency added mass,
  diagnostics, attributes);
* :func:`radiation` — the same as the Dataset of docs/conventions.md,
  ``radiation_dataset(solve(...))``.

Routes (``method=``, registered in :data:`sections.radiation.SOLVERS`):

* ``"lewis"`` — Lewis form of :math:`(B, T, \\sigma)` (:mod:`sections.lewis`)
  with the Ursell–Tasai multipoles (:mod:`sections.multipole`);
* ``"conformal"`` — N-term close-fit conformal map of the offsets
  (:mod:`sections.conformal`) with the multipoles;
* ``"frank"`` — Frank close-fit panels with irregular-frequency removal
  (:mod:`sections.frank`);
* ``"auto"`` — conformal where the close fit is valid and the multipoles
  converge, else Frank (:func:`sections.radiation.auto_solver`).

Every route's damping passes the guard of :mod:`sections.guards` (no negative diagonal damping is
returned: round-off is zeroed and flagged, a real failure refused or, with ``lenient``, zeroed and
flagged), which also holds the memory limit of a solve (2 GB, ``SECTIONS_MEMORY_LIMIT``).

Conventions are in docs/conventions.md and the ``conventions`` attribute of every result.
"""
from . import _numba_cache  # noqa: F401  (first: a writable numba cache before numba is imported)
from ._version import __version__

import importlib
import sys
import types

from .errors import (ConvergenceError, InvalidSectionError, LewisRangeError, MappingFitError,
                     NegativeDampingError, ResourceLimitError, SectionsInputError, ZeroAreaSectionError)
from .geometry import Section
from .lewis import lewis_form as _lewis_form
from .mapping import ConformalMap
from .solution import SectionSolution

__all__ = ["Section", "ConformalMap", "SectionSolution", "InvalidSectionError", "ZeroAreaSectionError",
           "LewisRangeError", "MappingFitError", "ConvergenceError", "NegativeDampingError",
           "ResourceLimitError", "SectionsInputError", "__version__"]

# geometry imports nothing of the routes; the Lewis factory is attached here.
Section.lewis_form = staticmethod(_lewis_form)

#: Public name -> the module that defines it, loaded on first use: ``import sections`` loads neither
#: xarray nor numba (the routes, their kernels and the Dataset form come with the first solve).
LAZY_NAMES = {"solve": "sections.radiation", "radiation": "sections.radiation"}

#: Submodules that are attributes of the package, loaded on first use (``sections.frank``, ...).
LAZY_MODULES = ("guards", "lewis", "mapping", "multipole", "frank")


class _Package(types.ModuleType):
    """The class of the :mod:`sections` module: the routes are complete whenever any of them is loaded.

    When the module :mod:`sections.radiation` has been executed (by ``from sections.radiation import
    SOLVERS`` as much as by ``sections.solve``), the import system binds it as the attribute
    ``sections.radiation``; here that binding registers the ``"frank"`` route (``import sections.frank``,
    which needs the executed :mod:`sections.radiation`), so that :data:`sections.radiation.SOLVERS` always
    lists every route, and leaves the attribute to the function :func:`sections.radiation.radiation`.
    """

    def __setattr__(self, name, value):
        if name == "radiation" and isinstance(value, types.ModuleType):
            importlib.import_module(f"{self.__name__}.frank")   # registers method="frank"
            return
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package


def __getattr__(name):
    """:data:`LAZY_NAMES` and :data:`LAZY_MODULES` on first use (bound on the package afterwards)."""
    if name in LAZY_NAMES:
        module = importlib.import_module(LAZY_NAMES[name])
        importlib.import_module(f"{__name__}.frank")
        value = getattr(module, name)
    elif name in LAZY_MODULES:
        value = importlib.import_module(f"{__name__}.{name}")
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))


__all__ += ["solve", "radiation", "guards", "lewis", "mapping", "multipole"]
