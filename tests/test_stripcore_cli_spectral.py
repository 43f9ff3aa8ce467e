"""``stripcore stats`` and ``stripcore longterm`` (stripcore.cli.spectral), run in-process.

Sources of truth: docs/design.md "Bad input" (one line ``stripcore: error: ...`` naming the option or file
and the rule, exit status 2, no traceback, nothing written); docs/conventions.md "Undefined statistics"
(no NaN in a written file: statistics of a zero or round-off variance are 0 with ``<response>_defined``
False, attributes that do not apply are absent); the engine's own free ends (shear force and bending moment
vanish at x = -L/2 exactly and at x = +L/2 to round-off, theory.md §5.7).
"""
import hashlib

import numpy as np
import pytest

from stripcore import io
from stripcore.cli import main as stripcore_main
from stripcore.cli import spectral as cli
from stripcore.spectral import statistics as st
from test_stripcore_response import synthetic_rao


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """The default ``stripcore rao`` file (Series 60, 7 headings, 25 positions including both ends), a
    single-heading copy, a small synthetic one and a scatter CSV."""
    d = tmp_path_factory.mktemp("cli_spectral")
    rao = d / "rao.nc"
    assert stripcore_main(["rao", "-o", str(rao), "--no-plot", "-q"]) == 0
    ds = io.read(rao)
    io.write(ds.isel(wave_direction=[-1]), d / "rao1.nc")
    io.write(synthetic_rao(omega=np.linspace(0.2, 2.5, 40), mu=np.radians([150, 180]), U=[5.0], x=[0.0, 30.0]),
             d / "small.nc")
    (d / "scatter.csv").write_text("Hs\\Tz,6,8,10\n1,0.1,0.2,0.1\n3,0.1,0.3,0.2\n")
    return d


def run(argv, capsys):
    """Exit status, stdout and the non-empty stderr lines of the real ``stripcore`` entry point."""
    rc = stripcore_main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, [line for line in err.splitlines() if line.strip()]


def nan_report(path):
    """Variables and attributes of a written file holding NaN or inf."""
    ds = io.read(path)
    bad = [n for n, v in ds.variables.items()
           if np.asarray(v.values).dtype.kind in "fc" and not np.all(np.isfinite(v.values))]
    bad += [f"attr {k}" for k, v in ds.attrs.items() if isinstance(v, (float, np.floating)) and not np.isfinite(v)]
    return ds, bad


@pytest.mark.parametrize("extra", [[], ["--spreading", "1"], ["--spectrum", "pm", "--station", "60.96",
                                                               "--draft", "6.9", "--freeboard", "5"]],
                         ids=["long", "short", "slamming"])
def test_stats_file_has_no_nan_and_flags_the_free_ends(files, tmp_path, capsys, extra):
    """Source of truth: the free ends of the engine's hull (loads zero at x = -L/2, round-off at +L/2) and the
    rule of docs/conventions.md "Undefined statistics": no NaN anywhere in the file; at the ends the periods
    are 0 with <load>_defined False and the significant value at x = -L/2 is 0; at midship everything is
    defined and Tz is Rice's 2 pi sqrt(m0/m2) of the written moments."""
    out = tmp_path / "st.nc"
    rc, _, err = run(["stats", files / "rao.nc", "--hs", "5", "--tp", "10", "-o", out, "-q", *extra], capsys)
    assert rc == 0 and err == []
    ds, bad = nan_report(out)
    assert bad == []
    hdim = "principal_direction" if "--spreading" in extra else "wave_direction"
    L = ds.attrs["length"]
    for n in ("vertical_shear_force", "vertical_bending_moment"):
        ends = ds[f"{n}_defined"].sel(x=[-L / 2, L / 2], method="nearest")
        assert not ends.values.any()
        assert np.all(ds[f"{n}_tz"].sel(x=[-L / 2, L / 2], method="nearest").values == 0.0)
        assert np.all(ds[f"{n}_significant_amplitude"].sel(x=-L / 2, method="nearest").values == 0.0)
        mid = ds.sel(x=0.0, method="nearest")
        assert mid[f"{n}_defined"].values.all()
        np.testing.assert_allclose(mid[f"{n}_tz"].values, 2 * np.pi * np.sqrt(mid[f"{n}_m0"] / mid[f"{n}_m2"]),
                                   rtol=1e-12)
        assert ds[f"{n}_tz"].attrs["ancillary_variables"] == f"{n}_defined"
    assert ds.heave_defined.dims == ("forward_speed", hdim) and ds.heave_defined.values.all()


