"""Response spectra of a linear system in irregular waves, and their transformation to encounter frequency.

One physical idea: a wave component of frequency :math:`\\omega` and amplitude
:math:`\\zeta` makes the ship respond with amplitude :math:`|H(\\omega)|\\zeta`
at the encounter frequency :math:`|\\omega_e|`,
:math:`\\omega_e=\\omega-kU\\cos\\mu` (deep water :math:`k=\\omega^2/g`), so

* in wave frequency :math:`S_R(\\omega)=|H(\\omega)|^2S(\\omega)` [(unit)² s/rad];
* in encounter frequency :math:`S_{R,e}(\\omega_e)=\\sum_b S_R(\\omega_b)/|d\\omega_e/d\\omega|_b`,
  the sum over the branches :math:`\\omega_b` of the inverse of :math:`|\\omega_e(\\omega)|`.
  With :math:`\\alpha=U\\cos\\mu/g`, :math:`\\omega_e=\\omega-\\alpha\\omega^2`,
  :math:`d\\omega_e/d\\omega=1-2\\alpha\\omega`. For :math:`\\alpha\\le0` (head, bow and beam seas, or U = 0)
  the map is monotone. For :math:`\\alpha>0` (quartering and following seas) it is not:
  :math:`\\omega_e` rises to :math:`1/(4\\alpha)` at :math:`\\omega^*=1/(2\\alpha)`
  (the Jacobian is singular there), falls to zero at :math:`2\\omega^*` and is
  negative beyond; the three branches are *folded* onto :math:`|\\omega_e|\\ge0`.

The transformation is done as a conservative remapping (:func:`encounter_remap_matrix`):
:math:`S_R` is taken piecewise linear in :math:`\\omega` between the RAO
frequencies, every interval is split where :math:`|\\omega_e|` turns (:math:`\\omega^*`, :math:`2\\omega^*`),
and the variance :math:`\\int S_R\\,d\\omega` of each monotone piece is distributed over the
encounter-frequency bins through the exact inverse of :math:`\\omega_e(\\omega)` on
its branch. This *is* the Jacobian change of variables, integrated over each bin instead of
sampled at points, so the integrable :math:`1/\\sqrt{\\cdot}` singularity at :math:`\\omega^*` does no
harm and the total variance equals the trapezoidal :math:`\\int S_R\\,d\\omega` to round-off
(measured ~1e-15). Spectral moments of the encounter process are best taken
in the wave-frequency domain, :math:`m_n=\\int|\\omega_e(\\omega)|^nS_R(\\omega)\\,d\\omega`
(:func:`encounter_moments`), which is the same change of variables without binning.

Short-crested seas (:func:`short_crested`): the response spectra (or moments) of the
RAO headings are summed with the spreading weights of
:func:`stripcore.spectral.spectra.spreading_weights` around each principal (mean) wave direction.

References
----------
* St. Denis, M., Pierson, W.J. (1953) On the motions of ships in confused seas, Trans. SNAME 61.
* Price, W.G., Bishop, R.E.D. (1974) Probabilistic Theory of Ship Dynamics, Chapman & Hall, ch. 8.
* Lewis, E.V. (ed.) (1989) Principles of Naval Architecture III, SNAME, ch. 8 §3.
* Journée, J.M.J., Massie, W.W. (2001) Offshore Hydromechanics, TU Delft, §5.6.
"""
from __future__ import annotations

import warnings

import numpy as np
import xarray as xr

from ..errors import SpectralInputError
from .spectra import spreading_weights

#: Complex RAO variables that are not responses (diagnostics of the engine).
NON_RESPONSES = ("load_closure", "low_encounter_frequency")
DEFAULT_G = 9.81


class SpreadingLumpedWarning(UserWarning):
    """Directional spreading applied to an RAO with a single heading.

    Every direction of the spread sea is then represented by that one heading: the spread
    energy is lumped into it and the short-crested result is the long-crested one. The
    message (one line) gives the heading and the spreading coverage
    (:func:`stripcore.spectral.spectra.spreading_weights`) as the many-heading case reports it.
    """


