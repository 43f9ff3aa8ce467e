"""Short-term statistics (stripcore.statistics) and the ``stripcore stats`` command.

Sources of truth are named in each test: a Monte Carlo random-phase simulation of
the response in the ship's frame (wave components at their own encounter
frequencies, so following seas fold by themselves), Rice's formulas, the
Cartwright–Longuet-Higgins distribution of maxima, closed-form moments.
"""
import warnings

import numpy as np
import pytest
from scipy.special import ndtr

from stripcore import response, spectra
from stripcore import statistics as st
from stripcore.spectra import SpectralInputError
from test_stripcore_response import G, synthetic_rao

W0, W1 = 0.2, 2.5


def simulate(U, mu, duration, dt, n_comp=500, seed=1):
    """Random-phase synthesis of heave of the synthetic RAO in a JONSWAP sea (Hs 5 m, Tp 10 s).

    x(t) = sum_j |H_j| sqrt(2 S_j dw) cos(w_e,j t + phi_j + arg H_j), with wave frequencies jittered
    in equal cells of [W0, W1] and w_e,j = w_j - w_j^2 U cos(mu)/g (signed)."""
    rng = np.random.default_rng(seed)
    dw = (W1 - W0) / n_comp
    w = W0 + dw * (np.arange(n_comp) + rng.uniform(size=n_comp))
    H = synthetic_rao(omega=w, mu=[mu], U=[U]).heave.values[0, 0]
    a = np.abs(H) * np.sqrt(2 * spectra.jonswap(w, 5.0, 10.0) * dw)
    we = w - w * w / G * U * np.cos(mu)
    ph = rng.uniform(0, 2 * np.pi, n_comp) + np.angle(H)
    t = np.arange(0.0, duration, dt)
    x = np.empty_like(t)
    for i in range(0, t.size, 8192):
        tt = t[i:i + 8192]
        x[i:i + 8192] = np.cos(np.outer(tt, we) + ph) @ a
    return t, x


def statistics_for(U, mu):
    ds = synthetic_rao(omega=np.linspace(W0, W1, 461), mu=[mu], U=[U])
    sea = spectra.wave_spectrum(ds.omega.values, "jonswap", 5.0, tp=10.0)
    out = st.short_term_statistics(response.response_spectra(ds, sea, ["heave"]))
    return out.isel(forward_speed=0, wave_direction=0)


@pytest.fixture(scope="module", params=[("head", 5.0, np.pi, 0.2), ("following", 5.0, 0.0, 0.5)], ids=lambda p: p[0])
def mc(request):
    name, U, mu, dt = request.param
    stats = statistics_for(U, mu)
    tz = float(stats.heave_tz)
    t, x = simulate(U, mu, duration=6000 * tz, dt=dt)
    return name, U, mu, stats, t, x


def test_monte_carlo_significant_amplitude_and_upcrossing_period(mc):
    """Source of truth: Monte Carlo random-phase time series of the response (fixed seed, 6000 mean
    cycles) in the ship's frame, in head seas and in following seas where w_e(w) folds: significant
    amplitude 2 std(x) and the mean zero-up-crossing period duration/N+ within 2 % of
    2 sqrt(m0) and 2 pi sqrt(m0/m2) from the encounter moments."""
    name, U, mu, stats, t, x = mc
    if name == "following":
        a = U / G
        assert W0 < 0.5 / a < 1 / a < W1          # the simulated components do cover all three branches
    sig_mc = 2 * x.std()
    nup = np.count_nonzero((x[:-1] < 0) & (x[1:] >= 0))
    tz_mc = (t[-1] - t[0]) / nup
    assert abs(sig_mc / float(stats.heave_significant_amplitude) - 1) < 0.02
    assert abs(tz_mc / float(stats.heave_tz) - 1) < 0.02


def test_monte_carlo_level_upcrossings_follow_rice(mc):
    """Source of truth: Rice (1944): nu+(a) = nu0 exp(-a^2 / 2 m0); counted in the Monte Carlo series
    at a = 1 and 1.5 standard deviations, within 4 %."""
    name, U, mu, stats, t, x = mc
    m0, m2 = float(stats.heave_m0), float(stats.heave_m2)
    T = t[-1] - t[0]
    for k in (1.0, 1.5):
        lev = k * np.sqrt(m0)
        n = np.count_nonzero((x[:-1] < lev) & (x[1:] >= lev))
        assert abs(n / T / st.upcrossing_rate(lev, m0, m2) - 1) < 0.04


