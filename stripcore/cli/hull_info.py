"""The ``stripcore hull info`` command: hydrostatics and masses of an embedded hull, offsets file or case file."""
from __future__ import annotations

import os

from ..hull import embedded
from ..io.case import load_hull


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


__all__ = ["cmd_hull_info", "add_hull_parser"]
