"""netCDF I/O (stripcore.io).

Sources of truth: docs/conventions.md 'Dataset schema' (complex-safe netCDF round trip) and 'Bad input' (a write never
leaves a half-written file); docs/theory.md §0 (Capytaine's exp(-i omega t) = complex conjugate).
"""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr

import stripcore
from stripcore import io


@pytest.fixture(scope="module")
def ds():
    h = stripcore.hulls.series60(0.70, n_stations=15)
    return stripcore.rao(h, wavelength_over_length=[0.6, 1.0, 2.0], wave_direction=np.radians([90, 180]),
                         froude_number=[0.0, 0.25])


def test_round_trip_exact(ds, tmp_path):
    """write -> read reproduces the Dataset exactly: identical(), complex values bit for bit, bool flags."""
    p = tmp_path / "rao.nc"
    assert io.write(ds, p) == str(p)
    r = io.read(p)
    assert r.identical(ds)
    for v in ("heave", "pitch", "vertical_bending_moment"):
        assert r[v].dtype == np.complex128
        assert np.array_equal(np.ascontiguousarray(r[v].values).view(np.float64),
                              np.ascontiguousarray(ds[v].values).view(np.float64))
    assert r.low_encounter_frequency.dtype == bool
    assert not any(n.startswith(".rao.nc") for n in os.listdir(tmp_path))


def test_interrupted_write_leaves_no_partial_file(ds, tmp_path, monkeypatch):
    """An exception in the middle of writing leaves neither a partial target nor a temporary file,
    and an existing target is untouched."""
    p = tmp_path / "rao.nc"
    original = xr.Dataset.to_netcdf

    def broken(self, path, *a, **k):
        with open(path, "wb") as fh:
            fh.write(b"\x89HDF partial")
        raise KeyboardInterrupt("simulated interruption")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", broken)
    with pytest.raises(KeyboardInterrupt):
        io.write(ds, p)
    assert os.listdir(tmp_path) == []
    monkeypatch.setattr(xr.Dataset, "to_netcdf", original)
    io.write(ds, p)
    before = p.read_bytes()
    monkeypatch.setattr(xr.Dataset, "to_netcdf", broken)
    with pytest.raises(KeyboardInterrupt):
        io.write(ds.isel(omega=[0]), p)
    assert p.read_bytes() == before and os.listdir(tmp_path) == ["rao.nc"]


def test_killed_write_leaves_no_target(tmp_path):
    """A process killed (SIGKILL) while writing never leaves a file under the target name."""
    target = tmp_path / "out.nc"
    marker = tmp_path / "started"
    code = f"""
import os, time, numpy as np, xarray as xr
from stripcore import io
ds = xr.Dataset({{"a": (("n",), np.arange(1000) * (1 + 1j))}})
real_replace = os.replace
def slow_replace(src, dst):
    open({str(marker)!r}, "w").close()
    time.sleep(60)
os.replace = slow_replace
io.write(ds, {str(target)!r})
"""
    proc = subprocess.Popen([sys.executable, "-c", code])
    t0 = time.time()
    while not marker.exists() and time.time() - t0 < 60:
        time.sleep(0.05)
    assert marker.exists(), "child did not reach the rename"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not target.exists()
    tmp = [n for n in os.listdir(tmp_path) if n.startswith(".out.nc.")]
    assert len(tmp) == 1        # the complete temporary file is left hidden; the target name is clean


def test_capytaine_convention(ds):
    """docs/theory.md §0: exp(-i omega t) amplitudes are the complex conjugates; magnitudes unchanged."""
    c = io.to_capytaine(ds)
    np.testing.assert_array_equal(c.heave.values, np.conj(ds.heave.values))
    np.testing.assert_array_equal(np.abs(c.vertical_bending_moment.values), np.abs(ds.vertical_bending_moment.values))
    assert "Capytaine" in c.attrs["time_convention"] and "exp(+i" in ds.attrs["time_convention"]
