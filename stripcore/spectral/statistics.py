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
        raise SpectralInputError(f"{name} must be finite, got {_first(a[~np.isfinite(a)])}", "not-finite")
    if positive and np.any(a <= 0):
        raise SpectralInputError(f"{name} must be > 0, got {_first(a[a <= 0])}", "not-positive")
    if nonneg and np.any(a < 0):
        raise SpectralInputError(f"{name} must be >= 0, got {_first(a[a < 0])}", "negative")
    return a


def _first(a):
    """The first element of ``a`` as a plain number for a message (``-1.5``, not ``np.float64(-1.5)``)."""
    return f"{float(np.ravel(a)[0]):g}"


#: Relative level below which a variance counts as round-off: where the m0 of a response is at most
#: ``ROUNDOFF_RTOL`` times the largest m0 of that response (over speeds, headings, positions), its
#: periods, bandwidth and cycle counts are not defined (e.g. the loads at the free ends of the hull).
ROUNDOFF_RTOL = 1e-12

#: Value given to a period, bandwidth, cycle count or rate that is not defined (docs/conventions.md
#: "Undefined statistics"): the variables carry a boolean ``<response>_defined`` next to them.
UNDEFINED_VALUE = 0.0


def _ratio(num, den):
    """``(num / den, ok)``: the ratio where both are > 0 (``ok``), 0 elsewhere (no 0/0, no warning)."""
    num, den = np.broadcast_arrays(np.asarray(num, float), np.asarray(den, float))
    ok = (num > 0) & (den > 0)
    out = np.zeros(num.shape)
    np.divide(num, den, out=out, where=ok)
    return out, ok


def _fill(value, ok, undefined):
    """``value`` where ``ok``, ``undefined`` elsewhere; a float for scalar input."""
    out = np.where(ok, value, float(undefined))
    return out[()] if out.ndim == 0 else out


def statistics_defined(m0, m1=None, m2=None, m4=None, *, reference=None, rtol=ROUNDOFF_RTOL):
    """Where the periods and the bandwidth of a response are defined [bool].

    True where :math:`m_0>` ``rtol`` × ``reference`` and every given higher moment is > 0;
    False for a response with zero variance (a load at a free end of the hull) and for
    variances at round-off level, whose ratios (periods) are noise.

    Parameters
    ----------
    m0, m1, m2, m4 : array_like
        Spectral moments [unit² (rad/s)^n], >= 0 (broadcast).
    reference : float, optional
        The variance the round-off level is relative to [unit²]; default the largest ``m0``.
    rtol : float, default :data:`ROUNDOFF_RTOL`
        Relative round-off level.

    Returns
    -------
    numpy.ndarray of bool (or bool)
    """
    m0 = _arr("m0", m0, nonneg=True)
    ref = float(np.max(m0, initial=0.0)) if reference is None else float(_arr("reference", reference, nonneg=True))
    ok = (m0 > 0) & (m0 > rtol * ref)
    for name, m in (("m1", m1), ("m2", m2), ("m4", m4)):
        if m is not None:
            ok = ok & (_arr(name, m, nonneg=True) > 0)
    return ok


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


def bandwidth(m0, m2, m4, *, undefined=UNDEFINED_VALUE):
    """Spectral bandwidth :math:`\\varepsilon=\\sqrt{1-m_2^2/(m_0m_4)}` [-] (Cartwright & Longuet-Higgins 1956).

    0 for a narrow-band process (Rayleigh maxima), 1 for a broad band (Gaussian maxima).
    Clipped to [0, 1] against round-off; ``undefined`` (default 0) where :math:`m_0m_4=0`
    (a response with zero variance, see :func:`statistics_defined`).
    """
    m0, m2, m4 = (_arr(n, v, nonneg=True) for n, v in (("m0", m0), ("m2", m2), ("m4", m4)))
    m0, m2, m4 = np.broadcast_arrays(m0, m2, m4)
    prod = m0 * m4
    ok = prod > 0
    r = np.zeros(prod.shape)
    np.divide(m2 ** 2, prod, out=r, where=ok)
    return _fill(np.sqrt(np.clip(1.0 - r, 0.0, 1.0)), ok, undefined)


def significant_amplitude(m0):
    """Significant (single) amplitude :math:`\\bar a_{1/3}=2\\sqrt{m_0}` [unit].

    Mean of the highest third of the amplitudes of a narrow-band Gaussian process
    (Longuet-Higgins 1952; exactly :math:`2.002\\sqrt{m_0}`, the customary value is 2).
    """
    return 2.0 * np.sqrt(_arr("m0", m0, nonneg=True))


