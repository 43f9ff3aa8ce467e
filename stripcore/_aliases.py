"""The old flat module paths ``stripcore.<name>`` as aliases of the modules in the packages.

:data:`MODULE_ALIASES` maps each old path to its module; :func:`register` puts
the very module object under the old name in :data:`sys.modules` (so that
``import stripcore.spectra``, ``from stripcore.readers import read_hull`` and
monkeypatching ``stripcore.fukuda.run`` act on the one module) and as an
attribute of :mod:`stripcore`, unless a public name of the package holds that
attribute (``stripcore.rao`` is the function; ``import stripcore.rao`` still
finds the module).

``stripcore.hull``, ``stripcore.io`` and ``stripcore.cli`` are packages under
their old names and export what the modules of those names exported.
"""
from __future__ import annotations

import importlib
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


def register(package) -> None:
    """Register every entry of :data:`MODULE_ALIASES` for ``package`` (the :mod:`stripcore` module)."""
    for old, new in MODULE_ALIASES.items():
        module = importlib.import_module(new)
        sys.modules[f"{package.__name__}.{old}"] = module
        if not hasattr(package, old):
            setattr(package, old, module)


__all__ = ["MODULE_ALIASES", "register"]
