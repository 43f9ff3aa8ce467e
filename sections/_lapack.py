"""LU solve of small real and complex systems inside numba kernels, through SciPy's LAPACK
(dgetrf / dgetrs, zgetrf / zgetrs).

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
(:func:`sections.frank._rank_one_solve` calls dgetrf and writes the substitutions out: dgetrs costs
2-3x that at n = 30 - 60.)
"""
from __future__ import annotations

import llvmlite.binding as ll
import numba
import numpy as np
from llvmlite import ir
from numba.core import cgutils, types
from numba.extending import get_cython_function_address, intrinsic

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
