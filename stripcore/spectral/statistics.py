"""Short-term statistics of a stationary Gaussian response (one physical idea: the short-term sea state).

From the spectral moments :math:`m_n=\\int\\omega^nS(\\omega)\\,d\\omega` of a
response spectrum in *encounter* frequency:

* bandwidth :math:`\\varepsilon=\\sqrt{1-m_2^2/(m_0m_4)}`;
* significant amplitude :math:`2\\sqrt{m_0}` (and double amplitude :math:`4\\sqrt{m_0}`,
  the analogue of :math:`H_s`);
* periods: mean :math:`T_1=2\\pi m_0/m_1`, zero-up-crossing :math:`T_z=2\\pi\\sqrt{m_0/m_2}`,
  crest :math:`T_c=2\\pi\\sqrt{m_2/m_4}`, peak :math:`T_p=2\\pi/\\omega_{peak}`;
* Rice's up-crossing rate of a level :math:`a`,
  :math:`\\nu_a^+=\\frac1{2\\pi}\\sqrt{m_2/m_0}\\,e^{-a^2/(2m_0)}`;
* the Rayleigh (narrow band) and Cartwright–Longuet-Higgins (any ε)
  exceedance of amplitudes (maxima);
* the most probable largest and expected largest amplitude in N cycles or a duration.

All functions take floats or numpy arrays (broadcast); :func:`short_term_statistics`
assembles a Dataset from the output of :func:`stripcore.response.response_spectra`
or :func:`stripcore.response.short_crested`.

References
----------
* Rice, S.O. (1944/45) Mathematical analysis of random noise, Bell Syst. Tech. J. 23, 24.
* Longuet-Higgins, M.S. (1952) On the statistical distribution of the heights of sea waves, J. Mar. Res. 11.
* Cartwright, D.E., Longuet-Higgins, M.S. (1956) The statistical distribution of the maxima of a random
  function, Proc. R. Soc. Lond. A 237, 212–232.
* Ochi, M.K. (1973) On prediction of extreme values, J. Ship Research 17(1), 29–37.
* Ochi, M.K. (1998) Ocean Waves: the Stochastic Approach, Cambridge U.P., ch. 3–4.
"""
from __future__ import annotations

import numpy as np
import xarray as xr
from scipy.integrate import quad
from scipy.special import ndtr

from ..errors import SpectralInputError

#: Euler's constant, the gamma_E of the largest-value formulas.
EULER_GAMMA = np.euler_gamma


def _arr(name, v, *, positive=False, nonneg=False):
    a = np.asarray(v, dtype=float)
    if np.any(~np.isfinite(a)):
        raise SpectralInputError(f"{name} must be finite", "not-finite")
    if positive and np.any(a <= 0):
        raise SpectralInputError(f"{name} must be > 0, got {a[a <= 0].flat[0]!r}", "not-positive")
    if nonneg and np.any(a < 0):
        raise SpectralInputError(f"{name} must be >= 0, got {a[a < 0].flat[0]!r}", "negative")
    return a


def spectral_moments(frequency, density, orders=(0, 1, 2, 4), widths=None):
    """Spectral moments :math:`m_n=\\int\\omega^nS(\\omega)\\,d\\omega` [unit² (rad/s)^n].

    Parameters
    ----------
    frequency : array_like, shape (n,)
        Frequencies [rad/s], >= 0 (encounter frequencies for the statistics of a ship response).
    density : array_like, shape (..., n)
        Spectral density [unit² s/rad] on the last axis.
    orders : sequence of int
        Moment orders.
    widths : array_like, shape (n,), optional
        Bin widths [rad/s]: midpoint rule :math:`\\sum\\omega_i^nS_i\\Delta_i` (binned spectra such as
        :func:`stripcore.response.encounter_spectrum`); default the trapezoidal rule.

    Returns
    -------
    numpy.ndarray, shape (len(orders), ...)

    References
    ----------
    Cartwright & Longuet-Higgins (1956); Ochi (1998) §3.
    """
    f = _arr("frequency", frequency, nonneg=True)
    S = np.asarray(density, float)
    if widths is None:
        return np.stack([np.trapezoid(f ** n * S, f, axis=-1) for n in orders])
    w = _arr("widths", widths, nonneg=True)
    return np.stack([np.sum(f ** n * S * w, axis=-1) for n in orders])