def significant_double_amplitude(m0):
    """Significant double amplitude (height) :math:`4\\sqrt{m_0}` [unit] (like :math:`H_s`; Longuet-Higgins 1952)."""
    return 4.0 * np.sqrt(_arr("m0", m0, nonneg=True))


def zero_upcrossing_period(m0, m2, *, undefined=UNDEFINED_VALUE):
    """Mean zero-up-crossing period :math:`T_z=2\\pi\\sqrt{m_0/m_2}` [s] (Rice 1944).

    ``undefined`` (default 0) where :math:`m_0` or :math:`m_2` is zero (no 0/0; see
    :func:`statistics_defined`).
    """
    r, ok = _ratio(_arr("m0", m0, nonneg=True), _arr("m2", m2, nonneg=True))
    return _fill(2 * np.pi * np.sqrt(r), ok, undefined)


def mean_period(m0, m1, *, undefined=UNDEFINED_VALUE):
    """Mean (centroid) period :math:`T_1=2\\pi m_0/m_1` [s] (ITTC); ``undefined`` (default 0) where
    :math:`m_0` or :math:`m_1` is zero."""
    r, ok = _ratio(_arr("m0", m0, nonneg=True), _arr("m1", m1, nonneg=True))
    return _fill(2 * np.pi * r, ok, undefined)


def crest_period(m2, m4, *, undefined=UNDEFINED_VALUE):
    """Mean period between maxima :math:`T_c=2\\pi\\sqrt{m_2/m_4}` [s] (Cartwright & Longuet-Higgins 1956);
    ``undefined`` (default 0) where :math:`m_2` or :math:`m_4` is zero."""
    r, ok = _ratio(_arr("m2", m2, nonneg=True), _arr("m4", m4, nonneg=True))
    return _fill(2 * np.pi * np.sqrt(r), ok, undefined)


