"""Frank close-fit pulsating-source panel method, with irregular-frequency removal.

docs/theory.md §4.3–4.8, A.2. The starboard half-contour is cut into straight
panels of constant source strength :math:`\\gamma_j`; the port half follows by
symmetry (mirror panels, §4.5), so that the symmetric class (heave, the even
part of diffraction) and the antisymmetric class (sway, roll, the odd part)
are two independent systems of the half size:

.. math::
    \\tfrac12\\gamma_i+\\frac1{2\\pi}\\sum_j\\gamma_j\\,\\partial_{n_i}\\!\\int_{S_j\\pm S_{j'}}\\!G\\,dl'
    =V_n(p_i),\\qquad
    \\Phi(p_i)=\\frac1{2\\pi}\\sum_j\\gamma_j\\int_{S_j\\pm S_{j'}}\\!G\\,dl',

collocated at the panel midpoints, with the closed-form panel integrals of
:mod:`sections.green`.

**Irregular frequencies** (§4.8) are removed, by default, with an interior
lid: source panels on the interior waterline :math:`z=0,\\ |y|<y_w` with the
rows :math:`\\gamma_i-K\\sum_jP_{ij}\\gamma_j=0` (zero vertical velocity just
below the lid). The lid panel at the waterline corner is no wider than the
adjacent body panel and the lid panels grow geometrically (ratio 2)
toward the centreline, up to four times the mean body panel length (about
:math:`N/4` lid panels; the coefficients change by < 1e-4, and the minimum
singular values by < 10 %, between this and a lid three times as fine). ``lid=False``
switches the lid off (for study; results are then wrong near the interior
eigenfrequencies, and the output flags frequencies within 2 % of the
rectangle estimate of the first ones).

**Panelling.** Smooth offsets are interpolated with PCHIP between corners
(:meth:`Section.resample`), polygonal ones stay polygonal; the nodes follow an
N-independent arc-length density clustered toward the waterline, the bilge
(curvature) and the corners (chines), with every corner a node
(:func:`panelling`). Because the density does not depend on N, the
panellings for N and 2N sample one smooth map and the error expands cleanly
in powers of 1/N (the snapping of :meth:`Section.resample` to corners does
not have this property, so it is not used for the final nodes).

**Accuracy and the automatic panel count.** With flat panels the
coefficients converge like :math:`O(1/N)` (§4.6; the waterline corner and
the panel-polygon geometry dominate), so the default result is the Richardson
extrapolation :math:`f=2f_{2N}-f_N` of two panellings of the same section
(the finer one doubles every corner-to-corner piece exactly), whose error is
:math:`O(1/N^2)`. ``panels="auto"`` (default) picks :math:`N` from a
three-level pilot (:math:`N=12, 24, 48` at up to three probe frequencies of
the request): the difference of the two Richardson values estimates the
:math:`1/N^2` term, and :math:`N` is the smallest count whose estimated error
of added mass and damping (each relative to itself, floored at 1e-3 of
:math:`|a-ib/\\omega|`) of the requested dofs is below ``tolerance``
(default 2e-3, the same for heave, sway, roll and sway–roll), clamped to
[16, 96] (:func:`choose_panel_count`; the estimate is recorded in the
attribute ``error_estimate``). ``dofs=("Heave",)`` solves only the symmetric
class and sizes :math:`N` on heave alone. ``panels=<int>`` fixes :math:`N`,
``richardson=False`` returns the plain :math:`f_N` (one solve, about 1-2 %
error at N = 24).

*Choice of the default* (measured, one core, 40 frequencies
:math:`KB/2\\in[0.05,3]`, whole route call per frequency; errors: largest
relative error of the diagonal a and b against a three-level extrapolation
from 64/128/256 panels). The error is set by the heave damping at the
highest frequency (where it is a few % of :math:`|Z_{33}|` or less) and, on
the rectangle, by the roll damping; the heave added mass is within 0.03 %
everywhere. "old": tolerance 1e-3 with roll at 2e-3 and the old kernel::

    case                            N coarse/fine  ms/freq  largest error (a, b)
    rectangle 20x8, bilge 2, old    86/172         7.5      roll b 0.21 %, heave b 0.08 %
      tolerance 2e-3 (default)      67/134         3.8      roll b 0.35 %, heave b 0.13 %
      heave only                    61/122         2.6      heave b 0.15 %
    semicircle R = 1, old           40/80          1.8      heave b 0.09 %
      tolerance 2e-3                28/56          1.0      heave b 0.21 %
      heave only                    28/56          0.85     heave b 0.21 %
    Lewis test vector, old          45/90          2.2      roll a 0.18 %, heave b 0.10 %
      tolerance 2e-3                40/80          1.6      roll a 0.23 %, heave b 0.12 %
      heave only                    32/64          1.0      heave b 0.21 %

(The old times include the old kernel; the kernel work below accounts for
about 10 % of the gain, the panel count for the rest.) Tolerance 2e-3 with
roll at 4e-3 was tried and rejected: the roll entries of one random Lewis
form then miss the 0.5 % agreement with Ursell–Tasai (0.52 %). Raising the
damping floor to 1e-2 of :math:`|Z|` would cut the heave-only rectangle to
N = 38 (1.5 ms) but lets the relative error of its smallest heave damping
reach 0.4 %; not taken. Measured at the default on the test cases:
semicircle within 0.18 % of docs/theory.md §3.7 (N = 22/44 for KR <= 2; was 0.13 %
at 30/60); Lewis test vector as before (N = 40/80: heave and sway within
0.13 %, roll within 0.25 %, roll damping within 1e-4 absolute); twenty random
Lewis forms against :mod:`sections.multipole`: within 0.27 % on every entry
(was 0.27 %, median 0.19 % against 0.11 %).

**Speed.** Everything that does not depend on frequency (geometry, the
Rankine logarithms, the logarithms of the Green-function arguments, the
branch sides and panel splits and the logarithms at the split points) is
computed once per panelling; the split real/imaginary copies, side and cut
signs and the work arrays once per batch of frequencies (:func:`_solve_all`).
Per frequency the work is one tabulated :math:`g(u)` per (field point, node)
pair (:func:`sections.green.g_table_row`, the Horner loop vectorised with
gather loads, ~7-8 ns a value), the node and field-point exponentials
(separable :math:`e^{u}=e^{-iKp}e^{iK\bar q}`, the mirror nodes by
conjugation, also reused for the far field and the incident wave), the
vectorised assembly of the *real parts* of the panel and mirror-panel
integrals into the symmetric / antisymmetric systems (the split panels from
one vectorised table row of the split-point values), and per symmetry class
requested one real LU solve: the imaginary parts of the system and potential
matrices are exactly rank one (the wave term of :math:`G` is separable,
docs/theory.md §4.1), so :math:`M=A+iuv^T` is solved by LAPACK dgetrf on :math:`A`
(called by symbol, :mod:`sections._lapack`), written-out substitutions for
the right-hand sides and :math:`u`, and Sherman–Morrison. :math:`A` is
singular at isolated wave numbers (and ill-conditioned near them), so the
residual of :math:`Mx=r` is checked (relative 1e-12); on failure the shifted
split :math:`(A+uv^T)+(i-1)uv^T` (another real LU) and finally the complex LU
(zgetrf/zgetrs) are used (``FrankSolution.solve_path``; on the test and
benchmark frequencies the first path always passes, the guard triggers only
within about 1e-4 relative of a singular :math:`A`). Heave only assembles and
solves the symmetric class alone. Measured (one core, OPENBLAS_NUM_THREADS=1,
medians of ``python -m sections.bench``, :func:`benchmark`'s rectangle; full
= heave, sway, roll and diffraction; the machine is shared, so figures vary
by 10-30 %; "was" = the complex-LU kernel): 24 panels + 6 lid panels about
47-49 µs (was 66-72): Green values ~17 µs, assembly ~11 µs (row integrals ~9,
split panels ~1, combination ~2), two solves ~15 µs, the rest ~6; heave only
~38 µs (was 52); 48 + 10 lid ~133-146 µs (was 201-216): Green ~58, assembly
~22, solves ~40; heave only ~107-121 µs (was 159-170); without the lid 24:
~32 µs (was 43), heave 27 (34); 48: ~96-102 µs (was 146-154), heave 79-83
(108-115); the default route on the rectangle 1.7-2.3 ms per frequency. The
table's gather loads (22 per value) and dgetrf now set the floor (a
hand-written real LU is 25 % faster than dgetrf at n = 30 but 10 % slower at
n = 58; not used).

References: Frank, W. (1967) Oscillation of cylinders in or below the free
surface of deep fluids, NSRDC Rep. 2375. Journée & Massie, *Offshore
Hydromechanics* §7.3.4. Irregular frequencies: John (1950); lid methods as in
Capytaine/WAMIT.
"""
from __future__ import annotations

import math
import time

import numba
import numpy as np

from .dataset import DOFS, radiation_dataset, select_dofs
from .errors import InvalidSectionError
from .geometry import Section
from ._lapack import _dgetrf
from ._lapack import lu_solve as _lu_solve
from .green import TABLE_LOG_RANGE, TWO_PI, fast_table, g_fast, g_table_row
from .radiation import register, validate_omega

#: Default relative tolerance of the coefficients (normalised, see :func:`choose_panel_count`).
DEFAULT_TOLERANCE = 2e-3
#: Pilot panel count of the automatic choice.
PILOT_PANELS = 16
#: Bounds of the automatic panel count per half-section.
MIN_PANELS = 16
MAX_PANELS = 96
#: Growth ratio of the lid panels away from the waterline corner.
LID_GROWTH = 2.0


class FrankInputError(ValueError):
    """Invalid option of the Frank route (panel count, clustering, tolerance...)."""


class FrankSolveError(ValueError):
    """The panel system of a section could not be solved (singular matrix, non-finite result).

    Raised instead of a LAPACK/numba traceback or a silent NaN; it points to a
    degenerate panelling (try other ``panels`` or clustering) and names the section.
    """


# =============================================================================================
# Panelling
# =============================================================================================
class Panelling:
    """Panels of a half-section and its interior lid, with the frequency-independent parts.

    Build with :func:`panelling`. All points are complex ``y + i z`` [m].

    Attributes
    ----------
    section : Section
        The resampled half-section whose polygon is panelled.
    n_body, n_lid : int
        Body panels (starboard half) and lid panels (starboard half of the lid).
    nodes : ndarray of complex, shape (n_body + n_lid + 1,)
        Body nodes keel -> waterline, then lid nodes waterline -> centreline
        (the waterline node is shared).
    midpoints, normals, lengths : ndarray, shape (n_body + n_lid,)
        Collocation points, unit normals (into the fluid for body panels,
        up for lid panels) :math:`n_y+in_z`, and lengths [m].
    """

    def __init__(self, section, nodes, n_body, n_lid):
        self.section = section
        self.n_body = int(n_body)
        self.n_lid = int(n_lid)
        self.nodes = np.ascontiguousarray(nodes, dtype=np.complex128)
        n_pan = self.n_body + self.n_lid
        self.ka = np.arange(n_pan, dtype=np.int64)
        self.kb = self.ka + 1
        pa = self.nodes[self.ka]
        pb = self.nodes[self.kb]
        self.lengths = np.abs(pb - pa)
        self.directions = (pb - pa) / self.lengths
        self.midpoints = 0.5 * (pa + pb)
        normals = -1j * self.directions       # fluid on the right of the keel->waterline traverse
        normals[self.n_body:] = 1j
        self.normals = normals
        # snap lid points exactly onto z = 0 and the keel node onto y = 0
        self.midpoints[self.n_body:] = self.midpoints[self.n_body:].real + 0j
        self._precompute()

    # ------------------------------------------------------------------ frequency-independent parts
    def _precompute(self):
        nb, nl = self.n_body, self.n_lid
        nodes = self.nodes
        mirror_nodes = -nodes.conjugate()
        all_nodes = np.concatenate([nodes, mirror_nodes])
        self.all_nodes = np.ascontiguousarray(all_nodes)
        n_nodes = nodes.size
        # panel end indices into all_nodes for m = 0 (starboard) and m = 1 (mirror)
        self.pa_idx = np.stack([self.ka, self.ka + n_nodes])
        self.pb_idx = np.stack([self.kb, self.kb + n_nodes])
        e = self.directions
        self.dirs = np.ascontiguousarray(np.stack([e, -e.conjugate()]))
        pf = self.midpoints
        X = pf.real[:, None] - all_nodes.real[None, :]
        # A node at the field point's abscissa up to round-off (a wall, a vertical panel) is on the
        # cut of ln u and E1: snap it there, so that it takes the exact one-sided values instead of
        # a branch chosen by the sign of a round-off error (and a vertical panel is not split).
        X[np.abs(X) <= _CUT_SNAP * np.abs(all_nodes).max()] = 0.0
        W = np.empty(X.shape, dtype=np.complex128)
        W.real = pf.imag[:, None] + all_nodes.imag[None, :]
        W.imag = 0.0 - X                         # 0.0 - 0.0 = +0.0 on the cut: its upper side
        on_cut = X == 0.0
        with np.errstate(divide="ignore"):
            LW = np.log(W)
        self.W = np.ascontiguousarray(W)
        self.LW = np.ascontiguousarray(LW)
        self.on_cut = np.ascontiguousarray(on_cut)
        side, splits = _sides_and_splits(pf, all_nodes, self.pa_idx, self.pb_idx, X)
        self.side = side
        self.splits = splits
        self.RP, self.RD = _rankine(pf, self.normals, all_nodes, self.pa_idx, self.pb_idx, nb, nl)

    # ------------------------------------------------------------------ convenience
    @property
    def n_panels(self) -> int:
        """Body plus lid panels on the starboard half."""
        return self.n_body + self.n_lid

    def body_arrays(self):
        """Body-panel midpoints, normals, lengths, and :math:`n_2,n_3,n_4` (shape (3, n_body))."""
        nb = self.n_body
        pm, nc, L = self.midpoints[:nb], self.normals[:nb], self.lengths[:nb]
        n2 = nc.real
        n3 = nc.imag
        n4 = pm.real * n3 - pm.imag * n2
        return pm, nc, L, np.stack([n2, n3, n4])