def bandwidth(m0, m2, m4):
    """Spectral bandwidth :math:`\\varepsilon=\\sqrt{1-m_2^2/(m_0m_4)}` [-] (Cartwright & Longuet-Higgins 1956).

    0 for a narrow-band process (Rayleigh maxima), 1 for a broad band (Gaussian maxima).
    Clipped to [0, 1] against round-off; NaN where m0 m4 = 0.
    """
    m0, m2, m4 = (np.asarray(v, float) for v in (m0, m2, m4))
    with np.errstate(invalid="ignore", divide="ignore"):
        r = m2 ** 2 / (m0 * m4)
    return np.sqrt(np.clip(1.0 - r, 0.0, 1.0))


def significant_amplitude(m0):
    """Significant (single) amplitude :math:`\\bar a_{1/3}=2\\sqrt{m_0}` [unit].

    Mean of the highest third of the amplitudes of a narrow-band Gaussian process
    (Longuet-Higgins 1952; exactly :math:`2.002\\sqrt{m_0}`, the customary value is 2).
    """
    return 2.0 * np.sqrt(_arr("m0", m0, nonneg=True))


def significant_double_amplitude(m0):
    """Significant double amplitude (height) :math:`4\\sqrt{m_0}` [unit] (like :math:`H_s`; Longuet-Higgins 1952)."""
    return 4.0 * np.sqrt(_arr("m0", m0, nonneg=True))


