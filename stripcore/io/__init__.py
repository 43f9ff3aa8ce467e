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
import importlib

from .netcdf import COMPLEX_DIM, atomic_output, check_output_path, read, to_capytaine, write

#: Names of :mod:`~stripcore.io.case`, loaded on first use: the netCDF functions (``stripcore stats``)
#: need neither the case files nor the strip-theory modules that the case files check against.
CASE_NAMES = ("Case", "load_hull", "read_case")


def __getattr__(name):
    """:data:`CASE_NAMES` (and the module ``case``) on first use."""
    if name in CASE_NAMES or name == "case":
        module = importlib.import_module(f"{__name__}.case")
        return module if name == "case" else getattr(module, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(CASE_NAMES) | {"case"})

__all__ = ["write", "read", "to_capytaine", "COMPLEX_DIM", "load_hull", "read_case", "Case", "atomic_output",
           "check_output_path"]
