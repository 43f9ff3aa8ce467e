"""The array-level result of one section solve: :class:`SectionSolution`.

Every section route (``lewis``, ``conformal``, ``frank``, ``auto``) returns one
from :func:`sections.solve`; :func:`sections.radiation` is its Dataset
(:func:`sections.dataset.radiation_dataset`). Strip theory reads the arrays
directly, so no route needs a Dataset, a ``.sel`` or a route-specific branch
downstream. Conventions (dof order, units, time factor) are those of the
radiation Dataset (docs/conventions.md). This module imports nothing of the
project: :mod:`sections.dataset` builds the Dataset of a solution.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class SectionSolution:
    """Added mass, damping and diagnostics of one section over a set of frequencies.

    Attributes
    ----------
    omega : ndarray, shape (n_omega,)
        Radian frequencies [rad/s] (in strip theory :math:`|\\omega_e|`).
    dofs : tuple of str
        The dofs solved, a subset of ``("Sway", "Heave", "Roll")`` in that order.
    added_mass, damping : ndarray, shape (n_omega, n_dof, n_dof)
        :math:`a_{jk}`, :math:`b_{jk}` (j influenced, k radiating), SI per unit
        length (docs/conventions.md, "Section coefficients").
    method : str
        The route that produced the numbers (``"lewis"``, ``"conformal"``,
        ``"frank"``; ``"auto"`` records its choice in ``attrs``).
    rho, g : float
        Density [kg/m³] and gravity [m/s²] used.
    wave_amplitude_ratio : ndarray, shape (n_omega, n_dof), or None
        :math:`\\bar A_k`, the radiated wave amplitude on one side per unit
        motion amplitude; None where the route was asked not to form it.
    added_mass_infinite_frequency : ndarray, shape (n_dof, n_dof), or None
        :math:`a_{jk}(\\infty)` where the route knows it (None otherwise).
    diagnostics : dict
        ``name -> (dims, array)`` or ``(dims, array, attrs)`` of per-frequency
        checks (boundary residual, energy balance, flags, ...), dims named as
        in the Dataset, ``attrs`` (units, long name) those of its variable.
    attrs : dict
        Scalars describing the solve (terms, panels, tolerance, choices).
    section : Section or None
        The section solved (its particulars go into the Dataset attributes).
    potentials : object or None
        Route-specific contour potentials when asked for (the Frank route's
        :class:`sections.frank.ContourPotentials` pair), else None.
    coords : dict
        ``name -> values`` of the coordinates of diagnostic dims beyond
        omega and the dofs (e.g. Frank's ``symmetry_class``).
    """

    omega: np.ndarray
    dofs: tuple
    added_mass: np.ndarray
    damping: np.ndarray
    method: str
    rho: float
    g: float
    wave_amplitude_ratio: np.ndarray | None = None
    added_mass_infinite_frequency: np.ndarray | None = None
    diagnostics: dict = field(default_factory=dict)
    attrs: dict = field(default_factory=dict)
    section: Any = None
    potentials: Any = None
    coords: dict = field(default_factory=dict)

    def __post_init__(self):
        n, nd = np.shape(self.omega)[0], len(self.dofs)
        for name in ("added_mass", "damping"):
            shape = np.shape(getattr(self, name))
            if shape != (n, nd, nd):
                raise ValueError(f"SectionSolution: {name} has shape {shape}, expected {(n, nd, nd)} "
                                 f"(n_omega, n_dof, n_dof) for dofs {self.dofs}")

    def index(self, dof: str) -> int:
        """Position of ``dof`` in :attr:`dofs` (a ``KeyError`` naming the dofs solved otherwise)."""
        try:
            return self.dofs.index(dof)
        except ValueError:
            raise KeyError(f"SectionSolution: dof {dof!r} was not solved (dofs {self.dofs})") from None

    def coefficient(self, influenced: str, radiating: str | None = None):
        """``(added_mass, damping)`` over omega of one entry, e.g. ``coefficient("Heave")``."""
        i, j = self.index(influenced), self.index(radiating or influenced)
        return self.added_mass[:, i, j], self.damping[:, i, j]


__all__ = ["SectionSolution"]
