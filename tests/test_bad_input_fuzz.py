"""Fuzz tests of the command line with damaged inputs (hypothesis), run in-process through ``stripcore.cli.main``.

Source of truth: docs/design.md "Bad input" and the ``stripcore.cli`` docstring. Whatever a damaged
long-format offsets CSV or case file holds, ``main`` returns (no exception escapes it); the status is 0
(the input was still valid) or 2 (bad input); with 2, standard error holds exactly one line beginning
``stripcore: error:`` and no traceback; with 0, nothing printed is NaN and every netCDF file written holds
no NaN. The damage is random mutation of a valid file: lines deleted, duplicated or garbled, columns
swapped, numbers replaced by random numbers, NaN, inf or nothing, other separators, values of other
types, misspelt keys, truncation.
"""
import contextlib
import io
import os
import re
import tempfile

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stripcore import io as sio
from stripcore.cli import main

SETTINGS = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow],
                    derandomize=False)
NAN_WORD = re.compile(r"\b(nan|inf)\b", re.IGNORECASE)


def wigley_csv(n_stations=7, n_points=6):
    """A valid long-format offsets CSV: a Wigley-like hull, L 60 m, B 8 m, T 4 m, z above the baseline."""
    length, beam, draft = 60.0, 8.0, 4.0
    lines = ["# length = 60.0", "# draft = 4.0", "# x_origin = midship", "station,x,y,z"]
    for i in range(n_stations):
        x = -length / 2 + length * i / (n_stations - 1)
        for j in range(n_points):
            z = 5.0 * j / (n_points - 1)
            y = beam / 2 * (1 - (2 * x / length) ** 2) * (1 - ((draft - min(z, draft)) / draft) ** 2)
            lines.append(f"{i + 1},{x:.3f},{y:.4f},{z:.3f}")
    return lines


CASE_LINES = [
    'title = "fuzz"',
    "[hull]",
    'offsets = "hull.csv"',
    "n_stations = 7",
    "[mass]",
    "kg = 2.5",
    "pitch_gyradius_over_length = 0.25",
    "[run]",
    "froude_number = [0.2]",
    "wave_direction_deg = [180]",
    "wavelength_over_length = [0.8, 1.2]",
    'section_method = "lewis"',
    "end_terms = true",
    "[output]",
    'netcdf = "out.nc"',
    'plot = ""',
]

GARBLE = st.text(alphabet="abcxyz019.,;=-+ \t\"'[]{}#eE", max_size=20)
NUMBER = st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=32).map(repr),
                   st.integers(-1000, 1000).map(str), st.sampled_from(["", "nan", "inf", "-inf", "-0", "1e300",
                                                                        "abc", "1,5", " "]))


def run_cli(args, cwd):
    """(status, stdout, stderr) of ``main(args)`` run in ``cwd``; an exception escaping main fails the test."""
    out, err = io.StringIO(), io.StringIO()
    old = os.getcwd()
    os.chdir(cwd)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                status = main(args)
            except SystemExit as e:  # argparse usage errors exit through SystemExit (2)
                status = e.code
    finally:
        os.chdir(old)
    return status, out.getvalue(), err.getvalue()


def check_outcome(status, stdout, stderr, cwd, label):
    """The contract: 0 with finite output files, or 2 with one ``stripcore: error:`` line."""
    assert status in (0, 2), f"{label}: exit {status}\n{stderr}"
    assert "Traceback" not in stderr, f"{label}:\n{stderr}"
    if status == 2:
        errors = [ln for ln in stderr.splitlines() if ln.startswith("stripcore: error:")]
        assert len(errors) == 1, f"{label}: error lines {errors!r}\n{stderr}"
        assert "\n" not in errors[0].strip()
        return
    assert not NAN_WORD.search(stdout), f"{label}: NaN printed\n{stdout}"
    for name in os.listdir(cwd):
        if name.endswith(".nc"):
            ds = sio.read(os.path.join(cwd, name))
            for k, v in ds.variables.items():
                if v.dtype.kind in "fc":
                    assert np.all(np.isfinite(v.values)), f"{label}: non-finite {k} in {name}"


def mutate_lines(lines, ops):
    """Apply (op, index, payload) mutations to a copy of ``lines`` (numbers and swaps hit data lines)."""
    lines = list(lines)
    for op, i, payload in ops:
        if not lines:
            break
        data = [j for j, ln in enumerate(lines) if ln[:1].isdigit()]
        i = data[i % len(data)] if op in ("number", "swap") and data else i % len(lines)
        if op == "delete":
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, lines[i])
        elif op == "garble":
            lines[i] = payload
        elif op == "swap":
            cells = lines[i].split(",")
            if len(cells) >= 2:
                a, b = len(payload) % len(cells), (len(payload) + 1) % len(cells)
                cells[a], cells[b] = cells[b], cells[a]
                lines[i] = ",".join(cells)
        elif op == "number":
            cells = lines[i].split(",")
            cells[len(payload) % len(cells)] = payload
            lines[i] = ",".join(cells)
        elif op == "separator":
            lines[i] = lines[i].replace(",", ";" if len(payload) % 2 else "\t")
        elif op == "truncate":
            lines[i] = lines[i][: len(payload)]
    return lines


CSV_OPS = st.lists(st.tuples(st.sampled_from(["delete", "duplicate", "garble", "swap", "number", "separator",
                                              "truncate"]),
                             st.integers(0, 10_000), st.one_of(GARBLE, NUMBER)), min_size=1, max_size=4)


