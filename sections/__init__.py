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

from .errors import (ConvergenceError, InvalidSectionError, LewisRangeError, MappingFitError,
                     NegativeDampingError, ResourceLimitError, SectionsInputError, ZeroAreaSectionError)
from .geometry import Section
from .mapping import ConformalMap
from .solution import SectionSolution

__all__ = ["Section", "ConformalMap", "SectionSolution", "InvalidSectionError", "ZeroAreaSectionError",
           "LewisRangeError", "MappingFitError", "ConvergenceError", "NegativeDampingError",
           "ResourceLimitError", "SectionsInputError", "__version__"]

from . import guards, lewis, mapping, multipole  # noqa: E402
from .radiation import radiation, solve  # noqa: E402
from . import frank  # registers method="frank"  # noqa: E402

# geometry imports nothing of the routes; the Lewis factory is attached here.
Section.lewis_form = staticmethod(lewis.lewis_form)

__all__ += ["solve", "radiation", "guards", "lewis", "mapping", "multipole"]
