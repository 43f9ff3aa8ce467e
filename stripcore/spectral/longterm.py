"""Long-term response statistics over a scatter diagram and an operational profile.

One physical idea: over a ship's life the response is a sequence of short-term
stationary sea states :math:`k` (a cell :math:`(H_s,T_z)` of the scatter diagram,
a speed and a heading of the operational profile), each Gaussian with variance
:math:`m_{0k}` and zero-up-crossing rate :math:`\\nu_{0k}=\\frac1{2\\pi}\\sqrt{m_{2k}/m_{0k}}`.
A cycle picked at random over the life belongs to :math:`k` with a probability
proportional to :math:`p_k\\nu_{0k}`, so the long-term probability that an
amplitude exceeds :math:`x` (per cycle) is

.. math:: Q(x)=\\frac{\\sum_k p_k\\,\\nu_{0k}\\,\\exp(-x^2/2m_{0k})}{\\sum_k p_k\\,\\nu_{0k}},
          \\qquad p_k=p(H_s,T_z)\\,w(U,\\mu\\mid H_s),

(the short-term amplitudes are Rayleigh), and the number of cycles in T years is
:math:`N=T\\cdot3.156\\times10^7\\,\\mathrm{s}\\cdot\\sum_kp_k\\nu_{0k}`. The most probable largest
value in N cycles (the return level) solves :math:`Q(x_N)=1/N`; the lifetime
maximum is Gumbel distributed, :math:`F(x)=\\exp(-NQ(x))`, which for a Weibull tail
:math:`Q=\\exp(-(x/q)^h)` has mode :math:`u=q(\\ln N)^{1/h}` and scale
:math:`\\beta=\\frac qh(\\ln N)^{1/h-1}`.

The fitted Weibull laws (:func:`weibull_distribution` of samples, :func:`weibull_tail_distribution`
of an exceedance curve) are frozen :data:`scipy.stats.weibull_min` and the lifetime maximum
(:attr:`Gumbel.distribution`) a frozen :data:`scipy.stats.gumbel_r`; :func:`weibull_fit`,
:func:`weibull_fit_exceedance` and the :class:`Gumbel` properties read their parameters and moments.

Scatter-diagram CSV format (:func:`read_scatter`, the format of the shipped tables):
the first row is a header whose first cell is a free label (e.g. ``Hs_m\\Tz_s``)
followed by the zero-up-crossing periods Tz [s] (bin centres); every following row holds
Hs [m] (bin centre) then one cell per Tz: occurrences (counts per a total such as
100 000) or probabilities. No sum rows or columns; lines starting with ``#`` are comments.

References
----------
* Fukuda, J. (1967) Theoretical determination of design wave bending moments, Japan Shipbuilding
  and Marine Engineering 2(3), 12–22 (long-term trend, short terms weighted by the cycle rates).
* Ochi, M.K. (1978) Wave statistics for the design of ships and ocean structures, Trans. SNAME 86.
* Jensen, J.J. et al. (2008), and IACS Recommendation No. 34 (2001) Standard Wave Data
  (North Atlantic, PM spectrum, cos² spreading, 20–25 years, probability level 1e-8).
* Gumbel, E.J. (1958) Statistics of Extremes, Columbia U.P.
* Guedes Soares, C., Moan, T. (1991) Model uncertainty in the long-term distribution of
  wave-induced bending moments, Marine Structures 4.
"""
from __future__ import annotations

import csv
import io as _io
import os
from dataclasses import dataclass, field
from functools import cached_property
from importlib import resources

import numpy as np
import xarray as xr
from scipy.optimize import brentq

from .response import checked_responses, warn_if_lumped, with_relative_velocity
from ..errors import SpectralInputError
from ..files import atomic_output
from .spectra import spectrum_values, spreading_weights
from .statistics import EULER_GAMMA  # noqa: F401  (stripcore.longterm.EULER_GAMMA is public)
from .statistics import ROUNDOFF_RTOL, UNDEFINED_VALUE

SECONDS_PER_YEAR = 365.25 * 86400.0
#: Default tolerance on the sum of a scatter diagram (published tables are rounded).
SCATTER_SUM_TOLERANCE = 1e-3


