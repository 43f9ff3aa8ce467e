"""Zero-speed heave and pitch: stripcore against an independent 3-D panel code, Capytaine (optional extra).

Reference: Capytaine (M. Ancellin & F. Dias, "Capytaine: a Python-based linear
potential flow solver", JOSS 4(36), 2019; Delhommeau Green function, deep water),
run here on a panel mesh built from the same stations as the strip-theory hull.
Heave and pitch only (two rigid dofs about G), mass = displaced mass of the mesh,
G at (x_B, 0, KG − T), inertia M k_yy², hydrostatic stiffness computed by
Capytaine from its mesh. Amplitudes only (Capytaine's exp(−iωt) convention does
not change them); Capytaine pitch about +y is bow-down positive like the project's.
Irregular frequencies: the highest frequency used (λ/L = 0.4) lies below the first
irregular frequency of both hulls (Wigley I ≈ 10 rad/s vs 7.2; Series 60 ≈ 1.4 vs
1.1 rad/s), so no lid is used. Mesh convergence (measured, Wigley I, head seas,
λ/L 0.8–2): 41 stations × 8 panels per half girth and 61 × 12 agree within 1.1 %
in heave and 0.3 % in pitch (largest at λ/L 0.8, where heave/ζ is 0.095).

Install with ``pip install .[validation]``; every function raises ImportError
without Capytaine (the tests skip).
"""
from __future__ import annotations

import numpy as np

from .common import Comparison, Curve, curve_figure

SOURCE = "Capytaine 3-D panel code (Ancellin & Dias 2019)"
HEADINGS = (("head", 180.0), ("bow", 150.0), ("beam", 90.0))
LAMBDA = np.array([0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.4, 1.7, 2.0, 2.5, 3.0])
LAMBDA_MIN = 0.8


def available() -> bool:
    """True when Capytaine can be imported."""
    try:
        import capytaine  # noqa: F401
    except ImportError:
        return False
    return True


def _resample(y, z, n):
    """n+1 points along the contour (keel -> waterline), equally spaced in arc length."""
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    if s[-1] <= 0:
        return np.zeros(n + 1), np.zeros(n + 1)
    t = np.linspace(0, s[-1], n + 1)
    return np.interp(t, s, y), np.interp(t, s, z)


def hull_mesh(hull, *, n_girth=8):
    """Half (y >= 0) quadrilateral mesh of the immersed hull from its stations, mirrored about y = 0.

    Parameters
    ----------
    hull : stripcore.Hull
        Stations x (midship axes) and half-sections (z <= 0); zero-area stations
        collapse to the point (x, 0, 0).
    n_girth : int
        Panels along the girth of each section.

    Returns
    -------
    capytaine.ReflectionSymmetricMesh
    """
    import capytaine as cpt

    xs = np.asarray(hull.x, float)
    rows = []
    for x, sec in zip(xs, hull.sections):
        if sec is None:
            y = np.zeros(n_girth + 1)
            z = np.zeros(n_girth + 1)
        else:
            y, z = _resample(np.asarray(sec.y, float), np.asarray(sec.z, float), n_girth)
        rows.append(np.column_stack([np.full(n_girth + 1, x), y, z]))
    V = np.concatenate(rows)
    faces = []
    m = n_girth + 1
    for i in range(len(xs) - 1):
        for j in range(n_girth):
            a, b = i * m + j, i * m + j + 1
            c, d = (i + 1) * m + j + 1, (i + 1) * m + j
            faces.append([a, d, c, b])
    half = cpt.Mesh(vertices=V, faces=np.array(faces), name=f"{hull.name} half")
    # outward normals: on the y >= 0 half, the normal at the bilge points to +y / -z
    n = half.faces_normals
    c = half.faces_centers
    if np.nansum(n[:, 1] * c[:, 1] - n[:, 2] * np.abs(c[:, 2])) < 0:
        half = cpt.Mesh(vertices=V, faces=np.array(faces)[:, ::-1], name=f"{hull.name} half")
    return cpt.ReflectionSymmetricMesh(half, plane="xOz", name=hull.name)


