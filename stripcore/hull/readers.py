"""Hull readers: the long-format offsets CSV, and :func:`read_hull`, which recognises the format of a file.

Every reader validates its input and raises :class:`~stripcore.errors.OffsetsError`
(a ``ValueError``) naming the file, the station, the point (and line) and the rule.

Long-format CSV
---------------
One row per offset point, stations in order from aft to forward, points of a
station from the keel up (z above the baseline; points above the waterline
are cut off)::

    # length = 121.92          length between perpendiculars [m] (or pass length=)
    # draft = 6.967            height of the still waterline above the baseline [m]
    # x_origin = AP            AP (x from the aft perpendicular, converted to midship axes) or midship
    # units = m                m or mm (converted to m on entry)
    station,x,y,z
    1,0.0,0.0,0.0
    ...

Columns (case-insensitive, any order, extra columns ignored): ``station``
(label; consecutive integers if numeric), ``x`` (station position), ``y``
(half-breadth >= 0), ``z`` (height above the baseline). The KCS file's names
(``station_index, x_from_AP_m, y_half_breadth_m, z_above_baseline_m``) are
accepted; ``x_from_AP_m`` implies ``x_origin = AP``. Every row has the header's fields (empty
cells after them, as spreadsheets pad rows, are allowed; more values are refused: a decimal comma
would otherwise shift the numbers).

The file is UTF-8 text (a leading byte-order mark, as Excel's "CSV UTF-8" writes it, is
skipped), comma separated, with ``.`` as decimal point. Other encodings (Latin-1/Windows-1252
bytes, UTF-16), binary files, ``;``- or tab-separated fields and decimal commas are refused with
one line naming the file, the line and what was found. A station digitised more densely than
:data:`~stripcore.hull.hull.MAX_STATION_POINTS` points (a CAD export) is resampled by
:class:`~stripcore.Hull` and noted in ``hull.notes``.

Series 60 fractional tables are read by :mod:`stripcore.hull.series60`; :func:`read_hull`
recognises them by their header (:func:`hull_file_format`).
"""
from __future__ import annotations

import csv
import math
import os
import re

import numpy as np

from sections import InvalidSectionError, Section, ZeroAreaSectionError

from ..errors import OffsetsError, wrap_section_error
from .hull import Hull, _Progress, check_station_count
from .offsets import WaterlineOffsets
from .series60 import read_series60_table
from .textfile import check_separator, decode_text, read_text  # noqa: F401  (public here too)
from ..options import DETACHED_CHOICES  # noqa: F401  (stripcore.hull.readers.DETACHED_CHOICES)

_ALIASES = {
    "station": ("station", "station_index", "station_label"),
    "x": ("x", "x_m", "x_from_ap_m", "x_from_midship_m"),
    "y": ("y", "y_m", "y_half_breadth_m", "half_breadth"),
    "z": ("z", "z_m", "z_above_baseline_m"),
}


#: Largest plausible half-breadth and height, as fractions of L (beyond: mixed units).
MAX_HALF_BREADTH_OVER_L = 0.5
MAX_HEIGHT_OVER_L = 0.5


def _metadata(lines):
    meta = {}
    for ln in lines:
        s = ln.strip()
        if not s.startswith("#"):
            continue
        m = re.match(r"#\s*([A-Za-z_]+)\s*[=:]\s*([^#\s]+)", s)
        if m:
            meta[m.group(1).lower()] = m.group(2)
    return meta


def _num(meta, key, given, file, required=True):
    if given is not None:
        try:
            return float(given)
        except (TypeError, ValueError):
            raise OffsetsError(f"argument {key} = {given!r} is not a number", "header", file=file) from None
    if key in meta:
        try:
            return float(meta[key])
        except ValueError:
            raise OffsetsError(f"header value {key} = {meta[key]!r} is not a number", "header", file=file)
    if required:
        raise OffsetsError(f"{key} is not given (a header line '# {key} = ...', the argument {key}= or "
                           f"stripcore hull info --{key})", "missing-parameter", file=file)
    return None


