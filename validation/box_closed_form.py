"""Homogeneously loaded box-shaped vessel: stripcore against closed-form heave and pitch transfer functions.

Reference: J. Juncher Jensen et al., "Wave induced extreme hull girder loads on
containerships", SNAME Transactions 2008, after Jensen, Mansour & Olsen (2004),
"Estimation of ship motions using closed-form expressions", Ocean Eng. 31.
It is an **engineering approximation** (no heave–pitch coupling, constant added
mass equal to the displaced water, a simple damping model), so the difference
is not tuned to. At speed it is reported only: the coupling the closed form leaves
out is large there. At Fn 0 the box is symmetric fore and aft with its centre of
gravity midships, so the heave–pitch coupling is zero in stripcore too and the
difference is the closed form's added-mass and damping models alone;
``compare(threshold=...)`` then holds the Fn 0 curves to a threshold
(``tests/test_validation_fast.py``: 10 % of the closed form's peak).

The box: L 100 m, B 20 m, d 5 m (Cb = 1), homogeneous mass (k_yy = L/√12,
LCG = midship), ρ 1025 kg/m³, g 9.81 m/s², stripcore with Frank sections.
"""
from __future__ import annotations

import numpy as np

from .common import Comparison, Curve, curve_figure

SOURCE = "closed form, Jensen et al. (2004, 2008)"
LENGTH, BEAM, DRAFT = 100.0, 20.0, 5.0


def closed_form(omega, *, length, beam, draft, block_coefficient=1.0, froude_number=0.0, heading=np.pi, g=9.81):
    """Closed-form heave and pitch amplitudes of a homogeneously loaded box (Jensen et al. 2004, 2008).

    With k = ω²/g, α = 1 − Fn√(kL) cos β, k_e = |k cos β|, B → B·Cb when Cb < 1:
    A = 2 sin(½kBα²) exp(−kdα²), f = √((1 − kd)² + (A²/(kBα³))²), κ = exp(−k_e d),
    η = [(1 − 2kdα²)² + (A²/(kBα²))²]^(−1/2), F = κ f · 2 sin(½k_eL)/(k_eL),
    G = κ f · 24/((k_eL)² L) · [sin(½k_eL) − ½k_eL cos(½k_eL)].

    Parameters
    ----------
    omega : array_like
        Wave frequency [rad/s].
    length, beam, draft : float
        L, B, d [m].
    block_coefficient : float
    froude_number : float
    heading : float
        β [rad], π = head seas (the project's μ).
    g : float

    Returns
    -------
    heave : ndarray
        |η F| [m/m].
    pitch : ndarray
        |η G| [rad/m].
    """
    w = np.asarray(omega, float)
    k = w**2 / g
    L, d = float(length), float(draft)
    B = float(beam) * (block_coefficient if block_coefficient < 1 else 1.0)
    alpha = 1.0 - froude_number * np.sqrt(k * L) * np.cos(heading)
    ke = np.abs(k * np.cos(heading))
    A = 2 * np.sin(0.5 * k * B * alpha**2) * np.exp(-k * d * alpha**2)
    f = np.sqrt((1 - k * d) ** 2 + (A**2 / (k * B * alpha**3)) ** 2)
    kappa = np.exp(-ke * d)
    eta = ((1 - 2 * k * d * alpha**2) ** 2 + (A**2 / (k * B * alpha**2)) ** 2) ** -0.5
    x = ke * L
    small = x < 1e-4
    xs = np.where(small, 1.0, x)
    F = kappa * f * np.where(small, 1.0 - x**2 / 24, 2 * np.sin(0.5 * xs) / xs)
    G = kappa * f * np.where(small, x / L, 24 / (xs**2 * L) * (np.sin(0.5 * xs) - 0.5 * xs * np.cos(0.5 * xs)))
    return np.abs(eta * F), np.abs(eta * G)


def hull(n_stations=41):
    """The box hull (rectangular stations, blunt ends), homogeneous loading."""
    import sections
    import stripcore

    x = np.linspace(-LENGTH / 2, LENGTH / 2, n_stations)
    sec = sections.Section.rectangle(BEAM, DRAFT)
    return stripcore.Hull.from_sections(x, [sec] * n_stations, length=LENGTH, pitch_gyradius=LENGTH / np.sqrt(12),
                                        name="box 100x20x5")


def compare(*, froude_numbers=(0.0, 0.2), headings_deg=(180.0, 150.0), section_method="frank", theory="ordinary",
            wavelength_over_length=np.linspace(0.4, 3.0, 27), the_hull=None, threshold=None):
    """Heave/ζ and pitch/(kζ) of the box against the closed form.

    Parameters
    ----------
    threshold : float, optional
        Limit of the deviation (fraction of the closed form's peak) on the Fn 0 curves;
        None (default) = reported only.

    Returns
    -------
    Comparison
        Curves ``"<heave|pitch> Fn <Fn> mu <deg>"``; ``threshold_on`` the Fn 0 curves when a
        threshold is given.
    """
    import stripcore

    h = the_hull or hull()
    lam = np.asarray(wavelength_over_length, float)
    curves, panels = [], []
    for fn in froude_numbers:
        for hd in headings_deg:
            mu = np.radians(hd)
            ds = stripcore.rao(h, wavelength_over_length=lam, wave_direction=mu, froude_number=fn, x=[0.0],
                               section_method=section_method, theory=theory)
            nd = stripcore.nondimensional(ds).isel(forward_speed=0, wave_direction=0)
            w = ds.omega.values
            ll = nd.wavelength_over_length.values
            hv, pv = closed_form(w, length=LENGTH, beam=BEAM, draft=DRAFT, froude_number=fn, heading=mu, g=h.g)
            k = w**2 / h.g
            panels.append([len(curves), len(curves) + 1])
            curves.append(Curve(f"heave Fn {fn:g} mu {hd:g}", ll, hv, nd.heave.values))
            curves.append(Curve(f"pitch Fn {fn:g} mu {hd:g}", ll, pv / k, nd.pitch.values))
    fig = curve_figure(curves, title=f"Box L/B/d 100/20/5 m vs closed form ({section_method}, {theory})", source=SOURCE,
                       short="closed form", xlabel="λ/L", ylabel="heave/ζ, pitch/(kζ)", panels=panels, ncols=2,
                       markers_for_reference=False)
    for ax, idx in zip(fig.axes, panels):
        ax.set_title(curves[idx[0]].label.replace("heave ", ""), fontsize=9)
    fn0 = tuple(c.label for c in curves if c.label.split()[2] == "0")
    if threshold is None:
        notes = "engineering approximation (no coupling, added mass = displaced water): reported, not tuned"
    else:
        notes = (f"engineering approximation (no coupling, added mass = displaced water), not tuned; the threshold "
                 f"{threshold:.0%} applies at Fn 0, where the box has no heave-pitch coupling (at speed reported)")
    return Comparison("box_closed_form", "Box-shaped vessel vs the closed form of Jensen et al.", SOURCE, curves,
                      threshold=threshold, threshold_on=fn0 if threshold is not None else None,
                      domain=f"{lam.min():g} <= λ/L <= {lam.max():g}", notes=notes, figure=fig)
