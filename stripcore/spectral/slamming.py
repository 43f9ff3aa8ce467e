"""Bow emergence, slamming and deck wetness (Ochi's criteria) from the relative motion at a station.

One physical idea: the relative vertical motion :math:`r(t)` of a station with
respect to the undisturbed wave (``relative_motion`` of the RAO Dataset: ship
up minus wave up) and its velocity :math:`\\dot r(t)` are, in a short-term sea
state, independent zero-mean Gaussian processes with variances
:math:`m_{0r}` [m²] and :math:`m_{0v}=m_{2r}` [m²/s²] (the second encounter
moment of r). Per zero-up-crossing cycle of r (Ochi 1964):

* **bow emergence** (the keel leaves the water, :math:`r>T_x`, draft :math:`T_x` at the station):
  :math:`P_e=\\exp\\left(-\\frac{T_x^2}{2m_{0r}}\\right)`;
* **slamming** (emergence, and re-entry with relative velocity above the threshold
  :math:`v^*`, by default :math:`0.093\\sqrt{gL}`, Ochi's 12 ft/s for a 520 ft ship):
  :math:`P_s=\\exp\\left(-\\frac{T_x^2}{2m_{0r}}-\\frac{v^{*2}}{2m_{0v}}\\right)`;
* **deck wetness** (the wave rises above the deck, :math:`r<-F_x`, freeboard :math:`F_x`):
  :math:`P_w=\\exp\\left(-\\frac{F_x^2}{2m_{0r}}\\right)`.

Rates follow from the zero-up-crossing rate of r, :math:`\\nu_0=\\frac1{2\\pi}\\sqrt{m_{2r}/m_{0r}}`:
events per hour :math:`=3600\\,\\nu_0P`. The slamming rate is Rice's rate of
down-crossings of :math:`T_x` with :math:`|\\dot r|>v^*`:
:math:`\\frac{1}{2\\pi}\\sqrt{m_{0v}/m_{0r}}\\,e^{-T_x^2/2m_{0r}}e^{-v^{*2}/2m_{0v}}`.

References
----------
* Ochi, M.K. (1964) Prediction of occurrence and severity of ship slamming at sea,
  5th Symposium on Naval Hydrodynamics, Bergen, ONR ACR-112, 545–596.
* Ochi, M.K., Motter, L.E. (1973) Prediction of slamming characteristics and hull responses
  for ship design, Trans. SNAME 81, 144–176.
* Lewis, E.V. (ed.) (1989) Principles of Naval Architecture III, SNAME, §8.4.
* Faltinsen, O.M. (1990) Sea Loads on Ships and Offshore Structures, Cambridge U.P., §8.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import SpectralInputError

#: Ochi's threshold-velocity coefficient: v* = 0.093 sqrt(g L).
OCHI_COEFFICIENT = 0.093


def _nonneg(name, v):
    a = np.asarray(v, float)
    if np.any(~np.isfinite(a)) or np.any(a < 0):
        raise SpectralInputError(f"{name} must be finite and >= 0, got {v!r}", "negative")
    return a


def _pos(name, v):
    a = np.asarray(v, float)
    if np.any(~np.isfinite(a)) or np.any(a <= 0):
        raise SpectralInputError(f"{name} must be finite and > 0, got {v!r}", "not-positive")
    return a


def _per_cycle(exponent_terms, m0s):
    """:math:`\\exp(-\\sum_i c_i^2/(2m_i))` for pairs ``(c_i, m_i)``; 0 where an :math:`m_i` is 0 with
    :math:`c_i>0` (a zero-variance motion never reaches a positive level), 1 where :math:`c_i=m_i=0`."""
    total = 0.0
    reached = True
    for c, m in zip(exponent_terms, m0s):
        c, m = np.broadcast_arrays(c, m)
        zero = m == 0
        total = total + np.where(zero, 0.0, c ** 2 / (2 * np.where(zero, 1.0, m)))
        reached = reached & ~(zero & (c > 0))
    p = np.where(reached, np.exp(-total), 0.0)
    return p[()] if p.ndim == 0 else p


def ochi_threshold_velocity(length, g=9.81, coefficient=OCHI_COEFFICIENT):
    """Ochi's threshold relative velocity for slamming :math:`v^*=0.093\\sqrt{gL}` [m/s].

    Parameters
    ----------
    length : float
        Ship length L [m].
    g : float
        Gravity [m/s²].
    coefficient : float, default 0.093
        Froude-scaled coefficient (12 ft/s at L = 520 ft; Ochi 1964).
    """
    return float(coefficient) * np.sqrt(float(g) * float(_pos("length", length)))


def emergence_probability(m0_r, draft):
    """Probability of bow emergence per cycle :math:`\\exp(-T_x^2/(2m_{0r}))` [-] (Ochi 1964).

    Parameters
    ----------
    m0_r : float or array
        Variance of the relative motion at the station [m²], >= 0 (0: no motion, probability 0
        for a positive draft).
    draft : float or array
        Draft of the station (keel below the still waterline) [m], >= 0.
    """
    return _per_cycle([_nonneg("draft", draft)], [_nonneg("m0_r", m0_r)])


def slamming_probability(m0_r, m0_v, draft, threshold_velocity):
    """Probability of slamming per cycle [-] (Ochi 1964).

    .. math:: P_s=\\exp\\left(-\\frac{T_x^2}{2m_{0r}}-\\frac{v^{*2}}{2m_{0v}}\\right)

    Parameters
    ----------
    m0_r : float or array
        Variance of the relative motion [m²].
    m0_v : float or array
        Variance of the relative velocity [m²/s²] (= encounter m2 of the relative motion).
    draft : float or array
        Station draft [m].
    threshold_velocity : float or array
        :math:`v^*` [m/s] (:func:`ochi_threshold_velocity`).
    """
    T = _nonneg("draft", draft)
    v = _nonneg("threshold_velocity", threshold_velocity)
    return _per_cycle([T, v], [_nonneg("m0_r", m0_r), _nonneg("m0_v", m0_v)])


def deck_wetness_probability(m0_r, freeboard):
    """Probability of deck wetness per cycle :math:`\\exp(-F_x^2/(2m_{0r}))` [-] (Ochi 1964).

    Parameters
    ----------
    m0_r : float or array
        Variance of the relative motion [m²].
    freeboard : float or array
        Freeboard at the station (deck above the still waterline) [m], >= 0.
    """
    return _per_cycle([_nonneg("freeboard", freeboard)], [_nonneg("m0_r", m0_r)])


def events_per_hour(probability_per_cycle, m0_r, m2_r):
    """Expected number of events per hour :math:`3600\\,\\nu_0P`, :math:`\\nu_0=\\frac{1}{2\\pi}\\sqrt{m_{2r}/m_{0r}}` [1/h] (Rice 1944).

    0 where :math:`m_{0r}=0` (a motion with zero variance has no cycles).
    """
    m0, m2 = np.broadcast_arrays(_nonneg("m0_r", m0_r), _nonneg("m2_r", m2_r))
    ok = (m0 > 0) & (m2 > 0)
    r = np.zeros(m0.shape)
    np.divide(m2, m0, out=r, where=ok)
    out = 3600.0 * np.sqrt(r) / (2 * np.pi) * np.asarray(probability_per_cycle, float)
    return out[()] if np.ndim(out) == 0 else out


def slamming_statistics(spectra, x, draft, freeboard, *, length=None, threshold_velocity=None, g=None,
                        x_tolerance=1e-6):
    """Emergence, slamming and deck-wetness probabilities per cycle and per hour at a station.

    Parameters
    ----------
    spectra : xarray.Dataset
        Output of :func:`stripcore.spectral.response.response_spectra` or
        :func:`stripcore.spectral.response.short_crested`, with ``relative_motion_moments``
        (and ``relative_velocity_moments`` if available; otherwise the relative-velocity
        variance is the encounter m2 of the relative motion).
    x : float
        Station [m, midship axes, + forward]; must be one of the Dataset's x
        (within ``x_tolerance``).
    draft : float
        Draft of the station [m].
    freeboard : float
        Freeboard of the station [m].
    length : float, optional
        Ship length for :func:`ochi_threshold_velocity` (default the ``length`` attribute).
    threshold_velocity : float, optional
        :math:`v^*` [m/s]; default :math:`0.093\\sqrt{gL}`.
    g : float, optional
        Gravity (default the ``g`` attribute or 9.81).

    Returns
    -------
    xarray.Dataset
        ``emergence_probability``, ``slamming_probability``,
        ``deck_wetness_probability`` (per cycle), the same ``*_per_hour``,
        ``relative_motion_rms`` [m], ``relative_velocity_rms`` [m/s],
        ``cycles_per_hour``; attributes x, draft, freeboard, threshold velocity.

    References
    ----------
    Ochi (1964); Ochi & Motter (1973); Lewis (1989) PNA III §8.4.
    """
    if "relative_motion_moments" not in spectra:
        raise SpectralInputError("no relative_motion_moments: the RAO Dataset needs relative_motion(x)",
                                 "no-relative-motion")
    rm = spectra["relative_motion_moments"]
    if "x" not in rm.dims:
        raise SpectralInputError("relative_motion has no 'x' dimension", "no-x")
    xs = np.asarray(rm.x, float)
    for name, v in (("x", x), ("draft", draft), ("freeboard", freeboard)):
        if not np.isfinite(float(v)):
            raise SpectralInputError(f"{name} = {float(v):g} m must be finite", "not-finite")
    i = int(np.argmin(np.abs(xs - float(x))))
    if abs(xs[i] - float(x)) > x_tolerance:
        raise SpectralInputError(f"x = {float(x):g} m is not an output position of the RAO Dataset (nearest {float(xs[i]):g} m); "
                                 "compute the RAOs with x=[...] including the station", "x-not-available")
    g = float(spectra.attrs.get("g", 9.81) if g is None else g)
    if threshold_velocity is None:
        L = length if length is not None else spectra.attrs.get("length")
        if L is None:
            raise SpectralInputError("give length (or threshold_velocity): no 'length' attribute", "no-length")
        threshold_velocity = ochi_threshold_velocity(L, g)
    m0r = rm.sel(order=0).isel(x=i, drop=True).drop_vars("order")
    m2r = rm.sel(order=2).isel(x=i, drop=True).drop_vars("order")
    if "relative_velocity_moments" in spectra:
        m0v = spectra["relative_velocity_moments"].sel(order=0).isel(x=i, drop=True).drop_vars("order")
    else:
        m0v = m2r
    pe = xr.apply_ufunc(emergence_probability, m0r, draft)
    ps = xr.apply_ufunc(slamming_probability, m0r, m0v, draft, threshold_velocity)
    pw = xr.apply_ufunc(deck_wetness_probability, m0r, freeboard)
    cph = xr.apply_ufunc(events_per_hour, 1.0, m0r, m2r)
    out = xr.Dataset({
        "emergence_probability": pe, "slamming_probability": ps, "deck_wetness_probability": pw,
        "emergence_per_hour": pe * cph, "slamming_per_hour": ps * cph, "deck_wetness_per_hour": pw * cph,
        "relative_motion_rms": np.sqrt(m0r), "relative_velocity_rms": np.sqrt(m0v), "cycles_per_hour": cph,
    })
    for k in ("emergence_probability", "slamming_probability", "deck_wetness_probability"):
        out[k].attrs = {"units": "1", "long_name": k.replace("_", " ") + " per cycle (Ochi 1964)"}
        out[k.replace("probability", "per_hour")].attrs = {"units": "1/h"}
    out["relative_motion_rms"].attrs = {"units": "m"}
    out["relative_velocity_rms"].attrs = {"units": "m/s"}
    out["cycles_per_hour"].attrs = {"units": "1/h"}
    out.attrs = {"x": float(xs[i]), "draft": float(draft), "freeboard": float(freeboard),
                 "threshold_velocity": float(threshold_velocity), "crest": spectra.attrs.get("crest", "")}
    return out


__all__ = ["ochi_threshold_velocity", "emergence_probability", "slamming_probability",
           "deck_wetness_probability", "events_per_hour", "slamming_statistics", "OCHI_COEFFICIENT"]
