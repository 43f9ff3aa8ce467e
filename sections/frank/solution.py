"""Solutions of the Frank panel method on one panelling: :class:`FrankSolution`, :func:`solve_panelling`,
the infinite-frequency added mass and the contour potentials (:class:`ContourPotentials`).

:func:`solve_panelling` runs the kernel (:func:`sections.frank._kernel._solve_all`) over a batch of
wave numbers; the far field (docs/theory.md §4.6) and the beam-sea excitation forces (§4.7) are sums
over its potentials and source strengths, formed in numpy on first use.
"""
from __future__ import annotations

import numpy as np

from ..dataset import DOFS
from ..errors import FrankInputError, FrankSolveError
from ..geometry import real_array
from ..green import TWO_PI
from ._kernel import (CLASS_ALL, CLASS_ANTISYMMETRIC, CLASS_SYMMETRIC, COL_DIFFRACTION_A, COL_DIFFRACTION_S,
                      COL_HEAVE, COL_ROLL, COL_SWAY, _kernel_args, _solve_all)
from .panels import Panelling


def _infinite_frequency(pf, normals, lengths, RP, RD, nb, classes=CLASS_ALL):
    """K -> infinity: G = ln(r/r1) (Phi = 0 on z = 0), body panels only. Returns Z (real) / rho, and
    False if a system is singular. Only the classes in ``classes`` are solved (the entries of the
    others are zero).

    Plain numpy (once per panelling, two real solves): a numba version cost more than a second of
    compilation for no measurable run time."""
    inv2pi = 1.0 / TWO_PI
    n2 = normals[:nb].real
    n3 = normals[:nb].imag
    n4 = pf[:nb].real * n3 - pf[:nb].imag * n2
    rd0, rd1 = RD[:nb, 0, :nb], RD[:nb, 1, :nb]
    rp0, rp1 = RP[:nb, 0, :nb], RP[:nb, 1, :nb]
    L = lengths[:nb]
    Z = np.zeros((3, 3))
    ok = True
    try:
        if classes & CLASS_SYMMETRIC:
            gs = np.linalg.solve((rd0 + rd1) * inv2pi, n3)
            ok &= bool(np.isfinite(gs).all())
            phi_h = ((rp0 + rp1) * inv2pi) @ gs
            Z[1, 1] = -2.0 * np.sum(phi_h * n3 * L)
        if classes & CLASS_ANTISYMMETRIC:
            ga = np.linalg.solve((rd0 - rd1) * inv2pi, np.stack([n2, n4], axis=1))
            ok &= bool(np.isfinite(ga).all())
            phi_a = ((rp0 - rp1) * inv2pi) @ ga          # columns: sway, roll
            for jj, nj in ((0, n2), (2, n4)):
                Z[jj, 0] = -2.0 * np.sum(phi_a[:, 0] * nj * L)
                Z[jj, 2] = -2.0 * np.sum(phi_a[:, 1] * nj * L)
    except np.linalg.LinAlgError:
        return np.full((3, 3), np.nan), False
    return Z, ok


