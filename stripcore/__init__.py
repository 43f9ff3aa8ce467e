"""stripcore: strip-theory ship motions and loads (heave, pitch, shear, bending) in waves.

Until the strip-theory engine lands this package only carries the version; the
2-D section hydrodynamics live in :mod:`sections`.
"""
from sections._version import __version__

__all__ = ["__version__"]
