"""Shared pieces of the comparisons: the result object, deviation measures, data paths, plotting.

Every comparison function in :mod:`validation` returns a :class:`Comparison`:
its curves (our values against a reference at the reference's abscissae), the
maximum and rms deviation normalised by the peak of the reference, a threshold
(or ``None`` when the comparison is only reported), and a matplotlib figure
(Agg backend) whose legend names the data source.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

#: Folder of the reference datasets (this package's directory).
VALIDATION_DIR = Path(__file__).resolve().parent


def data_path(*parts) -> Path:
    """Path of a file of a reference dataset, ``validation/<dataset>/<file>``."""
    return VALIDATION_DIR.joinpath(*parts)


def read_csv(path, comments="#"):
    """Read a CSV with a header row (lines starting with ``comments`` skipped) into a dict of arrays.

    Numeric columns become float arrays, others string arrays.

    Parameters
    ----------
    path : path-like
    comments : str

    Returns
    -------
    dict of str -> ndarray
    """
    import csv

    with open(path, newline="") as fh:
        lines = [ln for ln in fh if ln.strip() and not ln.lstrip().startswith(comments)]
    rows = list(csv.reader(lines))
    head = [h.strip() for h in rows[0]]
    cols = {h: [r[i].strip() if i < len(r) else "" for r in rows[1:]] for i, h in enumerate(head)}
    out = {}
    for h, v in cols.items():
        try:
            out[h] = np.array([float(s) if s != "" else np.nan for s in v])
        except ValueError:
            out[h] = np.array(v, dtype=object)
    return out


@dataclass
class Curve:
    """One compared curve: our values and the reference at common abscissae.

    Attributes
    ----------
    label : str
        What the curve is (quantity, speed, heading).
    x : ndarray
        Abscissae (the reference's), e.g. λ/L.
    reference, computed : ndarray
        Reference and our values, same normalisation (e.g. heave/ζ).
    mask : ndarray of bool
        Points that enter the deviation figures (e.g. λ/L >= 0.8).
    """

    label: str
    x: np.ndarray
    reference: np.ndarray
    computed: np.ndarray
    mask: np.ndarray | None = None

    def __post_init__(self):
        self.x = np.asarray(self.x, float)
        self.reference = np.asarray(self.reference, float)
        self.computed = np.asarray(self.computed, float)
        if self.mask is None:
            self.mask = np.isfinite(self.reference)
        self.mask = np.asarray(self.mask, bool) & np.isfinite(self.reference) & np.isfinite(self.computed)

    @property
    def peak(self) -> float:
        """Peak of |reference| over all its points (the normalisation)."""
        r = np.abs(self.reference[np.isfinite(self.reference)])
        return float(r.max()) if r.size else np.nan

    @property
    def absolute_deviation(self) -> np.ndarray:
        """|computed − reference| at the masked points."""
        return np.abs(self.computed[self.mask] - self.reference[self.mask])

    @property
    def max_abs(self) -> float:
        """Largest absolute deviation (reference's units) over the masked points."""
        d = self.absolute_deviation
        return float(d.max()) if d.size else np.nan

    @property
    def max_deviation(self) -> float:
        """Largest |computed − reference| / peak(|reference|) over the masked points."""
        return self.max_abs / self.peak

    @property
    def rms_deviation(self) -> float:
        """rms of (computed − reference) / peak(|reference|) over the masked points."""
        d = self.absolute_deviation
        return float(np.sqrt(np.mean(d**2)) / self.peak) if d.size else np.nan


@dataclass
class Comparison:
    """Result of one comparison against one reference.

    Attributes
    ----------
    name : str
        Short identifier (file name of the PNG).
    title : str
    source : str
        The reference's provenance, as in the legend.
    curves : list of Curve
    threshold : float or None
        Pass limit of :attr:`max_deviation` (normalised), or of :attr:`max_abs`
        when ``absolute`` is true; None = reported only.
    absolute : bool
        Threshold on the absolute deviation (non-dimensional units) instead of the normalised one.
    domain : str
        Which points enter the deviation figures.
    threshold_on : tuple of str, optional
        Labels of the curves the threshold applies to (default all).
    notes : str
    figure : matplotlib.figure.Figure or None
    """

    name: str
    title: str
    source: str
    curves: list = field(default_factory=list)
    threshold: float | None = None
    absolute: bool = False
    domain: str = "all reference points"
    notes: str = ""
    figure: object = None
    threshold_on: tuple | None = None

    def _thresholded(self):
        if self.threshold_on is None:
            return self.curves
        return [c for c in self.curves if c.label in self.threshold_on]

    @property
    def thresholded_max(self) -> float:
        """The figure compared with the threshold: max normalised (or absolute) deviation over the
        thresholded curves (all curves unless ``threshold_on`` names a subset)."""
        v = [(c.max_abs if self.absolute else c.max_deviation) for c in self._thresholded() if c.mask.any()]
        return float(np.max(v)) if v else np.nan

    @property
    def max_deviation(self) -> float:
        """Largest normalised deviation over all curves."""
        v = [c.max_deviation for c in self.curves if c.mask.any()]
        return float(np.max(v)) if v else np.nan

    @property
    def max_abs(self) -> float:
        """Largest absolute deviation over all curves."""
        v = [c.max_abs for c in self.curves if c.mask.any()]
        return float(np.max(v)) if v else np.nan

    @property
    def rms_deviation(self) -> float:
        """rms of the normalised deviations over all points of all curves."""
        d = np.concatenate([c.absolute_deviation / c.peak for c in self.curves if c.mask.any()] or [np.array([])])
        return float(np.sqrt(np.mean(d**2))) if d.size else np.nan

    @property
    def passed(self) -> bool | None:
        """True/False against the threshold; None when there is no threshold."""
        if self.threshold is None:
            return None
        v = self.thresholded_max
        return bool(np.isfinite(v) and v <= self.threshold)

    def curve(self, label) -> Curve:
        """The curve with this label."""
        for c in self.curves:
            if c.label == label:
                return c
        raise KeyError(f"{self.name}: no curve {label!r}; have {[c.label for c in self.curves]}")

    def summary(self) -> str:
        """One line: name, max and rms deviation, threshold, pass/fail."""
        thr = "-" if self.threshold is None else (f"{self.threshold:g} abs" if self.absolute else f"{self.threshold:.1%}")
        res = {None: "reported", True: "pass", False: "FAIL"}[self.passed]
        return (f"{self.name}: max {self.max_deviation:.2%} (abs {self.max_abs:.3g}), rms {self.rms_deviation:.2%}, "
                f"threshold {thr}, {res}")

    def savefig(self, path) -> str:
        """Write the figure as PNG (atomically) and return the path."""
        path = os.fspath(path)
        tmp = path + ".tmp.png"
        self.figure.savefig(tmp, dpi=80)
        os.replace(tmp, path)
        return path


def curve_figure(curves, *, title, source, xlabel, ylabel, panels=None, ours="stripcore", ncols=None,
                 markers_for_reference=True, short=None):
    """Figure with reference (markers) and our values (lines), one panel per group.

    Parameters
    ----------
    curves : list of Curve
    title, source : str
        Figure title; ``source`` names the reference in the legend.
    xlabel, ylabel : str or list of str
    panels : list of list of int, optional
        Indices of ``curves`` per panel (default: one panel per curve).
    ours : str
        Legend label of our values.
    short : str, optional
        Short name of the reference for the legends (the full ``source`` is
        then written under the title).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if panels is None:
        panels = [[i] for i in range(len(curves))]
    n = len(panels)
    ncols = ncols or min(n, 3)
    nrows = int(np.ceil(n / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 3.2 * nrows), squeeze=False)
    ylabels = ylabel if isinstance(ylabel, (list, tuple)) else [ylabel] * n
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (ax, idx) in enumerate(zip(axes.flat, panels)):
        for j, i in enumerate(idx):
            c = curves[i]
            col = colors[j % len(colors)]
            o = np.argsort(c.x)
            sub = f" ({c.label.split()[0]})" if len(idx) > 1 else ""
            ax.plot(c.x[o], c.reference[o], "o" if markers_for_reference else "--", color=col, ms=4, mfc="none",
                    label=f"{short or source}{sub}")
            ax.plot(c.x[o], c.computed[o], "-", color=col, label=f"{ours}{sub}")
        if len(idx) == 1:
            ax.set_title(curves[idx[0]].label, fontsize=9)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabels[k])
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.suptitle(title if not short else f"{title}\nreference: {source}", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.97 if nrows > 2 else 0.93))
    return fig