@pytest.mark.parametrize("extra", [[], ["--long-crested"]], ids=["short", "long"])
def test_longterm_file_has_no_nan(files, tmp_path, capsys, extra):
    """Source of truth: docs/conventions.md "Undefined statistics": the long-term file holds no NaN (loads at
    the ends 0 with <load>_defined False; gamma of a PM sea, spreading of a long-crested sea and n_cycles
    when years are given are absent instead of NaN); the defined stations equal the API result."""
    from stripcore.spectral.longterm import iacs_rec34, long_term
    out = tmp_path / "lt.nc"
    rc, _, err = run(["longterm", files / "rao.nc", "rec34", "-o", out, "-q", *extra], capsys)
    assert rc == 0 and err == []
    ds, bad = nan_report(out)
    assert bad == []
    assert "gamma" not in ds.attrs and "n_cycles" not in ds.attrs
    assert ("spreading" in ds.attrs) == (extra == [])
    L = ds.attrs["length"] if "length" in ds.attrs else io.read(files / "rao.nc").attrs["length"]
    for n in ("vertical_shear_force", "vertical_bending_moment"):
        assert not ds[f"{n}_defined"].sel(x=[-L / 2, L / 2], method="nearest").values.any()
        assert np.all(ds[f"{n}_most_probable_largest"].sel(x=-L / 2, method="nearest").values == 0.0)
    ref = long_term(io.read(files / "rao.nc"), iacs_rec34(), years=25, spreading=None if extra else 1.0)
    np.testing.assert_allclose(ds.vertical_bending_moment_most_probable_largest.values,
                               ref.vertical_bending_moment_most_probable_largest.values, rtol=1e-12)


def test_single_heading_with_spreading_warns_in_one_line(files, tmp_path, capsys):
    """Source of truth: issue rule "a single-heading RAO used with spreading warns that the spread energy is
    lumped into one heading (coverage as the seven-heading case reports it)": one stderr line
    ``stripcore: warning: ...`` naming the heading and the coverage, exit 0, for stats and longterm."""
    for argv in (["stats", files / "rao1.nc", "--hs", "5", "--tp", "10", "--spreading", "1", "-o", "", "-q"],
                 ["longterm", files / "rao1.nc", "rec34", "-o", "", "-q"]):
        rc, _, err = run(argv, capsys)
        assert rc == 0 and len(err) == 1, err
        assert err[0].startswith("stripcore: warning: the RAO has a single heading (180 deg)")
        assert "lumped" in err[0] and "% for 180 deg" in err[0]
    rc, _, err = run(["stats", files / "rao.nc", "--hs", "5", "--tp", "10", "--spreading", "1", "-o", "", "-q"],
                     capsys)
    assert rc == 0 and err == []


