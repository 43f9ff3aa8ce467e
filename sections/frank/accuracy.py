"""Accuracy control of the Frank route: the automatic panel count and the Richardson pair.

With flat panels the coefficients converge like :math:`O(1/N)` (docs/theory.md §4.6; the waterline
corner and the panel-polygon geometry dominate), so the default result is the Richardson
extrapolation :math:`f=2f_{2N}-f_N` of two panellings of the same section (the finer one doubles
every corner-to-corner piece exactly), whose error is :math:`O(1/N^2)` (:class:`_Run`).
:func:`choose_panel_count` picks :math:`N` from a three-level pilot so that the estimated error of
the requested dofs is below the tolerance (default :data:`DEFAULT_TOLERANCE`).
"""
from __future__ import annotations

import math

import numpy as np

from ..dataset import DOFS, select_dofs
from ..errors import FrankInputError, FrankSolveError
from ..geometry import Section, count
from ..mapping import ConformalMap
from ..radiation import validate_omega
from ._kernel import CLASS_ANTISYMMETRIC, CLASS_DIFFRACTION, CLASS_SYMMETRIC
from .panels import _dense_contour, panelling
from .solution import ContourPotentials, _checked_wavenumbers, solve_panelling

#: Default relative tolerance of the coefficients (normalised, see :func:`choose_panel_count`).
DEFAULT_TOLERANCE = 2e-3
#: Pilot panel count of the automatic choice (not used by :func:`choose_panel_count`, whose pilot levels
#: are 12, 24 and 48).
PILOT_PANELS = 16
#: Bounds of the automatic panel count per half-section.
MIN_PANELS = 16
MAX_PANELS = 96


#: Panel counts of the three-level pilot of :func:`choose_panel_count`.
_PILOT_LEVELS = (12, 24, 48)


#: The roll and sway-roll errors are held to this multiple of the tolerance.
ROLL_TOLERANCE_FACTOR = 1.0


#: Floor (fraction of |Z_jk|) below which the real or imaginary part is not held to a relative error.
PART_FLOOR = 1e-3


def _normalised_errors(dZ, Z, half_breadth, dofs=DOFS):
    """Largest normalised error of a, b (heave, sway; roll and sway-roll / ROLL_TOLERANCE_FACTOR),
    over the entries of ``dofs`` (both of an entry's dofs requested).

    Added mass and damping are measured separately, each relative to its own size but not below
    ``PART_FLOOR`` times the scale of the complex coefficient, so that exponentially small damping
    at high frequency is controlled to a relative accuracy of order tolerance * PART_FLOOR / (b/omega|Z|).
    """
    s2 = np.abs(Z[:, 0, 0])
    s3 = np.abs(Z[:, 1, 1])
    s4 = np.maximum(np.abs(Z[:, 2, 2]), 0.1 * s2 * half_breadth**2)
    s24 = np.sqrt(s2 * s4)
    tiny = 1e-300
    f = ROLL_TOLERANCE_FACTOR
    out = 0.0
    want = [DOFS.index(d) for d in dofs]
    for (j, k), scale, fac in (((1, 1), s3, 1.0), ((0, 0), s2, 1.0), ((2, 2), s4, f), ((0, 2), s24, f)):
        if j not in want or k not in want:
            continue
        for part in (np.real, np.imag):
            ref = np.maximum(np.abs(part(Z[:, j, k])), PART_FLOOR * scale) + tiny
            out = max(out, float(np.max(np.abs(part(dZ[:, j, k])) / (fac * ref))))
    return out


def _probe_wavenumbers(K):
    K = np.unique(np.asarray(K, dtype=float))
    if K.size <= 3:
        return K
    return np.array([K[0], math.sqrt(K[0] * K[-1]), K[-1]])


