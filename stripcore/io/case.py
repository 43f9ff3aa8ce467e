"""TOML case files: hull, masses, speeds, headings, frequencies, cuts, section method, outputs.

Example (every key optional except a hull)::

    title = "Series 60 Cb 0.70 in bow seas"

    [hull]
    embedded = "series60"          # "series60" | "wigley" | "kcs", or:
    # offsets = "hull.csv"         # long-format CSV or Series 60 table, path relative to this file
    block_coefficient = 0.70       # series60
    length = 121.92                # m
    # variant = "I"                # wigley
    # beam = 17.4; draft = 7.0; x_origin = "AP"; units = "m"
    n_stations = 41                # resample, denser toward the ends
    rho = 1025.0

    [mass]
    pitch_gyradius_over_length = 0.25   # or pitch_gyradius = 30.48 (m)
    # kg = 6.0                     # m above the baseline (default KB)
    # lcg = 0.5                    # m, same origin as the offsets' x (AP or midship; checked against LCB)
    # weight_file = "weights.csv"  # columns x, mass_per_length [kg/m]
    # accept_unusual_mass = false  # true keeps a KG or k_yy outside the plausible ranges (never GM_L <= 0)

    [run]
    froude_number = [0.2]          # or forward_speed = [...] (m/s)
    wave_direction_deg = [90, 120, 150, 180]   # degrees here (radians inside); or wave_direction (rad)
    wavelength_over_length = { start = 0.3, stop = 3.0, num = 30 }   # or a list; or omega = [...] (rad/s)
    cuts_over_length = [-0.25, 0.0, 0.25]      # or cuts = [...] (m, midship axes); default the stations
    section_method = "auto"        # auto (default) | lewis | conformal | frank
    theory = "ordinary"            # ordinary | modified
    end_terms = true               # true | false (a TOML boolean, not a string)
    frequencies = "auto"           # auto | exact | table (section coefficients over |omega_e|)
    excitation = "relative_motion" # relative_motion | stf (needs section_method = "frank", theory = "modified")

    [output]
    netcdf = "rao.nc"
    plot = "rao.png"               # "" for none

The whole file is checked before anything is computed: TOML syntax (file, line
and column), unknown tables and keys (usually typos: the message suggests the
nearest name), keys that do not apply to the hull kind, the type and range of
every value (``kg = [1, 2]``, ``netcdf = 5``, ``kg = "six"``, ``num = -5``,
``end_terms = "false"`` are refused naming file, line, table and key), pairs of
alternatives given together, and the two outputs naming the same file. Errors
that only appear while the hull and its masses are built (the offsets file, a
KG implausible for the hull) name the case file and the table as well.
"""
from __future__ import annotations

import csv
import difflib
import math
import os
import re
import tomllib
from dataclasses import dataclass, field

import numpy as np

from sections.radiation import ROUTES, SOLVERS

from ..errors import CaseError, HullInputError, MassError
from ..files import check_output_path
from ..hull import embedded
from ..hull.hull import MAX_STATIONS as _HULL_MAX_STATIONS
from ..hull.mass import GYRADIUS_MAX_OVER_L, GYRADIUS_MIN_OVER_L
from ..hull.readers import read_hull, register_suffix
from ..strip.excitation import EXCITATIONS
from ..strip.fukuda import THEORIES
from ..strip.rao import FREQUENCY_MODES, X_OUTSIDE_LIMIT

#: Largest ``num`` of a ``{start, stop, num}`` grid (a larger one is a typo, not a run).
MAX_GRID_POINTS = 100_000

#: Largest ``[hull] n_stations``: the hull's own bound (:data:`stripcore.hull.hull.MAX_STATIONS`).
MAX_STATIONS = _HULL_MAX_STATIONS

#: Suffixes of the plot files matplotlib writes (the plot's format follows its suffix).
PLOT_SUFFIXES = (".png", ".pdf", ".svg", ".svgz", ".eps", ".ps", ".jpg", ".jpeg", ".tif", ".tiff", ".webp")

