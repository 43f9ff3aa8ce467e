"""N-parameter close-fit conformal mapping fitted to ship-section offsets.

docs/theory.md §2. The map of the exterior of the unit circle onto the fluid,

.. math:: w=y+i\\,d=\\sum_{n=0}^{N}c_n\\,\\chi^{-(2n-1)},\\qquad
          \\chi=i\\,e^{\\alpha}e^{-i\\theta},

traces the half-section on :math:`\\alpha=0,\\ \\theta\\in[0,\\pi/2]` (keel to
waterline):

.. math:: y(\\theta)=\\sum_n(-1)^{n+1}c_n\\sin((2n-1)\\theta),\\qquad
          d(\\theta)=\\sum_n(-1)^{n}c_n\\cos((2n-1)\\theta),

with :math:`y_w=\\sum c_n`, :math:`T=\\sum(-1)^nc_n` and
:math:`A=\\frac{\\pi}{2}\\sum(1-2n)c_n^2` (§2.1).

Algorithm (§2.2)
----------------
Unknowns are the coefficients :math:`c` and one mapping angle
:math:`\\theta_k` per offset :math:`w_k=y_k+i d_k`.  Keel
(:math:`\\theta=0`) and waterline (:math:`\\theta=\\pi/2`) offsets are
matched exactly by the two linear constraints

.. math:: \\mathbf 1^\\top c=y_w,\\qquad ((-1)^n)^\\top c=T ,

so beam and draught are exact to round-off.  Each sweep alternates

1. a **coefficient step**, linear for fixed angles: the constrained least
   squares problem of §2.2 (the KKT system).  It is solved here in its
   equivalent null-space form, :math:`c=c_p+Zu` with
   :math:`c_0=\\tfrac{y_w+T}{2}-\\sum_{n\\ge2\\ \\rm even}c_n`,
   :math:`c_1=\\tfrac{y_w-T}{2}-\\sum_{n\\ge3\\ \\rm odd}c_n`, by an SVD least
   squares solve — this keeps the constraints exact (no Lagrange
   multipliers to round off) and avoids squaring the condition number of
   :math:`S^\\top S`.  The optional area row
   :math:`\\pi\\sum(1-2n)c_n^{\\rm old}c_n=A+\\frac{\\pi}{2}\\sum(1-2n)(c_n^{\\rm old})^2`
   is appended with weight ``area_weight`` (see :func:`fit`);
2. an **angle step**: a few safeguarded Newton steps on
   :math:`f(\\theta)=\\tfrac12|w(\\theta)-w_k|^2` per interior offset,
   clamped to :math:`[0,\\pi/2]` and kept monotone, endpoints fixed.

The plain alternation (docs/theory.md's algorithm) converges linearly, because the
point-to-point residual penalises sliding *along* the contour, which the
angle step then undoes.  Once a sweep has decreased the residual, the
coefficient step here down-weights the tangential part of each residual by
a factor :math:`\\mu` (1 = plain alternation, decreasing tenfold after every
successful sweep to ``1e-6``, raised again tenfold when a sweep fails).
With :math:`\\mu\\to0` this is a Gauss–Newton step on the point-to-curve
distance, which converges in 5–10 sweeps instead of 20–40; a sweep that
does not lower the objective is rejected, so the iteration is monotone and
ends at the same fixed point as the plain alternation (the rounded
rectangle of §2.2 gives the same rms to 4 digits either way).

Starts (§2.2 step 1, §5.10).  ``"lewis"``: angles of the nearest points on
the Lewis form of the section's :math:`(y_w,T,\\sigma)`, all N terms free
from the first sweep.  ``"arc-length"``: angles proportional to arc length;
because those are far from the conformal angles near a bilge, fitting all
N terms to them at once often ends in a looped map (seen on boxy sections),
so this start first iterates with the two Lewis terms only (until the rms
changes by less than 1e-5 of the size, at most 15 sweeps) and then frees all
terms.  The two starts reach the same fit on smooth sections and different
ones on hard sections (bulbs), which is what :func:`fit_best` exploits.  A
fit still looped (root modulus > 1.1) after 30, 40, ... sweeps is stopped:
it would be rejected anyway.

Acceptance (every fit, see :func:`fit` for the numbers and why)
---------------------------------------------------------------
* **univalence**: all roots of :math:`\\sum(2n-1)c_n\\lambda^{N-n}` in
  :math:`|\\lambda|\\le1` (§2.1), *and* the traced half-contour stays in
  :math:`y>0`, :math:`d>0` and does not cross itself (a locally univalent
  map can still overlap itself across the centreline or the waterline);
* **decay** of the coefficients :math:`|a_{2n-1}|=|c_n|/c_0`;
* **residual**: rms and maximum offset distance, and the distance of the
  contour from the offset polyline, relative to :math:`\\max(y_w,T)`; the
  area error; no growth over the iteration;
* **convergence** within ``max_iterations``.

The time a fit and :func:`fit_best` take is in docs/benchmarks.md "Current figures".

A failure raises :class:`~sections.errors.MappingFitError` with a specific
``reason`` (§2.3: detect, do not return silent garbage), so that the caller
can try other settings (:func:`fit_best`, docs/theory.md §5.10) or fall back to the
Frank panel route.
"""
from __future__ import annotations

import math
import time

import numpy as np

from .errors import MappingFitError, SectionsInputError
from . import _conformal_kernels as _kernels
from .geometry import Section, count, real_scalar
from .lewis import lewis_map
from .mapping import ConformalMap

