"""The ``stripcore`` command line.

::

    stripcore rao                 # embedded Series 60 Cb 0.70, Fn 0.2, headings 90-180 deg, lambda/L 0.3-3
    stripcore rao case.toml       # a case file (see stripcore.io.case)
    stripcore hull info [HULL]    # hydrostatics of an embedded hull, offsets file or case file
    stripcore bench               # timings of the standard case
    stripcore stats rao.nc ...    # response spectra and statistics (stripcore.cli.spectral)
    stripcore longterm rao.nc ... # long-term extremes (stripcore.cli.spectral)

Every error the user can act on is printed as one line ``stripcore: error: ...``
and never as a traceback (:func:`main`):

* exit status 2: bad input, i.e. every ``ValueError`` subclass of ``sections``
  and ``stripcore`` (naming the file, line, station, point or key and the rule),
  a result file that cannot be read back, an input file that does not exist
  (or is a directory),
  and the numerical errors of ``sections`` about a section (``MappingFitError``,
  ``ConvergenceError``);
* exit status 1: a fault of the file system (an output file that cannot be
  written, :class:`~stripcore.errors.OutputError`; an input file that cannot
  be opened, e.g. no read permission) or too little memory;
* exit status 130 / 143: interrupted by SIGINT (Ctrl-C) / SIGTERM, printed as
  ``stripcore: interrupted``; no temporary file is left behind;
* exit status 141 (128 + SIGPIPE, what the shell reports for any program
  stopped by a closed pipe): the reader of the output went away
  (``stripcore stats rao.nc | head -1``); nothing more is printed.

Any other exception is a bug: it is shown with its traceback, after a one-line
header that says so.

Modules
-------
* :mod:`stripcore.cli` — :func:`main` (the console script) and :func:`build_parser`;
* :mod:`~stripcore.cli.commands` — ``rao``, ``hull info`` and ``bench`` with their parsers;
* :mod:`~stripcore.cli.spectral` — ``stats`` and ``longterm``;
* :mod:`~stripcore.cli.plot` — the RAO plot written by ``stripcore rao``;
* :mod:`~stripcore.cli.bench` — the timings of the standard case.
"""
from __future__ import annotations

import argparse

from .._version import __version__
from ..errors import HullInputError  # noqa: F401  (HullInputError: a name of the module)
from .commands import (EPILOG_RAO, add_bench_parser, add_hull_parser, add_rao_parser, cmd_bench, cmd_hull_info,
                       cmd_rao)
from .runner import EXIT_BROKEN_PIPE, EXIT_FILE_SYSTEM, EXIT_INPUT_ERROR, run
from .spectral import add_longterm_parser, add_stats_parser


def build_parser() -> argparse.ArgumentParser:
    """The ``stripcore`` argument parser with every command."""
    p = argparse.ArgumentParser(prog="stripcore", description="Strip-theory heave, pitch, motions and vertical "
                                "loads of ships in regular waves (Fukuda/Watanabe, docs/theory.md §5).")
    p.add_argument("--version", action="version", version=f"stripcore {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    add_rao_parser(sub)
    add_hull_parser(sub)
    add_bench_parser(sub)
    add_stats_parser(sub)
    add_longterm_parser(sub)
    return p


def main(argv=None):
    """Entry point of the ``stripcore`` console script; returns the exit status.

    Errors become one line on standard error with the exit statuses of the module docstring: 2 bad input,
    1 a file-system fault, 130/143 SIGINT/SIGTERM (``stripcore: interrupted``), 141 a closed output pipe.
    An exception of any other kind is a bug and keeps its traceback, after the line
    ``stripcore: internal error (a bug, please report it with the command and the traceback below)``:
    a one-line message would hide where it happened.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default ``sys.argv[1:]``).
    """
    return run(build_parser(), argv)


__all__ = ["main", "build_parser", "cmd_rao", "cmd_hull_info", "cmd_bench", "EPILOG_RAO", "EXIT_INPUT_ERROR",
           "EXIT_FILE_SYSTEM", "EXIT_BROKEN_PIPE"]
