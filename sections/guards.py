"""Guards shared by every section route: the memory limit and the negative-damping rule.

**Memory limit.** A solve whose memory estimate exceeds :func:`memory_limit` is refused before
anything large is allocated, with a :class:`~sections.errors.ResourceLimitError` (a
``FrankInputError``, hence a ``ValueError``) naming the panel count or the number of frequencies,
the estimate and the limit. The default is :data:`DEFAULT_MEMORY_LIMIT` (2 GB); the environment
variable ``SECTIONS_MEMORY_LIMIT`` (bytes, or a number with ``KB``/``MB``/``GB``/``GiB``...)
sets another at import, :func:`set_memory_limit` at run time. The estimates
(:func:`frank_memory_estimate`, :func:`multipole_memory_estimate`) are upper bounds of the
measured peak (resident set) growth of a solve: the Frank kernel and panelling hold about
330 bytes per (field panel, panel) pair (measured 81 MB at 400 and 328 MB at 800 body panels,
lid included) and about 100 bytes per (frequency, panel); the multipole routes about 700
bytes per frequency (54 MB for 80,000 frequencies).

**Negative damping** (:func:`guard_damping`, applied by :func:`sections.solve` and
:func:`sections.radiation` to the result of every registered route). Radiation damping is the
energy the section radiates, so a diagonal :math:`b_{jj}<0` is never physical. A negative
value within the route's round-off is set to zero and recorded (``flag`` bit
:data:`FLAG_ROUNDOFF_NEGATIVE_DAMPING`); one beyond it is a failure of the route: a
:class:`~sections.errors.NegativeDampingError` by default (at a frequency the route flags as
unreliable itself, :data:`FLAG_UNRELIABLE`, it is zeroed and flagged instead), or, with
``negative_damping="zero"`` (what ``lenient=True`` sets), zero and ``flag`` bit
:data:`FLAG_NEGATIVE_DAMPING`. The round-off bound is
:math:`\\varepsilon S_{jj}` with the scale of the complex coefficient
:math:`S_{jj}=\\max(\\omega|a_{jj}|,\\,|b_{jj}|,\\,\\rho A\\omega s_j)`
(:math:`s_j=1` for sway and heave, :math:`y_w^2` for roll: the floor keeps a mode that does not
radiate, the roll of a circle, on a scale of its own) and :math:`\\varepsilon=10^{-6}`
(:data:`DAMPING_ROUNDOFF`), or the route's own resolution if coarser
(``attrs["damping_resolution"]``; Frank: 1e-5, or ``tolerance`` times the part floor 1e-3 of
its automatic panel count if larger). Why this size: the multipole routes resolve
:math:`b/(\\omega|Z|)` to about 1e-9 (the largest negative measured on Series 60 and Ursell
circle sections for :math:`KR\\le1000` is 8e-10 of :math:`S`); the Frank route controls the
damping only to ``tolerance`` times 1e-3 of :math:`|Z|` at its automatic panel count
(negatives of up to 2e-7 of :math:`S` for :math:`10\\le KR\\le100`) and to a few 1e-6 at a
fixed coarse count (3e-6 for a rectangle with 16 panels, :math:`KR\\le6`); a real failure
(Frank panels too long for the wavelength, measured 8e-5 to 3e-3 of :math:`S`; a degenerate
panelling, up to :math:`S` itself) lies well above the bound.
"""
from __future__ import annotations

import dataclasses
import os
import re
import warnings

import numpy as np

from .errors import NegativeDampingError, ResourceLimitError, SectionsInputError

#: Default memory limit of one solve [bytes] (about 2 GB).
DEFAULT_MEMORY_LIMIT = 2_000_000_000
#: Environment variable read at import for the memory limit (bytes or e.g. ``"4GB"``).
MEMORY_LIMIT_ENV = "SECTIONS_MEMORY_LIMIT"

#: Relative round-off bound of the diagonal damping (see the module docstring).
DAMPING_ROUNDOFF = 1e-6

#: ``flag`` bit: a negative diagonal damping beyond round-off, set to zero (``negative_damping="zero"``).
FLAG_NEGATIVE_DAMPING = 1
#: ``flag`` bit: a negative diagonal damping within round-off, set to zero.
FLAG_ROUNDOFF_NEGATIVE_DAMPING = 8
#: ``flag`` bit (Frank): beyond the panel resolution, the high-frequency rule gave the coefficients.
FLAG_HIGH_FREQUENCY_RULE = 16

#: ``flag`` bits of frequencies a route reports as unreliable itself (Frank: 4, near an irregular frequency
#: without the lid; 16, the high-frequency rule): a negative damping there is zeroed and flagged, never refused.
FLAG_UNRELIABLE = 4 | FLAG_HIGH_FREQUENCY_RULE

#: The meaning of the bits every route's ``flag`` carries (the Frank route adds its own).
FLAG_MEANING = ("bit 1: negative damping beyond round-off, set to zero; "
                "bit 8: negative damping within round-off, set to zero")

