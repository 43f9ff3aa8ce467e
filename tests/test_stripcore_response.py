"""Response spectra and the encounter-frequency transformation (stripcore.response).

Sources of truth are named in each test: the change of variables
S_e(w_e) dw_e = S(w) dw (St. Denis & Pierson 1953; Price & Bishop 1974 §8.4),
the point-wise Jacobian formula with folded branches, and the RAO Dataset
schema of docs/conventions.md ("Dataset schema").
"""
import numpy as np
import pytest
import xarray as xr

from stripcore import response, spectra
from stripcore.spectra import SpectralInputError

G = 9.81


def synthetic_rao(omega=None, mu=None, U=None, x=None, g=G, L=100.0, descending=False):
    """An RAO Dataset with exactly the schema of stripcore.rao (docs/design.md), built from closed forms.

    Heave and pitch are damped oscillators in the encounter frequency, the
    motions at x follow from them, relative_motion = displacement - wave, loads
    are smooth bumps in kL. Vertical-plane responses, so |H| is symmetric in mu <-> 2 pi - mu.
    """
    omega = np.linspace(0.2, 2.5, 116) if omega is None else np.asarray(omega, float)
    mu = np.radians([0, 30, 45, 60, 90, 120, 135, 150, 180]) if mu is None else np.asarray(mu, float)
    U = np.array([0.0, 5.0, 10.0]) if U is None else np.asarray(U, float)
    x = np.array([-40.0, 0.0, 40.0]) if x is None else np.asarray(x, float)
    if descending:
        omega = omega[::-1]
    UU, MM, WW = np.meshgrid(U, mu, omega, indexing="ij")
    k = omega ** 2 / g
    KK = WW ** 2 / g
    WE = WW - KK * UU * np.cos(MM)
    heave = np.exp(-KK * 3.0) / (1 - (WE / 0.8) ** 2 + 2j * 0.2 * WE / 0.8)
    pitch = 1j * KK * np.cos(MM) * np.exp(-KK * 3) / (1 - (WE / 0.9) ** 2 + 2j * 0.25 * WE / 0.9)
    disp = heave[..., None] - x * pitch[..., None]
    rel = disp - np.exp(-1j * KK[..., None] * x * np.cos(MM[..., None]))
    iwe = 1j * WE[..., None]
    bump = np.exp(-((KK * L - 4) / 3) ** 2)[..., None]
    mom = 1025 * g * 15 * L ** 2 * 0.01 * bump * np.cos(np.pi * x / L) ** 2 * (1 + 0.2j)
    sh = (1025 * g * 15 * L * 0.02 * bump * np.sin(2 * np.pi * x / L)).astype(complex)
    d3 = ("forward_speed", "wave_direction", "omega")
    d4 = d3 + ("x",)
    return xr.Dataset(
        {"heave": (d3, heave, {"units": "m/m"}), "pitch": (d3, pitch, {"units": "rad/m"}),
         "vertical_displacement": (d4, disp, {"units": "m/m"}),
         "vertical_velocity": (d4, iwe * disp, {"units": "(m/s)/m"}),
         "vertical_acceleration": (d4, iwe ** 2 * disp, {"units": "(m/s2)/m"}),
         "relative_motion": (d4, rel, {"units": "m/m"}),
         "vertical_shear_force": (d4, sh, {"units": "N/m"}),
         "vertical_bending_moment": (d4, mom, {"units": "N m/m"}),
         "load_closure": (d3, np.zeros(WE.shape)),
         "low_encounter_frequency": (d3, np.abs(WE) < 0.1)},
        coords={"forward_speed": ("forward_speed", U, {"units": "m/s"}),
                "wave_direction": ("wave_direction", mu, {"units": "rad"}),
                "omega": ("omega", omega, {"units": "rad/s"}), "x": ("x", x, {"units": "m"}),
                "encounter_omega": (d3, WE), "wavenumber": ("omega", k), "wavelength": ("omega", 2 * np.pi / k),
                "period": ("omega", 2 * np.pi / omega), "froude_number": ("forward_speed", U / np.sqrt(g * L))},
        attrs={"g": g, "length": L, "rho": 1025.0, "title": "synthetic RAO"})


