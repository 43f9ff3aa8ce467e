"""Benchmark of the section routes: ``python -m sections.bench``.

Prints the median wall time per (section, frequency) of the standard cases:

* **Lewis heave** — 20 Lewis forms spanning a Series-60-like hull
  (:math:`0.5\\le H_0\\le 2.5`, :math:`0.6\\le\\sigma\\le0.98`), 30
  frequencies with :math:`\\omega^2 y_w/g` from 0.05 to 2.5, heave only, at
  the default tolerance — the work strip theory of vertical motions needs.
* **10-term conformal heave+sway+roll** — the same sections, each fitted with a
  10-term close-fit map (fit time reported separately, it is paid once per
  section), all three modes.
* **Frank** — :func:`frank_benchmark`: the per-frequency kernel at 24
  and 48 panels per half-section, with and without the lid (radiation in
  heave, sway, roll and beam-sea diffraction, one panelling; and heave
  alone, the strip-theory case), the batched throughput, and the default
  route (automatic panel count with the Richardson pair) on a rounded
  rectangle.

Each figure is the median over sections and repeats of (batch time / number
of frequencies), after one warm-up call that compiles the numba kernels.
Benchmarks are not tests: nothing here asserts a time.

:func:`reference_workload` times the fixed numpy/scipy work unit that
``stripcore bench`` divides its timings by (:data:`WORKLOAD`), so that figures
taken on different machines compare; this benchmark prints it too.
"""
from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

from . import conformal, multipole
from .errors import InvalidSectionError
from .frank import CLASS_ALL, CLASS_SYMMETRIC, frank_radiation, panelling
from .frank._kernel import _kernel_args, _solve_all
from .geometry import Section
from .lewis import admissible_range, lewis_map


#: The reference work unit of the benchmarks (docs/benchmarks.md "Work units"): ``np.linalg.solve`` of
#: ``systems`` random complex ``size`` x ``size`` systems (one right-hand side each; real and imaginary
#: parts standard normal from ``numpy.random.default_rng(seed)``), then ``scipy.special.exp1`` of
#: ``points`` equally spaced points of ``interval``, then ``np.exp(-x) * np.cos(x)`` of the same points.
#: Its time is the best of ``best_of`` runs in a single-threaded interpreter.
WORKLOAD = dict(systems=400, size=36, points=200_000, interval=(0.01, 30.0), seed=20130613, best_of=7)


def workload_inputs(seed: int = WORKLOAD["seed"]):
    """The inputs of :func:`reference_workload`: ``{"a": (400, 36, 36), "b": (400, 36, 1), "x": (200000,)}``.

    ``a`` and ``b`` are complex128 with standard-normal real and imaginary parts drawn from
    ``numpy.random.default_rng(seed)`` (the same arrays for the same seed); ``x`` is
    ``numpy.linspace(0.01, 30, 200000)``.
    """
    w = WORKLOAD
    rng = np.random.default_rng(seed)
    n, m = w["systems"], w["size"]
    a = rng.standard_normal((n, m, m)) + 1j * rng.standard_normal((n, m, m))
    b = rng.standard_normal((n, m, 1)) + 1j * rng.standard_normal((n, m, 1))
    return {"a": a, "b": b, "x": np.linspace(w["interval"][0], w["interval"][1], w["points"])}


def reference_workload(best_of: int = WORKLOAD["best_of"], inputs=None, hook=None):
    """Seconds of the reference work unit (:data:`WORKLOAD`): the best of ``best_of`` timed runs.

    One run is ``np.linalg.solve(a, b)``, ``scipy.special.exp1(x)`` and ``np.exp(-x) * np.cos(x)`` on
    :func:`workload_inputs` (built once, outside the timing). Call it in a single-threaded interpreter
    (``OPENBLAS_NUM_THREADS=1`` etc., as the children of ``stripcore bench``) for the figure of one core.

    Parameters
    ----------
    best_of : int
        Timed runs; the shortest is returned.
    inputs : dict, optional
        ``{"a", "b", "x"}`` as returned by :func:`workload_inputs` (default: built here).
    hook : callable, optional
        ``hook(part, arrays, result)`` after each of the three parts of each run, outside the timed
        interval, with ``part`` in ``("solve", "exp1", "exp_cos")``, the arrays it was given and its result
        (lets a test check what is computed without timing anything).

    Returns
    -------
    float
        Seconds of the fastest run (> 0).
    """
    from scipy.special import exp1

    d = workload_inputs() if inputs is None else inputs
    a, b, x = d["a"], d["b"], d["x"]
    best = np.inf
    for _ in range(max(1, int(best_of))):
        t0 = time.perf_counter()
        r1 = np.linalg.solve(a, b)
        r2 = exp1(x)
        r3 = np.exp(-x) * np.cos(x)
        t3 = time.perf_counter()
        best = min(best, t3 - t0)
        if hook is not None:            # after t3: not part of the timed run
            hook("solve", (a, b), r1)
            hook("exp1", (x,), r2)
            hook("exp_cos", (x,), r3)
    return float(best)


