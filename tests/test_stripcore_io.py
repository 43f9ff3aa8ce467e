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


# --------------------------------------------------------------------------- checksums, damaged files, faults

import errno  # noqa: E402
import struct  # noqa: E402

import netCDF4  # noqa: E402

from stripcore.errors import Interrupted, OutputError, ResultFileError  # noqa: E402
from stripcore.io import netcdf  # noqa: E402

MARK = 1.2345678901234567       # a float whose 8 bytes occur once in the file: the chunk to damage


def small_ds():
    return xr.Dataset({"a": (("n",), np.array([MARK, 2.5, 3.75, -4.125]) * (1 + 2j)),
                       "flag": (("n",), np.array([True, False, True, False])), "s": ((), 7.0)},
                      coords={"n": np.arange(4.0)}, attrs={"stripcore_version": "test"})


def test_every_variable_has_the_fletcher32_checksum(ds, tmp_path):
    """Every variable with a dimension is stored with HDF5's fletcher32 filter (as netCDF4 reports it),
    and the values still read back bit for bit."""
    p = tmp_path / "rao.nc"
    io.write(ds, p)
    with netCDF4.Dataset(p) as f:
        assert f.getncattr(netcdf.FORMAT_ATTR) == netcdf.FORMAT_VERSION
        for name, v in f.variables.items():
            if v.ndim:
                assert v.filters()["fletcher32"], name
    r = io.read(p)
    assert r.identical(ds) and netcdf.FORMAT_ATTR not in r.attrs
    for v in ("heave", "vertical_bending_moment"):
        assert np.array_equal(np.ascontiguousarray(r[v].values).view(np.float64),
                              np.ascontiguousarray(ds[v].values).view(np.float64))


def _flip_byte_of_mark(path):
    data = bytearray(path.read_bytes())
    i = data.find(struct.pack("<d", MARK))
    assert i >= 0 and data.find(struct.pack("<d", MARK), i + 1) < 0
    data[i + 3] ^= 0x10
    path.write_bytes(bytes(data))


def test_corrupted_chunk_is_refused_not_read(tmp_path):
    """One flipped byte inside a data chunk: the checksummed file is refused with one line naming the file,
    the variable and the rule; the same flip in a file without a checksum is read as a different number
    (which shows that the byte flipped is data, and what the checksum prevents)."""
    ds = small_ds()
    p = tmp_path / "damaged.nc"
    io.write(ds, p)
    _flip_byte_of_mark(p)
    with pytest.raises(ResultFileError) as e:
        io.read(p)
    msg = str(e.value)
    assert str(p) in msg and "'a'" in msg and "checksum-mismatch" in msg and "\n" not in msg
    plain = tmp_path / "plain.nc"
    netcdf._encode(ds).to_netcdf(plain, engine="netcdf4")
    _flip_byte_of_mark(plain)
    wrong = io.read(plain)                 # no checksum: nothing can tell
    assert wrong.a.values[0].real != MARK and wrong.a.values[1] == ds.a.values[1]


def test_legacy_file_without_checksum_stays_readable(tmp_path):
    """A file of the previous version (tests/data/standard_case, written without fletcher32 and without the
    format mark) reads as before, and written again it gets the checksum and reads back identical."""
    old = os.path.join(os.path.dirname(__file__), "data", "standard_case", "lewis.nc")
    with netCDF4.Dataset(old) as f:
        assert not f.variables["heave"].filters()["fletcher32"] and netcdf.FORMAT_ATTR not in f.ncattrs()
    r = io.read(old)
    assert r.heave.dtype == np.complex128 and r.sizes["omega"] == 30
    p = tmp_path / "again.nc"
    io.write(r, p)
    assert io.read(p).identical(r)


def _valid_bytes(tmp_path):
    p = tmp_path / "valid.nc"
    io.write(small_ds(), p)
    return p.read_bytes()


@pytest.mark.parametrize("kind, rule", [("empty", "empty-file"), ("text", "not-netcdf"), ("random", "not-netcdf"),
                                        ("truncated", "damaged-netcdf"), ("header-only", "damaged-netcdf"),
                                        ("foreign", "foreign-netcdf"), ("directory", "not-a-file")])
