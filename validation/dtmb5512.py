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

Heave at Fn 0.28 (the strict xfail of ``tests/test_validation_dtmb5512.py``):
at λ/L 0.846 stripcore gives 0.240 against 0.356 measured (|dev| 0.116; 0.111
modified). Investigated one input or option at a time
(:mod:`validation.dtmb5512_sensitivity` reproduces the numbers); none is an
input or engine error that explains it:

* transom end terms (docs/theory.md §5.8 keeps them for a transom stern at speed, the
  engine's default): the first station, x = -1.52 m, is dry, so m'(x_A) = 0 and
  the end terms vanish here; starting at the last wet station (-1.51 m,
  transom immersion 0.004 m; -1.50 m, 0.013 m) changes this point by <= 0.001;
* the detached sonar-dome loop (part 1) joined to part 0: +0.03 kg of
  displacement, heave change <= 0.004; the dome itself (x 1.2-1.52 m) is part 0
  and is included;
* KG ± 0.02 m: ± 0.001; 25 or 80 stations: <= 0.003; Frank and auto identical;
  Lewis 0.103 (Lewis misrepresents the dome sections, docs/theory.md §5.10); the
  conformal route fails on the dome stations; STF excitation (exact
  Froude–Krylov and 2-D diffraction, §5.8) 0.107 (0.101 with modified);
  k_yy 0.25 L 0.102, 0.24 L 0.089 (an unverified input: report only);
  the draught that displaces 86.0 kg (0.135 m) 0.133;
* the engine's ordinary and modified forms follow §5.3–5.5 (conservation form,
  sections at |ω_e|, effective-wave velocity at ω, Smith factor): no bug found;
* the point lies on the steep flank next to the computed heave cancellation
  (minimum 0.04 at λ/L 0.76 where the measurements stay >= 0.11); the computed
  curve reaches 0.356 2.1 % lower in frequency. The same deficit on that flank
  appears at every speed (Fn 0: -0.054 at λ/L 0.99; 0.19: -0.083 at 0.84;
  0.34: -0.076 at 0.94; 0.41: -0.082 at 0.99), including Fn 0, where
  Capytaine 3-D fills the strip-theory minimum (heave 0.19 against 0.13 at
  λ/L 0.8; 0.276 against 0.237 at 0.99, measured 0.290). The gap is a
  limitation of strip theory near the heave cancellation, not of the inputs;
* digitisation: ±0.005 in amplitude (the two digitisations agree to 0.000 at
  this point), ±0.5 % in f_e is ±0.019 in our heave here, so the 0.016 excess
  over the threshold is of the order of the frequency uncertainty.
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
#: Test range and threshold (validation/README.md): |ours − measured| <= 0.1 (non-dimensional) for λ/L >= 0.8.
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


def compare(*, speeds=SPEEDS, section_method="frank", theory="ordinary", lambda_min=LAMBDA_MIN, the_hull=None,
            excitation="relative_motion"):
    """Heave/ζ and pitch/(kζ) at the measured points, per speed.

    Deviation figures over λ/L >= ``lambda_min``; the threshold is the
    absolute 0.1 of validation/README.md (non-dimensional), applied to the Fn 0 and 0.28 curves (the
    other speeds are reported).

    Parameters
    ----------
    speeds : sequence of float
        Froude numbers (of the measured set).
    section_method, theory, excitation : str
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
                           theory=theory, x=[0.0], excitation=excitation)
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
                             f"{section_method}, theory {theory}; the threshold 0.1 applies to Fn 0 and 0.28, "
                             "the other speeds are reported"), figure=fig)
