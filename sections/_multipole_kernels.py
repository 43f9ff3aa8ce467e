"""numba kernels of the Ursell–Tasai multipole solution (see :mod:`sections.multipole`).

Per frequency the work is: assemble the real least-squares matrix of the
multipole stream functions at the collocation angles, Householder-QR it,
project the body function and the wave-singularity stream function, solve for
the complex wave amplitude :math:`P=1/\\hat V` in closed form, back-substitute
the multipole strengths and integrate the pressure with Gauss–Legendre
weights. Everything is float64/complex128; no allocation-heavy numpy calls in
the loop.
"""
from __future__ import annotations

import math

import numba
import numpy as np

from ._householder import _apply_qt, _back_substitute, _householder_qr
from .special import exp_e1


@numba.njit(cache=True)
def _wave_functions(kind, K, y, d):
    """Complex amplitudes of the wave singularity on the body (docs/theory.md §3.3).

    kind 0: heave pulsating source; kind 1: sway/roll horizontal wave dipole.
    Returns (phi_hat, psi_hat) with the e^{i omega t} bookkeeping of §3.3.
    """
    n = y.shape[0]
    phi = np.empty(n, dtype=np.complex128)
    psi = np.empty(n, dtype=np.complex128)
    for i in range(n):
        w = complex(y[i], d[i])
        u = complex(-K * d[i], K * y[i])  # i K w
        eu = np.exp(u)
        g = exp_e1(u)
        if kind == 0:
            wa = math.pi * eu
            wb = -g - 1j * math.pi * eu
        else:
            wa = -1j * math.pi * eu
            wb = 1j * g - 1.0 / (K * w) - math.pi * eu
        phi[i] = complex(wa.real, -wb.real)
        psi[i] = complex(wa.imag, -wb.imag)
    return phi, psi


