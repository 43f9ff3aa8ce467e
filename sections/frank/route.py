"""The ``"frank"`` section route: :func:`solve_frank` (arrays), :func:`frank_radiation` (its Dataset),
:func:`frank_coefficients`, the beam-sea :func:`wave_excitation`, :func:`radiation_potentials` and the
irregular-frequency estimates.

:func:`solve_frank` is registered in :data:`sections.radiation.SOLVERS` and :func:`frank_radiation`
in :data:`sections.radiation.ROUTES` under ``"frank"``.
"""
from __future__ import annotations

import numpy as np

from ..dataset import DOFS, radiation_dataset
from ..errors import FrankInputError
from ..radiation import register, register_solver, validate_omega
from ..solution import SectionSolution
from ..guards import FLAG_HIGH_FREQUENCY_RULE
from .accuracy import DEFAULT_TOLERANCE, PART_FLOOR, _as_section, _check_options, _Run, choose_panel_count
from .solution import _MIRROR_PARITY, _contour_geometry, _mirror_potentials


def irregular_wavenumbers(section, n_modes=4):
    """Rectangle estimate of the first irregular wave numbers of a section [1/m] (docs/theory.md §4.8).

    :math:`K_n=\\frac{n\\pi}{B}\\coth\\frac{n\\pi T_e}{B}` with the beam
    :math:`B` and the area-equivalent draught :math:`T_e=A/B` (exact for a
    rectangle; 1.86 vs 1.82 for the semicircle's first heave value). Odd
    :math:`n` are symmetric (heave), even :math:`n` antisymmetric (sway, roll).

    Returns
    -------
    ndarray, shape (n_modes,)
    """
    B = section.beam
    Te = section.area / B
    n = np.arange(1, n_modes + 1)
    return n * np.pi / B / np.tanh(n * np.pi * Te / B)


def near_irregular_frequency(section, K, band=0.02):
    """True where ``K`` lies within ``band`` (relative) of an estimated irregular wave number."""
    Kn = irregular_wavenumbers(section, 8)
    K = np.atleast_1d(K)
    return (np.abs(K[:, None] / Kn[None, :] - 1.0) < band).any(axis=1)


def _flags(run, b, b_far, rho):
    """The ``flag`` diagnostic (bits 2, 4 and 16 of ``_attrs``' ``flag_meaning``) per frequency.

    Absolute floors in the natural scale rho A omega (times y_w^2 for roll), so that a mode that
    does not radiate (roll of a circle) is not flagged for round-off. Bits 1 and 8 (negative
    damping) are set by :func:`sections.guards.guard_damping`, which every registered route's
    result passes through.
    """
    sec = run.section
    flag = np.zeros(run.omega.size, dtype=np.int64)
    idx = [DOFS.index(d) for d in run.dofs]
    diag = np.stack([b[:, 0, 0], b[:, 1, 1], b[:, 2, 2]], axis=1)[:, idx]
    b_far = b_far[:, idx]
    floor = (rho * sec.area * run.omega[:, None]
             * np.array([1.0, 1.0, sec.half_breadth**2])[None, idx])
    mismatch = np.abs(diag - b_far) > 0.05 * np.abs(b_far) + 1e-3 * floor
    flag |= np.where(mismatch.any(axis=1), 2, 0)
    if not run.lid:
        flag |= np.where(near_irregular_frequency(run.section, run.K), 4, 0)
    return flag | high_frequency_flag(run)


def high_frequency_flag(run):
    """Bit 16 of ``flag`` where the high-frequency rule gave the coefficients (beyond the panel resolution)."""
    return np.where(run.beyond, FLAG_HIGH_FREQUENCY_RULE, 0).astype(np.int64)


#: Relative round-off bound of the Frank damping in the damping guard (see ``_attrs``).
FRANK_DAMPING_RESOLUTION = 1e-5


def _attrs(run):
    return {
        "panels": int(run.panel_counts[-1]),
        "panels_coarse": int(run.panel_counts[0]) if run.richardson else None,
        "lid_panels": int(run.lid_counts[-1]),
        "irregular_frequency_removal": bool(run.lid),
        "tolerance": run.tolerance,
        "richardson": bool(run.richardson),
        "error_estimate": run.error_estimate if np.isfinite(run.error_estimate) else None,
        "flag_meaning": "bit 1: negative damping beyond round-off, set to zero; bit 2: pressure vs far-field "
                        "damping differ > 5 %; bit 4: within 2 % of an estimated irregular frequency and no lid; "
                        "bit 8: negative damping within round-off, set to zero; bit 16: beyond the panel "
                        "resolution, high-frequency rule",
        # the round-off bound of the damping guard (sections.guards): the Frank damping is resolved to about
        # 1e-5 of max(omega |a|, rho A omega) (measured: up to 3e-6 at fixed N = 16 with the lid, KR <= 6;
        # 2e-7 at the automatic count), and the automatic count controls it to tolerance x PART_FLOOR
        "damping_resolution": max(FRANK_DAMPING_RESOLUTION, run.tolerance * PART_FLOOR),
        "resolution_wavenumber": run.resolution_wavenumber,
        "high_frequency_rule": int(np.count_nonzero(run.beyond)),
    }


