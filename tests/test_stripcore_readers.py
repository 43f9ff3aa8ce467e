"""Offsets readers (stripcore.readers) and their error messages.

Source of truth: docs/design.md 'Bad input': every damaged offsets file gives a
ValueError subclass naming the file, the station and the point (and the rule); a good file reads back
exactly (write_offsets_csv -> read_offsets_csv reproduces the hull's volume to round-off).
"""
import os

import numpy as np
import pytest

import stripcore
from stripcore.case import read_case
from stripcore.errors import HullInputError, MassError, OffsetsError
from stripcore.readers import read_hull, read_offsets_csv, read_series60_table, write_offsets_csv

L, T = 60.0, 4.0
HEADER = ["# test hull", f"# length = {L}", f"# draft = {T}", "# x_origin = AP", "# units = m", "station,x,y,z"]


def good_rows():
    rows = []
    xs = np.linspace(0, L, 7)
    for i, x in enumerate(xs):
        f = 1 - (2 * x / L - 1) ** 2
        pts = [(0.0, 0.0), (3.0 * f, 0.0), (4.5 * f, 0.5 * T), (5.0 * f, T), (5.2 * f, 1.3 * T)]
        if f == 0:
            pts = [(0.0, 0.0), (0.0, 1.3 * T)]
        for y, z in pts:
            rows.append([str(i + 1), repr(float(x)), repr(float(y)), repr(float(z))])
    return rows


def write(tmp_path, rows, name="hull.csv", header=HEADER):
    p = tmp_path / name
    p.write_text("\n".join(header + [",".join(r) for r in rows]) + "\n")
    return p


def test_good_file_reads_and_round_trips(tmp_path):
    """A good long-format file reads; write_offsets_csv -> read_offsets_csv is exact."""
    h = read_offsets_csv(write(tmp_path, good_rows()))
    assert h.n_stations == 7 and h.area[0] == 0 and h.area[-1] == 0
    assert h.x[0] == -L / 2 and any("AP" in n for n in h.notes)
    p = tmp_path / "again.csv"
    write_offsets_csv(h, p)
    h2 = read_offsets_csv(p)
    assert h2.volume == h.volume and np.array_equal(h2.x, h.x)
    s60 = stripcore.hulls.series60(0.7, n_stations=15)
    write_offsets_csv(s60, tmp_path / "s60.csv", x_origin="AP")
    assert read_hull(tmp_path / "s60.csv").volume == pytest.approx(s60.volume, rel=1e-14)


def _damage(kind):
    rows = good_rows()
    header = list(HEADER)
    st3 = [r for r in rows if r[0] == "3"]
    i3 = rows.index(st3[0])
    if kind == "missing-stations":
        rows = [r for r in rows if r[0] != "4"]
    elif kind == "unsorted-x":
        for r in rows:
            if r[0] == "3":
                r[1] = repr(float(r[1]) + 25.0)
    elif kind == "nan":
        rows[i3 + 2][2] = "nan"
    elif kind == "not-a-number":
        rows[i3 + 2][3] = "4,5".replace(",", ";")
    elif kind == "negative-half-breadth":
        rows[i3 + 2][2] = "-0.3"
    elif kind == "mixed-units":
        for r in rows:
            if r[0] == "3":
                r[2] = repr(float(r[2]) * 1000)
                r[3] = repr(float(r[3]) * 1000)
    elif kind == "above-waterline":
        for r in rows:
            if r[0] == "3":
                r[3] = repr(float(r[3]) + 2 * T)
    elif kind == "duplicated-station":
        x2 = [r for r in rows if r[0] == "2"][0][1]
        for r in rows:
            if r[0] == "3":
                r[1] = x2
    elif kind == "empty-file":
        return [], []
    elif kind == "wrong-columns":
        header[-1] = "station,x,half_b,z"
    elif kind == "non-monotonic-depth":
        rows[i3 + 1], rows[i3 + 2] = rows[i3 + 2], rows[i3 + 1]
    elif kind == "non-contiguous-station":
        r = rows.pop(i3)
        rows.append(r)
    elif kind == "x-not-constant":
        rows[i3 + 1][1] = repr(float(rows[i3 + 1][1]) + 0.1)
    return rows, header