def _sides_and_splits(pf, all_nodes, pa_idx, pb_idx, X):
    """Side of every (field point, panel) pair (+1: X > 0, -1: X < 0, 0: the panel straddles the
    field point's abscissa) and the split points of the straddling panels, in (i, m, j) order.
    ``X`` (field point, node): the snapped abscissa differences of :meth:`Panelling._precompute`."""
    n_f = pf.size
    ya = all_nodes[pa_idx].real[None]          # (1, 2, n_pan)
    yb = all_nodes[pb_idx].real[None]
    za = all_nodes[pa_idx].imag[None]
    zb = all_nodes[pb_idx].imag[None]
    xa = X[:, pa_idx]                          # (n_f, 2, n_pan)
    xb = X[:, pb_idx]
    straddle = xa * xb < 0.0
    xm = 0.5 * (xa + xb)
    side = np.where(xm < 0.0, -1, 1).astype(np.int8)
    side[straddle] = 0
    ii, mm, jj = np.nonzero(straddle)          # lexicographic: field point, then m, then panel
    yas, ybs, zas, zbs = ya[0, mm, jj], yb[0, mm, jj], za[0, mm, jj], zb[0, mm, jj]
    t = (pf.real[ii] - yas) / (ybs - yas)
    zs = zas + t * (zbs - zas)
    n_s = ii.size
    splits = {
        "i": np.ascontiguousarray(ii, dtype=np.int64),
        "m": np.ascontiguousarray(mm, dtype=np.int64),
        "j": np.ascontiguousarray(jj, dtype=np.int64),
        "w": np.ascontiguousarray(np.minimum(pf.imag[ii] + zs, 0.0), dtype=float),
        "first": np.ascontiguousarray(np.where(xa[ii, mm, jj] > 0, 1, -1), dtype=np.int64),
    }
    start = np.searchsorted(splits["i"], np.arange(n_f + 1))
    splits["start"] = start.astype(np.int64)
    # ln(-w) of the split points (frequency-independent part of ln u there; 0 where w = 0, unused)
    splits["lw"] = np.array([math.log(-x) if x < 0.0 else 0.0 for x in splits["w"]], dtype=float).reshape(n_s)
    return side, splits


@numba.njit(cache=True)
def _rankine(pf, normals, all_nodes, pa_idx, pb_idx, nb, nl):
    # RP[i, m, j] = int ln r - int ln r1 over panel j (m = 0) or its mirror (m = 1);
    # RD the normal derivative at body field points. Zero for lid rows and lid columns:
    # on z = 0, r = r1 exactly.
    # Closed form of rankine_panel_integrals (docs/theory.md §4.4) with s = (p - q)/e:
    #   int ln r = Re(s0 ln s0 - s1 ln s1) - L,  d/dn = Re(nc/e (ln s0 - ln s1)),
    # where ln|s| = ln|p - q| and arg s0 - arg s1 = arg(p - qa) - arg(p - qb) (wrapped to
    # (-pi, pi]: both args lie in the same half plane). The logarithm and the angle are
    # taken once per (field point, node) instead of four complex logarithms per
    # (field point, panel): nodes are shared by neighbouring panels.
    n_f = pf.size
    n_pan = pa_idx.shape[1]
    n_nodes = all_nodes.size
    RP = np.zeros((n_f, 2, n_pan))
    RD = np.zeros((n_f, 2, n_pan))
    logs = np.zeros((2, 2, n_nodes))
    lr = logs[0]                     # ln|p - q|, ln|p - conj q|
    th = logs[1]                     # their arguments
    pi = math.pi
    nh = n_nodes // 2
    for i in range(nb):
        p = pf[i]
        nc = normals[i]
        for k in range(n_nodes):
            if k % nh > nb:              # lid nodes: no Rankine part (on z = 0, r = r1)
                continue
            q = all_nodes[k]
            dy = p.real - q.real
            dz0 = p.imag - q.imag
            dz1 = p.imag + q.imag
            lr[0, k] = 0.5 * math.log(dy * dy + dz0 * dz0)
            th[0, k] = math.atan2(dz0, dy)
            lr[1, k] = 0.5 * math.log(dy * dy + dz1 * dz1)
            th[1, k] = math.atan2(dz1, dy)
        for m in range(2):
            for j in range(nb):
                a = pa_idx[m, j]
                b = pb_idx[m, j]
                qa = all_nodes[a]
                d = all_nodes[b] - qa
                L = abs(d)
                e = d / L
                if m == 0 and j == i:
                    r_pot = L * (math.log(0.5 * L) - 1.0)
                    r_der = pi
                else:
                    s0 = (p - qa) * e.conjugate()
                    dth = th[0, a] - th[0, b]
                    if dth > pi:
                        dth -= 2.0 * pi
                    elif dth <= -pi:
                        dth += 2.0 * pi
                    f = nc * e.conjugate()
                    r_pot = s0.real * lr[0, a] - (s0.real - L) * lr[0, b] - s0.imag * dth - L
                    r_der = f.real * (lr[0, a] - lr[0, b]) - f.imag * dth
                # image panel: ends conj(qa), conj(qb), direction conj(e)
                s0 = (p - qa.conjugate()) * e
                dth = th[1, a] - th[1, b]
                if dth > pi:
                    dth -= 2.0 * pi
                elif dth <= -pi:
                    dth += 2.0 * pi
                f = nc * e
                i_pot = s0.real * lr[1, a] - (s0.real - L) * lr[1, b] - s0.imag * dth - L
                i_der = f.real * (lr[1, a] - lr[1, b]) - f.imag * dth
                RP[i, m, j] = r_pot - i_pot
                RD[i, m, j] = r_der - i_der
    return RP, RD


def _lid_nodes(half_breadth, first_width, max_width):
    """Lid nodes from the waterline corner (y_w) to the centreline, geometric widths."""
    widths = []
    w = first_width
    total = 0.0
    while total < half_breadth * (1.0 - 1e-12):
        widths.append(w)
        total += w
        w = min(w * LID_GROWTH, max_width)
    widths = np.array(widths) * (half_breadth / total)   # scales down only: corner width stays <= first
    y = half_breadth - np.concatenate([[0.0], np.cumsum(widths)])
    y[-1] = 0.0
    return y


#: Relative distance (to the section size) below which a node is on a field point's vertical.
_CUT_SNAP = 1e-10

#: Width (fraction of the arc length) of the waterline and corner clustering.
_WATERLINE_WIDTH = 0.15
_CORNER_WIDTH = 0.08


class _Contour:
    """A fine polyline of the contour (corners kept), its arc length, and the node densities.

    Frequency- and N-independent: built once per section by the route and shared by every
    panelling of it (pilots, N and 2N), so the density of :func:`_node_arclengths` is
    computed once per (contour, clustering).
    """

    def __init__(self, y, z, s):
        self.y, self.z, self.s = y, z, s
        self._density = {}

    def __iter__(self):
        return iter((self.y, self.z, self.s))

    def density(self, waterline_clustering, bilge_clustering):
        key = (float(waterline_clustering), float(bilge_clustering))
        if key not in self._density:
            self._density[key] = _arc_density(self.y, self.z, self.s, *key)
        return self._density[key]


def _dense_contour(section, interpolation):
    """The fine contour (:class:`_Contour`) a panelling is placed on."""
    if interpolation == "linear" or (interpolation == "auto" and section.n_points < 5):
        y, z = section.y, section.z
    else:
        n = max(300, 4 * section.n_points)
        try:
            d = section.resample(n, interpolation="pchip", waterline_clustering=0.0, bilge_clustering=0.0)
        except InvalidSectionError:
            if interpolation == "pchip":
                raise
            d = section
        y, z = d.y, d.z
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    return _Contour(y, z, s)


def _arc_density(y, z, s, waterline_clustering, bilge_clustering, corner_angle=np.radians(25.0)):
    """The node density of :func:`_node_arclengths` on a grid of the arc length.

    Returns ``(grid, cdf, corners, breaks_cdf)``: the grid, the cumulative density on it, the
    arc lengths of the corners and the cumulative density at the piece breaks.
    """
    L = s[-1]
    heading = np.unwrap(np.arctan2(np.diff(z), np.diff(y)))
    turn = np.abs(np.diff(heading))
    is_corner = turn > corner_angle
    s_vert = s[1:-1]
    grid = np.linspace(0.0, L, 2049)
    h = grid[1] - grid[0]
    # smoothed curvature by binning the turning angles and convolving with a Gaussian
    bins = np.clip(np.rint(s_vert / h).astype(int), 0, grid.size - 1)
    kap = np.bincount(bins, weights=np.where(is_corner, 0.0, turn), minlength=grid.size) / h
    width = L / 12.0
    t = np.arange(-int(4 * width / h) - 1, int(4 * width / h) + 2) * h
    kern = np.exp(-0.5 * (t / width) ** 2)
    kern /= kern.sum()
    kap = np.convolve(kap, kern, mode="same")
    dens = 1.0 + bilge_clustering * L / (0.5 * np.pi) * kap
    dens += waterline_clustering / _WATERLINE_WIDTH * np.exp(-(L - grid) / (_WATERLINE_WIDTH * L))
    corners = s_vert[is_corner]
    # the keel is a corner of the full (mirrored) contour when the section leaves it at an angle (V forms)
    keel_turn = 2.0 * abs(np.arctan2(z[1] - z[0], y[1] - y[0]))
    if keel_turn > corner_angle:
        dens += bilge_clustering * keel_turn / (0.5 * np.pi) / _CORNER_WIDTH * np.exp(-grid / (_CORNER_WIDTH * L))
    for sc, tc in zip(corners, turn[is_corner]):
        dens += bilge_clustering * tc / (0.5 * np.pi) / _CORNER_WIDTH * np.exp(-np.abs(grid - sc) / (_CORNER_WIDTH * L))
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (dens[1:] + dens[:-1]) * h)])
    breaks = np.concatenate([[0.0], corners, [L]])
    return grid, cdf, corners, np.interp(breaks, grid, cdf)


def _node_arclengths(contour, counts_or_n, waterline_clustering, bilge_clustering):
    """Arc-length positions of the panel nodes, and the per-piece panel counts.

    Density along the arc (N-independent, so that panellings of different
    N are samples of one smooth map and the error expands in powers of 1/N):

    .. math:: \\rho(s)=1+c_b\\frac{L}{\\pi/2}\\tilde\\kappa(s)
              +c_w\\frac{e^{-(L-s)/(0.15L)}}{0.15}
              +c_b\\sum_{\\rm corners}\\frac{\\Delta\\theta_c}{\\pi/2}\\frac{e^{-|s-s_c|/(0.08L)}}{0.08},

    :math:`\\tilde\\kappa` the curvature (turning per length, corners
    excluded) smoothed over :math:`L/12`; a keel that is a corner of the
    mirrored contour (V forms) is clustered like a corner. Corners split the contour into
    pieces that receive panel counts in proportion to their share of
    :math:`\\int\\rho`; inside a piece the nodes are equally spaced in the
    cumulative density. ``contour`` is a :class:`_Contour` (its density is cached).
    """
    grid, cdf, corners, cb = contour.density(waterline_clustering, bilge_clustering)
    L = contour.s[-1]
    if np.ndim(counts_or_n) == 0:
        n = int(counts_or_n)
        share = np.diff(cb) / cb[-1] * n
        counts = np.maximum(np.floor(share).astype(int), 1)
        while counts.sum() < n:
            counts[np.argmax(share - counts)] += 1
        while counts.sum() > n and (counts > 1).any():
            k = np.argmax(np.where(counts > 1, counts - share, -np.inf))
            counts[k] -= 1
    else:
        counts = np.asarray(counts_or_n, dtype=int)
    nodes = [0.0]
    for p, c in enumerate(counts):
        targets = np.linspace(cb[p], cb[p + 1], c + 1)[1:]
        nodes.extend(np.interp(targets, cdf, grid))
    nodes = np.array(nodes)
    nodes[-1] = L
    for sc in corners:                       # exact corners (interp round-off)
        nodes[np.argmin(np.abs(nodes - sc))] = sc
    return nodes, counts


