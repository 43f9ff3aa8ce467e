"""Series 60 parents: stripcore hydrostatics against Todd's (1963) particulars.

Reference: F.H. Todd, "Series 60 — Methodical experiments with models of
single-screw merchant ships", DTMB Report 1712 (1963); the nominal Cb, Cp and
LCB of the five parents as listed in ``series60_todd1963_offsets/SOURCE.md``
(Cb 0.70 passes the internal checks; the nominal values of the other parents are
"from memory of the standard table — verify").

Thresholds (validation/README.md): Cb and Cp within 0.5 %, LCB within 0.2 % L for the Cb 0.70
parent; the other parents are held to 1 % on Cb and Cp (their nominal values are
less certain) and 0.2 % L on LCB.
"""
from __future__ import annotations

import numpy as np

from .common import Comparison, Curve, plt

SOURCE = "Todd (1963) DTMB 1712 parent particulars"
#: Cb -> (Cp, LCB % L, + forward)
TODD = {0.60: (0.614, -1.5), 0.65: (0.661, -0.5), 0.70: (0.710, 0.5), 0.75: (0.758, 1.5), 0.80: (0.805, 2.5)}


def compare(*, n_stations=41):
    """Cb, Cp (relative deviation) and LCB (deviation in fractions of L) per parent.

    Each :class:`Curve` holds one quantity over the five parents; the
    normalisation makes ``max_deviation`` the relative error for Cb and Cp
    (reference peak replaced per point: the curves store ratios) and the
    deviation in L for LCB.

    Returns
    -------
    Comparison
        Curves ``"Cb"``, ``"Cp"`` (values ours/Todd, reference 1) and ``"LCB/L"``
        (reference 1 + LCB/L, so the deviation is in fractions of L). Threshold
        5e-3 on the largest deviation for the Cb 0.70 parent is checked by the
        tests; the comparison's threshold is the 1 % of the other parents.
    """
    import stripcore

    cbs = sorted(TODD)
    ours = {"Cb": [], "Cp": [], "LCB": []}
    for cb in cbs:
        hs = stripcore.hulls.series60(cb, n_stations=n_stations).hydrostatics()
        ours["Cb"].append(hs.block_coefficient / cb)
        ours["Cp"].append(hs.prismatic_coefficient / TODD[cb][0])
        ours["LCB"].append(1.0 + hs.lcb / hs.length - TODD[cb][1] / 100.0)
    x = np.array(cbs)
    one = np.ones_like(x)
    curves = [Curve("Cb ours/Todd", x, one, ours["Cb"]), Curve("Cp ours/Todd", x, one, ours["Cp"]),
              Curve("1 + (LCB ours - LCB Todd)/L", x, one, ours["LCB"])]
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for c, mk in zip(curves, "osd"):
        ax.plot(x, (c.computed - 1) * 100, mk + "-", label=f"stripcore − Todd: {c.label.split()[0]}")
    ax.axhspan(-0.5, 0.5, color="0.9", label="±0.5 % (Cb, Cp of Cb 0.70) ")
    ax.axhline(0.2, color="0.5", ls=":", label="±0.2 % L (LCB)")
    ax.axhline(-0.2, color="0.5", ls=":")
    ax.set_xlabel("parent Cb (Todd)")
    ax.set_ylabel("deviation [% or % L]")
    ax.set_title(f"Series 60 hydrostatics ({n_stations} stations) vs {SOURCE}", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return Comparison("todd_hydrostatics", "Series 60 parent hydrostatics vs Todd (1963)", SOURCE, curves,
                      threshold=0.01, domain="five parents, Cb 0.60-0.80",
                      notes="Cb and Cp as ratios ours/Todd; LCB as 1 + ΔLCB/L (deviation in fractions of L)",
                      figure=fig)
