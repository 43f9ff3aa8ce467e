"""The hull: stations along x, each a :class:`sections.Section`, with hydrostatics and a mass distribution.

Axes (docs/conventions.md): origin at midship (half the length between perpendiculars),
in the still waterline, on the centreline; x forward, z up. Offsets given from
the aft perpendicular (AP) are converted on entry, :math:`x = x_{AP} - L/2`,
and the hull's ``notes`` say so.

Station data are plain arrays (half-breadth :math:`y_w`, area :math:`A`,
Smith depth :math:`d^*=A/B=\\sigma T`, centroid height :math:`z_b`), so
that the numerics (:mod:`stripcore.strip.fukuda`) never see a ``Section``. Stations
with zero immersed area are hull ends (zero coefficients); they may only form
runs at the two ends of the hull.

All integrals along x use the trapezoid rule on the stations
(:mod:`stripcore.hull.quadrature`), the same rule as the motion equations and the
loads (docs/theory.md §5.10).

A station given with more than :data:`MAX_STATION_POINTS` contour points (a CAD export
digitised every millimetre) is resampled along its arc length to that many points on
entry, and ``notes`` say which stations: the section solvers' work grows with the square
of the point count, and strip theory gains nothing from such density.
"""
from __future__ import annotations

import sys
import time
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import PchipInterpolator

from sections import Section

from ..errors import OffsetsError
from .mass import mass_distribution
from .offsets import WaterlineOffsets
from .quadrature import station_positions, trapezoid_weights
from ..options import MAX_STATIONS  # noqa: F401  (stripcore.hull.hull.MAX_STATIONS)

DEFAULT_RHO = 1025.0
DEFAULT_G = 9.81

#: Most contour points a station keeps; denser stations are resampled to this many on entry
#: (arc length, linear between the given points, clustered toward the waterline; corners kept).
MAX_STATION_POINTS = 1000


#: Seconds of hull work (reading, resampling) after which progress is shown on a terminal (stderr).
PROGRESS_DELAY = 1.0


class _Progress:
    """Progress of long hull work as one line on stderr, rewritten in place.

    Shown only when stderr is a terminal and the work has run longer than :data:`PROGRESS_DELAY`
    seconds, rewritten at most ten times a second (and at the last item); :meth:`close` clears the
    line, so pipes, logs and short runs see nothing.
    """

    def __init__(self, what, total, stream=None):
        self.what = what
        self.total = int(total)
        self.stream = sys.stderr if stream is None else stream
        self.start = time.monotonic()
        self.last = -float("inf")
        self.shown = False
        try:
            self.tty = bool(self.stream.isatty())
        except (AttributeError, ValueError):
            self.tty = False

    def update(self, done):
        """Report ``done`` of ``total`` items (written only past the delay, on a terminal)."""
        if not self.tty:
            return
        now = time.monotonic()
        if now - self.start > PROGRESS_DELAY and (now - self.last >= 0.1 or done >= self.total):
            self.stream.write(f"\r{self.what}: {done}/{self.total}")
            self.stream.flush()
            self.shown = True
            self.last = now

    def close(self):
        """Clear the progress line, if one was written."""
        if self.shown:
            self.stream.write("\r" + " " * (len(self.what) + 2 * len(str(self.total)) + 3) + "\r")
            self.stream.flush()
            self.shown = False