# --------------------------------------------------------------------------- scatter diagram
@dataclass
class ScatterDiagram:
    """Joint probabilities of sea states over (Hs, Tz) bins.

    Parameters
    ----------
    hs : array_like, shape (n,)
        Significant wave heights [m] (bin centres), > 0, strictly increasing.
    tz : array_like, shape (m,)
        Mean zero-up-crossing periods [s] (bin centres), > 0, strictly increasing.
    probability : array_like, shape (n, m)
        Probabilities, >= 0, summing to one within ``tolerance`` (then renormalised
        exactly; the raw sum is kept in ``raw_sum``).
    name, source : str
        Description.
    tolerance : float, default 1e-3
        Accepted deviation of the sum from one.

    Raises
    ------
    SpectralInputError
        Bad shapes, negative or non-finite cells, non-monotonic bins, sum not one.

    References
    ----------
    IACS Rec. No. 34 (2001) Standard Wave Data; Ochi (1978).
    """

    hs: np.ndarray
    tz: np.ndarray
    probability: np.ndarray
    name: str = ""
    source: str = ""
    tolerance: float = SCATTER_SUM_TOLERANCE
    raw_sum: float = field(default=1.0, init=False)

    def __post_init__(self):
        at = f"{self.source or self.name}: " if (self.source or self.name) else ""
        self.hs = np.asarray(self.hs, float).ravel()
        self.tz = np.asarray(self.tz, float).ravel()
        P = np.asarray(self.probability, float)
        if P.shape != (self.hs.size, self.tz.size):
            raise SpectralInputError(f"{at}scatter probabilities have shape {P.shape}, expected (len(hs), len(tz)) "
                                     f"= {(self.hs.size, self.tz.size)}", "scatter-shape")
        for nm, v in (("hs", self.hs), ("tz", self.tz)):
            if v.size == 0 or np.any(~np.isfinite(v)) or np.any(v <= 0) or np.any(np.diff(v) <= 0):
                raise SpectralInputError(f"{at}scatter {nm} bins must be finite, > 0 and strictly increasing, got "
                                         f"{', '.join(f'{x:g}' for x in v[:8])}{' ...' if v.size > 8 else ''}",
                                         f"scatter-{nm}")
        if np.any(~np.isfinite(P)):
            i, j = np.argwhere(~np.isfinite(P))[0]
            raise SpectralInputError(f"{at}scatter cell (Hs {self.hs[i]:g} m, Tz {self.tz[j]:g} s) = {P[i, j]:g} is "
                                     "not finite", "scatter-not-finite")
        if np.any(P < 0):
            i, j = np.argwhere(P < 0)[0]
            raise SpectralInputError(f"{at}scatter cell (Hs {self.hs[i]:g} m, Tz {self.tz[j]:g} s) = {P[i, j]:g} "
                                     "is negative", "scatter-negative")
        s = float(P.sum())
        if not abs(s - 1.0) <= self.tolerance:
            raise SpectralInputError(f"{at}scatter probabilities sum to {s:.6g}, not 1 (tolerance {self.tolerance:g}); "
                                     "for counts use ScatterDiagram.from_counts or read_scatter(total=...)",
                                     "scatter-sum")
        self.raw_sum = s
        self.probability = P / s

    @classmethod
    def from_counts(cls, hs, tz, counts, total=None, **kw):
        """From occurrence counts [-] per ``total`` sea states (default the sum of the counts).

        References
        ----------
        IACS Rec. No. 34 (2001): cells are occurrences per 100 000 sea states. Hs [m], Tz [s].
        """
        C = np.asarray(counts, float)
        t = float(C.sum()) if total is None else float(total)
        if not t > 0:
            raise SpectralInputError(f"total number of sea states must be > 0, got {t:g}", "scatter-total")
        return cls(hs, tz, C / t, **kw)

    def to_xarray(self) -> xr.DataArray:
        """The probabilities as a DataArray (hs, tz) [1], coordinates in m and s.

        References
        ----------
        IACS Rec. No. 34 (2001).
        """
        return xr.DataArray(self.probability, dims=("hs", "tz"),
                            coords={"hs": ("hs", self.hs, {"units": "m"}), "tz": ("tz", self.tz, {"units": "s"})},
                            name="probability", attrs={"units": "1", "long_name": f"scatter diagram {self.name}",
                                                       "source": self.source})

    def marginal_hs(self):
        """Marginal probabilities of Hs [-] (row sums).

        References
        ----------
        IACS Rec. No. 34 (2001) (SUM column).
        """
        return self.probability.sum(axis=1)

    def cells(self):
        """Non-empty cells: arrays (hs [m], tz [s], probability, hs index).

        References
        ----------
        IACS Rec. No. 34 (2001).
        """
        i, j = np.nonzero(self.probability > 0)
        return self.hs[i], self.tz[j], self.probability[i, j], i


def _scatter_number(cell, name, ln, what):
    """A cell of a scatter CSV as a float, or a one-line :class:`SpectralInputError` naming file, line and cell."""
    try:
        v = float(cell)
    except ValueError:
        hint = " (a decimal comma? use a point, and commas between cells)" if "," in cell or ";" in cell else ""
        raise SpectralInputError(f"{name}, line {ln}: {what} = {cell!r} is not a number{hint}",
                                 "scatter-format") from None
    if not np.isfinite(v):
        raise SpectralInputError(f"{name}, line {ln}: {what} = {cell!r} is not finite", "scatter-not-finite")
    return v


def _parse_scatter(text, name):
    """Hs, Tz and the cells of a scatter CSV, every value checked with its line (module docstring format)."""
    text = text.lstrip("\ufeff")
    reader = csv.reader(_io.StringIO(text))
    rows = []
    for r in reader:
        r = [c.strip() for c in r]
        if not any(r) or r[0].startswith("#"):
            continue
        rows.append((reader.line_num, r))
    if not rows:
        raise SpectralInputError(f"{name}: no data (a scatter CSV needs a header row of Tz and at least one Hs "
                                 "row)", "scatter-format")
    ln0, head = rows[0]
    if len(head) == 1 and (";" in head[0] or "\t" in head[0]):
        sep = "semicolons" if ";" in head[0] else "tabs"
        raise SpectralInputError(f"{name}, line {ln0}: the cells are separated by {sep}; a scatter CSV is comma "
                                 "separated with a decimal point", "scatter-format")
    if len(head) < 2:
        raise SpectralInputError(f"{name}, line {ln0}: the header needs a label and at least one Tz value [s]",
                                 "scatter-format")
    if len(rows) < 2:
        raise SpectralInputError(f"{name}: a scatter CSV needs a header row of Tz and at least one Hs row",
                                 "scatter-format")
    tz = np.array([_scatter_number(c, name, ln0, f"Tz (column {k + 2})") for k, c in enumerate(head[1:])])
    for k in range(1, tz.size):
        if not tz[k] > tz[k - 1]:
            raise SpectralInputError(f"{name}, line {ln0}: Tz values must increase strictly, got {tz[k - 1]:g} "
                                     f"then {tz[k]:g} s", "scatter-tz")
    if tz[0] <= 0:
        raise SpectralInputError(f"{name}, line {ln0}: Tz = {tz[0]:g} s must be > 0", "scatter-tz")
    hs, cells = [], []
    for ln, r in rows[1:]:
        if len(r) != tz.size + 1:
            raise SpectralInputError(f"{name}, line {ln}: {len(r)} cells, expected {tz.size + 1} (Hs + one per Tz)",
                                     "scatter-format")
        h = _scatter_number(r[0], name, ln, "Hs")
        if not h > 0:
            raise SpectralInputError(f"{name}, line {ln}: Hs = {h:g} m must be > 0", "scatter-hs")
        if hs and not h > hs[-1]:
            raise SpectralInputError(f"{name}, line {ln}: Hs values must increase strictly, got {hs[-1]:g} then "
                                     f"{h:g} m", "scatter-hs")
        row = [_scatter_number(c, name, ln, f"cell at Tz {tz[k]:g} s") if c else 0.0 for k, c in enumerate(r[1:])]
        for k, c in enumerate(row):
            if c < 0:
                raise SpectralInputError(f"{name}, line {ln}: cell (Hs {h:g} m, Tz {tz[k]:g} s) = {c:g} is negative",
                                         "scatter-negative")
        hs.append(h)
        cells.append(row)
    C = np.array(cells)
    if not C.sum() > 0:
        raise SpectralInputError(f"{name}: every cell is zero (no sea state)", "scatter-empty")
    return np.array(hs), tz, C


