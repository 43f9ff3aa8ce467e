"""DTMB 5512, Fn 0.28: sensitivity of the strip-theory heave to inputs and options (investigation record).

Why is stripcore's heave at Fn 0.28, λ/L 0.846 (0.240) below the tank test
(0.356, Irvine et al. 2008)? This module reruns :mod:`validation.dtmb5512`
with one input or option changed at a time and prints heave/ζ on a λ/L grid
and the deviations at the measured points (λ/L >= 0.8). It is not part of the
test suite; run it with::

    python -m validation.dtmb5512_sensitivity              # strip-theory variants (~1 min)
    python -m validation.dtmb5512_sensitivity --capytaine  # plus the 3-D Capytaine checks

Variants (docs/theory.md sections in brackets):

* transom (§5.8): the hull of :func:`validation.dtmb5512.hull` starts at the dry
  station x = -1.52 m, so m'(x_A) = 0 and the end terms vanish although
  ``end_terms=True`` is the default; starting at the last wet stations
  (x_A = -1.51 m, transom immersion 0.004 m; -1.50 m, 0.013 m) applies them;
  ``end_terms=False`` drops them;
* sonar dome: the detached loop (part 1, x = 1.525-1.535 m) joined to part 0
  by a centreline web 0.1 mm thick (in heave a web on the symmetry plane
  carries no flux, so this is the single contour of the dome plus stem);
* mass (§5.6, §5.10): k_yy 0.25 L and 0.24 L, KG ± 0.02 m, the draught that
  displaces FRyDoM's 86.0 kg (0.135 m);
* sections and quadrature (§5.10): Lewis, auto (= Frank here), 25 and 80 stations;
  the conformal route fails on the dome stations (no univalent fit) and is not run;
* theory (§5.3): modified (Tasai/Söding) instead of ordinary;
* excitation (§5.2, §5.8): without the Smith factor (not a valid option, shown
  for scale), and the STF excitation (exact Froude–Krylov integral plus the
  2-D diffraction force from the Frank heave potential) in place of the
  relative-motion approximation that docs/theory.md warns is poor for bulbous sections;
* ``--capytaine``: Capytaine 3-D at zero speed and with its forward-speed
  approximation (zero-speed Green function at ω_e, m-terms, ρU∂φ/∂x in the
  pressure) on a panel mesh of the same stations.
"""
from __future__ import annotations

import contextlib
import sys

import numpy as np

from . import dtmb5512
from .common import data_path, read_csv

#: λ/L grid of the sensitivity table.
LAMBDA_GRID = (0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6)
#: Part-1 loops (sonar dome tip detached from the stem) of stations 45-47, re-ordered from the keel
#: (deepest point, put on the centreline) round the outside to the top of the loop on the centreline.
_DOME_LOOPS = {
    45: [(0.0, -0.1852), (0.0012, -0.1851), (0.0232, -0.1782), (0.0348, -0.1687), (0.039, -0.1594),
         (0.0369, -0.1484), (0.0302, -0.1426), (0.0095, -0.1297), (0.002, -0.127), (0.0, -0.1098)],
    46: [(0.0, -0.1778), (0.0092, -0.1778), (0.0201, -0.1743), (0.0253, -0.17), (0.0327, -0.1536),
         (0.0322, -0.1505), (0.0302, -0.1488), (0.0053, -0.1333), (0.0, -0.1306)],
    47: [(0.0, -0.1693), (0.0149, -0.1693), (0.0188, -0.154), (0.0, -0.1446)],
}
WEB = 1e-4


def _station_points(d, sid, part):
    m = (d["station_id"] == sid) & (d["part"] == part)
    o = np.argsort(d["point_index"][m])
    return d["y_halfbreadth_m"][m][o], d["z_from_DWL_m"][m][o], float(d["x_from_midship_m_positive_FWD"][m][0])


def dome_section(d, sid, web=WEB):
    """Single contour of station ``sid`` (45-47): dome loop, centreline web of half-thickness ``web``, stem."""
    import sections

    y0, z0, _ = _station_points(d, sid, 0)
    loop = np.array(_DOME_LOOPS[sid], float)
    y = np.concatenate([loop[:-1, 0], [web, web], y0[1:]])
    z = np.concatenate([loop[:-1, 1], [loop[-1, 1], z0[0]], z0[1:]])
    return sections.Section.from_offsets(y, z, waterline=0.0, name=f"station {sid} with dome loop")