# --------------------------------------------------------------------------- defaults
#: Iteration cap. The safeguarded Gauss–Newton sweeps converge in 5–15 sweeps on
#: smooth sections; the cap leaves room for the slow plain-alternation phase.
DEFAULT_MAX_ITERATIONS = 200
#: Convergence: change of the rms distance per sweep below this times max(y_w, T)
#: (docs/theory.md §2.2 step 4).
DEFAULT_TOLERANCE = 1e-10
#: Weight of the linearised area row (0 switches it off); see :func:`fit`.
DEFAULT_AREA_WEIGHT = 0.0
#: Largest accepted rms offset distance / max(y_w, T). A converged fit of a smooth
#: hull section with 6-12 terms is at 0.02-0.5 %; docs/theory.md §5.10 reports stalled
#: fits at about 20 %. 1 % of the section size changes added mass by about as much.
DEFAULT_MAX_RELATIVE_RMS = 0.01
#: Largest accepted distance of any single offset / max(y_w, T): catches a
#: feature (a bulb, a skeg) that the map misses while the rms stays small.
DEFAULT_MAX_RELATIVE_DEVIATION = 0.04
#: Largest accepted |A_map/A - 1|: a map that misplaces 2 % of the area misrepresents
#: the section even with a small rms (docs/theory.md §5.10: check shape and area, not only B, T).
DEFAULT_MAX_AREA_ERROR = 0.02
#: Univalence: accepted largest root modulus is 1 + this (as ConformalMap.is_univalent).
DEFAULT_UNIVALENCE_TOLERANCE = 1e-9
#: Decay: the largest |a_{2n-1}| of the upper half of the terms may not exceed this.
DEFAULT_MAX_TAIL_COEFFICIENT = 0.2
#: Decay: nor this multiple of the largest |a_{2n-1}| of the lower half (when that is
#: larger than 0.02: nearly circular sections have all a_n ~ 0 and no ratio).
DEFAULT_MAX_TAIL_RATIO = 1.0
#: Newton steps of the angle step per sweep (docs/theory.md: 3-5).
NEWTON_STEPS = 4
#: Term counts tried by :func:`fit_best`, in this order (docs/theory.md §5.10): the most terms
#: first, so that its accepted fit usually ends the search (see :func:`fit_best`).
DEFAULT_TERM_LADDER = (12, 10, 8, 6, 4)
#: Starts tried by :func:`fit_best` for every term count.
STARTS = ("lewis", "arc-length")

_MU_MIN = 1e-6
#: fit_best: rms residuals within this relative difference are a tie (both starts
#: usually reach the same fixed point, equal to ~1e-10).
_TIE = 1e-8
#: fit_best: an accepted fit with the most terms ends the search unless its relative rms is
#: below this (a shape the map represents to round-off, e.g. a Lewis form, where fewer terms
#: tie and are preferred).
_EXACT_RMS = 1e-9
_MU_DECREASE = 0.1
#: From this sweep on, every 10 sweeps, a map whose univalence root exceeds
#: _LOOP_ABORT_MODULUS stops the iteration (it is rejected as looped).
_LOOP_CHECK_FROM = 30
#: Arc-length start: sweeps with the Lewis terms only, until the rms changes by less
#: than _STAGE_TOLERANCE * max(y_w, T) or for _STAGE_SWEEPS sweeps.
_ARC_LENGTH_STAGE = True
_STAGE_TOLERANCE = 1e-5
_STAGE_SWEEPS = 15
_LOOP_ABORT_MODULUS = 1.1
_HALF_PI = 0.5 * np.pi


def minimum_offsets(n_terms: int) -> int:
    """Fewest offsets used for an ``n_terms`` fit: :math:`2N+4` (docs/theory.md §2.2).

    Parameters
    ----------
    n_terms : int
        :math:`N`.

    Returns
    -------
    int
    """
    return 2 * int(n_terms) + 4


#: Most offsets a fit works on: a denser section (a CAD export, thousands of points per station) is first
#: resampled along its polyline to this many points (``info["resampled"]``, ``info["note"]``). The fit
#: needs about 100 K^2 bytes for K offsets (the nearest-point search of the Lewis start, K x (4K + 65)
#: distances and their temporaries: 52 GiB at 42,000 points) and time linear in K per sweep; 400 offsets
#: take 21 MB and well under a second, and resolve a station shape far below the fit's own tolerance.
MAX_FIT_OFFSETS = 400


def default_resample_points(n_terms: int) -> int:
    """Offsets a too-sparse section is resampled to: :math:`\\max(4N+8, 41)`.

    Twice the minimum :math:`2N+4`, so that the pchip interpolant between the
    given offsets (not just the minimum number of points on it) is fitted;
    41 keeps small-:math:`N` fits of a bilge well resolved.

    Parameters
    ----------
    n_terms : int
        :math:`N`.

    Returns
    -------
    int
    """
    return max(4 * int(n_terms) + 8, 41)


# --------------------------------------------------------------------------- kernels
class _Basis:
    """Per-N constants: odd orders k = 2n-1, sign patterns, null-space basis Z."""

    __slots__ = ("n", "k", "k2", "sy", "sd", "Z", "area_w")

    def __init__(self, n_terms):
        n = np.arange(n_terms + 1)
        self.n = n
        self.k = (2 * n - 1).astype(float)
        self.k2 = self.k * self.k
        self.sy = (-1.0) ** (n + 1)          # y(θ) = Σ sy c sin kθ
        self.sd = (-1.0) ** n                # d(θ) = Σ sd c cos kθ
        self.area_w = 0.5 * np.pi * (1 - 2 * n)   # A = Σ area_w c²
        # c = c_p + Z u with u = (c_2..c_N): each free c_m is balanced by c_0
        # (m even) or c_1 (m odd), so Σc and Σ(-1)^n c never change.
        z = np.zeros((n_terms + 1, max(n_terms - 1, 0)))
        for m in range(2, n_terms + 1):
            z[m, m - 2] = 1.0
            z[m % 2, m - 2] = -1.0
        self.Z = z

    def particular(self, yw, t):
        cp = np.zeros(self.n.size)
        cp[0] = 0.5 * (yw + t)
        cp[1] = 0.5 * (yw - t)
        return cp


def _contour(c, theta, b):
    """y, d of the map ``c`` at the angles ``theta`` (:func:`sections._conformal_kernels.contour`)."""
    theta = np.array(theta, dtype=float)
    y = np.empty(theta.size)
    d = np.empty(theta.size)
    _kernels.contour(b.sy * c, b.sd * c, b.k, theta, y, d)
    return y, d