def frank_coefficients(section, omega, *, rho=1025.0, g=9.81, return_potentials=False, **options):
    """Added mass and damping of the ``"frank"`` route as plain arrays (no Dataset).

    A thin form of :func:`solve_frank` (``infinite_frequency=False,
    far_field=False``) that returns the arrays alone; optionally with the
    radiation potentials of the panellings solved.

    Parameters
    ----------
    section : Section or ConformalMap
    omega : array_like
        Radian frequencies [rad/s], > 0.
    rho, g : float
        Density [kg/m³] and gravity [m/s²].
    return_potentials : bool, default False
        Also return the radiation potentials of the requested dofs on every
        panelling of the run (the same solves; the kernel then also forms
        :math:`\\sum_jP_{ij}\\gamma_j` on the body panels: no measurable
        extra time in strip theory's heave-only station solves).
    **options
        The options of :func:`frank_radiation` (``panels``, ``tolerance``,
        ``irregular_frequency_removal``/``lid``, ``richardson``, ``dofs``, panelling options).

    Returns
    -------
    added_mass, damping : ndarray, shape (n_omega, n_dofs, n_dofs)
        :math:`a_{jk}`, :math:`b_{jk}` [SI per unit length] for the requested
        dofs in dataset order (default sway, heave, roll), as in the Dataset
        of :func:`frank_radiation`.
    potentials : tuple of ContourPotentials
        Only with ``return_potentials=True``: one per panelling, the coarse
        :math:`N` first and the fine :math:`2N` second (one element with
        ``richardson=False``), at the frequencies ``omega`` as given. The
        coefficients are the Richardson combination of the two; the
        potentials are those of each panelling (no pointwise extrapolation).
    """
    _check_options(options)
    options.pop("singular_values", None)
    keep = bool(return_potentials)
    sol = solve_frank(section, omega, rho=rho, g=g, infinite_frequency=False, far_field=False, potentials=keep,
                      **options)
    if keep:
        return sol.added_mass, sol.damping, sol.potentials
    return sol.added_mass, sol.damping


@register("frank")
def frank_radiation(section, omega, *, rho, g, **options):
    """``sections.radiation(..., method="frank")``: Frank close-fit panel method (docs/theory.md §4).

    Parameters
    ----------
    section : Section or ConformalMap
        Half-section offsets (a mapping is traced at 201 points).
    omega : ndarray
        Radian frequencies [rad/s], > 0 (validated by :func:`sections.radiation`).
    rho, g : float
        Density [kg/m³] and gravity [m/s²].
    panels : "auto" or int, default "auto"
        Body panels per half-section :math:`N` (the Richardson pair uses
        :math:`N` and :math:`2N`); ``"auto"`` picks :math:`N` with
        :func:`choose_panel_count` to meet ``tolerance``.
    tolerance : float, default 2e-3
        Target relative error of the added mass and damping of the requested
        dofs (heave, sway, roll, sway–roll) for ``panels="auto"``; see
        :func:`choose_panel_count` and the notes of :mod:`sections.frank` on the measured
        accuracy of this default.
    irregular_frequency_removal : bool, default True
        Interior lid with the zero-vertical-velocity condition (§4.8).
        (``lid=`` is an alias.)
    richardson : bool, default True
        Return :math:`2f_{2N}-f_N`; otherwise the plain :math:`N`-panel result.
    dofs : sequence of str, optional
        Subset of ``("Sway", "Heave", "Roll")`` (default all). Only the
        symmetry classes of the requested dofs are solved (Heave: the
        symmetric class; Sway or Roll: the antisymmetric class), the
        automatic panel count considers only their coefficients, and the
        Dataset holds only these dofs (as the mapping routes do). Strip
        theory of vertical motions needs ``dofs=("Heave",)``, which costs
        about half the full solve. The entries equal those of the full
        solve on the same panelling (to round-off).
    singular_values : bool, default False
        Add ``min_singular_value`` (omega, symmetry_class) to the output: the
        smallest singular value of the symmetric / antisymmetric system
        matrices of the finer panelling (it dips at irregular frequencies;
        nan for a class that ``dofs`` leaves out).
    waterline_clustering, bilge_clustering : float, default 1.0
    interpolation : {"auto", "pchip", "linear"}
        Panelling options (:func:`panelling`).

    Returns
    -------
    xarray.Dataset
        The schema of :func:`sections.dataset.radiation_dataset`, with
        ``added_mass_infinite_frequency`` (:math:`K\\to\\infty`,
        :math:`G=\\ln(r/r_1)`), diagnostics ``radiation_damping_far_field``
        (omega, radiating_dof) :math:`=\\rho g^2\\bar A^2/\\omega^3` (energy
        check, §7.5) and ``flag`` (omega; bit 1 negative damping, bit 2
        pressure and far-field damping differ by > 5 %, bit 4 within 2 % of an
        estimated irregular frequency without the lid), and attributes
        ``panels`` (body panels per half-section of the finer panelling,
        :math:`2N`), ``panels_coarse`` (:math:`N`), ``lid_panels`` (of the
        finer panelling), ``irregular_frequency_removal``, ``tolerance``,
        ``richardson``, ``error_estimate`` (estimated normalised error for
        ``panels="auto"``).

    Raises
    ------
    InvalidSectionError
        Bad offsets (from :class:`Section`).
    FrankInputError
        Bad option values (a ``ValueError``).
    FrankSolveError
        Singular panel system or non-finite result (a ``ValueError``; not
        seen in the fuzz tests, listed for completeness).
    """
    _check_options(options)
    return radiation_dataset(solve_frank(section, omega, rho=rho, g=g, **options))