def choose_panel_count(section, K, tolerance=DEFAULT_TOLERANCE, *, lid=True, richardson=True,
                       dofs=DOFS, **panel_options):
    """Number of body panels per half-section that meets ``tolerance`` (docs/theory.md §4.6).

    The complex coefficients :math:`Z_{jk}=a_{jk}-\\frac{i}{\\omega}b_{jk}`
    converge like :math:`f_N=f+C/N+D/N^2`. Pilot solves at :math:`N=12, 24, 48`
    at up to three probe wave numbers of ``K`` (smallest, geometric mean,
    largest) give the Richardson values :math:`R_{12}=2f_{24}-f_{12}` and
    :math:`R_{24}=2f_{48}-f_{24}`, hence :math:`D=-\\tfrac83\\,12^2(R_{12}-R_{24})`,
    and the error of the Richardson value from :math:`(N, 2N)` panels,
    :math:`|D|/(2N^2)=\\tfrac43|R_{12}-R_{24}|(12/N)^2`. Without Richardson the
    plain error is :math:`|C|/N=48|f_{24}-f_{48}|/N`. Added mass and
    damping (real and imaginary parts of :math:`Z`) are measured separately,
    each relative to its own size, floored at ``PART_FLOOR`` (1e-3) times the
    scale :math:`|Z_{22}|` (sway), :math:`|Z_{33}|` (heave),
    :math:`S_4=\\max(|Z_{44}|, 0.1|Z_{22}|y_w^2)` (roll) or :math:`\\sqrt{S_2S_4}`
    (sway–roll), and maximised over the probes; roll and sway–roll are held to
    ``ROLL_TOLERANCE_FACTOR`` (1) times the tolerance; only the entries of
    ``dofs`` count. The estimate tracks
    the true error within a factor of about 1.5 (rectangle with bilge, N = 16–96,
    against N = 128/256).

    Parameters
    ----------
    section : Section
    K : array_like
        Wave numbers of the request [1/m].
    tolerance : float
        Target relative error (default 2e-3).
    lid, richardson : bool
        As in the ``"frank"`` route.
    dofs : sequence of str
        The dofs whose coefficients must meet the tolerance (default all);
        the pilot solves only their symmetry classes.
    **panel_options
        Passed to :func:`panelling`.

    Returns
    -------
    (int, float)
        Panel count :math:`N` (clamped to [16, 96]) and the estimated error at that count
        (above the tolerance when the cap is reached; the route records it as ``error_estimate``).
    """
    dofs = _dof_selection(dofs)
    classes = _classes(dofs)
    Kp = _probe_wavenumbers(_checked_wavenumbers(K, "choose_panel_count"))
    f = []
    if "contour" not in panel_options:
        panel_options = dict(panel_options,
                             contour=_dense_contour(section, panel_options.get("interpolation", "auto")))
    base = panelling(section, _PILOT_LEVELS[0], lid=lid, **panel_options)
    for n in _PILOT_LEVELS:
        factor = n // _PILOT_LEVELS[0]
        pm = base if factor == 1 else panelling(section, n, lid=lid,
                                                piece_counts=[factor * c for c in base.piece_counts],
                                                **panel_options)
        f.append(solve_panelling(pm, Kp, classes=classes, infinite_frequency=False).Z)
    yw = section.half_breadth
    if richardson:
        r1 = 2 * f[1] - f[0]
        r2 = 2 * f[2] - f[1]
        e12 = 4.0 / 3.0 * _normalised_errors(r1 - r2, r2, yw, dofs)
        n = 12.0 * math.sqrt(e12 / tolerance) if e12 > 0 else MIN_PANELS
        n = int(min(max(math.ceil(n), MIN_PANELS), MAX_PANELS))
        return n, e12 * (12.0 / n) ** 2
    c = 48.0 * _normalised_errors(f[1] - f[2], f[2], yw, dofs)
    n = int(min(max(math.ceil(c / tolerance), MIN_PANELS), MAX_PANELS))
    return n, c / n


_ROUTE_OPTIONS = {"panels", "tolerance", "irregular_frequency_removal", "lid", "richardson",
                  "singular_values", "waterline_clustering", "bilge_clustering", "interpolation", "dofs",
                  "high_frequency", "negative_damping"}


def _dof_selection(dofs):
    """The requested dofs in dataset order (``None``: all), or FrankInputError."""
    return select_dofs(dofs, FrankInputError, "frank: dofs")


def _classes(dofs, diffraction=False):
    """Kernel class bits for the requested dofs: heave symmetric, sway and roll antisymmetric."""
    c = CLASS_SYMMETRIC if "Heave" in dofs else 0
    if "Sway" in dofs or "Roll" in dofs:
        c |= CLASS_ANTISYMMETRIC
    return c | (CLASS_DIFFRACTION if diffraction else 0)


