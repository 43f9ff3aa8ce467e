"""Sectional wave excitation of Salvesen–Tuck–Faltinsen type: exact Froude–Krylov plus diffraction.

docs/theory.md §5.8. Instead of the relative-motion approximation (the wave pressure
lumped at the Smith depth :math:`d^*` and the breadth factor :math:`C_e`,
§5.2), the sectional vertical wave force is integrated over the contour
:math:`C` of each station (both halves, normals into the fluid), per unit wave
amplitude:

.. math:: F'_{FK}(x)=-\\rho g\\,e^{-ikx\\cos\\mu}\\int_Ce^{kz}e^{-iky\\sin\\mu}\\,n_z\\,dl,

.. math:: F'_D(x)=\\rho\\,\\omega\\,\\omega_e\\,e^{-ikx\\cos\\mu}
          \\int_C\\hat\\varphi_3\\,(n_z-in_y\\sin\\mu)\\,e^{kz}e^{-iky\\sin\\mu}\\,dl,

with :math:`\\hat\\varphi_3` the 2-D heave radiation potential per unit
velocity at the encounter frequency (the Frank potentials of the section-coefficient run,
:class:`sections.frank.ContourPotentials`; for :math:`\\omega_e<0` its complex conjugate, the convention of the signed
encounter frequency, §5.1). The speed part of the diffraction force is STF's
:math:`-\\frac{U}{i\\omega_e}\\partial_xF'_D`, an exact derivative that the
engine integrates to boundary values (:func:`stripcore.strip.fukuda.operator`); it
yields STF's :math:`\\frac{U}{i\\omega_e}F'_D(x_A)` transom term with
``end_terms=True``.

Accuracy: the contour integrals are exact integrals over the straight Frank
panels (potential constant per panel). The potentials are those the section
coefficients were solved with (``section_coefficients(..., keep_potentials=True)``):
the same panellings, :math:`N` and :math:`2N` of the route's Richardson pair
(combined as :math:`2f_{2N}-f_N`, like the added mass and damping), or the one
panelling of a run with ``richardson=False``, on the same frequencies. No
station is solved again. Between the solved frequencies (the |omega_e| table)
the potentials are interpolated per panel (cubic spline in :math:`\\ln\\omega`);
the interpolation error of the diffraction force is measured at the table
midpoints on the midship station (``table_error``), against the potentials
the coefficient run solved there while measuring its own table error.

Check: on a wall-sided section with a flat bottom the Froude–Krylov force is
:math:`2\\rho g y_we^{-kT}C_e` exactly and, in head seas, the diffraction
force at zero speed is :math:`(-\\omega^2m'+i\\omega N')e^{-kT}`: the
relative-motion excitation with :math:`d^*=T` (a test checks both).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from .coefficients import midship_probe, table_midpoints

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
        Body panels per half-section of the panellings of each station: (N, 2N) for the
        Richardson pair, (N,) for a single panelling; None for an end.
    seconds : float
        Wall time.
    """

    froude_krylov: np.ndarray
    diffraction: np.ndarray
    table_error: float
    panels: list
    seconds: float


class _Contour:
    """Panel geometry and heave potentials of one panelling on the whole contour.

    The heave part of a :class:`sections.frank.ContourPotentials` recorded by the coefficient run:
    ``y, z, normal_y, normal_z, length`` (panel,), ``omega`` (n,), ``phi`` (n, panel) heave potential
    per unit velocity, ``panels`` body panels per half-section.
    """

    def __init__(self, y, z, normal_y, normal_z, length, omega, phi, panels):
        self.y, self.z, self.normal_y, self.normal_z, self.length = y, z, normal_y, normal_z, length
        self.omega, self.phi, self.panels = omega, phi, panels

    @classmethod
    def from_recorded(cls, pot):
        heave = pot.dofs.index("Heave")
        return cls(pot.y, pot.z, pot.normal_y, pot.normal_z, pot.length, pot.omega, pot.potential[:, heave],
                   int(pot.panels))

    def rows(self, omega):
        """Indices of the frequencies ``omega`` among the solved ones, or None if one is missing."""
        j = np.clip(np.searchsorted(self.omega, omega), 0, self.omega.size - 1)
        # the same floats in both (the table and its midpoints are formed the same way); 1e-12 for safety
        found = np.abs(self.omega[j] - omega) <= 1e-12 * omega
        return j if found.all() else None


