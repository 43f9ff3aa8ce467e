"""Bow emergence, slamming and deck wetness (stripcore.slamming).

Sources of truth: Ochi (1964) for the criteria, the Gaussian expressions with
variances known in closed form (Pierson–Moskowitz moments), and a Monte Carlo
count of threshold crossings (Rice 1944) on a simulated Gaussian process.
"""
import numpy as np
import pytest

from stripcore import response, slamming, spectra
from stripcore.spectra import SpectralInputError
from test_stripcore_response import G, synthetic_rao

HS, TZ = 4.0, 8.0


def fixed_ship_dataset():
    """Synthetic RAO Dataset of a ship that does not move (U = 0): relative_motion = -wave(x), |r| = 1,
    so the relative-motion variance is the wave variance and the relative-velocity variance its m2."""
    ds = synthetic_rao(omega=np.geomspace(0.05, 40.0, 1500), mu=[np.pi], U=[0.0], x=[0.0, 40.0])
    k = ds.wavenumber
    ds["relative_motion"] = -np.exp(-1j * k * ds.x * np.cos(ds.wave_direction)).broadcast_like(ds.relative_motion)
    ds["relative_motion"].attrs["units"] = "m/m"
    return ds


@pytest.fixture(scope="module")
def spec():
    ds = fixed_ship_dataset()
    return response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, "pm", HS, tz=TZ),
                                     ["relative_motion"])


def test_slamming_probability_equals_the_gaussian_expression(spec):
    """Source of truth: Ochi (1964) P = exp(-T^2/(2 s_r^2) - v*^2/(2 s_v^2)) with the variances known in
    closed form for a fixed ship in a PM sea: s_r^2 = Hs^2/16, s_v^2 = m2 = s_r^2 (2 pi/Tz)^2
    (definition of Tz); within 1 % (the integration grid ends at 40 rad/s)."""
    L, draft, freeboard = 100.0, 2.0, 3.0
    out = slamming.slamming_statistics(spec, 40.0, draft, freeboard, length=L).isel(forward_speed=0, wave_direction=0)
    s_r2 = HS ** 2 / 16
    s_v2 = s_r2 * (2 * np.pi / TZ) ** 2
    v = 0.093 * np.sqrt(G * L)
    assert abs(float(out.slamming_probability) / np.exp(-draft ** 2 / (2 * s_r2) - v ** 2 / (2 * s_v2)) - 1) < 1e-2
    assert abs(float(out.emergence_probability) / np.exp(-draft ** 2 / (2 * s_r2)) - 1) < 1e-2
    assert abs(float(out.deck_wetness_probability) / np.exp(-freeboard ** 2 / (2 * s_r2)) - 1) < 1e-2
    # per hour = 3600 nu0 P with nu0 = 1/Tz
    assert abs(float(out.slamming_per_hour) / (3600 / TZ * float(out.slamming_probability)) - 1) < 1e-2
    assert out.attrs["threshold_velocity"] == pytest.approx(v, rel=1e-14)


def test_threshold_velocity_is_ochis_12_ft_per_s():
    """Source of truth: Ochi (1964): 12 ft/s for a 520 ft ship, Froude-scaled 0.093 sqrt(g L)."""
    ft = 0.3048
    assert slamming.ochi_threshold_velocity(520 * ft, 32.174 * ft) / (12 * ft) == pytest.approx(1.0, abs=5e-3)