def test_monte_carlo_maxima_follow_cartwright_longuet_higgins(mc):
    """Source of truth: Cartwright & Longuet-Higgins (1956) distribution of maxima for the bandwidth
    eps of the moments, and Ochi's (1973) count of positive maxima, N+ = n_pos 2q/(1+q), q = sqrt(1-eps^2),
    both checked on the Monte Carlo series (head seas; within 5 %)."""
    name, U, mu, stats, t, x = mc
    if name != "head":
        pytest.skip("sampling too coarse for maxima in the following-sea series")
    m0 = float(stats.heave_m0)
    eps = float(stats.heave_bandwidth)
    i = np.nonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]))[0] + 1
    peaks = x[i]
    for k in (0.5, 1.0, 2.0):
        emp = np.mean(peaks > k * np.sqrt(m0))
        assert abs(emp / st.maxima_exceedance(k * np.sqrt(m0), m0, eps) - 1) < 0.05
    q = np.sqrt(1 - eps ** 2)
    nup = np.count_nonzero((x[:-1] < 0) & (x[1:] >= 0))
    assert abs(np.count_nonzero(peaks > 0) * 2 * q / (1 + q) / nup - 1) < 0.05


def test_moments_and_bandwidth_of_a_rectangular_spectrum():
    """Source of truth: closed form m_n = c (b^{n+1} - a^{n+1})/(n+1) for S = c on [a, b];
    eps = sqrt(1 - m2^2/(m0 m4))."""
    a, b, c = 0.5, 1.5, 2.0
    w = np.linspace(a, b, 20001)
    m = st.spectral_moments(w, np.full_like(w, c))
    ref = [c * (b ** (n + 1) - a ** (n + 1)) / (n + 1) for n in (0, 1, 2, 4)]
    np.testing.assert_allclose(m, ref, rtol=1e-8)
    eps = st.bandwidth(*ref[0:1], ref[2], ref[3])
    assert abs(eps - np.sqrt(1 - ref[2] ** 2 / (ref[0] * ref[3]))) < 1e-15
    assert abs(st.zero_upcrossing_period(ref[0], ref[2]) - 2 * np.pi * np.sqrt(ref[0] / ref[2])) < 1e-12
    widths = np.full(1000, (b - a) / 1000)
    centres = a + widths * (np.arange(1000) + 0.5)
    assert abs(st.spectral_moments(centres, np.full(1000, c), orders=(0,), widths=widths)[0] - ref[0]) < 1e-12


def test_maxima_distribution_limits():
    """Source of truth: Cartwright & Longuet-Higgins (1956): eps -> 0 gives Rayleigh exp(-x^2/2),
    eps = 1 the Gaussian 1 - Phi(x)."""
    x = np.linspace(0, 4, 41)
    np.testing.assert_allclose(st.maxima_exceedance(x, 1.0, 1e-9), np.exp(-x ** 2 / 2), atol=1e-12)
    np.testing.assert_allclose(st.maxima_exceedance(x, 1.0, 1.0), 1 - ndtr(x), atol=1e-15)
    np.testing.assert_allclose(st.rayleigh_exceedance(x, 1.0), np.exp(-x ** 2 / 2), rtol=1e-15)


def test_largest_values_against_monte_carlo():
    """Source of truth: Monte Carlo maxima of N = 1000 independent Rayleigh amplitudes (fixed seed,
    20000 repetitions): their mean equals expected_largest (exact) within 0.5 % and the asymptotic
    formula within 1 %; the histogram mode is near sqrt(2 ln N) (within 3 %)."""
    rng = np.random.default_rng(7)
    N = 1000
    a = np.sqrt(-2 * np.log(rng.uniform(size=(20000, N)))).max(axis=1)
    assert abs(a.mean() / st.expected_largest(1.0, N, exact=True) - 1) < 5e-3
    assert abs(a.mean() / st.expected_largest(1.0, N) - 1) < 1e-2
    h, e = np.histogram(a, bins=60)
    mode = 0.5 * (e[np.argmax(h)] + e[np.argmax(h) + 1])
    assert abs(mode / st.most_probable_largest(1.0, N) - 1) < 3e-2


