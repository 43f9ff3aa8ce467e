"""A writable place for numba's on-disk cache, chosen before numba is imported.

The kernels of :mod:`sections` are ``numba.njit(cache=True)``. numba 0.68 looks
for a cache directory when a kernel is *decorated*, that is when its module is
imported, in this order: ``NUMBA_CACHE_DIR`` (if set and writable), the
``__pycache__`` directory next to the source, the user-wide cache
(``$XDG_CACHE_HOME/numba`` or ``~/.cache/numba``). If none is writable it
raises ``RuntimeError: cannot cache function ...: no locator available``, and
``import sections`` fails: a read-only installation with no writable home
directory (containers, clusters) could not import the package at all.

:func:`configure` (run by ``import sections``, before anything imports numba)
probes the same locations the same way numba does (create the directory, write
a temporary file). If one is writable nothing changes. Otherwise it sets
``NUMBA_CACHE_DIR`` to ``<tempdir>/stripcore-numba-cache-<uid>``
(``<tempdir>`` of :func:`tempfile.gettempdir`; a directory of this user only, mode 0o700; a private ``mkdtemp`` directory if that name is
taken by someone else), and issues one :class:`NumbaCacheWarning`. If no
temporary directory is writable either, the on-disk cache is switched off:
kernels whose cache cannot be located get numba's in-memory ``NullCache`` and
are compiled in every new process (this is the one place besides
``sections/frank/_linalg.py`` that touches numba internals:
``numba.core.dispatcher.FunctionCache``). A user's ``NUMBA_CACHE_DIR`` that is
writable is always kept.
"""
from __future__ import annotations

import hashlib
import os
import stat
import sys
import tempfile
import warnings

CACHE_DIR_NAME = "stripcore-numba-cache"


class NumbaCacheWarning(UserWarning):
    """numba's default cache location is not writable: a temporary directory is used, or no disk cache."""


def _writable(path: str) -> bool:
    """Whether numba could cache in ``path``: numba's own test (create it, write a temporary file in it)."""
    try:
        os.makedirs(path, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
    except (OSError, ValueError):
        return False
    return True


def _user_wide_dir() -> str:
    """numba's user-wide cache directory on this platform (numba.misc.appdirs, without importing numba)."""
    if sys.platform == "win32":
        base = os.environ.get("LOCALAPPDATA", os.path.expanduser("~"))
        return os.path.join(base, "numba", "Cache")
    if sys.platform == "darwin":
        return os.path.join(os.path.expanduser("~/Library/Caches"), "numba")
    return os.path.join(os.environ.get("XDG_CACHE_HOME", os.path.expanduser("~/.cache")), "numba")


def _source_dirs() -> list:
    """The directories holding kernel sources: this package and its subpackages."""
    here = os.path.dirname(os.path.abspath(__file__))
    return [here, os.path.join(here, "frank")]


def default_cache_works() -> bool:
    """True if numba finds a writable cache directory for every kernel of the package by itself."""
    user = os.environ.get("NUMBA_CACHE_DIR")
    if user and _writable(user):
        return True
    if all(_writable(os.path.join(d, "__pycache__")) for d in _source_dirs()):
        return True
    try:
        return _writable(_user_wide_dir())
    except (KeyError, RuntimeError):       # no home directory to expand
        return False


def _private_dir(parent: str) -> str | None:
    """``parent/stripcore-numba-cache-<uid>``, owned by this user and writable by nobody else, else None.

    The directory holds compiled code that numba loads, so one that another user could have planted is
    never used.
    """
    uid = os.getuid() if hasattr(os, "getuid") else hashlib.sha1(os.path.expanduser("~").encode()).hexdigest()[:8]
    path = os.path.join(parent, f"{CACHE_DIR_NAME}-{uid}")
    try:
        os.mkdir(path, 0o700)
    except FileExistsError:
        pass
    except OSError:
        return None
    try:
        st = os.lstat(path)
    except OSError:
        return None
    if not stat.S_ISDIR(st.st_mode) or (hasattr(os, "getuid") and st.st_uid != os.getuid()) \
            or st.st_mode & 0o022:
        try:
            return tempfile.mkdtemp(prefix=f"{CACHE_DIR_NAME}-", dir=parent)
        except OSError:
            return None
    return path if _writable(path) else None


def _temporary_cache_dir() -> str | None:
    """A writable private directory in the temporary directory of :func:`tempfile.gettempdir`, else None."""
    try:
        parent = tempfile.gettempdir()
    except OSError:                         # "no usable temporary directory"
        return None
    return _private_dir(parent) if os.path.isdir(parent) else None


def _switch_off_disk_cache():
    """Make ``cache=True`` fall back to numba's in-memory ``NullCache`` where no cache can be located."""
    import numba.core.caching as caching
    import numba.core.dispatcher as dispatcher

    original = dispatcher.FunctionCache
    if getattr(original, "_stripcore_fallback", False):
        return

    def function_cache(py_func):
        try:
            return original(py_func)
        except RuntimeError:                # "cannot cache function ...: no locator available"
            return caching.NullCache()

    function_cache._stripcore_fallback = True
    dispatcher.FunctionCache = function_cache


def _warn(message: str):
    """One warning line: no source line is attached (line 0 of this module), the category filters it."""
    warnings.warn_explicit(message, NumbaCacheWarning, __file__, 0, module=__name__)


def configure() -> str:
    """Make sure the kernels can be decorated with ``cache=True`` (module docstring).

    Returns
    -------
    str
        ``"default"`` (numba's own locations work), ``"temporary"`` (``NUMBA_CACHE_DIR`` was set to a
        temporary directory) or ``"off"`` (no writable location: no disk cache).
    """
    if default_cache_works():
        return "default"
    path = _temporary_cache_dir()
    if path is not None:
        os.environ["NUMBA_CACHE_DIR"] = path
        if "numba" in sys.modules:          # numba already imported: its configuration read the environment
            import numba.core.config
            numba.core.config.CACHE_DIR = path
        _warn(f"numba's cache directory is not writable (package __pycache__, user cache dir); compiled "
              f"kernels are cached in {path} (set NUMBA_CACHE_DIR to choose)")
        return "temporary"
    _switch_off_disk_cache()
    _warn("no writable directory for numba's cache (package __pycache__, user cache dir, temporary directory); "
          "the kernels are compiled in every new process")
    return "off"


MODE = configure()
"""What :func:`configure` did at import: ``"default"``, ``"temporary"`` or ``"off"``."""

__all__ = ["NumbaCacheWarning", "configure", "default_cache_works", "MODE", "CACHE_DIR_NAME"]