def _as_section(section):
    if isinstance(section, Section):
        return section
    if isinstance(section, ConformalMap):
        return Section.from_mapping(section, 201)
    raise TypeError(f"frank: section must be a sections.Section (or ConformalMap), got {type(section).__name__}")


def _check_options(options):
    unknown = set(options) - _ROUTE_OPTIONS
    if unknown:
        raise FrankInputError(f"frank: unknown option(s) {sorted(unknown)}; allowed: {sorted(_ROUTE_OPTIONS)}")


#: Smallest :math:`K\max(y_w,T)` the Frank route solves: below it the logarithmic wave term of the Green
#: function cancels in double precision (measured on the semicircle: 2e-5 error at 1e-12, 3e-4 at 1e-14,
#: 27 % at 1e-16 against the multipoles).
LOW_FREQUENCY_LIMIT = 1e-10
#: Panel resolution: the route solves wave numbers up to ``RESOLUTION / l_w``, with ``l_w`` the waterline
#: body panel of the coarse panelling (theory: the wave term decays like :math:`e^{Kz}`, so the panels within
#: :math:`1/K` of the waterline must resolve it; measured on Series 60 and semicircle sections, the damping
#: stays within the round-off bound up to :math:`Kl_w` = 1.2-1.7 and fails from 1.8-3 on).
RESOLUTION = 1.0


def resolution_wavenumber(pm):
    """The largest wave number [1/m] a panelling resolves: :data:`RESOLUTION` over its waterline body panel."""
    return RESOLUTION / float(pm.lengths[pm.n_body - 1])


def _check_low_frequency(section, omega, K):
    size = max(section.half_breadth, section.draft)
    low = K * size < LOW_FREQUENCY_LIMIT
    if low.any():
        i = int(np.argmax(low))
        raise FrankInputError(
            f"frank: omega = {omega[i]:.6g} rad/s is below the low-frequency limit of the panel method for "
            f"{section!r}: K max(y_w, T) = {K[i] * size:.3g} < {LOW_FREQUENCY_LIMIT:.0e} (the logarithmic "
            "wave term cancels in double precision) [rule: frank-low-frequency]; use method='lewis' or "
            "'conformal' there")


def _check_frank_memory(n, richardson, n_omega, singular_values):
    from ..guards import check_memory, frank_memory_estimate, frank_panels_upper_bound

    fine, coarse = frank_panels_upper_bound(n, richardson)
    pair = f" (Richardson pair {n} and {2 * n})" if richardson else ""
    check_memory(frank_memory_estimate(fine, coarse, n_omega, singular_values),
                 f"{n} body panels per half-section{pair} over {n_omega} frequencies", "frank")


def _refuse_beyond(section, omega, K, beyond, pm, high_frequency, potentials, singular_values, diffraction):
    """FrankInputError for frequencies beyond the panel resolution, unless the high-frequency rule may be used."""
    i = int(np.argmax(beyond))
    lw = float(pm.lengths[pm.n_body - 1])
    what = None
    if high_frequency == "raise":
        what = "high_frequency='rule' (lenient=True) applies the high-frequency rule there"
    elif potentials or singular_values or diffraction:
        what = ("the high-frequency rule gives coefficients only (no potentials, singular values or "
                "excitation)")
    if what is not None:
        raise FrankInputError(
            f"frank: omega = {omega[i]:.6g} rad/s (K = {K[i]:.4g} 1/m) is beyond the panel resolution of "
            f"{section!r}: the waterline panel ({lw:.3g} m, {pm.n_body} body panels) is longer than "
            f"{RESOLUTION:g}/K = {RESOLUTION / K[i]:.3g} m [rule: frank-panel-resolution, K l_w <= "
            f"{RESOLUTION:g}]; {what}, or give more panels")