@pytest.fixture(scope="module")
def ds():
    return synthetic_rao()


@pytest.fixture(scope="module")
def sea(ds):
    return spectra.wave_spectrum(ds.omega.values, "jonswap", 5.0, tp=10.0)


@pytest.fixture(scope="module")
def spec(ds, sea):
    return response.response_spectra(ds, sea)


CASES = {"head": 180, "bow": 135, "beam": 90, "quartering": 45, "following": 0}


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("variable", ["heave", "relative_motion", "vertical_bending_moment", "relative_velocity"])
def test_encounter_transformation_conserves_variance(spec, case, variable):
    """Source of truth: variance is invariant under the change of variables S_e dw_e = S dw
    (St. Denis & Pierson 1953), including the folded branches of following/quartering seas.
    Criterion 1e-6; measured ~1e-15."""
    mu = np.radians(CASES[case])
    Sw = spec[variable].sel(wave_direction=mu, method="nearest")
    Se = spec[variable + "_encounter"].sel(wave_direction=mu, method="nearest")
    var_w = Sw.integrate("omega")
    var_e = (Se * spec.omega_e_width).sum("omega_e")
    rel = np.abs(var_e / var_w - 1)
    assert float(rel.max()) < 1e-6


def test_following_cases_actually_fold(ds):
    """Source of truth: w_e = w - w^2 U cos(mu)/g turns at w* = g/(2 U cos mu) and changes sign at 2 w*
    (Price & Bishop 1974 §8.4): the following and quartering cases of the variance test at 10 m/s
    must straddle both points, or the folding test would be vacuous."""
    w = ds.omega.values
    for deg in (0, 45):
        a = 10.0 * np.cos(np.radians(deg)) / G
        assert w[0] < 0.5 / a < 1.0 / a < w[-1]


@pytest.mark.parametrize("deg", [0, 45, 180])
def test_remap_matches_pointwise_jacobian(deg):
    """Source of truth: the point-wise formula S_e(w_e) = sum_b S(w_b) / |1 - 2 alpha w_b| over the
    branches w_b of |w - alpha w^2| = w_e (Price & Bishop 1974 eq. 8.23), evaluated analytically for
    a PM sea with |H| = 1 and averaged over each encounter bin (8 Gauss points); bins holding the
    singular w_e* = 1/(4 alpha) or cut by the ends of the grid's image are left out."""
    U = 8.0
    alpha = U * np.cos(np.radians(deg)) / G
    w = np.linspace(0.15, 3.0, 4001)
    S = spectra.pierson_moskowitz(w, 4.0, tp=9.0)
    E = np.linspace(0, 1.2 if alpha > 0 else np.abs(w - alpha * w * w).max(), 301)   # shape test only
    Se = response.encounter_remap_matrix(w, alpha, E) @ S / np.diff(E)

    def pointwise(c):
        ref = np.zeros_like(c)
        for br in ([1] if alpha <= 0 else [1, 2, 3]):
            wb = response._inverse_branch(c, alpha, br)
            ok = (wb >= w[0]) & (wb <= w[-1])
            if br in (1, 2) and alpha > 0:
                ok &= c < 1 / (4 * alpha)
            ref[ok] += spectra.pierson_moskowitz(wb[ok], 4.0, tp=9.0) / np.abs(1 - 2 * alpha * wb[ok])
        return ref

    gx, gw = np.polynomial.legendre.leggauss(8)
    lo, hi = E[:-1], E[1:]
    pts = 0.5 * (hi - lo)[:, None] * gx + 0.5 * (hi + lo)[:, None]
    ref = (pointwise(pts.ravel()).reshape(pts.shape) * gw).sum(axis=1) / 2
    e_grid = np.abs(w - alpha * w * w)
    keep = (lo > e_grid[0]) & (hi < e_grid[-1]) & (ref > 1e-4 * ref.max())
    if alpha > 0:
        keep &= (hi < 1 / (4 * alpha) * 0.98) | (lo > 1 / (4 * alpha) * 1.02)
    assert keep.sum() > 50
    np.testing.assert_allclose(Se[keep], ref[keep], rtol=1e-3)


