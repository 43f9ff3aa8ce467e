"""Command-line pieces for the spectral analysis: ``stripcore stats`` and ``stripcore longterm``.

::

    stripcore stats rao.nc --spectrum jonswap --hs 5 --tp 10 [--spreading 1] [--duration 3]
                    [--station X --draft T --freeboard F] [-o spectra.nc]
    stripcore longterm rao.nc scatter.csv --years 25 [--spreading 1 | --long-crested]
    stripcore longterm rao.nc rec34 --years 25          # the shipped IACS Rec. 34 table

The main ``stripcore`` parser wires them with::

    from .spectral import add_longterm_parser, add_stats_parser
    add_stats_parser(sub); add_longterm_parser(sub)

Both read the RAO netCDF with :func:`stripcore.io.read` (complex-safe; its one-line
errors for damaged files pass through unchanged) and write their netCDF with
:func:`stripcore.io.write` (atomic). Headings are printed in degrees (180 = head
seas); everything inside is SI and radians.

Bad options, RAO files that are not RAO files and bad scatter diagrams are refused
with one :class:`~stripcore.errors.SpectralInputError` line naming the option or
file and the rule, before any computation. Warnings of the spectral modules (e.g.
:class:`~stripcore.spectral.response.SpreadingLumpedWarning`) are printed as one
line each, ``stripcore: warning: ...``, on stderr. The files written hold no NaN:
statistics that are not defined (zero or round-off variance) are 0 with a boolean
``<response>_defined`` (docs/conventions.md "Undefined statistics"), and attributes
that do not apply are left out.
"""
from __future__ import annotations

import argparse
import contextlib
import os
import sys
import warnings

import numpy as np

from .. import io
from ..errors import SpectralInputError
from .runner import run

#: JONSWAP peak enhancement used when --gamma is not given.
DEFAULT_GAMMA = 3.3

EPILOG_STATS = """\
Periods: give one of --tp, --tz, --t1, --te (for JONSWAP a period other than Tp is converted
exactly for the given gamma). --spreading S makes the sea short-crested with the spreading
D ~ cos^(2S)(theta - theta0) on a half plane (S = 1 is the ITTC/ISSC cos^2; --spreading-kind cos2s
selects the full-circle Longuet-Higgins cos^(2S)((theta - theta0)/2)); the RAO headings are then
the principal wave directions. Significant amplitude = 2 sqrt(m0); most probable largest =
sqrt(2 m0 ln N) with N = duration / Tz (encounter). With --station, --draft and --freeboard the
Ochi bow-emergence, slamming (threshold 0.093 sqrt(g L)) and deck-wetness rates are printed.
"""

EPILOG_LONGTERM = """\
SCATTER is a CSV (header: label, Tz values [s]; rows: Hs [m], cells = counts or probabilities) or
one of the shipped tables: rec34 (IACS Rec. 34 North Atlantic), dnv-worldwide. Each cell is a
two-parameter Pierson-Moskowitz sea (Hs, Tz) by default, short-crested with cos^2 spreading (IACS
Rec. 34) unless --long-crested; speeds and headings of the RAO file are equally likely. Printed
per response: the most probable largest value in --years (Q = 1/N), the level at probability
1e-8 per cycle, the Weibull fit of the long-term exceedance and the Gumbel lifetime maximum.
"""


def _read_rao(path):
    """The RAO Dataset of ``path`` (via :func:`stripcore.io.read`), checked for spectral analysis.

    Raises
    ------
    FileNotFoundError
        No such file.
    SpectralInputError
        A directory, or a Dataset that is not an RAO Dataset (no omega / forward_speed /
        wave_direction, headings in degrees, no response, NaN in a response); the message
        starts with the file name.
    """
    from ..spectral.response import check_rao_dataset, check_response_values, response_variables

    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such file")
    if os.path.isdir(path):
        raise SpectralInputError(f"{path}: is a directory, not an RAO netCDF file", "rao-file")
    ds = io.read(path)
    try:
        check_rao_dataset(ds)
        names = response_variables(ds)
        if not names:
            raise SpectralInputError("no complex response variable on 'omega' (an RAO file of 'stripcore rao' "
                                     "has heave, pitch, vertical_bending_moment, ...)", "no-responses")
        check_response_values(ds, names)
    except SpectralInputError as e:
        raise SpectralInputError(f"{path}: {e.detail}", e.rule) from None
    return ds


