"""sections: 2-D frequency-domain hydrodynamics of ship cross-sections.

One cross-section in, added mass, damping and radiated waves out:

* :class:`Section` — half-section offsets, validation, particulars, factories;
* :mod:`sections.lewis` — two-parameter Lewis mapping;
* :mod:`sections.conformal` — N-term close-fit conformal mapping;
* :mod:`sections.multipole` — Ursell–Tasai multipole solution on a mapping;
* :func:`radiation` — the Dataset of sectional coefficients.

Conventions are in docs/conventions.md and the ``conventions`` attribute of every result.
"""
from ._version import __version__

from .errors import (ConvergenceError, InvalidSectionError, LewisRangeError, MappingFitError,
                     ZeroAreaSectionError)
from .geometry import Section
from .mapping import ConformalMap

__all__ = ["Section", "ConformalMap", "InvalidSectionError", "ZeroAreaSectionError",
           "LewisRangeError", "MappingFitError", "ConvergenceError", "__version__"]

from . import lewis, mapping, multipole  # noqa: E402
from .radiation import radiation  # noqa: E402
from . import frank  # registers method="frank"  # noqa: E402

__all__ += ["radiation", "lewis", "mapping", "multipole"]