@numba.njit(cache=True)
def solve_class(kind, K, scale, y, d, sqrt_w, im0, im1, re0, re1, bodyf, normal_w, constant):
    """Solve one symmetry class at the wavenumbers ``K`` for several body functions.

    Parameters
    ----------
    kind : int
        0 symmetric (heave), 1 antisymmetric (sway, roll).
    K : float64[nk]
        Wavenumbers :math:`\\omega^2/g` [1/m].
    scale : float
        Mapping scale M [m]; :math:`\\xi = KM`.
    y, d : float64[nt]
        Body points (half-breadth, depth) at the collocation angles [m].
    sqrt_w : float64[nt]
        Row weights of the fit: row 0 is the waterline constraint (heavy
        weight), the others the square roots of the Gauss–Legendre weights.
    im0, im1, re0, re1 : float64[nt, nm]
        Stream-function and potential values of the multipoles on the body,
        split as :math:`W_m = W^{(0)}_m + \\xi W^{(1)}_m`.
    bodyf : float64[nb, nt]
        Body functions f (stream function per unit velocity) of each mode.
    normal_w : float64[nb, nt]
        :math:`n_j\\,dl/d\\theta` times the GL weight, for the force integrals.
    constant : bool
        Include the free constant C (antisymmetric class).

    Returns
    -------
    force : complex128[nk, nb, nb]
        ``force[k, j, m]`` = :math:`-2\\int\\hat\\varphi_m n_j\\,dl`
        = :math:`(a_{jm}-i b_{jm}/\\omega)/\\rho`.
    amplitude : complex128[nk, nb]
        :math:`P_m=1/\\hat V_m`, the wave-singularity strength per unit velocity.
    residual : float64[nk, nb]
        rms body-condition misfit over the rms of the non-constant part of f
        (GL-weighted, i.e. the continuous L2 norm in θ); 0 when f is exactly
        representable without waves.
    """
    nk = K.shape[0]
    nt, nm = im0.shape
    nb = bodyf.shape[0]
    ncol = nm + 1 if constant else nm
    force = np.zeros((nk, nb, nb), dtype=np.complex128)
    amplitude = np.zeros((nk, nb), dtype=np.complex128)
    residual = np.zeros((nk, nb))
    a = np.empty((nt, ncol))
    colscale = np.empty(ncol)
    beta = np.empty(ncol)
    wr = np.empty(nt)
    wi = np.empty(nt)
    fh = np.empty(nt)
    xr = np.empty(ncol)
    xi = np.empty(ncol)
    rhs = np.empty(ncol)
    phi = np.empty(nt, dtype=np.complex128)
    # body-function normalisation (independent of K)
    fnorm = np.empty(nb)
    for b in range(nb):
        mean = 0.0
        wsum = 0.0
        if constant:
            for i in range(1, nt):
                mean += sqrt_w[i] * sqrt_w[i] * bodyf[b, i]
                wsum += sqrt_w[i] * sqrt_w[i]
            mean /= wsum
        s = 0.0
        s_all = 0.0
        for i in range(1, nt):  # row 0 is the waterline constraint
            s += (sqrt_w[i] * (bodyf[b, i] - mean)) ** 2
            s_all += (sqrt_w[i] * bodyf[b, i]) ** 2
        fnorm[b] = math.sqrt(s) if s > 1e-26 * s_all else 0.0
    for k in range(nk):
        xi_k = K[k] * scale
        for j in range(nm):
            s = 0.0
            for i in range(nt):
                val = sqrt_w[i] * (im0[i, j] + xi_k * im1[i, j])
                a[i, j] = val
                s += val * val
            colscale[j] = 1.0 / math.sqrt(s)
            for i in range(nt):
                a[i, j] *= colscale[j]
        if constant:
            s = 0.0
            for i in range(nt):
                s += sqrt_w[i] * sqrt_w[i]
            colscale[nm] = 1.0 / math.sqrt(s)
            for i in range(nt):
                a[i, nm] = -sqrt_w[i] * colscale[nm]
        _householder_qr(a, beta)
        phi_w, psi_w = _wave_functions(kind, K[k], y, d)
        for i in range(nt):
            wr[i] = sqrt_w[i] * psi_w[i].real
            wi[i] = sqrt_w[i] * psi_w[i].imag
        _apply_qt(a, beta, wr)
        _apply_qt(a, beta, wi)
        wperp2 = 0.0
        for i in range(ncol, nt):
            wperp2 += wr[i] * wr[i] + wi[i] * wi[i]
        for b in range(nb):
            for i in range(nt):
                fh[i] = sqrt_w[i] * bodyf[b, i]
            _apply_qt(a, beta, fh)
            # P minimises |f_perp - P w_perp|: P = (w_perp^H f_perp) / |w_perp|^2
            num_r = 0.0
            num_i = 0.0
            for i in range(ncol, nt):
                num_r += wr[i] * fh[i]
                num_i -= wi[i] * fh[i]
            p = complex(num_r, num_i) / wperp2 if wperp2 > 0.0 else complex(0.0, 0.0)
            amplitude[k, b] = p
            res = 0.0
            for i in range(ncol, nt):
                rr = fh[i] - (p.real * wr[i] - p.imag * wi[i])
                ri = -(p.real * wi[i] + p.imag * wr[i])
                res += rr * rr + ri * ri
            residual[k, b] = math.sqrt(res) / fnorm[b] if fnorm[b] > 0.0 else 0.0
            # multipole strengths x = R^{-1} Q^T (f - P w)
            for j in range(ncol):
                rhs[j] = fh[j] - (p.real * wr[j] - p.imag * wi[j])
            _back_substitute(a, rhs, xr)
            for j in range(ncol):
                rhs[j] = -(p.real * wi[j] + p.imag * wr[j])
            _back_substitute(a, rhs, xi)
            for i in range(nt):
                acc = p * phi_w[i]
                for j in range(nm):
                    cj = colscale[j]
                    val = re0[i, j] + xi_k * re1[i, j]
                    acc += complex(xr[j] * cj * val, xi[j] * cj * val)
                phi[i] = acc
            for jn in range(nb):
                s_c = complex(0.0, 0.0)
                for i in range(nt):
                    s_c += phi[i] * normal_w[jn, i]
                force[k, jn, b] = -2.0 * s_c
    return force, amplitude, residual


__all__ = ["solve_class"]
