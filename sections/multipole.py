"""Ursell–Tasai multipole solution on a conformally mapped section.

docs/theory.md §3. On the mapping :math:`w=\\sum c_n\\chi^{-(2n-1)}` (see
:mod:`sections.mapping`) with :math:`q=i/\\chi`, :math:`\\xi=KM`, the
potential of each symmetry class is a wave singularity at the origin plus
wave-free multipoles that satisfy the free-surface condition exactly:

.. math::
    W^S_m = q^{2m}+\\xi\\sum_n\\frac{(-1)^{n+1}(2n-1)a_{2n-1}}{2m+2n-1}q^{2m+2n-1},
    \\qquad
    W^A_m = -i\\Big[q^{2m+1}+\\xi\\sum_n\\frac{(-1)^{n+1}(2n-1)a_{2n-1}}{2m+2n}q^{2m+2n}\\Big].

The body condition is imposed on the stream function at Gauss–Legendre angles
in :math:`(0,\\pi/2)` by least squares. Unlike docs/theory.md §3.4 the unknown is
the wave-singularity strength per unit velocity :math:`P=1/\\hat V` rather
than :math:`\\hat V`: the problem stays well posed when a mode radiates no
waves (roll of a circle about its centre), and :math:`P` has a closed form
after a QR projection, so one real factorisation serves all modes of a
class. Forces follow from
:math:`a_{jk}-\\frac{i}{\\omega}b_{jk}=-\\rho\\int_C\\hat\\varphi_kn_j\\,dl`,
the radiated wave ratio from :math:`\\bar A=\\pi K|P|` (§3.5).

**Truncation.** For every frequency the number of multipoles :math:`N_m`
climbs a ladder (8, 12, 16, 24, 32, 48, 64, with :func:`collocation_angles`
Gauss–Legendre angles plus the waterline) until the rms misfit
of the body condition, relative to the rms of the body function (its
non-constant part for sway and roll), is at most ``tolerance``. The body
condition is enforced exactly at the waterline (the classical treatment of
docs/theory.md §3.4): without it the misfit collects in the waterline corner and the
coefficients converge like :math:`N_m^{-2}`; with it like :math:`N_m^{-3}`.
On the semicircle the misfit bounds the coefficient error (misfit 2e-4 ↔
errors 1e-5 to 1.2e-4 over KR = 0.3–2; see the tests), so the default
``tolerance`` 2e-4 gives coefficients to about 2e-4 or better. The achieved misfit
and :math:`N_m` are returned per frequency and mode.

**Dofs and signs.** Results use the dataset convention (docs/conventions.md): sway
+y, heave +z (up), roll right-handed about +x with :math:`n_4=yn_z-zn_y`,
about the waterline centre. docs/theory.md §3.4's roll turns +y toward +d (down),
the opposite sense, so the sway–roll couplings change sign on output.

References
----------
Ursell, F. (1949) On the heaving motion of a circular cylinder on the surface
of a fluid. Q. J. Mech. Appl. Math. 2. Tasai, F. (1959) On the damping force
and added mass of ships heaving and pitching. Rep. Res. Inst. Appl. Mech.
Kyushu Univ. 7. Porter, W.R. (1960). Journée & Massie, *Offshore
Hydromechanics*, §6.3.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ._multipole_kernels import solve_class
from .errors import ConvergenceError, SectionsInputError
from .geometry import count, real_array, real_scalar
from .mapping import ConformalMap

#: Multipole counts tried in turn until the body-condition misfit meets the tolerance.
MULTIPOLE_LADDER = (8, 12, 16, 24, 32, 48, 64)
#: Default relative rms body-condition misfit.
DEFAULT_TOLERANCE = 2e-4
#: Weight of the waterline row relative to the largest Gauss weight (see _Precomputed).
WATERLINE_WEIGHT = 1e3
#: Multipoles used for the infinite-frequency problem.
INFINITE_FREQUENCY_TERMS = 96


@dataclass(frozen=True)
class MultipoleResult:
    """Raw result of :func:`solve` (arrays over frequency).

    Attributes
    ----------
    omega : ndarray (n,)
        Frequencies [rad/s].
    added_mass, damping : ndarray (n, 3, 3)
        :math:`a_{jk}`, :math:`b_{jk}` per unit length in DOF order
        (Sway, Heave, Roll), roll about the waterline centre, SI.
    wave_amplitude : ndarray (n, 3) complex
        Radiated wave amplitude on the :math:`+y` side per unit motion
        amplitude, phase relative to the motion at the origin's abscissa
        (:math:`\\pi K P`); :math:`\\bar A=|\\cdot|`.
    residual : ndarray (n, 3)
        Relative rms misfit of the body condition per mode.
    multipoles : ndarray (n, 3) int
        Number of multipoles used per mode.
    dofs : tuple of str
        The dofs of the last two axes (a subset of DOFS, in DOFS order).
    """

    omega: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    wave_amplitude: np.ndarray
    residual: np.ndarray
    multipoles: np.ndarray
    dofs: tuple = ("Sway", "Heave", "Roll")


@lru_cache(maxsize=64)
def _gauss_nodes(n):
    x, w = np.polynomial.legendre.leggauss(n)  # an eigenvalue problem: computed once per n
    x.setflags(write=False)
    w.setflags(write=False)
    return x, w


def _gauss_angles(n):
    x, w = _gauss_nodes(n)
    theta = 0.25 * np.pi * (x + 1.0)
    return theta, 0.25 * np.pi * w


class _Precomputed:
    """Frequency-independent arrays of one mapping at one truncation level."""

    def __init__(self, mapping: ConformalMap, n_multipoles: int, n_angles: int):
        c = mapping.coefficients
        a = mapping.normalised_coefficients
        n = np.arange(c.size)
        theta, weights = _gauss_angles(n_angles)
        # Row 0 is the waterline (theta = pi/2), where the body condition is
        # enforced (almost) exactly by a heavy weight: a plain least-squares
        # fit spreads its misfit into the waterline corner and pollutes the
        # wave amplitude, converging like N^-2 instead of N^-3 (semicircle).
        sqrt_w = np.sqrt(weights)
        theta = np.concatenate([[0.5 * np.pi], theta])
        sqrt_w = np.concatenate([[WATERLINE_WEIGHT * sqrt_w.max()], sqrt_w])
        weights = np.concatenate([[0.0], weights])  # not part of the quadrature
        y, d = mapping.contour(theta)
        d[0] = 0.0
        dy, dd = mapping.contour_derivative(theta)
        self.scale = mapping.scale
        self.y = np.ascontiguousarray(y)
        self.d = np.ascontiguousarray(d)
        self.sqrt_w = sqrt_w
        m = np.arange(1, n_multipoles + 1)
        sign = (-1.0) ** (n + 1) * (2 * n - 1) * a  # (-1)^{n+1}(2n-1)a_{2n-1}
        th = theta[:, None, None]
        # symmetric: q^{2m} + xi sum_n sign_n/(2m+2n-1) q^{2m+2n-1}
        p_s = (2 * m[:, None] + 2 * n[None, :] - 1).astype(float)  # (nm, nn)
        coef_s = sign[None, :] / p_s
        self.sym = (
            np.ascontiguousarray(np.sin(2 * m[None, :] * theta[:, None])),
            np.ascontiguousarray((coef_s[None] * np.sin(p_s[None] * th)).sum(-1)),
            np.ascontiguousarray(np.cos(2 * m[None, :] * theta[:, None])),
            np.ascontiguousarray((coef_s[None] * np.cos(p_s[None] * th)).sum(-1)),
        )
        # antisymmetric: -i[q^{2m+1} + xi sum_n sign_n/(2m+2n) q^{2m+2n}]
        # Re(-i e^{ip theta}) = sin(p theta), Im = -cos(p theta)
        p_a = (2 * m[:, None] + 2 * n[None, :]).astype(float)
        coef_a = sign[None, :] / p_a
        self.anti = (
            np.ascontiguousarray(-np.cos((2 * m[None, :] + 1) * theta[:, None])),
            np.ascontiguousarray(-(coef_a[None] * np.cos(p_a[None] * th)).sum(-1)),
            np.ascontiguousarray(np.sin((2 * m[None, :] + 1) * theta[:, None])),
            np.ascontiguousarray((coef_a[None] * np.sin(p_a[None] * th)).sum(-1)),
        )
        # body functions (stream function per unit velocity, docs/theory.md §3.4) and
        # n_j dl/dtheta * weight. Heave here is +d (down); roll turns +y toward +d.
        self.heave_f = np.ascontiguousarray((-y)[None, :])
        self.heave_n = np.ascontiguousarray((dy * weights)[None, :])
        self.anti_f = np.ascontiguousarray(np.vstack([d, -0.5 * (y**2 + d**2)]))
        self.anti_n = np.ascontiguousarray(np.vstack([-dd * weights, (y * dy + d * dd) * weights]))


@lru_cache(maxsize=256)
def _precomputed(coefficients: tuple, n_multipoles: int, n_angles: int) -> _Precomputed:
    return _Precomputed(ConformalMap(np.array(coefficients)), n_multipoles, n_angles)


def collocation_angles(n_multipoles: int) -> int:
    """Gauss–Legendre collocation angles used with ``n_multipoles`` (plus the waterline row).

    :math:`\\lfloor 3(N_m+2)/2\\rfloor`: on Lewis forms and a 10-term rounded
    rectangle the coefficients are the same to 1e-6 relative from
    :math:`N_m+4` to :math:`3(N_m+2)` angles, and the misfit remains a
    faithful error indicator (it drops toward zero as the fit approaches
    interpolation, so fewer angles are not used).
    """
    return (3 * (n_multipoles + 2)) // 2


def _levels(min_multipoles, max_multipoles):
    ladder = [m for m in MULTIPOLE_LADDER if min_multipoles <= m <= max_multipoles]
    if not ladder or ladder[-1] != max_multipoles:
        ladder.append(max_multipoles)
    return sorted(set(ladder))


def _solve_adaptive(mapping, K, symmetric, tolerance, min_multipoles, max_multipoles):
    """Climb the multipole ladder per frequency until the misfit <= tolerance.

    The misfit grows with :math:`\\xi=KM`, so frequencies are taken in
    increasing order in small chunks: once a whole chunk fails at a level, the
    higher frequencies skip that level (they would fail too). This avoids
    solving most of the high frequencies at every level below their own.
    """
    nb = 1 if symmetric else 2
    force = np.zeros((K.size, nb, nb), dtype=complex)
    amp = np.zeros((K.size, nb), dtype=complex)
    res = np.full((K.size, nb), np.inf)
    used = np.zeros((K.size, nb), dtype=int)
    pending = np.argsort(K, kind="stable")
    chunk = max(4, K.size // 8)
    key = tuple(float(v) for v in mapping.coefficients)
    levels = _levels(min_multipoles, max_multipoles)
    for level, n_m in enumerate(levels):
        if pending.size == 0:
            break
        last = level == len(levels) - 1
        pre = _precomputed(key, n_m, collocation_angles(n_m))
        arrays = pre.sym if symmetric else pre.anti
        bodyf = pre.heave_f if symmetric else pre.anti_f
        normal = pre.heave_n if symmetric else pre.anti_n
        failed = []
        start = 0
        while start < pending.size:
            idx = pending[start:] if last else pending[start:start + chunk]
            f, p, r = solve_class(0 if symmetric else 1, np.ascontiguousarray(K[idx]), pre.scale,
                                  pre.y, pre.d, pre.sqrt_w, *arrays, bodyf, normal, not symmetric)
            force[idx], amp[idx], res[idx] = f, p, r
            used[idx] = n_m
            bad = r.max(axis=1) > tolerance
            failed.append(idx[bad])
            start += idx.size
            if bad.all() and not last:
                failed.append(pending[start:])
                break
        pending = np.concatenate(failed) if failed else pending[:0]
    return force, amp, res, used


def _dof_selection(dofs):
    from .dataset import select_dofs

    return select_dofs(dofs)


def solve(mapping: ConformalMap, omega, *, g: float = 9.81, rho: float = 1025.0,
          tolerance: float = DEFAULT_TOLERANCE, min_multipoles: int = 8,
          max_multipoles: int = 64, strict: bool = True,
          dofs=("Sway", "Heave", "Roll")) -> MultipoleResult:
    """Sway, heave and roll coefficients of a mapped section by Ursell–Tasai multipoles.

    Parameters
    ----------
    mapping : ConformalMap
        Lewis or N-term mapping of the section (univalent).
    omega : array_like
        Radian frequencies [rad/s], > 0.
    g, rho : float
        Gravity [m/s²] and density [kg/m³].
    tolerance : float
        Target relative rms misfit of the body condition (see module notes).
    min_multipoles, max_multipoles : int
        Range of the multipole ladder.
    strict : bool
        If True (default), raise :class:`ConvergenceError` when the misfit
        at ``max_multipoles`` still exceeds ``tolerance``; if False, return the
        best result and let the caller inspect ``residual``.
    dofs : sequence of {"Sway", "Heave", "Roll"}
        Modes to solve. Heave alone skips the antisymmetric class (strip
        theory of vertical motions needs only heave); sway or roll solve both
        sway and roll (one factorisation).

    Returns
    -------
    MultipoleResult
        Arrays over the requested dofs in DOFS order; roll about the waterline
        centre, :math:`n_4=yn_z-zn_y`.
    """
    from .dataset import DOFS

    selected = _dof_selection(dofs)
    omega = np.atleast_1d(real_array(omega, "omega", "multipole.solve"))
    if omega.ndim != 1 or omega.size == 0 or np.any(~np.isfinite(omega)) or np.any(omega <= 0):
        raise SectionsInputError("multipole.solve: omega must be a non-empty 1-D array of finite frequencies > 0")
    if not (0 < real_scalar(tolerance, "tolerance", "multipole.solve") < 1):
        raise SectionsInputError(f"multipole.solve: tolerance must be in (0, 1), got {tolerance!r}")
    min_multipoles = count(min_multipoles, "min_multipoles", 1, "multipole.solve")
    max_multipoles = count(max_multipoles, "max_multipoles", 1, "multipole.solve")
    if int(min_multipoles) < 1 or int(max_multipoles) < int(min_multipoles):
        raise SectionsInputError("multipole.solve: need 1 <= min_multipoles <= max_multipoles")
    if not mapping.is_univalent():
        raise SectionsInputError(f"multipole.solve: the mapping is not one-to-one in the fluid "
                         f"(max root modulus {mapping.max_root_modulus():.4f} > 1)")
    K = omega**2 / g
    n = omega.size
    complex_coef = np.zeros((n, 3, 3), dtype=complex)
    wave = np.zeros((n, 3), dtype=complex)
    residual = np.zeros((n, 3))
    multipoles = np.zeros((n, 3), dtype=int)
    if "Heave" in selected:
        fs, ps, rs, ns = _solve_adaptive(mapping, K, True, tolerance, min_multipoles, max_multipoles)
        complex_coef[:, 1, 1] = fs[:, 0, 0]
        wave[:, 1] = -np.pi * K * ps[:, 0]  # heave up = -(heave down, docs/theory.md §3.4)
        residual[:, 1], multipoles[:, 1] = rs[:, 0], ns[:, 0]
    if "Sway" in selected or "Roll" in selected:
        fa, pa, ra, na = _solve_adaptive(mapping, K, False, tolerance, min_multipoles, max_multipoles)
        # docs/theory.md's roll turns +y toward +d; n4 = y nz - z ny is the opposite sense
        complex_coef[:, 0, 0] = fa[:, 0, 0]
        complex_coef[:, 0, 2] = -fa[:, 0, 1]
        complex_coef[:, 2, 0] = -fa[:, 1, 0]
        complex_coef[:, 2, 2] = fa[:, 1, 1]
        # the dipole's far field is i times the source's (docs/theory.md §3.3)
        wave[:, 0] = 1j * np.pi * K * pa[:, 0]
        wave[:, 2] = -1j * np.pi * K * pa[:, 1]
        residual[:, 0], residual[:, 2] = ra[:, 0], ra[:, 1]
        multipoles[:, 0], multipoles[:, 2] = na[:, 0], na[:, 1]
    idx = [DOFS.index(d) for d in selected]
    complex_coef = rho * complex_coef[:, idx][:, :, idx]
    added_mass = complex_coef.real
    damping = -complex_coef.imag * omega[:, None, None]
    wave, residual, multipoles = wave[:, idx], residual[:, idx], multipoles[:, idx]
    if strict and np.any(residual > tolerance):
        i, j = np.unravel_index(np.argmax(residual), residual.shape)
        raise ConvergenceError(
            f"Ursell–Tasai: body-condition misfit {residual[i, j]:.2e} > tolerance {tolerance:.1e} "
            f"for {selected[j]} at omega={omega[i]:.6g} rad/s "
            f"(K M = {K[i] * mapping.scale:.4g}) with {max_multipoles} multipoles; "
            "raise max_multipoles or tolerance, or use the Frank route")
    return MultipoleResult(omega, added_mass, damping, wave, residual, multipoles, tuple(selected))


def infinite_frequency_added_mass(mapping: ConformalMap, *, rho: float = 1025.0,
                                  n_multipoles: int = INFINITE_FREQUENCY_TERMS,
                                  dofs=("Sway", "Heave", "Roll")) -> np.ndarray:
    """Added mass as :math:`\\omega\\to\\infty` (free surface :math:`\\Phi=0`).

    As :math:`\\xi\\to\\infty` the multipoles reduce to their :math:`\\xi` parts,
    which vanish on the free surface: :math:`\\mathrm{Re}\\,q^{2m-1}` (heave)
    and :math:`\\mathrm{Re}(-iq^{2m})` (sway, roll). No wave term remains.

    *Heave* is exact in closed form: the body function :math:`-y(\\theta)` is
    itself a finite sum of :math:`\\sin(2m-1)\\theta`, so the potential is
    :math:`-(c_0+c_1)\\cos\\theta+\\sum_{m\\ge2}(-1)^mc_m\\cos(2m-1)\\theta`
    and, by orthogonality on :math:`[0,\\pi/2]`,

    .. math:: a_{33}(\\infty)=\\frac{\\rho\\pi}{2}\\Big[(c_0+c_1)^2+\\sum_{m\\ge2}(2m-1)c_m^2\\Big].

    *Sway and roll* need the even harmonics :math:`\\cos 2m\\theta` to
    represent odd ones: a real least-squares fit with ``n_multipoles`` terms
    (error :math:`\\sim N^{-3}`). Semicircle: :math:`\\mu_{33}(\\infty)=1`,
    :math:`\\mu_{22}(\\infty)=4/\\pi^2`. Results are cached per mapping.

    Parameters
    ----------
    mapping : ConformalMap
    rho : float
        Density [kg/m³].
    n_multipoles : int
        Terms of the sway/roll expansion.
    dofs : sequence of str
        Dofs wanted; heave alone costs nothing.

    Returns
    -------
    ndarray (nd, nd)
        :math:`a_{jk}(\\infty)` over the requested dofs in DOFS order, roll about
        O, :math:`n_4`.
    """
    from .dataset import DOFS

    selected = _dof_selection(dofs)
    c = mapping.coefficients
    out = np.zeros((3, 3))
    m = np.arange(2, c.size)
    out[1, 1] = 0.5 * np.pi * rho * ((c[0] + (c[1] if c.size > 1 else 0.0)) ** 2
                                     + np.sum((2 * m - 1) * c[2:] ** 2))
    if "Sway" in selected or "Roll" in selected:
        out[[0, 0, 2, 2], [0, 2, 0, 2]] = rho * _antisymmetric_infinite(tuple(float(v) for v in c),
                                                                       int(n_multipoles))
    idx = [DOFS.index(d) for d in selected]
    return out[idx][:, idx]


@lru_cache(maxsize=256)
def _antisymmetric_infinite(coefficients, n_multipoles):
    """(a22, a24, a42, a44)/rho at infinite frequency, n4 convention (see caller)."""
    mapping = ConformalMap(np.array(coefficients))
    n_angles = 3 * (n_multipoles + 2)
    theta, weights = _gauss_angles(n_angles)
    y, d = mapping.contour(theta)
    dy, dd = mapping.contour_derivative(theta)
    sw = np.sqrt(weights)[:, None]
    m = np.arange(1, n_multipoles + 1)
    # Psi = -sum x_m cos(2m theta) - C, Phi = sum x_m sin(2m theta)
    p = 2 * m[None, :] * theta[:, None]
    basis = np.hstack([-np.cos(p), -np.ones((theta.size, 1))])
    rhs = np.column_stack([d, -0.5 * (y**2 + d**2)])
    x = np.linalg.lstsq(sw * basis, sw * rhs, rcond=None)[0][:-1]
    phi = np.sin(p) @ x  # (nt, 2): sway, roll (docs/theory.md's sense, +y toward +d)
    n2 = -dd * weights
    n4 = (y * dy + d * dd) * weights
    a22 = -2.0 * np.sum(phi[:, 0] * n2)
    a24 = -2.0 * np.sum(phi[:, 1] * n2)
    a42 = -2.0 * np.sum(phi[:, 0] * n4)
    a44 = -2.0 * np.sum(phi[:, 1] * n4)
    # n4 = y nz - z ny is the opposite roll sense: the couplings change sign
    return np.array([a22, -a24, -a42, a44])


def move_roll_axis(coefficients, height):
    """Refer sway–roll coefficients to a roll axis at height ``height`` above O.

    docs/theory.md §3.5, from :math:`n_4^R=n_4+z_Rn_2`:

    .. math:: a^R_{44}=a_{44}+z_R(a_{24}+a_{42})+z_R^2a_{22},\\quad
              a^R_{24}=a_{24}+z_Ra_{22},\\quad a^R_{42}=a_{42}+z_Ra_{22},

    and the same for the damping.

    Parameters
    ----------
    coefficients : ndarray (..., 3, 3) or xarray.Dataset
        Matrices in DOF order (Sway, Heave, Roll) about O, or a Dataset from
        :func:`sections.radiation` (``added_mass``, ``radiation_damping``,
        ``added_mass_infinite_frequency`` and, if present with its phase,
        the roll wave amplitude are converted).
    height : float
        :math:`z_R` [m], positive up (e.g. :math:`KG-T` for the centre of gravity).

    Returns
    -------
    Same type as ``coefficients``, about the new axis.
    """
    z = float(height)
    if not np.isfinite(z):
        raise SectionsInputError(f"move_roll_axis: height must be finite, got {height!r}")
    try:
        import xarray as xr
    except ImportError:  # pragma: no cover - xarray is a dependency
        xr = None
    if xr is not None and isinstance(coefficients, xr.Dataset):
        ds = coefficients.copy(deep=True)
        for name in ("added_mass", "radiation_damping", "added_mass_infinite_frequency"):
            if name in ds:
                dims = ds[name].dims
                ds[name] = (dims, move_roll_axis(ds[name].values, z), ds[name].attrs)
        if "wave_amplitude_ratio" in ds and "wave_amplitude_phase" in ds:
            amp = ds["wave_amplitude_ratio"].values * np.exp(1j * ds["wave_amplitude_phase"].values)
            amp[..., 2] = amp[..., 2] + z * amp[..., 0]
            for name, values in (("wave_amplitude_ratio", np.abs(amp)),
                                 ("wave_amplitude_phase", np.angle(amp))):
                ds[name] = (ds[name].dims, values, ds[name].attrs)
        elif "wave_amplitude_ratio" in ds:
            ds = ds.drop_vars("wave_amplitude_ratio")
        ds.attrs["roll_axis"] = f"centreline, z = {z:g} m above the waterline"
        return ds
    c = np.array(coefficients, dtype=float, copy=True)
    if c.shape[-2:] != (3, 3):
        raise SectionsInputError(f"move_roll_axis: expected (..., 3, 3) matrices, got shape {c.shape}")
    a22, a24, a42, a44 = c[..., 0, 0], c[..., 0, 2].copy(), c[..., 2, 0].copy(), c[..., 2, 2]
    c[..., 2, 2] = a44 + z * (a24 + a42) + z * z * a22
    c[..., 0, 2] = a24 + z * a22
    c[..., 2, 0] = a42 + z * a22
    return c


__all__ = ["solve", "MultipoleResult", "infinite_frequency_added_mass", "move_roll_axis",
           "MULTIPOLE_LADDER", "DEFAULT_TOLERANCE"]
