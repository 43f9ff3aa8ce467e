"""The cases of the bad-input harness (tools/bad_inputs.py): the fixtures they are built from and the cases.

Each :class:`Case` is one damaged or odd input with its expectation (see the harness's docstring). The
valid inputs the damage starts from are generated here: a Wigley-like long-format offsets CSV
(:func:`hull_csv`, L 100 m, B 10 m, T 6 m, 11 stations), a tiny Lewis case file (:func:`case_toml`,
7 stations, two wavelengths) and the embedded Series 60 case; RAO files come from the code under test
(the harness's fixtures).
"""
from __future__ import annotations

import os
import random
import signal
import stat
from dataclasses import dataclass, field

__test__ = False

NOBODY = 65534

# ----------------------------------------------------------------------------------------------- fixtures

L, B, T = 100.0, 10.0, 6.0


def wigley_points(n_stations=11, n_points=9):
    """Rows (station, x, y, z) of a Wigley-like hull, L 100 m, B 10 m, T 6 m, z above the baseline up to 7.5 m."""
    rows = []
    for i in range(n_stations):
        x = -L / 2 + L * i / (n_stations - 1)
        for j in range(n_points):
            z = 7.5 * j / (n_points - 1)
            y = B / 2 * (1 - (2 * x / L) ** 2) * (1 - ((T - min(z, T)) / T) ** 2)
            rows.append([i + 1, x, y, z])
    return rows


def hull_csv(rows=None, *, header=("station", "x", "y", "z"), meta=None, sep=",", decimal=".", fmt="{:.4f}"):
    """The long-format CSV text of ``rows`` (default :func:`wigley_points`)."""
    rows = wigley_points() if rows is None else rows
    meta = {"length": "100.0", "draft": "6.0", "x_origin": "midship"} if meta is None else meta
    out = [f"# {k} = {v}" for k, v in meta.items()] + [sep.join(header)]
    for r in rows:
        cells = [str(c) if isinstance(c, (int, str)) else fmt.format(c) for c in r]
        out.append(sep.join(c.replace(".", decimal) for c in cells))
    return "\n".join(out) + "\n"


def csv_with(mutate):
    """CSV text of the Wigley rows after ``mutate(rows)`` (in place)."""
    rows = wigley_points()
    mutate(rows)
    return hull_csv(rows)


BASE_CASE = {
    "": {"title": '"tiny"'},
    "hull": {"offsets": '"hull.csv"', "n_stations": "7"},
    "mass": {"kg": "4.0", "pitch_gyradius_over_length": "0.25"},
    "run": {"froude_number": "[0.2]", "wave_direction_deg": "[180]", "wavelength_over_length": "[0.8, 1.2]",
            "section_method": '"lewis"'},
    "output": {"netcdf": '"out.nc"', "plot": '""'},
}


def case_toml(changes=None, base=BASE_CASE):
    """A case file: ``base`` with ``changes`` {"table.key": raw TOML value, or None to delete}."""
    tables = {t: dict(kv) for t, kv in base.items()}
    for k, v in (changes or {}).items():
        t, _, key = k.rpartition(".")
        tables.setdefault(t, {})
        if v is None:
            tables[t].pop(key, None)
        else:
            tables[t][key] = v
    out = [f"{k} = {v}" for k, v in tables.pop("", {}).items()]
    for t, kv in tables.items():
        out.append(f"[{t}]")
        out += [f"{k} = {v}" for k, v in kv.items()]
    return "\n".join(out) + "\n"


SERIES60_CASE = {
    "": {"title": '"series60"'},
    "hull": {"embedded": '"series60"', "block_coefficient": "0.70", "length": "121.92"},
    "mass": {"pitch_gyradius_over_length": "0.25"},
    "run": {"froude_number": "[0.2]", "wave_direction_deg": "[180]", "wavelength_over_length": "[0.8, 1.2]",
            "section_method": '"lewis"'},
    "output": {"netcdf": '"out.nc"', "plot": '""'},
}

# ------------------------------------------------------------------------------------------------- cases


@dataclass
class Case:
    """One bad or odd input and what a correct program does with it (see the module docstring)."""

    id: str
    kind: str
    expect: str
    cli: list | None = None            # arguments after the stripcore command
    api: str | None = None             # Python snippet; its ``result`` (if set) is checked for NaN
    files: dict = field(default_factory=dict)   # name -> str | bytes | callable(ctx) -> str | bytes
    names: tuple = ()                  # substrings the error / warning line must contain (case-insensitive)
    stdout_has: tuple = ()             # substrings stdout must contain on success
    pipe: str | None = None            # "head": read one line and close; "close": close stdout at once
    signal: int | None = None          # sent after signal_after seconds
    signal_after: float = 3.0          # (the signal cases' run must still be running then: the Frank run of
    #                                    41 stations with a filled numba cache takes about 3 s)
    env: dict = field(default_factory=dict)     # None values remove the variable
    setup: str | None = None           # name of a SETUPS function run in the case directory
    user: str = "root"                 # "nobody": uid 65534 with read access only
    fsize: int | None = None           # RLIMIT_FSIZE in bytes (a full disk)
    umask: int | None = None
    check: str | None = None           # name of a CHECKS function (dir, result) -> problem or None
    needs: tuple = ()                  # shared fixtures copied into the case directory


def _readonly_dir(d):
    os.makedirs(os.path.join(d, "ro"), exist_ok=True)
    os.chmod(os.path.join(d, "ro"), 0o555)


def _readonly_home(d):
    os.makedirs(os.path.join(d, "home"), exist_ok=True)
    os.makedirs(os.path.join(d, "cache"), exist_ok=True)
    os.chmod(os.path.join(d, "home"), 0o555)
    os.chmod(os.path.join(d, "cache"), 0o555)
    os.chown(d, NOBODY, NOBODY)


def _nobody_dir(d):
    os.chown(d, NOBODY, NOBODY)
    for f in os.listdir(d):
        os.chown(os.path.join(d, f), NOBODY, NOBODY)


def _outdir(d):
    os.makedirs(os.path.join(d, "adir"), exist_ok=True)


SETUPS = {"readonly_dir": _readonly_dir, "readonly_home": _readonly_home, "nobody_dir": _nobody_dir,
          "outdir": _outdir}


def _mode_honours_umask(d, res):
    p = os.path.join(d, "out.nc")
    if not os.path.exists(p):
        return "out.nc not written"
    mode = stat.S_IMODE(os.stat(p).st_mode)
    return None if mode == 0o644 else f"out.nc has mode {mode:04o}, umask 022 gives 0644"


def _draft_honoured(d, res):
    import re

    return None if re.search(r"draft T\s+5\.0000 m", res["stdout"]) else "--draft 5 not in the output"


CHECKS = {"umask": _mode_honours_umask, "draft5": _draft_honoured}


def _bin(n=4000, seed=1):
    rnd = random.Random(seed)
    return bytes(rnd.randrange(256) for _ in range(n))


