"""Half-section geometry: offsets, validation, particulars, factory shapes.

A :class:`Section` is the immersed starboard (or port, it is symmetric) half
of a ship cross-section, given as offsets ``(y, z)`` ordered from the keel on
the centreline to the still waterline:

* ``y >= 0`` is the half-breadth, ``z <= 0`` the height (negative below the
  still waterline ``z = 0``), in metres;
* the first point lies on the centreline (``y[0] = 0``), the last on the
  waterline (``z[-1] = 0``);
* the depth ``z`` never decreases along the contour (the keel is the lowest
  point; sections whose lowest point lies off the centreline, e.g. twin-skeg
  sterns, are not supported), and the contour does not cross itself.

Symbols (docs/theory.md §0): waterline half-breadth :math:`y_w`, beam
:math:`B=2y_w`, draught :math:`T`, area :math:`A`, area coefficient
:math:`\\sigma=A/(BT)`, :math:`H_0=y_w/T`.
"""
from __future__ import annotations

import numpy as np


class SectionsInputError(ValueError):
    """An argument of a ``sections`` function that breaks its rule (a frequency, a density, a count,
    a method or option name); the message names the function, the argument, the value and the rule.
    The base of every input error of the package."""


class InvalidSectionError(SectionsInputError):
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


def _pchip_slopes(h, m):
    """Fritsch–Butland node derivatives of a PCHIP (the rule of scipy's PchipInterpolator).

    ``h`` interval widths, ``m`` secant slopes (n-1 each); returns n derivatives.
    """
    n = m.size + 1
    d = np.zeros(n)
    if n == 2:
        d[:] = m[0]
        return d
    w1 = 2.0 * h[1:] + h[:-1]
    w2 = h[1:] + 2.0 * h[:-1]
    same = (np.sign(m[1:]) * np.sign(m[:-1]) > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = (w1 / m[:-1] + w2 / m[1:]) / (w1 + w2)
        d[1:-1] = np.where(same, 1.0 / inv, 0.0)

    def edge(h0, h1, m0, m1):
        e = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
        if np.sign(e) != np.sign(m0):
            return 0.0
        if np.sign(m0) != np.sign(m1) and abs(e) > abs(3.0 * m0):
            return 3.0 * m0
        return e

    d[0] = edge(h[0], h[1], m[0], m[1])
    d[-1] = edge(h[-1], h[-2], m[-1], m[-2])
    return d


def pchip(x, ys, xi):
    """Piecewise cubic Hermite interpolation, shape preserving (Fritsch & Carlson 1980).

    The same interpolant as :class:`scipy.interpolate.PchipInterpolator`
    (Fritsch–Butland derivatives, non-overshooting one-sided end rule; a test
    holds the two to 1e-13), for several ordinates on one abscissa. Written
    out because scipy's interpolator object costs about twice as much per call
    and every section is resampled at least twice per hull run (hull build,
    Frank's dense contour): 4 % of the warm standard case (docs/benchmarks.md).

    Parameters
    ----------
    x : ndarray, shape (n,)
        Strictly increasing abscissae (n >= 2).
    ys : sequence of ndarray, shape (n,)
        Ordinates to interpolate.
    xi : ndarray
        Evaluation points, within ``[x[0], x[-1]]``.

    Returns
    -------
    list of ndarray
        The interpolated ordinates, one per entry of ``ys``.
    """
    x = np.asarray(x, float)
    xi = np.asarray(xi, float)
    h = np.diff(x)
    k = np.clip(np.searchsorted(x, xi, side="right") - 1, 0, x.size - 2)
    t = (xi - x[k]) / h[k]
    t2 = t * t
    t3 = t2 * t
    h00 = 2.0 * t3 - 3.0 * t2 + 1.0
    h10 = t3 - 2.0 * t2 + t
    h01 = -2.0 * t3 + 3.0 * t2
    h11 = t3 - t2
    out = []
    for y in ys:
        y = np.asarray(y, float)
        d = _pchip_slopes(h, np.diff(y) / h)
        out.append(h00 * y[k] + h10 * h[k] * d[k] + h01 * y[k + 1] + h11 * h[k] * d[k + 1])
    return out


#: Relative tolerance (of the section size) for "on the centreline", "on the waterline".
GEOMETRY_RTOL = 1e-9


def _segments_intersect(p, q):
    """Boolean matrix: segment i of polyline p/q intersects segment j (non-adjacent)."""
    a = p[:-1][:, None, :]
    b = p[1:][:, None, :]
    c = q[:-1][None, :, :]
    d = q[1:][None, :, :]

    def orient(o, s, t):
        return (s[..., 0] - o[..., 0]) * (t[..., 1] - o[..., 1]) - (s[..., 1] - o[..., 1]) * (
            t[..., 0] - o[..., 0]
        )

    # orientations within round-off of zero count as zero: collinear points
    # (a straight side) must not be read as crossings
    scale = max(np.abs(p).max(), np.abs(q).max(), 1e-300)
    eps = 1e-12 * scale * scale

    def sign(v):
        return np.where(np.abs(v) <= eps, 0.0, np.sign(v))

    d1 = sign(orient(c, d, a))
    d2 = sign(orient(c, d, b))
    d3 = sign(orient(a, b, c))
    d4 = sign(orient(a, b, d))
    return ((d1 * d2) < 0) & ((d3 * d4) < 0)


#: Offsets beyond which :meth:`Section.resample` bins the turning angles before smoothing them.
_DENSE_TURNS = 4000


def polyline_distance(py, pd, yk, dk):
    """Distance [m] of every point ``(py, pd)`` from the polyline through ``(yk, dk)``.

    Each point is projected onto every segment (clamped to its ends) and the
    smallest distance is kept; O(points x segments) time, in blocks of points
    so that the work arrays stay below about 100 MB however dense the offsets.
    """
    py, pd = np.asarray(py, float), np.asarray(pd, float)
    yk, dk = np.asarray(yk, float), np.asarray(dk, float)
    ay, ad = yk[:-1], dk[:-1]
    ey, ed = np.diff(yk), np.diff(dk)
    len2 = np.maximum(ey * ey + ed * ed, 1e-300)
    out = np.empty(py.size)
    block = max(1, 2_000_000 // max(ay.size, 1))
    for lo in range(0, py.size, block):
        by, bd = py[lo:lo + block, None], pd[lo:lo + block, None]
        t = ((by - ay) * ey + (bd - ad) * ed) / len2
        t = np.clip(t, 0.0, 1.0)
        qy = ay + t * ey - by
        qd = ad + t * ed - bd
        out[lo:lo + block] = np.sqrt((qy * qy + qd * qd).min(axis=1))
    return out


class Section:
    """Immersed half-section of a ship, from offsets.

    Parameters
    ----------
    y : array_like
        Half-breadths [m], ``y >= 0``, from the keel (``y[0] = 0``) to the
        waterline.
    z : array_like
        Heights [m] relative to the still waterline, ``z <= 0``, non-decreasing,
        ending at ``z[-1] = 0``.
    name : str, optional
        Label used in error messages and ``repr`` (e.g. ``"station 3"``).

    Raises
    ------
    InvalidSectionError
        (a ``ValueError``) naming the rule broken and the point index: arrays of
        different shape, fewer than 2 points, NaN/inf, negative half-breadth,
        point above the waterline, contour not starting on the centreline or not
        ending on the waterline, repeated point, depth not monotonic, contour
        touching the centreline between its ends, self-intersection.
    ZeroAreaSectionError
        If the immersed area is zero (a hull end); a subclass of the above.

    Examples
    --------
    >>> sec = Section([0.0, 1.0, 1.0], [-1.0, -1.0, 0.0])
    >>> round(sec.area_coefficient, 6)
    1.0
    """

    def __init__(self, y, z, *, name: str | None = None):
        self.name = name
        y, z = _offset_arrays(y, z, f"section offsets{self._label()}")
        y, z = np.array(y, dtype=float), np.array(z, dtype=float)
        self._validate(y, z)
        y[0] = 0.0
        z[-1] = 0.0
        y.setflags(write=False)
        z.setflags(write=False)
        self._y = y
        self._z = z
        if self.area <= GEOMETRY_RTOL * self._scale**2:
            raise ZeroAreaSectionError(
                f"section offsets{self._label()}: immersed area is zero "
                f"(treat this station as a hull end) [rule: zero-area]",
                "zero-area",
                None,
            )

    # ------------------------------------------------------------------ validation
    def _label(self):
        return f" of {self.name}" if self.name else ""

    def _validate(self, y, z):
        label = self._label()

        def fail(rule, message, index=None):
            where = f" (point {index})" if index is not None else ""
            raise InvalidSectionError(
                f"section offsets{label}: {message}{where} [rule: {rule}]", rule, index
            )

        if y.ndim != 1 or z.ndim != 1 or y.shape != z.shape:
            fail("shape", f"y and z must be 1-D arrays of equal length, got shapes {y.shape} and {z.shape}")
        if y.size < 2:
            fail("too-few-points", f"at least 2 points are needed, got {y.size}")
        bad = ~(np.isfinite(y) & np.isfinite(z))
        if bad.any():
            i = int(np.argmax(bad))
            fail("not-finite", f"y or z is NaN or infinite (y={y[i]}, z={z[i]})", i)
        scale = max(np.abs(y).max(), np.abs(z).max())
        self._scale = scale
        if scale == 0.0:
            raise ZeroAreaSectionError(
                f"section offsets{label}: all points are at the origin [rule: zero-area]", "zero-area"
            )
        tol = GEOMETRY_RTOL * scale
        neg = y < -tol
        if neg.any():
            i = int(np.argmax(neg))
            fail("negative-half-breadth", f"half-breadth y={y[i]:g} is negative", i)
        above = z > tol
        if above.any():
            i = int(np.argmax(above))
            fail("above-waterline", f"z={z[i]:g} lies above the still waterline z=0 "
                 "(cut the offsets at the waterline, e.g. Section.from_offsets)", i)
        if abs(y[0]) > tol:
            fail("open-at-centreline", f"the first (keel) point must lie on the centreline, y[0]={y[0]:g}", 0)
        if abs(z[-1]) > tol:
            fail("open-at-waterline", f"the last point must lie on the waterline, z[-1]={z[-1]:g}", y.size - 1)
        step = np.hypot(np.diff(y), np.diff(z))
        rep = step <= tol
        if rep.any():
            i = int(np.argmax(rep)) + 1
            fail("repeated-point", "point repeats its predecessor", i)
        down = np.diff(z) < -tol
        if down.any():
            i = int(np.argmax(down)) + 1
            fail("non-monotonic-depth", f"z={z[i]:g} is below the previous point z={z[i-1]:g}; "
                 "offsets must run from the keel up to the waterline", i)
        if y.size > 2:
            touch = np.abs(y[1:-1]) <= tol
            if touch.any():
                i = int(np.argmax(touch)) + 1
                fail("touches-centreline", "contour returns to the centreline between keel and "
                     "waterline (two bodies, or leading zero offsets not removed)", i)
        if abs(y[-1]) <= tol and y.size > 2:
            fail("zero-waterline-breadth", "waterline half-breadth is zero but the section has points "
                 "off the centreline (a submerged body is not a surface-piercing section)", y.size - 1)
        # With z non-decreasing (checked above) two non-adjacent segments can
        # only meet at a depth shared by a horizontal run between them, and
        # then only if the run turns back on itself (a vertex of segment i at
        # depth z0 is the run's first point; segment j reaches z0 only at the
        # run's last point). So "no backtracking along horizontal runs" is the
        # whole self-intersection test here: linear in the number of points.
        flat = np.abs(np.diff(z)) <= tol
        dy_steps = np.diff(y)
        back = flat[:-1] & flat[1:] & (dy_steps[:-1] * dy_steps[1:] < 0)
        if back.any():
            i = int(np.argmax(back)) + 2
            fail("self-intersecting", "contour turns back on itself along a horizontal run", i)

    # ------------------------------------------------------------------ data
    @property
    def y(self) -> np.ndarray:
        """Half-breadths [m], keel to waterline (read-only)."""
        return self._y

    @property
    def z(self) -> np.ndarray:
        """Heights [m] relative to the waterline, ``<= 0`` (read-only)."""
        return self._z

    @property
    def depth(self) -> np.ndarray:
        """Depths :math:`d=-z` [m] (docs/theory.md §0), keel to waterline."""
        return -self._z

    @property
    def n_points(self) -> int:
        """Number of offset points."""
        return self._y.size

    @property
    def half_breadth(self) -> float:
        """Waterline half-breadth :math:`y_w` [m]."""
        return float(self._y[-1])

    @property
    def beam(self) -> float:
        """Waterline beam :math:`B=2y_w` [m]."""
        return 2.0 * self.half_breadth

    @property
    def max_half_breadth(self) -> float:
        """Largest half-breadth anywhere on the contour [m] (> y_w for bulbs, tumblehome)."""
        return float(self._y.max())

    @property
    def draft(self) -> float:
        """Draught :math:`T=-z_{\\min}` [m]."""
        return float(-self._z.min())

    @property
    def area(self) -> float:
        """Immersed area of the whole (two-sided) section :math:`A=2\\int y\\,dz` [m²]."""
        y, z = self._y, self._z
        return float(np.sum((y[1:] + y[:-1]) * np.diff(z)))

    @property
    def area_coefficient(self) -> float:
        """Sectional area coefficient :math:`\\sigma=A/(BT)` [-]."""
        return self.area / (self.beam * self.draft)

    @property
    def half_breadth_draft_ratio(self) -> float:
        """:math:`H_0=y_w/T` [-]."""
        return self.half_breadth / self.draft

    @property
    def centroid_depth(self) -> float:
        """Depth of the centroid of the immersed area below the waterline [m] (positive).

        This is :math:`T-\\overline{KB}` of the section.
        """
        y, z = self._y, self._z
        # polygon: contour, then back along the waterline to the origin
        py = np.append(y, 0.0)
        pz = np.append(z, 0.0)
        cross = py[:-1] * pz[1:] - py[1:] * pz[:-1]
        a2 = cross.sum()  # twice the signed half-area
        cz = ((pz[:-1] + pz[1:]) * cross).sum() / (3.0 * a2)
        return float(-cz)

    @property
    def arc_length(self) -> float:
        """Length of the half-contour [m]."""
        return float(np.hypot(np.diff(self._y), np.diff(self._z)).sum())

    def __repr__(self):
        label = f" {self.name!r}" if self.name else ""
        return (f"Section{label}(B={self.beam:.4g} m, T={self.draft:.4g} m, "
                f"sigma={self.area_coefficient:.4f}, points={self.n_points})")

    def __eq__(self, other):
        if not isinstance(other, Section):
            return NotImplemented
        return np.array_equal(self._y, other._y) and np.array_equal(self._z, other._z)

    __hash__ = None

    # ------------------------------------------------------------------ resampling
    def corner_indices(self, angle: float = np.radians(25.0)) -> np.ndarray:
        """Indices of interior offsets where the contour turns by more than ``angle`` [rad]."""
        dy, dz = np.diff(self._y), np.diff(self._z)
        heading = np.arctan2(dz, dy)
        turn = np.abs(np.angle(np.exp(1j * np.diff(heading))))
        return np.nonzero(turn > angle)[0] + 1

    def resample(self, n_points: int, *, waterline_clustering: float = 1.0,
                 bilge_clustering: float = 1.0, interpolation: str = "linear",
                 corner_angle: float = np.radians(25.0)) -> "Section":
        """Redistribute the offsets by arc length, clustered toward waterline and bilge.

        The point density along the contour is

        .. math:: \\rho(s) \\propto 1 + c_b\\,\\frac{L}{\\pi/2}\\,\\tilde\\kappa(s)
                  + c_w\\,\\frac{1}{0.15}\\,e^{-(L-s)/(0.15L)},

        where :math:`L` is the arc length, :math:`\\tilde\\kappa` the curvature
        of the contour smoothed over :math:`L/12` (it integrates to the total
        turning angle, :math:`\\pi/2` for a ship-like section) and :math:`s` the
        arc length from the keel. Corners (turning more than ``corner_angle``)
        are kept as points exactly, so chines and square bilges stay sharp.

        Parameters
        ----------
        n_points : int
            Number of points of the new section (>= 2).
        waterline_clustering : float, default 1.0
            :math:`c_w`; 0 gives no extra points near the waterline.
        bilge_clustering : float, default 1.0
            :math:`c_b`; 0 ignores the curvature.
        interpolation : {"linear", "pchip"}
            ``"linear"`` keeps the new points on the given polyline (exact for
            polygonal sections); ``"pchip"`` passes a shape-preserving cubic
            through the offsets (between corners), better for sparse offsets
            of a smooth hull.
        corner_angle : float
            Turning angle [rad] above which an offset is treated as a corner.

        Returns
        -------
        Section
        """
        n_points = count(n_points, "n_points", 2, "resample")
        if interpolation not in ("linear", "pchip"):
            raise SectionsInputError(f"resample: interpolation must be 'linear' or 'pchip', got {interpolation!r}")
        if waterline_clustering < 0 or bilge_clustering < 0:
            raise SectionsInputError("resample: clustering factors must be >= 0")
        n_points = int(n_points)
        y, z = self._y, self._z
        seg = np.hypot(np.diff(y), np.diff(z))
        s = np.concatenate([[0.0], np.cumsum(seg)])
        total = s[-1]
        corners = self.corner_indices(corner_angle)

        # curvature density from the turning angles at the offsets
        heading = np.unwrap(np.arctan2(np.diff(z), np.diff(y)))
        turn = np.abs(np.diff(heading))
        grid = np.linspace(0.0, total, 2001)
        width = total / 12.0
        kappa = np.zeros_like(grid)
        if bilge_clustering != 0.0 and turn.size:
            at = s[1:-1]
            if turn.size > _DENSE_TURNS:
                # densely digitised offsets: the turning angles summed into _DENSE_TURNS bins of width
                # L / _DENSE_TURNS first (L/12 / bin = 333: the smoothing changes by ~1e-5 of itself),
                # so that the work is bounded (a CAD export of 42,000 points would need 0.7 GB here)
                edges = np.linspace(0.0, total, _DENSE_TURNS + 1)
                turn = np.bincount(np.clip(np.searchsorted(edges, at, side="right") - 1, 0, _DENSE_TURNS - 1),
                                   weights=turn, minlength=_DENSE_TURNS)
                at = 0.5 * (edges[1:] + edges[:-1])
            # one Gaussian per offset, summed in offset order (the sum over axis 0 runs row by row)
            kappa = (turn[:, None] * np.exp(-0.5 * ((grid[None, :] - at[:, None]) / width) ** 2)
                     / (width * np.sqrt(2 * np.pi))).sum(axis=0)
        density = (1.0 + bilge_clustering * total / (np.pi / 2) * kappa
                   + waterline_clustering / 0.15 * np.exp(-(total - grid) / (0.15 * total)))
        cdf = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * np.diff(grid))])
        targets = np.interp(np.linspace(0.0, cdf[-1], n_points), cdf, grid)
        # snap the nearest new node to every corner
        for ci in corners:
            j = int(np.argmin(np.abs(targets[1:-1] - s[ci]))) + 1
            targets[j] = s[ci]
        targets = np.unique(targets)

        if interpolation == "linear" or y.size < 3:
            ny = np.interp(targets, s, y)
            nz = np.interp(targets, s, z)
        else:
            breaks = np.concatenate([[0], corners, [y.size - 1]])
            ny = np.empty_like(targets)
            nz = np.empty_like(targets)
            for a, b in zip(breaks[:-1], breaks[1:]):
                mask = (targets >= s[a]) & (targets <= s[b])
                if b - a >= 2:
                    ny[mask], nz[mask] = pchip(s[a:b + 1], (y[a:b + 1], z[a:b + 1]), targets[mask])
                else:
                    ny[mask] = np.interp(targets[mask], s[a:b + 1], y[a:b + 1])
                    nz[mask] = np.interp(targets[mask], s[a:b + 1], z[a:b + 1])
            nz = np.maximum.accumulate(nz)
        ny[0] = 0.0
        nz[-1] = 0.0
        return Section(np.clip(ny, 0.0, None), np.minimum(nz, 0.0), name=self.name)

    # ------------------------------------------------------------------ factories
    @classmethod
    def from_offsets(cls, y, z, *, waterline: float = 0.0, name: str | None = None) -> "Section":
        """Build a section from offsets that may extend above the waterline.

        Leading points on the centreline (profile below a cut-up stern) are
        dropped except the last; offsets whose first point lies off the
        centreline (a flat of bottom given by its half-width, as in Todd's
        Series 60 tables) get a keel point ``(0, z[0])`` prepended; the contour
        is cut at ``z = waterline`` (the cut point is interpolated) and ``z``
        is shifted so that the waterline becomes ``z = 0``.

        Parameters
        ----------
        y, z : array_like
            Half-breadths and heights (any vertical datum, e.g. above the
            baseline), keel first, ``z`` non-decreasing.
        waterline : float
            Height of the still waterline in the same datum as ``z``.
        name : str, optional

        Raises
        ------
        InvalidSectionError, ZeroAreaSectionError
            As :class:`Section` (indices refer to the trimmed offsets).
        """
        where = f"section offsets{' of ' + name if name else ''}"
        y, z = _offset_arrays(y, z, where)
        try:
            z = z - real_scalar(waterline, "waterline", where)
        except ValueError as err:
            raise InvalidSectionError(f"{err} [rule: not-a-number]", "not-a-number") from None
        if y.shape != z.shape or y.ndim != 1:
            raise InvalidSectionError("section offsets: y and z must be 1-D arrays of equal length "
                                      "[rule: shape]", "shape")
        if not (np.all(np.isfinite(y)) and np.all(np.isfinite(z))):
            i = int(np.argmax(~(np.isfinite(y) & np.isfinite(z))))
            raise InvalidSectionError(f"section offsets{' of ' + name if name else ''}: NaN or infinite "
                                      f"value (point {i}) [rule: not-finite]", "not-finite", i)
        scale = max(np.abs(y).max(initial=0.0), np.abs(z).max(initial=0.0), 1e-300)
        tol = GEOMETRY_RTOL * scale
        # cut at the waterline
        above = np.nonzero(z > tol)[0]
        if above.size:
            k = above[0]
            if k == 0:
                raise ZeroAreaSectionError(f"section offsets{' of ' + name if name else ''}: the keel is "
                                           "above the waterline [rule: zero-area]", "zero-area", 0)
            t = (0.0 - z[k - 1]) / (z[k] - z[k - 1])
            yk = y[k - 1] + t * (y[k] - y[k - 1])
            y = np.append(y[:k], yk)
            z = np.append(z[:k], 0.0)
            if abs(y[-2] - y[-1]) <= tol and abs(z[-2]) <= tol:
                y, z = y[:-1], z[:-1]
        # drop leading centreline points but the last
        on_cl = np.abs(y) <= tol
        if on_cl.all():
            raise ZeroAreaSectionError(f"section offsets{' of ' + name if name else ''}: all points on the "
                                       "centreline [rule: zero-area]", "zero-area")
        first_off = int(np.argmax(~on_cl))
        if first_off == 0:
            # offsets that start at the bottom off the centreline (flat of bottom,
            # as in Todd's tables): close the contour with a flat keel
            return cls(np.append(0.0, y), np.append(z[0], z), name=name)
        return cls(y[first_off - 1:], z[first_off - 1:], name=name)

    @classmethod
    def semicircle(cls, radius: float, n: int = 33) -> "Section":
        """Half of a circle of ``radius`` [m] centred on the waterline.

        ``n`` points equally spaced in angle from the keel to the waterline.
        """
        _positive("Section.semicircle: radius", radius)
        _count("n", n, 3)
        theta = np.linspace(0.0, np.pi / 2, int(n))
        y = radius * np.sin(theta)
        z = -radius * np.cos(theta)
        return cls(y, z, name="semicircle")

    @classmethod
    def rectangle(cls, beam: float, draft: float, n: int = 41, bilge_radius: float = 0.0) -> "Section":
        """Rectangular section, optionally with a circular bilge of ``bilge_radius`` [m].

        Points are equally spaced by arc length; the corner (square bilge), or
        the tangent points of the bilge arc, are points of the section.
        """
        _positive("Section.rectangle: beam", beam)
        _positive("Section.rectangle: draft", draft)
        _count("n", n, 3)
        half = beam / 2.0
        r = float(bilge_radius)
        if r < 0 or r > min(half, draft):
            raise SectionsInputError(f"rectangle: bilge_radius must be in [0, min(B/2, T)] = [0, {min(half, draft)}], got {r}")
        lengths = np.array([half - r, 0.5 * np.pi * r, draft - r])
        breaks = np.concatenate([[0.0], np.cumsum(lengths)])
        s = np.linspace(0.0, breaks[-1], int(n))
        s = np.unique(np.concatenate([s, breaks[1:-1]]))

        y = np.empty_like(s)
        z = np.empty_like(s)
        bottom = s <= breaks[1]
        y[bottom], z[bottom] = s[bottom], -draft
        arc = (s > breaks[1]) & (s < breaks[2])
        if r > 0:
            phi = (s[arc] - breaks[1]) / r
            y[arc] = half - r + r * np.sin(phi)
            z[arc] = -draft + r - r * np.cos(phi)
        side = s >= breaks[2]
        y[side], z[side] = half, -draft + r + (s[side] - breaks[2])
        keep = np.concatenate([[True], np.hypot(np.diff(y), np.diff(z)) > 1e-12 * (half + draft)])
        return cls(y[keep], z[keep], name="rectangle")

    @classmethod
    def wedge(cls, beam: float, draft: float, n: int = 21) -> "Section":
        """Triangular (V) section: a straight side from the keel to the waterline."""
        _positive("Section.wedge: beam", beam)
        _positive("Section.wedge: draft", draft)
        _count("n", n, 2)
        t = np.linspace(0.0, 1.0, int(n))
        return cls(0.5 * beam * t, -draft * (1.0 - t), name="wedge")

    @classmethod
    def from_mapping(cls, mapping, n: int = 41) -> "Section":
        """Section traced by a conformal mapping at ``n`` equally spaced angles."""
        return mapping.to_section(n)


