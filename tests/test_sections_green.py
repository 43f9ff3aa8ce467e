"""Tests of sections.green: the free-surface Green function and its closed-form panel integrals.

Sources of truth: scipy.special.exp1 (for g = e^u E1(u)), adaptive/Gauss
quadrature of the integrand (for the closed forms of docs/theory.md §4.4), the
defining properties of G in docs/theory.md §4.1 (symmetry, free-surface condition,
outgoing far field, K -> infinity limit), finite differences (gradient).
"""
from __future__ import annotations

import numpy as np
import pytest
from numpy.polynomial.legendre import leggauss
from scipy.special import exp1

from sections import green as G
from sections.special import exp_e1

XG, WG = leggauss(200)


def _quad(p, nc, pa, pb, K):
    """200-point Gauss-Legendre of G and dG/dn over pa->pb (split at y'=y like the closed form)."""
    y = p.real
    if (pa.real - y) * (pb.real - y) < 0:
        t = (y - pa.real) / (pb.real - pa.real)
        ps = pa + t * (pb - pa)
        a = _quad(p, nc, pa, ps, K)
        b = _quad(p, nc, ps, pb, K)
        return a[0] + b[0], a[1] + b[1]
    L = abs(pb - pa)
    pts = pa + (pb - pa) * (XG + 1) / 2
    vals = np.array([G.green(p, q, K) for q in pts])
    grads = np.array([G.green_gradient(p, q, K) for q in pts])
    der = grads[:, 0] * nc.real + grads[:, 1] * nc.imag
    return (vals * WG).sum() * L / 2, (der * WG).sum() * L / 2


def _distance(p, pa, pb):
    t = np.clip(((p - pa) * np.conj(pb - pa)).real / abs(pb - pa) ** 2, 0.0, 1.0)
    return abs(p - (pa + t * (pb - pa)))


def _rel(a, b):
    return abs(a - b) / max(1.0, abs(b))


def test_g_fast_matches_scipy_exp1():
    """g_fast (tabulated Taylor expansions) vs scipy.special.exp1: e^u E1(u) to 1e-12 for 1e-5 <= |u| <= 1e3."""
    rng = np.random.default_rng(0)
    r = 10 ** rng.uniform(-5, 3, 20000)
    th = rng.uniform(np.pi / 2, 3 * np.pi / 2, r.size)
    u = r * np.exp(1j * th)
    # the imaginary axis (lid/lid pairs) and the cut from both sides
    u = np.concatenate([u, 1j * r[:500], -1j * r[:500], -r[:500] + 0j])
    u = u[u.real > -600.0]             # e^u E1(u) in double precision via scipy (no scaled exp1)
    tab = G.fast_table()
    worst = 0.0
    for z in u:
        lower = z.imag < 0
        log_u = np.log(z)
        if z.imag == 0:
            log_u = complex(np.log(-z.real), -np.pi if lower else np.pi)
        gv, gpl = G.g_fast(z, log_u, np.exp(z), *tab)
        ref = np.exp(z) * exp1(complex(z.real, 0.0) if z.imag == 0 else z)
        err = max(abs(gv - ref) / max(abs(ref), 1.0), abs(gpl - (ref + log_u)) / max(abs(ref + log_u), 1.0))
        assert np.isfinite(err), z
        worst = max(worst, err)
    assert worst < 1e-12


def test_g_fast_lower_side_of_cut_is_conjugate():
    """On the cut the lower-side value is the conjugate of the upper one (E1(-x-i0) = conj E1(-x+i0))."""
    tab = G.fast_table()
    for x in (0.3, 2.0, 7.0, 30.0):
        up = G.g_fast(complex(-x, 0.0), complex(np.log(x), np.pi), np.exp(-x) + 0j, *tab)[0]
        lo = G.g_fast(complex(-x, 0.0), complex(np.log(x), -np.pi), np.exp(-x) + 0j, *tab)[0]
        ref = np.exp(-x) * exp1(complex(-x, 0.0))      # scipy: upper side
        assert abs(up - ref) < 1e-12 * max(1, abs(ref))
        assert abs(lo - np.conj(ref)) < 1e-12 * max(1, abs(ref))
        assert abs(exp_e1(complex(-x, 0.0)) - ref) < 1e-12 * max(1, abs(ref))


def test_green_symmetric():
    """G(p, q) = G(q, p) (docs/theory.md §4.1)."""
    rng = np.random.default_rng(1)
    for _ in range(200):
        p = complex(rng.uniform(-3, 3), -rng.uniform(0, 2))
        q = complex(rng.uniform(-3, 3), -rng.uniform(0, 2))
        K = 10 ** rng.uniform(-2, 1.3)
        assert abs(G.green(p, q, K) - G.green(q, p, K)) < 1e-12 * max(1, abs(G.green(p, q, K)))