def csv_cases():
    """Damaged and odd long-format offsets CSVs, each through `hull info` and Hull.from_offsets."""
    good = hull_csv()

    def setrow(i, col, v):
        def m(rows):
            rows[i][col] = v
        return m

    def big(rows_per_station):
        rows = wigley_points(11, rows_per_station)
        return hull_csv(rows, fmt="{:.6f}")

    def one_station(rows):
        del rows[9:]

    def reverse_stations(rows):
        rows.reverse()

    def shuffle_blocks(rows):
        blocks = [rows[i:i + 9] for i in range(0, len(rows), 9)]
        blocks[3], blocks[6] = blocks[6], blocks[3]
        rows[:] = [r for b in blocks for r in b]

    def dup_point(rows):
        rows.insert(20, list(rows[20]))

    def dup_station_x(rows):
        for r in rows[27:36]:
            r[1] = rows[18][1]

    def gap_labels(rows):
        for r in rows:
            if r[0] >= 4:
                r[0] += 1

    def single_point_station(rows):
        del rows[46:54]

    def descending_z(rows):
        for i in range(0, len(rows), 9):
            rows[i:i + 9] = rows[i:i + 9][::-1]

    def huge(rows):
        rows[40][2] = 1e308

    items = [
        # id, content, expect, names, stdout_has
        ("bom", b"\xef\xbb\xbf" + good.encode(), "ok", (), ("11 stations",)),
        ("crlf", good.replace("\n", "\r\n"), "ok", (), ("11 stations",)),
        ("trailing-blank-lines", good + "\n\n\n", "ok", (), ("11 stations",)),
        ("upper-case-header", good.replace("station,x,y,z", "STATION,X,Y,Z"), "ok", (), ("11 stations",)),
        ("extra-column", hull_csv([r + ["c"] for r in wigley_points()], header=("station", "x", "y", "z", "note")),
         "ok", (), ("11 stations",)),
        ("spaces-around-values", good.replace(",", " , "), "ok|error", ("hull.csv",), ()),
        ("latin1", ("# Rumpf aus der Länge\n" + good).encode("latin-1"), "error", ("hull.csv",), ()),
        ("utf16", good.encode("utf-16"), "error", ("hull.csv",), ()),
        ("binary", _bin(), "error", ("hull.csv",), ()),
        ("nul-bytes", good.encode()[:200] + b"\x00" * 50 + good.encode()[250:], "error", ("hull.csv",), ()),
        ("semicolons", hull_csv(sep=";"), "error", ("hull.csv",), ()),
        ("decimal-commas", hull_csv(sep=";", decimal=","), "error", ("hull.csv",), ()),
        ("tabs", hull_csv(sep="\t"), "error|ok", ("hull.csv",), ()),
        ("nan-y", csv_with(setrow(20, 2, "nan")), "error", ("hull.csv", "station"), ()),
        ("inf-z", csv_with(setrow(21, 3, "inf")), "error", ("hull.csv", "station"), ()),
        ("negative-y", csv_with(setrow(22, 2, -1.5)), "error", ("hull.csv", "station"), ()),
        ("text-y", csv_with(setrow(23, 2, "abc")), "error", ("hull.csv", "abc"), ()),
        ("empty-y", csv_with(setrow(23, 2, "")), "error", ("hull.csv", "station"), ()),
        ("huge-y", csv_with(huge), "error", ("hull.csv",), ()),
        ("short-row", good.replace("\n3,", "\n3,-30.0000\n3,", 1), "error", ("hull.csv",), ()),
        ("stations-forward-to-aft", csv_with(reverse_stations), "error", ("hull.csv",), ()),
        ("stations-unsorted", csv_with(shuffle_blocks), "error", ("hull.csv", "station"), ()),
        ("duplicate-point", csv_with(dup_point), "error|ok", ("hull.csv",), ()),
        ("duplicate-station-x", csv_with(dup_station_x), "error", ("hull.csv", "station"), ()),
        ("labels-not-consecutive", csv_with(gap_labels), "error|ok", ("hull.csv", "station"), ()),
        ("single-point-station", csv_with(single_point_station), "error", ("hull.csv", "station"), ()),
        ("z-descending", csv_with(descending_z), "error|ok", ("hull.csv", "station"), ()),
        ("missing-z-column", hull_csv([r[:3] for r in wigley_points()], header=("station", "x", "y")), "error",
         ("hull.csv", "z"), ()),
        ("no-header", "\n".join(good.splitlines()[:3] + good.splitlines()[4:]) + "\n", "error", ("hull.csv",), ()),
        ("empty-file", "", "error", ("hull.csv",), ()),
        ("header-only", hull_csv([]), "error", ("hull.csv",), ()),
        ("comments-only", "# length = 100\n# just a note\n", "error", ("hull.csv",), ()),
        ("one-station", csv_with(one_station), "error", ("hull.csv", "station"), ()),
        ("units-mm-values-m", hull_csv(meta={"length": "100.0", "draft": "6.0", "x_origin": "midship",
                                             "units": "mm"}), "error", ("hull.csv",), ()),
        ("units-bogus", hull_csv(meta={"length": "100.0", "draft": "6.0", "x_origin": "midship",
                                       "units": "furlong"}), "error", ("hull.csv", "furlong"), ()),
        ("no-length", hull_csv(meta={"draft": "6.0", "x_origin": "midship"}), "error|ok", ("length",), ()),
        ("length-text", hull_csv(meta={"length": "abc", "draft": "6.0", "x_origin": "midship"}), "error",
         ("hull.csv", "length"), ()),
        ("length-negative", hull_csv(meta={"length": "-100", "draft": "6.0", "x_origin": "midship"}), "error",
         ("hull.csv", "length"), ()),
        ("draft-negative", hull_csv(meta={"length": "100", "draft": "-6.0", "x_origin": "midship"}), "error",
         ("hull.csv", "draft"), ()),
        ("draft-above-offsets", hull_csv(meta={"length": "100", "draft": "60.0", "x_origin": "midship"}),
         "error", ("hull.csv", "draft"), ()),
        ("x-origin-bogus", hull_csv(meta={"length": "100", "draft": "6.0", "x_origin": "FP"}), "error",
         ("hull.csv", "x_origin"), ()),
        ("length-mismatch", hull_csv(meta={"length": "250", "draft": "6.0", "x_origin": "midship"}),
         "error|warn-ok", ("length",), ()),
        ("42000-points-per-station", lambda ctx: big(42000), "ok|warn-ok", (), ()),
    ]
    cases = []
    for name, content, expect, names, stdout_has in items:
        cases.append(Case(f"csv-cli-{name}", "offsets-csv", expect, cli=["hull", "info", "hull.csv"],
                          files={"hull.csv": content}, names=names, stdout_has=stdout_has))
        cases.append(Case(f"csv-api-{name}", "offsets-csv", expect.replace("warn-ok", "ok"),
                          api="h = stripcore.Hull.from_offsets('hull.csv')\n"
                              "result = [h.x, h.volume, h.area, h.draft, h.beam]",
                          files={"hull.csv": content}, names=names))
    # the dense CAD export through a conformal fit (memory)
    cases.append(Case("csv-rao-42000-points-conformal", "resources", "ok|warn-ok",
                      cli=["rao", "case.toml", "-q"],
                      files={"hull.csv": lambda ctx: big(42000),
                             "case.toml": case_toml({"run.section_method": '"conformal"'})}))
    return cases


