"""The one longitudinal quadrature of the engine: the trapezoid rule on the stations.

docs/theory.md §5.10 asks for the **same** quadrature for the coefficients, the
excitation, the mass data and the loads; with it the loads close to round-off
at the bow (§5.7, check 11). Everything in :mod:`stripcore` integrates along
the hull with the functions of this module.

For a cut :math:`x_1` between stations :math:`x_j \\le x_1 < x_{j+1}` the
integrals run over the stations up to :math:`x_j` plus the partial segment
:math:`[x_j, x_1]`, whose integrand value at :math:`x_1` is the linear
interpolate of the station values. At :math:`x_1 = x_F` this is exactly the
full trapezoid rule, which is what makes the closure exact.
"""
from __future__ import annotations

import numpy as np


def trapezoid_weights(x) -> np.ndarray:
    """Weights :math:`w_i` with :math:`\\int f\\,dx \\approx \\sum_i w_i f_i` (trapezoid rule).

    Parameters
    ----------
    x : array_like, shape (n,)
        Strictly increasing station positions [m].

    Returns
    -------
    ndarray, shape (n,)
        :math:`w_0=h_0/2`, :math:`w_i=(h_{i-1}+h_i)/2`, :math:`w_{n-1}=h_{n-2}/2` [m].
    """
    x = np.asarray(x, dtype=float)
    h = np.diff(x)
    w = np.zeros_like(x)
    w[:-1] += 0.5 * h
    w[1:] += 0.5 * h
    return w


def integrate(f, x) -> np.ndarray:
    """Trapezoid integral of station values ``f`` (last axis = stations) over the hull."""
    return np.asarray(f) @ trapezoid_weights(x)


def cut_integrals(f, x, cuts):
    """Integrals :math:`\\int_{x_A}^{x_1} f\\,dx` and :math:`\\int_{x_A}^{x_1} f\\,(x_1-x)\\,dx` at each cut.

    Parameters
    ----------
    f : ndarray, shape (..., n)
        Integrand at the stations (last axis).
    x : ndarray, shape (n,)
        Station positions [m], increasing.
    cuts : ndarray, shape (m,)
        Cut positions :math:`x_1` with :math:`x_A \\le x_1 \\le x_F` [m].

    Returns
    -------
    I0, I1 : ndarray, shape (..., m)
        Zeroth and first moment (about the cut) of ``f`` over :math:`[x_A, x_1]`,
        trapezoid rule on the stations plus the partial segment (module docstring).
    value_at_cut : ndarray, shape (..., m)
        Linear interpolate of ``f`` at the cuts.
    """
    f = np.asarray(f)
    x = np.asarray(x, dtype=float)
    cuts = np.asarray(cuts, dtype=float)
    h = np.diff(x)
    seg0 = 0.5 * h * (f[..., :-1] + f[..., 1:])
    xf = f * x
    seg1 = 0.5 * h * (xf[..., :-1] + xf[..., 1:])
    zeros = np.zeros(f.shape[:-1] + (1,), dtype=np.result_type(f, float))
    c0 = np.concatenate([zeros, np.cumsum(seg0, axis=-1)], axis=-1)   # int_xA^xi f
    c1 = np.concatenate([zeros, np.cumsum(seg1, axis=-1)], axis=-1)   # int_xA^xi x f
    j = np.clip(np.searchsorted(x, cuts, side="right") - 1, 0, x.size - 1)
    at_end = j == x.size - 1
    jn = np.minimum(j + 1, x.size - 1)
    t = np.where(at_end, 0.0, (cuts - x[j]) / np.where(at_end, 1.0, x[jn] - x[j]))
    fj = f[..., j]
    fc = fj + t * (f[..., jn] - fj)
    d = cuts - x[j]
    I0 = c0[..., j] + 0.5 * d * (fj + fc)
    I1 = cuts * c0[..., j] - c1[..., j] + 0.5 * d * d * fj
    return I0, I1, fc


def station_positions(n: int, x_aft: float, x_fwd: float, clustering: float = 0.5) -> np.ndarray:
    """Station positions denser toward the ends of the hull.

    .. math:: x(t) = \\bar x + \\tfrac{\\ell}{2}\\big[(1-\\alpha)\\,t + \\alpha\\sin(\\pi t/2)\\big],
              \\quad t\\in[-1,1]\\ \\text{equally spaced},

    with :math:`\\bar x` the middle and :math:`\\ell` the extent of the hull.
    :math:`\\alpha=0` gives equal spacing; at :math:`\\alpha=0.5` the end spacing is
    half the midship spacing.

    Parameters
    ----------
    n : int
        Number of stations (>= 3).
    x_aft, x_fwd : float
        Ends of the hull [m], ``x_aft < x_fwd``.
    clustering : float, default 0.5
        :math:`\\alpha \\in [0, 1)`.
    """
    if int(n) != n or n < 3:
        raise ValueError(f"station_positions: n must be an integer >= 3, got {n!r}")
    if not (0.0 <= clustering < 1.0):
        raise ValueError(f"station_positions: clustering must be in [0, 1), got {clustering!r}")
    if not x_fwd > x_aft:
        raise ValueError(f"station_positions: need x_aft < x_fwd, got {x_aft!r}, {x_fwd!r}")
    t = np.linspace(-1.0, 1.0, int(n))
    s = (1.0 - clustering) * t + clustering * np.sin(0.5 * np.pi * t)
    x = 0.5 * (x_aft + x_fwd) + 0.5 * (x_fwd - x_aft) * s
    x[0], x[-1] = x_aft, x_fwd
    return x


__all__ = ["trapezoid_weights", "integrate", "cut_integrals", "station_positions"]