def warn_if_lumped(headings, principal_directions, coverage, s, kind, *, stacklevel=3):
    """Warn (:class:`SpreadingLumpedWarning`) when a spreading is applied to a single RAO heading.

    Parameters
    ----------
    headings : array_like
        RAO headings [rad].
    principal_directions : array_like
        Principal wave directions [rad] of the short-crested sea.
    coverage : array_like
        Spreading coverage of each principal direction [-] (:func:`spreading_weights`).
    s : float
        Spreading exponent.
    kind : str
        Spreading kind.

    Returns
    -------
    bool
        True when the warning was issued.
    """
    mu = np.atleast_1d(np.asarray(headings, float))
    if mu.size != 1:
        return False
    cov = np.atleast_1d(np.asarray(coverage, float))
    pd_ = np.atleast_1d(np.asarray(principal_directions, float))
    per = ", ".join(f"{100 * c:.0f} % for {np.degrees(p):.0f} deg" for p, c in zip(pd_, cov))
    warnings.warn(f"the RAO has a single heading ({np.degrees(mu[0]):.0f} deg): the energy of the {kind} s = "
                  f"{float(s):g} spreading is lumped into that heading (short-crested = long-crested result); "
                  f"spreading coverage of the RAO headings: {per} [rule: single-heading-spreading]",
                  SpreadingLumpedWarning, stacklevel=stacklevel)
    return True


def check_response_values(ds, names):
    """Refuse response variables holding NaN or inf (:class:`SpectralInputError` naming the variable and
    the first bad point), so that no NaN reaches a spectrum or a statistic.

    Parameters
    ----------
    ds : xarray.Dataset
        RAO Dataset.
    names : list of str
        Response variables to check.
    """
    for n in names:
        v = ds[n]
        bad = ~np.isfinite(np.asarray(v.values))
        if bad.any():
            idx = np.unravel_index(int(np.argmax(bad)), bad.shape)
            where = ", ".join(f"{d} {float(ds[d].values[i]):g}" if d in ds.coords else f"{d} index {i}"
                              for d, i in zip(v.dims, idx))
            raise SpectralInputError(f"RAO variable {n!r} holds {int(bad.sum())} non-finite value(s) (NaN or inf), "
                                     f"the first at {where}", "rao-not-finite")


# --------------------------------------------------------------------------- pure numerics
def _inverse_branch(E, alpha, branch):
    """Wave frequency [rad/s] with :math:`|\\omega-\\alpha\\omega^2|=E` on ``branch`` 1, 2 or 3."""
    if branch == 1:
        return 2 * E / (1 + np.sqrt(np.clip(1 - 4 * alpha * E, 0, None)))
    if branch == 2:
        return (1 + np.sqrt(np.clip(1 - 4 * alpha * E, 0, None))) / (2 * alpha)
    return (1 + np.sqrt(1 + 4 * alpha * E)) / (2 * alpha)


def _pieces(omega, alpha):
    """Monotone pieces of :math:`|\\omega_e|` on the grid: (parent cell, p, q, branch)."""
    cells = []
    for j in range(omega.size - 1):
        a, b = omega[j], omega[j + 1]
        pts = [a, b]
        if alpha > 0:
            for t in (0.5 / alpha, 1.0 / alpha):
                if a < t < b:
                    pts.append(t)
        pts.sort()
        for p, q in zip(pts[:-1], pts[1:]):
            m = 0.5 * (p + q)
            if alpha <= 0 or m < 0.5 / alpha:
                br = 1
            elif m < 1.0 / alpha:
                br = 2
            else:
                br = 3
            cells.append((j, p, q, br))
    return cells


