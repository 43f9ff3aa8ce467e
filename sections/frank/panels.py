"""Panelling of a half-section for the Frank method: node density, corners, the interior lid.

Smooth offsets are interpolated with PCHIP between corners (:meth:`Section.resample`), polygonal
ones stay polygonal (:func:`_dense_contour`); the nodes follow an N-independent arc-length density
clustered toward the waterline, the bilge (curvature) and the corners (chines), with every corner a
node (:func:`_node_arclengths`). Because the density does not depend on N, the panellings for N and
2N sample one smooth map and the error expands cleanly in powers of 1/N (the snapping of
:meth:`Section.resample` to corners does not have this property, so it is not used for the final
nodes). The interior lid (docs/theory.md §4.8) starts at the waterline corner with a panel no wider
than the adjacent body panel and grows geometrically (ratio :data:`LID_GROWTH`) toward the
centreline, up to four times the mean body panel length (:func:`_lid_nodes`).

:class:`Panelling` holds the panels and everything about them that does not depend on the
frequency (the Rankine parts, the logarithms of the Green-function arguments, branch sides and
panel splits), computed once per panelling.
"""
from __future__ import annotations

import math

import numpy as np

from ..errors import FrankInputError, InvalidSectionError
from ..geometry import Section, count
from ._kernel import _rankine

#: Growth ratio of the lid panels away from the waterline corner.
LID_GROWTH = 2.0


class Panelling:
    """Panels of a half-section and its interior lid, with the frequency-independent parts.

    Build with :func:`panelling`. All points are complex ``y + i z`` [m].

    Attributes
    ----------
    section : Section
        The resampled half-section whose polygon is panelled.
    n_body, n_lid : int
        Body panels (starboard half) and lid panels (starboard half of the lid).
    nodes : ndarray of complex, shape (n_body + n_lid + 1,)
        Body nodes keel -> waterline, then lid nodes waterline -> centreline
        (the waterline node is shared).
    midpoints, normals, lengths : ndarray, shape (n_body + n_lid,)
        Collocation points, unit normals (into the fluid for body panels,
        up for lid panels) :math:`n_y+in_z`, and lengths [m].
    """

    def __init__(self, section, nodes, n_body, n_lid):
        self.section = section
        self.n_body = int(n_body)
        self.n_lid = int(n_lid)
        self.nodes = np.ascontiguousarray(nodes, dtype=np.complex128)
        n_pan = self.n_body + self.n_lid
        self.ka = np.arange(n_pan, dtype=np.int64)
        self.kb = self.ka + 1
        pa = self.nodes[self.ka]
        pb = self.nodes[self.kb]
        self.lengths = np.abs(pb - pa)
        self.directions = (pb - pa) / self.lengths
        self.midpoints = 0.5 * (pa + pb)
        normals = -1j * self.directions       # fluid on the right of the keel->waterline traverse
        normals[self.n_body:] = 1j
        self.normals = normals
        # snap lid points exactly onto z = 0 and the keel node onto y = 0
        self.midpoints[self.n_body:] = self.midpoints[self.n_body:].real + 0j
        self._precompute()

    # ------------------------------------------------------------------ frequency-independent parts
    def _precompute(self):
        nb, nl = self.n_body, self.n_lid
        nodes = self.nodes
        mirror_nodes = -nodes.conjugate()
        all_nodes = np.concatenate([nodes, mirror_nodes])
        self.all_nodes = np.ascontiguousarray(all_nodes)
        n_nodes = nodes.size
        # panel end indices into all_nodes for m = 0 (starboard) and m = 1 (mirror)
        self.pa_idx = np.stack([self.ka, self.ka + n_nodes])
        self.pb_idx = np.stack([self.kb, self.kb + n_nodes])
        e = self.directions
        self.dirs = np.ascontiguousarray(np.stack([e, -e.conjugate()]))
        pf = self.midpoints
        X = pf.real[:, None] - all_nodes.real[None, :]
        # A node at the field point's abscissa up to round-off (a wall, a vertical panel) is on the
        # cut of ln u and E1: snap it there, so that it takes the exact one-sided values instead of
        # a branch chosen by the sign of a round-off error (and a vertical panel is not split).
        X[np.abs(X) <= _CUT_SNAP * np.abs(all_nodes).max()] = 0.0
        W = np.empty(X.shape, dtype=np.complex128)
        W.real = pf.imag[:, None] + all_nodes.imag[None, :]
        W.imag = 0.0 - X                         # 0.0 - 0.0 = +0.0 on the cut: its upper side
        on_cut = X == 0.0
        with np.errstate(divide="ignore"):
            LW = np.log(W)
        self.W = np.ascontiguousarray(W)
        self.LW = np.ascontiguousarray(LW)
        self.on_cut = np.ascontiguousarray(on_cut)
        side, splits = _sides_and_splits(pf, all_nodes, self.pa_idx, self.pb_idx, X)
        self.side = side
        self.splits = splits
        self.RP, self.RD = _rankine(pf, self.normals, all_nodes, self.pa_idx, self.pb_idx, nb, nl)

    # ------------------------------------------------------------------ convenience
    @property
    def n_panels(self) -> int:
        """Body plus lid panels on the starboard half."""
        return self.n_body + self.n_lid

    def body_arrays(self):
        """Body-panel midpoints, normals, lengths, and :math:`n_2,n_3,n_4` (shape (3, n_body))."""
        nb = self.n_body
        pm, nc, L = self.midpoints[:nb], self.normals[:nb], self.lengths[:nb]
        n2 = nc.real
        n3 = nc.imag
        n4 = pm.real * n3 - pm.imag * n2
        return pm, nc, L, np.stack([n2, n3, n4])


