"""Sectional wave excitation of Salvesen–Tuck–Faltinsen type: exact Froude–Krylov plus diffraction.

THEORY §5.8. Instead of the relative-motion approximation (the wave pressure
lumped at the Smith depth :math:`d^*` and the breadth factor :math:`C_e`,
§5.2), the sectional vertical wave force is integrated over the contour
:math:`C` of each station (both halves, normals into the fluid), per unit wave
amplitude:

.. math:: F'_{FK}(x)=-\\rho g\\,e^{-ikx\\cos\\mu}\\int_Ce^{kz}e^{-iky\\sin\\mu}\\,n_z\\,dl,

.. math:: F'_D(x)=\\rho\\,\\omega\\,\\omega_e\\,e^{-ikx\\cos\\mu}
          \\int_C\\hat\\varphi_3\\,(n_z-in_y\\sin\\mu)\\,e^{kz}e^{-iky\\sin\\mu}\\,dl,

with :math:`\\hat\\varphi_3` the 2-D heave radiation potential per unit
velocity at the encounter frequency (Frank, :func:`sections.frank.radiation_potentials`;
for :math:`\\omega_e<0` its complex conjugate, the convention of the signed
encounter frequency, §5.1). The speed part of the diffraction force is STF's
:math:`-\\frac{U}{i\\omega_e}\\partial_xF'_D`, an exact derivative that the
engine integrates to boundary values (:func:`stripcore.fukuda.operator`); it
yields STF's :math:`\\frac{U}{i\\omega_e}F'_D(x_A)` transom term with
``end_terms=True``.

Accuracy: the contour integrals are exact integrals over the straight Frank
panels (potential constant per panel) of two panellings, :math:`N` and
:math:`2N` (the route's automatic count), combined by Richardson
extrapolation like the route's added mass and damping. The
potentials are computed on the |omega_e| table of the section coefficients
and interpolated per panel (cubic spline in :math:`\\ln\\omega`); the
interpolation error of the diffraction force is measured at the table
midpoints on the midship station (``table_error``).

Check: on a wall-sided section with a flat bottom the Froude–Krylov force is
:math:`2\\rho g y_we^{-kT}C_e` exactly and, in head seas, the diffraction
force at zero speed is :math:`(-\\omega^2m'+i\\omega N')e^{-kT}`: the
relative-motion excitation with :math:`d^*=T` (a test checks both).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

EXCITATIONS = ("relative_motion", "stf")


@dataclass
class SectionalExcitation:
    """Result of :func:`stf_excitation`.

    Attributes
    ----------
    froude_krylov, diffraction : ndarray, shape (cases, n_stations), complex
        :math:`F'_{FK}` and :math:`F'_D` [N/m per m wave amplitude], with the
        phase :math:`e^{-ikx\\cos\\mu}` (wave crest at midship at t = 0).
    table_error : float
        Measured relative interpolation error of :math:`F'_D` (0 if exact).
    panels : list of tuple
        (N, 2N) body panels per half-section of each station (None for an end).
    seconds : float
        Wall time.
    """

    froude_krylov: np.ndarray
    diffraction: np.ndarray
    table_error: float
    panels: list
    seconds: float


def _panel_weights(pot, k, s_mu):
    """:math:`\\int_{S_p}e^{kz-iky\\sin\\mu}dl` over every straight panel p, shape (cases, panels).

    Exact on the panel: the exponent is linear along it, so the integral is
    :math:`L_pe^{E_m}\\,\\sinh(\\Delta E/2)/(\\Delta E/2)` with :math:`E_m` at the
    midpoint and :math:`\\Delta E=kL_p(n_y+in_z\\sin\\mu)` (panel direction
    :math:`i(n_y+in_z)`, fluid on its right). Polygonal sections (chines,
    boxes) are integrated exactly; the potentials are constant per panel, as
    in the panel method.
    """
    z, y = pot.z.values, pot.y.values
    nz, ny, L = pot.normal_z.values, pot.normal_y.values, pot.length.values
    em = np.exp(k[:, None] * z[None, :] - 1j * (k * s_mu)[:, None] * y[None, :])
    h = 0.5 * k[:, None] * L[None, :] * (ny[None, :] + 1j * nz[None, :] * s_mu[:, None])
    small = np.abs(h) < 1e-4
    with np.errstate(invalid="ignore", divide="ignore"):
        shc = np.where(small, 1.0 + h * h / 6.0, np.sinh(h) / np.where(small, 1.0, h))
    return em * shc * L[None, :]


def _contour_sums(pot, k, s_mu, c_mu, x, heave_phi):
    """Per case: (int e^{kz} e^{-iky s} n_z dl, int phi (n_z - i n_y s) e^{kz} e^{-iky s} dl) at station x,
    with the wave phase e^{-ikx cos mu}."""
    nz, ny = pot.normal_z.values, pot.normal_y.values
    w = _panel_weights(pot, k, s_mu)
    fk = (w * nz[None, :]).sum(1)
    fd = (heave_phi * (nz[None, :] - 1j * s_mu[:, None] * ny[None, :]) * w).sum(1)
    phase = np.exp(-1j * k * x * c_mu)
    return fk * phase, fd * phase


def _potentials(section, grid, g, n_panels, options):
    """Heave potentials (grid, panel) and the panel geometry of one panelling."""
    from sections.frank import radiation_potentials

    pot = radiation_potentials(section, grid, g=g, panels=n_panels, **options)
    return pot, pot.potential.sel(radiating_dof="Heave").values


def stf_excitation(hull_sections, x, omega, k, omega_e, mu, *, grid, rho=1025.0, g=9.81,
                   section_options=None) -> SectionalExcitation:
    """STF sectional Froude–Krylov and diffraction forces of every station (module docstring).

    Parameters
    ----------
    hull_sections : sequence of sections.Section or None
        Station sections (None: zero-area end, zero force).
    x : ndarray, shape (n_stations,)
        Station positions [m], midship axes.
    omega, k, omega_e, mu : ndarray, shape (cases,)
        Wave frequency [rad/s], wave number [rad/m], signed encounter frequency
        [rad/s] (not zero) and direction of propagation [rad] of each case.
    grid : ndarray
        Frequencies [rad/s] at which the potentials are computed (the
        |omega_e| table of :func:`stripcore.coefficients.section_coefficients`,
        or all distinct |omega_e|); interpolated to each case's |omega_e|.
    rho, g : float
    section_options : dict, optional
        Frank options (``tolerance``, ``irregular_frequency_removal``, panelling options).

    Returns
    -------
    SectionalExcitation
    """
    import time

    from sections.frank import choose_panel_count

    t0 = time.perf_counter()
    opts = dict(section_options or {})
    for key in ("dofs", "richardson", "panels", "singular_values"):
        opts.pop(key, None)
    omega, k, omega_e, mu = (np.asarray(v, float).ravel() for v in (omega, k, omega_e, mu))
    grid = np.unique(np.asarray(grid, float))
    s_mu, c_mu = np.sin(mu), np.cos(mu)
    awe = np.abs(omega_e)
    n_st = len(hull_sections)
    fk = np.zeros((omega.size, n_st), complex)
    fd = np.zeros((omega.size, n_st), complex)
    panels = [None] * n_st
    exact = grid.size == np.unique(awe).size and np.allclose(np.unique(awe), grid)
    lg = np.log(grid)
    present = [i for i, s in enumerate(hull_sections) if s is not None]
    probe = present[len(present) // 2] if present else None
    table_error = 0.0
    lid = opts.get("irregular_frequency_removal", opts.get("lid", True))
    tol = opts.get("tolerance")
    for i in present:
        sec = hull_sections[i]
        ckw = {"tolerance": tol} if tol is not None else {}
        n, _ = choose_panel_count(sec, grid ** 2 / g, lid=lid, dofs=("Heave",), **ckw)
        panels[i] = (n, 2 * n)
        sums = []
        for m in (n, 2 * n):
            pot, phi = _potentials(sec, grid, g, m, opts)
            if exact:
                phi_c = phi[np.searchsorted(grid, awe)]
            else:
                phi_c = CubicSpline(lg, phi, axis=0)(np.log(awe))
            phi_c = np.where((omega_e < 0)[:, None], phi_c.conj(), phi_c)
            sums.append(_contour_sums(pot, k, s_mu, c_mu, x[i], phi_c))
            if i == probe and not exact and m == 2 * n:
                table_error = _table_error(sec, grid, pot, phi, k, s_mu, c_mu, g, m, opts)
        (fk_n, fd_n), (fk_2n, fd_2n) = sums
        fk[:, i] = -rho * g * (2.0 * fk_2n - fk_n)
        fd[:, i] = rho * omega * omega_e * (2.0 * fd_2n - fd_n)
    return SectionalExcitation(fk, fd, float(table_error), panels, time.perf_counter() - t0)


def _table_error(section, grid, pot, phi, k, s_mu, c_mu, g, n_panels, opts):
    """Largest relative error of the interpolated diffraction integral at the table midpoints
    (every wave number and direction of the run), on one panelling."""
    mid = np.sqrt(grid[:-1] * grid[1:])
    pot_m, phi_m = _potentials(section, mid, g, n_panels, opts)
    phi_i = CubicSpline(np.log(grid), phi, axis=0)(np.log(mid))
    ku = np.unique(k)
    su = np.unique(np.round(s_mu, 12))
    err, ref = 0.0, 0.0
    nz, ny = pot.normal_z.values, pot.normal_y.values
    for s in su:
        w = _panel_weights(pot, ku, np.full(ku.size, s)) * (nz - 1j * s * ny)
        exact_ = phi_m @ w.T            # (mid, k)
        interp = phi_i @ w.T
        err = max(err, float(np.abs(interp - exact_).max()))
        ref = max(ref, float(np.abs(exact_).max()))
    return err / ref if ref > 0 else 0.0


__all__ = ["EXCITATIONS", "SectionalExcitation", "stf_excitation"]