def panelling(section, n_panels, *, lid=True, waterline_clustering=1.0, bilge_clustering=1.0,
              interpolation="auto", lid_max_width=None, piece_counts=None, contour=None) -> Panelling:
    """Panel a half-section (and its interior lid) for the Frank method.

    The nodes follow the N-independent density of :func:`_node_arclengths`
    (clustered toward the waterline, the bilge and the corners; corners are
    nodes), placed on a fine PCHIP interpolant of the offsets between corners
    (``interpolation="auto"`` with >= 5 offsets) or on the offset polygon.

    Parameters
    ----------
    section : Section
        Half-section offsets.
    n_panels : int
        Number of body panels on the half-section (>= 4, and at least one per
        corner-to-corner piece).
    lid : bool
        Add interior lid panels for irregular-frequency removal (docs/theory.md §4.8).
    waterline_clustering, bilge_clustering : float
        Clustering factors :math:`c_w, c_b` (>= 0).
    interpolation : {"auto", "pchip", "linear"}
        ``"auto"``: PCHIP between corners when the offsets have at least 5
        points, falling back to the polygon if the PCHIP curve is not a valid
        section; ``"linear"`` keeps the given polygon.
    lid_max_width : float, optional
        Largest lid panel width [m]; default four times the mean body panel length.
    piece_counts : sequence of int, optional
        Panels per corner-to-corner piece (overrides the allocation; used to
        double a panelling exactly for Richardson extrapolation).
    contour : tuple, optional
        The fine contour of :func:`_dense_contour` for this section and
        ``interpolation`` (computed once and reused by the route, with its
        node density), or a tuple ``(y, z, s)``.

    Returns
    -------
    Panelling
    """
    if not isinstance(section, Section):
        raise TypeError(f"frank: section must be a sections.Section, got {type(section).__name__}")
    if isinstance(n_panels, bool) or int(n_panels) != n_panels or n_panels < 4:
        raise FrankInputError(f"frank: panels must be an integer >= 4, got {n_panels!r}")
    for name, v in (("waterline_clustering", waterline_clustering), ("bilge_clustering", bilge_clustering)):
        if not (isinstance(v, (int, float)) and np.isfinite(v) and v >= 0):
            raise FrankInputError(f"frank: {name} must be finite and >= 0, got {v!r}")
    if interpolation not in ("auto", "pchip", "linear"):
        raise FrankInputError(f"frank: interpolation must be 'auto', 'pchip' or 'linear', got {interpolation!r}")
    if contour is None:
        contour = _dense_contour(section, interpolation)
    elif not isinstance(contour, _Contour):
        contour = _Contour(*contour)
    y, z, s = contour
    arc, counts = _node_arclengths(contour, int(n_panels) if piece_counts is None else piece_counts,
                                   float(waterline_clustering), float(bilge_clustering))
    body = np.interp(arc, s, y) + 1j * np.interp(arc, s, z)
    body[0] = complex(0.0, body[0].imag)
    body[-1] = complex(body[-1].real, 0.0)
    keep = np.concatenate([[True], np.abs(np.diff(body)) > 1e-12 * section.arc_length])
    body = body[keep]
    sec = Section(body.real.clip(0.0, None), np.minimum(body.imag, 0.0), name=section.name)
    nb = body.size - 1
    if lid:
        seg = np.abs(np.diff(body))
        first = min(seg[-1], 0.5 * sec.half_breadth)
        wmax = lid_max_width if lid_max_width is not None else 4.0 * seg.mean()
        wmax = max(wmax, first)
        ly = _lid_nodes(sec.half_breadth, first, wmax)
        nodes = np.concatenate([body, ly[1:] + 0j])
        nl = ly.size - 1
    else:
        nodes = body
        nl = 0
    pm = Panelling(sec, nodes, nb, nl)
    pm.piece_counts = tuple(int(c) for c in counts)
    return pm


# =============================================================================================
# Per-frequency kernel
# =============================================================================================
#: Bits of the ``classes`` argument of the kernel: symmetric class (heave), antisymmetric class
#: (sway, roll), beam-sea diffraction (the diffraction columns of the classes solved).
CLASS_SYMMETRIC = 1
CLASS_ANTISYMMETRIC = 2
CLASS_DIFFRACTION = 4
CLASS_ALL = 7

# Layout of the per-frequency kernel, and why:
# * complex quantities of the hot loops are held as separate float64 real / imaginary arrays and the
#   inner loops run over unsigned indices: then LLVM vectorises them (complex structs, and numba's
#   negative-index wraparound on signed indices, keep such loops scalar);
# * only the real parts of the panel integrals are assembled: the imaginary parts of the system and
#   potential matrices are exactly rank one (the wave term of G is separable, docs/theory.md §4.1), so each
#   class is solved by one real LU and Sherman-Morrison (_node_values, _rank_one_solve), with a
#   residual guard and fallbacks; the complex matrices are formed only for the singular values or
#   the last-resort complex LU;
# * the panel integrals over panel j and over its mirror are computed row by row into a small buffer
#   and combined into the real symmetric / antisymmetric system matrices and the potential matrices
#   (the split panels of the row overwrite their entries in the buffer first);
# * everything that does not depend on the frequency (split arrays, side and cut signs, row ranges
#   of ln w, n_2 n_3 n_4) is set up once per batch in _solve_all; nothing is allocated per frequency;
# * no numpy.linalg in the kernels: its numba wrappers cost seconds of compilation per
#   specialisation and copy their arguments; LAPACK is called by symbol (sections._lapack);
# * compile time (a cold start is mostly numba compiling _solve_all): every distinct np.zeros
#   signature, every numba function and every call site of a large callee is compiled (and
#   optimised by LLVM) separately, so the work arrays are rows of float / complex 3-D blocks, the
#   integer ones come from the caller (_kernel_args), g_table_row and g_fast have one call site
#   each, and calls stay under 30 arguments (past that Python passes them as one *args tuple).


@numba.njit(cache=True)
def _node_values(K, pf, all_nodes, node_w, lw_range, centres, coef, series, asym, node_work, cell,
                 exponentials, normals, nb, inv_dirs, rows, body_rows, s_w, s_lw, s_lo, s_hi, split_work,
                 scratch):
    """g, g + ln u and e^u for every (field point, node) pair at wave number K, split real / imaginary
    (into gr, gi, gpr, gpi, er, ei); e^{iK conj q} at the nodes into Fq, e^{-iK p} at the field points
    into Ei. ``lw_lo``, ``lw_hi``: row minima / maxima of Re ln w (frequency-independent).
    The arrays are the rows of _solve_all's blocks (``node_w``, ``lw_range``, ``node_work``,
    ``exponentials``, ``inv_dirs``, ``rows``, ``body_rows``, ``split_work``), passed whole: past 30
    arguments Python compiles the call as f(*args), which numba types and lowers as one big tuple.

    Also (here rather than in helpers of their own: every numba function costs compile time, and
    these use the same exponentials and table):

    * the rank-one imaginary parts (docs/theory.md §4.1). Im G = 2 pi e^{K(z + zeta)} cos K(y - eta) is
      separable, so the wave term of panel j at field point i is Z_ij = Ei_i H_j with
      H_j = (Fq[b_j] - Fq[a_j]) / conj(e_j); the mirror panel has H_j' = -conj(H_j), so the
      symmetric class sees H + H' = 2i Im H and the antisymmetric one H - H' = 2 Re H. With
      Im P = (2 pi / K) Im Z and Im D = -2 pi Re(nc Z) (the split panels have the same imaginary
      parts: the split point's term is real) this gives, after the 1/(2 pi), Im AS = uS vS^T,
      Im AA = uA vA^T (body rows from D, lid rows from -K P) and, on the body rows,
      Im PS = uPS vS^T, Im PA = uPA vA^T;
    * g, g + ln u (upper side of the cut) and e^u at every split point (u = K w_s real <= 0, arrays
      s*): one vectorised table row (ln u = ln K + ln(-w_s) + i pi) when all the split points with
      w_s < 0 (ln(-w_s) in [s_lo, s_hi]) are inside the table's range, else g_fast point by point;
      u = 0 (w_s = 0) takes the limits g = 0, g + ln u = -gamma. ``s_zero``: zeros (Im w_s),
      ``s_pi``: pi (Im ln w_s); ``cell`` and ``scratch`` (dr, di): g_table_row's scratch, sized
      for the longer of a node row and the split points."""
    Wr = node_w[0]
    Wi = node_w[1]
    LWr = node_w[2]
    LWi = node_w[3]
    lw_lo = lw_range[0]
    lw_hi = lw_range[1]
    gr = node_work[0]
    gi = node_work[1]
    gpr = node_work[2]
    gpi = node_work[3]
    er = node_work[4]
    ei = node_work[5]
    dr = scratch[0]
    di = scratch[1]
    Fq = exponentials[0]
    Ei = exponentials[1]
    ivr = inv_dirs[0:2]
    ivi = inv_dirs[2:4]
    uS = rows[4]
    vS = rows[5]
    uA = rows[6]
    vA = rows[7]
    uPS = body_rows[10]
    uPA = body_rows[11]
    sgr = split_work[0]
    sgi = split_work[1]
    sgpr = split_work[2]
    sgpi = split_work[3]
    ses = split_work[4]
    s_zero = split_work[5]
    s_pi = split_work[6]
    n_f = pf.size
    n_nodes = all_nodes.size
    nh = n_nodes // 2
    lnK = math.log(K)
    # e^{iK conj q} = e^{Kz}(cos Ky + i sin Ky); the mirror node -conj(q) gives the conjugate
    for k in range(nh):
        q = all_nodes[k]
        ez = math.exp(K * q.imag)
        c = math.cos(K * q.real)
        s = math.sin(K * q.real)
        Fq[k] = complex(ez * c, ez * s)
        Fq[k + nh] = complex(ez * c, -(ez * s))
    lo, hi = TABLE_LOG_RANGE
    n_s = s_w.size
    # Rows 0 .. n_f - 1: the node values seen from field point i; row n_f: the split points (u = K w_s
    # real <= 0, ln u = ln K + ln(-w_s) + i pi, e^u real). One loop, so that g_table_row and g_fast
    # have one call site each: every call site is a copy of the callee for LLVM to optimise.
    for i in range(n_f + 1):
        if i < n_f:
            p = pf[i]
            ez = math.exp(K * p.imag)
            c = math.cos(K * p.real)
            s = math.sin(K * p.real)
            ea = ez * c
            eb = -(ez * s)
            Ei[i] = complex(ea, eb)
            eri = er[i]
            eii = ei[i]
            for k0 in range(n_nodes):
                k = numba.uint64(k0)
                fr = Fq[k].real
                fi = Fq[k].imag
                eri[k] = ea * fr - eb * fi
                eii[k] = ea * fi + eb * fr
            wr, wi, lwr, lwi, e_r, e_i = Wr[i], Wi[i], LWr[i], LWi[i], eri, eii
            o_gr, o_gi, o_gpr, o_gpi = gr[i], gi[i], gpr[i], gpi[i]
            n_row, row_lo, row_hi = n_nodes, lw_lo[i], lw_hi[i]
        else:
            for k in range(n_s):
                ses[k] = math.exp(K * s_w[k])
            wr, wi, lwr, lwi, e_r, e_i = s_w, s_zero, s_lw, s_pi, ses, s_zero
            o_gr, o_gi, o_gpr, o_gpi = sgr, sgi, sgpr, sgpi
            n_row, row_lo, row_hi = n_s, s_lo, s_hi
        if lnK + row_lo >= lo and lnK + row_hi < hi:
            # whole row inside the table's range: the branch-free, vectorised evaluation
            g_table_row(K, lnK, wr, wi, lwr, lwi, n_row, cell, dr, di, o_gr, o_gi, o_gpr, o_gpi)
        else:
            for k in range(n_row):
                if i < n_f or wr[k] < 0.0:          # split points with w_s = 0: below
                    g, gp = g_fast(complex(K * wr[k], K * wi[k]), complex(lnK + lwr[k], lwi[k]),
                                   complex(e_r[k], e_i[k]), centres, coef, series, asym)
                    o_gr[k] = g.real
                    o_gi[k] = g.imag
                    o_gpr[k] = gp.real
                    o_gpi[k] = gp.imag
    for k in range(n_s):
        if s_w[k] == 0.0:
            sgr[k] = 0.0
            sgi[k] = 0.0
            sgpr[k] = -0.5772156649015329
            sgpi[k] = 0.0
            ses[k] = 1.0
    # rank-one imaginary parts
    n_pan = n_f
    for j in range(n_pan):
        H = (Fq[j + 1] - Fq[j]) * complex(ivr[0, j], ivi[0, j])
        vS[j] = H.imag
        vA[j] = H.real
    two_k = 2.0 / K
    for i in range(n_pan):
        e = Ei[i]
        if i < nb:
            w = normals[i] * e
            uS[i] = 2.0 * w.imag
            uA[i] = -2.0 * w.real
            uPS[i] = two_k * e.real
            uPA[i] = two_k * e.imag
        else:
            uS[i] = -2.0 * e.real
            uA[i] = -2.0 * e.imag


