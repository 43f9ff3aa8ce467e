"""2-D deep-water free-surface Green function and its closed-form panel integrals.

docs/theory.md §4.1–4.4. Field point :math:`p=y+iz` and source point :math:`q`,
both in :math:`z\\le0`, :math:`X=y-y'`, :math:`Y=z+z'`, :math:`r=|p-q|`,
:math:`r_1=|p-\\bar q|`, :math:`K=\\omega^2/g`, time factor :math:`e^{+i\\omega t}`:

.. math::
    G(p,q)=\\ln\\frac{r}{r_1}-2\\,\\mathrm{Re}\\,g(u)+2\\pi i\\,e^{K(Y-i|X|)},\\qquad
    u=-iK(p-\\bar q)=K(Y-iX),\\qquad g(u)=e^uE_1(u).

:math:`G` is symmetric, satisfies :math:`KG-\\partial_zG=0` on :math:`z=0`
(away from the source) and radiates outgoing waves
:math:`2\\pi i\\,e^{KY}e^{-iK|X|}`. Its :math:`K\\to\\infty` limit
:math:`\\ln(r/r_1)` is :func:`rankine_panel_integrals` with the image panel.

Panel integrals (straight panel :math:`p_a\\to p_b`, length :math:`L`,
direction :math:`e`): the Rankine logarithms in the panel's local frame, the
:math:`g`-part from the primitive :math:`\\int g\\,du=g(u)+\\ln u` and the wave
part from :math:`\\int e^u du=e^u`. The panel is first split at the field
point's abscissa :math:`y'=y` so that :math:`u` does not cross the branch cut
(the negative real axis, :math:`X=0`) on a sub-panel; a sub-panel lying on the
cut (a vertical panel at :math:`X=0`) uses the one-sided values of the side
:math:`X>0` consistently in the :math:`g`-part and in the wave part (docs/theory.md §4.4).

Two evaluations of :math:`g` are provided: the reference
:func:`sections.special.exp_e1` (series / continued fraction / asymptotic),
used by the scalar functions of this module, and
:func:`g_fast`, a table of Taylor expansions of :math:`g` about the nodes of a
log-polar grid whose coefficients are generated from :math:`g` at the nodes
(:func:`scipy.special.exp1`, which agrees with ``exp_e1`` there within 1.5e-13) by
the exact recursion :math:`g^{(n)}=g^{(n-1)}+(-1)^n(n-1)!/u^n` (from
:math:`g'=g-1/u`), used by the Frank solver's per-frequency assembly
(agreement with ``scipy.special.exp1`` within 1e-12 over
1e-5 <= |u| <= 1e3; a test);
:func:`g_table_row` evaluates a whole row of arguments with the same
operations, vectorised. The cost of each is in docs/benchmarks.md "Current figures".
This is docs/theory.md §4.2's "Newman-style alternative" in its simplest form.
"""
from __future__ import annotations

import math

import numba
import numpy as np

from .special import EULER_GAMMA, exp_e1, exp_e1_plus_log

TWO_PI = 2.0 * np.pi

# ---------------------------------------------------------------------------------------------
# Fast g(u): series near 0, log-polar Taylor table, asymptotic series far out
# ---------------------------------------------------------------------------------------------
#: |u| below which the power series of E1 is used directly.
FAST_R0 = 1e-8
#: |u| above which the asymptotic series is used.
FAST_R1 = 50.0
_N_RHO = 360
_N_THETA = 27
_N_TAYLOR = 10
_LOG_R0 = math.log(FAST_R0)
_LOG_R1 = math.log(FAST_R1)
_D_RHO = (_LOG_R1 - _LOG_R0) / _N_RHO
_D_THETA = 0.5 * math.pi / _N_THETA
#: ln of the range of |u| covered by :func:`g_table`.
TABLE_LOG_RANGE = (_LOG_R0, _LOG_R1)
_INV_D_RHO = 1.0 / _D_RHO
_INV_D_THETA = 1.0 / _D_THETA
_HALF_PI = 0.5 * math.pi
_N_SERIES = 16
_N_ASYMPTOTIC = 18