def test_unreadable_result_files_one_line(tmp_path, kind, rule):
    """Empty, text, random bytes, truncated, foreign (valid netCDF without stripcore attributes) and a
    directory: one ResultFileError line naming the file and the rule, never a netCDF traceback or data."""
    p = tmp_path / f"{kind}.nc"
    valid = _valid_bytes(tmp_path)
    if kind == "empty":
        p.write_bytes(b"")
    elif kind == "text":
        p.write_text("station,x,y,z\n1,0,0,0\n")
    elif kind == "random":
        p.write_bytes(np.random.default_rng(1).integers(0, 256, 5000, dtype=np.uint8).tobytes())
    elif kind == "truncated":
        p.write_bytes(valid[: len(valid) // 2])
    elif kind == "header-only":
        p.write_bytes(valid[:600])
    elif kind == "foreign":
        xr.Dataset({"hs": (("t",), [1.0, 2.0])}).to_netcdf(p, engine="netcdf4")
    else:
        p.mkdir()
    with pytest.raises(ResultFileError) as e:
        io.read(p)
    assert e.value.rule == rule and str(p) in str(e.value) and "\n" not in str(e.value)
    if kind == "foreign":
        assert io.read(p, accept_foreign=True).hs.values.tolist() == [1.0, 2.0]


def test_missing_result_file_names_it(tmp_path):
    """A missing file is a FileNotFoundError whose message is '<path>: no such file'."""
    with pytest.raises(FileNotFoundError, match="nope.nc: no such file"):
        io.read(tmp_path / "nope.nc")


def test_output_faults_name_the_target(tmp_path):
    """Missing directory, a directory as target, a full device (/dev/full): OutputError (an OSError) naming
    the target, with the cause; nothing is left behind and /dev/full stays the device it was."""
    ds = small_ds()
    with pytest.raises(OutputError, match=r"cannot write .*nodir/x.nc: directory '.*nodir' does not exist"):
        io.write(ds, tmp_path / "nodir" / "x.nc")
    with pytest.raises(OutputError, match="it is a directory"):
        io.write(ds, tmp_path)
    assert os.listdir(tmp_path) == []
    if os.path.exists("/dev/full"):
        import stat
        import tempfile
        before = set(os.listdir(tempfile.gettempdir()))
        with pytest.raises(OutputError, match="cannot write /dev/full: no space left") as e:
            io.write(ds, "/dev/full")
        assert e.value.errno == errno.ENOSPC
        assert stat.S_ISCHR(os.stat("/dev/full").st_mode)
        assert not [n for n in set(os.listdir(tempfile.gettempdir())) - before if n.startswith(".full.")]


@pytest.mark.parametrize("fault", ["enospc", "library"])
def test_full_disk_during_write_removes_the_temporary_file(ds, tmp_path, monkeypatch, fault):
    """A disk that fills while the netCDF library writes (an OSError ENOSPC, or the library's RuntimeError on a
    device without room) -> OutputError 'no space left', the temporary file removed, an old target intact."""
    p = tmp_path / "rao.nc"
    p.write_bytes(b"old")

    def full(self, path, *a, **k):
        with open(path, "wb") as fh:
            fh.write(b"\x89HDF partial")
        if fault == "enospc":
            raise OSError(errno.ENOSPC, "No space left on device")
        raise RuntimeError("NetCDF: HDF error")

    class Statvfs:
        f_bavail, f_frsize = 0, 4096

    monkeypatch.setattr(xr.Dataset, "to_netcdf", full)
    monkeypatch.setattr(os, "statvfs", lambda d: Statvfs)
    with pytest.raises(OutputError, match=r"rao.nc: no space left on the device"):
        io.write(ds, p)
    assert os.listdir(tmp_path) == ["rao.nc"] and p.read_bytes() == b"old"


@pytest.mark.parametrize("mask", [0o022, 0o027, 0o002])
def test_result_file_honours_the_umask(tmp_path, mask):
    """POSIX: a new file of mode 0o666 gets 0o666 & ~umask; the result file has exactly that mode."""
    old = os.umask(mask)
    try:
        p = tmp_path / "rao.nc"
        io.write(small_ds(), p)
    finally:
        os.umask(old)
    assert os.stat(p).st_mode & 0o777 == 0o666 & ~mask


@pytest.mark.parametrize("exc", [KeyboardInterrupt(), SystemExit(3), Interrupted(15)])
def test_atomic_output_cleans_up_on_interruptions(tmp_path, exc):
    """Ctrl-C, sys.exit and SIGTERM (Interrupted) inside the write: the temporary file is removed, the
    target untouched, and the interruption propagates unchanged."""
    p = tmp_path / "out.nc"
    p.write_bytes(b"old")
    with pytest.raises(type(exc)):
        with netcdf.atomic_output(p) as tmp:
            with open(tmp, "wb") as fh:
                fh.write(b"new, partial")
            raise exc
    assert os.listdir(tmp_path) == ["out.nc"] and p.read_bytes() == b"old"


def test_write_refuses_what_is_not_a_nan_free_dataset(tmp_path, ds):
    """Source of truth: docs/design.md (Bad input: no NaN in a written result, one line naming the file
    and the variable); ``allow_nan=True`` writes a NaN deliberately, and it reads back as NaN."""
    from stripcore.errors import ResultFileError
    with pytest.raises(ResultFileError, match=r"x\.nc: write needs an xarray\.Dataset, got dict"):
        netcdf.write({"a": 1}, tmp_path / "x.nc")
    name = next(v for v in ds.data_vars if ds[v].dtype.kind in "fc" and ds[v].size > 1)
    bad = ds.copy(deep=True)
    bad[name].values.flat[0] = np.nan
    with pytest.raises(ResultFileError, match=rf"variable '{name}' holds 1 NaN of {ds[name].size} values"):
        netcdf.write(bad, tmp_path / "x.nc")
    assert not list(tmp_path.iterdir())
    netcdf.write(bad, tmp_path / "x.nc", allow_nan=True)
    assert np.isnan(netcdf.read(tmp_path / "x.nc")[name].values.flat[0])
