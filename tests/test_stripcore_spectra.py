"""Wave spectra, spreading and period conversions (stripcore.spectra) and the wavespectra converters.

Sources of truth are named in each test: m0 = Hs^2/16 (definition Hs = 4 sqrt(m0)),
closed-form moments of A w^-5 exp(-B w^-4) (Gamma functions), the ITTC 1978
constants, DNV-RP-C205 §3.5.5 fits, normalisation of the spreading densities,
and the independent wavespectra package.
"""
import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import gamma as Gamma

from stripcore import spectra
from stripcore.spectra import SpectralInputError

W = np.linspace(1e-3, 12.0, 240001)


def m0_numeric(S):
    return np.trapezoid(S, W)


SPECTRA = {
    "pm-tp": lambda: spectra.pierson_moskowitz(W, 5.0, tp=10.0),
    "pm-tz": lambda: spectra.pierson_moskowitz(W, 3.0, tz=6.5),
    "pm-t1": lambda: spectra.pierson_moskowitz(W, 8.0, t1=11.0),
    "pm-te": lambda: spectra.pierson_moskowitz(W, 2.0, te=7.0),
    "bretschneider": lambda: spectra.bretschneider(W, 4.0, 9.0),
    "issc": lambda: spectra.issc(W, 6.0, 9.0),
    "ittc": lambda: spectra.ittc(W, 1.0, 5.0),
    "jonswap-1": lambda: spectra.jonswap(W, 5.0, 10.0, 1.0),
    "jonswap-2": lambda: spectra.jonswap(W, 5.0, 10.0, 2.0),
    "jonswap-3.3": lambda: spectra.jonswap(W, 5.0, 10.0, 3.3),
    "jonswap-7": lambda: spectra.jonswap(W, 12.0, 15.0, 7.0),
    "jonswap-sigmas": lambda: spectra.jonswap(W, 3.0, 8.0, 5.0, 0.05, 0.12),
    "jonswap-tz": lambda: spectra.spectrum_values(W, "jonswap", 4.0, tz=7.0, gamma=2.5),
}
HS = {"pm-tp": 5, "pm-tz": 3, "pm-t1": 8, "pm-te": 2, "bretschneider": 4, "issc": 6, "ittc": 1, "jonswap-1": 5,
      "jonswap-2": 5, "jonswap-3.3": 5, "jonswap-7": 12, "jonswap-sigmas": 3, "jonswap-tz": 4}


@pytest.mark.parametrize("name", list(SPECTRA))
def test_every_spectrum_integrates_to_hs2_over_16(name):
    """Source of truth: Hs = 4 sqrt(m0) (Longuet-Higgins 1952; ITTC) => m0 = Hs^2/16; within 0.1 %
    on w in (0, 12] rad/s (the PM tail beyond holds < 1e-4 of m0 here)."""
    err = m0_numeric(SPECTRA[name]()) / (HS[name] ** 2 / 16) - 1
    assert abs(err) < 1e-3


def test_jonswap_gamma_one_is_pierson_moskowitz():
    """Source of truth: gamma^r = 1 for gamma = 1, and C(1) = 1 (Hasselmann et al. 1973)."""
    np.testing.assert_allclose(spectra.jonswap(W, 5.0, 10.0, 1.0), spectra.pierson_moskowitz(W, 5.0, tp=10.0),
                               rtol=1e-12, atol=0)
    assert abs(spectra.jonswap_normalisation(1.0) - 1) < 1e-12


def test_pm_period_conversions_against_numerical_moments():
    """Source of truth: the definitions T1 = 2 pi m0/m1, Tz = 2 pi sqrt(m0/m2), Te = 2 pi m_-1/m0,
    Tp = 2 pi / w_peak, with moments by quadrature of the spectrum itself (not the Gamma-function
    formulas used in the code)."""
    tp = 10.0
    f = lambda w, n: w ** n * spectra.pierson_moskowitz(np.array([w]), 1.0, tp=tp)[0]
    m = {n: quad(f, 1e-6, 60, args=(n,), limit=400, epsrel=1e-12)[0] for n in (-1, 0, 1, 2)}
    assert abs(2 * np.pi * m[0] / m[1] / spectra.convert_period(tp, "tp", "t1") - 1) < 1e-4
    assert abs(2 * np.pi * np.sqrt(m[0] / m[2]) / spectra.convert_period(tp, "tp", "tz") - 1) < 2e-4
    assert abs(2 * np.pi * m[-1] / m[0] / spectra.convert_period(tp, "tp", "te") - 1) < 1e-6
    S = spectra.pierson_moskowitz(W, 1.0, tp=tp)
    assert abs(W[np.argmax(S)] - 2 * np.pi / tp) < 1e-4


