"""``stripcore hull info`` options (stripcore.cli.hull_info), driven in-process through stripcore.cli.main.

Sources of truth: the option table of :mod:`stripcore.cli.hull_info` (an option either changes the hull as it
says or is refused with one line and exit status 2, never ignored); the hulls the API builds with the same
arguments; the rule of docs/design.md "Bad input" (one line ``stripcore: error: ...``, no traceback).
"""
import os
import re
import shutil

import pytest

import stripcore
from stripcore.cli import main
from stripcore.hull import embedded
from stripcore.readers import read_offsets_csv, read_series60_table

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
S60 = os.path.join(ROOT, "stripcore", "data", "series60", "series60_cb070_4212W_offsets_fraction.csv")
KCS_VALIDATION = os.path.join(ROOT, "validation", "kcs_nmri_offsets", "kcs_offsets_body_plan.csv")


def run(capsys, *args):
    """Exit status, stdout and stderr of ``stripcore hull info ARGS``."""
    try:
        rc = main(["hull", "info", *map(str, args)])
    except SystemExit as e:
        rc = e.code
    out, err = capsys.readouterr()
    return rc, out, err


def refused(capsys, *args, words=()):
    """Run, and check the one-line refusal: exit 2, one stderr line starting 'stripcore: error:', with ``words``."""
    rc, out, err = run(capsys, *args)
    assert rc == 2, (args, out, err)
    assert len(err.strip().splitlines()) == 1 and err.startswith("stripcore: error:"), err
    assert "Traceback" not in err and out == ""
    for w in words:
        assert w in err, (w, err)
    return err


def value(out, label):
    """The number printed after ``label`` in the hydrostatics table."""
    m = re.search(rf"^{re.escape(label)}\s+([-+0-9.eE]+)", out, re.M)
    assert m, (label, out)
    return float(m.group(1))


def long_csv(tmp_path, name="hull.csv"):
    p = tmp_path / name
    stripcore.readers.write_offsets_csv(embedded.series60(0.7, n_stations=15), p)
    return p


def test_series60_table_needs_length_beam_and_draft(capsys, tmp_path):
    """A Series 60 fractional table without --length/--beam/--draft is refused naming the missing options; with
    them it is the hull read_series60_table builds (same displacement printed)."""
    refused(capsys, S60, words=["--length, --beam and --draft", "missing --length, --beam, --draft"])
    refused(capsys, S60, "--length", 100, "--draft", 5, words=["missing --beam"])
    rc, out, err = run(capsys, S60, "--length", 100, "--beam", 14, "--draft", 5.6)
    assert rc == 0, err
    ref = read_series60_table(S60, length=100.0, beam=14.0, draft=5.6)
    assert value(out, "displaced volume") == pytest.approx(ref.volume, rel=1e-5)
    assert value(out, "beam B") == pytest.approx(14.0, abs=1e-4)
    # a file whose name starts like an embedded hull is read as the file
    p = tmp_path / "series60_mine.csv"
    shutil.copy(S60, p)
    refused(capsys, p, words=["series60_mine.csv", "--beam"])


def test_beam_refused_for_a_long_format_csv(capsys, tmp_path):
    """--beam has no meaning for a long-format CSV (it holds its half-breadths): refused, not ignored;
    --length/--draft there override the header as read_offsets_csv(length=, draft=) does."""
    p = long_csv(tmp_path)
    refused(capsys, p, "--beam", 20, words=["hull.csv", "--beam", "long-format"])
    rc, out, err = run(capsys, p, "--draft", 5.0)
    assert rc == 0, err
    assert value(out, "draft T") == pytest.approx(5.0, abs=1e-4)
    assert value(out, "displaced volume") == pytest.approx(read_offsets_csv(p, draft=5.0).volume, rel=1e-5)


def test_beam_and_draft_apply_to_embedded_series60_and_wigley(capsys):
    """--beam/--draft/--length are applied to series60: and wigley: specs (printed B, T, L are the values given;
    the displacement is that of the API hull with the same arguments)."""
    rc, out, err = run(capsys, "series60:0.70", "--beam", 20, "--draft", 8)
    assert rc == 0, err
    assert value(out, "beam B") == pytest.approx(20.0, abs=1e-4) and value(out, "draft T") == pytest.approx(8.0)
    assert value(out, "displaced volume") == pytest.approx(embedded.series60(0.7, beam=20, draft=8).volume, rel=1e-5)
    rc, out, err = run(capsys, "wigley:III", "--length", 6, "--beam", 0.5, "--draft", 0.25)
    assert rc == 0, err
    assert value(out, "length between perpendiculars L") == pytest.approx(6.0)
    assert value(out, "beam B") == pytest.approx(0.5, abs=1e-4)
    assert value(out, "displaced volume") == pytest.approx(
        embedded.wigley("III", length=6, beam=0.5, draft=0.25).volume, rel=1e-5)


@pytest.mark.parametrize("spec", ["series60", "wigley", "kcs", "file"])
@pytest.mark.parametrize("n", [0, -4, 2])
def test_n_stations_below_three_is_refused(capsys, tmp_path, spec, n):
    """--n-stations must be an integer >= 3 for every hull (0 was ignored, negatives reached the quadrature)."""
    target = long_csv(tmp_path) if spec == "file" else spec
    refused(capsys, target, "--n-stations", n, words=["--n-stations", ">= 3", str(n)])