def _finite_option(option, value, unit=""):
    """``value`` of ``option`` as a float if finite and > 0, else a one-line SpectralInputError."""
    if value is None:
        return None
    v = float(value)
    label = f"{option} {v:g}" + (f" {unit}" if unit else "")
    if not np.isfinite(v):
        raise SpectralInputError(f"{label}: must be a finite number", "not-finite")
    if v < 0:
        raise SpectralInputError(f"{label}: is negative, must be > 0", "negative")
    if v == 0:
        raise SpectralInputError(f"{label}: is zero, must be > 0", "not-positive")
    return v


def _same_file(a, b):
    """True when the paths ``a`` and ``b`` name the same file (existing or not)."""
    try:
        if os.path.exists(a) and os.path.exists(b):
            return os.path.samefile(a, b)
    except OSError:
        pass
    return os.path.realpath(a) == os.path.realpath(b)


def _check_output(output, inputs):
    """Refuse an output path that is one of the input files (it would overwrite the input)."""
    if not output:
        return
    for option, path in inputs:
        if path and _same_file(output, path):
            raise SpectralInputError(f"-o {output}: is the {option} (the output would overwrite the input); "
                                     "choose another output name", "output-is-input")


def _gamma(args):
    """The JONSWAP gamma of the options: --gamma only with --spectrum jonswap (checked by the spectrum)."""
    from ..spectral.spectra import jonswap_normalisation

    if args.gamma is None:
        return DEFAULT_GAMMA
    if args.spectrum != "jonswap":
        raise SpectralInputError(f"--gamma {args.gamma:g}: applies to --spectrum jonswap only (got --spectrum "
                                 f"{args.spectrum})", "gamma-without-jonswap")
    try:
        jonswap_normalisation(args.gamma)           # the range check of the spectrum, before any work
    except SpectralInputError as e:
        raise SpectralInputError(f"--gamma: {e.detail}", e.rule) from None
    return args.gamma


@contextlib.contextmanager
def _one_line_warnings():
    """Print every warning raised inside as one line ``stripcore: warning: ...`` on stderr."""
    with warnings.catch_warnings(record=True) as caught:
        try:
            yield
        finally:
            for w in caught:
                msg = " ".join(str(w.message).split())
                if not issubclass(w.category, UserWarning) or w.category is UserWarning:
                    msg = f"{w.category.__name__}: {msg}"
                print(f"stripcore: warning: {msg}", file=sys.stderr)


def _file_attrs(attrs):
    """Attributes for a written file: those that do not apply (None or NaN) are left out."""
    out = {}
    for k, v in attrs.items():
        if v is None or (isinstance(v, (float, np.floating)) and not np.isfinite(v)):
            continue
        out[k] = v
    return out


def _check_finite(ds, path):
    """Refuse to write a result holding NaN or inf (one line naming the variables; nothing written)."""
    bad = [n for n, v in ds.variables.items()
           if np.asarray(v.values).dtype.kind in "fc" and not np.all(np.isfinite(v.values))]
    if bad:
        raise SpectralInputError(f"{path}: not written: non-finite values in {', '.join(bad[:5])}"
                                 f"{' ...' if len(bad) > 5 else ''}", "non-finite-result")


def _fmt(v):
    return f"{v:11.4g}"