def encounter_remap_matrix(omega, alpha, edges):
    """Matrix mapping nodal values of a wave-frequency spectrum to variance per encounter-frequency bin.

    For a spectrum :math:`S` piecewise linear between the nodes ``omega``,
    ``M @ S`` is the variance [unit²] falling into each encounter bin
    :math:`[E_k, E_{k+1}]`: :math:`\\int_{\\{\\omega:\\ |\\omega_e(\\omega)|\\in[E_k,E_{k+1}]\\}}S(\\omega)\\,d\\omega`,
    with :math:`\\omega_e=\\omega-\\alpha\\omega^2` (module docstring; branches folded).
    Summed over bins that cover :math:`[0,\\max|\\omega_e|]`, it is exactly the
    trapezoidal :math:`\\int S\\,d\\omega`.

    Parameters
    ----------
    omega : array_like, shape (n,)
        Wave frequencies [rad/s], strictly increasing, > 0.
    alpha : float
        :math:`U\\cos\\mu/g` [s] (deep water); 0 for no speed or beam seas, < 0 in head and
        bow seas, > 0 in quartering and following seas.
    edges : array_like, shape (nb + 1,)
        Encounter-frequency bin edges [rad/s], increasing, >= 0.

    Returns
    -------
    numpy.ndarray, shape (nb, n)

    References
    ----------
    Price & Bishop (1974) §8.4 (variance of the branches); the remapping is the
    exact integral of their point-wise Jacobian formula over each bin.
    """
    w = np.asarray(omega, float)
    E = np.asarray(edges, float)
    nb = E.size - 1
    M = np.zeros((nb, w.size))
    for j, p, q, br in _pieces(w, float(alpha)):
        a, h = w[j], w[j + 1] - w[j]
        ep, eq = abs(p - alpha * p * p), abs(q - alpha * q * q)
        increasing = eq >= ep
        e_lo, e_hi = (ep, eq) if increasing else (eq, ep)
        w_lo, w_hi = (p, q) if increasing else (q, p)
        om = np.empty_like(E)
        inside = (E > e_lo) & (E < e_hi)
        om[E <= e_lo] = w_lo
        om[E >= e_hi] = w_hi
        om[inside] = np.clip(_inverse_branch(E[inside], alpha, br), p, q)
        tau = (om - a) / h
        fa = h * (tau - 0.5 * tau * tau)
        fb = h * 0.5 * tau * tau
        sgn = 1.0 if increasing else -1.0
        M[:, j] += sgn * np.diff(fa)
        M[:, j + 1] += sgn * np.diff(fb)
    return M


def encounter_frequency_deep(omega, alpha):
    """Signed encounter frequency :math:`\\omega_e=\\omega-\\alpha\\omega^2` [rad/s], :math:`\\alpha=U\\cos\\mu/g` (deep water).

    References
    ----------
    docs/conventions.md conventions; Price & Bishop (1974) §8.4.
    """
    w = np.asarray(omega, float)
    return w - alpha * w * w


# --------------------------------------------------------------------------- dataset checks
def _rao_units_to_response(units):
    u = (units or "").strip()
    for suffix in ("/m",):
        if u.endswith(suffix):
            u = u[: -len(suffix)]
            break
    u = u.strip()
    if u.startswith("(") and u.endswith(")"):
        u = u[1:-1]
    return u or "1"


def check_rao_dataset(ds):
    """Validate an RAO Dataset for spectral analysis; return ``g`` [m/s²].

    Requires the dims ``omega`` (strictly monotonic, > 0; callers sort it
    ascending with :func:`sorted_by_omega`), ``forward_speed``
    (>= 0) and ``wave_direction`` [rad]; if the coordinate ``encounter_omega``
    is present it must equal the deep-water :math:`\\omega-\\omega^2U\\cos\\mu/g`
    (the encounter transformation here is deep water).

    Raises
    ------
    SpectralInputError
        Naming the missing dimension or the rule broken.

    References
    ----------
    docs/conventions.md "Dataset schema" (RAO Dataset schema) and "Bad input".
    """
    if not isinstance(ds, (xr.Dataset, xr.DataArray)):
        raise SpectralInputError(f"expected an xarray RAO Dataset, got {type(ds).__name__}", "not-a-dataset")
    for d in ("omega", "forward_speed", "wave_direction"):
        if d not in ds.dims:
            raise SpectralInputError(f"RAO Dataset has no '{d}' dimension (dims: {tuple(ds.dims)}); expected "
                                     "(forward_speed, wave_direction, omega[, x]) as from stripcore.rao",
                                     f"missing-{d.replace('_', '-')}")
        if d not in ds.coords:
            raise SpectralInputError(f"RAO Dataset has no '{d}' coordinate values", "missing-coordinate")
    w = np.asarray(ds.omega, float)
    if w.size < 2 or not np.all(np.isfinite(w)) or np.any(w <= 0) or not (np.all(np.diff(w) > 0) or
                                                                           np.all(np.diff(w) < 0)):
        raise SpectralInputError("RAO 'omega' must hold at least two finite, positive, strictly monotonic "
                                 "frequencies [rad/s]", "omega-grid")
    U = np.asarray(ds.forward_speed, float)
    if np.any(~np.isfinite(U)) or np.any(U < 0):
        raise SpectralInputError("forward_speed must be finite and >= 0", "forward-speed")
    mu = np.asarray(ds.wave_direction, float)
    if np.any(~np.isfinite(mu)):
        raise SpectralInputError("wave_direction must be finite [rad]", "wave-direction")
    if np.nanmax(np.abs(mu)) > 2 * np.pi + 1e-9:
        raise SpectralInputError("wave_direction exceeds 2 pi: it must be in radians (docs/conventions.md)", "wave-direction")
    g = float(ds.attrs.get("g", DEFAULT_G))
    if "encounter_omega" in ds.coords:
        WE = ds.encounter_omega.transpose("forward_speed", "wave_direction", "omega").values
        ref = w[None, None, :] - w[None, None, :] ** 2 / g * U[:, None, None] * np.cos(mu)[None, :, None]
        err = np.max(np.abs(WE - ref)) / np.max(np.abs(ref))
        if err > 1e-8:
            raise SpectralInputError(f"encounter_omega differs from the deep-water omega - omega^2 U cos(mu)/g by "
                                     f"{err:.1e} (relative): finite depth is not supported by the encounter "
                                     "transformation", "encounter-not-deep-water")
    return g