def _build_table(n_rho, n_theta, n_taylor, r0, d_rho, d_theta):
    """Centres and Taylor coefficients :math:`t_n=g^{(n)}(c)/n!` of the log-polar table.

    :math:`t_0=e^cE_1(c)` from :func:`scipy.special.exp1` (the reference of the
    accuracy tests; agrees with :func:`sections.special.exp_e1` within 1.5e-13
    at the centres), then the exact recursion :math:`t_n=t_{n-1}/n+(-1)^n/(nc^n)`
    from :math:`g'=g-1/u`. numpy at import: a numba version cost 1.4 s of
    compilation in a fresh environment.
    """
    from scipy.special import exp1

    rad = r0 * np.exp((np.arange(n_rho) + 0.5) * d_rho)
    th = 0.5 * np.pi + (np.arange(n_theta) + 0.5) * d_theta
    centres = rad[:, None] * np.exp(1j * th)[None, :]
    coef = np.empty((n_rho, n_theta, n_taylor), dtype=np.complex128)
    t = np.exp(centres) * exp1(centres)
    coef[..., 0] = t
    cinv = 1.0 / centres
    cpow = np.ones_like(centres)
    sign = -1.0
    for n in range(1, n_taylor):
        cpow = cpow * cinv
        t = t / n + sign * cpow / n
        coef[..., n] = t
        sign = -sign
    return np.ascontiguousarray(centres), coef


_TABLE_CENTRES, _TABLE_COEF = _build_table(_N_RHO, _N_THETA, _N_TAYLOR, FAST_R0, _D_RHO, _D_THETA)
_SERIES_COEF = np.array([(-1.0) ** n / (n * math.factorial(n)) for n in range(1, _N_SERIES + 1)])
_ASYMPTOTIC_COEF = np.array([(-1.0) ** n * math.factorial(n) for n in range(_N_ASYMPTOTIC)], dtype=float)


def fast_table():
    """Return the tuple of arrays that :func:`g_fast` needs (build once, pass to kernels)."""
    return (_TABLE_CENTRES, _TABLE_COEF, _SERIES_COEF, _ASYMPTOTIC_COEF)


# Split real / imaginary copies of the table, cell index a * _N_THETA + b, for g_table_row. They are
# module globals on purpose: numba freezes them into the compiled code as read-only constants, and
# only then can LLVM prove that the table loads do not alias the output stores and vectorise the
# Horner loop with gather loads (with the table passed as an argument the loop stays scalar).
_TAB_CR = np.ascontiguousarray(_TABLE_COEF.real.reshape(_N_RHO * _N_THETA, _N_TAYLOR))
_TAB_CI = np.ascontiguousarray(_TABLE_COEF.imag.reshape(_N_RHO * _N_THETA, _N_TAYLOR))
_TAB_C0R = np.ascontiguousarray(_TABLE_CENTRES.real.ravel())
_TAB_C0I = np.ascontiguousarray(_TABLE_CENTRES.imag.ravel())


@numba.njit(cache=True)
def _g_small(uu, lu, ee, series):
    # E1 = -gamma - ln u - S(u): g + ln u = e^u(-gamma - S) + (1 - e^u) ln u
    s = complex(0.0, 0.0)
    for n in range(_N_SERIES - 1, -1, -1):
        s = (s + series[n]) * uu
    if uu.real == 0.0 and uu.imag == 0.0:
        return complex(0.0, 0.0), complex(-EULER_GAMMA, 0.0)
    gpl = -ee * (EULER_GAMMA + s) + (1.0 - ee) * lu
    return gpl - lu, gpl


@numba.njit(cache=True)
def _g_large(uu, lu, asym):
    w = 1.0 / uu
    s = complex(0.0, 0.0)
    for n in range(_N_ASYMPTOTIC - 1, -1, -1):
        s = s * w + asym[n]
    gv = s * w
    return gv, gv + lu


@numba.njit(cache=True)
def g_table(u, log_u, centres, coef):
    """:func:`g_fast` without the range checks: valid only for :math:`10^{-8}\\le|u|<50`.

    For hot loops that have checked the range of a whole batch of arguments
    (the branch-free path is about twice as fast).
    """
    lower = log_u.imag < 0.0
    uu = complex(u.real, abs(u.imag))
    lu = complex(log_u.real, abs(log_u.imag))
    a = int((log_u.real - _LOG_R0) * _INV_D_RHO)
    if a >= _N_RHO:
        a = _N_RHO - 1
    elif a < 0:
        a = 0
    b = int((lu.imag - _HALF_PI) * _INV_D_THETA)
    if b < 0:
        b = 0
    elif b >= _N_THETA:
        b = _N_THETA - 1
    d = uu - centres[a, b]
    s = coef[a, b, _N_TAYLOR - 1]
    for n in range(_N_TAYLOR - 2, -1, -1):
        s = s * d + coef[a, b, n]
    if lower:
        s = s.conjugate()
        lu = lu.conjugate()
    return s, s + lu


