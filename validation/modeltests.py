"""Model-test data format: reader, converter to the project's conventions, writer, and the comparison.

A model-test folder holds a **case file** ``case.toml`` (a :mod:`stripcore.case`
file: the hull, its masses, and optionally ``[run]`` options such as
``section_method`` and ``theory``; speeds, headings and frequencies come from
the data) and one or more **data files** ``*.csv`` in the format below. The
report (``python -m validation``) finds every such folder under
``validation/`` (and any folder given with ``--modeltests``) and adds a
comparison per folder.

Data file (CSV, ``#`` lines are comments; ``# key = value`` lines are metadata)
------------------------------------------------------------------------------
Metadata keys (all optional): ``title``, ``source`` (default for the rows),
``time_convention`` = ``+iwt`` (default; Frank, STF, this project) or ``-iwt``
(Capytaine; phases change sign), ``pitch_positive`` = ``bow_down`` (default,
this project) or ``bow_up`` (PDStrip, many tank reports; pitch phases shift by
180°), ``heading_convention`` (default for the rows).

Columns (one row per measured point):

``quantity``
    ``heave`` (of G, positive up), ``pitch``, ``vertical_shear_force``,
    ``vertical_bending_moment`` (hogging positive).
``heading_deg``
    Wave heading in degrees, in the row's ``heading_convention``.
``heading_convention`` (optional column)
    ``project`` = ``stf`` = ``capytaine`` = ``pdstrip`` = ``seaway``: direction of
    propagation relative to the ship's x axis, 180° = head seas, 0° = following;
    ``veres`` = ``from_bow``: 0° = head seas, 180° = following (VERES/ShipX).
    Converted as μ = heading (first group) or μ = 180° − heading (second).
``froude_number``
    Fn = U/√(gL).
``abscissa_kind``
    ``lambda_over_L`` (λ/L, deep water), ``omega_sqrt_L_over_g`` (ω√(L/g)),
    ``omega_e_sqrt_L_over_g`` (ω_e√(L/g), inverted with ω_e = ω − ω²U cos μ/g;
    ambiguous in following/quartering seas, then an error), ``omega`` (rad/s),
    ``omega_e`` (rad/s).
``abscissa``
    The value.
``amplitude``
    The amplitude in the row's normalisation.
``phase_deg`` (optional)
    Phase in degrees relative to the wave crest at midship.
``normalisation``
    heave: ``zeta`` (|z|/ζ_a, m/m); pitch: ``k_zeta`` (θ[rad]/(kζ_a)),
    ``2pi_zeta_over_L`` (θ/(2πζ_a/L)), ``rad_per_m`` (θ/ζ_a), ``deg_per_m``;
    shear: ``rho_g_B_L_zeta`` (Q/(ρgBLζ_a)), ``N_per_m``; moment:
    ``rho_g_B_L2_zeta`` (M/(ρgBL²ζ_a)), ``Nm_per_m``. B, L, ρ, g are those of
    the case file's hull.
``x_over_L`` (optional; loads)
    Cut position from midship, + forward, as a fraction of L (default 0).
``source`` (optional)
    Origin of the row (tank, report, figure).

The loader converts every row into the project's units: SI amplitudes per unit
wave amplitude (m/m, rad/m, N/m, N m/m), ω in rad/s, μ in radians with
μ = π head seas, phases for exp(+iω_e t) with pitch bow-down positive.
"""
from __future__ import annotations

import csv
import glob
import os
from dataclasses import dataclass

import numpy as np

from .common import Comparison, Curve, curve_figure

QUANTITIES = ("heave", "pitch", "vertical_shear_force", "vertical_bending_moment")

