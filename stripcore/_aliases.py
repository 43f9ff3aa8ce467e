"""The old flat module paths ``stripcore.<name>`` as aliases of the modules in the packages.

:data:`MODULE_ALIASES` maps each old path to its module; :func:`register` puts
the very module object under the old name in :data:`sys.modules` (so that
``import stripcore.spectra``, ``from stripcore.readers import read_hull`` and
monkeypatching ``stripcore.fukuda.run`` act on the one module) and as an
attribute of :mod:`stripcore`, unless a public name of the package holds that
attribute (``stripcore.rao`` is the function; ``import stripcore.rao`` still
finds the module).

``import stripcore`` loads none of them (nor xarray, scipy, numba or the
routes of :mod:`sections`): every old path, every subpackage and every public
name of :data:`LAZY_NAMES` is loaded on first use, by a finder on
:data:`sys.meta_path` (``import stripcore.spectra``) and by :func:`attribute`
(``stripcore.spectra``, ``stripcore.Hull``, the module ``__getattr__``), so
that the command line and a library user pay only for what they use.

``stripcore.hull``, ``stripcore.io`` and ``stripcore.cli`` are packages under
their old names and export what the modules of those names exported.
"""
from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import types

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


#: The subpackage of the command line (loaded on first use, like everything but the errors).
LAZY_SUBPACKAGE = "cli"

#: The subpackages of :mod:`stripcore`, loaded on first use (``stripcore.hull``, ...).
SUBPACKAGES = ("cli", "hull", "io", "spectral", "strip")

#: Public name of :mod:`stripcore` -> the module that defines it (loaded on first use).
LAZY_NAMES = {
    "Hull": "stripcore.hull",
    "Hydrostatics": "stripcore.hull",
    "MassDistribution": "stripcore.hull",
    "rao": "stripcore.strip",
    "nondimensional": "stripcore.strip",
}


class _Package(types.ModuleType):
    """The class of the :mod:`stripcore` module: an old path that is also a public name keeps the name.

    ``import stripcore.rao`` (the old module path) makes the import system bind the module as the attribute
    ``stripcore.rao``; the attribute is the function :func:`stripcore.rao` (the module stays reachable as
    ``sys.modules["stripcore.rao"]``), so that binding is skipped.
    """

    def __setattr__(self, name, value):
        if (name in LAZY_NAMES and isinstance(value, types.ModuleType)
                and value.__name__ == MODULE_ALIASES.get(name)):
            return
        super().__setattr__(name, value)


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
    """``import <package>.<old>`` for every old path (the package's own finders do not know them)."""

    def __init__(self, package_name):
        self.prefix = package_name + "."

    def find_spec(self, fullname, path=None, target=None):
        old = fullname[len(self.prefix):] if fullname.startswith(self.prefix) else None
        if old not in MODULE_ALIASES:
            return None
        return importlib.util.spec_from_loader(fullname, _AliasLoader(MODULE_ALIASES[old]))


def _bind_loaded(package) -> None:
    """Put every old path whose module is loaded in :data:`sys.modules` and on ``package``."""
    prefix = package.__name__ + "."
    for old, new in MODULE_ALIASES.items():
        module = sys.modules.get(new)
        if module is None:
            continue
        sys.modules.setdefault(prefix + old, module)
        if old not in LAZY_NAMES and old not in package.__dict__:
            setattr(package, old, module)


def register(package) -> None:
    """Make every entry of :data:`MODULE_ALIASES` and :data:`LAZY_NAMES` importable for ``package``.

    Nothing is imported: ``package`` (the :mod:`stripcore` module) gets the class :class:`_Package`, a
    finder on :data:`sys.meta_path` resolves ``import stripcore.<old>`` to the module of its new home,
    and :func:`attribute` (the package's ``__getattr__``) resolves the attributes on first use. Old paths
    whose module is already loaded are bound now.
    """
    package.__class__ = _Package
    if not any(isinstance(f, _AliasFinder) and f.prefix == package.__name__ + "." for f in sys.meta_path):
        sys.meta_path.append(_AliasFinder(package.__name__))
    _bind_loaded(package)


def attribute(package_name, name):
    """``getattr(stripcore, name)`` for a lazy public name, a subpackage or an old path (module ``__getattr__``).

    The value is bound on the package (the next look-up does not come here), and with it every old path
    whose module the import loaded.
    """
    package = sys.modules[package_name]
    if name in LAZY_NAMES:
        value = getattr(importlib.import_module(LAZY_NAMES[name]), name)
    elif name in SUBPACKAGES or name in MODULE_ALIASES:
        value = importlib.import_module(f"{package_name}.{name}")
    else:
        raise AttributeError(f"module {package_name!r} has no attribute {name!r}")
    setattr(package, name, value)
    _bind_loaded(package)
    return value


__all__ = ["MODULE_ALIASES", "LAZY_SUBPACKAGE", "SUBPACKAGES", "LAZY_NAMES", "register", "attribute"]