def test_ittc_constants():
    """Source of truth: ITTC (1978) two-parameter spectrum S = 173 Hs^2 T1^-4 w^-5 exp(-691 T1^-4 w^-4).
    A and B are recovered from our spectrum's values (ln(S w^5) is linear in w^-4) and must equal
    the published constants within their three-digit rounding, 0.3 % (measured 172.79 and 691.17)."""
    hs, t1 = 4.0, 9.0
    w = np.linspace(0.3, 2.0, 200)
    y = np.log(spectra.ittc(w, hs, t1) * w ** 5)
    slope, intercept = np.polyfit(w ** -4.0, y, 1)
    assert abs(np.exp(intercept) * t1 ** 4 / hs ** 2 / 173 - 1) < 3e-3
    assert abs(-slope * t1 ** 4 / 691 - 1) < 3e-3


@pytest.mark.parametrize("g", [1.0, 2.0, 3.3, 5.0, 7.0])
def test_jonswap_period_ratios_against_dnv_fits(g):
    """Source of truth: DNV-RP-C205 (2021) eq. 3.5.5.9-10 cubic fits of Tz/Tp and T1/Tp for
    1 <= gamma <= 7 (stated accuracy about 0.5 %)."""
    tz = 0.6673 + 0.05037 * g - 0.006230 * g ** 2 + 0.0003341 * g ** 3
    t1 = 0.7303 + 0.04936 * g - 0.006556 * g ** 2 + 0.0003610 * g ** 3
    assert abs(spectra.period_ratio("tp", "tz", "jonswap", g) / tz - 1) < 5e-3
    assert abs(spectra.period_ratio("tp", "t1", "jonswap", g) / t1 - 1) < 5e-3


@pytest.mark.parametrize("g", [1.0, 3.3, 7.0])
def test_jonswap_normalisation_close_to_goda(g):
    """Source of truth: Goda's A_gamma = 1 - 0.287 ln(gamma) (DNV-RP-C205 eq. 3.5.5.5), an
    approximation of the exact constant (measured: 0 at gamma 1, 0.24 % at 3.3, 1.8 % at 7).
    The exact constant is checked independently by the Hs integration test."""
    assert abs(spectra.jonswap_normalisation(g) / (1 - 0.287 * np.log(g)) - 1) < 2.5e-2


def test_period_round_trip():
    """Source of truth: conversions are ratios, so tp -> tz -> t1 -> tp is the identity."""
    t = spectra.convert_period(spectra.convert_period(spectra.convert_period(11.0, "tp", "tz", "jonswap", 2.0),
                                                      "tz", "t1", "jonswap", 2.0), "t1", "tp", "jonswap", 2.0)
    assert abs(t - 11.0) < 1e-12


@pytest.mark.parametrize("kind,s", [("cosine", 1), ("cosine", 2), ("cosine", 7.5), ("cos2s", 1), ("cos2s", 10),
                                    ("cos2s", 30)])
def test_spreading_density_integrates_to_one(kind, s):
    """Source of truth: a spreading function is a probability density over direction,
    int D dtheta = 1 (Longuet-Higgins et al. 1963; ITTC 1978), by adaptive quadrature."""
    p = 0.7
    val = quad(lambda t: spectra.spreading_density(np.array([t]), p, s, kind)[0], p - np.pi, p + np.pi,
               points=[p - np.pi / 2, p, p + np.pi / 2], limit=400, epsabs=1e-13)[0]
    assert abs(val - 1) < 1e-9


def test_cos2_is_two_over_pi():
    """Source of truth: ITTC/ISSC cos^2 spreading D = (2/pi) cos^2(theta - theta0), |theta - theta0| < pi/2."""
    t = np.linspace(-1.5, 1.5, 31)
    np.testing.assert_allclose(spectra.cosine_spreading(t, 0.0, 1), 2 / np.pi * np.cos(t) ** 2, rtol=1e-13)
    assert spectra.cosine_spreading(np.array([1.7]), 0.0, 1)[0] == 0.0


