"""Atomic, umask-respecting output files with one-line faults: :func:`atomic_output`, :func:`check_output_path`.

Every file stripcore writes (netCDF results, plots, scatter diagrams) goes
through :func:`atomic_output`: the complete file is written to a hidden
temporary file next to the target, flushed to disk and renamed over the target
(:func:`os.replace`, atomic on POSIX), so an interrupted write never leaves a
partial file under the target name. The temporary file is created with mode
``0o666`` less the umask. A fault of the file system raises
:class:`~stripcore.errors.OutputError` naming the target, never the temporary
file. This module imports only :mod:`stripcore.errors` (a leaf of the import
graph), so every layer may use it.
"""
from __future__ import annotations

import contextlib
import errno
import os
import secrets
import shutil
import stat
import tempfile

from .errors import OutputError


def _reason(exc: OSError, directory: str) -> str:
    """A short phrase for the OS error ``exc`` met while writing into ``directory``."""
    code = getattr(exc, "errno", None)
    if code in (errno.EACCES, errno.EPERM):
        return f"permission denied (directory {directory!r} is not writable)"
    if code == errno.EROFS:
        return f"directory {directory!r} is on a read-only file system"
    if code == errno.ENOENT:
        if os.path.isdir(directory):
            return f"no file can be created in directory {directory!r} ({exc.strerror})"
        return f"directory {directory!r} does not exist"
    if code == errno.ENOTDIR:
        return f"{directory!r} is not a directory"
    if code == errno.ENOSPC:
        return "no space left on the device"
    if code == getattr(errno, "EDQUOT", None):
        return "disk quota exceeded"
    if code == errno.EISDIR:
        return "it is a directory"
    return getattr(exc, "strerror", None) or str(exc)


def check_output_path(path) -> str:
    """Refuse an output ``path`` that cannot be written, before any work is done.

    Parameters
    ----------
    path : str or path-like
        The file to be written.

    Returns
    -------
    str
        The directory the file goes into (absolute).

    Raises
    ------
    stripcore.errors.OutputError
        If ``path`` names a directory, or its directory does not exist, is not a directory or is not
        writable (checked with :func:`os.access`; the write itself still reports what the file system says).
    """
    path = os.fspath(path)
    if path == "" or os.path.isdir(path):
        raise OutputError(path, "it is a directory, not a file name" if path else "the file name is empty")
    directory = os.path.dirname(os.path.abspath(path))
    shown = os.path.dirname(path) or "."
    if not os.path.exists(directory):
        raise OutputError(path, f"directory {shown!r} does not exist")
    if not os.path.isdir(directory):
        raise OutputError(path, f"{shown!r} is not a directory")
    if not _is_special(path) and not os.access(directory, os.W_OK | os.X_OK):
        raise OutputError(path, f"permission denied (directory {shown!r} is not writable)")
    return directory


def _is_special(path: str) -> bool:
    """True if ``path`` exists and is not a regular file (a device such as /dev/null or /dev/full, a FIFO)."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    return not stat.S_ISREG(mode) and not stat.S_ISDIR(mode)


def _create_temporary(directory: str, base: str, suffix: str) -> str:
    """Create a new hidden file ``.<base>.<random><suffix>`` in ``directory`` with mode 0o666 & ~umask."""
    for _ in range(100):
        tmp = os.path.join(directory, f".{base}.{secrets.token_hex(4)}{suffix}")
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:
            continue
        os.close(fd)
        return tmp
    raise FileExistsError(errno.EEXIST, "no unused temporary file name", directory)


def _remove(path):
    try:
        os.unlink(path)
    except OSError:
        pass


@contextlib.contextmanager
def atomic_output(path, suffix=".tmp", written=()):
    """Context manager: yield a temporary path next to ``path``; on success rename it over ``path``.

    The body writes the complete file to the yielded path. On leaving the block
    the file is flushed to disk (``fsync``) and renamed over ``path``
    (:func:`os.replace`, atomic on POSIX). On any exception, including
    ``KeyboardInterrupt``, ``SystemExit`` and :class:`~stripcore.errors.Interrupted`,
    the temporary file is removed and the target is left as it was. If
    ``path`` is a device or FIFO (``/dev/null``, ``/dev/full``), the file is
    built in the temporary directory and its bytes are copied into ``path``;
    the device is never replaced.

    Parameters
    ----------
    path : str or path-like
        The target file.
    suffix : str
        Suffix of the temporary file (e.g. ``".png"`` where the writer chooses the format by suffix).
    written : sequence of str
        Files already written by the same command, named in the error message.

    Raises
    ------
    stripcore.errors.OutputError
        For every fault of the file system (see :func:`check_output_path`; also a full disk), with the
        cause's ``errno``.
    """
    path = os.fspath(path)
    try:
        directory = check_output_path(path)
    except OutputError as exc:
        if not written:
            raise
        raise OutputError(path, exc.reason, written=written) from None
    special = _is_special(path)
    shown = os.path.dirname(path) or "."
    try:
        tmp = _create_temporary(tempfile.gettempdir() if special else directory, os.path.basename(path), suffix)
    except OSError as exc:
        raise OutputError(path, _reason(exc, shown), cause=exc, written=written) from None
    try:
        yield tmp
        if special:
            with open(tmp, "rb") as src, open(path, "wb") as dst:
                shutil.copyfileobj(src, dst)
            _remove(tmp)
        else:
            with open(tmp, "rb+") as fh:
                os.fsync(fh.fileno())
            os.replace(tmp, path)
    except OSError as exc:
        _remove(tmp)
        if isinstance(exc, OutputError):
            raise
        raise OutputError(path, _reason(exc, shown), cause=exc, written=written) from None
    except BaseException:
        _remove(tmp)
        raise


__all__ = ["atomic_output", "check_output_path"]