def read_scatter(path, total="auto", *, name=None, tolerance=SCATTER_SUM_TOLERANCE) -> ScatterDiagram:
    """Read a scatter diagram CSV (format in the module docstring).

    Parameters
    ----------
    path : str or path-like
        UTF-8 text (a byte-order mark is accepted), comma separated, decimal points.
    total : "auto", float or None
        Number of sea states the cells count. ``"auto"``: cells summing to one
        (within ``tolerance``) are probabilities; cells summing to a power of
        ten (100 ... 10⁷, within ``tolerance``) are counts per that number
        (IACS Rec. 34 and DNV tables: 100 000); anything else is an error.
        A number: counts per that total. ``None``: normalise by the sum (no check).
    name : str, optional
    tolerance : float

    Returns
    -------
    ScatterDiagram

    Raises
    ------
    SpectralInputError
        Format errors (naming the row) or a sum that is neither 1 nor the total.

    References
    ----------
    IACS Rec. No. 34 (2001). Hs [m], Tz [s], cells [-].
    """
    path = os.fspath(path)
    with open(path, "rb") as fh:
        raw = fh.read()
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise SpectralInputError(f"{path}: not a UTF-8 text file (byte 0x{raw[e.start]:02x} at offset {e.start}); "
                                 "a scatter diagram is a comma-separated text file", "scatter-encoding") from None
    if "\x00" in text:
        raise SpectralInputError(f"{path}: a binary file (NUL bytes), not a scatter-diagram CSV", "scatter-encoding")
    hs, tz, C = _parse_scatter(text, path)
    return _scatter_from_cells(hs, tz, C, total, name or os.path.basename(path), path, tolerance)


def _scatter_from_cells(hs, tz, C, total, name, source, tolerance):
    s = float(C.sum())
    if total == "auto":
        if abs(s - 1.0) <= tolerance:
            t = 1.0
        else:
            k = np.round(np.log10(s)) if s > 0 else 0
            if 2 <= k <= 7 and abs(s / 10 ** k - 1.0) <= tolerance:
                t = 10.0 ** k
            else:
                raise SpectralInputError(f"{name}: cells sum to {s:.6g}, neither probabilities (1) nor counts per a "
                                         "power of ten; pass total=<number of sea states> (stripcore longterm "
                                         "--total N) or total=None to normalise", "scatter-sum")
    elif total is None:
        t = s
    else:
        try:
            t = float(total)
        except (TypeError, ValueError):
            t = np.nan
        if not (np.isfinite(t) and t > 0):
            raise SpectralInputError(f"{name}: total = {total!r} must be 'auto', None or a number of sea states "
                                     "> 0", "scatter-total")
    return ScatterDiagram(hs, tz, C / t, name=name, source=source, tolerance=tolerance)


def _package_table(filename, name):
    ref = resources.files("stripcore") / "data" / "wave_scatter" / filename
    text = ref.read_text(encoding="utf-8")
    hs, tz, C = _parse_scatter(text, filename)
    return _scatter_from_cells(hs, tz, C, 100000.0, name, f"stripcore/data/wave_scatter/{filename} (see SOURCE.md)",
                               1e-9)


def iacs_rec34() -> ScatterDiagram:
    """IACS Rec. No. 34 North Atlantic scatter diagram (Hs 0.5–16.5 m × Tz 1.5–18.5 s, per 100 000).

    Package data ``stripcore/data/wave_scatter/iacs_rec34_north_atlantic_hs_tz.csv``;
    provenance and checks in ``SOURCE.md`` next to it (two independent
    transcriptions, sums close to exactly 100 000). Use with the two-parameter PM
    spectrum (Tz) and cos² spreading, as the Recommendation prescribes.

    References
    ----------
    IACS Rec. No. 34 (2001) Standard Wave Data (BMT Global Wave Statistics areas 8, 9, 15, 16). Hs [m], Tz [s].
    """
    return _package_table("iacs_rec34_north_atlantic_hs_tz.csv", "IACS Rec. 34 North Atlantic")


def dnv_worldwide() -> ScatterDiagram:
    """DNV "World-wide" scatter diagram as transcribed in BV Snoopy (Hs 1–14 m × Tz 3.5–17.5 s).

    Trust medium (one transcription; Hs labels are possibly bin upper limits), see SOURCE.md.

    References
    ----------
    DNV-RP-C205 App. C (identification not confirmed, SOURCE.md). Hs [m], Tz [s].
    """
    return _package_table("dnv_worldwide_hs_tz_snoopy.csv", "DNV world-wide (Snoopy)")