def peak_period(frequency, density, *, undefined=UNDEFINED_VALUE):
    """Peak period :math:`T_p=2\\pi/\\omega_{peak}` [s], the peak refined by a parabola through the
    three highest samples (last axis of ``density``); ``undefined`` (default 0) for an all-zero spectrum.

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
    if f.ndim != 1 or f.size < 3 or S.shape[-1:] != f.shape:
        raise SpectralInputError(f"peak_period needs at least 3 frequencies matching the last axis of the "
                                 f"density, got {f.shape} and {S.shape}", "spectrum-shape")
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
    ok = (np.max(S, axis=-1) > 0) & (fp > 0)
    return _fill(2 * np.pi / np.where(ok, fp, 1.0), ok, undefined)


def upcrossing_rate(level, m0, m2):
    """Mean rate of up-crossings of ``level`` :math:`a` [1/s] (Rice 1944).

    .. math:: \\nu_a^+=\\frac{1}{2\\pi}\\sqrt{\\frac{m_2}{m_0}}\\exp\\left(-\\frac{a^2}{2m_0}\\right)

    for a zero-mean Gaussian process with moments :math:`m_0` [unit²], :math:`m_2` [unit² rad²/s²];
    0 for a response with zero variance (it crosses no level).
    """
    a = np.asarray(level, float)
    r, ok = _ratio(_arr("m2", m2, nonneg=True), _arr("m0", m0, nonneg=True))
    m0 = np.where(ok, m0, 1.0)
    return _fill(np.sqrt(r) / (2 * np.pi) * np.exp(-a * a / (2 * m0)), ok, 0.0)


def rayleigh_exceedance(amplitude, m0):
    """Probability that an amplitude exceeds ``amplitude`` :math:`a`, narrow band [-].

    .. math:: P(A>a)=\\exp\\left(-\\frac{a^2}{2m_0}\\right)\\quad(a\\ge0)

    (Rayleigh; Longuet-Higgins 1952). Per zero-up-crossing cycle. For a response with zero
    variance (:math:`m_0=0`) every amplitude is 0: 1 for :math:`a<0`, 0 for :math:`a\\ge0`.
    """
    a = np.asarray(amplitude, float)
    m0 = _arr("m0", m0, nonneg=True)
    a, m0 = np.broadcast_arrays(a, m0)
    zero = m0 == 0
    p = np.where(a <= 0, 1.0, np.exp(-np.maximum(a, 0) ** 2 / (2 * np.where(zero, 1.0, m0))))
    return _fill(p, ~zero, 0.0) + np.where(zero & (a < 0), 1.0, 0.0)


def maxima_exceedance(amplitude, m0, epsilon):
    """Probability that a maximum (positive or negative) exceeds ``amplitude``, any bandwidth [-].

    Cartwright & Longuet-Higgins (1956), with :math:`\\xi=a/\\sqrt{m_0}`:

    .. math:: P(\\xi_{max}>\\xi)=1-\\Phi\\left(\\frac{\\xi}{\\varepsilon}\\right)
              +\\sqrt{1-\\varepsilon^2}\\,e^{-\\xi^2/2}\\,\\Phi\\left(\\frac{\\sqrt{1-\\varepsilon^2}}{\\varepsilon}\\xi\\right),

    :math:`\\Phi` the standard normal CDF; ε → 0 gives the Rayleigh law, ε = 1 the Gaussian.
    Per maximum (the rate of maxima is :math:`1/T_c`). For a response with zero variance
    (:math:`m_0=0`) every maximum is 0: 1 for :math:`a<0`, 0 for :math:`a\\ge0`.
    """
    a = np.asarray(amplitude, float)
    m0 = _arr("m0", m0, nonneg=True)
    a, m0 = np.broadcast_arrays(a, m0)
    zero = m0 == 0
    x = a / np.sqrt(np.where(zero, 1.0, m0))
    e = np.clip(_arr("epsilon", epsilon), 0.0, 1.0)
    q = np.sqrt(1 - e * e)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = np.where(e > 0, 1 - ndtr(x / np.where(e > 0, e, 1)), np.where(x > 0, 0.0, 1.0))
        t2 = np.where(e > 0, ndtr(q * x / np.where(e > 0, e, 1)), np.where(x >= 0, 1.0, 0.0))
    p = t1 + q * np.exp(-x * x / 2) * t2
    return np.where(zero, np.where(a < 0, 1.0, 0.0), p)


def number_of_cycles(duration, m0, m2):
    """Expected number of zero-up-crossing cycles :math:`N=T/T_z=\\frac{T}{2\\pi}\\sqrt{m_2/m_0}` in ``duration`` T [s].

    References
    ----------
    Rice (1944/45); Ochi (1973). 0 for a response with zero variance (no cycles; see
    :func:`statistics_defined`).
    """
    T = _arr("duration", duration, nonneg=True)
    r, ok = _ratio(_arr("m2", m2, nonneg=True), _arr("m0", m0, nonneg=True))
    return _fill(T * np.sqrt(r) / (2 * np.pi), ok, 0.0)


def _cycles(m0, n_cycles, duration, m2, epsilon):
    if (n_cycles is None) == (duration is None):
        raise SpectralInputError("give exactly one of n_cycles and duration", "cycles-or-duration")
    if duration is not None:
        if m2 is None:
            raise SpectralInputError("a duration needs m2 (the zero-up-crossing rate)", "need-m2")
        return number_of_cycles(duration, m0, m2)
    n = _arr("n_cycles", n_cycles, nonneg=True)
    if epsilon is not None:
        e = np.clip(_arr("epsilon", epsilon), 0, 1)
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

    (independent Rayleigh amplitudes; Ochi 1973, the "risk parameter" α); 0 for a positive
    level and a response with zero variance.
    """
    m0 = _arr("m0", m0, nonneg=True)
    N = _cycles(m0, n_cycles, duration, m2, None)
    q = rayleigh_exceedance(level, m0)
    return -np.expm1(N * np.log1p(-np.minimum(q, 1 - 1e-300)))