@register_solver("frank", lenient={"high_frequency": "rule"},
                 coefficients_only={"infinite_frequency": False, "far_field": False})
def solve_frank(section, omega, *, rho=1025.0, g=9.81, dofs=None, infinite_frequency=True, far_field=True,
                potentials=False, **options) -> SectionSolution:
    """The ``"frank"`` route as arrays: a :class:`sections.solution.SectionSolution`.

    The numerics of :func:`frank_radiation` (whose Dataset is
    ``radiation_dataset(solve_frank(...))``); strip theory calls it once per
    station and switches off what it does not use.

    Parameters
    ----------
    section : Section or ConformalMap
        Half-section offsets (a mapping is traced at 201 points).
    omega : array_like
        Radian frequencies [rad/s], > 0.
    rho, g : float
        Density [kg/m³] and gravity [m/s²].
    dofs : sequence of str, optional
        Subset of ``("Sway", "Heave", "Roll")`` (default all); only their
        symmetry classes are solved (see :func:`frank_radiation`).
    infinite_frequency : bool, default True
        Solve the :math:`K\\to\\infty` problem for ``added_mass_infinite_frequency``
        (two more real solves per panelling); False leaves it None.
    far_field : bool, default True
        Form the far-field wave amplitude ratio and the diagnostics
        ``radiation_damping_far_field`` and ``flag``; False leaves
        ``wave_amplitude_ratio`` None and the two diagnostics out.
    potentials : bool, default False
        Keep the radiation potentials of the requested dofs on every
        panelling solved, as the tuple of :class:`ContourPotentials`
        (coarse :math:`N` first) in ``potentials``.
    high_frequency : {"raise", "rule"}, default "raise"
        Frequencies beyond the panel resolution, :math:`Kl_w>1` with
        :math:`l_w` the waterline panel of the coarse panelling (attribute
        ``resolution_wavenumber``): ``"raise"`` refuses them with a
        :class:`FrankInputError` naming the frequency, the panel and the
        rule; ``"rule"`` (what ``lenient=True`` sets) solves up to the
        resolution and takes the high-frequency rule beyond it,
        :math:`a=a_\\infty+(a_l-a_\\infty)K_l/K`, :math:`b=b_lK_l/K`
        (``flag`` bit 16; ``attrs["high_frequency_rule"]`` counts them).
        Frequencies with :math:`K\\max(y_w,T)<10^{-10}` are refused either way.
    negative_damping : {"raise", "zero"}, default "raise"
        A negative diagonal damping beyond round-off: refused, or set to
        zero and flagged (:func:`sections.guards.guard_damping`).
    **options
        The options of :func:`frank_radiation`: ``panels``, ``tolerance``,
        ``irregular_frequency_removal`` / ``lid``, ``richardson``,
        ``singular_values`` (adds the diagnostic ``min_singular_value`` with
        dims ``("omega", "symmetry_class")``), panelling options.

    Returns
    -------
    SectionSolution
        ``method="frank"``; ``attrs`` those of the Dataset (panel counts,
        tolerance, ``error_estimate``, ``flag_meaning``); ``section`` the
        section solved.

    Raises
    ------
    FrankInputError
        Bad option values; FrankSolveError: singular panel system or non-finite result.
    """
    _check_options(options)
    if isinstance(rho, (bool, np.bool_)) or not isinstance(rho, (int, float, np.integer, np.floating)) \
            or not (np.isfinite(rho) and rho > 0):
        raise FrankInputError(f"frank: rho must be positive and finite, got {rho!r}")
    sv = bool(options.pop("singular_values", False))
    keep = bool(potentials)
    run = _Run(section, validate_omega(omega), g, dofs=dofs, singular_values=sv, diffraction=False,
               infinite_frequency=bool(infinite_frequency), potentials=keep, **options)
    a, b = run.coefficients(rho)
    idx = [DOFS.index(d) for d in run.dofs]
    diagnostics, coords = {}, {}
    ratio = None
    if far_field:
        b_far = rho * g**2 * run.A**2 / run.omega[:, None] ** 3
        diagnostics["radiation_damping_far_field"] = (("omega", "radiating_dof"), b_far[:, idx])
        diagnostics["flag"] = (("omega",), _flags(run, b, b_far, rho))
        ratio = run.A[:, idx]
    elif run.beyond.any():
        diagnostics["flag"] = (("omega",), high_frequency_flag(run))
    if sv:
        diagnostics["min_singular_value"] = (("omega", "symmetry_class"), run.fine.sv)
        coords["symmetry_class"] = np.array(["symmetric", "antisymmetric"])
    return SectionSolution(
        omega=run.omega, dofs=tuple(run.dofs), added_mass=a[:, idx][:, :, idx], damping=b[:, idx][:, :, idx],
        method="frank", rho=float(rho), g=float(g), wave_amplitude_ratio=ratio,
        added_mass_infinite_frequency=rho * run.Z_inf[idx][:, idx] if infinite_frequency else None,
        diagnostics=diagnostics, attrs=_attrs(run), section=run.section, coords=coords,
        potentials=run.contour_potentials() if keep else None)


