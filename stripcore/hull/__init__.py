"""The hull: stations of :class:`sections.Section` along x, hydrostatics, masses, and where hulls come from.

Modules
-------
* :mod:`~stripcore.hull.hull` — :class:`Hull` (stations, station arrays,
  hydrostatics, resampling; knows no files) and :class:`Hydrostatics`;
* :mod:`~stripcore.hull.offsets` — :class:`WaterlineOffsets`, half-breadths on
  common waterlines, from which sections between the given ones are rebuilt;
* :mod:`~stripcore.hull.mass` — the mass distribution consistent with the
  buoyancy (:func:`~stripcore.hull.mass.mass_distribution`);
* :mod:`~stripcore.hull.quadrature` — the one longitudinal quadrature (trapezoid
  rule on the stations) and the station positions;
* :mod:`~stripcore.hull.readers` — the long-format offsets CSV and
  :func:`~stripcore.hull.readers.read_hull` (format recognised from the file);
* :mod:`~stripcore.hull.series60` — the Series 60 fractional table format;
* :mod:`~stripcore.hull.embedded` — the embedded Series 60, Wigley and KCS hulls.

``Hull.from_offsets(path, **options)`` is :func:`~stripcore.hull.readers.read_hull`
attached here, so that :mod:`stripcore.hull.hull` imports no reader.
"""
from ..errors import wrap_section_error
from .hull import DEFAULT_G, DEFAULT_RHO, MAX_STATION_POINTS, MAX_STATIONS, Hull, Hydrostatics
from .mass import MassDistribution, mass_distribution
from .offsets import WaterlineOffsets
from .readers import read_hull

# names that were importable from stripcore.hull as a single module (public names are a contract)
from sections import InvalidSectionError, Section, ZeroAreaSectionError  # noqa: E402,F401
from ..errors import OffsetsError  # noqa: E402,F401
from .quadrature import station_positions, trapezoid_weights  # noqa: E402,F401


def _from_offsets(cls, path, **options) -> Hull:
    """Hull from an offsets file: long-format CSV, Series 60 fractional table or TOML case file.

    The format is recognised from the suffix and the content
    (:func:`stripcore.hull.readers.read_hull`).

    Parameters
    ----------
    path : str or path-like
    **options
        Passed to the reader (``length``, ``beam``, ``draft``, ``n_stations``,
        mass options, ``rho``...).
    """
    return read_hull(path, **options)


Hull.from_offsets = classmethod(_from_offsets)

__all__ = ["Hull", "Hydrostatics", "WaterlineOffsets", "MassDistribution", "mass_distribution", "read_hull",
           "wrap_section_error", "DEFAULT_RHO", "DEFAULT_G", "MAX_STATION_POINTS", "MAX_STATIONS"]
