"""The notebooks execute end to end (nbclient), so they never rot.

Source of truth: each notebook's own assertions (conformal within 1 % of Frank on
the Series 60 stations; load closure of the RAO run; netCDF round trip).
"""
from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
nbclient = pytest.importorskip("nbclient")
nbformat = pytest.importorskip("nbformat")


@pytest.mark.parametrize("name", ["01_section_coefficients.ipynb", "02_series60_raos.ipynb"])
def test_notebook_executes(name):
    """Run every cell; any exception or failed assertion in a cell fails the test."""
    nb = nbformat.read(NOTEBOOKS / name, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": str(NOTEBOOKS)}})
    client.execute()
    assert any(c.get("outputs") for c in nb.cells if c.cell_type == "code")
