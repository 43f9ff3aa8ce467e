"""The numba kernels of the Frank panel method: Rankine parts, node values, assembly, per-frequency solve.

docs/theory.md §4.3–4.6, A.2. Everything that does not depend on frequency (geometry, the Rankine
logarithms of :func:`_rankine`, the logarithms of the Green-function arguments, the branch sides,
the panel splits and the logarithms at the split points) is computed once per panelling
(:class:`sections.frank.panels.Panelling`); the split real/imaginary copies, side and cut signs
and the work arrays once per batch of frequencies (:func:`_solve_all`). Per frequency the work is
one tabulated :math:`g(u)` per (field point, node) pair (:func:`sections.green.g_table_row`), the
node and field-point exponentials (separable :math:`e^{u}=e^{-iKp}e^{iK\bar q}`, the mirror nodes by
conjugation), the assembly of the *real parts* of the panel and mirror-panel integrals into the
symmetric / antisymmetric systems, and per symmetry class requested one real LU solve with
Sherman–Morrison (:func:`sections.frank._linalg._rank_one_solve`): the imaginary parts of the system
and potential matrices are exactly rank one (docs/theory.md §4.1).

The kernel's work arrays are rows of a few 3-D blocks (every distinct ``np.zeros`` signature costs
compile time); the row of every quantity in its block is a named module-level constant below
(numba freezes them as compile-time constants). :func:`_solve_all` is long on purpose: every
numba function re-optimises the code of all its callees, so a shallow call tree compiles faster.
"""
from __future__ import annotations

import math

import numba
import numpy as np

from ..green import TABLE_LOG_RANGE, TWO_PI, fast_table, g_fast, g_table_row
from ..special import EULER_GAMMA
from ._linalg import _RESIDUAL_TOLERANCE, _rank_one_solve, _rdot2

#: Bits of the ``classes`` argument of the kernel: symmetric class (heave), antisymmetric class
#: (sway, roll), beam-sea diffraction (the diffraction columns of the classes solved).
CLASS_SYMMETRIC = 1
CLASS_ANTISYMMETRIC = 2
CLASS_DIFFRACTION = 4
CLASS_ALL = 7