@pytest.mark.parametrize("kind,s", [("cosine", 1), ("cos2s", 8)])
def test_spreading_weights_sum_to_one_and_match_cells(kind, s):
    """Source of truth: the weights are cell integrals of the density, hence sum to one on a grid
    that goes round the circle, and approach D(theta_j) dtheta for a fine grid."""
    th = np.radians(np.arange(0, 360, 10.0))
    w, cov = spectra.spreading_weights(th, np.pi, s, kind)
    assert abs(w.sum() - 1) < 1e-14 and abs(cov - 1) < 1e-12
    th2 = np.radians(np.arange(0, 360, 1.0))
    w2, _ = spectra.spreading_weights(th2, np.pi, s, kind)
    np.testing.assert_allclose(w2, spectra.spreading_density(th2, np.pi, s, kind) * np.radians(1.0), atol=2e-5)


def test_symmetric_weights_fold_the_mirror_headings():
    """Source of truth: for a port-starboard symmetric response the heading mu and 2 pi - mu are
    the same; folded weights on [0, pi] equal the full-circle weights of mu and 2 pi - mu summed."""
    half = np.radians(np.arange(0, 181, 15.0))
    full = np.radians(np.arange(0, 360, 15.0))
    for p in (np.radians(150), np.radians(180), np.radians(20)):
        wh, cov = spectra.spreading_weights(half, p, 1.0, symmetric=True)
        wf, _ = spectra.spreading_weights(full, p, 1.0)
        folded = np.zeros(half.size)
        for t, v in zip(full, wf):
            m = t if t <= np.pi + 1e-12 else 2 * np.pi - t
            folded[int(np.argmin(np.abs(half - m)))] += v
        np.testing.assert_allclose(wh, folded, atol=1e-12)
        assert abs(cov - 1) < 1e-12


def test_spreading_coverage_of_a_partial_heading_set():
    """Source of truth: closed-form integral of (2/pi) cos^2 (ITTC 1978): with headings 90..180 deg
    (15 deg apart) and beam seas as principal direction, the cells cover [82.5, 180] deg, i.e.
    0.5 + (phi + sin phi cos phi)/pi with phi = 7.5 deg; the rest is lumped into the 90 deg heading."""
    h = np.radians(np.arange(90, 181, 15.0))
    w, cov = spectra.spreading_weights(h, np.pi / 2, 1.0, symmetric=True)
    phi = np.radians(7.5)
    assert cov == pytest.approx(0.5 + (phi + np.sin(phi) * np.cos(phi)) / np.pi, rel=1e-12)
    assert w.sum() == pytest.approx(1.0, rel=1e-14)
    # the 90 deg cell [82.5, 97.5] holds 2 (phi + sin phi cos phi)/pi, plus all of the lumped 1 - coverage
    assert w[0] == pytest.approx(2 * (phi + np.sin(phi) * np.cos(phi)) / np.pi + (1 - cov), rel=1e-9)
    w2, cov2 = spectra.spreading_weights(np.radians([90, 120, 150, 180]), np.pi, 1.0)
    assert cov2 == pytest.approx(0.5 + (np.radians(15) + np.sin(np.radians(15)) * np.cos(np.radians(15))) / np.pi,
                                 rel=1e-12)