def sorted_by_omega(ds):
    """``ds`` with ``omega`` ascending (the RAO engine may store it descending, e.g. from lambda/L).

    References
    ----------
    docs/conventions.md "Dataset schema" (RAO Dataset schema); omega in [rad/s].
    """
    w = np.asarray(ds.omega, float)
    return ds if np.all(np.diff(w) > 0) else ds.sortby("omega")


def response_variables(ds):
    """Names of the response variables of an RAO Dataset: complex data variables with an ``omega`` dim.

    References
    ----------
    docs/conventions.md "Dataset schema" (complex RAO variables [unit/m] on omega).
    """
    out = []
    for name, v in ds.data_vars.items():
        if name in NON_RESPONSES or "omega" not in v.dims:
            continue
        if np.iscomplexobj(v.values):
            out.append(name)
    return out


def with_relative_velocity(ds):
    """Return ``ds`` with ``relative_velocity`` :math:`=i\\omega_e\\,r` [(m/s)/m] if absent.

    From ``relative_motion`` r and the signed ``encounter_omega`` (time
    convention :math:`e^{+i\\omega_et}`, docs/conventions.md "Time factor and phases"). Unchanged if already
    present or if there is no relative motion.
    """
    if "relative_velocity" in ds or "relative_motion" not in ds:
        return ds
    if "encounter_omega" in ds.coords:
        we = ds.encounter_omega
    else:
        g = float(ds.attrs.get("g", DEFAULT_G))
        we = ds.omega - ds.omega ** 2 / g * ds.forward_speed * np.cos(ds.wave_direction)
    rv = 1j * we * ds.relative_motion
    rv.attrs = {"units": "(m/s)/m", "long_name": "vertical velocity relative to the undisturbed wave "
                "(i omega_e x relative_motion)"}
    out = ds.copy()
    out["relative_velocity"] = rv.transpose(*ds.relative_motion.dims)
    return out


def _spectrum_on(ds_omega, spectrum):
    w = np.asarray(ds_omega, float)
    if callable(spectrum) and not isinstance(spectrum, xr.DataArray):
        S = np.asarray(spectrum(w), float)
        attrs = {}
    elif isinstance(spectrum, xr.DataArray):
        if "omega" not in spectrum.dims or spectrum.ndim != 1:
            raise SpectralInputError("the wave spectrum must be a 1-D DataArray on 'omega' [rad/s] (or a callable)",
                                     "spectrum-dims")
        spectrum = spectrum.sortby("omega")
        sw = np.asarray(spectrum.omega, float)
        if sw.shape == w.shape and np.allclose(sw, w, rtol=1e-12, atol=0):
            S = np.asarray(spectrum.values, float)
        else:
            S = np.interp(w, sw, np.asarray(spectrum.values, float), left=0.0, right=0.0)
        attrs = dict(spectrum.attrs)
    else:
        S = np.asarray(spectrum, float)
        attrs = {}
    if S.shape != w.shape:
        raise SpectralInputError(f"wave spectrum has shape {S.shape}, RAO omega has {w.shape}", "spectrum-shape")
    if np.any(~np.isfinite(S)) or np.any(S < 0):
        raise SpectralInputError("wave spectrum must be finite and >= 0", "spectrum-values")
    return S, attrs


