"""Frank close-fit pulsating-source panel method, with irregular-frequency removal.

THEORY.md §4.3–4.8, A.2. The starboard half-contour is cut into straight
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
adjacent body panel and the lid panels grow geometrically (ratio 1.5)
toward the centreline, up to twice the mean body panel length (about
:math:`N/2.5` lid panels; the coefficients change by < 1e-4 between this and
a lid twice as fine). ``lid=False``
switches the lid off (for study; results are then wrong near the interior
eigenfrequencies, and the output flags frequencies within 2 % of the
rectangle estimate of the first ones).

**Panelling.** :meth:`Section.resample` redistributes the offsets along the
arc length with the density clustered toward the waterline and toward high
curvature (bilge), keeping corners (chines) exactly; smooth offsets are
interpolated with PCHIP, polygonal ones stay polygonal.

**Accuracy and the automatic panel count.** With flat panels the
coefficients converge like :math:`O(1/N)` (§4.6; the waterline corner and
the panel-polygon geometry dominate), so the default result is the Richardson
extrapolation :math:`f=2f_{2N}-f_N` of two panellings of the same section.
The panel count :math:`N` is chosen from a pilot pair: at the pilot count
:math:`N_0` and :math:`2N_0` the coefficients are computed at up to three
probe frequencies of the request, and the error of the extrapolated value at
:math:`N` is estimated as :math:`E(N)=\\max|2f_{2N_0}-f_{N_0}-f_{4N_0}^{*}|`
scaled by :math:`(N_0/N)^2`, where :math:`f^{*}` is the extrapolated value
at the next level (see :func:`choose_panel_count`). ``panels=<int>`` fixes
:math:`N`, ``richardson=False`` returns the plain :math:`f_N`.

**Speed.** Everything that does not depend on frequency (geometry, the
Rankine logarithms, the logarithms of the Green-function arguments, the
branch sides and panel splits) is computed once per panelling; per
frequency the work is one :func:`sections.green.g_fast` per (field point,
node) pair, separable exponentials, the assembly and two complex LU
factorisations, all in numba.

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

from .dataset import DOFS, radiation_dataset
from .errors import InvalidSectionError
from .geometry import Section
from .green import TWO_PI, fast_table, g_fast, rankine_panel_integrals
from .radiation import register, validate_omega

#: Default relative tolerance of the coefficients (normalised, see :func:`choose_panel_count`).
DEFAULT_TOLERANCE = 2e-3
#: Pilot panel count of the automatic choice.
PILOT_PANELS = 16
#: Bounds of the automatic panel count per half-section.
MIN_PANELS = 16
MAX_PANELS = 160
#: Growth ratio of the lid panels away from the waterline corner.
LID_GROWTH = 1.5


class FrankInputError(ValueError):
    """Invalid option of the Frank route (panel count, clustering, tolerance...)."""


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
        n_pan = nb + nl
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
        W = (pf.imag[:, None] + all_nodes.imag[None, :]) - 1j * X
        on_cut = X == 0.0
        W = np.where(on_cut, W.real + 0j, W)     # +0.0 imaginary part: upper side of the cut
        with np.errstate(divide="ignore"):
            LW = np.log(W)
        self.W = np.ascontiguousarray(W)
        self.LW = np.ascontiguousarray(LW)
        self.on_cut = np.ascontiguousarray(on_cut)
        side, splits = _sides_and_splits(pf, all_nodes, self.pa_idx, self.pb_idx)
        self.side = side
        self.splits = splits
        self.RP, self.RD = _rankine(pf, self.normals, all_nodes, self.pa_idx, self.pb_idx, nb, nl)
        self.n_over_2pi = None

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


def _sides_and_splits(pf, all_nodes, pa_idx, pb_idx):
    n_f = pf.size
    n_pan = pa_idx.shape[1]
    side = np.zeros((n_f, 2, n_pan), dtype=np.int8)
    split_list = []
    for m in range(2):
        ya = all_nodes[pa_idx[m]].real
        yb = all_nodes[pb_idx[m]].real
        za = all_nodes[pa_idx[m]].imag
        zb = all_nodes[pb_idx[m]].imag
        for i in range(n_f):
            y = pf[i].real
            xa = y - ya
            xb = y - yb
            straddle = xa * xb < 0.0
            xm = y - 0.5 * (ya + yb)
            s = np.where(xm < 0.0, -1, 1).astype(np.int8)
            s[straddle] = 0
            side[i, m] = s
            for j in np.nonzero(straddle)[0]:
                t = (y - ya[j]) / (yb[j] - ya[j])
                zs = za[j] + t * (zb[j] - za[j])
                first = 1 if xa[j] > 0 else -1
                split_list.append((i, m, j, pf[i].imag + zs, first))
    n_s = len(split_list)
    splits = {
        "i": np.array([s[0] for s in split_list], dtype=np.int64).reshape(n_s),
        "m": np.array([s[1] for s in split_list], dtype=np.int64).reshape(n_s),
        "j": np.array([s[2] for s in split_list], dtype=np.int64).reshape(n_s),
        "w": np.array([min(s[3], 0.0) for s in split_list], dtype=float).reshape(n_s),
        "first": np.array([s[4] for s in split_list], dtype=np.int64).reshape(n_s),
    }
    # start offsets per field point (splits are generated field point by field point per m)
    order = np.lexsort((splits["j"], splits["m"], splits["i"]))
    for k in splits:
        splits[k] = np.ascontiguousarray(splits[k][order])
    start = np.searchsorted(splits["i"], np.arange(n_f + 1))
    splits["start"] = start.astype(np.int64)
    return side, splits


@numba.njit(cache=True)
def _rankine(pf, normals, all_nodes, pa_idx, pb_idx, nb, nl):
    # RP[i, m, j] = int ln r - int ln r1 over panel j (m = 0) or its mirror (m = 1);
    # RD the normal derivative at body field points. Zero for lid rows and lid columns:
    # on z = 0, r = r1 exactly.
    n_f = pf.size
    n_pan = pa_idx.shape[1]
    RP = np.zeros((n_f, 2, n_pan))
    RD = np.zeros((n_f, 2, n_pan))
    for i in range(nb):
        p = pf[i]
        nc = normals[i]
        for m in range(2):
            for j in range(nb):
                pa = all_nodes[pa_idx[m, j]]
                pb = all_nodes[pb_idx[m, j]]
                r_pot, r_der = rankine_panel_integrals(p, nc, pa, pb, m == 0 and j == i)
                i_pot, i_der = rankine_panel_integrals(p, nc, pa.conjugate(), pb.conjugate(), False)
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


def panelling(section, n_panels, *, lid=True, waterline_clustering=1.0, bilge_clustering=1.0,
              interpolation="auto", lid_max_width=None) -> Panelling:
    """Panel a half-section (and its interior lid) for the Frank method.

    Parameters
    ----------
    section : Section
        Half-section offsets.
    n_panels : int
        Number of body panels on the half-section (>= 4). The resampling keeps
        corners, so the count can differ by one or two.
    lid : bool
        Add interior lid panels for irregular-frequency removal (THEORY §4.8).
    waterline_clustering, bilge_clustering : float
        Clustering factors of :meth:`Section.resample` (>= 0).
    interpolation : {"auto", "pchip", "linear"}
        ``"auto"``: PCHIP between corners when the offsets have at least 5
        points, falling back to linear if the PCHIP curve is not a valid
        section; ``"linear"`` keeps the given polygon.
    lid_max_width : float, optional
        Largest lid panel width [m]; default twice the mean body panel length.

    Returns
    -------
    Panelling
    """
    if not isinstance(section, Section):
        raise TypeError(f"frank: section must be a sections.Section, got {type(section).__name__}")
    if int(n_panels) != n_panels or n_panels < 4:
        raise FrankInputError(f"frank: panels must be an integer >= 4, got {n_panels!r}")
    for name, v in (("waterline_clustering", waterline_clustering), ("bilge_clustering", bilge_clustering)):
        if not (np.isfinite(v) and v >= 0):
            raise FrankInputError(f"frank: {name} must be finite and >= 0, got {v!r}")
    if interpolation not in ("auto", "pchip", "linear"):
        raise FrankInputError(f"frank: interpolation must be 'auto', 'pchip' or 'linear', got {interpolation!r}")
    n_panels = int(n_panels)
    kw = dict(waterline_clustering=waterline_clustering, bilge_clustering=bilge_clustering)
    if interpolation == "linear" or (interpolation == "auto" and section.n_points < 5):
        sec = section.resample(n_panels + 1, interpolation="linear", **kw)
    else:
        try:
            sec = section.resample(n_panels + 1, interpolation="pchip", **kw)
        except InvalidSectionError:
            if interpolation == "pchip":
                raise
            sec = section.resample(n_panels + 1, interpolation="linear", **kw)
    body = sec.y + 1j * sec.z
    nb = body.size - 1
    if lid:
        seg = np.abs(np.diff(body))
        first = min(seg[-1], 0.5 * sec.half_breadth)
        wmax = lid_max_width if lid_max_width is not None else 2.0 * seg.mean()
        wmax = max(wmax, first)
        ly = _lid_nodes(sec.half_breadth, first, wmax)
        nodes = np.concatenate([body, ly[1:] + 0j])
        nl = ly.size - 1
    else:
        nodes = body
        nl = 0
    return Panelling(sec, nodes, nb, nl)


# =============================================================================================
# Per-frequency kernel
# =============================================================================================
@numba.njit(cache=True)
def _node_values(K, pf, all_nodes, W, LW, centres, coef, series, asym):
    """g, g + ln u and e^u for every (field point, node) pair at wave number K."""
    n_f = pf.size
    n_nodes = all_nodes.size
    lnK = math.log(K)
    Fq = np.empty(n_nodes, dtype=np.complex128)
    for k in range(n_nodes):
        Fq[k] = np.exp(1j * K * all_nodes[k].conjugate())
    gk = np.empty((n_f, n_nodes), dtype=np.complex128)
    gpk = np.empty((n_f, n_nodes), dtype=np.complex128)
    ek = np.empty((n_f, n_nodes), dtype=np.complex128)
    for i in range(n_f):
        Ei = np.exp(-1j * K * pf[i])
        for k in range(n_nodes):
            eu = Ei * Fq[k]
            g, gp = g_fast(K * W[i, k], lnK + LW[i, k], eu, centres, coef, series, asym)
            gk[i, k] = g
            gpk[i, k] = gp
            ek[i, k] = eu
    return gk, gpk, ek


@numba.njit(cache=True)
def _influence(K, pf, normals, all_nodes, pa_idx, pb_idx, dirs, W, LW, on_cut, side,
               s_i, s_m, s_j, s_w, s_first, s_start, RP, RD, nb, centres, coef, series, asym):
    """P[i, m, j] = int G over panel j (m=0) or its mirror (m=1) at field point i; D its
    normal derivative (body field points only). Without the 1/(2 pi)."""
    n_f = pf.size
    n_pan = pa_idx.shape[1]
    n_nodes = all_nodes.size
    P = np.empty((n_f, 2, n_pan), dtype=np.complex128)
    D = np.zeros((nb, 2, n_pan), dtype=np.complex128)
    lnK = math.log(K)
    gk, gpk, ek = _node_values(K, pf, all_nodes, W, LW, centres, coef, series, asym)
    inv_eb = np.empty((2, n_pan), dtype=np.complex128)
    inv_ieb = np.empty((2, n_pan), dtype=np.complex128)
    for m in range(2):
        for j in range(n_pan):
            eb = dirs[m, j].conjugate()
            inv_eb[m, j] = 1.0 / eb
            inv_ieb[m, j] = 1.0 / (1j * K * eb)
    for i in range(n_f):
        Ei = np.exp(-1j * K * pf[i])
        nc = normals[i]
        body = i < nb
        for m in range(2):
            for j in range(n_pan):
                sd = side[i, m, j]
                if sd == 0:
                    P[i, m, j] = RP[i, m, j]
                    continue
                a = pa_idx[m, j]
                b = pb_idx[m, j]
                ga = gk[i, a]
                gb = gk[i, b]
                la = gpk[i, a]
                lb = gpk[i, b]
                if sd > 0:
                    if on_cut[i, a]:
                        ga = ga.conjugate()
                        la = la.conjugate()
                    if on_cut[i, b]:
                        gb = gb.conjugate()
                        lb = lb.conjugate()
                de = ek[i, b] - ek[i, a]
                pot = RP[i, m, j] - 2.0 * ((lb - la) * inv_ieb[m, j]).real
                Z = de * inv_eb[m, j]
                if sd > 0:
                    pot += TWO_PI / K * Z
                else:
                    pot -= TWO_PI / K * Z.conjugate()
                P[i, m, j] = pot
                if body:
                    der = RD[i, m, j] + 2.0 * (nc * (gb - ga) * inv_eb[m, j]).real
                    if sd > 0:
                        der += -TWO_PI * 1j * nc * Z
                    else:
                        der += -TWO_PI * 1j * (nc * Z).conjugate()
                    D[i, m, j] = der
        # panels split at the field point's abscissa
        for s in range(s_start[i], s_start[i + 1]):
            m = s_m[s]
            j = s_j[s]
            a = pa_idx[m, j]
            b = pb_idx[m, j]
            ws = s_w[s]
            us = K * ws
            if ws == 0.0:
                gs_up = complex(0.0, 0.0)
                gps_up = complex(-0.5772156649015329, 0.0)
                es = complex(1.0, 0.0)
            else:
                es = complex(math.exp(us), 0.0)
                gs_up, gps_up = g_fast(complex(us, 0.0), complex(lnK + math.log(-ws), math.pi), es,
                                       centres, coef, series, asym)
            pot = complex(RP[i, m, j], 0.0)
            der = complex(RD[i, m, j], 0.0) if body else complex(0.0, 0.0)
            for part in range(2):
                if part == 0:
                    sd = s_first[s]
                    k0 = a
                    ga = gk[i, a]
                    la = gpk[i, a]
                    ea = ek[i, a]
                    g1 = gs_up
                    l1 = gps_up
                    if sd > 0:
                        g1 = g1.conjugate()
                        l1 = l1.conjugate()
                        if on_cut[i, k0]:
                            ga = ga.conjugate()
                            la = la.conjugate()
                    gA, lA, eA, gB, lB, eB = ga, la, ea, g1, l1, es
                else:
                    sd = -s_first[s]
                    k0 = b
                    gb = gk[i, b]
                    lb = gpk[i, b]
                    eb_ = ek[i, b]
                    g1 = gs_up
                    l1 = gps_up
                    if sd > 0:
                        g1 = g1.conjugate()
                        l1 = l1.conjugate()
                        if on_cut[i, k0]:
                            gb = gb.conjugate()
                            lb = lb.conjugate()
                    gA, lA, eA, gB, lB, eB = g1, l1, es, gb, lb, eb_
                pot += -2.0 * ((lB - lA) * inv_ieb[m, j]).real
                Z = (eB - eA) * inv_eb[m, j]
                if sd > 0:
                    pot += TWO_PI / K * Z
                else:
                    pot -= TWO_PI / K * Z.conjugate()
                if body:
                    der += 2.0 * (nc * (gB - gA) * inv_eb[m, j]).real
                    if sd > 0:
                        der += -TWO_PI * 1j * nc * Z
                    else:
                        der += -TWO_PI * 1j * (nc * Z).conjugate()
            P[i, m, j] = pot
            if body:
                D[i, m, j] = der
    return P, D


@numba.njit(cache=True)
def _solve_frequency(K, pf, normals, lengths, all_nodes, pa_idx, pb_idx, dirs, W, LW, on_cut, side,
                     s_i, s_m, s_j, s_w, s_first, s_start, RP, RD, nb, nl,
                     centres, coef, series, asym, want_sv):
    """One frequency: radiation (heave; sway, roll) and diffraction of the beam-sea wave.

    Returns (Z[3,3] = -2 sum phi_k n_j L, i.e. (a - i b/omega)/rho; farfield[3] = sum gamma L e^{iK conj p}
    over the whole contour; phi[3, nb] per unit velocity; fk[3], fd[3], fh[3] per unit
    rho g zeta; sv[2] minimum singular values (sym, anti) or nan).
    Dof order 0 = sway, 1 = heave, 2 = roll (dataset order)."""
    n_pan = nb + nl
    P, D = _influence(K, pf, normals, all_nodes, pa_idx, pb_idx, dirs, W, LW, on_cut, side,
                      s_i, s_m, s_j, s_w, s_first, s_start, RP, RD, nb, centres, coef, series, asym)
    inv2pi = 1.0 / TWO_PI
    MS = np.empty((n_pan, n_pan), dtype=np.complex128)
    MA = np.empty((n_pan, n_pan), dtype=np.complex128)
    for i in range(nb):
        for j in range(n_pan):
            MS[i, j] = (D[i, 0, j] + D[i, 1, j]) * inv2pi
            MA[i, j] = (D[i, 0, j] - D[i, 1, j]) * inv2pi
    for i in range(nb, n_pan):
        for j in range(n_pan):
            MS[i, j] = -K * (P[i, 0, j] + P[i, 1, j]) * inv2pi
            MA[i, j] = -K * (P[i, 0, j] - P[i, 1, j]) * inv2pi
        MS[i, i] += 1.0
        MA[i, i] += 1.0
    # right-hand sides: sym [n3, -dn phi_I sym], anti [n2, n4, -dn phi_I anti]
    RS = np.zeros((n_pan, 2), dtype=np.complex128)
    RA = np.zeros((n_pan, 3), dtype=np.complex128)
    dS = np.empty(nb, dtype=np.complex128)
    dA = np.empty(nb, dtype=np.complex128)
    n2 = np.empty(nb)
    n3 = np.empty(nb)
    n4 = np.empty(nb)
    for i in range(nb):
        y = pf[i].real
        z = pf[i].imag
        n2[i] = normals[i].real
        n3[i] = normals[i].imag
        n4[i] = y * n3[i] - z * n2[i]
        ez = math.exp(K * z)
        c = math.cos(K * y)
        s = math.sin(K * y)
        dS[i] = K * ez * (n3[i] * c - n2[i] * s)
        dA[i] = -1j * K * ez * (n2[i] * c + n3[i] * s)
        RS[i, 0] = n3[i]
        RS[i, 1] = -dS[i]
        RA[i, 0] = n2[i]
        RA[i, 1] = n4[i]
        RA[i, 2] = -dA[i]
    sv = np.full(2, np.nan)
    if want_sv:
        sv[0] = np.linalg.svd(MS)[1].min()
        sv[1] = np.linalg.svd(MA)[1].min()
    GS = np.linalg.solve(MS, RS)
    GA = np.linalg.solve(MA, RA)
    # potentials on the body
    phiS = np.zeros((nb, 2), dtype=np.complex128)
    phiA = np.zeros((nb, 3), dtype=np.complex128)
    for i in range(nb):
        for j in range(n_pan):
            ps = (P[i, 0, j] + P[i, 1, j]) * inv2pi
            pa = (P[i, 0, j] - P[i, 1, j]) * inv2pi
            for c in range(2):
                phiS[i, c] += ps * GS[j, c]
            for c in range(3):
                phiA[i, c] += pa * GA[j, c]
    phi = np.empty((3, nb), dtype=np.complex128)
    for i in range(nb):
        phi[0, i] = phiA[i, 0]
        phi[1, i] = phiS[i, 0]
        phi[2, i] = phiA[i, 1]
    Z = np.zeros((3, 3), dtype=np.complex128)
    nj = (n2, n3, n4)
    for i in range(nb):
        L = lengths[i]
        # heave
        Z[1, 1] += -2.0 * phi[1, i] * n3[i] * L
        for jj in (0, 2):
            for kk in (0, 2):
                Z[jj, kk] += -2.0 * phi[kk, i] * nj[jj][i] * L
    # far field: sum over the whole contour (body + lid, both halves) of gamma int e^{iK conj p'}
    farfield = np.zeros(3, dtype=np.complex128)
    for j in range(n_pan):
        qa = all_nodes[pa_idx[0, j]]
        qb = all_nodes[pb_idx[0, j]]
        eb = dirs[0, j].conjugate()
        I = (np.exp(1j * K * qb.conjugate()) - np.exp(1j * K * qa.conjugate())) / (1j * K * eb)
        sym = 2.0 * I.real
        anti = 2j * I.imag
        farfield[1] += GS[j, 0] * sym
        farfield[0] += GA[j, 0] * anti
        farfield[2] += GA[j, 1] * anti
    # excitation per unit rho g zeta_a
    fk = np.zeros(3, dtype=np.complex128)
    fd = np.zeros(3, dtype=np.complex128)
    fh = np.zeros(3, dtype=np.complex128)
    for i in range(nb):
        L = lengths[i]
        y = pf[i].real
        z = pf[i].imag
        ez = math.exp(K * z)
        symI = ez * math.cos(K * y)
        antiI = -1j * ez * math.sin(K * y)
        fk[1] += -2.0 * symI * n3[i] * L
        fk[0] += -2.0 * antiI * n2[i] * L
        fk[2] += -2.0 * antiI * n4[i] * L
        fd[1] += -2.0 * phiS[i, 1] * n3[i] * L
        fd[0] += -2.0 * phiA[i, 2] * n2[i] * L
        fd[2] += -2.0 * phiA[i, 2] * n4[i] * L
        fh[1] += 2.0 * phi[1, i] * dS[i] * L
        fh[0] += 2.0 * phi[0, i] * dA[i] * L
        fh[2] += 2.0 * phi[2, i] * dA[i] * L
    return Z, farfield, phi, fk, fd, fh, sv


@numba.njit(cache=True)
def _solve_all(Ks, pf, normals, lengths, all_nodes, pa_idx, pb_idx, dirs, W, LW, on_cut, side,
               s_i, s_m, s_j, s_w, s_first, s_start, RP, RD, nb, nl,
               centres, coef, series, asym, want_sv, want_phi):
    n = Ks.size
    Zs = np.empty((n, 3, 3), dtype=np.complex128)
    ffs = np.empty((n, 3), dtype=np.complex128)
    fks = np.empty((n, 3), dtype=np.complex128)
    fds = np.empty((n, 3), dtype=np.complex128)
    fhs = np.empty((n, 3), dtype=np.complex128)
    svs = np.empty((n, 2))
    phis = np.zeros((n if want_phi else 0, 3, nb), dtype=np.complex128)
    for q in range(n):
        Z, ff, phi, fk, fd, fh, sv = _solve_frequency(
            Ks[q], pf, normals, lengths, all_nodes, pa_idx, pb_idx, dirs, W, LW, on_cut, side,
            s_i, s_m, s_j, s_w, s_first, s_start, RP, RD, nb, nl, centres, coef, series, asym, want_sv)
        Zs[q] = Z
        ffs[q] = ff
        fks[q] = fk
        fds[q] = fd
        fhs[q] = fh
        svs[q] = sv
        if want_phi:
            phis[q] = phi
    return Zs, ffs, fks, fds, fhs, svs, phis


@numba.njit(cache=True)
def _infinite_frequency(pf, normals, lengths, RP, RD, nb):
    """K -> infinity: G = ln(r/r1) (Phi = 0 on z = 0), body panels only. Returns Z (real) / rho."""
    MS = np.empty((nb, nb))
    MA = np.empty((nb, nb))
    inv2pi = 1.0 / TWO_PI
    for i in range(nb):
        for j in range(nb):
            MS[i, j] = (RD[i, 0, j] + RD[i, 1, j]) * inv2pi
            MA[i, j] = (RD[i, 0, j] - RD[i, 1, j]) * inv2pi
    n2 = np.empty(nb)
    n3 = np.empty(nb)
    n4 = np.empty(nb)
    for i in range(nb):
        n2[i] = normals[i].real
        n3[i] = normals[i].imag
        n4[i] = pf[i].real * n3[i] - pf[i].imag * n2[i]
    RS = np.empty((nb, 1))
    RA = np.empty((nb, 2))
    RS[:, 0] = n3
    RA[:, 0] = n2
    RA[:, 1] = n4
    GS = np.linalg.solve(MS, RS)
    GA = np.linalg.solve(MA, RA)
    phi = np.zeros((3, nb))
    for i in range(nb):
        for j in range(nb):
            phi[1, i] += (RP[i, 0, j] + RP[i, 1, j]) * inv2pi * GS[j, 0]
            pa = (RP[i, 0, j] - RP[i, 1, j]) * inv2pi
            phi[0, i] += pa * GA[j, 0]
            phi[2, i] += pa * GA[j, 1]
    Z = np.zeros((3, 3))
    for i in range(nb):
        L = lengths[i]
        Z[1, 1] += -2.0 * phi[1, i] * n3[i] * L
        for jj in (0, 2):
            nj = n2[i] if jj == 0 else n4[i]
            for kk in (0, 2):
                Z[jj, kk] += -2.0 * phi[kk, i] * nj * L
    return Z


# =============================================================================================
# Python-level solves
# =============================================================================================
def _kernel_args(pm: Panelling):
    sp = pm.splits
    return (pm.midpoints, pm.normals, pm.lengths, pm.all_nodes, pm.pa_idx, pm.pb_idx, pm.dirs,
            pm.W, pm.LW, pm.on_cut, pm.side, sp["i"], sp["m"], sp["j"], sp["w"], sp["first"],
            sp["start"], pm.RP, pm.RD, pm.n_body, pm.n_lid) + fast_table()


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
        unit :math:`\\rho g\\zeta_a` [m, and m² for roll].
    sv : ndarray (n, 2)
        Minimum singular values of the symmetric / antisymmetric matrices (nan if not requested).
    phi : ndarray (n, 3, n_body) complex
        Radiation potentials per unit velocity on the body panels (if requested).
    Z_inf : ndarray (3, 3)
        Infinite-frequency :math:`a_{jk}/\\rho`.
    """

    def __init__(self, pm, K, Z, farfield, fk, fd, fh, sv, phi, Z_inf):
        self.panelling = pm
        self.K = K
        self.Z = Z
        self.farfield = farfield
        self.fk = fk
        self.fd = fd
        self.fh = fh
        self.sv = sv
        self.phi = phi
        self.Z_inf = Z_inf

    @property
    def wave_amplitude_ratio(self):
        """:math:`\\bar A_k=K|\\sum\\gamma\\int e^{iK\\bar p'}|` (THEORY §4.6), shape (n, 3)."""
        return self.K[:, None] * np.abs(self.farfield)


def solve_panelling(pm: Panelling, K, *, singular_values=False, potentials=False) -> FrankSolution:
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

    Returns
    -------
    FrankSolution
    """
    K = np.ascontiguousarray(np.atleast_1d(np.asarray(K, dtype=float)))
    out = _solve_all(K, *_kernel_args(pm), bool(singular_values), bool(potentials))
    Z_inf = _infinite_frequency(pm.midpoints, pm.normals, pm.lengths, pm.RP, pm.RD, pm.n_body)
    return FrankSolution(pm, K, *out, Z_inf)