#: Hull keys that apply to each kind of hull (``[hull] embedded = ...`` or ``offsets = ...``).
HULL_KEYS = {
    "series60": {"embedded", "block_coefficient", "length", "beam", "draft", "n_stations", "rho", "g"},
    "wigley": {"embedded", "variant", "length", "beam", "draft", "n_stations", "rho", "g"},
    "kcs": {"embedded", "scale", "n_stations", "rho", "g"},
    "offsets": {"offsets", "length", "beam", "draft", "x_origin", "units", "n_stations", "rho", "g", "detached"},
}


# --------------------------------------------------------------------------- value checks
def _describe(v):
    """``"a list [1, 2]"``: the TOML type and value of ``v`` for a message."""
    if isinstance(v, bool):
        kind = "a boolean"
        text = "true" if v else "false"
    elif isinstance(v, int):
        kind, text = "an integer", repr(v)
    elif isinstance(v, float):
        kind, text = "a float", repr(v)
    elif isinstance(v, str):
        kind, text = "a string", repr(v)
    elif isinstance(v, list):
        kind, text = "a list", repr(v)
    elif isinstance(v, dict):
        kind, text = "a table", repr(v)
    else:
        kind, text = f"a {type(v).__name__}", str(v)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"{kind} {text}"


class _Bad(Exception):
    """A value check failed: ``(message, rule)``; :class:`_Checker` adds file, line, table and key."""

    def __init__(self, message, rule="case-type"):
        super().__init__(message)
        self.message, self.rule = message, rule


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _number(v, *, lo=None, hi=None, positive=False, nonneg=False, what="a number"):
    """A finite TOML number (not a boolean), optionally in a range."""
    if not _is_number(v):
        raise _Bad(f"expected {what}, got {_describe(v)}")
    if not math.isfinite(v):
        raise _Bad(f"expected a finite number, got {v!r}", "not-finite")
    if positive and not v > 0:
        raise _Bad(f"must be > 0, got {v!r}", "not-positive")
    if nonneg and v < 0:
        raise _Bad(f"must be >= 0, got {v!r}", "negative")
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        raise _Bad(f"must lie in [{lo:g}, {hi:g}], got {v!r}", "out-of-range")
    return float(v)


def _integer(v, *, minimum, maximum=None):
    """A TOML integer >= ``minimum`` (a float such as 21.0 or 21.5 is refused: counts are integers)."""
    if isinstance(v, bool) or not isinstance(v, int):
        raise _Bad(f"expected an integer >= {minimum}, got {_describe(v)}")
    if v < minimum:
        raise _Bad(f"must be an integer >= {minimum}, got {v}", "out-of-range")
    if maximum is not None and v > maximum:
        raise _Bad(f"{v} is more than {maximum} (a typo?)", "out-of-range")
    return v


def _boolean(v):
    """A TOML boolean: ``true`` or ``false`` (the string ``"false"`` is refused, not read as true)."""
    if not isinstance(v, bool):
        raise _Bad(f"expected true or false (a TOML boolean, without quotes), got {_describe(v)}")
    return v


def _string(v, *, empty=True):
    if not isinstance(v, str):
        raise _Bad(f"expected a string, got {_describe(v)}")
    if not empty and not v.strip():
        raise _Bad("must not be empty", "empty")
    return v


def _choice(allowed, *, ignore_case=False):
    """Check of an enumerated string: one of ``allowed`` (the message lists them and the nearest)."""
    def check(v):
        if not isinstance(v, str):
            raise _Bad(f"expected one of {', '.join(repr(a) for a in allowed)}, got {_describe(v)}")
        for a in allowed:
            if v == a or (ignore_case and v.lower() == a.lower()):
                return a
        near = difflib.get_close_matches(v, list(allowed), n=1, cutoff=0.5)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        raise _Bad(f"{v!r} is not one of {', '.join(repr(a) for a in allowed)}{hint}", "unknown-value")
    return check


