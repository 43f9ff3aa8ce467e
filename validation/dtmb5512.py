"""DTMB 5512 in head waves: stripcore against the tank tests of Irvine, Longo & Stern (2008).

Reference: M. Irvine, J. Longo, F. Stern, "Pitch and heave tests and
uncertainty assessment for a surface combatant in regular head waves",
J. Ship Research 52(2), 2008, 146–163 (IIHR, model free in heave and pitch,
Fn 0, 0.19, 0.28, 0.34, 0.41), digitised from FRyDoM's figures (amplitude
±0.005, frequency ±0.5 %); see ``dtmb5512_irvine2008_iihr/SOURCE.md``.

Hull: the 49 stations cut from the IIHR mesh (part 0 of each station: keel to
deck; the detached sonar-dome loop forward of the FP, part 1, is left out),
design draught 0.132 m, fresh water (ρ = 1000 kg/m³). Masses: displacement of
the offsets (83.1 kg; FRyDoM used 86.0 kg), LCG = LCB, KG 0.162 m (FRyDoM),
k_yy = 0.26 L (FRyDoM's 53.88 kg m²; not verified against Irvine's table).
"""
from __future__ import annotations

import numpy as np

from .common import Comparison, Curve, curve_figure, data_path, read_csv

DATASET = "dtmb5512_irvine2008_iihr"
SOURCE = "Irvine, Longo & Stern 2008 (IIHR tank test, digitised)"
LENGTH = 3.048
DRAFT = 0.132
KG = 0.162
KYY_OVER_L = 0.26
RHO = 1000.0
SPEEDS = (0.0, 0.19, 0.28, 0.34, 0.41)
#: Test range and threshold of the issue: |ours − measured| <= 0.1 (non-dimensional) for λ/L >= 0.8.
LAMBDA_MIN = 0.8
THRESHOLD_ABS = 0.1


def hull(*, kyy_over_length=KYY_OVER_L, kg=KG):
    """The DTMB 5512 model hull (model scale, m) from the mesh sections.

    Parameters
    ----------
    kyy_over_length : float
        Pitch gyradius / L (default 0.26, FRyDoM's input).
    kg : float
        KG [m] above the keel (default 0.162 m).

    Returns
    -------
    stripcore.Hull
    """
    import sections
    import stripcore

    d = read_csv(data_path(DATASET, "dtmb5512_sections_from_mesh.csv"))
    xs, secs = [], []
    for sid in np.unique(d["station_id"]):
        m = (d["station_id"] == sid) & (d["part"] == 0)
        o = np.argsort(d["point_index"][m])
        y = d["y_halfbreadth_m"][m][o]
        z = d["z_from_DWL_m"][m][o]
        xs.append(float(d["x_from_midship_m_positive_FWD"][m][0]))
        try:
            secs.append(sections.Section.from_offsets(y, z, waterline=0.0, name=f"station {int(sid)}"))
        except sections.ZeroAreaSectionError:
            secs.append(None)        # dry transom station
    return stripcore.Hull.from_sections(xs, secs, length=LENGTH, draft=DRAFT, rho=RHO, kg=kg,
                                        pitch_gyradius=kyy_over_length * LENGTH, name="DTMB 5512")


def measurements():
    """The digitised measurements: dict of arrays (Fn, omega_wave_rad_s, lambda_over_L, heave_over_A, pitch_over_kA)."""
    return read_csv(data_path(DATASET, "dtmb5512_irvine2008_heave_pitch_digitised.csv"))


def compare(*, speeds=SPEEDS, section_method="frank", theory="ordinary", lambda_min=LAMBDA_MIN, the_hull=None):
    """Heave/ζ and pitch/(kζ) at the measured points, per speed.

    Deviation figures over λ/L >= ``lambda_min``; the threshold is the issue's
    absolute 0.1 (non-dimensional), applied to the Fn 0 and 0.28 curves (the
    other speeds are reported).

    Parameters
    ----------
    speeds : sequence of float
        Froude numbers (of the measured set).
    section_method, theory : str
        Passed to :func:`stripcore.rao`.
    lambda_min : float
    the_hull : stripcore.Hull, optional

    Returns
    -------
    Comparison
        Curves ``"heave Fn <Fn>"`` and ``"pitch Fn <Fn>"``.
    """
    import stripcore

    h = the_hull or hull()
    m = measurements()
    curves = []
    for fn in speeds:
        sel = np.isclose(m["Fn"], fn)
        if not sel.any():
            raise ValueError(f"DTMB 5512: no measurements at Fn {fn}; have {sorted(set(m['Fn']))}")
        w = m["omega_wave_rad_s"][sel]
        lam = m["lambda_over_L"][sel]
        ds = stripcore.rao(h, omega=w, wave_direction=np.pi, froude_number=fn, section_method=section_method,
                           theory=theory, x=[0.0])
        nd = stripcore.nondimensional(ds).isel(forward_speed=0, wave_direction=0)
        # rao sorts/keeps omega as given; select each measured omega
        heave = np.array([float(nd.heave.sel(omega=wi, method="nearest")) for wi in w])
        pitch = np.array([float(nd.pitch.sel(omega=wi, method="nearest")) for wi in w])
        mask = lam >= lambda_min
        curves.append(Curve(f"heave Fn {fn:g}", lam, m["heave_over_A"][sel], heave, mask))
        curves.append(Curve(f"pitch Fn {fn:g}", lam, m["pitch_over_kA"][sel], pitch, mask))
    ylab = ["heave/ζ", "pitch/(kζ)"] * len(speeds)
    fig = curve_figure(curves, title=f"DTMB 5512, head waves ({section_method}, {theory} strip theory)",
                       source=SOURCE, xlabel="λ/L", ylabel=ylab, ncols=2, short="Irvine et al. 2008 (IIHR)")
    for ax in fig.axes:
        ax.axvline(lambda_min, color="0.6", lw=0.8, ls=":")
    tested = tuple(c.label for c in curves if c.label.split()[-1] in ("0", "0.28"))
    return Comparison("dtmb5512", "DTMB 5512 heave and pitch vs Irvine et al. (2008)", SOURCE, curves,
                      threshold=THRESHOLD_ABS, absolute=True, domain=f"λ/L >= {lambda_min:g}",
                      threshold_on=tested or None,
                      notes=(f"hull from the IIHR mesh sections (sonar-dome loop left out), ρ {RHO:g}, KG {KG} m, "
                             f"k_yy {KYY_OVER_L} L, mass = displacement of the offsets; section method "
                             f"{section_method}, theory {theory}; the threshold (issue 5) applies to Fn 0 and 0.28, "
                             "the other speeds are reported"), figure=fig)
