"""``stripcore bench``: wall time of the standard case (docs/design.md "Validation and benchmarks").

Standard case: Series 60 Cb 0.70 (L = 121.92 m), 21 stations (denser toward
the ends), 30 wave frequencies (λ/L 0.3–3), 7 headings (90°–180°), 3 speeds
(Fn 0, 0.15, 0.25), motions and loads at 21 cuts, for each of the section
methods :data:`METHODS` (``"frank"`` with the irregular-frequency lid; a
method that is not registered is replaced by the best available one, printed).

Three timings per method:

* **cold**: a fresh interpreter with an empty numba cache (its own
  ``NUMBA_CACHE_DIR``, a new temporary directory: imports, JIT compilation,
  hull, section solves, strip theory);
* **cached**: a fresh interpreter re-using that numba cache;
* **warm**: the best of ``repeat`` runs of the case in a fresh interpreter
  that has run it once (with ``cold=False``: in this interpreter),

each also in **work units**: the seconds divided by the time of the fixed
numpy/scipy workload :func:`sections.bench.reference_workload` (one core,
best of 7) timed in the same interpreter right after the timed runs, so that
figures compare across machines (and follow the load of a shared host;
without the cold runs: timed in two fresh single-threaded interpreters);
the **peak RSS** of every fresh interpreter (``VmHWM`` of
``/proc/self/status``, read in the child at the end of its runs; elsewhere
``getrusage(RUSAGE_SELF).ru_maxrss``); and the share of the warm time spent
in the section hydrodynamics.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

STANDARD = dict(block_coefficient=0.70, n_stations=21, n_omega=30, headings_deg=np.arange(90, 181, 15).tolist(),
                froude=[0.0, 0.15, 0.25], n_cuts=21)

#: A small case of the same form (``case="small"``, ``--small``): checks that the command works in a few
#: seconds; its figures are not the benchmark.
SMALL = dict(block_coefficient=0.70, n_stations=7, n_omega=4, headings_deg=[150, 180], froude=[0.2], n_cuts=5)

#: The cases by name.
CASES = {"standard": STANDARD, "small": SMALL}

#: The section methods timed by default, in this order.
METHODS = ("frank", "conformal", "auto")

#: Environment of the timed interpreters: one core (numba and BLAS single-threaded).
ONE_CORE = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
            "MKL_NUM_THREADS": "1"}

#: The timings of one method: key -> label of the table.
TIMINGS = {"cold": "cold (fresh interpreter, empty numba cache)",
           "cached": "cached (fresh interpreter, numba cache filled)",
           "warm": "warm (best of the repeats, one interpreter)"}


def available_method(preferred="frank"):
    """The section method used: ``preferred`` if registered in :mod:`sections`, else lewis."""
    import sections  # noqa: F401  (registers every route, "frank" included)
    from sections.radiation import ROUTES
    return preferred if preferred in ROUTES else "lewis"


def describe(case="standard"):
    """One line describing the case ``case`` (a key of :data:`CASES`)."""
    c = CASES[case]

    def n(k, one, many):
        return f"{k} {one if k == 1 else many}"
    return (f"{case} case: Series 60 Cb {c['block_coefficient']:.2f}, {n(c['n_stations'], 'station', 'stations')}, "
            f"{n(c['n_omega'], 'frequency', 'frequencies')}, {n(len(c['headings_deg']), 'heading', 'headings')}, "
            f"{n(len(c['froude']), 'speed', 'speeds')}, {n(c['n_cuts'], 'cut', 'cuts')}")


def standard_case(method=None, case="standard"):
    """Run the standard case (or ``case``, a key of :data:`CASES`) once.

    Returns
    -------
    tuple
        ``(dataset, seconds, section_seconds, method)``.
    """
    from ..hull.embedded import series60
    from ..strip.rao import rao

    c = CASES[case]
    method = method or available_method()
    opts = {"lid": True} if method == "frank" else {}
    t0 = time.perf_counter()
    hull = series60(c["block_coefficient"], n_stations=c["n_stations"])
    cuts = np.linspace(hull.x[0], hull.x[-1], c["n_cuts"])
    ds = rao(hull, wavelength_over_length=np.linspace(0.3, 3.0, c["n_omega"]),
             wave_direction=np.radians(c["headings_deg"]), froude_number=c["froude"],
             x=cuts, section_method=method, section_options=opts)
    dt = time.perf_counter() - t0
    assert ds.heave.shape == (len(c["froude"]), len(c["headings_deg"]), c["n_omega"]) and hull.length > 0
    return ds, dt, float(ds.attrs["section_seconds"]), method


def peak_rss_bytes():
    """Peak resident set size of this process so far, in bytes.

    ``VmHWM`` of ``/proc/self/status`` on Linux; elsewhere ``resource.getrusage(RUSAGE_SELF).ru_maxrss``
    (bytes on macOS, kilobytes on the other systems); None if neither is available.
    """
    try:
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        import resource
    except ImportError:
        return None
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return int(rss if sys.platform == "darwin" else rss * 1024)


def _warm_runs(method, repeat, case):
    """``repeat`` runs of the case: (best, median, the best run's section and strip seconds, last dataset)."""
    warm, ds = [], None
    for _ in range(int(repeat)):
        ds, dt, sec, _m = standard_case(method, case)
        warm.append((dt, sec, float(ds.attrs["strip_seconds"])))
    best = min(warm)
    return {"warm": best[0], "warm_median": float(np.median([w[0] for w in warm])), "warm_section": best[1],
            "warm_strip": best[2]}, ds


def _details(ds):
    return {"closure": float(ds.attrs["max_load_closure"]), "frequencies": str(ds.attrs["section_frequencies"]),
            "frequencies_solved": int(ds.attrs["section_frequencies_solved"]),
            "table_error": float(ds.attrs["section_table_error"])}


def _child(method, repeat=0, case="standard", workload=True):
    """The body of a timed fresh interpreter: prints one JSON line of its figures.

    The case once (``run``, and ``total`` with the imports it triggers), then ``repeat`` warm runs, then the
    peak RSS, then (``workload``) the reference workload, after everything else so that it does not
    change the figures of the case.
    """
    t0 = time.perf_counter()
    ds, dt, sec, m = standard_case(method, case)
    out = {"total": time.perf_counter() - t0, "run": dt, "section": sec, "method": m, **_details(ds)}
    if repeat:
        figures, ds = _warm_runs(method, repeat, case)
        out.update(figures, **_details(ds))
    out["peak_rss"] = peak_rss_bytes()
    if workload:
        from sections.bench import reference_workload
        out["workload"] = reference_workload()
    print(json.dumps(out))


def _spawn(method, cache_dir, repeat=0, case="standard", workload=True):
    """Run :func:`_child` in a fresh single-threaded interpreter with ``NUMBA_CACHE_DIR=cache_dir``."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir, **ONE_CORE)
    code = (f"from stripcore.cli.bench import _child; _child({method!r}, {int(repeat)}, {case!r}, "
            f"{bool(workload)!r})")
    t0 = time.perf_counter()
    out = _run_child(code, env, method)
    res = json.loads(out.stdout.strip().splitlines()[-1])
    res["wall"] = time.perf_counter() - t0          # interpreter start + imports + run
    return res


def _spawn_workload():
    """Seconds of the reference workload in a fresh single-threaded interpreter (one core)."""
    code = "from sections.bench import reference_workload; print(reference_workload())"
    out = _run_child(code, dict(os.environ, **ONE_CORE), "workload")
    return float(out.stdout.strip().splitlines()[-1])


def _run_child(code, env, what):
    """``python -c code`` in a fresh interpreter; a failure raises RuntimeError with the child's last words."""
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    if out.returncode != 0 or not out.stdout.strip():
        tail = (out.stderr.strip().splitlines() or ["no output"])[-1]
        raise RuntimeError(f"bench: the fresh interpreter of {what!r} failed (exit status {out.returncode}): {tail}")
    return out


def _methods(method):
    if method is None:
        names = list(METHODS)
    elif isinstance(method, str):
        names = [m for m in method.split(",") if m]
    else:
        names = list(method)
    out = []
    for m in names:
        m = available_method(m) if m == "frank" else m
        if m not in out:
            out.append(m)
    return out


def _mb(nbytes):
    return None if nbytes is None else nbytes / 2 ** 20


def _row(method, timing, seconds, unit, rss, run=None, note=""):
    return {"method": method, "timing": timing, "seconds": seconds, "workload_seconds": unit, "units": seconds / unit,
            "run_seconds": run, "run_units": None if run is None else run / unit, "peak_rss_mb": _mb(rss),
            "note": note}


def _time_method(method, repeat, cold, case):
    """The figures of one method: ``{"cold", "cached", "warm"}`` (child results) and the per-method details."""
    if cold:
        with tempfile.TemporaryDirectory(prefix="stripcore-numba-") as cache:
            c = _spawn(method, cache, case=case)
            cc = _spawn(method, cache, case=case)
            wm = _spawn(method, cache, repeat, case)
        return {"cold": c, "cached": cc, "warm": wm, "workloads": [c["workload"], cc["workload"], wm["workload"]],
                "closure": max(c["closure"], cc["closure"], wm["closure"]), "where": "fresh interpreter, one core"}
    standard_case(method, case)
    figures, ds = _warm_runs(method, repeat, case)
    wm = {**figures, **_details(ds), "peak_rss": peak_rss_bytes()}
    return {"warm": wm, "workloads": [], "closure": wm["closure"], "where": "this interpreter"}


def main(repeat=3, cold=True, method=None, stream=None, json_path=None, case="standard"):
    """Print the benchmark table; returns the figures as a dict (also written to ``json_path`` as JSON).

    Parameters
    ----------
    repeat : int
        Warm repetitions (>= 1; the best and the median are reported).
    cold : bool
        With ``cold`` (default) every timing is taken in fresh single-threaded interpreters
        (:data:`ONE_CORE`): a cold one with an empty numba cache, one re-using that cache, and one that
        runs the case once and then ``repeat`` more times for the warm figure; each also times the
        reference workload after its runs. Without ``cold`` the warm runs are taken in this interpreter,
        with its thread settings, and the workload in two fresh single-threaded interpreters (before
        and after).
    method : str or sequence of str, optional
        Section methods (a sequence, or a comma-separated string); default :data:`METHODS`.
    stream : file, optional
        Where the table is printed (default: ``sys.stdout`` at the time of the call).
    json_path : str, optional
        Write the returned figures there as JSON (atomically: the complete file or nothing).
    case : str
        A key of :data:`CASES` (``"standard"``; ``"small"`` to check the command quickly).

    Returns
    -------
    dict
        ``case``, ``repeat``, ``methods`` (the timed methods), ``workload_timings`` (every timing of the
        workload in the run) and their median ``workload_seconds``, ``rows`` (one per method and timing:
        ``method``, ``timing`` in ``("cold", "cached", "warm")``, ``seconds``, ``workload_seconds`` (the
        work unit of the row: timed in the row's own interpreter after its runs; without ``cold``: the
        median of the two timings), ``units`` = seconds / the row's work unit, ``run_seconds`` and
        ``run_units`` (the case alone, without interpreter start and imports; cold and cached),
        ``peak_rss_mb`` (of the interpreter of the row; without ``cold``: of this interpreter so far)),
        and ``details`` (per method: warm median, section and strip-theory seconds, section frequencies,
        table error, load closure, and the raw child figures).
    """
    repeat = max(1, int(repeat))
    methods = _methods(method)
    if case not in CASES:
        raise ValueError(f"bench: case {case!r} is not one of {', '.join(CASES)} [rule: unknown-case]")
    workloads = [] if cold else [_spawn_workload()]
    per = {}
    for m in methods:
        per[m] = _time_method(m, repeat, cold, case)
        workloads += per[m]["workloads"]
    if not cold:
        workloads.append(_spawn_workload())
    unit = float(np.median(workloads))
    rows = []
    for m in methods:
        f = per[m]
        if cold:        # each timing in the unit timed by its own interpreter, right after it
            for t in ("cold", "cached"):
                c = f[t]
                rows.append(_row(m, t, c["wall"], c["workload"], c["peak_rss"], c["run"]))
        w = f["warm"]
        rows.append(_row(m, "warm", w["warm"], w["workload"] if cold else unit, w["peak_rss"],
                         note=f"median {w['warm_median']:.3f} s"))
    res = {"case": case, "description": describe(case), "repeat": repeat, "cold": bool(cold), "methods": methods,
           "workload_seconds": unit, "workload_timings": workloads, "rows": rows,
           "details": {m: {k: v for k, v in per[m].items() if k != "workloads"} for m in methods}}
    _print(res, sys.stdout if stream is None else stream)
    if json_path:
        from ..files import atomic_output
        with atomic_output(json_path) as tmp:
            with open(tmp, "w") as fh:
                json.dump(res, fh, indent=1)
                fh.write("\n")
    return res


def _print(res, stream):
    p = lambda s: print(s, file=stream)  # noqa: E731
    p(f"stripcore bench — {res['description']}")
    w = res["workload_timings"]
    p(f"work unit: one core, best of 7, np.linalg.solve of 400 complex 36x36 systems + scipy.special.exp1 and "
      f"np.exp(-x)*np.cos(x) of 200,000 points in [0.01, 30]; {res['workload_seconds'] * 1e3:.1f} ms (median of "
      f"{len(w)} timings, {min(w) * 1e3:.1f}–{max(w) * 1e3:.1f} ms); units = seconds / the row's unit (timed in "
      "the row's interpreter)")
    head = (f"{'method':<10} {'timing':<52} {'seconds':>9} {'unit ms':>7} {'units':>8} {'run s':>7} {'run units':>9} "
            f"{'peak RSS':>9}")
    p(head)
    p("-" * len(head))
    for r in res["rows"]:
        label = TIMINGS[r["timing"]]
        if r["timing"] == "warm":
            label = (f"warm (best of {res['repeat']}, {r['note']}; "
                     f"{'fresh interpreter' if res['cold'] else 'this interpreter'})")
        run = "" if r["run_seconds"] is None else f"{r['run_seconds']:7.3f}"
        run_u = "" if r["run_units"] is None else f"{r['run_units']:9.1f}"
        rss = "" if r["peak_rss_mb"] is None else f"{r['peak_rss_mb']:6.0f} MB"
        p(f"{r['method']:<10} {label:<52} {r['seconds']:9.3f} {r['workload_seconds'] * 1e3:7.1f} {r['units']:8.1f} "
          f"{run:>7} {run_u:>9} {rss:>9}")
    if not res["cold"]:
        p("(without the cold runs the peak RSS is that of this interpreter so far, all methods before included)")
    for m in res["methods"]:
        d = res["details"][m]
        wm = d["warm"]
        lid = "  (with the irregular-frequency lid)" if m == "frank" else ""
        p(f"{m}{lid}: section frequencies {wm['frequencies']} ({wm['frequencies_solved']} per station, measured "
          f"table error {wm['table_error']:.1e}); warm share in section hydrodynamics "
          f"{100 * wm['warm_section'] / wm['warm']:.1f} % (sections {wm['warm_section']:.3f} s, strip theory + "
          f"loads {wm['warm_strip']:.3f} s, hull and the rest {wm['warm'] - wm['warm_section'] - wm['warm_strip']:.3f}"
          f" s); load closure max |Q(xF)|,|M(xF)| / max {d['closure']:.1e}")


__all__ = ["main", "standard_case", "STANDARD", "available_method", "SMALL", "CASES", "METHODS", "ONE_CORE",
           "TIMINGS", "describe", "peak_rss_bytes"]