KINDS = {
    # kind: (expected rule, station named, point named)
    "missing-stations": ("missing-stations", "5", None),
    "unsorted-x": ("unsorted-x", "4", "0"),
    "nan": ("not-finite", "3", "2"),
    "not-a-number": ("not-a-number", "3", "2"),
    "negative-half-breadth": ("negative-half-breadth", "3", "2"),
    "mixed-units": ("mixed-units", "3", "1"),
    "above-waterline": ("zero-area-inside-hull", "3", None),
    "duplicated-station": ("duplicated-station", "3", "0"),
    "empty-file": ("empty-file", None, None),
    "wrong-columns": ("wrong-columns", None, None),
    "non-monotonic-depth": ("non-monotonic-depth", "3", "2"),
    "non-contiguous-station": ("non-contiguous-station", "3", None),
    "x-not-constant": ("x-not-constant", "3", "1"),
}


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_damaged_offsets_files(tmp_path, kind):
    """docs/design.md "Bad input": each damaged file -> OffsetsError (ValueError) naming file, station, point and rule."""
    rows, header = _damage(kind)
    p = write(tmp_path, rows, name=f"damaged_{kind}.csv", header=header)
    if kind == "empty-file":
        p.write_text("")
    with pytest.raises(OffsetsError) as ei:
        read_offsets_csv(p)
    err = ei.value
    rule, station, point = KINDS[kind]
    msg = str(err)
    assert isinstance(err, ValueError)
    assert f"damaged_{kind}.csv" in msg and err.file == f"damaged_{kind}.csv"
    assert err.rule == rule and f"[rule: {rule}]" in msg
    if station is not None:
        assert f"station {station}" in msg, msg
    if point is not None:
        assert f"point {point}" in msg, msg
    if station is None:
        assert "line 1" in msg or "line 6" in msg, msg


def test_masses_not_matching_displacement(tmp_path):
    """docs/design.md "Bad input": a weight file whose total misses the displacement -> MassError naming the file and the totals."""
    hull_csv = write(tmp_path, good_rows())
    h = read_offsets_csv(hull_csv)
    w = tmp_path / "weights.csv"
    xs = np.asarray(h.x) + L / 2                      # weight file x from the AP, like the offsets
    m = 1.2 * h.rho * np.asarray(h.area)
    w.write_text("x,mass_per_length\n" + "\n".join(f"{float(a)!r},{float(b)!r}" for a, b in zip(xs, m)) + "\n")
    case = tmp_path / "case.toml"
    case.write_text(f'[hull]\noffsets = "{hull_csv.name}"\nx_origin = "AP"\n[mass]\nweight_file = "weights.csv"\n')
    with pytest.raises(MassError) as ei:
        read_case(case)
    assert "weights.csv" in str(ei.value) and ei.value.rule == "mass-mismatch" and "displacement" in str(ei.value)
    # within tolerance it is accepted and corrected exactly
    w.write_text("x,mass_per_length\n" + "\n".join(f"{float(a)!r},{float(b) / 1.2 * 1.004!r}" for a, b in zip(xs, m)) + "\n")
    hull = read_case(case).hull
    assert hull.mass.kind == "user" and hull.mass.mass == pytest.approx(h.mass.mass, rel=1e-12)
    assert hull.mass.lcg == pytest.approx(h.lcb, abs=1e-9)


def test_lcg_not_matching_lcb_and_negative_mass():
    """docs/theory.md §5.6: LCG must equal LCB (within 0.5 % L) and weights must be >= 0, else MassError."""
    h = stripcore.hulls.series60(0.7)
    with pytest.raises(MassError, match="lcg-mismatch"):
        h.with_mass(lcg=h.lcb + 0.02 * h.length)
    w = h.rho * np.asarray(h.area)
    w[3] = -1.0
    with pytest.raises(MassError, match=r"station .* point 3.*negative-mass"):
        h.with_mass(mass_per_length=w)


def test_series60_table_errors(tmp_path):
    """Series 60 table reader: bad value names file, station and waterline point; missing dimensions rejected."""
    src = os.path.join(os.path.dirname(stripcore.__file__), "data", "series60",
                       "series60_cb070_4212W_offsets_fraction.csv")
    text = open(src).read().replace("10,1.000,1.000,1.000", "10,1.000,-1.000,1.000", 1)
    p = tmp_path / "bad_s60.csv"
    p.write_text(text)
    with pytest.raises(OffsetsError) as ei:
        read_series60_table(p, length=100.0, beam=14.0, draft=5.6)
    assert "bad_s60.csv" in str(ei.value) and "station 10" in str(ei.value) and "point 1" in str(ei.value)
    with pytest.raises(OffsetsError, match="missing-parameter"):
        read_series60_table(src, length=100.0, beam=None, draft=5.6)
    h = read_hull(src, length=121.92, beam=121.92 / 7, draft=121.92 / 17.5)
    assert h.hydrostatics().block_coefficient == pytest.approx(0.696, abs=2e-3)