def build_hull(*, x_aft=None, dome_loop=False, draft=dtmb5512.DRAFT, kyy_over_length=dtmb5512.KYY_OVER_L,
               kg=dtmb5512.KG, n_stations=None):
    """Variant of :func:`validation.dtmb5512.hull` (same data and masses unless changed).

    Parameters
    ----------
    x_aft : float, optional
        Drop the stations aft of this x [m] (-1.51: the hull starts at the last wet stations).
    dome_loop : bool
        Join the detached sonar-dome loop (part 1) to part 0 at stations 45-47.
    draft : float
        Design draught [m]; the waterline is moved, the hull is not (0.135 m displaces 86.0 kg).
    kyy_over_length, kg : float
    n_stations : int, optional
        Resample (:meth:`stripcore.Hull.resample`).
    """
    import sections
    import stripcore

    d = read_csv(data_path(dtmb5512.DATASET, "dtmb5512_sections_from_mesh.csv"))
    dz = draft - dtmb5512.DRAFT
    xs, secs = [], []
    for sid in np.unique(d["station_id"]):
        y, z, x = _station_points(d, sid, 0)
        if x_aft is not None and x < x_aft - 1e-9:
            continue
        try:
            if dome_loop and int(sid) in _DOME_LOOPS:
                s = dome_section(d, int(sid))
            else:
                s = sections.Section.from_offsets(y, z - dz, waterline=0.0, name=f"station {int(sid)}")
        except sections.ZeroAreaSectionError:
            s = None
        xs.append(x)
        secs.append(s)
    return stripcore.Hull.from_sections(xs, secs, length=dtmb5512.LENGTH, draft=draft, rho=dtmb5512.RHO, kg=kg,
                                        pitch_gyradius=kyy_over_length * dtmb5512.LENGTH, n_stations=n_stations,
                                        name="DTMB 5512 variant")


@contextlib.contextmanager
def _without_smith_factor():
    """Temporarily drop e^{-kd*} from the effective wave (docs/theory.md §5.2) -- for scale only, not a valid option."""
    import stripcore.fukuda as fk

    original = fk.wave_factor

    def no_smith(model, k, mu):
        ce = np.sinc(k * model.half_breadth[None, :] * np.sin(mu) / np.pi)
        return ce * np.exp(-1j * k * model.x[None, :] * np.cos(mu))

    fk.wave_factor = no_smith
    try:
        yield
    finally:
        fk.wave_factor = original


def strip_heave_pitch(h, omega, froude_number, *, section_method="frank", theory="ordinary", end_terms=True,
                      smith=True):
    """|heave|/ζ and |pitch|/(kζ) in head seas from :func:`stripcore.rao` (relative-motion excitation)."""
    import stripcore

    ctx = contextlib.nullcontext() if smith else _without_smith_factor()
    with ctx:
        ds = stripcore.rao(h, omega=omega, wave_direction=np.pi, froude_number=froude_number,
                           section_method=section_method, theory=theory, end_terms=end_terms, x=[0.0])
    nd = stripcore.nondimensional(ds).isel(forward_speed=0, wave_direction=0)
    return np.abs(nd.heave.values), np.abs(nd.pitch.values)


