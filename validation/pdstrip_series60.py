"""Series 60 Cb 0.70: stripcore against a PDStrip run (code to code) — motions and hull-girder loads.

Reference: PDStrip (Söding, 2014 revision) on Todd's parent 4212W, see
``series60_pdstrip_reference/SOURCE.md``: L 121.92 m, B 17.417 m, T 6.967 m,
ρ 1025 kg/m³, g 9.81 m/s², mass = ρ∇, LCG = LCB, KG = T, k_yy = 0.25 L, a
buoyancy-shaped mass distribution with a quadratic correction (the same
model as :mod:`stripcore.mass`), head seas, Fn 0, 0.15, 0.20, 0.25.

Moments: PDStrip includes longitudinal forces, so its cut moment depends on
the reference height. Its moments are about the **baseline** (``vbm_keel``);
``vbm_wl`` is the same moment transferred to the still waterline,
M_wl = M_keel + T F_x. stripcore has no longitudinal forces and its axes are
in the waterline, so it is compared with ``vbm_wl`` (the keel values are
drawn for information). PDStrip has no cut at midship; the midship values of
the reference are the mean of the station 9.5 and 10.5 cuts (its SOURCE.md);
ours are computed at the same two cuts and averaged the same way.
PDStrip's results are unreliable below λ/L ≈ 0.4: deviations use λ/L >= 0.4.
"""
from __future__ import annotations

import numpy as np

from .common import Comparison, Curve, curve_figure, data_path, read_csv

DATASET = "series60_pdstrip_reference"
SOURCE = "PDStrip 2014 (Söding) run on Todd's 4212W"
SPEEDS = (0.0, 0.15, 0.20, 0.25)
LAMBDA_MIN = 0.4
LENGTH = 121.92
KG = 6.967


def hull(*, smooth=False):
    """Series 60 Cb 0.70 in the PDStrip run's condition (KG = T, k_yy = 0.25 L), Todd's 25 stations.

    Parameters
    ----------
    smooth : bool
        False (default) joins the offsets with straight lines, as PDStrip's input did.
    """
    import stripcore

    return stripcore.hulls.series60(0.70, length=LENGTH, smooth=smooth, kg=KG, pitch_gyradius=0.25 * LENGTH)


def _rao(h, fn, lam, x, section_method, theory, excitation="relative_motion"):
    import stripcore

    ds = stripcore.rao(h, wavelength_over_length=lam, wave_direction=np.pi, froude_number=fn, x=x,
                       section_method=section_method, theory=theory, excitation=excitation)
    return stripcore.nondimensional(ds).isel(forward_speed=0, wave_direction=0)


def _at(nd, var, lam, L):
    ll = nd.wavelength_over_length.values
    return np.array([nd[var].values[np.argmin(np.abs(ll - v))] for v in lam])


def compare_motions(*, speeds=SPEEDS, section_method="frank", theory="ordinary", the_hull=None,
                    excitation="relative_motion"):
    """Heave/ζ and pitch/(kζ) in head seas against PDStrip, per speed.

    Returns
    -------
    Comparison
        Curves ``"heave Fn <Fn>"``, ``"pitch Fn <Fn>"``; reported (code to code).
    """
    h = the_hull or hull()
    ref = read_csv(data_path(DATASET, "s60_head_seas_heave_pitch.csv"))
    curves, panels = [], []
    for fn in speeds:
        sel = np.isclose(ref["Fn"], fn)
        lam = ref["lambda_over_L"][sel]
        nd = _rao(h, fn, lam, [0.0], section_method, theory, excitation)
        mask = lam >= LAMBDA_MIN
        panels.append([len(curves), len(curves) + 1])
        curves.append(Curve(f"heave Fn {fn:g}", lam, ref["heave_over_zeta"][sel], _at(nd, "heave", lam, h.length),
                            mask))
        curves.append(Curve(f"pitch Fn {fn:g}", lam, ref["pitch_over_k_zeta"][sel], _at(nd, "pitch", lam, h.length),
                            mask))
    fig = curve_figure(curves, title=f"Series 60 Cb 0.70, head seas: motions vs PDStrip ({section_method}, {theory})",
                       source=SOURCE, short="PDStrip", xlabel="λ/L", ylabel="heave/ζ, pitch/(kζ)", panels=panels,
                       ncols=2)
    for ax, fn in zip(fig.axes, speeds):
        ax.set_title(f"Fn {fn:g}", fontsize=9)
    return Comparison("pdstrip_series60_motions", "Series 60 Cb 0.70 heave and pitch vs PDStrip", SOURCE, curves,
                      domain=f"λ/L >= {LAMBDA_MIN}", notes=f"section method {section_method}, theory {theory}",
                      figure=fig)


