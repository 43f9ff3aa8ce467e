"""Embedded hulls: Series 60 parents (Todd 1963), the Wigley models I–IV, KCS.

The data are package data under ``stripcore/data/`` (see ``stripcore/data/SOURCE.md``).
Every function accepts the mass options of :func:`stripcore.hull.mass.mass_distribution`
(``pitch_gyradius`` [m], default 0.25 L; ``kg`` [m above the baseline], default KB;
``lcg``; ``mass_per_length`` with ``mass_x``), ``rho``, ``g`` and ``n_stations``
(resampling, denser toward the ends).
"""
from __future__ import annotations

import csv
from importlib import resources

import numpy as np

from sections import Section

from ..errors import HullInputError
from .hull import Hull, check_station_count
from .offsets import WaterlineOffsets
from .quadrature import station_positions
from .readers import read_offsets_csv
from .series60 import _parse_series60_table, _series60_table_hull

#: Series 60 parents: Cb -> (model, L/B, B/T), Todd (1963) proportions.
SERIES60_PARENTS = {
    0.60: ("4210W", 7.50, 2.50),
    0.65: ("4211W", 7.25, 2.50),
    0.70: ("4212W", 7.00, 2.50),
    0.75: ("4213W", 6.75, 2.50),
    0.80: ("4214W", 6.50, 2.50),
}

#: Default length of the Series 60 hulls [m] (400 ft, the customary ship scale).
SERIES60_LENGTH = 121.92


def _check_lengths(who, **lengths):
    """``ValueError`` naming the first of ``lengths`` (None = default) that is not a positive finite number [m]."""
    for key, v in lengths.items():
        if v is None:
            continue
        ok = isinstance(v, (int, float, np.number)) and not isinstance(v, bool) and np.isfinite(v) and v > 0
        if not ok:
            raise HullInputError(f"{who}: {key} must be a positive length in metres, got {v!r}", "embedded-hull")


def _data(*parts):
    return resources.files("stripcore").joinpath("data", *parts)


def _series60_table(cb):
    model = SERIES60_PARENTS[cb][0]
    return _data("series60", f"series60_cb0{int(round(cb * 100))}_{model}_offsets_fraction.csv")