# --------------------------------------------------------------------------- hydrostatics
@dataclass(frozen=True)
class Hydrostatics:
    """Hydrostatic particulars of a hull (strip integrals, trapezoid rule on the stations).

    Attributes (SI; positions in midship axes, heights above the baseline)
    ----------
    volume : float
        Displaced volume :math:`\\nabla=\\int A\\,dx` [m³].
    displacement : float
        :math:`\\rho\\nabla` [kg].
    lcb : float
        Longitudinal centre of buoyancy :math:`\\int Ax\\,dx/\\nabla` [m], + forward of midship.
    kb : float
        Height of the centre of buoyancy above the baseline [m].
    waterplane_area : float
        :math:`A_{wp}=\\int 2y_w\\,dx` [m²].
    lcf : float
        Longitudinal centre of flotation :math:`\\int 2y_wx\\,dx/A_{wp}` [m].
    bm_l : float
        Longitudinal metacentric radius :math:`I_L/\\nabla`,
        :math:`I_L=\\int 2y_w(x-x_F)^2dx` [m].
    gm_l : float
        :math:`\\overline{KB}+\\overline{BM}_L-\\overline{KG}` [m] (KG of the mass distribution).
    block_coefficient, prismatic_coefficient, midship_coefficient, waterplane_coefficient : float
        :math:`C_b=\\nabla/(LBT)`, :math:`C_p=\\nabla/(A_ML)`, :math:`C_m=A_M/(BT)`,
        :math:`C_w=A_{wp}/(LB)`, with L between perpendiculars, B the largest
        waterline beam, T the draft and :math:`A_M` the section area at midship.
    wetted_surface : float
        :math:`S=\\int 2\\,g(x)\\,dx` with :math:`g` the half-girth of the
        immersed section [m²] (strip approximation: no longitudinal slope).
    length, beam, draft, midship_area : float
        L [m], B [m], T [m], :math:`A_M` [m²].
    """

    volume: float
    displacement: float
    lcb: float
    kb: float
    waterplane_area: float
    lcf: float
    bm_l: float
    gm_l: float
    block_coefficient: float
    prismatic_coefficient: float
    midship_coefficient: float
    waterplane_coefficient: float
    wetted_surface: float
    length: float
    beam: float
    draft: float
    midship_area: float

    def as_dict(self):
        """Particulars as a plain ``dict`` (for attributes and printing)."""
        return dict(self.__dict__)

    def table(self) -> str:
        """Human-readable table (used by ``stripcore hull info``)."""
        L = self.length
        rows = [
            ("length between perpendiculars L", f"{self.length:.4f} m"),
            ("beam B", f"{self.beam:.4f} m"),
            ("draft T", f"{self.draft:.4f} m"),
            ("displaced volume", f"{self.volume:.6g} m^3"),
            ("displacement", f"{self.displacement / 1000:.6g} t"),
            ("LCB (+ fwd of midship)", f"{self.lcb:.4f} m = {100 * self.lcb / L:+.3f} % L"),
            ("KB", f"{self.kb:.4f} m"),
            ("waterplane area Awp", f"{self.waterplane_area:.6g} m^2"),
            ("LCF (+ fwd of midship)", f"{self.lcf:.4f} m = {100 * self.lcf / L:+.3f} % L"),
            ("BM_L", f"{self.bm_l:.4f} m"),
            ("GM_L", f"{self.gm_l:.4f} m"),
            ("Cb", f"{self.block_coefficient:.4f}"),
            ("Cp", f"{self.prismatic_coefficient:.4f}"),
            ("Cm", f"{self.midship_coefficient:.4f}"),
            ("Cw", f"{self.waterplane_coefficient:.4f}"),
            ("wetted surface (strip)", f"{self.wetted_surface:.6g} m^2"),
        ]
        w = max(len(r[0]) for r in rows)
        return "\n".join(f"{a:<{w}}  {b}" for a, b in rows)