# --------------------------------------------------------------------------- xarray edges
def response_spectrum(rao, spectrum):
    """Wave-frequency response spectrum :math:`S_R(\\omega)=|H(\\omega)|^2S(\\omega)`.

    Parameters
    ----------
    rao : xarray.DataArray
        Complex (or real) transfer function with an ``omega`` dim [unit/m].
    spectrum : xarray.DataArray, callable or array
        Wave spectrum [m² s/rad] on ``omega`` (interpolated linearly, zero
        outside its range, if on another grid) or a function of omega.

    Returns
    -------
    xarray.DataArray
        Same dims as ``rao``, units (unit)² s/rad.

    References
    ----------
    St. Denis & Pierson (1953).
    """
    if "omega" not in rao.dims:
        raise SpectralInputError(f"RAO variable {rao.name!r} has no 'omega' dimension", "missing-omega")
    S, _ = _spectrum_on(rao.omega, spectrum)
    out = np.abs(rao) ** 2 * xr.DataArray(S, dims="omega", coords={"omega": rao.omega})
    unit = _rao_units_to_response(rao.attrs.get("units"))
    out.attrs = {"units": f"({unit})2 s/rad", "long_name": f"response spectrum of {rao.name} (wave frequency)"}
    out.name = rao.name
    return out


def encounter_edges(ds, n_bins=None):
    """Default encounter-frequency bin edges [rad/s]: uniform on :math:`[0,\\max|\\omega_e|]`, ``n_bins``
    (default max(400, 4 x number of RAO frequencies)) bins, common to all speeds and headings.

    References
    ----------
    Price & Bishop (1974) §8.4 (the turning value w_e* = g/(4 U cos mu)).
    """
    w = np.asarray(ds.omega, float)
    g = float(ds.attrs.get("g", DEFAULT_G))
    emax = 0.0
    for U in np.asarray(ds.forward_speed, float):
        for mu in np.asarray(ds.wave_direction, float):
            alpha = U * np.cos(mu) / g
            pts = [w[0], w[-1]] + ([t for t in (0.5 / alpha,) if w[0] < t < w[-1]] if alpha > 0 else [])
            emax = max(emax, max(abs(p - alpha * p * p) for p in pts))
    nb = int(n_bins or max(400, 4 * w.size))
    return np.linspace(0.0, emax, nb + 1)


def encounter_moments(S_wave, orders=(0, 1, 2, 4), g=None):
    """Spectral moments of the encounter process, computed in wave frequency.

    .. math:: m_n=\\int_0^\\infty|\\omega_e(\\omega)|^n S_R(\\omega)\\,d\\omega
              =\\int_0^\\infty\\omega_e^n S_{R,e}(\\omega_e)\\,d\\omega_e

    (exact change of variables; trapezoidal rule over the RAO frequencies).

    Parameters
    ----------
    S_wave : xarray.DataArray
        Wave-frequency response spectrum with dims ``forward_speed``,
        ``wave_direction``, ``omega`` (others broadcast).
    orders : sequence of int
        Moment orders n.
    g : float, optional
        Gravity [m/s²] (default the ``g`` attribute or 9.81).

    Returns
    -------
    xarray.DataArray
        New leading dim ``order``; units (unit)² (rad/s)^n.

    References
    ----------
    Price & Bishop (1974) §8.4; Lewis (1989) PNA III §8.3.
    """
    g = float(S_wave.attrs.get("g", DEFAULT_G) if g is None else g)
    we = np.abs(S_wave.omega - S_wave.omega ** 2 / g * S_wave.forward_speed * np.cos(S_wave.wave_direction))
    out = xr.concat([(we ** n * S_wave).integrate("omega") for n in orders],
                    dim=xr.DataArray(list(orders), dims="order", name="order"))
    out.attrs = {"long_name": "spectral moments m_n in encounter frequency", "units": "(unit)2 (rad/s)^n"}
    return out