def _sides_and_splits(pf, all_nodes, pa_idx, pb_idx, X):
    """Side of every (field point, panel) pair (+1: X > 0, -1: X < 0, 0: the panel straddles the
    field point's abscissa) and the split points of the straddling panels, in (i, m, j) order.
    ``X`` (field point, node): the snapped abscissa differences of :meth:`Panelling._precompute`."""
    n_f = pf.size
    ya = all_nodes[pa_idx].real[None]          # (1, 2, n_pan)
    yb = all_nodes[pb_idx].real[None]
    za = all_nodes[pa_idx].imag[None]
    zb = all_nodes[pb_idx].imag[None]
    xa = X[:, pa_idx]                          # (n_f, 2, n_pan)
    xb = X[:, pb_idx]
    straddle = xa * xb < 0.0
    xm = 0.5 * (xa + xb)
    side = np.where(xm < 0.0, -1, 1).astype(np.int8)
    side[straddle] = 0
    ii, mm, jj = np.nonzero(straddle)          # lexicographic: field point, then m, then panel
    yas, ybs, zas, zbs = ya[0, mm, jj], yb[0, mm, jj], za[0, mm, jj], zb[0, mm, jj]
    t = (pf.real[ii] - yas) / (ybs - yas)
    zs = zas + t * (zbs - zas)
    n_s = ii.size
    splits = {
        "i": np.ascontiguousarray(ii, dtype=np.int64),
        "m": np.ascontiguousarray(mm, dtype=np.int64),
        "j": np.ascontiguousarray(jj, dtype=np.int64),
        "w": np.ascontiguousarray(np.minimum(pf.imag[ii] + zs, 0.0), dtype=float),
        "first": np.ascontiguousarray(np.where(xa[ii, mm, jj] > 0, 1, -1), dtype=np.int64),
    }
    start = np.searchsorted(splits["i"], np.arange(n_f + 1))
    splits["start"] = start.astype(np.int64)
    # ln(-w) of the split points (frequency-independent part of ln u there; 0 where w = 0, unused)
    splits["lw"] = np.array([math.log(-x) if x < 0.0 else 0.0 for x in splits["w"]], dtype=float).reshape(n_s)
    return side, splits


def _lid_nodes(half_breadth, first_width, max_width):
    """Lid nodes from the waterline corner (y_w) to the centreline, geometric widths."""
    widths = []
    w = first_width
    total = 0.0
    while total < half_breadth * (1.0 - 1e-12):
        widths.append(w)
        total += w
        w = min(w * LID_GROWTH, max_width)
    widths = np.array(widths) * (half_breadth / total)   # scales down only: corner width stays <= first
    y = half_breadth - np.concatenate([[0.0], np.cumsum(widths)])
    y[-1] = 0.0
    return y


#: Relative distance (to the section size) below which a node is on a field point's vertical.
_CUT_SNAP = 1e-10

#: Width (fraction of the arc length) of the waterline and corner clustering.
_WATERLINE_WIDTH = 0.15
_CORNER_WIDTH = 0.08


class _Contour:
    """A fine polyline of the contour (corners kept), its arc length, and the node densities.

    Frequency- and N-independent: built once per section by the route and shared by every
    panelling of it (pilots, N and 2N), so the density of :func:`_node_arclengths` is
    computed once per (contour, clustering).
    """

    def __init__(self, y, z, s):
        self.y, self.z, self.s = y, z, s
        self._density = {}

    def __iter__(self):
        return iter((self.y, self.z, self.s))

    def density(self, waterline_clustering, bilge_clustering):
        key = (float(waterline_clustering), float(bilge_clustering))
        if key not in self._density:
            self._density[key] = _arc_density(self.y, self.z, self.s, *key)
        return self._density[key]