def _grid(v, **bounds):
    """A number, a non-empty list of numbers or ``{start, stop, num}``, each value checked by ``bounds``."""
    what = "a number, a list of numbers or {start, stop, num}"
    if isinstance(v, dict):
        extra = sorted(set(v) - {"start", "stop", "num"})
        missing = sorted({"start", "stop", "num"} - set(v))
        if extra or missing:
            raise _Bad("a grid table needs exactly start, stop, num; " +
                       (f"unknown {extra}" if extra else f"missing {missing}"), "case-key")
        for k in ("start", "stop"):
            try:
                _number(v[k], **bounds)
            except _Bad as e:
                raise _Bad(f"{k}: {e.message}", e.rule) from None
        try:
            num = _integer(v["num"], minimum=1)
        except _Bad as e:
            raise _Bad(f"num: {e.message}", e.rule) from None
        if num > MAX_GRID_POINTS:
            raise _Bad(f"num: {num} points is more than {MAX_GRID_POINTS} (a typo?)", "out-of-range")
        return np.linspace(float(v["start"]), float(v["stop"]), num)
    values = v if isinstance(v, list) else [v]
    if not values:
        raise _Bad(f"expected {what}, got an empty list", "empty")
    out = []
    for i, item in enumerate(values):
        if isinstance(item, (list, dict)) or not _is_number(item):
            raise _Bad(f"expected {what}, got {_describe(v)}" if not isinstance(v, list) else
                       f"item {i}: expected a number, got {_describe(item)}")
        try:
            out.append(_number(item, **bounds))
        except _Bad as e:
            raise _Bad(e.message if not isinstance(v, list) else f"item {i}: {e.message}", e.rule) from None
    return np.asarray(out, float)


def _degrees(v):
    """Headings in degrees, [0, 360] (rule ``heading-range``)."""
    try:
        return _grid(v, lo=0.0, hi=360.0)
    except _Bad as e:
        raise _Bad(e.message, "heading-range" if e.rule == "out-of-range" else e.rule) from None


def _radians(v):
    """Headings in radians, [0, 2 pi]; values beyond look like degrees (the message says so)."""
    try:
        return _grid(v, lo=0.0, hi=2 * math.pi)
    except _Bad as e:
        if e.rule == "out-of-range":
            raise _Bad(f"{e.message} rad: degrees? (use wave_direction_deg)", "heading-range") from None
        raise


def _numbers(v):
    """A non-empty list of finite numbers (a weight curve)."""
    if not isinstance(v, list):
        raise _Bad(f"expected a list of numbers, got {_describe(v)}")
    return _grid(v)


_POSITIVE = dict(positive=True)
_SCHEMA = {
    "": {"title": _string, "hull": None, "mass": None, "run": None, "output": None},
    "hull": {
        "embedded": _choice(("series60", "wigley", "kcs")),
        "offsets": lambda v: _string(v, empty=False),
        "block_coefficient": lambda v: _number(v, lo=0.60, hi=0.80),
        "length": lambda v: _number(v, **_POSITIVE), "beam": lambda v: _number(v, **_POSITIVE),
        "draft": lambda v: _number(v, **_POSITIVE),
        "variant": _choice(("I", "II", "III", "IV")),
        "x_origin": _choice(("AP", "midship"), ignore_case=True),
        "units": _choice(("m", "mm")),
        "n_stations": lambda v: _integer(v, minimum=3, maximum=MAX_STATIONS),
        "rho": lambda v: _number(v, **_POSITIVE), "g": lambda v: _number(v, **_POSITIVE),
        "scale": lambda v: _number(v, **_POSITIVE),
        "detached": _choice(("error", "drop", "bridge")),
    },
    "mass": {
        "pitch_gyradius": lambda v: _number(v, **_POSITIVE),
        "pitch_gyradius_over_length": lambda v: _number(v, **_POSITIVE),
        "kg": _number, "lcg": _number,
        "weight_file": lambda v: _string(v, empty=False),
        "mass_per_length": _numbers, "mass_x": _numbers,
        "mass_rtol": lambda v: _number(v, **_POSITIVE), "lcg_tolerance": lambda v: _number(v, **_POSITIVE),
        "accept_unusual_mass": _boolean,
    },
    "run": {
        "froude_number": lambda v: _grid(v, nonneg=True), "forward_speed": lambda v: _grid(v, nonneg=True),
        "wave_direction_deg": lambda v: _degrees(v),
        "wave_direction": lambda v: _radians(v),
        "wavelength_over_length": lambda v: _grid(v, **_POSITIVE), "omega": lambda v: _grid(v, **_POSITIVE),
        "cuts_over_length": lambda v: _grid(v, lo=-1.0, hi=1.0), "cuts": _grid,
        "section_method": None,                 # the registered routes, looked up when checked
        "theory": _choice(THEORIES), "end_terms": _boolean, "frequencies": _choice(FREQUENCY_MODES),
        "excitation": _choice(EXCITATIONS),
    },
    "output": {"netcdf": _string, "plot": _string},
}