def test_most_probable_largest_duration_and_bandwidth_correction():
    """Source of truth: Ochi (1973): N = T/Tz for a duration; with n positive maxima and bandwidth eps
    the up-crossing count is n 2 sqrt(1-eps^2)/(1+sqrt(1-eps^2)) (1 for eps = 0)."""
    m0, m2 = 4.0, 0.36
    tz = 2 * np.pi * np.sqrt(m0 / m2)
    assert abs(st.most_probable_largest(m0, duration=3 * 3600, m2=m2) - np.sqrt(2 * m0 * np.log(3 * 3600 / tz))) < 1e-12
    assert st.most_probable_largest(m0, 1000, epsilon=0.0) == pytest.approx(st.most_probable_largest(m0, 1000))
    q = np.sqrt(1 - 0.6 ** 2)
    assert st.most_probable_largest(m0, 1000, epsilon=0.6) == pytest.approx(
        np.sqrt(2 * m0 * np.log(1000 * 2 * q / (1 + q))), rel=1e-14)
    assert st.probability_of_exceeding_in(st.most_probable_largest(m0, 1000), m0, 1000) == pytest.approx(
        1 - (1 - 1 / 1000) ** 1000, rel=1e-10)


def test_statistics_bad_input():
    """Source of truth: docs/design.md "Bad input": ValueError subclasses with the argument named."""
    with pytest.raises(SpectralInputError, match="exactly one"):
        st.most_probable_largest(1.0)
    with pytest.raises(SpectralInputError, match="m2"):
        st.most_probable_largest(1.0, duration=3600)
    with pytest.raises(SpectralInputError, match="m0"):
        st.upcrossing_rate(0.0, -1.0, 1.0)
    with pytest.raises(SpectralInputError, match="moments"):
        import xarray as xr
        st.short_term_statistics(xr.Dataset())


# ------------------------------------------------------------------ CLI
@pytest.fixture(scope="module")
def rao_file(tmp_path_factory):
    from stripcore import io
    p = tmp_path_factory.mktemp("rao") / "rao.nc"
    io.write(synthetic_rao(mu=np.radians([90, 135, 180]), U=[5.0]), p)
    return p


def test_cli_stats_prints_and_writes(rao_file, tmp_path, capsys):
    """Source of truth: the API (``stripcore stats`` prints significant values and most probable maxima for
    every response and writes a netCDF of the response spectra), values equal to the API."""
    from stripcore import cli_spectral, io
    out = tmp_path / "spectra.nc"
    rc = cli_spectral.main(["stats", str(rao_file), "--spectrum", "jonswap", "--hs", "5", "--tp", "10",
                            "--spreading", "1", "-o", str(out)])
    assert rc == 0
    text = capsys.readouterr().out
    for name in ("heave", "pitch", "relative_motion", "vertical_bending_moment", "relative_velocity"):
        assert name in text
    res = io.read(out)
    ds = io.read(rao_file)
    sp = response.short_crested(response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, "jonswap", 5,
                                                                                     tp=10)), s=1)
    ref = st.short_term_statistics(sp)
    np.testing.assert_allclose(res.heave_significant_amplitude.values, ref.heave_significant_amplitude.values,
                               rtol=1e-12)
    assert "heave_encounter" in res and "vertical_bending_moment_most_probable_largest" in res


def test_cli_stats_bad_input_is_one_line(rao_file, capsys):
    """Source of truth: docs/design.md "Bad input" (one-line message, exit status 2, no traceback)."""
    from stripcore import cli_spectral
    rc = cli_spectral.main(["stats", str(rao_file), "--hs", "-5", "--tp", "10", "-o", ""])
    err = capsys.readouterr().err
    assert rc == 2 and "negative" in err and "Traceback" not in err and err.count("\n") == 1