#: normalisation -> (quantity, kind); kind selects the factor in :func:`_factor`.
NORMALISATIONS = {
    "zeta": ("heave", "one"),
    "k_zeta": ("pitch", "k"),
    "2pi_zeta_over_L": ("pitch", "2pi/L"),
    "rad_per_m": ("pitch", "one"),
    "deg_per_m": ("pitch", "deg"),
    "rho_g_B_L_zeta": ("vertical_shear_force", "rgBL"),
    "N_per_m": ("vertical_shear_force", "one"),
    "rho_g_B_L2_zeta": ("vertical_bending_moment", "rgBL2"),
    "Nm_per_m": ("vertical_bending_moment", "one"),
}

#: customary non-dimensional normalisation per quantity (as stripcore.nondimensional).
CUSTOMARY = {"heave": "zeta", "pitch": "k_zeta", "vertical_shear_force": "rho_g_B_L_zeta",
             "vertical_bending_moment": "rho_g_B_L2_zeta"}

HEADING_SAME = ("project", "stf", "capytaine", "pdstrip", "seaway")
HEADING_FROM_BOW = ("veres", "from_bow", "shipx")
ABSCISSAE = ("lambda_over_L", "omega_sqrt_L_over_g", "omega_e_sqrt_L_over_g", "omega", "omega_e")


class ModelTestFormatError(ValueError):
    """A model-test file breaks the format (names the file, the row and the rule)."""


@dataclass
class ModelTestData:
    """Model-test points in the project's conventions (SI, radians, μ = π head seas).

    Attributes
    ----------
    quantity : ndarray of str
    wave_direction : ndarray
        μ [rad], π = head seas.
    froude_number : ndarray
    omega : ndarray
        Wave frequency [rad/s] (deep water).
    amplitude : ndarray
        Amplitude per unit wave amplitude [m/m, rad/m, N/m, N m/m].
    phase : ndarray
        Phase [rad] for exp(+iω_e t), pitch bow-down positive; NaN if not given.
    x : ndarray
        Cut position [m] from midship, + forward (loads), 0 otherwise.
    source : ndarray of str
    length, beam, rho, g : float
        The hull's, used by the conversions.
    title : str
    file : str
    """

    quantity: np.ndarray
    wave_direction: np.ndarray
    froude_number: np.ndarray
    omega: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    x: np.ndarray
    source: np.ndarray
    length: float
    beam: float
    rho: float = 1025.0
    g: float = 9.81
    title: str = ""
    file: str = ""

    def __len__(self):
        return self.quantity.size

    @property
    def wavenumber(self):
        """k = ω²/g [1/m] (deep water)."""
        return self.omega**2 / self.g

    def normalised(self, normalisation=None):
        """Amplitudes in a given normalisation (default: the customary one per quantity).

        Parameters
        ----------
        normalisation : str or None
            One of :data:`NORMALISATIONS` (must fit every row's quantity), or
            None for the customary one of each row.

        Returns
        -------
        ndarray
        """
        out = np.empty(len(self))
        for i, q in enumerate(self.quantity):
            nm = normalisation or CUSTOMARY[q]
            _check_norm(nm, q, self.file, i)
            out[i] = self.amplitude[i] / _factor(nm, self.wavenumber[i], self.length, self.beam, self.rho, self.g)
        return out


def _check_norm(nm, q, file, row):
    if nm not in NORMALISATIONS:
        raise ModelTestFormatError(f"{file} row {row}: unknown normalisation {nm!r}; allowed {sorted(NORMALISATIONS)}")
    if NORMALISATIONS[nm][0] != q:
        raise ModelTestFormatError(f"{file} row {row}: normalisation {nm!r} is for {NORMALISATIONS[nm][0]}, "
                                   f"not {q}")


def _factor(nm, k, L, B, rho, g):
    """SI amplitude per unit wave amplitude = value × factor."""
    kind = NORMALISATIONS[nm][1]
    return {"one": 1.0, "k": k, "2pi/L": 2 * np.pi / L, "deg": np.pi / 180.0, "rgBL": rho * g * B * L,
            "rgBL2": rho * g * B * L**2}[kind]