@numba.njit(cache=True)
def _assemble(K, normals, nb, n_pan, nh, er, ei, gr, gi, gpr, gpi, ivr, ivi, iir, iii, sgn, ca, cb, RP, RD, buf):
    """Real parts of P (and, for body rows i < nb, D) over every panel j (m = 0) and its mirror (m = 1)
    at every field point i, into ``buf[i]`` rows [P0r, P1r, D0r, D1r]; without the 1/(2 pi).
    The imaginary parts are not formed: they are the rank-one wave term (docs/theory.md §4.1, see
    _rank_one_vectors). The entries of panels split at the field point's abscissa (side 0) are
    garbage here (see _split_entry). All rows in one call: a call per row with these many array
    arguments costs more than the row itself."""
    for i in range(normals.size):
        _assemble_one(i, K, normals[i], i < nb, n_pan, nh, er, ei, gr, gi, gpr, gpi, ivr, ivi, iir, iii,
                      sgn, ca, cb, RP, RD, buf[i])


@numba.njit(cache=True)
def _assemble_one(i, K, nc, body, n_pan, nh, er, ei, gr, gi, gpr, gpi, ivr, ivi, iir, iii, sgn, ca, cb,
                  RP, RD, buf):
    # one row of _assemble (LLVM inlines it there; merging the two by hand was 8 µs slower per
    # frequency at 48 panels, 2 µs faster at 24)
    two_pi_k = TWO_PI / K
    ncr = nc.real
    nci = nc.imag
    eri = er[i]
    eii = ei[i]
    gpri = gpr[i]
    gpii = gpi[i]
    gri = gr[i]
    gii = gi[i]
    one = numba.uint64(1)
    for m in range(2):
        base = numba.uint64(m * nh)        # panel j of half m runs from node base + j to base + j + 1
        pr_ = buf[m]
        dr_ = buf[2 + m]
        rp = RP[i, m]
        rd = RD[i, m]
        sg = sgn[i, m]
        fa_ = ca[i, m]
        fb_ = cb[i, m]
        vr_ = ivr[m]
        vi_ = ivi[m]
        wr_ = iir[m]
        wi_ = iii[m]
        for j0 in range(n_pan):
            j = numba.uint64(j0)
            a = base + j
            b = a + one
            dEr = eri[b] - eri[a]
            dEi = eii[b] - eii[a]
            vr = vr_[j]
            vi = vi_[j]
            Zr = dEr * vr - dEi * vi
            Zi = dEr * vi + dEi * vr
            fs = sg[j]
            # on the cut (X = 0) a panel on the side X > 0 takes the lower-side (conjugate) node values
            fa = fa_[j]
            fb = fb_[j]
            dLr = gpri[b] - gpri[a]
            dLi = fb * gpii[b] - fa * gpii[a]
            # side X > 0: Z and nc Z; side X < 0: -conj(Z) and conj(nc Z) (anti-analytic wave term)
            pr_[j] = (rp[j] - 2.0 * (dLr * wr_[j] - dLi * wi_[j])) + two_pi_k * (fs * Zr)
            if body:
                dGr = gri[b] - gri[a]
                dGi = fb * gii[b] - fa * gii[a]
                tr = ncr * dGr - nci * dGi
                ti = ncr * dGi + nci * dGr
                w1i = ncr * Zi + nci * Zr
                dr_[j] = (rd[j] + 2.0 * (tr * vr - ti * vi)) + TWO_PI * (fs * w1i)


@numba.njit(cache=True)
def _combine(dst, a, b, sign, scale, scale2, n):
    """dst[j] = (scale * (a[j] + sign * b[j])) * scale2 for j < n: the symmetric (sign 1) or
    antisymmetric (-1) combination of a panel and its mirror (one small function, called from one
    site for all its uses: less code to compile)."""
    for j0 in range(n):
        j = numba.uint64(j0)
        dst[j] = (scale * (a[j] + sign * b[j])) * scale2


@numba.njit(cache=True, fastmath={"reassoc"})
def _rdot2(a, br, bi, n):
    """(sum_j a_j br_j, sum_j a_j bi_j) (j < n): a real row times a split complex vector."""
    sr = 0.0
    si = 0.0
    for j0 in range(n):
        j = numba.uint64(j0)
        sr += a[j] * br[j]
        si += a[j] * bi[j]
    return sr, si


#: Relative residual (to max |r|, per right-hand side) above which the real-LU solution of a class is
#: rejected and the next path of _rank_one_solve is tried.
_RESIDUAL_TOLERANCE = 1e-12


#: Largest system solved by the unblocked LU of :func:`_small_getrf` instead of LAPACK's dgetrf
#: (whose call, blocking and recursion overheads dominate below about 40 unknowns).
SMALL_LU = 40


@numba.njit(cache=True)
def _small_getrf(LU, ipiv, ints):
    """dgetrf of the Fortran matrix held (transposed) in the C-ordered ``LU``, unblocked: the same
    factors, pivots (1-based ``ipiv``) and ``info`` (``ints[2]``) as LAPACK up to round-off.

    Fortran row r of the matrix is C column r, so a row interchange of dgetrf swaps two C columns
    over all rows, and the update of the trailing matrix runs along contiguous C rows."""
    n = LU.shape[0]
    for k in range(n):
        p = k
        amax = abs(LU[k, k])
        for r in range(k + 1, n):
            a = abs(LU[k, r])
            if a > amax:
                amax = a
                p = r
        ipiv[k] = p + 1
        if amax == 0.0:
            if ints[2] == 0:
                ints[2] = k + 1
            continue
        if p != k:
            for c in range(n):
                t = LU[c, k]
                LU[c, k] = LU[c, p]
                LU[c, p] = t
        d = 1.0 / LU[k, k]
        rk = LU[k]
        for r in range(k + 1, n):
            rk[r] *= d
        for c in range(k + 1, n):
            rc = LU[c]
            f = rc[k]
            if f != 0.0:
                for r0 in range(k + 1, n):
                    r = numba.uint64(r0)
                    rc[r] -= f * rk[r]


@numba.njit(cache=True, fastmath={"reassoc"})
def _rank_one_solve(A, u, v, R, nr, LU, Y, AY, Xr, Xi, Mc, Bc, ipiv, ints, trans, first, tol):
    """Solve (A + i u v^T) X = R for nr real right-hand sides (rows of R), A real, into Xr + i Xi.

    The system matrices of the panel method are real up to a rank-one imaginary part
    (_node_values), so one real LU (dgetrf, about a quarter of the flops of zgetrf) and real
    solves with the columns [R, u] (all four rows of Y are solved, rows past nr + 1 unused) give, by
    Sherman-Morrison with M = A' + alpha u v^T,
    x = y - alpha (v.y) / (1 + alpha v.w) w, y = A'^{-1} r, w = A'^{-1} u.
    Path 0: A' = A, alpha = i. A is singular at isolated frequencies (the standing-wave problem of
    the real part) and ill-conditioned near them, where y and w are large and cancel; the residual
    |r - A x - i u (v.x)| (max norm, from A y and A w: (nr + 1) real products) is then checked
    against ``tol`` max|r|. Path 1: A' = A + u v^T, alpha = i - 1 (another real LU, singular at other
    frequencies). Path 2: complex LU of the assembled complex matrix (zgetrf / zgetrs).
    ``first`` is the first path tried (tests force the fallbacks). A is not modified; LU, Y (4 rows:
    all four are multiplied by A, rows past nr are ignored), AY, Mc, Bc are work arrays. Returns the path that succeeded, or -1 (singular or not finite)."""
    n = A.shape[0]
    w = Y[nr]
    for path in range(first, 3):
        if path == 2:
            for i in range(n):
                for j in range(n):
                    Mc[i, j] = complex(A[i, j], u[i] * v[j])
            for c in range(nr):
                for i in range(n):
                    Bc[c, i] = R[c, i]
            if _lu_solve(Mc, Bc, nr, ipiv, ints, trans) != 0:
                return -1
            for c in range(nr):
                for i in range(n):
                    Xr[c, i] = Bc[c, i].real
                    Xi[c, i] = Bc[c, i].imag
            return 2
        shift = float(path)
        for i in range(n):
            su = shift * u[i]
            for j0 in range(n):
                j = numba.uint64(j0)
                LU[i, j] = A[i, j] + su * v[j]
        for c in range(nr):
            for i in range(n):
                Y[c, i] = R[c, i]
        for i in range(n):
            w[i] = u[i]
        ints[0] = n
        ints[2] = 0
        if n <= SMALL_LU:
            _small_getrf(LU, ipiv, ints)
        else:
            _dgetrf(ints, LU, ipiv)
        if ints[2] != 0:
            continue
        # the substitutions of dgetrs written out for the four rows of Y (dgetrs costs 2-3x this at
        # n = 30 - 60: call and blocking overhead of the BLAS triangular solves; and a helper function
        # of its own would cost compile time). The factors of A'^T (Fortran) are A'^T = P L U, so
        # A' = U^T L^T P^T and x = P L^-T U^-T b; in the C-ordered array, row c of U^T is LU[c, :c+1]
        # and row c of L^T is LU[c, c+1:] (unit diagonal): dot products over contiguous rows.
        y0 = Y[0]
        y1 = Y[1]
        y2 = Y[2]
        y3 = Y[3]
        for c in range(n):                      # U^T z = b
            r = LU[c]
            s0 = 0.0
            s1 = 0.0
            s2 = 0.0
            s3 = 0.0
            for k0 in range(c):
                k = numba.uint64(k0)
                x = r[k]
                s0 += x * y0[k]
                s1 += x * y1[k]
                s2 += x * y2[k]
                s3 += x * y3[k]
            d = 1.0 / r[c]
            y0[c] = (y0[c] - s0) * d
            y1[c] = (y1[c] - s1) * d
            y2[c] = (y2[c] - s2) * d
            y3[c] = (y3[c] - s3) * d
        for c in range(n - 1, -1, -1):          # L^T y = z
            r = LU[c]
            s0 = 0.0
            s1 = 0.0
            s2 = 0.0
            s3 = 0.0
            for k0 in range(c + 1, n):
                k = numba.uint64(k0)
                x = r[k]
                s0 += x * y0[k]
                s1 += x * y1[k]
                s2 += x * y2[k]
                s3 += x * y3[k]
            y0[c] -= s0
            y1[c] -= s1
            y2[c] -= s2
            y3[c] -= s3
        for c in range(n - 1, -1, -1):          # x = P y: the interchanges in reverse order
            p = ipiv[c] - 1
            if p != c:
                for q in range(4):
                    t = Y[q, c]
                    Y[q, c] = Y[q, p]
                    Y[q, p] = t
        finite = True
        for q in range(nr + 1):
            for i in range(n):
                if not np.isfinite(Y[q, i]):
                    finite = False
        if not finite:
            continue
        # A [y_0 .. y_nr-1, w] (all four rows of Y) for the residual; loops written out here rather than
        # small helpers (compile time); the reductions vectorise with the reassociation allowed
        for i in range(n):
            a = A[i]
            s0 = 0.0
            s1 = 0.0
            s2 = 0.0
            s3 = 0.0
            for j0 in range(n):
                j = numba.uint64(j0)
                x = a[j]
                s0 += x * y0[j]
                s1 += x * y1[j]
                s2 += x * y2[j]
                s3 += x * y3[j]
            AY[0, i] = s0
            AY[1, i] = s1
            AY[2, i] = s2
            AY[3, i] = s3
        alpha = complex(-shift, 1.0)
        t = 0.0
        for j0 in range(n):
            j = numba.uint64(j0)
            t += v[j] * w[j]
        den = 1.0 + alpha * t          # |den| >= |t| and >= 1 - shift t: never 0 for shift 0 or 1
        ok = True
        for c in range(nr):
            yc = Y[c]
            s = 0.0
            for j0 in range(n):
                j = numba.uint64(j0)
                s += v[j] * yc[j]
            coef = alpha * s / den
            vx = s - coef * t          # v.x
            cr = coef.real
            ci = coef.imag
            rmax = 0.0
            emax = 0.0
            for i in range(n):
                yi = Y[c, i]
                wi = w[i]
                Xr[c, i] = yi - cr * wi
                Xi[c, i] = -(ci * wi)
                # residual of M x = r with M = A + i u v^T
                er = R[c, i] - (AY[c, i] - cr * AY[nr, i]) + u[i] * vx.imag
                ei = ci * AY[nr, i] - u[i] * vx.real
                emax = max(emax, abs(er), abs(ei))
                rmax = max(rmax, abs(R[c, i]))
            if not emax <= tol * rmax:      # also false for nan
                ok = False
                break
        if ok:
            return path
    return -1