def _angle_step(c, theta, yk, dk, b, steps=NEWTON_STEPS):
    """Safeguarded Newton on f = |w(θ)-w_k|²/2 for every offset (docs/theory.md §2.2 step 3).

    f' = (y-y_k) y_θ + (d-d_k) d_θ, f'' = |w_θ|² + (y-y_k) y_θθ + (d-d_k) d_θθ.
    Where f'' is not safely positive (far from the contour, or near a point
    of high curvature) the Gauss–Newton curvature |w_θ|² is used instead, and
    a step is halved (at most 3 times) until f decreases, so no offset jumps to
    a far branch; steps are limited to 0.2 rad and stop when all are below 1e-13.
    The endpoints stay at 0 and π/2 and the angles are made non-decreasing (an
    offset may not overtake its predecessor). The numba kernel
    :func:`sections._conformal_kernels.angle_step` does the work.
    """
    return _kernels.angle_step(np.array(c, dtype=float), b.sy, b.sd, b.k, np.array(theta, dtype=float),
                               np.array(yk, dtype=float), np.array(dk, dtype=float), int(steps))


def _coefficient_step(c_old, theta, yk, dk, yw, t, area, b, mu, area_scale, n_active=None):
    """Constrained least squares for c at fixed angles (docs/theory.md §2.2 step 2).

    Interior offsets only: the keel and waterline rows are satisfied
    identically by the constraints.  ``mu`` < 1 down-weights the residual
    component tangential to the current contour (see module docstring).
    ``n_active`` < N frees only c_0..c_{n_active} (the others stay 0).
    Solved by :func:`sections._conformal_kernels.coefficient_step` (Householder
    QR); NaN coefficients if the state is not finite or the matrix is
    numerically rank-deficient.
    """
    n_active = b.n.size - 1 if n_active is None else int(n_active)
    return _kernels.coefficient_step(np.array(c_old, dtype=float), np.array(theta, dtype=float), yk, dk, float(yw), float(t),
                                     float(area), b.sy, b.sd, b.k, b.area_w, float(mu), float(area_scale),
                                     n_active)


# --------------------------------------------------------------------------- checks
def _geometric_univalence(c, b, n_check):
    """Traced half-contour: y > 0 off the keel, d > 0 off the waterline, no self-crossing.

    Returns a message, or None if the contour is simple.  Together with the
    root test this is Darboux's condition: an analytic map whose boundary
    image is a simple closed curve is one-to-one.  The full closed contour is
    the half-contour and its mirror images in the centreline and waterline,
    so it is simple iff the half-contour is simple and stays in its quadrant.
    """
    theta = np.linspace(0.0, _HALF_PI, n_check)
    y, d = _contour(c, theta, b)
    scale = max(abs(y[-1]), abs(d[0]))
    tol = 1e-9 * scale
    if (y[1:] < -tol).any():
        i = int(np.argmax(y[1:] < -tol)) + 1
        return f"contour crosses the centreline (y={y[i]:.4g} m at theta={theta[i]:.4f})"
    if (d[:-1] < -tol).any():
        i = int(np.argmax(d[:-1] < -tol))
        return f"contour rises above the waterline (d={d[i]:.4g} m at theta={theta[i]:.4f})"
    i, j = _kernels.first_self_crossing(y, d)
    if i >= 0:
        return (f"contour crosses itself (segments near theta={theta[i]:.4f} "
                f"and {theta[j]:.4f})")
    return None


def _decay_problem(a, max_tail, max_ratio):
    """Message if |a_{2n-1}| (n >= 1) does not decay, else None."""
    a = np.abs(a[1:])
    if a.size < 3:
        return None
    half = (a.size + 1) // 2
    head = a[:half].max()
    tail = a[half:].max()
    if tail > max_tail:
        return f"tail coefficient max|a| = {tail:.3g} > {max_tail:g}"
    if head > 0.02 and tail > max_ratio * head:
        return f"tail coefficients (max|a| = {tail:.3g}) exceed the leading ones ({head:.3g})"
    return None


def _section_label(section):
    return repr(section.name) if section.name else "<unnamed section>"