def heading_to_project(heading_deg, convention):
    """Convert a heading in degrees in a named convention to the project's μ [rad] (π = head seas).

    Parameters
    ----------
    heading_deg : float or array_like
    convention : str
        See the module docstring (``project``/``stf``/``capytaine``/``pdstrip``/``seaway`` or ``veres``/``from_bow``).
    """
    h = np.asarray(heading_deg, float)
    c = str(convention).strip().lower()
    if c in HEADING_SAME:
        mu = h
    elif c in HEADING_FROM_BOW:
        mu = 180.0 - h
    else:
        raise ModelTestFormatError(f"unknown heading convention {convention!r}; allowed "
                                   f"{list(HEADING_SAME + HEADING_FROM_BOW)}")
    return np.radians(np.mod(mu, 360.0))


def heading_from_project(mu, convention):
    """Inverse of :func:`heading_to_project`: μ [rad] to degrees in ``convention``."""
    d = np.degrees(np.asarray(mu, float))
    c = str(convention).strip().lower()
    if c in HEADING_SAME:
        return np.mod(d, 360.0)
    if c in HEADING_FROM_BOW:
        return np.mod(180.0 - d, 360.0)
    raise ModelTestFormatError(f"unknown heading convention {convention!r}")


def omega_from_abscissa(kind, value, *, length, g, forward_speed=0.0, wave_direction=np.pi):
    """Wave frequency ω [rad/s] (deep water) from a customary abscissa.

    Parameters
    ----------
    kind : str
        ``lambda_over_L``, ``omega_sqrt_L_over_g``, ``omega_e_sqrt_L_over_g``, ``omega``, ``omega_e``.
    value : float
    length, g : float
        L [m], g [m/s²].
    forward_speed : float
        U [m/s] (for the encounter-frequency abscissae).
    wave_direction : float
        μ [rad] (π = head seas).

    Raises
    ------
    ModelTestFormatError
        Unknown kind, or an encounter frequency that maps to more than one
        wave frequency (following/quartering seas) or to none.
    """
    v = float(value)
    if kind == "lambda_over_L":
        return float(np.sqrt(2 * np.pi * g / (v * length)))
    if kind == "omega_sqrt_L_over_g":
        return v / np.sqrt(length / g)
    if kind == "omega":
        return v
    if kind in ("omega_e_sqrt_L_over_g", "omega_e"):
        we = v / np.sqrt(length / g) if kind == "omega_e_sqrt_L_over_g" else v
        a = forward_speed * np.cos(wave_direction) / g          # omega_e = omega - a omega^2
        if abs(a) < 1e-14:
            return we
        disc = 1.0 - 4.0 * a * we
        if a < 0:
            return float((1.0 - np.sqrt(disc)) / (2.0 * a))
        raise ModelTestFormatError(f"omega_e = {we:.4g} rad/s at U cos(mu) = {forward_speed * np.cos(wave_direction):.4g}"
                                   " m/s > 0 (following/quartering seas) does not fix the wave frequency; "
                                   "give lambda_over_L or omega instead")
    raise ModelTestFormatError(f"unknown abscissa_kind {kind!r}; allowed {list(ABSCISSAE)}")


def abscissa_from_omega(kind, omega, *, length, g, forward_speed=0.0, wave_direction=np.pi):
    """Inverse of :func:`omega_from_abscissa` (ω [rad/s] to the customary abscissa)."""
    w = np.asarray(omega, float)
    we = w - w**2 * forward_speed * np.cos(wave_direction) / g
    return {"lambda_over_L": 2 * np.pi * g / w**2 / length, "omega_sqrt_L_over_g": w * np.sqrt(length / g),
            "omega_e_sqrt_L_over_g": np.abs(we) * np.sqrt(length / g), "omega": w, "omega_e": np.abs(we)}[kind]


def _metadata(path):
    meta = {}
    with open(path) as fh:
        for ln in fh:
            s = ln.strip()
            if s.startswith("#") and "=" in s:
                k, v = s[1:].split("=", 1)
                meta[k.strip()] = v.strip()
    return meta


