"""numba kernels of the close-fit conformal mapping (see :mod:`sections.conformal`).

One fit is a few dozen sweeps over a few dozen offsets; in numpy each sweep is
some hundred small array operations, so the time went into call overhead.
These kernels do the same arithmetic element by element: the contour
:math:`y(\\theta), d(\\theta)` and its derivatives, the safeguarded Newton
angle step, the null-space least-squares coefficient step (Householder QR),
the objective, and the two O(points x segments) searches of the acceptance
test (nearest offset segment, self-crossing of the traced contour). The sweep
loop stays in Python: a kernel holding it took longer to compile than the
three it calls, and their call overhead is small. The sines and cosines of the
odd multiples :math:`(2n-1)\\theta` come from one ``sin``/``cos`` of
:math:`\\theta` by rotation through :math:`2\\theta` (an error of a few
ulp per term at N = 12, against 2N+2 library calls), and sums over the terms
run in order n = 0..N: results agree with the numpy expressions of the
contour to round-off, not bit for bit (accepted fits to about 1e-13 of c_0).

Everything is float64; ``cache=True`` so a run compiles them once per machine;
``error_model="numpy"``: a division by zero gives inf/NaN as in numpy (the
callers reject non-finite states) instead of raising.
"""
from __future__ import annotations

import math

import numba
import numpy as np

from ._householder import _apply_qt, _back_substitute, _householder_qr

_HALF_PI = 0.5 * np.pi


@numba.njit(cache=True, error_model="numpy")
def contour(cy, cd, k, theta, y, d):
    """``y[i] = sum_n cy_n sin(k_n theta_i)``, ``d[i] = sum_n cd_n cos(k_n theta_i)`` (in place), k_n = 2n - 1."""
    for i in range(theta.size):
        sy = 0.0
        sd = 0.0
        s1 = math.sin(theta[i])   # sin, cos of k_n theta by rotation through 2 theta, as _point2
        c1 = math.cos(theta[i])
        c2 = 1.0 - 2.0 * s1 * s1
        s2 = 2.0 * s1 * c1
        s = -s1
        c = c1
        for n in range(k.size):
            if n > 0:
                s, c = s * c2 + c * s2, c * c2 - s * s2
            sy += s * cy[n]
            sd += c * cd[n]
        y[i] = sy
        d[i] = sd


@numba.njit(cache=True, error_model="numpy")
def _point2(cy, cd, ky, kd, kky, kkd, th):
    """y, d, y', d', y'', d'' of the contour at one angle ``th``."""
    y = 0.0
    d = 0.0
    yt = 0.0
    dt = 0.0
    ytt = 0.0
    dtt = 0.0
    # sin, cos of (2n-1) th by rotation: (2n+1) th = (2n-1) th + 2 th (one sin/cos per point)
    s1 = math.sin(th)
    c1 = math.cos(th)
    c2 = 1.0 - 2.0 * s1 * s1
    s2 = 2.0 * s1 * c1
    s = -s1
    c = c1
    for n in range(cy.size):
        if n > 0:
            s, c = s * c2 + c * s2, c * c2 - s * s2
        y += s * cy[n]
        d += c * cd[n]
        yt += c * ky[n]
        dt += s * kd[n]
        ytt += s * kky[n]
        dtt += c * kkd[n]
    return y, d, yt, -dt, -ytt, -dtt