def zero_upcrossing_period(m0, m2):
    """Mean zero-up-crossing period :math:`T_z=2\\pi\\sqrt{m_0/m_2}` [s] (Rice 1944)."""
    m0, m2 = np.asarray(m0, float), np.asarray(m2, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return 2 * np.pi * np.sqrt(m0 / m2)


def mean_period(m0, m1):
    """Mean (centroid) period :math:`T_1=2\\pi m_0/m_1` [s] (ITTC)."""
    m0, m1 = np.asarray(m0, float), np.asarray(m1, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return 2 * np.pi * m0 / m1


def crest_period(m2, m4):
    """Mean period between maxima :math:`T_c=2\\pi\\sqrt{m_2/m_4}` [s] (Cartwright & Longuet-Higgins 1956)."""
    m2, m4 = np.asarray(m2, float), np.asarray(m4, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return 2 * np.pi * np.sqrt(m2 / m4)


def peak_period(frequency, density):
    """Peak period :math:`T_p=2\\pi/\\omega_{peak}` [s], the peak refined by a parabola through the
    three highest samples (last axis of ``density``); NaN for an all-zero spectrum.

    Parameters
    ----------
    frequency : array_like, shape (n,)
        Frequencies [rad/s].
    density : array_like, shape (..., n)
        Spectral density [unit² s/rad].

    References
    ----------
    ITTC (1978) Seakeeping Committee (definitions of the characteristic periods).
    """
    f = np.asarray(frequency, float)
    S = np.asarray(density, float)
    i = np.argmax(S, axis=-1)
    i = np.clip(i, 1, f.size - 2)
    take = lambda k: np.take_along_axis(S, (i + k)[..., None], axis=-1)[..., 0]
    y0, y1, y2 = take(-1), take(0), take(1)
    x0, x1, x2 = f[i - 1], f[i], f[i + 1]
    den = (x0 - x1) * (x0 - x2) * (x1 - x2)
    with np.errstate(invalid="ignore", divide="ignore"):
        A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den
        B = (x2 ** 2 * (y0 - y1) + x1 ** 2 * (y2 - y0) + x0 ** 2 * (y1 - y2)) / den
        fp = np.where(A < 0, -B / (2 * A), x1)
    fp = np.clip(fp, x0, x2)
    return np.where(np.max(S, axis=-1) > 0, 2 * np.pi / fp, np.nan)


def upcrossing_rate(level, m0, m2):
    """Mean rate of up-crossings of ``level`` :math:`a` [1/s] (Rice 1944).

    .. math:: \\nu_a^+=\\frac{1}{2\\pi}\\sqrt{\\frac{m_2}{m_0}}\\exp\\left(-\\frac{a^2}{2m_0}\\right)

    for a zero-mean Gaussian process with moments :math:`m_0` [unit²], :math:`m_2` [unit² rad²/s²].
    """
    a = np.asarray(level, float)
    m0 = _arr("m0", m0, positive=True)
    m2 = _arr("m2", m2, nonneg=True)
    return np.sqrt(m2 / m0) / (2 * np.pi) * np.exp(-a * a / (2 * m0))


def rayleigh_exceedance(amplitude, m0):
    """Probability that an amplitude exceeds ``amplitude`` :math:`a`, narrow band [-].

    .. math:: P(A>a)=\\exp\\left(-\\frac{a^2}{2m_0}\\right)\\quad(a\\ge0)

    (Rayleigh; Longuet-Higgins 1952). Per zero-up-crossing cycle.
    """
    a = np.asarray(amplitude, float)
    m0 = _arr("m0", m0, positive=True)
    return np.where(a <= 0, 1.0, np.exp(-np.maximum(a, 0) ** 2 / (2 * m0)))


def maxima_exceedance(amplitude, m0, epsilon):
    """Probability that a maximum (positive or negative) exceeds ``amplitude``, any bandwidth [-].

    Cartwright & Longuet-Higgins (1956), with :math:`\\xi=a/\\sqrt{m_0}`:

    .. math:: P(\\xi_{max}>\\xi)=1-\\Phi\\left(\\frac{\\xi}{\\varepsilon}\\right)
              +\\sqrt{1-\\varepsilon^2}\\,e^{-\\xi^2/2}\\,\\Phi\\left(\\frac{\\sqrt{1-\\varepsilon^2}}{\\varepsilon}\\xi\\right),

    :math:`\\Phi` the standard normal CDF; ε → 0 gives the Rayleigh law, ε = 1 the Gaussian.
    Per maximum (the rate of maxima is :math:`1/T_c`).
    """
    x = np.asarray(amplitude, float) / np.sqrt(_arr("m0", m0, positive=True))
    e = np.clip(np.asarray(epsilon, float), 0.0, 1.0)
    q = np.sqrt(1 - e * e)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = np.where(e > 0, 1 - ndtr(x / np.where(e > 0, e, 1)), np.where(x > 0, 0.0, 1.0))
        t2 = np.where(e > 0, ndtr(q * x / np.where(e > 0, e, 1)), np.where(x >= 0, 1.0, 0.0))
    return t1 + q * np.exp(-x * x / 2) * t2


def number_of_cycles(duration, m0, m2):
    """Expected number of zero-up-crossing cycles :math:`N=T/T_z=\\frac{T}{2\\pi}\\sqrt{m_2/m_0}` in ``duration`` T [s].

    References
    ----------
    Rice (1944/45); Ochi (1973).
    """
    return _arr("duration", duration, nonneg=True) / zero_upcrossing_period(m0, m2)


def _cycles(m0, n_cycles, duration, m2, epsilon):
    if (n_cycles is None) == (duration is None):
        raise SpectralInputError("give exactly one of n_cycles and duration", "cycles-or-duration")
    if duration is not None:
        if m2 is None:
            raise SpectralInputError("a duration needs m2 (the zero-up-crossing rate)", "need-m2")
        return number_of_cycles(duration, m0, m2)
    n = _arr("n_cycles", n_cycles, nonneg=True)
    if epsilon is not None:
        e = np.clip(np.asarray(epsilon, float), 0, 1)
        q = np.sqrt(1 - e * e)
        n = n * 2 * q / (1 + q)        # positive maxima -> zero up-crossings (Ochi 1973)
    return n


def most_probable_largest(m0, n_cycles=None, *, duration=None, m2=None, epsilon=None):
    """Most probable largest amplitude in N cycles or in a duration [unit].

    .. math:: \\hat a_N=\\sqrt{2m_0\\ln N}

    with N the number of zero-up-crossing cycles (duration T: :math:`N=T/T_z`).
    *Bandwidth correction* (Ochi 1973): when ``epsilon`` is given, ``n_cycles``
    counts positive maxima (peaks) and is converted to up-crossings,
    :math:`N=n\\,2\\sqrt{1-\\varepsilon^2}/(1+\\sqrt{1-\\varepsilon^2})`, i.e.
    :math:`\\hat a=\\sqrt{2m_0\\ln\\left(\\frac{2\\sqrt{1-\\varepsilon^2}}{1+\\sqrt{1-\\varepsilon^2}}n\\right)}`.
    (For a duration the up-crossing count already includes the bandwidth.) 0 when N <= 1.

    Parameters
    ----------
    m0 : float or array
        Variance [unit²].
    n_cycles : float or array, optional
        Number of cycles (or of positive maxima with ``epsilon``).
    duration : float, optional
        Duration [s] (needs ``m2``).
    m2 : float or array, optional
        Second moment in encounter frequency [unit² rad²/s²].
    epsilon : float or array, optional
        Bandwidth [-] for the correction.

    References
    ----------
    Longuet-Higgins (1952); Ochi (1973) eq. 11; Ochi (1998) §4.3.
    """
    m0 = _arr("m0", m0, nonneg=True)
    N = _cycles(m0, n_cycles, duration, m2, epsilon)
    return np.sqrt(2 * m0 * np.log(np.maximum(N, 1.0)))


def expected_largest(m0, n_cycles=None, *, duration=None, m2=None, epsilon=None, exact=False):
    """Expected (mean) largest amplitude in N cycles or a duration [unit].

    Asymptotic (Longuet-Higgins 1952, Cartwright & Longuet-Higgins 1956):

    .. math:: \\bar a_N=\\sqrt{2m_0}\\left(\\sqrt{\\ln N}+\\frac{\\gamma_E}{2\\sqrt{\\ln N}}\\right),

    :math:`\\gamma_E` Euler's constant. With ``exact=True`` the mean of the largest of N
    independent Rayleigh amplitudes, :math:`\\int_0^\\infty[1-(1-e^{-a^2/2m_0})^N]da`,
    by quadrature. ``epsilon`` as in :func:`most_probable_largest`.
    """
    m0 = _arr("m0", m0, nonneg=True)
    N = np.maximum(_cycles(m0, n_cycles, duration, m2, epsilon), 1.0)
    if not exact:
        lnN = np.log(N)
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.sqrt(2 * m0) * (np.sqrt(lnN) + np.where(lnN > 0, EULER_GAMMA / (2 * np.sqrt(lnN)), 0.0))
        return np.where(lnN > 0, r, 0.0)
    m0b, Nb = np.broadcast_arrays(m0, N)
    out = np.empty(m0b.shape)
    for i in np.ndindex(m0b.shape):
        n = float(Nb[i])
        f = lambda x: -np.expm1(n * np.log1p(-np.exp(-x * x / 2))) if x > 0 else 1.0
        xm = np.sqrt(2 * np.log(n)) if n > 1 else 1.0
        val = quad(f, 0, xm, limit=200)[0] + quad(f, xm, xm + 40, limit=200)[0]
        out[i] = np.sqrt(m0b[i]) * val
    return out


def probability_of_exceeding_in(level, m0, n_cycles=None, *, duration=None, m2=None):
    """Probability that the largest amplitude in N cycles exceeds ``level`` [-].

    .. math:: P=1-\\left(1-e^{-a^2/(2m_0)}\\right)^N

    (independent Rayleigh amplitudes; Ochi 1973, the "risk parameter" α).
    """
    m0 = _arr("m0", m0, positive=True)
    N = _cycles(m0, n_cycles, duration, m2, None)
    q = rayleigh_exceedance(level, m0)
    return -np.expm1(N * np.log1p(-np.minimum(q, 1 - 1e-300)))


def short_term_statistics(spectra, duration=3 * 3600.0):
    """Short-term statistics of every response in a response-spectra Dataset.

    Parameters
    ----------
    spectra : xarray.Dataset
        Output of :func:`stripcore.response.response_spectra` or
        :func:`stripcore.response.short_crested` (variables ``v_moments`` with dim ``order``).
    duration : float, default 3 h
        Storm duration [s] for the most probable and expected largest values.

    The number of cycles is the up-crossing count N = duration/T_z, which already
    accounts for the bandwidth (counting positive maxima and applying Ochi's
    correction gives the same N exactly); for a count of peaks use
    :func:`most_probable_largest` with ``epsilon``.

    Returns
    -------
    xarray.Dataset
        For each response ``v``: ``v_m0`` .. ``v_m4``, ``v_significant_amplitude``
        (2√m0), ``v_significant_double_amplitude`` (4√m0), ``v_rms``, ``v_tz``,
        ``v_t1``, ``v_tc``, ``v_bandwidth``, ``v_n_cycles``,
        ``v_most_probable_largest``, ``v_expected_largest`` (in ``duration``); and
        ``v_tp`` from the encounter spectrum.
    """
    out = xr.Dataset()
    names = [n[: -len("_moments")] for n in spectra.data_vars if n.endswith("_moments")]
    if not names:
        raise SpectralInputError("no '<response>_moments' variables: pass the output of response_spectra",
                                 "no-moments")
    for n in names:
        mom = spectra[n + "_moments"]
        unit = mom.attrs.get("units", "")
        u = unit.split(")2")[0].lstrip("(") if ")2" in unit else ""
        m = {k: mom.sel(order=k).drop_vars("order") for k in (0, 1, 2, 4)}
        eps = xr.apply_ufunc(bandwidth, m[0], m[2], m[4])
        N = duration / xr.apply_ufunc(zero_upcrossing_period, m[0], m[2])
        N = N.fillna(0.0)
        vals = {
            "m0": (m[0], f"({u})2"), "m1": (m[1], f"({u})2 rad/s"), "m2": (m[2], f"({u})2 (rad/s)2"),
            "m4": (m[4], f"({u})2 (rad/s)4"),
            "rms": (np.sqrt(m[0]), u),
            "significant_amplitude": (2 * np.sqrt(m[0]), u),
            "significant_double_amplitude": (4 * np.sqrt(m[0]), u),
            "tz": (xr.apply_ufunc(zero_upcrossing_period, m[0], m[2]), "s"),
            "t1": (xr.apply_ufunc(mean_period, m[0], m[1]), "s"),
            "tc": (xr.apply_ufunc(crest_period, m[2], m[4]), "s"),
            "bandwidth": (eps, "1"),
            "n_cycles": (N, "1"),
            "most_probable_largest": (np.sqrt(2 * m[0] * np.log(np.maximum(N, 1.0))), u),
            "expected_largest": (xr.apply_ufunc(expected_largest, m[0], N), u),
        }
        enc = n + "_encounter"
        if enc in spectra:
            e = spectra[enc]
            tp = xr.apply_ufunc(peak_period, e.omega_e, e, input_core_dims=[["omega_e"], ["omega_e"]])
            vals["tp"] = (tp, "s")
        for k, (v, unit_k) in vals.items():
            v = v.copy()
            v.attrs = {"units": unit_k}
            out[f"{n}_{k}"] = v
    out.attrs = dict(spectra.attrs, duration=float(duration))
    return out


__all__ = ["spectral_moments", "bandwidth", "significant_amplitude", "significant_double_amplitude",
           "zero_upcrossing_period", "mean_period", "crest_period", "peak_period", "upcrossing_rate",
           "rayleigh_exceedance", "maxima_exceedance", "number_of_cycles", "most_probable_largest",
           "expected_largest", "probability_of_exceeding_in", "short_term_statistics", "EULER_GAMMA"]