def test_n_stations_is_applied(capsys, tmp_path):
    """--n-stations N gives N stations (printed) for an embedded hull and a file."""
    for target in ("series60", long_csv(tmp_path)):
        rc, out, err = run(capsys, target, "--n-stations", 3)
        assert rc == 0 and " 3 stations " in out, (out, err)


@pytest.mark.parametrize("args, words", [
    (["kcs", "--length", 100], ["--length", "KCS", "230"]),
    (["kcs", "--beam", 30], ["--beam", "KCS"]),
    (["kcs", "--draft", 9], ["--draft", "KCS"]),
    (["series60", "--x-origin", "AP"], ["--x-origin", "long-format offsets CSV"]),
    (["wigley", "--detached", "drop"], ["--detached", "long-format offsets CSV"]),
    (["series60", "--length", 0], ["--length", "positive"]),
    (["series60", "--length", "nan"], ["--length", "positive"]),
    (["series60", "--draft", "-3"], ["--draft", "positive"]),
    (["series60:abc"], ["series60:abc", "not a number"]),
    (["kcs:2"], ["kcs:2"]),
    (["series60", "--detached", "glue"], ["--detached", "invalid choice"]),
    (["series60", "--n-stations", "many"], ["--n-stations", "invalid int"]),
    (["series60", "--n-stations", 10001], ["--n-stations", "10000", "MAX_STATIONS"]),
])
def test_options_that_do_not_apply_are_refused(capsys, args, words):
    """Every unusable option/hull combination -> one line naming the option, exit 2."""
    refused(capsys, *args, words=words)


def test_case_file_takes_no_hull_options(capsys, tmp_path):
    """A TOML case file sets its hull in [hull]: --length/--n-stations/... are refused, not silently ignored."""
    case = tmp_path / "case.toml"
    case.write_text('[hull]\nembedded = "wigley"\nvariant = "III"\nn_stations = 21\n')
    for opt, v in (("--length", 5), ("--n-stations", 30), ("--draft", 1), ("--detached", "drop")):
        refused(capsys, case, opt, v, words=["case.toml", opt, "[hull]"])
    rc, out, err = run(capsys, case)
    assert rc == 0 and "Wigley III: 21 stations" in out, err


def test_detached_reads_the_repository_kcs_offsets(capsys):
    """The repository's KCS offsets (validation/kcs_nmri_offsets) need --detached: without it the refusal says so;
    with --detached bridge the hull is the embedded KCS (same file, same rule), displacement equal; --detached drop
    gives less volume than bridge (the boss and bulb parts below the last centreline point are left out)."""
    dims = ["--length", 230, "--draft", 10.8]
    refused(capsys, KCS_VALIDATION, *dims, words=["kcs_offsets_body_plan.csv", "--detached", "touches-centreline"])
    rc, out, err = run(capsys, KCS_VALIDATION, *dims, "--detached", "bridge")
    assert rc == 0, err
    vb = value(out, "displaced volume")
    assert vb == pytest.approx(embedded.kcs().volume, rel=1e-5)
    rc, out, err = run(capsys, KCS_VALIDATION, *dims, "--detached", "drop")
    assert rc == 0 and "dropped" in out, err
    assert value(out, "displaced volume") < vb
    # a bare --detached is bridge (as the embedded KCS is read)
    rc, out, err = run(capsys, KCS_VALIDATION, *dims, "--detached")
    assert rc == 0 and value(out, "displaced volume") == vb, err
    # without the particulars (not in the file) the refusal names the option and the KCS values
    refused(capsys, KCS_VALIDATION, "--detached", words=["length is not given", "--length", "230 m", "10.8 m"])


def test_damaged_files_through_the_command_line(capsys, tmp_path):
    """Damaged and foreign offsets files through `stripcore hull info`: each one line naming the file, exit 2."""
    good = (tmp_path / "x.csv")
    stripcore.readers.write_offsets_csv(embedded.series60(0.7, n_stations=9), good)
    text = good.read_text()
    cases = {
        "semicolon.csv": text.replace(",", ";").encode(),
        "latin1.csv": ("# Länge\n" + text).encode("latin-1"),
        "binary.csv": bytes(range(256)) * 4,
        "utf16.csv": text.encode("utf-16"),
        "empty.csv": b"",
        "nan.csv": text.replace("\n3,", "\n3,nan,", 1).encode(),
    }
    for name, data in cases.items():
        p = tmp_path / name
        p.write_bytes(data)
        refused(capsys, p, words=[name])
    bom = tmp_path / "bom.csv"
    bom.write_bytes(b"\xef\xbb\xbf" + text.encode())
    rc, out, err = run(capsys, bom)
    assert rc == 0 and value(out, "displaced volume") == pytest.approx(read_offsets_csv(good).volume, rel=1e-5)


def test_hull_without_a_subcommand_is_a_usage_error(capsys):
    """Source of truth: the exit statuses of stripcore.cli (2 = bad input, one line): ``stripcore hull``
    alone does nothing, so it must not exit 0 as if it had succeeded."""
    assert main(["hull"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("stripcore: error: hull: a subcommand is needed")