def _dense_contour(section, interpolation):
    """The fine contour (:class:`_Contour`) a panelling is placed on."""
    if interpolation == "linear" or (interpolation == "auto" and section.n_points < 5):
        y, z = section.y, section.z
    else:
        n = max(300, 4 * section.n_points)
        try:
            d = section.resample(n, interpolation="pchip", waterline_clustering=0.0, bilge_clustering=0.0)
        except InvalidSectionError:
            if interpolation == "pchip":
                raise
            d = section
        y, z = d.y, d.z
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    return _Contour(y, z, s)


def _arc_density(y, z, s, waterline_clustering, bilge_clustering, corner_angle=np.radians(25.0)):
    """The node density of :func:`_node_arclengths` on a grid of the arc length.

    Returns ``(grid, cdf, corners, breaks_cdf)``: the grid, the cumulative density on it, the
    arc lengths of the corners and the cumulative density at the piece breaks.
    """
    L = s[-1]
    heading = np.unwrap(np.arctan2(np.diff(z), np.diff(y)))
    turn = np.abs(np.diff(heading))
    is_corner = turn > corner_angle
    s_vert = s[1:-1]
    grid = np.linspace(0.0, L, 2049)
    h = grid[1] - grid[0]
    # smoothed curvature by binning the turning angles and convolving with a Gaussian
    bins = np.clip(np.rint(s_vert / h).astype(int), 0, grid.size - 1)
    kap = np.bincount(bins, weights=np.where(is_corner, 0.0, turn), minlength=grid.size) / h
    width = L / 12.0
    t = np.arange(-int(4 * width / h) - 1, int(4 * width / h) + 2) * h
    kern = np.exp(-0.5 * (t / width) ** 2)
    kern /= kern.sum()
    kap = np.convolve(kap, kern, mode="same")
    dens = 1.0 + bilge_clustering * L / (0.5 * np.pi) * kap
    dens += waterline_clustering / _WATERLINE_WIDTH * np.exp(-(L - grid) / (_WATERLINE_WIDTH * L))
    corners = s_vert[is_corner]
    # the keel is a corner of the full (mirrored) contour when the section leaves it at an angle (V forms)
    keel_turn = 2.0 * abs(np.arctan2(z[1] - z[0], y[1] - y[0]))
    if keel_turn > corner_angle:
        dens += bilge_clustering * keel_turn / (0.5 * np.pi) / _CORNER_WIDTH * np.exp(-grid / (_CORNER_WIDTH * L))
    for sc, tc in zip(corners, turn[is_corner]):
        dens += bilge_clustering * tc / (0.5 * np.pi) / _CORNER_WIDTH * np.exp(-np.abs(grid - sc) / (_CORNER_WIDTH * L))
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (dens[1:] + dens[:-1]) * h)])
    breaks = np.concatenate([[0.0], corners, [L]])
    return grid, cdf, corners, np.interp(breaks, grid, cdf)


def _node_arclengths(contour, counts_or_n, waterline_clustering, bilge_clustering):
    """Arc-length positions of the panel nodes, and the per-piece panel counts.

    Density along the arc (N-independent, so that panellings of different
    N are samples of one smooth map and the error expands in powers of 1/N):

    .. math:: \\rho(s)=1+c_b\\frac{L}{\\pi/2}\\tilde\\kappa(s)
              +c_w\\frac{e^{-(L-s)/(0.15L)}}{0.15}
              +c_b\\sum_{\\rm corners}\\frac{\\Delta\\theta_c}{\\pi/2}\\frac{e^{-|s-s_c|/(0.08L)}}{0.08},

    :math:`\\tilde\\kappa` the curvature (turning per length, corners
    excluded) smoothed over :math:`L/12`; a keel that is a corner of the
    mirrored contour (V forms) is clustered like a corner. Corners split the contour into
    pieces that receive panel counts in proportion to their share of
    :math:`\\int\\rho`; inside a piece the nodes are equally spaced in the
    cumulative density. ``contour`` is a :class:`_Contour` (its density is cached).
    """
    grid, cdf, corners, cb = contour.density(waterline_clustering, bilge_clustering)
    L = contour.s[-1]
    if np.ndim(counts_or_n) == 0:
        n = int(counts_or_n)
        share = np.diff(cb) / cb[-1] * n
        counts = np.maximum(np.floor(share).astype(int), 1)
        while counts.sum() < n:
            counts[np.argmax(share - counts)] += 1
        while counts.sum() > n and (counts > 1).any():
            k = np.argmax(np.where(counts > 1, counts - share, -np.inf))
            counts[k] -= 1
    else:
        counts = np.asarray(counts_or_n, dtype=int)
    nodes = [0.0]
    for p, c in enumerate(counts):
        targets = np.linspace(cb[p], cb[p + 1], c + 1)[1:]
        nodes.extend(np.interp(targets, cdf, grid))
    nodes = np.array(nodes)
    nodes[-1] = L
    for sc in corners:                       # exact corners (interp round-off)
        nodes[np.argmin(np.abs(nodes - sc))] = sc
    return nodes, counts


