"""Two-parameter Lewis conformal mapping and its admissible region.

docs/theory.md §1: :math:`w=M(\\chi+a_1\\chi^{-1}+a_3\\chi^{-3})`, with

.. math::
    r=\\frac{H_0-1}{H_0+1},\\quad
    C_1=3+\\frac{4\\sigma}{\\pi}+\\Big(1-\\frac{4\\sigma}{\\pi}\\Big)r^2,\\quad
    a_3=\\frac{3-C_1+\\sqrt{9-2C_1}}{C_1},\\quad a_1=r(1+a_3),\\quad
    M=\\frac{y_w}{1+a_1+a_3}.

The admissible (one-to-one) range at fixed :math:`H_0` is (§1.3)

.. math::
    \\sigma_{\\min}=\\tfrac{3\\pi}{32}\\big(2-\\tfrac1{H_0}\\big)\\ (H_0\\ge1),\\quad
    \\sigma_{\\min}=\\tfrac{3\\pi}{32}(2-H_0)\\ (H_0\\le1),\\quad
    \\sigma_{\\max}=\\tfrac{\\pi}{32}\\big(10+H_0+\\tfrac1{H_0}\\big).

References: Lewis (1929); Journée & Massie, *Offshore Hydromechanics* §6.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .errors import LewisRangeError, SectionsInputError
from .geometry import Section, _count, _positive, real_scalar
from .mapping import ConformalMap

#: Relative margin kept from the range limits when clipping (cusps sit on the limits).
CLIP_MARGIN = 1e-3


class LewisCoefficients(NamedTuple):
    """Lewis coefficients of a section.

    Attributes
    ----------
    a1, a3 : float
        Mapping coefficients.
    scale_over_draft : float
        :math:`M/T = 1/(1-a_1+a_3)`.
    sigma : float
        Area coefficient actually used.
    sigma_requested : float
        Area coefficient asked for (differs from ``sigma`` when clipped).
    clipped : bool
        True when ``sigma`` was moved into the admissible range.
    """

    a1: float
    a3: float
    scale_over_draft: float
    sigma: float
    sigma_requested: float
    clipped: bool


def admissible_range(half_breadth_draft_ratio):
    """Range of area coefficients :math:`[\\sigma_{\\min},\\sigma_{\\max}]` of Lewis forms.

    Parameters
    ----------
    half_breadth_draft_ratio : float or array_like
        :math:`H_0=y_w/T > 0`.

    Returns
    -------
    sigma_min, sigma_max : float or ndarray
    """
    h = np.asarray(half_breadth_draft_ratio, dtype=float)
    if np.any(~np.isfinite(h)) or np.any(h <= 0):
        raise SectionsInputError(f"admissible_range: H0 must be positive and finite, got {half_breadth_draft_ratio!r}")
    smin = np.where(h >= 1.0, 3 * np.pi / 32 * (2 - 1 / h), 3 * np.pi / 32 * (2 - h))
    smax = np.pi / 32 * (10 + h + 1 / h)
    if smin.ndim == 0:
        return float(smin), float(smax)
    return smin, smax


def coefficients(half_breadth_draft_ratio: float, area_coefficient: float, *, clip: bool = False,
                 margin: float = CLIP_MARGIN) -> LewisCoefficients:
    """Lewis coefficients :math:`(a_1, a_3, M/T)` from :math:`(H_0, \\sigma)` (docs/theory.md §1.2).

    Parameters
    ----------
    half_breadth_draft_ratio : float
        :math:`H_0=y_w/T`.
    area_coefficient : float
        :math:`\\sigma=A/(BT)`.
    clip : bool, default False
        If False, a :math:`\\sigma` outside the admissible range raises
        :class:`LewisRangeError`. If True it is moved to
        :math:`[\\sigma_{\\min}(1+\\epsilon), \\sigma_{\\max}(1-\\epsilon)]`
        (keeping :math:`B` and :math:`T`, so the area changes) and the result
        says so (``clipped``, ``sigma_requested``).
    margin : float
        :math:`\\epsilon` above.

    Returns
    -------
    LewisCoefficients
    """
    h0 = real_scalar(half_breadth_draft_ratio, "half_breadth_draft_ratio", "Lewis")
    sigma_requested = real_scalar(area_coefficient, "area coefficient", "Lewis")
    if not np.isfinite(sigma_requested) or sigma_requested <= 0:
        raise LewisRangeError(f"Lewis: area coefficient must be positive and finite, got {area_coefficient!r}")
    smin, smax = admissible_range(h0)
    sigma = sigma_requested
    clipped = False
    if not (smin <= sigma <= smax):
        if not clip:
            raise LewisRangeError(
                f"Lewis: area coefficient sigma={sigma:.6g} is outside the admissible range "
                f"[{smin:.6g}, {smax:.6g}] for H0={h0:.6g} (the Lewis form would loop); "
                "use a close-fit mapping or Frank, or pass clip=True")
        sigma = min(max(sigma, smin * (1 + margin)), smax * (1 - margin))
        clipped = True
    r = (h0 - 1.0) / (h0 + 1.0)
    c1 = 3.0 + 4.0 * sigma / np.pi + (1.0 - 4.0 * sigma / np.pi) * r * r
    disc = max(9.0 - 2.0 * c1, 0.0)  # = 0 exactly at sigma_max; rounding may dip below
    a3 = (3.0 - c1 + np.sqrt(disc)) / c1
    a1 = r * (1.0 + a3)
    return LewisCoefficients(float(a1), float(a3), float(1.0 / (1.0 - a1 + a3)), sigma,
                             sigma_requested, clipped)


def lewis_map(half_breadth: float, draft: float, area_coefficient: float, *, clip: bool = False) -> ConformalMap:
    """Lewis :class:`~sections.mapping.ConformalMap` of given :math:`y_w`, :math:`T`, :math:`\\sigma`.

    Parameters
    ----------
    half_breadth, draft : float
        :math:`y_w`, :math:`T` [m], both > 0.
    area_coefficient : float
        :math:`\\sigma`.
    clip : bool
        See :func:`coefficients`.

    Returns
    -------
    ConformalMap
        With ``info`` holding ``method="lewis"``, ``clipped``, ``sigma``,
        ``sigma_requested``.
    """
    for name, v in (("half_breadth", half_breadth), ("draft", draft)):
        if not (np.isfinite(real_scalar(v, name, "lewis_map")) and v > 0):
            raise SectionsInputError(f"lewis_map: {name} must be positive and finite, got {v!r}")
    lc = coefficients(half_breadth / draft, area_coefficient, clip=clip)
    m = lc.scale_over_draft * draft
    info = {"method": "lewis", "clipped": lc.clipped, "sigma": lc.sigma,
            "sigma_requested": lc.sigma_requested}
    return ConformalMap(np.array([m, m * lc.a1, m * lc.a3]), info)


def section_lewis_map(section, *, clip: bool = False) -> ConformalMap:
    """Lewis map with the beam, draught and area coefficient of a :class:`~sections.Section`."""
    return lewis_map(section.half_breadth, section.draft, section.area_coefficient, clip=clip)


def lewis_form(beam: float, draft: float, area_coefficient: float, n: int = 41) -> Section:
    """Lewis form of given beam, draught and area coefficient (docs/theory.md §1).

    Also available as ``Section.lewis_form``. Points equally spaced in the
    mapping angle θ ∈ [0, π/2].

    Parameters
    ----------
    beam, draft : float
        :math:`B=2y_w` and :math:`T` [m], > 0.
    area_coefficient : float
        :math:`\\sigma=A/(BT)`, inside the admissible range (:func:`admissible_range`).
    n : int, default 41
        Number of offsets (>= 3).

    Returns
    -------
    Section
        Named ``"Lewis form"``.

    Raises
    ------
    LewisRangeError
        If ``area_coefficient`` lies outside the admissible Lewis range.
    """
    _positive("lewis_form: beam", beam)
    _positive("lewis_form: draft", draft)
    _count("n", n, 3)
    mapping = lewis_map(beam / 2.0, draft, area_coefficient)
    sec = mapping.to_section(int(n))
    sec.name = "Lewis form"
    return sec


__all__ = ["LewisCoefficients", "lewis_form", "admissible_range", "coefficients", "lewis_map", "section_lewis_map",
           "CLIP_MARGIN"]
