"""stripcore: strip-theory ship motions and loads (heave, pitch, shear, bending) in waves.

A hull of sections plus masses in, RAOs and loads out, then spectral
statistics (docs/design.md). The packages follow the pipeline:

* :mod:`stripcore.hull` — :class:`Hull` (stations of :class:`sections.Section`,
  hydrostatics, masses), offsets readers (long-format CSV, Series 60 tables)
  and the embedded Series 60, Wigley and KCS hulls;
* :mod:`stripcore.strip` — section coefficients, wave excitation and
  :func:`rao`: heave, pitch, motions along the hull, vertical shear force and
  bending moment (Fukuda/Watanabe strip theory, docs/theory.md §5) as an
  :class:`xarray.Dataset`; :func:`nondimensional` for the customary forms;
* :mod:`stripcore.spectral` — wave spectra and spreading, response spectra,
  short-term statistics, Ochi's slamming and deck wetness, scatter diagrams
  and long-term extremes;
* :mod:`stripcore.io` — netCDF read/write (complex-safe, atomic), Capytaine
  export, TOML case files, :func:`~stripcore.io.load_hull`;
* :mod:`stripcore.cli` — the ``stripcore`` command line (``stripcore --help``);
* :mod:`stripcore.errors` — every error class.

The flat module paths (``stripcore.hulls``, ``stripcore.spectra``,
``stripcore.readers``, ...) are the same modules under their old names
(:mod:`stripcore._aliases`).
"""
import sys

from . import _startup  # noqa: F401  (first: Ctrl-C while the command is still importing, see its docstring)
from ._version import __version__

from . import _aliases
from .errors import CaseError, HullInputError, MassError, OffsetsError, RaoInputError, SpectralInputError

# Everything else (the subpackages, Hull, rao, nondimensional, the old module paths) is loaded on first
# use (stripcore._aliases): `import stripcore` and the command line's start load no xarray, scipy or numba.
_aliases.register(sys.modules[__name__])


def __getattr__(name):
    """The subpackages, :data:`stripcore._aliases.LAZY_NAMES` and the old module paths, on first use."""
    return _aliases.attribute(__name__, name)


def __dir__():
    return sorted(set(globals()) | set(__all__) | set(_aliases.SUBPACKAGES) | set(_aliases.MODULE_ALIASES))


__all__ = ["__version__", "Hull", "Hydrostatics", "MassDistribution", "rao", "nondimensional", "hulls", "io",
           "waves", "fukuda", "spectra", "response", "statistics", "slamming", "longterm", "HullInputError",
           "OffsetsError", "MassError", "CaseError", "RaoInputError", "SpectralInputError"]