@numba.njit(cache=True)
def _table_cell(lr, li):
    a = int((lr - _LOG_R0) * _INV_D_RHO)
    if a >= _N_RHO:
        a = _N_RHO - 1
    elif a < 0:
        a = 0
    b = int((li - _HALF_PI) * _INV_D_THETA)
    if b < 0:
        b = 0
    elif b >= _N_THETA:
        b = _N_THETA - 1
    return a, b


@numba.njit(cache=True)
def _table_finish(s, log_u):
    lu = complex(log_u.real, abs(log_u.imag))
    if log_u.imag < 0.0:
        s = s.conjugate()
        lu = lu.conjugate()
    return s, s + lu


@numba.njit(cache=True)
def g_table4(u0, l0, u1, l1, u2, l2, u3, l3, centres, coef):
    """:func:`g_table` of four arguments at once (numba): bitwise the same values.

    The four Horner recurrences are interleaved, so that the processor
    overlaps four independent dependency chains (one evaluation is bound by
    the latency of its chain of complex multiply-adds; docs/benchmarks.md
    "Current figures" gives the gain). Same validity range
    (:math:`10^{-8}\\le|u|<50`).

    Returns
    -------
    tuple of 8 complex
        :math:`g(u_0), g(u_0)+\\ln u_0, \\dots, g(u_3), g(u_3)+\\ln u_3`.
    """
    a0, b0 = _table_cell(l0.real, abs(l0.imag))
    a1, b1 = _table_cell(l1.real, abs(l1.imag))
    a2, b2 = _table_cell(l2.real, abs(l2.imag))
    a3, b3 = _table_cell(l3.real, abs(l3.imag))
    d0 = complex(u0.real, abs(u0.imag)) - centres[a0, b0]
    d1 = complex(u1.real, abs(u1.imag)) - centres[a1, b1]
    d2 = complex(u2.real, abs(u2.imag)) - centres[a2, b2]
    d3 = complex(u3.real, abs(u3.imag)) - centres[a3, b3]
    c0 = coef[a0, b0]
    c1 = coef[a1, b1]
    c2 = coef[a2, b2]
    c3 = coef[a3, b3]
    s0 = c0[_N_TAYLOR - 1]
    s1 = c1[_N_TAYLOR - 1]
    s2 = c2[_N_TAYLOR - 1]
    s3 = c3[_N_TAYLOR - 1]
    for n in range(_N_TAYLOR - 2, -1, -1):
        s0 = s0 * d0 + c0[n]
        s1 = s1 * d1 + c1[n]
        s2 = s2 * d2 + c2[n]
        s3 = s3 * d3 + c3[n]
    g0, p0 = _table_finish(s0, l0)
    g1, p1 = _table_finish(s1, l1)
    g2, p2 = _table_finish(s2, l2)
    g3, p3 = _table_finish(s3, l3)
    return g0, p0, g1, p1, g2, p2, g3, p3