# --------------------------------------------------------------------------- fit
def fit(section: Section, n_terms: int = 10, *, max_iterations: int = DEFAULT_MAX_ITERATIONS,
        tolerance: float = DEFAULT_TOLERANCE, area_weight: float = DEFAULT_AREA_WEIGHT,
        start: str = "lewis", max_relative_rms: float = DEFAULT_MAX_RELATIVE_RMS,
        max_relative_deviation: float = DEFAULT_MAX_RELATIVE_DEVIATION,
        max_area_error: float = DEFAULT_MAX_AREA_ERROR,
        univalence_tolerance: float = DEFAULT_UNIVALENCE_TOLERANCE,
        max_tail_coefficient: float = DEFAULT_MAX_TAIL_COEFFICIENT,
        max_tail_ratio: float = DEFAULT_MAX_TAIL_RATIO,
        resample: int | None = None) -> ConformalMap:
    """Fit an N-term close-fit conformal map to the offsets of a section (docs/theory.md §2.2).

    Minimises the sum of squared distances :math:`\\sum_k|w(\\theta_k)-w_k|^2`
    from the offsets :math:`w_k=y_k+i d_k` to the contour

    .. math:: w(\\theta)=\\sum_{n=0}^{N}c_n\\,(i e^{-i\\theta})^{-(2n-1)}

    over the coefficients :math:`c_n` [m] and the angles :math:`\\theta_k`,
    subject to :math:`\\sum c_n=y_w` and :math:`\\sum(-1)^nc_n=T` (beam and
    draught exact), by alternating least squares (see the module docstring
    for the algorithm and its Gauss–Newton acceleration).

    Parameters
    ----------
    section : Section
        Half-section offsets, keel to waterline. Sections with fewer than
        :math:`2N+4` offsets (:func:`minimum_offsets`) are first resampled
        with a pchip interpolant to :func:`default_resample_points` offsets,
        recorded in ``info["resampled"]``.
    n_terms : int, default 10
        :math:`N\\ge1`, the number of coefficients beyond :math:`c_0`
        (2 is a Lewis-type map, terms up to :math:`a_{2N-1}`).
    max_iterations : int, default 200
        Sweeps (coefficient step + angle step) before giving up with reason
        ``"not-converged"``.
    tolerance : float, default 1e-10
        Converged when the rms distance changes by less than
        ``tolerance * max(y_w, T)`` in a sweep (docs/theory.md §2.2 step 4).
    area_weight : float, default 0
        Weight :math:`w_A` of the linearised area row. The row is scaled so
        that the penalty is :math:`w_A^2K\\,(\\max(y_w,T)\\,\\Delta A/A)^2`
        for :math:`K` interior offsets: ``area_weight = 1`` prices a
        relative area error :math:`\\epsilon` like an rms offset error of
        :math:`\\epsilon\\max(y_w,T)`. Off by default: a converged close fit
        already matches the area to better than 0.1 % on smooth sections
        (the rounded rectangle of §2.2), and the polygon area of sparse
        offsets is itself biased low on curved sections.
    start : {"lewis", "arc-length"}
        Initial angles: nearest points on the Lewis form of the section's
        :math:`(y_w,T,\\sigma)` (σ clipped into the Lewis range), or
        proportional to arc length along the offsets (then the first sweeps
        fit the two Lewis terms only, see the module docstring). The
        coefficients start from the Lewis values in both cases (docs/theory.md §2.2
        step 1).
    max_relative_rms : float, default 0.01
        Reject (reason ``"residual"``) if the rms distance exceeds this times
        :math:`\\max(y_w,T)`. Good fits of ship sections are at 0.02–0.5 %;
        stalled fits at ~20 % (docs/theory.md §5.10); 1 % of the section size moves
        added mass by roughly 1–2 %.
    max_relative_deviation : float, default 0.04
        Reject (``"residual"``) if any offset lies farther than this times
        :math:`\\max(y_w,T)` from the contour: a bulb or skeg the map misses
        is a local misfit that the rms can hide. The same bound applies to
        the contour *between* the offsets (its distance from the offset
        polyline, ``info["max_contour_deviation"]``).
    max_area_error : float, default 0.02
        Reject (``"residual"``) if :math:`|A_{\rm map}/A-1|` exceeds this
        (docs/theory.md §5.10: a fit must not misrepresent the area). Good fits are
        within 0.1 % on smooth sections and within 1 % on bulbous bows.
    univalence_tolerance : float, default 1e-9
        Reject (``"not-univalent"``) if a root of
        :math:`\\sum(2n-1)c_n\\lambda^{N-n}` has :math:`|\\lambda|>1+` this,
        or if the traced contour crosses itself, the centreline or the
        waterline.
    max_tail_coefficient, max_tail_ratio : float, default 0.2 and 1.0
        Reject (``"coefficients-not-decaying"``) if, of the
        :math:`|a_{2n-1}|=|c_n|/c_0`, the largest in the upper half of the
        terms exceeds ``max_tail_coefficient``, or exceeds ``max_tail_ratio``
        times the largest in the lower half (when that is > 0.02). Smooth
        ship sections have tails of 1e-3–2e-2; diverging fits of bulbs and
        looped maps show tails of order 1 with alternating signs.
    resample : int, optional
        Resample (pchip, clustered at bilge and waterline) to this many
        offsets regardless of the count given (at least :math:`2N+4`).

    Returns
    -------
    ConformalMap
        ``info`` holds ``method="conformal"``, ``n_terms``, ``start``,
        ``rms_residual`` [m] (rms distance of the offsets used from the
        contour at the fitted angles; endpoints included, they are exact),
        ``relative_rms_residual`` (over :math:`\\max(y_w,T)`),
        ``max_residual`` [m], ``relative_max_residual``, ``area_error``
        (:math:`A_{\\rm map}/A-1`, :math:`A` the polygon area of the offsets
        used), ``iterations``, ``converged``, ``max_root_modulus``,
        ``area_weight``, ``tolerance``, ``n_offsets``, ``resampled`` and,
        when resampled, ``n_offsets_input``, ``input_rms_residual`` [m]
        (rms distance of the *given* offsets from the contour) and
        ``input_area_error`` (against the polygon of the given offsets),
        ``max_contour_deviation`` [m] (largest distance of the contour from
        the offset polyline), ``fit_time`` [s] and ``section`` (the
        section's name).

    Raises
    ------
    MappingFitError
        With ``reason`` ``"not-univalent"``, ``"coefficients-not-decaying"``,
        ``"residual"`` or ``"not-converged"`` (in that priority; the message
        lists every failed check with its numbers and names the section), or
        ``"too-few-offsets"`` if fewer than :math:`2N+4` offsets remain after
        resampling. The exception has an ``info`` attribute (the diagnostics
        above plus ``coefficients``) for callers that rank failed attempts.
    TypeError, ValueError
        For a non-Section input or invalid options.

    Examples
    --------
    >>> import sections
    >>> from sections.conformal import fit
    >>> sec = sections.Section.rectangle(2.0, 0.8, n=30, bilge_radius=0.2)
    >>> m = fit(sec, 10)
    >>> abs(m.half_breadth - 1.0) < 1e-12, m.info["relative_rms_residual"] < 1e-3
    (True, True)
    """
    t_start = time.perf_counter()
    n_terms = _checked_fit_options(section, n_terms, start, max_iterations, tolerance, max_relative_rms,
                                   max_relative_deviation, max_area_error, max_tail_coefficient,
                                   max_tail_ratio, area_weight, univalence_tolerance)
    label = _section_label(section)
    used, resampled = _offsets_to_fit(section, n_terms, resample, label)
    yk = np.array(used.y, dtype=float)
    dk = np.array(used.depth, dtype=float)
    yw, t, area = used.half_breadth, used.draft, used.area
    size = max(yw, t)
    b = _Basis(n_terms)
    area_scale = float(area_weight) * size * math.sqrt(yk.size - 2) / area if area_weight > 0 else 0.0
    problem = _FitProblem(yk, dk, yw, t, area, size, b, area_scale)
    c, theta = _starting_map(problem, used.area_coefficient, n_terms, start)
    sweep = _alternate(problem, c, theta, n_terms, start, max_iterations, tolerance)
    coef = sweep.c.copy()
    info = {
        "method": "conformal", "section": section.name, "n_terms": n_terms, "start": start,
        "rms_residual": float(sweep.rms), "relative_rms_residual": float(sweep.rms / size),
        "max_residual": float(np.sqrt(sweep.dist2).max()),
        "relative_max_residual": float(np.sqrt(sweep.dist2).max() / size),
        "iterations": sweep.iterations, "converged": sweep.converged, "area_weight": float(area_weight),
        "tolerance": float(tolerance), "n_offsets": int(yk.size), "resampled": resampled,
    }
    mapping, failures = _acceptance(problem, coef, sweep, info, n_terms, tolerance, max_relative_rms,
                                    max_relative_deviation, max_area_error, univalence_tolerance,
                                    max_tail_coefficient, max_tail_ratio)
    if resampled:
        info["n_offsets_input"] = section.n_points
        if section.n_points > used.n_points:
            info["note"] = (f"{section.n_points} offsets resampled to {used.n_points} along the polyline "
                            f"for the fit (MAX_FIT_OFFSETS)")
        if mapping is not None:
            info["input_rms_residual"] = _input_rms(mapping, section, b)
            # the polygon area of sparse offsets is itself a coarse estimate
            # (a few % on hollow ends), hence reported, not tested
            info["input_area_error"] = float(mapping.area / section.area - 1.0)
    info["fit_time"] = time.perf_counter() - t_start
    if failures:
        reason = failures[0][0]
        msg = (f"conformal fit of {label} (N={n_terms}, start={start}, B={2 * yw:.4g} m, "
               f"T={t:.4g} m, sigma={used.area_coefficient:.4g}) failed: "
               + "; ".join(m for _, m in failures))
        err = MappingFitError(msg, reason)
        err.info = dict(info, coefficients=coef, reason=reason, message=msg)
        raise err
    return ConformalMap(coef, info)