def toml_cases():
    """Damaged case files through `stripcore rao` (every one would be a tiny Lewis run if it were valid)."""
    csv = {"hull.csv": hull_csv()}
    items = [
        # id, changes or raw text, expect, names
        ("valid", {}, "ok", ()),
        ("syntax-missing-quote", "title = \"tiny\n[hull]\noffsets = \"hull.csv\"\n", "error", ("case.toml",)),
        ("syntax-no-value", case_toml({"mass.kg": ""}), "error", ("case.toml",)),
        ("syntax-duplicate-key", case_toml() + "[mass]\nkg = 5\n", "error", ("case.toml",)),
        ("latin1-title", case_toml({"title": '"Länge"'}).encode("latin-1"), "error", ("case.toml",)),
        ("binary", _bin(600, 2), "error", ("case.toml",)),
        ("empty", "", "error", ("case.toml",)),
        ("unknown-key", {"hull.lenght": "100.0"}, "error", ("case.toml", "lenght")),
        ("unknown-table", case_toml() + "[masss]\nkg = 4\n", "error", ("case.toml", "masss")),
        ("unknown-top-key", {"titel": '"x"'}, "error", ("case.toml", "titel")),
        ("no-hull-table", {"hull.offsets": None, "hull.n_stations": None}, "error", ("case.toml", "hull")),
        ("missing-hull-file", {"hull.offsets": '"nohull.csv"'}, "error", ("nohull.csv",)),
        ("hull-file-is-dir", {"hull.offsets": '"."'}, "error", ("case.toml",)),
        ("embedded-misspelt", {"hull.offsets": None, "hull.embedded": '"series61"'}, "error", ("series61",)),
        ("kg-list", {"mass.kg": "[1, 2]"}, "error", ("case.toml", "kg")),
        ("kg-string", {"mass.kg": '"six"'}, "error", ("case.toml", "kg")),
        ("kg-bool", {"mass.kg": "true"}, "error", ("case.toml", "kg")),
        ("kg-table", {"mass.kg": "{ value = 4 }"}, "error", ("case.toml", "kg")),
        ("kg-nan", {"mass.kg": "nan"}, "error", ("case.toml", "kg")),
        ("kg-inf", {"mass.kg": "inf"}, "error", ("case.toml", "kg")),
        ("kg-negative", {"mass.kg": "-4.0"}, "error", ("kg",)),
        ("kg-in-mm", {"mass.kg": "4000"}, "error", ("kg", "4000")),
        ("kg-gml-negative", {"mass.kg": "200"}, "error", ("kg",)),
        ("gyradius-negative", {"mass.pitch_gyradius_over_length": "-0.25"}, "error", ("gyradius",)),
        ("gyradius-zero", {"mass.pitch_gyradius_over_length": "0"}, "error", ("gyradius",)),
        ("gyradius-huge", {"mass.pitch_gyradius_over_length": "25"}, "error", ("gyradius",)),
        ("gyradius-string", {"mass.pitch_gyradius_over_length": '"0.25"'}, "error",
         ("case.toml", "pitch_gyradius_over_length")),
        ("lcg-outside-hull", {"mass.lcg": "500.0"}, "error", ("lcg",)),
        ("weight-file-missing", {"mass.weight_file": '"weights.csv"'}, "error", ("weights.csv",)),
        ("netcdf-int", {"output.netcdf": "5"}, "error", ("case.toml", "netcdf")),
        ("plot-list", {"output.plot": '["a.png"]'}, "error", ("case.toml", "plot")),
        ("outputs-same-path", {"output.plot": '"out.nc"'}, "error", ("out.nc",)),
        ("title-int", {"title": "5"}, "error", ("case.toml", "title")),
        ("num-negative", {"run.wavelength_over_length": "{ start = 0.3, stop = 3.0, num = -5 }"}, "error",
         ("case.toml", "num")),
        ("num-zero", {"run.wavelength_over_length": "{ start = 0.3, stop = 3.0, num = 0 }"}, "error",
         ("case.toml", "num")),
        ("num-float", {"run.wavelength_over_length": "{ start = 0.3, stop = 3.0, num = 2.5 }"}, "error",
         ("case.toml", "num")),
        ("num-huge", {"run.wavelength_over_length": "{ start = 0.3, stop = 3.0, num = 1000000000 }"}, "error",
         ("num",)),
        ("grid-unknown-key", {"run.wavelength_over_length": "{ start = 0.3, stop = 3.0, n = 5 }"}, "error",
         ("case.toml", "wavelength_over_length")),
        ("wavelength-zero", {"run.wavelength_over_length": "[0.0, 1.0]"}, "error", ("wavelength_over_length",)),
        ("wavelength-negative", {"run.wavelength_over_length": "[-1.0]"}, "error", ("wavelength_over_length",)),
        ("wavelength-empty", {"run.wavelength_over_length": "[]"}, "error", ("wavelength_over_length",)),
        ("wavelength-strings", {"run.wavelength_over_length": '["1.0"]'}, "error", ("wavelength_over_length",)),
        ("omega-zero", {"run.wavelength_over_length": None, "run.omega": "[0.0, 0.5]"}, "error", ("omega",)),
        ("omega-and-wavelength", {"run.omega": "[0.5]"}, "error", ("omega",)),
        ("froude-negative", {"run.froude_number": "[-0.2]"}, "error|ok", ("froude",)),
        ("froude-string", {"run.froude_number": '"0.2"'}, "error", ("case.toml", "froude_number")),
        ("froude-and-speed", {"run.forward_speed": "[5.0]"}, "error", ("forward_speed",)),
        ("heading-string", {"run.wave_direction_deg": '[180, "x"]'}, "error", ("case.toml", "wave_direction_deg")),
        ("heading-radians-degrees", {"run.wave_direction_deg": None, "run.wave_direction": "[180.0]"}, "error",
         ("wave_direction",)),
        ("end-terms-string-false", {"run.end_terms": '"false"'}, "error", ("case.toml", "end_terms")),
        ("end-terms-string-true", {"run.end_terms": '"true"'}, "error", ("case.toml", "end_terms")),
        ("end-terms-int", {"run.end_terms": "0"}, "error", ("case.toml", "end_terms")),
        ("end-terms-no", {"run.end_terms": '"no"'}, "error", ("case.toml", "end_terms")),
        ("section-method-misspelt", {"run.section_method": '"lewiss"'}, "error", ("lewiss",)),
        ("section-method-int", {"run.section_method": "1"}, "error", ("section_method",)),
        ("theory-misspelt", {"run.theory": '"ordinery"'}, "error", ("ordinery",)),
        ("excitation-misspelt", {"run.excitation": '"strip"'}, "error", ("strip",)),
        ("stf-with-lewis", {"run.excitation": '"stf"'}, "error", ("stf",)),
        ("cuts-outside", {"run.cuts_over_length": "[2.0]"}, "error", ("cuts",)),
        ("cuts-string", {"run.cuts_over_length": '"0.0"'}, "error", ("case.toml", "cuts_over_length")),
        ("n-stations-one", {"hull.n_stations": "1"}, "error", ("n_stations",)),
        ("n-stations-zero", {"hull.n_stations": "0"}, "error", ("n_stations",)),
        ("n-stations-float", {"hull.n_stations": "7.5"}, "error", ("case.toml", "n_stations")),
        ("n-stations-huge", {"hull.n_stations": "100000000"}, "error", ("n_stations",)),
        ("rho-zero", {"hull.rho": "0.0"}, "error", ("rho",)),
        ("rho-negative", {"hull.rho": "-1025.0"}, "error", ("rho",)),
        ("rho-string", {"hull.rho": '"1025"'}, "error", ("case.toml", "rho")),
        ("length-zero", {"hull.length": "0.0"}, "error", ("length",)),
        ("units-bogus", {"hull.units": '"furlong"'}, "error", ("furlong",)),
        ("x-origin-bogus", {"hull.x_origin": '"FP"'}, "error", ("x_origin",)),
    ]
    s60 = [
        ("s60-valid", {}, "ok", ()),
        ("s60-kg-in-mm", {"mass.kg": "6500"}, "error", ("kg", "6500")),
        ("s60-kg-in-cm", {"mass.kg": "650"}, "error", ("kg", "650")),
        ("s60-cb-out-of-range", {"hull.block_coefficient": "0.95"}, "error", ("block_coefficient",)),
        ("s60-cb-string", {"hull.block_coefficient": '"0.7"'}, "error", ("case.toml", "block_coefficient")),
        ("s60-length-negative", {"hull.length": "-121.92"}, "error", ("length",)),
        ("s60-wigley-variant-on-series60", {"hull.variant": '"III"'}, "error", ("variant",)),
        ("s60-fn1-frank", {"run.froude_number": "[1.0]", "run.section_method": '"frank"',
                           "run.wavelength_over_length": "{ start = 0.3, stop = 3.0, num = 30 }"},
         "ok|warn-ok", ()),
        ("s60-fn5-lewis", {"run.froude_number": "[5.0]",
                           "run.wavelength_over_length": "{ start = 0.3, stop = 3.0, num = 30 }"},
         "ok|warn-ok|error", ("froude",)),
    ]
    cases = []
    for name, ch, expect, names in items:
        text = ch if isinstance(ch, (str, bytes)) else case_toml(ch)
        cases.append(Case(f"toml-{name}", "case-toml", expect, cli=["rao", "case.toml", "-q"],
                          files={**csv, "case.toml": text}, names=names))
    for name, ch, expect, names in s60:
        cases.append(Case(f"toml-{name}", "case-toml", expect, cli=["rao", "case.toml", "-q"],
                          files={"case.toml": case_toml(ch, SERIES60_CASE)}, names=names))
    cases.append(Case("toml-missing-case-file", "case-toml", "error", cli=["rao", "nocase.toml"],
                      names=("nocase.toml",)))
    cases.append(Case("toml-case-is-dir", "case-toml", "error", cli=["rao", "adir"], setup="outdir",
                      names=("adir",)))
    return cases