def read_offsets_csv(path, *, length=None, draft=None, x_origin=None, units=None, n_stations=None,
                     rho=1025.0, g=9.81, name=None, detached="error", neck=None, **mass):
    """Read a long-format offsets CSV (module docstring) into a :class:`~stripcore.Hull`.

    Parameters
    ----------
    path : str or path-like
    length, draft : float, optional
        L between perpendiculars and waterline height above the baseline [m]
        (override the header).
    x_origin : {"AP", "midship"}, optional
        Origin of x (overrides the header; default ``midship`` unless the
        header or column name says AP).
    units : {"m", "mm"}, optional
    n_stations : int, optional
        Resample to this many stations, denser toward the ends.
    rho, g : float
    detached : {"error", "drop", "bridge"}
        What to do with a station whose contour returns to the centreline
        below the waterline (a shaft boss below the stern, a bulb ahead of
        the stem): raise; keep only the surface-piercing part above the last
        centreline point; or join the parts by a thin neck (half-breadth
        ``neck`` [m], default 1e-4 L) so that the area counts. Noted in
        ``hull.notes``.
    **mass
        Mass options (``pitch_gyradius``, ``kg``, ``lcg``, ``mass_per_length``, ``mass_x``).

    Raises
    ------
    OffsetsError
        Empty file, wrong columns, non-numeric/NaN values, missing or
        duplicated or unsorted stations, negative half-breadths, mixed units,
        stations above the waterline inside the hull, bad section shapes.
    """
    file = os.path.basename(str(path))
    lines = _read_lines(path, file)
    meta = _metadata(lines)
    data_lines = [(i + 1, ln) for i, ln in enumerate(lines) if ln.strip() and not ln.strip().startswith("#")]
    try:
        L, T, units, scale = _header(meta, length, draft, units, file)
    except OffsetsError as e:
        if e.rule == "missing-parameter" and data_lines[0][1].replace(" ", "").lower().startswith(
                "station_index,x_from_ap_m"):
            # the column names of the NMRI KCS offsets; their particulars are not in the file
            raise OffsetsError(e.detail + "; the KCS offsets (validation/kcs_nmri_offsets) are read with length "
                               "230 m, draft 10.8 m and detached='bridge' (the embedded hull 'kcs')", e.rule,
                               file=file) from None
        raise
    header_line, cols, idx = _columns(data_lines[0], file)
    if x_origin is None:
        x_origin = meta.get("x_origin", "AP" if cols[idx["x"]] == "x_from_ap_m" else "midship")
    if not isinstance(x_origin, str) or x_origin.lower() not in ("ap", "midship"):
        raise OffsetsError(f"x_origin must be AP or midship, got {x_origin!r}", "header", file=file)
    from_ap = x_origin.lower() == "ap"
    if not isinstance(detached, str) or detached not in DETACHED_CHOICES:
        raise ValueError(f"read_offsets_csv: detached must be 'error', 'drop' or 'bridge', got {detached!r}")
    if neck is not None and not (isinstance(neck, (int, float, np.number)) and math.isfinite(neck) and neck > 0):
        raise ValueError(f"read_offsets_csv: neck must be a positive half-breadth in metres, got {neck!r}")
    if n_stations is not None:
        check_station_count(n_stations, "read_offsets_csv: n_stations")

    stations = _station_rows(data_lines[1:], cols, idx, scale, file)
    if not stations:
        raise OffsetsError("no offsets after the header", "empty-file", file=file, line=header_line)
    _check_labels(stations, file)
    xs = _station_x(stations, L, from_ap, file)
    secs, used, dropped = [], [], []
    progress = _Progress(f"{file}: sections", len(stations))
    for k, (st, xi) in enumerate(zip(stations, xs)):
        y, z, lines_used, cut = _station_offsets(st, xi, L, T, detached, neck, file)
        if cut:
            dropped.append(st["label"])
        used.append((y, z))
        secs.append(_station_section(y, z, T, file=file, label=st["label"], x=xi, lines=lines_used))
        progress.update(k + 1)
    progress.close()
    _check_mixed_units(secs, stations, xs, file)

    notes = [f"offsets read from {file} (units {units})"]
    if dropped:
        what = "dropped" if detached == "drop" else "joined to the hull by a thin neck"
        notes.append(f"contour parts detached from the hull (shaft boss, bulb) {what} at stations {', '.join(dropped)}")
    if from_ap:
        notes.append("x given from the AP, converted to midship axes (x - L/2)")
    grid = WaterlineOffsets.from_sections_points(xs, used, T, name=name or file)
    hull = Hull(xs, secs, length=L, draft=T, mass=mass, rho=rho, g=g, name=name or os.path.splitext(file)[0],
                source=str(path), notes=notes, offsets=grid, file=file, labels=[s["label"] for s in stations])
    if n_stations is not None:
        hull = hull.resample(n_stations)
    return hull