def _high_frequency_rule(Z_solved, Z_inf, K, beyond, k_limit):
    """Coefficients at every K: solved up to the resolution, the high-frequency rule beyond (docs/theory.md §7).

    ``Z_solved`` holds the frequencies within the resolution followed by ``k_limit``. Beyond it
    :math:`a(K)=a_\\infty+(a(K_l)-a_\\infty)K_l/K` (the :math:`O(1/K)` approach to the infinite-frequency
    added mass; :math:`(a-a_\\infty)K` is constant within 2-5 % for :math:`20\\le KR\\le5000` on the
    multipole results of Series 60 and circle sections) and :math:`b(K)=b(K_l)K_l/K`, a damping
    that falls toward zero from its last resolved value (the true one falls faster for heave, slower
    for sway; either way it is below :math:`10^{-4}\\rho A\\omega` there).
    """
    Z = np.empty((K.size, 3, 3), dtype=complex)
    Z[~beyond] = Z_solved[:-1]
    zl = Z_solved[-1]
    ratio = (k_limit / K[beyond])[:, None, None]
    # b = -rho omega Im Z, omega ~ sqrt(K): b ~ 1/K means Im Z ~ K^(-3/2)
    Z[beyond] = (Z_inf.real + (zl.real - Z_inf.real) * ratio) + 1j * zl.imag * ratio**1.5
    return Z


