"""2-D section coefficients: every route against Ursell, Vugts, the SEAWAY figure and each other.

References (see the SOURCE.md of each folder):

* ``section2d_semicircle_ursell_vugts/``: semicircle heave a33*, b33* computed with
  Ursell's (1949) multipoles (6 multipoles; b33* biased high above Ka = 1, +0.5 %
  at Ka 2.5), and Vugts (1968) measured points and theory curves (digitised,
  ±2–5 %; finite tank depth at low frequency).
  Non-dimensional: a* = a/(ρA), b* = b/(ρA)·√(R/g), A = πR²/2, ω* = ω√(R/g).
* ``section2d_seaway_containership_midship/``: SEAWAY manual (Journée 2001)
  midship section, heave a33, b33 read off its Fig. 4.12 (±8 %, LOW trust;
  Lewis-mapped section).
* Routes against each other: on a Lewis form (where all three routes solve the
  same shape) and on Todd's Series 60 Cb 0.70 stations (Frank on the offsets is
  the reference; Lewis is a two-parameter approximation of the shape).

The detailed 2-D assertions live in ``tests/test_sections_*.py``; these functions
produce the report's figures and deviation figures.
"""
from __future__ import annotations

import numpy as np

from .common import Comparison, Curve, curve_figure, data_path, read_csv

URSELL = "Ursell (1949) multipoles, computed (R. Castro)"
VUGTS = "Vugts (1968), digitised"
SEAWAY = "SEAWAY manual Fig. 4.12 (Journée 2001), read off (±8 %)"
ROUTES = ("lewis", "conformal", "frank")
RHO, G = 1025.0, 9.81


def _heave(sec, omega, method):
    import sections

    ds = sections.radiation(sec, omega, method=method, rho=RHO, g=G)
    a = ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    b = ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
    return a, b, ds


def _sway(sec, omega, method):
    import sections

    ds = sections.radiation(sec, omega, method=method, rho=RHO, g=G)
    return (ds.added_mass.sel(influenced_dof="Sway", radiating_dof="Sway").values,
            ds.radiation_damping.sel(influenced_dof="Sway", radiating_dof="Sway").values)


def compare_semicircle_ursell(*, routes=ROUTES, ka_max_damping=1.0, radius=1.0):
    """a33*, b33* of the semicircle by every route against Ursell's file.

    Deviation figures: a33* over Ka 0.05–2.5, b33* over Ka 0.05–``ka_max_damping``
    (the file's damping is biased high above Ka = 1). Threshold 0.5 % of the peak (validation/README.md).

    Returns
    -------
    Comparison
    """
    import sections

    u = read_csv(data_path("section2d_semicircle_ursell_vugts", "ursell1949_semicircle_heave_computed.csv"))
    sel = (u["Ka"] >= 0.05) & (np.arange(u["Ka"].size) % 5 == 0)
    ka = u["Ka"][sel]
    w = np.sqrt(ka * G / radius)
    sec = sections.Section.semicircle(radius)
    A = np.pi * radius**2 / 2
    curves, panels = [], [[], []]
    for r in routes:
        a, b, _ = _heave(sec, w, r)
        panels[0].append(len(curves))
        curves.append(Curve(f"a33* {r}", ka, u["a33_star"][sel], a / (RHO * A)))
        panels[1].append(len(curves))
        curves.append(Curve(f"b33* {r}", ka, u["b33_star"][sel], b / (RHO * A) * np.sqrt(radius / G),
                            ka <= ka_max_damping))
    fig = curve_figure(curves, title="Semicircle heave: routes vs Ursell (1949)", source=URSELL, short="Ursell",
                       xlabel="Ka = ω²R/g", ylabel=["a33/(ρA)", "b33/(ρA) √(R/g)"], panels=panels, ncols=2)
    return Comparison("sections2d_semicircle_ursell", "Semicircle heave a33, b33: lewis/conformal/frank vs Ursell",
                      URSELL, curves, threshold=5e-3,
                      domain=f"a33: 0.05 <= Ka <= 2.5; b33: Ka <= {ka_max_damping:g}", figure=fig)


