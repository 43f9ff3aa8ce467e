"""netCDF input/output of result Datasets: complex-safe, exact, atomic; Capytaine convention export.

netCDF4 has no complex type. :func:`write` stores every complex variable (or
coordinate) ``v`` as a float64 variable with a trailing dimension
``complex = ["real", "imag"]`` and the attribute ``stripcore_complex = 1``;
booleans become int8 with ``stripcore_dtype = "bool"``. :func:`read` undoes
both, so ``read(write(ds))`` equals ``ds`` exactly (``xarray.Dataset.identical``),
values bit for bit.

The write is atomic: the file is written to a hidden temporary file in the
same directory, flushed to disk, then renamed over the target with
:func:`os.replace`. An interrupted write (exception, Ctrl-C, kill) never
leaves a partial file under the target name; on an exception the temporary
file is removed (after ``kill -9`` a hidden ``.<name>.*.tmp`` may remain).
"""
from __future__ import annotations

import os
import tempfile

import numpy as np
import xarray as xr

COMPLEX_DIM = "complex"


def _encode(ds: xr.Dataset) -> xr.Dataset:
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


def write(ds: xr.Dataset, path) -> str:
    """Write ``ds`` to netCDF4 at ``path`` atomically (module docstring).

    Parameters
    ----------
    ds : xarray.Dataset
        Typically the result of :func:`stripcore.rao`.
    path : str or path-like
        Target file (overwritten only once the new file is complete).

    Returns
    -------
    str
        The path written.
    """
    path = os.fspath(path)
    directory = os.path.dirname(os.path.abspath(path))
    enc = _encode(ds)
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=".tmp", dir=directory)
    os.close(fd)
    try:
        enc.to_netcdf(tmp, engine="netcdf4", format="NETCDF4")
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return path


def read(path) -> xr.Dataset:
    """Read a Dataset written by :func:`write` (complex and boolean variables restored), fully loaded."""
    with xr.open_dataset(os.fspath(path), engine="netcdf4") as f:
        ds = f.load()
    return _decode(ds)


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


__all__ = ["write", "read", "to_capytaine", "COMPLEX_DIM"]