def _read_lines(path, file):
    """The lines of the file, or :class:`OffsetsError` if it cannot be read, is not UTF-8 text or holds no offsets."""
    lines = read_text(path, file).splitlines()
    if not any(ln.strip() and not ln.strip().startswith("#") for ln in lines):
        raise OffsetsError("the file is empty (no header, no offsets)", "empty-file", file=file, line=1)
    return lines


def _header(meta, length, draft, units, file):
    """Length, draft, units and their scale to metres, from the arguments or the header lines."""
    L = _num(meta, "length", length, file)
    T = _num(meta, "draft", draft, file)
    if not (L > 0 and np.isfinite(L)):
        raise OffsetsError(f"length must be positive, got {L}", "header", file=file)
    if not (T > 0 and np.isfinite(T)):
        raise OffsetsError(f"draft must be positive, got {T}", "header", file=file)
    units = (units or meta.get("units", "m")).lower()
    if units not in ("m", "mm"):
        raise OffsetsError(f"units must be 'm' or 'mm', got {units!r}", "header", file=file)
    return L, T, units, 1e-3 if units == "mm" else 1.0


def _columns(header, file):
    """``(line, columns, index of station/x/y/z)`` of the header line ``(line, text)``."""
    header_line, text = header
    check_separator(text, file, header_line)
    cols = [c.strip().lower() for c in next(csv.reader([text]))]
    idx = {}
    for key, names in _ALIASES.items():
        for nm in names:
            if nm in cols:
                idx[key] = cols.index(nm)
                break
    missing = [k for k in _ALIASES if k not in idx]
    if missing:
        raise OffsetsError(f"wrong columns: need station, x, y, z; found {cols} (missing {missing})",
                           "wrong-columns", file=file, line=header_line)
    return header_line, cols, idx


def _number_hint(s):
    """What a field that is not a number looks like, if it is a known slip (decimal comma, other separator)."""
    if re.fullmatch(r"\s*[-+]?\d*,\d+\s*", s):
        return " (decimal comma? the reader needs '.' as decimal point)"
    if ";" in s or "\t" in s:
        return " (';' or tab inside a field? the reader needs comma-separated values)"
    return ""