class FrankSolution:
    """Raw results of one panelling over a set of wave numbers (all per unit rho, zeta_a, velocity).

    Attributes
    ----------
    K : ndarray (n,)
    Z : ndarray (n, 3, 3) complex
        :math:`(a_{jk}-\\frac{i}{\\omega}b_{jk})/\\rho` [m², m³, m⁴ blocks].
    farfield : ndarray (n, 3) complex
        :math:`\\sum_j\\gamma_j\\int_{S_j}e^{iK\\bar p'}dl'` over the whole contour and lid.
    fk, fd, fh : ndarray (n, 3) complex
        Froude–Krylov, direct diffraction and Haskind diffraction force per
        unit :math:`\\rho g\\zeta_a` [m, and m² for roll]. These four are
        sums over the solution, formed (in numpy) on first access.
    sv : ndarray (n, 2)
        Minimum singular values of the symmetric / antisymmetric matrices (nan if not requested).
    phi : ndarray (n, 3, n_body) complex
        Radiation potentials per unit velocity on the body panels (if requested).
    Z_inf : ndarray (3, 3) or None
        Infinite-frequency :math:`a_{jk}/\\rho` (None if not asked for).
    solve_path : ndarray (n, 2) of int
        Set by :func:`solve_panelling`: how the symmetric / antisymmetric system
        was solved at every wave number (0 real LU + Sherman–Morrison, 1 the
        shifted real split, 2 complex LU, -1 class not solved).
    """

    def __init__(self, pm, K, Z, sv, phi, Z_inf, body_potentials, sources):
        self.panelling = pm
        self.K = K
        self.Z = Z
        self.sv = sv
        self.phi = phi
        self.Z_inf = Z_inf
        self.solve_path = np.full((np.size(K), 2), -1, dtype=np.int64)
        # the kernel's class columns on the body (heave, sym. diffraction, sway, roll, anti. diffraction)
        # and the heave, sway and roll source strengths: the far field and the forces below are sums
        # over them, formed on first use (strip theory's coefficients need none of them)
        self._pot = body_potentials
        self._sources = sources
        self._farfield = None
        self._forces = None

    @property
    def farfield(self):
        if self._farfield is None:
            pm = self.panelling
            K = self.K[:, None]
            # far field: sum over the whole contour (body + lid, both halves) of gamma int e^{iK conj p'};
            # the panel integral of the starboard panel j is (F(b) - F(a)) / (iK conj e_j), F = e^{iK conj q}
            F = np.exp(1j * K * pm.nodes.conjugate()[None, :])
            I = (F[:, 1:] - F[:, :-1]) / (1j * K * pm.directions.conjugate()[None, :])
            src = self._sources
            ff = np.zeros((K.size, 3), dtype=complex)
            ff[:, 1] = (src[:, 0] * (2.0 * I.real)).sum(axis=1)            # the mirror: I + conj(I)
            ff[:, 0] = (src[:, 1] * (2j * I.imag)).sum(axis=1)             # I - conj(I)
            ff[:, 2] = (src[:, 2] * (2j * I.imag)).sum(axis=1)
            self._farfield = ff
        return self._farfield

    def _excitation(self):
        if self._forces is None:
            K = self.K[:, None]
            # excitation per unit rho g zeta_a (beam sea toward +y), both halves (the factor 2)
            p, nc, L, (n2, n3, n4) = self.panelling.body_arrays()
            E = np.exp(-1j * K * p[None, :])           # e^{Kz}(cos Ky - i sin Ky)
            ezc, ezs = E.real, -E.imag
            pot = self._pot
            fk = np.zeros((K.size, 3), dtype=complex)
            fd = np.zeros((K.size, 3), dtype=complex)
            fh = np.zeros((K.size, 3), dtype=complex)
            fk[:, 1] = (-2.0 * ezc * n3 * L).sum(axis=1)
            fk[:, 0] = (2j * ezs * n2 * L).sum(axis=1)
            fk[:, 2] = (2j * ezs * n4 * L).sum(axis=1)
            fd[:, 1] = (-2.0 * pot[:, COL_DIFFRACTION_S] * n3 * L).sum(axis=1)
            fd[:, 0] = (-2.0 * pot[:, COL_DIFFRACTION_A] * n2 * L).sum(axis=1)
            fd[:, 2] = (-2.0 * pot[:, COL_DIFFRACTION_A] * n4 * L).sum(axis=1)
            dS = K * (ezc * n3 - ezs * n2)               # -dn of the incident potential: sym. and anti. parts
            dA = -1j * K * (ezc * n2 + ezs * n3)
            fh[:, 1] = (2.0 * pot[:, COL_HEAVE] * dS * L).sum(axis=1)
            fh[:, 0] = (2.0 * pot[:, COL_SWAY] * dA * L).sum(axis=1)
            fh[:, 2] = (2.0 * pot[:, COL_ROLL] * dA * L).sum(axis=1)
            self._forces = fk, fd, fh
        return self._forces

    @property
    def fk(self):
        return self._excitation()[0]

    @property
    def fd(self):
        return self._excitation()[1]

    @property
    def fh(self):
        return self._excitation()[2]

    @property
    def wave_amplitude_ratio(self):
        """:math:`\\bar A_k=K|\\sum\\gamma\\int e^{iK\\bar p'}|` (docs/theory.md §4.6), shape (n, 3).

        The sum runs over the body *and the lid* panels of both halves (the lid
        sources radiate too; §4.6 writes it for the body alone), with the
        panel integrals in closed form.
        """
        return self.K[:, None] * np.abs(self.farfield)


