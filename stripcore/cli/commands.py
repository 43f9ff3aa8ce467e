"""The ``stripcore rao`` and ``stripcore bench`` commands and their parsers (``hull info``: :mod:`.hull_info`)."""
from __future__ import annotations

import argparse
import sys

from ..options import FREQUENCY_MODES, SECTION_METHODS
from .hull_info import add_hull_parser, cmd_hull_info

# The numerical modules (sections, the strip theory, xarray, netCDF) are imported by the commands that
# use them, not here: the parsers and `stripcore --help` need none of them.

EPILOG_RAO = """\
Without CASE: the embedded Series 60 Cb 0.70 hull (L 121.92 m, 25 stations of Todd's table),
KG = KB, pitch gyradius 0.25 L, Fn 0.2, headings 90, 105, ..., 180 deg (180 = head seas),
30 wavelengths lambda/L = 0.3 ... 3, auto sections (close-fit conformal maps with multipoles,
Frank panels where no fit is accepted), ordinary strip theory; writes rao.nc
(netCDF4, complex-safe; read with stripcore.io.read) and rao.png (heave, pitch, midship VBM).
With CASE (a TOML file, see 'python -c "import stripcore.io.case; help(stripcore.io.case)"'):
hull, masses, speeds or Froude numbers, headings in degrees, frequencies or lambda/L, cuts,
section method and output names come from the file.
--frequencies chooses how the section coefficients are evaluated over |omega_e|: exact (every
distinct frequency), table (a table with a measured interpolation error) or auto (exact when
there are few; the netCDF attribute section_frequencies says which). A KG or pitch gyradius
implausible for the hull (a unit slip such as KG in mm) is refused; --accept-unusual-mass keeps
an unusual but intended value (GM_L <= 0 is refused all the same). The netCDF file and the plot
must be two different files.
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
    import numpy as np

    from ..hull import embedded
    from ..io.case import Case
    hull = embedded.series60(0.70)
    run = dict(froude_number=[0.2], wave_direction=np.radians(np.arange(90, 181, 15)),
               wavelength_over_length=np.linspace(0.3, 3.0, 30))
    return Case(hull, run, "rao.nc", "rao.png", "Series 60 Cb 0.70, Fn 0.2 (stripcore default)", "")


def cmd_rao(args):
    from ..io import netcdf
    from ..io.case import check_outputs, read_case
    from ..strip.rao import rao
    accept = True if getattr(args, "accept_unusual_mass", False) else None
    if args.output and args.plot and not args.no_plot:
        check_outputs(args.output, args.plot)           # before the case file's hull is built
    if args.case:
        case = read_case(args.case, accept_unusual_mass=accept)
    else:
        case = _default_case()
        if accept:
            case.hull = case.hull.with_mass(accept_unusual_mass=True)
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
    if getattr(args, "frequencies", None):
        case.run["frequencies"] = args.frequencies
    check_outputs(case.netcdf, case.plot, inputs=(args.case,) if args.case else ())
    show = args.progress or (args.progress is None and sys.stderr.isatty())
    if not args.quiet:
        print(f"stripcore rao: {case.title or case.hull.name}")
        print(f"  hull: {case.hull!r}")
    ds = rao(case.hull, progress=_progress_printer(show and not args.quiet), **case.run)
    if case.netcdf:
        netcdf.write(ds, case.netcdf)
    if case.plot:
        from .plot import plot_rao
        plot_rao(ds, case.plot, written=(case.netcdf,) if case.netcdf else ())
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


def cmd_bench(args):
    from sections.radiation import SOLVERS

    from .bench import main as bench_main
    if args.repeat < 1:
        raise ValueError(f"bench: --repeat {args.repeat}: the number of warm repetitions must be >= 1 "
                         "[rule: not-positive]")
    methods = None
    if args.section_method is not None:
        methods = [m for item in args.section_method for m in item.split(",") if m]
        if not methods:
            raise ValueError("bench: --section-method: no method named; give one or more of "
                             f"{', '.join(sorted(SOLVERS))} [rule: unknown-method]")
        for m in methods:
            if m not in SOLVERS:
                raise ValueError(f"bench: --section-method {m!r} is not a section method; available: "
                                 f"{', '.join(sorted(SOLVERS))} [rule: unknown-method]")
    if args.json:
        from ..files import check_output_path
        check_output_path(args.json)        # a missing or read-only directory is refused before the timings
    bench_main(repeat=args.repeat, cold=not args.no_cold, method=methods, json_path=args.json,
               case="small" if args.small else "standard")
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
    r.add_argument("--section-method", choices=list(SECTION_METHODS),
                   help="override the section method")
    r.add_argument("--theory", choices=["ordinary", "modified"], help="override the strip theory")
    r.add_argument("--excitation", choices=["relative_motion", "stf"],
                   help="wave excitation: relative motion with the Smith factor (default) or STF's Froude-Krylov + "
                        "diffraction from the Frank potentials (with --section-method frank --theory modified)")
    r.add_argument("--frequencies", choices=list(FREQUENCY_MODES),
                   help="section coefficients over |omega_e|: exact, table (measured interpolation error) or auto "
                        "(default; exact when there are few frequencies)")
    r.add_argument("--accept-unusual-mass", action="store_true",
                   help="keep a KG or pitch gyradius outside the plausible range for the hull (an unusual but "
                        "intended value; GM_L <= 0 is refused all the same)")
    r.add_argument("--progress", action="store_true", default=None, help="show a progress bar (default on a terminal)")
    r.add_argument("-q", "--quiet", action="store_true", help="print nothing on success")
    r.set_defaults(func=cmd_rao)


def add_bench_parser(sub):
    """Add ``stripcore bench`` to the sub-parsers ``sub``."""
    b = sub.add_parser("bench", help="time the standard case", description="Time the standard case: Series 60 "
                       "Cb 0.70, 21 stations, 30 frequencies, 7 headings, 3 speeds, loads at 21 cuts, for each "
                       "section method: cold (fresh interpreter, empty numba cache), cached (numba cache "
                       "filled), warm (best of --repeat); in seconds and in work units (seconds divided by a "
                       "fixed numpy workload timed in the same run: one core, best of 7, np.linalg.solve of "
                       "400 complex 36x36 systems + scipy.special.exp1 and np.exp(-x)*np.cos(x) of 200,000 "
                       "points), with the peak RSS of each fresh interpreter and the share in section "
                       "hydrodynamics.")
    b.add_argument("--repeat", type=int, default=3, help="warm repetitions (best is reported)")
    b.add_argument("--no-cold", action="store_true", help="skip the fresh-interpreter runs (warm runs in this "
                   "interpreter)")
    b.add_argument("--section-method", nargs="+", metavar="METHOD",
                   help="section methods, space- or comma-separated (default: frank conformal auto; frank falls "
                        "back to lewis where it is not available)")
    b.add_argument("--json", metavar="PATH", help="also write the figures as JSON to PATH")
    b.add_argument("--small", action="store_true", help="a small case (7 stations, 4 frequencies, 2 headings, "
                   "1 speed) to check the command quickly; its figures are not the benchmark")
    b.set_defaults(func=cmd_bench)


__all__ = ["cmd_rao", "cmd_hull_info", "cmd_bench", "add_rao_parser", "add_hull_parser", "add_bench_parser",
           "EPILOG_RAO"]
