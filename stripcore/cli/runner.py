"""Running a command of the ``stripcore`` command line: one line per error, the exit statuses, the signals.

:func:`run` parses the arguments with a given parser and calls the command's ``func``; the exit
statuses and messages are those of :mod:`stripcore.cli` (its module docstring). Used by
:func:`stripcore.cli.main` and by :func:`stripcore.cli.spectral.main`.
"""
from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading

from sections.errors import ConvergenceError, MappingFitError

from ..errors import Interrupted, OutputError


EXIT_INPUT_ERROR = 2
"""Exit status for bad input (a ``ValueError`` subclass of sections/stripcore, a missing input file)."""
EXIT_FILE_SYSTEM = 1
"""Exit status for a fault of the file system (an output that cannot be written) or too little memory."""
EXIT_BROKEN_PIPE = 128 + 13
"""Exit status when the reader of standard output went away (128 + SIGPIPE, as the shell reports it)."""


def _say(line):
    """Print one line to standard error (nothing if standard error itself is gone)."""
    try:
        print(line, file=sys.stderr, flush=True)
    except (OSError, ValueError):
        pass


class _SignalState:
    """The signal received while a command runs (None if none)."""

    def __init__(self):
        self.signum = None


@contextlib.contextmanager
def _signal_handlers():
    """SIGINT raises ``KeyboardInterrupt`` and SIGTERM raises :class:`~stripcore.errors.Interrupted`, both
    recorded, while a command runs; the previous handlers are restored afterwards.

    Signals the parent set to be ignored (``nohup``, background jobs) stay ignored. Outside the main thread
    (where Python allows no handlers) nothing is installed.
    """
    state = _SignalState()
    if threading.current_thread() is not threading.main_thread():
        yield state
        return

    def on_sigint(signum, frame):
        state.signum = signum
        raise KeyboardInterrupt

    def on_sigterm(signum, frame):
        state.signum = signum
        raise Interrupted(signum)

    previous = {}
    for signum, handler in ((signal.SIGINT, on_sigint), (signal.SIGTERM, on_sigterm)):
        old = signal.getsignal(signum)
        if old is not signal.SIG_IGN:
            previous[signum] = old
            signal.signal(signum, handler)
    try:
        yield state
    finally:
        for signum, old in previous.items():
            signal.signal(signum, old if old is not None else signal.SIG_DFL)


def _interrupt_in_chain(exc):
    """The signal number if ``exc`` was caused by an interruption (a library wrapped it), else None."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        seen.add(id(exc))
        if isinstance(exc, Interrupted):
            return exc.signum
        if isinstance(exc, KeyboardInterrupt):
            return signal.SIGINT
        exc = exc.__cause__ or exc.__context__
    return None


def _raise_if_interrupted(exc, state):
    """Re-raise as the interruption an error that a signal caused (e.g. a solver that wrapped it)."""
    signum = state.signum if state.signum is not None else _interrupt_in_chain(exc)
    if signum is None:
        return
    if signum == signal.SIGINT:
        raise KeyboardInterrupt from exc
    raise Interrupted(signum) from exc


def _os_error_line(e: OSError) -> str:
    """One line for an OS error, naming its file."""
    if isinstance(e, OutputError) or not getattr(e, "filename", None):
        return str(e)
    return f"{e.filename}: {(e.strerror or str(e)).lower()}"


def _broken_pipe() -> int:
    """Standard output went away: point it at /dev/null so that the final flush is silent."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):     # a standard output without a file descriptor
        pass
    return EXIT_BROKEN_PIPE


def _run(parser, argv, state):
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return EXIT_INPUT_ERROR
    try:
        return args.func(args)
    except BrokenPipeError:
        raise
    except (OSError, ValueError, MappingFitError, ConvergenceError, MemoryError) as e:
        _raise_if_interrupted(e, state)
        if isinstance(e, OutputError):
            line, status = str(e), EXIT_FILE_SYSTEM
        elif isinstance(e, (FileNotFoundError, IsADirectoryError, NotADirectoryError)):
            # an input named on the command line or in a case file that is not there or not a file
            line, status = _os_error_line(e), EXIT_INPUT_ERROR
        elif isinstance(e, OSError):
            line, status = _os_error_line(e), EXIT_FILE_SYSTEM
        elif isinstance(e, MemoryError):
            line = f"out of memory{f' ({e})' if str(e) else ''}; try fewer stations, frequencies or panels"
            status = EXIT_FILE_SYSTEM
        else:
            line, status = str(e), EXIT_INPUT_ERROR
        _say(f"stripcore: error: {line}")
        return status


def run(parser, argv=None):
    """Parse ``argv`` with ``parser`` and run the command (its ``func``); returns the exit status.

    Errors become one line on standard error: 2 bad input, 1 a file-system fault, 130/143 SIGINT/SIGTERM
    (``stripcore: interrupted``), 141 a closed output pipe. An exception of any other kind is a bug and
    keeps its traceback, after the line ``stripcore: internal error (...)``: a one-line message would hide
    where it happened. Without a command, the parser's help is printed (exit 2).
    """
    with _signal_handlers() as state:
        try:
            status = _run(parser, argv, state)
            sys.stdout.flush()              # a closed pipe is reported here, not at interpreter exit
            return status
        except BrokenPipeError:
            return _broken_pipe()
        except (KeyboardInterrupt, Interrupted) as e:
            signum = e.signum if isinstance(e, Interrupted) else signal.SIGINT
        except SystemExit:                  # argparse: --help, --version, a usage error
            try:
                sys.stdout.flush()
            except BrokenPipeError:
                return _broken_pipe()
            raise
        except Exception as e:
            signum = state.signum if state.signum is not None else _interrupt_in_chain(e)
            if signum is None:
                _say("stripcore: internal error (a bug, please report it with the command and the traceback "
                     "below)")
                raise
    _say("stripcore: interrupted")
    return 128 + int(signum)


__all__ = ["run", "EXIT_INPUT_ERROR", "EXIT_FILE_SYSTEM", "EXIT_BROKEN_PIPE"]
