"""The old flat module paths ``stripcore.<name>`` as aliases of the modules in the packages.

:data:`MODULE_ALIASES` maps each old path to its module; :func:`register` puts
the very module object under the old name in :data:`sys.modules` (so that
``import stripcore.spectra``, ``from stripcore.readers import read_hull`` and
monkeypatching ``stripcore.fukuda.run`` act on the one module) and as an
attribute of :mod:`stripcore`, unless a public name of the package holds that
attribute (``stripcore.rao`` is the function; ``import stripcore.rao`` still
finds the module).

The command line is not loaded by ``import stripcore``: its old paths
(``stripcore.bench``, ``stripcore.plot``, ``stripcore.cli_spectral``) and
``stripcore.cli`` load it on first use.

``stripcore.hull``, ``stripcore.io`` and ``stripcore.cli`` are packages under
their old names and export what the modules of those names exported.
"""
from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys

#: Old module path (below ``stripcore``) -> its module now.
MODULE_ALIASES = {
    "bench": "stripcore.cli.bench",
    "case": "stripcore.io.case",
    "cli_spectral": "stripcore.cli.spectral",
    "coefficients": "stripcore.strip.coefficients",
    "excitation": "stripcore.strip.excitation",
    "fukuda": "stripcore.strip.fukuda",
    "hulls": "stripcore.hull.embedded",
    "longterm": "stripcore.spectral.longterm",
    "mass": "stripcore.hull.mass",
    "plot": "stripcore.cli.plot",
    "quadrature": "stripcore.hull.quadrature",
    "rao": "stripcore.strip.rao",
    "readers": "stripcore.hull.readers",
    "response": "stripcore.spectral.response",
    "slamming": "stripcore.spectral.slamming",
    "spectra": "stripcore.spectral.spectra",
    "statistics": "stripcore.spectral.statistics",
    "waves": "stripcore.strip.waves",
    "wavespectra_interop": "stripcore.spectral.wavespectra_interop",
}


#: The subpackage ``import stripcore`` does not load (the command line): loaded on first use, and with it
#: the old paths that point into it.
LAZY_SUBPACKAGE = "cli"


class _AliasLoader(importlib.abc.Loader):
    """Loads an old path as the very module of its new home (nothing is executed again)."""

    def __init__(self, target):
        self.target = target
        self._spec = None

    def create_module(self, spec):
        module = importlib.import_module(self.target)
        self._spec = module.__spec__
        return module

    def exec_module(self, module):
        module.__spec__ = self._spec          # the import system set the alias's spec: the module keeps its own


class _AliasFinder(importlib.abc.MetaPathFinder):
    """``import <package>.<old>`` for the old paths that point into the lazy subpackage."""

    def __init__(self, package_name):
        self.prefix = package_name + "."

    def find_spec(self, fullname, path=None, target=None):
        old = fullname[len(self.prefix):] if fullname.startswith(self.prefix) else None
        if old not in MODULE_ALIASES or not _is_lazy(self.prefix, old):
            return None
        return importlib.util.spec_from_loader(fullname, _AliasLoader(MODULE_ALIASES[old]))


def _is_lazy(prefix, old):
    return MODULE_ALIASES[old].startswith(f"{prefix}{LAZY_SUBPACKAGE}.")


def register(package) -> None:
    """Register every entry of :data:`MODULE_ALIASES` for ``package`` (the :mod:`stripcore` module).

    The old paths into modules that ``import stripcore`` loads anyway are put in :data:`sys.modules`
    and on the package now; those into the command line (:data:`LAZY_SUBPACKAGE`) are found on first
    use, by a finder on :data:`sys.meta_path` (``import stripcore.bench``) and by :func:`attribute`
    (``stripcore.bench``), so that ``import stripcore`` does not load the command line.
    """
    prefix = package.__name__ + "."
    for old, new in MODULE_ALIASES.items():
        if _is_lazy(prefix, old):
            continue
        module = importlib.import_module(new)
        sys.modules[prefix + old] = module
        if not hasattr(package, old):
            setattr(package, old, module)
    if not any(isinstance(f, _AliasFinder) and f.prefix == prefix for f in sys.meta_path):
        sys.meta_path.append(_AliasFinder(package.__name__))


def attribute(package_name, name):
    """``getattr(stripcore, name)`` for the lazy subpackage and the old paths into it (module ``__getattr__``)."""
    if name == LAZY_SUBPACKAGE or name in MODULE_ALIASES:
        return importlib.import_module(f"{package_name}.{name}")
    raise AttributeError(f"module {package_name!r} has no attribute {name!r}")


__all__ = ["MODULE_ALIASES", "LAZY_SUBPACKAGE", "register", "attribute"]
