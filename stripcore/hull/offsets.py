"""Offsets on a common set of waterlines, and the section rebuilt from one station's half-breadths.

:class:`WaterlineOffsets` holds half-breadths :math:`y(x_s, z_k)` of the given
stations on common waterline heights; it interpolates new stations along x
(monotone cubic per waterline) for :meth:`stripcore.Hull.resample` and the
readers. Heights are above the baseline; sections come back in the axes of
:class:`sections.Section` (z relative to the still waterline).
"""
from __future__ import annotations

import numpy as np
from scipy.interpolate import PchipInterpolator

from sections import Section, ZeroAreaSectionError


class WaterlineOffsets:
    """Offsets on a common set of waterline heights: half-breadth :math:`y(x_s, z_k)`.

    This is the representation used to interpolate new stations between given
    ones: each waterline's half-breadth curve is interpolated along x with a
    monotone cubic (PCHIP, no overshoot), and a section is rebuilt from the
    interpolated half-breadths.

    Parameters
    ----------
    x : array_like, shape (n_s,)
        Station positions [m], midship axes, strictly increasing.
    z : array_like, shape (n_k,)
        Waterline heights above the baseline [m], strictly increasing. The
        lowest level may carry the flat-of-bottom half-width (the keel point
        ``(0, z[0])`` is added in front of it).
    y : array_like, shape (n_s, n_k)
        Half-breadths [m], >= 0.
    draft : float
        Height of the still waterline above the baseline [m].
    smooth : bool, default False
        Rebuild sections with a shape-preserving cubic through the offsets
        (``Section.resample(..., interpolation="pchip")``), which is closer to
        a faired hull than straight lines when the offsets are sparse (bilge).
    points : int, default 41
        Points per rebuilt section when ``smooth``.
    """

    def __init__(self, x, z, y, draft, *, smooth=False, points=41, name="hull"):
        self.x = np.asarray(x, dtype=float)
        self.z = np.asarray(z, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.draft = float(draft)
        self.smooth = bool(smooth)
        self.points = int(points)
        self.name = name
        if self.y.shape != (self.x.size, self.z.size):
            raise ValueError(f"WaterlineOffsets: y must have shape {(self.x.size, self.z.size)}, got {self.y.shape}")
        self._interp = PchipInterpolator(self.x, self.y, axis=0, extrapolate=False)

    @classmethod
    def from_sections_points(cls, x, points, draft, *, levels=60, name="hull"):
        """Build the grid from per-station point lists ``[(y, z), ...]`` (z above baseline).

        Each station's half-breadth is sampled at ``levels`` heights from the
        lowest keel to the waterline, clustered toward the bottom and the
        waterline; below a station's keel the half-breadth is zero; on a
        horizontal run (flat of bottom) the outer end counts.
        """
        zmin = min(float(np.min(p[1])) for p in points)
        t = np.linspace(0.0, 1.0, int(levels))
        zz = zmin + (draft - zmin) * 0.5 * (1.0 - np.cos(np.pi * t))
        Y = np.zeros((len(points), zz.size))
        for i, (py, pz) in enumerate(points):
            py = np.asarray(py, float)
            pz = np.asarray(pz, float)
            # collapse horizontal runs to their outer end
            uz, inv = np.unique(pz, return_inverse=True)
            uy = np.zeros_like(uz)
            np.maximum.at(uy, inv, py)
            yi = np.interp(zz, uz, uy, left=0.0, right=uy[-1])
            Y[i] = yi
        return cls(x, zz, Y, draft, name=name)

    def section(self, x: float, name=None):
        """Section at ``x`` [m] (None if it has no immersed area: a hull end)."""
        yk = self._interp(x)
        if np.any(~np.isfinite(yk)):
            raise ValueError(f"WaterlineOffsets.section: x = {x} m lies outside the offsets "
                             f"[{self.x[0]}, {self.x[-1]}] m")
        return _section_from_levels(np.clip(yk, 0.0, None), self.z, self.draft, name=name,
                                    smooth=self.smooth, points=self.points)

    def sections(self, xs):
        """Sections at the positions ``xs`` (list; None for zero-area ends)."""
        return [self.section(float(v), name=f"x={v:.4g} m") for v in xs]


def _section_from_levels(yk, zk, draft, *, name=None, smooth=False, points=41):
    """Section from half-breadths ``yk`` at heights ``zk`` above the baseline."""
    yk = np.asarray(yk, float).copy()
    zk = np.asarray(zk, float)
    yk[yk <= 1e-9 * max(yk.max(initial=0.0), 1e-300)] = 0.0      # round-off of the interpolation
    pos = np.nonzero((yk > 0) & (zk < draft))[0]
    if pos.size:
        # interpolated levels may touch the centreline between a bulb and the hull above it: keep a thin neck
        inner = (np.arange(yk.size) > pos[0]) & (yk <= 0)
        yk[inner] = 1e-4 * yk.max()
    if yk[0] > 0.0:
        py = np.concatenate([[0.0], yk])
        pz = np.concatenate([[zk[0]], zk])
    else:
        py, pz = yk, zk
    # drop points that repeat their predecessor (e.g. zero half-breadths above the keel are kept once)
    keep = np.ones(py.size, bool)
    keep[1:] = (np.abs(np.diff(py)) > 0) | (np.abs(np.diff(pz)) > 0)
    py, pz = py[keep], pz[keep]
    # a station whose half-breadth is zero at the waterline but not below has no surface-piercing section
    try:
        sec = Section.from_offsets(py, pz, waterline=draft, name=name)
    except ZeroAreaSectionError:
        return None
    if smooth and sec.n_points >= 3:
        try:
            sec = sec.resample(points, interpolation="pchip", waterline_clustering=0.0, bilge_clustering=1.0)
        except ZeroAreaSectionError:
            return None
    return sec


__all__ = ["WaterlineOffsets"]