def _checked_wavenumbers(K, caller):
    """``K`` as a non-empty 1-D float array of finite wave numbers > 0, or a FrankInputError."""
    try:
        K = np.atleast_1d(real_array(K, "K", f"frank: {caller}"))
    except ValueError as err:
        raise FrankInputError(str(err)) from None
    if K.ndim != 1 or K.size == 0 or not np.all(np.isfinite(K)) or np.any(K <= 0):
        raise FrankInputError(f"frank: {caller}: K must be a non-empty 1-D array of finite wave numbers > 0 "
                              f"[1/m], got shape {K.shape}")
    return K


def _interrupted(exc: BaseException) -> bool:
    """Whether ``exc`` (or an exception it was raised from or during) is a ``KeyboardInterrupt``."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False


def solve_panelling(pm: Panelling, K, *, singular_values=False, potentials=False,
                    classes=CLASS_ALL, infinite_frequency=True, _first_path=0) -> FrankSolution:
    """Solve the radiation and beam-sea diffraction problems on one panelling.

    Parameters
    ----------
    pm : Panelling
    K : array_like
        Wave numbers :math:`\\omega^2/g` [1/m], > 0.
    singular_values : bool
        Also return the minimum singular values of the two system matrices.
    potentials : bool
        Also return the radiation potentials on the body panels.
    classes : int
        Bits :data:`CLASS_SYMMETRIC` (heave), :data:`CLASS_ANTISYMMETRIC`
        (sway, roll) and :data:`CLASS_DIFFRACTION` (the beam-sea diffraction
        columns of the classes solved); default all. The entries of a class
        not solved are zero (singular values nan), those solved are the same
        as in the full solve (to round-off).
    infinite_frequency : bool
        Also solve the infinite-frequency problem (``Z_inf``; default True).
        The accuracy pilots and the lean solves of strip theory
        (``solve_frank(..., infinite_frequency=False)``) do not need it.
    _first_path : int
        Private (tests): first solver path tried per class, 0 real LU with Sherman–Morrison
        (default), 1 the shifted real split, 2 the complex LU.

    Returns
    -------
    FrankSolution
        With the attribute ``solve_path`` (n, 2): the path that solved the symmetric /
        antisymmetric class at every wave number (-1: class not solved).
    """
    K = np.ascontiguousarray(_checked_wavenumbers(K, "solve_panelling"))
    classes = int(classes)
    if not (classes & (CLASS_SYMMETRIC | CLASS_ANTISYMMETRIC)) or classes & ~CLASS_ALL:
        raise FrankInputError(f"frank: classes must include the symmetric or antisymmetric bit, got {classes!r}")
    def fail(why):
        return FrankSolveError(f"frank: panel system of {pm.section!r} ({pm.n_body} body + {pm.n_lid} "
                               f"lid panels) could not be solved: {why}")

    try:
        Z, M, body_pot, sources, paths = _solve_all(K, *_kernel_args(pm), bool(singular_values), classes,
                                                    int(_first_path))
        paths = paths.astype(np.int64)
        Z_inf, ok_inf = None, True
        if infinite_frequency:
            Z_inf, ok_inf = _infinite_frequency(pm.midpoints, pm.normals, pm.lengths, pm.RP, pm.RD, pm.n_body,
                                                classes)
    except Exception as exc:            # a numba-raised error: name the section instead
        if _interrupted(exc):           # Ctrl-C inside the kernel surfaces as an error wrapping it
            raise KeyboardInterrupt from exc
        raise fail(exc) from exc
    # radiation potentials in dof order (sway, heave, roll) from the class columns
    phi = body_pot[:, [COL_SWAY, COL_HEAVE, COL_ROLL]] if potentials else np.zeros((0, 3, pm.n_body), dtype=complex)
    # a class asked for with no solution (-1): its matrix was singular or not finite
    failed = (paths < 0) & (np.array([classes & CLASS_SYMMETRIC, classes & CLASS_ANTISYMMETRIC]) != 0)
    if failed.any():
        q, c = (int(v) for v in np.argwhere(failed)[0])
        cls = "symmetric" if c == 0 else "antisymmetric"
        raise fail(f"singular or non-finite {cls} matrix at K = {K[q]!r}")
    if not ok_inf:
        raise fail("singular infinite-frequency matrix")
    sv = np.full((K.size, 2), np.nan)
    if singular_values:
        # outside the kernel: numpy's SVD, so that the numba kernels need no numpy.linalg
        for c, bit in enumerate((CLASS_SYMMETRIC, CLASS_ANTISYMMETRIC)):
            if classes & bit:
                sv[:, c] = np.linalg.svd(M[c::2], compute_uv=False).min(axis=-1)
    sol = FrankSolution(pm, K, Z, sv, phi, Z_inf, body_pot, sources)
    sol.solve_path = paths
    return sol


#: Parity of the radiation potentials under the mirror y -> -y (sway odd, heave even, roll odd), in DOFS order.
_MIRROR_PARITY = np.array([-1.0, 1.0, -1.0])


def _contour_geometry(pm):
    """Body-panel midpoints y, z, normals n_y, n_z (into the fluid) and lengths on the whole contour.

    Port panels (the mirror images) first, from the port waterline to the keel, then the starboard
    ones from the keel to the starboard waterline: the panel order of :func:`radiation_potentials`.
    """
    pm_, nc, L, _ = pm.body_arrays()
    y = np.concatenate([-pm_.real[::-1], pm_.real])
    z = np.concatenate([pm_.imag[::-1], pm_.imag])
    ny = np.concatenate([-nc.real[::-1], nc.real])
    nz = np.concatenate([nc.imag[::-1], nc.imag])
    return y, z, ny, nz, np.concatenate([L[::-1], L])


def _mirror_potentials(phi, parity):
    """Starboard potentials (..., dof, n_body) on the whole contour (panel order of :func:`_contour_geometry`)."""
    return np.concatenate([(parity[:, None] * phi)[..., ::-1], phi], axis=-1)


class ContourPotentials:
    """Radiation potentials of one panelling on the whole contour, as arrays (no Dataset).

    What :func:`solve_frank` keeps with ``potentials=True``: the array form of
    :func:`radiation_potentials` for the panellings of the run itself (coarse
    :math:`N` and fine :math:`2N` with the default Richardson pair), so that a
    caller that integrates the potentials over the contour (strip theory's STF
    excitation) integrates exactly what the coefficients were solved with.

    Attributes
    ----------
    omega, wavenumber : ndarray, shape (n_omega,)
        Radian frequencies [rad/s] as solved and :math:`K=\\omega^2/g` [1/m].
    dofs : tuple of str
        The radiating dofs of ``potential`` (those of the run, in dataset order).
    potential : ndarray, shape (n_omega, n_dofs, n_panel), complex
        :math:`\\hat\\varphi_k` per unit velocity at the body panel midpoints
        [m per m/s; roll m² per rad/s] (time factor :math:`e^{+i\\omega t}`;
        sway and roll odd, heave even under :math:`y\\to-y`). Dofs not solved
        by the run are absent.
    y, z : ndarray, shape (n_panel,)
        Panel midpoints [m], ordered from the port waterline through the keel
        to the starboard waterline (``n_panel = 2 * panels``), as in
        :func:`radiation_potentials`.
    normal_y, normal_z : ndarray, shape (n_panel,)
        Unit normals into the fluid.
    length : ndarray, shape (n_panel,)
        Panel lengths [m]; contour integrals are sums weighted by ``length``.
    panels, lid_panels : int
        Body and lid panels per half-section of this panelling.
    piece_counts : tuple of int
        Body panels per corner-to-corner piece.
    """

    def __init__(self, solution, omega, dofs):
        pm = solution.panelling
        idx = [DOFS.index(d) for d in dofs]
        self.omega = np.asarray(omega, dtype=float)
        self.wavenumber = np.asarray(solution.K, dtype=float)
        self.dofs = tuple(dofs)
        self.potential = _mirror_potentials(solution.phi[:, idx], _MIRROR_PARITY[idx])
        self.y, self.z, self.normal_y, self.normal_z, self.length = _contour_geometry(pm)
        self.panels = int(pm.n_body)
        self.lid_panels = int(pm.n_lid)
        self.piece_counts = tuple(int(c) for c in pm.piece_counts)

    def __repr__(self):
        return (f"ContourPotentials(panels={self.panels}, lid_panels={self.lid_panels}, dofs={self.dofs}, "
                f"n_omega={self.omega.size})")
