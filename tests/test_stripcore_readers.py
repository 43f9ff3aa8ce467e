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