# ------------------------------------------------------------------ zero and round-off variance
def test_zero_variance_has_defined_limits_without_warnings():
    """Source of truth: the limits of an identically zero process (a load at a free end of the hull):
    it crosses no level (rates and cycle counts 0), every amplitude and maximum is 0 (exceedance of a
    level a >= 0 is 0, of a < 0 is 1), largest values are 0; the periods and the bandwidth, 0/0 there,
    take the documented fill UNDEFINED_VALUE. No numpy floating-point warning may be raised."""
    with np.errstate(divide="raise", invalid="raise", over="raise"), warnings.catch_warnings():
        warnings.simplefilter("error")
        assert st.UNDEFINED_VALUE == 0.0
        for f, args in ((st.zero_upcrossing_period, (0.0, 0.0)), (st.mean_period, (0.0, 0.0)),
                        (st.crest_period, (0.0, 0.0)), (st.bandwidth, (0.0, 0.0, 0.0))):
            assert f(*args) == st.UNDEFINED_VALUE
            assert f(*args, undefined=-1.0) == -1.0
        assert st.peak_period(np.linspace(0.1, 2, 20), np.zeros(20)) == st.UNDEFINED_VALUE
        assert st.upcrossing_rate(0.5, 0.0, 0.0) == 0.0
        assert st.number_of_cycles(3600.0, 0.0, 0.0) == 0.0
        assert st.rayleigh_exceedance(0.5, 0.0) == 0.0 and st.rayleigh_exceedance(0.0, 0.0) == 0.0
        assert st.rayleigh_exceedance(-0.5, 0.0) == 1.0
        assert st.maxima_exceedance(0.5, 0.0, 0.4) == 0.0 and st.maxima_exceedance(-0.5, 0.0, 0.4) == 1.0
        assert st.most_probable_largest(0.0, duration=3600.0, m2=0.0) == 0.0
        assert st.expected_largest(0.0, duration=3600.0, m2=0.0) == 0.0
        assert st.expected_largest(0.0, 100.0, exact=True) == 0.0
        assert st.probability_of_exceeding_in(0.5, 0.0, 100.0) == 0.0
        # arrays mixing zero and positive variance: the positive entries are the plain formulas
        m0, m2 = np.array([0.0, 4.0]), np.array([0.0, 1.0])
        np.testing.assert_array_equal(st.zero_upcrossing_period(m0, m2), [0.0, 2 * np.pi * 2.0])
        np.testing.assert_allclose(st.upcrossing_rate(0.0, m0, m2), [0.0, 0.5 / (2 * np.pi)], rtol=1e-15)


@pytest.mark.parametrize("call,match", [
    (lambda: st.zero_upcrossing_period(-1.0, 1.0), "m0 must be >= 0, got -1"),
    (lambda: st.mean_period(1.0, np.nan), "m1 must be finite"),
    (lambda: st.bandwidth(1.0, 1.0, -2.0), "m4 must be >= 0"),
    (lambda: st.crest_period(np.inf, 1.0), "m2 must be finite"),
    (lambda: st.most_probable_largest(1.0, 100.0, epsilon=np.nan), "epsilon must be finite"),
    (lambda: st.statistics_defined([1.0, -1.0]), "m0 must be >= 0"),
    (lambda: st.peak_period([0.1, 0.2], [1.0, 2.0]), "at least 3 frequencies"),
])
def test_bad_moments_are_refused(call, match):
    """Source of truth: docs/design.md "Bad input": a moment that is NaN or negative is refused with the
    argument named, never turned into a NaN period."""
    with pytest.raises(SpectralInputError, match=match):
        call()


def free_end_rao():
    """Synthetic RAO whose shear force is identically zero at x = 0 and at round-off level at x = +-L/2
    (sin(+-pi) ~ 1e-16), and whose bending moment cos^2(pi x / L) is at round-off at x = +-L/2."""
    return synthetic_rao(omega=np.linspace(0.2, 2.5, 116), mu=np.radians([120, 150, 180]), U=[5.0],
                         x=[-50.0, -25.0, 0.0, 25.0, 50.0])