def write_scatter(scatter: ScatterDiagram, path, scale=100000.0):
    """Write a scatter diagram as CSV (module format), cells = probability × ``scale`` (atomic write).

    References
    ----------
    IACS Rec. No. 34 (2001) (layout). Hs [m], Tz [s], cells = probability x scale [-].
    """
    path = os.fspath(path)
    lines = ["Hs_m\\Tz_s," + ",".join(f"{t:g}" for t in scatter.tz)]
    for h, row in zip(scatter.hs, scatter.probability):
        lines.append(f"{h:g}," + ",".join(f"{v * scale:.10g}" for v in row))
    with atomic_output(path) as tmp:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write("\n".join(lines) + "\n")
    return path


# --------------------------------------------------------------------------- operational profile
@dataclass
class OperationalProfile:
    """Probabilities of speed and heading, optionally depending on Hs.

    Parameters
    ----------
    forward_speed : array_like, shape (ns,)
        Speeds [m/s]; must be speeds of the RAO Dataset.
    wave_direction : array_like, shape (nd,)
        Headings (principal wave directions relative to the ship) [rad]; RAO headings.
    weights : array_like or callable
        Shape (ns, nd), or (n_hs, ns, nd) together with ``hs`` (one table per Hs bin,
        the nearest bin is used), or a callable ``weights(hs) -> (ns, nd)``.
        Each table is >= 0 and sums to one (within 1e-6).
    hs : array_like, optional
        Hs [m] of the tables when ``weights`` is 3-D.

    Notes
    -----
    IACS Rec. 34 assumes all headings equally likely; :meth:`uniform` builds that.

    References
    ----------
    IACS Rec. No. 34 (2001) (equal heading probabilities); Guedes Soares & Moan (1991).
    """

    forward_speed: np.ndarray
    wave_direction: np.ndarray
    weights: object
    hs: np.ndarray | None = None

    def __post_init__(self):
        self.forward_speed = np.atleast_1d(np.asarray(self.forward_speed, float))
        self.wave_direction = np.atleast_1d(np.asarray(self.wave_direction, float))
        if not callable(self.weights):
            W = np.asarray(self.weights, float)
            shape2 = (self.forward_speed.size, self.wave_direction.size)
            if W.shape == shape2:
                W = W[None]
                if self.hs is not None:
                    raise SpectralInputError("hs given but weights are 2-D", "profile-shape")
            elif W.ndim == 3 and W.shape[1:] == shape2:
                if self.hs is None or np.asarray(self.hs).size != W.shape[0]:
                    raise SpectralInputError("3-D operational weights need hs with one value per table",
                                             "profile-shape")
                self.hs = np.asarray(self.hs, float)
            else:
                raise SpectralInputError(f"operational weights have shape {W.shape}, expected {shape2} or "
                                         f"(n_hs,) + {shape2}", "profile-shape")
            for t in W:
                self._check(t)
            self.weights = W

    @staticmethod
    def _check(t):
        if np.any(~np.isfinite(t)) or np.any(t < 0):
            raise SpectralInputError("operational weights must be finite and >= 0", "profile-negative")
        if abs(t.sum() - 1.0) > 1e-6:
            raise SpectralInputError(f"operational weights sum to {t.sum():.6g}, not 1", "profile-sum")

    @classmethod
    def uniform(cls, forward_speed, wave_direction):
        """Equal weights over the given speeds and headings.

        References
        ----------
        IACS Rec. No. 34 (2001). Speeds [m/s], headings [rad].
        """
        ns, nd = np.atleast_1d(forward_speed).size, np.atleast_1d(wave_direction).size
        return cls(forward_speed, wave_direction, np.full((ns, nd), 1.0 / (ns * nd)))

    def weights_for(self, hs):
        """Weight table (ns, nd) for a sea state of significant height ``hs`` [m].

        References
        ----------
        Guedes Soares & Moan (1991) (Hs-dependent operation).
        """
        if callable(self.weights):
            t = np.asarray(self.weights(float(hs)), float)
            if t.shape != (self.forward_speed.size, self.wave_direction.size):
                raise SpectralInputError(f"weights({hs}) has shape {t.shape}", "profile-shape")
            self._check(t)
            return t
        if self.weights.shape[0] == 1:
            return self.weights[0]
        return self.weights[int(np.argmin(np.abs(self.hs - hs)))]


# --------------------------------------------------------------------------- pure numerics
def longterm_exceedance(levels, m0, nu0, weights):
    """Long-term probability of exceeding ``levels`` per cycle [-] (module formula).

    Parameters
    ----------
    levels : array_like
        Amplitudes x [unit].
    m0, nu0, weights : array_like, same shape (K,)
        Short-term variances [unit²], zero-up-crossing rates [1/s] and
        probabilities of occurrence of the K short terms (sum 1).

    Returns
    -------
    numpy.ndarray, shape of ``levels``

    References
    ----------
    Fukuda (1967); Ochi (1978).
    """
    m0, nu0, w = (np.asarray(v, float).ravel() for v in (m0, nu0, weights))
    keep = (w > 0) & (m0 > 0) & (nu0 > 0)
    m0, nu0, w = m0[keep], nu0[keep], w[keep]
    if m0.size == 0:
        raise SpectralInputError("no short term with a positive variance and weight", "no-short-terms")
    x = np.asarray(levels, float)
    c = w * nu0
    return np.sum(c * np.exp(-x[..., None] ** 2 / (2 * m0)), axis=-1) / c.sum()


def mean_upcrossing_rate(nu0, weights):
    """Long-term mean zero-up-crossing rate :math:`\\bar\\nu=\\sum_kp_k\\nu_{0k}` [1/s].

    References
    ----------
    Fukuda (1967); Rice (1944/45).
    """
    return float(np.sum(np.asarray(weights, float) * np.asarray(nu0, float)))


