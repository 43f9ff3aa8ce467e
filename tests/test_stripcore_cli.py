"""The ``stripcore`` command line (stripcore.cli), run in subprocesses.

Sources of truth: README.md and ``--help`` (``stripcore rao`` with no arguments: embedded Series 60 Cb 0.70,
Fn 0.2, headings 90-180 deg, lambda/L 0.3-3, writes rao.nc and a PNG; ``stripcore rao case.toml``;
``stripcore hull info``; complete ``--help``; works straight after a non-editable ``pip install .``);
docs/design.md 'Bad input' (one-line error naming file/station/point, no traceback).
"""
import importlib.util
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from stripcore import io

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(args, cwd, env=None, exe=None):
    cmd = ([exe] if exe else [sys.executable, "-m", "stripcore"]) + list(args)
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env, timeout=600)


def check_default_outputs(d):
    ds = io.read(os.path.join(d, "rao.nc"))
    assert dict(ds.sizes) == {"forward_speed": 1, "wave_direction": 7, "omega": 30, "x": 25}
    np.testing.assert_allclose(ds.froude_number, [0.2], rtol=1e-12)
    np.testing.assert_allclose(np.degrees(ds.wave_direction), np.arange(90, 181, 15), atol=1e-9)
    np.testing.assert_allclose(ds.wavelength / ds.attrs["length"], np.linspace(0.3, 3.0, 30), rtol=1e-12)
    assert ds.attrs["hull_name"] == "Series 60 Cb 0.70" and ds.attrs["max_load_closure"] < 1e-8
    with open(os.path.join(d, "rao.png"), "rb") as fh:
        assert fh.read(8) == b"\x89PNG\r\n\x1a\n"


