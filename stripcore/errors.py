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


class OutputError(OSError):
    """A result file that could not be written: the directory is missing or read-only, the target is a
    directory, the disk is full.

    Raised by the atomic writers (:func:`stripcore.io.write`, the plot of ``stripcore rao``) after the
    temporary file is removed. It names the target the user asked for, never the hidden temporary file.
    The command line prints it as one line with exit status 1 (a file-system fault, not bad input).

    Parameters
    ----------
    target : str or path-like
        The file that was to be written.
    reason : str
        What went wrong, e.g. ``"directory 'out' does not exist"``.
    cause : OSError, optional
        The error of the operating system; its ``errno`` is kept.
    written : sequence of str, optional
        Files of the same command that were written before the fault (they are complete); the message
        says so first.

    Examples
    --------
    ``cannot write out/rao.nc: directory 'out' does not exist``

    ``wrote rao.nc; the file rao.png could not be written: permission denied (directory '/data' is not
    writable)``
    """

    def __init__(self, target, reason: str, *, cause=None, written=()):
        self.target = str(target)
        self.reason = reason
        self.written = tuple(str(w) for w in written)
        if self.written:
            message = f"wrote {', '.join(self.written)}; the file {self.target} could not be written: {reason}"
        else:
            message = f"cannot write {self.target}: {reason}"
        super().__init__(message)
        self.errno = getattr(cause, "errno", None)

    def __str__(self):
        return self.args[0]


class ResultFileError(ValueError):
    """A result file (netCDF) that cannot be read back: missing data, empty, not netCDF, damaged (a checksum
    mismatch), truncated, or a netCDF file not written by stripcore; or one that must not be written:
    not a Dataset, or variables holding NaN.

    Parameters
    ----------
    file : str or path-like
        The file read.
    message : str
        What is wrong with it.
    rule : str
        Short machine-readable rule name (``"empty-file"``, ``"not-netcdf"``, ``"damaged-netcdf"``,
        ``"checksum-mismatch"``, ``"foreign-netcdf"``, ...).

    Examples
    --------
    ``rao.nc: the data of variable 'heave' fail their checksum: the file is damaged [rule: checksum-mismatch]``
    """

    def __init__(self, file, message: str, rule: str):
        self.file = str(file)
        self.rule = rule
        self.detail = message
        super().__init__(f"{self.file}: {message} [rule: {rule}]")


class Interrupted(BaseException):
    """The process received SIGTERM (or SIGINT) while a command ran.

    A :class:`BaseException`, like :class:`KeyboardInterrupt`, so that no ``except Exception`` turns it into
    an error message of the solver; the atomic writers remove their temporary files on it. The command line
    raises it from its SIGTERM handler and exits with ``128 + signum`` (143 for SIGTERM).

    Parameters
    ----------
    signum : int
        The signal received.
    """

    def __init__(self, signum: int):
        self.signum = int(signum)
        super().__init__(f"interrupted by signal {self.signum}")


__all__ += ["OutputError", "ResultFileError", "Interrupted"]
