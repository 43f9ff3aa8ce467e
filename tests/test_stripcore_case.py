"""TOML case files (stripcore.io.case): strict types, enumerations, booleans, keys, outputs and mass checks.

Sources of truth: the rules of docs/design.md "Bad input" and README.md "Case files" (every bad input is one
line naming file, line, table and key and the rule broken; the whole file is checked before any computation;
booleans are TOML booleans; enumerations name their allowed values; unknown keys suggest the nearest name;
two outputs may not be the same file), and the TOML specification (the line a key is written on).
"""
import os

import numpy as np
import pytest

import stripcore
from stripcore.cli import main
from stripcore.errors import CaseError, HullInputError, MassError
from stripcore.io import case as case_module
from stripcore.io.case import check_outputs, load_hull, read_case

S60 = '[hull]\nembedded = "series60"\n'


def write(tmp_path, text, name="case.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def one_line_error(tmp_path, text, cls=HullInputError):
    with pytest.raises(cls) as ei:
        read_case(write(tmp_path, text))
    msg = str(ei.value)
    assert "\n" not in msg and msg.startswith("case.toml"), msg
    return ei.value


# (case-file text, the table-and-key it must name, its line in the file, words of the rule)
BAD = [
    (S60 + "[mass]\nkg = [1, 2]\n", "[mass] kg", 4, "expected a number, got a list [1, 2]"),
    (S60 + '[mass]\nkg = "six"\n', "[mass] kg", 4, "expected a number, got a string 'six'"),
    (S60 + "[mass]\nkg = nan\n", "[mass] kg", 4, "finite"),
    (S60 + "[mass]\npitch_gyradius = -3.0\n", "[mass] pitch_gyradius", 4, "> 0"),
    (S60 + "[output]\nnetcdf = 5\n", "[output] netcdf", 4, "expected a string, got an integer 5"),
    (S60 + "[run]\nwavelength_over_length = { start = 0.3, stop = 3.0, num = -5 }\n",
     "[run] wavelength_over_length", 4, "num"),
    (S60 + "[run]\nwavelength_over_length = { start = 0.3, stop = 3.0, num = 2.5 }\n",
     "[run] wavelength_over_length", 4, "integer"),
    (S60 + "[run]\nwavelength_over_length = { start = 0.3, stop = 3.0 }\n", "[run] wavelength_over_length", 4,
     "missing ['num']"),
    (S60 + "[run]\nomega = [0.5, [1.0]]\n", "[run] omega", 4, "item 1: expected a number"),
    (S60 + "[run]\nomega = []\n", "[run] omega", 4, "empty list"),
    (S60 + "[run]\nomega = [0.5, -1.0]\n", "[run] omega", 4, "> 0"),
    (S60 + "[run]\nfroude_number = -0.2\n", "[run] froude_number", 4, ">= 0"),
    (S60 + '[run]\nend_terms = "false"\n', "[run] end_terms", 4, "expected true or false"),
    (S60 + "[run]\nend_terms = 0\n", "[run] end_terms", 4, "expected true or false"),
    (S60 + '[run]\ntheory = "modifed"\n', "[run] theory", 4, "did you mean 'modified'"),
    (S60 + '[run]\nsection_method = "lewiss"\n', "[run] section_method", 4, "'lewis'"),
    (S60 + '[run]\nfrequencies = "fast"\n', "[run] frequencies", 4, "'auto', 'exact', 'table'"),
    (S60 + '[run]\nexcitation = "froude"\n', "[run] excitation", 4, "'relative_motion', 'stf'"),
    (S60 + "[run]\nwave_direction = [3.14, 180]\n", "[run] wave_direction", 4, "degrees"),
    (S60 + "[run]\ncuts_over_length = [25]\n", "[run] cuts_over_length", 4, "[-1, 1]"),
    (S60 + "n_stations = 2\n", "[hull] n_stations", 3, ">= 3"),
    (S60 + "n_stations = 21.0\n", "[hull] n_stations", 3, "integer"),
    (S60 + "block_coefficient = 0.9\n", "[hull] block_coefficient", 3, "[0.6, 0.8]"),
    ('[hull]\nembedded = "kcs"\nlength = 100.0\n', "[hull] length", 3, "does not apply"),
    (S60 + 'variant = "II"\n', "[hull] variant", 3, "does not apply"),
    ('[hull]\nembedded = "wigley"\nvariant = "V"\n', "[hull] variant", 3, "'I', 'II', 'III', 'IV'"),
    ('[hull]\nembedded = "serie60"\n', "[hull] embedded", 2, "did you mean 'series60'"),
    (S60 + "[mass]\nkgg = 6.0\n", "in [mass] (did you mean 'kg'?)", 4, "unknown key 'kgg'"),
    (S60 + "[mas]\nkg = 6.0\n", "unknown table 'mas' (did you mean 'mass'?)", 3, "unknown table"),
    (S60 + "[mass]\naccept_unusual_mass = \"yes\"\n", "[mass] accept_unusual_mass", 4, "expected true or false"),
    ('title = ["a"]\n' + S60, "[top level] title", 1, "expected a string"),
    (S60 + "[run]\nomega = [1.0]\nwavelength_over_length = [1.0]\n", "[run] omega", 4, "not both"),
]


@pytest.mark.parametrize("text, where, line, words", BAD)
def test_bad_value_is_one_line_naming_file_line_table_key(tmp_path, text, where, line, words):
    """Each bad value of the table above: one line naming the file, the line of the key in the file (counted
    in the text itself), the table and key, and what was expected."""
    e = one_line_error(tmp_path, text)
    msg = str(e)
    assert where in msg and words in msg, msg
    assert e.line == line and f"case.toml, line {line}:" in msg, msg
    assert isinstance(e, ValueError) and "[rule: " in msg


def test_toml_syntax_error_names_line_and_column(tmp_path):
    """A TOML syntax error: one line with the file, the line and the column of the fault."""
    e = one_line_error(tmp_path, S60 + "[mass]\nkg = \n")
    assert e.rule == "toml-syntax" and e.line == 4 and "line 4, column" in str(e)
    e = one_line_error(tmp_path, "[hull\nembedded = 1\n")
    assert e.rule == "toml-syntax" and e.line == 1


def test_encoding_bom_accepted_binary_refused(tmp_path):
    """UTF-8 with a byte-order mark (Windows editors) reads; bytes that are not UTF-8 are one line."""
    p = tmp_path / "case.toml"
    p.write_bytes(b"\xef\xbb\xbf" + S60.encode())
    assert read_case(p).hull.name == "Series 60 Cb 0.70"
    p.write_bytes(b"[hull]\nembedded = \"series60\"\ntitle = \"\xe9\"\n")
    with pytest.raises(CaseError, match=r"case.toml, line 3: not UTF-8"):
        read_case(p)


def test_whole_file_checked_before_the_hull_is_built(tmp_path, monkeypatch):
    """A type error anywhere in the file is reported before the hull is read or built (no computation)."""
    calls = []
    monkeypatch.setattr(case_module, "read_hull", lambda *a, **k: calls.append(a))
    monkeypatch.setattr(case_module.embedded, "series60", lambda *a, **k: calls.append(a))
    write(tmp_path, "hull.csv", name="hull.csv")
    for text in ('[hull]\noffsets = "hull.csv"\n[output]\nplot = 3\n',
                 S60 + '[run]\nend_terms = "no"\n',
                 S60 + '[run]\ntheory = "x"\n[mass]\nkg = 6.0\n'):
        with pytest.raises(CaseError):
            read_case(write(tmp_path, text))
    assert calls == []


def test_booleans_and_enumerations_are_applied(tmp_path):
    """Valid booleans and enumerations reach rao() unchanged (end_terms false is False, not True)."""
    c = read_case(write(tmp_path, S60 + '[run]\nend_terms = false\nfrequencies = "exact"\ntheory = "modified"\n'
                        'section_method = "conformal"\nwave_direction_deg = 90\n'))
    assert c.run["end_terms"] is False and c.run["frequencies"] == "exact" and c.run["theory"] == "modified"
    assert c.run["section_method"] == "conformal"
    np.testing.assert_allclose(c.run["wave_direction"], [np.pi / 2])
    c = read_case(write(tmp_path, S60 + "[run]\nwavelength_over_length = { start = 0.5, stop = 2.0, num = 4 }\n"))
    np.testing.assert_allclose(c.run["wavelength_over_length"], [0.5, 1.0, 1.5, 2.0])


def test_same_output_twice_and_output_over_input_refused(tmp_path, monkeypatch):
    """The netCDF file and the plot may not be the same file, nor the case file; the plot needs a known format."""
    monkeypatch.chdir(tmp_path)                  # outputs are relative to the current directory
    e = one_line_error(tmp_path, S60 + '[output]\nnetcdf = "out.png"\nplot = "./out.png"\n', CaseError)
    assert e.rule == "same-output"
    e = one_line_error(tmp_path, S60 + '[output]\nnetcdf = "case.toml"\nplot = ""\n', CaseError)
    assert e.rule == "output-is-input"
    e = one_line_error(tmp_path, S60 + '[output]\nplot = "rao.txt"\n', CaseError)
    assert e.rule == "plot-format" and ".png" in str(e)
    with pytest.raises(CaseError, match="same-output"):
        check_outputs(str(tmp_path / "a.nc"), os.path.join(str(tmp_path), "sub", "..", "a.nc"))
    check_outputs("a.nc", "a.png")
    check_outputs("a.nc", None)


def test_implausible_kg_names_case_table_key_and_slip(tmp_path):
    """KG typed in mm on a 7 m draught: one line naming case file, [mass] kg and its line, the value, the
    draught and the slip; accept_unusual_mass keeps an unusual KG but never GM_L <= 0."""
    e = one_line_error(tmp_path, S60 + "[mass]\nkg = 6500\n", MassError)
    msg = str(e)
    assert msg.startswith("case.toml, line 4: [mass] kg: KG = 6500 m") and "mm" in msg and "T = 6.967 m" in msg
    assert "accept_unusual_mass" in msg and e.rule == "kg-implausible"
    hull = read_case(write(tmp_path, S60 + "[mass]\nkg = 22.0\naccept_unusual_mass = true\n")).hull
    assert hull.mass.kg == 22.0
    e = one_line_error(tmp_path, S60 + "[mass]\nkg = 6500\naccept_unusual_mass = true\n", MassError)
    assert e.rule == "gm-l-not-positive" and "GM_L" in str(e)
    # the command-line flag overrides the file
    assert read_case(write(tmp_path, S60 + "[mass]\nkg = 22.0\n"), accept_unusual_mass=True).hull.mass.kg == 22.0


def test_gyradius_ratio_as_percentage_refused(tmp_path):
    """pitch_gyradius_over_length = 25 (a percentage) names the key and the plausible 0.25."""
    e = one_line_error(tmp_path, S60 + "[mass]\npitch_gyradius_over_length = 25\n", MassError)
    assert "[mass] pitch_gyradius_over_length" in str(e) and "0.25" in str(e) and e.line == 4


def test_offsets_errors_name_the_case_too(tmp_path):
    """An error met while building the hull from its offsets names the offsets file and point, and the case."""
    write(tmp_path, "# length = 10\n# draft = 1\nstation,x,y,z\n1,-5,0,0\n1,-5,0,1\n2,0,0,0\n2,0,-1,0.5\n2,0,1,1\n"
          "3,5,0,0\n3,5,0,1\n", name="bad.csv")
    with pytest.raises(HullInputError) as ei:
        read_case(write(tmp_path, '[hull]\noffsets = "bad.csv"\n'))
    msg = str(ei.value)
    assert msg.startswith("bad.csv, station 2") and "point 1" in msg and "case.toml [hull]" in msg
    assert "\n" not in msg


def test_keys_of_the_offsets_kind(tmp_path):
    """beam does not apply to a long-format CSV (its offsets give it); x_origin does."""
    from stripcore.hull.readers import write_offsets_csv
    write_offsets_csv(stripcore.hulls.wigley("III", n_stations=11), tmp_path / "w.csv")
    e = one_line_error(tmp_path, '[hull]\noffsets = "w.csv"\nbeam = 3.0\n', CaseError)
    assert "[hull] beam" in str(e) and "long-format" in str(e)
    h = read_case(write(tmp_path, '[hull]\noffsets = "w.csv"\nx_origin = "midship"\n')).hull
    assert h.n_stations == 11


def test_load_hull_refuses_options_with_a_case_file(tmp_path):
    """Options given with a case file are refused, not ignored (the file's [hull] gives them)."""
    p = write(tmp_path, S60)
    assert load_hull(p).name == "Series 60 Cb 0.70"
    with pytest.raises(CaseError, match="n_stations"):
        load_hull(p, n_stations=21)


def test_cli_one_line_errors_and_flags(tmp_path, capsys, monkeypatch):
    """`stripcore rao`: a bad case file gives exit status 2 and one line; -o equal to --plot is refused
    before any computation; --frequencies and --accept-unusual-mass reach the run."""
    monkeypatch.chdir(tmp_path)
    write(tmp_path, S60 + '[run]\nend_terms = "false"\n')
    assert main(["rao", "case.toml"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("stripcore: error: case.toml, line 4: [run] end_terms") and "\n" not in err
    write(tmp_path, S60 + "n_stations = 11\n[mass]\nkg = 22.0\n[run]\nomega = [0.6, 0.7]\n[output]\nplot = \"\"\n")
    assert main(["rao", "case.toml", "-q", "-o", "x.png", "--plot", "x.png"]) == 2
    assert "same-output" in capsys.readouterr().err and not (tmp_path / "x.png").exists()
    assert main(["rao", "case.toml", "-q"]) == 2
    assert "kg-implausible" in capsys.readouterr().err
    assert main(["rao", "case.toml", "-q", "--accept-unusual-mass", "--frequencies", "table"]) == 0
    ds = stripcore.io.read(tmp_path / "rao.nc")
    assert ds.attrs["kg"] == 22.0 and ds.attrs["section_frequencies"] == "table"


def test_counts_bounded(tmp_path):
    """A station count or grid size far beyond any strip-theory run (a typo) is refused before allocating."""
    e = one_line_error(tmp_path, S60 + "n_stations = 1000000000\n", CaseError)
    assert "[hull] n_stations" in str(e) and str(case_module.MAX_STATIONS) in str(e)
    e = one_line_error(tmp_path, S60 + "[run]\nomega = { start = 0.1, stop = 2.0, num = 1000000000 }\n", CaseError)
    assert "[run] omega" in str(e) and "num" in str(e)


def test_unwritable_output_refused_before_the_computation(tmp_path, monkeypatch, capsys):
    """Source of truth: docs/design.md (Bad input: a file-system fault is one line, exit 1; outputs are
    checked before any computation): an output into a missing directory stops ``stripcore rao`` before
    ``rao()`` is called, naming the target."""
    import importlib
    rao_module = importlib.import_module("stripcore.strip.rao")      # the module, not the function
    monkeypatch.chdir(tmp_path)
    called = []
    monkeypatch.setattr(rao_module, "rao", lambda *a, **k: called.append(1))
    assert main(["rao", "-o", "nodir/x.nc", "--no-plot", "-q"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["stripcore: error: cannot write nodir/x.nc: directory 'nodir' does not exist"]
    assert not called
    (tmp_path / "d").mkdir()
    assert main(["rao", "-o", "d", "--no-plot", "-q"]) == 1
    assert "d" in capsys.readouterr().err and not called