def stf_heave_pitch(h, omega, froude_number, *, theory="ordinary", end_terms=True):
    """Head-sea heave and pitch with the STF excitation of docs/theory.md §5.8 (Frank sections).

    :math:`F'_{FK}=-\\rho g\\,e^{ikx}\\int_Ce^{kz}n_z\\,dl`,
    :math:`F'_D=\\rho\\omega\\omega_e\\,e^{ikx}\\int_C\\hat\\varphi_3n_ze^{kz}\\,dl`
    (:math:`\\hat\\varphi_3` from :func:`sections.frank.radiation_potentials` at
    :math:`\\omega_e`), :math:`F_3=\\int(F'_{FK}+F'_D)dx+\\frac{U}{i\\omega_e}F'_D(x_A)`,
    :math:`F_5=-\\int[\\xi(F'_{FK}+F'_D)+\\frac{U}{i\\omega_e}F'_D]dx-\\frac{U}{i\\omega_e}\\xi_AF'_D(x_A)`;
    the impedance is the engine's (:func:`stripcore.fukuda.system`).
    Replacing :math:`e^{kz}` by :math:`e^{-kd^*}` reproduces the engine's
    excitation at zero speed (checked: 1 % in force, 0.3 % in heave -- one
    panelling for the potentials against the Richardson-extrapolated
    coefficients).
    """
    import sections.frank
    import stripcore.fukuda as fk
    from stripcore.coefficients import section_coefficients

    g, rho = h.g, h.rho
    w = np.asarray(omega, float)
    k = w ** 2 / g
    U = froude_number * np.sqrt(g * h.length)
    we = w + k * U
    coef = section_coefficients(h.sections, we, "frank", rho=rho, g=g, frequencies="exact")
    model = fk.StripModel.from_hull(h)
    col = lambda v: np.broadcast_to(np.asarray(v, float), w.shape)[:, None]  # noqa: E731
    ops = fk.operator(model, coef.added_mass.T, coef.damping.T, col(w), col(k), col(we), col(np.pi), col(U),
                      theory=theory, end_terms=end_terms)
    Z, _ = fk.system(model, ops, col(U))
    n = model.x.size
    fk_x = np.zeros((w.size, n), complex)
    fd_x = np.zeros((w.size, n), complex)
    for i, s in enumerate(h.sections):
        if s is None:
            continue
        pot = sections.frank.radiation_potentials(s, we, g=g)
        phi3 = pot.potential.sel(radiating_dof="Heave").values
        zc, nz, ln = pot.z.values, pot.normal_z.values, pot.length.values
        ekz = np.exp(k[:, None] * zc[None, :])
        fk_x[:, i] = -rho * g * (ekz * nz * ln).sum(1)
        fd_x[:, i] = rho * w * we * (phi3 * nz * ekz * ln).sum(1)
    phase = np.exp(1j * k[:, None] * model.x[None, :])         # e^{-ikx cos(mu)}, mu = pi
    fk_x, fd_x = fk_x * phase, fd_x * phase
    wts, xi = model.weights, model.xi
    end = (U / (1j * we)) * fd_x[:, 0] if end_terms else 0.0
    F3 = (fk_x + fd_x) @ wts + end
    F5 = -((xi * (fk_x + fd_x) + (U / (1j * we))[:, None] * fd_x) @ wts) - end * xi[0]
    X = fk.solve2(Z, np.stack([F3, F5], -1))
    return np.abs(X[:, 0]), np.abs(X[:, 1]) / k


def capytaine_heave_pitch(h, omega, froude_number, *, n_girth=8):
    """Capytaine 3-D head-sea heave/ζ and pitch/(kζ); with speed its approximation (zero-speed Green
    function at ω_e, m-terms in the body condition, ρU∂φ/∂x in the pressure). Mesh as
    :func:`validation.capytaine_3d.hull_mesh` (its displaced mass is used)."""
    import capytaine as cpt
    import xarray as xr

    from .capytaine_3d import hull_mesh

    cpt.set_logging("ERROR")
    mesh = hull_mesh(h, n_girth=n_girth)
    rho, g = float(h.rho), float(h.g)
    cog = np.array([float(h.lcb), 0.0, h.mass.kg - h.draft])
    body = cpt.FloatingBody(mesh=mesh, center_of_mass=cog, name="dtmb5512")
    body.add_translation_dof(name="Heave", direction=(0, 0, 1))
    body.add_rotation_dof(name="Pitch", rotation_center=cog, direction=(0, 1, 0))
    mass = rho * float(mesh.volume)
    body.mass = mass
    body.inertia_matrix = body.add_dofs_labels_to_matrix(np.diag([mass, mass * h.mass.pitch_gyradius ** 2]))
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=rho, g=g)
    U = froude_number * np.sqrt(g * h.length)
    heave, pitch = [], []
    for wi in np.asarray(omega, float):
        test = xr.Dataset(coords={"omega": [wi], "wave_direction": [np.pi], "radiating_dof": ["Heave", "Pitch"],
                                  "water_depth": [np.inf], "rho": rho, "g": g, "forward_speed": [U]})
        r = cpt.post_pro.rao(cpt.BEMSolver().fill_dataset(test, body, progress_bar=False))
        heave.append(abs(complex(np.ravel(r.sel(radiating_dof="Heave").values)[0])))
        pitch.append(abs(complex(np.ravel(r.sel(radiating_dof="Pitch").values)[0])))
    return np.array(heave), np.array(pitch) / (np.asarray(omega) ** 2 / g)


