"""Long-term statistics (stripcore.longterm), the shipped scatter diagrams and ``stripcore longterm``.

Sources of truth: hand computation (one sea state, one heading: the long-term
distribution is the short-term Rayleigh law), the up-crossing-weighted mixture
written out by hand for two sea states, maximum likelihood on synthetic Weibull
samples (and scipy.stats as an independent implementation), Monte Carlo lifetime
maxima, and SOURCE.md for the IACS Rec. 34 table.
"""
import fnmatch
import tomllib
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from stripcore import longterm as lt
from stripcore import spectra
from stripcore.spectra import SpectralInputError
from test_stripcore_response import G, synthetic_rao

YEAR = 365.25 * 86400


def hand_moments(ds, var, hs, tz, iu=0, im=0, ix=None):
    """m0 and m2 of ``var`` written out by hand: trapezoid of |H|^2 S and of w_e^2 |H|^2 S."""
    w = ds.omega.values
    H = ds[var].values[iu, im] if ix is None else ds[var].values[iu, im, :, ix]
    U, mu = ds.forward_speed.values[iu], ds.wave_direction.values[im]
    B = 16 * np.pi ** 3 / tz ** 4                          # two-parameter PM in Tz (ITTC)
    S = B * hs ** 2 / 4 / w ** 5 * np.exp(-B / w ** 4)
    we = w - w ** 2 / G * U * np.cos(mu)
    f0 = np.abs(H) ** 2 * S
    trap = lambda f: np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(w))
    return trap(f0), trap(we ** 2 * f0)


@pytest.fixture(scope="module")
def one():
    return synthetic_rao(mu=[np.radians(150)], U=[5.0], x=[0.0, 30.0])


def test_long_term_one_sea_state_one_heading_by_hand(one):
    """Source of truth: hand computation. One sea state (p = 1) and one heading: Q(x) = exp(-x^2/2 m0),
    N = years * 3.15576e7 s * nu0 with nu0 = sqrt(m2/m0)/(2 pi), return level sqrt(2 m0 ln N); the
    Weibull fit of a Rayleigh tail is exact (h = 2, q = sqrt(2 m0)) and the Gumbel lifetime maximum has
    u = sqrt(2 m0 ln N), beta = sqrt(2 m0)/(2 sqrt(ln N)). Agreement to round-off."""
    sd = lt.ScatterDiagram([6.0], [9.0], [[1.0]])
    res = lt.long_term(one, sd, years=20.0, variables=["heave", "vertical_bending_moment"])
    for var, ix in (("heave", None), ("vertical_bending_moment", 1)):
        m0, m2 = hand_moments(one, var, 6.0, 9.0, ix=ix)
        nu0 = np.sqrt(m2 / m0) / (2 * np.pi)
        N = 20.0 * YEAR * nu0
        sel = {} if ix is None else {"x": ix}
        r = res.isel(sel)
        assert float(r[f"{var}_n_cycles"]) == pytest.approx(N, rel=1e-12)
        assert float(r[f"{var}_most_probable_largest"]) == pytest.approx(np.sqrt(2 * m0 * np.log(N)), rel=1e-11)
        np.testing.assert_allclose(r[f"{var}_level"].values, np.sqrt(2 * m0 * np.log(1 / res.probability.values)),
                                   rtol=1e-11)
        assert float(r[f"{var}_weibull_shape"]) == pytest.approx(2.0, rel=1e-9)
        assert float(r[f"{var}_weibull_scale"]) == pytest.approx(np.sqrt(2 * m0), rel=1e-9)
        assert float(r[f"{var}_gumbel_location"]) == pytest.approx(np.sqrt(2 * m0 * np.log(N)), rel=1e-9)
        assert float(r[f"{var}_gumbel_scale"]) == pytest.approx(np.sqrt(2 * m0) / (2 * np.sqrt(np.log(N))), rel=1e-9)


