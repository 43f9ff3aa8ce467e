"""Exceptions of the strip-theory engine: every error class of :mod:`stripcore`.

* :class:`HullInputError` and its subclasses :class:`OffsetsError` (offsets
  files and arrays), :class:`MassError` (mass distributions) and
  :class:`CaseError` (run requests and case files), with :class:`RaoInputError`
  (the arguments of :func:`stripcore.rao`) under :class:`CaseError`;
* :class:`SpectralInputError` (sea states, spectra, RAO Datasets handed to the
  spectral modules, scatter diagrams).

Every error about user input is a :class:`ValueError` subclass whose message
names the file (if any), the station and the point concerned and the rule that
was broken, e.g.::

    offsets.csv, station 7 (x = -12.19 m from midship), point 3 (line 42):
    half-breadth y = -0.2 m is negative [rule: negative-half-breadth]

The same items are available as attributes for programs.
"""
from __future__ import annotations


class HullInputError(ValueError):
    """Bad hull, offsets, mass or case input.

    Parameters
    ----------
    message : str
        What is wrong (without the location prefix).
    rule : str
        Short machine-readable name of the rule broken (``"negative-half-breadth"``,
        ``"unsorted-x"``, ``"mass-mismatch"``, ...).
    file : str, optional
        Name of the input file.
    station : str or int, optional
        Label of the station (as written in the file, or its index).
    point : int, optional
        Index of the point within the station (0-based, as given in the file).
    line : int, optional
        Line number in the file (1-based).
    x : float, optional
        Station position [m], midship axes.
    """

    def __init__(self, message: str, rule: str, *, file=None, station=None, point=None,
                 line=None, x=None):
        self.rule = rule
        self.file = None if file is None else str(file)
        self.station = station
        self.point = point
        self.line = line
        self.x = x
        self.detail = message
        parts = []
        if file is not None:
            parts.append(str(file))
        if station is not None:
            s = f"station {station}"
            if x is not None:
                s += f" (x = {x:.6g} m from midship)"
            parts.append(s)
        if point is not None:
            parts.append(f"point {point}")
        if line is not None:
            parts.append(f"line {line}")
        where = ", ".join(parts)
        super().__init__(f"{where}: {message} [rule: {rule}]" if where else f"{message} [rule: {rule}]")


class OffsetsError(HullInputError):
    """An offsets file (or offsets arrays) that cannot describe a hull."""


class MassError(HullInputError):
    """A mass distribution inconsistent with the hull (the ship would not float level)."""


class CaseError(HullInputError):
    """A bad run request: headings, speeds, frequencies, cuts, options or case file."""


class RaoInputError(CaseError):
    """A bad argument of :func:`stripcore.rao`: frequencies, headings, speeds, positions, theory or excitation."""


class SpectralInputError(ValueError):
    """Bad input to the spectral-analysis modules (sea state, spectrum, RAO Dataset, scatter diagram).

    Parameters
    ----------
    message : str
        What is wrong, naming the argument and the value.
    rule : str
        Short machine-readable rule name (``"negative-hs"``, ``"period-not-positive"``, ...).

    References
    ----------
    docs/design.md "Bad input" (ValueError subclass naming the argument and the rule).
    """

    def __init__(self, message: str, rule: str = "spectral-input"):
        self.rule = rule
        self.detail = message
        super().__init__(f"{message} [rule: {rule}]")


def wrap_section_error(err, *, file, station, x, point_offset=0, line_of_point=None) -> OffsetsError:
    """The :class:`OffsetsError` naming file and station for a :class:`sections.InvalidSectionError` ``err``.

    Parameters
    ----------
    err : sections.InvalidSectionError
        The error of the section (its ``index`` is the point, its ``rule`` the rule broken).
    file, station, x
        Input file name, station label and station position [m] for the message.
    point_offset : int, default 0
        Added to the section's point index (points the section dropped before it).
    line_of_point : sequence of int, optional
        Line number of each point in the file.
    """
    point = None if err.index is None else int(err.index) + point_offset
    line = None
    if line_of_point is not None and point is not None and 0 <= point < len(line_of_point):
        line = line_of_point[point]
    msg = str(err)
    if "]" in msg and "[rule:" in msg:
        msg = msg[: msg.rfind("[rule:")].strip()
    return OffsetsError(msg, err.rule, file=file, station=station, point=point, line=line, x=x)


__all__ = ["HullInputError", "OffsetsError", "MassError", "CaseError", "RaoInputError", "SpectralInputError",
           "wrap_section_error"]
