"""Ctrl-C or SIGTERM while the ``stripcore`` command is still starting: one line, no traceback.

The command imports numba, xarray and scipy before :func:`stripcore.cli.main` installs its signal
handlers (about a second). A signal in that window would end in Python's ``KeyboardInterrupt``
traceback (SIGINT) or a silent exit (SIGTERM). In the process of the command itself (the console
script ``stripcore`` or ``python -m stripcore``), and only there, this module installs handlers that
print ``stripcore: interrupted`` and exit with ``128 + signum`` (130, 143) at once: nothing has been
written yet, so there is nothing to clean up. :func:`stripcore.cli.main` replaces them while a
command runs and puts them back afterwards. A signal the parent set to be ignored (``nohup``) stays
ignored. Importing :mod:`stripcore` as a library changes nothing.

This module imports only the standard library and is imported first by :mod:`stripcore`.
"""
from __future__ import annotations

import os
import signal
import sys

COMMAND_MODULES = ("stripcore", "stripcore.cli")


def is_command_process(argv0=None, orig_argv=None) -> bool:
    """Whether this interpreter runs the ``stripcore`` command (console script or ``python -m``)."""
    argv0 = (sys.argv[0] if sys.argv else "") if argv0 is None else argv0
    if os.path.splitext(os.path.basename(argv0))[0] == "stripcore":
        return True
    orig = list(getattr(sys, "orig_argv", ())) if orig_argv is None else list(orig_argv)
    return any(a == "-m" and b in COMMAND_MODULES for a, b in zip(orig, orig[1:]))


def _exit_interrupted(signum, frame):
    try:
        os.write(2, b"stripcore: interrupted\n")
    finally:
        os._exit(128 + int(signum))


def install() -> bool:
    """Install the start-up handlers if this is the command's process; returns whether it did."""
    if not is_command_process():
        return False
    for signum in (signal.SIGINT, signal.SIGTERM):
        try:
            if signal.getsignal(signum) is not signal.SIG_IGN:
                signal.signal(signum, _exit_interrupted)
        except (ValueError, OSError):      # not the main thread, or a platform without the signal
            return False
    return True


INSTALLED = install()
