"""stripcore: strip-theory ship motions and loads (heave, pitch, shear, bending) in waves.

A hull of sections plus masses in, RAOs and loads out (docs/design.md):

* :class:`Hull` — stations of :class:`sections.Section`, hydrostatics, masses;
  readers for long-format CSV, Series 60 tables and TOML case files;
* :mod:`stripcore.hulls` — embedded Series 60, Wigley and KCS hulls;
* :func:`rao` — heave, pitch, motions along the hull, vertical shear force and
  bending moment (Fukuda/Watanabe strip theory, docs/theory.md §5) as an
  :class:`xarray.Dataset`; :func:`nondimensional` for the customary forms;
* :mod:`stripcore.io` — netCDF read/write (complex-safe, atomic), Capytaine export;
* spectral analysis downstream: :mod:`stripcore.spectra` (wave spectra,
  spreading), :mod:`stripcore.response` (response spectra, encounter
  frequency, short-crested seas), :mod:`stripcore.statistics` (short-term
  statistics), :mod:`stripcore.slamming` (Ochi's emergence, slamming, deck
  wetness), :mod:`stripcore.longterm` (scatter diagrams, long-term extremes);
* ``stripcore`` command line (``stripcore --help``).
"""
from sections._version import __version__

from . import fukuda, hulls, io, longterm, response, slamming, spectra, statistics, waves
from .errors import CaseError, HullInputError, MassError, OffsetsError
from .hull import Hull, Hydrostatics
from .mass import MassDistribution
from .rao import nondimensional, rao

__all__ = ["__version__", "Hull", "Hydrostatics", "MassDistribution", "rao", "nondimensional", "hulls", "io",
           "waves", "fukuda", "spectra", "response", "statistics", "slamming", "longterm", "HullInputError", "OffsetsError", "MassError", "CaseError"]