def _panel_weights(pot, k, s_mu):
    """:math:`\\int_{S_p}e^{kz-iky\\sin\\mu}dl` over every straight panel p, shape (cases, panels).

    Exact on the panel: the exponent is linear along it, so the integral is
    :math:`L_pe^{E_m}\\,\\sinh(\\Delta E/2)/(\\Delta E/2)` with :math:`E_m` at the
    midpoint and :math:`\\Delta E=kL_p(n_y+in_z\\sin\\mu)` (panel direction
    :math:`i(n_y+in_z)`, fluid on its right). Polygonal sections (chines,
    boxes) are integrated exactly; the potentials are constant per panel, as
    in the panel method.
    """
    z, y = pot.z, pot.y
    nz, ny, L = pot.normal_z, pot.normal_y, pot.length
    em = np.exp(k[:, None] * z[None, :] - 1j * (k * s_mu)[:, None] * y[None, :])
    h = 0.5 * k[:, None] * L[None, :] * (ny[None, :] + 1j * nz[None, :] * s_mu[:, None])
    small = np.abs(h) < 1e-4
    with np.errstate(invalid="ignore", divide="ignore"):
        shc = np.where(small, 1.0 + h * h / 6.0, np.sinh(h) / np.where(small, 1.0, h))
    return em * shc * L[None, :]


def _contour_sums(pot, pairs, c_mu, x, heave_phi):
    """Per case: (int e^{kz} e^{-iky s} n_z dl, int phi (n_z - i n_y s) e^{kz} e^{-iky s} dl) at station x,
    with the wave phase e^{-ikx cos mu}.

    ``pairs = (k, s, inverse)``: the distinct (wave number, sin mu) pairs of the cases and the case ->
    pair index. The panel weights depend on the pair only, and the cases of every speed share them, so
    they are formed once per pair (the exponentials are most of the work here).
    """
    ku, su, inv = pairs
    nz, ny = pot.normal_z, pot.normal_y
    w = _panel_weights(pot, ku, su)
    fk = (w * nz[None, :]).sum(1)[inv]
    fd = (heave_phi * ((nz[None, :] - 1j * su[:, None] * ny[None, :]) * w)[inv]).sum(1)
    phase = np.exp(-1j * ku[inv] * x * c_mu)
    return fk * phase, fd * phase