def cycles_in(years, mean_rate):
    """Number of response cycles in ``years`` [a] at the mean up-crossing rate [1/s] (Julian years).

    References
    ----------
    Fukuda (1967); IACS Rec. No. 34 (2001) (20-25 years).
    """
    y = float(years)
    if not y > 0:
        raise SpectralInputError(f"years must be > 0, got {years!r}", "years")
    return y * SECONDS_PER_YEAR * float(mean_rate)


def longterm_level(probability, m0, nu0, weights):
    """Amplitude x with long-term exceedance :math:`Q(x)=` ``probability`` [unit] (inverse of
    :func:`longterm_exceedance`, Brent's method on :math:`\\ln Q`, relative tolerance 1e-13).

    With ``probability = 1/N`` this is the most probable largest value in N cycles.

    References
    ----------
    Fukuda (1967); Ochi (1978).
    """
    m0, nu0, w = (np.asarray(v, float).ravel() for v in (m0, nu0, weights))
    p = np.atleast_1d(np.asarray(probability, float))
    if np.any(~(p > 0)) or np.any(p > 1):
        raise SpectralInputError("probability levels must be in (0, 1]", "probability")
    smax = np.sqrt(m0[(w > 0) & (nu0 > 0)].max())
    out = np.empty(p.shape)
    for i, pi in enumerate(p.flat):
        if pi >= 1:
            out.flat[i] = 0.0
            continue
        f = lambda x: np.log(longterm_exceedance(x, m0, nu0, w)) - np.log(pi)
        hi = smax * np.sqrt(2 * np.log(1 / pi)) * 1.01 + 1e-300
        out.flat[i] = brentq(f, 0.0, hi, xtol=1e-14 * hi, rtol=1e-13)
    return out.reshape(np.shape(probability))


def _weibull_profile_shape(y):
    """Shape h of the maximum-likelihood Weibull law of ``y`` > 0 (location 0): the root of the
    profile-likelihood equation by Brent's method (xtol 1e-14, rtol 1e-13)."""
    ly = np.log(y)
    lbar = ly.mean()
    ys = y / y.max()

    def eq(h):
        yh = ys ** h
        return np.sum(yh * ly) / np.sum(yh) - 1.0 / h - lbar

    lo, hi = 1e-3, 1.0
    while eq(hi) < 0 and hi < 1e4:
        hi *= 2
    return float(brentq(eq, lo, hi, xtol=1e-14, rtol=1e-13))


def weibull_distribution(samples, *, location=0.0):
    """Maximum-likelihood Weibull law of samples with a fixed location, as a frozen distribution.

    :math:`F(x)=1-\\exp(-((x-x_0)/q)^h)`. The shape h solves the profile-likelihood equation

    .. math:: \\frac{\\sum y_i^h\\ln y_i}{\\sum y_i^h}-\\frac1h-\\overline{\\ln y}=0,\\qquad y_i=x_i-x_0,

    (Brent, to round-off), then :math:`q=(\\overline{y^h})^{1/h}`: the maximiser that
    :meth:`scipy.stats.weibull_min.fit` (``floc=location``) approaches iteratively.

    Parameters
    ----------
    samples : array_like
        Observations (> location) [unit].
    location : float, default 0
        Fixed location :math:`x_0` [unit].

    Returns
    -------
    scipy.stats.rv_continuous_frozen
        ``scipy.stats.weibull_min(c=h, loc=location, scale=q)``; the parameters are in its
        ``kwds`` (``c``, ``loc``, ``scale``).

    Raises
    ------
    SpectralInputError
        Fewer than 3 samples, non-finite samples or samples at or below the location.

    References
    ----------
    Johnson, Kotz & Balakrishnan (1994) Continuous Univariate Distributions 1, §21.6. Samples,
    location and scale [unit]; shape [-].
    """
    x0 = float(location)
    y = np.asarray(samples, float).ravel() - x0
    if y.size < 3 or np.any(~np.isfinite(y)) or np.any(y <= 0):
        raise SpectralInputError("Weibull fit needs at least 3 finite samples above the location", "weibull-samples")
    h = _weibull_profile_shape(y)
    q = float(np.mean(y ** h) ** (1.0 / h))
    from scipy.stats import weibull_min  # ~0.3 s to import: on first use, not at `import stripcore`

    return weibull_min(c=h, loc=x0, scale=q)


def weibull_fit(samples, *, location=0.0):
    """Shape and scale of :func:`weibull_distribution` of the samples (the same parameters).

    Returns
    -------
    shape h [-], scale q [unit] : float
    """
    d = weibull_distribution(samples, location=location)
    return d.kwds["c"], d.kwds["scale"]


def weibull_tail_distribution(levels, exceedance, *, p_range=(1e-9, 1e-2)):
    """Least-squares Weibull law :math:`Q(x)=\\exp(-(x/q)^h)` of an exceedance curve, frozen.

    Straight line :math:`\\ln(-\\ln Q)=h\\ln x-h\\ln q` through the points with
    :math:`Q` in ``p_range`` (the design tail; Guedes Soares & Moan 1991), location 0.

    Parameters
    ----------
    levels : array_like
        Levels x [unit].
    exceedance : array_like
        Exceedance probabilities Q(x) [-].
    p_range : (float, float)
        Probabilities of the points that enter the fit.

    Returns
    -------
    scipy.stats.rv_continuous_frozen
        ``scipy.stats.weibull_min(c=h, loc=0.0, scale=q)``: its ``sf`` is Q.

    References
    ----------
    Guedes Soares & Moan (1991). Levels and scale [unit], shape [-], Q [-].
    """
    x = np.asarray(levels, float).ravel()
    Q = np.asarray(exceedance, float).ravel()
    sel = (Q >= p_range[0]) & (Q <= p_range[1]) & (x > 0)
    if sel.sum() < 2:
        raise SpectralInputError("fewer than two points of the exceedance curve in p_range", "weibull-points")
    A = np.vstack([np.log(x[sel]), np.ones(sel.sum())]).T
    (h, c), *_ = np.linalg.lstsq(A, np.log(-np.log(Q[sel])), rcond=None)
    from scipy.stats import weibull_min

    return weibull_min(c=float(h), loc=0.0, scale=float(np.exp(-c / h)))