def _station_rows(data_lines, cols, idx, scale, file):
    """Rows grouped by station: dicts ``label``, ``x``, ``y``, ``z`` (lists, metres) and ``lines``."""
    stations = []
    seen = {}
    ncols = len(cols)
    progress = _Progress(f"{file}: rows", len(data_lines))
    for k, (lineno, ln) in enumerate(data_lines):
        if k % 20000 == 0:
            progress.update(k)
        # each line on its own (an unbalanced quote cannot swallow the next lines); csv only for quoted fields
        row = next(csv.reader([ln])) if '"' in ln else ln.split(",")
        if len(row) != ncols:
            if len(row) < ncols or any(f.strip() for f in row[ncols:]):
                hint = (_number_hint(",".join(row)) if len(row) < ncols else
                        " (decimal commas? the reader needs comma-separated values with '.' as decimal point)")
                raise OffsetsError(f"{len(row)} fields, the header has {ncols}{hint}", "wrong-columns", file=file,
                                   line=lineno)
        label = row[idx["station"]].strip()
        if not label:
            raise OffsetsError("the station label is empty", "not-a-number", file=file, line=lineno)
        if not stations or stations[-1]["label"] != label:
            if label in seen:
                raise OffsetsError(f"rows of this station are not contiguous (it appeared before, line "
                                   f"{seen[label]})", "non-contiguous-station", file=file, station=label,
                                   line=lineno)
            seen[label] = lineno
            stations.append({"label": label, "x": [], "y": [], "z": [], "lines": []})
        st = stations[-1]
        point = len(st["y"])
        vals = []
        for key in ("x", "y", "z"):
            s = row[idx[key]].strip()
            try:
                v = float(s)
            except ValueError:
                what = "is empty" if not s else "is not a number"
                raise OffsetsError(f"{key} = {s!r} {what}{_number_hint(s)}", "not-a-number", file=file,
                                   station=label, point=point, line=lineno) from None
            if not math.isfinite(v):
                raise OffsetsError(f"{key} = {s} is not finite (NaN or inf)", "not-finite", file=file,
                                   station=label, point=point, line=lineno)
            vals.append(v * scale)
        st["x"].append(vals[0])
        st["y"].append(vals[1])
        st["z"].append(vals[2])
        st["lines"].append(lineno)
    progress.close()
    return stations


def _check_labels(stations, file):
    """Numeric station labels must be consecutive integers (a gap is a missing station)."""
    try:
        nums = [float(s["label"]) for s in stations]
    except ValueError:
        return
    if not all(float(n).is_integer() for n in nums):
        return
    for a, b, st in zip(nums[:-1], nums[1:], stations[1:]):
        if b != a + 1 and b != a - 1:
            if abs(b - a) > 1 and np.sign(b - a) == np.sign(nums[1] - nums[0]):
                raise OffsetsError(f"missing stations: labels jump from {int(a)} to {int(b)}",
                                   "missing-stations", file=file, station=st["label"], line=st["lines"][0])


def _station_x(stations, L, from_ap, file):
    """Station positions [m], midship axes: one x per station, strictly increasing, spanning the hull."""
    xs = []
    for st in stations:
        xv = np.asarray(st["x"])
        if np.any(xv != xv[0]):
            p = int(np.argmax(xv != xv[0]))
            raise OffsetsError(f"x = {xv[p]:g} differs from the station's x = {xv[0]:g}", "x-not-constant",
                               file=file, station=st["label"], point=p, line=st["lines"][p])
        xs.append(xv[0] - (0.5 * L if from_ap else 0.0))
    xs = np.asarray(xs)
    for i in range(1, xs.size):
        if xs[i] == xs[i - 1]:
            raise OffsetsError(f"duplicated station: same x as station {stations[i - 1]['label']}",
                               "duplicated-station", file=file, station=stations[i]["label"], x=xs[i], point=0,
                               line=stations[i]["lines"][0])
        if xs[i] < xs[i - 1]:
            raise OffsetsError(f"stations not sorted aft to forward: x decreases from {xs[i - 1]:.6g} m "
                               f"(station {stations[i - 1]['label']})", "unsorted-x", file=file,
                               station=stations[i]["label"], x=xs[i], point=0, line=stations[i]["lines"][0])
    if xs.size < 3:
        raise OffsetsError(f"only {xs.size} station(s); a hull needs at least 3", "missing-stations", file=file)
    if xs[0] > -0.4 * L or xs[-1] < 0.4 * L:
        raise OffsetsError(f"missing stations: the stations span x = {xs[0]:.4g} .. {xs[-1]:.4g} m (midship "
                           f"axes) but L = {L:g} m; the hull must reach both ends (check x_origin and length)",
                           "missing-stations", file=file)
    return xs


