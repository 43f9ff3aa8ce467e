"""Dense linear algebra of the Frank kernel: LAPACK by symbol, a small unblocked LU and the
rank-one (Sherman–Morrison) solve of the panel systems.

This is the only module of the package that touches numba internals (``numba.core.cgutils``,
``numba.extending.intrinsic``, LLVM symbols); ``pyproject.toml`` pins the numba range it is tested
with.

Why not ``numpy.linalg.solve`` in numba: its numba implementation costs several seconds of
compilation per specialisation (argument checks, error-message formatting, copies to Fortran
order), and it copies both the matrix and the right-hand sides on every call. Here the kernels
pass their own arrays, already in the layout LAPACK wants, to the Fortran routines of
:mod:`scipy.linalg.cython_lapack`. The routines are registered with LLVM under fixed symbol names
at import, so that the compiled kernels refer to them by name and stay cacheable
(``cache=True``; a ctypes function pointer would be frozen as an address and forbid caching).

Layout: a C-ordered ``(n, n)`` complex array holding :math:`A` row by row is :math:`A^T` in
Fortran order, so :func:`lu_solve` factors :math:`A^T` and solves with ``trans="T"``; the
right-hand sides are the rows of a C-ordered ``(m, n)`` array (Fortran ``(n, m)``). The real
routines (:func:`lu_factor_real`, :func:`lu_solve_real`) take the same layout; they are split into
factorisation and solve so that a caller can test the pivots before it solves.

The panel systems are real up to a rank-one imaginary part (docs/theory.md §4.1), so
:func:`_rank_one_solve` factors the real part once (dgetrf, or :func:`_small_getrf` up to
:data:`SMALL_LU` unknowns), writes the substitutions out (dgetrs costs 2-3x that at n = 30 - 60)
and applies Sherman–Morrison, with a residual guard and two fallbacks.
"""
from __future__ import annotations

import llvmlite.binding as ll
import numba
import numpy as np
from llvmlite import ir
from numba.core import cgutils, types
from numba.extending import get_cython_function_address, intrinsic

__all__ = ["lu_solve", "lu_factor_real", "lu_solve_real", "work_arrays", "SMALL_LU"]

_SYMBOLS = {}
for _name in ("zgetrf", "zgetrs", "dgetrf", "dgetrs"):
    _SYMBOLS[_name] = "sections_lapack_" + _name
    ll.add_symbol(_SYMBOLS[_name], get_cython_function_address("scipy.linalg.cython_lapack", _name))


def _data_pointer(context, builder, arrty, value):
    ptr = cgutils.create_struct_proxy(arrty)(context, builder, value=value).data
    return builder.bitcast(ptr, ir.IntType(8).as_pointer())


def _getrf_intrinsic(symbol):
    # ?getrf(m = ints[0], n = ints[0], a, lda = ints[0], ipiv, info = ints[2]); the routines take
    # only pointers, so one code generator serves the real and the complex one
    @intrinsic
    def getrf(typingctx, ints, a, ipiv):
        return types.none(ints, a, ipiv), _getrf_codegen(symbol)
    return getrf


def _getrf_codegen(symbol):
    def codegen(context, builder, sig, args):
        vp = ir.IntType(8).as_pointer()
        fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(ir.VoidType(), [vp] * 6), symbol)
        pi = _data_pointer(context, builder, sig.args[0], args[0])
        pa = _data_pointer(context, builder, sig.args[1], args[1])
        pp = _data_pointer(context, builder, sig.args[2], args[2])
        info = builder.gep(builder.bitcast(pi, ir.IntType(32).as_pointer()), [ir.Constant(ir.IntType(32), 2)])
        builder.call(fn, [pi, pi, pa, pi, pp, builder.bitcast(info, vp)])
        return context.get_dummy_value()
    return codegen


def _getrs_intrinsic(symbol):
    # ?getrs(trans, n = ints[0], nrhs = ints[1], a, lda = ints[0], ipiv, b, ldb = ints[0], info = ints[2])
    @intrinsic
    def getrs(typingctx, trans, ints, a, ipiv, b):
        return types.none(trans, ints, a, ipiv, b), _getrs_codegen(symbol)
    return getrs


def _getrs_codegen(symbol):
    def codegen(context, builder, sig, args):
        vp = ir.IntType(8).as_pointer()
        fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(ir.VoidType(), [vp] * 9), symbol)
        pt = _data_pointer(context, builder, sig.args[0], args[0])
        pi = _data_pointer(context, builder, sig.args[1], args[1])
        pa = _data_pointer(context, builder, sig.args[2], args[2])
        pp = _data_pointer(context, builder, sig.args[3], args[3])
        pb = _data_pointer(context, builder, sig.args[4], args[4])
        i32p = builder.bitcast(pi, ir.IntType(32).as_pointer())
        nrhs = builder.gep(i32p, [ir.Constant(ir.IntType(32), 1)])
        info = builder.gep(i32p, [ir.Constant(ir.IntType(32), 2)])
        builder.call(fn, [pt, pi, builder.bitcast(nrhs, vp), pa, pi, pp, pb, pi, builder.bitcast(info, vp)])
        return context.get_dummy_value()
    return codegen


