"""netCDF input/output of result Datasets: complex-safe, exact, checksummed, atomic; Capytaine convention export.

netCDF4 has no complex type. :func:`write` stores every complex variable (or
coordinate) ``v`` as a float64 variable with a trailing dimension
``complex = ["real", "imag"]`` and the attribute ``stripcore_complex = 1``;
booleans become int8 with ``stripcore_dtype = "bool"``. :func:`read` undoes
both, so ``read(write(ds))`` equals ``ds`` exactly (``xarray.Dataset.identical``),
values bit for bit.

Every variable with a dimension is written with the HDF5 ``fletcher32``
checksum filter, so that a damaged data chunk is refused on reading instead of
read as wrong numbers (0-d variables cannot carry an HDF5 filter). Files without
checksums (written before the filter was used) are read as before; the checksum
is checked where it is present. The global attribute ``stripcore_netcdf`` marks
a file written by :func:`write`; :func:`read` removes it again.

The write is atomic (:func:`stripcore.files.atomic_output`): the file is written to a hidden
temporary file in the same directory, flushed to disk, then renamed over the
target with :func:`os.replace`. An interrupted write (exception, Ctrl-C,
SIGTERM, kill) never leaves a partial file under the target name; on an
exception, ``KeyboardInterrupt`` or ``SystemExit`` the temporary file is
removed (after ``kill -9`` a hidden ``.<name>.*.tmp`` may remain). The
temporary file is created with mode ``0o666`` less the umask (the kernel applies
the umask and any default ACL), so a result file has the permissions of any
other file the user creates. A fault of the file system (missing or read-only
directory, a directory as target, a full disk) raises
:class:`~stripcore.errors.OutputError` naming the target.

:func:`read` refuses, with one :class:`~stripcore.errors.ResultFileError` line
naming the file, an empty file, a file that is not netCDF (text, random
bytes), a truncated or damaged one (a failed checksum) and a valid netCDF file
that was not written by stripcore.
"""
from __future__ import annotations

import os
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ResultFileError
from ..files import atomic_output, check_output_path

if TYPE_CHECKING:                   # xarray is imported by the functions that use it (on first use)
    import xarray as xr

COMPLEX_DIM = "complex"


def _encode(ds: xr.Dataset) -> xr.Dataset:
    import xarray as xr   # on first use: `import stripcore.io` does not load xarray

    out = ds.copy()
    parts = xr.DataArray(["real", "imag"], dims=COMPLEX_DIM)
    names = list(ds.data_vars) + [c for c in ds.coords if c not in ds.dims]
    for name in names:
        v = ds[name]
        if np.iscomplexobj(v.values):
            data = np.stack([v.values.real, v.values.imag], axis=-1)
            attrs = dict(v.attrs, stripcore_complex=1)
            is_coord = name in ds.coords
            new = xr.Variable(v.dims + (COMPLEX_DIM,), data, attrs)
            if is_coord:
                out = out.drop_vars(name)
                out = out.assign_coords({name: new})
            else:
                out[name] = new
        elif v.dtype == bool:
            out[name] = xr.Variable(v.dims, v.values.astype(np.int8), dict(v.attrs, stripcore_dtype="bool"))
    if any(COMPLEX_DIM in out[n].dims for n in out.variables):
        out = out.assign_coords({COMPLEX_DIM: parts})
    attrs = {}
    for k, val in out.attrs.items():
        if isinstance(val, (bool, np.bool_)):
            val = int(val)
        attrs[k] = val
    out.attrs = attrs
    return out


def _decode(ds: xr.Dataset) -> xr.Dataset:
    import xarray as xr   # on first use: `import stripcore.io` does not load xarray

    out = ds
    for name in list(ds.variables):
        v = ds[name]
        if v.attrs.get("stripcore_complex") == 1 and COMPLEX_DIM in v.dims:
            data = v.values[..., 0] + 1j * v.values[..., 1]
            attrs = {k: a for k, a in v.attrs.items() if k != "stripcore_complex"}
            new = xr.Variable(tuple(d for d in v.dims if d != COMPLEX_DIM), data, attrs)
            if name in ds.coords:
                out = out.drop_vars(name).assign_coords({name: new})
            else:
                out[name] = new
        elif v.attrs.get("stripcore_dtype") == "bool":
            attrs = {k: a for k, a in v.attrs.items() if k != "stripcore_dtype"}
            new = xr.Variable(v.dims, v.values.astype(bool), attrs)
            if name in ds.coords:
                out = out.assign_coords({name: new})
            else:
                out[name] = new
    if COMPLEX_DIM in out.dims or COMPLEX_DIM in out.coords:
        out = out.drop_vars(COMPLEX_DIM, errors="ignore")
    return out