def _short(value, width=80):
    text = repr(value)
    return text if len(text) <= width else text[:width - 3] + "..."


def real_array(value, name, caller):
    """``value`` as a float ndarray, or a one-line ``ValueError`` ``"<caller>: <name> must be ..."``.

    Strings, None, complex numbers, ragged lists and other objects numpy cannot read as real
    numbers are refused here, before any numerics (no numpy message in the user's face).
    """
    if value is None or isinstance(value, (str, bytes)):
        raise SectionsInputError(f"{caller}: {name} must be a number or an array of real numbers, got {_short(value)}")
    try:
        arr = np.asarray(value)
        if arr.dtype.kind == "b":
            raise TypeError
        if arr.dtype.kind == "c" or arr.dtype.kind not in "iuf":
            if arr.dtype.kind == "c":
                raise TypeError
            arr = arr.astype(float)
        return np.asarray(arr, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise SectionsInputError(f"{caller}: {name} must be a number or an array of real numbers, got "
                         f"{_short(value)}") from None


def _offset_arrays(y, z, where):
    """``y``, ``z`` as float arrays, or an InvalidSectionError (rule ``not-a-number``) naming ``where``."""
    try:
        return real_array(y, "y", where), real_array(z, "z", where)
    except ValueError as err:
        raise InvalidSectionError(f"{err} [rule: not-a-number]", "not-a-number") from None


def real_scalar(value, name, caller):
    """``value`` as a float (a real number, not a bool, array or string), or a one-line ``ValueError``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise SectionsInputError(f"{caller}: {name} must be a real number, got {_short(value)}")
    return float(value)


def count(value, name, minimum, caller=None):
    """``value`` as an int >= ``minimum`` (an integer or an integral float), or a one-line ``ValueError``."""
    prefix = f"{caller}: " if caller else ""
    ok = not isinstance(value, (bool, np.bool_)) and isinstance(value, (int, float, np.integer, np.floating))
    if ok:
        ok = bool(np.isfinite(value)) and float(value) == int(value) and value >= minimum
    if not ok:
        raise SectionsInputError(f"{prefix}{name} must be an integer >= {minimum}, got {_short(value)}")
    return int(value)


def _positive(name, value):
    ok = not isinstance(value, (bool, np.bool_)) and isinstance(value, (int, float, np.integer, np.floating))
    if not (ok and np.isfinite(value) and value > 0):
        raise SectionsInputError(f"{name} must be a positive finite number, got {_short(value)}")


def _count(name, value, minimum):
    count(value, name, minimum)


__all__ = ["Section", "GEOMETRY_RTOL", "polyline_distance", "InvalidSectionError", "ZeroAreaSectionError",
           "real_array", "real_scalar", "count"]