def stf_excitation(hull_sections, x, omega, k, omega_e, mu, *, grid, potentials=None, rho=1025.0,
                   g=9.81, section_options=None) -> SectionalExcitation:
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
        Frequencies [rad/s] at which the potentials were solved (the
        |omega_e| table of :func:`stripcore.strip.coefficients.section_coefficients`,
        or all distinct |omega_e|); interpolated to each case's |omega_e|.
    potentials : sequence
        The heave potentials of the coefficient run,
        ``section_coefficients(..., method="frank", keep_potentials=True).potentials``:
        per station None (end) or the tuple of
        :class:`sections.frank.ContourPotentials` of its panellings
        (``(coarse, fine)`` of the Richardson pair, or one) at (at least) the
        frequencies ``grid``, and on the midship station also at the table
        midpoints (for ``table_error``).
    rho, g : float
    section_options : dict, optional
        Must be empty: the potentials carry the route options of the run
        that solved them (nothing is solved here).

    Returns
    -------
    SectionalExcitation

    Raises
    ------
    ValueError
        ``potentials`` missing, or without a frequency of ``grid``, at a station.
    """
    import time

    t0 = time.perf_counter()
    omega, k, omega_e, mu = (np.asarray(v, float).ravel() for v in (omega, k, omega_e, mu))
    grid = np.unique(np.asarray(grid, float))
    if section_options:
        raise ValueError(f"stf_excitation: section_options {sorted(section_options)} have no effect: the potentials "
                         "carry the options of the coefficient run that solved them")
    if potentials is None or len(potentials) != len(hull_sections):
        raise ValueError("stf_excitation: potentials must be the coefficient run's, one entry per station "
                         "(section_coefficients(..., method='frank', keep_potentials=True).potentials)")
    s_mu, c_mu = np.sin(mu), np.cos(mu)
    awe = np.abs(omega_e)
    n_st = len(hull_sections)
    fk = np.zeros((omega.size, n_st), complex)
    fd = np.zeros((omega.size, n_st), complex)
    panels = [None] * n_st
    exact = grid.size == np.unique(awe).size and np.allclose(np.unique(awe), grid)
    mid = table_midpoints(grid)
    pu, inv = np.unique(np.stack([k, s_mu], axis=1), axis=0, return_inverse=True)
    pairs = (pu[:, 0], pu[:, 1], inv.ravel())
    if exact:
        rows_c = np.searchsorted(grid, awe)
    else:
        # The spline in ln(omega) is linear in the data: its map from the table to the cases' |omega_e|,
        # formed once, replaces one spline fit per station and panelling (same values to round-off)
        spline_c = CubicSpline(np.log(grid), np.eye(grid.size), axis=0)(np.log(awe))
    present = [i for i, s in enumerate(hull_sections) if s is not None]
    probe = midship_probe(present) if present else None
    table_error = 0.0
    for i in present:
        contours, rows = _recorded(potentials[i], i, grid)
        panels[i] = tuple(c.panels for c in contours)
        sums = []
        for pot, r in zip(contours, rows):
            phi = pot.phi[r]
            phi_c = phi[rows_c] if exact else spline_c @ phi
            phi_c = np.where((omega_e < 0)[:, None], phi_c.conj(), phi_c)
            sums.append(_contour_sums(pot, pairs, c_mu, x[i], phi_c))
        if i == probe and not exact:
            finest = contours[-1]
            mid_rows = finest.rows(mid)
            if mid_rows is None:
                raise ValueError(f"stf_excitation: the potentials of station {i} (the midship probe) miss the "
                                 "table midpoints the coefficient run measured its table error at")
            table_error = _table_error(grid, mid, finest, finest.phi[rows[-1]], finest.phi[mid_rows], k, s_mu)
        (fk_f, fd_f) = sums[-1]
        if len(sums) == 2:       # the Richardson pair, combined as the coefficients are
            (fk_c, fd_c) = sums[0]
            fk_f, fd_f = 2.0 * fk_f - fk_c, 2.0 * fd_f - fd_c
        fk[:, i] = -rho * g * fk_f
        fd[:, i] = rho * omega * omega_e * fd_f
    return SectionalExcitation(fk, fd, float(table_error), panels, time.perf_counter() - t0)


def _recorded(recorded, i, grid):
    """The heave contours (coarse first) of station i's coefficient run and their rows at ``grid``."""
    if recorded is None or len(recorded) not in (1, 2):
        raise ValueError(f"stf_excitation: potentials[{i}] must be the panellings of the Frank coefficient run "
                         f"(one, or the Richardson pair), got {recorded!r}")
    contours = [_Contour.from_recorded(p) for p in recorded]
    rows = [c.rows(grid) for c in contours]
    if any(r is None for r in rows):
        raise ValueError(f"stf_excitation: the recorded potentials of station {i} miss frequencies of grid")
    return contours, rows


def _table_error(grid, mid, pot, phi, phi_m, k, s_mu):
    """Largest relative error of the interpolated diffraction integral at the table midpoints ``mid``
    (every wave number and direction of the run) on one panelling: ``phi`` the potentials on the table,
    ``phi_m`` those solved at the midpoints."""
    phi_i = CubicSpline(np.log(grid), phi, axis=0)(np.log(mid))
    ku = np.unique(k)
    su = np.unique(np.round(s_mu, 12))
    err, ref = 0.0, 0.0
    nz, ny = pot.normal_z, pot.normal_y
    for s in su:
        w = _panel_weights(pot, ku, np.full(ku.size, s)) * (nz - 1j * s * ny)
        exact_ = phi_m @ w.T            # (mid, k)
        interp = phi_i @ w.T
        err = max(err, float(np.abs(interp - exact_).max()))
        ref = max(ref, float(np.abs(exact_).max()))
    return err / ref if ref > 0 else 0.0


__all__ = ["EXCITATIONS", "SectionalExcitation", "stf_excitation"]