BAD_STATS = [
    (["--hs", "0", "--tp", "10"], "--hs 0 m: is zero"),
    (["--hs", "-5", "--tp", "10"], "--hs -5 m: is negative"),
    (["--hs", "nan", "--tp", "10"], "--hs nan m"),
    (["--hs", "inf", "--tp", "10"], "--hs inf m"),
    (["--hs", "5", "--tp", "0"], "--tp 0 s"),
    (["--hs", "5", "--tz", "-1"], "--tz -1 s"),
    (["--hs", "5", "--te", "nan"], "--te nan s"),
    (["--hs", "5", "--tp", "10", "--gamma", "0.5"], "gamma = 0.5 is outside"),
    (["--hs", "5", "--tp", "10", "--gamma", "100"], "gamma = 100 is outside"),
    (["--hs", "5", "--tp", "10", "--gamma", "nan"], "gamma"),
    (["--hs", "5", "--tp", "10", "--spectrum", "pm", "--gamma", "2"], "--gamma 2: applies to --spectrum jonswap"),
    (["--hs", "5", "--tp", "10", "--spreading", "-1"], "--spreading -1: is negative"),
    (["--hs", "5", "--tp", "10", "--spreading", "0"], "--spreading 0: is zero"),
    (["--hs", "5", "--tp", "10", "--spreading", "nan"], "--spreading nan"),
    (["--hs", "5", "--tp", "10", "--spreading-kind", "cos2s"], "--spreading-kind cos2s: needs --spreading"),
    (["--hs", "5", "--tp", "10", "--duration", "0"], "--duration 0 h: is zero"),
    (["--hs", "5", "--tp", "10", "--duration", "-3"], "--duration -3 h: is negative"),
    (["--hs", "5", "--tp", "10", "--duration", "nan"], "--duration nan h"),
    (["--hs", "5", "--tp", "10", "--station", "3.3", "--draft", "5", "--freeboard", "5"],
     "--station 3.3 m: x = 3.3 m is not an output position"),
    (["--hs", "5", "--tp", "10", "--station", "nan", "--draft", "5", "--freeboard", "5"], "--station nan m"),
    (["--hs", "5", "--tp", "10", "--station", "60.96"], "--station needs --draft and --freeboard"),
    (["--hs", "5", "--tp", "10", "--draft", "5"], "--draft: need --station"),
    (["--hs", "5", "--tp", "10", "--station", "60.96", "--draft", "-1", "--freeboard", "5"], "--draft -1 m"),
    (["--hs", "5", "--tp", "10", "--station", "60.96", "--draft", "5", "--freeboard", "5",
      "--threshold-velocity", "-1"], "--threshold-velocity -1 m/s"),
]


@pytest.mark.parametrize("argv,match", BAD_STATS, ids=[" ".join(a) for a, _ in BAD_STATS])
def test_bad_stats_options_are_one_line(files, tmp_path, capsys, argv, match):
    """Source of truth: docs/design.md "Bad input": exit 2, exactly one stderr line ``stripcore: error:``
    naming the option and a [rule: ...], no traceback, no output file."""
    out = tmp_path / "never.nc"
    rc, stdout, err = run(["stats", files / "rao.nc", *argv, "-o", out, "-q"], capsys)
    assert rc == 2 and len(err) == 1, err
    assert err[0].startswith("stripcore: error: ") and match in err[0] and "[rule: " in err[0]
    assert not out.exists()


BAD_LONGTERM = [
    (["rec34", "--years", "0"], "--years 0: is zero"),
    (["rec34", "--years", "inf"], "--years inf"),
    (["rec34", "--years", "nan"], "--years nan"),
    (["rec34", "--spreading", "-1"], "--spreading -1"),
    (["rec34", "--gamma", "2"], "--gamma 2: applies to --spectrum jonswap"),
    (["rec34", "--spectrum", "jonswap", "--gamma", "50"], "gamma = 50 is outside"),
    (["scatter.csv", "--total", "abc"], "--total abc"),
    (["scatter.csv", "--total", "0"], "--total 0"),
    (["scatter.csv", "--total", "0.5"], "sum to 2"),
    (["nope"], "nope: no such file"),
    (["."], "is a directory, not a scatter-diagram CSV"),
]


@pytest.mark.parametrize("argv,match", BAD_LONGTERM, ids=[" ".join(a) for a, _ in BAD_LONGTERM])
def test_bad_longterm_options_are_one_line(files, tmp_path, capsys, monkeypatch, argv, match):
    """Source of truth: docs/design.md "Bad input" (exit 2, one ``stripcore: error:`` line naming the option
    or file, no traceback, no output file)."""
    monkeypatch.chdir(files)
    out = tmp_path / "never.nc"
    rc, _, err = run(["longterm", "small.nc", *argv, "-o", out, "-q"], capsys)
    assert rc == 2 and len(err) == 1, err
    assert err[0].startswith("stripcore: error: ") and match in err[0]
    assert not out.exists()