@numba.njit(cache=True)
def g_table_row(K, ln_K, wr, wi, lwr, lwi, n, cell, dr, di, gr, gi, gpr, gpi):
    """:func:`g_table` of a row of arguments :math:`u_k=Kw_k`, split real/imaginary arrays (numba).

    The same operations as :func:`g_table` in the same order (so bitwise the same values), arranged for
    SIMD: a first loop finds the table cells and the offsets from the cell centres, a second runs the
    Horner recurrences with the loop over ``k`` innermost, which LLVM vectorises with gather loads from
    the (frozen, read-only) table (its cost against :func:`g_table4`: docs/benchmarks.md "Current figures").
    Loop indices are unsigned so that numba emits no negative-index wraparound, which would block the
    vectorisation.
    Valid only for :math:`10^{-8}\\le|u_k|<50` (the caller checks the range of the row).

    Parameters
    ----------
    K, ln_K : float
        Wave number :math:`K>0` and :math:`\\ln K`.
    wr, wi, lwr, lwi : ndarray of float, shape (>= n,)
        Real and imaginary parts of :math:`w_k` and of :math:`\\ln w_k` (the sign of ``lwi`` selects the
        side of the cut, as ``log_u.imag`` in :func:`g_table`).
    n : int
        Number of values.
    cell : ndarray of uint64, shape (>= n,)
        Scratch (table cell of every value).
    dr, di : ndarray of float, shape (>= n,)
        Scratch (offsets from the cell centres).
    gr, gi, gpr, gpi : ndarray of float, shape (>= n,)
        Output: real and imaginary parts of :math:`g(u_k)` and of :math:`g(u_k)+\\ln u_k`.
    """
    for k0 in range(n):
        k = numba.uint64(k0)
        a = int((ln_K + lwr[k] - _LOG_R0) * _INV_D_RHO)
        if a >= _N_RHO:
            a = _N_RHO - 1
        elif a < 0:
            a = 0
        b = int((abs(lwi[k]) - _HALF_PI) * _INV_D_THETA)
        if b < 0:
            b = 0
        elif b >= _N_THETA:
            b = _N_THETA - 1
        c = numba.uint64(a * _N_THETA + b)
        cell[k] = c
        dr[k] = K * wr[k] - _TAB_C0R[c]
        di[k] = abs(K * wi[k]) - _TAB_C0I[c]
    for k0 in range(n):
        k = numba.uint64(k0)
        c = cell[k]
        sr = _TAB_CR[c, _N_TAYLOR - 1]
        si = _TAB_CI[c, _N_TAYLOR - 1]
        x = dr[k]
        y = di[k]
        for m in range(_N_TAYLOR - 2, -1, -1):
            t = sr * x - si * y + _TAB_CR[c, m]
            si = sr * y + si * x + _TAB_CI[c, m]
            sr = t
        # lower side: g(conj u) = conj g(u); g + ln u = g + (ln K + ln w) on either side
        li = lwi[k]
        if li < 0.0:
            si = -si
        gr[k] = sr
        gi[k] = si
        gpr[k] = sr + (ln_K + lwr[k])
        gpi[k] = si + li


@numba.njit(cache=True)
def g_fast(u, log_u, eu, centres, coef, series, asym):
    """Fast :math:`g(u)=e^uE_1(u)` and :math:`g(u)+\\ln u` for :math:`\\mathrm{Re}\\,u\\le0` (numba).

    Regions: :math:`|u|<10^{-8}` power series of :math:`E_1`; :math:`|u|>50`
    asymptotic series (18 terms); in between a Taylor polynomial of degree 9
    about the nearest node of a log-polar grid (:func:`g_table`; 360 x 27 nodes on
    :math:`\\arg u\\in[\\pi/2,\\pi]`, :math:`|\\delta/c|\\le0.045`), whose
    coefficients come from :func:`scipy.special.exp1` at the nodes by the recursion
    :math:`t_n=t_{n-1}/n+(-1)^n/(nc^n)`. The lower half-plane follows from
    :math:`g(\\bar u)=\\overline{g(u)}`; the side of the cut is the sign of
    ``log_u.imag``.

    Parameters
    ----------
    u : complex
        Argument, :math:`\\mathrm{Re}\\,u\\le0` (the fluid half-plane of §4.1).
    log_u : complex
        :math:`\\ln u` on the branch wanted: the principal value, or, on the
        negative real axis, :math:`\\ln|u|\\pm i\\pi` for the upper/lower side.
    eu : complex
        :math:`e^u` (the caller usually has it from a separable product).
    centres, coef, series, asym : ndarray
        The tables of :func:`fast_table`.

    Returns
    -------
    (complex, complex)
        :math:`g(u)` and :math:`g(u)+\\ln u`; at :math:`u=0` the first is 0
        (undefined) and the second its limit :math:`-\\gamma_E`.
    """
    lr = log_u.real
    if lr >= _LOG_R0 and lr < _LOG_R1:
        return g_table(u, log_u, centres, coef)
    lower = log_u.imag < 0.0
    uu = complex(u.real, abs(u.imag))
    lu = complex(log_u.real, abs(log_u.imag))
    if lr < _LOG_R0:
        gv, gpl = _g_small(uu, lu, eu.conjugate() if lower else eu, series)
    else:
        gv, gpl = _g_large(uu, lu, asym)
    if lower:
        return gv.conjugate(), gpl.conjugate()
    return gv, gpl