def test_case_file_errors(tmp_path):
    """Case files: unknown keys, degree headings out of range and bad TOML name the file and rule."""
    c = tmp_path / "c.toml"
    c.write_text('[hull]\nembedded = "series60"\n[run]\nheadings = [180]\n')
    with pytest.raises(HullInputError, match=r"c.toml.*unknown key.*headings"):
        read_case(c)
    c.write_text('[hull]\nembedded = "series60"\n[run]\nwave_direction_deg = [90, 400]\n')
    with pytest.raises(HullInputError, match="heading-range"):
        read_case(c)
    c.write_text('[hull\nembedded = "series60"\n')
    with pytest.raises(HullInputError, match="toml-syntax"):
        read_case(c)


# ----------------------------------------------------------------------------- encodings and separators
def good_text():
    return "\n".join(HEADER + [",".join(r) for r in good_rows()]) + "\n"


def test_utf8_byte_order_mark_is_accepted(tmp_path):
    """Excel's "CSV UTF-8" starts with a byte-order mark: the file reads to exactly the hull without it."""
    plain = tmp_path / "plain.csv"
    plain.write_text(good_text(), encoding="utf-8")
    bom = tmp_path / "bom.csv"
    bom.write_text(good_text(), encoding="utf-8-sig")
    assert bom.read_bytes()[:3] == b"\xef\xbb\xbf"
    a, b = read_offsets_csv(plain), read_offsets_csv(bom)
    assert np.array_equal(a.x, b.x) and a.volume == b.volume and np.array_equal(a.area, b.area)
    assert read_hull(bom).volume == a.volume


@pytest.mark.parametrize("kind, rule, line, words", [
    ("latin1", "not-utf8", 3, ["0xE4", "UTF-8"]),
    ("cp1252-data", "not-utf8", 9, ["0xB0", "UTF-8"]),
    ("utf16", "encoding", 1, ["UTF-16", "UTF-8"]),
    ("nul", "binary-file", 1, ["binary", "0x00"]),
    ("xlsx", "binary-file", 1, ["binary"]),
])
def test_text_that_is_not_utf8_is_refused(tmp_path, kind, rule, line, words):
    """The rule "UTF-8 text": Latin-1/Windows-1252 bytes, UTF-16 and binary files are refused with one line
    naming the file, the line of the first offending byte (counted in the bytes written) and what was found."""
    text = good_text().splitlines()
    if kind == "latin1":
        data = "\n".join(text[:2] + ["# Schiffslänge in m"] + text[2:]).encode("latin-1")
    elif kind == "cp1252-data":
        text[8] = text[8] + ",45°"
        data = "\n".join(text).encode("cp1252")
    elif kind == "utf16":
        data = "\n".join(text).encode("utf-16")
    elif kind == "nul":
        data = b"\x00" + "\n".join(text).encode()
    else:
        data = b"PK\x03\x04\x14\x00\x06\x00" + bytes(range(256))
    p = tmp_path / f"{kind}.csv"
    p.write_bytes(data)
    for reader in (read_offsets_csv, read_hull):
        with pytest.raises(OffsetsError) as ei:
            reader(p)
        msg = str(ei.value)
        assert ei.value.rule == rule and ei.value.file == f"{kind}.csv" and ei.value.line == line, msg
        assert "\n" not in msg and all(w in msg for w in words), msg


def test_semicolon_tab_and_decimal_comma_are_refused(tmp_path):
    """The rule "comma separated, '.' as decimal point": ';' or tab separated headers are refused at the header's
    line saying what was found; a decimal comma inside a quoted field or splitting a row into extra fields is
    refused at its line, never read as two numbers."""
    text = good_text()
    lines = text.splitlines()
    header_line = len(HEADER)
    cases = {
        "semicolon": text.replace(",", ";"),
        "semicolon-decimal-comma": "\n".join(HEADER[:-1] + ["station;x;y;z"] + [
            ";".join(c.replace(".", ",") for c in r) for r in good_rows()]) + "\n",
        "tab": text.replace(",", "\t"),
    }
    for name, t in cases.items():
        p = tmp_path / f"{name}.csv"
        p.write_text(t)
        with pytest.raises(OffsetsError) as ei:
            read_hull(p)
        assert ei.value.rule == "separator" and ei.value.line == header_line, str(ei.value)
        assert ("';' separated" if "semicolon" in name else "tab-separated") in str(ei.value)
        assert "'.' as decimal point" in str(ei.value)
    # quoted decimal comma: one field that is not a number
    rows = good_rows()
    rows[3][2] = '"' + rows[3][2].replace(".", ",") + '"'
    p = tmp_path / "quoted.csv"
    p.write_text("\n".join(HEADER + [",".join(r) for r in rows]) + "\n")
    with pytest.raises(OffsetsError) as ei:
        read_offsets_csv(p)
    assert ei.value.rule == "not-a-number" and ei.value.line == header_line + 4 and "decimal comma" in str(ei.value)
    # unquoted decimal comma: more fields than the header
    rows = good_rows()
    rows[5][3] = rows[5][3].replace(".", ",")
    p = tmp_path / "split.csv"
    p.write_text("\n".join(HEADER + [",".join(r) for r in rows]) + "\n")
    with pytest.raises(OffsetsError) as ei:
        read_offsets_csv(p)
    assert ei.value.rule == "wrong-columns" and ei.value.line == header_line + 6 and "decimal comma" in str(ei.value)
    assert lines  # the good text itself reads
    p.write_text(text)
    assert read_offsets_csv(p).n_stations == 7


