"""The shipped examples (examples/case.toml, examples/hull.csv) and the README's case-file documentation.

Sources of truth: README.md "Case files" and "Offsets CSV" (the format the examples follow), the provenance
header of examples/hull.csv (the embedded Series 60 Cb 0.70 parent of Todd 1963, as
stripcore.hulls.series60(0.70) builds it), and the API (stripcore.Hull.from_offsets, stripcore.rao): the
command line must give the same numbers as the same hull and run built through the API.
"""
import os
import subprocess
import sys

import numpy as np
import pytest

import stripcore
from stripcore import io
from stripcore.io import case as case_module

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = os.path.join(ROOT, "examples")


def test_example_case_runs_and_matches_the_api(tmp_path):
    """`stripcore rao examples/case.toml` in an empty directory exits 0, writes rao.nc and rao.png, and its
    RAOs equal those of the same hull, masses and run built through the API (to round-off)."""
    r = subprocess.run([sys.executable, "-m", "stripcore", "rao", os.path.join(EXAMPLES, "case.toml"), "-q"],
                       cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "rao.png", "rb") as fh:
        assert fh.read(8) == b"\x89PNG\r\n\x1a\n"
    ds = io.read(tmp_path / "rao.nc")
    hull = stripcore.Hull.from_offsets(os.path.join(EXAMPLES, "hull.csv"))
    hull = hull.with_mass(kg=6.5, pitch_gyradius=0.25 * hull.length)
    ref = stripcore.rao(hull, wavelength_over_length=np.linspace(0.5, 2.5, 9),
                        wave_direction=np.radians([120, 150, 180]), froude_number=[0.0, 0.2],
                        x=np.array([-0.25, 0.0, 0.25]) * hull.length, section_method="lewis", theory="ordinary",
                        end_terms=True, frequencies="auto", excitation="relative_motion")
    assert dict(ds.sizes) == dict(ref.sizes) == {"forward_speed": 2, "wave_direction": 3, "omega": 9, "x": 3}
    for v in ("heave", "pitch", "vertical_shear_force", "vertical_bending_moment"):
        scale = np.abs(ref[v].values).max()
        np.testing.assert_allclose(ds[v].values, ref[v].values, rtol=0, atol=1e-12 * scale, err_msg=v)
    assert ds.attrs["kg"] == pytest.approx(6.5) and ds.attrs["pitch_gyradius"] == pytest.approx(0.25 * hull.length)
    for v in ds.data_vars:
        assert np.all(np.isfinite(ds[v].values)), v


def test_example_hull_is_the_series60_parent():
    """examples/hull.csv is what its header says: the embedded Series 60 Cb 0.70 hull (volume, LCB, KB,
    waterplane, stations) to the 0.001 mm rounding of the file, with x converted from the AP."""
    csv_hull = stripcore.Hull.from_offsets(os.path.join(EXAMPLES, "hull.csv"))
    ref = stripcore.hulls.series60(0.70)
    assert csv_hull.n_stations == ref.n_stations == 25
    np.testing.assert_allclose(csv_hull.x, ref.x, atol=1e-6)
    assert csv_hull.length == ref.length == 121.92
    a, b = csv_hull.hydrostatics(), ref.hydrostatics()
    assert a.volume == pytest.approx(b.volume, rel=1e-6)
    assert a.waterplane_area == pytest.approx(b.waterplane_area, rel=1e-6)
    assert a.lcb == pytest.approx(b.lcb, abs=1e-5) and a.kb == pytest.approx(b.kb, abs=1e-5)
    assert a.block_coefficient == pytest.approx(0.696, abs=2e-3)       # Todd's parent: Cb 0.70 nominal


def test_example_case_file_passes_the_checks_and_uses_every_table():
    """The example case file is read by the strict reader and shows every table of the format."""
    c = case_module.read_case(os.path.join(EXAMPLES, "case.toml"))
    assert c.netcdf == "rao.nc" and c.plot == "rao.png" and c.run["section_method"] == "lewis"
    text = open(os.path.join(EXAMPLES, "case.toml")).read()
    for table in ("[hull]", "[mass]", "[run]", "[output]"):
        assert table in text


def test_readme_documents_every_case_key():
    """README.md documents the case-file format: every table and key the reader accepts appears in it."""
    readme = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    section = readme[readme.index("## Case files"):]
    for table, keys in case_module._KEYS.items():
        if table:
            assert f"[{table}]" in section, table
        for key in keys:
            is_table = table == "" and key in case_module._KEYS
            assert (f"[{key}]" if is_table else f"`{key}`") in section, (table, key)
    for word in ("aft", "forward", "comma", "baseline", "x_origin", "units"):
        assert word in readme, word