# Rows of the work blocks shared by _solve_all and _node_values (first row of a group of rows).
#: node_w (4, n_f, n_nodes): w = Re/Im of the Green-function argument, ln w, per (field point, node).
NW_WR, NW_WI, NW_LWR, NW_LWI = 0, 1, 2, 3
#: lw_range (2, n_f): row minima / maxima of Re ln w.
LW_LO, LW_HI = 0, 1
#: node_work (6, n_f, n_nodes): g, g + ln u and e^u, split real / imaginary.
NODE_GR, NODE_GI, NODE_GPR, NODE_GPI, NODE_ER, NODE_EI = 0, 1, 2, 3, 4, 5
#: exponentials (2, n_nodes): e^{iK conj q} at the nodes, e^{-iK p} at the field points.
EXP_NODES, EXP_FIELD = 0, 1
#: scratch (2, ...): g_table_row's real / imaginary scratch rows.
SCRATCH_R, SCRATCH_I = 0, 1
#: inv_dirs (4, n_pan): 1 / conj(e) per half (m = 0, 1), real rows then imaginary rows.
INV_RE, INV_IM = 0, 2
#: rows (N_ROWS, n_pan): 1 / (iK conj e) (2 + 2 rows), the rank-one factors u, v of the two classes,
#: the real right-hand sides (symmetric 2, antisymmetric 3), the source strengths (split real /
#: imaginary) and the solver work Y, AY (4 rows each).
ROW_IIR, ROW_III = 0, 2
ROW_US, ROW_VS, ROW_UA, ROW_VA = 4, 5, 6, 7
ROW_RS, ROW_RA = 8, 10
ROW_XSR, ROW_XSI, ROW_XAR, ROW_XAI = 13, 15, 17, 20
ROW_Y, ROW_AY = 23, 27
N_ROWS = 31
#: body_rows (N_BODY_ROWS, nb): potentials of the five class columns (real, imaginary) and the
#: rank-one factors uPS, uPA of the imaginary parts of the potential matrices.
BODY_PHR, BODY_PHI, BODY_UPS, BODY_UPA = 0, 5, 10, 11
N_BODY_ROWS = 12
#: split_work (N_SPLIT_ROWS, n_s): g, g + ln u, e^u at the split points; zeros (Im w), pi (Im ln w).
SPLIT_GR, SPLIT_GI, SPLIT_GPR, SPLIT_GPI, SPLIT_ES, SPLIT_ZERO, SPLIT_PI = 0, 1, 2, 3, 4, 5, 6
N_SPLIT_ROWS = 7
#: buf (n_f, 4, n_pan): real parts of P over panel j (row BUF_P + m) and of D (row BUF_D + m).
BUF_P, BUF_D = 0, 2
#: square (3, n_pan, n_pan): the real symmetric / antisymmetric system matrices, the LU work.
SQ_AS, SQ_AA, SQ_LU = 0, 1, 2
#: The five class columns of the body potentials (output ``body_pot``, rows of BODY_PHR / BODY_PHI).
COL_HEAVE, COL_DIFFRACTION_S, COL_SWAY, COL_ROLL, COL_DIFFRACTION_A = 0, 1, 2, 3, 4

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
#   specialisation and copy their arguments; LAPACK is called by symbol (sections.frank._linalg);
# * compile time (a cold start is mostly numba compiling _solve_all): every distinct np.zeros
#   signature, every numba function and every call site of a large callee is compiled (and
#   optimised by LLVM) separately, so the work arrays are rows of float / complex 3-D blocks, the
#   integer ones come from the caller (_kernel_args), g_table_row and g_fast have one call site
#   each, and calls stay under 30 arguments (past that Python passes them as one *args tuple).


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
    Wr = node_w[NW_WR]
    Wi = node_w[NW_WI]
    LWr = node_w[NW_LWR]
    LWi = node_w[NW_LWI]
    lw_lo = lw_range[LW_LO]
    lw_hi = lw_range[LW_HI]
    gr = node_work[NODE_GR]
    gi = node_work[NODE_GI]
    gpr = node_work[NODE_GPR]
    gpi = node_work[NODE_GPI]
    er = node_work[NODE_ER]
    ei = node_work[NODE_EI]
    dr = scratch[SCRATCH_R]
    di = scratch[SCRATCH_I]
    Fq = exponentials[EXP_NODES]
    Ei = exponentials[EXP_FIELD]
    ivr = inv_dirs[INV_RE:INV_RE + 2]
    ivi = inv_dirs[INV_IM:INV_IM + 2]
    uS = rows[ROW_US]
    vS = rows[ROW_VS]
    uA = rows[ROW_UA]
    vA = rows[ROW_VA]
    uPS = body_rows[BODY_UPS]
    uPA = body_rows[BODY_UPA]
    sgr = split_work[SPLIT_GR]
    sgi = split_work[SPLIT_GI]
    sgpr = split_work[SPLIT_GPR]
    sgpi = split_work[SPLIT_GPI]
    ses = split_work[SPLIT_ES]
    s_zero = split_work[SPLIT_ZERO]
    s_pi = split_work[SPLIT_PI]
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
            sgpr[k] = -EULER_GAMMA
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
    _node_values). The entries of panels split at the field point's abscissa (side 0) are
    garbage here (see _split_entry). All rows in one call: a call per row with these many array
    arguments costs more than the row itself."""
    for i in range(normals.size):
        _assemble_one(i, K, normals[i], i < nb, n_pan, nh, er, ei, gr, gi, gpr, gpi, ivr, ivi, iir, iii,
                      sgn, ca, cb, RP, RD, buf[i])


@numba.njit(cache=True)
def _assemble_one(i, K, nc, body, n_pan, nh, er, ei, gr, gi, gpr, gpi, ivr, ivi, iir, iii, sgn, ca, cb,
                  RP, RD, buf):
    # one row of _assemble (LLVM inlines it there)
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
        pr_ = buf[BUF_P + m]
        dr_ = buf[BUF_D + m]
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
    Wr = node_w[NW_WR]
    Wi = node_w[NW_WI]
    LWr = node_w[NW_LWR]
    LWi = node_w[NW_LWI]
    lw_range = np.zeros((1, 2, n_f))[0]
    lw_lo = lw_range[LW_LO]                # row minima and maxima of Re ln w
    lw_hi = lw_range[LW_HI]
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
    ivr = inv_dirs[INV_RE:INV_RE + 2]      # 1 / conj(e) per half
    ivi = inv_dirs[INV_IM:INV_IM + 2]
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
    gr = node_work[NODE_GR]                # g, g + ln u, e^u at (field point, node)
    gi = node_work[NODE_GI]
    gpr = node_work[NODE_GPR]
    gpi = node_work[NODE_GPI]
    er = node_work[NODE_ER]
    ei = node_work[NODE_EI]
    complex_lu = np.zeros((1, n_pan + 3, n_pan), np.complex128)[0]
    Mc = complex_lu[:n_pan]                # the last-resort complex LU: matrix and right-hand sides
    Bc = complex_lu[n_pan:]
    exponentials = np.zeros((1, 2, n_nodes), np.complex128)[0]
    Ei = exponentials[EXP_FIELD]           # e^{-iK p} at the field points (n_f < n_nodes)
    scratch = np.zeros((1, 2, max(n_nodes, n_s)))[0]       # g_table_row's scratch (with cell)
    rows = np.zeros((1, N_ROWS, n_pan))[0]
    iir = rows[ROW_IIR:ROW_IIR + 2]
    iii = rows[ROW_III:ROW_III + 2]
    uS = rows[ROW_US]                        # imaginary parts of the system matrices: uS vS^T, uA vA^T
    vS = rows[ROW_VS]
    uA = rows[ROW_UA]
    vA = rows[ROW_VA]
    RS = rows[ROW_RS:ROW_RS + 2]           # real right-hand sides, one per row (lid rows 0)
    RA = rows[ROW_RA:ROW_RA + 3]
    XSr = rows[ROW_XSR:ROW_XSR + 2]        # source strengths, split real / imaginary
    XSi = rows[ROW_XSI:ROW_XSI + 2]
    XAr = rows[ROW_XAR:ROW_XAR + 3]
    XAi = rows[ROW_XAI:ROW_XAI + 3]
    Y = rows[ROW_Y:ROW_Y + 4]              # solver work
    AY = rows[ROW_AY:ROW_AY + 4]
    # split-point values per frequency (_node_values), and the constant rows Im w = 0, Im ln w = pi
    split_work = np.zeros((1, N_SPLIT_ROWS, n_s))[0]
    sgr = split_work[SPLIT_GR]
    sgi = split_work[SPLIT_GI]
    sgpr = split_work[SPLIT_GPR]
    sgpi = split_work[SPLIT_GPI]
    ses = split_work[SPLIT_ES]
    for s in range(n_s):
        split_work[SPLIT_PI, s] = math.pi   # Im ln w at the split points (row SPLIT_ZERO: Im w = 0)
    buf = np.zeros((n_f, 4, n_pan))
    square = np.zeros((3, n_pan, n_pan))
    AS = square[SQ_AS]                     # real parts of the system matrices, row by row
    AA = square[SQ_AA]
    LU = square[SQ_LU]
    pot_matrices = np.zeros((2, nb, n_pan))
    PSr = pot_matrices[0]                  # real parts of the potential matrices (symmetric, antisymmetric)
    PAr = pot_matrices[1]
    body_rows = np.zeros((1, N_BODY_ROWS, nb))[0]
    phr = body_rows[BODY_PHR:BODY_PHR + 5]
    phi_ = body_rows[BODY_PHI:BODY_PHI + 5]
    uPS = body_rows[BODY_UPS]              # imaginary parts of the potential matrices: uPS vS^T, uPA vA^T
    uPA = body_rows[BODY_UPA]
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
                bi[BUF_P + m, j] = pot
                if body:
                    bi[BUF_D + m, j] = der
            # row i of the symmetric / antisymmetric system matrices (t = 0, 1) and, on body rows, of
            # the potential matrices (t = 2, 3): one call site of _combine (each is a copy to compile).
            # Lid rows: gamma_i - K sum_j P_ij gamma_j = 0.
            for t in range(4):
                sym = t % 2 == 0
                if not (do_s if sym else do_a) or (t >= 2 and not body):
                    continue
                if t < 2:
                    dst = AS[i] if sym else AA[i]
                    src = BUF_D if body else BUF_P     # D rows on the body, P rows on the lid
                    scale = 1.0 if body else -K
                else:
                    dst = PSr[i] if sym else PAr[i]
                    src = BUF_P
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
            Z[1, 1] += -2.0 * pot[COL_HEAVE, i] * n3[i] * L
            Z[0, 0] += -2.0 * pot[COL_SWAY, i] * n2[i] * L
            Z[0, 2] += -2.0 * pot[COL_ROLL, i] * n2[i] * L
            Z[2, 0] += -2.0 * pot[COL_SWAY, i] * n4[i] * L
            Z[2, 2] += -2.0 * pot[COL_ROLL, i] * n4[i] * L
        src = source_out[q]
        for j in range(n_pan):
            src[0, j] = complex(XSr[0, j], XSi[0, j])
            src[1, j] = complex(XAr[0, j], XAi[0, j])
            src[2, j] = complex(XAr[1, j], XAi[1, j])
    return Zs, Ms, body_pot, source_out, paths


#: LAPACK's "T" (transposed solve), for the kernel.
_TRANS = np.array([ord("T")], dtype=np.uint8)


def _kernel_args(pm):
    # the integer work arrays of the kernel are made here (in numba every dtype is a signature to compile)
    sp = pm.splits
    cell = np.zeros(max(pm.all_nodes.size, sp["w"].size), dtype=np.uint64)
    lapack_ints = np.zeros(pm.n_panels + 4, dtype=np.int32)
    return (pm.midpoints, pm.normals, pm.lengths, pm.all_nodes, pm.pa_idx, pm.pb_idx, pm.dirs,
            pm.W, pm.LW, pm.on_cut, pm.side, sp["lw"], sp["m"], sp["j"], sp["w"], sp["first"],
            sp["start"], pm.RP, pm.RD, pm.n_body, pm.n_lid, cell, lapack_ints, _TRANS) + fast_table()
