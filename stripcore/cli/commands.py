"""The ``stripcore rao``, ``stripcore hull info`` and ``stripcore bench`` commands and their parsers."""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np

from ..hull import embedded
from ..io import netcdf
from ..io.case import Case, load_hull, read_case
from ..strip.rao import rao
from .bench import main as bench_main

EPILOG_RAO = """\
Without CASE: the embedded Series 60 Cb 0.70 hull (L 121.92 m, 25 stations of Todd's table),
KG = KB, pitch gyradius 0.25 L, Fn 0.2, headings 90, 105, ..., 180 deg (180 = head seas),
30 wavelengths lambda/L = 0.3 ... 3, Lewis sections, ordinary strip theory; writes rao.nc
(netCDF4, complex-safe; read with stripcore.io.read) and rao.png (heave, pitch, midship VBM).
With CASE (a TOML file, see 'python -c "import stripcore.io.case; help(stripcore.io.case)"'):
hull, masses, speeds or Froude numbers, headings in degrees, frequencies or lambda/L, cuts,
section method and output names come from the file.
"""


def _progress_printer(enabled):
    if not enabled:
        return None

    def show(done, total):
        n = 30
        k = int(n * done / total)
        sys.stderr.write(f"\r  section coefficients [{'#' * k}{'.' * (n - k)}] {done}/{total} stations")
        if done == total:
            sys.stderr.write("\n")
        sys.stderr.flush()
    return show


def _default_case():
    hull = embedded.series60(0.70)
    run = dict(froude_number=[0.2], wave_direction=np.radians(np.arange(90, 181, 15)),
               wavelength_over_length=np.linspace(0.3, 3.0, 30))
    return Case(hull, run, "rao.nc", "rao.png", "Series 60 Cb 0.70, Fn 0.2 (stripcore default)", "")


def cmd_rao(args):
    case = read_case(args.case) if args.case else _default_case()
    if args.output:
        case.netcdf = args.output
    if args.plot is not None:
        case.plot = args.plot or None
    if args.no_plot:
        case.plot = None
    if args.section_method:
        case.run["section_method"] = args.section_method
    if args.theory:
        case.run["theory"] = args.theory
    if args.excitation:
        case.run["excitation"] = args.excitation
    show = args.progress or (args.progress is None and sys.stderr.isatty())
    if not args.quiet:
        print(f"stripcore rao: {case.title or case.hull.name}")
        print(f"  hull: {case.hull!r}")
    ds = rao(case.hull, progress=_progress_printer(show and not args.quiet), **case.run)
    if case.netcdf:
        netcdf.write(ds, case.netcdf)
    if case.plot:
        from .plot import plot_rao
        plot_rao(ds, case.plot)
    if not args.quiet:
        n = ds.heave.size
        print(f"  {n} cases ({ds.sizes['forward_speed']} speeds x {ds.sizes['wave_direction']} headings x "
              f"{ds.sizes['omega']} frequencies), {ds.sizes['x']} positions along the hull")
        print(f"  section method {ds.attrs['section_method']} ({ds.attrs['section_frequencies']}), "
              f"Lewis-clipped stations: {ds.attrs['lewis_clipped_stations']}")
        print(f"  time {ds.attrs['total_seconds']:.2f} s (sections {ds.attrs['section_seconds']:.2f} s); "
              f"load closure {ds.attrs['max_load_closure']:.1e}")
        if case.netcdf:
            print(f"  wrote {case.netcdf}")
        if case.plot:
            print(f"  wrote {case.plot}")
    return 0


def _hull_from_spec(spec, args):
    opts = {}
    if args.n_stations:
        opts["n_stations"] = args.n_stations
    if spec is None or spec.startswith("series60"):
        cb = float(spec.split(":", 1)[1]) if spec and ":" in spec else 0.70
        if args.length:
            opts["length"] = args.length
        return embedded.series60(cb, **opts)
    if spec.startswith("wigley"):
        v = spec.split(":", 1)[1] if ":" in spec else "I"
        return embedded.wigley(v, **({"n_stations": args.n_stations} if args.n_stations else {}))
    if spec == "kcs":
        return embedded.kcs(**opts)
    for k in ("length", "beam", "draft"):
        if getattr(args, k):
            opts[k] = getattr(args, k)
    if args.x_origin:
        opts["x_origin"] = args.x_origin
    if not os.path.exists(spec):
        raise FileNotFoundError(f"{spec}: no such file (and not an embedded hull: series60[:Cb], wigley[:I-IV], kcs)")
    return load_hull(spec, **opts)


