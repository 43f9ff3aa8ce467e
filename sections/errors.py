"""Exceptions raised by the section package.

Every error about user input is a :class:`ValueError` subclass that carries the
rule that was broken and, where it applies, the index of the offending point,
so that callers (a hull reader, say) can add the station to the message.
"""
from __future__ import annotations

# the offsets errors belong to the Section, which imports nothing of the project (docs/design.md)
from .geometry import InvalidSectionError, SectionsInputError, ZeroAreaSectionError


class LewisRangeError(SectionsInputError):
    """Area coefficient outside the range a Lewis form can represent (docs/theory.md §1.3)."""


class MappingFitError(RuntimeError):
    """The N-parameter conformal fit failed (loop, growing residual, no decay).

    A caller can catch this and fall back to the panel (Frank) route.

    Attributes
    ----------
    reason : str
        ``"not-univalent"``, ``"residual"``, ``"coefficients-not-decaying"``,
        ``"too-few-offsets"`` or ``"not-converged"``.
    """

    def __init__(self, message: str, reason: str):
        super().__init__(message)
        self.reason = reason


class ConvergenceError(RuntimeError):
    """A series truncation or iterative solve did not reach its tolerance."""


class FrankInputError(SectionsInputError):
    """Invalid option of the Frank route (panel count, clustering, tolerance...)."""


class FrankSolveError(ValueError):
    """The panel system of a section could not be solved (singular matrix, non-finite result).

    Raised instead of a LAPACK/numba traceback or a silent NaN; it points to a
    degenerate panelling (try other ``panels`` or clustering) and names the section.
    """


class NegativeDampingError(ValueError):
    """A route returned a diagonal radiation damping below zero beyond its round-off.

    Raised by :func:`sections.solve` with ``negative_damping="raise"`` (the
    default; ``lenient=True`` sets the value to zero and flags it instead,
    docs/conventions.md "Damping guard"). The message names the section, the
    frequency, the dof, the value and the round-off bound.
    """


class ResourceLimitError(FrankInputError):
    """A solve whose memory estimate exceeds :data:`sections.guards.MEMORY_LIMIT` (refused before allocating).

    A subclass of :class:`FrankInputError` (a ``ValueError``); the message
    names the panel count, the number of frequencies, the estimate and the limit.
    """