# --------------------------------------------------------------------------- the hull
class Hull:
    """A ship hull as stations of half-sections plus a mass distribution.

    Usually built by a reader (:meth:`from_offsets`), an embedded hull
    (:mod:`stripcore.hull.embedded`) or :meth:`from_sections`; the constructor is the
    common end point.

    Parameters
    ----------
    x : array_like, shape (n,)
        Station positions [m], midship axes (x forward), strictly increasing.
    sections : sequence of sections.Section or None
        The immersed half-section at each station (z relative to the still
        waterline). ``None`` marks a station without immersed area (a hull
        end); such stations may only form runs at the two ends. A section of
        more than :data:`MAX_STATION_POINTS` points is resampled to that many
        (noted in ``notes``).
    length : float
        Length between perpendiculars L [m] (for coefficients and
        non-dimensional output; the strip integrals run over the stations).
    draft : float, optional
        Design draft T [m] (baseline to still waterline). Default: the largest
        station draft.
    mass : dict, optional
        Keyword arguments of :func:`stripcore.hull.mass.mass_distribution`
        (``mass_per_length``, ``mass_x``, ``lcg``, ``pitch_gyradius``, ``kg``,
        tolerances). Default: the standard distribution with
        ``pitch_gyradius = 0.25 L`` and ``KG = KB``.
    rho, g : float
        Water density [kg/m³] and gravity [m/s²].
    name : str
        Label used in output.
    source : str
        Where the hull came from (file, embedded table).
    notes : sequence of str
        Conversions applied on entry (e.g. "x converted from the AP").
    offsets : WaterlineOffsets, optional
        Offsets grid the sections came from (enables :meth:`resample`).
    file : str, optional
        Input file name used in error messages.
    labels : sequence, optional
        Station labels as given in the input (error messages).

    Raises
    ------
    OffsetsError
        Unsorted or duplicated stations, a zero-area station inside the hull,
        fewer than 3 stations, a hull without immersed volume.
    MassError
        If the mass distribution does not match the displacement and LCB.
    """

    def __init__(self, x, sections, *, length, draft=None, mass=None, rho=DEFAULT_RHO, g=DEFAULT_G,
                 name="hull", source="", notes=(), offsets=None, file=None, labels=None):
        x = np.asarray(x, dtype=float)
        sections = list(sections)
        labels = list(labels) if labels is not None else list(range(len(sections)))
        self.file = file
        _check_stations(x, sections, labels, file)
        sections, note = _bound_station_points(sections, labels)
        if note:
            notes = tuple(notes) + (note,)
        if not (np.isfinite(length) and length > 0):
            raise OffsetsError(f"length must be positive, got {length!r}", "length", file=file)
        for name_, v in (("rho", rho), ("g", g)):
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"Hull: {name_} must be positive and finite, got {v!r}")
        self.x = x
        self.x.setflags(write=False)
        self.sections = tuple(sections)
        self.labels = tuple(labels)
        self.length = float(length)
        self.rho = float(rho)
        self.g = float(g)
        self.name = name
        self.source = source
        self.notes = tuple(notes)
        self.offsets = offsets

        def arr(fn):
            return np.array([fn(s) if s is not None else 0.0 for s in sections], dtype=float)

        self.half_breadth = arr(lambda s: s.half_breadth)
        self.area = arr(lambda s: s.area)
        self.station_draft = arr(lambda s: s.draft)
        self.centroid_depth = arr(lambda s: s.centroid_depth)
        self.half_girth = arr(lambda s: s.arc_length)
        for a in (self.half_breadth, self.area, self.station_draft, self.centroid_depth, self.half_girth):
            a.setflags(write=False)
        self.draft = float(draft) if draft is not None else float(self.station_draft.max())
        if not (np.isfinite(self.draft) and self.draft > 0):
            raise OffsetsError(f"draft must be positive, got {draft!r}", "draft", file=file)
        self.weights = trapezoid_weights(x)
        if self.volume <= 0:
            raise OffsetsError("hull has no immersed volume", "zero-volume", file=file)
        self._mass_options = dict(mass or {})
        self.mass = mass_distribution(self, **self._mass_options)

    # ---------------------------------------------------------------- station arrays
    @property
    def n_stations(self) -> int:
        """Number of stations."""
        return self.x.size

    @property
    def beam_at_station(self) -> np.ndarray:
        """Waterline beam :math:`B=2y_w` at each station [m]."""
        return 2.0 * self.half_breadth

    @property
    def smith_depth(self) -> np.ndarray:
        """Smith depth :math:`d^*=A/B=\\sigma T` at each station [m] (docs/theory.md §5.2); 0 at zero-area ends."""
        b = self.beam_at_station
        return np.divide(self.area, b, out=np.zeros_like(b), where=b > 0)

    @property
    def centroid_height(self) -> np.ndarray:
        """Height of each section's centroid relative to the still waterline :math:`z_b` [m] (negative)."""
        return -self.centroid_depth

    @property
    def present(self) -> np.ndarray:
        """True at stations with an immersed section."""
        return np.array([s is not None for s in self.sections])

    @property
    def x_aft(self) -> float:
        """Aft end :math:`x_A` of the strip integrals [m]."""
        return float(self.x[0])

    @property
    def x_fwd(self) -> float:
        """Forward end :math:`x_F` of the strip integrals [m]."""
        return float(self.x[-1])

    # ---------------------------------------------------------------- hydrostatics
    @property
    def volume(self) -> float:
        """Displaced volume :math:`\\nabla=\\int A\\,dx` [m³]."""
        return float(self.weights @ self.area)

    @property
    def lcb(self) -> float:
        """LCB [m] from midship, + forward."""
        return float(self.weights @ (self.area * self.x)) / self.volume

    @property
    def kb(self) -> float:
        """Centre of buoyancy above the baseline [m]: :math:`T-\\int A\\,d_c\\,dx/\\nabla`."""
        return self.draft - float(self.weights @ (self.area * self.centroid_depth)) / self.volume

    @property
    def beam(self) -> float:
        """Largest waterline beam B [m]."""
        return float(self.beam_at_station.max())

    def midship_area(self) -> float:
        """Section area at x = 0 [m²] (monotone cubic through the station areas)."""
        if self.x[0] <= 0.0 <= self.x[-1]:
            k = np.nonzero(self.x == 0.0)[0]
            if k.size:
                return float(self.area[k[0]])
            return float(PchipInterpolator(self.x, self.area)(0.0))
        return float(self.area.max())

    def hydrostatics(self) -> Hydrostatics:
        """Hydrostatic particulars (see :class:`Hydrostatics`)."""
        w, x = self.weights, self.x
        vol = self.volume
        awp = float(w @ (2 * self.half_breadth))
        lcf = float(w @ (2 * self.half_breadth * x)) / awp
        il = float(w @ (2 * self.half_breadth * (x - lcf) ** 2))
        bml = il / vol
        am = self.midship_area()
        L, B, T = self.length, self.beam, self.draft
        return Hydrostatics(
            volume=vol, displacement=self.rho * vol, lcb=self.lcb, kb=self.kb, waterplane_area=awp, lcf=lcf,
            bm_l=bml, gm_l=self.kb + bml - self.mass.kg, block_coefficient=vol / (L * B * T),
            prismatic_coefficient=vol / (am * L), midship_coefficient=am / (B * T),
            waterplane_coefficient=awp / (L * B), wetted_surface=float(w @ (2 * self.half_girth)),
            length=L, beam=B, draft=T, midship_area=am)

    # ---------------------------------------------------------------- derived hulls
    def with_mass(self, **mass) -> "Hull":
        """The same hull with another mass distribution (see :func:`stripcore.hull.mass.mass_distribution`)."""
        return Hull(self.x, self.sections, length=self.length, draft=self.draft, mass=mass, rho=self.rho,
                    g=self.g, name=self.name, source=self.source, notes=self.notes, offsets=self.offsets,
                    file=self.file, labels=self.labels)

    def resample(self, n_stations: int, *, clustering: float = 0.5) -> "Hull":
        """Hull with ``n_stations`` stations, denser toward the ends.

        Positions from :func:`stripcore.hull.quadrature.station_positions` over the
        extent of the given stations; sections are interpolated waterline by
        waterline (:class:`WaterlineOffsets`). The mass options are kept
        (a user weight curve is re-interpolated only if it was given with
        its own positions ``mass_x``).
        """
        n_stations = check_station_count(n_stations, "Hull.resample: n_stations")
        if self.offsets is None:
            pts = []
            for s in self.sections:
                if s is None:
                    pts.append((np.zeros(2), np.array([0.0, self.draft])))
                else:
                    pts.append((np.asarray(s.y), np.asarray(s.z) + self.draft))
            offsets = WaterlineOffsets.from_sections_points(self.x, pts, self.draft)
        else:
            offsets = self.offsets
        xs = station_positions(n_stations, self.x[0], self.x[-1], clustering)
        progress = _Progress(f"{self.name}: resampling", xs.size)
        secs = []
        for k, v in enumerate(xs):
            secs.append(offsets.section(float(v), name=f"x={v:.4g} m"))
            progress.update(k + 1)
        progress.close()
        mass = dict(self._mass_options)
        if "mass_per_length" in mass and mass.get("mass_x") is None:
            raise ValueError("Hull.resample: a weight curve given at the old stations cannot be carried over; "
                             "pass mass_x with mass_per_length, or set the masses again with with_mass()")
        return Hull(xs, secs, length=self.length, draft=self.draft, mass=mass, rho=self.rho, g=self.g,
                    name=self.name, source=self.source,
                    notes=self.notes + (f"resampled to {n_stations} stations (clustering {clustering})",),
                    offsets=offsets, file=self.file)

    # ---------------------------------------------------------------- constructors
    @classmethod
    def from_sections(cls, x, sections, *, length=None, x_origin="midship", draft=None, pitch_gyradius=None,
                      kg=None, lcg=None, mass_per_length=None, mass_x=None, rho=DEFAULT_RHO, g=DEFAULT_G,
                      name="hull", n_stations=None, **mass_options) -> "Hull":
        """Hull from station positions and :class:`sections.Section` objects (for code).

        Parameters
        ----------
        x : array_like
            Station positions [m].
        sections : sequence of Section or None
            Immersed half-sections (z relative to the still waterline); None for
            a zero-area end station.
        length : float, optional
            L between perpendiculars [m]; default the extent of the stations.
        x_origin : {"midship", "AP"}
            Origin of ``x``. With ``"AP"``, :math:`x \\to x - L/2` on entry (noted in ``notes``).
        draft : float, optional
            Design draft [m]; default the largest station draft.
        pitch_gyradius : float, optional
            :math:`k_{yy}` [m] of the standard mass distribution; default 0.25 L.
        kg : float, optional
            Height of G above the baseline [m]; default KB (Fukuda's classical restoring).
        lcg : float, optional
            LCG [m] (midship axes, or from the AP with ``x_origin="AP"``); checked against LCB.
        mass_per_length : array_like, optional
            User weight per metre [kg/m] at the stations (or at ``mass_x``).
        mass_x : array_like, optional
            Positions of ``mass_per_length`` [m], same origin as ``x``.
        rho, g : float
            Water density [kg/m³], gravity [m/s²].
        n_stations : int, optional
            Resample to this many stations (denser toward the ends).
        **mass_options
            Tolerances of :func:`stripcore.hull.mass.mass_distribution`.
        """
        x = np.asarray(x, dtype=float)
        notes = []
        if length is None:
            length = float(x.max() - x.min())
        if x_origin not in ("midship", "AP"):
            raise ValueError(f"from_sections: x_origin must be 'midship' or 'AP', got {x_origin!r}")
        if x_origin == "AP":
            x = x - 0.5 * length
            notes.append("x given from the AP, converted to midship axes (x - L/2)")
            if lcg is not None:
                lcg = lcg - 0.5 * length
            if mass_x is not None:
                mass_x = np.asarray(mass_x, float) - 0.5 * length
        mass = dict(mass_options)
        for k, v in (("pitch_gyradius", pitch_gyradius), ("kg", kg), ("lcg", lcg),
                     ("mass_per_length", mass_per_length), ("mass_x", mass_x)):
            if v is not None:
                mass[k] = v
        if n_stations is not None and "mass_per_length" in mass and mass.get("mass_x") is None:
            mass["mass_x"] = x
        hull = cls(x, sections, length=length, draft=draft, mass=mass if n_stations is None else None,
                   rho=rho, g=g, name=name, source="from_sections", notes=notes)
        if n_stations is not None:
            hull = hull.resample(n_stations)
            hull = hull.with_mass(**mass)
        return hull

    def __repr__(self):
        return (f"Hull({self.name!r}, L={self.length:.4g} m, B={self.beam:.4g} m, T={self.draft:.4g} m, "
                f"stations={self.n_stations}, volume={self.volume:.6g} m3)")


