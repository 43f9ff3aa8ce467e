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

from . import _aliases, hull, io, spectral, strip
from .errors import CaseError, HullInputError, MassError, OffsetsError, RaoInputError, SpectralInputError
from .hull import Hull, Hydrostatics, MassDistribution
from .strip import nondimensional, rao

_aliases.register(sys.modules[__name__])


def __getattr__(name):
    """The command line and its old module paths, on first use (:mod:`stripcore._aliases`)."""
    return _aliases.attribute(__name__, name)


__all__ = ["__version__", "Hull", "Hydrostatics", "MassDistribution", "rao", "nondimensional", "hulls", "io",
           "waves", "fukuda", "spectra", "response", "statistics", "slamming", "longterm", "HullInputError",
           "OffsetsError", "MassError", "CaseError", "RaoInputError", "SpectralInputError"]