def test_green_free_surface_condition():
    """K G - dG/dz = 0 on z = 0 away from the source (docs/theory.md §4.1)."""
    rng = np.random.default_rng(2)
    for _ in range(200):
        K = 10 ** rng.uniform(-2, 1)
        q = complex(rng.uniform(-2, 2), -rng.uniform(0.05, 2))
        p = complex(rng.uniform(-4, 4), 0.0)
        gz = G.green_gradient(p, q, K)[1]
        assert abs(K * G.green(p, q, K) - gz) < 1e-10 * max(1.0, abs(gz))


def test_green_gradient_matches_finite_differences():
    """green_gradient vs central differences of green (step 1e-6)."""
    rng = np.random.default_rng(3)
    h = 1e-6
    for _ in range(100):
        K = 10 ** rng.uniform(-1, 1)
        p = complex(rng.uniform(-2, 2), -rng.uniform(0.1, 2))
        q = complex(rng.uniform(-2, 2), -rng.uniform(0.1, 2))
        if abs(p.real - q.real) < 1e-3:
            continue
        gy, gz = G.green_gradient(p, q, K)
        fy = (G.green(p + h, q, K) - G.green(p - h, q, K)) / (2 * h)
        fz = (G.green(p + 1j * h, q, K) - G.green(p - 1j * h, q, K)) / (2 * h)
        assert abs(gy - fy) < 1e-6 * max(1, abs(fy))
        assert abs(gz - fz) < 1e-6 * max(1, abs(fz))


def test_green_far_field_outgoing():
    """G -> 2 pi i e^{KY} e^{-iK|X|} as |X| -> infinity (outgoing waves for e^{+i omega t}, §4.1)."""
    K = 1.0
    q = complex(0.0, -0.5)
    for X in (200.0, -350.0):
        p = complex(X, -0.3)
        far = 2j * np.pi * np.exp(K * (p.imag + q.imag)) * np.exp(-1j * K * abs(X))
        assert abs(G.green(p, q, K) - far) < 2e-2 / abs(X) * 10


def test_green_infinite_frequency_limit():
    """K -> infinity: G -> ln(r/r1) (Phi = 0 on the free surface, §4.1)."""
    p, q = complex(0.3, -0.4), complex(-0.2, -0.7)
    lim = np.log(abs(p - q) / abs(p - q.conjugate()))
    assert abs(G.green(p, q, 1e5) - lim) < 1e-4


@pytest.mark.parametrize("case", ["random", "waterline", "lid", "vertical-on-cut", "straddle"])
def test_panel_integrals_match_quadrature(case):
    """Closed-form panel integrals vs 200-point Gauss quadrature of G and dG/dn (docs/theory.md §4.4: 1e-8)."""
    rng = np.random.default_rng(["random", "waterline", "lid", "vertical-on-cut", "straddle"].index(case) + 10)
    for _ in range(60):
        K = 10 ** rng.uniform(-1.5, 1.2)
        nc = np.exp(1j * rng.uniform(0, 2 * np.pi))
        if case == "random":
            pa = complex(rng.uniform(-2, 2), -rng.uniform(0, 2))
            pb = pa + 0.5 * complex(rng.normal(), rng.normal())
            pb = complex(pb.real, min(pb.imag, 0.0))
            p = complex(rng.uniform(-2, 2), -rng.uniform(0.05, 2))
        elif case == "waterline":          # panel touching z = 0, field point below
            pb = complex(rng.uniform(0.5, 1.5), 0.0)
            pa = pb - 0.3 * np.exp(1j * rng.uniform(0.1, 1.5))
            p = complex(rng.uniform(-1, 2), -rng.uniform(0.05, 1))
        elif case == "lid":                # lid panel on z = 0, field point on z = 0 off the panel
            pa = complex(rng.uniform(-1, 1), 0.0)
            pb = pa + rng.uniform(0.05, 0.4)
            y = rng.uniform(-2, 2)
            while pa.real - 0.01 < y < pb.real + 0.01:
                y = rng.uniform(-2, 2)
            p = complex(y, 0.0)
            nc = 1j
        elif case == "vertical-on-cut":    # vertical panel at X = 0 (field point on its line)
            y = rng.uniform(0.2, 1.5)
            pa = complex(y, -rng.uniform(0.5, 1.5))
            pb = complex(y, pa.imag + rng.uniform(0.1, 0.4))
            z = pb.imag + rng.uniform(0.05, 0.5) if rng.random() < 0.5 else pa.imag - rng.uniform(0.05, 0.5)
            p = complex(y, min(z, -0.01))
            nc = 1.0 + 0j
        else:                              # panel straddling the field point's abscissa
            y = rng.uniform(-1, 1)
            pa = complex(y - rng.uniform(0.1, 0.5), -rng.uniform(0.2, 1.5))
            pb = complex(y + rng.uniform(0.1, 0.5), -rng.uniform(0.0, 1.5))
            p = complex(y, -rng.uniform(0.05, 1.5))
        if _distance(p, pa, pb) < 0.05 * abs(pb - pa) and case != "vertical-on-cut":
            continue                       # Gauss quadrature itself is inaccurate that close
        a = G.panel_integrals(p, nc, pa, pb, K, False)
        q = _quad(p, nc, pa, pb, K)
        err = max(_rel(a[0], q[0]), _rel(a[1], q[1]))
        assert err < 1e-8, (p, pa, pb, K, a, q)