# ---------------------------------------------------------------------------------------------
# Point values
# ---------------------------------------------------------------------------------------------
@numba.njit(cache=True)
def green(p, q, K):
    """Free-surface Green function :math:`G(p,q)` (docs/theory.md §4.1), numba kernel.

    Parameters
    ----------
    p, q : complex
        Field and source points :math:`y+iz` [m], :math:`z\\le0`, :math:`p\\ne q`.
    K : float
        Wave number :math:`\\omega^2/g` [1/m], > 0.

    Returns
    -------
    complex
        :math:`G=\\ln(r/r_1)-2\\mathrm{Re}\\,g(u)+2\\pi i\\,e^{K(Y-i|X|)}` [-].
    """
    X = p.real - q.real
    Y = p.imag + q.imag
    r = abs(p - q)
    r1 = abs(p - q.conjugate())
    u = complex(K * Y, -K * X)
    if X == 0.0:
        u = complex(K * Y, 0.0)
    gv = exp_e1(u)
    return (math.log(r / r1) - 2.0 * gv.real
            + TWO_PI * 1j * math.exp(K * Y) * complex(math.cos(K * X), -math.sin(K * abs(X))))


@numba.njit(cache=True)
def green_gradient(p, q, K):
    """Gradient of :math:`G` with respect to the field point, numba kernel.

    Parameters
    ----------
    p, q : complex
        Field and source points [m], :math:`X=y-y'\\ne0` or :math:`p` off the cut.
    K : float
        Wave number [1/m].

    Returns
    -------
    (complex, complex)
        :math:`\\partial G/\\partial y`, :math:`\\partial G/\\partial z` [1/m].
        Uses :math:`g'(u)=g(u)-1/u` and :math:`\\nabla\\,\\mathrm{Re}\\,h=\\overline{h'}`
        for analytic :math:`h` (docs/theory.md §4.1).
    """
    X = p.real - q.real
    Y = p.imag + q.imag
    d = p - q
    d1 = p - q.conjugate()
    grad_log = d / (abs(d) ** 2) - d1 / (abs(d1) ** 2)
    u = complex(K * Y, -K * X)
    if X == 0.0:
        u = complex(K * Y, 0.0)
    gv = exp_e1(u)
    h1 = 2j * K * (gv - 1.0 / u)           # derivative of -2 g(u(p)) in p
    grad_g = h1.conjugate()
    wave = TWO_PI * 1j * math.exp(K * Y) * complex(math.cos(K * X), -math.sin(K * abs(X)))
    # on X = 0 the upper-side g (the limit X -> 0-) pairs with the X < 0 wave term
    sx = 1.0 if X > 0 else -1.0
    gy = grad_log.real + grad_g.real + wave * (-1j * K * sx)
    gz = grad_log.imag + grad_g.imag + wave * K
    return gy, gz


# ---------------------------------------------------------------------------------------------
# Panel integrals
# ---------------------------------------------------------------------------------------------
@numba.njit(cache=True)
def _slog(s):
    if s == 0.0:
        return complex(0.0, 0.0)
    return s * np.log(s)


@numba.njit(cache=True)
def rankine_panel_integrals(p, nc, pa, pb, self_panel):
    """:math:`\\int_S\\ln|p-p'|\\,dl'` and its normal derivative, closed form (docs/theory.md §4.4).

    Parameters
    ----------
    p : complex
        Field point [m].
    nc : complex
        Unit normal at ``p``, :math:`n_y+in_z`.
    pa, pb : complex
        Panel end points [m].
    self_panel : bool
        ``p`` is the midpoint of this panel: the potential is
        :math:`L(\\ln\\frac L2-1)` and the normal derivative the limit from the
        side of ``nc`` (taken to be the fluid), :math:`+\\pi`.

    Returns
    -------
    (float, float)
        Integral [m] and normal derivative [-].
    """
    L = abs(pb - pa)
    if self_panel:
        return L * (math.log(0.5 * L) - 1.0), math.pi
    e = (pb - pa) / L
    s0 = (p - pa) / e
    s1 = s0 - L
    pot = (_slog(s0) - _slog(s1)).real - L
    der = ((nc / e) * (np.log(s0) - np.log(s1))).real
    return pot, der