_zgetrf = _getrf_intrinsic(_SYMBOLS["zgetrf"])
_zgetrs = _getrs_intrinsic(_SYMBOLS["zgetrs"])
_dgetrf = _getrf_intrinsic(_SYMBOLS["dgetrf"])
_dgetrs = _getrs_intrinsic(_SYMBOLS["dgetrs"])


@numba.njit(cache=True)
def lu_solve(A, B, m, ipiv, ints, trans):
    """Solve :math:`AX=B` in place, LAPACK zgetrf + zgetrs (numba).

    Parameters
    ----------
    A : ndarray of complex, shape (n, n), C order
        The matrix, row by row; overwritten by the LU factors of :math:`A^T`.
    B : ndarray of complex, shape (>= m, n), C order
        Rows 0 .. m - 1 are the right-hand sides; overwritten by the solutions.
    m : int
        Number of right-hand sides.
    ipiv : ndarray of int32, shape (>= n,)
        Work (pivot indices).
    ints : ndarray of int32, shape (>= 3,)
        Work (n, m and LAPACK's info).
    trans : ndarray of uint8, shape (1,)
        ``ord("T")``.

    Returns
    -------
    int
        0 on success; LAPACK's info > 0 if :math:`A` is singular, -1 if the solution is not finite.
    """
    n = A.shape[0]
    ints[0] = n
    ints[1] = m
    ints[2] = 0
    _zgetrf(ints, A, ipiv)
    if ints[2] != 0:
        return int(ints[2])
    _zgetrs(trans, ints, A, ipiv, B)
    if ints[2] != 0:
        return int(ints[2])
    for c in range(m):
        for i in range(n):
            v = B[c, i]
            if not (np.isfinite(v.real) and np.isfinite(v.imag)):
                return -1
    return 0


@numba.njit(cache=True)
def lu_factor_real(A, ipiv, ints):
    """LU factorisation of a real matrix in place, LAPACK dgetrf (numba).

    Parameters
    ----------
    A : ndarray of float, shape (n, n), C order
        The matrix, row by row; overwritten by the LU factors of :math:`A^T`.
    ipiv : ndarray of int32, shape (>= n,)
        Output: pivot indices.
    ints : ndarray of int32, shape (>= 3,)
        Work (n, m and LAPACK's info).

    Returns
    -------
    int
        0 on success; LAPACK's info > 0 if a pivot is exactly zero (:math:`A` singular).
    """
    ints[0] = A.shape[0]
    ints[1] = 0
    ints[2] = 0
    _dgetrf(ints, A, ipiv)
    return int(ints[2])


@numba.njit(cache=True)
def lu_solve_real(LU, B, m, ipiv, ints, trans):
    """Solve :math:`AX=B` in place with the factors of :func:`lu_factor_real`, LAPACK dgetrs (numba).

    Parameters
    ----------
    LU : ndarray of float, shape (n, n), C order
        Output of :func:`lu_factor_real`.
    B : ndarray of float, shape (>= m, n), C order
        Rows 0 .. m - 1 are the right-hand sides; overwritten by the solutions.
    m : int
        Number of right-hand sides.
    ipiv, ints, trans
        As in :func:`lu_solve` (``ipiv`` from :func:`lu_factor_real`).

    Returns
    -------
    int
        0 on success, -1 if the solution is not finite.
    """
    n = LU.shape[0]
    ints[0] = n
    ints[1] = m
    ints[2] = 0
    _dgetrs(trans, ints, LU, ipiv, B)
    if ints[2] != 0:
        return int(ints[2])
    for c in range(m):
        for i in range(n):
            if not np.isfinite(B[c, i]):
                return -1
    return 0


def work_arrays(n):
    """``ipiv``, ``ints``, ``trans`` work arrays of :func:`lu_solve` for systems of size ``n``."""
    return np.zeros(max(n, 1), dtype=np.int32), np.zeros(4, dtype=np.int32), np.array([ord("T")], dtype=np.uint8)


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
    all four are multiplied by A, rows past nr are ignored), AY, Mc, Bc are work arrays. Returns the
    path that succeeded, or -1 (singular or not finite)."""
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
            if lu_solve(Mc, Bc, nr, ipiv, ints, trans) != 0:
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
