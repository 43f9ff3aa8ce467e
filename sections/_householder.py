"""Householder QR least squares in numba: the factor, Q^T v and the back substitution.

Shared by the multipole collocation (:mod:`sections._multipole_kernels`) and the close fit of the
conformal map (:mod:`sections._conformal_kernels`); float64, ``cache=True``.
"""
import math

import numba


@numba.njit(cache=True)
def _householder_qr(a, beta):
    """In-place Householder QR of ``a`` (m x n, m >= n); vectors below the diagonal."""
    m, n = a.shape
    for j in range(n):
        norm = 0.0
        for i in range(j, m):
            norm += a[i, j] * a[i, j]
        norm = math.sqrt(norm)
        if norm == 0.0:
            beta[j] = 0.0
            continue
        alpha = -norm if a[j, j] >= 0.0 else norm
        v0 = a[j, j] - alpha
        # v = (v0, a[j+1:, j]); store v/v0 below the diagonal, beta = -v0/alpha
        for i in range(j + 1, m):
            a[i, j] /= v0
        beta[j] = -v0 / alpha
        a[j, j] = alpha
        for k in range(j + 1, n):
            s = a[j, k]
            for i in range(j + 1, m):
                s += a[i, j] * a[i, k]
            s *= beta[j]
            a[j, k] -= s
            for i in range(j + 1, m):
                a[i, k] -= s * a[i, j]


@numba.njit(cache=True)
def _apply_qt(a, beta, v):
    """v <- Q^T v for the factor stored by :func:`_householder_qr` (v real, in place)."""
    m, n = a.shape
    for j in range(n):
        if beta[j] == 0.0:
            continue
        s = v[j]
        for i in range(j + 1, m):
            s += a[i, j] * v[i]
        s *= beta[j]
        v[j] -= s
        for i in range(j + 1, m):
            v[i] -= s * a[i, j]


@numba.njit(cache=True)
def _back_substitute(a, rhs, out):
    n = a.shape[1]
    for i in range(n - 1, -1, -1):
        s = rhs[i]
        for k in range(i + 1, n):
            s -= a[i, k] * out[k]
        out[i] = s / a[i, i] if a[i, i] != 0.0 else 0.0
