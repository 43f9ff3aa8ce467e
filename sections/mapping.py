"""Conformal mappings of the exterior of the unit circle onto ship sections.

docs/theory.md §2.1: with :math:`\\chi=i e^{\\alpha}e^{-i\\theta}` (:math:`\\alpha\\ge0`)
and the physical plane :math:`w=y+i\\,d` (:math:`d=-z` the depth),

.. math:: w=\\sum_{n=0}^{N}c_n\\,\\chi^{-(2n-1)},\\qquad c_n=M a_{2n-1},\\ a_{-1}=1.

On the body (:math:`\\alpha=0`, :math:`\\theta\\in[0,\\pi/2]` from keel to
starboard waterline)

.. math:: y(\\theta)=\\sum_n(-1)^{n+1}c_n\\sin((2n-1)\\theta),\\qquad
          d(\\theta)=\\sum_n(-1)^{n}c_n\\cos((2n-1)\\theta).

The Lewis form is the case :math:`N=2`. A :class:`ConformalMap` is the common
currency of :mod:`sections.lewis`, :mod:`sections.conformal` and
:mod:`sections.multipole`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .geometry import Section, SectionsInputError, real_array


@dataclass(frozen=True, eq=False)
class ConformalMap:
    """Symmetric N-term conformal mapping of a ship section.

    Parameters
    ----------
    coefficients : array_like, shape (N+1,)
        :math:`c_0=M, c_1=M a_1, \\dots, c_N=M a_{2N-1}` [m].
    info : dict, optional
        Provenance of the map (method, fit residual, clipping, ...), copied
        into the attributes of results computed on it.
    """

    coefficients: np.ndarray
    info: dict = field(default_factory=dict)

    def __post_init__(self):
        c = np.array(real_array(self.coefficients, "coefficients", "ConformalMap"), dtype=float).ravel()
        if c.size < 1 or not np.all(np.isfinite(c)) or c[0] <= 0:
            raise SectionsInputError(f"ConformalMap: coefficients must be finite with c_0 = M > 0, got {c}")
        c.setflags(write=False)
        object.__setattr__(self, "coefficients", c)

    # -------------------------------------------------------------- particulars
    @property
    def n_terms(self) -> int:
        """N, the number of coefficients beyond the scale (2 for Lewis)."""
        return self.coefficients.size - 1

    @property
    def scale(self) -> float:
        """Scale factor :math:`M=c_0` [m]."""
        return float(self.coefficients[0])

    @property
    def normalised_coefficients(self) -> np.ndarray:
        """:math:`a_{-1}=1, a_1, a_3, \\dots` (coefficients divided by M)."""
        return self.coefficients / self.coefficients[0]

    @property
    def half_breadth(self) -> float:
        """:math:`y_w=\\sum c_n` [m]."""
        return float(self.coefficients.sum())

    @property
    def draft(self) -> float:
        """:math:`T=\\sum(-1)^n c_n` [m]."""
        n = np.arange(self.coefficients.size)
        return float(((-1.0) ** n * self.coefficients).sum())

    @property
    def area(self) -> float:
        """Whole-section area :math:`A=\\frac{\\pi}{2}\\sum(1-2n)c_n^2` [m²]."""
        n = np.arange(self.coefficients.size)
        return float(0.5 * np.pi * ((1 - 2 * n) * self.coefficients**2).sum())

    @property
    def area_coefficient(self) -> float:
        """:math:`\\sigma=A/(2y_wT)`."""
        return self.area / (2.0 * self.half_breadth * self.draft)

    # -------------------------------------------------------------- geometry
    def contour(self, theta):
        """Body contour :math:`(y(\\theta), d(\\theta))` [m] at mapping angles ``theta`` [rad]."""
        theta = np.asarray(theta, dtype=float)
        n = np.arange(self.coefficients.size)
        p = (2 * n - 1)[:, None] * theta.ravel()[None, :]
        c = self.coefficients[:, None]
        y = ((-1.0) ** (n + 1))[:, None] * c * np.sin(p)
        d = ((-1.0) ** n)[:, None] * c * np.cos(p)
        return y.sum(0).reshape(theta.shape), d.sum(0).reshape(theta.shape)

    def contour_derivative(self, theta):
        """:math:`(dy/d\\theta, dd/d\\theta)` [m/rad] on the body."""
        theta = np.asarray(theta, dtype=float)
        n = np.arange(self.coefficients.size)
        k = (2 * n - 1)
        p = k[:, None] * theta.ravel()[None, :]
        c = self.coefficients[:, None]
        dy = ((-1.0) ** (n + 1) * k)[:, None] * c * np.cos(p)
        dd = -((-1.0) ** n * k)[:, None] * c * np.sin(p)
        return dy.sum(0).reshape(theta.shape), dd.sum(0).reshape(theta.shape)

    def max_root_modulus(self) -> float:
        """Largest :math:`|\\lambda|` among the roots of :math:`\\sum(2n-1)c_n\\lambda^{N-n}`.

        The map is one-to-one in the fluid iff this is :math:`\\le 1`
        (docs/theory.md §2.1, univalence test).
        """
        return self._max_root_modulus

    @cached_property
    def _max_root_modulus(self) -> float:
        # the map is immutable, so the roots are computed once
        if self.n_terms == 0:
            return 0.0
        n = np.arange(self.coefficients.size)
        poly = (2 * n - 1) * self.coefficients  # highest power first (n = 0 -> lambda^N)
        roots = np.roots(poly)
        return float(np.abs(roots).max()) if roots.size else 0.0

    def is_univalent(self, tolerance: float = 1e-9) -> bool:
        """True if every root of the univalence polynomial satisfies :math:`|\\lambda|\\le1+`tolerance."""
        return self.max_root_modulus() <= 1.0 + tolerance

    def to_section(self, n: int = 41):
        """The :class:`~sections.Section` traced at ``n`` equally spaced angles in [0, π/2]."""
        if int(n) != n or n < 3:
            raise SectionsInputError(f"to_section: n must be an integer >= 3, got {n!r}")
        theta = np.linspace(0.0, 0.5 * np.pi, int(n))
        y, d = self.contour(theta)
        y[0] = 0.0
        d[-1] = 0.0
        return Section(np.clip(y, 0.0, None), -d, name=self.info.get("method", "mapped") + " section")

    def __repr__(self):
        a = ", ".join(f"{v:.6g}" for v in self.normalised_coefficients[1:])
        return f"ConformalMap(M={self.scale:.6g} m, a=[{a}], info={self.info})"


__all__ = ["ConformalMap"]
