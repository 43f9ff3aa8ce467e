"""Irregular seas: wave spectra, response spectra, short-term and long-term statistics of RAO Datasets.

Everything here takes the RAO Dataset of :func:`stripcore.rao` (or arrays) and
sea states; nothing here computes hydrodynamics.

Modules
-------
* :mod:`~stripcore.spectral.spectra` — wave spectra (Pierson–Moskowitz family,
  JONSWAP), directional spreading, characteristic-period conversions;
* :mod:`~stripcore.spectral.response` — response spectra, encounter frequency,
  short-crested seas;
* :mod:`~stripcore.spectral.statistics` — short-term statistics of a Gaussian
  response (spectral moments, significant and extreme amplitudes);
* :mod:`~stripcore.spectral.slamming` — Ochi's bow emergence, slamming and
  deck wetness from the relative motion;
* :mod:`~stripcore.spectral.longterm` — scatter diagrams, operational profiles,
  long-term exceedance and extremes;
* :mod:`~stripcore.spectral.wavespectra_interop` — converters to and from the
  optional ``wavespectra`` package.
"""
import importlib

#: The modules of the package, loaded on first use (``stripcore.spectral.spectra`` or ``from
#: stripcore.spectral import spectra``): importing one of them does not load the others.
MODULES = ("spectra", "response", "statistics", "slamming", "longterm", "wavespectra_interop")


def __getattr__(name):
    """The modules of :data:`MODULES` on first use."""
    if name in MODULES:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(MODULES))


__all__ = ["spectra", "response", "statistics", "slamming", "longterm", "wavespectra_interop"]