_UNITS = {"": 1, "B": 1, "KB": 10**3, "MB": 10**6, "GB": 10**9, "TB": 10**12,
          "KIB": 2**10, "MIB": 2**20, "GIB": 2**30, "TIB": 2**40}


def parse_bytes(value, what: str = "memory limit") -> int:
    """``value`` (a number of bytes, or a string such as ``"2GB"``, ``"512 MiB"``) as an int > 0."""
    if isinstance(value, str):
        m = re.fullmatch(r"\s*([0-9.eE+]+)\s*([A-Za-z]*)\s*", value)
        unit = m.group(2).upper() if m else None
        if not m or unit not in _UNITS:
            raise SectionsInputError(f"sections: {what} {value!r} is not a number of bytes "
                             "(e.g. 2000000000, '2GB', '512MiB')")
        try:
            number = float(m.group(1))
        except ValueError:
            raise SectionsInputError(f"sections: {what} {value!r} is not a number of bytes") from None
        value = number * _UNITS[unit]
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)) \
            or not np.isfinite(value) or value <= 0:
        raise SectionsInputError(f"sections: {what} must be a positive number of bytes, got {value!r}")
    return int(value)


def _limit_from_environment():
    """The limit of ``SECTIONS_MEMORY_LIMIT``; a value that is not a size warns (one line) and gives the default."""
    raw = os.environ.get(MEMORY_LIMIT_ENV)
    if raw is None or not raw.strip():
        return DEFAULT_MEMORY_LIMIT
    try:
        return parse_bytes(raw, f"{MEMORY_LIMIT_ENV}=")
    except ValueError as err:
        warnings.warn(f"{err}; using the default {DEFAULT_MEMORY_LIMIT / 1e9:g} GB", stacklevel=2)
        return DEFAULT_MEMORY_LIMIT


_memory_limit = _limit_from_environment()


def memory_limit() -> int:
    """The memory limit of one solve [bytes] (default 2 GB; ``SECTIONS_MEMORY_LIMIT``, :func:`set_memory_limit`)."""
    return _memory_limit


def set_memory_limit(value) -> int:
    """Set the memory limit of one solve (bytes or e.g. ``"8GB"``; None: the default); returns the old one."""
    global _memory_limit
    old = _memory_limit
    _memory_limit = DEFAULT_MEMORY_LIMIT if value is None else parse_bytes(value)
    return old


def _gb(nbytes):
    return f"{nbytes / 1e9:.3g} GB"


def check_memory(estimate: float, what: str, caller: str):
    """ResourceLimitError ``"<caller>: <what> needs about X GB, above the memory limit of Y GB ..."``."""
    limit = memory_limit()
    if estimate > limit:
        raise ResourceLimitError(
            f"{caller}: {what} needs about {_gb(estimate)}, above the memory limit of {_gb(limit)} "
            f"[rule: memory-limit] (fewer panels or frequencies; sections.guards.set_memory_limit or "
            f"{MEMORY_LIMIT_ENV} raises the limit)")


def frank_memory_estimate(n_panels_fine: int, n_panels_coarse: int, n_omega: int, singular_values=False) -> float:
    """Upper bound [bytes] of the peak memory of a Frank solve (see the module docstring).

    ``n_panels_*``: body plus lid panels of the fine and coarse panellings (equal without Richardson).
    """
    pf, pc, n = float(n_panels_fine), float(n_panels_coarse), float(n_omega)
    est = 450.0 * pf * pf + n * (160.0 * (pf + pc) + 400.0)
    if singular_values:
        est += 32.0 * n * pf * pf
    return est


def frank_panels_upper_bound(n_body: int, richardson: bool = True):
    """``(fine, coarse)`` upper bounds of the body plus lid panels for ``n_body`` body panels (lid <= N/4 + 4)."""
    coarse = int(n_body * 1.3) + 8
    fine = int(2 * n_body * 1.3) + 8 if richardson else coarse
    return fine, coarse


def multipole_memory_estimate(n_omega: int) -> float:
    """Upper bound [bytes] of the peak memory of a multipole solve over ``n_omega`` frequencies."""
    return 2000.0 * float(n_omega) + 5e6


# --------------------------------------------------------------------------- damping
def damping_scale(solution, geometry=None):
    """``S`` (n_omega, n_dof): :math:`\\max(\\omega|a_{jj}|, |b_{jj}|, \\rho A\\omega s_j)` of a solution.

    :math:`A` and :math:`y_w` are those of ``geometry`` (the Section or ConformalMap solved) or of
    ``solution.section``.
    """
    omega = np.asarray(solution.omega, float)[:, None]
    a = np.abs(np.diagonal(np.asarray(solution.added_mass, float), axis1=1, axis2=2))
    b = np.abs(np.diagonal(np.asarray(solution.damping, float), axis1=1, axis2=2))
    sec = solution.section if geometry is None else geometry
    area = getattr(sec, "area", None)
    yw = getattr(sec, "half_breadth", None)
    floor = np.zeros_like(a)
    if area is not None and yw is not None and np.isfinite(area) and area > 0:
        s = np.array([yw**2 if d == "Roll" else 1.0 for d in solution.dofs])
        floor = solution.rho * area * omega * s[None, :]
    return np.maximum(np.maximum(omega * a, b), floor)