def check_station_count(n, who="n_stations") -> int:
    """``n`` as an int if it is a whole number in [3, :data:`MAX_STATIONS`], else ``ValueError`` naming ``who``.

    At least a stern, a middle and a bow station; ``3.7`` or ``True`` is refused rather than
    truncated: a station count that is not an integer is a slip.
    """
    ok = (isinstance(n, (int, np.integer)) and not isinstance(n, bool)) or (
        isinstance(n, (float, np.floating)) and np.isfinite(n) and float(n).is_integer())
    if not ok or n < 3:
        raise ValueError(f"{who} must be a whole number >= 3 (a stern, a middle and a bow station), got {n!r}")
    if n > MAX_STATIONS:
        raise ValueError(f"{who} = {int(n)} is more than MAX_STATIONS = {MAX_STATIONS} (strip theory converges "
                         "with a few dozen stations; each one costs a section solve per frequency)")
    return int(n)


def _bound_station_points(sections, labels):
    """Sections with at most :data:`MAX_STATION_POINTS` points each, and the note naming those resampled.

    A denser section is resampled along its arc length (:meth:`sections.Section.resample`, linear
    between the given points, so the new points lie on the given contour; waterline clustering as
    default). Corners are kept as points unless the contour has so many (digitising noise) that
    they would crowd out the rest. Returns ``(sections, note)``; ``note`` is ``None`` if no station
    was resampled.
    """
    dense = [i for i, s in enumerate(sections) if s is not None and s.n_points > MAX_STATION_POINTS]
    if not dense:
        return sections, None
    out = list(sections)
    most = max(sections[i].n_points for i in dense)
    for i in dense:
        sec = sections[i]
        corner_angle = np.radians(25.0)
        if sec.corner_indices(corner_angle).size > MAX_STATION_POINTS // 10:
            corner_angle = np.pi            # no turn exceeds pi: noise is not kept as corners
        out[i] = sec.resample(MAX_STATION_POINTS, bilge_clustering=0.0, interpolation="linear",
                              corner_angle=corner_angle)
    names = [str(labels[i]) for i in dense]
    which = (f"stations {', '.join(names)}" if len(names) <= 8
             else f"{len(names)} stations ({names[0]} ... {names[-1]})")
    note = (f"{which} had up to {most} contour points; resampled along the arc length to "
            f"{MAX_STATION_POINTS} points each (MAX_STATION_POINTS)")
    return out, note