def encounter_spectrum(S_wave, edges=None, g=None):
    """Transform wave-frequency response spectra to encounter frequency (branches folded, variance conserved).

    Parameters
    ----------
    S_wave : xarray.DataArray
        Wave-frequency spectrum with dims ``forward_speed``, ``wave_direction``,
        ``omega`` and any others (e.g. ``x``).
    edges : array_like, optional
        Encounter bin edges [rad/s] (default :func:`encounter_edges`).
    g : float, optional
        Gravity [m/s²].

    Returns
    -------
    xarray.DataArray
        Dim ``omega_e`` (bin centres [rad/s]) instead of ``omega``; the
        density [(unit)² s/rad] is the bin variance divided by the bin width,
        so :math:`\\sum S_{R,e}\\Delta\\omega_e=\\int S_R\\,d\\omega` (trapezoidal) exactly.
        Coordinate ``omega_e_width`` [rad/s].

    References
    ----------
    Price & Bishop (1974) §8.4; Lewis (1989) PNA III §8.3.
    """
    g = float(S_wave.attrs.get("g", DEFAULT_G) if g is None else g)
    if edges is None:
        edges = encounter_edges(S_wave)
    E = np.asarray(edges, float)
    if E.ndim != 1 or E.size < 2 or np.any(np.diff(E) <= 0) or E[0] < 0:
        raise SpectralInputError("encounter edges must be increasing, >= 0, at least two", "encounter-edges")
    w = np.asarray(S_wave.omega, float)
    other = [d for d in S_wave.dims if d not in ("forward_speed", "wave_direction", "omega")]
    A = S_wave.transpose("forward_speed", "wave_direction", "omega", *other).values
    nb = E.size - 1
    out = np.empty(A.shape[:2] + (nb,) + A.shape[3:])
    width = np.diff(E)
    for i, U in enumerate(np.asarray(S_wave.forward_speed, float)):
        for j, mu in enumerate(np.asarray(S_wave.wave_direction, float)):
            M = encounter_remap_matrix(w, U * np.cos(mu) / g, E)
            var = np.tensordot(M, A[i, j], axes=(1, 0))
            out[i, j] = var / width.reshape((nb,) + (1,) * (var.ndim - 1))
    centres = 0.5 * (E[1:] + E[:-1])
    coords = {k: v for k, v in S_wave.coords.items() if "omega" not in v.dims}
    coords["omega_e"] = ("omega_e", centres, {"units": "rad/s", "long_name": "encounter frequency (bin centre)"})
    coords["omega_e_width"] = ("omega_e", width, {"units": "rad/s", "long_name": "encounter bin width"})
    da = xr.DataArray(out, dims=("forward_speed", "wave_direction", "omega_e", *other), coords=coords,
                      name=S_wave.name)
    da.attrs = dict(S_wave.attrs, long_name=f"response spectrum of {S_wave.name} (encounter frequency)")
    return da.transpose(*[("omega_e" if d == "omega" else d) for d in S_wave.dims])


def checked_responses(ds: xr.Dataset, variables=None):
    """``(g, ds, names)``: an RAO Dataset checked, sorted by omega, with ``relative_velocity``, and the
    response variables to use (all of them, or ``variables``, each checked to exist and be finite).

    Raises
    ------
    SpectralInputError
        Bad RAO Dataset (:func:`check_rao_dataset`), an unknown variable, no response variable, a
        non-finite response value.
    """
    g = check_rao_dataset(ds)
    ds = with_relative_velocity(sorted_by_omega(ds))
    names = response_variables(ds) if variables is None else list(variables)
    for n in names:
        if n not in ds:
            raise SpectralInputError(f"RAO Dataset has no variable {n!r} (has {response_variables(ds)})",
                                     "unknown-variable")
    if not names:
        raise SpectralInputError("RAO Dataset has no complex response variable on 'omega'", "no-responses")
    check_response_values(ds, names)
    return g, ds, names