def damping_roundoff(solution) -> float:
    """The relative round-off bound :math:`\\varepsilon` of ``solution`` (module docstring)."""
    resolution = solution.attrs.get("damping_resolution")
    try:
        resolution = float(resolution)
    except (TypeError, ValueError):
        resolution = 0.0
    return max(DAMPING_ROUNDOFF, resolution if np.isfinite(resolution) else 0.0)


def _describe(solution, geometry):
    sec = solution.section if solution.section is not None else geometry
    return repr(sec) if sec is not None else "the given section"


def guard_damping(solution, negative_damping: str = "raise", caller: str = "solve", geometry=None):
    """``solution`` with no negative diagonal damping, recorded in its ``flag`` diagnostic (module docstring).

    Parameters
    ----------
    solution : SectionSolution
    negative_damping : {"raise", "zero"}
        What to do with a negative beyond round-off: raise
        :class:`~sections.errors.NegativeDampingError` naming the section,
        frequency, dof and value, or set it to zero with ``flag`` bit 1.
    caller : str
        Start of the message.
    geometry : Section or ConformalMap, optional
        What was solved (its area and half-breadth set the floor of the
        scale; default ``solution.section``).

    Returns
    -------
    SectionSolution
        A copy with the negatives set to zero and ``diagnostics["flag"]``
        (omega; int bit field, OR-ed into the route's own flag), and
        ``attrs["negative_damping_zeroed"]`` (entries set to zero) and
        ``attrs["flag_meaning"]``.
    """
    if negative_damping not in ("raise", "zero"):
        raise SectionsInputError(f"{caller}: negative_damping must be 'raise' or 'zero', got {negative_damping!r}")
    damping = np.array(solution.damping, dtype=float)
    n, nd = damping.shape[0], damping.shape[1]
    diag = np.diagonal(damping, axis1=1, axis2=2)
    flag_entry = solution.diagnostics.get("flag")
    flag = (np.array(flag_entry[1], dtype=np.int64) if flag_entry is not None
            else np.zeros(n, dtype=np.int64))
    neg = diag < 0
    zeroed = int(solution.attrs.get("negative_damping_zeroed", 0) or 0)
    if neg.any():
        scale = damping_scale(solution, geometry)
        eps = damping_roundoff(solution)
        beyond = neg & (-diag > eps * scale)
        # frequencies the route itself flags as unreliable (no lid near an irregular frequency, the
        # high-frequency rule) are zeroed and flagged, not refused: the user asked for them knowingly
        known = (flag & FLAG_UNRELIABLE) != 0
        refused = beyond & ~known[:, None]
        if refused.any() and negative_damping == "raise":
            i, k = (int(v) for v in np.argwhere(refused)[0])
            raise NegativeDampingError(
                f"{caller}: {solution.method} route gives negative {solution.dofs[k]} damping "
                f"b = {diag[i, k]:.4g} at omega = {float(solution.omega[i]):.6g} rad/s "
                f"(K = {float(solution.omega[i]) ** 2 / solution.g:.4g} 1/m) for {_describe(solution, geometry)}, "
                f"beyond the round-off bound {eps:.0e} x {scale[i, k]:.4g} [rule: damping >= 0] "
                "(lenient=True or negative_damping='zero' sets it to zero and flags it)")
        flag |= np.where(beyond.any(axis=1), FLAG_NEGATIVE_DAMPING, 0)
        flag |= np.where((neg & ~beyond).any(axis=1), FLAG_ROUNDOFF_NEGATIVE_DAMPING, 0)
        for k in range(nd):
            damping[neg[:, k], k, k] = 0.0
        zeroed += int(neg.sum())
    diagnostics = dict(solution.diagnostics)
    flag_attrs = dict(flag_entry[2]) if flag_entry is not None and len(flag_entry) > 2 else {}
    flag_attrs.setdefault("long_name", "bit field of per-frequency checks (see the attribute flag_meaning)")
    diagnostics["flag"] = (("omega",), flag, flag_attrs)
    meaning = solution.attrs.get("flag_meaning") or FLAG_MEANING
    attrs = {**solution.attrs, "flag_meaning": meaning, "negative_damping_zeroed": zeroed}
    return dataclasses.replace(solution, damping=damping, diagnostics=diagnostics, attrs=attrs)


__all__ = ["DEFAULT_MEMORY_LIMIT", "MEMORY_LIMIT_ENV", "DAMPING_ROUNDOFF", "FLAG_NEGATIVE_DAMPING",
           "FLAG_ROUNDOFF_NEGATIVE_DAMPING", "FLAG_HIGH_FREQUENCY_RULE", "FLAG_UNRELIABLE", "FLAG_MEANING", "parse_bytes",
           "memory_limit", "set_memory_limit", "check_memory", "frank_memory_estimate",
           "frank_panels_upper_bound", "multipole_memory_estimate", "damping_scale", "damping_roundoff",
           "guard_damping"]