@numba.njit(cache=True)
def _g_part_sub(p, nc, qa, qb, K, side):
    # one sub-panel qa->qb not crossing X=0; side = +1 (X>0, Im u<=0) or -1 (X<0).
    # Returns (int of [-2 Re g + wave], d/dn of it)
    L = abs(qb - qa)
    e = (qb - qa) / L
    eb = e.conjugate()
    ua = -1j * K * (p - qa.conjugate())
    ub = -1j * K * (p - qb.conjugate())
    # one-sided values on the cut
    ua = complex(ua.real, -side * abs(ua.imag))
    ub = complex(ub.real, -side * abs(ub.imag))
    if side > 0:
        ga = exp_e1(complex(ua.real, -ua.imag)).conjugate()
        gb = exp_e1(complex(ub.real, -ub.imag)).conjugate()
        la = exp_e1_plus_log(complex(ua.real, -ua.imag)).conjugate()
        lb = exp_e1_plus_log(complex(ub.real, -ub.imag)).conjugate()
    else:
        ga = exp_e1(ua)
        gb = exp_e1(ub)
        la = exp_e1_plus_log(ua)
        lb = exp_e1_plus_log(ub)
    if ua == 0.0:
        ga = complex(0.0, 0.0)
    if ub == 0.0:
        gb = complex(0.0, 0.0)
    pot = -2.0 * ((lb - la) / (1j * K * eb)).real
    der = 2.0 * (nc * (gb - ga) / eb).real
    ea = np.exp(ua)
    ebx = np.exp(ub)
    if side > 0:
        pot_w = TWO_PI * (ebx - ea) / (K * eb)
        der_w = -TWO_PI * 1j * nc * (ebx - ea) / eb
    else:
        va = ea.conjugate()
        vb = ebx.conjugate()
        pot_w = -TWO_PI * (vb - va) / (K * e)
        der_w = -TWO_PI * 1j * nc.conjugate() * (vb - va) / e
    return pot + pot_w, der + der_w


@numba.njit(cache=True)
def panel_integrals(p, nc, pa, pb, K, self_panel):
    """:math:`\\int_S G(p,p')\\,dl'` and :math:`\\partial_{n_p}\\int_SG\\,dl'`, closed form (docs/theory.md §4.4).

    The panel is split at :math:`y'=\\mathrm{Re}\\,p` when it straddles the
    field point's abscissa; a vertical panel at :math:`X=0` is evaluated with
    the one-sided values of the side :math:`X>0` (the result is the same from
    either side for the potential; for the derivative the two terms' jumps
    cancel when the same side is used in both, §4.1).

    Parameters
    ----------
    p : complex
        Field point [m], :math:`z\\le0`.
    nc : complex
        Unit normal at ``p`` [-] (into the fluid for body points).
    pa, pb : complex
        Source panel end points [m].
    K : float
        Wave number [1/m], > 0.
    self_panel : bool
        ``p`` is this panel's midpoint (the derivative is then the one-sided
        value on the side of ``nc``, including the :math:`+\\pi` jump).

    Returns
    -------
    (complex, complex)
        Integral [m] and normal derivative [-], without the :math:`1/(2\\pi)`
        of the source representation.
    """
    r_pot, r_der = rankine_panel_integrals(p, nc, pa, pb, self_panel)
    i_pot, i_der = rankine_panel_integrals(p, nc, pa.conjugate(), pb.conjugate(), False)
    pot = complex(r_pot - i_pot, 0.0)
    der = complex(r_der - i_der, 0.0)
    y = p.real
    xa = y - pa.real
    xb = y - pb.real
    if xa * xb < 0.0:
        t = (y - pa.real) / (pb.real - pa.real)
        ps = complex(y, pa.imag + t * (pb.imag - pa.imag))
        s1 = 1.0 if xa > 0 else -1.0
        a1, a2 = _g_part_sub(p, nc, pa, ps, K, s1)
        b1, b2 = _g_part_sub(p, nc, ps, pb, K, -s1)
        pot += a1 + b1
        der += a2 + b2
    else:
        xm = y - 0.5 * (pa.real + pb.real)
        side = -1.0 if xm < 0.0 else 1.0
        a1, a2 = _g_part_sub(p, nc, pa, pb, K, side)
        pot += a1
        der += a2
    return pot, der


__all__ = ["green", "green_gradient", "panel_integrals", "rankine_panel_integrals", "g_fast", "g_table", "g_table4",
           "g_table_row",
           "fast_table", "FAST_R0", "FAST_R1", "TWO_PI"]
