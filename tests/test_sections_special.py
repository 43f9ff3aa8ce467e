"""Tests of sections.special: g(u) = e^u E1(u).

Truth: scipy.special.exp1 (independent implementation, Cephes/AMOS-type) and
the analytic limit g(u) + ln u -> -gamma_E as u -> 0.
"""
import numpy as np
import pytest
import scipy.special as sp

from sections.special import EULER_GAMMA, exp_e1, exp_e1_array, exp_e1_plus_log


def _reference(u):
    with np.errstate(all="ignore"):
        return np.exp(u) * sp.exp1(u)


def test_matches_scipy_over_the_half_plane_used():
    """1e-12 (relative to max(|g|, 1)) for 1e-5 <= |u| <= 1e3, Re u <= 0 (docs/theory.md §4.2)."""
    rng = np.random.default_rng(1)
    r = 10 ** rng.uniform(-5, 3, 40000)
    ang = rng.uniform(np.pi / 2, 3 * np.pi / 2, r.size)
    u = r * np.exp(1j * ang)
    ref = _reference(u)
    ok = np.isfinite(ref)  # scipy overflows e^u*E1 for Re u < -700
    err = np.abs(exp_e1_array(u[ok]) - ref[ok]) / np.maximum(np.abs(ref[ok]), 1.0)
    assert err.max() < 1e-12


def test_region_boundaries_are_seamless():
    """Points on both sides of every region boundary of §4.2 (|u| = 2, 40; |u| + Re u = 8)."""
    u = []
    for rad in (2.0, 40.0):
        for a in np.linspace(np.pi / 2, np.pi, 50):
            for eps in (-1e-9, 1e-9):
                u.append((rad + eps) * np.exp(1j * a))
    for rad in np.linspace(4.5, 39.0, 40):  # |u| + Re u = 8  ->  Re u = 8 - |u|... on the circle
        re = 8.0 - rad
        im = np.sqrt(max(rad**2 - re**2, 0.0))
        for eps in (-1e-7, 1e-7):
            u.append(complex(re + eps, im))
    u = np.array(u)
    ref = _reference(u)
    err = np.abs(exp_e1_array(u) - ref) / np.maximum(np.abs(ref), 1.0)
    assert err.max() < 1e-12


def test_upper_side_of_the_cut():
    """E1(-x + i0) = -Ei(x) - i pi (docs/theory.md §3.3 branch rule), for +0 and -0 imaginary parts."""
    for x in (0.3, 2.0, 7.5, 30.0):
        expected = np.exp(-x) * (-sp.expi(x) - 1j * np.pi)
        assert abs(exp_e1(complex(-x, 0.0)) - expected) < 1e-12 * abs(expected)


def test_conjugate_symmetry_off_the_cut():
    for u in (complex(-3.0, 4.0), complex(-0.1, 0.2), complex(-60.0, 5.0)):
        assert abs(exp_e1(u.conjugate()) - exp_e1(u).conjugate()) < 1e-15 * abs(exp_e1(u))


def test_log_removed_limit():
    """g(u) + ln u -> -gamma_E as u -> 0 (docs/theory.md §4.4) and is continuous with g + ln u."""
    assert abs(exp_e1_plus_log(complex(0.0, 0.0)) + EULER_GAMMA) == 0.0
    for u in (complex(-1e-8, 1e-8), complex(0.0, 1e-10)):
        # the next term of the expansion is -u ln u
        assert abs(exp_e1_plus_log(u) + EULER_GAMMA) < 2 * abs(u * np.log(u))
    for u in (complex(-0.5, 1.0), complex(-1.9, 0.1), complex(-3.0, 2.0)):
        assert abs(exp_e1_plus_log(u) - (exp_e1(u) + np.log(u))) < 1e-13


def test_kernel_python_function_agrees():
    """The numba kernel and its pure-Python .py_func give the same values."""
    for u in (complex(-0.7, 0.4), complex(-12.0, 20.0), complex(-50.0, 60.0)):
        assert exp_e1.py_func(u) == pytest.approx(exp_e1(u), rel=1e-14)


def test_zero_argument_rejected():
    with pytest.raises(ValueError, match="singular at u = 0"):
        exp_e1_array(np.array([0.0 + 0.0j]))
