"""Exceptions raised by the section package.

Every error about user input is a :class:`ValueError` subclass that carries the
rule that was broken and, where it applies, the index of the offending point,
so that callers (a hull reader, say) can add the station to the message.
"""
from __future__ import annotations


class InvalidSectionError(ValueError):
    """Section offsets that break a geometric rule.

    Attributes
    ----------
    rule : str
        Short machine-readable name of the rule (e.g. ``"negative-half-breadth"``).
    index : int or None
        Index of the offending point in the offsets as given, if any.
    """

    def __init__(self, message: str, rule: str, index: int | None = None):
        super().__init__(message)
        self.rule = rule
        self.index = index


class ZeroAreaSectionError(InvalidSectionError):
    """A section whose immersed area is zero (an end station of a hull)."""


class LewisRangeError(ValueError):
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


class FrankInputError(ValueError):
    """Invalid option of the Frank route (panel count, clustering, tolerance...)."""


class FrankSolveError(ValueError):
    """The panel system of a section could not be solved (singular matrix, non-finite result).

    Raised instead of a LAPACK/numba traceback or a silent NaN; it points to a
    degenerate panelling (try other ``panels`` or clustering) and names the section.
    """
