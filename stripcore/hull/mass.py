"""Mass per unit length, centre of gravity and pitch gyradius of a hull.

docs/theory.md §5.6: the ship mass per unit length :math:`m_s(x)` must be
consistent with the load model,

.. math:: \\int m_s\\,dx=\\rho\\nabla,\\qquad \\int m_s\\,(x-x_G)\\,dx=0\\ (x_G=\\mathrm{LCB}),
          \\qquad \\int m_s\\,(x-x_G)^2\\,dx=I_{yy}=\\rho\\nabla k_{yy}^2,

all with the engine's one quadrature (trapezoid rule on the stations). Two
ways to get there:

* **standard distribution** (default): buoyancy-shaped with a quadratic
  correction, :math:`m_s=\\rho A(x)\\,[1+c\\,q(\\xi)]`, :math:`\\xi=x-x_B`, with
  :math:`q=\\xi^2+p\\xi+r` discretely orthogonal to 1 and :math:`\\xi` under the
  buoyancy weights (so mass and LCG are exactly those of the buoyancy) and
  :math:`c` set by the pitch gyradius (default 0.25 L). :math:`c=0` is
  "weight equals buoyancy locally" (zero still-water loads); the factor
  :math:`1+cq` must stay >= 0, which bounds the achievable gyradius.
* **user weight curve** ``mass_per_length`` [kg/m] at the stations or at its
  own positions ``mass_x`` (linear interpolation, zero outside). It must match
  the displacement within ``mass_rtol`` (default 1 %) and put LCG on LCB
  within ``lcg_tolerance`` L (default 0.5 % L), otherwise :class:`MassError`
  (the ship would not float level). Inside the tolerances it is corrected
  exactly by a linear factor :math:`\\alpha+\\beta\\xi`, reported in
  :attr:`MassDistribution.correction`. The pitch gyradius is then derived;
  a ``pitch_gyradius`` given as well must agree within 1 % of L.

The height of G above the baseline, ``kg``, defaults to KB, which makes the
pitch restoring Fukuda's classical :math:`2\\rho g\\int y_wx^2dx`; otherwise
the restoring gains :math:`\\rho g\\nabla(\\overline{KB}-\\overline{KG})`
(docs/theory.md §5.10).

Plausibility (unit slips). The mass data are checked against the hull before
they are used:

* :math:`\\overline{GM}_L=\\overline{KB}+\\overline{BM}_L-\\overline{KG}` must be
  positive, always: the heave–pitch restoring matrix has
  :math:`C_{33}C_{55}-C_{35}^2=(\\rho g)^2A_{wp}\\nabla\\,\\overline{GM}_L` and
  :math:`C_{55}\\ge\\rho g\\nabla\\,\\overline{GM}_L`, so :math:`\\overline{GM}_L\\le0`
  is a ship without pitch stability (rule ``gm-l-not-positive``);
* KG must lie above :data:`KG_MIN_OVER_DRAFT` T and below the height limit
  :math:`\\max(2H, 3T)`, with :math:`H=\\max(z_{max}, T)` the hull's known height
  (:math:`z_{max}` the largest height of its offsets above the baseline; offsets
  that stop at the waterline give :math:`H=T`) (rule ``kg-implausible``);
* a given pitch gyradius must lie in [:data:`GYRADIUS_MIN_OVER_L`,
  :data:`GYRADIUS_MAX_OVER_L`] L (rule ``gyradius-implausible``);
* the messages name the likely slip (mm, cm, feet, inches, a ratio given as
  metres; t/m, kN/m or N/m for a weight curve, LCG from the AP).

``accept_unusual_mass=True`` keeps a KG or gyradius outside these ranges (an
unusual but intended value); it never accepts :math:`\\overline{GM}_L\\le0`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import MassError

#: Default tolerances of the mass checks.
MASS_RTOL = 0.01
LCG_TOLERANCE = 0.005
GYRADIUS_TOLERANCE = 0.01

#: Plausible KG: above this fraction of the draft T ...
KG_MIN_OVER_DRAFT = 0.1
#: ... and below max(KG_MAX_OVER_HEIGHT * H, KG_MAX_OVER_DRAFT * T), H = max(largest offsets z, T).
KG_MAX_OVER_HEIGHT = 2.0
KG_MAX_OVER_DRAFT = 3.0
#: Plausible pitch gyradius k_yy, as fractions of L (ships: 0.2-0.3 L).
GYRADIUS_MIN_OVER_L = 0.1
GYRADIUS_MAX_OVER_L = 0.4

#: Length units a value may have been typed in by mistake: name -> metres per unit.
_LENGTH_SLIPS = (("mm", 1e-3), ("cm", 1e-2), ("inches", 0.0254), ("feet", 0.3048))


@dataclass(frozen=True)
class MassDistribution:
    """Mass data of a hull at its stations.

    Attributes
    ----------
    mass_per_length : ndarray
        :math:`m_s` at the stations [kg/m].
    mass : float
        :math:`\\int m_s\\,dx` [kg] (equals :math:`\\rho\\nabla` to round-off).
    lcg : float
        :math:`x_G` [m], midship axes (equals LCB to round-off).
    kg : float
        Height of G above the baseline [m].
    pitch_gyradius : float
        :math:`k_{yy}=\\sqrt{I_{yy}/m}` [m] about G.
    pitch_inertia : float
        :math:`I_{yy}=\\int m_s(x-x_G)^2dx` [kg m²].
    kind : str
        ``"standard"`` or ``"user"``.
    correction : tuple of float
        ``(alpha - 1, beta * L)`` applied to a user curve (0, 0 for the standard one).
    """

    mass_per_length: np.ndarray
    mass: float
    lcg: float
    kg: float
    pitch_gyradius: float
    pitch_inertia: float
    kind: str
    correction: tuple = (0.0, 0.0)


def mass_distribution(hull, *, mass_per_length=None, mass_x=None, lcg=None, pitch_gyradius=None, kg=None,
                      mass_rtol=MASS_RTOL, lcg_tolerance=LCG_TOLERANCE, file=None,
                      accept_unusual_mass=False) -> MassDistribution:
    """Mass distribution of ``hull`` (see the module docstring).

    Parameters
    ----------
    hull : Hull
        Supplies stations, areas, weights, rho, length, KB.
    mass_per_length : array_like, optional
        User weight per metre [kg/m].
    mass_x : array_like, optional
        Positions of ``mass_per_length`` [m], midship axes; default the stations.
    lcg : float, optional
        Intended LCG [m], midship axes; must equal LCB within ``lcg_tolerance`` L.
    pitch_gyradius : float, optional
        :math:`k_{yy}` [m]; default 0.25 L (standard distribution).
    kg : float, optional
        KG [m] above the baseline; default KB.
    mass_rtol : float
        Relative tolerance of the total mass against :math:`\\rho\\nabla`.
    lcg_tolerance : float
        Tolerance of LCG against LCB, as a fraction of L.
    file : str, optional
        Name of the mass input, for error messages.
    accept_unusual_mass : bool, default False
        Keep a KG or pitch gyradius outside the plausible ranges (module
        docstring); :math:`\\overline{GM}_L\\le0` is refused all the same.

    Raises
    ------
    MassError
        Mass or LCG outside the tolerances, negative or non-finite weights,
        unattainable gyradius, gyradius inconsistent with the weight curve,
        a KG or gyradius implausible for the hull (a unit slip), GM_L <= 0,
        arguments that are not numbers.
    """
    w, x = hull.weights, hull.x
    L = hull.length
    rho_a = hull.rho * hull.area
    disp = float(w @ rho_a)
    xb = float(w @ (rho_a * x)) / disp
    xi = x - xb
    file = file or hull.file
    if not isinstance(accept_unusual_mass, (bool, np.bool_)):
        raise MassError(f"accept_unusual_mass must be True or False, got {accept_unusual_mass!r}", "not-a-boolean",
                        file=file)
    kg = hull.kb if kg is None else _real("KG", kg, file)
    lcg = None if lcg is None else _real("LCG", lcg, file)
    if pitch_gyradius is not None:
        pitch_gyradius = _real("pitch gyradius", pitch_gyradius, file)
    for name, v in (("mass_rtol", mass_rtol), ("lcg_tolerance", lcg_tolerance)):
        if not _real(name, v, file) > 0:
            raise MassError(f"{name} = {v!r} must be > 0", "not-positive", file=file)
    _check_centre(kg, lcg, xb, L, lcg_tolerance, file)
    if not accept_unusual_mass:
        _check_plausible_kg(hull, kg, file)
        if pitch_gyradius is not None:
            _check_plausible_gyradius(pitch_gyradius, L, file)
    _check_gm_l(hull, kg, file)
    if mass_per_length is None:
        m = _standard_distribution(hull, rho_a, xi, disp, pitch_gyradius, file)
        kind, corr = "standard", (0.0, 0.0)
    else:
        m, corr = _user_distribution(hull, mass_per_length, mass_x, xi, disp, xb, mass_rtol, lcg_tolerance, file)
        kind = "user"
    m = np.where(np.abs(m) < 1e-15 * np.abs(m).max(), 0.0, m)
    mass = float(w @ m)
    xg = float(w @ (m * x)) / mass
    iyy = float(w @ (m * (x - xg) ** 2))
    kyy = float(np.sqrt(iyy / mass))
    if mass_per_length is not None and pitch_gyradius is not None:
        if abs(kyy - float(pitch_gyradius)) > GYRADIUS_TOLERANCE * L:
            raise MassError(f"pitch_gyradius {float(pitch_gyradius):.6g} m disagrees with the weight curve's "
                            f"{kyy:.6g} m (> {100 * GYRADIUS_TOLERANCE:g} % L); give one or the other "
                            "(docs/theory.md §5.6: never mix an independent k_yy with an unrelated m_s)",
                            "gyradius-mismatch", file=file)
    m.setflags(write=False)
    return MassDistribution(m, mass, xg, float(kg), kyy, iyy, kind, corr)


def _real(name, v, file):
    """``v`` as a finite float, or :class:`MassError` (booleans, strings, arrays and NaN are refused)."""
    if isinstance(v, np.ndarray) and v.ndim == 0:
        v = v[()]
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, float, np.integer, np.floating)):
        raise MassError(f"{name} must be a number, got {type(v).__name__} {v!r}",
                        "not-a-number", file=file)
    if not np.isfinite(v):
        raise MassError(f"{name} = {v!r} is not finite", "not-finite", file=file)
    return float(v)


def hull_height(hull) -> float:
    """The hull's known height above the baseline [m]: :math:`H=\\max(z_{max}, T)`.

    :math:`z_{max}` is the largest waterline height of the hull's offsets grid (``hull.offsets``);
    offsets that stop at the waterline (or a hull without a grid) give the draft T.
    """
    zmax = 0.0
    offsets = getattr(hull, "offsets", None)
    if offsets is not None and np.size(offsets.z):
        zmax = float(np.max(offsets.z))
    return max(zmax, float(hull.draft))


def _slip_hint(value, lo, hi, what):
    """``" typed in mm? (6.5 m would be plausible)"``: the length units that bring ``value`` into [lo, hi]."""
    hints = [f"{what} typed in {unit}? ({value * scale:.4g} m would be plausible)"
             for unit, scale in _LENGTH_SLIPS if lo <= value * scale <= hi]
    return " " + "; ".join(hints[:2]) if hints else ""


def _check_plausible_kg(hull, kg, file):
    """KG between :data:`KG_MIN_OVER_DRAFT` T and max(2 H, 3 T), H = :func:`hull_height`, naming the slip."""
    T = float(hull.draft)
    H = hull_height(hull)
    hi = max(KG_MAX_OVER_HEIGHT * H, KG_MAX_OVER_DRAFT * T)
    lo = KG_MIN_OVER_DRAFT * T
    if lo <= kg <= hi:
        return
    rule_txt = (f"the hull's height H = max(largest offsets z, T) = {H:.4g} m and draught T = {T:.4g} m put a "
                f"ship's KG in [{lo:.4g}, {hi:.4g}] m = [{KG_MIN_OVER_DRAFT:g} T, max({KG_MAX_OVER_HEIGHT:g} H, "
                f"{KG_MAX_OVER_DRAFT:g} T)]")
    if kg > hi:
        hint = _slip_hint(kg, max(lo, hull.kb * 0.5), hi, "KG")
        msg = f"KG = {kg:.6g} m is {kg / T:.3g} times the draught T = {T:.4g} m, far above the hull:"
    elif kg <= 0:
        hint = " KG is measured up from the baseline (keel), not from the waterline (that would be KG - T)."
        msg = f"KG = {kg:.6g} m is at or below the keel (baseline z = 0):"
    else:
        hint = (" a ratio (KG/T or KG/D) given as metres?" if kg < 1.5 else "") + \
            " KG is measured up from the baseline in metres."
        msg = f"KG = {kg:.6g} m is only {kg / T:.3g} T above the keel:"
    raise MassError(f"{msg}{hint} ({rule_txt}); give KG in m above the baseline, or set "
                    "accept_unusual_mass = true to keep an unusual but intended value", "kg-implausible", file=file)


def _check_plausible_gyradius(k, L, file):
    """A given pitch gyradius in [:data:`GYRADIUS_MIN_OVER_L`, :data:`GYRADIUS_MAX_OVER_L`] L, naming the slip."""
    lo, hi = GYRADIUS_MIN_OVER_L * L, GYRADIUS_MAX_OVER_L * L
    if not (np.isfinite(k) and k > 0):
        raise MassError(f"pitch gyradius must be positive, got {k!r}", "gyradius", file=file)
    if lo <= k <= hi:
        return
    hint = _slip_hint(k, lo, hi, "k_yy") if k > 0.5 * L else ""
    if k < lo and GYRADIUS_MIN_OVER_L <= k <= GYRADIUS_MAX_OVER_L:
        hint = f" the ratio k_yy/L given as metres? (that is pitch_gyradius_over_length = {k:g}){hint}"
    raise MassError(f"pitch gyradius k_yy = {k:.6g} m is {k / L:.4g} L for L = {L:.6g} m; a ship's k_yy lies in "
                    f"[{GYRADIUS_MIN_OVER_L:g}, {GYRADIUS_MAX_OVER_L:g}] L (0.2-0.3 L typical, at most 0.5 L with "
                    f"every mass inside the hull):{hint or ' check the value and its units'}; give k_yy in m, or "
                    "set accept_unusual_mass = true to keep an unusual but intended value", "gyradius-implausible",
                    file=file)


def _check_gm_l(hull, kg, file):
    """:math:`\\overline{GM}_L=\\overline{KB}+\\overline{BM}_L-\\overline{KG}>0` (module docstring), with the
    hydrostatics of :meth:`stripcore.Hull.hydrostatics` (trapezoid rule, :math:`I_L` about the LCF)."""
    w, x, yw = hull.weights, hull.x, hull.half_breadth
    awp = float(w @ (2 * yw))
    lcf = float(w @ (2 * yw * x)) / awp
    bml = float(w @ (2 * yw * (x - lcf) ** 2)) / hull.volume
    kb = hull.kb
    gml = kb + bml - kg
    if gml > 0:
        return
    raise MassError(f"KG = {kg:.6g} m gives GM_L = KB + BM_L - KG = {kb:.4g} + {bml:.4g} - {kg:.6g} = {gml:.4g} m "
                    f"<= 0: no positive heave-pitch restoring (C33 C55 - C35^2 = (rho g)^2 Awp V GM_L), physically "
                    f"absurd for a ship (draught T = {hull.draft:.4g} m, height H = {hull_height(hull):.4g} m); "
                    "check KG and its units (m above the baseline)", "gm-l-not-positive", file=file)


def _check_centre(kg, lcg, xb, L, lcg_tolerance, file):
    """A given LCG must be on the LCB ``xb`` within ``lcg_tolerance`` L (the message names a likely slip)."""
    if lcg is not None:
        if abs(lcg - xb) > lcg_tolerance * L:
            hint = ""
            if abs(lcg - 0.5 * L - xb) <= lcg_tolerance * L:
                hint = (f"; LCG - L/2 = {lcg - 0.5 * L:.6g} m would match: LCG measured from the AP? Give it in "
                        "midship axes (+ forward)")
            elif abs(lcg) > L:
                hint = "; |LCG| > L: typed in mm or cm?"
            raise MassError(f"LCG = {lcg:.6g} m but LCB = {xb:.6g} m: they differ by "
                            f"{100 * (lcg - xb) / L:+.3f} % L > {100 * lcg_tolerance:g} % L, "
                            f"the ship would not float level (trim is not modelled){hint}", "lcg-mismatch",
                            file=file)


def _standard_distribution(hull, rho_a, xi, disp, pitch_gyradius, file):
    """:math:`m_s=\\rho A\\,[1+c\\,q(\\xi)]` with :math:`c` set by the pitch gyradius (module docstring)."""
    w, L = hull.weights, hull.length
    k = 0.25 * L if pitch_gyradius is None else float(pitch_gyradius)
    if not (np.isfinite(k) and k > 0):
        raise MassError(f"pitch gyradius must be positive, got {pitch_gyradius!r}", "gyradius", file=file)
    s0 = disp
    s2 = float(w @ (rho_a * xi ** 2))
    s3 = float(w @ (rho_a * xi ** 3))
    q = xi ** 2 - (s3 / s2) * xi - s2 / s0
    denom = float(w @ (rho_a * q * xi ** 2))
    qm = q[hull.area > 0]
    if not abs(denom) > 1e-12 * disp * L ** 4 or qm.max() <= 0 or qm.min() >= 0:
        # fewer than three stations carry buoyancy: only the buoyancy's own gyradius is possible
        c, cmin, cmax = 0.0, 0.0, 0.0
        if pitch_gyradius is not None and abs(np.sqrt(s2 / disp) - k) > 1e-9 * L:
            raise MassError(f"pitch gyradius {k:.6g} m cannot be reached with buoyancy at fewer than three "
                            "stations; give a weight curve", "gyradius-unattainable", file=file)
    else:
        c = (disp * k * k - s2) / denom
        cmin, cmax = -1.0 / qm.max(), -1.0 / qm.min()
    if not (cmin <= c <= cmax):
        kmin = np.sqrt(max(s2 + cmin * denom, 0.0) / disp)
        kmax = np.sqrt((s2 + cmax * denom) / disp)
        raise MassError(f"pitch gyradius {k:.6g} m = {k / L:.4f} L cannot be reached by the standard "
                        f"distribution rho*A*(1 + c*q) with positive weights; attainable "
                        f"[{kmin / L:.4f}, {kmax / L:.4f}] L. Give a weight curve (mass_per_length)",
                        "gyradius-unattainable", file=file)
    return rho_a * (1.0 + c * q)


def _user_weights(hull, mass_per_length, mass_x, file):
    """The user weight curve at the stations [kg/m], checked (shape, finite, >= 0) and interpolated."""
    x = hull.x
    mpl = np.asarray(mass_per_length, dtype=float)
    if mass_x is not None:
        mx = np.asarray(mass_x, dtype=float)
        if mx.shape != mpl.shape or mx.ndim != 1:
            raise MassError(f"mass_x and mass_per_length must be 1-D of equal length, got {mx.shape}, "
                            f"{mpl.shape}", "shape", file=file)
        bad = ~np.isfinite(mx)
        if bad.any():
            raise MassError("mass position is not finite", "not-finite", file=file,
                            point=int(np.argmax(bad)))
        if np.any(np.diff(mx) <= 0):
            i = int(np.argmax(np.diff(mx) <= 0)) + 1
            raise MassError("mass positions must increase strictly", "unsorted-x", file=file, point=i)
    elif mpl.shape != x.shape:
        raise MassError(f"mass_per_length has {mpl.size} values for {x.size} stations (give mass_x)",
                        "shape", file=file)
    bad = ~np.isfinite(mpl)
    if bad.any():
        i = int(np.argmax(bad))
        raise MassError(f"weight per metre {mpl[i]!r} is not finite", "not-finite", file=file,
                        station=None if mass_x is not None else hull.labels[i], point=i)
    neg = mpl < 0
    if neg.any():
        i = int(np.argmax(neg))
        raise MassError(f"weight per metre {mpl[i]:.6g} kg/m is negative", "negative-mass", file=file,
                        station=None if mass_x is not None else hull.labels[i], point=i)
    if mass_x is not None:
        mpl = np.interp(x, mx, mpl, left=0.0, right=0.0)
    return mpl


def _user_distribution(hull, mass_per_length, mass_x, xi, disp, xb, mass_rtol, lcg_tolerance, file):
    """The user weight curve checked against displacement and LCB, corrected exactly by
    :math:`\\alpha+\\beta\\xi`; returns ``(m_s, (alpha - 1, beta L))`` (module docstring)."""
    w, x, L = hull.weights, hull.x, hull.length
    mpl = _user_weights(hull, mass_per_length, mass_x, file)
    total = float(w @ mpl)
    if not abs(total - disp) <= mass_rtol * disp:
        ratio = total / disp
        hint = ""
        for unit, factor in (("t/m", 1e-3), ("kN/m (a weight, not a mass)", 9.81e-3), ("N/m (a weight, not a mass)",
                                                                                    9.81)):
            if abs(ratio / factor - 1.0) <= 0.1:
                hint = f"; mass_per_length given in {unit}? It must be kg/m"
        raise MassError(f"total mass {total / 1000:.6g} t does not match the displacement "
                        f"{disp / 1000:.6g} t ({100 * (total - disp) / disp:+.3f} %, tolerance "
                        f"{100 * mass_rtol:g} %): the ship would not float at this draft{hint}",
                        "mass-mismatch", file=file)
    xg = float(w @ (mpl * x)) / total
    if abs(xg - xb) > lcg_tolerance * L:
        raise MassError(f"LCG of the weight curve {xg:.6g} m differs from LCB {xb:.6g} m by "
                        f"{100 * (xg - xb) / L:+.3f} % L > {100 * lcg_tolerance:g} % L: the ship would not "
                        "float level", "lcg-mismatch", file=file)
    M0 = float(w @ mpl)
    M1 = float(w @ (mpl * xi))
    M2 = float(w @ (mpl * xi ** 2))
    det = M0 * M2 - M1 * M1
    alpha = disp * M2 / det
    beta = -disp * M1 / det
    return mpl * (alpha + beta * xi), (alpha - 1.0, beta * L)


__all__ = ["MassDistribution", "mass_distribution", "hull_height", "MASS_RTOL", "LCG_TOLERANCE", "GYRADIUS_TOLERANCE",
           "KG_MIN_OVER_DRAFT", "KG_MAX_OVER_HEIGHT", "KG_MAX_OVER_DRAFT", "GYRADIUS_MIN_OVER_L",
           "GYRADIUS_MAX_OVER_L"]