def compare_midship_loads(*, speeds=SPEEDS, section_method="frank", theory="ordinary", the_hull=None,
                          excitation="relative_motion"):
    """Midship vertical bending moment (about the WL) and shear against PDStrip, head seas, per speed.

    Ours is the mean of the complex values at the station 9.5 and 10.5 cuts, as the reference.

    Returns
    -------
    Comparison
        Curves ``"VBM Fn <Fn>"`` (M/(ρgBL²ζ), vs ``vbm_wl``) and ``"shear Fn <Fn>"`` (Q/(ρgBLζ)).
    """
    import stripcore

    h = the_hull or hull()
    ref = read_csv(data_path(DATASET, "s60_midship_vbm_head_seas.csv"))
    L = h.length
    xc = np.array([-0.025, 0.025]) * L             # stations 10.5 and 9.5 (x forward from midship)
    vbm, shear, keel = [], [], []
    for fn in speeds:
        sel = np.isclose(ref["Fn"], fn)
        lam = ref["lambda_over_L"][sel]
        ds = stripcore.rao(h, wavelength_over_length=lam, wave_direction=np.pi, froude_number=fn, x=xc,
                           section_method=section_method, theory=theory,
                           excitation=excitation).isel(forward_speed=0, wave_direction=0)
        rho, g, B = float(ds.attrs["rho"]), float(ds.attrs["g"]), float(ds.attrs["beam"])
        ll = (ds.wavelength / L).values
        idx = [int(np.argmin(np.abs(ll - v))) for v in lam]
        m = np.abs(ds.vertical_bending_moment.mean("x").values[idx]) / (rho * g * B * L**2)
        q = np.abs(ds.vertical_shear_force.mean("x").values[idx]) / (rho * g * B * L)
        mask = lam >= LAMBDA_MIN
        vbm.append(Curve(f"VBM Fn {fn:g}", lam, ref["vbm_wl"][sel], m, mask))
        shear.append(Curve(f"shear Fn {fn:g}", lam, ref["vshear_midship"][sel], q, mask))
        keel.append(ref["vbm_keel"][sel])
    curves = vbm + shear
    panels = [[i] for i in range(len(curves))]
    ylab = ["M/(ρgBL²ζ) about WL"] * len(speeds) + ["Q/(ρgBLζ)"] * len(speeds)
    fig = curve_figure(curves, title=f"Series 60 Cb 0.70 midship loads vs PDStrip ({section_method}, {theory})",
                       source=SOURCE, short="PDStrip (WL axis)", xlabel="λ/L", ylabel=ylab, panels=panels, ncols=4)
    for ax, c, k in zip(fig.axes, vbm, keel):
        ax.plot(np.sort(c.x), k[np.argsort(c.x)], ":", color="0.5", label="PDStrip, keel axis (not compared)")
        ax.legend(fontsize=6)
    return Comparison("pdstrip_series60_midship_loads", "Series 60 Cb 0.70 midship VBM (WL axis) and shear vs PDStrip",
                      SOURCE, curves, domain=f"λ/L >= {LAMBDA_MIN}",
                      notes=("moment about the still waterline (PDStrip vbm_wl = M_keel + T F_x); midship = mean of "
                             f"the 9.5/10.5 cuts; section method {section_method}, theory {theory}"), figure=fig)


def compare_cut_loads(*, speeds=SPEEDS, wavelengths=(0.7, 1.0, 1.3), section_method="frank", theory="ordinary",
                      excitation="relative_motion",
                      the_hull=None):
    """Shear-force and bending-moment (WL axis) distributions at PDStrip's 20 cuts, head seas.

    At the tabulated λ/L nearest to each of ``wavelengths``. Deviations are
    normalised by the peak of each reference distribution.

    Returns
    -------
    Comparison
        Curves ``"<shear|VBM> Fn <Fn> lambda/L <λ/L>"`` against x/L.
    """
    import stripcore

    h = the_hull or hull()
    ref = read_csv(data_path(DATASET, "s60_cut_loads_head_seas.csv"))
    L = h.length
    curves, panels = [], []
    for fn in speeds:
        selF = np.isclose(ref["Fn"], fn)
        lams = np.unique(ref["lambda_over_L"][selF])
        pick = np.unique([lams[np.argmin(np.abs(lams - w))] for w in wavelengths])
        xcl = np.unique(ref["x_cut_from_midship_over_L"][selF])
        ds = stripcore.rao(h, wavelength_over_length=pick, wave_direction=np.pi, froude_number=fn, x=xcl * L,
                           section_method=section_method, theory=theory,
                           excitation=excitation).isel(forward_speed=0, wave_direction=0)
        rho, g, B = float(ds.attrs["rho"]), float(ds.attrs["g"]), float(ds.attrs["beam"])
        ll = (ds.wavelength / L).values
        for lam in pick:
            sel = selF & np.isclose(ref["lambda_over_L"], lam)
            xr_ = ref["x_cut_from_midship_over_L"][sel]
            i = int(np.argmin(np.abs(ll - lam)))
            jx = [int(np.argmin(np.abs(ds.x.values / L - v))) for v in xr_]
            q = np.abs(ds.vertical_shear_force.values[i, jx]) / (rho * g * B * L)
            m = np.abs(ds.vertical_bending_moment.values[i, jx]) / (rho * g * B * L**2)
            panels.append([len(curves), len(curves) + 1])
            curves.append(Curve(f"shear Fn {fn:g} lambda/L {lam:.3g}", xr_, ref["vshear_F3"][sel], q))
            curves.append(Curve(f"VBM Fn {fn:g} lambda/L {lam:.3g}", xr_, ref["vbm_wl"][sel], m))
    fig = curve_figure(curves, title=f"Series 60 Cb 0.70 load distributions vs PDStrip ({section_method}, {theory})",
                       source=SOURCE, short="PDStrip", xlabel="x/L (from midship, + fwd)",
                       ylabel="Q/(ρgBLζ), M/(ρgBL²ζ) (WL)", panels=panels, ncols=3)
    for ax, idx in zip(fig.axes, panels):
        ax.set_title(curves[idx[0]].label.replace("shear ", ""), fontsize=9)
    return Comparison("pdstrip_series60_cut_loads", "Series 60 Cb 0.70 shear and VBM distributions vs PDStrip", SOURCE,
                      curves, domain="all 20 cuts, λ/L nearest " + ", ".join(f"{w:g}" for w in wavelengths),
                      notes="moments about the still waterline; each curve normalised by its own reference peak",
                      figure=fig)
