"""Special functions for free-surface potentials (numba kernels).

The only function needed by both the Ursell–Tasai multipoles and the Frank
Green function is

.. math:: g(u) = e^{u} E_1(u),

with :math:`E_1` the exponential integral on its principal branch. On the
negative real axis (the cut) the value from the *upper* side is returned,
:math:`E_1(-x + i0) = -\\mathrm{Ei}(x) - i\\pi` (docs/theory.md §3.3, §4.2), which is
what the section solvers need under the keel, and what ``scipy.special.exp1``
returns for ``complex(-x, +0.0)``.

Evaluation regions (docs/theory.md §4.2):

* power series when :math:`|u|<2`, or when :math:`|u|+\\mathrm{Re}\\,u<8` and
  :math:`|u|\\le 40` (near the negative real axis, where the continued
  fraction converges slowly and the series' cancellation error is damped by
  :math:`|e^u| = e^{\\mathrm{Re}\\,u}`);
* continued fraction (modified Lentz) elsewhere for :math:`|u|\\le 40`;
* asymptotic series for :math:`|u|>40`, truncated at its smallest term.

For :math:`\\mathrm{Im}\\,u<0` conjugate symmetry is used. Accuracy against
``scipy.special.exp1`` is better than 1e-12 (relative to ``max(|g|, 1)``) for
:math:`10^{-5}\\le|u|\\le10^3`, :math:`\\mathrm{Re}\\,u\\le0`; this is a test.
"""
from __future__ import annotations

import numba
import numpy as np

#: Euler's constant (a float so that numba freezes it into the kernels).
EULER_GAMMA = float(np.euler_gamma)


@numba.njit(cache=True)
def _series_sum(u):
    """S(u) = sum_{n>=1} (-u)^n / (n n!) in real arithmetic (the hot loop of g)."""
    tr = 1.0
    ti = 0.0
    sr = 0.0
    si = 0.0
    mr = -u.real
    mi = -u.imag
    n = 1
    while n < 400:
        inv = 1.0 / n
        # term <- term * (-u) / n
        nr = (tr * mr - ti * mi) * inv
        ti = (tr * mi + ti * mr) * inv
        tr = nr
        cr = tr * inv
        ci = ti * inv
        sr += cr
        si += ci
        # stop when the contribution is below round-off of the sum (squared magnitudes)
        if cr * cr + ci * ci < 1e-36 * (sr * sr + si * si + 1.0) and n > 2:
            break
        n += 1
    return complex(sr, si)


@numba.njit(cache=True)
def _series(u):
    # E1(u) = -gamma - ln u - sum_{n>=1} (-u)^n / (n n!)
    return np.exp(u) * (-EULER_GAMMA - np.log(u) - _series_sum(u))


@numba.njit(cache=True)
def _continued_fraction(u):
    # g(u) = 1/(u+1- 1^2/(u+3- 2^2/(u+5- ...))), modified Lentz in real arithmetic.
    tiny = 1e-300
    ur = u.real
    ui = u.imag
    # d = 1/b1, c = inf (Lentz start), f = d
    br = ur + 1.0
    bi = ui
    den = br * br + bi * bi
    dr = br / den
    di = -bi / den
    fr = dr
    fi = di
    cr = 1.0 / tiny
    ci = 0.0
    for k in range(1, 500):
        a = -float(k * k)
        br = ur + (2.0 * k + 1.0)
        # d = 1 / (b + a d)
        xr = br + a * dr
        xi = bi + a * di
        den = xr * xr + xi * xi
        if den < tiny:
            xr = tiny
            xi = 0.0
            den = tiny * tiny
        dr = xr / den
        di = -xi / den
        # c = b + a / c
        den = cr * cr + ci * ci
        if den < tiny:
            cr = tiny
            ci = 0.0
            den = tiny * tiny
        cr_new = br + a * cr / den
        ci = bi - a * ci / den
        cr = cr_new
        # delta = c d ; f *= delta
        er = cr * dr - ci * di
        ei = cr * di + ci * dr
        nr = fr * er - fi * ei
        fi = fr * ei + fi * er
        fr = nr
        if (er - 1.0) * (er - 1.0) + ei * ei < 1e-32:
            break
    return complex(fr, fi)


@numba.njit(cache=True)
def _asymptotic(u):
    term = 1.0 / u
    total = term
    best = abs(term)
    for n in range(1, 60):
        new_term = -term * n / u
        size = abs(new_term)
        if size > best:
            break
        total += new_term
        term = new_term
        best = size
        if size < 1e-17 * abs(total):
            break
    return total


@numba.njit(cache=True)
def exp_e1(u):
    """Return :math:`g(u)=e^{u}E_1(u)` for complex ``u`` (numba kernel).

    Parameters
    ----------
    u : complex
        Argument; any value except 0. On the negative real axis the
        upper-side limit is returned.

    Returns
    -------
    complex
        :math:`e^{u}E_1(u)`, principal branch.
    """
    conjugate = u.imag < 0.0
    if conjugate:
        u = complex(u.real, -u.imag)
    r = abs(u)
    if r < 2.0 or (r + u.real < 8.0 and r <= 40.0):
        value = _series(u)
    elif r <= 40.0:
        value = _continued_fraction(u)
    else:
        value = _asymptotic(u)
    if conjugate:
        value = complex(value.real, -value.imag)
    return value


@numba.njit(cache=True)
def exp_e1_plus_log(u):
    """Return :math:`g(u)+\\ln u`, finite as :math:`u\\to0` (limit :math:`-\\gamma_E`).

    Used for panel integrals whose end points touch the free surface at the
    field point's abscissa (docs/theory.md §4.4).
    """
    if abs(u) < 1e-300:
        return complex(-EULER_GAMMA, 0.0)
    conjugate = u.imag < 0.0
    uu = complex(u.real, -u.imag) if conjugate else u
    if abs(uu) < 2.0:
        # Series form without the cancelling logarithm:
        # e^u(-gamma - ln u - S) + ln u = -e^u(gamma + S) + (1 - e^u) ln u
        eu = np.exp(uu)
        value = -eu * (EULER_GAMMA + _series_sum(uu)) + (1.0 - eu) * np.log(uu)
    else:
        value = exp_e1(uu) + np.log(uu)
    if conjugate:
        value = complex(value.real, -value.imag)
    return value


@numba.njit(cache=True)
def _exp_e1_array(u):
    out = np.empty(u.shape[0], dtype=np.complex128)
    for i in range(u.shape[0]):
        out[i] = exp_e1(u[i])
    return out


def exp_e1_array(u):
    """Vectorised :func:`exp_e1` for an array of complex arguments.

    Parameters
    ----------
    u : array_like of complex
        Arguments (any shape, no zeros).

    Returns
    -------
    numpy.ndarray of complex128
        :math:`e^{u}E_1(u)`, same shape as ``u``.
    """
    arr = np.asarray(u, dtype=np.complex128)
    if np.any(arr == 0):
        raise ValueError("exp_e1_array: e^u E1(u) is singular at u = 0")
    flat = np.ascontiguousarray(arr.ravel())
    return _exp_e1_array(flat).reshape(arr.shape)


__all__ = ["exp_e1", "exp_e1_plus_log", "exp_e1_array", "EULER_GAMMA"]