#: The tables and keys a case file may hold.
_KEYS = {table: set(keys) for table, keys in _SCHEMA.items()}

#: Pairs of alternatives: at most one of each.
_ALTERNATIVES = (("hull", "embedded", "offsets"), ("mass", "pitch_gyradius", "pitch_gyradius_over_length"),
                 ("mass", "weight_file", "mass_per_length"), ("run", "froude_number", "forward_speed"),
                 ("run", "wave_direction_deg", "wave_direction"), ("run", "wavelength_over_length", "omega"),
                 ("run", "cuts", "cuts_over_length"))


class _Checker:
    """Checks of one case file; every error names the file, the line of the key, the table and the key."""

    def __init__(self, file, text):
        self.file = file
        self.lines = text.splitlines()

    def line_of(self, table, key=None):
        """1-based line of ``key`` in ``[table]`` (or of the table header), None if not found."""
        current = ""
        key_re = re.compile(rf"^\s*(?:{re.escape(key)}|\"{re.escape(key)}\"|'{re.escape(key)}')\s*[=.]"
                            ) if key else None
        for i, ln in enumerate(self.lines, 1):
            m = re.match(r"^\s*\[\s*([^\[\]]+?)\s*\]\s*(#.*)?$", ln)
            if m:
                current = m.group(1).strip()
                if key is None and current == table:
                    return i
                continue
            if key_re is not None and current == table and key_re.match(ln):
                return i
        return None

    def error(self, table, key, message, rule="case-type", cls=CaseError):
        where = f"[{table or 'top level'}]" + (f" {key}" if key else "")
        return cls(f"{where}: {message}", rule, file=self.file, line=self.line_of(table, key))

    def check(self, table, key, value, fn):
        try:
            return fn(value)
        except _Bad as e:
            raise self.error(table, key, e.message, e.rule) from None