@pytest.mark.parametrize("kind", ["empty-field", "inf", "single-station", "header-only", "comments-only",
                                  "short-row", "long-row", "empty-label", "directory"])
def test_more_damaged_files_give_one_line(tmp_path, kind):
    """docs/design.md "Bad input": each of these damaged files -> one-line OffsetsError naming the file (and
    the line where there is one), never another exception and never a hull."""
    rows = good_rows()
    header = list(HEADER)
    if kind == "empty-field":
        rows[8][2] = ""
    elif kind == "inf":
        rows[8][3] = "-inf"
    elif kind == "single-station":
        rows = [r for r in rows if r[0] == "4"]
    elif kind == "header-only":
        rows = []
    elif kind == "comments-only":
        header, rows = HEADER[:-1], []
    elif kind == "short-row":
        rows[8] = rows[8][:2]
    elif kind == "long-row":
        rows[8] = rows[8] + ["7", "8"]
    elif kind == "empty-label":
        rows[8][0] = ""
    p = write(tmp_path, rows, name=f"{kind}.csv", header=header)
    if kind == "directory":
        p.unlink()
        p.mkdir()
    with pytest.raises(OffsetsError) as ei:
        read_hull(p)
    msg = str(ei.value)
    assert ei.value.file == f"{kind}.csv" and msg.startswith(f"{kind}.csv") and "\n" not in msg
    if kind in ("empty-field", "inf", "short-row", "long-row", "empty-label"):
        assert ei.value.line == len(HEADER) + 9, msg
    expected = {"empty-field": "not-a-number", "inf": "not-finite", "single-station": "missing-stations",
                "header-only": "empty-file", "comments-only": "empty-file", "short-row": "wrong-columns",
                "long-row": "wrong-columns", "empty-label": "not-a-number", "directory": "unreadable"}
    assert ei.value.rule == expected[kind], msg


def test_trailing_empty_fields_are_accepted(tmp_path):
    """Spreadsheets pad rows with empty cells: empty fields beyond the header's columns change nothing."""
    rows = good_rows()
    a = read_offsets_csv(write(tmp_path, rows, name="a.csv"))
    b = read_offsets_csv(write(tmp_path, [r + ["", ""] for r in rows], name="b.csv"))
    assert a.volume == b.volume and np.array_equal(a.area, b.area)


def test_detached_contour_error_says_how_to_read_it():
    """A contour returning to the centreline below the waterline is refused naming the file's point and line once,
    and says which option reads it (detached='drop' or 'bridge')."""
    from importlib import resources
    with resources.as_file(resources.files("stripcore").joinpath("data", "kcs", "kcs_offsets_body_plan.csv")) as p:
        with pytest.raises(OffsetsError) as ei:
            read_offsets_csv(p, length=230.0, draft=10.8, x_origin="AP")
        lines = open(p).read().splitlines()
    err = ei.value
    assert err.rule == "touches-centreline" and "detached='drop' or 'bridge'" in str(err)
    assert str(err).count("point ") == 1 and err.line is not None
    # the line named holds the point named: the half-breadth there is on the centreline
    assert float(lines[err.line - 1].split(",")[3]) == 0.0


# ----------------------------------------------------------------------------- Series 60 tables
S60 = os.path.join(os.path.dirname(stripcore.__file__), "data", "series60", "series60_cb070_4212W_offsets_fraction.csv")
DIMS = dict(length=121.92, beam=121.92 / 7, draft=121.92 / 17.5)


def _s60_lines():
    text = open(S60).read().splitlines()
    first = next(i for i, ln in enumerate(text) if not ln.startswith("#"))
    return text, first