FORMAT_ATTR = "stripcore_netcdf"
"""Global attribute that marks a file written by :func:`write` (value: version of the encoding)."""
FORMAT_VERSION = 1

_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
_CLASSIC_SIGNATURES = (b"CDF\x01", b"CDF\x02", b"CDF\x05")


def _encoding(enc: xr.Dataset) -> dict:
    """The netCDF4 encoding of every variable: the fletcher32 checksum where HDF5 allows a filter."""
    return {name: {"fletcher32": True} for name in enc.variables if enc[name].ndim > 0}


def write(ds: xr.Dataset, path, *, allow_nan: bool = False) -> str:
    """Write ``ds`` to netCDF4 at ``path``, checksummed and atomically (module docstring).

    Parameters
    ----------
    ds : xarray.Dataset
        Typically the result of :func:`stripcore.rao`.
    path : str or path-like
        Target file (overwritten only once the new file is complete).
    allow_nan : bool, default False
        Write variables holding NaN. By default a result file holds none: every result of the
        package is NaN-free, so a NaN is a fault upstream that a file must not carry on silently.

    Returns
    -------
    str
        The path written.

    Raises
    ------
    stripcore.errors.OutputError
        If the file cannot be written (missing or read-only directory, a directory as target, a full
        disk); no temporary file is left behind.
    stripcore.errors.ResultFileError
        ``ds`` is not a Dataset (rule ``not-a-dataset``) or, without ``allow_nan``, a variable holds
        NaN (rule ``nan-in-result``, naming the variable and the count).
    """
    path = os.fspath(path)
    _check_writable_dataset(ds, path, allow_nan)
    check_output_path(path)             # before encoding: a bad target is reported at once
    enc = _encode(ds)
    enc.attrs[FORMAT_ATTR] = FORMAT_VERSION
    with atomic_output(path) as tmp:
        try:
            enc.to_netcdf(tmp, engine="netcdf4", format="NETCDF4", encoding=_encoding(enc))
        except RuntimeError as exc:       # the netCDF/HDF5 library: a failed write, e.g. a full disk
            raise OSError(_library_write_fault(tmp, exc)) from exc
        except OSError as exc:
            if exc.errno is None or exc.errno < 0:      # netCDF error codes are negative
                raise OSError(_library_write_fault(tmp, exc)) from exc
            raise
    return path


def _check_writable_dataset(ds, path: str, allow_nan: bool) -> None:
    """:class:`ResultFileError` unless ``ds`` is a Dataset whose variables hold no NaN (or ``allow_nan``)."""
    import xarray as xr   # on first use: `import stripcore.io` does not load xarray

    if not isinstance(ds, xr.Dataset):
        raise ResultFileError(path, f"write needs an xarray.Dataset, got {type(ds).__name__}", "not-a-dataset")
    if not isinstance(allow_nan, bool):
        raise ResultFileError(path, f"allow_nan must be True or False, got {allow_nan!r}", "not-a-boolean")
    if allow_nan:
        return
    for name in list(ds.data_vars) + list(ds.coords):
        values = ds[name].values
        if values.dtype.kind in "fc":
            bad = int(np.count_nonzero(np.isnan(values)))
            if bad:
                raise ResultFileError(path, f"variable {name!r} holds {bad} NaN of {values.size} values; a result "
                                      "file holds none (write(..., allow_nan=True) writes it anyway)",
                                      "nan-in-result")


def _library_write_fault(tmp: str, exc: BaseException) -> str:
    """The reason of a write the netCDF library could not complete (a full disk if the device has no room)."""
    try:
        st = os.statvfs(os.path.dirname(tmp))
        full = st.f_bavail * st.f_frsize < 1 << 20
    except OSError:
        full = False
    cause = getattr(exc, "strerror", None) or str(exc)
    return f"no space left on the device ({cause})" if full else f"the netCDF library failed to write it ({cause})"