@pytest.mark.parametrize("crest", ["long", "short"])
def test_free_end_statistics_are_defined_and_flagged(crest):
    """Source of truth: the rule of docs/conventions.md "Undefined statistics": where m0 is zero or at most
    ROUNDOFF_RTOL of the largest m0 of the response, the periods, bandwidth, cycle count and largest values are
    0 and <v>_defined is False; elsewhere the periods are Rice's 2 pi sqrt(m0/m2) etc. from the moments,
    and nothing is NaN. The flags are checked against m0 itself."""
    ds = free_end_rao()
    sp = response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, "jonswap", 5.0, tp=10.0))
    if crest == "short":
        sp = response.short_crested(sp, s=1.0)
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        out = st.short_term_statistics(sp)
    for name, v in out.data_vars.items():
        assert np.all(np.isfinite(v.values)), name
    for n in ("vertical_shear_force", "vertical_bending_moment", "heave"):
        m0, m1, m2 = (out[f"{n}_m{k}"].values for k in (0, 1, 2))
        expect = (m0 > st.ROUNDOFF_RTOL * m0.max())
        np.testing.assert_array_equal(out[f"{n}_defined"].values, expect)
        for k in ("tz", "t1", "tc", "tp", "bandwidth", "n_cycles", "most_probable_largest", "expected_largest"):
            assert np.all(out[f"{n}_{k}"].values[~expect] == 0.0), (n, k)
            assert out[f"{n}_{k}"].attrs["ancillary_variables"] == f"{n}_defined"
        m0, m1, m2 = m0[expect], m1[expect], m2[expect]
        np.testing.assert_allclose(out[f"{n}_tz"].values[expect], 2 * np.pi * np.sqrt(m0 / m2), rtol=1e-13)
        np.testing.assert_allclose(out[f"{n}_t1"].values[expect], 2 * np.pi * m0 / m1, rtol=1e-13)
    shear = out.vertical_shear_force_defined
    assert not shear.sel(x=0.0).any() and not shear.sel(x=50.0).any() and not shear.sel(x=-50.0).any()
    assert shear.sel(x=25.0).all()
    assert np.all(out.vertical_shear_force_significant_amplitude.sel(x=0.0).values == 0.0)
    assert not out.vertical_bending_moment_defined.sel(x=50.0).any()
    assert out.heave_defined.all()


def test_round_off_level_is_relative_to_the_response():
    """Source of truth: periods are ratios of moments, so scaling a response by c leaves them unchanged;
    a station scaled by 1e-5 (m0 ratio 1e-10 > ROUNDOFF_RTOL) keeps the periods of the unscaled one, a
    station scaled by 1e-7 (ratio 1e-14) is flagged undefined."""
    ds = synthetic_rao(mu=[np.pi], U=[5.0], x=[0.0, 10.0, 20.0])
    h = ds.heave.values[..., None]
    ds["vertical_displacement"] = (ds.vertical_displacement.dims, h * np.array([1.0, 1e-5, 1e-7]),
                                   {"units": "m/m"})
    sp = response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, "pm", 4.0, tz=8.0),
                                   ["vertical_displacement"])
    out = st.short_term_statistics(sp).isel(forward_speed=0, wave_direction=0)
    np.testing.assert_array_equal(out.vertical_displacement_defined.values, [True, True, False])
    tz = out.vertical_displacement_tz.values
    assert tz[1] == pytest.approx(tz[0], rel=1e-12) and tz[2] == 0.0
    assert out.vertical_displacement_significant_amplitude.values[2] == pytest.approx(
        1e-7 * out.vertical_displacement_significant_amplitude.values[0], rel=1e-12)


@pytest.mark.parametrize("duration", [0.0, -3600.0, np.nan, np.inf])
def test_duration_must_be_finite_and_positive(duration):
    """Source of truth: docs/design.md "Bad input" (a storm duration that is not finite and > 0 is refused,
    never turned into NaN or zero cycle counts)."""
    ds = synthetic_rao(mu=[np.pi], U=[5.0], x=[0.0])
    sp = response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, "pm", 4.0, tz=8.0), ["heave"])
    with pytest.raises(SpectralInputError, match="duration"):
        st.short_term_statistics(sp, duration=duration)