def read_modeltest_csv(path, *, length, beam, rho=1025.0, g=9.81) -> ModelTestData:
    """Read a model-test CSV (module docstring) and convert it into the project's conventions.

    Parameters
    ----------
    path : path-like
    length, beam : float
        L and B [m] of the hull (from the case file), used by λ/L, ω√(L/g) and the load normalisations.
    rho, g : float
        Water density [kg/m³] and gravity [m/s²].

    Returns
    -------
    ModelTestData

    Raises
    ------
    ModelTestFormatError
        Missing column, unknown quantity/normalisation/heading convention/abscissa, bad number.
    """
    file = os.path.basename(os.fspath(path))
    meta = _metadata(path)
    with open(path, newline="") as fh:
        lines = [ln for ln in fh if ln.strip() and not ln.lstrip().startswith("#")]
    reader = csv.DictReader(lines)
    need = {"quantity", "heading_deg", "froude_number", "abscissa_kind", "abscissa", "amplitude", "normalisation"}
    missing = need - set(reader.fieldnames or [])
    if missing:
        raise ModelTestFormatError(f"{file}: missing column(s) {sorted(missing)}")
    tconv = meta.get("time_convention", "+iwt").replace(" ", "")
    if tconv not in ("+iwt", "-iwt"):
        raise ModelTestFormatError(f"{file}: time_convention must be +iwt or -iwt, got {tconv!r}")
    pitch_pos = meta.get("pitch_positive", "bow_down")
    if pitch_pos not in ("bow_down", "bow_up"):
        raise ModelTestFormatError(f"{file}: pitch_positive must be bow_down or bow_up, got {pitch_pos!r}")
    cols = {k: [] for k in ("quantity", "mu", "fn", "omega", "amp", "phase", "x", "source")}
    for i, r in enumerate(reader, start=1):
        q = r["quantity"].strip()
        if q not in QUANTITIES:
            raise ModelTestFormatError(f"{file} row {i}: unknown quantity {q!r}; allowed {list(QUANTITIES)}")
        nm = r["normalisation"].strip()
        _check_norm(nm, q, file, i)
        try:
            hd = float(r["heading_deg"])
            fn = float(r["froude_number"])
            a = float(r["abscissa"])
            amp = float(r["amplitude"])
            ph = float(r["phase_deg"]) if (r.get("phase_deg") or "").strip() else np.nan
            xl = float(r["x_over_L"]) if (r.get("x_over_L") or "").strip() else 0.0
        except ValueError as e:
            raise ModelTestFormatError(f"{file} row {i}: not a number ({e})") from None
        conv = (r.get("heading_convention") or "").strip() or meta.get("heading_convention", "project")
        mu = float(heading_to_project(hd, conv))
        U = fn * np.sqrt(g * length)
        w = omega_from_abscissa(r["abscissa_kind"].strip(), a, length=length, g=g, forward_speed=U, wave_direction=mu)
        k = w**2 / g
        amp_si = amp * _factor(nm, k, length, beam, rho, g)
        if np.isfinite(ph):
            ph = np.radians(ph)
            if tconv == "-iwt":
                ph = -ph
            if q == "pitch" and pitch_pos == "bow_up":
                ph = ph + np.pi
            ph = float(np.angle(np.exp(1j * ph)))
        cols["quantity"].append(q)
        cols["mu"].append(mu)
        cols["fn"].append(fn)
        cols["omega"].append(w)
        cols["amp"].append(amp_si)
        cols["phase"].append(ph)
        cols["x"].append(xl * length)
        cols["source"].append((r.get("source") or "").strip() or meta.get("source", file))
    if not cols["quantity"]:
        raise ModelTestFormatError(f"{file}: no data rows")
    return ModelTestData(np.array(cols["quantity"], dtype=object), np.array(cols["mu"]), np.array(cols["fn"]),
                         np.array(cols["omega"]), np.array(cols["amp"]), np.array(cols["phase"]),
                         np.array(cols["x"]), np.array(cols["source"], dtype=object), float(length), float(beam),
                         float(rho), float(g), meta.get("title", ""), file)