def standard_sections(n: int = 20):
    """Lewis maps of the benchmark: H0 and sigma varying along a ship-like hull."""
    t = np.linspace(0.0, 1.0, n)
    h0 = 0.5 + 2.0 * np.sin(np.pi * t) ** 0.5 * (0.6 + 0.4 * t)
    sigma = 0.6 + 0.38 * np.sin(np.pi * t) ** 0.3
    maps = []
    for h, s in zip(h0, sigma):
        smin, smax = admissible_range(h)
        s = float(np.clip(s, 1.05 * smin, 0.95 * smax))
        # keep shapes whose keel is the deepest point (a valid Section), as on real hulls
        while True:
            m = lewis_map(h, 1.0, s)
            try:
                m.to_section(61)
                break
            except InvalidSectionError:
                s -= 0.01
        maps.append(m)
    return maps


def _frequencies(mapping, n=30):
    return np.sqrt(np.linspace(0.05, 2.5, n) * 9.81 / mapping.half_breadth)


def _median_per_frequency(call, maps, repeats):
    times = []
    for _ in range(repeats):
        for m in maps:
            om = _frequencies(m)
            t0 = time.perf_counter()
            call(m, om)
            times.append((time.perf_counter() - t0) / om.size)
    return float(np.median(times))


def run(repeats: int = 5, sections_count: int = 20, include_frank: bool = True):
    """Run the benchmark; return a list of (case, median seconds per section-frequency, note)."""
    maps = standard_sections(sections_count)
    rows = []

    def heave(m, om):
        multipole.solve(m, om, dofs=("Heave",))

    def all_modes(m, om):
        multipole.solve(m, om)

    heave(maps[0], _frequencies(maps[0]))  # compile
    rows.append(("Lewis heave (Ursell–Tasai)", _median_per_frequency(heave, maps, repeats),
                 f"{sections_count} sections x 30 freq"))
    # 10-term close fits of the same shapes, traced densely
    fits, fit_times = [], []
    for m in maps:
        sec = m.to_section(61)
        t0 = time.perf_counter()
        fits.append(conformal.fit(sec, 10))
        fit_times.append(time.perf_counter() - t0)
    all_modes(fits[0], _frequencies(fits[0]))
    rows.append(("10-term conformal heave+sway+roll", _median_per_frequency(all_modes, fits, repeats),
                 f"fit once per section: median {np.median(fit_times) * 1e3:.1f} ms"))
    if include_frank:
        for row in frank_benchmark(repeat=repeats):
            if row["lid"] == "auto":
                case = f"Frank default route ({row['panels']} panels, Richardson, lid)"
                note = "rectangle 20x8 m, bilge 2 m; automatic panel count, whole call"
            else:
                case = (f"Frank {row['panels']} panels, {'lid' if row['lid'] else 'no lid'}"
                        f"{', heave only' if row.get('dofs') == 'heave' else ''}")
                note = (f"{row['lid_panels']} lid panels; setup {row['setup_ms']:.1f} ms once; "
                        f"{row['frequencies_per_second']:.0f} freq/s batched")
            rows.append((case, row["us_per_frequency"] * 1e-6, note))
    return rows


