"""Write the standard-case results of the current code to ``tests/data/standard_case/*.nc``.

The files are the frozen reference of ``tests/test_standard_case_regression.py``: they were
written with ``stripcore.io.write`` by the code of commit 2717660 (before the package layout of
``docs/design.md``), so the test also checks that files of that writer stay readable.
Re-running this script overwrites the reference: do it only on purpose.

    python tests/data/standard_case/make_baseline.py
"""
from pathlib import Path

import numpy as np

import stripcore

HERE = Path(__file__).parent

#: name -> rao() options of each frozen configuration
CASES = {
    "lewis": dict(section_method="lewis"),
    "conformal": dict(section_method="conformal"),
    "auto": dict(section_method="auto"),
    "frank": dict(section_method="frank", section_options={"lid": True}),
    "frank_stf": dict(section_method="frank", section_options={"lid": True}, theory="modified", excitation="stf"),
}


def standard_case(**options):
    """The standard case: Series 60 Cb 0.70, 21 stations, 30 λ/L, 7 headings, 3 speeds, 21 cuts."""
    hull = stripcore.hulls.series60(0.70, n_stations=21)
    cuts = np.linspace(hull.x[0], hull.x[-1], 21)
    base = dict(theory="ordinary", excitation="relative_motion", end_terms=True)
    base.update(options)
    return stripcore.rao(hull, wavelength_over_length=np.linspace(0.3, 3.0, 30),
                         wave_direction=np.radians(np.arange(90, 181, 15)), froude_number=[0.0, 0.15, 0.25],
                         x=cuts, **base)


if __name__ == "__main__":
    for name, opts in CASES.items():
        ds = standard_case(**opts)
        keep = ["heave", "pitch", "vertical_displacement", "vertical_shear_force", "vertical_bending_moment"]
        stripcore.io.write(ds[keep].assign_attrs(ds.attrs), HERE / f"{name}.nc")
        print(name, ds.attrs["section_method"], float(abs(ds.heave).max()))