def weibull_fit_exceedance(levels, exceedance, *, p_range=(1e-9, 1e-2)):
    """Shape and scale of :func:`weibull_tail_distribution` of an exceedance curve.

    Returns
    -------
    shape h [-], scale q [unit] : float

    References
    ----------
    Guedes Soares & Moan (1991). Levels and scale [unit], shape [-], Q [-].
    """
    d = weibull_tail_distribution(levels, exceedance, p_range=p_range)
    return d.kwds["c"], d.kwds["scale"]


def weibull_exceedance(x, shape, scale, location=0.0):
    """Weibull exceedance :math:`\\exp(-((x-x_0)/q)^h)` [-] (1 below the location).

    References
    ----------
    Johnson, Kotz & Balakrishnan (1994) §21.
    """
    y = np.maximum(np.asarray(x, float) - location, 0.0)
    return np.exp(-(y / scale) ** shape)


@dataclass(frozen=True)
class Gumbel:
    """Gumbel (type I) distribution :math:`F(x)=\\exp(-e^{-(x-u)/\\beta})` of a lifetime maximum.

    A thin wrapper over the frozen :data:`scipy.stats.gumbel_r` ``(loc=u, scale=β)`` in
    :attr:`distribution`; the properties and methods below delegate to it. Levels are in the
    unit of the response [unit], probabilities [-].

    Attributes
    ----------
    location : float
        Mode u [unit] (the most probable largest value).
    scale : float
        β [unit].

    References
    ----------
    Gumbel (1958).
    """

    location: float
    scale: float

    @cached_property
    def distribution(self):
        """``scipy.stats.gumbel_r(loc=location, scale=scale)``, frozen."""
        from scipy.stats import gumbel_r

        return gumbel_r(loc=self.location, scale=self.scale)

    @property
    def mean(self):
        """:math:`u+\\gamma_E\\beta` [unit] (:math:`\\gamma_E` Euler's constant)."""
        return float(self.distribution.mean())

    @property
    def std(self):
        """:math:`\\pi\\beta/\\sqrt6` [unit]."""
        return float(self.distribution.std())

    def cdf(self, x):
        """:math:`F(x)` [-] at levels x [unit]."""
        return self.distribution.cdf(np.asarray(x, float))

    def quantile(self, p):
        """:math:`x_p=u-\\beta\\ln(-\\ln p)` [unit] at probabilities p [-]."""
        return self.distribution.ppf(np.asarray(p, float))


def gumbel_lifetime_maximum(shape, scale, n_cycles, location=0.0) -> Gumbel:
    """Gumbel distribution of the largest of N cycles with a Weibull tail (Gumbel 1958).

    :math:`F_{max}(x)=(1-Q(x))^N\\approx\\exp(-NQ(x))`; linearising :math:`NQ` about the
    mode, for :math:`Q=\\exp(-((x-x_0)/q)^h)`:
    :math:`u=x_0+q(\\ln N)^{1/h}`, :math:`\\beta=\\frac qh(\\ln N)^{1/h-1}`.

    Returns
    -------
    Gumbel
        ``.distribution`` is the frozen ``scipy.stats.gumbel_r(loc=u, scale=β)``.

    References
    ----------
    Gumbel (1958) §5. Shape [-]; scale, location and the result in [unit].
    """
    N = float(n_cycles)
    if not N > 1:
        raise SpectralInputError(f"n_cycles must be > 1, got {n_cycles!r}", "cycles")
    h, q = float(shape), float(scale)
    lnN = np.log(N)
    return Gumbel(location + q * lnN ** (1 / h), q / h * lnN ** (1 / h - 1))


