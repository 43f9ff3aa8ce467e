"""Files: result Datasets as netCDF, TOML case files, and the hull of any hull file.

Modules
-------
* :mod:`~stripcore.io.netcdf` — :func:`write` and :func:`read` (complex-safe,
  exact, checksummed, atomic netCDF4; one-line errors for damaged files and
  file-system faults), :func:`to_capytaine` (Capytaine's time convention) and
  the atomic writer :func:`~stripcore.io.netcdf.atomic_output`;
* :mod:`~stripcore.io.case` — TOML case files (:func:`~stripcore.io.case.read_case`:
  hull, masses, speeds, headings, frequencies, cuts, options, outputs) and
  :func:`load_hull` (the hull of a case file or an offsets file).
"""
from .case import Case, load_hull, read_case
from .netcdf import COMPLEX_DIM, atomic_output, check_output_path, read, to_capytaine, write

__all__ = ["write", "read", "to_capytaine", "COMPLEX_DIM", "load_hull", "read_case", "Case", "atomic_output",
           "check_output_path"]
