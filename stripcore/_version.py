"""The version of :mod:`stripcore`: the one of the distribution, kept in :mod:`sections._version`."""
from sections._version import __version__

__all__ = ["__version__"]
