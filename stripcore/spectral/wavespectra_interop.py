"""Converters between stripcore wave spectra and the ``wavespectra`` package (optional dependency).

stripcore: radian frequency :math:`\\omega` [rad/s], direction of *propagation*
:math:`\\mu` relative to the ship's +x axis [rad] (counter-clockwise seen from
above, z up; :math:`\\pi` head seas), densities :math:`S(\\omega)` [m² s/rad] and
:math:`E(\\omega,\\mu)` [m² s/rad²].

wavespectra: ``efth`` with frequency ``freq`` [Hz] and direction ``dir`` [deg],
the nautical direction the waves come *from* (clockwise from north), density
[m²/Hz/deg] (or [m²/Hz] for a 1-D spectrum).

With the ship heading :math:`\\psi` [deg, nautical, clockwise from north] the
waves propagating at :math:`\\mu` relative to the ship travel towards the nautical
direction :math:`\\psi-\\mu^\\circ` and so come from

.. math:: \\theta_{from}=(\\psi-\\mu^\\circ+180)\\bmod360,\\qquad
          E_{ws}(f,\\theta)=E(\\omega,\\mu)\\,2\\pi\\,\\frac{\\pi}{180},\\quad f=\\omega/2\\pi,

so :math:`\\iint E_{ws}\\,df\\,d\\theta=\\iint E\\,d\\omega\\,d\\mu`. Head seas (:math:`\\mu=\\pi`) come from
the ship's heading; beam seas from starboard (:math:`\\mu=\\pi/2`) from :math:`\\psi+90°`.

References
----------
wavespectra documentation, https://wavespectra.readthedocs.io (conventions: "dir" coming-from,
nautical; "efth" m²/Hz/deg). docs/conventions.md (stripcore conventions).
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import SpectralInputError

HZ_PER_RAD_S = 1.0 / (2 * np.pi)


def have_wavespectra() -> bool:
    """True when the ``wavespectra`` package can be imported (its ``.spec`` accessor registered).

    References
    ----------
    wavespectra documentation, https://wavespectra.readthedocs.io.
    """
    try:
        import wavespectra  # noqa: F401
    except Exception:
        return False
    return True


def _require():
    if not have_wavespectra():
        raise ImportError("wavespectra is not installed: pip install wavespectra")


def to_wavespectra(spectrum: xr.DataArray, ship_heading=0.0) -> xr.DataArray:
    """Convert a stripcore spectrum to a wavespectra ``efth`` DataArray.

    Parameters
    ----------
    spectrum : xarray.DataArray
        Dims ``omega`` [rad/s] (1-D, m² s/rad) or (``omega``, ``wave_direction`` [rad]) (m² s/rad²).
    ship_heading : float, default 0
        Ship heading ψ [deg, nautical] (module docstring).

    Returns
    -------
    xarray.DataArray
        ``efth`` on ``freq`` [Hz] (and ``dir`` [deg coming-from, sorted ascending]),
        [m²/Hz] or [m²/Hz/deg]. The conversion is exact (pointwise Jacobians 2π and π/180).
        Importing wavespectra is needed only for its ``.spec`` accessor; the conversion
        itself does not call it.

    References
    ----------
    wavespectra documentation (efth [m2/Hz/deg], freq [Hz], dir coming-from [deg]).
    """
    if "omega" not in spectrum.dims:
        raise SpectralInputError("spectrum needs an 'omega' dimension [rad/s]", "missing-omega")
    w = np.asarray(spectrum.omega, float)
    freq = w * HZ_PER_RAD_S
    if "wave_direction" not in spectrum.dims:
        data = spectrum.transpose("omega", ...).values * 2 * np.pi
        out = xr.DataArray(data, dims=("freq",) + spectrum.transpose("omega", ...).dims[1:],
                           coords={"freq": ("freq", freq, {"units": "Hz", "standard_name": "sea_surface_wave_frequency"})},
                           name="efth", attrs={"units": "m2/Hz", "standard_name": "sea_surface_wave_variance_spectral_density"})
        return out
    mu = np.asarray(spectrum.wave_direction, float)
    theta = (float(ship_heading) - np.degrees(mu) + 180.0) % 360.0
    order = np.argsort(theta)
    data = spectrum.transpose("omega", "wave_direction", ...).values * 2 * np.pi * np.pi / 180.0
    out = xr.DataArray(data[:, order], dims=("freq", "dir") + spectrum.transpose("omega", "wave_direction", ...).dims[2:],
                       coords={"freq": ("freq", freq, {"units": "Hz", "standard_name": "sea_surface_wave_frequency"}),
                               "dir": ("dir", theta[order], {"units": "degree",
                                                             "standard_name": "sea_surface_wave_from_direction"})},
                       name="efth", attrs={"units": "m2/Hz/degree",
                                           "standard_name": "sea_surface_wave_directional_variance_spectral_density",
                                           "ship_heading": float(ship_heading)})
    return out


def from_wavespectra(efth: xr.DataArray, ship_heading=0.0) -> xr.DataArray:
    """Convert a wavespectra ``efth`` DataArray to a stripcore spectrum (inverse of :func:`to_wavespectra`).

    Parameters
    ----------
    efth : xarray.DataArray
        Dims ``freq`` [Hz] [, ``dir`` deg coming-from, nautical]; [m²/Hz] or [m²/Hz/deg].
    ship_heading : float, default 0
        Ship heading ψ [deg, nautical].

    Returns
    -------
    xarray.DataArray
        On ``omega`` [rad/s] (and ``wave_direction`` [rad] in :math:`[0,2\\pi)`, sorted):
        [m² s/rad] or [m² s/rad²].

    References
    ----------
    wavespectra documentation (efth [m2/Hz/deg], freq [Hz], dir coming-from [deg]).
    """
    if "freq" not in efth.dims:
        raise SpectralInputError("efth needs a 'freq' dimension [Hz]", "missing-freq")
    f = np.asarray(efth.freq, float)
    omega = 2 * np.pi * f
    if "dir" not in efth.dims:
        v = efth.transpose("freq", ...)
        return xr.DataArray(v.values / (2 * np.pi), dims=("omega",) + v.dims[1:],
                            coords={"omega": ("omega", omega, {"units": "rad/s"})}, name="wave_spectrum",
                            attrs={"units": "m2 s/rad", "source": "wavespectra"})
    th = np.asarray(efth.dir, float)
    mu = np.radians((float(ship_heading) - th + 180.0) % 360.0) % (2 * np.pi)
    order = np.argsort(mu)
    v = efth.transpose("freq", "dir", ...)
    data = v.values[:, order] / (2 * np.pi * np.pi / 180.0)
    return xr.DataArray(data, dims=("omega", "wave_direction") + v.dims[2:],
                        coords={"omega": ("omega", omega, {"units": "rad/s"}),
                                "wave_direction": ("wave_direction", mu[order], {"units": "rad"})},
                        name="directional_spectrum", attrs={"units": "m2 s/rad2", "source": "wavespectra"})


def hs_wavespectra(efth: xr.DataArray, tail=False) -> float:
    """Significant wave height [m] computed by wavespectra (``efth.spec.hs(tail=...)``); needs wavespectra.

    References
    ----------
    wavespectra documentation (SpecArray.hs).
    """
    _require()
    return float(efth.spec.hs(tail=tail))


__all__ = ["have_wavespectra", "to_wavespectra", "from_wavespectra", "hs_wavespectra"]