def panelling(section, n_panels, *, lid=True, waterline_clustering=1.0, bilge_clustering=1.0,
              interpolation="auto", lid_max_width=None, piece_counts=None, contour=None) -> Panelling:
    """Panel a half-section (and its interior lid) for the Frank method.

    The nodes follow the N-independent density of :func:`_node_arclengths`
    (clustered toward the waterline, the bilge and the corners; corners are
    nodes), placed on a fine PCHIP interpolant of the offsets between corners
    (``interpolation="auto"`` with >= 5 offsets) or on the offset polygon.

    Parameters
    ----------
    section : Section
        Half-section offsets.
    n_panels : int
        Number of body panels on the half-section (>= 4, and at least one per
        corner-to-corner piece).
    lid : bool
        Add interior lid panels for irregular-frequency removal (docs/theory.md §4.8).
    waterline_clustering, bilge_clustering : float
        Clustering factors :math:`c_w, c_b` (>= 0).
    interpolation : {"auto", "pchip", "linear"}
        ``"auto"``: PCHIP between corners when the offsets have at least 5
        points, falling back to the polygon if the PCHIP curve is not a valid
        section; ``"linear"`` keeps the given polygon.
    lid_max_width : float, optional
        Largest lid panel width [m]; default four times the mean body panel length.
    piece_counts : sequence of int, optional
        Panels per corner-to-corner piece (overrides the allocation; used to
        double a panelling exactly for Richardson extrapolation).
    contour : tuple, optional
        The fine contour of :func:`_dense_contour` for this section and
        ``interpolation`` (computed once and reused by the route, with its
        node density), or a tuple ``(y, z, s)``.

    Returns
    -------
    Panelling
    """
    if not isinstance(section, Section):
        raise TypeError(f"frank: section must be a sections.Section, got {type(section).__name__}")
    try:
        count(n_panels, "panels", 4, "frank")
    except ValueError as err:
        raise FrankInputError(str(err)) from None
    for name, v in (("waterline_clustering", waterline_clustering), ("bilge_clustering", bilge_clustering)):
        if not (isinstance(v, (int, float)) and np.isfinite(v) and v >= 0):
            raise FrankInputError(f"frank: {name} must be finite and >= 0, got {v!r}")
    if interpolation not in ("auto", "pchip", "linear"):
        raise FrankInputError(f"frank: interpolation must be 'auto', 'pchip' or 'linear', got {interpolation!r}")
    if contour is None:
        contour = _dense_contour(section, interpolation)
    elif not isinstance(contour, _Contour):
        contour = _Contour(*contour)
    y, z, s = contour
    arc, counts = _node_arclengths(contour, int(n_panels) if piece_counts is None else piece_counts,
                                   float(waterline_clustering), float(bilge_clustering))
    body = np.interp(arc, s, y) + 1j * np.interp(arc, s, z)
    body[0] = complex(0.0, body[0].imag)
    body[-1] = complex(body[-1].real, 0.0)
    keep = np.concatenate([[True], np.abs(np.diff(body)) > 1e-12 * section.arc_length])
    body = body[keep]
    sec = Section(body.real.clip(0.0, None), np.minimum(body.imag, 0.0), name=section.name)
    nb = body.size - 1
    if lid:
        seg = np.abs(np.diff(body))
        first = min(seg[-1], 0.5 * sec.half_breadth)
        wmax = lid_max_width if lid_max_width is not None else 4.0 * seg.mean()
        wmax = max(wmax, first)
        ly = _lid_nodes(sec.half_breadth, first, wmax)
        nodes = np.concatenate([body, ly[1:] + 0j])
        nl = ly.size - 1
    else:
        nodes = body
        nl = 0
    pm = Panelling(sec, nodes, nb, nl)
    pm.piece_counts = tuple(int(c) for c in counts)
    return pm