@pytest.mark.parametrize("content,match", [
    ("Hs\\Tz,6,8\n1,0.5,abc\n2,0.25,0.25\n", "bad.csv, line 2: cell at Tz 8 s = 'abc' is not a number"),
    ("Hs\\Tz,6,8\n1,0.5\n", "bad.csv, line 2: 2 cells, expected 3"),
    ("Hs\\Tz,6,8\n0,0.5,0.5\n", "bad.csv, line 2: Hs = 0 m must be > 0"),
    ("Hs\\Tz,8,6\n1,0.5,0.5\n", "bad.csv, line 1: Tz values must increase strictly"),
    ("Hs\\Tz,6,8\n1,0.5,-0.5\n2,0.5,0.5\n", "bad.csv, line 2: cell (Hs 1 m, Tz 8 s) = -0.5 is negative"),
    ("Hs\\Tz,6,8\n1,0,0\n", "bad.csv: every cell is zero"),
    ("Hs\\Tz;6;8\n1;0,5;0,5\n", "semicolons"),
    ("", "bad.csv: no data"),
])
def test_bad_scatter_files_are_one_line(files, tmp_path, capsys, content, match):
    """Source of truth: the scatter CSV format of stripcore.spectral.longterm and docs/design.md "Bad input":
    one line naming the file, the line and the rule."""
    bad = tmp_path / "bad.csv"
    bad.write_text(content)
    rc, _, err = run(["longterm", files / "small.nc", bad, "-o", "", "-q"], capsys)
    assert rc == 2 and len(err) == 1 and match in err[0], err


def test_rao_files_that_are_not_rao_files(files, tmp_path, capsys):
    """Source of truth: docs/design.md "Bad input": an RAO file without responses, with NaN in a response, with
    headings in degrees, or a directory is refused in one line starting with the file name (exit 2), for
    both commands; -o naming the input file is refused and leaves the input unchanged."""
    ds = io.read(files / "small.nc")
    io.write(ds[["load_closure"]], tmp_path / "norsp.nc")
    h = ds.heave.values.copy()
    h[0, 1, 5] = np.nan
    bad = ds.copy()
    bad["heave"] = (ds.heave.dims, h, ds.heave.attrs)
    io.write(bad, tmp_path / "nan.nc", allow_nan=True)   # a NaN RAO from elsewhere
    io.write(ds.assign_coords(wave_direction=np.degrees(ds.wave_direction.values)).drop_vars("encounter_omega"),
             tmp_path / "deg.nc")
    io.write(ds.drop_vars("relative_motion"), tmp_path / "norel.nc")
    cases = [("norsp.nc", "no complex response variable"), ("nan.nc", "'heave' holds 1 non-finite"),
             ("deg.nc", "radians"), (".", "is a directory")]
    for name, match in cases:
        p = tmp_path / name
        for argv in (["stats", p, "--hs", "5", "--tp", "10", "-o", "", "-q"], ["longterm", p, "rec34", "-o", "", "-q"]):
            rc, _, err = run(argv, capsys)
            assert rc == 2 and len(err) == 1, (argv, err)
            assert err[0].startswith(f"stripcore: error: {p}: ") and match in err[0], err
    rc, _, err = run(["stats", tmp_path / "norel.nc", "--hs", "5", "--tp", "10", "--station", "30", "--draft", "5",
                      "--freeboard", "5", "-o", "", "-q"], capsys)
    assert rc == 2 and len(err) == 1 and "no relative_motion" in err[0]
    digest = hashlib.sha256((files / "small.nc").read_bytes()).hexdigest()
    for argv in (["stats", files / "small.nc", "--hs", "5", "--tp", "10", "-o", files / "small.nc"],
                 ["longterm", files / "small.nc", "rec34", "-o", files / "small.nc"],
                 ["longterm", files / "small.nc", files / "scatter.csv", "-o", files / "scatter.csv"]):
        rc, _, err = run(argv, capsys)
        assert rc == 2 and len(err) == 1 and "would overwrite the input" in err[0], err
    assert hashlib.sha256((files / "small.nc").read_bytes()).hexdigest() == digest


def test_standalone_entry_point_and_file_attributes(files, tmp_path, capsys):
    """Source of truth: docs/design.md "Bad input" for ``python -m stripcore.cli.spectral`` (the same one-line
    errors, exit 2) and docs/conventions.md "Undefined statistics" for the file attributes (None or NaN
    attributes are left out, others kept)."""
    rc = cli.main(["stats", str(files / "small.nc"), "--hs", "0", "--tp", "10", "-o", ""])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and err.startswith("stripcore: error: --hs 0 m")
    assert cli._file_attrs({"a": np.nan, "b": None, "c": 1.5, "d": "x", "e": np.float64(np.inf)}) == {"c": 1.5, "d": "x"}
    assert st.ROUNDOFF_RTOL == 1e-12