def add_stats_parser(subparsers):
    """Add the ``stats`` sub-command to an :mod:`argparse` sub-parsers object; returns the parser.

    Options in SI units: --hs [m], --tp/--tz/--t1/--te [s], --duration [h], --station/--draft/--freeboard
    [m]; headings in degrees only at this edge (docs/conventions.md "Units").
    """
    p = subparsers.add_parser("stats", help="short-term statistics of every response in a sea state",
                              description="Response spectra (wave and encounter frequency), significant values "
                              "and most probable maxima of every response of an RAO netCDF file in a sea state.",
                              epilog=EPILOG_STATS, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("rao", help="RAO netCDF written by 'stripcore rao' (stripcore.io.write)")
    p.add_argument("--spectrum", default="jonswap", choices=["jonswap", "pm", "bretschneider", "issc", "ittc"],
                   help="wave spectrum (default jonswap)")
    p.add_argument("--hs", type=float, required=True, help="significant wave height [m]")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--tp", type=float, help="peak period [s]")
    g.add_argument("--tz", type=float, help="mean zero-up-crossing period [s]")
    g.add_argument("--t1", type=float, help="mean period 2 pi m0/m1 [s]")
    g.add_argument("--te", type=float, help="energy period 2 pi m-1/m0 [s]")
    p.add_argument("--gamma", type=float, help=f"JONSWAP peak enhancement, 1 to 10 (default {DEFAULT_GAMMA}; "
                   "only with --spectrum jonswap)")
    p.add_argument("--spreading", type=float, help="short-crested: spreading exponent s > 0 (1 = cos^2)")
    p.add_argument("--spreading-kind", choices=["cosine", "cos2s"],
                   help="with --spreading: cosine, cos^2s on a half plane (default); cos2s, Longuet-Higgins "
                   "full circle")
    p.add_argument("--duration", type=float, default=3.0, help="storm duration for the maxima [h] > 0 (default 3)")
    p.add_argument("--station", type=float, help="station x [m, midship axes] for slamming / deck wetness")
    p.add_argument("--draft", type=float, help="draft at the station [m]")
    p.add_argument("--freeboard", type=float, help="freeboard at the station [m]")
    p.add_argument("--threshold-velocity", type=float, help="slamming threshold velocity [m/s] "
                   "(default 0.093 sqrt(g L))")
    p.add_argument("-o", "--output", default="response_spectra.nc",
                   help="netCDF of the response spectra and statistics (default response_spectra.nc; '' for none)")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing")
    p.set_defaults(func=cmd_stats)
    return p


def _check_stats_args(args):
    """Refuse bad ``stats`` options before any computation (one line naming the option and the rule)."""
    _finite_option("--hs", args.hs, "m")
    for opt in ("tp", "tz", "t1", "te"):
        _finite_option(f"--{opt}", getattr(args, opt), "s")
    _finite_option("--duration", args.duration, "h")
    if args.spreading is not None:
        _finite_option("--spreading", args.spreading)
    elif args.spreading_kind is not None:
        raise SpectralInputError(f"--spreading-kind {args.spreading_kind}: needs --spreading S", "spreading-kind")
    station_only = [o for o, v in (("--draft", args.draft), ("--freeboard", args.freeboard),
                                   ("--threshold-velocity", args.threshold_velocity)) if v is not None]
    if args.station is None:
        if station_only:
            raise SpectralInputError(f"{', '.join(station_only)}: need --station X (the slamming station)",
                                     "station-options")
    else:
        if not np.isfinite(args.station):
            raise SpectralInputError(f"--station {args.station:g} m: must be a finite position", "not-finite")
        if args.draft is None or args.freeboard is None:
            raise SpectralInputError("--station needs --draft and --freeboard", "station-options")
        for opt, v in (("--draft", args.draft), ("--freeboard", args.freeboard)):
            if not (np.isfinite(v) and v >= 0):
                raise SpectralInputError(f"{opt} {v:g} m: must be finite and >= 0", "negative")
        if args.threshold_velocity is not None:
            _finite_option("--threshold-velocity", args.threshold_velocity, "m/s")
    _check_output(args.output, [("input RAO file", args.rao)])


def cmd_stats(args):
    """Run ``stripcore stats`` (see :func:`add_stats_parser`); returns the exit status.

    Inputs as in :func:`add_stats_parser` (SI units, headings printed in [deg]).
    """
    from ..spectral.slamming import slamming_statistics
    from ..spectral.spectra import wave_spectrum
    from ..spectral.statistics import short_term_statistics

    _check_stats_args(args)
    gamma = _gamma(args)
    ds = _read_rao(args.rao)
    with _one_line_warnings():
        S = wave_spectrum(ds.omega.values, args.spectrum, args.hs, tp=args.tp, tz=args.tz, t1=args.t1, te=args.te,
                          gamma=gamma)
        sp, hdim, notes = _response_spectra(ds, S, args)
        st = short_term_statistics(sp, duration=args.duration * 3600.0)
        slam = None
        if args.station is not None:
            if "relative_motion" not in ds:
                raise SpectralInputError(f"--station {args.station:g} m: {args.rao} has no relative_motion(x), "
                                         "which slamming and deck wetness need", "no-relative-motion")
            try:
                slam = slamming_statistics(sp, args.station, args.draft, args.freeboard, length=ds.attrs.get("length"),
                                           threshold_velocity=args.threshold_velocity)
            except SpectralInputError as e:
                raise SpectralInputError(f"--station {args.station:g} m: {e.detail}", e.rule) from None
    if not args.quiet:
        _print_sea(ds, S, sp, notes, args)
        _print_statistics(st, hdim)
        if slam is not None:
            _print_slamming(slam, hdim, args)
    if args.output:
        _write_stats(sp, st, slam, args)
    return 0


def _response_spectra(ds, S, args):
    """Response spectra of ``ds`` in the sea ``S`` (short-crested with ``--spreading``).

    Returns ``(spectra, heading dimension, notes)``, the notes warning of variance from low
    encounter frequencies and of spreading the RAO headings do not cover.
    """
    from ..spectral.response import response_spectra, short_crested

    sp = response_spectra(ds, S)
    notes = []
    low = [n for n in sp.data_vars if n.endswith("_low_encounter_share") and float(sp[n].max()) > 0.1]
    if args.spreading is not None:
        sp = short_crested(sp, s=args.spreading, kind=args.spreading_kind or "cosine")
        hdim = "principal_direction"
        cov = sp.spreading_coverage.values
        if cov.min() < 0.99:
            bad = ", ".join(f"{np.degrees(d):.0f}" for d, c in zip(sp.principal_direction.values, cov) if c < 0.99)
            notes.append(f"  WARNING: the RAO headings cover only {100 * cov.min():.0f} % of the spreading for "
                         f"principal directions {bad} deg; the rest is represented by the nearest heading")
    else:
        hdim = "wave_direction"
    if low:
        notes.append(f"  NOTE: more than 10 % of the variance comes from frequencies flagged low_encounter_frequency "
                     f"(strip theory unreliable) for: {', '.join(n[:-len('_low_encounter_share')] for n in low)}")
    return sp, hdim, notes


def _print_sea(ds, S, sp, notes, args):
    """The sea state, the share of its variance on the RAO frequencies and the notes."""
    a = S.attrs
    crest = (f"short-crested, {args.spreading_kind or 'cosine'} s = {args.spreading:g}" if args.spreading is not None
             else "long-crested")
    print(f"stripcore stats: {ds.attrs.get('title', args.rao)}")
    print(f"  sea: {a['spectrum']} Hs {a['hs']:g} m, Tp {a['tp']:.3f} s, Tz {a['tz']:.3f} s, T1 {a['t1']:.3f} s"
          + (f", gamma {a['gamma']:g}" if "gamma" in a else "") + f"; {crest}; duration {args.duration:g} h")
    cap = sp.attrs.get("wave_variance_captured")
    if cap is not None:
        print(f"  wave variance on the RAO frequencies: {100 * cap:.1f} % of Hs^2/16"
              + ("  (WARNING: the RAO frequency range misses part of the sea)" if cap < 0.95 else ""))
    for note in notes:
        print(note)


def _print_statistics(st, hdim):
    """One line per response, speed and heading (at the position of the largest amplitude)."""
    names = [n[: -len("_significant_amplitude")] for n in st.data_vars if n.endswith("_significant_amplitude")]
    print(f"  {'response':<26}{'U m/s':>7}{'dir deg':>8}{'x m':>8}{'sig.ampl':>11}{'Tz s':>8}"
          f"{'MPLV':>11}{'exp.max':>11}  units")
    for n in names:
        sa = st[f"{n}_significant_amplitude"]
        for iu, U in enumerate(st.forward_speed.values):
            for ih, h in enumerate(st[hdim].values):
                sel = {"forward_speed": iu, hdim: ih}
                s1 = sa.isel(sel)
                if "x" in s1.dims:
                    ix = int(np.argmax(s1.values))
                    sel["x"] = ix
                    xs = f"{float(st.x[ix]):8.2f}"
                else:
                    xs = f"{'':8}"
                vals = [float(st[f"{n}_{k}"].isel(sel)) for k in ("significant_amplitude", "tz",
                                                                  "most_probable_largest", "expected_largest")]
                print(f"  {n:<26}{U:7.3f}{np.degrees(h):8.1f}{xs}{_fmt(vals[0])}{vals[1]:8.3f}"
                      f"{_fmt(vals[2])}{_fmt(vals[3])}  {sa.attrs.get('units', '')}")


def _print_slamming(slam, hdim, args):
    """Emergence, slamming and deck-wetness rates at the station, per speed and heading."""
    print(f"  slamming at x = {slam.attrs['x']:g} m: draft {args.draft:g} m, freeboard {args.freeboard:g} m, "
          f"threshold {slam.attrs['threshold_velocity']:.3f} m/s (per hour; per cycle)")
    for iu, U in enumerate(slam.forward_speed.values):
        for ih, h in enumerate(slam[hdim].values):
            s = slam.isel({"forward_speed": iu, hdim: ih})
            print(f"    U {U:6.3f} m/s dir {np.degrees(h):6.1f} deg: emergence {float(s.emergence_per_hour):9.3g}/h "
                  f"({float(s.emergence_probability):.3g}), slamming {float(s.slamming_per_hour):9.3g}/h "
                  f"({float(s.slamming_probability):.3g}), deck wetness {float(s.deck_wetness_per_hour):9.3g}/h "
                  f"({float(s.deck_wetness_probability):.3g})")


def _write_stats(sp, st, slam, args):
    """Spectra, statistics and slamming rates in one netCDF file (``--output``)."""
    import xarray as xr

    out = xr.merge([sp, st], compat="override", combine_attrs="override")
    if slam is not None:
        out = xr.merge([out, slam.rename({k: f"station_{k}" for k in slam.data_vars})], compat="override",
                       combine_attrs="override")
    out.attrs = _file_attrs(sp.attrs)
    out.attrs["duration"] = args.duration * 3600.0
    _check_finite(out, args.output)
    io.write(out, args.output)
    if not args.quiet:
        print(f"  wrote {args.output}")


def add_longterm_parser(subparsers):
    """Add the ``longterm`` sub-command to an :mod:`argparse` sub-parsers object; returns the parser.

    Option units: --years [a].

    References
    ----------
    IACS Rec. No. 34 (2001), Standard wave data.
    """
    p = subparsers.add_parser("longterm", help="long-term extremes over a scatter diagram",
                              description="Long-term exceedance, return levels, Weibull fit and Gumbel lifetime "
                              "maximum of every response of an RAO netCDF file over a scatter diagram.",
                              epilog=EPILOG_LONGTERM, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("rao", help="RAO netCDF written by 'stripcore rao'")
    p.add_argument("scatter", help="scatter-diagram CSV, or 'rec34' / 'dnv-worldwide' (shipped tables)")
    p.add_argument("--years", type=float, default=25.0, help="exposure / return period [years] > 0 (default 25)")
    p.add_argument("--spectrum", default="pm", choices=["pm", "jonswap"], help="spectrum of a cell (default pm)")
    p.add_argument("--gamma", type=float, help=f"JONSWAP gamma, 1 to 10 (default {DEFAULT_GAMMA}; only with "
                   "--spectrum jonswap)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--spreading", type=float, default=1.0, help="spreading exponent s > 0 (default 1: cos^2)")
    g.add_argument("--long-crested", action="store_true", help="no spreading")
    p.add_argument("--total", help="number of sea states the CSV cells count ('auto' default, or a number)")
    p.add_argument("-o", "--output", default="longterm.nc", help="netCDF output (default longterm.nc; '' for none)")
    p.add_argument("-q", "--quiet", action="store_true")
    p.set_defaults(func=cmd_longterm)
    return p


def _scatter(spec, total):
    from ..spectral.longterm import dnv_worldwide, iacs_rec34, read_scatter
    key = spec.lower()
    if key in ("rec34", "iacs-rec34", "iacs_rec34"):
        return iacs_rec34()
    if key in ("dnv-worldwide", "dnv_worldwide"):
        return dnv_worldwide()
    if not os.path.exists(spec):
        raise FileNotFoundError(f"{spec}: no such file (and not a shipped table: rec34, dnv-worldwide)")
    if os.path.isdir(spec):
        raise SpectralInputError(f"{spec}: is a directory, not a scatter-diagram CSV", "scatter-file")
    if total in (None, "auto"):
        t = "auto"
    else:
        try:
            t = float(total)
        except ValueError:
            t = np.nan
        if not (np.isfinite(t) and t > 0):
            raise SpectralInputError(f"--total {total}: must be 'auto' or a number of sea states > 0",
                                     "scatter-total")
    return read_scatter(spec, total=t)


def cmd_longterm(args):
    """Run ``stripcore longterm`` (see :func:`add_longterm_parser`); returns the exit status.

    Inputs as in :func:`add_longterm_parser` ([a], [m], [s]).
    """
    from ..spectral.longterm import long_term

    _finite_option("--years", args.years)
    spreading = None if args.long_crested else _finite_option("--spreading", args.spreading)
    gamma = _gamma(args)
    _check_output(args.output, [("input RAO file", args.rao), ("scatter file", args.scatter)])
    ds = _read_rao(args.rao)
    sd = _scatter(args.scatter, args.total)
    with _one_line_warnings():
        res = long_term(ds, sd, years=args.years, spectrum=args.spectrum, gamma=gamma, spreading=spreading)
    if not args.quiet:
        print(f"stripcore longterm: {ds.attrs.get('title', args.rao)}")
        print(f"  scatter: {sd.name} ({sd.hs.size} x {sd.tz.size} cells), {args.spectrum} spectrum, "
              + ("long-crested" if spreading is None else f"cos^{2 * spreading:g} spreading")
              + f"; {ds.sizes['forward_speed']} speeds x {ds.sizes['wave_direction']} headings equally likely; "
              f"{args.years:g} years")
        cap = res.attrs.get("wave_variance_captured_weighted", np.nan)
        print(f"  wave variance on the RAO frequencies, probability-weighted over the cells: {100 * cap:.1f} %"
              + ("  (WARNING: extend the RAO frequency range)" if cap < 0.95 else ""))
        cov = res.attrs.get("spreading_coverage_min", 1.0)
        if cov < 0.99:
            print(f"  WARNING: the RAO headings cover only {100 * cov:.0f} % of the spreading for some principal "
                  "directions; the rest is represented by the nearest heading")
        print(f"  {'response':<26}{'x m':>8}{'N cycles':>11}{'MPLV':>11}{'Q=1e-8':>11}{'Weib h':>8}{'Weib q':>11}"
              f"{'Gumbel u':>11}{'beta':>11}  units")
        names = [n[: -len("_most_probable_largest")] for n in res.data_vars if n.endswith("_most_probable_largest")]
        for n in names:
            v = res[f"{n}_most_probable_largest"]
            sel = {}
            xs = f"{'':8}"
            if "x" in v.dims:
                if not res[f"{n}_defined"].values.any():
                    print(f"  {n:<26}  zero variance at every position (not defined)")
                    continue
                ix = int(np.argmax(v.values))
                sel = {"x": ix}
                xs = f"{float(res.x[ix]):8.2f}"
            get = lambda k: float(res[f"{n}_{k}"].isel(sel))
            l8 = float(res[f"{n}_level"].isel(sel).sel(probability=1e-8, method="nearest"))
            print(f"  {n:<26}{xs}{get('n_cycles'):11.4g}{_fmt(get('most_probable_largest'))}{_fmt(l8)}"
                  f"{get('weibull_shape'):8.3f}{_fmt(get('weibull_scale'))}{_fmt(get('gumbel_location'))}"
                  f"{_fmt(get('gumbel_scale'))}  {res[f'{n}_most_probable_largest'].attrs.get('units', '')}")
    if args.output:
        res.attrs = _file_attrs(res.attrs)
        _check_finite(res, args.output)
        io.write(res, args.output)
        if not args.quiet:
            print(f"  wrote {args.output}")
    return 0


def build_parser():
    """A stand-alone parser with the two sub-commands (``python -m stripcore.cli.spectral``).

    Units of the options: see :func:`add_stats_parser` [m, s, h].
    """
    p = argparse.ArgumentParser(prog="stripcore", description="Spectral analysis of stripcore RAOs.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    add_stats_parser(sub)
    add_longterm_parser(sub)
    return p


def main(argv=None):
    """Entry point for ``python -m stripcore.cli.spectral`` (``stats`` and ``longterm`` only): errors and exit
    statuses as those of :func:`stripcore.cli.main` (:func:`stripcore.cli.runner.run`).

    References
    ----------
    docs/design.md "Bad input" (one-line errors). Units: see add_stats_parser [m, s, h].
    """
    return run(build_parser(), argv)


__all__ = ["add_stats_parser", "add_longterm_parser", "cmd_stats", "cmd_longterm", "build_parser", "main"]


if __name__ == "__main__":
    sys.exit(main())