def compare_circle_vugts(*, routes=("lewis", "frank")):
    """Heave and sway a*, b* of the circle against Vugts' measured points and theory curves (reported).

    Returns
    -------
    Comparison
        Curves ``"<azz|bzz|axx|bxx> <experimental|analytical> <route>"``.
    """
    import sections

    sec = sections.Section.semicircle(1.0)
    A = np.pi / 2
    curves, panels = [], []
    for q in ("azz", "bzz", "axx", "bxx"):
        idx = []
        for kind in ("experimental", "analytical"):
            v = read_csv(data_path("section2d_semicircle_ursell_vugts", "vugts_digitised", f"{q}_{kind}.csv"))
            ws = v["omega_star"]
            ok = ws > 0.05
            ws, val = ws[ok], v["value"][ok]
            w = ws / np.sqrt(1.0 / G)
            for r in routes:
                a, b = _heave(sec, w, r)[:2] if q.endswith("zz") else _sway(sec, w, r)
                ours = (a / (RHO * A)) if q.startswith("a") else b / (RHO * A) * np.sqrt(1.0 / G)
                idx.append(len(curves))
                curves.append(Curve(f"{q} {kind} {r}", ws, val, ours))
        panels.append(idx)
    fig = curve_figure(curves, title="Circle, heave (zz) and sway (xx) vs Vugts (1968)", source=VUGTS,
                       short="Vugts", xlabel="ω√(R/g)", ylabel=["a33*", "b33*", "a22*", "b22*"], panels=panels,
                       ncols=2)
    return Comparison("sections2d_circle_vugts", "Circle heave and sway vs Vugts (measured and theory)", VUGTS, curves,
                      threshold=None, domain="ω√(R/g) > 0.05",
                      notes="measured points include finite-depth and figure-reading scatter; reported only", figure=fig)


def compare_routes(*, kyw=np.linspace(0.1, 2.5, 13)):
    """Lewis vs conformal vs Frank: on a Lewis form (H0 1.6, σ 0.92; threshold 0.5 %) and on
    Series 60 Cb 0.70 stations 2, 5, 10, 15, 18 (conformal and Lewis against Frank; reported).

    Deviations normalised by the peak of the Frank curve.

    Returns
    -------
    Comparison
        The threshold applies to the Lewis-form curves; the Series 60 curves are
        reported in :attr:`Comparison.notes` and in the figure (their own
        Comparison is :func:`compare_routes_series60`).
    """
    import sections

    T = 1.0
    B = 2 * 1.6 * T
    sec = sections.Section.lewis_form(B, T, 0.92, n=121)
    yw = B / 2
    w = np.sqrt(kyw * G / yw)
    af, bf, _ = _heave(sec, w, "frank")
    curves = []
    for r in ("lewis", "conformal"):
        a, b, _ = _heave(sec, w, r)
        curves.append(Curve(f"a33 {r} vs frank (Lewis form)", kyw, af, a))
        curves.append(Curve(f"b33 {r} vs frank (Lewis form)", kyw, bf, b))
    fig = curve_figure(curves, title="Lewis form H0 1.6, σ 0.92: routes vs Frank", source="Frank panels",
                       short="frank", xlabel="K y_w", ylabel=["a33 [kg/m]", "b33 [kg/(m s)]"] * 2,
                       panels=[[0, 2], [1, 3]], ncols=2, ours="route")
    return Comparison("sections2d_routes_lewis_form", "Lewis vs conformal vs Frank on a Lewis form", "Frank panels",
                      curves, threshold=5e-3, domain=f"K y_w {kyw.min():g}-{kyw.max():g}", figure=fig)