def _check_stations(x, sections, labels, file):
    """Station positions and sections that can form a hull, or :class:`OffsetsError` naming the station.

    At least 3 stations, finite and strictly increasing positions, :class:`sections.Section` or None
    (zero area) at each, and zero-area stations only in runs at the two ends.
    """
    if x.ndim != 1 or x.size != len(sections):
        raise OffsetsError(f"{x.size} station positions for {len(sections)} sections", "shape", file=file)
    if x.size < 3:
        raise OffsetsError(f"a hull needs at least 3 stations, got {x.size}", "missing-stations", file=file)
    for i in range(x.size):
        if not np.isfinite(x[i]):
            raise OffsetsError(f"station position x = {x[i]} is not finite", "not-finite", file=file,
                               station=labels[i])
    for i in range(1, x.size):
        if x[i] == x[i - 1]:
            raise OffsetsError(f"duplicated station: same x as station {labels[i - 1]}",
                               "duplicated-station", file=file, station=labels[i], x=x[i])
        if x[i] < x[i - 1]:
            raise OffsetsError(f"stations not sorted: x decreases from {x[i - 1]:.6g} m "
                               f"(station {labels[i - 1]})", "unsorted-x", file=file,
                               station=labels[i], x=x[i])
    for i, s in enumerate(sections):
        if s is not None and not isinstance(s, Section):
            raise TypeError(f"Hull: sections[{i}] must be a sections.Section or None, got {type(s).__name__}")
    present = np.array([s is not None for s in sections])
    if not present.any():
        raise OffsetsError("no station has an immersed section (all above the waterline?)",
                           "zero-volume", file=file)
    first = int(np.argmax(present))
    last = int(present.size - 1 - np.argmax(present[::-1]))
    inner_missing = np.nonzero(~present[first:last + 1])[0]
    if inner_missing.size:
        i = first + int(inner_missing[0])
        raise OffsetsError("station has no immersed area (above the waterline) inside the hull; "
                           "only the end stations may have zero area", "zero-area-inside-hull",
                           file=file, station=labels[i], x=x[i])


__all__ = ["Hull", "Hydrostatics", "DEFAULT_RHO", "DEFAULT_G", "MAX_STATION_POINTS", "MAX_STATIONS",
           "PROGRESS_DELAY", "check_station_count"]