def test_self_panel_values_are_the_fluid_side_limits():
    """Self panel: the closed form equals the limit of the off-panel value from the fluid side
    (potential continuous, derivative with the +pi jump of the source layer, docs/theory.md §4.3-4.4)."""
    K = 0.8
    for pa, pb in ((complex(0.2, -1.0), complex(0.6, -0.8)), (complex(1.0, -0.5), complex(1.0, -0.1)),
                   (complex(0.9, -0.2), complex(1.0, 0.0))):
        e = (pb - pa) / abs(pb - pa)
        nc = -1j * e                       # fluid on the right of pa->pb
        mid = 0.5 * (pa + pb)
        pot, der = G.panel_integrals(mid, nc, pa, pb, K, True)
        for eps in (1e-6, 1e-7):
            p2, d2 = G.panel_integrals(mid + eps * nc, nc, pa, pb, K, False)
            assert abs(p2 - pot) < 1e-4
            assert abs(d2 - der) < 1e-4


def test_rankine_self_panel_closed_form():
    """Self-panel Rankine potential L(ln(L/2) - 1) (docs/theory.md §4.4) vs scipy quad of ln|s - L/2|."""
    from scipy.integrate import quad
    L = 0.37
    ref = 2 * quad(lambda s: np.log(s), 0, L / 2)[0]
    pot, der = G.rankine_panel_integrals(complex(L / 2, 0), -1j, 0j, complex(L, 0), True)
    assert abs(pot - ref) < 1e-12
    assert der == pytest.approx(np.pi)


def test_panel_integrals_py_func_matches_compiled():
    """The numba kernel and its pure-Python version agree (docs/design.md "Numerics": test kernels through .py_func)."""
    args = (complex(0.4, -0.3), complex(0.0, -1.0), complex(0.1, -0.9), complex(0.7, -0.2), 1.3, False)
    a = G.panel_integrals(*args)
    b = G.panel_integrals.py_func(*args)
    assert abs(a[0] - b[0]) < 1e-12 and abs(a[1] - b[1]) < 1e-12


def test_g_table4_equals_g_table():
    """g_table4 (four interleaved evaluations) returns exactly g_table's values (same operations),
    both sides of the cut included; source of truth: g_table (itself checked against scipy above)."""
    rng = np.random.default_rng(3)
    r = 10 ** rng.uniform(-7.9, 1.69, 4000)
    th = rng.uniform(np.pi / 2, 3 * np.pi / 2, r.size)
    u = r * np.exp(1j * th)
    u[:40] = -r[:40] + 0j
    logs = np.log(u)
    logs[:20] = np.log(r[:20]) + 1j * np.pi
    logs[20:40] = np.log(r[20:40]) - 1j * np.pi
    centres, coef = G.fast_table()[:2]
    for k in range(0, u.size, 4):
        got = G.g_table4(u[k], logs[k], u[k + 1], logs[k + 1], u[k + 2], logs[k + 2], u[k + 3], logs[k + 3],
                         centres, coef)
        for m in range(4):
            ref = G.g_table(u[k + m], logs[k + m], centres, coef)
            assert got[2 * m] == ref[0] and got[2 * m + 1] == ref[1], u[k + m]


def test_g_table_row_equals_g_table():
    """g_table_row (vectorised row evaluation, split real/imaginary) returns exactly g_table's values
    (same operations in the same order), both sides of the cut included; source of truth: g_table."""
    rng = np.random.default_rng(5)
    n = 1001
    r = 10 ** rng.uniform(-7.9, 1.69, n)
    th = rng.uniform(np.pi / 2, 3 * np.pi / 2, n)
    K = 0.7
    w = r * np.exp(1j * th) / K
    w[:40] = -r[:40] / K + 0j
    logs = np.log(w)
    logs[:20] = np.log(r[:20] / K) + 1j * np.pi
    logs[20:40] = np.log(r[20:40] / K) - 1j * np.pi
    out = [np.empty(n) for _ in range(4)]
    G.g_table_row(K, np.log(K), w.real.copy(), w.imag.copy(), logs.real.copy(), logs.imag.copy(), n,
                  np.empty(n, dtype=np.uint64), np.empty(n), np.empty(n), *out)
    centres, coef = G.fast_table()[:2]
    for k in range(n):
        ref = G.g_table(K * w[k], np.log(K) + logs[k], centres, coef)
        assert complex(out[0][k], out[1][k]) == ref[0] and complex(out[2][k], out[3][k]) == ref[1], w[k]