def output_cases():
    """File-system faults on output (and the umask of result files)."""
    files = {"hull.csv": hull_csv(), "case.toml": case_toml()}
    tiny = ["rao", "case.toml", "-q"]
    return [
        Case("out-readonly-dir", "output-fault", "fault", cli=tiny + ["-o", "ro/out.nc"], files=files,
             setup="readonly_dir", names=("ro/out.nc",)),
        Case("out-missing-dir", "output-fault", "fault", cli=tiny + ["-o", "nodir/out.nc"], files=files,
             names=("nodir",)),
        Case("out-is-directory", "output-fault", "fault|error", cli=tiny + ["-o", "adir"], files=files,
             setup="outdir", names=("adir",)),
        Case("out-dev-full", "output-fault", "fault", cli=tiny + ["-o", "/dev/full"], files=files,
             setup="nobody_dir", user="nobody", names=("/dev/full",)),
        Case("out-disk-full", "output-fault", "fault", cli=tiny + ["-o", "big.nc"], files=files,
             fsize=4096, names=("big.nc",)),
        Case("out-plot-readonly", "output-fault", "fault",
             cli=["rao", "case.toml", "-q", "-o", "out.nc", "--plot", "ro/out.png"], files=files,
             setup="readonly_dir", names=("ro/out.png",)),
        Case("out-plot-same-as-netcdf", "output-fault", "error",
             cli=["rao", "case.toml", "-q", "-o", "same.nc", "--plot", "same.nc"], files=files,
             names=("same.nc",)),
        Case("out-umask", "output-fault", "ok", cli=tiny + ["-o", "out.nc"], files=files, umask=0o022,
             check="umask"),
        Case("out-stats-readonly", "output-fault", "fault",
             cli=["stats", "rao1.nc", "--hs", "3", "--tp", "10", "-q", "-o", "ro/s.nc"], needs=("rao1.nc",),
             setup="readonly_dir", names=("ro/s.nc",)),
        Case("out-stats-missing-dir", "output-fault", "fault",
             cli=["stats", "rao1.nc", "--hs", "3", "--tp", "10", "-q", "-o", "nodir/s.nc"], needs=("rao1.nc",),
             names=("nodir",)),
        Case("out-stats-overwrites-input", "output-fault", "error",
             cli=["stats", "rao1.nc", "--hs", "3", "--tp", "10", "-q", "-o", "rao1.nc"], needs=("rao1.nc",),
             names=("rao1.nc",)),
        Case("out-longterm-missing-dir", "output-fault", "fault",
             cli=["longterm", "rao1.nc", "rec34", "-q", "-o", "nodir/l.nc"], needs=("rao1.nc",),
             names=("nodir",)),
        Case("out-stats-dev-full", "output-fault", "fault",
             cli=["stats", "rao1.nc", "--hs", "3", "--tp", "10", "-q", "-o", "/dev/full"], needs=("rao1.nc",),
             setup="nobody_dir", user="nobody", names=("/dev/full",)),
    ]