@numba.njit(cache=True, error_model="numpy")
def angle_step(c, sgn_y, sgn_d, k, theta, yk, dk, steps):
    """Safeguarded Newton on :math:`|w(\\theta)-w_k|^2/2` per offset (:func:`sections.conformal._angle_step`).

    Returns new angles: endpoints fixed at 0 and :math:`\\pi/2`, made non-decreasing.
    """
    m = theta.size
    cy = np.empty(c.size)   # loops, not array expressions: cheaper to compile
    cd = np.empty(c.size)
    ky = np.empty(c.size)
    kd = np.empty(c.size)
    kky = np.empty(c.size)
    kkd = np.empty(c.size)
    for n in range(c.size):
        cy[n] = sgn_y[n] * c[n]
        cd[n] = sgn_d[n] * c[n]
        ky[n] = k[n] * cy[n]
        kd[n] = k[n] * cd[n]
        kky[n] = k[n] * ky[n]
        kkd[n] = k[n] * kd[n]
    th = np.empty(m)
    for i in range(m):
        th[i] = theta[i]
    y = np.empty(m)
    d = np.empty(m)
    yt = np.empty(m)
    dt = np.empty(m)
    ytt = np.empty(m)
    dtt = np.empty(m)
    f = np.empty(m)
    step = np.empty(m)
    for i in range(m):
        y[i], d[i], yt[i], dt[i], ytt[i], dtt[i] = _point2(cy, cd, ky, kd, kky, kkd, th[i])
        f[i] = (y[i] - yk[i]) ** 2 + (d[i] - dk[i]) ** 2
    for _ in range(steps):
        amax = 0.0
        for i in range(m):
            ry = y[i] - yk[i]
            rd = d[i] - dk[i]
            g1 = ry * yt[i] + rd * dt[i]
            gn = yt[i] * yt[i] + dt[i] * dt[i]
            g2 = gn + ry * ytt[i] + rd * dtt[i]
            if not g2 > 0.1 * gn:
                g2 = gn
            if g2 < 1e-300:   # np.maximum(g2, 1e-300), NaN kept
                g2 = 1e-300
            s = -g1 / g2
            if s < -0.2:
                s = -0.2
            elif s > 0.2:
                s = 0.2
            step[i] = s
            a = abs(s)
            if a > amax or a != a:
                amax = a
        if amax < 1e-13:   # converged to round-off (NaN does not stop, as np.max)
            break
        for i in range(m):
            s = step[i]
            for _half in range(4):
                trial = th[i] + s
                if trial < 0.0:
                    trial = 0.0
                elif trial > _HALF_PI:
                    trial = _HALF_PI
                yy, dd, yyt, ddt, yytt, ddtt = _point2(cy, cd, ky, kd, kky, kkd, trial)
                ft = (yy - yk[i]) ** 2 + (dd - dk[i]) ** 2
                if ft <= f[i] * (1.0 + 1e-12) + 1e-300:
                    th[i] = trial
                    y[i], d[i], yt[i], dt[i], ytt[i], dtt[i] = yy, dd, yyt, ddt, yytt, ddtt
                    f[i] = ft
                    break
                s = 0.5 * s
    th[0] = 0.0
    th[m - 1] = _HALF_PI
    for i in range(1, m):   # np.maximum.accumulate (NaN propagates)
        prev = th[i - 1]
        if prev != prev or th[i] < prev:
            th[i] = prev
    return th


@numba.njit(cache=True, error_model="numpy")
def nearest_angles(c, sgn_y, sgn_d, k, grid, yk, dk):
    """Angle of the grid point of the contour nearest to each offset (first of equals)."""
    gy = np.empty(grid.size)
    gd = np.empty(grid.size)
    cy = np.empty(c.size)
    cd = np.empty(c.size)
    for n in range(c.size):
        cy[n] = sgn_y[n] * c[n]
        cd[n] = sgn_d[n] * c[n]
    contour(cy, cd, k, grid, gy, gd)
    out = np.empty(yk.size)
    for i in range(yk.size):
        best = np.inf
        jb = 0
        for j in range(grid.size):
            r = (gy[j] - yk[i]) ** 2 + (gd[j] - dk[i]) ** 2
            if r < best:
                best = r
                jb = j
        out[i] = grid[jb]
    return out


#: Columns whose Householder pivot |R_jj| is below this times the largest one make the
#: least-squares matrix numerically rank-deficient (numpy's lstsq cuts singular values below
#: eps * max(m, n) of the largest): the step is refused (NaN) rather than extrapolated.
_RANK_EPS = 2.220446049250313e-16