def test_long_term_mixture_with_hs_dependent_profile_by_hand():
    """Source of truth: the up-crossing-weighted mixture Q(x) = sum p_k nu_k exp(-x^2/2m0_k) / sum p_k nu_k
    (Fukuda 1967; Ochi 1978) written out for two sea states and two headings, with an operational
    profile that depends on Hs (head seas in the low sea state, bow-quartering 150 deg in the high one)."""
    ds = synthetic_rao(mu=np.radians([150, 180]), U=[5.0], x=[0.0])
    sd = lt.ScatterDiagram([2.0, 7.0], [7.0, 10.0], [[0.7, 0.0], [0.0, 0.3]])
    W = np.array([[[0.2, 0.8]], [[0.9, 0.1]]])               # (n_hs, n_speed, n_dir)
    prof = lt.OperationalProfile([5.0], np.radians([150, 180]), W, hs=[2.0, 7.0])
    res = lt.long_term(ds, sd, prof, years=1.0, variables=["heave"], probability_levels=[1e-3, 1e-6])
    comps = []
    for hs, tz, p, row in ((2.0, 7.0, 0.7, 0), (7.0, 10.0, 0.3, 1)):
        for im in (0, 1):
            m0, m2 = hand_moments(ds, "heave", hs, tz, im=im)
            comps.append((p * W[row, 0, im], m0, np.sqrt(m2 / m0) / (2 * np.pi)))
    pk, m0k, nuk = (np.array(c) for c in zip(*comps))
    Q = lambda x: np.sum(pk * nuk * np.exp(-x ** 2 / (2 * m0k))) / np.sum(pk * nuk)
    for P, x in zip((1e-3, 1e-6), res.heave_level.values):
        assert Q(x) == pytest.approx(P, rel=1e-9)
    N = YEAR * np.sum(pk * nuk)
    assert float(res.heave_n_cycles) == pytest.approx(N, rel=1e-12)
    assert Q(float(res.heave_most_probable_largest)) == pytest.approx(1 / N, rel=1e-9)


def test_weibull_fit_recovers_known_parameters():
    """Source of truth: synthetic samples of a known Weibull law (fixed seed, 20000 samples): the
    maximum-likelihood fit recovers shape and scale within 2 %, and equals scipy.stats.weibull_min.fit
    (an independent implementation) within 1e-4."""
    from scipy.stats import weibull_min
    rng = np.random.default_rng(11)
    for h, q in ((1.3, 2.0), (0.9, 1e8), (2.5, 0.3)):
        x = q * rng.weibull(h, 20000)
        hf, qf = lt.weibull_fit(x)
        assert abs(hf / h - 1) < 0.02 and abs(qf / q - 1) < 0.02
        c, _, s = weibull_min.fit(x, floc=0)
        assert abs(hf / c - 1) < 1e-4 and abs(qf / s - 1) < 1e-4


def test_weibull_fit_of_an_exceedance_curve():
    """Source of truth: Q = exp(-(x/q)^h) is a straight line in (ln x, ln(-ln Q)); the fit is exact."""
    x = np.linspace(0.5, 20, 200)
    h, q = lt.weibull_fit_exceedance(x, lt.weibull_exceedance(x, 1.1, 1.7), p_range=(1e-12, 0.5))
    assert h == pytest.approx(1.1, rel=1e-12) and q == pytest.approx(1.7, rel=1e-12)


