"""The Series 60 fractional offsets table (Todd 1963): parsing, checks and the hull at its stations.

Todd's layout (``validation/series60_todd1963_offsets``): header
``station,wl_0.000(Tan),wl_0.075,...,sectional_area_ratio``; rows = stations
(0 = FP ... 20 = AP); values = half-breadth as a fraction of the waterline's
maximum half-breadth; last row ``max_halfbreadth_frac_of_B2`` = those maxima as
fractions of B/2. Needs ``length``, ``beam`` and ``draft``. x = (10 - station)/20 L
(midship axes). The Tan column is the flat of bottom at the baseline.
Sections are rebuilt with a shape-preserving cubic through the offsets
(closer to the faired bilge than straight lines).

The file rules are those of the long-format reader (:mod:`stripcore.hull.textfile`): UTF-8
(a byte-order mark is skipped), comma separated, ``.`` as decimal point; anything else is
refused with one line naming the file and the line.
"""
from __future__ import annotations

import csv
import io
import os
import re

import numpy as np

from sections import InvalidSectionError

from ..errors import OffsetsError, wrap_section_error
from .hull import Hull, check_station_count
from .offsets import WaterlineOffsets, _section_from_levels
from .textfile import check_separator, read_text


def read_series60_table(path, *, length=None, beam=None, draft=None, n_stations=None, rho=1025.0, g=9.81, name=None,
                        smooth=True, **mass):
    """Read a Series 60 fractional offsets table (Todd 1963 layout, module docstring).

    Parameters
    ----------
    path : str, path-like or file-like
    length, beam, draft : float
        L between perpendiculars, B and T [m]; all three are required (the table holds
        fractions only), a missing one is an :class:`~stripcore.errors.OffsetsError` naming it.
    n_stations : int, optional
        Resample to this many stations (denser toward the ends); default the
        table's own stations (0, 0.5, 1, 1.5, 2, 3, ..., 18, 18.5, 19, 19.5, 20).
    smooth : bool, default True
        Shape-preserving cubic through the offsets of each section (bilge).
    **mass
        Mass options.
    """
    if n_stations is not None:
        check_station_count(n_stations, "read_series60_table: n_stations")
    t = _parse_series60_table(path, length=length, beam=beam, draft=draft, name=name, smooth=smooth)
    hull = _series60_table_hull(t, length=length, draft=draft, rho=rho, g=g, name=name or "series60",
                                smooth=smooth, mass=mass)
    if n_stations is not None:
        hull = hull.resample(n_stations)
    return hull


def _series60_table_hull(t, *, length, draft, rho, g, name, smooth, mass):
    """Hull at the table's own stations from :func:`_parse_series60_table`'s result ``t`` (each station
    checked, errors naming it)."""
    x, y, z, labs, file = t["x"], t["y"], t["z"], t["labels"], t["file"]
    secs = []
    for i in range(x.size):
        try:
            secs.append(_section_from_levels(y[i], z, draft, name=f"station {labs[i]}", smooth=smooth))
        except InvalidSectionError as err:
            raise wrap_section_error(err, file=file, station=labs[i], x=x[i]) from None
    return Hull(x, secs, length=length, draft=draft, mass=mass, rho=rho, g=g, name=name, source=t["source"],
                notes=t["notes"], offsets=t["grid"], file=file, labels=labs)


def _parse_series60_table(path, *, length, beam, draft, name=None, smooth=True):
    """The offsets of a Series 60 fractional table (:func:`read_series60_table`) without its sections.

    Returns a dict: ``x`` (aft to forward, midship axes) [m], ``z`` (waterline heights) [m], ``y``
    (half-breadths, station x level) [m], ``labels`` (station labels, aft to forward), ``file``,
    ``source`` (the path), ``notes`` and ``grid`` (:class:`WaterlineOffsets`).
    """
    source = str(getattr(path, "name", path))
    file = os.path.basename(source)
    text = _read_text(path, file)
    given = (("length", length), ("beam", beam), ("draft", draft))
    missing = [k for k, v in given if v is None]
    if missing:
        raise OffsetsError(f"a Series 60 fractional table holds fractions only: length, beam and draft [m] are "
                           f"needed to scale it; missing {', '.join(missing)}", "missing-parameter", file=file)
    for key, v in given:
        if not (isinstance(v, (int, float, np.number)) and not isinstance(v, bool) and np.isfinite(v) and v > 0):
            raise OffsetsError(f"{key} must be a positive number for a fractional table, got {v!r}",
                               "missing-parameter", file=file)
    rows = [(i + 1, r) for i, r in enumerate(csv.reader(io.StringIO(text)))
            if r and not r[0].lstrip().startswith("#") and any(c.strip() for c in r)]
    if not rows:
        raise OffsetsError("the file is empty", "empty-file", file=file, line=1)
    wl_cols, levels = _waterlines(rows[0], file)
    labels, fr, lines, maxrow = _fraction_rows(rows[1:], wl_cols, levels, file, ncols=len(rows[0][1]))
    st = _station_numbers(labels, lines, file)
    y = np.asarray(fr) * maxrow[None, :] * (0.5 * beam)
    # reverse to aft -> forward, x midship axes
    x = (10.0 - st[::-1]) / 20.0 * length
    y = y[::-1]
    labs = labels[::-1]

    z = levels * draft
    grid = WaterlineOffsets(x, z, y, draft, smooth=smooth, name=name or file)
    notes = [f"Series 60 fractional table {file}: x = (10 - station)/20 L (station 0 = FP, 20 = AP)",
             "sections: shape-preserving cubic through the offsets" if smooth else "sections: straight lines"]
    return {"x": x, "y": y, "z": z, "labels": labs, "file": file, "source": source, "notes": notes,
            "grid": grid}


