"""Benchmark of the section routes: ``python -m sections.bench``.

Prints the median wall time per (section, frequency) of the standard cases:

* **Lewis heave** — 20 Lewis forms spanning a Series-60-like hull
  (:math:`0.5\\le H_0\\le 2.5`, :math:`0.6\\le\\sigma\\le0.98`), 30
  frequencies with :math:`\\omega^2 y_w/g` from 0.05 to 2.5, heave only, at
  the default tolerance — the work strip theory of vertical motions needs.
* **10-term conformal heave+sway+roll** — the same sections, each fitted with a
  10-term close-fit map (fit time reported separately, it is paid once per
  section), all three modes.
* **Frank** — :func:`sections.frank.benchmark`: the per-frequency kernel at 24
  and 48 panels per half-section, with and without the lid (radiation in
  heave, sway, roll and beam-sea diffraction, one panelling; and heave
  alone, the strip-theory case), the batched throughput, and the default
  route (automatic panel count with the Richardson pair) on a rounded
  rectangle.

Each figure is the median over sections and repeats of (batch time / number
of frequencies), after one warm-up call that compiles the numba kernels.
Benchmarks are not tests: nothing here asserts a time.
"""
from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

from . import conformal, multipole
from .errors import InvalidSectionError
from .lewis import admissible_range, lewis_map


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
        try:
            from . import frank
        except ImportError:  # the panel route is optional here
            frank = None
        if frank is not None:
            for row in frank.benchmark(repeat=repeats):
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


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m sections.bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5, help="repeats of every case (default 5)")
    parser.add_argument("--sections", type=int, default=20, help="sections per case (default 20)")
    parser.add_argument("--no-frank", action="store_true", help="skip the panel-method cases")
    args = parser.parse_args(argv)
    rows = run(args.repeats, args.sections, not args.no_frank)
    print(f"sections benchmark — {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} logical cores, single-threaded kernels")
    print(f"{'case':<48} {'median / (section, freq)':>24}  note")
    for case, seconds, note in rows:
        print(f"{case:<48} {seconds * 1e6:>20.1f} µs  {note}")


if __name__ == "__main__":
    main()
