"""Validation of stripcore: reference datasets with provenance, comparisons, and the report.

Each reference dataset lives in its own folder with a ``SOURCE.md``; each
comparison module returns a :class:`validation.common.Comparison` (curves, max
and rms deviation normalised by the reference peak, threshold, figure):

* :mod:`validation.sections2d` — 2-D routes vs Ursell, Vugts, SEAWAY and each other
* :mod:`validation.todd_hydrostatics` — Series 60 hydrostatics vs Todd (1963)
* :mod:`validation.dtmb5512` — DTMB 5512 tank tests (Irvine, Longo & Stern 2008)
* :mod:`validation.s175` — S175 vs a VERES run (code to code)
* :mod:`validation.pdstrip_series60` — Series 60 motions and loads vs PDStrip (code to code)
* :mod:`validation.box_closed_form` — box-shaped vessel vs a closed form (reported)
* :mod:`validation.capytaine_3d` — Wigley and Series 60 vs Capytaine (optional extra)
* :mod:`validation.modeltests` — the model-test data format, its loader and comparison

``python -m validation`` writes ``validation/report/index.md``. This package
imports ``sections`` and ``stripcore``; they never import it.
"""
from .common import Comparison, Curve  # noqa: F401  (re-exported)

__all__ = ["Comparison", "Curve"]
