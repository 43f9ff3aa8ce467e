"""Ocean wave spectra of frequency and direction (one physical idea: the sea state).

Frequency spectra are functions of the wave radian frequency :math:`\\omega`
[rad/s] returning a one-sided variance density :math:`S(\\omega)` [m² s/rad],
each normalised so that :math:`m_0=\\int_0^\\infty S\\,d\\omega=H_s^2/16`:

* :func:`pierson_moskowitz` — the two-parameter Pierson–Moskowitz family
  :math:`S=A\\omega^{-5}\\exp(-B\\omega^{-4})` (also called Bretschneider,
  ISSC 1964 or ITTC 1978 two-parameter spectrum; the names differ only in the
  characteristic period used: :math:`T_p`, :math:`T_1` or :math:`T_z`);
  :func:`bretschneider` (Hs, Tp), :func:`issc` and :func:`ittc` (Hs, T1) are aliases;
* :func:`jonswap` — the peak-enhanced JONSWAP spectrum with the normalisation
  constant computed by quadrature, so that Hs is exact for every
  :math:`\\gamma, \\sigma_a, \\sigma_b`;
* directional spreading :func:`cosine_spreading` (:math:`\\cos^{2s}\\Delta` on a
  half plane, :math:`s=1` is the ITTC/ISSC :math:`\\cos^2`) and
  :func:`cos2s_spreading` (Longuet-Higgins :math:`\\cos^{2s}(\\Delta/2)` on the
  full circle), densities [1/rad] integrating to one, and
  :func:`spreading_weights`, cell integrals on a set of directions that sum to one;
* characteristic-period conversions :func:`period_ratio` and :func:`convert_period`
  (:math:`T_p, T_1, T_z, T_e`), exact for each spectrum.

Directions follow docs/conventions.md: ``wave_direction`` :math:`\\mu` is the direction
of *propagation* relative to the ship's +x axis [rad]; :math:`\\pi` head seas.
Pure functions take and return numpy arrays; :func:`wave_spectrum` and
:func:`directional_spreading` assemble :class:`xarray.DataArray` objects with units.

References
----------
* Pierson, W.J., Moskowitz, L. (1964) J. Geophys. Res. 69(24), 5181–5190.
* Hasselmann, K. et al. (1973) JONSWAP, Dtsch. Hydrogr. Z. A8(12).
* ITTC (1978) Report of the Seakeeping Committee, 15th ITTC.
* Longuet-Higgins, M.S., Cartwright, D.E., Smith, N.D. (1963) Ocean Wave Spectra, Prentice-Hall.
* DNV-RP-C205 (2021) Environmental conditions and environmental loads, §3.5.
* Journée, J.M.J., Massie, W.W. (2001) Offshore Hydromechanics, TU Delft, ch. 5.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
import xarray as xr
from scipy.integrate import quad
from scipy.special import gamma as _Gamma
from scipy.special import gammaln

from ..errors import SpectralInputError

#: Default JONSWAP spectral-width parameters (Hasselmann et al. 1973).
SIGMA_A = 0.07
SIGMA_B = 0.09
PERIODS = ("tp", "t1", "tz", "te")
SPECTRUM_UNITS = "m2 s/rad"
#: Accepted range of the JONSWAP peak enhancement gamma [-]: 1 (Pierson–Moskowitz) to 10 (narrow swell).
#: DNV-RP-C205 §3.5.5 gives 1 <= gamma <= 7 for wind seas; below 1 the "peak enhancement" would
#: suppress the peak, and values far above 10 are typing slips.
JONSWAP_GAMMA_RANGE = (1.0, 10.0)


# --------------------------------------------------------------------------- validation
def _check_hs(hs):
    hs_f = float(hs)
    if not np.isfinite(hs_f):
        raise SpectralInputError(f"significant wave height Hs = {hs_f:g} m is not finite", "hs-not-finite")
    if hs_f < 0:
        raise SpectralInputError(f"significant wave height Hs = {hs_f:g} m is negative", "negative-hs")
    return hs_f


def _check_positive(name, v, unit="s"):
    f = float(v)
    if not np.isfinite(f) or f <= 0:
        raise SpectralInputError(f"{name} = {f:g}{' ' + unit if unit else ''} must be finite and > 0",
                                 "period-not-positive" if unit == "s" else "not-positive")
    return f


def _check_omega(omega):
    w = np.asarray(omega, dtype=float)
    if w.size == 0:
        raise SpectralInputError("omega is empty", "omega-empty")
    if not np.all(np.isfinite(w)):
        raise SpectralInputError("omega contains NaN or inf", "omega-not-finite")
    if np.any(w < 0):
        raise SpectralInputError(f"omega = {w[w < 0].flat[0]:g} rad/s is negative (one-sided spectra, omega >= 0)",
                                 "omega-negative")
    return w


def _one_period(tp=None, t1=None, tz=None, te=None):
    given = {k: v for k, v in dict(tp=tp, t1=t1, tz=tz, te=te).items() if v is not None}
    if len(given) != 1:
        raise SpectralInputError(f"give exactly one characteristic period (tp, t1, tz or te), got "
                                 f"{sorted(given) or 'none'}", "one-period")
    (name, value), = given.items()
    return name, _check_positive(name.upper()[0] + name[1:], value)


# --------------------------------------------------------------------------- PM family
#: Exact period ratios of the two-parameter PM spectrum, T/Tp (from its moments,
#: m_n = (A/4) B^{(n-4)/4} Gamma(1-n/4), B = (5/4) omega_p^4).
_PM_RATIO = {
    "tp": 1.0,
    "t1": 1.25 ** -0.25 / _Gamma(0.75),          # 2 pi m0/m1      = 2 pi B^{-1/4} / Gamma(3/4)
    "tz": (1.25 * np.pi) ** -0.25,               # 2 pi sqrt(m0/m2) = 2 pi (pi B)^{-1/4}
    "te": 1.25 ** -0.25 * _Gamma(1.25),          # 2 pi m_{-1}/m0  = 2 pi B^{-1/4} Gamma(5/4)
}


def _pm_b(name, value):
    """B [rad^4/s^4] of :math:`A\\omega^{-5}e^{-B\\omega^{-4}}` from one characteristic period [s]."""
    tp = value / _PM_RATIO[name]
    wp = 2 * np.pi / tp
    return 1.25 * wp ** 4


def pierson_moskowitz(omega, hs, *, tp=None, t1=None, tz=None, te=None):
    """Two-parameter Pierson–Moskowitz (Bretschneider, ISSC, ITTC) spectrum [m² s/rad].

    .. math:: S(\\omega)=\\frac{A}{\\omega^5}\\exp\\left(-\\frac{B}{\\omega^4}\\right),\\qquad
              A=\\frac{B H_s^2}{4},

    so that :math:`m_0=A/(4B)=H_s^2/16` exactly. B from the period given:
    :math:`B=\\tfrac54\\omega_p^4` (Tp), :math:`B=(2\\pi/(\\Gamma(3/4)T_1))^4\\approx 691/T_1^4`
    (T1, ITTC), :math:`B=16\\pi^3/T_z^4\\approx 496/T_z^4` (Tz),
    :math:`B=(2\\pi\\Gamma(5/4)/T_e)^4` (Te).

    Parameters
    ----------
    omega : array_like
        Wave radian frequencies [rad/s], >= 0 (S(0) = 0).
    hs : float
        Significant wave height :math:`H_s=4\\sqrt{m_0}` [m], >= 0.
    tp, t1, tz, te : float
        Exactly one of: peak period, mean period :math:`2\\pi m_0/m_1`, mean
        zero-up-crossing period :math:`2\\pi\\sqrt{m_0/m_2}`, energy period
        :math:`2\\pi m_{-1}/m_0` [s].

    Returns
    -------
    numpy.ndarray
        :math:`S(\\omega)` [m² s/rad], same shape as ``omega``.

    Raises
    ------
    SpectralInputError
        Negative or non-finite Hs, a period <= 0, none or several periods, negative omega.

    References
    ----------
    Pierson & Moskowitz (1964); ITTC (1978); Journée & Massie (2001) §5.5.
    """
    w = _check_omega(omega)
    hs = _check_hs(hs)
    name, value = _one_period(tp, t1, tz, te)
    B = _pm_b(name, value)
    A = B * hs ** 2 / 4.0
    out = np.zeros_like(w)
    pos = w > 0
    out[pos] = A / w[pos] ** 5 * np.exp(-B / w[pos] ** 4)
    return out


def bretschneider(omega, hs, tp):
    """Bretschneider spectrum in terms of Hs [m] and Tp [s] [m² s/rad].

    .. math:: S(\\omega)=\\frac{5}{16}\\frac{\\omega_p^4}{\\omega^5}H_s^2
              \\exp\\left(-\\frac54\\left(\\frac{\\omega_p}{\\omega}\\right)^4\\right),
              \\quad \\omega_p=2\\pi/T_p.

    Identical to :func:`pierson_moskowitz` with ``tp``; m0 = Hs²/16.
    Reference: Bretschneider (1959) Wave variability and wave spectra for
    wind-generated gravity waves, BEB Tech. Memo 118; DNV-RP-C205 §3.5.5.
    """
    return pierson_moskowitz(omega, hs, tp=tp)


def issc(omega, hs, t1):
    """ISSC (1964) two-parameter spectrum in terms of Hs [m] and the mean period T1 [s] [m² s/rad].

    .. math:: S(\\omega)=\\frac{173\\,H_s^2}{T_1^4\\omega^5}\\exp\\left(-\\frac{691}{T_1^4\\omega^4}\\right)

    (the constants exactly: :math:`B=(2\\pi/(\\Gamma(3/4)T_1))^4`, :math:`A=BH_s^2/4`).
    Same as :func:`pierson_moskowitz` with ``t1``. Reference: ITTC (1978), Journée & Massie (2001) eq. 5.58.
    """
    return pierson_moskowitz(omega, hs, t1=t1)


ittc = issc
ittc.__doc__ = issc.__doc__


@lru_cache(maxsize=256)
def _jonswap_integrals(gamma, sigma_a, sigma_b):
    """Integrals :math:`I_n=\\int_0^\\infty x^n\\,s(x)\\,dx`, n = -1, 0, 1, 2, of the unit JONSWAP shape.

    :math:`s(x)=x^{-5}e^{-1.25x^{-4}}\\gamma^{r(x)}`, :math:`x=\\omega/\\omega_p`.
    """
    def shape(x, n):
        if x <= 0:
            return 0.0
        sig = sigma_a if x <= 1.0 else sigma_b
        r = np.exp(-((x - 1.0) ** 2) / (2 * sig * sig))
        return x ** (n - 5) * np.exp(-1.25 / x ** 4) * gamma ** r

    out = {}
    for n in (-1, 0, 1, 2):
        a = quad(shape, 0.0, 1.0, args=(n,), epsabs=0, epsrel=1e-13, limit=200)[0]
        b = quad(shape, 1.0, 3.0, args=(n,), epsabs=0, epsrel=1e-13, limit=200)[0]
        c = quad(shape, 3.0, np.inf, args=(n,), epsabs=0, epsrel=1e-13, limit=200)[0]
        out[n] = a + b + c
    return out


def _check_jonswap(gamma, sigma_a, sigma_b):
    g = float(gamma)
    lo, hi = JONSWAP_GAMMA_RANGE
    if not np.isfinite(g) or g <= 0:
        raise SpectralInputError(f"JONSWAP peak enhancement gamma = {g:g} must be finite and in [{lo:g}, {hi:g}] "
                                 "(usually 1 <= gamma <= 7)", "gamma")
    if not lo <= g <= hi:
        raise SpectralInputError(f"JONSWAP peak enhancement gamma = {g:g} is outside [{lo:g}, {hi:g}] (1 is "
                                 "Pierson-Moskowitz, wind seas 1-7, narrow swell up to 10)", "gamma-range")
    sa = _check_positive("sigma_a", sigma_a, unit="")
    sb = _check_positive("sigma_b", sigma_b, unit="")
    return g, sa, sb


def jonswap_normalisation(gamma=3.3, sigma_a=SIGMA_A, sigma_b=SIGMA_B):
    """Normalisation constant :math:`C(\\gamma,\\sigma_a,\\sigma_b)` that keeps Hs exact [-].

    .. math:: C=\\frac{\\int_0^\\infty x^{-5}e^{-1.25x^{-4}}dx}{\\int_0^\\infty x^{-5}
              e^{-1.25x^{-4}}\\gamma^{r(x)}dx}=\\frac{1/5}{I_0},

    computed by adaptive quadrature (relative tolerance 1e-13). Goda's
    approximation is :math:`1-0.287\\ln\\gamma` (DNV-RP-C205 eq. 3.5.5.5).
    """
    g, sa, sb = _check_jonswap(gamma, sigma_a, sigma_b)
    return 0.2 / _jonswap_integrals(g, sa, sb)[0]


def jonswap(omega, hs, tp, gamma=3.3, sigma_a=SIGMA_A, sigma_b=SIGMA_B, *, normalisation="exact"):
    """JONSWAP spectrum [m² s/rad] with the normalisation that keeps Hs exact.

    .. math:: S(\\omega)=C\\,S_{PM}(\\omega;H_s,T_p)\\,\\gamma^{r},\\qquad
              r=\\exp\\left(-\\frac{(\\omega-\\omega_p)^2}{2\\sigma^2\\omega_p^2}\\right),

    :math:`\\sigma=\\sigma_a` for :math:`\\omega\\le\\omega_p`, :math:`\\sigma_b` above;
    :math:`S_{PM}` the two-parameter PM spectrum with the same Hs and Tp; :math:`C`
    from :func:`jonswap_normalisation` so that :math:`m_0=H_s^2/16` exactly.
    :math:`\\gamma=1` gives :func:`pierson_moskowitz` exactly.

    Parameters
    ----------
    omega : array_like
        Wave radian frequencies [rad/s], >= 0.
    hs : float
        Significant wave height [m], >= 0.
    tp : float
        Peak period [s], > 0.
    gamma : float, default 3.3
        Peak enhancement factor [-], in :data:`JONSWAP_GAMMA_RANGE` (1 to 10).
    sigma_a, sigma_b : float, default 0.07, 0.09
        Relative spectral widths below and above the peak [-].
    normalisation : {"exact", "goda", "none"}
        ``"exact"`` (default) the quadrature constant; ``"goda"`` the
        approximation :math:`1-0.287\\ln\\gamma`; ``"none"`` C = 1 (the original
        JONSWAP with the PM level, Hs not preserved).

    Returns
    -------
    numpy.ndarray
        [m² s/rad].

    References
    ----------
    Hasselmann et al. (1973); DNV-RP-C205 (2021) §3.5.5.
    """
    w = _check_omega(omega)
    hs = _check_hs(hs)
    tp = _check_positive("Tp", tp)
    g, sa, sb = _check_jonswap(gamma, sigma_a, sigma_b)
    if normalisation == "exact":
        C = 0.2 / _jonswap_integrals(g, sa, sb)[0]
    elif normalisation == "goda":
        C = 1.0 - 0.287 * np.log(g)
    elif normalisation == "none":
        C = 1.0
    else:
        raise SpectralInputError(f"normalisation must be 'exact', 'goda' or 'none', got {normalisation!r}",
                                 "normalisation")
    wp = 2 * np.pi / tp
    sig = np.where(w <= wp, sa, sb)
    r = np.exp(-((w - wp) ** 2) / (2 * sig ** 2 * wp ** 2))
    return C * pierson_moskowitz(w, hs, tp=tp) * g ** r


# --------------------------------------------------------------------------- periods
def period_ratio(from_period, to_period, spectrum="pm", gamma=3.3, sigma_a=SIGMA_A, sigma_b=SIGMA_B):
    """Exact ratio :math:`T_{to}/T_{from}` of two characteristic periods of a spectrum [-].

    Periods: ``"tp"`` peak, ``"t1"`` :math:`2\\pi m_0/m_1`, ``"tz"``
    :math:`2\\pi\\sqrt{m_0/m_2}`, ``"te"`` :math:`2\\pi m_{-1}/m_0`. For the PM
    family the ratios are closed-form (Γ functions): :math:`T_1/T_p=1.25^{-1/4}/\\Gamma(3/4)=0.7718`,
    :math:`T_z/T_p=(1.25\\pi)^{-1/4}=0.7104`, :math:`T_e/T_p=1.25^{-1/4}\\Gamma(5/4)=0.8572`.
    For JONSWAP they come from quadrature of the normalised shape (DNV-RP-C205
    eq. 3.5.5.9 gives the cubic fits :math:`T_z/T_p=0.6673+0.05037\\gamma-0.006230\\gamma^2+0.0003341\\gamma^3`).

    Parameters
    ----------
    from_period, to_period : {"tp", "t1", "tz", "te"}
    spectrum : {"pm", "bretschneider", "issc", "ittc", "jonswap"}
    gamma, sigma_a, sigma_b : float
        JONSWAP parameters (ignored for the PM family).

    Returns
    -------
    float
    """
    for p in (from_period, to_period):
        if p not in PERIODS:
            raise SpectralInputError(f"period must be one of {PERIODS}, got {p!r}", "period-name")
    kind = _spectrum_kind(spectrum)
    if kind == "pm":
        ratios = _PM_RATIO
    else:
        I = _jonswap_integrals(*_check_jonswap(gamma, sigma_a, sigma_b))
        ratios = {"tp": 1.0, "t1": I[0] / I[1], "tz": np.sqrt(I[0] / I[2]), "te": I[-1] / I[0]}
    return float(ratios[to_period] / ratios[from_period])


def convert_period(value, from_period, to_period, spectrum="pm", gamma=3.3, sigma_a=SIGMA_A, sigma_b=SIGMA_B):
    """Convert a characteristic period [s] of a spectrum into another one [s].

    :math:`T_{to}=T_{from}\\cdot` :func:`period_ratio`. Example: a PM sea with
    :math:`T_z=8.5` s has :math:`T_p=8.5/0.7104=11.97` s. Reference: DNV-RP-C205 §3.5.5.
    """
    v = np.asarray(value, dtype=float)
    if np.any(~np.isfinite(v)) or np.any(v <= 0):
        raise SpectralInputError(f"period {from_period} = {value!r} s must be finite and > 0",
                                 "period-not-positive")
    return v * period_ratio(from_period, to_period, spectrum, gamma, sigma_a, sigma_b)


_ALIASES = {"pm": "pm", "pierson_moskowitz": "pm", "pierson-moskowitz": "pm", "bretschneider": "pm",
            "issc": "pm", "ittc": "pm", "jonswap": "jonswap"}


def _spectrum_kind(spectrum):
    kind = _ALIASES.get(str(spectrum).lower())
    if kind is None:
        raise SpectralInputError(f"unknown spectrum {spectrum!r}; use one of {sorted(_ALIASES)}", "spectrum-name")
    return kind


def spectrum_values(omega, spectrum, hs, *, tp=None, t1=None, tz=None, te=None, gamma=3.3,
                    sigma_a=SIGMA_A, sigma_b=SIGMA_B):
    """Evaluate a named spectrum on ``omega`` [rad/s] -> ndarray [m² s/rad] (dispatcher).

    ``spectrum`` in {"pm", "bretschneider", "issc", "ittc", "jonswap"}; one period
    among tp, t1, tz, te (for JONSWAP a period other than Tp is converted with
    :func:`convert_period` for the given gamma). See :func:`pierson_moskowitz`, :func:`jonswap`.

    References
    ----------
    Pierson & Moskowitz (1964); Hasselmann et al. (1973); DNV-RP-C205 (2021) §3.5.5.
    """
    kind = _spectrum_kind(spectrum)
    if kind == "pm":
        return pierson_moskowitz(omega, hs, tp=tp, t1=t1, tz=tz, te=te)
    name, value = _one_period(tp, t1, tz, te)
    tp_ = float(convert_period(value, name, "tp", "jonswap", gamma, sigma_a, sigma_b))
    return jonswap(omega, hs, tp_, gamma, sigma_a, sigma_b)


def wave_spectrum(omega, spectrum="jonswap", hs=1.0, *, tp=None, t1=None, tz=None, te=None, gamma=3.3,
                  sigma_a=SIGMA_A, sigma_b=SIGMA_B) -> xr.DataArray:
    """A named wave spectrum as an :class:`xarray.DataArray` on ``omega`` [rad/s], units m² s/rad.

    Attributes record the spectrum, Hs, all four characteristic periods
    (exact conversions) and the JONSWAP parameters. See :func:`spectrum_values`.

    Returns
    -------
    xarray.DataArray
        Name ``wave_spectrum``, dim ``omega``.

    References
    ----------
    Pierson & Moskowitz (1964); Hasselmann et al. (1973); DNV-RP-C205 (2021) §3.5.5.
    """
    w = _check_omega(np.atleast_1d(omega))
    S = spectrum_values(w, spectrum, hs, tp=tp, t1=t1, tz=tz, te=te, gamma=gamma, sigma_a=sigma_a,
                        sigma_b=sigma_b)
    kind = _spectrum_kind(spectrum)
    name, value = _one_period(tp, t1, tz, te)
    attrs = {"units": SPECTRUM_UNITS, "long_name": "wave elevation variance density", "spectrum": kind,
             "hs": float(hs)}
    for p in PERIODS:
        attrs[p] = float(convert_period(value, name, p, kind, gamma, sigma_a, sigma_b))
    if kind == "jonswap":
        attrs.update(gamma=float(gamma), sigma_a=float(sigma_a), sigma_b=float(sigma_b))
    return xr.DataArray(S, dims="omega", coords={"omega": ("omega", w, {"units": "rad/s"})},
                        name="wave_spectrum", attrs=attrs)


# --------------------------------------------------------------------------- spreading
SPREADING_KINDS = ("cosine", "cos2s")


def _wrap(a):
    """Angle wrapped into [-pi, pi)."""
    return (np.asarray(a, float) + np.pi) % (2 * np.pi) - np.pi


def _check_s(s):
    sf = float(s)
    if not np.isfinite(sf) or sf <= 0:
        raise SpectralInputError(f"spreading exponent s = {sf:g} must be finite and > 0", "spreading-exponent")
    return sf


def cosine_spreading(theta, principal, s=1.0):
    """Half-plane cosine-power spreading density [1/rad] (ITTC/ISSC :math:`\\cos^2` for s = 1).

    .. math:: D(\\theta)=\\frac{\\Gamma(s+1)}{\\sqrt\\pi\\,\\Gamma(s+\\tfrac12)}\\cos^{2s}(\\theta-\\theta_0)
              \\quad(|\\theta-\\theta_0|\\le\\pi/2),\\ 0\\ \\text{otherwise};

    :math:`\\int D\\,d\\theta=1`; s = 1 gives :math:`(2/\\pi)\\cos^2`.

    Parameters
    ----------
    theta : array_like
        Directions [rad] (any branch; wrapped).
    principal : float
        Principal (mean) direction :math:`\\theta_0` [rad].
    s : float, default 1
        Exponent (> 0).

    References
    ----------
    ITTC (1978) Seakeeping Committee; Journée & Massie (2001) §5.5.6.
    """
    s = _check_s(s)
    d = _wrap(np.asarray(theta, float) - float(principal))
    c = np.exp(gammaln(s + 1) - gammaln(s + 0.5)) / np.sqrt(np.pi)
    return np.where(np.abs(d) <= np.pi / 2, c * np.cos(d).clip(0) ** (2 * s), 0.0)


def cos2s_spreading(theta, principal, s=1.0):
    """Full-circle :math:`\\cos^{2s}` (Longuet-Higgins) spreading density [1/rad].

    .. math:: D(\\theta)=\\frac{\\Gamma(s+1)}{2\\sqrt\\pi\\,\\Gamma(s+\\tfrac12)}
              \\cos^{2s}\\left(\\frac{\\theta-\\theta_0}{2}\\right),\\quad |\\theta-\\theta_0|\\le\\pi;

    :math:`\\int_{-\\pi}^{\\pi} D\\,d\\theta=1`. Reference: Longuet-Higgins, Cartwright & Smith (1963);
    Mitsuyasu et al. (1975) J. Phys. Oceanogr. 5, 750–760; DNV-RP-C205 §3.5.8.
    """
    s = _check_s(s)
    d = _wrap(np.asarray(theta, float) - float(principal))
    c = np.exp(gammaln(s + 1) - gammaln(s + 0.5)) / (2 * np.sqrt(np.pi))
    return c * np.abs(np.cos(d / 2)) ** (2 * s)


def spreading_density(theta, principal, s=1.0, kind="cosine"):
    """Spreading density D(θ) [1/rad] of ``kind`` "cosine" (:func:`cosine_spreading`) or "cos2s" (:func:`cos2s_spreading`).

    References
    ----------
    ITTC (1978); Longuet-Higgins, Cartwright & Smith (1963).
    """
    if kind == "cosine":
        return cosine_spreading(theta, principal, s)
    if kind == "cos2s":
        return cos2s_spreading(theta, principal, s)
    raise SpectralInputError(f"spreading kind must be one of {SPREADING_KINDS}, got {kind!r}", "spreading-kind")


_GL_X, _GL_W = np.polynomial.legendre.leggauss(48)


def _cell_integrals(lo, hi, principal, s, kind):
    """∫ D over [lo_i, hi_i] (arrays), splitting at the support edges, 48-point Gauss per piece."""
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    out = np.zeros(lo.shape)
    # breakpoints where D is not smooth: principal ± pi/2 (cosine), principal ± pi (both), on every branch
    base = np.array([-np.pi, -np.pi / 2, np.pi / 2, np.pi]) if kind == "cosine" else np.array([-np.pi, np.pi])
    for i in range(lo.size):
        a, b = lo.flat[i], hi.flat[i]
        if b <= a:
            continue
        ks = np.arange(np.floor((a - principal) / (2 * np.pi)) - 1, np.ceil((b - principal) / (2 * np.pi)) + 2)
        bps = (principal + base[None, :] + 2 * np.pi * ks[:, None]).ravel()
        pts = np.unique(np.concatenate([[a, b], bps[(bps > a) & (bps < b)]]))
        tot = 0.0
        for p, q in zip(pts[:-1], pts[1:]):
            x = 0.5 * (q - p) * _GL_X + 0.5 * (q + p)
            tot += 0.5 * (q - p) * np.dot(_GL_W, spreading_density(x, principal, s, kind))
        out.flat[i] = tot
    return out


def _cells_with_holes(ts, lo_lim, hi_lim, periodic):
    """Cell edges of sorted directions ``ts``: midpoints between neighbours, but a cell reaches at most
    half the median spacing beyond its direction where the neighbour is farther than twice the median
    spacing (a *hole*) or at the ends of a non-periodic range."""
    if ts.size == 1:
        h = np.pi / 2 if not periodic else np.pi
        return np.array([max(ts[0] - h, lo_lim)]), np.array([min(ts[0] + h, hi_lim)])
    gaps = np.diff(np.concatenate([ts, [ts[0] + 2 * np.pi]])) if periodic else np.diff(ts)
    half = 0.5 * np.median(gaps)
    lo = np.empty_like(ts)
    hi = np.empty_like(ts)
    for i in range(ts.size):
        if periodic:
            gl = gaps[i - 1]
            gr = gaps[i]
        else:
            gl = ts[i] - ts[i - 1] if i > 0 else np.inf
            gr = ts[i + 1] - ts[i] if i < ts.size - 1 else np.inf
        lo[i] = ts[i] - (gl / 2 if gl <= 4 * half + 1e-12 else half)
        hi[i] = ts[i] + (gr / 2 if gr <= 4 * half + 1e-12 else half)
    if not periodic:
        lo = np.maximum(lo, lo_lim)
        hi = np.minimum(hi, hi_lim)
    return lo, hi


def spreading_weights(directions, principal, s=1.0, kind="cosine", *, symmetric=False):
    """Discrete spreading weights on a set of directions, summing to one [-].

    Each direction :math:`\\theta_j` owns the cell between the midpoints to its
    neighbours; its weight is the integral of the density over that cell,
    :math:`w_j=\\int_{cell_j}D(\\theta)\\,d\\theta` (48-point Gauss–Legendre, split
    where D is not smooth, so exact to round-off for these smooth pieces).
    Where the directions leave a *hole* (a gap wider than twice the median
    spacing, or the range beyond the first/last heading), the cells next to it
    reach only half the median spacing into it. The part of the spreading that
    falls in no cell is reported as ``1 - coverage`` and lumped into the nearest
    direction, and the weights are divided by their sum so they add up to one.

    With ``symmetric=True`` the directions are taken as headings in :math:`[0,\\pi]`
    of a port–starboard symmetric response (all vertical-plane responses of the RAO
    Dataset): :math:`\\theta` and :math:`2\\pi-\\theta` are the same heading, so the cells live
    on :math:`[0,\\pi]` and each collects the spreading of both mirror images,
    :math:`w_j=\\int_{cell_j}[D(\\theta)+D(-\\theta)]\\,d\\theta`.

    Parameters
    ----------
    directions : array_like
        Directions [rad], distinct (any order).
    principal : float
        Principal (mean) direction [rad].
    s : float
        Spreading exponent (see :func:`cosine_spreading`, :func:`cos2s_spreading`).
    kind : {"cosine", "cos2s"}
    symmetric : bool, default False
        Port–starboard folding as described above (directions must lie in [0, π]).

    Returns
    -------
    weights : numpy.ndarray
        Same order as ``directions``, summing to one (to round-off).
    coverage : float
        The share of the spreading that fell inside the cells (1 when the directions
        cover its support; e.g. 0.5 for cos² around beam seas with headings 90–180°
        only, where the waves from 0–90° are then represented by the 90° RAO).

    References
    ----------
    ITTC (1978) Seakeeping Committee (discrete cos² spreading); Journée & Massie (2001) §5.5.6.
    """
    th = np.asarray(directions, float).ravel()
    if th.size == 0 or not np.all(np.isfinite(th)):
        raise SpectralInputError("directions must be a non-empty array of finite angles [rad]", "directions")
    principal = float(principal)
    if symmetric:
        if th.min() < -1e-12 or th.max() > np.pi + 1e-12:
            raise SpectralInputError("symmetric spreading needs headings in [0, pi] rad", "directions")
        order = np.argsort(th)
        ts = th[order]
        if np.any(np.diff(ts) <= 0):
            raise SpectralInputError("directions must be distinct", "directions")
        lo, hi = _cells_with_holes(ts, 0.0, np.pi, periodic=False)
        integ = lambda a, b: _cell_integrals(a, b, principal, s, kind) + _cell_integrals(-b, -a, principal, s, kind)
        ref = lambda x: np.minimum(np.abs(x), 2 * np.pi - np.abs(x))            # folded angle in [0, pi]
        span = (0.0, np.pi)
    else:
        order = np.argsort(_wrap(th))
        ts = _wrap(th)[order]
        if ts.size > 1 and np.any(np.diff(ts) <= 1e-15):
            raise SpectralInputError("directions must be distinct modulo 2 pi", "directions")
        lo, hi = _cells_with_holes(ts, -np.inf, np.inf, periodic=True)
        integ = lambda a, b: _cell_integrals(a, b, principal, s, kind)
        ref = _wrap
        span = (ts[0] - np.pi, ts[0] + np.pi)
    w = integ(lo, hi)
    cov = float(w.sum())
    # lump what fell outside the cells into the nearest direction (fine sampling of the remainder)
    if cov < 1 - 1e-12:
        x = np.linspace(*span, 7201)
        xm = 0.5 * (x[1:] + x[:-1])
        if symmetric:
            xm = np.concatenate([xm, -xm])
            dx = np.full(xm.size, x[1] - x[0])
        else:
            dx = np.full(xm.size, x[1] - x[0])
        f = ref(xm)
        inside = np.zeros(xm.size, bool)
        for a, b in zip(lo, hi):
            if symmetric:
                inside |= (f >= a) & (f <= b)
            else:
                inside |= (_wrap(xm - a) >= 0) & (_wrap(xm - a) <= (b - a))
        rest = ~inside
        if rest.any():
            dist = np.abs(_wrap(f[rest][:, None] - ts[None, :]))
            near = np.argmin(dist, axis=1)
            mass = spreading_density(xm[rest], principal, s, kind) * dx[rest]
            extra = np.bincount(near, weights=mass, minlength=ts.size)
            if extra.sum() > 0:
                extra *= (1.0 - cov) / extra.sum()
            w = w + extra
    if w.sum() <= 0:
        raise SpectralInputError("the spreading function has no weight on the given directions", "directions")
    out = np.empty_like(w)
    out[order] = w / w.sum()
    return out, min(cov, 1.0)


def directional_spreading(directions, principal, s=1.0, kind="cosine", *, symmetric=False) -> xr.DataArray:
    """Spreading weights (summing to one) as a DataArray on ``wave_direction`` [rad].

    See :func:`spreading_weights`; attributes: kind, s, principal direction,
    coverage, and the density units of the underlying D (1/rad).

    References
    ----------
    ITTC (1978); Longuet-Higgins, Cartwright & Smith (1963).
    """
    w, cov = spreading_weights(directions, principal, s, kind, symmetric=symmetric)
    th = np.asarray(directions, float).ravel()
    return xr.DataArray(w, dims="wave_direction", coords={"wave_direction": ("wave_direction", th, {"units": "rad"})},
                        name="spreading_weight",
                        attrs={"units": "1", "long_name": "directional spreading weight (sums to one)",
                               "kind": kind, "s": float(s), "principal_direction": float(principal),
                               "coverage": cov, "symmetric": int(bool(symmetric))})


def directional_spectrum(spectrum: xr.DataArray, directions, principal, s=1.0, kind="cosine") -> xr.DataArray:
    """Directional spectrum :math:`E(\\omega,\\theta)=S(\\omega)D(\\theta)` [m² s/rad²] on a direction grid.

    Parameters
    ----------
    spectrum : xarray.DataArray
        Frequency spectrum on ``omega`` [m² s/rad] (e.g. :func:`wave_spectrum`).
    directions : array_like
        Direction grid [rad].
    principal, s, kind
        Spreading (see :func:`spreading_density`).

    Returns
    -------
    xarray.DataArray
        dims (omega, wave_direction); density in direction (not weights), so
        :math:`\\iint E\\,d\\omega\\,d\\theta=m_0`.

    References
    ----------
    DNV-RP-C205 (2021) §3.5.8; Journée & Massie (2001) §5.5.6.
    """
    th = np.asarray(directions, float).ravel()
    D = spreading_density(th, principal, s, kind)
    out = spectrum * xr.DataArray(D, dims="wave_direction",
                                  coords={"wave_direction": ("wave_direction", th, {"units": "rad"})})
    out.name = "directional_spectrum"
    out.attrs = dict(spectrum.attrs, units="m2 s/rad2", long_name="directional wave spectrum",
                     spreading=kind, s=float(s), principal_direction=float(principal))
    return out


__all__ = ["SpectralInputError", "pierson_moskowitz", "bretschneider", "issc", "ittc", "jonswap",
           "jonswap_normalisation", "period_ratio", "convert_period", "spectrum_values", "wave_spectrum",
           "cosine_spreading", "cos2s_spreading", "spreading_density", "spreading_weights",
           "directional_spreading", "directional_spectrum", "SIGMA_A", "SIGMA_B", "PERIODS", "SPECTRUM_UNITS",
           "JONSWAP_GAMMA_RANGE"]