@numba.njit(cache=True, error_model="numpy")
def _least_squares(a, r):
    """Least-squares solution of ``a u = r`` (m x n, m >= n) by Householder QR; ``a`` and ``r`` are overwritten.

    Returns NaN if ``a`` is numerically rank-deficient (see :data:`_RANK_EPS`).
    """
    m, n = a.shape
    beta = np.empty(n)
    _householder_qr(a, beta)            # R on and above the diagonal
    big = 0.0
    for j in range(n):
        big = max(big, abs(a[j, j]))
    u = np.empty(n)
    if not big > 0.0:
        u[:] = np.nan
        return u
    for j in range(n):
        if abs(a[j, j]) <= _RANK_EPS * max(m, n) * big:
            u[:] = np.nan
            return u
    _apply_qt(a, beta, r)
    _back_substitute(a, r, u)
    return u


@numba.njit(cache=True, error_model="numpy")
def coefficient_step(c_old, theta, yk, dk, yw, t, area, sgn_y, sgn_d, k, area_w, mu, area_scale, n_active):
    """Null-space constrained least squares for c at fixed angles (:func:`sections.conformal._coefficient_step`).

    Free unknowns are :math:`c_2..c_{n_{active}}`; :math:`c_0` (even m) and
    :math:`c_1` (odd m) balance them so that the two constraints hold exactly.
    Returns NaN coefficients if the matrix is not finite or the SVD fails.
    """
    n1 = c_old.size
    nf = max(n_active - 1, 0)
    cp = np.zeros(n1)
    cp[0] = 0.5 * (yw + t)
    cp[1] = 0.5 * (yw - t)
    if nf == 0:
        return cp
    ni = theta.size - 2
    area_row = area_scale > 0.0
    nrow = 2 * ni + (1 if area_row else 0)
    mat = np.empty((nrow, nf))
    rhs = np.empty(nrow)
    sx = np.empty(n1)
    sdv = np.empty(n1)
    cn = np.empty(n1)
    kyc = np.empty(n1)   # (k sgn_y) c_old, (k sgn_d) c_old
    kdc = np.empty(n1)
    for n in range(n1):
        kyc[n] = (k[n] * sgn_y[n]) * c_old[n]
        kdc[n] = (k[n] * sgn_d[n]) * c_old[n]
    sm = math.sqrt(mu) if mu < 1.0 else 1.0
    for i in range(ni):
        th = theta[i + 1]
        yt = 0.0
        dt = 0.0
        s1 = math.sin(th)   # sin, cos of k_n th by rotation through 2 th, as _point2
        c1 = math.cos(th)
        c2 = 1.0 - 2.0 * s1 * s1
        s2 = 2.0 * s1 * c1
        s = -s1
        co = c1
        for n in range(n1):
            if n > 0:
                s, co = s * c2 + co * s2, co * c2 - s * s2
            sx[n] = s * sgn_y[n]
            sdv[n] = co * sgn_d[n]
            cn[n] = co
            yt += co * kyc[n]
            dt += s * kdc[n]
        dt = -dt
        rx = yk[i + 1] - (sx[0] * cp[0] + sx[1] * cp[1])
        rd = dk[i + 1] - (sdv[0] * cp[0] + sdv[1] * cp[1])
        if mu < 1.0:
            g = math.hypot(yt, dt)
            if not g > 0:
                g = 1.0
            ty = yt / g
            td = dt / g
        else:
            # plain alternation: rows [ax; -ad], rhs [rx; -rd] exactly (products with 0 and -1 are
            # exact), the same least-squares problem as [ax; ad], [rx; rd]
            ty = 0.0
            td = -1.0
        for j in range(nf):
            m = j + 2
            ax = sx[m] - sx[m % 2]
            ad = sdv[m] - sdv[m % 2]
            mat[i, j] = ty * ad - td * ax
            mat[ni + i, j] = sm * (ty * ax + td * ad)
        rhs[i] = ty * rd - td * rx
        rhs[ni + i] = sm * (ty * rx + td * rd)
    if area_row:
        a_old = 0.0
        gcp = 0.0
        for n in range(n1):
            a_old += area_w[n] * (c_old[n] * c_old[n])
            gcp += 2.0 * area_w[n] * c_old[n] * cp[n]
        for j in range(nf):
            m = j + 2
            gm = 2.0 * area_w[m] * c_old[m]
            g0 = 2.0 * area_w[m % 2] * c_old[m % 2]
            mat[nrow - 1, j] = area_scale * (gm - g0)
        rhs[nrow - 1] = area_scale * (area + a_old - gcp)
    bad = False
    for i in range(nrow):
        bad = bad or not math.isfinite(rhs[i])
        for j in range(nf):
            bad = bad or not math.isfinite(mat[i, j])
    u = cp
    if not bad:
        u = _least_squares(mat, rhs)
    if bad or not math.isfinite(u[0]):
        cp[:] = np.nan
        return cp
    out = np.empty(n1)
    for n in range(n1):
        out[n] = cp[n]
    for j in range(nf):
        m = j + 2
        out[m] += u[j]
        out[m % 2] -= u[j]
    return out


