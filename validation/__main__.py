"""``python -m validation``: run the comparisons, write the report, exit 0 when every required comparison passes.

The report (``index.md`` and one PNG per comparison, :mod:`validation.report`) goes to
``validation/output/`` by default, a git-ignored folder, so that a run leaves the working tree clean;
``--out validation/report`` refreshes the committed snapshot. Options: ``--fast``, ``--only``,
``--modeltests``, ``--list``.

A comparison is *required* when it has a threshold (``Comparison.passed`` is True or False); those without
one are reported only. The comparisons in :data:`KNOWN_DEVIATIONS` miss their threshold for a reason that
has been investigated and is documented: they are listed as known deviations with their figures (in the
report's last section and on standard output) and do not fail the run, as long as the tested figure stays
within :data:`KNOWN_DEVIATION_MARGIN` of the figure recorded here. A known deviation that grows beyond it
fails the run like any other required comparison; one that now passes is said to pass.

Exit status: 0 when every required comparison passes (or is a known deviation within its recorded figure)
and none raised; 1 otherwise; 2 for a usage error.
"""
from __future__ import annotations

import argparse
import os
import sys
from dataclasses import dataclass

from .common import VALIDATION_DIR


@dataclass(frozen=True)
class KnownDeviation:
    """A thresholded comparison that misses its threshold for a documented reason.

    Attributes
    ----------
    figure : float
        The tested figure (``Comparison.thresholded_max``) recorded when the deviation was investigated.
    where : str
        The point that misses the threshold.
    why : str
        Where the investigation is recorded.
    """

    figure: float
    where: str
    why: str


KNOWN_DEVIATIONS = {
    "dtmb5512": KnownDeviation(
        0.116, "heave at Fn 0.28, lambda/L 0.846: 0.240 against 0.356 measured (ordinary strip theory)",
        "validation/dtmb5512.py docstring; python -m validation.dtmb5512_sensitivity; the strict xfail of "
        "tests/test_validation_dtmb5512.py"),
    "dtmb5512_modified": KnownDeviation(
        0.111, "heave at Fn 0.28, lambda/L 0.846 (modified strip theory)",
        "as dtmb5512; the STF run (dtmb5512_stf, 0.0996) passes"),
}
"""Comparisons allowed to miss their threshold, by name."""

KNOWN_DEVIATION_MARGIN = 0.005
"""How far (in the comparison's tested units) a known deviation may exceed its recorded figure."""

DEFAULT_OUT = os.path.join(VALIDATION_DIR, "output")
"""The default output folder (git-ignored); ``validation/report`` is the committed snapshot."""


def _fmt(c):
    if c.thresholded_max != c.thresholded_max:
        return "—"
    return f"{c.thresholded_max:.3g}" if c.absolute else f"{c.thresholded_max:.2%}"


def _fmt_thr(c):
    return f"{c.threshold:g} (abs)" if c.absolute else f"{c.threshold:.1%}"


def verdict(comparisons, errors):
    """The outcome of a run: which required comparisons fail and what the known deviations are.

    Parameters
    ----------
    comparisons : list of Comparison
    errors : list of (name, message)
        Comparisons that raised.

    Returns
    -------
    failed : list of str
        Lines naming each required comparison that fails (a known deviation beyond its recorded figure
        included) and each comparison that raised.
    known : list of str
        One line per known deviation that was run: its tested figure, threshold, recorded figure and status.
    """
    failed, known = [], []
    for c in comparisons:
        k = KNOWN_DEVIATIONS.get(c.name)
        if k is None:
            if c.passed is False:
                failed.append(f"{c.name}: {_fmt(c)} beyond the threshold {_fmt_thr(c)}")
            continue
        if c.passed is None:
            known.append(f"{c.name}: reported only (no threshold); recorded {k.figure:g}")
            continue
        if c.passed:
            status = "now passes"
        elif c.thresholded_max <= k.figure + KNOWN_DEVIATION_MARGIN:
            status = "known deviation"
        else:
            status = f"WORSE than the recorded {k.figure:g}"
            failed.append(f"{c.name}: {_fmt(c)} beyond the threshold {_fmt_thr(c)} and the recorded {k.figure:g}")
        known.append(f"{c.name}: {status}: tested {_fmt(c)}, threshold {_fmt_thr(c)}, recorded {k.figure:g} "
                     f"({k.where}; {k.why})")
    failed += [f"{name}: ERROR {msg}" for name, msg in errors]
    return failed, known


def append_known_deviations(path, known):
    """Add the section "Known deviations" (one bullet per line of ``known``) to the report ``index.md``."""
    lines = ["", '<a id="known-deviations"></a>', "## Known deviations", "",
             "Required comparisons that miss their threshold for an investigated, documented reason "
             "(`validation/__main__.py`, `KNOWN_DEVIATIONS`); they fail the run only if the tested figure "
             f"grows beyond the recorded one by more than {KNOWN_DEVIATION_MARGIN:g}.", ""]
    lines += [f"* {k}" for k in known] if known else ["* none run"]
    tmp = path + ".tmp"
    with open(path) as fh:
        text = fh.read()
    rows = []
    for row in text.split("\n"):  # the summary row of a known deviation within its figure says so
        name = row[3:].split("]", 1)[0] if row.startswith("| [") else None
        if name in KNOWN_DEVIATIONS and row.endswith("| **FAIL** |") and \
                any(k.startswith(f"{name}: known deviation:") for k in known):
            row = row[: -len("**FAIL** |")] + "known deviation ([below](#known-deviations)) |"
        rows.append(row)
    text = "\n".join(rows)
    with open(tmp, "w") as fh:
        fh.write(text.rstrip("\n") + "\n" + "\n".join(lines) + "\n")
    os.replace(tmp, path)


def main(argv=None):
    """Command line: ``python -m validation [--out DIR] [--fast] [--only NAME ...] [--modeltests DIR ...]``."""
    from . import report

    p = argparse.ArgumentParser(prog="python -m validation", description=__doc__.splitlines()[0].strip("`"))
    p.add_argument("--out", default=DEFAULT_OUT,
                   help="output folder (default validation/output, git-ignored; validation/report is the "
                        "committed report)")
    p.add_argument("--fast", action="store_true", help="skip the slow comparisons")
    p.add_argument("--only", nargs="+", help="run only these comparisons")
    p.add_argument("--modeltests", nargs="+", default=[], help="folders with model-test data (case.toml + CSV)")
    p.add_argument("--list", action="store_true", help="list the comparisons and exit")
    a = p.parse_args(argv)
    if a.list:
        for n, _ in report.registry(fast=a.fast):
            print(n + ("  (known deviation)" if n in KNOWN_DEVIATIONS else ""))
        return 0
    path, comps, errors = report.run(out_dir=a.out, fast=a.fast, only=a.only, modeltest_roots=a.modeltests)
    failed, known = verdict(comps, errors)
    append_known_deviations(path, known)
    print(f"wrote {path}")
    if known:
        print("known deviations:")
        for k in known:
            print(f"  {k}")
    if failed:
        print("FAILED: " + "; ".join(failed))
        return 1
    n_req = sum(c.passed is not None for c in comps)
    print(f"every required comparison passes ({n_req} with a threshold, {len(known)} known deviation(s) listed)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