def test_weibull_distribution_is_the_documented_frozen_law():
    """Source of truth: the closed form F(x) = 1 - exp(-((x - x0)/q)^h) (Johnson, Kotz & Balakrishnan
    1994 §21) evaluated here by hand, and lt.weibull_exceedance for the survival function; the
    tuple of weibull_fit is the frozen law's parameters."""
    from scipy.stats import weibull_min
    rng = np.random.default_rng(23)
    x0 = 0.4
    samples = x0 + 1.7 * rng.weibull(1.2, 400)
    d = lt.weibull_distribution(samples, location=x0)
    assert isinstance(d.dist, type(weibull_min))
    h, q = d.kwds["c"], d.kwds["scale"]
    assert d.kwds["loc"] == x0
    assert lt.weibull_fit(samples, location=x0) == (h, q)
    x = np.linspace(x0 + 1e-3, 12.0, 50)
    np.testing.assert_allclose(d.cdf(x), 1 - np.exp(-((x - x0) / q) ** h), rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(d.sf(x), lt.weibull_exceedance(x, h, q, x0), rtol=1e-12)
    assert d.cdf(x0 - 1.0) == 0.0


@pytest.mark.parametrize("h,q,x0", [(1.3, 2.0, 0.0), (0.8, 50.0, 3.0), (3.0, 0.5, -1.0)])
def test_weibull_distribution_recovers_known_parameters(h, q, x0):
    """Source of truth: 20000 samples drawn by scipy.stats.weibull_min(h, x0, q).rvs (fixed seed), an
    independent sampler: the fit recovers shape and scale within 2 % (the standard error of the shape
    at n = 20000 is 0.78 h / sqrt(n) = 0.55 % of h, Johnson et al. §21.6). It is the maximum of the
    likelihood: scipy.stats.weibull_min.fit (floc, an iterative optimiser of the same likelihood) lands
    within 1e-4 and at a log-likelihood no higher than ours."""
    from scipy.stats import weibull_min
    x = weibull_min(h, loc=x0, scale=q).rvs(20000, random_state=np.random.default_rng(7))
    d = lt.weibull_distribution(x, location=x0)
    assert abs(d.kwds["c"] / h - 1) < 0.02 and abs(d.kwds["scale"] / q - 1) < 0.02
    assert d.kwds["loc"] == x0
    c, loc, s = weibull_min.fit(x, floc=x0)
    assert loc == x0
    assert c == pytest.approx(d.kwds["c"], rel=1e-4) and s == pytest.approx(d.kwds["scale"], rel=1e-4)
    assert d.logpdf(x).sum() >= weibull_min(c, loc, s).logpdf(x).sum() - 1e-9 * abs(d.logpdf(x).sum())


def test_weibull_tail_distribution_of_an_exact_curve():
    """Source of truth: Q = exp(-(x/q)^h) is a straight line in (ln x, ln(-ln Q)); the least-squares
    law reproduces it (sf) and weibull_fit_exceedance returns its parameters."""
    x = np.geomspace(0.2, 40.0, 60)
    Q = np.exp(-(x / 2.3) ** 0.9)
    d = lt.weibull_tail_distribution(x, Q, p_range=(1e-12, 0.9))
    assert d.kwds["c"] == pytest.approx(0.9, rel=1e-12) and d.kwds["scale"] == pytest.approx(2.3, rel=1e-12)
    assert d.kwds["loc"] == 0.0
    np.testing.assert_allclose(d.sf(x), Q, rtol=1e-10)
    assert lt.weibull_fit_exceedance(x, Q, p_range=(1e-12, 0.9)) == (d.kwds["c"], d.kwds["scale"])


@pytest.mark.parametrize("u,beta", [(3.0, 0.4), (-1.0, 2.5), (1e5, 3e3)])
def test_gumbel_wraps_the_frozen_gumbel_r(u, beta):
    """Source of truth: the closed forms of the Gumbel law (Gumbel 1958): F = exp(-exp(-(x-u)/beta)),
    x_p = u - beta ln(-ln p), mean u + gamma beta with gamma = 0.57721566490153286 (Euler's constant,
    Abramowitz & Stegun 6.1.3), standard deviation pi beta / sqrt 6."""
    from scipy.stats import gumbel_r
    g = lt.Gumbel(u, beta)
    assert isinstance(g.distribution.dist, type(gumbel_r))
    assert g.distribution.kwds == {"loc": u, "scale": beta}
    assert g.mean == pytest.approx(u + 0.57721566490153286 * beta, rel=1e-15, abs=1e-15 * beta)
    assert g.std == pytest.approx(np.pi * beta / np.sqrt(6), rel=1e-15)
    x = u + beta * np.linspace(-2, 8, 41)
    np.testing.assert_allclose(g.cdf(x), np.exp(-np.exp(-(x - u) / beta)), rtol=1e-14)
    p = np.array([1e-6, 0.1, 0.5, 0.9, 1 - 1e-8])
    np.testing.assert_allclose(g.quantile(p), u - beta * np.log(-np.log(p)), rtol=1e-12)


def test_euler_gamma_is_eulers_constant():
    """Source of truth: Abramowitz & Stegun 6.1.3, gamma = 0.57721 56649 01532 86061."""
    from stripcore import statistics
    assert statistics.EULER_GAMMA == pytest.approx(0.5772156649015328606, rel=1e-16)


@pytest.mark.parametrize("h", [1.0, 1.5])
def test_gumbel_lifetime_maximum_against_monte_carlo(h):
    """Source of truth: Monte Carlo maxima of N = 2000 Weibull samples (fixed seed, 4000 lives): mean and
    standard deviation of the lifetime maximum match the Gumbel law of gumbel_lifetime_maximum
    (u + 0.5772 beta, pi beta/sqrt 6) within 2 % and 6 % (exact asymptotics for h = 1)."""
    rng = np.random.default_rng(5)
    q, N = 1.0, 2000
    mx = (q * rng.weibull(h, (4000, N))).max(axis=1)
    g = lt.gumbel_lifetime_maximum(h, q, N)
    assert abs(mx.mean() / g.mean - 1) < 0.02
    assert abs(mx.std() / g.std - 1) < 0.06
    assert g.quantile(g.cdf(3.0)) == pytest.approx(3.0, rel=1e-12)


# ------------------------------------------------------------------ scatter diagrams
def test_iacs_rec34_table_matches_source_md():
    """Source of truth: stripcore/data/wave_scatter/SOURCE.md (IACS Rec. 34): 17 x 18 cells, total
    exactly 100 000, the printed row and column sums (rounded half up: rows 8.5 and 13.5 sum to
    1308.5 and 20.5) and known cells (1.5, 7.5) = 7738.0, (2.5, 8.5) = 7449.5."""
    sd = lt.iacs_rec34()
    assert sd.probability.shape == (17, 18) and sd.raw_sum == pytest.approx(1.0, abs=1e-12)
    rows = [3050, 22575, 23810, 19128, 13289, 8328, 4806, 2586, 1309, 626, 285, 124, 51, 21, 8, 3, 1]
    cols = [0, 0, 1, 165, 2091, 9280, 19922, 24879, 20870, 12898, 6245, 2479, 837, 247, 66, 16, 3, 1]
    half_up = lambda v: np.floor(v * 1e5 + 0.5 + 1e-9)
    np.testing.assert_array_equal(half_up(sd.probability.sum(axis=1)), rows)
    np.testing.assert_array_equal(half_up(sd.probability.sum(axis=0)), cols)
    P = sd.to_xarray()
    assert float(P.sel(hs=1.5, tz=7.5)) * 1e5 == pytest.approx(7738.0)
    assert float(P.sel(hs=2.5, tz=8.5)) * 1e5 == pytest.approx(7449.5)
    dnv = lt.dnv_worldwide()
    assert dnv.probability.shape == (14, 15)


def test_scatter_csv_round_trip_and_auto_total(tmp_path):
    """Source of truth: the documented CSV format (module docstring): header of Tz, rows of Hs, cells
    counted per a power of ten or probabilities; write then read is the identity."""
    sd = lt.iacs_rec34()
    p = lt.write_scatter(sd, tmp_path / "s.csv")
    back = lt.read_scatter(p)
    np.testing.assert_allclose(back.probability, sd.probability, rtol=1e-9)
    np.testing.assert_array_equal(back.hs, sd.hs)
    (tmp_path / "p.csv").write_text("# probabilities\nHs\\Tz,6,8\n1,0.25,0.25\n3,0.3,0.2\n")
    assert lt.read_scatter(tmp_path / "p.csv").probability[1, 0] == pytest.approx(0.3)


def test_scatter_file_honours_the_umask_and_names_a_missing_directory(tmp_path):
    """Source of truth: stripcore.files (a written file has mode 0o666 less the umask, like any file the
    user creates; a missing directory is an OutputError naming the target, nothing left behind)."""
    import os

    from stripcore.errors import OutputError
    old = os.umask(0o027)
    try:
        p = lt.write_scatter(lt.iacs_rec34(), tmp_path / "s.csv")
    finally:
        os.umask(old)
    assert os.stat(p).st_mode & 0o777 == 0o640
    with pytest.raises(OutputError, match="nodir/s.csv"):
        lt.write_scatter(lt.iacs_rec34(), tmp_path / "nodir" / "s.csv")
    assert sorted(f.name for f in tmp_path.iterdir()) == ["s.csv"]


def test_package_data_declared_for_the_tables():
    """Source of truth: pyproject.toml [tool.setuptools.package-data]: a non-editable install must carry
    the shipped scatter tables and their SOURCE.md."""
    root = Path(__file__).resolve().parents[1]
    cfg = tomllib.loads((root / "pyproject.toml").read_text())
    globs = cfg["tool"]["setuptools"]["package-data"]["stripcore"]
    for f in ("data/wave_scatter/iacs_rec34_north_atlantic_hs_tz.csv", "data/wave_scatter/SOURCE.md",
              "data/wave_scatter/dnv_worldwide_hs_tz_snoopy.csv"):
        assert any(fnmatch.fnmatch(f, g) for g in globs), f
        assert (root / "stripcore" / f).exists()


@pytest.mark.parametrize("cells,match", [
    ([[0.5, 0.3], [0.1, 0.0]], "sum to 0.9"),
    ([[0.6, 0.3], [0.2, 0.1]], "sum to 1.2"),
    ([[1.1, -0.1], [0.0, 0.0]], "negative"),
    ([[np.nan, 0.5], [0.5, 0.0]], "not finite"),
])
def test_bad_scatter_is_a_clear_error(cells, match):
    """Source of truth: docs/design.md "Bad input" (a scatter diagram that does not sum to one)."""
    with pytest.raises(SpectralInputError, match=match) as e:
        lt.ScatterDiagram([1.0, 2.0], [5.0, 7.0], cells)
    assert isinstance(e.value, ValueError)


def test_bad_scatter_files(tmp_path):
    """Source of truth: docs/design.md "Bad input": messages name the file and the row."""
    (tmp_path / "a.csv").write_text("Hs\\Tz,6,8\n1,10,20\n3,30\n")
    with pytest.raises(SpectralInputError, match="line 3"):
        lt.read_scatter(tmp_path / "a.csv")
    (tmp_path / "b.csv").write_text("Hs\\Tz,6,8\n1,10,20\n3,30,12285\n")
    with pytest.raises(SpectralInputError, match="sum to 12345"):
        lt.read_scatter(tmp_path / "b.csv")
    assert lt.read_scatter(tmp_path / "b.csv", total=12345).probability.sum() == pytest.approx(1.0)


def test_bad_operational_profile():
    """Source of truth: docs/design.md "Bad input": weights must be a probability table."""
    with pytest.raises(SpectralInputError, match="sum to"):
        lt.OperationalProfile([5.0], [np.pi, 2.6], [[0.5, 0.6]])
    with pytest.raises(SpectralInputError, match="shape"):
        lt.OperationalProfile([5.0], [np.pi, 2.6], [[0.5, 0.3, 0.2]])
    ds = synthetic_rao(mu=[np.pi], U=[5.0], x=[0.0])
    with pytest.raises(SpectralInputError, match="speeds and headings"):
        lt.long_term(ds, lt.ScatterDiagram([3.0], [8.0], [[1.0]]), lt.OperationalProfile([7.0], [np.pi], [[1.0]]))
    with pytest.raises(SpectralInputError, match="years"):
        lt.long_term(ds, lt.ScatterDiagram([3.0], [8.0], [[1.0]]), years=0)


def test_every_result_carries_the_unit_of_its_response(one):
    """Source of truth: docs/conventions.md "Long-term statistics": the unit of a response is its RAO unit with
    the per metre of wave amplitude dropped; relative_velocity, which long_term adds from relative_motion, is
    i omega_e r in (m/s)/m, so its levels are in m/s."""
    out = lt.long_term(one, lt.iacs_rec34(), n_cycles=1e8)
    expect = {"heave": "m", "pitch": "rad", "vertical_velocity": "m/s", "relative_velocity": "m/s",
              "vertical_bending_moment": "N m"}
    for v, u in expect.items():
        for suffix in ("level", "most_probable_largest", "weibull_scale", "gumbel_location", "gumbel_scale"):
            assert out[f"{v}_{suffix}"].attrs["units"] == u, (v, suffix)
        assert out[f"{v}_weibull_shape"].attrs["units"] == "1"
        assert out[f"{v}_mean_upcrossing_rate"].attrs["units"] == "1/s"


def test_rao_without_omega_is_rejected():
    """Source of truth: docs/design.md "Bad input" (an RAO Dataset missing omega gives a clear error)."""
    ds = synthetic_rao(mu=[np.pi], U=[5.0], x=[0.0]).isel(omega=3)
    with pytest.raises(SpectralInputError, match="omega"):
        lt.long_term(ds, lt.iacs_rec34())


# ------------------------------------------------------------------ CLI
def test_cli_longterm(tmp_path, capsys):
    """Source of truth: the API: ``stripcore longterm rao.nc scatter.csv --years 25`` prints the long-term table;
    the netCDF equals the API result."""
    from stripcore import cli_spectral, io
    ds = synthetic_rao(omega=np.linspace(0.2, 2.5, 60), mu=np.radians([120, 150, 180]), U=[5.0], x=[0.0, 30.0])
    rao = io.write(ds, tmp_path / "rao.nc")
    csv = lt.write_scatter(lt.iacs_rec34(), tmp_path / "scatter.csv")
    out = tmp_path / "lt.nc"
    assert cli_spectral.main(["longterm", str(rao), str(csv), "--years", "25", "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "vertical_bending_moment" in text and "25 years" in text
    ref = lt.long_term(io.read(rao), lt.iacs_rec34(), years=25, spreading=1.0)
    got = io.read(out)
    np.testing.assert_allclose(got.vertical_bending_moment_most_probable_largest.values,
                               ref.vertical_bending_moment_most_probable_largest.values, rtol=1e-6)
    assert cli_spectral.main(["longterm", str(rao), str(tmp_path / "missing.csv")]) == 2


# ------------------------------------------------------------------ zero and round-off variance, warnings
def test_free_end_stations_are_defined_zero_and_flagged():
    """Source of truth: the rule of docs/conventions.md "Undefined statistics" (zero or round-off variance:
    every long-term value 0, <v>_defined False, never NaN) and, at the other stations, the long-term result
    of the same RAO restricted to those stations (the stations are independent)."""
    ds = synthetic_rao(omega=np.linspace(0.2, 2.5, 80), mu=np.radians([150, 180]), U=[5.0],
                       x=[-50.0, -25.0, 0.0, 25.0, 50.0])
    sd = lt.ScatterDiagram([2.0, 5.0], [7.0, 9.0], [[0.3, 0.2], [0.1, 0.4]])
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        res = lt.long_term(ds, sd, years=20)
    for name, v in res.data_vars.items():
        assert np.all(np.isfinite(v.values)), name
    ref = lt.long_term(ds.sel(x=[25.0]), sd, years=20)
    for n, undefined in (("vertical_shear_force", [-50.0, 0.0, 50.0]), ("vertical_bending_moment", [-50.0, 50.0])):
        flag = res[f"{n}_defined"]
        np.testing.assert_array_equal(flag.values, ~np.isin(res.x.values, undefined))
        for suffix in ("level", "most_probable_largest", "weibull_shape", "weibull_scale", "gumbel_location",
                       "gumbel_scale", "mean_upcrossing_rate", "n_cycles"):
            v = res[f"{n}_{suffix}"]
            assert np.all(v.sel(x=undefined).values == 0.0), (n, suffix)
            np.testing.assert_allclose(v.sel(x=[25.0]).values, ref[f"{n}_{suffix}"].values, rtol=1e-12)
            assert v.attrs["ancillary_variables"] == f"{n}_defined"
    assert res.heave_defined.values.all()


@pytest.mark.parametrize("kw,match", [
    ({"years": np.nan}, "years"), ({"years": np.inf}, "years"), ({"years": -1}, "years"),
    ({"n_cycles": 0.5}, "n_cycles"), ({"n_cycles": np.nan}, "n_cycles"),
    ({"spreading": -1.0}, "spreading"), ({"spectrum": "foo"}, "unknown spectrum"),
    ({"spectrum": "jonswap", "gamma": 0.5}, "gamma"), ({"variables": ["nope"]}, "nope"),
])
def test_bad_long_term_arguments(kw, match):
    """Source of truth: docs/design.md "Bad input" (one SpectralInputError naming the argument: years finite
    and > 0, n_cycles > 1, spreading > 0, a known spectrum, gamma in range, variables of the Dataset)."""
    ds = synthetic_rao(omega=np.linspace(0.2, 2.5, 40), mu=[np.pi, 2.6], U=[5.0], x=[0.0])
    with pytest.raises(SpectralInputError, match=match):
        lt.long_term(ds, lt.ScatterDiagram([3.0], [8.0], [[1.0]]), **kw)


def test_rao_without_responses_or_with_nan_is_refused():
    """Source of truth: docs/design.md "Bad input": an RAO Dataset with no response, or with NaN in a response,
    is refused naming the variable (no empty result, no NaN statistics)."""
    ds = synthetic_rao(omega=np.linspace(0.2, 2.5, 40), mu=[np.pi], U=[5.0], x=[0.0])
    sd = lt.ScatterDiagram([3.0], [8.0], [[1.0]])
    with pytest.raises(SpectralInputError, match="no complex response"):
        lt.long_term(ds[["load_closure"]], sd)
    h = ds.pitch.values.copy()
    h[0, 0, 7] = np.nan
    ds["pitch"] = (ds.pitch.dims, h, {"units": "rad/m"})
    with pytest.raises(SpectralInputError, match="'pitch' holds 1 non-finite"):
        lt.long_term(ds, sd)


def test_single_heading_with_spreading_warns_and_lumps():
    """Source of truth: with one RAO heading every spreading direction is represented by it (weights [1]),
    so the short-crested long-term result equals the long-crested one; a SpreadingLumpedWarning (one line)
    reports the heading and the coverage of spreading_weights."""
    from stripcore.spectral.response import SpreadingLumpedWarning
    from stripcore.spectral.spectra import spreading_weights
    ds = synthetic_rao(omega=np.linspace(0.2, 2.5, 40), mu=[np.radians(150)], U=[5.0], x=[0.0])
    sd = lt.ScatterDiagram([3.0], [8.0], [[1.0]])
    with pytest.warns(SpreadingLumpedWarning) as rec:
        short = lt.long_term(ds, sd, spreading=1.0)
    msg = str(rec[0].message)
    cov = spreading_weights(ds.wave_direction.values, ds.wave_direction.values[0], 1.0, symmetric=True)[1]
    assert "\n" not in msg and "single heading (150 deg)" in msg and f"{100 * cov:.0f} % for 150 deg" in msg
    long_ = lt.long_term(ds, sd)
    np.testing.assert_allclose(short.heave_most_probable_largest.values, long_.heave_most_probable_largest.values,
                               rtol=1e-12)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        lt.long_term(synthetic_rao(omega=np.linspace(0.2, 2.5, 40), mu=[np.pi, 2.6], U=[5.0], x=[0.0]), sd,
                     spreading=1.0)


def test_scatter_csv_encodings_separators_and_line_numbers(tmp_path):
    """Source of truth: the documented CSV format (UTF-8, comma separated, '#' comments) and docs/design.md
    "Bad input": a byte-order mark is accepted; non-UTF-8, NUL bytes and semicolon files are refused naming
    the file; errors name the line of the file (comments counted)."""
    good = "Hs\\Tz,6,8\n1,0.25,0.25\n3,0.25,0.25\n"
    (tmp_path / "bom.csv").write_bytes(b"\xef\xbb\xbf" + good.encode())
    sd = lt.read_scatter(tmp_path / "bom.csv")
    np.testing.assert_array_equal(sd.tz, [6.0, 8.0])
    (tmp_path / "latin.csv").write_bytes("Hs\\Tz,6,8\n1,0.25,0.25\n3,0.25,0.25 \xb0\n".encode("latin-1"))
    with pytest.raises(SpectralInputError, match="latin.csv: not a UTF-8 text file"):
        lt.read_scatter(tmp_path / "latin.csv")
    (tmp_path / "nul.csv").write_bytes(b"Hs,6\x00\n")
    with pytest.raises(SpectralInputError, match="binary"):
        lt.read_scatter(tmp_path / "nul.csv")
    (tmp_path / "semi.csv").write_text("Hs\\Tz;6;8\n1;0,25;0,25\n3;0,25;0,25\n")
    with pytest.raises(SpectralInputError, match="semicolons"):
        lt.read_scatter(tmp_path / "semi.csv")
    (tmp_path / "c.csv").write_text("# comment\nHs\\Tz,6,8\n# another\n1,0.25,0.25\n3,0.25,-0.25\n")
    with pytest.raises(SpectralInputError, match=r"c.csv, line 5: cell \(Hs 3 m, Tz 8 s\) = -0.25 is negative"):
        lt.read_scatter(tmp_path / "c.csv")
    (tmp_path / "d.csv").write_text("Hs\\Tz,6,6\n1,0.5,0.5\n")
    with pytest.raises(SpectralInputError, match="line 1: Tz values must increase"):
        lt.read_scatter(tmp_path / "d.csv")
    (tmp_path / "e.csv").write_text("Hs\\Tz,6,8\n1,0.5,nan\n2,0.25,0.25\n")
    with pytest.raises(SpectralInputError, match="line 2: cell at Tz 8 s = 'nan' is not finite"):
        lt.read_scatter(tmp_path / "e.csv")
    for total in (0, -5, np.nan, "abc"):
        with pytest.raises(SpectralInputError, match="total"):
            lt.read_scatter(tmp_path / "bom.csv", total=total)