def test_rao_default_run(tmp_path):
    """`stripcore rao` with no arguments writes rao.nc (the default case) and rao.png."""
    r = run(["rao"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert "wrote rao.nc" in r.stdout and "wrote rao.png" in r.stdout
    check_default_outputs(tmp_path)


def test_rao_case_file_and_hull_info(tmp_path):
    """`stripcore rao case.toml` runs the case (hull, masses, Froude numbers, degrees, lambda/L, cuts, method)."""
    case = tmp_path / "case.toml"
    case.write_text(
        'title = "Wigley III"\n[hull]\nembedded = "wigley"\nvariant = "III"\nn_stations = 21\n'
        '[mass]\npitch_gyradius_over_length = 0.25\n'
        '[run]\nfroude_number = [0.0, 0.3]\nwave_direction_deg = [150, 180]\n'
        'wavelength_over_length = [0.8, 1.2, 2.0]\ncuts_over_length = [-0.25, 0.0, 0.25]\n'
        'section_method = "lewis"\ntheory = "modified"\n[output]\nnetcdf = "w3.nc"\nplot = ""\n')
    r = run(["rao", "case.toml"], tmp_path)
    assert r.returncode == 0, r.stderr
    ds = io.read(tmp_path / "w3.nc")
    assert dict(ds.sizes) == {"forward_speed": 2, "wave_direction": 2, "omega": 3, "x": 3}
    assert ds.attrs["theory"] == "modified" and ds.attrs["hull_name"] == "Wigley III"
    assert not (tmp_path / "rao.png").exists()
    r = run(["hull", "info", "case.toml"], tmp_path)
    assert r.returncode == 0 and "Wigley III" in r.stdout and "GM_L" in r.stdout
    # the STF excitation from the case file, and its rule (modified theory) from the command line
    text = case.read_text().replace('section_method = "lewis"', 'section_method = "frank"\nexcitation = "stf"')
    case.write_text(text)
    r = run(["rao", "case.toml", "-q"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert io.read(tmp_path / "w3.nc").attrs["excitation"] == "stf"
    r = run(["rao", "case.toml", "--theory", "ordinary"], tmp_path)
    assert r.returncode == 2 and "theory='modified'" in r.stderr and "Traceback" not in r.stderr
    r = run(["hull", "info"], tmp_path)
    assert r.returncode == 0 and "Cb" in r.stdout and "0.696" in r.stdout


def test_help_is_complete(tmp_path):
    """`--help` of every command exits 0 and lists its options."""
    for args, words in ((["--help"], ["rao", "hull", "bench"]), (["rao", "--help"], ["case", "--output", "--plot",
                        "--section-method", "--theory", "--excitation", "--frequencies", "--accept-unusual-mass",
                        "Series 60"]),
                        (["hull", "info", "--help"], ["--length", "--n-stations", "--detached", "wigley"]),
                        (["bench", "--help"], ["--repeat", "--no-cold"])):
        r = run(args, tmp_path)
        assert r.returncode == 0
        for w in words:
            assert w in r.stdout, (args, w)


def test_bad_offsets_file_one_line_error(tmp_path):
    """A damaged offsets file -> exit status 2, one line naming file, station, point and rule, no traceback."""
    p = tmp_path / "bad.csv"
    p.write_text("# length = 10\n# draft = 1\nstation,x,y,z\n1,-5,0,0\n1,-5,0,1\n2,0,0,0\n2,0,-1,0.5\n2,0,1,1\n"
                 "3,5,0,0\n3,5,0,1\n")
    r = run(["hull", "info", str(p)], tmp_path)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert "bad.csv" in r.stderr and "station 2" in r.stderr and "point 1" in r.stderr
    assert "negative-half-breadth" in r.stderr


def test_non_editable_install_runs(tmp_path):
    """`pip install .` (non-editable, into a target directory) carries the package data: `stripcore rao` runs."""
    if importlib.util.find_spec("wheel") is None:
        pytest.skip("the 'wheel' package is needed to build without network access")
    src = tmp_path / "src"
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(".git", "tests", "validation", "notebooks",
                                                               "__pycache__", "*.egg-info", "build"))
    whl = tmp_path / "whl"
    tgt = tmp_path / "tgt"
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w",
                        str(whl), str(src)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    wheel_file = next(whl.glob("stripcore-*.whl"))
    r = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(tgt),
                        str(wheel_file)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    work = tmp_path / "work"
    work.mkdir()
    env = dict(os.environ, PYTHONPATH=str(tgt))
    where = subprocess.run([sys.executable, "-c", "import stripcore; print(stripcore.__file__)"], cwd=work,
                           env=env, capture_output=True, text=True)
    assert where.stdout.strip().startswith(str(tgt)), where.stdout
    r = run(["rao", "-q"], work, env=env, exe=str(tgt / "bin" / "stripcore"))
    assert r.returncode == 0, r.stderr
    check_default_outputs(work)


# --------------------------------------------------------------------------- file-system and process faults

import errno  # noqa: E402
import signal  # noqa: E402
import stat  # noqa: E402
import time  # noqa: E402

import stripcore.cli as cli  # noqa: E402

TINY_CASE = ('[hull]\nembedded = "wigley"\nn_stations = 9\n[run]\nfroude_number = [0.2]\n'
             'wave_direction_deg = [180]\nwavelength_over_length = [0.8, 1.5]\nsection_method = "lewis"\n'
             '[output]\nplot = ""\n')


def tiny_case(d):
    p = d / "tiny.toml"
    p.write_text(TINY_CASE)
    return p


def one_line(r):
    lines = r.stderr.strip().splitlines()
    assert "Traceback" not in r.stderr and len(lines) == 1, r.stderr
    return lines[0]


from permissions import drop_dac_override  # noqa: E402


def leftovers(d):
    return [n for n in os.listdir(d) if n.startswith(".")]


def test_output_faults_one_line_exit_1(tmp_path):
    """-o into a missing directory, -o naming a directory, -o /dev/full (a full device), and a read-only
    directory: one line 'cannot write <target>: <cause>' naming the target (not the temporary file),
    exit status 1, no temporary file left."""
    tiny_case(tmp_path)
    cases = [("nodir/x.nc", "cannot write nodir/x.nc: directory 'nodir' does not exist"),
             (".", "cannot write .: it is a directory"),
             (str(tmp_path), f"cannot write {tmp_path}: it is a directory")]
    if os.path.exists("/dev/full"):
        cases.append(("/dev/full", "cannot write /dev/full: no space left on the device"))
    for target, words in cases:
        r = run(["rao", "tiny.toml", "-q", "-o", target], tmp_path)
        assert r.returncode == 1 and words in one_line(r), (target, r.stderr)
        assert ".tmp" not in r.stderr and leftovers(tmp_path) == []
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        cmd = drop_dac_override() + [sys.executable, "-m", "stripcore", "rao", "tiny.toml", "-q", "-o", "ro/x.nc"]
        r = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=600)
        line = one_line(r)
        assert r.returncode == 1 and "cannot write ro/x.nc: permission denied" in line and "'ro'" in line, r.stderr
        assert os.listdir(ro) == []
    finally:
        ro.chmod(0o755)


def test_plot_failure_after_the_netcdf_says_so(tmp_path, monkeypatch, capsys):
    """The netCDF is written and the plot then fails (the disk fills while it is saved): one line saying that
    the netCDF was written and the plot could not be, exit 1; the netCDF file is complete, no temporary file."""
    import matplotlib.figure

    def full(self, fname, *a, **k):
        with open(fname, "wb") as fh:
            fh.write(b"\x89PNG partial")
        raise OSError(errno.ENOSPC, "No space left on device")

    tiny_case(tmp_path)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", full)
    assert cli.main(["rao", "tiny.toml", "-q", "-o", "ok.nc", "--plot", "p.png"]) == 1
    assert capsys.readouterr().err == ("stripcore: error: wrote ok.nc; the file p.png could not be written: no space "
                                       "left on the device\n")
    assert io.read(tmp_path / "ok.nc").sizes["omega"] == 2
    assert sorted(os.listdir(tmp_path)) == ["ok.nc", "tiny.toml"]


def test_damaged_result_files_one_line_exit_2(tmp_path):
    """`stripcore stats` and `longterm` on an empty, text, foreign, corrupted and missing file: one line naming
    the file and what is wrong, exit 2 (bad input), no netCDF traceback."""
    (tmp_path / "empty.nc").write_bytes(b"")
    (tmp_path / "text.nc").write_text("hello\n")
    import xarray as xr
    xr.Dataset({"hs": (("t",), [1.0])}).to_netcdf(tmp_path / "foreign.nc", engine="netcdf4")
    for name, words in (("empty.nc", "empty"), ("text.nc", "not a netCDF file"),
                        ("foreign.nc", "not one written by stripcore"), ("missing.nc", "no such file")):
        for cmd in (["stats", name, "--hs", "3", "--tp", "10"], ["longterm", name, "rec34"]):
            r = run(cmd, tmp_path)
            line = one_line(r)
            assert r.returncode == 2 and name in line and words in line, (cmd, r.stderr)


def _wait_for(proc, text, timeout=300):
    """Read the child's stderr until ``text`` appears (a reader thread); return the thread's buffer."""
    import threading
    seen = []

    def reader():
        for chunk in iter(lambda: proc.stderr.read(1), ""):
            seen.append(chunk)

    t = threading.Thread(target=reader, daemon=True)
    t.start()
    t0 = time.time()
    while text not in "".join(seen) and time.time() - t0 < timeout and proc.poll() is None:
        time.sleep(0.05)
    assert text in "".join(seen), "".join(seen)
    return seen, t


@pytest.mark.parametrize("signum, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_during_a_run_interrupted(tmp_path, signum, status):
    """SIGINT / SIGTERM while the Frank section coefficients are computed: the last line is
    'stripcore: interrupted', the exit status 128 + signal, no solver error, no traceback, no output file
    and no temporary file."""
    proc = subprocess.Popen([sys.executable, "-m", "stripcore", "rao", "--section-method", "frank", "--progress",
                             "-o", "r.nc", "--no-plot"], cwd=tmp_path, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    seen, reader = _wait_for(proc, "stations")
    proc.send_signal(signum)
    proc.wait(timeout=300)
    reader.join(timeout=60)
    err = "".join(seen)
    assert proc.returncode == status, err
    assert err.rstrip().endswith("stripcore: interrupted") and err.count("stripcore:") == 1
    assert "Traceback" not in err and "could not be solved" not in err
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("signum, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_while_the_command_is_still_importing(tmp_path, signum, status):
    """A signal 0.1 s after start, while ``python -m stripcore`` is still importing numba and xarray (before
    main() installs its handlers): one line 'stripcore: interrupted', 128 + signal, no traceback, nothing
    written (stripcore._startup)."""
    proc = subprocess.Popen([sys.executable, "-m", "stripcore", "rao", "-o", "r.nc", "--no-plot"], cwd=tmp_path,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(0.1)
    proc.send_signal(signum)
    out, err = proc.communicate(timeout=300)
    assert proc.returncode == status, err
    assert err == "stripcore: interrupted\n", err
    assert os.listdir(tmp_path) == []


def test_importing_stripcore_as_a_library_leaves_the_signal_handlers_alone():
    """Source of truth: stripcore._startup (the start-up handlers belong to the command's process only):
    a script that imports stripcore keeps Python's KeyboardInterrupt; the command is recognised by its
    console-script name or ``-m stripcore``."""
    code = ("import signal, stripcore; from stripcore import _startup; "
            "print(signal.getsignal(signal.SIGINT) is signal.default_int_handler, _startup.INSTALLED)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.stdout.split() == ["True", "False"], r.stderr
    from stripcore._startup import is_command_process
    assert is_command_process("/usr/bin/stripcore", [])
    assert is_command_process("-m", ["python", "-m", "stripcore", "rao"])
    assert not is_command_process("myscript.py", ["python", "myscript.py"])
    assert not is_command_process("-c", ["python", "-c", "import stripcore"])


def test_closed_output_pipe_exits_quietly(tmp_path):
    """The reader of standard output went away (`stripcore ... | head -1`): exit status 141 (128 + SIGPIPE),
    nothing on standard error."""
    r_fd, w_fd = os.pipe()
    os.close(r_fd)                           # the reader is gone before anything is written
    try:
        proc = subprocess.run([sys.executable, "-m", "stripcore", "hull", "info"], cwd=tmp_path, stdout=w_fd,
                              stderr=subprocess.PIPE, text=True, timeout=600)
    finally:
        os.close(w_fd)
    assert proc.returncode == 141 and proc.stderr == "", proc.stderr


def test_interrupt_wrapped_by_a_solver_is_reported_as_interrupt(monkeypatch, capsys):
    """A KeyboardInterrupt that a library turned into its own error (here a FrankSolveError raised from it)
    is reported as 'stripcore: interrupted', status 130, never as the solver's message; the signal handlers
    of the caller are restored after main()."""
    from sections.errors import FrankSolveError

    def wrapped(args):
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as exc:
            raise FrankSolveError("frank: panel system of Section could not be solved: interrupted") from exc

    before = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    monkeypatch.setattr(cli.commands, "cmd_bench", wrapped)
    assert cli.main(["bench"]) == 130
    err = capsys.readouterr().err
    assert err == "stripcore: interrupted\n"
    assert (signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)) == before


def test_os_errors_one_line_and_bugs_keep_their_traceback(monkeypatch, capsys):
    """An OSError of a command is one line naming its file, exit 1; an unexpected exception (a bug) is not
    hidden: a one-line 'internal error' header, then the exception propagates with its traceback."""
    def denied(args):
        raise PermissionError(13, "Permission denied", "/data/hull.csv")

    monkeypatch.setattr(cli.commands, "cmd_bench", denied)
    assert cli.main(["bench"]) == 1
    assert capsys.readouterr().err == "stripcore: error: /data/hull.csv: permission denied\n"

    def bug(args):
        return 1 / 0

    monkeypatch.setattr(cli.commands, "cmd_bench", bug)
    with pytest.raises(ZeroDivisionError):
        cli.main(["bench"])
    assert capsys.readouterr().err.startswith("stripcore: internal error (a bug")


def test_result_files_honour_the_umask(tmp_path):
    """`stripcore rao` under umask 027: the netCDF file has mode 0o640 (0o666 & ~umask), not mkstemp's 0o600."""
    tiny_case(tmp_path)
    code = ("import os, sys; os.umask(0o027); from stripcore.cli import main; "
            "sys.exit(main(['rao', 'tiny.toml', '-q', '-o', 'u.nc']))")
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert stat.S_IMODE(os.stat(tmp_path / "u.nc").st_mode) == 0o640


def test_bench_refuses_a_repeat_below_one_and_an_unknown_method(capsys):
    """Source of truth: the meaning of --repeat (warm repetitions, the best reported: zero repetitions
    report nothing) and the registered section methods: one line, exit 2, before any timing."""
    from stripcore.cli import main
    for args, words in ((["--repeat", "0"], "--repeat 0"), (["--repeat", "-2"], "--repeat -2"),
                        (["--section-method", "frnak"], "'frnak' is not a section method")):
        assert main(["bench", "--no-cold", *args]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and words in err[0], err
