"""The ``stripcore hull info`` command: hydrostatics and masses of an embedded hull, offsets file or case file.

Each kind of hull takes the options that mean something for it, and refuses the others with one
line (exit status 2) rather than ignoring them:

==========================  =====================================================================
hull                        options
==========================  =====================================================================
``series60[:Cb]``           ``--length`` (default 121.92 m), ``--beam``, ``--draft`` (default
                            Todd's proportions), ``--n-stations``
``wigley[:I|II|III|IV]``    ``--length``, ``--beam``, ``--draft`` (default the model's),
                            ``--n-stations`` (default 41)
``kcs``                     ``--n-stations`` (the particulars are fixed: L 230 m, B 32.2 m, T 10.8 m)
long-format offsets CSV     ``--length``, ``--draft`` (override the header), ``--x-origin``,
                            ``--detached [error|drop|bridge]`` (bare: ``bridge``), ``--n-stations``;
                            not ``--beam`` (the file holds its half-breadths)
Series 60 fractional table  ``--length``, ``--beam`` and ``--draft`` (all three required: the table
                            holds fractions), ``--n-stations``
TOML case file              none (the case file's ``[hull]`` table sets them)
==========================  =====================================================================

``--n-stations`` is an integer from 3 to :data:`~stripcore.hull.hull.MAX_STATIONS`; lengths are positive and finite. Option errors are
:class:`~stripcore.errors.CaseError` (rule ``option``), printed by :func:`stripcore.cli.main`.
"""
from __future__ import annotations

import math
import os
import re
import sys

from ..errors import CaseError
from ..options import DETACHED_CHOICES, MAX_STATIONS

#: The options of ``hull info`` that shape the hull (argparse destinations -> flags).
HULL_OPTIONS = {"length": "--length", "beam": "--beam", "draft": "--draft", "x_origin": "--x-origin",
                "n_stations": "--n-stations", "detached": "--detached"}

#: Options that apply to each kind of hull (see the module docstring).
APPLICABLE = {
    "series60": ("length", "beam", "draft", "n_stations"),
    "wigley": ("length", "beam", "draft", "n_stations"),
    "kcs": ("n_stations",),
    "long-csv": ("length", "draft", "x_origin", "n_stations", "detached"),
    "series60-table": ("length", "beam", "draft", "n_stations"),
    "suffix": (),
}

_KIND_NAMES = {"series60": "the embedded Series 60 hull", "wigley": "the embedded Wigley hull",
               "kcs": "the embedded KCS hull", "long-csv": "a long-format offsets CSV",
               "series60-table": "a Series 60 fractional table", "suffix": "a case file"}

_WHY = {
    ("long-csv", "beam"): "the file holds its own half-breadths (scale them in the file)",
    ("kcs", "length"): "the KCS particulars are fixed (L 230 m, B 32.2 m, T 10.8 m)",
    ("kcs", "beam"): "the KCS particulars are fixed (L 230 m, B 32.2 m, T 10.8 m)",
    ("kcs", "draft"): "the KCS particulars are fixed (L 230 m, B 32.2 m, T 10.8 m)",
    ("series60-table", "x_origin"): "its x follows from the station numbers (0 = FP, 20 = AP)",
}

_EMBEDDED = re.compile(r"(series60|wigley|kcs)(?::(.*))?", re.IGNORECASE)


def _option_error(spec, message):
    return CaseError(message, "option", file=None if spec is None else os.path.basename(spec))


def _check_values(args):
    """The hull options' values: lengths positive and finite, ``--n-stations`` an integer >= 3."""
    for key in ("length", "beam", "draft"):
        v = getattr(args, key, None)
        if v is not None and not (math.isfinite(v) and v > 0):
            raise CaseError(f"{HULL_OPTIONS[key]} must be a positive length in metres, got {v:g}", "option")
    n = getattr(args, "n_stations", None)
    if n is not None and n < 3:
        raise CaseError(f"--n-stations must be an integer >= 3 (a hull needs a stern, a middle and a bow "
                        f"station), got {n}", "option")
    if n is not None and n > MAX_STATIONS:
        raise CaseError(f"--n-stations {n} is more than {MAX_STATIONS} (MAX_STATIONS; strip theory converges "
                        "with a few dozen stations)", "option")


def _check_applicable(kind, spec, args):
    """Refuse every option given that does not apply to ``kind`` (one line naming option, hull and why)."""
    for key, flag in HULL_OPTIONS.items():
        if getattr(args, key, None) is None or key in APPLICABLE[kind]:
            continue
        why = _WHY.get((kind, key))
        if why is None:
            if kind == "suffix":
                why = "a case file sets its hull in its [hull] table"
            elif key == "detached":
                why = "it applies to a long-format offsets CSV only"
            elif key == "x_origin":
                why = "it applies to a long-format offsets CSV only (embedded hulls are in midship axes)"
            else:
                why = "it has no meaning there"
        raise _option_error(spec if kind in ("long-csv", "series60-table", "suffix") else None,
                            f"{flag} does not apply to {_KIND_NAMES[kind]}: {why}")