def cmd_hull_info(args):
    hull = _hull_from_spec(args.hull, args)
    hs = hull.hydrostatics()
    print(f"{hull.name}: {hull.n_stations} stations from x = {hull.x[0]:.4g} to {hull.x[-1]:.4g} m (midship axes)")
    for n in hull.notes:
        print(f"  note: {n}")
    print(hs.table())
    m = hull.mass
    print(f"{'mass distribution':<33}  {m.kind}, {m.mass / 1000:.6g} t, LCG {m.lcg:.4f} m, KG {m.kg:.4f} m, "
          f"k_yy {m.pitch_gyradius:.4f} m = {m.pitch_gyradius / hull.length:.4f} L")
    return 0


def cmd_bench(args):
    bench_main(repeat=args.repeat, cold=not args.no_cold, method=args.section_method)
    return 0


def add_rao_parser(sub):
    """Add ``stripcore rao`` to the sub-parsers ``sub``."""
    r = sub.add_parser("rao", help="compute RAOs and write netCDF + PNG", description="Compute heave, pitch, "
                       "motions and vertical shear/bending RAOs and write a netCDF file and a plot.",
                       epilog=EPILOG_RAO, formatter_class=argparse.RawDescriptionHelpFormatter)
    r.add_argument("case", nargs="?", help="TOML case file (default: embedded Series 60 Cb 0.70 case)")
    r.add_argument("-o", "--output", help="netCDF output path (default rao.nc or the case's [output] netcdf)")
    r.add_argument("--plot", help="PNG output path (default rao.png; '' for none)")
    r.add_argument("--no-plot", action="store_true", help="do not write a plot")
    r.add_argument("--section-method", choices=["lewis", "conformal", "frank", "auto"],
                   help="override the section method")
    r.add_argument("--theory", choices=["ordinary", "modified"], help="override the strip theory")
    r.add_argument("--excitation", choices=["relative_motion", "stf"],
                   help="wave excitation: relative motion with the Smith factor (default) or STF's Froude-Krylov + "
                        "diffraction from the Frank potentials (with --section-method frank --theory modified)")
    r.add_argument("--progress", action="store_true", default=None, help="show a progress bar (default on a terminal)")
    r.add_argument("-q", "--quiet", action="store_true", help="print nothing on success")
    r.set_defaults(func=cmd_rao)


def add_hull_parser(sub):
    """Add ``stripcore hull info`` to the sub-parsers ``sub``."""
    h = sub.add_parser("hull", help="hull commands (info)", description="Hull commands.")
    hsub = h.add_subparsers(dest="hull_command", metavar="SUBCOMMAND")
    hi = hsub.add_parser("info", help="print hydrostatics and masses", description="Print the hydrostatics "
                         "(displacement, LCB, Awp, LCF, BM_L, GM_L, Cb, Cp, Cm, Cw, wetted surface) and masses.")
    hi.add_argument("hull", nargs="?", help="series60[:Cb] (default series60:0.70), wigley[:I|II|III|IV], kcs, "
                    "an offsets file (CSV long format or Series 60 table) or a TOML case file")
    hi.add_argument("--length", type=float, help="L between perpendiculars [m]")
    hi.add_argument("--beam", type=float, help="B [m] (Series 60 tables)")
    hi.add_argument("--draft", type=float, help="T [m]")
    hi.add_argument("--x-origin", choices=["AP", "midship"], help="origin of x in an offsets CSV")
    hi.add_argument("--n-stations", type=int, help="resample to this many stations")
    hi.set_defaults(func=cmd_hull_info)


def add_bench_parser(sub):
    """Add ``stripcore bench`` to the sub-parsers ``sub``."""
    b = sub.add_parser("bench", help="time the standard case", description="Time the standard case: Series 60 "
                       "Cb 0.70, 21 stations, 30 frequencies, 7 headings, 3 speeds, loads at 21 cuts (cold, "
                       "cold with numba cache, warm; share in section hydrodynamics).")
    b.add_argument("--repeat", type=int, default=3, help="warm repetitions (best is reported)")
    b.add_argument("--no-cold", action="store_true", help="skip the two fresh-interpreter runs")
    b.add_argument("--section-method", help="section method (default frank if available, else lewis)")
    b.set_defaults(func=cmd_bench)


__all__ = ["cmd_rao", "cmd_hull_info", "cmd_bench", "add_rao_parser", "add_hull_parser", "add_bench_parser",
           "EPILOG_RAO"]