def _station_offsets(st, xi, L, T, detached, neck, file):
    """The checked offsets of one station, with a detached contour part dropped or bridged.

    Returns ``(y, z, lines, cut)``: the points used, their line numbers and whether a part
    detached from the hull (a contour returning to the centreline below the waterline) was
    dropped or bridged (``detached``, see :func:`read_offsets_csv`).
    """
    y = np.asarray(st["y"])
    z = np.asarray(st["z"])
    lab, lines = st["label"], st["lines"]
    neg = y < 0
    if neg.any():
        p = int(np.argmax(neg))
        raise OffsetsError(f"half-breadth y = {y[p]:g} m is negative", "negative-half-breadth", file=file,
                           station=lab, point=p, line=lines[p], x=xi)
    big = (y > MAX_HALF_BREADTH_OVER_L * L) | (np.abs(z) > MAX_HEIGHT_OVER_L * L)
    if big.any():
        p = int(np.argmax(big))
        raise OffsetsError(f"offset (y = {y[p]:g}, z = {z[p]:g}) is implausibly large for L = {L:g} m "
                           "(mixed units? e.g. mm among m)", "mixed-units", file=file, station=lab, point=p,
                           line=lines[p], x=xi)
    if y.size < 2:
        raise OffsetsError(f"a station needs at least 2 points, got {y.size}", "too-few-points", file=file,
                           station=lab, point=0, line=lines[0], x=xi)
    dz = np.diff(z)
    if np.any(dz < 0):
        p = int(np.argmax(dz < 0)) + 1
        raise OffsetsError(f"z = {z[p]:g} m is below the previous point z = {z[p - 1]:g} m; points must run "
                           "from the keel up", "non-monotonic-depth", file=file, station=lab, point=p,
                           line=lines[p], x=xi)
    if detached == "error":
        return y, z, lines, False
    below = np.nonzero((np.abs(y) <= 0.0) & (z < T))[0]
    if not below.size:
        return y, z, lines, False
    k = int(below[-1])
    if not np.any(y[:k] > 0):
        return y, z, lines, False
    if detached == "drop":
        return y[k:], z[k:], lines[k:], True
    first = int(np.argmax(y > 0))
    y = y.copy()
    inner = np.arange(y.size)
    mask = (inner > first) & (y <= 0.0)
    y[mask] = 1e-4 * L if neck is None else float(neck)
    return y, z, lines, True


def _check_mixed_units(secs, stations, xs, file):
    """Mixed units the other way round: a station far smaller than both neighbours."""
    beams = np.array([s.half_breadth if s is not None else 0.0 for s in secs])
    for i in range(1, len(secs) - 1):
        nb = min(beams[i - 1], beams[i + 1])
        if secs[i] is not None and nb > 0 and beams[i] < 1e-2 * nb:
            raise OffsetsError(f"half-breadth {beams[i]:g} m is less than 1 % of both neighbours' "
                               f"({beams[i - 1]:g}, {beams[i + 1]:g} m): mixed units?", "mixed-units", file=file,
                               station=stations[i]["label"], x=xs[i], point=int(np.argmax(stations[i]["y"])),
                               line=stations[i]["lines"][0])


def _station_section(y, z, draft, *, file, label, x, lines=None, smooth=False):
    """Section of one station from raw offsets (z above the baseline); None for a zero-area end."""
    tol = 1e-9 * max(np.abs(y).max(initial=0.0), np.abs(z).max(initial=0.0), 1e-300)
    on_cl = np.abs(y) <= tol
    # dropped leading centreline points (from_offsets keeps the last one)
    first_off = int(np.argmax(~on_cl)) if (~on_cl).any() else y.size
    offset = max(first_off - 1, 0)
    # repeated points would be rejected; duplicates on the centreline below the keel are harmless
    try:
        sec = Section.from_offsets(y, z, waterline=draft, name=f"station {label}")
    except ZeroAreaSectionError:
        return None
    except InvalidSectionError as err:
        e = wrap_section_error(err, file=file, station=label, x=x, point_offset=offset, line_of_point=lines)
        # the wrapped error names station, point and line of the file: drop the section's own (trimmed) ones
        detail = re.sub(r"^section offsets of station [^:]*:\s*", "", e.detail)
        detail = re.sub(r"\s*\(point \d+\)$", "", detail)
        if e.rule == "open-at-waterline" and z.size and z.max() < draft:
            detail = (f"the offsets end at z = {z.max():g} m above the baseline, below the waterline (draft "
                      f"{draft:g} m): a station must reach the waterline (check the draft and the units)")
        if e.rule == "touches-centreline":
            detail += ("; a shaft boss or bulb detached from the hull: read it with detached='drop' or 'bridge' "
                       "(stripcore hull info --detached drop|bridge)")
        raise OffsetsError(detail, e.rule, file=file, station=label, point=e.point, line=e.line, x=x) from None
    if smooth and sec.n_points >= 3:
        sec = sec.resample(41, interpolation="pchip", waterline_clustering=0.0)
    return sec