def series60(block_coefficient: float = 0.70, length: float = SERIES60_LENGTH, *, beam=None, draft=None,
             n_stations=None, rho=1025.0, g=9.81, smooth=True, **mass) -> Hull:
    """Series 60 hull (Todd 1963, DTMB 1712) scaled to ``length``.

    Parameters
    ----------
    block_coefficient : float, default 0.70
        Nominal :math:`C_b` in [0.60, 0.80]. The five parents (0.60, 0.65, 0.70,
        0.75, 0.80) are Todd's tables exactly; in between, the absolute
        half-breadths :math:`y/(B/2)` and L/B are interpolated linearly between
        the two neighbouring parents (an approximation of the series, noted in
        ``hull.notes``).
    length : float
        L between perpendiculars [m]; default 121.92 m (400 ft).
    beam, draft : float, optional
        Default Todd's proportions: :math:`B=L/(L/B)`, :math:`T=B/2.5`
        (L/B = 7.5, 7.25, 7.0, 6.75, 6.5 for Cb 0.60 ... 0.80).
    n_stations : int, optional
        Resample to this many stations, denser toward the ends; default the
        table's 25 stations (0, 0.5, 1, 1.5, 2, 3, ..., 18, 18.5, 19, 19.5, 20).
    rho, g : float
        Water density [kg/m³], gravity [m/s²].
    smooth : bool, default True
        Shape-preserving cubic through the offsets of each section.
    **mass
        Mass options (``pitch_gyradius=``, ``kg=``, ``lcg=``, ...).

    Returns
    -------
    Hull
    """
    try:
        cb = float(block_coefficient)
    except (TypeError, ValueError):
        raise HullInputError(f"series60: block_coefficient must be a number in [0.60, 0.80], got "
                         f"{block_coefficient!r}", "embedded-hull") from None
    _check_lengths("series60", length=length, beam=beam, draft=draft)
    if n_stations is not None:
        check_station_count(n_stations, "series60: n_stations")
    if not (0.60 - 1e-12 <= cb <= 0.80 + 1e-12):
        raise HullInputError(f"series60: block_coefficient must be in [0.60, 0.80], got {block_coefficient!r}", "embedded-hull")
    parents = sorted(SERIES60_PARENTS)
    exact = [p for p in parents if abs(p - cb) < 1e-9]
    if exact:
        lo = hi = exact[0]
        t = 0.0
    else:
        hi = next(p for p in parents if p > cb)
        lo = parents[parents.index(hi) - 1]
        t = (cb - lo) / (hi - lo)
    lb = (1 - t) * SERIES60_PARENTS[lo][1] + t * SERIES60_PARENTS[hi][1]
    bt = SERIES60_PARENTS[lo][2]
    B = length / lb if beam is None else float(beam)
    T = B / bt if draft is None else float(draft)
    name = f"Series 60 Cb {cb:.2f}"
    # With n_stations the hull is built at the resampled stations straight from the offsets grid (what
    # Hull.resample does) instead of first at the table's 25 stations; not with a weight curve given
    # at the table's stations, which Hull.resample refuses to carry over.
    direct = n_stations is not None and "mass_per_length" not in mass
    with _series60_table(lo).open() as fh:
        t_lo = _parse_series60_table(fh, length=length, beam=B, draft=T, name=name, smooth=smooth)
    if lo == hi:
        notes = tuple(t_lo["notes"]) + (f"Todd (1963) parent {SERIES60_PARENTS[lo][0]}, L/B {lb:g}, B/T {bt:g}",)
        grid, x, source, file, labels = t_lo["grid"], t_lo["x"], t_lo["source"], t_lo["file"], t_lo["labels"]
    else:
        with _series60_table(hi).open() as fh:
            t_hi = _parse_series60_table(fh, length=length, beam=B, draft=T, name=name, smooth=smooth)
        a, b = t_lo["grid"], t_hi["grid"]
        grid = WaterlineOffsets(a.x, a.z, (1 - t) * a.y + t * b.y, T, smooth=smooth, name=name)
        notes = (f"interpolated {1 - t:.3f} x Cb {lo:.2f} + {t:.3f} x Cb {hi:.2f} parents "
                 f"(absolute half-breadths), L/B {lb:.4g}, B/T {bt:g}",)
        x, source, file, labels = a.x, "stripcore/data/series60", None, t_lo["labels"]
    if direct:
        n = int(n_stations)
        xs = station_positions(n, x[0], x[-1], 0.5)
        return Hull(xs, grid.sections(xs), length=length, draft=T, mass=dict(mass), rho=rho, g=g, name=name,
                    source=source, notes=notes + (f"resampled to {n} stations (clustering 0.5)",), offsets=grid,
                    file=file)
    if lo == hi:
        # the table's own stations, sections and labels (and its checks)
        hull = _series60_table_hull(t_lo, length=length, draft=T, rho=rho, g=g, name=name, smooth=smooth,
                                    mass=mass)
        hull.notes = notes
    else:
        hull = Hull(x, grid.sections(x), length=length, draft=T, mass=mass, rho=rho, g=g, name=name,
                    source=source, notes=notes, offsets=grid, file=file, labels=labels)
    if n_stations is not None:
        hull = hull.resample(n_stations)
    return hull