def test_zero_speed_is_identity(ds, sea):
    """Source of truth: U = 0 gives w_e = w, Jacobian 1: the encounter spectrum is the wave-frequency
    spectrum (bin averages of the linear interpolant)."""
    sp = response.response_spectra(ds.sel(forward_speed=[0.0]), sea, ["heave"], n_bins=2000)
    Se = sp.heave_encounter.isel(forward_speed=0, wave_direction=0)
    Sw = sp.heave.isel(forward_speed=0, wave_direction=0)
    c = sp.omega_e.values
    inside = (c > ds.omega.values[0] + 0.01) & (c < ds.omega.values[-1] - 0.01)
    ref = np.interp(c[inside], Sw.omega.values, Sw.values)
    np.testing.assert_allclose(Se.values[inside], ref, rtol=2e-3, atol=1e-4 * ref.max())


def test_moments_in_wave_and_encounter_domain_agree(ds, sea):
    """Source of truth: m_n = int |w_e(w)|^n S_R(w) dw = int w_e^n S_e(w_e) dw_e (change of variables);
    the binned encounter spectrum on fine bins must reproduce the wave-domain m1, m2 within 0.5 %."""
    sp = response.response_spectra(ds, sea, ["heave", "vertical_bending_moment"], n_bins=3000)
    for v in ("heave", "vertical_bending_moment"):
        Se = sp[v + "_encounter"]
        for n in (1, 2):
            mb = (Se * sp.omega_e ** n * sp.omega_e_width).sum("omega_e")
            mw = sp[v + "_moments"].sel(order=n)
            assert float(np.abs(mb / mw - 1).max()) < 5e-3


def test_response_spectrum_is_H2_S(ds, sea, spec):
    """Source of truth: S_R = |H|^2 S (St. Denis & Pierson 1953), units (m/m)^2 * m2 s/rad = m2 s/rad."""
    ref = np.abs(ds.heave.values) ** 2 * sea.values
    np.testing.assert_allclose(spec.heave.transpose(*ds.heave.dims).values, ref, rtol=1e-14, atol=0)
    assert spec.heave.attrs["units"] == "(m)2 s/rad"
    assert spec.vertical_bending_moment.attrs["units"] == "(N m)2 s/rad"


def test_relative_velocity_spectrum(ds, spec):
    """Source of truth: relative velocity = i w_e r for x(t) = Re(X e^{i w_e t}) (docs/conventions.md), so its
    spectrum is w_e^2 times the relative-motion spectrum and its m0 equals the relative-motion m2."""
    ratio = spec.relative_velocity / spec.relative_motion
    np.testing.assert_allclose(ratio.transpose(*spec.relative_velocity.dims).values,
                               (ds.encounter_omega ** 2).broadcast_like(spec.relative_velocity)
                               .transpose(*spec.relative_velocity.dims).values, rtol=1e-10)
    np.testing.assert_allclose(spec.relative_velocity_moments.sel(order=0).values,
                               spec.relative_motion_moments.sel(order=2).values, rtol=1e-10)


def test_low_encounter_share(ds, spec):
    """Source of truth: definition: share = int over flagged w of S_R / int S_R (flag from the RAO
    Dataset's low_encounter_frequency); checked against an explicit trapezoid."""
    flag = ds.low_encounter_frequency.values[2, 0]                    # U = 10 m/s, following seas
    S = spec.heave.values[2, 0]
    w = ds.omega.values
    trap = lambda f: np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(w))
    assert flag.any()
    assert float(spec.heave_low_encounter_share[2, 0]) == pytest.approx(trap(np.where(flag, S, 0)) / trap(S),
                                                                        rel=1e-12)