def test_slamming_rate_against_monte_carlo():
    """Source of truth: Monte Carlo: a random-phase Gaussian relative motion r(t) (PM spectrum, fixed
    seed, ~5000 cycles); the number of down-crossings of the draft with |dr/dt| > v* (velocity
    interpolated to the crossing: the sample before it is biased low by the deceleration) per zero
    up-crossing is Ochi's slamming probability (Rice's joint crossing formula), within 5 %."""
    rng = np.random.default_rng(3)
    n = 400
    w = np.linspace(0.2, 4.0, n + 1)
    w = w[:-1] + np.diff(w) * rng.uniform(size=n)
    dw = 3.8 / n
    a = np.sqrt(2 * spectra.pierson_moskowitz(w, HS, tz=TZ) * dw)
    ph = rng.uniform(0, 2 * np.pi, n)
    m0 = np.sum(a ** 2) / 2
    m2 = np.sum((a * w) ** 2) / 2
    draft, vstar = 1.0 * np.sqrt(m0), 1.0 * np.sqrt(m2)
    t = np.arange(0, 5000 * TZ, 0.25)
    r = np.empty_like(t)
    rd = np.empty_like(t)
    for i in range(0, t.size, 8192):
        arg = np.outer(t[i:i + 8192], w) + ph
        r[i:i + 8192] = np.cos(arg) @ a
        rd[i:i + 8192] = -np.sin(arg) @ (a * w)
    down = np.nonzero((r[:-1] > draft) & (r[1:] <= draft))[0]
    tau = (r[down] - draft) / (r[down] - r[down + 1])            # velocity interpolated to the crossing
    slams = np.count_nonzero(np.abs(rd[down] + tau * (rd[down + 1] - rd[down])) > vstar)
    cycles = np.count_nonzero((r[:-1] < 0) & (r[1:] >= 0))
    p = slamming.slamming_probability(m0, m2, draft, vstar)
    print(f"slamming MC/analytic - 1 = {slams / cycles / p - 1:+.4f}, emergence "
          f"{down.size / cycles / slamming.emergence_probability(m0, draft) - 1:+.4f}")
    assert abs(slams / cycles / p - 1) < 0.05
    assert abs(down.size / cycles / slamming.emergence_probability(m0, draft) - 1) < 0.05


def test_slamming_bad_input(spec):
    """Source of truth: docs/design.md "Bad input": ValueError subclasses naming the rule."""
    with pytest.raises(SpectralInputError, match="not an output position"):
        slamming.slamming_statistics(spec, 12.3, 2.0, 3.0, length=100.0)
    with pytest.raises(SpectralInputError, match="draft"):
        slamming.slamming_statistics(spec, 40.0, -2.0, 3.0, length=100.0)
    with pytest.raises(SpectralInputError, match="relative_motion"):
        slamming.slamming_statistics(spec.drop_vars("relative_motion_moments"), 40.0, 2.0, 3.0, length=100.0)
    with pytest.raises(SpectralInputError, match="length"):
        slamming.ochi_threshold_velocity(-5.0)


def test_zero_relative_motion_gives_zero_rates_without_warnings():
    """Source of truth: a motion with zero variance never reaches a positive draft, freeboard or threshold
    velocity and has no cycles: probabilities and rates are 0 (the limits of Ochi's expressions as m0 -> 0),
    with no floating-point warning."""
    import warnings
    with np.errstate(divide="raise", invalid="raise", over="raise"), warnings.catch_warnings():
        warnings.simplefilter("error")
        assert slamming.emergence_probability(0.0, 5.0) == 0.0
        assert slamming.deck_wetness_probability(0.0, 3.0) == 0.0
        assert slamming.slamming_probability(0.0, 0.0, 5.0, 2.0) == 0.0
        assert slamming.slamming_probability(1.0, 0.0, 1.0, 2.0) == 0.0       # velocity never above v*
        assert slamming.events_per_hour(1.0, 0.0, 0.0) == 0.0
        m0 = np.array([0.0, 2.0])
        np.testing.assert_allclose(slamming.emergence_probability(m0, 2.0), [0.0, np.exp(-1.0)], rtol=1e-15)


def test_slamming_station_must_be_finite(spec):
    """Source of truth: docs/design.md "Bad input": a NaN station, draft or freeboard is refused naming it
    (a NaN station must not select a position)."""
    for kw, name in (({"x": np.nan}, "x"), ({"draft": np.nan}, "draft"), ({"freeboard": np.inf}, "freeboard")):
        args = dict(x=40.0, draft=5.0, freeboard=5.0)
        args.update(kw)
        with pytest.raises(SpectralInputError, match=name):
            slamming.slamming_statistics(spec, args["x"], args["draft"], args["freeboard"], length=100.0)