def wave_excitation(section, omega, *, rho=1025.0, g=9.81, **options):
    """Sectional wave excitation in beam seas (docs/theory.md §4.7), per unit wave amplitude.

    Incident wave travelling toward +y (from starboard, :math:`\\mu=90^\\circ`)
    with its crest at :math:`O` at :math:`t=0`:
    :math:`\\varphi_I=\\frac{ig\\zeta_a}{\\omega}e^{Kz}e^{-iKy}`,
    :math:`\\zeta=\\zeta_ae^{i(\\omega t-Ky)}`. Forces on the body
    :math:`F_j=i\\omega\\rho\\int_C\\Phi\\,n_j\\,dl` (time factor :math:`e^{i\\omega t}`):

    * Froude–Krylov :math:`F^{FK}_j=i\\omega\\rho\\int_C\\varphi_In_j\\,dl`;
    * diffraction, direct: :math:`A\\gamma^D=-\\partial_n\\varphi_I`,
      :math:`F^D_j=i\\omega\\rho\\int_C\\Phi^Dn_j\\,dl`;
    * diffraction, Haskind: :math:`F^D_j=-i\\omega\\rho\\int_C\\hat\\varphi_j\\partial_n\\varphi_I\\,dl`
      with the radiation potentials :math:`\\hat\\varphi_j` per unit velocity.

    Parameters
    ----------
    section : Section
    omega : float or array_like
        Radian frequencies [rad/s], > 0.
    rho, g : float
        Density [kg/m³] and gravity [m/s²].
    **options
        As for the ``"frank"`` route (``panels``, ``tolerance``,
        ``irregular_frequency_removal``, ``richardson``...).

    Returns
    -------
    xarray.Dataset
        Dims ``(omega, influenced_dof)``; complex variables
        ``froude_krylov``, ``diffraction`` (direct), ``diffraction_haskind``,
        ``excitation`` (= FK + direct diffraction), in N/m per m of wave
        amplitude (roll: N m/m per m); the far-field Haskind check
        ``excitation_far_field`` :math:`=\\rho g\\bar A_j/K` (magnitude, the
        radiated amplitude toward the incoming waves, §4.7). Heave
        :math:`|F_3|\\to\\rho gB` as :math:`K\\to0`.
    """
    import xarray as xr

    _check_options(options)
    options.pop("singular_values", None)
    if options.get("dofs") is not None:
        raise FrankInputError("frank: wave_excitation solves all dofs; the dofs option is for the radiation route")
    run = _Run(section, omega, g, **options)
    w = run.omega
    scale = rho * g
    data = {
        "froude_krylov": (("omega", "influenced_dof"), scale * run.fk),
        "diffraction": (("omega", "influenced_dof"), scale * run.fd),
        "diffraction_haskind": (("omega", "influenced_dof"), scale * run.fh),
        "excitation": (("omega", "influenced_dof"), scale * (run.fk + run.fd)),
        "excitation_far_field": (("omega", "influenced_dof"), rho * g * run.A / run.K[:, None]),
    }
    for k in data:
        data[k] = data[k] + ({"units": "N/m per m (Roll: N m/m per m)"},)
    attrs = _attrs(run)
    attrs = {k: v for k, v in attrs.items() if v is not None}
    attrs.update({"rho": rho, "g": g, "method": "frank",
                  "wave": "beam sea toward +y: zeta = zeta_a exp(i(omega t - K y)); time factor exp(+i omega t)"})
    return xr.Dataset(data, coords={"omega": ("omega", w, {"units": "rad/s"}),
                                    "wavenumber": ("omega", run.K, {"units": "rad/m"}),
                                    "influenced_dof": list(DOFS)}, attrs=attrs)


