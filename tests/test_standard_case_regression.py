"""The standard case against results frozen before the package layout of docs/design.md.

Truth: the files in ``tests/data/standard_case/`` were written by ``stripcore.io.write`` of the
code at commit 2717660 (``make_baseline.py`` there). A change of layout must not move the
results: heave, pitch, displacements, shear force and bending moment agree to 1e-9 of each
variable's peak on every explicit-option route. The STF excitation integrates the potentials of
the coefficient run's own Richardson pair, whose discretisation differs from the separate re-solve
it replaced by up to ~2e-3 of the peak (docs/theory.md §5.8): it is held to 3e-3. Reading the
files also checks that files of that writer stay readable by ``stripcore.io.read``.
"""
import importlib.util
from pathlib import Path

import numpy as np
import pytest

import stripcore

DATA = Path(__file__).parent / "data" / "standard_case"
_spec = importlib.util.spec_from_file_location("make_baseline", DATA / "make_baseline.py")
make_baseline = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(make_baseline)

VARIABLES = ["heave", "pitch", "vertical_displacement", "vertical_shear_force", "vertical_bending_moment"]
TOLERANCE = {"lewis": 1e-9, "conformal": 1e-9, "auto": 1e-9, "frank": 1e-9, "frank_stf": 3e-3}


@pytest.mark.parametrize("name", list(make_baseline.CASES))
def test_standard_case_unchanged(name):
    ref = stripcore.io.read(DATA / f"{name}.nc")
    ds = make_baseline.standard_case(**make_baseline.CASES[name])
    assert ds.attrs["section_method"] == ref.attrs["section_method"]
    for var in VARIABLES:
        peak = float(np.abs(ref[var]).max())
        err = float(np.abs(ds[var].values - ref[var].values).max()) / peak
        assert err <= TOLERANCE[name], f"{name}: {var} moved by {err:.3g} of its peak"