def short_term_statistics(spectra, duration=3 * 3600.0, *, rtol=ROUNDOFF_RTOL):
    """Short-term statistics of every response in a response-spectra Dataset.

    Parameters
    ----------
    spectra : xarray.Dataset
        Output of :func:`stripcore.response.response_spectra` or
        :func:`stripcore.response.short_crested` (variables ``v_moments`` with dim ``order``).
    duration : float, default 3 h
        Storm duration [s] for the most probable and expected largest values, finite and > 0.
    rtol : float, default :data:`ROUNDOFF_RTOL`
        Round-off level of the variance, relative to the largest ``m0`` of each response
        (:func:`statistics_defined`).

    The number of cycles is the up-crossing count N = duration/T_z, which already
    accounts for the bandwidth (counting positive maxima and applying Ochi's
    correction gives the same N exactly); for a count of peaks use
    :func:`most_probable_largest` with ``epsilon``.

    Where a response has zero variance (a load at a free end of the hull) or a variance at
    round-off level (below ``rtol`` times its largest), its periods, bandwidth and cycle count
    have no meaning: they are set to :data:`UNDEFINED_VALUE` (0), so are the largest values
    that depend on the cycle count, and ``v_defined`` is False there. Moments, rms and
    significant values are kept as computed (0 for zero variance). Nothing is NaN.

    Returns
    -------
    xarray.Dataset
        For each response ``v``: ``v_m0`` .. ``v_m4``, ``v_significant_amplitude``
        (2√m0), ``v_significant_double_amplitude`` (4√m0), ``v_rms``, ``v_tz``,
        ``v_t1``, ``v_tc``, ``v_bandwidth``, ``v_n_cycles``,
        ``v_most_probable_largest``, ``v_expected_largest`` (in ``duration``),
        ``v_tp`` from the encounter spectrum, and the boolean ``v_defined``.

    Raises
    ------
    SpectralInputError
        No moments in ``spectra``; a duration that is not finite and > 0.
    """
    duration = float(_arr("duration", duration))
    if not duration > 0:
        raise SpectralInputError(f"duration = {duration:g} s must be > 0", "duration")
    out = xr.Dataset()
    names = [n[: -len("_moments")] for n in spectra.data_vars if n.endswith("_moments")]
    if not names:
        raise SpectralInputError("no '<response>_moments' variables: pass the output of response_spectra",
                                 "no-moments")
    undefined_note = (f"{UNDEFINED_VALUE:g} where <response>_defined is false (zero or round-off variance: "
                      "no period; docs/conventions.md \"Undefined statistics\")")
    for n in names:
        mom = spectra[n + "_moments"]
        unit = mom.attrs.get("units", "")
        u = unit.split(")2")[0].lstrip("(") if ")2" in unit else ""
        m = {k: mom.sel(order=k).drop_vars("order") for k in (0, 1, 2, 4)}
        for k, v in m.items():
            if not np.all(np.isfinite(v.values)) or np.any(v.values < 0):
                raise SpectralInputError(f"{n}_moments: m{k} must be finite and >= 0 (the RAO or the spectrum "
                                         "holds NaN, inf or negative values)", "moments")
        ref = float(np.max(m[0].values, initial=0.0))
        defined = xr.apply_ufunc(statistics_defined, m[0], m[1], m[2], m[4], kwargs={"reference": ref, "rtol": rtol})
        eps = xr.apply_ufunc(bandwidth, m[0], m[2], m[4]).where(defined, UNDEFINED_VALUE)
        N = xr.apply_ufunc(number_of_cycles, duration, m[0], m[2]).where(defined, 0.0)
        period = lambda f, a, b: xr.apply_ufunc(f, a, b).where(defined, UNDEFINED_VALUE)
        vals = {
            "m0": (m[0], f"({u})2"), "m1": (m[1], f"({u})2 rad/s"), "m2": (m[2], f"({u})2 (rad/s)2"),
            "m4": (m[4], f"({u})2 (rad/s)4"),
            "rms": (np.sqrt(m[0]), u),
            "significant_amplitude": (2 * np.sqrt(m[0]), u),
            "significant_double_amplitude": (4 * np.sqrt(m[0]), u),
            "tz": (period(zero_upcrossing_period, m[0], m[2]), "s"),
            "t1": (period(mean_period, m[0], m[1]), "s"),
            "tc": (period(crest_period, m[2], m[4]), "s"),
            "bandwidth": (eps, "1"),
            "n_cycles": (N, "1"),
            "most_probable_largest": (np.sqrt(2 * m[0] * np.log(np.maximum(N, 1.0))), u),
            "expected_largest": (xr.apply_ufunc(expected_largest, m[0], N), u),
        }
        enc = n + "_encounter"
        if enc in spectra:
            e = spectra[enc]
            tp = xr.apply_ufunc(peak_period, e.omega_e, e, input_core_dims=[["omega_e"], ["omega_e"]])
            vals["tp"] = (tp.where(defined, UNDEFINED_VALUE), "s")
        flagged = ("tz", "t1", "tc", "tp", "bandwidth", "n_cycles", "most_probable_largest", "expected_largest")
        for k, (v, unit_k) in vals.items():
            v = v.copy()
            v.attrs = {"units": unit_k}
            if k in flagged:
                v.attrs.update(ancillary_variables=f"{n}_defined", undefined_value=UNDEFINED_VALUE,
                               comment=undefined_note.replace("<response>", n))
            out[f"{n}_{k}"] = v
        d = defined.copy()
        d.attrs = {"long_name": f"periods, bandwidth and cycle count of {n} are defined (variance above "
                                f"{rtol:g} of its largest and every moment > 0)", "rtol": float(rtol)}
        out[f"{n}_defined"] = d
    out.attrs = dict(spectra.attrs, duration=float(duration))
    return out


__all__ = ["spectral_moments", "bandwidth", "significant_amplitude", "significant_double_amplitude",
           "zero_upcrossing_period", "mean_period", "crest_period", "peak_period", "upcrossing_rate",
           "rayleigh_exceedance", "maxima_exceedance", "number_of_cycles", "most_probable_largest",
           "expected_largest", "probability_of_exceeding_in", "short_term_statistics", "EULER_GAMMA",
           "statistics_defined", "ROUNDOFF_RTOL", "UNDEFINED_VALUE"]
