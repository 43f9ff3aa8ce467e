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
                        "--section-method", "--theory", "--excitation", "Series 60"]),
                        (["hull", "info", "--help"], ["--length", "--n-stations", "wigley"]),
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