def compare_routes_series60(*, stations=(2, 5, 10, 15, 18), kyw=np.linspace(0.1, 2.5, 13)):
    """Lewis and conformal against Frank on Todd's Series 60 Cb 0.70 stations (L 121.92 m), heave.

    Threshold 0.5 % applies to the conformal route (a close fit of the same
    offsets); Lewis is reported (a two-parameter shape).

    Returns
    -------
    Comparison
        Curves ``"<a33|b33> <route> st <n>"``; pass/fail from the conformal curves only.
    """
    import stripcore

    h = stripcore.hulls.series60(0.70)
    curves, panels = [], []
    for st in stations:
        x = h.length / 2 - st * h.length / 20
        i = int(np.argmin(np.abs(h.x - x)))
        sec = h.sections[i]
        yw = sec.beam / 2
        w = np.sqrt(kyw * G / yw)
        af, bf, _ = _heave(sec, w, "frank")
        idx = []
        for r in ("conformal", "lewis"):
            try:
                a, b, _ = _heave(sec, w, r)
            except Exception as e:  # Lewis out of range, failing fit: reported as missing
                a = b = np.full_like(w, np.nan)
                print(f"sections2d: station {st} {r}: {type(e).__name__}: {e}")
            idx += [len(curves), len(curves) + 1]
            curves.append(Curve(f"a33 {r} st {st}", kyw, af, a))
            curves.append(Curve(f"b33 {r} st {st}", kyw, bf, b))
        panels.append(idx)
    fig = curve_figure(curves, title="Series 60 Cb 0.70 stations: heave a33 and b33, routes vs Frank",
                       source="Frank panels on Todd's offsets", short="frank", xlabel="K y_w",
                       ylabel="a33 [kg/m], b33 [kg/(m s)]", panels=panels, ncols=3, ours="route")
    for ax, st in zip(fig.axes, stations):
        ax.set_title(f"station {st}", fontsize=9)
    comp = Comparison("sections2d_routes_series60", "Conformal and Lewis vs Frank on Series 60 stations",
                      "Frank panels on Todd's offsets", [c for c in curves if "conformal" in c.label],
                      threshold=5e-3, domain=f"K y_w {kyw.min():g}-{kyw.max():g}, stations {stations}", figure=fig)
    lw = [c for c in curves if "lewis" in c.label and c.mask.any()]
    if lw:
        comp.notes = ("Lewis vs Frank (reported, not in pass/fail): max "
                      + f"{max(c.max_deviation for c in lw):.1%}, rms "
                      + f"{np.sqrt(np.mean(np.concatenate([(c.absolute_deviation / c.peak) ** 2 for c in lw]))):.1%}")
    comp.extra_curves = [c for c in curves if "lewis" in c.label]
    return comp


def compare_seaway_midship(*, routes=ROUTES):
    """SEAWAY midship section heave a33, b33 against the values read off the manual's figure (reported).

    Returns
    -------
    Comparison
    """
    import sections

    off = read_csv(data_path("section2d_seaway_containership_midship", "section_offsets.csv"))
    sec = sections.Section.from_offsets(off["y_half_breadth_m"], off["z_above_keel_m"], waterline=9.0)
    pts = {"a": ([0.8, 2.5], [215e3, 320e3]), "b": ([0.55], [132e3])}
    curves = []
    for r in routes:
        a = _heave(sec, pts["a"][0], r)[0]
        b = _heave(sec, pts["b"][0], r)[1]
        curves.append(Curve(f"a33 {r}", pts["a"][0], pts["a"][1], a))
        curves.append(Curve(f"b33 {r}", pts["b"][0], pts["b"][1], b))
    # dense curves for the figure
    import matplotlib.pyplot as plt

    w = np.linspace(0.2, 3.0, 40)
    fig, axes = plt.subplots(1, 2, figsize=(8.4, 3.2))
    for r in routes:
        a, b, _ = _heave(sec, w, r)
        axes[0].plot(w, a / 1e3, label=f"stripcore {r}")
        axes[1].plot(w, b / 1e3, label=f"stripcore {r}")
    axes[0].plot(pts["a"][0], np.array(pts["a"][1]) / 1e3, "ko", mfc="none", label="SEAWAY Fig. 4.12 (read off)")
    axes[1].plot(pts["b"][0], np.array(pts["b"][1]) / 1e3, "ko", mfc="none", label="SEAWAY Fig. 4.12 (read off)")
    axes[0].set_ylabel("a33 [t/m]")
    axes[1].set_ylabel("b33 [t/(m s)]")
    for ax in axes:
        ax.set_xlabel("ω [rad/s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    fig.suptitle(f"SEAWAY container-ship midship section (B 25.4 m, d 9 m)\nreference: {SEAWAY}", fontsize=9)
    fig.tight_layout()
    return Comparison("sections2d_seaway_midship", "SEAWAY midship section heave a33, b33 (figure-read)", SEAWAY,
                      curves, threshold=None, domain="3 figure-read points",
                      notes="figure-read values, ±8 %: reported only", figure=fig)