def test_wave_spectrum_dataarray_has_units_and_periods():
    """Source of truth: docs/conventions.md "Wave spectrum" (a DataArray with units) and the exact PM ratios."""
    da = spectra.wave_spectrum(np.linspace(0.1, 3, 50), "pm", 3.0, tz=8.5)
    assert da.attrs["units"] == "m2 s/rad" and da.omega.attrs["units"] == "rad/s"
    assert abs(da.attrs["tp"] - 8.5 / 0.7103706809856611) < 1e-9
    D = spectra.directional_spreading(np.radians(np.arange(0, 181, 15.0)), np.pi, 1, symmetric=True)
    assert abs(float(D.sum()) - 1) < 1e-14 and D.attrs["units"] == "1"


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("call,match", [
    (lambda: spectra.pierson_moskowitz(W, -1.0, tp=10), "negative"),
    (lambda: spectra.jonswap(W, -0.5, 10), "negative"),
    (lambda: spectra.jonswap(W, 5, 0.0), "Tp"),
    (lambda: spectra.jonswap(W, 5, -3.0), "Tp"),
    (lambda: spectra.pierson_moskowitz(W, 5, tp=np.nan), "finite"),
    (lambda: spectra.pierson_moskowitz(W, 5), "exactly one"),
    (lambda: spectra.pierson_moskowitz(W, 5, tp=8, tz=6), "exactly one"),
    (lambda: spectra.pierson_moskowitz([-1.0, 1.0], 5, tp=8), "negative"),
    (lambda: spectra.jonswap(W, 5, 10, gamma=0), "gamma"),
    (lambda: spectra.cosine_spreading(W, 0, s=-1), "exponent"),
    (lambda: spectra.wave_spectrum(W, "bogus", 5, tp=10), "unknown spectrum"),
    (lambda: spectra.convert_period(10, "tp", "tq"), "period must be"),
])
def test_bad_input_is_a_clear_value_error(call, match):
    """Source of truth: docs/design.md "Bad input" (ValueError subclass naming the argument and rule)."""
    with pytest.raises(SpectralInputError, match=match) as e:
        call()
    assert isinstance(e.value, ValueError) and e.value.rule


# ------------------------------------------------------------------ wavespectra
def test_wavespectra_hs_agrees():
    """Source of truth: the independent wavespectra package (efth in m2/Hz[/deg], freq in Hz,
    dir coming-from): its Hs of our spectra equals ours within 0.1 %."""
    pytest.importorskip("wavespectra")
    from stripcore import wavespectra_interop as wi
    w = np.linspace(0.05, 4.0, 800)
    S = spectra.wave_spectrum(w, "jonswap", 5.0, tp=10.0)
    ours = 4 * np.sqrt(np.trapezoid(S.values, w))
    assert abs(wi.hs_wavespectra(wi.to_wavespectra(S)) / ours - 1) < 1e-3
    th = np.radians(np.arange(0, 360, 5.0))
    E = spectra.directional_spectrum(S, th, np.pi, 4, "cos2s")
    e2 = wi.to_wavespectra(E, ship_heading=30.0)
    assert abs(wi.hs_wavespectra(e2) / ours - 1) < 1e-3
    # head seas (mu = pi) come from the ship's heading
    assert abs(float(e2.spec.dpm()) - 30.0) < 1e-6
    back = wi.from_wavespectra(e2, ship_heading=30.0)
    np.testing.assert_allclose(back.sel(wave_direction=E.wave_direction.values, method="nearest").values, E.values,
                               rtol=1e-12, atol=1e-15)


def test_wavespectra_jonswap_equals_ours():
    """Source of truth: wavespectra.construct.frequency.jonswap (independent implementation, scaled to
    the same Hs) equals stripcore.spectra.jonswap after conversion from Hz within 1e-4."""
    pytest.importorskip("wavespectra")
    import xarray as xr
    from wavespectra.construct.frequency import jonswap
    from stripcore import wavespectra_interop as wi
    w = np.linspace(0.05, 4.0, 800)
    f = xr.DataArray(w / (2 * np.pi), dims="freq", coords={"freq": w / (2 * np.pi)})
    theirs = wi.from_wavespectra(jonswap(freq=f, fp=0.1, gamma=3.3, hs=5.0))
    ours = spectra.jonswap(w, 5.0, 10.0, 3.3)
    assert np.max(np.abs(theirs.values - ours)) / ours.max() < 1e-4


@pytest.mark.parametrize("gamma,ok", [(0.5, False), (0.99, False), (1.0, True), (7.0, True), (10.0, True),
                                      (10.5, False), (100.0, False), (np.nan, False)])
def test_jonswap_gamma_range(gamma, ok):
    """Source of truth: JONSWAP_GAMMA_RANGE = [1, 10] (DNV-RP-C205 §3.5.5: 1 <= gamma <= 7 for wind seas,
    up to 10 for narrow swell; below 1 the peak would be suppressed): values outside are refused naming gamma."""
    assert spectra.JONSWAP_GAMMA_RANGE == (1.0, 10.0)
    if ok:
        S = spectra.jonswap(W, 5.0, 10.0, gamma=gamma)
        assert np.trapezoid(S, W) == pytest.approx(5.0 ** 2 / 16, rel=2e-3)
    else:
        with pytest.raises(SpectralInputError, match="gamma"):
            spectra.jonswap(W, 5.0, 10.0, gamma=gamma)