# --------------------------------------------------------------------------- RAO Dataset edge
def short_term_moments(ds, scatter: ScatterDiagram, variables=None, *, spectrum="pm", gamma=3.3,
                       spreading=None, spreading_kind="cosine"):
    """Encounter moments m0 and m2 of every response for every non-empty scatter cell.

    Parameters
    ----------
    ds : xarray.Dataset
        RAO Dataset.
    scatter : ScatterDiagram
    variables : list of str, optional
        Default all responses (plus ``relative_velocity``).
    spectrum : str
        Spectrum family for a cell (Hs, Tz): "pm" (two-parameter, IACS Rec. 34) or "jonswap"
        (Tz converted to Tp exactly for ``gamma``).
    spreading : float, optional
        Spreading exponent s (cosine :math:`\\cos^{2s}`; 1 = cos², Rec. 34); None = long-crested.
        With spreading the heading dim is the principal wave direction.

    Returns
    -------
    xarray.Dataset
        ``v_m0``, ``v_m2`` with dims (sea_state, forward_speed, wave_direction[, x]);
        coords ``hs``, ``tz``, ``probability``, ``hs_index``, ``wave_variance_captured`` on
        ``sea_state`` (fraction of Hs²/16 inside the RAO frequency range: the long-term result
        misses what lies outside); attribute ``wave_variance_captured_weighted``.

    References
    ----------
    Fukuda (1967); IACS Rec. No. 34 (2001) (PM spectrum, cos^2 spreading).
    """
    g, ds, names = checked_responses(ds, variables)
    w = np.asarray(ds.omega, float)
    hs, tz, p, hi = scatter.cells()
    S = np.stack([spectrum_values(w, spectrum, h, tz=t, gamma=gamma) for h, t in zip(hs, tz)])   # (K, n_omega)
    tw = np.zeros_like(w)
    dw = np.diff(w)
    tw[:-1] += dw / 2
    tw[1:] += dw / 2
    U = np.asarray(ds.forward_speed, float)
    mu = np.asarray(ds.wave_direction, float)
    we = np.abs(w[None, None, :] - w[None, None, :] ** 2 / g * U[:, None, None] * np.cos(mu)[None, :, None])
    coverage = 1.0
    if spreading is not None:
        sym = bool(np.all((mu >= -1e-12) & (mu <= np.pi + 1e-12)))
        sw = [spreading_weights(mu, m, spreading, spreading_kind, symmetric=sym) for m in mu]
        Wsp = np.stack([w_ for w_, _ in sw])
        coverage = min(c for _, c in sw)
        warn_if_lumped(mu, mu, [c for _, c in sw], spreading, spreading_kind)
    out = xr.Dataset()
    for n in names:
        v = ds[n].transpose("forward_speed", "wave_direction", "omega", ...)
        H2 = np.abs(v.values) ** 2
        extra = H2.shape[3:]
        for order in (0, 2):
            kern = H2 * (we ** order * tw).reshape(we.shape + (1,) * len(extra))
            m = np.tensordot(S, kern, axes=(1, 2))                  # (K, ns, nd, ...)
            if spreading is not None:
                m = np.moveaxis(np.tensordot(Wsp, m, axes=(1, 2)), 0, 2)
            dims = ("sea_state", "forward_speed", "wave_direction") + tuple(d for d in v.dims[3:])
            out[f"{n}_m{order}"] = (dims, m)
    captured = np.trapezoid(S, w, axis=1) / (hs ** 2 / 16)
    out = out.assign_coords(wave_variance_captured=("sea_state", captured, {"long_name": "trapezoidal integral of "
                                                    "the wave spectrum over the RAO frequencies / (Hs^2/16)"}))
    out = out.assign_coords(sea_state=np.arange(hs.size), hs=("sea_state", hs), tz=("sea_state", tz),
                            probability=("sea_state", p), hs_index=("sea_state", hi),
                            forward_speed=ds.forward_speed, wave_direction=ds.wave_direction)
    if "x" in ds.coords:
        out = out.assign_coords(x=ds.x)
    out.attrs = {"spectrum": spectrum, "gamma": float(gamma) if spectrum == "jonswap" else np.nan,
                 "spreading": np.nan if spreading is None else float(spreading), "g": g,
                 "responses": ", ".join(names),
                 "wave_variance_captured_weighted": float(np.sum(p * captured)),
                 "spreading_coverage_min": float(coverage)}
    return out


PROBABILITY_LEVELS = 10.0 ** -np.arange(1, 11)