@numba.njit(cache=True)
def _split_entry(K, first, rp, rd, nc, inv_eb, inv_ieb, body, cut_a, cut_b,
                 g_a, l_a, e_a, g_b, l_b, e_b, gs_up, gps_up, es):
    """Real parts of P and D (without 1/(2 pi)) over a panel split at the field point's abscissa:
    node a -> split point on side ``first``, split point -> node b on the other side. ``g_*``, ``l_*``,
    ``e_*``: g, g + ln u and e^u at the nodes (upper side of the cut); ``gs_up``, ``gps_up``, ``es``
    the same at the split point (upper side, _node_values); ``rp``, ``rd`` the Rankine parts. Scalars
    only: a call with the node arrays and tables as arguments cost more than the entry itself. (The
    imaginary parts are the rank-one wave term, see _node_values.)"""
    pot = complex(rp, 0.0)
    der = complex(rd, 0.0) if body else complex(0.0, 0.0)
    for part in range(2):
        # part 0: node a -> split point; part 1: split point -> node b
        sd = first if part == 0 else -first
        on_cut = cut_a if part == 0 else cut_b
        gn = g_a if part == 0 else g_b
        ln_ = l_a if part == 0 else l_b
        en = e_a if part == 0 else e_b
        g1 = gs_up
        l1 = gps_up
        if sd > 0:
            g1 = g1.conjugate()
            l1 = l1.conjugate()
            if on_cut:
                gn = gn.conjugate()
                ln_ = ln_.conjugate()
        if part == 0:
            gA, lA, eA, gB, lB, eB = gn, ln_, en, g1, l1, es
        else:
            gA, lA, eA, gB, lB, eB = g1, l1, es, gn, ln_, en
        pot += -2.0 * ((lB - lA) * inv_ieb).real
        Z = (eB - eA) * inv_eb
        if sd > 0:
            pot += TWO_PI / K * Z
        else:
            pot -= TWO_PI / K * Z.conjugate()
        if body:
            der += 2.0 * (nc * (gB - gA) * inv_eb).real
            if sd > 0:
                der += -TWO_PI * 1j * nc * Z
            else:
                der += -TWO_PI * 1j * (nc * Z).conjugate()
    return pot.real, der.real


@numba.njit(cache=True)
def _solve_all(Ks, pf, normals, lengths, all_nodes, pa_idx, pb_idx, dirs, W, LW, on_cut, side,
               s_lw, s_m, s_j, s_w, s_first, s_start, RP, RD, nb, nl, cell, lapack_ints, trans,
               centres, coef, series, asym, want_sv, classes=CLASS_ALL, first_path=0,
               tol=_RESIDUAL_TOLERANCE):
    """Radiation (heave; sway, roll) and beam-sea diffraction at all wave numbers ``Ks`` of one panelling.

    The frequency-independent set-up and the work arrays once, then per wave number: node values
    (:func:`_node_values`), the rows of the symmetric / antisymmetric systems (:func:`_assemble`,
    :func:`_split_entry`; real parts only, the imaginary parts are rank one, see :func:`_node_values`),
    the solves (:func:`_rank_one_solve`: real LU and Sherman-Morrison, guarded, complex LU as the last
    resort), potentials, Z, far field and excitation.
    One function rather than a per-frequency kernel called from a loop: every numba function
    re-optimises the code of all its callees, so a shallower call tree compiles faster. The work
    arrays are rows of a few float and complex blocks (2-D ones taken from 3-D blocks where that
    saves a signature), and the integer ones come from the caller (``cell`` (>= max(n_nodes, n_s),
    uint64), ``lapack_ints`` (n_pan + 4, int32), ``trans`` (uint8 "T")): every distinct np.zeros
    signature costs compile time.

    Returns (Z (n, 3, 3) = -2 sum phi_k n_j L, i.e. (a - i b/omega)/rho; M (n, 2, n_pan, n_pan) the
    symmetric / antisymmetric system matrices, as (2 n, n_pan, n_pan), if ``want_sv`` (else shape
    (0, 0, 0)); the body potentials (n, 5, nb) per unit velocity (unit incident-wave amplitude for the
    diffraction columns) of the class columns heave, symmetric diffraction, sway, roll, antisymmetric
    diffraction; the source strengths (n, 3, n_pan) of heave, sway and roll (the far field); path
    (n, 2) the path of _rank_one_solve taken by the symmetric / antisymmetric class, -1 if not solved
    or if the system is singular or not finite, as floats). The far field and the excitation forces
    are sums over these (FrankSolution, numpy): compiled here they cost compile time on every cold
    start, also in strip theory, which never uses them. ``first_path`` and ``tol``: see
    _rank_one_solve (tests force the fallbacks with them).
    Dof order 0 = sway, 1 = heave, 2 = roll (dataset order). ``classes`` (bits CLASS_*) selects the
    symmetric / antisymmetric systems and the diffraction columns; the entries of a class not solved
    are zero. Work arrays: PS, PA the potential matrices, phr, phi_ the potentials
    (symmetric columns 0-1, antisymmetric 2-4)."""
    n = Ks.size
    n_f = pf.size
    n_pan = nb + nl
    n_nodes = all_nodes.size
    nh = n_nodes // 2
    for m in range(2):
        for j in range(n_pan):
            if pa_idx[m, j] != m * nh + j or pb_idx[m, j] != m * nh + j + 1:
                raise ValueError("frank: unexpected node order of the panelling")
    # outputs
    # (explicit loops throughout: numpy array expressions and slice assignments cost much compile time)
    Zs = np.zeros((n, 3, 3), np.complex128)
    body_pot = np.zeros((n, 5, nb), np.complex128)
    source_out = np.zeros((n, 3, n_pan), np.complex128)
    paths = np.zeros((1, n, 2))[0]
    Ms = np.zeros((2 * n if want_sv else 0, n_pan if want_sv else 0, n_pan if want_sv else 0), np.complex128)
    # frequency-independent parts, split real / imaginary
    # (every block is 3-D, 2-D ones as [0] of one: float and complex 3-D are the only np.zeros signatures)
    # (the two large blocks, written in full before any read, are not zero-filled: np.empty with the
    # dtype given as float is the allocation inside np.zeros, no signature of its own)
    node_w = np.empty((4, n_f, n_nodes), float)
    Wr = node_w[0]
    Wi = node_w[1]
    LWr = node_w[2]
    LWi = node_w[3]
    lw_range = np.zeros((1, 2, n_f))[0]
    lw_lo = lw_range[0]                    # row minima and maxima of Re ln w
    lw_hi = lw_range[1]
    for i in range(n_f):
        lo = np.inf
        hi = -np.inf
        for k in range(n_nodes):
            Wr[i, k] = W[i, k].real
            Wi[i, k] = W[i, k].imag
            v = LW[i, k].real
            LWr[i, k] = v
            LWi[i, k] = LW[i, k].imag
            lo = min(lo, v)
            hi = max(hi, v)
        lw_lo[i] = lo
        lw_hi[i] = hi
    inv_dirs = np.zeros((1, 4, n_pan))[0]
    ivr = inv_dirs[0:2]                    # 1 / conj(e) per half
    ivi = inv_dirs[2:4]
    for m in range(2):
        for j in range(n_pan):
            v = 1.0 / dirs[m, j].conjugate()
            ivr[m, j] = v.real
            ivi[m, j] = v.imag
    # panel side (+1 / -1, 0 split); factors of the imaginary node values at the ends a, b: -1 where
    # a panel on the side X > 0 takes the lower-side (conjugate) values on the cut
    signs = np.zeros((3 * n_f, 2, n_pan))
    sgn = signs[:n_f]
    ca = signs[n_f:2 * n_f]
    cb = signs[2 * n_f:]
    for i in range(n_f):
        for m in range(2):
            for j in range(n_pan):
                sd = side[i, m, j]
                sgn[i, m, j] = float(sd)
                ca[i, m, j] = -1.0 if sd > 0 and on_cut[i, pa_idx[m, j]] else 1.0
                cb[i, m, j] = -1.0 if sd > 0 and on_cut[i, pb_idx[m, j]] else 1.0
    n234 = np.zeros((1, 3, nb))[0]
    n2 = n234[0]
    n3 = n234[1]
    n4 = n234[2]
    for i in range(nb):
        n2[i] = normals[i].real
        n3[i] = normals[i].imag
        n4[i] = pf[i].real * n3[i] - pf[i].imag * n2[i]
    n_s = s_w.size
    s_lo = np.inf          # range of ln(-w) over the split points with w < 0
    s_hi = -np.inf
    for s in range(n_s):
        if s_w[s] < 0.0:
            s_lo = min(s_lo, s_lw[s])
            s_hi = max(s_hi, s_lw[s])
    # work arrays, as rows of a few blocks (the layouts of node_work, exponentials, rows, body_rows and
    # split_work are shared with _node_values, which unpacks them the same way)
    node_work = np.empty((6, n_f, n_nodes), float)
    gr = node_work[0]                      # g, g + ln u, e^u at (field point, node)
    gi = node_work[1]
    gpr = node_work[2]
    gpi = node_work[3]
    er = node_work[4]
    ei = node_work[5]
    complex_lu = np.zeros((1, n_pan + 3, n_pan), np.complex128)[0]
    Mc = complex_lu[:n_pan]                # the last-resort complex LU: matrix and right-hand sides
    Bc = complex_lu[n_pan:]
    exponentials = np.zeros((1, 2, n_nodes), np.complex128)[0]
    Ei = exponentials[1]                   # e^{-iK p} at the field points (n_f < n_nodes); row 0: e^{iK conj q}
    scratch = np.zeros((1, 2, max(n_nodes, n_s)))[0]       # g_table_row's scratch (with cell)
    rows = np.zeros((1, 31, n_pan))[0]
    iir = rows[0:2]
    iii = rows[2:4]
    uS = rows[4]                           # imaginary parts of the system matrices: uS vS^T, uA vA^T
    vS = rows[5]
    uA = rows[6]
    vA = rows[7]
    RS = rows[8:10]                        # real right-hand sides, one per row (lid rows 0)
    RA = rows[10:13]
    XSr = rows[13:15]                      # source strengths, split real / imaginary
    XSi = rows[15:17]
    XAr = rows[17:20]
    XAi = rows[20:23]
    Y = rows[23:27]                        # solver work
    AY = rows[27:31]
    split_work = np.zeros((1, 7, n_s))[0]        # split-point values per frequency (_node_values); Im w, Im ln w
    sgr = split_work[0]
    sgi = split_work[1]
    sgpr = split_work[2]
    sgpi = split_work[3]
    ses = split_work[4]
    for s in range(n_s):
        split_work[6, s] = math.pi          # Im ln w at the split points (row 5: Im w = 0)
    buf = np.zeros((n_f, 4, n_pan))
    square = np.zeros((3, n_pan, n_pan))
    AS = square[0]                         # real parts of the system matrices, row by row
    AA = square[1]
    LU = square[2]
    pot_matrices = np.zeros((2, nb, n_pan))
    PSr = pot_matrices[0]                  # real parts of the potential matrices
    PAr = pot_matrices[1]
    body_rows = np.zeros((1, 12, nb))[0]
    phr = body_rows[0:5]
    phi_ = body_rows[5:10]
    uPS = body_rows[10]                    # imaginary parts of the potential matrices: uPS vS^T, uPA vA^T
    uPA = body_rows[11]
    ipiv = lapack_ints[:n_pan]             # LAPACK work: pivots; n, nrhs, info
    ints = lapack_ints[n_pan:]
    inv2pi = 1.0 / TWO_PI
    do_s = (classes & CLASS_SYMMETRIC) != 0
    do_a = (classes & CLASS_ANTISYMMETRIC) != 0
    do_d = (classes & CLASS_DIFFRACTION) != 0
    ns = 2 if do_d else 1
    na = 3 if do_d else 2
    for q in range(n):
        K = Ks[q]
        _node_values(K, pf, all_nodes, node_w, lw_range, centres, coef, series, asym, node_work, cell,
                     exponentials, normals, nb, inv_dirs, rows, body_rows, s_w, s_lw, s_lo, s_hi, split_work,
                     scratch)
        # 1 / (iK conj e) = (1 / conj e) (-i / K): products, no complex divisions per frequency
        inv_k = 1.0 / K
        for m in range(2):
            for j in range(n_pan):
                iir[m, j] = ivi[m, j] * inv_k
                iii[m, j] = -(ivr[m, j] * inv_k)
        _assemble(K, normals, nb, n_pan, nh, er, ei, gr, gi, gpr, gpi, ivr, ivi, iir, iii, sgn, ca, cb, RP, RD, buf)
        for i in range(n_f):
            body = i < nb
            nc = normals[i]
            bi = buf[i]
            for s in range(s_start[i], s_start[i + 1]):
                m = s_m[s]
                j = s_j[s]
                a = pa_idx[m, j]
                b = pb_idx[m, j]
                pot, der = _split_entry(K, s_first[s], RP[i, m, j], RD[i, m, j], nc,
                                        complex(ivr[m, j], ivi[m, j]), complex(iir[m, j], iii[m, j]), body,
                                        on_cut[i, a], on_cut[i, b],
                                        complex(gr[i, a], gi[i, a]), complex(gpr[i, a], gpi[i, a]),
                                        complex(er[i, a], ei[i, a]), complex(gr[i, b], gi[i, b]),
                                        complex(gpr[i, b], gpi[i, b]), complex(er[i, b], ei[i, b]),
                                        complex(sgr[s], sgi[s]), complex(sgpr[s], sgpi[s]), complex(ses[s], 0.0))
                bi[m, j] = pot
                if body:
                    bi[2 + m, j] = der
            # row i of the symmetric / antisymmetric system matrices (t = 0, 1) and, on body rows, of
            # the potential matrices (t = 2, 3): one call site of _combine (each is a copy to compile).
            # Lid rows: gamma_i - K sum_j P_ij gamma_j = 0.
            for t in range(4):
                sym = t % 2 == 0
                if not (do_s if sym else do_a) or (t >= 2 and not body):
                    continue
                if t < 2:
                    dst = AS[i] if sym else AA[i]
                    src = 2 if body else 0             # D rows on the body, P rows on the lid
                    scale = 1.0 if body else -K
                else:
                    dst = PSr[i] if sym else PAr[i]
                    src = 0
                    scale = 1.0
                _combine(dst, bi[src], bi[src + 1], 1.0 if sym else -1.0, scale, inv2pi, n_pan)
                if t < 2 and not body:
                    dst[i] += 1.0
        # right-hand sides: sym [n3, -dn phi_I sym], anti [n2, n4, -dn phi_I anti / i] (lid rows 0; all
        # real: the antisymmetric diffraction column i K e^{Kz}(n2 c + n3 s) is solved without its i);
        # Ei = e^{Kz}(cos Ky - i sin Ky), dS = K e^{Kz}(n3 c - n2 s), dA = -i K e^{Kz}(n2 c + n3 s)
        for i in range(nb):
            ezc = Ei[i].real
            ezs = -Ei[i].imag
            RS[0, i] = n3[i]
            RA[0, i] = n2[i]
            RA[1, i] = n4[i]
            if do_d:
                RS[1, i] = -(K * ezc * n3[i] - K * ezs * n2[i])
                RA[2, i] = K * ezc * n2[i] + K * ezs * n3[i]
        if want_sv:
            for i in range(n_pan):
                for j in range(n_pan):
                    Ms[2 * q, i, j] = complex(AS[i, j], uS[i] * vS[j]) if do_s else 0.0
                    Ms[2 * q + 1, i, j] = complex(AA[i, j], uA[i] * vA[j]) if do_a else 0.0
        # one call site for both classes (a second one would duplicate the inlined solver code)
        for cls in range(2):
            if (do_s if cls == 0 else do_a):
                if cls == 0:
                    A_, u_, v_, R_, nr_, Xr_, Xi_ = AS, uS, vS, RS, ns, XSr, XSi
                else:
                    A_, u_, v_, R_, nr_, Xr_, Xi_ = AA, uA, vA, RA, na, XAr, XAi
                paths[q, cls] = _rank_one_solve(A_, u_, v_, R_, nr_, LU, Y, AY, Xr_, Xi_, Mc, Bc, ipiv, ints, trans,
                                                first_path, tol)
            else:
                paths[q, cls] = -1
                # class not solved: zero source strengths (far field, potentials)
                Xr_ = XSr if cls == 0 else XAr
                Xi_ = XSi if cls == 0 else XAi
                for c in range(Xr_.shape[0]):
                    for i in range(n_pan):
                        Xr_[c, i] = 0.0
                        Xi_[c, i] = 0.0
        if do_a and do_d:
            # the antisymmetric diffraction column was solved without its factor i
            for i in range(n_pan):
                t = XAr[2, i]
                XAr[2, i] = -XAi[2, i]
                XAi[2, i] = t
        # potentials on the body, sum_j P_ij gamma_j with P = Pr + i uP v^T
        for c in range(5):
            if (c < 2 and (not do_s or c >= ns)) or (c >= 2 and (not do_a or c - 2 >= na)):
                for i in range(nb):
                    phr[c, i] = 0.0
                    phi_[c, i] = 0.0
                continue
            if c < 2:
                Pr, uP, vv, xr, xi = PSr, uPS, vS, XSr[c], XSi[c]
            else:
                Pr, uP, vv, xr, xi = PAr, uPA, vA, XAr[c - 2], XAi[c - 2]
            vxr, vxi = _rdot2(vv, xr, xi, n_pan)
            for i in range(nb):
                sr, si = _rdot2(Pr[i], xr, xi, n_pan)
                phr[c, i] = sr - uP[i] * vxi
                phi_[c, i] = si + uP[i] * vxr
        # the five class columns on the body (heave, sym. diffraction, sway, roll, anti. diffraction);
        # far field and excitation are sums over them and the sources (FrankSolution, in numpy)
        pot = body_pot[q]
        for c in range(5):
            for i in range(nb):
                pot[c, i] = complex(phr[c, i], phi_[c, i])
        Z = Zs[q]
        for a in range(3):
            for b in range(3):
                Z[a, b] = 0.0
        for i in range(nb):
            L = lengths[i]
            Z[1, 1] += -2.0 * pot[0, i] * n3[i] * L
            Z[0, 0] += -2.0 * pot[2, i] * n2[i] * L
            Z[0, 2] += -2.0 * pot[3, i] * n2[i] * L
            Z[2, 0] += -2.0 * pot[2, i] * n4[i] * L
            Z[2, 2] += -2.0 * pot[3, i] * n4[i] * L
        src = source_out[q]
        for j in range(n_pan):
            src[0, j] = complex(XSr[0, j], XSi[0, j])
            src[1, j] = complex(XAr[0, j], XAi[0, j])
            src[2, j] = complex(XAr[1, j], XAi[1, j])
    return Zs, Ms, body_pot, source_out, paths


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