def response_spectra(ds, spectrum, variables=None, *, edges=None, n_bins=None):
    """Response spectra of every response of an RAO Dataset in a sea state (wave and encounter frequency).

    Parameters
    ----------
    ds : xarray.Dataset
        RAO Dataset (docs/conventions.md "Dataset schema"): dims (forward_speed, wave_direction, omega[, x]).
        ``relative_velocity`` is added (:func:`with_relative_velocity`) when
        ``relative_motion`` is present.
    spectrum : xarray.DataArray or callable
        Long-crested wave spectrum [m² s/rad] (e.g. :func:`stripcore.spectral.spectra.wave_spectrum`).
    variables : list of str, optional
        Default all responses (:func:`response_variables`).
    edges, n_bins
        Encounter bins (:func:`encounter_edges`).

    Returns
    -------
    xarray.Dataset
        For each response ``v``: ``v`` (wave frequency, dims of the RAO),
        ``v_encounter`` (dim ``omega_e``), ``v_moments`` (dim ``order`` = 0, 1, 2, 4,
        encounter moments :func:`encounter_moments`); ``v_low_encounter_share`` when the
        Dataset carries ``low_encounter_frequency`` (the variance share from flagged frequencies);
        ``wave_spectrum`` on omega;
        attributes of the sea state and ``wave_variance_captured`` =
        trapezoidal :math:`\\int S\\,d\\omega` over the RAO frequencies / :math:`(H_s^2/16)`
        (less than 1 when the RAO grid does not cover the wave spectrum; absent when the
        spectrum carries no ``hs`` > 0, e.g. a callable).

    Raises
    ------
    SpectralInputError
        Bad RAO Dataset (e.g. no ``omega``), unknown variable, bad spectrum.
    """
    g, ds, names = checked_responses(ds, variables)
    S, sattrs = _spectrum_on(ds.omega, spectrum)
    Sda = xr.DataArray(S, dims="omega", coords={"omega": ds.omega}, name="wave_spectrum",
                       attrs=dict(sattrs, units="m2 s/rad"))
    if edges is None:
        edges = encounter_edges(ds, n_bins)
    out = xr.Dataset()
    for n in names:
        Sr = response_spectrum(ds[n], Sda)
        Sr.attrs["g"] = g
        out[n] = Sr
        out[n + "_encounter"] = encounter_spectrum(Sr, edges, g)
        mom = encounter_moments(Sr, g=g)
        unit = _rao_units_to_response(ds[n].attrs.get("units"))
        mom.attrs = {"units": f"({unit})2 (rad/s)^order", "long_name": f"encounter spectral moments of {n}"}
        out[n + "_moments"] = mom
        if "low_encounter_frequency" in ds:
            flag = ds["low_encounter_frequency"].astype(bool)
            tot = Sr.integrate("omega")
            share = (Sr.where(flag, 0.0).integrate("omega") / tot.where(tot > 0)).fillna(0.0)
            share.attrs = {"units": "1", "long_name": f"share of the variance of {n} from frequencies flagged "
                           "low_encounter_frequency by the RAO engine (strip theory unreliable there)"}
            out[n + "_low_encounter_share"] = share
    out["wave_spectrum"] = Sda
    for c in ("encounter_omega", "froude_number"):
        if c in ds.coords:
            out = out.assign_coords({c: ds.coords[c]})
    hs = sattrs.get("hs")
    captured = float(np.trapezoid(S, ds.omega.values))
    out.attrs = {k: v for k, v in sattrs.items() if isinstance(v, (int, float, str)) and k not in ("units", "long_name")}
    out.attrs.update({"g": g, "wave_variance": captured, "responses": ", ".join(names),
                      "long_name": "response spectra (long-crested)", "crest": "long"})
    if hs is not None and float(hs) > 0:
        out.attrs["wave_variance_captured"] = captured / (float(hs) ** 2 / 16)
    for k in ("length", "rho", "hull_name", "title"):
        if k in ds.attrs:
            out.attrs[k] = ds.attrs[k]
    return out