def test_series60_table_encodings_and_separators(tmp_path):
    """Series 60 tables follow the file rules: a UTF-8 BOM reads to the same hull; Latin-1 bytes, ';' separated
    headers and decimal commas (which would shift every value after them) are refused naming file and line."""
    ref = read_series60_table(S60, **DIMS)
    text, first = _s60_lines()
    p = tmp_path / "bom.csv"
    p.write_text("\n".join(text) + "\n", encoding="utf-8-sig")
    h = read_hull(p, **DIMS)
    assert h.volume == ref.volume and np.array_equal(h.x, ref.x)
    p = tmp_path / "latin1.csv"
    p.write_bytes(("# Länge\n" + "\n".join(text)).encode("latin-1"))
    with pytest.raises(OffsetsError) as ei:
        read_hull(p, **DIMS)
    assert ei.value.rule == "not-utf8" and ei.value.line == 1
    p = tmp_path / "semi.csv"
    p.write_text("\n".join(text[:first] + [ln.replace(",", ";").replace(".", ",") for ln in text[first:]]) + "\n")
    with pytest.raises(OffsetsError) as ei:
        read_hull(p, **DIMS)
    assert ei.value.rule == "separator" and ei.value.line == first + 1 and "';' separated" in str(ei.value)
    # one decimal comma in a comma-separated row: refused at its line, not read as shifted values
    rows = list(text)
    rows[first + 3] = rows[first + 3].replace(".", ",", 2)
    p = tmp_path / "deccomma.csv"
    p.write_text("\n".join(rows) + "\n")
    with pytest.raises(OffsetsError) as ei:
        read_hull(p, **DIMS)
    assert ei.value.rule == "wrong-columns" and ei.value.line == first + 4 and "decimal comma" in str(ei.value)


def test_series60_table_damaged_headers_and_rows(tmp_path):
    """Series 60 table: a waterline column without a height, waterlines out of order, a short row, an empty value
    and missing dimensions each give one OffsetsError naming the file (and line), never another exception."""
    text, first = _s60_lines()
    head = text[first]

    def damaged(name, lines):
        p = tmp_path / f"{name}.csv"
        p.write_text("\n".join(lines) + "\n")
        with pytest.raises(OffsetsError) as ei:
            read_series60_table(p, **DIMS)
        assert ei.value.file == f"{name}.csv" and "\n" not in str(ei.value)
        return ei.value

    e = damaged("wl-name", text[:first] + [head.replace("wl_0.075", "wl_abc")] + text[first + 1:])
    assert e.rule == "wrong-columns" and "wl_abc" in str(e) and e.line == first + 1
    e = damaged("wl-order", text[:first] + [head.replace("wl_0.25", "wl_0.05")] + text[first + 1:])
    assert e.rule == "wrong-columns" and e.line == first + 1
    short = text[first + 2].split(",")[:4]
    e = damaged("short-row", text[:first + 2] + [",".join(short)] + text[first + 3:])
    assert e.rule == "wrong-columns" and e.line == first + 3
    row = text[first + 2].split(",")
    row[3] = ""
    e = damaged("empty-value", text[:first + 2] + [",".join(row)] + text[first + 3:])
    assert e.rule == "not-a-number" and e.line == first + 3 and "empty" in str(e)
    with pytest.raises(OffsetsError) as ei:
        read_series60_table(S60, length=100.0)
    assert ei.value.rule == "missing-parameter" and "beam, draft" in str(ei.value)


def test_reader_arguments_are_checked(tmp_path):
    """read_offsets_csv refuses bad arguments with one line naming them (not an AttributeError or a truncation):
    a non-string x_origin, a length that is not a number, a non-integer station count, a negative neck, and a
    draft above every offset (the stations would not reach the waterline: the message says where they end)."""
    p = write(tmp_path, good_rows())
    with pytest.raises(OffsetsError, match="x_origin"):
        read_offsets_csv(p, x_origin=5)
    with pytest.raises(OffsetsError, match="length = 'a' is not a number"):
        read_offsets_csv(p, length="a")
    with pytest.raises(ValueError, match="n_stations.*3.7"):
        read_offsets_csv(p, n_stations=3.7)
    with pytest.raises(ValueError, match="neck"):
        read_offsets_csv(p, detached="bridge", neck=-1.0)
    with pytest.raises(OffsetsError) as ei:
        read_offsets_csv(p, draft=100.0)
    top = max(float(r[3]) for r in good_rows() if r[0] == "2")
    assert ei.value.rule == "open-at-waterline" and f"z = {top:g} m" in str(ei.value) and "draft 100 m" in str(ei.value)