def _load_toml(path, file):
    """The parsed case file and its :class:`_Checker` (a BOM is accepted; syntax errors name line and column)."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read()
    except OSError as e:
        raise CaseError(f"cannot read the case file: {e.strerror}", "unreadable", file=file) from None
    if raw.startswith(b"\xef\xbb\xbf"):
        raw = raw[3:]
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        line = raw[:e.start].count(b"\n") + 1
        raise CaseError(f"not UTF-8 text (byte 0x{raw[e.start]:02x} at offset {e.start}): a TOML case file is "
                        "UTF-8 text", "not-utf8", file=file, line=line) from None
    try:
        cfg = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        m = re.search(r"at line (\d+)", str(e))
        raise CaseError(f"not valid TOML: {e}", "toml-syntax", file=file,
                        line=int(m.group(1)) if m else None) from None
    return cfg, _Checker(file, text)


def _check_keys(cfg, chk):
    """Tables are tables, every table and key is known (with the nearest name suggested)."""
    for key in cfg:
        if key not in _KEYS[""]:
            near = difflib.get_close_matches(key, sorted(_KEYS[""] - {"title"}) + ["title"], n=1, cutoff=0.6)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            what = "table" if isinstance(cfg[key], dict) else "key"
            raise CaseError(f"unknown {what} {key!r}{hint}; a case file has title, [hull], [mass], [run], "
                            "[output]", "case-key", file=chk.file,
                            line=chk.line_of(key) if what == "table" else chk.line_of("", key))
    for table, keys in _KEYS.items():
        if table == "":
            continue
        tab = cfg.get(table, {})
        if not isinstance(tab, dict):
            raise CaseError(f"{table} must be a table [{table}], got {_describe(tab)}", "case-key", file=chk.file,
                            line=chk.line_of("", table))
        for key in tab:
            if key not in keys:
                near = difflib.get_close_matches(key, sorted(keys), n=1, cutoff=0.6)
                hint = f" (did you mean {near[0]!r}?)" if near else ""
                raise CaseError(f"unknown key {key!r} in [{table}]{hint}; allowed: {', '.join(sorted(keys))}",
                                "case-key", file=chk.file, line=chk.line_of(table, key))
    for table, a, b in _ALTERNATIVES:
        tab = cfg.get(table, {})
        if a in tab and b in tab:
            raise chk.error(table, b, f"give {a} or {b}, not both", "case-key")


def _checked_values(cfg, chk):
    """Every value of the file checked and converted: ``{table: {key: value}}``."""
    routes = tuple(sorted(set(SOLVERS) | set(ROUTES)))
    out = {}
    for table, schema in _SCHEMA.items():
        tab = cfg if table == "" else cfg.get(table, {})
        vals = {}
        for key, v in tab.items():
            fn = schema[key]
            if table == "" and fn is None:
                continue
            if table == "run" and key == "section_method":
                fn = _choice(routes)
            vals[key] = chk.check(table, key, v, fn)
        out[table] = vals
    return out


def _check_hull_keys(h, base, chk):
    """Exactly one of embedded/offsets, and only the keys of that kind of hull."""
    if ("embedded" in h) == ("offsets" in h):
        raise CaseError("[hull] needs exactly one of 'embedded' and 'offsets'", "case-key", file=chk.file,
                        line=chk.line_of("hull"))
    kind = h.get("embedded", "offsets")
    for key in h:
        if key not in HULL_KEYS[kind]:
            which = [k for k, keys in HULL_KEYS.items() if key in keys]
            target = f"embedded = {kind!r}" if kind != "offsets" else "an offsets file"
            raise chk.error("hull", key, f"does not apply to {target} (it applies to: {', '.join(which)})",
                            "case-key")
    if kind == "offsets":
        table = _is_series60_table(os.path.join(base, h["offsets"]))
        for key in h:
            if table and key in ("x_origin", "units", "detached"):
                raise chk.error("hull", key, f"does not apply to a Series 60 table ({h['offsets']}): it applies to "
                                "long-format offsets CSV files", "case-key")
            if not table and key == "beam":
                raise chk.error("hull", key, f"does not apply to a long-format offsets CSV ({h['offsets']}): its "
                                "offsets give the beam (beam is for Series 60 tables)", "case-key")


def _is_series60_table(path):
    """True when ``path`` reads as a Series 60 fractional table (what :func:`read_hull` decides by)."""
    try:
        with open(path, encoding="utf-8-sig", errors="replace") as fh:
            head = [ln for ln in fh.read(65536).splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    except OSError:
        return False                 # the reader reports the unreadable file, naming it
    return bool(head) and head[0].replace(" ", "").lower().startswith("station,wl_")


# --------------------------------------------------------------------------- the case
@dataclass
class Case:
    """A run read from a case file.

    Attributes
    ----------
    hull : Hull
    run : dict
        Keyword arguments of :func:`stripcore.rao` (SI, radians).
    netcdf, plot : str or None
        Output paths (relative to the current directory unless absolute).
    title : str
    path : str
    """

    hull: object
    run: dict = field(default_factory=dict)
    netcdf: str | None = "rao.nc"
    plot: str | None = "rao.png"
    title: str = ""
    path: str = ""


def check_outputs(netcdf, plot, *, inputs=(), file=None):
    """Refuse outputs that would clash: the same file twice, an input file, or a plot of unknown format.

    Parameters
    ----------
    netcdf, plot : str or None
        Output paths (None: not written).
    inputs : sequence of str
        Input files that must not be overwritten (the case file).
    file : str, optional
        Case file named in the message.

    Raises
    ------
    CaseError
        Rule ``same-output`` (netCDF and plot the same file), ``output-is-input``, ``plot-format``.
    stripcore.errors.OutputError
        An output that cannot be written: its directory is missing or read-only, or it names a directory
        (:func:`stripcore.files.check_output_path`).
    """
    def same(a, b):
        if os.path.abspath(a) == os.path.abspath(b):
            return True
        try:
            return os.path.samefile(a, b)
        except OSError:
            return False
    if netcdf and plot and same(netcdf, plot):
        raise CaseError(f"the netCDF output and the plot are the same file {netcdf!r}: one would overwrite the "
                        "other; give two different paths", "same-output", file=file)
    for out in (netcdf, plot):
        for inp in inputs:
            if out and inp and same(out, inp):
                raise CaseError(f"output {out!r} is the input file {inp!r}: it would be overwritten",
                                "output-is-input", file=file)
    if plot and os.path.splitext(plot)[1].lower() not in PLOT_SUFFIXES:
        raise CaseError(f"plot {plot!r}: the format follows the suffix, one of {', '.join(PLOT_SUFFIXES)}",
                        "plot-format", file=file)
    for out in (netcdf, plot):
        if out:
            check_output_path(out)      # a missing or read-only directory is refused before the computation


def read_case(path, *, accept_unusual_mass=None) -> Case:
    """Read and validate a TOML case file (module docstring) and build its hull.

    Parameters
    ----------
    path : str or path-like
    accept_unusual_mass : bool, optional
        Overrides ``[mass] accept_unusual_mass`` (``stripcore rao --accept-unusual-mass``).

    Raises
    ------
    CaseError
        Unreadable or non-UTF-8 file, TOML syntax (with line and column), unknown tables or keys,
        keys that do not apply to the hull, conflicting alternatives, values of the wrong type or
        range, clashing outputs; each naming the file, the line, the table and the key.
    OffsetsError, MassError
        From the hull and mass readers (naming the offsets or weight file and this case file).
    """
    file = os.path.basename(os.fspath(path))
    base = os.path.dirname(os.path.abspath(os.fspath(path)))
    cfg, chk = _load_toml(path, file)
    _check_keys(cfg, chk)
    vals = _checked_values(cfg, chk)
    h, m, r, o = vals["hull"], vals["mass"], vals["run"], vals["output"]
    if "hull" not in cfg:
        raise CaseError("no [hull] table: a case file needs [hull] with 'embedded' or 'offsets'", "case-key",
                        file=file)
    _check_hull_keys(h, base, chk)
    if accept_unusual_mass is not None:
        m["accept_unusual_mass"] = bool(accept_unusual_mass)
    netcdf = o.get("netcdf", "rao.nc") or None
    plot = o.get("plot", "rao.png") or None
    check_outputs(netcdf, plot, inputs=(os.fspath(path),), file=file)
    mass = _mass_options(m, base, chk)
    hull = _build_hull(h, m, mass, base, chk)
    run = _run_options(r, hull, chk)
    return Case(hull, run, netcdf, plot, vals[""].get("title", ""), os.fspath(path))


def _mass_options(m, base, chk):
    """Mass options of :func:`stripcore.hull.mass.mass_distribution` from the checked ``[mass]`` table ``m``."""
    mass = {k: m[k] for k in ("kg", "lcg", "mass_rtol", "lcg_tolerance", "pitch_gyradius", "accept_unusual_mass")
            if k in m}
    ratio = m.get("pitch_gyradius_over_length")
    if ratio is not None and not m.get("accept_unusual_mass", False) and \
            not GYRADIUS_MIN_OVER_L <= ratio <= GYRADIUS_MAX_OVER_L:
        hint = f" (a percentage? {ratio / 100:g} would be plausible)" if \
            GYRADIUS_MIN_OVER_L <= ratio / 100 <= GYRADIUS_MAX_OVER_L else ""
        raise chk.error("mass", "pitch_gyradius_over_length", f"k_yy/L = {ratio:g} is outside the plausible "
                        f"[{GYRADIUS_MIN_OVER_L:g}, {GYRADIUS_MAX_OVER_L:g}] (0.2-0.3 typical){hint}; set [mass] "
                        "accept_unusual_mass = true to keep it", "gyradius-implausible", cls=MassError)
    if "weight_file" in m:
        wpath = os.path.join(base, m["weight_file"])
        try:
            mass["mass_x"], mass["mass_per_length"] = read_weight_file(wpath)
        except MassError as e:
            raise MassError(f"{e.detail} (the weight file of {chk.file} [mass] weight_file)", e.rule, file=e.file,
                            point=e.point, line=e.line) from None
        mass["file"] = os.path.basename(wpath)
    elif "mass_per_length" in m:
        mass["mass_per_length"] = m["mass_per_length"]
        if "mass_x" in m:
            mass["mass_x"] = m["mass_x"]
    elif "mass_x" in m:
        raise chk.error("mass", "mass_x", "mass_x without mass_per_length", "case-key")
    return mass


#: The ``[mass]`` key a mass-error rule is about (for the line number in the message).
_MASS_RULE_KEYS = {"kg-implausible": "kg", "gm-l-not-positive": "kg", "lcg-mismatch": "lcg",
                   "gyradius-implausible": "pitch_gyradius", "gyradius-unattainable": "pitch_gyradius",
                   "gyradius": "pitch_gyradius", "gyradius-mismatch": "pitch_gyradius",
                   "mass-mismatch": "mass_per_length"}


def _mass_error(e, m, chk):
    """The :class:`MassError` ``e`` of building the masses, naming the case file, ``[mass]`` and the key."""
    key = _MASS_RULE_KEYS.get(e.rule)
    if key == "pitch_gyradius" and "pitch_gyradius" not in m:
        key = "pitch_gyradius_over_length" if "pitch_gyradius_over_length" in m else None
    if key == "mass_per_length" and "weight_file" in m:
        key = "weight_file"
    if key is not None and key not in m:
        key = None
    detail = e.detail.replace("set accept_unusual_mass = true",
                              "set [mass] accept_unusual_mass = true (or stripcore rao --accept-unusual-mass)")
    if "weight_file" in m and e.file and e.file == os.path.basename(m["weight_file"]):
        detail += f" (weight file {e.file})"
    where = "[mass]" + (f" {key}" if key else "")
    return MassError(f"{where}: {detail}", e.rule, file=chk.file, line=chk.line_of("mass", key) if key else None)


def _run_options(r, hull, chk):
    """Keyword arguments of :func:`stripcore.rao` (SI, radians) from the checked ``[run]`` table ``r``."""
    run = {}
    for k in ("froude_number", "forward_speed", "omega", "section_method", "theory", "frequencies", "excitation",
              "end_terms", "wave_direction"):
        if k in r:
            run[k] = r[k]
    if "wave_direction_deg" in r:
        run["wave_direction"] = np.radians(r["wave_direction_deg"])
    if "omega" not in r:
        run["wavelength_over_length"] = r.get("wavelength_over_length", np.linspace(0.3, 3.0, 30))
    if "cuts" in r:
        x = r["cuts"]
        lo = hull.x[0] - X_OUTSIDE_LIMIT * hull.length
        hi = hull.x[-1] + X_OUTSIDE_LIMIT * hull.length
        bad = (x < lo) | (x > hi)
        if bad.any():
            raise chk.error("run", "cuts", f"cut x = {x[np.argmax(bad)]:g} m lies beyond the hull (stations "
                            f"{hull.x[0]:.4g} ... {hull.x[-1]:.4g} m, midship axes; cuts may reach "
                            f"{X_OUTSIDE_LIMIT:g} L beyond the ends): typed in mm, from the AP, or a fraction of L "
                            "(use cuts_over_length)?", "out-of-range")
        run["x"] = x
    elif "cuts_over_length" in r:
        run["x"] = r["cuts_over_length"] * hull.length
    return run


def _build_hull(h, m, mass, base, chk):
    """The hull of the checked ``[hull]`` table with the masses ``mass``; errors name the case file too."""
    file = chk.file
    opts = {k: h[k] for k in ("length", "beam", "draft", "rho", "g", "n_stations", "block_coefficient", "variant",
                              "scale", "x_origin", "units", "detached") if k in h}
    try:
        if "embedded" in h:
            make = {"series60": embedded.series60, "wigley": embedded.wigley, "kcs": embedded.kcs}[h["embedded"]]
            hull = make(**opts)
        else:
            hull = read_hull(os.path.join(base, h["offsets"]), **opts)
    except HullInputError as e:
        if e.file == file:
            raise
        raise type(e)(f"{e.detail} (the hull of {file} [hull])", e.rule, file=e.file, station=e.station,
                      point=e.point, line=e.line, x=e.x) from None
    except (TypeError, ValueError) as e:
        raise CaseError(f"[hull]: {e}", "case-value", file=file, line=chk.line_of("hull")) from None
    if "pitch_gyradius_over_length" in m:
        mass["pitch_gyradius"] = m["pitch_gyradius_over_length"] * hull.length
    from_ap = any("from the AP" in n for n in hull.notes)
    if from_ap and "embedded" not in h:        # mass positions share the offsets' origin
        if "lcg" in mass:
            mass["lcg"] -= 0.5 * hull.length
        if "mass_x" in mass:
            mass["mass_x"] = np.asarray(mass["mass_x"]) - 0.5 * hull.length
    if mass:
        try:
            hull = hull.with_mass(**mass)
        except MassError as e:
            raise _mass_error(e, m, chk) from None
    return hull


def read_weight_file(path):
    """Weight curve CSV: header ``x,mass_per_length`` (m, kg/m), '#' comments allowed.

    Returns ``(x, mass_per_length)``; errors name the file, point and line.
    """
    file = os.path.basename(path)
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            rows = [(i + 1, r) for i, r in enumerate(csv.reader(fh)) if r and not r[0].lstrip().startswith("#")]
    except OSError as e:
        raise MassError(f"cannot read the weight file: {e.strerror}", "unreadable", file=file) from None
    except UnicodeDecodeError:
        raise MassError("the weight file is not UTF-8 text", "not-utf8", file=file) from None
    if not rows:
        raise MassError("the weight file is empty", "empty-file", file=file, line=1)
    cols = [c.strip().lower() for c in rows[0][1]]
    if cols[:2] != ["x", "mass_per_length"]:
        raise MassError(f"wrong columns {cols}: need x, mass_per_length", "wrong-columns", file=file,
                        line=rows[0][0])
    xs, ws = [], []
    for p, (ln, r) in enumerate(rows[1:]):
        try:
            xs.append(float(r[0]))
            ws.append(float(r[1]))
        except (ValueError, IndexError):
            raise MassError(f"row {r} is not two numbers", "not-a-number", file=file, point=p, line=ln) from None
    if not xs:
        raise MassError("the weight file has a header but no rows", "empty-file", file=file, line=rows[0][0])
    return np.asarray(xs), np.asarray(ws)


def load_hull(path, **options):
    """The hull of any hull file: a TOML case file (its hull) or an offsets file (long-format CSV or
    Series 60 table, :func:`stripcore.hull.readers.read_hull` with ``options``).

    A case file's ``[hull]`` table gives its options: ``options`` given with a case file are refused
    (:class:`~stripcore.errors.CaseError`) rather than ignored.
    """
    if os.fspath(path).lower().endswith(".toml"):
        return _case_hull(path, **options)
    return read_hull(path, **options)


def _case_hull(path, **options):
    """The hull of the case file ``path``; options are refused (the file's ``[hull]`` gives them)."""
    given = sorted(k for k, v in options.items() if v is not None)
    if given:
        raise CaseError(f"{', '.join(given)} do not apply to a case file: its [hull] table gives them",
                        "case-key", file=os.path.basename(os.fspath(path)))
    return read_case(path).hull


register_suffix(".toml", _case_hull)

__all__ = ["Case", "read_case", "read_weight_file", "load_hull", "check_outputs", "HULL_KEYS", "PLOT_SUFFIXES",
           "MAX_GRID_POINTS", "MAX_STATIONS"]
