"""S175 container ship: stripcore against a ShipX/VERES 4.02.3 strip-theory run (code to code).

Reference: the VERES run shipped with the Marine Systems Simulator
(cybergalactic/MSS, ``HYDRO/vessels_shipx/s175``), see
``s175_shipx_mss/SOURCE.md``. It is **another strip-theory code's output, not
a measurement**. VERES headings: 0° = head seas, 180° = following (converted
with :func:`validation.modeltests.heading_to_project`). Its motions are about
G (2.547 m aft of Lpp/2, 9.55 m above BL); heave/ζ and pitch/(kζ) amplitudes
are compared (phases not: VERES's phase reference differs).

Hull: the 24 ShipX stations (x positive aft in the file, converted to x
forward), T = 9.5 m, ρ = 1025 kg/m³, g = 9.81 m/s²; LCG = LCB (2.55 m aft in
the file, same here within the offsets' integration), KG 9.55 m, k_yy = 42.0 m
(0.24 L) as in ``input.veres``.
"""
from __future__ import annotations

import numpy as np

from .common import Comparison, Curve, curve_figure, data_path, read_csv
from .modeltests import heading_to_project

DATASET = "s175_shipx_mss"
SOURCE = "ShipX/VERES 4.02.3 strip theory (MSS S175 run)"
LENGTH = 175.0
DRAFT = 9.5
KG = 9.55
KYY = 42.0
#: (label, VERES heading [deg]) compared by default: head, bow, beam, quartering seas.
HEADINGS = (("head", 0.0), ("bow", 30.0), ("beam", 90.0), ("quartering", 150.0))
#: Froude numbers compared by default (0 and 20 kn).
SPEEDS = (0.0, 0.248)
LAMBDA_RANGE = (0.4, 3.0)


def hull():
    """The S175 from the ShipX offsets (full scale, m).

    Returns
    -------
    stripcore.Hull
    """
    import sections
    import stripcore

    d = read_csv(data_path(DATASET, "s175_offsets_shipx.csv"))
    xs, secs = [], []
    for sid in np.unique(d["station_id"]):
        m = d["station_id"] == sid
        o = np.argsort(d["point_index"][m])[::-1]          # file: deck to keel; Section: keel first
        y = d["y_half_breadth_m"][m][o]
        z = d["z_above_baseline_m"][m][o]
        x = -float(d["x_from_midship_m_positive_AFT"][m][0])
        try:
            s = sections.Section.from_offsets(y, z, waterline=DRAFT, name=f"station {int(sid)}")
        except sections.ZeroAreaSectionError:
            s = None
        xs.append(x)
        secs.append(s)
    o = np.argsort(xs)
    return stripcore.Hull.from_sections(np.array(xs)[o], [secs[i] for i in o], length=LENGTH, draft=DRAFT,
                                        kg=KG, pitch_gyradius=KYY, rho=1025.0, g=9.81, name="S175")


def veres_raos():
    """The VERES motion table (dict of arrays)."""
    return read_csv(data_path(DATASET, "s175_veres_motion_rao_all.csv"))


def compare(*, headings=HEADINGS, speeds=SPEEDS, section_method="frank", theory="ordinary",
            lambda_range=LAMBDA_RANGE, the_hull=None, excitation="relative_motion"):
    """Heave/ζ and pitch/(kζ) against VERES per heading and speed.

    Parameters
    ----------
    headings : sequence of (label, VERES heading in degrees)
    speeds : sequence of float
        Froude numbers of the VERES run (0, 0.062, 0.124, 0.186, 0.248).
    section_method, theory, excitation : str
        As in :func:`stripcore.rao`.
    lambda_range : (float, float)
        λ/L window of the compared points.
    the_hull : stripcore.Hull, optional

    Returns
    -------
    Comparison
        Curves ``"<quantity> <label> Fn <Fn>"``; reported (no threshold: code to code).
    """
    import stripcore

    h = the_hull or hull()
    v = veres_raos()
    hd = v["heading_deg_VERES_0=head"]
    lam = v["lambda_over_L"]
    curves, panels = [], []
    for label, hv in headings:
        mu = float(heading_to_project(hv, "veres"))
        for fn in speeds:
            sel = (np.isclose(hd, hv) & np.isclose(v["Fn"], fn, atol=5e-4)
                   & (lam >= lambda_range[0]) & (lam <= lambda_range[1]))
            if not sel.any():
                raise ValueError(f"S175: no VERES rows at heading {hv} deg, Fn {fn}")
            w = v["omega_rad_s"][sel]
            ds = stripcore.rao(h, omega=w, wave_direction=mu, froude_number=fn, section_method=section_method,
                               theory=theory, x=[0.0], excitation=excitation)
            nd = stripcore.nondimensional(ds).isel(forward_speed=0, wave_direction=0)
            heave = np.array([float(nd.heave.sel(omega=wi, method="nearest")) for wi in w])
            pitch = np.array([float(nd.pitch.sel(omega=wi, method="nearest")) for wi in w])
            panels.append([len(curves), len(curves) + 1])
            tag = f"{label} (mu {np.degrees(mu):.0f} deg) Fn {fn:g}"
            curves.append(Curve(f"heave {tag}", lam[sel], v["heave_amp_over_zeta"][sel], heave))
            # beam-sea pitch is ~0 in both codes (a few % of head-sea pitch): drawn, not in the deviation figures
            curves.append(Curve(f"pitch {tag}", lam[sel], v["pitch_amp_over_k_zeta"][sel], pitch,
                                None if label != "beam" else np.zeros(sel.sum(), bool)))
    exc = "" if excitation == "relative_motion" else f", {excitation} excitation"
    fig = curve_figure(curves, title=f"S175 heave/ζ and pitch/(kζ) vs VERES ({section_method}, {theory}{exc})",
                       source=SOURCE, xlabel="λ/L", ylabel="heave/ζ, pitch/(kζ)", panels=panels, ncols=2,
                       short="VERES")
    for ax, idx in zip(fig.axes, panels):
        ax.set_title(curves[idx[0]].label.replace("heave ", ""), fontsize=9)
    return Comparison("s175", "S175 heave and pitch vs VERES (code to code)", SOURCE, curves, threshold=None,
                      domain=f"{lambda_range[0]:g} <= λ/L <= {lambda_range[1]:g} (beam-sea pitch drawn, not compared)",
                      notes=(f"VERES heading 0 = head seas converted to mu = 180 deg - heading; KG {KG} m, "
                             f"k_yy {KYY} m, section method {section_method}, theory {theory}, "
                             f"excitation {excitation}"), figure=fig)