@SETTINGS
@given(ops=CSV_OPS, swap_all=st.booleans())
def test_damaged_offsets_csv_hull_info(ops, swap_all):
    """`stripcore hull info` on a damaged offsets CSV: exit 0 with finite figures, or 2 with one error line."""
    lines = wigley_csv()
    if swap_all:  # the y and z columns swapped in every line (the header too)
        lines = [",".join([c[0], c[1], c[3], c[2]]) if len(c := ln.split(",")) == 4 else ln for ln in lines]
    lines = mutate_lines(lines, ops)
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "hull.csv"), "w", newline="") as f:
            f.write("\n".join(lines) + "\n")
        status, out, err = run_cli(["hull", "info", "hull.csv"], d)
        check_outcome(status, out, err, d, f"ops={ops!r} swap_all={swap_all}")


TOML_VALUES = st.one_of(
    st.integers(-5, 40).map(str), st.floats(-50, 50, allow_nan=False).map(lambda v: f"{v:.3g}"),
    st.sampled_from(["nan", "inf", "-inf", "true", "false", '"false"', '"true"', '"six"', '""', "[]", "[1, 2]",
                     '["a"]', "{ start = 0.3, stop = 3.0, num = -5 }", "{ start = 0.5, stop = 2.0, num = 3 }",
                     "{ a = 1 }", '"lewiss"', '"frank"', '"modified"', '"stf"', '"hull.csv"', '"out.nc"', "0",
                     "-0.0", "1e300", "[0.0, 0.5]", "[-1.0]", "[90, 180]", "[0.1, 1e3]"]))

TOML_OPS = st.lists(
    st.tuples(st.sampled_from(["delete", "duplicate", "garble", "value", "rename", "insert", "truncate"]),
              st.integers(0, 10_000), GARBLE, TOML_VALUES), min_size=1, max_size=3)


def mutate_case(ops):
    lines = list(CASE_LINES)
    for op, i, text, value in ops:
        if not lines:
            break
        keyed = [j for j, ln in enumerate(lines) if "=" in ln]
        i = keyed[i % len(keyed)] if op in ("value", "rename") and keyed else i % len(lines)
        if op == "delete":
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, lines[i])
        elif op == "garble":
            lines[i] = text.replace("/", "")
        elif op == "value" and "=" in lines[i]:
            lines[i] = lines[i].split("=", 1)[0] + "= " + value
        elif op == "rename" and "=" in lines[i]:
            key, rest = lines[i].split("=", 1)
            key = key.strip()
            k = len(text) % max(len(key), 1)
            lines[i] = key[:k] + key[k + 1:] + (text[:1] if text[:1].isalpha() else "") + " =" + rest
        elif op == "insert":
            lines.insert(i, f"{text.strip() or 'x'} = {value}" if "=" not in text else text)
        elif op == "truncate":
            lines = lines[:i]
    return lines


@contextlib.contextmanager
def case_directory(case_lines):
    """A temporary directory holding the tiny Wigley ``hull.csv`` and ``case.toml`` made of ``case_lines``."""
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "hull.csv"), "w") as f:
            f.write("\n".join(wigley_csv()) + "\n")
        with open(os.path.join(d, "case.toml"), "w") as f:
            f.write("\n".join(case_lines) + "\n")
        yield d


@SETTINGS
@given(ops=TOML_OPS)
def test_damaged_case_file_rao(ops):
    """`stripcore rao` on a damaged tiny case file: exit 0 with a NaN-free out.nc, or 2 with one error line."""
    lines = mutate_case(ops)
    with case_directory(lines) as d:
        status, out, err = run_cli(["rao", "case.toml", "-q", "--no-plot"], d)
        check_outcome(status, out, err, d, "case file:\n" + "\n".join(lines))


def test_valid_inputs_run():
    """The unmutated CSV and case file are valid: exit 0, the figures and out.nc finite (the fuzz's baseline)."""
    with case_directory(CASE_LINES) as d:
        status, out, err = run_cli(["hull", "info", "hull.csv"], d)
        assert status == 0, err
        assert "7 stations" in out
        status, out, err = run_cli(["rao", "case.toml", "-q", "--no-plot"], d)
        assert status == 0, err
        check_outcome(status, out, err, d, "valid")
        assert os.path.exists(os.path.join(d, "out.nc"))


@pytest.mark.parametrize("line", ["kg = [1, 2]", 'kg = "six"', "kg = true"])
def test_wrong_type_is_one_line(line):
    """A wrong type in the case file (the rule: one line naming the file and the key, exit 2)."""
    lines = [line if ln.startswith("kg =") else ln for ln in CASE_LINES]
    with case_directory(lines) as d:
        status, out, err = run_cli(["rao", "case.toml", "-q", "--no-plot"], d)
        check_outcome(status, out, err, d, line)
        assert status == 2 and "case.toml" in err and "kg" in err


KEYED = [j for j, ln in enumerate(CASE_LINES) if "=" in ln]


@SETTINGS
@given(changes=st.lists(st.tuples(st.sampled_from(KEYED), TOML_VALUES), min_size=1, max_size=2))
def test_case_file_values_of_any_type(changes):
    """`stripcore rao` with one or two values of the tiny case replaced by values of any type or range."""
    lines = list(CASE_LINES)
    for j, value in changes:
        lines[j] = lines[j].split("=", 1)[0] + "= " + value
    with case_directory(lines) as d:
        status, out, err = run_cli(["rao", "case.toml", "-q", "--no-plot"], d)
        check_outcome(status, out, err, d, "case file:\n" + "\n".join(lines))
