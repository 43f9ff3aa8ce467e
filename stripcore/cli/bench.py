"""``stripcore bench``: wall time of the standard case (docs/design.md "Validation and benchmarks").

Standard case: Series 60 Cb 0.70 (L = 121.92 m), 21 stations (denser toward
the ends), 30 wave frequencies (λ/L 0.3–3), 7 headings (90°–180°), 3 speeds
(Fn 0, 0.15, 0.25), motions and loads at 21 cuts, section method
``"frank"`` (with the irregular-frequency lid) when that route exists,
otherwise the best available one (printed).

Three timings:

* **cold**: a fresh interpreter with an empty numba cache (imports, JIT
  compilation, hull, section solves, strip theory);
* **cold, cache filled**: a fresh interpreter re-using that numba cache;
* **warm**: the case again in an interpreter that has run it once.

and the share of the warm time spent in the section hydrodynamics.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

from ..hull.embedded import series60
from ..strip.rao import rao

STANDARD = dict(block_coefficient=0.70, n_stations=21, n_omega=30, headings_deg=np.arange(90, 181, 15).tolist(),
                froude=[0.0, 0.15, 0.25], n_cuts=21)


def available_method(preferred="frank"):
    """The section method used: ``preferred`` if registered in :mod:`sections`, else lewis."""
    from sections.radiation import ROUTES
    return preferred if preferred in ROUTES else "lewis"


def standard_case(method=None):
    """Run the standard case once; returns ``(dataset, seconds, section_seconds, method)``."""
    method = method or available_method()
    opts = {"lid": True} if method == "frank" else {}
    t0 = time.perf_counter()
    hull = series60(STANDARD["block_coefficient"], n_stations=STANDARD["n_stations"])
    L = hull.length
    cuts = np.linspace(hull.x[0], hull.x[-1], STANDARD["n_cuts"])
    ds = rao(hull, wavelength_over_length=np.linspace(0.3, 3.0, STANDARD["n_omega"]),
                       wave_direction=np.radians(STANDARD["headings_deg"]), froude_number=STANDARD["froude"],
                       x=cuts, section_method=method, section_options=opts)
    dt = time.perf_counter() - t0
    assert ds.heave.shape == (3, 7, 30) and L > 0
    return ds, dt, float(ds.attrs["section_seconds"]), method


#: Environment of the timed interpreters: one core (numba and BLAS single-threaded).
ONE_CORE = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
            "MKL_NUM_THREADS": "1"}


def _child(method, repeat=0):
    t0 = time.perf_counter()
    ds, dt, sec, m = standard_case(method)
    out = {"total": time.perf_counter() - t0, "run": dt, "section": sec, "method": m,
           "closure": float(ds.attrs["max_load_closure"])}
    warm = []
    for _ in range(int(repeat)):
        ds, dt, sec, _m = standard_case(method)
        warm.append((dt, sec, float(ds.attrs["strip_seconds"])))
    if warm:
        best = min(warm)
        out.update(warm=best[0], warm_section=best[1], warm_strip=best[2],
                   warm_median=float(np.median([w[0] for w in warm])),
                   frequencies=ds.attrs["section_frequencies"],
                   frequencies_solved=int(ds.attrs["section_frequencies_solved"]),
                   table_error=float(ds.attrs["section_table_error"]))
    print(json.dumps(out))


def _spawn(method, cache_dir, repeat=0):
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir, **ONE_CORE)
    code = f"from stripcore.cli.bench import _child; _child({method!r}, {int(repeat)})"
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    res = json.loads(out.stdout.strip().splitlines()[-1])
    res["wall"] = time.perf_counter() - t0          # interpreter start + imports + run
    return res


def main(repeat=3, cold=True, method=None, stream=sys.stdout):
    """Print the benchmark table; returns the figures as a dict.

    With ``cold`` (default) every timing is taken in fresh single-threaded
    interpreters (:data:`ONE_CORE`): a cold one with an empty numba cache, one
    re-using that cache, and one that runs the case once and then ``repeat``
    more times for the warm figure (best and median). Without ``cold`` the warm runs are taken
    in this interpreter, with its thread settings.
    """
    method = method or available_method()
    res = {"method": method}
    repeat = max(1, int(repeat))
    if cold:
        with tempfile.TemporaryDirectory(prefix="stripcore-numba-") as cache:
            res["cold"] = _spawn(method, cache)
            res["cold_cached"] = _spawn(method, cache)
            wm = _spawn(method, cache, repeat)
        for k in ("warm", "warm_section", "warm_strip", "warm_median"):
            res[k] = wm[k]
        cc = res["cold_cached"]
        res["closure"] = max(res["cold"]["closure"], cc["closure"])
        freq, solved, terr = wm["frequencies"], wm["frequencies_solved"], wm["table_error"]
        where = "fresh interpreter, one core"
    else:
        standard_case(method)
        warm = []
        for _ in range(repeat):
            ds, dt, sec, _m = standard_case(method)
            warm.append((dt, sec, float(ds.attrs["strip_seconds"])))
        res["warm"], res["warm_section"], res["warm_strip"] = min(warm)
        res["warm_median"] = float(np.median([w[0] for w in warm]))
        res["closure"] = float(ds.attrs["max_load_closure"])
        freq, solved, terr = (ds.attrs["section_frequencies"], int(ds.attrs["section_frequencies_solved"]),
                              float(ds.attrs["section_table_error"]))
        where = "this interpreter"
    p = lambda s: print(s, file=stream)  # noqa: E731
    p("stripcore bench — standard case: Series 60 Cb 0.70, 21 stations, 30 frequencies, 7 headings, "
      "3 speeds, 21 cuts")
    p(f"section method: {method}" + ("  (with the irregular-frequency lid)" if method == "frank" else ""))
    p(f"section frequencies: {freq} ({solved} per station, measured table error {terr:.1e})")
    if cold:
        c, cc = res["cold"], res["cold_cached"]
        p(f"cold (fresh interpreter, empty numba cache): {c['wall']:8.3f} s   (of which the run {c['run']:.3f} s)")
        p(f"cold (fresh interpreter, numba cache filled):{cc['wall']:8.3f} s   (of which the run {cc['run']:.3f} s)")
    p(f"warm (best of {repeat}, median {res['warm_median']:.3f} s; {where}): {res['warm']:6.3f} s")
    p(f"share in section hydrodynamics (warm):        {100 * res['warm_section'] / res['warm']:7.1f} %"
      f"   (sections {res['warm_section']:.3f} s, strip theory + loads {res['warm_strip']:.3f} s, "
      f"hull and the rest {res['warm'] - res['warm_section'] - res['warm_strip']:.3f} s)")
    p(f"load closure max |Q(xF)|,|M(xF)| / max:       {res['closure']:.1e}")
    return res


__all__ = ["main", "standard_case", "STANDARD", "available_method"]