def write_modeltest_csv(data: ModelTestData, path, *, normalisation=None, abscissa_kind="lambda_over_L",
                        heading_convention="project", title="", source=None):
    """Write points in the model-test format, in chosen normalisation, abscissa and heading convention.

    Parameters
    ----------
    data : ModelTestData
    path : path-like
    normalisation : str or dict or None
        One name for all rows, a dict quantity -> name, or None (customary).
    abscissa_kind : str
    heading_convention : str
    title, source : str
    """
    nrm = {}
    for q in QUANTITIES:
        nrm[q] = normalisation.get(q, CUSTOMARY[q]) if isinstance(normalisation, dict) else (normalisation or CUSTOMARY[q])
    k = data.wavenumber
    tmp = os.fspath(path) + ".tmp"
    with open(tmp, "w", newline="") as fh:
        fh.write(f"# title = {title or data.title}\n# time_convention = +iwt\n# pitch_positive = bow_down\n")
        w = csv.writer(fh)
        w.writerow(["quantity", "heading_deg", "heading_convention", "froude_number", "abscissa_kind", "abscissa",
                    "amplitude", "phase_deg", "normalisation", "x_over_L", "source"])
        for i in range(len(data)):
            q = data.quantity[i]
            U = data.froude_number[i] * np.sqrt(data.g * data.length)
            a = abscissa_from_omega(abscissa_kind, data.omega[i], length=data.length, g=data.g, forward_speed=U,
                                    wave_direction=data.wave_direction[i])
            amp = data.amplitude[i] / _factor(nrm[q], k[i], data.length, data.beam, data.rho, data.g)
            ph = "" if not np.isfinite(data.phase[i]) else repr(float(np.degrees(data.phase[i])))
            w.writerow([q, repr(float(heading_from_project(data.wave_direction[i], heading_convention))),
                        heading_convention, repr(float(data.froude_number[i])), abscissa_kind, repr(float(a)),
                        repr(float(amp)), ph, nrm[q], repr(float(data.x[i] / data.length)),
                        source or data.source[i]])
    os.replace(tmp, path)


# --------------------------------------------------------------------------- folders and comparison
def is_modeltest_csv(path) -> bool:
    """True if the CSV's header row has the model-test format's required columns."""
    try:
        with open(path, newline="") as fh:
            for ln in fh:
                if ln.strip() and not ln.lstrip().startswith("#"):
                    head = {h.strip() for h in ln.strip().split(",")}
                    return {"quantity", "heading_deg", "froude_number", "abscissa_kind", "amplitude",
                            "normalisation"} <= head
    except (OSError, UnicodeDecodeError):
        return False
    return False


def find_modeltest_folders(root):
    """Folders under ``root`` (one level) holding a ``case.toml`` and at least one model-test CSV."""
    out = []
    for d in sorted(glob.glob(os.path.join(os.fspath(root), "*", ""))):
        if os.path.isfile(os.path.join(d, "case.toml")) and any(
                is_modeltest_csv(p) for p in glob.glob(os.path.join(d, "*.csv"))):
            out.append(os.path.normpath(d))
    return out


def load_folder(folder):
    """Read a model-test folder: its case (hull, run options) and all its data files.

    Returns
    -------
    case : stripcore.case.Case
    data : list of ModelTestData
    """
    from stripcore.case import read_case

    case = read_case(os.path.join(folder, "case.toml"))
    hull = case.hull
    data = [read_modeltest_csv(p, length=hull.length, beam=hull.beam, rho=hull.rho, g=hull.g)
            for p in sorted(glob.glob(os.path.join(folder, "*.csv"))) if is_modeltest_csv(p)]
    return case, data