def write_offsets_csv(hull, path, *, x_origin="midship"):
    """Write ``hull`` as a long-format offsets CSV (module docstring; z above the baseline).

    Zero-area end stations are written as two centreline points at the
    baseline and the waterline. The file reads back with :func:`read_offsets_csv`.
    """
    L, T = hull.length, hull.draft
    shift = 0.5 * L if x_origin == "AP" else 0.0
    lines = ["# stripcore offsets (long format)", f"# length = {float(L)!r}", f"# draft = {float(T)!r}",
             f"# x_origin = {x_origin}", "# units = m", "station,x,y,z"]
    for i, (xv, sec) in enumerate(zip(hull.x, hull.sections)):
        if sec is None:
            pts = [(0.0, 0.0), (0.0, T)]
        else:
            pts = list(zip(np.asarray(sec.y), np.asarray(sec.z) + T))
        for yv, zv in pts:
            lines.append(f"{i + 1},{float(xv + shift)!r},{float(yv)!r},{float(zv)!r}")
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")
    return path


#: Readers chosen by the file suffix before the content is looked at: suffix (lower case) -> function
#: ``reader(path, **options) -> Hull``. :mod:`stripcore.io.case` registers ``".toml"`` (the hull of a case
#: file) with :func:`register_suffix`, so that this package imports nothing of :mod:`stripcore.io`.
SUFFIX_READERS = {}


def register_suffix(suffix: str, reader) -> None:
    """Let :func:`read_hull` hand files ending in ``suffix`` (e.g. ``".toml"``) to ``reader(path, **options)``."""
    SUFFIX_READERS[suffix.lower()] = reader


def hull_file_format(path) -> str:
    """The format :func:`read_hull` reads ``path`` as: ``"suffix"``, ``"series60-table"`` or ``"long-csv"``.

    ``"suffix"``: a suffix in :data:`SUFFIX_READERS` (``.toml``, a case file); ``"series60-table"``:
    the first line that is neither blank nor a comment starts ``station,wl_`` (Todd's fractional
    table; also with ``;`` or a tab in place of the comma, which its reader then refuses with a line
    naming the separator); ``"long-csv"``: anything else.

    Raises
    ------
    OffsetsError
        The file cannot be read or is not UTF-8 text (see :func:`read_text`).
    """
    p = str(path)
    if os.path.splitext(p)[1].lower() in SUFFIX_READERS:
        return "suffix"
    text = read_text(p, os.path.basename(p))
    head = next((ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")), "")
    if re.match(r"station[,;\t]wl_", head.replace(" ", "").lower()):
        return "series60-table"
    return "long-csv"


def read_hull(path, **options):
    """Read a hull from ``path``, recognising the format from the suffix and the content.

    A suffix in :data:`SUFFIX_READERS` -> its reader (``.toml``: a case file, its hull,
    :func:`stripcore.io.case.read_case`); a CSV whose header starts ``station,wl_`` ->
    Series 60 table (:func:`read_series60_table`); any other CSV -> long format
    (:func:`read_offsets_csv`). See :func:`hull_file_format`.
    """
    p = str(path)
    kind = hull_file_format(p)
    if kind == "suffix":
        return SUFFIX_READERS[os.path.splitext(p)[1].lower()](path, **options)
    if kind == "series60-table":
        return read_series60_table(p, **options)
    return read_offsets_csv(p, **options)


__all__ = ["read_offsets_csv", "read_series60_table", "read_hull", "write_offsets_csv", "register_suffix",
           "SUFFIX_READERS", "hull_file_format", "read_text", "decode_text", "check_separator", "DETACHED_CHOICES"]