def radiation_potentials(section, omega, *, g=9.81, panels=None, **options):
    """Radiation potentials per unit velocity on the section contour (docs/theory.md §4.6, §5.8).

    :math:`\\hat\\varphi_k=\\sum_jP_{ij}\\gamma^{(k)}_j` at the body panel
    midpoints, for both halves of the contour (port panels are the mirror
    images: heave even, sway and roll odd), ordered from the port waterline
    through the keel to the starboard waterline. These are the potentials of
    one panelling (no Richardson extrapolation is possible pointwise); with
    ``panels=None`` the finer panelling of the automatic choice is used.

    Parameters
    ----------
    section : Section
    omega : float or array_like
        Radian frequencies [rad/s] (in strip theory :math:`|\\omega_e|`).
    g : float
        Gravity [m/s²].
    panels : int, optional
        Body panels per half-section; default twice the automatic count.
    **options
        ``tolerance``, ``irregular_frequency_removal``, panelling options.

    Returns
    -------
    xarray.Dataset
        ``potential`` (omega, radiating_dof, panel) complex [m per m/s;
        roll m² per rad/s]; coordinates ``y``, ``z`` (midpoints) [m],
        ``normal_y``, ``normal_z`` (into the fluid), ``length`` [m], ``n4``
        :math:`=yn_z-zn_y` [m]. Integrals over the contour are sums over
        ``panel`` weighted by ``length``.
    """
    import xarray as xr

    _check_options(options)
    options.pop("singular_values", None)
    options.pop("richardson", None)
    if options.get("dofs") is not None:
        raise FrankInputError("frank: radiation_potentials solves all dofs; the dofs option is for the radiation route")
    if panels is None:
        sec = _as_section(section)
        om = validate_omega(omega)
        n, _ = choose_panel_count(sec, om**2 / g, options.get("tolerance", DEFAULT_TOLERANCE),
                                  lid=options.get("irregular_frequency_removal", options.get("lid", True)))
        panels = 2 * n
    run = _Run(section, omega, g, panels=panels, richardson=False, potentials=True, **options)
    pm = run.fine.panelling
    phi_full = _mirror_potentials(run.fine.phi, _MIRROR_PARITY)     # (n, 3, 2 nb); starboard (n, 3, nb)
    y, z, ny, nz, Lf = _contour_geometry(pm)
    return xr.Dataset(
        {"potential": (("omega", "radiating_dof", "panel"), phi_full,
                       {"units": "m per unit velocity (Roll: m^2 per rad/s)"})},
        coords={"omega": ("omega", run.omega, {"units": "rad/s"}),
                "wavenumber": ("omega", run.K, {"units": "rad/m"}),
                "radiating_dof": list(DOFS), "panel": np.arange(y.size),
                "y": ("panel", y, {"units": "m"}), "z": ("panel", z, {"units": "m"}),
                "normal_y": ("panel", ny), "normal_z": ("panel", nz),
                "length": ("panel", Lf, {"units": "m"}), "n4": ("panel", y * nz - z * ny, {"units": "m"})},
        attrs={"method": "frank", "panels": int(pm.n_body), "lid_panels": int(pm.n_lid),
               "irregular_frequency_removal": int(run.lid), "g": g,
               "conventions": "time factor exp(+i omega t); normals into the fluid; "
                              "phi per unit velocity of sway (+y), heave (+z), roll (n4 = y nz - z ny)"})