def compute_for(data: ModelTestData, hull, **run_options):
    """Our amplitudes at the points of ``data``, in the project's units (SI per unit wave amplitude).

    One :func:`stripcore.rao` call per (Froude number, heading), at that group's
    frequencies and load cuts.

    Returns
    -------
    ndarray
        |response| per point [m/m, rad/m, N/m, N m/m].
    """
    import stripcore

    run_options = {k: v for k, v in run_options.items()
                   if k in ("section_method", "theory", "end_terms", "frequencies", "section_options")}
    out = np.full(len(data), np.nan)
    keys = sorted({(round(float(f), 6), round(float(m), 9)) for f, m in zip(data.froude_number, data.wave_direction)})
    for fn, mu in keys:
        sel = np.where(np.isclose(data.froude_number, fn) & np.isclose(data.wave_direction, mu))[0]
        w = np.unique(data.omega[sel])
        xs = np.unique(data.x[sel])
        ds = stripcore.rao(hull, omega=w, wave_direction=mu, froude_number=fn, x=xs, **run_options)
        for i in sel:
            q = data.quantity[i]
            v = ds[q].isel(forward_speed=0, wave_direction=0).sel(omega=data.omega[i], method="nearest")
            if "x" in v.dims:
                v = v.sel(x=data.x[i], method="nearest")
            out[i] = float(abs(v.values))
    return out


def compare_folder(folder, *, name=None, threshold=None) -> Comparison:
    """Compare stripcore with every model-test point of a folder (case file + data files).

    Curves are grouped by (file, quantity, Fn, heading, cut) and drawn against
    λ/L in the customary normalisation (heave/ζ, pitch/(kζ), Q/(ρgBLζ), M/(ρgBL²ζ)).

    Parameters
    ----------
    folder : path-like
    name : str, optional
        Comparison name (default ``modeltest_<folder name>``).
    threshold : float, optional
        Normalised pass limit (default: reported only).

    Returns
    -------
    Comparison
    """
    case, datas = load_folder(folder)
    hull = case.hull
    curves, sources = [], []
    for data in datas:
        ours = compute_for(data, hull, **case.run)
        ref_n = data.normalised()
        fac = np.array([_factor(CUSTOMARY[q], k, data.length, data.beam, data.rho, data.g)
                        for q, k in zip(data.quantity, data.wavenumber)])
        ours_n = ours / fac
        lam = 2 * np.pi / data.wavenumber / data.length
        groups = sorted({(q, round(float(f), 4), round(float(np.degrees(m)), 3), round(float(x / data.length), 4))
                         for q, f, m, x in zip(data.quantity, data.froude_number, data.wave_direction, data.x)})
        for q, fn, mu_d, xl in groups:
            sel = ((data.quantity == q) & np.isclose(data.froude_number, fn)
                   & np.isclose(np.degrees(data.wave_direction), mu_d) & np.isclose(data.x / data.length, xl))
            lab = f"{q} Fn {fn:g} mu {mu_d:g} deg" + (f" x/L {xl:g}" if q.startswith("vertical") else "")
            curves.append(Curve(lab, lam[sel], ref_n[sel], ours_n[sel]))
        sources.extend(sorted(set(data.source)))
    src = ", ".join(dict.fromkeys(sources))
    nm = name or f"modeltest_{os.path.basename(os.path.normpath(folder))}"
    ylab = {"heave": "heave/ζ", "pitch": "pitch/(kζ)", "vertical_shear_force": "Q/(ρgBLζ)",
            "vertical_bending_moment": "M/(ρgBL²ζ)"}
    fig = curve_figure(curves, title=f"{nm}: {case.title or hull.name} (model test: {src})", source=src,
                       xlabel="λ/L", ylabel=[ylab[c.label.split()[0]] for c in curves])
    return Comparison(nm, f"model test {os.path.basename(os.path.normpath(folder))}", src, curves,
                      threshold=threshold, figure=fig,
                      notes=f"case file {os.path.join(folder, 'case.toml')}; run options {case.run or 'defaults'}")