def short_crested(spectra, principal_directions=None, s=1.0, kind="cosine", symmetric=None):
    """Short-crested response: spreading-weighted sums over the RAO headings.

    .. math:: S_{R,e}(\\omega_e;\\bar\\mu)=\\sum_j w_j(\\bar\\mu)\\,S_{R,e}(\\omega_e;\\mu_j),\\qquad
              m_n(\\bar\\mu)=\\sum_j w_j(\\bar\\mu)\\,m_n(\\mu_j),

    with :math:`w_j` the cell integrals of the spreading function around the
    principal wave direction :math:`\\bar\\mu` (:func:`stripcore.spectral.spectra.spreading_weights`,
    summing to one). The encounter spectra of all headings share the same bins,
    so the sum is exact; moments add linearly.

    Parameters
    ----------
    spectra : xarray.Dataset
        Output of :func:`response_spectra` (long-crested).
    principal_directions : array_like, optional
        Mean wave directions relative to the ship [rad]; default the RAO headings.
    s : float
        Spreading exponent (s = 1: :math:`\\cos^2`).
    kind : {"cosine", "cos2s"}
    symmetric : bool, optional
        Port–starboard symmetry (default: True when all RAO headings lie in [0, π]; all
        vertical-plane responses are symmetric in :math:`\\mu\\leftrightarrow2\\pi-\\mu`).

    Returns
    -------
    xarray.Dataset
        ``v_encounter`` and ``v_moments`` with dim ``principal_direction``
        instead of ``wave_direction``; ``spreading_weight`` (principal_direction,
        wave_direction) and ``spreading_coverage`` (principal_direction).

    Warns
    -----
    SpreadingLumpedWarning
        When the RAO has a single heading: the spread energy is lumped into it (:func:`warn_if_lumped`).

    References
    ----------
    ITTC (1978); Lewis (1989) PNA III §8.3 (short-crested seas).
    """
    if spectra.attrs.get("crest") == "short" or "principal_direction" in spectra.dims:
        raise SpectralInputError("short_crested needs the long-crested spectra of response_spectra; these are "
                                 "short-crested already", "already-short-crested")
    if "wave_direction" not in spectra.dims:
        raise SpectralInputError("short_crested needs the long-crested spectra of response_spectra (a "
                                 "'wave_direction' dimension)", "missing-wave-direction")
    mu = np.asarray(spectra.wave_direction, float)
    if symmetric is None:
        symmetric = bool(np.all((mu >= -1e-12) & (mu <= np.pi + 1e-12)))
    pd_ = mu if principal_directions is None else np.atleast_1d(np.asarray(principal_directions, float))
    W = np.empty((pd_.size, mu.size))
    cov = np.empty(pd_.size)
    for i, p in enumerate(pd_):
        W[i], cov[i] = spreading_weights(mu, p, s, kind, symmetric=symmetric)
    warn_if_lumped(mu, pd_, cov, s, kind)
    Wda = xr.DataArray(W, dims=("principal_direction", "wave_direction"),
                       coords={"principal_direction": ("principal_direction", pd_, {"units": "rad"}),
                               "wave_direction": spectra.wave_direction},
                       attrs={"units": "1", "long_name": "spreading weight", "kind": kind, "s": float(s)})
    out = xr.Dataset()
    for n in spectra.data_vars:
        if n.endswith("_encounter") or n.endswith("_moments"):
            v = (spectra[n] * Wda).sum("wave_direction")
            v.attrs = dict(spectra[n].attrs)
            out[n] = v.transpose(*[("principal_direction" if d == "wave_direction" else d) for d in spectra[n].dims])
    out["spreading_weight"] = Wda
    out["spreading_coverage"] = xr.DataArray(cov, dims="principal_direction",
                                             attrs={"long_name": "raw sum of the spreading cell integrals"})
    out["wave_spectrum"] = spectra["wave_spectrum"]
    out.attrs = dict(spectra.attrs, crest="short", spreading=kind, spreading_s=float(s),
                     symmetric=int(bool(symmetric)), long_name="response spectra (short-crested)")
    return out


__all__ = ["response_spectrum", "response_spectra", "encounter_spectrum", "encounter_moments",
           "encounter_remap_matrix", "encounter_edges", "encounter_frequency_deep", "short_crested",
           "check_rao_dataset", "sorted_by_omega", "response_variables", "with_relative_velocity", "NON_RESPONSES",
           "SpreadingLumpedWarning", "warn_if_lumped", "check_response_values"]
