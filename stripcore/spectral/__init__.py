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
from . import longterm, response, slamming, spectra, statistics, wavespectra_interop

__all__ = ["spectra", "response", "statistics", "slamming", "longterm", "wavespectra_interop"]
