"""Incident-wave kinematics for strip theory (docs/theory.md §5.1–5.2).

Deep water throughout (``depth=None``); a finite depth uses the linear
dispersion relation :math:`\\omega^2=gk\\tanh kh` for the wave number (the
Smith factor and the section coefficients stay deep-water, which is the
strip-theory approximation for moderate depths).

Conventions (docs/conventions.md): ``wave_direction`` :math:`\\mu` is the direction of
propagation relative to the ship's +x axis [rad]; :math:`\\mu=\\pi` head seas,
0 following, :math:`\\pi/2` beam seas from starboard.
"""
from __future__ import annotations

import numpy as np
from scipy.optimize import brentq


def wavenumber(omega, g=9.81, depth=None):
    """Wave number :math:`k` [rad/m] of waves of radian frequency ``omega`` [rad/s].

    Deep water: :math:`k=\\omega^2/g`. Finite depth :math:`h`: root of
    :math:`\\omega^2=gk\\tanh kh` (Brent, relative tolerance 1e-14).
    """
    omega = np.asarray(omega, dtype=float)
    if depth is None or np.isinf(depth):
        return omega ** 2 / g
    h = float(depth)
    if not h > 0:
        raise ValueError(f"wavenumber: depth must be positive, got {depth!r}")
    out = np.empty_like(omega)
    for i, w in np.ndenumerate(omega):
        k0 = w * w / g
        if k0 * h > 20:
            out[i] = k0
        else:
            out[i] = brentq(lambda k: g * k * np.tanh(k * h) - w * w, 1e-12, max(k0 / np.tanh(k0 * h) * 2, w / np.sqrt(g * h) * 2 + 1e-9),
                            xtol=1e-300, rtol=1e-14)
    return out


def encounter_frequency(omega, wave_direction, forward_speed, g=9.81, depth=None):
    """Signed encounter frequency :math:`\\omega_e=\\omega-kU\\cos\\mu` [rad/s] (docs/theory.md §5.1).

    Broadcasts its arguments. :math:`\\omega_e` may be zero or negative in
    following and quartering seas; the engine keeps the sign (exact, the
    result is the complex conjugate of the :math:`e^{i|\\omega_e|t}` amplitude)
    and evaluates the section coefficients at :math:`|\\omega_e|`.
    """
    k = wavenumber(omega, g, depth)
    return np.asarray(omega, float) - k * np.asarray(forward_speed, float) * np.cos(wave_direction)


def smith_factor(k, smith_depth):
    """Smith correction :math:`e^{-kd^*}` with :math:`d^*=A/B=\\sigma T` [m] (docs/theory.md §5.2)."""
    return np.exp(-np.asarray(k, float) * np.asarray(smith_depth, float))


def breadth_factor(k, half_breadth, wave_direction):
    """Oblique-wave breadth factor :math:`C_e=\\sin(ky_w\\sin\\mu)/(ky_w\\sin\\mu)` (docs/theory.md §5.2).

    The waterline average of :math:`\\cos(ky\\sin\\mu)` over :math:`-y_w\\le y\\le y_w`;
    :math:`C_e=1` when :math:`\\sin\\mu=0` or :math:`y_w=0`. Exact for the heave
    Froude–Krylov force of a wall-sided section.
    """
    arg = np.asarray(k, float) * np.asarray(half_breadth, float) * np.sin(wave_direction)
    return np.sinc(arg / np.pi)


def wavelength(omega, g=9.81, depth=None):
    """Wavelength :math:`\\lambda=2\\pi/k` [m]."""
    return 2.0 * np.pi / wavenumber(omega, g, depth)


def omega_from_wavelength(wavelength_, g=9.81, depth=None):
    """Radian frequency [rad/s] of waves of length ``wavelength_`` [m] (inverse of :func:`wavelength`)."""
    k = 2.0 * np.pi / np.asarray(wavelength_, float)
    if depth is None or np.isinf(depth):
        return np.sqrt(g * k)
    return np.sqrt(g * k * np.tanh(k * float(depth)))


def froude_number(forward_speed, length, g=9.81):
    """:math:`F_n=U/\\sqrt{gL}`."""
    return np.asarray(forward_speed, float) / np.sqrt(g * length)


def speed_from_froude(froude, length, g=9.81):
    """:math:`U=F_n\\sqrt{gL}` [m/s]."""
    return np.asarray(froude, float) * np.sqrt(g * length)


__all__ = ["wavenumber", "encounter_frequency", "smith_factor", "breadth_factor", "wavelength",
           "omega_from_wavelength", "froude_number", "speed_from_froude"]