def _checked_fit_options(section, n_terms, start, max_iterations, tolerance, max_relative_rms,
                         max_relative_deviation, max_area_error, max_tail_coefficient, max_tail_ratio,
                         area_weight, univalence_tolerance) -> int:
    """Validate the arguments of :func:`fit`; return ``n_terms`` as an int."""
    if not isinstance(section, Section):
        raise TypeError(f"conformal.fit: section must be a sections.Section, got {type(section).__name__}")
    n_terms = count(n_terms, "n_terms", 1, "conformal.fit")
    if start not in STARTS:
        raise SectionsInputError(f"conformal.fit: start must be one of {STARTS}, got {start!r}")
    count(max_iterations, "max_iterations", 1, "conformal.fit")
    for name, v in (("tolerance", tolerance), ("max_relative_rms", max_relative_rms),
                    ("max_relative_deviation", max_relative_deviation), ("max_area_error", max_area_error),
                    ("max_tail_coefficient", max_tail_coefficient), ("max_tail_ratio", max_tail_ratio)):
        if not (np.isfinite(real_scalar(v, name, "conformal.fit")) and v > 0):
            raise SectionsInputError(f"conformal.fit: {name} must be positive and finite, got {v!r}")
    for name, v in (("area_weight", area_weight), ("univalence_tolerance", univalence_tolerance)):
        if not (np.isfinite(real_scalar(v, name, "conformal.fit")) and v >= 0):
            raise SectionsInputError(f"conformal.fit: {name} must be >= 0 and finite, got {v!r}")
    return int(n_terms)


def _offsets_to_fit(section, n_terms, resample, label):
    """The offsets the fit works on, and whether they were resampled (pchip between the given ones).

    Sections with fewer than :math:`2N+4` offsets are resampled to
    :func:`default_resample_points`, sections with more than :data:`MAX_FIT_OFFSETS`
    to that many along their polyline; ``resample`` forces a count (at most
    :data:`MAX_FIT_OFFSETS`).
    """
    needed = minimum_offsets(n_terms)
    used = section
    resampled = False
    if resample is not None:
        resample = count(resample, "resample", 2, "conformal.fit")
        if resample > MAX_FIT_OFFSETS:
            raise SectionsInputError(f"conformal.fit: resample must be at most {MAX_FIT_OFFSETS} offsets "
                             f"(sections.conformal.MAX_FIT_OFFSETS: memory), got {resample!r}")
        used = section.resample(max(int(resample), needed), interpolation="pchip")
        resampled = True
    elif section.n_points < needed:
        used = section.resample(default_resample_points(n_terms), interpolation="pchip")
        resampled = True
    elif section.n_points > MAX_FIT_OFFSETS:
        # along the given polyline (linear: dense offsets are the shape), clustered like the default
        used = section.resample(MAX_FIT_OFFSETS, interpolation="linear")
        resampled = True
    if used.n_points < needed:  # resample drops coincident points; never seen, but be explicit
        raise MappingFitError(
            f"conformal fit of {label}: {used.n_points} offsets after resampling, an {n_terms}-term "
            f"fit needs at least {needed} (2N+4)", "too-few-offsets")
    return used, resampled


class _FitProblem:
    """The offsets :math:`w_k=y_k+id_k`, their particulars and the objective of the fit (§2.2)."""

    def __init__(self, yk, dk, yw, t, area, size, b, area_scale):
        self.yk, self.dk, self.yw, self.t, self.area, self.size = yk, dk, yw, t, area, size
        self.b, self.area_scale = b, area_scale

    def objective(self, cc, th):
        """:math:`\\sum_k|w(\\theta_k)-w_k|^2` (plus the area penalty), and the squared distances."""
        dist2 = np.empty(self.yk.size)
        f = _kernels.objective(np.array(cc, dtype=float), np.array(th, dtype=float),
                               self.yk, self.dk, self.b.sy, self.b.sd, self.b.k, self.b.area_w, float(self.area),
                               float(self.area_scale), dist2)
        return float(f), dist2