@numba.njit(cache=True, error_model="numpy")
def objective(c, theta, yk, dk, sgn_y, sgn_d, k, area_w, area, area_scale, dist2):
    """Sum of squared offset distances (plus the area penalty); ``dist2`` filled in place."""
    m = theta.size
    y = np.empty(m)
    d = np.empty(m)
    cy = np.empty(c.size)
    cd = np.empty(c.size)
    for n in range(c.size):
        cy[n] = sgn_y[n] * c[n]
        cd[n] = sgn_d[n] * c[n]
    contour(cy, cd, k, theta, y, d)
    total = 0.0
    for i in range(m):
        dist2[i] = (y[i] - yk[i]) ** 2 + (d[i] - dk[i]) ** 2
        total += dist2[i]
    if area_scale:
        a = 0.0
        for n in range(c.size):
            a += area_w[n] * (c[n] * c[n])
        total += (area_scale * (a - area)) ** 2
    return total


@numba.njit(cache=True, error_model="numpy")
def polyline_distance(py, pd, yk, dk):
    """Distance of every point ``(py, pd)`` from the polyline ``(yk, dk)`` (as :func:`sections.geometry.polyline_distance`)."""
    out = np.empty(py.size)
    ns = yk.size - 1
    for i in range(py.size):
        best = np.inf
        by = py[i]
        bd = pd[i]
        for j in range(ns):
            ey = yk[j + 1] - yk[j]
            ed = dk[j + 1] - dk[j]
            len2 = max(ey * ey + ed * ed, 1e-300)
            s = ((by - yk[j]) * ey + (bd - dk[j]) * ed) / len2
            if s < 0.0:
                s = 0.0
            elif s > 1.0:
                s = 1.0
            qy = yk[j] + s * ey - by
            qd = dk[j] + s * ed - bd
            r = qy * qy + qd * qd
            if r < best:
                best = r
        out[i] = math.sqrt(best)
    return out


@numba.njit(cache=True, error_model="numpy")
def first_self_crossing(y, d):
    """First pair (i, j), j >= i + 2, of crossing segments of the polyline ``(y, d)``, or (-1, -1).

    Row-major order, as ``argmax`` over the upper triangle of
    :func:`sections.geometry._segments_intersect`; orientations within
    ``1e-12 * scale**2`` of zero count as collinear (no crossing).
    """
    n = y.size - 1
    scale = 1e-300
    for i in range(y.size):
        scale = max(scale, abs(y[i]), abs(d[i]))
    eps = 1e-12 * scale * scale
    for i in range(n):
        ay, ad, by, bd = y[i], d[i], y[i + 1], d[i + 1]
        for j in range(i + 2, n):
            cy, cd, ey, ed = y[j], d[j], y[j + 1], d[j + 1]
            # orientations of a, b about segment j and of c, e about segment i (0 if collinear)
            o1 = (ey - cy) * (ad - cd) - (ed - cd) * (ay - cy)
            o2 = (ey - cy) * (bd - cd) - (ed - cd) * (by - cy)
            if abs(o1) <= eps or abs(o2) <= eps or (o1 > 0) == (o2 > 0):
                continue
            o3 = (by - ay) * (cd - ad) - (bd - ad) * (cy - ay)
            o4 = (by - ay) * (ed - ad) - (bd - ad) * (ey - ay)
            if abs(o3) <= eps or abs(o4) <= eps or (o3 > 0) == (o4 > 0):
                continue
            return i, j
    return -1, -1