def damaged_nc(kind):
    """A builder of a damaged netCDF file from the shared valid ``rao1.nc`` (ctx["fixtures"])."""
    def build(ctx):
        good = open(os.path.join(ctx["fixtures"], "rao1.nc"), "rb").read()
        if kind == "truncated":
            return good[: len(good) // 2]
        if kind == "empty":
            return b""
        if kind == "text":
            return b"this is not a netCDF file\n"
        if kind == "random":
            return _bin(len(good), 3)
        if kind == "flipped":
            return ctx["flipped"]
        if kind == "foreign":
            return open(os.path.join(ctx["fixtures"], "foreign.nc"), "rb").read()
        if kind == "rao-missing-heave":
            return open(os.path.join(ctx["fixtures"], "noheave.nc"), "rb").read()
        if kind == "hdf5-header-only":
            return good[:512]
        raise KeyError(kind)
    return build


NC_KINDS = ("truncated", "empty", "text", "random", "flipped", "foreign", "rao-missing-heave", "hdf5-header-only")


def nc_cases():
    """Damaged .nc files read by `stats`, `longterm` and stripcore.io.read."""
    cases = []
    for k in NC_KINDS:
        f = {"bad.nc": damaged_nc(k)}
        ex = "ok|error" if k == "rao-missing-heave" else "error"
        cases += [
            Case(f"nc-stats-{k}", "damaged-nc", ex, cli=["stats", "bad.nc", "--hs", "3", "--tp", "10"],
                 files=f, names=("bad.nc",)),
            Case(f"nc-longterm-{k}", "damaged-nc", ex, cli=["longterm", "bad.nc", "rec34"], files=f,
                 names=("bad.nc",)),
            Case(f"nc-api-read-{k}", "damaged-nc", ex, api="ds = stripcore.io.read('bad.nc')\nresult = ds",
                 files=f, names=("bad.nc",)),
        ]
    cases.append(Case("nc-stats-missing-file", "damaged-nc", "error", cli=["stats", "none.nc", "--hs", "3",
                                                                            "--tp", "10"], names=("none.nc",)))
    cases.append(Case("nc-stats-directory", "damaged-nc", "error", cli=["stats", "adir", "--hs", "3",
                                                                         "--tp", "10"], setup="outdir",
                      names=("adir",)))
    return cases


SCATTER = "Hs\\Tz,6.5,8.5\n1.5,10,3\n3.5,5,2\n"


def stats_cases():
    """Sea-state options of `stats` and `longterm` on valid RAO files."""
    s1 = ["stats", "rao1.nc"]
    s3 = ["stats", "rao3.nc"]
    need1, need3 = ("rao1.nc",), ("rao3.nc",)
    c = [
        Case("stats-valid", "spectral", "ok", cli=s3 + ["--hs", "3", "--tp", "10"], needs=need3),
        Case("stats-valid-spreading", "spectral", "ok", cli=s3 + ["--hs", "3", "--tp", "10", "--spreading", "1"],
             needs=need3),
        Case("stats-valid-slamming", "spectral", "ok",
             cli=s3 + ["--hs", "3", "--tp", "10", "--station", "0", "--draft", "6", "--freeboard", "4"],
             needs=need3),
        Case("stats-one-heading-spreading", "spectral", "warn-ok",
             cli=s1 + ["--hs", "3", "--tp", "10", "--spreading", "1"], needs=need1, names=("heading",)),
        Case("stats-hs-zero", "spectral", "error|ok", cli=s1 + ["--hs", "0", "--tp", "10"], needs=need1,
             names=("hs",)),
        Case("stats-hs-negative", "spectral", "error", cli=s1 + ["--hs", "-3", "--tp", "10"], needs=need1,
             names=("hs",)),
        Case("stats-hs-nan", "spectral", "error", cli=s1 + ["--hs", "nan", "--tp", "10"], needs=need1,
             names=("hs",)),
        Case("stats-hs-text", "spectral", "error", cli=s1 + ["--hs", "three", "--tp", "10"], needs=need1,
             names=("hs",)),
        Case("stats-tp-negative", "spectral", "error", cli=s1 + ["--hs", "3", "--tp", "-10"], needs=need1,
             names=("tp",)),
        Case("stats-tp-zero", "spectral", "error", cli=s1 + ["--hs", "3", "--tp", "0"], needs=need1,
             names=("tp",)),
        Case("stats-tp-inf", "spectral", "error", cli=s1 + ["--hs", "3", "--tp", "inf"], needs=need1,
             names=("tp",)),
        Case("stats-tz-tiny", "spectral", "error|ok", cli=s1 + ["--hs", "3", "--tz", "0.01"], needs=need1,
             names=("tz",)),
        Case("stats-gamma-below-one", "spectral", "error", cli=s1 + ["--hs", "3", "--tp", "10", "--gamma", "0.5"],
             needs=need1, names=("gamma",)),
        Case("stats-duration-zero", "spectral", "error", cli=s1 + ["--hs", "3", "--tp", "10", "--duration", "0"],
             needs=need1, names=("duration",)),
        Case("stats-spreading-negative", "spectral", "error",
             cli=s3 + ["--hs", "3", "--tp", "10", "--spreading", "-1"], needs=need3, names=("spreading",)),
        Case("stats-station-without-draft", "spectral", "error",
             cli=s1 + ["--hs", "3", "--tp", "10", "--station", "0"], needs=need1, names=("draft",)),
        Case("stats-station-outside-hull", "spectral", "error",
             cli=s1 + ["--hs", "3", "--tp", "10", "--station", "400", "--draft", "6", "--freeboard", "4"],
             needs=need1, names=("station",)),
        Case("stats-freeboard-negative", "spectral", "error",
             cli=s1 + ["--hs", "3", "--tp", "10", "--station", "0", "--draft", "6", "--freeboard", "-4"],
             needs=need1, names=("freeboard",)),
        Case("stats-no-period", "spectral", "error", cli=s1 + ["--hs", "3"], needs=need1),
        Case("longterm-valid", "spectral", "ok", cli=["longterm", "rao3.nc", "rec34"], needs=need3),
        Case("longterm-valid-one-heading", "spectral", "ok|warn-ok", cli=["longterm", "rao1.nc", "rec34",
                                                                           "--long-crested"], needs=need1),
        Case("longterm-one-heading-spreading", "spectral", "warn-ok", cli=["longterm", "rao1.nc", "rec34"],
             needs=need1, names=("heading",)),
        Case("longterm-years-zero", "spectral", "error", cli=["longterm", "rao1.nc", "rec34", "--years", "0"],
             needs=need1, names=("years",)),
        Case("longterm-years-negative", "spectral", "error",
             cli=["longterm", "rao1.nc", "rec34", "--years", "-5"], needs=need1, names=("years",)),
        Case("longterm-total-negative", "spectral", "error",
             cli=["longterm", "rao1.nc", "sc.csv", "--total", "-5"], needs=need1, files={"sc.csv": SCATTER},
             names=("total",)),
        Case("longterm-total-text", "spectral", "error",
             cli=["longterm", "rao1.nc", "sc.csv", "--total", "many"], needs=need1, files={"sc.csv": SCATTER},
             names=("total",)),
        Case("longterm-scatter-missing", "spectral", "error", cli=["longterm", "rao1.nc", "nosuch.csv"],
             needs=need1, names=("nosuch.csv",)),
        Case("longterm-scatter-misspelt", "spectral", "error", cli=["longterm", "rao1.nc", "rec35"],
             needs=need1, names=("rec35",)),
        Case("longterm-scatter-text", "spectral", "error", cli=["longterm", "rao1.nc", "sc.csv"], needs=need1,
             files={"sc.csv": "hello world\n"}, names=("sc.csv",)),
        Case("longterm-scatter-negative", "spectral", "error", cli=["longterm", "rao1.nc", "sc.csv"],
             needs=need1, files={"sc.csv": "Hs\\Tz,6.5,8.5\n1.5,10,-3\n3.5,5,2\n"}, names=("sc.csv",)),
        Case("longterm-scatter-nan", "spectral", "error", cli=["longterm", "rao1.nc", "sc.csv"], needs=need1,
             files={"sc.csv": "Hs\\Tz,6.5,8.5\n1.5,10,nan\n3.5,5,2\n"}, names=("sc.csv",)),
        Case("longterm-scatter-all-zero", "spectral", "error", cli=["longterm", "rao1.nc", "sc.csv"],
             needs=need1, files={"sc.csv": "Hs\\Tz,6.5,8.5\n1.5,0,0\n3.5,0,0\n"}, names=("sc.csv",)),
        Case("longterm-scatter-semicolons", "spectral", "error", cli=["longterm", "rao1.nc", "sc.csv"],
             needs=need1, files={"sc.csv": "Hs\\Tz;6.5;8.5\n1.5;10;3\n3.5;5;2\n"}, names=("sc.csv",)),
        Case("longterm-scatter-ragged", "spectral", "error", cli=["longterm", "rao1.nc", "sc.csv"], needs=need1,
             files={"sc.csv": "Hs\\Tz,6.5,8.5\n1.5,10\n3.5,5,2\n"}, names=("sc.csv",)),
    ]
    return c


def hull_info_cases():
    """Option combinations of `stripcore hull info`."""
    s60 = "validation/series60_todd1963_offsets/series60_cb070_4212W_offsets_fraction.csv"
    kcs = "validation/kcs_nmri_offsets/kcs_offsets_body_plan.csv"

    def repo_file(rel):
        return lambda ctx: open(os.path.join(ctx["root"], rel), "rb").read()

    long_csv = {"hull.csv": hull_csv()}
    hi = ["hull", "info"]
    return [
        Case("hull-series60-default", "hull-info", "ok", cli=hi, stdout_has=("GM_L",)),
        Case("hull-series60-table-no-beam", "hull-info", "ok|error", cli=hi + ["s60.csv"],
             files={"s60.csv": repo_file(s60)}, names=("beam",)),
        Case("hull-series60-table-beam-draft", "hull-info", "ok",
             cli=hi + ["s60.csv", "--length", "121.92", "--beam", "16.26", "--draft", "6.5"],
             files={"s60.csv": repo_file(s60)}, stdout_has=("GM_L",)),
        Case("hull-beam-with-long-csv", "hull-info", "error|warn-ok", cli=hi + ["hull.csv", "--beam", "20"],
             files=long_csv, names=("beam",)),
        Case("hull-draft-series60-spec", "hull-info", "ok|error", cli=hi + ["series60:0.7", "--draft", "5"],
             check="draft5", names=("draft",)),
        Case("hull-beam-series60-spec", "hull-info", "ok|error", cli=hi + ["series60:0.7", "--beam", "20"],
             stdout_has=("20.0000 m",), names=("beam",)),
        Case("hull-n-stations-zero", "hull-info", "error", cli=hi + ["--n-stations", "0"],
             names=("stations",)),
        Case("hull-n-stations-one", "hull-info", "error", cli=hi + ["--n-stations", "1"],
             names=("stations",)),
        Case("hull-n-stations-negative", "hull-info", "error", cli=hi + ["--n-stations", "-3"],
             names=("stations",)),
        Case("hull-n-stations-15", "hull-info", "ok", cli=hi + ["--n-stations", "15"],
             stdout_has=("15 stations",)),
        Case("hull-n-stations-huge", "hull-info", "error|ok", cli=hi + ["--n-stations", "10000000"],
             names=("stations",)),
        Case("hull-kcs-embedded", "hull-info", "ok", cli=hi + ["kcs"], stdout_has=("GM_L",)),
        Case("hull-kcs-csv", "hull-info", "ok|error", cli=hi + ["kcs.csv"], files={"kcs.csv": repo_file(kcs)},
             names=("detached",)),
        Case("hull-kcs-csv-detached", "hull-info", "ok",
             cli=hi + ["kcs.csv", "--length", "230", "--draft", "10.8", "--detached"],
             files={"kcs.csv": repo_file(kcs)}, stdout_has=("GM_L",)),
        Case("hull-wigley-V", "hull-info", "error", cli=hi + ["wigley:V"], names=("V",)),
        Case("hull-series60-cb-095", "hull-info", "error", cli=hi + ["series60:0.95"], names=("0.95",)),
        Case("hull-series60-cb-text", "hull-info", "error", cli=hi + ["series60:abc"], names=("abc",)),
        Case("hull-unknown-spec", "hull-info", "error", cli=hi + ["titanic"], names=("titanic",)),
        Case("hull-length-negative", "hull-info", "error", cli=hi + ["--length", "-5"], names=("length",)),
        Case("hull-length-nan", "hull-info", "error", cli=hi + ["--length", "nan"], names=("length",)),
        Case("hull-draft-zero", "hull-info", "error", cli=hi + ["hull.csv", "--draft", "0"], files=long_csv,
             names=("draft",)),
        Case("hull-draft-above-offsets", "hull-info", "error", cli=hi + ["hull.csv", "--draft", "100"],
             files=long_csv, names=("draft",)),
        Case("hull-x-origin-ap", "hull-info", "ok", cli=hi + ["hull.csv", "--x-origin", "AP"],
             files={"hull.csv": hull_csv([[s, x + L / 2, y, z] for s, x, y, z in wigley_points()],
                                         meta={"length": "100.0", "draft": "6.0"})},
             stdout_has=("GM_L",)),
        Case("hull-case-toml", "hull-info", "ok", cli=hi + ["case.toml"],
             files={"hull.csv": hull_csv(), "case.toml": case_toml()}, stdout_has=("GM_L",)),
        Case("hull-case-toml-kg-in-mm", "hull-info", "error", cli=hi + ["case.toml"],
             files={"hull.csv": hull_csv(), "case.toml": case_toml({"mass.kg": "4000"})}, names=("kg",)),
        Case("hull-missing-file", "hull-info", "error", cli=hi + ["nofile.csv"], names=("nofile.csv",)),
        Case("hull-no-subcommand", "hull-info", "error|ok", cli=["hull"]),
        Case("cli-unknown-command", "hull-info", "error", cli=["raos"], names=("raos",)),
        Case("cli-version", "hull-info", "ok", cli=["--version"]),
    ]


def process_cases():
    """Signals, broken pipes, a read-only install, bench options."""
    big = case_toml({"hull.n_stations": "41", "run.section_method": '"frank"',
                     "run.froude_number": "[0.1, 0.2, 0.3]", "run.wave_direction_deg": "[120, 150, 180]",
                     "run.wavelength_over_length": "{ start = 0.3, stop = 3.0, num = 80 }"}, SERIES60_CASE)
    files = {"case.toml": big}
    ro_env = {"HOME": "home", "NUMBA_CACHE_DIR": None, "XDG_CACHE_HOME": None}
    return [
        Case("sig-int-rao", "signal", "signal", cli=["rao", "case.toml", "-o", "sig.nc"], files=files,
             signal=signal.SIGINT, signal_after=2.0),
        Case("sig-term-rao", "signal", "signal", cli=["rao", "case.toml", "-o", "sig.nc"], files=files,
             signal=signal.SIGTERM, signal_after=2.0),
        Case("sig-int-rao-early", "signal", "signal", cli=["rao", "case.toml", "-o", "sig.nc"], files=files,
             signal=signal.SIGINT, signal_after=1.0),
        Case("pipe-stats-head", "broken-pipe", "ok", cli=["stats", "rao3.nc", "--hs", "3", "--tp", "10", "-o", ""],
             needs=("rao3.nc",), pipe="head"),
        Case("pipe-stats-closed", "broken-pipe", "ok", cli=["stats", "rao3.nc", "--hs", "3", "--tp", "10",
                                                             "-o", ""], needs=("rao3.nc",), pipe="close"),
        Case("pipe-hull-info-closed", "broken-pipe", "ok", cli=["hull", "info"], pipe="close"),
        Case("pipe-longterm-head", "broken-pipe", "ok", cli=["longterm", "rao3.nc", "rec34", "-o", ""],
             needs=("rao3.nc",), pipe="head"),
        Case("pipe-help-closed", "broken-pipe", "ok", cli=["rao", "--help"], pipe="close"),
        Case("readonly-install-import-sections", "read-only", "ok|warn-ok",
             api="import sections\nresult = sections.solve(sections.Section.semicircle(1.0), [1.0], 'lewis')",
             env=ro_env, setup="readonly_home", user="nobody"),
        Case("readonly-install-hull-info", "read-only", "ok|warn-ok", cli=["hull", "info"], env=ro_env,
             setup="readonly_home", user="nobody"),
        Case("readonly-numba-cache-dir", "read-only", "ok|warn-ok",
             api="import sections\nresult = sections.solve(sections.Section.semicircle(1.0), [1.0], 'lewis')",
             env={"HOME": "home", "NUMBA_CACHE_DIR": "cache"}, setup="readonly_home", user="nobody"),
        Case("bench-repeat-zero", "bench", "error", cli=["bench", "--no-cold", "--repeat", "0"],
             names=("repeat",)),
        Case("bench-repeat-negative", "bench", "error", cli=["bench", "--no-cold", "--repeat", "-2"],
             names=("repeat",)),
        Case("bench-method-misspelt", "bench", "error", cli=["bench", "--no-cold", "--section-method", "frnak"],
             names=("frnak",)),
        Case("bench-lewis", "bench", "ok", cli=["bench", "--no-cold", "--repeat", "1", "--section-method",
                                                 "lewis"]),
        Case("rao-default-frank-fn1", "high-speed", "ok|warn-ok",
             cli=["rao", "case.toml", "-q"], files={"case.toml": case_toml(
                 {"run.section_method": '"frank"', "run.froude_number": "[1.0]",
                  "run.wave_direction_deg": "[90, 135, 180]",
                  "run.wavelength_over_length": "{ start = 0.3, stop = 3.0, num = 30 }"}, SERIES60_CASE)}),
        Case("rao-conformal-fn5", "high-speed", "ok|warn-ok|error",
             cli=["rao", "case.toml", "-q"], files={"case.toml": case_toml(
                 {"run.section_method": '"conformal"', "run.froude_number": "[5.0]",
                  "run.wavelength_over_length": "{ start = 0.3, stop = 3.0, num = 30 }"}, SERIES60_CASE)},
             names=("froude",)),
        Case("rao-cli-stf-with-lewis", "cli-options", "error", cli=["rao", "--excitation", "stf", "-q", "--no-plot"],
             names=("stf",)),
        Case("rao-cli-method-misspelt", "cli-options", "error", cli=["rao", "--section-method", "lewiss"],
             names=("lewiss",)),
    ]


API_PRELUDE = """
import numpy as np, stripcore, sections
from stripcore.hull.embedded import series60, wigley
"""


def api_cases():
    """The Python API: rao(), solve(), Section(), spectral functions, io.write."""
    s60 = "hull = series60(0.70, n_stations=9)\n"
    rao_ok = "omega=[0.5, 0.8], wave_direction=np.pi, forward_speed=5.0"
    semi = "sec = sections.Section.semicircle(1.0)\n"
    rd = "ds = stripcore.io.read('rao1.nc')\n"
    rd3 = "ds = stripcore.io.read('rao3.nc')\n"
    sp = "from stripcore.spectral import spectra, response, statistics\nw = np.linspace(0.2, 2.0, 50)\n"
    items = [
        # id, kind, expect, snippet, names, needs
        ("rao-valid", "api-rao", "ok", s60 + f"result = stripcore.rao(hull, {rao_ok})", (), ()),
        ("rao-omega-zero", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[0.0, 0.5])", ("omega",), ()),
        ("rao-omega-negative", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[-0.5])", ("omega",), ()),
        ("rao-omega-nan", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[np.nan])", ("omega",), ()),
        ("rao-omega-empty", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[])", ("omega",), ()),
        ("rao-omega-2d", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[[0.5, 0.6]])", ("omega",), ()),
        ("rao-omega-strings", "api-rao", "error", s60 + "stripcore.rao(hull, omega=['a'])", ("omega",), ()),
        ("rao-omega-huge-grid", "resources", "error", s60 + "stripcore.rao(hull, omega=np.linspace(0.2, 2, 10**8))",
         ("omega",), ()),
        ("rao-heading-degrees", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[0.5], wave_direction=180)",
         ("wave_direction",), ()),
        ("rao-speed-nan", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[0.5], forward_speed=np.nan)",
         ("forward_speed",), ()),
        ("rao-speed-and-froude", "api-rao", "error",
         s60 + "stripcore.rao(hull, omega=[0.5], forward_speed=5.0, froude_number=0.2)", ("froude",), ()),
        ("rao-froude-5", "high-speed", "ok|warn-ok|error",
         s60 + "result = stripcore.rao(hull, wavelength_over_length=np.linspace(0.3, 3, 30), froude_number=5.0)",
         ("froude",), ()),
        ("rao-method-misspelt", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[0.5], section_method='lewiss')",
         ("lewiss",), ()),
        ("rao-theory-misspelt", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[0.5], theory='ordinery')",
         ("ordinery",), ()),
        ("rao-end-terms-no", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[0.5], end_terms='no')",
         ("end_terms",), ()),
        ("rao-end-terms-false-string", "api-rao", "error",
         s60 + "stripcore.rao(hull, omega=[0.5], end_terms='false')", ("end_terms",), ()),
        ("rao-end-terms-int", "api-rao", "error|ok", s60 + "result = stripcore.rao(hull, omega=[0.5], end_terms=0)",
         ("end_terms",), ()),
        ("rao-frequencies-misspelt", "api-rao", "error",
         s60 + "stripcore.rao(hull, omega=[0.5], frequencies='exakt')", ("exakt",), ()),
        ("rao-excitation-misspelt", "api-rao", "error",
         s60 + "stripcore.rao(hull, omega=[0.5], excitation='stfx')", ("stfx",), ()),
        ("rao-stf-lewis", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[0.5], excitation='stf')",
         ("stf",), ()),
        ("rao-x-outside", "api-rao", "error", s60 + "stripcore.rao(hull, omega=[0.5], x=[1000.0])", ("x",), ()),
        ("rao-section-options-string", "api-rao", "error",
         s60 + "stripcore.rao(hull, omega=[0.5], section_options='fast')", ("section_options",), ()),
        ("rao-not-a-hull", "api-rao", "error", "stripcore.rao('series60', omega=[0.5])", ("hull",), ()),
        ("rao-frank-fn1", "high-speed", "ok|warn-ok",
         "hull = series60(0.70)\nresult = stripcore.rao(hull, wavelength_over_length=np.linspace(0.3, 3, 30), "
         "froude_number=1.0, wave_direction=np.radians([90, 135, 180]), section_method='frank')", (), ()),
        ("series60-cb-out-of-range", "api-rao", "error", "series60(0.95)", ("0.95",), ()),
        ("series60-kg-in-mm", "api-rao", "error", "series60(0.70, kg=6500.0)", ("6500",), ()),
        ("wigley-variant", "api-rao", "error", "wigley('V')", ("V",), ()),
        ("from-offsets-missing", "api-rao", "error", "stripcore.Hull.from_offsets('none.csv')", ("none.csv",), ()),
        ("sec-valid-huge-omega", "sections", "ok|error",
         semi + "result = sections.solve(sec, np.sqrt(300 * 9.81), 'frank')", (), ()),
        ("sec-lewis-huge-omega", "sections", "ok|error",
         semi + "result = sections.solve(sec, [np.sqrt(500 * 9.81)], 'lewis')", (), ()),
        ("sec-conformal-huge-omega", "sections", "ok|error",
         "sec = sections.Section.rectangle(2.0, 1.0)\n"
         "result = sections.solve(sec, [np.sqrt(300 * 9.81)], 'conformal')", (), ()),
        ("sec-frank-rect-huge-omega", "sections", "ok|error",
         "sec = sections.Section.rectangle(2.0, 1.0)\nresult = sections.solve(sec, [30.0, 60.0], 'frank')", (), ()),
        ("sec-omega-zero", "sections", "error", semi + "sections.solve(sec, [0.0], 'lewis')", ("omega",), ()),
        ("sec-omega-negative", "sections", "error", semi + "sections.solve(sec, [-1.0], 'frank')", ("omega",), ()),
        ("sec-omega-nan", "sections", "error", semi + "sections.solve(sec, [np.nan], 'lewis')", ("omega",), ()),
        ("sec-omega-inf", "sections", "error", semi + "sections.solve(sec, [np.inf], 'frank')", ("omega",), ()),
        ("sec-method-misspelt", "sections", "error", semi + "sections.solve(sec, [1.0], 'frnak')", ("frnak",), ()),
        ("sec-lenient-string", "sections", "error", semi + "sections.solve(sec, [1.0], 'lewis', lenient='yes')",
         ("lenient",), ()),
        ("sec-dofs-pitch", "sections", "error", semi + "sections.solve(sec, [1.0], 'lewis', dofs=('Pitch',))",
         ("Pitch",), ()),
        ("sec-rho-negative", "sections", "error", semi + "sections.solve(sec, [1.0], 'lewis', rho=-1025.0)",
         ("rho",), ()),
        ("sec-g-zero", "sections", "error", semi + "sections.solve(sec, [1.0], 'lewis', g=0.0)", ("g",), ()),
        ("sec-frank-huge-panels", "resources", "error",
         semi + "sections.solve(sec, [1.0], 'frank', n_panels=2000000)", ("panel",), ()),
        ("sec-frank-huge-grid", "resources", "error",
         semi + "sections.solve(sec, np.linspace(0.1, 3, 10**8), 'frank')", ("omega",), ()),
        ("sec-unknown-option", "sections", "error", semi + "sections.solve(sec, [1.0], 'lewis', bogus_option=5)",
         ("bogus_option",), ()),
        ("section-zero-area", "sections", "error", "sections.Section([0, 0, 0], [-2, -1, 0])", (), ()),
        ("section-zero-area-solve", "sections", "error",
         "sections.solve(sections.Section([0, 1e-14, 1e-14], [-2, -1, 0]), [1.0], 'frank')", (), ()),
        ("section-self-intersecting", "sections", "error",
         "sections.solve(sections.Section([0, 1, 0.5, 0.5], [-1, -1, -1, 0]), [1.0], 'frank')",
         (), ()),
        ("section-nan", "sections", "error", "sections.Section([0, np.nan, 1], [-1, -0.5, 0])", ("nan",), ()),
        ("section-negative-y", "sections", "error", "sections.Section([0, -0.5, 1], [-1, -0.5, 0])", ("y",), ()),
        ("section-length-mismatch", "sections", "error", "sections.Section([0, 0.5, 1], [-1, 0])", ("z",), ()),
        ("section-one-point", "sections", "error", "sections.Section([1], [0])", (), ()),
        ("section-strings", "sections", "error", "sections.Section(['a', 'b'], [0, -1])", ("y",), ()),
        ("section-above-water", "sections", "error", "sections.Section([0, 1, 1], [-1, 0.5, 0])", ("z",), ()),
        ("section-semicircle-negative", "sections", "error", "sections.Section.semicircle(-1.0)", ("radius",), ()),
        ("section-rectangle-zero", "sections", "error", "sections.Section.rectangle(0.0, 1.0)", ("beam",), ()),
        ("spec-hs-zero", "spectral-api", "error|ok", sp + "result = spectra.jonswap(w, 0.0, 10.0)", ("hs",), ()),
        ("spec-hs-negative", "spectral-api", "error", sp + "spectra.jonswap(w, -1.0, 10.0)", ("hs",), ()),
        ("spec-tp-negative", "spectral-api", "error", sp + "spectra.jonswap(w, 3.0, -10.0)", ("tp",), ()),
        ("spec-tp-zero", "spectral-api", "error", sp + "spectra.jonswap(w, 3.0, 0.0)", ("tp",), ()),
        ("spec-gamma-zero", "spectral-api", "error", sp + "spectra.jonswap(w, 3.0, 10.0, gamma=0.0)", ("gamma",), ()),
        ("spec-omega-negative", "spectral-api", "error", sp + "spectra.jonswap(-w, 3.0, 10.0)", ("omega",), ()),
        ("spec-name-misspelt", "spectral-api", "error", sp + "spectra.wave_spectrum(w, 'jonswapp', 3.0, tp=10.0)",
         ("jonswapp",), ()),
        ("spec-two-periods", "spectral-api", "error", sp + "spectra.wave_spectrum(w, 'jonswap', 3.0, tp=10.0, tz=8.0)",
         ("tz",), ()),
        ("spec-response-hs-zero", "spectral-api", "error|ok",
         sp + rd + "rs = response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, 'jonswap', 0.0, "
                   "tp=10.0))\nresult = statistics.short_term_statistics(rs)", ("hs",), ("rao1.nc",)),
        ("spec-stats-valid", "spectral-api", "ok",
         sp + rd3 + "rs = response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, 'jonswap', 3.0, "
                    "tp=10.0))\nresult = statistics.short_term_statistics(rs)", (), ("rao3.nc",)),
        ("spec-one-heading-spreading", "spectral-api", "warn-ok",
         sp + rd + "rs = response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, 'jonswap', 3.0, "
                   "tp=10.0))\nresult = response.short_crested(rs, s=1.0)", ("heading",), ("rao1.nc",)),
        ("spec-spreading-negative", "spectral-api", "error",
         sp + rd3 + "rs = response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, 'jonswap', 3.0, "
                    "tp=10.0))\nresponse.short_crested(rs, s=-1.0)", ("s",), ("rao3.nc",)),
        ("spec-spreading-kind-misspelt", "spectral-api", "error",
         sp + rd3 + "rs = response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, 'jonswap', 3.0, "
                    "tp=10.0))\nresponse.short_crested(rs, kind='cosin')", ("cosin",), ("rao3.nc",)),
        ("spec-response-not-rao", "spectral-api", "error",
         sp + "import xarray as xr\nresponse.response_spectra(xr.Dataset({'a': ('t', [1.0])}), "
              "spectra.jonswap(w, 3.0, 10.0))", (), ()),
        ("io-write-missing-dir", "api-io", "fault", rd + "stripcore.io.write(ds, 'nodir/x.nc')", ("nodir",),
         ("rao1.nc",)),
        ("io-write-not-dataset", "api-io", "error", "stripcore.io.write({'a': 1}, 'x.nc')", (), ()),
        ("io-write-nan", "api-io", "error|ok", rd + "ds['heave'][:] = np.nan\nstripcore.io.write(ds, 'x.nc')",
         ("nan",), ("rao1.nc",)),
        ("io-roundtrip", "api-io", "ok", rd + "stripcore.io.write(ds, 'x.nc')\nresult = stripcore.io.read('x.nc')",
         (), ("rao1.nc",)),
    ]
    return [Case(f"api-{i}", kind, expect, api=code, names=names, needs=needs)
            for i, kind, expect, code, names, needs in items]


def all_cases():
    """Every case of the harness, ids unique."""
    cases = csv_cases() + toml_cases() + output_cases() + nc_cases() + stats_cases() + hull_info_cases() \
        + process_cases() + api_cases()
    ids = [c.id for c in cases]
    dup = {i for i in ids if ids.count(i) > 1}
    assert not dup, dup
    return cases