#: (label, build_hull kwargs, strip_heave_pitch kwargs, excitation) -- one change at a time.
VARIANTS = (
    ("baseline (frank, ordinary, end terms on, x_A -1.52 dry)", {}, {}, "rm"),
    ("transom: x_A -1.51 (end terms act)", {"x_aft": -1.515}, {}, "rm"),
    ("transom: x_A -1.50", {"x_aft": -1.505}, {}, "rm"),
    ("transom: x_A -1.50, end_terms=False", {"x_aft": -1.505}, {"end_terms": False}, "rm"),
    ("sonar-dome loop joined", {"dome_loop": True}, {}, "rm"),
    ("k_yy 0.25 L", {"kyy_over_length": 0.25}, {}, "rm"),
    ("k_yy 0.24 L", {"kyy_over_length": 0.24}, {}, "rm"),
    ("KG 0.142 m", {"kg": 0.142}, {}, "rm"),
    ("KG 0.182 m", {"kg": 0.182}, {}, "rm"),
    ("draught 0.135 m (86.0 kg)", {"draft": 0.135}, {}, "rm"),
    ("lewis sections", {}, {"section_method": "lewis"}, "rm"),
    ("auto sections", {}, {"section_method": "auto"}, "rm"),
    ("25 stations", {"n_stations": 25}, {}, "rm"),
    ("80 stations", {"n_stations": 80}, {}, "rm"),
    ("modified theory", {}, {"theory": "modified"}, "rm"),
    ("no Smith factor (invalid, scale)", {}, {"smith": False}, "rm"),
    ("STF excitation, ordinary", {}, {}, "stf"),
    ("STF excitation, modified", {}, {"theory": "modified"}, "stf"),
)


def _measured(fn):
    m = dtmb5512.measurements()
    s = np.isclose(m["Fn"], fn) & (m["lambda_over_L"] >= dtmb5512.LAMBDA_MIN)
    return m["lambda_over_L"][s], m["omega_wave_rad_s"][s], m["heave_over_A"][s], m["pitch_over_kA"][s]


def sensitivity(fn=0.28, variants=VARIANTS, *, out=print):
    """Heave/ζ on :data:`LAMBDA_GRID` and deviations at the measured points (λ/L >= 0.8), per variant.

    Returns
    -------
    list of dict
        ``label``, ``heave_grid``, ``lambda_measured``, ``deviation`` (ours - measured), ``max_abs``.
    """
    from stripcore.waves import omega_from_wavelength

    lam_m, w_m, heave_m, _ = _measured(fn)
    w_grid = omega_from_wavelength(np.asarray(LAMBDA_GRID) * dtmb5512.LENGTH, 9.80665)
    w = np.concatenate([w_grid, w_m])
    ng = len(LAMBDA_GRID)
    out(f"Fn {fn:g}: heave/zeta; lambda/L grid {LAMBDA_GRID}; measured points {np.round(lam_m, 3).tolist()}")
    out(f"  measured: {np.round(heave_m, 3).tolist()}")
    rows = []
    for label, hk, rk, exc in variants:
        h = build_hull(**hk)
        if exc == "stf":
            hv, _ = stf_heave_pitch(h, w, fn, **rk)
        else:
            hv, _ = strip_heave_pitch(h, w, fn, **rk)
        dev = hv[ng:] - heave_m
        rows.append({"label": label, "heave_grid": hv[:ng], "lambda_measured": lam_m, "deviation": dev,
                     "max_abs": float(np.abs(dev).max())})
        out(f"  {label:55s} grid {np.round(hv[:ng], 3).tolist()}")
        out(f"  {'':55s} dev  {np.round(dev, 3).tolist()}  max|dev| {np.abs(dev).max():.3f}")
    return rows


def capytaine_check(speeds=(0.0, 0.28), *, n_girth=8, out=print):
    """Strip theory (baseline) against Capytaine 3-D on the λ/L grid and at the measured points."""
    from stripcore.waves import omega_from_wavelength

    h = build_hull()
    for fn in speeds:
        lam_m, w_m, heave_m, pitch_m = _measured(fn)
        w = np.concatenate([omega_from_wavelength(np.asarray(LAMBDA_GRID) * dtmb5512.LENGTH, 9.80665), w_m])
        hs, ps = strip_heave_pitch(h, w, fn)
        hc, pc = capytaine_heave_pitch(h, w, fn, n_girth=n_girth)
        lam = np.concatenate([LAMBDA_GRID, lam_m])
        meas = [None] * len(LAMBDA_GRID) + list(zip(heave_m, pitch_m))
        out(f"Fn {fn:g} (Capytaine n_girth {n_girth}): lambda/L, heave strip / 3-D / measured, "
            "pitch strip / 3-D / measured")
        for l, a, b, c, d, me in zip(lam, hs, hc, ps, pc, meas):
            tail = f" / {me[0]:.3f}" if me else ""
            tailp = f" / {me[1]:.3f}" if me else ""
            out(f"  {l:.3f}  heave {a:.3f} / {b:.3f}{tail}   pitch {c:.3f} / {d:.3f}{tailp}")


if __name__ == "__main__":
    sensitivity(0.28)
    if "--capytaine" in sys.argv[1:]:
        capytaine_check()