# =============================================================================================
# Python-level solves
# =============================================================================================
#: LAPACK's "T" (transposed solve), for the kernel.
_TRANS = np.array([ord("T")], dtype=np.uint8)


def _kernel_args(pm: Panelling):
    # the integer work arrays of the kernel are made here (in numba every dtype is a signature to compile)
    sp = pm.splits
    cell = np.zeros(max(pm.all_nodes.size, sp["w"].size), dtype=np.uint64)
    lapack_ints = np.zeros(pm.n_panels + 4, dtype=np.int32)
    return (pm.midpoints, pm.normals, pm.lengths, pm.all_nodes, pm.pa_idx, pm.pb_idx, pm.dirs,
            pm.W, pm.LW, pm.on_cut, pm.side, sp["lw"], sp["m"], sp["j"], sp["w"], sp["first"],
            sp["start"], pm.RP, pm.RD, pm.n_body, pm.n_lid, cell, lapack_ints, _TRANS) + fast_table()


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
            fd[:, 1] = (-2.0 * pot[:, 1] * n3 * L).sum(axis=1)
            fd[:, 0] = (-2.0 * pot[:, 4] * n2 * L).sum(axis=1)
            fd[:, 2] = (-2.0 * pot[:, 4] * n4 * L).sum(axis=1)
            dS = K * (ezc * n3 - ezs * n2)               # -dn of the incident potential: sym. and anti. parts
            dA = -1j * K * (ezc * n2 + ezs * n3)
            fh[:, 1] = (2.0 * pot[:, 0] * dS * L).sum(axis=1)
            fh[:, 0] = (2.0 * pot[:, 2] * dA * L).sum(axis=1)
            fh[:, 2] = (2.0 * pot[:, 3] * dA * L).sum(axis=1)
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
        The accuracy pilots and :func:`frank_coefficients` do not need it.
    _first_path : int
        Private (tests): first solver path tried per class, 0 real LU with Sherman–Morrison
        (default), 1 the shifted real split, 2 the complex LU.

    Returns
    -------
    FrankSolution
        With the attribute ``solve_path`` (n, 2): the path that solved the symmetric /
        antisymmetric class at every wave number (-1: class not solved).
    """
    K = np.ascontiguousarray(np.atleast_1d(np.asarray(K, dtype=float)))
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
        raise fail(exc) from exc
    # radiation potentials in dof order (sway, heave, roll) from the class columns
    phi = body_pot[:, [2, 0, 3]] if potentials else np.zeros((0, 3, pm.n_body), dtype=complex)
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


# =============================================================================================
# Accuracy control
# =============================================================================================
_PILOT_LEVELS = (12, 24, 48)


#: The roll and sway-roll errors are held to this multiple of the tolerance. It was 2 (with the
#: tolerance 1e-3); with the default tolerance 2e-3 it is 1, which keeps roll as accurate as before
#: (4e-3 for roll let one random Lewis form miss the 0.5 % cross-method agreement).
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
    Kp = _probe_wavenumbers(K)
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


# =============================================================================================
# Public functions and the route
# =============================================================================================
_ROUTE_OPTIONS = {"panels", "tolerance", "irregular_frequency_removal", "lid", "richardson",
                  "singular_values", "waterline_clustering", "bilge_clustering", "interpolation", "dofs"}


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
    from .mapping import ConformalMap
    if isinstance(section, ConformalMap):
        return Section.from_mapping(section, 201)
    raise TypeError(f"frank: section must be a sections.Section (or ConformalMap), got {type(section).__name__}")


def _check_options(options):
    unknown = set(options) - _ROUTE_OPTIONS
    if unknown:
        raise FrankInputError(f"frank: unknown option(s) {sorted(unknown)}; allowed: {sorted(_ROUTE_OPTIONS)}")


class _Run:
    """Solve a section on one or two panellings and combine (Richardson)."""

    def __init__(self, section, omega, g, *, panels="auto", tolerance=DEFAULT_TOLERANCE,
                 irregular_frequency_removal=True, lid=None, richardson=True, singular_values=False,
                 potentials=False, potentials_coarse=False, waterline_clustering=1.0, bilge_clustering=1.0,
                 interpolation="auto", dofs=None, diffraction=True, infinite_frequency=True):
        section = _as_section(section)
        dofs = _dof_selection(dofs)
        classes = _classes(dofs, diffraction)
        if not (np.isfinite(g) and g > 0):
            raise FrankInputError(f"frank: g must be positive and finite, got {g!r}")
        omega = validate_omega(omega)
        if lid is None:
            lid = irregular_frequency_removal
        lid = bool(lid)
        if not (isinstance(tolerance, (int, float)) and np.isfinite(tolerance) and 1e-6 <= tolerance <= 0.5):
            raise FrankInputError(f"frank: tolerance must be a number in [1e-6, 0.5], got {tolerance!r}")
        K = omega**2 / g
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
            if isinstance(panels, bool) or int(panels) != panels or panels < 4:
                raise FrankInputError(f"frank: panels must be 'auto' or an integer >= 4, got {panels!r}")
            n = int(panels)
        pm_coarse = panelling(section, n, lid=lid, **pkw)
        fine_standalone = True
        if richardson:
            doubled = [2 * c for c in pm_coarse.piece_counts]
            pm_fine = panelling(section, 2 * n, lid=lid, piece_counts=doubled, **pkw)
            if potentials:
                # Whether panelling(section, 2 n) on its own would allocate the pieces the same way (the
                # density of the contour is cached, so this costs one allocation): callers that mix this
                # run's potentials with those of standalone panellings (stripcore.excitation) need to know
                standalone_counts = _node_arclengths(pkw["contour"], 2 * n, float(waterline_clustering),
                                                     float(bilge_clustering))[1]
                fine_standalone = [int(c) for c in standalone_counts] == doubled
        else:
            pm_fine = pm_coarse
        fine = solve_panelling(pm_fine, K, singular_values=singular_values, potentials=potentials,
                               classes=classes, infinite_frequency=infinite_frequency)
        self.section = section
        self.omega = omega
        self.K = K
        self.g = float(g)
        self.lid = lid
        self.richardson = bool(richardson)
        self.tolerance = float(tolerance)
        self.error_estimate = float(estimate)
        self.fine = fine
        self.fine_standalone = bool(fine_standalone)
        self.panels_requested = n
        self.dofs = dofs
        self.classes = classes
        if richardson:
            coarse = solve_panelling(pm_coarse, K, potentials=potentials_coarse, classes=classes,
                                     infinite_frequency=infinite_frequency)
            self.coarse = coarse
            self.Z = 2 * fine.Z - coarse.Z
            self.Z_inf = 2 * fine.Z_inf - coarse.Z_inf if infinite_frequency else None
            self.panel_counts = (coarse.panelling.n_body, fine.panelling.n_body)
            self.lid_counts = (coarse.panelling.n_lid, fine.panelling.n_lid)
        else:
            self.coarse = None
            self.Z = fine.Z
            self.Z_inf = fine.Z_inf
            self.panel_counts = (fine.panelling.n_body,)
            self.lid_counts = (fine.panelling.n_lid,)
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
        """Far-field wave amplitude ratio (n, 3), Richardson-combined like Z (formed on first use)."""
        if self.coarse is None:
            return self.fine.wave_amplitude_ratio
        return np.abs(2 * self.fine.wave_amplitude_ratio - self.coarse.wave_amplitude_ratio)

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
        for sol, standalone in ((self.coarse, True), (self.fine, self.fine_standalone)):
            if sol is not None and sol.phi.shape[0]:
                out.append(ContourPotentials(sol, self.omega, self.dofs, standalone))
        return tuple(out)

    def coefficients(self, rho):
        w = self.omega[:, None, None]
        a = rho * self.Z.real
        b = -rho * self.Z.imag * w
        return a, b

    def flags(self, b, b_far, rho):
        # absolute floors in the natural scale rho A omega (times y_w^2 for roll), so that a
        # mode that does not radiate (roll of a circle) is not flagged for round-off
        sec = self.section
        flag = np.zeros(self.omega.size, dtype=np.int64)
        idx = [DOFS.index(d) for d in self.dofs]
        diag = np.stack([b[:, 0, 0], b[:, 1, 1], b[:, 2, 2]], axis=1)[:, idx]
        b_far = b_far[:, idx]
        floor = (rho * sec.area * self.omega[:, None]
                 * np.array([1.0, 1.0, sec.half_breadth**2])[None, idx])
        flag |= np.where((diag < -1e-4 * floor).any(axis=1), 1, 0)
        mismatch = np.abs(diag - b_far) > 0.05 * np.abs(b_far) + 1e-3 * floor
        flag |= np.where(mismatch.any(axis=1), 2, 0)
        if not self.lid:
            flag |= np.where(near_irregular_frequency(self.section, self.K), 4, 0)
        return flag


def irregular_wavenumbers(section, n_modes=4):
    """Rectangle estimate of the first irregular wave numbers of a section [1/m] (docs/theory.md §4.8).

    :math:`K_n=\\frac{n\\pi}{B}\\coth\\frac{n\\pi T_e}{B}` with the beam
    :math:`B` and the area-equivalent draught :math:`T_e=A/B` (exact for a
    rectangle; 1.86 vs 1.82 for the semicircle's first heave value). Odd
    :math:`n` are symmetric (heave), even :math:`n` antisymmetric (sway, roll).

    Returns
    -------
    ndarray, shape (n_modes,)
    """
    B = section.beam
    Te = section.area / B
    n = np.arange(1, n_modes + 1)
    return n * np.pi / B / np.tanh(n * np.pi * Te / B)


def near_irregular_frequency(section, K, band=0.02):
    """True where ``K`` lies within ``band`` (relative) of an estimated irregular wave number."""
    Kn = irregular_wavenumbers(section, 8)
    K = np.atleast_1d(K)
    return (np.abs(K[:, None] / Kn[None, :] - 1.0) < band).any(axis=1)


def _attrs(run):
    return {
        "panels": int(run.panel_counts[-1]),
        "panels_coarse": int(run.panel_counts[0]) if run.richardson else None,
        "lid_panels": int(run.lid_counts[-1]),
        "irregular_frequency_removal": bool(run.lid),
        "tolerance": run.tolerance,
        "richardson": bool(run.richardson),
        "error_estimate": run.error_estimate if np.isfinite(run.error_estimate) else None,
        "flag_meaning": "bit 1: negative damping; bit 2: pressure vs far-field damping differ > 5 %; "
                        "bit 4: within 2 % of an estimated irregular frequency and no lid",
    }


def frank_coefficients(section, omega, *, rho=1025.0, g=9.81, return_potentials=False, **options):
    """Added mass and damping of the ``"frank"`` route as plain arrays (no Dataset).

    The numerics of :func:`frank_radiation` without its xarray assembly and
    diagnostics, for callers that solve many sections (strip theory: one call
    per station); optionally with the radiation potentials of the panellings
    solved (strip theory's STF excitation integrates them over the contour).

    Parameters
    ----------
    section : Section or ConformalMap
    omega : array_like
        Radian frequencies [rad/s], > 0.
    rho, g : float
        Density [kg/m³] and gravity [m/s²].
    return_potentials : bool, default False
        Also return the radiation potentials of the requested dofs on every
        panelling of the run (the same solves; the kernel then also forms
        :math:`\\sum_jP_{ij}\\gamma_j` on the body panels: no measurable
        extra time in strip theory's heave-only station solves).
    **options
        The options of :func:`frank_radiation` (``panels``, ``tolerance``,
        ``irregular_frequency_removal``/``lid``, ``richardson``, ``dofs``, panelling options).

    Returns
    -------
    added_mass, damping : ndarray, shape (n_omega, n_dofs, n_dofs)
        :math:`a_{jk}`, :math:`b_{jk}` [SI per unit length] for the requested
        dofs in dataset order (default sway, heave, roll), as in the Dataset
        of :func:`frank_radiation`.
    potentials : tuple of ContourPotentials
        Only with ``return_potentials=True``: one per panelling, the coarse
        :math:`N` first and the fine :math:`2N` second (one element with
        ``richardson=False``), at the frequencies ``omega`` as given. The
        coefficients are the Richardson combination of the two; the
        potentials are those of each panelling (no pointwise extrapolation).
    """
    _check_options(options)
    options.pop("singular_values", None)
    if not (np.isfinite(rho) and rho > 0):
        raise FrankInputError(f"frank: rho must be positive and finite, got {rho!r}")
    keep = bool(return_potentials)
    run = _Run(section, validate_omega(omega), g, diffraction=False, infinite_frequency=False,
               potentials=keep, potentials_coarse=keep, **options)
    a, b = run.coefficients(rho)
    idx = [DOFS.index(d) for d in run.dofs]
    a, b = a[:, idx][:, :, idx], b[:, idx][:, :, idx]
    if keep:
        return a, b, run.contour_potentials()
    return a, b


@register("frank")
def frank_radiation(section, omega, *, rho, g, **options):
    """``sections.radiation(..., method="frank")``: Frank close-fit panel method (docs/theory.md §4).

    Parameters
    ----------
    section : Section or ConformalMap
        Half-section offsets (a mapping is traced at 201 points).
    omega : ndarray
        Radian frequencies [rad/s], > 0 (validated by :func:`sections.radiation`).
    rho, g : float
        Density [kg/m³] and gravity [m/s²].
    panels : "auto" or int, default "auto"
        Body panels per half-section :math:`N` (the Richardson pair uses
        :math:`N` and :math:`2N`); ``"auto"`` picks :math:`N` with
        :func:`choose_panel_count` to meet ``tolerance``.
    tolerance : float, default 2e-3
        Target relative error of the added mass and damping of the requested
        dofs (heave, sway, roll, sway–roll) for ``panels="auto"``; see
        :func:`choose_panel_count` and the module notes on the measured
        accuracy and cost of this default.
    irregular_frequency_removal : bool, default True
        Interior lid with the zero-vertical-velocity condition (§4.8).
        (``lid=`` is an alias.)
    richardson : bool, default True
        Return :math:`2f_{2N}-f_N`; otherwise the plain :math:`N`-panel result.
    dofs : sequence of str, optional
        Subset of ``("Sway", "Heave", "Roll")`` (default all). Only the
        symmetry classes of the requested dofs are solved (Heave: the
        symmetric class; Sway or Roll: the antisymmetric class), the
        automatic panel count considers only their coefficients, and the
        Dataset holds only these dofs (as the mapping routes do). Strip
        theory of vertical motions needs ``dofs=("Heave",)``, which costs
        about half the full solve. The entries equal those of the full
        solve on the same panelling (to round-off).
    singular_values : bool, default False
        Add ``min_singular_value`` (omega, symmetry_class) to the output: the
        smallest singular value of the symmetric / antisymmetric system
        matrices of the finer panelling (it dips at irregular frequencies;
        nan for a class that ``dofs`` leaves out).
    waterline_clustering, bilge_clustering : float, default 1.0
    interpolation : {"auto", "pchip", "linear"}
        Panelling options (:func:`panelling`).

    Returns
    -------
    xarray.Dataset
        The schema of :func:`sections.dataset.radiation_dataset`, with
        ``added_mass_infinite_frequency`` (:math:`K\\to\\infty`,
        :math:`G=\\ln(r/r_1)`), diagnostics ``radiation_damping_far_field``
        (omega, radiating_dof) :math:`=\\rho g^2\\bar A^2/\\omega^3` (energy
        check, §7.5) and ``flag`` (omega; bit 1 negative damping, bit 2
        pressure and far-field damping differ by > 5 %, bit 4 within 2 % of an
        estimated irregular frequency without the lid), and attributes
        ``panels`` (body panels per half-section of the finer panelling,
        :math:`2N`), ``panels_coarse`` (:math:`N`), ``lid_panels`` (of the
        finer panelling), ``irregular_frequency_removal``, ``tolerance``,
        ``richardson``, ``error_estimate`` (estimated normalised error for
        ``panels="auto"``).

    Raises
    ------
    InvalidSectionError
        Bad offsets (from :class:`Section`).
    FrankInputError
        Bad option values (a ``ValueError``).
    FrankSolveError
        Singular panel system or non-finite result (a ``ValueError``; not
        seen in the fuzz tests, listed for completeness).
    """
    _check_options(options)
    sv = bool(options.pop("singular_values", False))
    run = _Run(section, omega, g, singular_values=sv, diffraction=False, **options)
    a, b = run.coefficients(rho)
    w = run.omega
    b_far = rho * g**2 * run.A**2 / w[:, None] ** 3
    flag = run.flags(b, b_far, rho)
    idx = [DOFS.index(d) for d in run.dofs]
    a, b = a[:, idx][:, :, idx], b[:, idx][:, :, idx]
    diagnostics = {"radiation_damping_far_field": (("omega", "radiating_dof"), b_far[:, idx]),
                   "flag": (("omega",), flag)}
    if sv:
        diagnostics["min_singular_value"] = (("omega", "symmetry_class"), run.fine.sv)
    ds = radiation_dataset(w, a, b, run.A[:, idx], rho=rho, g=g, method="frank", section=run.section,
                           added_mass_infinite_frequency=rho * run.Z_inf[idx][:, idx], diagnostics=diagnostics,
                           attrs=_attrs(run), dofs=run.dofs)
    if sv:
        ds = ds.assign_coords(symmetry_class=["symmetric", "antisymmetric"])
    return ds


def wave_excitation(section, omega, *, rho=1025.0, g=9.81, **options):
    """Sectional wave excitation in beam seas (docs/theory.md §4.7), per unit wave amplitude.

    Incident wave travelling toward +y (from starboard, :math:`\\mu=90^\\circ`)
    with its crest at :math:`O` at :math:`t=0`:
    :math:`\\varphi_I=\\frac{ig\\zeta_a}{\\omega}e^{Kz}e^{-iKy}`,
    :math:`\\zeta=\\zeta_ae^{i(\\omega t-Ky)}`. Forces on the body
    :math:`F_j=i\\omega\\rho\\int_C\\Phi\\,n_j\\,dl` (time factor :math:`e^{i\\omega t}`):

    * Froude–Krylov :math:`F^{FK}_j=i\\omega\\rho\\int_C\\varphi_In_j\\,dl`;
    * diffraction, direct: :math:`A\\gamma^D=-\\partial_n\\varphi_I`,
      :math:`F^D_j=i\\omega\\rho\\int_C\\Phi^Dn_j\\,dl`;
    * diffraction, Haskind: :math:`F^D_j=-i\\omega\\rho\\int_C\\hat\\varphi_j\\partial_n\\varphi_I\\,dl`
      with the radiation potentials :math:`\\hat\\varphi_j` per unit velocity.

    Parameters
    ----------
    section : Section
    omega : float or array_like
        Radian frequencies [rad/s], > 0.
    rho, g : float
        Density [kg/m³] and gravity [m/s²].
    **options
        As for the ``"frank"`` route (``panels``, ``tolerance``,
        ``irregular_frequency_removal``, ``richardson``...).

    Returns
    -------
    xarray.Dataset
        Dims ``(omega, influenced_dof)``; complex variables
        ``froude_krylov``, ``diffraction`` (direct), ``diffraction_haskind``,
        ``excitation`` (= FK + direct diffraction), in N/m per m of wave
        amplitude (roll: N m/m per m); the far-field Haskind check
        ``excitation_far_field`` :math:`=\\rho g\\bar A_j/K` (magnitude, the
        radiated amplitude toward the incoming waves, §4.7). Heave
        :math:`|F_3|\\to\\rho gB` as :math:`K\\to0`.
    """
    import xarray as xr

    _check_options(options)
    options.pop("singular_values", None)
    if options.get("dofs") is not None:
        raise FrankInputError("frank: wave_excitation solves all dofs; the dofs option is for the radiation route")
    run = _Run(section, omega, g, **options)
    w = run.omega
    scale = rho * g
    data = {
        "froude_krylov": (("omega", "influenced_dof"), scale * run.fk),
        "diffraction": (("omega", "influenced_dof"), scale * run.fd),
        "diffraction_haskind": (("omega", "influenced_dof"), scale * run.fh),
        "excitation": (("omega", "influenced_dof"), scale * (run.fk + run.fd)),
        "excitation_far_field": (("omega", "influenced_dof"), rho * g * run.A / run.K[:, None]),
    }
    for k in data:
        data[k] = data[k] + ({"units": "N/m per m (Roll: N m/m per m)"},)
    attrs = _attrs(run)
    attrs = {k: v for k, v in attrs.items() if v is not None}
    attrs.update({"rho": rho, "g": g, "method": "frank",
                  "wave": "beam sea toward +y: zeta = zeta_a exp(i(omega t - K y)); time factor exp(+i omega t)"})
    return xr.Dataset(data, coords={"omega": ("omega", w, {"units": "rad/s"}),
                                    "wavenumber": ("omega", run.K, {"units": "rad/m"}),
                                    "influenced_dof": list(DOFS)}, attrs=attrs)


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

    What :func:`frank_coefficients` keeps with ``return_potentials=True``:
    the array form of :func:`radiation_potentials` for the panellings of the
    coefficient run itself (coarse :math:`N` and fine :math:`2N` with the
    default Richardson pair), so that a caller that integrates the potentials
    over the contour (strip theory's STF excitation) needs no second solve.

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
    standalone : bool
        True when this is the panelling that ``panelling(section, panels)``
        makes on its own (always for the coarse one; the fine one of a
        Richardson pair doubles the coarse piece counts exactly, which on
        contours with corners may allocate the pieces differently).
    """

    def __init__(self, solution, omega, dofs, standalone):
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
        self.standalone = bool(standalone)

    def __repr__(self):
        return (f"ContourPotentials(panels={self.panels}, lid_panels={self.lid_panels}, dofs={self.dofs}, "
                f"n_omega={self.omega.size}, standalone={self.standalone})")


def radiation_potentials(section, omega, *, g=9.81, panels=None, **options):
    """Radiation potentials per unit velocity on the section contour (docs/theory.md §4.6, §5.8).

    :math:`\\hat\\varphi_k=\\sum_jP_{ij}\\gamma^{(k)}_j` at the body panel
    midpoints, for both halves of the contour (port panels are the mirror
    images: heave even, sway and roll odd), ordered from the port waterline
    through the keel to the starboard waterline. These are the potentials of
    one panelling (no Richardson extrapolation is possible pointwise); with
    ``panels=None`` the finer panelling of the automatic choice is used.

    Parameters
    ----------
    section : Section
    omega : float or array_like
        Radian frequencies [rad/s] (in strip theory :math:`|\\omega_e|`).
    g : float
        Gravity [m/s²].
    panels : int, optional
        Body panels per half-section; default twice the automatic count.
    **options
        ``tolerance``, ``irregular_frequency_removal``, panelling options.

    Returns
    -------
    xarray.Dataset
        ``potential`` (omega, radiating_dof, panel) complex [m per m/s;
        roll m² per rad/s]; coordinates ``y``, ``z`` (midpoints) [m],
        ``normal_y``, ``normal_z`` (into the fluid), ``length`` [m], ``n4``
        :math:`=yn_z-zn_y` [m]. Integrals over the contour are sums over
        ``panel`` weighted by ``length``.
    """
    import xarray as xr

    _check_options(options)
    options.pop("singular_values", None)
    options.pop("richardson", None)
    if options.get("dofs") is not None:
        raise FrankInputError("frank: radiation_potentials solves all dofs; the dofs option is for the radiation route")
    if panels is None:
        sec = _as_section(section)
        om = validate_omega(omega)
        n, _ = choose_panel_count(sec, om**2 / g, options.get("tolerance", DEFAULT_TOLERANCE),
                                  lid=options.get("irregular_frequency_removal", options.get("lid", True)))
        panels = 2 * n
    run = _Run(section, omega, g, panels=panels, richardson=False, potentials=True, **options)
    pm = run.fine.panelling
    phi_full = _mirror_potentials(run.fine.phi, _MIRROR_PARITY)     # (n, 3, 2 nb); starboard (n, 3, nb)
    y, z, ny, nz, Lf = _contour_geometry(pm)
    return xr.Dataset(
        {"potential": (("omega", "radiating_dof", "panel"), phi_full,
                       {"units": "m per unit velocity (Roll: m^2 per rad/s)"})},
        coords={"omega": ("omega", run.omega, {"units": "rad/s"}),
                "wavenumber": ("omega", run.K, {"units": "rad/m"}),
                "radiating_dof": list(DOFS), "panel": np.arange(y.size),
                "y": ("panel", y, {"units": "m"}), "z": ("panel", z, {"units": "m"}),
                "normal_y": ("panel", ny), "normal_z": ("panel", nz),
                "length": ("panel", Lf, {"units": "m"}), "n4": ("panel", y * nz - z * ny, {"units": "m"})},
        attrs={"method": "frank", "panels": int(pm.n_body), "lid_panels": int(pm.n_lid),
               "irregular_frequency_removal": int(run.lid), "g": g,
               "conventions": "time factor exp(+i omega t); normals into the fluid; "
                              "phi per unit velocity of sway (+y), heave (+z), roll (n4 = y nz - z ny)"})


# =============================================================================================
# Benchmark
# =============================================================================================
def benchmark(panels=(24, 48), lid=(True, False), n_frequencies=40, repeat=5, section=None,
              default_route=True, route_dofs=None, heave_only=True):
    """Time the per-frequency work of the Frank solver (for ``python -m sections.bench``).

    One panelling per case (frequency-independent parts excluded from the
    per-frequency time, reported separately), then ``n_frequencies`` wave
    numbers :math:`KB/2\\in[0.05, 3]` solved in one batch; the median over
    ``repeat`` batches divided by ``n_frequencies`` is the time per
    section-frequency (one core; radiation in heave, sway, roll plus the
    beam-sea diffraction, no Richardson pair).

    Parameters
    ----------
    panels : sequence of int
        Body panels per half-section.
    lid : sequence of bool
        With / without the interior lid.
    n_frequencies, repeat : int
    section : Section, optional
        Default: a rectangle B = 20 m, T = 8 m with a 2 m bilge radius.
    default_route : bool
        Also time ``sections.radiation(section, omega, method="frank")`` with
        its defaults (automatic panel count, Richardson pair, lid), whole call
        divided by ``n_frequencies`` (row with ``panels`` = the fine count and
        ``lid`` = "auto").
    route_dofs : sequence of str, optional
        ``dofs`` of the timed default-route call (default all; ``("Heave",)``
        times the strip-theory case).
    heave_only : bool
        Also time every (panels, lid) case for heave radiation alone (the
        symmetric class without diffraction: what strip theory of vertical
        motions solves), rows with ``dofs`` = "heave".

    Returns
    -------
    list of dict
        Keys ``panels``, ``lid``, ``lid_panels``, ``dofs`` ("all": heave,
        sway, roll and diffraction; "heave"; the default-route row: the
        ``route_dofs``), ``us_per_frequency`` (median),
        ``us_per_frequency_min``, ``setup_ms`` (panelling and
        frequency-independent parts), ``frequencies_per_second``.
    """
    sec = section if section is not None else Section.rectangle(20.0, 8.0, n=81, bilge_radius=2.0)
    K = np.linspace(0.05, 3.0, int(n_frequencies)) * 2.0 / sec.beam
    rows = []
    for n in panels:
        for with_lid in lid:
            t0 = time.perf_counter()
            pm = panelling(sec, n, lid=with_lid)
            setup = time.perf_counter() - t0
            args = _kernel_args(pm)
            for dofs, classes in (("all", CLASS_ALL), ("heave", CLASS_SYMMETRIC))[:2 if heave_only else 1]:
                _solve_all(K[:2], *args, False, classes)        # compile / load cache
                times = []
                for _ in range(int(repeat)):
                    t0 = time.perf_counter()
                    _solve_all(K, *args, False, classes)
                    times.append((time.perf_counter() - t0) / K.size)
                med = float(np.median(times)) * 1e6
                rows.append({"panels": int(pm.n_body), "lid": bool(with_lid), "lid_panels": int(pm.n_lid),
                             "dofs": dofs, "us_per_frequency": med,
                             "us_per_frequency_min": float(np.min(times)) * 1e6,
                             "setup_ms": setup * 1e3, "frequencies_per_second": 1e6 / med})
    if default_route:
        g = 9.81
        omega = np.sqrt(g * K)
        frank_radiation(sec, omega[:2], rho=1025.0, g=g, dofs=route_dofs)
        times = []
        for _ in range(max(1, int(repeat) // 2)):
            t0 = time.perf_counter()
            ds = frank_radiation(sec, omega, rho=1025.0, g=g, dofs=route_dofs)
            times.append((time.perf_counter() - t0) / K.size)
        med = float(np.median(times)) * 1e6
        rows.append({"panels": int(ds.attrs["panels"]), "lid": "auto", "lid_panels": int(ds.attrs["lid_panels"]),
                     "dofs": "all" if route_dofs is None else ",".join(d.lower() for d in route_dofs),
                     "us_per_frequency": med, "us_per_frequency_min": float(np.min(times)) * 1e6,
                     "setup_ms": float("nan"), "frequencies_per_second": 1e6 / med})
    return rows


def print_benchmark(rows=None):
    """Print :func:`benchmark` rows as a table."""
    rows = benchmark() if rows is None else rows
    print("Frank close-fit (sections.frank): time per section-frequency, one core")
    print(f"{'panels/half':>11} {'lid':>5} {'lid panels':>10} {'dofs':>6} {'median us':>10} {'min us':>8} "
          f"{'setup ms':>9} {'freq/s':>9}")
    for r in rows:
        print(f"{r['panels']:>11d} {str(r['lid']):>5} {r['lid_panels']:>10d} {r.get('dofs', 'all'):>6} "
              f"{r['us_per_frequency']:>10.1f} "
              f"{r['us_per_frequency_min']:>8.1f} {r['setup_ms']:>9.2f} {r['frequencies_per_second']:>9.0f}")


__all__ = ["frank_radiation", "frank_coefficients", "wave_excitation", "radiation_potentials", "ContourPotentials",
           "panelling", "Panelling",
           "solve_panelling", "FrankSolution", "choose_panel_count", "irregular_wavenumbers",
           "near_irregular_frequency", "benchmark", "print_benchmark", "FrankInputError", "FrankSolveError",
           "DEFAULT_TOLERANCE", "CLASS_SYMMETRIC", "CLASS_ANTISYMMETRIC", "CLASS_DIFFRACTION", "CLASS_ALL"]