def _embedded_hull(name, arg, spec, args):
    """The embedded hull ``name`` (``series60``, ``wigley``, ``kcs``) with the argument after the colon."""
    from ..hull import embedded
    opts = {k: getattr(args, k) for k in APPLICABLE[name] if getattr(args, k, None) is not None}
    if name == "series60":
        try:
            cb = 0.70 if arg is None else float(arg)
        except ValueError:
            raise _option_error(None, f"hull {spec!r}: the block coefficient {arg!r} is not a number "
                                "(series60[:Cb], Cb in 0.60 ... 0.80)") from None
        return embedded.series60(cb, **opts)
    if name == "wigley":
        return embedded.wigley("I" if arg is None else arg.strip().upper(), **opts)
    if arg is not None:
        raise _option_error(None, f"hull {spec!r}: kcs takes no argument after ':'")
    return embedded.kcs(**opts)


def _hull_from_spec(spec, args):
    """The hull named by ``spec`` (embedded name or file) built with the options of ``args`` that apply."""
    from ..hull.readers import hull_file_format
    from ..io.case import load_hull
    _check_values(args)
    m = _EMBEDDED.fullmatch(spec) if spec is not None else None
    if spec is None or m:
        name = "series60" if spec is None else m.group(1).lower()
        _check_applicable(name, spec, args)
        return _embedded_hull(name, None if m is None else m.group(2), spec, args)
    if not os.path.exists(spec):
        raise FileNotFoundError(f"{spec}: no such file (and not an embedded hull: series60[:Cb], wigley[:I-IV], kcs)")
    kind = hull_file_format(spec)
    _check_applicable(kind, spec, args)
    opts = {k: getattr(args, k) for k in APPLICABLE[kind] if getattr(args, k, None) is not None}
    if kind == "series60-table":
        missing = [HULL_OPTIONS[k] for k in ("length", "beam", "draft") if k not in opts]
        if missing:
            raise _option_error(spec, "a Series 60 fractional table holds fractions of L, B/2 and T: it needs "
                                f"--length, --beam and --draft; missing {', '.join(missing)}")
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


def _one_line_error(prog):
    """An argparse ``error`` that prints one line ``stripcore: error: <prog>: <message>`` and exits 2."""
    def error(message):
        print(f"stripcore: error: {prog}: {message} (see '{prog} --help')", file=sys.stderr)
        sys.exit(2)
    return error


def _subcommand_needed(args):
    """``stripcore hull`` alone: a usage error (one line, exit 2), not help with exit 0."""
    raise ValueError("hull: a subcommand is needed (stripcore hull info [HULL]; see stripcore hull --help)")


def add_hull_parser(sub):
    """Add ``stripcore hull info`` to the sub-parsers ``sub``."""
    h = sub.add_parser("hull", help="hull commands (info)", description="Hull commands.")
    h.error = _one_line_error("stripcore hull")
    h.set_defaults(func=_subcommand_needed)         # replaced by the subcommand's own
    hsub = h.add_subparsers(dest="hull_command", metavar="SUBCOMMAND")
    hi = hsub.add_parser("info", help="print hydrostatics and masses", description="Print the hydrostatics "
                         "(displacement, LCB, Awp, LCF, BM_L, GM_L, Cb, Cp, Cm, Cw, wetted surface) and masses. "
                         "An option that does not apply to the hull given is refused.")
    hi.error = _one_line_error("stripcore hull info")
    hi.add_argument("hull", nargs="?", help="series60[:Cb] (default series60:0.70), wigley[:I|II|III|IV], kcs, "
                    "an offsets file (CSV long format or Series 60 table) or a TOML case file")
    hi.add_argument("--length", type=float, help="L between perpendiculars [m] (embedded Series 60 and Wigley "
                    "hulls, offsets files)")
    hi.add_argument("--beam", type=float, help="B [m] (embedded Series 60 and Wigley hulls, Series 60 tables)")
    hi.add_argument("--draft", type=float, help="T [m] (embedded Series 60 and Wigley hulls, offsets files)")
    hi.add_argument("--x-origin", choices=["AP", "midship"], help="origin of x in a long-format offsets CSV")
    hi.add_argument("--detached", choices=list(DETACHED_CHOICES), nargs="?", const="bridge",
                    help="a station contour that returns to the centreline below the waterline (shaft boss, "
                    "bulb) in a long-format offsets CSV: error (the default without the option), drop the part "
                    "below, or bridge it with a thin neck (the default of a bare --detached, as the embedded KCS "
                    "is read)")
    hi.add_argument("--n-stations", type=int, help=f"resample to this many stations (3 ... {MAX_STATIONS})")
    hi.set_defaults(func=cmd_hull_info)


__all__ = ["cmd_hull_info", "add_hull_parser", "HULL_OPTIONS", "APPLICABLE"]