def capytaine_raos(hull, omega, wave_directions, *, kg=None, pitch_gyradius=None, n_girth=8):
    """Heave [m/m] and pitch [rad/m] amplitudes from Capytaine at zero speed.

    Parameters
    ----------
    hull : stripcore.Hull
    omega : array_like
        Wave frequencies [rad/s].
    wave_directions : array_like
        μ [rad], π = head seas (Capytaine's β has the same meaning).
    kg : float, optional
        KG above the baseline [m]; default the hull's.
    pitch_gyradius : float, optional
        k_yy [m]; default the hull's.

    Returns
    -------
    heave, pitch : ndarray, shape (n_direction, n_omega)
    """
    import capytaine as cpt
    import xarray as xr

    cpt.set_logging("ERROR")
    mesh = hull_mesh(hull, n_girth=n_girth)
    rho, g = float(hull.rho), float(hull.g)
    md = hull.mass                      # stripcore.mass.MassDistribution
    kg = float(kg if kg is not None else md.kg)
    kyy = float(pitch_gyradius if pitch_gyradius is not None else md.pitch_gyradius)
    xb = float(mesh.center_of_buoyancy[0]) if hasattr(mesh, "center_of_buoyancy") else float(hull.lcb)
    cog = np.array([xb, 0.0, kg - hull.draft])
    body = cpt.FloatingBody(mesh=mesh, center_of_mass=cog, name=hull.name)
    body.add_translation_dof(name="Heave", direction=(0, 0, 1))
    body.add_rotation_dof(name="Pitch", rotation_center=cog, direction=(0, 1, 0))
    mass = rho * float(mesh.disp_volume if hasattr(mesh, "disp_volume") else mesh.volume)
    body.mass = mass
    body.inertia_matrix = body.add_dofs_labels_to_matrix(np.diag([mass, mass * kyy**2]))
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=rho, g=g)
    test = xr.Dataset(coords={"omega": np.asarray(omega, float), "wave_direction": np.asarray(wave_directions, float),
                              "radiating_dof": ["Heave", "Pitch"], "water_depth": [np.inf], "rho": rho, "g": g})
    ds = cpt.BEMSolver().fill_dataset(test, body, progress_bar=False)
    rao = cpt.post_pro.rao(ds)
    # Capytaine's dataset sorts its coordinates: put them back in the order asked for
    rao = rao.sel(omega=np.asarray(omega, float), wave_direction=np.asarray(wave_directions, float), method="nearest")
    heave = np.abs(rao.sel(radiating_dof="Heave").transpose("wave_direction", "omega").values)
    pitch = np.abs(rao.sel(radiating_dof="Pitch").transpose("wave_direction", "omega").values)
    return np.squeeze(heave, axis=tuple(range(2, heave.ndim))), np.squeeze(pitch, axis=tuple(range(2, pitch.ndim)))


def compare_hull(hull, name, title, *, headings=HEADINGS, wavelength_over_length=LAMBDA, section_method="conformal",
                 threshold=0.10, n_girth=8):
    """stripcore vs Capytaine, zero speed, heave/ζ and pitch/(kζ) per heading.

    The threshold (10 % of the reference peak, as in validation/README.md, or None = reported) is on
    λ/L >= 0.8 and on head seas only (bow and beam seas reported; beam-sea pitch
    is ~0 in both). ``section_method`` defaults to the close-fit conformal route
    (within 0.25 % of Frank on these stations, see ``sections2d``) for speed.

    Returns
    -------
    Comparison
    """
    import stripcore

    lam = np.asarray(wavelength_over_length, float)
    mus = np.radians([h for _, h in headings])
    ds = stripcore.rao(hull, wavelength_over_length=lam, wave_direction=mus, froude_number=0.0, x=[0.0],
                       section_method=section_method)
    nd = stripcore.nondimensional(ds).isel(forward_speed=0)
    w = ds.omega.values
    k = w**2 / hull.g
    ll = nd.wavelength_over_length.values
    ch, cp = capytaine_raos(hull, w, mus, n_girth=n_girth)
    curves, panels, head = [], [], []
    for j, (label, hd) in enumerate(headings):
        mask = ll >= LAMBDA_MIN
        panels.append([len(curves), len(curves) + 1])
        curves.append(Curve(f"heave {label} (mu {hd:g})", ll, ch[j], nd.heave.values[j], mask))
        curves.append(Curve(f"pitch {label} (mu {hd:g})", ll, cp[j] / k, nd.pitch.values[j],
                            mask if label != "beam" else np.zeros_like(mask)))
        if label == "head":
            head += curves[-2:]
    fig = curve_figure(curves, title=f"{title}, Fn 0: stripcore ({section_method}) vs Capytaine", source=SOURCE,
                       short="Capytaine", xlabel="λ/L", ylabel="heave/ζ, pitch/(kζ)", panels=panels, ncols=3)
    for ax, idx in zip(fig.axes, panels):
        ax.set_title(curves[idx[0]].label.replace("heave ", ""), fontsize=9)
    comp = Comparison(name, f"{title} vs Capytaine at zero speed", SOURCE, curves, threshold=threshold,
                      threshold_on=tuple(c.label for c in head) if threshold is not None else None,
                      domain=f"λ/L >= {LAMBDA_MIN:g} (beam-sea pitch not compared: ~0 in both)",
                      notes=(f"panel mesh from the strip-theory stations, {n_girth} panels per half girth; "
                             + (f"the threshold {threshold:.0%} applies to head seas (bow and beam seas reported)"
                                if threshold is not None else "reported only")),
                      figure=fig)
    return comp


def compare_wigley(**kw):
    """Wigley I (Journée 1992: L 3 m, B 0.3 m, T 0.1875 m, k_yy 0.75 m, fresh water) vs Capytaine."""
    import stripcore

    h = stripcore.hulls.wigley("I", n_stations=41)
    return compare_hull(h, "capytaine_wigley", "Wigley I", **kw)


def compare_series60(**kw):
    """Series 60 Cb 0.70 (L 121.92 m, KG = KB, k_yy 0.25 L) vs Capytaine."""
    import stripcore

    h = stripcore.hulls.series60(0.70, n_stations=41)
    kw.setdefault("threshold", None)
    return compare_hull(h, "capytaine_series60", "Series 60 Cb 0.70", **kw)