def frank_benchmark(panels=(24, 48), lid=(True, False), n_frequencies=40, repeat=5, section=None,
                    default_route=True, route_dofs=None, heave_only=True):
    """Time the per-frequency work of the Frank solver (``sections.frank.benchmark``).

    One panelling per case (frequency-independent parts excluded from the
    per-frequency time, reported separately), then ``n_frequencies`` wave
    numbers :math:`KB/2\\in[0.05, 3]` solved in one batch; the median over
    ``repeat`` batches divided by ``n_frequencies`` is the time per
    section-frequency (one core; radiation in heave, sway, roll plus the
    beam-sea diffraction, no Richardson pair).

    Parameters
    ----------
    panels : sequence of int
        Body panels per half-section.
    lid : sequence of bool
        With / without the interior lid.
    n_frequencies, repeat : int
    section : Section, optional
        Default: a rectangle B = 20 m, T = 8 m with a 2 m bilge radius.
    default_route : bool
        Also time ``sections.radiation(section, omega, method="frank")`` with
        its defaults (automatic panel count, Richardson pair, lid), whole call
        divided by ``n_frequencies`` (row with ``panels`` = the fine count and
        ``lid`` = "auto").
    route_dofs : sequence of str, optional
        ``dofs`` of the timed default-route call (default all; ``("Heave",)``
        times the strip-theory case).
    heave_only : bool
        Also time every (panels, lid) case for heave radiation alone (the
        symmetric class without diffraction: what strip theory of vertical
        motions solves), rows with ``dofs`` = "heave".

    Returns
    -------
    list of dict
        Keys ``panels``, ``lid``, ``lid_panels``, ``dofs`` ("all": heave,
        sway, roll and diffraction; "heave"; the default-route row: the
        ``route_dofs``), ``us_per_frequency`` (median),
        ``us_per_frequency_min``, ``setup_ms`` (panelling and
        frequency-independent parts), ``frequencies_per_second``.
    """
    sec = section if section is not None else Section.rectangle(20.0, 8.0, n=81, bilge_radius=2.0)
    K = np.linspace(0.05, 3.0, int(n_frequencies)) * 2.0 / sec.beam
    rows = []
    for n in panels:
        for with_lid in lid:
            t0 = time.perf_counter()
            pm = panelling(sec, n, lid=with_lid)
            setup = time.perf_counter() - t0
            args = _kernel_args(pm)
            for dofs, classes in (("all", CLASS_ALL), ("heave", CLASS_SYMMETRIC))[:2 if heave_only else 1]:
                _solve_all(K[:2], *args, False, classes)        # compile / load cache
                times = []
                for _ in range(int(repeat)):
                    t0 = time.perf_counter()
                    _solve_all(K, *args, False, classes)
                    times.append((time.perf_counter() - t0) / K.size)
                med = float(np.median(times)) * 1e6
                rows.append({"panels": int(pm.n_body), "lid": bool(with_lid), "lid_panels": int(pm.n_lid),
                             "dofs": dofs, "us_per_frequency": med,
                             "us_per_frequency_min": float(np.min(times)) * 1e6,
                             "setup_ms": setup * 1e3, "frequencies_per_second": 1e6 / med})
    if default_route:
        g = 9.81
        omega = np.sqrt(g * K)
        frank_radiation(sec, omega[:2], rho=1025.0, g=g, dofs=route_dofs)
        times = []
        for _ in range(max(1, int(repeat) // 2)):
            t0 = time.perf_counter()
            ds = frank_radiation(sec, omega, rho=1025.0, g=g, dofs=route_dofs)
            times.append((time.perf_counter() - t0) / K.size)
        med = float(np.median(times)) * 1e6
        rows.append({"panels": int(ds.attrs["panels"]), "lid": "auto", "lid_panels": int(ds.attrs["lid_panels"]),
                     "dofs": "all" if route_dofs is None else ",".join(d.lower() for d in route_dofs),
                     "us_per_frequency": med, "us_per_frequency_min": float(np.min(times)) * 1e6,
                     "setup_ms": float("nan"), "frequencies_per_second": 1e6 / med})
    return rows


def print_frank_benchmark(rows=None):
    """Print :func:`frank_benchmark` rows as a table (``sections.frank.print_benchmark``)."""
    rows = frank_benchmark() if rows is None else rows
    print("Frank close-fit (sections.frank): time per section-frequency, one core")
    print(f"{'panels/half':>11} {'lid':>5} {'lid panels':>10} {'dofs':>6} {'median us':>10} {'min us':>8} "
          f"{'setup ms':>9} {'freq/s':>9}")
    for r in rows:
        print(f"{r['panels']:>11d} {str(r['lid']):>5} {r['lid_panels']:>10d} {r.get('dofs', 'all'):>6} "
              f"{r['us_per_frequency']:>10.1f} "
              f"{r['us_per_frequency_min']:>8.1f} {r['setup_ms']:>9.2f} {r['frequencies_per_second']:>9.0f}")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m sections.bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5, help="repeats of every case (default 5)")
    parser.add_argument("--sections", type=int, default=20, help="sections per case (default 20)")
    parser.add_argument("--no-frank", action="store_true", help="skip the panel-method cases")
    args = parser.parse_args(argv)
    rows = run(args.repeats, args.sections, not args.no_frank)
    unit = reference_workload()
    print(f"sections benchmark — {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} logical cores, single-threaded kernels")
    print(f"work unit (sections.bench.WORKLOAD, best of {WORKLOAD['best_of']}): {unit * 1e3:.1f} ms "
          "in this interpreter")
    print(f"{'case':<48} {'median / (section, freq)':>24}  note")
    for case, seconds, note in rows:
        print(f"{case:<48} {seconds * 1e6:>20.1f} µs  {note}")


if __name__ == "__main__":
    main()