def _starting_map(problem, area_coefficient, n_terms, start):
    """Start of the fit, docs/theory.md §2.2 step 1: Lewis coefficients and the starting angles.

    The coefficients are those of the Lewis form of :math:`(y_w, T, \\sigma)`
    (σ clipped into the Lewis range; an ellipse for :math:`N=1`). The angles
    are proportional to arc length along the offsets (``"arc-length"``) or
    those of the nearest points on the Lewis contour refined by the angle
    step (``"lewis"``).
    """
    yk, dk, b = problem.yk, problem.dk, problem.b
    if n_terms == 1:  # two coefficients, fixed by the constraints: an ellipse
        c = b.particular(problem.yw, problem.t)
    else:
        lew = lewis_map(problem.yw, problem.t, area_coefficient, clip=True).coefficients
        c = np.zeros(n_terms + 1)
        c[:3] = lew
    seg = np.hypot(np.diff(yk), np.diff(dk))
    s_arc = np.concatenate([[0.0], np.cumsum(seg)])
    theta = _HALF_PI * s_arc / s_arc[-1]
    if start == "lewis":
        grid = np.linspace(0.0, _HALF_PI, 4 * yk.size + 65)
        theta = _angle_step(c, _kernels.nearest_angles(c, b.sy, b.sd, b.k, grid, yk, dk), yk, dk, b)
    return c, theta


class _Sweeps:
    """State of the alternating least squares: the map, the angles and the stopping record."""

    def __init__(self, c, theta, f, dist2):
        self.c, self.theta, self.f, self.dist2 = c, theta, f, dist2
        self.rms_start = self.rms = math.sqrt(dist2.mean())
        self.converged = False
        self.growth = 0        # plain-alternation sweeps that raised the objective (clamped angles, area row)
        self.iterations = 0
        self.stopped_looped = False


def _alternate(problem, c, theta, n_terms, start, max_iterations, tolerance) -> _Sweeps:
    """Alternating least squares, docs/theory.md §2.2 steps 2–4, with the Gauss–Newton safeguard.

    Each sweep takes the coefficient step (:func:`_coefficient_step`, damped
    by :math:`\\mu`) and the angle step (:func:`_angle_step`); a sweep that
    lowers the objective is kept and :math:`\\mu` shrinks, otherwise
    :math:`\\mu` grows toward the plain alternation (:math:`\\mu=1`), which
    is always kept. Stops when the rms distance changes by at most
    ``tolerance * max(y_w, T)`` (converged), after 5 sweeps that raised the
    objective, when the map is still looped late (see
    :data:`_LOOP_CHECK_FROM`), or after ``max_iterations``.
    """
    yk, dk, b, size = problem.yk, problem.dk, problem.b, problem.size
    c = np.array(c, dtype=float)
    theta = np.array(theta, dtype=float)
    f_cur, dist2 = problem.objective(c, theta)
    st = _Sweeps(c, theta, f_cur, dist2)
    # Arc-length angles are far from the conformal ones near a bilge; fitting
    # all N terms to them at once often lands in a looped basin (boxy
    # sections). So that start first fits the two Lewis terms, then all.
    active = 2 if (start == "arc-length" and n_terms > 2 and _ARC_LENGTH_STAGE) else n_terms
    mu = 1.0
    stage_sweeps = 0
    sy, sd, k, area_w, area_scale = b.sy, b.sd, b.k, b.area_w, float(problem.area_scale)
    yw, t, area = float(problem.yw), float(problem.t), float(problem.area)
    dist2_try = np.empty(yk.size)
    for st.iterations in range(1, max_iterations + 1):
        stage_sweeps += 1
        c_try = _kernels.coefficient_step(st.c, st.theta, yk, dk, yw, t, area, sy, sd, k, area_w, mu,
                                          area_scale, active)
        ok = bool(c_try[0] > 0 and np.isfinite(c_try).all())
        if ok:
            th_try = _kernels.angle_step(c_try, sy, sd, k, st.theta, yk, dk, NEWTON_STEPS)
            f_try = _kernels.objective(c_try, th_try, yk, dk, sy, sd, k, area_w, area, area_scale, dist2_try)
            ok = math.isfinite(f_try)
        if ok and (f_try <= st.f * (1 + 1e-13) or mu >= 1.0):
            if f_try > st.f * (1 + 1e-13):
                st.growth += 1   # plain alternation is accepted even so: it is the reference step
            else:
                st.growth = 0
            rms_new = math.sqrt(dist2_try.sum() / dist2_try.size)
            change = abs(st.rms - rms_new)
            st.c, st.theta, st.f, st.rms = c_try, th_try, f_try, rms_new
            st.dist2, dist2_try = dist2_try, st.dist2
            mu = max(_MU_DECREASE * mu, _MU_MIN)
            if active < n_terms:
                if change <= _STAGE_TOLERANCE * size or stage_sweeps >= _STAGE_SWEEPS:
                    active, mu = n_terms, 1.0
                continue
            if change <= tolerance * size:
                st.converged = True
                break
            if st.growth >= 5:
                break
        else:
            mu = min(10.0 * mu, 1.0)   # fall back toward the plain alternation
        if st.iterations >= _LOOP_CHECK_FROM and st.iterations % 10 == 0 and np.all(np.isfinite(st.c)):
            # A fit that is still looped this late has settled in a looped basin
            # (seen on bulbs and on arc-length starts of boxy sections): stop
            # early, the acceptance test below rejects it anyway.
            if ConformalMap(st.c).max_root_modulus() > _LOOP_ABORT_MODULUS:
                st.stopped_looped = True
                break
    return st