def long_term(ds, scatter: ScatterDiagram, profile: OperationalProfile | None = None, *, years=25.0,
              n_cycles=None, variables=None, spectrum="pm", gamma=3.3, spreading=None,
              probability_levels=PROBABILITY_LEVELS, moments=None, rtol=ROUNDOFF_RTOL):
    """Long-term extremes of every response over a scatter diagram and an operational profile.

    Parameters
    ----------
    ds : xarray.Dataset
        RAO Dataset.
    scatter : ScatterDiagram
    profile : OperationalProfile, optional
        Default :meth:`OperationalProfile.uniform` over all RAO speeds and headings.
    years : float, default 25
        Exposure [years] (return period) for the most probable largest value.
    n_cycles : float, optional
        Number of response cycles instead of ``years`` (e.g. 1e8 for the classical
        probability level 1e-8).
    spectrum, gamma, spreading
        As :func:`short_term_moments`.
    probability_levels : array_like
        Exceedance probabilities per cycle for the level table.
    moments : xarray.Dataset, optional
        Precomputed :func:`short_term_moments`.
    rtol : float, default :data:`~stripcore.spectral.statistics.ROUNDOFF_RTOL`
        Round-off level of the variance relative to the largest m0 of each response.

    Returns
    -------
    xarray.Dataset
        For each response ``v`` (dims [x]): ``v_level`` (probability) [unit], the
        amplitude exceeded with that probability per cycle; ``v_most_probable_largest``
        (return level for ``years``: :math:`Q=1/N`); ``v_weibull_shape``, ``v_weibull_scale``
        (fit of Q on 1e-9 .. 1e-2); ``v_gumbel_location``, ``v_gumbel_scale``
        (lifetime maximum from the Weibull tail), ``v_mean_upcrossing_rate``, ``v_n_cycles``,
        and the boolean ``v_defined``. Where a response has zero variance in every sea state (a
        load at a free end of the hull), or only round-off variance (its largest m0 at most
        ``rtol`` times the largest of that response), the levels, fits and rates are
        :data:`~stripcore.spectral.statistics.UNDEFINED_VALUE` (0) and ``v_defined`` is False;
        nothing is NaN.

    Raises
    ------
    SpectralInputError
        Years not finite and > 0, n_cycles not > 1, profile off the RAO grid, bad RAO Dataset or spectrum.

    References
    ----------
    Fukuda (1967); Ochi (1978); Gumbel (1958); IACS Rec. No. 34 (2001).
    """
    if n_cycles is None:
        y = float(years) if np.ndim(years) == 0 else np.nan
        if not (np.isfinite(y) and y > 0):
            raise SpectralInputError(f"years = {years!r} must be finite and > 0", "years")
    else:
        nc = float(n_cycles) if np.ndim(n_cycles) == 0 else np.nan
        if not (np.isfinite(nc) and nc > 1):
            raise SpectralInputError(f"n_cycles must be finite and > 1, got {n_cycles!r}", "cycles")
    if profile is None:
        profile = OperationalProfile.uniform(ds.forward_speed.values, ds.wave_direction.values)
    iu = [int(np.argmin(np.abs(ds.forward_speed.values - u))) for u in profile.forward_speed]
    im = [int(np.argmin(np.abs(ds.wave_direction.values - m))) for m in profile.wave_direction]
    if (np.max(np.abs(ds.forward_speed.values[iu] - profile.forward_speed)) > 1e-9 or
            np.max(np.abs(ds.wave_direction.values[im] - profile.wave_direction)) > 1e-9):
        raise SpectralInputError("operational-profile speeds and headings must be speeds and headings of the RAO "
                                 "Dataset", "profile-grid")
    mom = moments if moments is not None else short_term_moments(ds, scatter, variables, spectrum=spectrum,
                                                                 gamma=gamma, spreading=spreading)
    hs = mom.hs.values
    Wk = np.stack([profile.weights_for(h) for h in hs])                   # (K, ns_p, nd_p)
    pk = mom.probability.values[:, None, None] * Wk
    names = [n[:-3] for n in mom.data_vars if n.endswith("_m0")]
    with_units = with_relative_velocity(ds)          # the responses the moments were taken of, with their units
    levels = np.asarray(probability_levels, float)
    out = xr.Dataset(coords={"probability": ("probability", levels, {"long_name": "exceedance probability per "
                                                                     "cycle"})})
    for n in names:
        m0 = mom[f"{n}_m0"].isel(forward_speed=iu, wave_direction=im)
        m2 = mom[f"{n}_m2"].isel(forward_speed=iu, wave_direction=im)
        other = [d for d in m0.dims if d not in ("sea_state", "forward_speed", "wave_direction")]
        m0v = m0.transpose("sea_state", "forward_speed", "wave_direction", *other).values
        m2v = m2.transpose("sea_state", "forward_speed", "wave_direction", *other).values
        shp = m0v.shape[3:]
        res = {k: np.full(shp, UNDEFINED_VALUE) for k in ("mplv", "h", "q", "u", "b", "nu", "N")}
        if n_cycles is not None:
            res["N"][...] = float(n_cycles)
        lev = np.full(shp + (levels.size,), UNDEFINED_VALUE)
        defined = np.zeros(shp, bool)
        used = (pk > 0).reshape(pk.shape + (1,) * len(shp))
        ref = float(np.max(np.where(used, m0v, 0.0), initial=0.0))
        for idx in np.ndindex(*shp) if shp else [()]:
            a0 = m0v[(Ellipsis,) + idx]
            a2 = m2v[(Ellipsis,) + idx]
            ok = (a0 > 0) & (a2 > 0)
            nu = np.zeros(a0.shape)
            np.divide(a2, a0, out=nu, where=ok)
            nu = np.sqrt(nu) / (2 * np.pi)
            live = (pk > 0) & ok
            if not np.any(live) or not np.max(np.where(live, a0, 0.0)) > rtol * ref:
                continue                     # zero or round-off variance: undefined, left at the fill
            defined[idx] = True
            nub = mean_upcrossing_rate(nu, pk)
            N = cycles_in(years, nub) if n_cycles is None else float(n_cycles)
            lev[idx] = longterm_level(levels, a0, nu, pk)
            mplv = float(longterm_level(1.0 / N, a0, nu, pk))
            pts = np.geomspace(1e-9, 1e-2, 15)
            xs = longterm_level(pts, a0, nu, pk)
            h, q = weibull_fit_exceedance(xs, pts)
            gmb = gumbel_lifetime_maximum(h, q, N)
            res["mplv"][idx], res["h"][idx], res["q"][idx] = mplv, h, q
            res["u"][idx], res["b"][idx], res["nu"][idx], res["N"][idx] = gmb.location, gmb.scale, nub, N
        unit = with_units[n].attrs.get("units", "") if n in with_units else ""
        unit = unit[:-2].strip("() ") if unit.endswith("/m") else unit
        coords_other = {d: mom[d] for d in other if d in mom.coords}
        out[f"{n}_level"] = xr.DataArray(lev, dims=tuple(other) + ("probability",),
                                         coords=coords_other, attrs={"units": unit})
        note = {"ancillary_variables": f"{n}_defined", "undefined_value": UNDEFINED_VALUE,
                "comment": f"{UNDEFINED_VALUE:g} where {n}_defined is false (zero or round-off variance; "
                           "docs/conventions.md \"Undefined statistics\")"}
        out[f"{n}_level"].attrs.update(note)
        for key, suffix, u in (("mplv", "most_probable_largest", unit), ("h", "weibull_shape", "1"),
                               ("q", "weibull_scale", unit), ("u", "gumbel_location", unit),
                               ("b", "gumbel_scale", unit), ("nu", "mean_upcrossing_rate", "1/s"),
                               ("N", "n_cycles", "1")):
            out[f"{n}_{suffix}"] = xr.DataArray(res[key], dims=tuple(other), coords=coords_other,
                                                attrs=dict(note, units=u))
        out[f"{n}_defined"] = xr.DataArray(defined, dims=tuple(other), coords=coords_other,
                                           attrs={"long_name": f"long-term statistics of {n} are defined (variance "
                                                  f"above {rtol:g} of its largest)", "rtol": float(rtol)})
    out.attrs = dict(mom.attrs, years=float(years) if n_cycles is None else np.nan,
                     n_cycles=np.nan if n_cycles is None else float(n_cycles), scatter=scatter.name,
                     long_name="long-term response statistics (short terms weighted by up-crossing rates)")
    return out


__all__ = ["ScatterDiagram", "read_scatter", "write_scatter", "iacs_rec34", "dnv_worldwide", "OperationalProfile",
           "longterm_exceedance", "longterm_level", "mean_upcrossing_rate", "cycles_in", "weibull_fit",
           "weibull_fit_exceedance", "weibull_exceedance", "weibull_distribution", "weibull_tail_distribution",
           "Gumbel", "gumbel_lifetime_maximum",
           "short_term_moments", "long_term", "SECONDS_PER_YEAR", "PROBABILITY_LEVELS"]
