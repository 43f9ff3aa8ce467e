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

    [run]
    froude_number = [0.2]          # or forward_speed = [...] (m/s)
    wave_direction_deg = [90, 120, 150, 180]   # degrees here (radians inside); or wave_direction (rad)
    wavelength_over_length = { start = 0.3, stop = 3.0, num = 30 }   # or a list; or omega = [...] (rad/s)
    cuts_over_length = [-0.25, 0.0, 0.25]      # or cuts = [...] (m, midship axes); default the stations
    section_method = "lewis"       # lewis | conformal | frank | auto
    theory = "ordinary"            # ordinary | modified
    end_terms = true
    excitation = "relative_motion" # relative_motion | stf (needs section_method = "frank", theory = "modified")

    [output]
    netcdf = "rao.nc"
    plot = "rao.png"               # "" for none

Unknown keys are errors (they are usually typos).
"""
from __future__ import annotations

import csv
import os
import tomllib
from dataclasses import dataclass, field

import numpy as np

from ..errors import CaseError, HullInputError, MassError
from ..hull import embedded
from ..hull.readers import read_hull, register_suffix

_KEYS = {
    "": {"title", "hull", "mass", "run", "output"},
    "hull": {"embedded", "offsets", "block_coefficient", "length", "beam", "draft", "variant", "x_origin",
             "units", "n_stations", "rho", "g", "scale", "detached"},
    "mass": {"pitch_gyradius", "pitch_gyradius_over_length", "kg", "lcg", "weight_file", "mass_per_length",
             "mass_x", "mass_rtol", "lcg_tolerance"},
    "run": {"froude_number", "forward_speed", "wave_direction_deg", "wave_direction", "wavelength_over_length",
            "omega", "cuts_over_length", "cuts", "section_method", "theory", "end_terms", "frequencies", "excitation"},
    "output": {"netcdf", "plot"},
}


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


def _grid(name, v, file):
    if isinstance(v, dict):
        extra = set(v) - {"start", "stop", "num"}
        if extra or not {"start", "stop", "num"} <= set(v):
            raise CaseError(f"{name} as a table needs exactly start, stop, num; got {sorted(v)}", "case-key",
                            file=file)
        return np.linspace(float(v["start"]), float(v["stop"]), int(v["num"]))
    try:
        return np.atleast_1d(np.asarray(v, dtype=float))
    except (TypeError, ValueError):
        raise CaseError(f"{name} must be a number, a list of numbers or {{start, stop, num}}, got {v!r}",
                        "case-value", file=file) from None


def read_case(path) -> Case:
    """Read and validate a TOML case file (module docstring) and build its hull.

    Raises
    ------
    CaseError
        Unreadable TOML, unknown keys, conflicting alternatives, bad values.
    OffsetsError, MassError
        From the hull and mass readers (naming the offsets or weight file).
    """
    file = os.path.basename(os.fspath(path))
    base = os.path.dirname(os.path.abspath(os.fspath(path)))
    cfg = _load_toml(path, file)
    h = dict(cfg.get("hull", {}))
    m = dict(cfg.get("mass", {}))
    r = dict(cfg.get("run", {}))
    o = dict(cfg.get("output", {}))
    mass = _mass_options(m, base, file)
    if ("embedded" in h) == ("offsets" in h):
        raise CaseError("[hull] needs exactly one of 'embedded' and 'offsets'", "case-key", file=file)
    try:
        hull = _build_hull(h, m, mass, base, file)
    except HullInputError:
        raise
    except (TypeError, ValueError) as e:
        raise CaseError(f"[hull]/[mass]: {e}", "case-value", file=file) from None
    run = _run_options(r, hull.length, file)
    netcdf = o.get("netcdf", "rao.nc") or None
    plot = o.get("plot", "rao.png") or None
    return Case(hull, run, netcdf, plot, str(cfg.get("title", "")), os.fspath(path))


def _load_toml(path, file):
    """The parsed case file, its tables and keys checked against :data:`_KEYS`."""
    try:
        with open(path, "rb") as fh:
            cfg = tomllib.load(fh)
    except OSError as e:
        raise CaseError(f"cannot read the case file: {e.strerror}", "unreadable", file=file) from None
    except tomllib.TOMLDecodeError as e:
        raise CaseError(f"not valid TOML: {e}", "toml-syntax", file=file) from None
    for sect, keys in _KEYS.items():
        tab = cfg if sect == "" else cfg.get(sect, {})
        if not isinstance(tab, dict):
            raise CaseError(f"[{sect}] must be a table", "case-key", file=file)
        unknown = set(tab) - keys
        if unknown:
            raise CaseError(f"unknown key(s) {sorted(unknown)} in [{sect or 'top level'}]; allowed: {sorted(keys)}",
                            "case-key", file=file)
    return cfg


def _mass_options(m, base, file):
    """Mass options of :func:`stripcore.hull.mass.mass_distribution` from the ``[mass]`` table ``m``."""
    mass = {}
    for k in ("kg", "lcg", "mass_rtol", "lcg_tolerance", "pitch_gyradius"):
        if k in m:
            mass[k] = float(m[k])
    if "weight_file" in m:
        if "mass_per_length" in m:
            raise CaseError("give weight_file or mass_per_length, not both", "case-key", file=file)
        wpath = os.path.join(base, m["weight_file"])
        mass["mass_x"], mass["mass_per_length"] = read_weight_file(wpath)
        mass["file"] = os.path.basename(wpath)
    elif "mass_per_length" in m:
        mass["mass_per_length"] = np.asarray(m["mass_per_length"], float)
        if "mass_x" in m:
            mass["mass_x"] = np.asarray(m["mass_x"], float)
    elif "mass_x" in m:
        raise CaseError("mass_x without mass_per_length", "case-key", file=file)
    return mass


def _run_options(r, length, file):
    """Keyword arguments of :func:`stripcore.rao` (SI, radians) from the ``[run]`` table ``r``."""
    run = {}
    if "froude_number" in r and "forward_speed" in r:
        raise CaseError("give froude_number or forward_speed, not both", "case-key", file=file)
    if "froude_number" in r:
        run["froude_number"] = _grid("froude_number", r["froude_number"], file)
    elif "forward_speed" in r:
        run["forward_speed"] = _grid("forward_speed", r["forward_speed"], file)
    if "wave_direction_deg" in r and "wave_direction" in r:
        raise CaseError("give wave_direction_deg or wave_direction, not both", "case-key", file=file)
    if "wave_direction_deg" in r:
        deg = _grid("wave_direction_deg", r["wave_direction_deg"], file)
        if np.any((deg < 0) | (deg > 360)):
            raise CaseError(f"wave_direction_deg must lie in [0, 360] degrees, got {deg.tolist()}", "heading-range",
                            file=file)
        run["wave_direction"] = np.radians(deg)
    elif "wave_direction" in r:
        run["wave_direction"] = _grid("wave_direction", r["wave_direction"], file)
    if "wavelength_over_length" in r and "omega" in r:
        raise CaseError("give wavelength_over_length or omega, not both", "case-key", file=file)
    if "omega" in r:
        run["omega"] = _grid("omega", r["omega"], file)
    else:
        run["wavelength_over_length"] = _grid("wavelength_over_length",
                                              r.get("wavelength_over_length", {"start": 0.3, "stop": 3.0, "num": 30}),
                                              file)
    if "cuts" in r and "cuts_over_length" in r:
        raise CaseError("give cuts or cuts_over_length, not both", "case-key", file=file)
    if "cuts" in r:
        run["x"] = _grid("cuts", r["cuts"], file)
    elif "cuts_over_length" in r:
        run["x"] = _grid("cuts_over_length", r["cuts_over_length"], file) * length
    for k in ("section_method", "theory", "frequencies", "excitation"):
        if k in r:
            run[k] = str(r[k])
    if "end_terms" in r:
        run["end_terms"] = bool(r["end_terms"])
    return run


def _build_hull(h, m, mass, base, file):
    opts = {}
    for k in ("length", "beam", "draft", "rho", "g"):
        if k in h:
            opts[k] = float(h[k])
    if "n_stations" in h:
        opts["n_stations"] = int(h["n_stations"])
    L_for_ratio = None
    if "pitch_gyradius_over_length" in m:
        if "pitch_gyradius" in m:
            raise CaseError("give pitch_gyradius or pitch_gyradius_over_length, not both", "case-key", file=file)
        L_for_ratio = float(m["pitch_gyradius_over_length"])
    if "embedded" in h:
        kind = h["embedded"]
        if kind == "series60":
            for k in ("block_coefficient",):
                if k in h:
                    opts[k] = float(h[k])
            make = embedded.series60
        elif kind == "wigley":
            if "variant" in h:
                opts["variant"] = str(h["variant"])
            make = embedded.wigley
        elif kind == "kcs":
            opts.pop("length", None)
            if "scale" in h:
                opts["scale"] = float(h["scale"])
            make = embedded.kcs
        else:
            raise CaseError(f"unknown embedded hull {kind!r}; choose series60, wigley or kcs", "case-value",
                            file=file)
        hull = make(**opts)
    else:
        p = os.path.join(base, h["offsets"])
        for k in ("x_origin", "units", "detached"):
            if k in h:
                opts[k] = str(h[k])
        hull = read_hull(p, **opts)
    if L_for_ratio is not None:
        mass["pitch_gyradius"] = L_for_ratio * hull.length
    from_ap = any("from the AP" in n for n in hull.notes)
    if from_ap and "embedded" not in h:        # mass positions share the offsets' origin
        if "lcg" in mass:
            mass["lcg"] -= 0.5 * hull.length
        if "mass_x" in mass:
            mass["mass_x"] = np.asarray(mass["mass_x"]) - 0.5 * hull.length
    if mass:
        hull = hull.with_mass(**mass)
    return hull


def read_weight_file(path):
    """Weight curve CSV: header ``x,mass_per_length`` (m, kg/m), '#' comments allowed.

    Returns ``(x, mass_per_length)``; errors name the file, point and line.
    """
    file = os.path.basename(path)
    try:
        with open(path, newline="") as fh:
            rows = [(i + 1, r) for i, r in enumerate(csv.reader(fh)) if r and not r[0].lstrip().startswith("#")]
    except OSError as e:
        raise MassError(f"cannot read the weight file: {e.strerror}", "unreadable", file=file) from None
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
    return np.asarray(xs), np.asarray(ws)


def load_hull(path, **options):
    """The hull of any hull file: a TOML case file (its hull; ``options`` unused) or an offsets file
    (long-format CSV or Series 60 table, :func:`stripcore.hull.readers.read_hull` with ``options``)."""
    if os.fspath(path).lower().endswith(".toml"):
        return read_case(path).hull
    return read_hull(path, **options)


register_suffix(".toml", lambda path, **options: read_case(path).hull)

__all__ = ["Case", "read_case", "read_weight_file", "load_hull"]