def _acceptance(problem, coef, sweep, info, n_terms, tolerance, max_relative_rms, max_relative_deviation,
                max_area_error, univalence_tolerance, max_tail_coefficient, max_tail_ratio):
    """Validity checks of a fitted map (docs/theory.md §2.2, §5.10), in priority order.

    Univalence (root modulus and the traced contour), decay of the
    coefficients, rms and largest offset distance, area, the contour between
    the offsets, growth of the residual, convergence. Adds ``area_error``,
    ``max_root_modulus`` and ``max_contour_deviation`` to ``info``; returns
    the map (None if its coefficients are invalid) and the list of
    ``(reason, message)`` failures.
    """
    yk, dk, b, size, area = problem.yk, problem.dk, problem.b, problem.size, problem.area
    rms_cur, dist = sweep.rms, np.sqrt(sweep.dist2)
    failures = []  # (reason, message) in priority order
    mapping = None
    if np.all(np.isfinite(coef)) and coef[0] > 0:
        mapping = ConformalMap(coef)
        info["area_error"] = float(mapping.area / area - 1.0)
        info["max_root_modulus"] = mapping.max_root_modulus()
        if info["max_root_modulus"] > 1.0 + univalence_tolerance:
            failures.append(("not-univalent", f"the map loops: univalence root |lambda| = "
                             f"{info['max_root_modulus']:.6g} > 1"))
        else:
            geo = _geometric_univalence(coef, b, max(16 * n_terms + 33, 2 * yk.size + 1))
            if geo:
                failures.append(("not-univalent", f"the map is not one-to-one: {geo}"))
        dec = _decay_problem(mapping.normalised_coefficients, max_tail_coefficient, max_tail_ratio)
        if dec:
            failures.append(("coefficients-not-decaying", f"coefficients do not decay: {dec}"))
    else:
        info["area_error"] = float("nan")
        info["max_root_modulus"] = float("nan")
        failures.append(("not-converged", f"coefficients became invalid (c_0 = {coef[0]:.4g} m)"))
    if not np.isfinite(rms_cur) or rms_cur > max_relative_rms * size:
        failures.append(("residual", f"rms offset distance {rms_cur:.4g} m = {rms_cur / size:.3%} of "
                         f"max(y_w, T) > {max_relative_rms:.3%}"))
    if dist.max() > max_relative_deviation * size:
        i = int(np.argmax(dist))
        failures.append(("residual", f"offset {i} (y={yk[i]:.4g} m, d={dk[i]:.4g} m) is "
                         f"{dist[i]:.4g} m = {dist[i] / size:.3%} of max(y_w, T) from the contour "
                         f"> {max_relative_deviation:.3%}"))
    if mapping is not None and abs(info["area_error"]) > max_area_error:
        failures.append(("residual", f"map area {mapping.area:.5g} m^2 is {info['area_error']:+.2%} off the "
                         f"section area {area:.5g} m^2 (limit {max_area_error:.2%})"))
    if mapping is not None:
        # the contour between the offsets: a map can pass through every offset
        # and still bulge or wiggle between them (sparse offsets at a bulb)
        th_chk = np.linspace(0.0, _HALF_PI, 8 * n_terms + 4 * yk.size + 1)
        py, pd = _contour(coef, th_chk, b)
        gap = _kernels.polyline_distance(py, pd, yk, dk)
        info["max_contour_deviation"] = float(gap.max())
        if gap.max() > max_relative_deviation * size:
            i = int(np.argmax(gap))
            failures.append(("residual", f"the contour strays {gap[i]:.4g} m = {gap[i] / size:.3%} of "
                             f"max(y_w, T) from the offset polyline (at y={py[i]:.4g} m, d={pd[i]:.4g} m) "
                             f"> {max_relative_deviation:.3%}"))
    if np.isfinite(sweep.rms_start) and rms_cur > sweep.rms_start * (1.0 + 1e-9):
        failures.append(("residual", f"the rms distance grew from {sweep.rms_start:.4g} m at the start to "
                         f"{rms_cur:.4g} m"))
    if sweep.growth >= 5:
        failures.append(("residual", f"residual grew in {sweep.growth} consecutive sweeps "
                         f"(rms {rms_cur:.4g} m)"))
    if sweep.stopped_looped:
        failures.append(("not-converged", f"stopped at sweep {sweep.iterations}: the map was still looped"))
    elif not sweep.converged and sweep.growth < 5:
        failures.append(("not-converged", f"no convergence in {sweep.iterations} sweeps "
                         f"(rms {rms_cur:.4g} m, tolerance {tolerance:g} x {size:.4g} m)"))
    return mapping, failures


#: Most offsets :func:`_input_rms` measures (a denser section: every k-th offset, an rms estimate).
_INPUT_RMS_POINTS = 4000