def test_descending_omega_gives_the_same_spectra(sea):
    """Source of truth: the order of the RAO frequencies is immaterial (the engine stores omega
    descending when built from lambda/L)."""
    a = response.response_spectra(synthetic_rao(), sea, ["heave"])
    b = response.response_spectra(synthetic_rao(descending=True), sea, ["heave"])
    np.testing.assert_allclose(a.heave_moments.values, b.heave_moments.values, rtol=1e-13)


def test_short_crested_heading_independent_rao_is_unchanged(sea):
    """Source of truth: spreading weights sum to one, so a response independent of heading is the same
    in short- and long-crested seas (ITTC 1978 spreading is a partition of the wave variance)."""
    ds = synthetic_rao(U=[0.0])
    sp = response.response_spectra(ds, sea, ["heave"])
    sc = response.short_crested(sp, s=1.0)
    np.testing.assert_allclose(sc.spreading_weight.sum("wave_direction"), 1.0, rtol=1e-14)
    np.testing.assert_allclose(sc.heave_moments.values, sp.heave_moments.values, rtol=1e-12)


def test_short_crested_is_weighted_sum(spec):
    """Source of truth: the short-crested spectrum is sum_j w_j S(mu_j) with the cos^2 cell weights
    (ITTC 1978); checked against an explicit sum with weights from spectra.spreading_weights."""
    sc = response.short_crested(spec, principal_directions=[np.pi], s=1.0)
    mu = spec.wave_direction.values
    w, cov = spectra.spreading_weights(mu, np.pi, 1.0, symmetric=True)
    assert abs(cov - 1) < 1e-12
    ref = np.tensordot(w, spec.heave_moments.transpose("wave_direction", ...).values, axes=(0, 0))
    np.testing.assert_allclose(sc.heave_moments.isel(principal_direction=0).transpose("order", "forward_speed").values,
                               ref, rtol=1e-12)
    assert sc.heave_moments.sel(order=0).isel(forward_speed=1).item() < spec.heave_moments.sel(
        order=0, wave_direction=np.pi).isel(forward_speed=1).item() * 1.5


@pytest.mark.slow
def test_real_engine_dataset_schema():
    """Source of truth: the RAO Dataset of stripcore.rao (docs/conventions.md "Dataset schema"): the spectral
    chain must run on it unchanged and conserve the variance. (Marked slow: ~7 s warm, much more
    when the section kernels have to be recompiled; deselect with -m "not slow".)"""
    import stripcore
    from stripcore import hulls
    hull = hulls.wigley("I")
    ds = stripcore.rao(hull, omega=np.linspace(0.5, 3.0, 8), wave_direction=np.radians([0, 90, 180]),
                       forward_speed=[0.0, 1.0], x=[0.0, 0.4 * hull.length])
    sea = spectra.wave_spectrum(ds.omega.values, "jonswap", 0.1, tp=3.0)
    sp = response.response_spectra(ds, sea)
    assert "relative_velocity_moments" in sp
    for v in response.response_variables(ds):
        var_w = sp[v].integrate("omega")
        var_e = (sp[v + "_encounter"] * sp.omega_e_width).sum("omega_e")
        ok = var_w > 0
        assert float(np.abs(var_e / var_w - 1).where(ok, 0).max()) < 1e-6


# ------------------------------------------------------------------ bad input
def test_missing_omega_is_a_clear_error(ds, sea):
    """Source of truth: docs/design.md "Bad input": a ValueError subclass naming the missing dimension."""
    bad = ds.isel(omega=0)
    with pytest.raises(SpectralInputError, match="no 'omega' dimension"):
        response.response_spectra(bad, sea)
    assert issubclass(SpectralInputError, ValueError)


def test_missing_forward_speed_and_degree_headings(ds, sea):
    """Source of truth: docs/conventions.md conventions (dims; radians inside): clear ValueErrors."""
    with pytest.raises(SpectralInputError, match="forward_speed"):
        response.response_spectra(ds.isel(forward_speed=0), sea)
    deg = ds.assign_coords(wave_direction=np.degrees(ds.wave_direction.values))
    with pytest.raises(SpectralInputError, match="radians|finite depth"):
        response.response_spectra(deg, sea)