def _wigley_table():
    with _data("wigley", "hull_definitions.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    return {r["model"]: r for r in rows}


def wigley_offsets(x, z, length, beam, draft, c1=0.2, c2=0.0, alpha=1.0):
    """Half-breadth of a Wigley hull (Journée 1992).

    .. math:: \\frac{2y}{B}=(1-\\zeta^2)(1-\\xi^2)(1+c_1\\xi^2+c_2\\xi^4)+\\alpha\\,\\zeta^2(1-\\zeta^8)(1-\\xi^2)^4,
              \\qquad \\xi=\\frac{2x}{L},\\ \\zeta=\\frac{z}{T}\\in[-1,0].

    Parameters
    ----------
    x, z : array_like (broadcast)
        Position from midship [m] and height relative to the waterline [m] (<= 0).
    length, beam, draft : float
        L, B, T [m].
    c1, c2, alpha : float
        Shape coefficients (``alpha`` is Journée's :math:`c_3`).
    """
    xi = 2.0 * np.asarray(x, float) / length
    zeta = np.asarray(z, float) / draft
    e = 1.0 - xi ** 2
    eta = (1 - zeta ** 2) * e * (1 + c1 * xi ** 2 + c2 * xi ** 4) + alpha * zeta ** 2 * (1 - zeta ** 8) * e ** 4
    return 0.5 * beam * np.clip(eta, 0.0, None)


def wigley(variant="I", *, length=None, beam=None, draft=None, coefficients=None, n_stations=41, points=41,
           clustering=0.5, rho=None, g=9.81, **mass) -> Hull:
    """Wigley hull I–IV (Journée 1992, Delft report 909) or any coefficients.

    Parameters
    ----------
    variant : {"I", "II", "III", "IV"}
        Model of ``stripcore/data/wigley/hull_definitions.csv`` (L 3 m; B 0.3 or
        0.6 m; T 0.1875 m; :math:`c_3` = 1 for I, II and 0 for III, IV).
    length, beam, draft : float, optional
        Override the model's dimensions [m].
    coefficients : tuple (c1, c2, alpha), optional
        Override the shape coefficients (see :func:`wigley_offsets`).
    n_stations : int, default 41
        Stations, denser toward the ends (the end stations have zero area).
    points : int, default 41
        Offsets per section (cosine-spaced in depth).
    rho : float, optional
        Default 1000 kg/m³ (the models were tested in fresh water).
    **mass
        Mass options; the table's :math:`k_{yy}` (0.25 L) is the default gyradius.
    """
    tab = _wigley_table()
    _check_lengths("wigley", length=length, beam=beam, draft=draft)
    n_stations = check_station_count(n_stations, "wigley: n_stations")
    if isinstance(points, bool) or not (float(points).is_integer() and points >= 2):
        raise HullInputError(f"wigley: points must be a whole number >= 2, got {points!r}", "embedded-hull")
    if variant not in tab:
        raise HullInputError(f"wigley: variant must be one of {sorted(tab)}, got {variant!r}", "embedded-hull")
    r = tab[variant]
    L = float(r["L_m"]) if length is None else float(length)
    B = float(r["B_m"]) if beam is None else float(beam)
    T = float(r["d_m"]) if draft is None else float(draft)
    c1, c2, alpha = ((float(r["c1"]), float(r["c2"]), float(r["alpha_c3"])) if coefficients is None
                     else tuple(float(c) for c in coefficients))
    if rho is None:
        rho = 1000.0
    if "pitch_gyradius" not in mass and length is None:
        mass["pitch_gyradius"] = float(r["kyy_m"])
    xs = station_positions(n_stations, -0.5 * L, 0.5 * L, clustering)
    t = np.linspace(0.0, 1.0, int(points))
    zz = -T * np.cos(0.5 * np.pi * t)       # keel -> waterline, dense at the waterline
    zz[-1] = 0.0
    secs = []
    for xv in xs:
        y = wigley_offsets(xv, zz, L, B, T, c1, c2, alpha)
        if y[-1] <= 0.0:
            secs.append(None)
            continue
        y[0] = 0.0
        secs.append(Section(y, zz, name=f"x={xv:.4g} m"))
    return Hull(xs, secs, length=L, draft=T, mass=mass, rho=rho, g=g, name=f"Wigley {variant}",
                source="stripcore/data/wigley (Journee 1992 formula)",
                notes=(f"Wigley c1={c1:g}, c2={c2:g}, c3={alpha:g}, L={L:g} m, B={B:g} m, T={T:g} m",))


#: KCS particulars (NMRI readhull.txt).
KCS_LENGTH = 230.0
KCS_BEAM = 32.2
KCS_DRAFT = 10.8


def kcs(*, n_stations=None, scale=1.0, rho=1025.0, g=9.81, **mass) -> Hull:
    """KCS container ship (KRISO, NMRI offsets), full scale L 230 m, B 32.2 m, T 10.8 m.

    The offsets run from x = -6 m (transom, aft of the AP) to 236.9 m (bulb)
    from the AP; they are converted to midship axes on entry. Note that the
    Lewis route misrepresents the bulbous-bow sections (docs/theory.md §5.10); prefer
    ``section_method="conformal"`` or ``"frank"`` for this hull.

    Parameters
    ----------
    n_stations : int, optional
        Resample (denser toward the ends); default the 57 given stations.
    scale : float, default 1
        Geometric scale factor (lengths divided by ``scale``).
    **mass
        Mass options (no official KG or k_yy is embedded: defaults KB, 0.25 L).
    """
    if isinstance(scale, bool) or not (isinstance(scale, (int, float, np.number)) and np.isfinite(scale)
                                       and scale > 0):
        raise HullInputError(f"kcs: scale must be a positive number (lengths are divided by it), got {scale!r}", "embedded-hull")
    if n_stations is not None:
        check_station_count(n_stations, "kcs: n_stations")
    with resources.as_file(_data("kcs", "kcs_offsets_body_plan.csv")) as p:
        hull = read_offsets_csv(p, length=KCS_LENGTH, draft=KCS_DRAFT, x_origin="AP", rho=rho, g=g,
                                name="KCS", detached="bridge", **({} if scale != 1.0 else mass))
    if scale != 1.0:
        s = float(scale)
        secs = [None if sec is None else Section(np.asarray(sec.y) / s, np.asarray(sec.z) / s, name=sec.name)
                for sec in hull.sections]
        off = hull.offsets
        grid = WaterlineOffsets(off.x / s, off.z / s, off.y / s, off.draft / s, name="KCS")
        hull = Hull(hull.x / s, secs, length=KCS_LENGTH / s, draft=KCS_DRAFT / s, mass=mass, rho=rho, g=g,
                    name=f"KCS 1:{s:g}", source=hull.source, notes=hull.notes + (f"scaled 1:{s:g}",),
                    offsets=grid, labels=hull.labels)
    if n_stations is not None:
        hull = hull.resample(n_stations)
    return hull


def th1(n_stations=81, *, points=201, rho=1025.0, g=9.81) -> Hull:
    r"""Test hull TH-1 of docs/theory.md Appendix B (a regression hull, not a ship).

    L = 100 m on x in [-50, 50] m, :math:`B(x)=16\,(1-(2x/L)^2)` m, T = 6 m, Lewis
    sections with :math:`\sigma=0.85` (``points`` offsets each), equally spaced
    stations (81 in the reference), mass :math:`m_s=\rho A` (so
    :math:`k_{yy}=L/\sqrt{20}`), KG = KB. Use with ``section_method="lewis"``,
    ``theory="ordinary"``.
    """
    L, T = 100.0, 6.0
    x = np.linspace(-0.5 * L, 0.5 * L, int(n_stations))
    B = 16.0 * (1.0 - (2.0 * x / L) ** 2)
    secs = [Section.lewis_form(b, T, 0.85, n=int(points)) if b > 1e-12 else None for b in B]
    hull = Hull(x, secs, length=L, draft=T, rho=rho, g=g, name="TH-1", source="docs/theory.md Appendix B",
                notes=("docs/theory.md Appendix B test hull: Lewis sigma 0.85, m_s = rho A, KG = KB",))
    return hull.with_mass(mass_per_length=rho * np.asarray(hull.area))


__all__ = ["series60", "wigley", "wigley_offsets", "kcs", "th1", "SERIES60_PARENTS", "SERIES60_LENGTH"]