def _input_rms(mapping, section, b):
    """rms distance [m] of a section's own offsets from the contour of ``mapping``."""
    c = np.array(mapping.coefficients, dtype=float)
    yk = np.array(section.y, dtype=float)
    dk = np.array(section.depth, dtype=float)
    if yk.size > _INPUT_RMS_POINTS:   # a dense section: the rms over every k-th offset (and the last)
        pick = np.unique(np.append(np.arange(0, yk.size, -(-yk.size // _INPUT_RMS_POINTS)), yk.size - 1))
        yk, dk = yk[pick], dk[pick]
    grid = np.linspace(0.0, _HALF_PI, 513)
    th = _angle_step(c, _kernels.nearest_angles(c, b.sy, b.sd, b.k, grid, yk, dk), yk, dk, b)
    y, d = _contour(c, th, b)
    return float(np.sqrt(np.mean((y - yk) ** 2 + (d - dk) ** 2)))


# --------------------------------------------------------------------------- fit_best
def fit_best(section: Section, n_terms=DEFAULT_TERM_LADDER, *, starts=STARTS,
             good_enough: float | None = None, exhaustive: bool = False, **options) -> ConformalMap:
    """Best acceptable close fit over several term counts and starts (docs/theory.md §5.10).

    Runs :func:`fit` for every ``N`` in ``n_terms`` and every start in
    ``starts`` (N outer, in the order given) and returns, among the fits
    that pass all of :func:`fit`'s acceptance checks (univalent, decaying,
    residual within bounds, converged), the one with the **lowest rms
    offset distance**; ties (within 1e-8 relative: both starts often reach the
    same fixed point) go to fewer terms, then to the earlier start. The rms is the criterion because every accepted map
    already has exact :math:`y_w, T` and passed the shape checks; among them
    the one closest to the offsets best represents the hull (the area
    follows the contour).

    The search ends early once every start of the **largest** ``N`` of the
    ladder has been tried and one of them was accepted with a relative rms
    above 1e-9: an N-term map is a special case of a map with more terms, so
    fewer terms cannot fit closer at a converged optimum, and on the
    stations of the embedded Series 60, Wigley and KCS hulls (148 stations)
    no fewer-term fit ever did. The default ladder starts with its largest
    ``N``, so one or two attempts usually decide (docs/benchmarks.md).
    Fewer terms are tried when no largest-N fit is accepted, and when the
    shape is fitted to round-off (a fewer-term fit then ties and is
    preferred); ``exhaustive=True`` always runs every attempt.
    Parameters
    ----------
    section : Section
        Half-section offsets. If it has fewer than :math:`2N_{\\max}+4`
        offsets it is resampled once (pchip, :func:`default_resample_points`
        of the largest N) and every attempt fits the same resampled offsets,
        so that their residuals compare like with like.
    n_terms : int or sequence of int, default (12, 10, 8, 6, 4)
        Term counts to try.
    starts : sequence of {"lewis", "arc-length"}
        Starts to try for each term count.
    good_enough : float, optional
        If given, stop at the first accepted fit whose relative rms residual
        is at most this (saves time in strip theory; the result is then the
        first good fit, not necessarily the best).
    exhaustive : bool, default False
        Run every attempt even after an accepted fit with the most terms.
    **options
        Passed to :func:`fit` (thresholds, ``area_weight``, ...).

    Returns
    -------
    ConformalMap
        The chosen fit; its ``info`` adds ``attempts`` (a tuple of dicts with
        ``n_terms``, ``start``, ``status`` = ``"accepted"`` or the failure
        reason, ``relative_rms_residual``, ``max_root_modulus``,
        ``iterations``; only the attempts made) and ``selection`` (the rule).

    Raises
    ------
    MappingFitError
        If no attempt is acceptable, with the ``reason`` of the best failed
        attempt (lowest relative rms among attempts that produced finite
        coefficients) and a message listing every attempt. The exception's
        ``attempts`` attribute holds the same records.
    """
    n_terms, starts = _checked_ladder(n_terms, starts)
    n_max = max(n_terms)
    stopped = False
    if (options.get("resample") is None and isinstance(section, Section)
            and section.n_points < minimum_offsets(max(n_terms))):
        # resample once for all attempts (same offsets for every N), so that
        # their residuals are comparable
        options = dict(options, resample=default_resample_points(max(n_terms)))
    attempts = []
    best = None
    failed = []
    for n in n_terms:
        for st in starts:
            rec, m, exc = _attempt(section, n, st, options)
            attempts.append(rec)
            if m is None:
                failed.append((rec, exc))
                continue
            if _better(m, best):
                best = m
            if good_enough is not None and m.info["relative_rms_residual"] <= good_enough:
                break
        if good_enough is not None and best is not None and best.info["relative_rms_residual"] <= good_enough:
            break
        if (not exhaustive and n == n_max and best is not None and best.n_terms == n_max
                and best.info["relative_rms_residual"] > _EXACT_RMS):
            stopped = True
            break
    if best is None:
        raise _no_acceptable_fit(section, attempts, failed)
    info = dict(best.info)
    info["attempts"] = tuple(attempts)
    info["selection"] = "lowest rms offset distance among accepted fits (ties: fewer terms)"
    if stopped:
        info["selection"] += f"; the search ended at an accepted fit with the most terms (N={n_max})"
    return ConformalMap(best.coefficients, info)


def _checked_ladder(n_terms, starts):
    """The term counts and starts of :func:`fit_best` as non-empty tuples (validated)."""
    if isinstance(n_terms, (int, np.integer)):
        n_terms = (int(n_terms),)
    n_terms = tuple(n_terms)
    starts = tuple(starts)
    if not n_terms or not starts:
        raise SectionsInputError("conformal.fit_best: n_terms and starts must not be empty")
    if any(int(n) != n or n < 1 for n in n_terms):
        raise SectionsInputError(f"conformal.fit_best: term counts must be integers >= 1, got {n_terms!r}")
    return n_terms, starts


def _attempt(section, n, start, options):
    """One :func:`fit` of :func:`fit_best`: its record, and the map (or None and the exception)."""
    try:
        m = fit(section, n, start=start, **options)
    except MappingFitError as exc:
        info = getattr(exc, "info", {"n_terms": n, "start": start})
        rec = {"n_terms": n, "start": start, "status": exc.reason,
               "relative_rms_residual": info.get("relative_rms_residual", float("nan")),
               "max_root_modulus": info.get("max_root_modulus", float("nan")),
               "iterations": info.get("iterations", 0)}
        return rec, None, exc
    rec = {"n_terms": n, "start": start, "status": "accepted",
           "relative_rms_residual": m.info["relative_rms_residual"],
           "max_root_modulus": m.info["max_root_modulus"], "iterations": m.info["iterations"]}
    return rec, m, None


def _better(m, best):
    """True if accepted fit ``m`` beats ``best``: lower rms distance, ties (:data:`_TIE`) to fewer terms."""
    return best is None or m.info["rms_residual"] < best.info["rms_residual"] * (1 - _TIE) or (
        m.info["rms_residual"] <= best.info["rms_residual"] * (1 + _TIE) and m.n_terms < best.n_terms)


def _no_acceptable_fit(section, attempts, failed):
    """The MappingFitError of :func:`fit_best` when no attempt passed: reason of the best failed one."""
    summary = "; ".join(
        f"N={r['n_terms']} {r['start']}: {r['status']} (rms {r['relative_rms_residual']:.2%})"
        for r in attempts)
    ranked = sorted(failed, key=lambda fe: (not np.isfinite(fe[0]["relative_rms_residual"]),
                                            fe[0]["relative_rms_residual"]
                                            if np.isfinite(fe[0]["relative_rms_residual"]) else 0.0))
    rec, exc = ranked[0]
    err = MappingFitError(f"conformal fit of {_section_label(section)}: no acceptable fit in "
                          f"{len(attempts)} attempts [{summary}]; best attempt: {exc}", exc.reason)
    err.attempts = tuple(attempts)
    return err


__all__ = ["fit", "fit_best", "minimum_offsets", "default_resample_points", "DEFAULT_TERM_LADDER",
           "STARTS", "DEFAULT_MAX_ITERATIONS", "DEFAULT_TOLERANCE", "DEFAULT_AREA_WEIGHT",
           "DEFAULT_MAX_RELATIVE_RMS", "DEFAULT_MAX_RELATIVE_DEVIATION", "DEFAULT_MAX_AREA_ERROR",
           "DEFAULT_UNIVALENCE_TOLERANCE", "DEFAULT_MAX_TAIL_COEFFICIENT", "DEFAULT_MAX_TAIL_RATIO"]