class _Run:
    """Solve a section on one or two panellings and combine (Richardson)."""

    def __init__(self, section, omega, g, *, panels="auto", tolerance=DEFAULT_TOLERANCE,
                 irregular_frequency_removal=True, lid=None, richardson=True, singular_values=False,
                 potentials=False, waterline_clustering=1.0, bilge_clustering=1.0,
                 interpolation="auto", dofs=None, diffraction=True, infinite_frequency=True,
                 high_frequency="raise", negative_damping=None):
        section = _as_section(section)
        if high_frequency not in ("raise", "rule"):
            raise FrankInputError(f"frank: high_frequency must be 'raise' or 'rule', got {high_frequency!r}")
        dofs = _dof_selection(dofs)
        classes = _classes(dofs, diffraction)
        if isinstance(g, (bool, np.bool_)) or not isinstance(g, (int, float, np.integer, np.floating)) \
                or not (np.isfinite(g) and g > 0):
            raise FrankInputError(f"frank: g must be positive and finite, got {g!r}")
        omega = validate_omega(omega)
        if lid is None:
            lid = irregular_frequency_removal
        lid = bool(lid)
        if not (isinstance(tolerance, (int, float)) and np.isfinite(tolerance) and 1e-6 <= tolerance <= 0.5):
            raise FrankInputError(f"frank: tolerance must be a number in [1e-6, 0.5], got {tolerance!r}")
        K = omega**2 / g
        _check_low_frequency(section, omega, K)
        if interpolation not in ("auto", "pchip", "linear"):
            raise FrankInputError(f"frank: interpolation must be 'auto', 'pchip' or 'linear', got {interpolation!r}")
        pkw = dict(waterline_clustering=waterline_clustering, bilge_clustering=bilge_clustering,
                   interpolation=interpolation, contour=_dense_contour(section, interpolation))
        estimate = np.nan
        if isinstance(panels, str):
            if panels != "auto":
                raise FrankInputError(f"frank: panels must be 'auto' or an integer >= 4, got {panels!r}")
            n, estimate = choose_panel_count(section, K, tolerance, lid=lid, richardson=richardson, dofs=dofs,
                                             **pkw)
        else:
            try:
                count(panels, "panels", 4, "frank")
            except ValueError:
                raise FrankInputError(f"frank: panels must be 'auto' or an integer >= 4, got {panels!r}") from None
            n = int(panels)
        _check_frank_memory(n, richardson, K.size, singular_values)
        pm_coarse = panelling(section, n, lid=lid, **pkw)
        k_limit = resolution_wavenumber(pm_coarse)
        beyond = K > k_limit
        if beyond.any():
            _refuse_beyond(section, omega, K, beyond, pm_coarse, high_frequency, potentials, singular_values,
                           diffraction)
            if isinstance(panels, str):   # size the panels on the frequencies solved, not the ones beyond
                n2, estimate = choose_panel_count(section, np.append(K[~beyond], k_limit), tolerance, lid=lid,
                                                  richardson=richardson, dofs=dofs, **pkw)
                if n2 != n:
                    n = n2
                    pm_coarse = panelling(section, n, lid=lid, **pkw)
                    k_limit = resolution_wavenumber(pm_coarse)
                    beyond = K > k_limit
        K_solve = np.append(K[~beyond], k_limit) if beyond.any() else K
        solve_inf = bool(infinite_frequency or beyond.any())
        if richardson:
            # the fine panelling doubles every corner-to-corner piece of the coarse one exactly
            doubled = [2 * c for c in pm_coarse.piece_counts]
            pm_fine = panelling(section, 2 * n, lid=lid, piece_counts=doubled, **pkw)
        else:
            pm_fine = pm_coarse
        fine = solve_panelling(pm_fine, K_solve, singular_values=singular_values, potentials=potentials,
                               classes=classes, infinite_frequency=solve_inf)
        self.section = section
        self.omega = omega
        self.K = K
        self.lid = lid
        self.richardson = bool(richardson)
        self.tolerance = float(tolerance)
        self.error_estimate = float(estimate)
        self.fine = fine
        self.dofs = dofs
        self.resolution_wavenumber = float(k_limit)
        self.beyond = beyond
        if richardson:
            coarse = solve_panelling(pm_coarse, K_solve, potentials=potentials, classes=classes,
                                     infinite_frequency=solve_inf)
            self.coarse = coarse
            self.Z = 2 * fine.Z - coarse.Z
            self.Z_inf = 2 * fine.Z_inf - coarse.Z_inf if solve_inf else None
            self.panel_counts = (coarse.panelling.n_body, fine.panelling.n_body)
            self.lid_counts = (coarse.panelling.n_lid, fine.panelling.n_lid)
        else:
            self.coarse = None
            self.Z = fine.Z
            self.Z_inf = fine.Z_inf
            self.panel_counts = (fine.panelling.n_body,)
            self.lid_counts = (fine.panelling.n_lid,)
        self._A_solved = None
        if beyond.any():
            self.Z = _high_frequency_rule(self.Z, self.Z_inf, K, beyond, k_limit)
        if not infinite_frequency:
            self.Z_inf = None
        # (the far field and the forces are sums of the same finite solution: checked by the solve)
        bad = ~np.isfinite(self.Z).all(axis=(1, 2))
        if bad.any():
            i = int(np.argmax(bad))
            raise FrankSolveError(f"frank: non-finite result at omega = {omega[i]!r} rad/s "
                                  f"(section {section!r}); try other panels or clustering")

    def _richardson(self, name):
        f = getattr(self.fine, name)
        return f if self.coarse is None else 2 * f - getattr(self.coarse, name)

    @property
    def A(self):
        """Far-field wave amplitude ratio (n, 3), Richardson-combined like Z (formed on first use).

        Beyond the panel resolution (:data:`beyond`) it is the one of the high-frequency rule's
        damping, :math:`\\bar A_j=K\\sqrt{-\\mathrm{Im}Z_{jj}}` (:math:`b=\\rho g^2\\bar A^2/\\omega^3`).
        """
        if self.coarse is None:
            A = self.fine.wave_amplitude_ratio
        else:
            A = np.abs(2 * self.fine.wave_amplitude_ratio - self.coarse.wave_amplitude_ratio)
        if not self.beyond.any():
            return A
        out = np.empty((self.K.size, 3))
        out[~self.beyond] = A[:-1]
        diag = np.diagonal(self.Z[self.beyond], axis1=1, axis2=2)
        out[self.beyond] = self.K[self.beyond, None] * np.sqrt(np.maximum(-diag.imag, 0.0))
        return out

    @property
    def fk(self):
        return self._richardson("fk")

    @property
    def fd(self):
        return self._richardson("fd")

    @property
    def fh(self):
        return self._richardson("fh")

    def contour_potentials(self):
        """The potentials of the requested dofs of the panellings solved with ``potentials`` (coarse first)."""
        out = []
        for sol in (self.coarse, self.fine):
            if sol is not None and sol.phi.shape[0]:
                out.append(ContourPotentials(sol, self.omega, self.dofs))
        return tuple(out)

    def coefficients(self, rho):
        w = self.omega[:, None, None]
        a = rho * self.Z.real
        b = -rho * self.Z.imag * w
        return a, b
