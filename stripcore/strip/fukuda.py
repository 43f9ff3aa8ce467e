"""Heave–pitch strip theory of Fukuda/Watanabe type, ordinary and modified, with loads along the hull.

docs/theory.md §5. Time factor :math:`e^{+i\\omega_et}`; heave :math:`\\hat z` of G
up, pitch :math:`\\hat\\theta` bow down; :math:`\\xi=x-x_G`; the wave phase is
referred to midship (x from midship), :math:`\\zeta_a=1`.

Conservation form (what is implemented)
---------------------------------------
With the relative vertical velocity of a section
:math:`w=Dz_r/Dt=i\\omega_e(\\hat z-\\xi\\hat\\theta)+U\\hat\\theta-i\\omega\\zeta^*(x)`,
:math:`\\zeta^*=e^{-kd^*}C_e\\,e^{-ikx\\cos\\mu}` (§5.2) and
:math:`D/Dt=i\\omega_e-U\\partial_x`, the sectional force of §5.3 is

.. math:: F'=-i\\omega_e m'w-N'w-2\\rho g y_w z_r+U\\,\\partial_x(\\tilde M w),
          \\qquad \\tilde M=m'\\ \\text{(ordinary)},\\quad
          \\tilde M=m'-iN'/\\omega_e\\ \\text{(modified, §5.3 rule)}.

The only x-derivative is the exact derivative :math:`U\\partial_x(\\tilde Mw)`;
it is never formed: every integral of it is a boundary value,
:math:`\\int_{x_A}^{x_1}\\partial_x P\\,dx=[P]_{x_A}^{x_1}` and
:math:`\\int_{x_A}^{x_1}(x_1-x)\\partial_xP\\,dx=-(x_1-x_A)P_A+\\int_{x_A}^{x_1}P\\,dx`
(integration by parts, §5.4, §5.7). This is docs/theory.md's expanded form with
:math:`m'_x` integrated by parts under §5.2's rule that the slow x-variation of
:math:`e^{-kd^*}C_e` is neglected (identical when :math:`d^*` and
:math:`C_e` are constant, as for the test hull TH-1). The transom (end) terms
are the boundary values at :math:`x_A, x_F`: ``end_terms=True`` keeps them
(STF), ``False`` drops them (KKJ, :math:`m'` falling to zero just outside the
hull); with pointed ends the choice is moot (§5.8).

The net upward load per unit length is :math:`q=F'+\\omega_e^2m_s(\\hat z-\\xi\\hat\\theta)`
(inertia of the ship, §5.7), and the pitch restoring
:math:`\\rho g\\nabla(\\overline{KB}-\\overline{KG})` (§5.10) enters as the
distributed couple of the longitudinal weight and buoyancy components,
:math:`\\tau(x)=g\\hat\\theta\\,(m_s z_G-\\rho A z_b)` (bow-down, about an axis in
the still waterline), which integrates to :math:`-\\rho g\\nabla(z_B-z_G)\\hat\\theta`.
The equations of motion are the free-end conditions of the hull girder:

.. math:: \\int_{x_A}^{x_F} q\\,dx=0,\\qquad -\\int_{x_A}^{x_F}\\xi q\\,dx+\\int_{x_A}^{x_F}\\tau\\,dx=0,

evaluated with the one quadrature (trapezoid rule, :mod:`stripcore.hull.quadrature`);
they are the §5.6 system (see :func:`coefficients` for the explicit §5.4
table, which a test checks against this operator). The loads at a cut
:math:`x_1` (§5.7):

.. math:: Q(x_1)=\\int_{x_A}^{x_1}q\\,dx,\\qquad
          M(x_1)=\\int_{x_A}^{x_1}q\\,(x_1-x)\\,dx+\\int_{x_A}^{x_1}\\tau\\,dx,

reported hogging positive: ``vertical_bending_moment`` :math:`=-M`,
``vertical_shear_force`` :math:`=-Q` (docs/conventions.md "Loads and their signs", docs/theory.md §5.7). With the same
quadrature both vanish at :math:`x_F` to round-off (check 11).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..hull.quadrature import cut_integrals, trapezoid_weights

THEORIES = ("ordinary", "modified")


@dataclass(frozen=True)
class StripModel:
    """Station data of a hull for the strip equations (plain arrays, SI).

    Attributes
    ----------
    x : ndarray (n,)
        Stations [m], midship axes.
    half_breadth : ndarray (n,)
        :math:`y_w` [m].
    smith_depth : ndarray (n,)
        :math:`d^*=A/B` [m].
    area : ndarray (n,)
        :math:`A` [m²].
    centroid_height : ndarray (n,)
        :math:`z_b` [m] relative to the waterline (negative).
    mass_per_length : ndarray (n,)
        :math:`m_s` [kg/m].
    x_g : float
        LCG [m].
    z_g : float
        Height of G relative to the still waterline [m] (KG - T).
    pitch_inertia : float
        :math:`I_{yy}=\\int m_s\\xi^2dx` [kg m²].
    rho, g : float
    """

    x: np.ndarray
    half_breadth: np.ndarray
    smith_depth: np.ndarray
    area: np.ndarray
    centroid_height: np.ndarray
    mass_per_length: np.ndarray
    x_g: float
    z_g: float
    pitch_inertia: float
    rho: float = 1025.0
    g: float = 9.81

    @classmethod
    def from_hull(cls, hull):
        """Model of a :class:`stripcore.Hull` (station arrays and its mass distribution)."""
        m = hull.mass
        return cls(np.asarray(hull.x, float), np.asarray(hull.half_breadth, float),
                   np.asarray(hull.smith_depth, float), np.asarray(hull.area, float),
                   np.asarray(hull.centroid_height, float), np.asarray(m.mass_per_length, float),
                   float(m.lcg), float(m.kg - hull.draft), float(m.pitch_inertia), hull.rho, hull.g)

    @property
    def xi(self):
        """:math:`\\xi=x-x_G` [m]."""
        return self.x - self.x_g

    @property
    def weights(self):
        """Trapezoid weights [m]."""
        return trapezoid_weights(self.x)

    @property
    def couple_density(self):
        """:math:`\\tau_0=g(m_sz_G-\\rho Az_b)` [N m/m per rad]: the distributed pitch couple per unit pitch."""
        return self.g * (self.mass_per_length * self.z_g - self.rho * self.area * self.centroid_height)

    @property
    def restoring_correction(self):
        """:math:`\\rho g\\nabla(z_B-z_G)=-\\int\\tau_0dx` [N m/rad] (docs/theory.md §5.10)."""
        return -float(self.weights @ self.couple_density)


def _check_theory(theory):
    if theory not in THEORIES:
        raise ValueError(f"theory must be one of {THEORIES}, got {theory!r}")


def _broadcast_cases(omega, k, omega_e, mu, U):
    arrs = np.broadcast_arrays(*(np.asarray(v, float) for v in (omega, k, omega_e, mu, U)))
    return [a.ravel()[:, None] for a in arrs], arrs[0].shape


def wave_factor(model, k, mu):
    """:math:`\\zeta^*(x)/\\zeta_a=e^{-kd^*}C_e\\,e^{-ikx\\cos\\mu}` at the stations, shape (cases, n) (docs/theory.md §5.2)."""
    yw = model.half_breadth[None, :]
    smith = np.exp(-k * model.smith_depth[None, :])
    ce = np.sinc(k * yw * np.sin(mu) / np.pi)
    return smith * ce * np.exp(-1j * k * model.x[None, :] * np.cos(mu))


def operator(model, a33, b33, omega, k, omega_e, mu, U, *, theory="ordinary", end_terms=True, wave_loads=None):
    """Station-wise pieces of the load operator (module docstring), for all cases at once.

    Parameters
    ----------
    model : StripModel
    a33, b33 : ndarray, shape (cases, n)
        :math:`m'` [kg/m], :math:`N'` [kg/(m s)] at :math:`|\\omega_e|` of each case.
    omega, k, omega_e, mu, U : ndarray, shape (cases, 1)
        Wave frequency [rad/s], wave number [rad/m], signed encounter frequency
        [rad/s], wave direction [rad], forward speed [m/s].
    theory : {"ordinary", "modified"}
    end_terms : bool
    wave_loads : tuple of ndarray, optional
        ``(F_FK, F_D)``, shape (cases, n): sectional Froude–Krylov and
        diffraction forces per unit wave amplitude (STF, docs/theory.md §5.8;
        :func:`stripcore.strip.excitation.stf_excitation`). They replace the
        relative-motion wave terms: the local wave load becomes
        :math:`F'_{FK}+F'_D` and the wave part of the flux
        :math:`-F'_D/(i\\omega_e)`, so that :math:`U\\partial_x` of it is
        STF's speed term :math:`-\\frac{U}{i\\omega_e}\\partial_xF'_D`. It
        matches the modified radiation terms (STF's); with the ordinary ones
        the long-wave limit is lost (:func:`stripcore.rao` refuses the mix).

    Returns
    -------
    dict
        ``q`` (3, cases, n): local load per unit :math:`\\hat z`, :math:`\\hat\\theta`
        and wave amplitude; ``P`` (3, cases, n): the conserved flux
        :math:`\\tilde Mw`; ``P_ends`` (3, cases, 2): its values at
        :math:`x_A, x_F` as used in the boundary terms (zero without end terms);
        ``tau`` (n,): couple per unit pitch.
    """
    _check_theory(theory)
    rho, g = model.rho, model.g
    xi = model.xi[None, :]
    yw = model.half_breadth[None, :]
    ms = model.mass_per_length[None, :]
    zstar = wave_factor(model, k, mu)
    alpha = omega_e ** 2 * (a33 + ms) - 1j * omega_e * b33 - 2 * rho * g * yw
    beta = -1j * omega_e * U * a33 - U * b33
    q = np.stack([alpha + 0j * xi, -xi * alpha + beta,
                  (2 * rho * g * yw - omega * omega_e * a33 + 1j * omega * b33) * zstar])
    if theory == "ordinary":
        Mt = a33 + 0j
    else:
        with np.errstate(divide="ignore", invalid="ignore"):
            Mt = a33 - 1j * b33 / omega_e
    P = np.stack([1j * omega_e * Mt + 0j * xi, Mt * (-1j * omega_e * xi + U), -1j * omega * Mt * zstar])
    if wave_loads is not None:
        f_fk, f_d = (np.asarray(v, complex) for v in wave_loads)
        q[2] = f_fk + f_d
        P[2] = -f_d / (1j * omega_e)
    P_ends = P[..., [0, -1]].copy()
    if not end_terms:
        P_ends[:] = 0.0
    return {"q": q, "P": P, "P_ends": P_ends, "tau": model.couple_density}


def system(model, ops, U):
    """The 2×2 system from the free-end conditions: ``Z @ [z, theta] = F`` (§5.6 sign convention).

    Returns
    -------
    Z : ndarray, shape (cases, 2, 2)
        Impedance matrix; equals the §5.4/§5.6 matrix of :func:`coefficients`.
    F : ndarray, shape (cases, 2)
        Excitation :math:`(F_w, M_w)` per unit wave amplitude.
    """
    w = model.weights
    xi = model.xi
    q, P, Pe = ops["q"], ops["P"], ops["P_ends"]
    tau_int = float(w @ ops["tau"])
    Uc = U[:, 0]
    H = q @ w + Uc * (Pe[..., 1] - Pe[..., 0])                       # (3, cases)
    Pm = -(q * xi) @ w - Uc * (xi[-1] * Pe[..., 1] - xi[0] * Pe[..., 0]) + Uc * (P @ w)
    Pm = Pm + np.array([0.0, tau_int, 0.0])[:, None]
    Z = -np.stack([np.stack([H[0], H[1]], -1), np.stack([Pm[0], Pm[1]], -1)], -2)
    F = np.stack([H[2], Pm[2]], -1)
    return Z, F


def solve2(Z, F):
    """Solve the batched 2×2 systems by Cramer's rule (shape (cases, 2))."""
    det = Z[:, 0, 0] * Z[:, 1, 1] - Z[:, 0, 1] * Z[:, 1, 0]
    z = (F[:, 0] * Z[:, 1, 1] - Z[:, 0, 1] * F[:, 1]) / det
    t = (Z[:, 0, 0] * F[:, 1] - Z[:, 1, 0] * F[:, 0]) / det
    return np.stack([z, t], -1)


def loads(model, ops, X, U, cuts, *, end_terms=True):
    """Shear force and bending moment at ``cuts`` (docs/theory.md convention: upward Q, sagging-positive M).

    Parameters
    ----------
    model : StripModel
    ops : dict from :func:`operator`
    X : ndarray, shape (cases, 2)
        :math:`(\\hat z, \\hat\\theta)`.
    U : ndarray, shape (cases, 1)
    cuts : ndarray, shape (m,)
        Cut positions [m], midship axes; outside the hull the loads are zero.

    Returns
    -------
    Q, M : ndarray, shape (cases, m)
        :math:`Q(x_1)` [N/m per m wave amplitude] and :math:`M(x_1)` [N m/m] of §5.7
        (the caller reports :math:`-Q`, :math:`-M`).
    """
    x = model.x
    cuts = np.asarray(cuts, float)
    inside = (cuts >= x[0]) & (cuts <= x[-1])
    c = np.clip(cuts, x[0], x[-1])
    zt = X[:, 0][:, None]
    th = X[:, 1][:, None]
    q = ops["q"][0] * zt + ops["q"][1] * th + ops["q"][2]
    P = ops["P"][0] * zt + ops["P"][1] * th + ops["P"][2]
    Pe = ops["P_ends"]
    PA = Pe[0, :, 0] * X[:, 0] + Pe[1, :, 0] * X[:, 1] + Pe[2, :, 0]
    PF = Pe[0, :, 1] * X[:, 0] + Pe[1, :, 1] * X[:, 1] + Pe[2, :, 1]
    q0, q1, _ = cut_integrals(q, x, c)
    p0, _, Pc = cut_integrals(P, x, c)
    t0, _, _ = cut_integrals(ops["tau"], x, c)
    at_end = c >= x[-1]
    Pc = np.where(at_end[None, :], PF[:, None], Pc)
    Uc = U
    Q = q0 + Uc * (Pc - PA[:, None])
    M = q1 - Uc * (c[None, :] - x[0]) * PA[:, None] + Uc * p0 + th * t0[None, :]
    return np.where(inside, Q, 0.0), np.where(inside, M, 0.0)


def _by_parts(f, xi, w, n, ends):
    """:math:`\\int \\xi^n f_x\\,d\\xi=[\\xi^n f]-n\\int\\xi^{n-1}f` (trapezoid; ``ends`` keeps the bracket)."""
    br = (xi[-1] ** n * f[..., -1] - xi[0] ** n * f[..., 0]) if ends else 0.0
    if n == 0:
        return br
    return br - n * ((f * xi ** (n - 1)) @ w)


def coefficients(model, a33, b33, omega_e, U, *, theory="ordinary", end_terms=True):
    """The heave–pitch coefficients of docs/theory.md §5.4 (explicit table, integration by parts).

    Parameters
    ----------
    model : StripModel
    a33, b33 : ndarray, shape (cases, n)
    omega_e, U : ndarray, shape (cases,) or (cases, 1)
    theory : {"ordinary", "modified"}
    end_terms : bool
        Keep the bracket (transom) terms of the integrations by parts.

    Returns
    -------
    dict of ndarray (cases,)
        ``a, b, c, d, e, g`` (heave equation) and ``A, B, C, D, E, G`` (pitch
        equation), sign convention of §5.4; ``C`` includes
        :math:`\\rho g\\nabla(z_B-z_G)`. Also ``mass`` :math:`\\rho\\nabla`
        and ``inertia`` :math:`I_{yy}`.
    """
    _check_theory(theory)
    w, xi = model.weights, model.xi
    we = np.asarray(omega_e, float).reshape(-1)
    V = np.asarray(U, float).reshape(-1)
    m, N = np.asarray(a33, float), np.asarray(b33, float)
    rg2 = 2 * model.rho * model.g
    yw = model.half_breadth
    I = lambda f, p=0: (f * xi ** p) @ w  # noqa: E731
    Ix = lambda f, p: _by_parts(f, xi, w, p, end_terms)  # noqa: E731
    c = rg2 * float(yw @ w) * np.ones_like(V)
    Gs = rg2 * float((yw * xi) @ w) * np.ones_like(V)
    Cs = rg2 * float((yw * xi ** 2) @ w) + model.restoring_correction
    if theory == "ordinary":
        out = dict(
            a=I(m), b=I(N) - V * Ix(m, 0), c=c, d=I(m, 1),
            e=I(N, 1) - V * Ix(m, 1) - 2 * V * I(m), g=Gs - V * I(N) + V ** 2 * Ix(m, 0),
            A=I(m, 2), B=I(N, 2) - V * Ix(m, 2) - 2 * V * I(m, 1),
            C=Cs - V * I(N, 1) + V ** 2 * Ix(m, 1), D=I(m, 1), E=I(N, 1) - V * Ix(m, 1), G=Gs * 1.0)
    else:
        r = V / we ** 2
        out = dict(
            a=I(m) + r * Ix(N, 0), b=I(N) - V * Ix(m, 0), c=c, d=I(m, 1),
            e=I(N, 1) - V * Ix(m, 1) - 2 * V * I(m) - V * r * Ix(N, 0),
            g=Gs + V ** 2 * Ix(m, 0) - V * Ix(N, 1) - 2 * V * I(N),
            A=I(m, 2), B=I(N, 2) - V * Ix(m, 2) - 2 * V * I(m, 1) - V * r * Ix(N, 1),
            C=Cs + V ** 2 * Ix(m, 1) - V * Ix(N, 2) - 2 * V * I(N, 1),
            D=I(m, 1), E=I(N, 1) - V * Ix(m, 1), G=Gs - V * Ix(N, 1))
    out["mass"] = float(model.mass_per_length @ w)
    out["inertia"] = model.pitch_inertia
    return out


def impedance(coef, omega_e):
    """§5.6 matrix from the coefficient table, shape (cases, 2, 2)."""
    we = np.asarray(omega_e, float).reshape(-1)
    c = coef
    Z11 = -we ** 2 * (c["mass"] + c["a"]) + 1j * we * c["b"] + c["c"]
    Z12 = we ** 2 * c["d"] - 1j * we * c["e"] - c["g"]
    Z21 = we ** 2 * c["D"] - 1j * we * c["E"] - c["G"]
    Z22 = -we ** 2 * (c["inertia"] + c["A"]) + 1j * we * c["B"] + c["C"]
    return np.stack([np.stack([Z11, Z12], -1), np.stack([Z21, Z22], -1)], -2)


def run(model, a33, b33, omega, k, omega_e, mu, U, cuts, *, theory="ordinary", end_terms=True, wave_loads=None):
    """Solve heave and pitch and the loads at ``cuts`` for a batch of cases.

    Parameters
    ----------
    model : StripModel
    a33, b33 : ndarray, shape (cases, n)
        Section coefficients at :math:`|\\omega_e|`.
    omega, k, omega_e, mu, U : array_like, shape (cases,)
    cuts : array_like, shape (m,)
    theory, end_terms, wave_loads : see :func:`operator`.

    Returns
    -------
    dict
        ``heave`` (cases,) [m/m], ``pitch`` (cases,) [rad/m], ``Q``, ``M``
        (cases, m) in the §5.7 convention, ``closure`` (cases,): max of
        :math:`|Q(x_F)|/\\max|Q|` and :math:`|M(x_F)|/\\max|M|` over the stations.
    """
    (omega, k, omega_e, mu, U), _ = _broadcast_cases(omega, k, omega_e, mu, U)
    ops = operator(model, a33, b33, omega, k, omega_e, mu, U, theory=theory, end_terms=end_terms,
                   wave_loads=wave_loads)
    Z, F = system(model, ops, U)
    X = solve2(Z, F)
    Q, M = loads(model, ops, X, U, cuts, end_terms=end_terms)
    Qs, Ms = loads(model, ops, X, U, model.x, end_terms=end_terms)
    with np.errstate(divide="ignore", invalid="ignore"):
        cq = np.abs(Qs[:, -1]) / np.abs(Qs).max(axis=1)
        cm = np.abs(Ms[:, -1]) / np.abs(Ms).max(axis=1)
    closure = np.nan_to_num(np.maximum(cq, cm), nan=0.0)
    return {"heave": X[:, 0], "pitch": X[:, 1], "Q": Q, "M": M, "closure": closure, "Z": Z, "F": F}


__all__ = ["StripModel", "THEORIES", "wave_factor", "operator", "system", "solve2", "loads", "coefficients",
           "impedance", "run"]
