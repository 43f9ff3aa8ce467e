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
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import MassError

#: Default tolerances of the mass checks.
MASS_RTOL = 0.01
LCG_TOLERANCE = 0.005
GYRADIUS_TOLERANCE = 0.01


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
                      mass_rtol=MASS_RTOL, lcg_tolerance=LCG_TOLERANCE, file=None) -> MassDistribution:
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

    Raises
    ------
    MassError
        Mass or LCG outside the tolerances, negative or non-finite weights,
        unattainable gyradius, gyradius inconsistent with the weight curve.
    """
    w, x = hull.weights, hull.x
    L = hull.length
    rho_a = hull.rho * hull.area
    disp = float(w @ rho_a)
    xb = float(w @ (rho_a * x)) / disp
    xi = x - xb
    file = file or hull.file
    if kg is None:
        kg = hull.kb
    _check_centre(kg, lcg, xb, L, lcg_tolerance, file)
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


def _check_centre(kg, lcg, xb, L, lcg_tolerance, file):
    """KG must be finite; a given LCG must be finite and on the LCB ``xb`` within ``lcg_tolerance`` L."""
    if not np.isfinite(kg):
        raise MassError(f"KG = {kg!r} is not finite", "not-finite", file=file)
    if lcg is not None:
        if not np.isfinite(lcg):
            raise MassError(f"LCG = {lcg!r} is not finite", "not-finite", file=file)
        if abs(lcg - xb) > lcg_tolerance * L:
            raise MassError(f"LCG = {lcg:.6g} m but LCB = {xb:.6g} m: they differ by "
                            f"{100 * (lcg - xb) / L:+.3f} % L > {100 * lcg_tolerance:g} % L, "
                            "the ship would not float level (trim is not modelled)", "lcg-mismatch", file=file)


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
        raise MassError(f"total mass {total / 1000:.6g} t does not match the displacement "
                        f"{disp / 1000:.6g} t ({100 * (total - disp) / disp:+.3f} %, tolerance "
                        f"{100 * mass_rtol:g} %): the ship would not float at this draft",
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


__all__ = ["MassDistribution", "mass_distribution", "MASS_RTOL", "LCG_TOLERANCE", "GYRADIUS_TOLERANCE"]
