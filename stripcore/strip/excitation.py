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
velocity at the encounter frequency (Frank, :func:`sections.frank.radiation_potentials`;
for :math:`\\omega_e<0` its complex conjugate, the convention of the signed
encounter frequency, §5.1). The speed part of the diffraction force is STF's
:math:`-\\frac{U}{i\\omega_e}\\partial_xF'_D`, an exact derivative that the
engine integrates to boundary values (:func:`stripcore.fukuda.operator`); it
yields STF's :math:`\\frac{U}{i\\omega_e}F'_D(x_A)` transom term with
``end_terms=True``.

Accuracy: the contour integrals are exact integrals over the straight Frank
panels (potential constant per panel) of two panellings, :math:`N` and
:math:`2N` (the route's automatic count for heave), combined by Richardson
extrapolation like the route's added mass and damping. The
potentials are those of the |omega_e| table of the section coefficients,
interpolated per panel (cubic spline in :math:`\\ln\\omega`); the
interpolation error of the diffraction force is measured at the table
midpoints on the midship station (``table_error``), against potentials solved
at the midpoints.

Where the potentials come from: :func:`stripcore.rao` has the section
coefficients keep the heave potentials of their own solves
(``section_coefficients(..., keep_potentials=True)``: both panellings on the
table, and on the midship probe also at the table midpoints), and
:func:`stf_excitation` takes :math:`N`, the :math:`N` potentials and, where
they are the same panelling, the :math:`2N` ones from there instead of
choosing :math:`N` and solving again. Its :math:`2N` panelling is the
standalone ``panelling(section, 2N)``, while the coefficient run's fine
panelling doubles the coarse piece counts exactly: the same on smooth
contours, but where corners split the contour the standalone allocation may
differ (about half the Series 60 stations; the forces then differ by up to
~2e-3 of a station's largest, the size of the discretisation error). There
the :math:`2N` potentials are still solved here (heave alone, at the
frequencies the run solved), so that the forces are those of the
independent path to round-off. Without recorded potentials,
:func:`stf_excitation` chooses :math:`N` and solves both panellings itself
(:func:`sections.frank.radiation_potentials`).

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


class _Contour:
    """Panel geometry and heave potentials of one panelling on the whole contour.

    The common form of :func:`sections.frank.radiation_potentials`' Dataset (the
    fallback) and of :class:`sections.frank.ContourPotentials` (recorded by the
    coefficient run); arrays as in both: ``y, z, normal_y, normal_z, length``
    (panel,), ``omega`` (n,), ``phi`` (n, panel) heave potential per unit velocity.
    """

    def __init__(self, y, z, normal_y, normal_z, length, omega, phi):
        self.y, self.z, self.normal_y, self.normal_z, self.length = y, z, normal_y, normal_z, length
        self.omega, self.phi = omega, phi

    @classmethod
    def from_dataset(cls, pot):
        return cls(pot.y.values, pot.z.values, pot.normal_y.values, pot.normal_z.values, pot.length.values,
                   pot.omega.values, pot.potential.sel(radiating_dof="Heave").values)

    @classmethod
    def from_recorded(cls, pot):
        heave = pot.dofs.index("Heave")
        return cls(pot.y, pot.z, pot.normal_y, pot.normal_z, pot.length, pot.omega, pot.potential[:, heave])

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


def _potentials(section, grid, g, n_panels, options):
    """Heave potentials and panel geometry (:class:`_Contour`) of the standalone panelling of
    ``n_panels`` body panels (``sections.frank.panelling(section, n_panels)``) at ``grid``."""
    from sections.frank import radiation_potentials

    return _Contour.from_dataset(radiation_potentials(section, grid, g=g, panels=n_panels, **options))


def _standalone_fine(section, omega, g, n_panels, options):
    """Heave potentials of the standalone panelling of ``n_panels`` at ``omega``, heave alone (the
    recorded fine panelling is an exact doubling of the coarse one, which may differ from it)."""
    from sections.frank import frank_coefficients

    _, _, (pot,) = frank_coefficients(section, omega, g=g, panels=n_panels, richardson=False, dofs=("Heave",),
                                      return_potentials=True, **options)
    return _Contour.from_recorded(pot)


def stf_excitation(hull_sections, x, omega, k, omega_e, mu, *, grid, rho=1025.0, g=9.81,
                   section_options=None, potentials=None) -> SectionalExcitation:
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
    potentials : sequence, optional
        The heave potentials recorded by the coefficient run,
        ``section_coefficients(..., method="frank", keep_potentials=True).potentials``:
        per station None (end) or ``(coarse, fine)``
        :class:`sections.frank.ContourPotentials` at (at least) the
        frequencies ``grid``, and on the midship station also at the table
        midpoints for ``table_error`` (solved here if absent). Their panel
        counts replace the automatic choice here; they must come from the
        heave-only run with the automatic panel count, the Richardson pair
        and the default panelling options (as :func:`stripcore.rao` checks)
        for the result to equal the one without them. Default: choose the
        panel count and solve every station here.

    Returns
    -------
    SectionalExcitation

    Raises
    ------
    ValueError
        ``potentials`` without the pair of panellings, or without a frequency of ``grid``, at a station.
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
    mid = np.sqrt(grid[:-1] * grid[1:])          # formed as in section_coefficients (same floats)
    pu, inv = np.unique(np.stack([k, s_mu], axis=1), axis=0, return_inverse=True)
    pairs = (pu[:, 0], pu[:, 1], inv.ravel())
    if exact:
        rows_c = np.searchsorted(grid, awe)
    else:
        # The spline in ln(omega) is linear in the data: its map from the table to the cases' |omega_e|,
        # formed once, replaces one spline fit per station and panelling (same values to round-off)
        spline_c = CubicSpline(lg, np.eye(grid.size), axis=0)(np.log(awe))
    present = [i for i, s in enumerate(hull_sections) if s is not None]
    probe = present[len(present) // 2] if present else None
    table_error = 0.0
    lid = opts.get("irregular_frequency_removal", opts.get("lid", True))
    tol = opts.get("tolerance")
    for i in present:
        sec = hull_sections[i]
        want_mid = i == probe and not exact
        if potentials is None:
            ckw = {"tolerance": tol} if tol is not None else {}
            n, _ = choose_panel_count(sec, grid ** 2 / g, lid=lid, dofs=("Heave",), **ckw)
            pair = [_potentials(sec, grid, g, m, opts) for m in (n, 2 * n)]
            rows = [np.arange(grid.size)] * 2
            mid_rows = None
        else:
            pair, rows, mid_rows, n = _recorded_pair(potentials[i], i, sec, grid, mid, want_mid, g, opts)
        panels[i] = (n, 2 * n)
        sums = []
        for m, pot, r in zip((n, 2 * n), pair, rows):
            phi = pot.phi[r]
            phi_c = phi[rows_c] if exact else spline_c @ phi
            phi_c = np.where((omega_e < 0)[:, None], phi_c.conj(), phi_c)
            sums.append(_contour_sums(pot, pairs, c_mu, x[i], phi_c))
            if want_mid and m == 2 * n:
                phi_m = None if mid_rows is None else pot.phi[mid_rows]
                table_error = _table_error(sec, grid, mid, pot, phi, k, s_mu, g, m, opts, phi_m)
        (fk_n, fd_n), (fk_2n, fd_2n) = sums
        fk[:, i] = -rho * g * (2.0 * fk_2n - fk_n)
        fd[:, i] = rho * omega * omega_e * (2.0 * fd_2n - fd_n)
    return SectionalExcitation(fk, fd, float(table_error), panels, time.perf_counter() - t0)


def _recorded_pair(recorded, i, section, grid, mid, want_mid, g, opts):
    """The (N, 2N) potentials of station i from the coefficient run: (pair, grid rows, midpoint rows
    of the fine one or None, N)."""
    if recorded is None or len(recorded) != 2:
        raise ValueError(f"stf_excitation: potentials[{i}] must be the (coarse, fine) pair of the Frank "
                         f"coefficient run (richardson=True), got {recorded!r}")
    coarse, fine = (_Contour.from_recorded(p) for p in recorded)
    n = int(recorded[0].panels)
    if not recorded[1].standalone:
        # The coefficient run's fine panelling doubles the coarse piece counts exactly (its Richardson
        # pair); on contours with corners panelling(section, 2N) alone may allocate the pieces otherwise,
        # and that standalone panelling is the one this excitation has always used (and was validated
        # with), so it is solved here, heave alone, at the frequencies the run solved.
        fine = _standalone_fine(section, fine.omega, g, 2 * n, opts)
    rows = [coarse.rows(grid), fine.rows(grid)]
    if rows[0] is None or rows[1] is None:
        raise ValueError(f"stf_excitation: the recorded potentials of station {i} miss frequencies of grid")
    mid_rows = fine.rows(mid) if want_mid and mid.size else None
    return (coarse, fine), rows, mid_rows, n


def _table_error(section, grid, mid, pot, phi, k, s_mu, g, n_panels, opts, phi_m=None):
    """Largest relative error of the interpolated diffraction integral at the table midpoints ``mid``
    (every wave number and direction of the run), on one panelling. ``phi_m``: the potentials at the
    midpoints on that panelling if already solved (else solved here)."""
    if phi_m is None:
        phi_m = _potentials(section, mid, g, n_panels, opts).phi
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