def _read_text(path, file):
    """The text of a path or an open file (:func:`stripcore.hull.textfile.read_text`: UTF-8, checked)."""
    return read_text(path, file)


def _waterlines(header_row, file):
    """Columns of the waterlines and their heights as fractions of the draft, from the header ``(line, row)``."""
    hline, header = header_row
    check_separator(",".join(header), file, hline)
    wl_cols = [j for j, c in enumerate(header) if c.strip().lower().startswith("wl_")]
    if header[0].strip().lower() != "station" or not wl_cols:
        raise OffsetsError(f"wrong columns for a Series 60 table: {header} (need 'station' and waterline "
                           "columns 'wl_<height/T>')", "wrong-columns", file=file, line=hline)
    levels = []
    for j in wl_cols:
        m = re.match(r"wl_(\d+(?:\.\d*)?|\.\d+)(?![\d.])", header[j].strip().lower())
        if not m:
            raise OffsetsError(f"waterline column {header[j].strip()!r} does not give its height: need "
                               "'wl_<height/T>', e.g. 'wl_0.50'", "wrong-columns", file=file, line=hline)
        levels.append(float(m.group(1)))
    levels = np.asarray(levels)
    if np.any(np.diff(levels) <= 0):
        k = int(np.argmax(np.diff(levels) <= 0)) + 1
        raise OffsetsError(f"waterline heights must increase from the baseline up; "
                           f"{header[wl_cols[k]].strip()!r} follows {header[wl_cols[k - 1]].strip()!r}",
                           "wrong-columns", file=file, line=hline)
    return wl_cols, levels


def _fraction_rows(rows, wl_cols, levels, file, ncols=None):
    """Station labels, half-breadth fractions, line numbers and the row of maxima (fractions of B/2).

    A row with more non-empty fields than the header (``ncols``) is refused: a decimal comma
    (``0,5``) splits one value in two and would shift every value after it.
    """
    labels, fr, lines, maxrow = [], [], [], None
    for lineno, r in rows:
        lab = r[0].strip()
        if ncols is not None and len(r) > ncols and any(c.strip() for c in r[ncols:]):
            raise OffsetsError(f"{len(r)} fields, the header has {ncols} (decimal commas? the reader needs "
                               "comma-separated values with '.' as decimal point)", "wrong-columns", file=file,
                               station=lab, line=lineno)
        vals = []
        for p, j in enumerate(wl_cols):
            if j >= len(r):
                raise OffsetsError(f"{len(r)} fields, the header has {max(wl_cols) + 1} or more (no value at "
                                   f"waterline {levels[p]:g} T)", "wrong-columns", file=file, station=lab,
                                   point=p, line=lineno)
            s = r[j].strip()
            try:
                v = float(s)
            except ValueError:
                what = "is empty" if not s else "is not a number"
                raise OffsetsError(f"half-breadth fraction {s!r} at waterline {levels[p]:g} T {what}",
                                   "not-a-number", file=file, station=lab, point=p, line=lineno) from None
            if not np.isfinite(v):
                raise OffsetsError(f"value {s} is not finite", "not-finite", file=file, station=lab, point=p,
                                   line=lineno)
            if v < 0:
                raise OffsetsError(f"half-breadth fraction {v:g} is negative", "negative-half-breadth", file=file,
                                   station=lab, point=p, line=lineno)
            vals.append(v)
        if lab.lower().startswith("max"):
            maxrow = np.asarray(vals)
            continue
        labels.append(lab)
        fr.append(vals)
        lines.append(lineno)
    if maxrow is None:
        raise OffsetsError("no 'max_halfbreadth_frac_of_B2' row", "wrong-columns", file=file)
    return labels, fr, lines, maxrow


def _station_numbers(labels, lines, file):
    """The station numbers (0 = FP ... 20 = AP), strictly increasing."""
    try:
        st = np.asarray([float(s) for s in labels])
    except ValueError:
        k = next(i for i, s in enumerate(labels) if not _isfloat(s))
        raise OffsetsError(f"station label {labels[k]!r} is not a number", "not-a-number", file=file,
                           station=labels[k] or None, line=lines[k]) from None
    if not np.all(np.isfinite(st)):
        k = int(np.argmax(~np.isfinite(st)))
        raise OffsetsError(f"station number {labels[k]} is not finite", "not-finite", file=file, station=labels[k],
                           line=lines[k])
    if not np.all(np.diff(st) > 0):
        i = int(np.argmax(np.diff(st) <= 0)) + 1
        rule = "duplicated-station" if st[i] == st[i - 1] else "unsorted-x"
        raise OffsetsError(f"station numbers must increase from FP (0) to AP (20); {st[i]:g} follows "
                           f"{st[i - 1]:g}", rule, file=file, station=labels[i], line=lines[i], point=0)
    return st


def _isfloat(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


__all__ = ["read_series60_table"]
