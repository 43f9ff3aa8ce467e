"""The ``stripcore`` command line.

::

    stripcore rao                 # embedded Series 60 Cb 0.70, Fn 0.2, headings 90-180 deg, lambda/L 0.3-3
    stripcore rao case.toml       # a case file (see stripcore.io.case)
    stripcore hull info [HULL]    # hydrostatics of an embedded hull, offsets file or case file
    stripcore bench               # timings of the standard case
    stripcore stats rao.nc ...    # response spectra and statistics (stripcore.cli.spectral)
    stripcore longterm rao.nc ... # long-term extremes (stripcore.cli.spectral)

Input errors are printed as one line naming the file, station, point and rule
(exit status 2), never as a traceback.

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
import sys

from .._version import __version__
from ..errors import HullInputError
from .commands import (EPILOG_RAO, add_bench_parser, add_hull_parser, add_rao_parser, cmd_bench, cmd_hull_info,
                       cmd_rao)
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
    """Entry point of the ``stripcore`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        if args.command == "hull":
            parser.parse_args(["hull", "--help"])
        parser.print_help()
        return 2
    if args.command == "hull" and not getattr(args, "hull_command", None):
        parser.parse_args(["hull", "--help"])
    try:
        return args.func(args)
    except (HullInputError, FileNotFoundError) as e:
        print(f"stripcore: error: {e}", file=sys.stderr)
        return 2
    except ValueError as e:
        print(f"stripcore: error: {e}", file=sys.stderr)
        return 2


__all__ = ["main", "build_parser", "cmd_rao", "cmd_hull_info", "cmd_bench", "EPILOG_RAO"]