def _describe_unreadable(path: str, exc: BaseException) -> ResultFileError:
    """The error for a file the netCDF library cannot open: what its first bytes show it is."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(512)
        size = os.path.getsize(path)
    except OSError:
        head, size = b"", -1
    cause = getattr(exc, "strerror", None) or str(exc)
    if head.startswith(_HDF5_SIGNATURE) or head.startswith(_CLASSIC_SIGNATURES):
        return ResultFileError(path, f"a netCDF file that is damaged or truncated ({size} bytes; {cause})",
                               "damaged-netcdf")
    try:
        text = head.decode("utf-8")
        is_text = all(c.isprintable() or c in "\r\n\t" for c in text)
    except UnicodeDecodeError:
        is_text = False
    if is_text:
        first = text.splitlines()[0][:40] if text.strip() else ""
        return ResultFileError(path, f"not a netCDF file: it is text (starts {first!r})", "not-netcdf")
    return ResultFileError(path, f"not a netCDF file: {size} bytes without a netCDF/HDF5 signature ({cause})",
                           "not-netcdf")


def _is_stripcore(ds: xr.Dataset) -> bool:
    """True if ``ds`` (as stored) was written by stripcore: the format mark, or the encoding of older files."""
    if FORMAT_ATTR in ds.attrs or "stripcore_version" in ds.attrs:
        return True
    return any("stripcore_complex" in v.attrs or "stripcore_dtype" in v.attrs for v in ds.variables.values())


def _library_fault(exc: BaseException) -> bool:
    """True for an error of the netCDF/HDF5 stack (not of the operating system: those carry an errno > 0)."""
    if isinstance(exc, OSError):
        return exc.errno is None or exc.errno <= 0
    return isinstance(exc, (RuntimeError, ValueError, KeyError, IndexError, TypeError))


def read(path, *, accept_foreign: bool = False) -> xr.Dataset:
    """Read a Dataset written by :func:`write` (complex and boolean variables restored), fully loaded.

    Parameters
    ----------
    path : str or path-like
        A netCDF file written by :func:`write` (with or without checksums).
    accept_foreign : bool, default False
        Also read a netCDF file that was not written by stripcore (no stripcore attributes).

    Returns
    -------
    xarray.Dataset

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist (the message names it).
    stripcore.errors.ResultFileError
        One line naming the file for a directory, an empty file, a file that is not netCDF, a truncated or
        damaged file (a failed fletcher32 checksum), a file not written by stripcore (unless
        ``accept_foreign``), or stripcore encodings that do not fit their variables.
    PermissionError
        If the file cannot be opened for reading.
    """
    import xarray as xr   # on first use: `import stripcore.io` does not load xarray

    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such file")
    if os.path.isdir(path):
        raise ResultFileError(path, "is a directory, not a netCDF file", "not-a-file")
    if os.path.getsize(path) == 0:
        raise ResultFileError(path, "is empty (0 bytes), not a netCDF file", "empty-file")
    try:
        f = xr.open_dataset(path, engine="netcdf4")
    except OSError as exc:
        if not _library_fault(exc):
            raise
        raise _describe_unreadable(path, exc) from None
    except (RuntimeError, ValueError, KeyError, IndexError, TypeError) as exc:
        raise ResultFileError(path, f"a netCDF file that cannot be decoded ({exc})", "damaged-netcdf") from None
    with f:
        for name in list(f.variables):
            try:
                f[name].load()
            except Exception as exc:
                if not _library_fault(exc):
                    raise
                checked = f[name].encoding.get("fletcher32", False)
                what = "fail their fletcher32 checksum" if checked else "cannot be read"
                raise ResultFileError(path, f"the data of variable {name!r} {what}: the file is damaged "
                                      f"({getattr(exc, 'strerror', None) or exc})",
                                      "checksum-mismatch" if checked else "damaged-netcdf") from None
        ds = f.load()
    if not accept_foreign and not _is_stripcore(ds):
        names = ", ".join(list(ds.data_vars)[:5]) or "none"
        raise ResultFileError(path, f"a netCDF file, but not one written by stripcore (no stripcore_version or "
                              f"{FORMAT_ATTR} attribute, no stripcore-encoded variables; variables: {names})",
                              "foreign-netcdf")
    ds.attrs.pop(FORMAT_ATTR, None)
    try:
        return _decode(ds)
    except (ValueError, KeyError, IndexError, TypeError) as exc:
        raise ResultFileError(path, f"the stripcore encoding of its variables is inconsistent ({exc})",
                              "damaged-netcdf") from None


def to_capytaine(ds: xr.Dataset) -> xr.Dataset:
    """Convert a result to Capytaine's time convention :math:`\\mathrm{Re}(X e^{-i\\omega t})`.

    Every complex variable is complex-conjugated (docs/theory.md §0); magnitudes are
    unchanged. The wave direction needs no change: Capytaine's
    :math:`\\beta=0` (waves towards +x) is our :math:`\\mu=0` (following seas),
    and heave (up) and pitch (right-handed about +y, bow down) have the same
    sense. The attribute ``time_convention`` records the change.
    """
    out = ds.copy()
    for name in ds.data_vars:
        if np.iscomplexobj(ds[name].values):
            out[name] = np.conj(ds[name])
            out[name].attrs = dict(ds[name].attrs)
    out.attrs = dict(ds.attrs, time_convention="exp(-i omega t) (Capytaine): conjugate of stripcore's")
    return out


__all__ = ["write", "read", "to_capytaine", "COMPLEX_DIM", "FORMAT_ATTR", "atomic_output",
           "check_output_path"]