def test_finite_depth_encounter_is_rejected(ds, sea):
    """Source of truth: the transformation assumes k = w^2/g; a Dataset whose encounter_omega says
    otherwise must be refused, not silently mis-transformed."""
    bad = ds.assign_coords(encounter_omega=ds.encounter_omega * 1.01)
    with pytest.raises(SpectralInputError, match="deep-water"):
        response.response_spectra(bad, sea)


def test_unknown_variable(ds, sea):
    """Source of truth: docs/design.md "Bad input"."""
    with pytest.raises(SpectralInputError, match="no variable 'roll'"):
        response.response_spectra(ds, sea, ["roll"])


def test_nan_in_a_response_is_refused_naming_it():
    """Source of truth: docs/design.md "Bad input" (nothing returns NaN silently): a NaN in an RAO response is
    refused with the variable and the coordinates of the first bad point, not turned into NaN spectra."""
    ds = synthetic_rao(mu=[np.pi], U=[5.0], x=[0.0, 40.0])
    v = ds.vertical_bending_moment.values.copy()
    v[0, 0, 3, 1] = np.inf
    ds["vertical_bending_moment"] = (ds.vertical_bending_moment.dims, v, {"units": "N m/m"})
    sea = spectra.wave_spectrum(ds.omega.values, "pm", 4.0, tz=8.0)
    with pytest.raises(SpectralInputError, match=r"'vertical_bending_moment' holds 1 non-finite .* x 40"):
        response.response_spectra(ds, sea)
    assert "heave_moments" in response.response_spectra(ds, sea, ["heave"])      # the others stay usable


def test_single_heading_spreading_warns_once_per_call(sea):
    """Source of truth: with one RAO heading the spreading weights are [1] (everything lumped into it), so
    the short-crested moments equal the long-crested ones; SpreadingLumpedWarning says so in one line with the
    coverage of spreading_weights. Several headings do not warn."""
    import warnings
    ds = synthetic_rao(mu=[np.pi], U=[5.0], x=[0.0])
    sp = response.response_spectra(ds, sea)
    with pytest.warns(response.SpreadingLumpedWarning, match=r"single heading \(180 deg\).*100 % for 180 deg") as rec:
        sc = response.short_crested(sp, s=2.0)
    assert len(rec) == 1 and "\n" not in str(rec[0].message)
    np.testing.assert_allclose(sc.heave_moments.values, sp.heave_moments.values, rtol=1e-14)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        response.short_crested(response.response_spectra(synthetic_rao(mu=[np.pi, 2.5], U=[5.0], x=[0.0]), sea))


def test_callable_spectrum_leaves_no_nan_attribute():
    """Source of truth: docs/conventions.md "Undefined statistics": an attribute that cannot be computed (the
    captured share of Hs^2/16 without an Hs) is absent, not NaN; with an Hs it is the trapezoid over Hs^2/16."""
    ds = synthetic_rao(mu=[np.pi], U=[5.0], x=[0.0])
    sp = response.response_spectra(ds, lambda w: spectra.pierson_moskowitz(w, 4.0, tz=8.0))
    assert "wave_variance_captured" not in sp.attrs
    assert all(not (isinstance(v, float) and np.isnan(v)) for v in sp.attrs.values())
    sp = response.response_spectra(ds, spectra.wave_spectrum(ds.omega.values, "pm", 4.0, tz=8.0))
    S = spectra.pierson_moskowitz(ds.omega.values, 4.0, tz=8.0)
    assert sp.attrs["wave_variance_captured"] == pytest.approx(np.trapezoid(S, ds.omega.values) / (4.0 ** 2 / 16), rel=1e-12)


def test_short_crested_spectra_are_not_spread_twice(sea):
    """Source of truth: the short-crested sum is defined on the long-crested spectra of the RAO headings
    (theory §9.5); spreading short-crested spectra again has no meaning and is refused by name."""
    sp = response.response_spectra(synthetic_rao(mu=[np.pi, 2.5], U=[5.0], x=[0.0]), sea)
    with pytest.raises(SpectralInputError, match="short-crested already"):
        response.short_crested(response.short_crested(sp))
