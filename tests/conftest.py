"""Shared fixtures: paths to the reference data shipped in validation/."""
from pathlib import Path

import pytest

VALIDATION = Path(__file__).resolve().parents[1] / "validation"


@pytest.fixture(scope="session")
def validation_dir():
    return VALIDATION
