"""read_offsets_csv(detached=...) on the KCS offsets (stern boss and bulb below the waterline).

Source of truth: the rule of :func:`stripcore.readers.read_offsets_csv`: ``"drop"`` keeps only the part
of a station's contour above its last centreline point below the waterline, ``"bridge"`` joins the
parts by a thin neck, ``"error"`` refuses; both others name the stations in ``hull.notes``.
"""
from importlib import resources

import numpy as np
import pytest

import stripcore
from stripcore.errors import OffsetsError
from stripcore.readers import read_offsets_csv


@pytest.fixture(scope="module")
def kcs_csv():
    with resources.as_file(resources.files("stripcore").joinpath("data", "kcs", "kcs_offsets_body_plan.csv")) as p:
        yield p


def read(path, detached):
    return read_offsets_csv(path, length=stripcore.hulls.KCS_LENGTH, draft=stripcore.hulls.KCS_DRAFT,
                            x_origin="AP", detached=detached)


def test_drop_keeps_the_part_above_the_detached_one(kcs_csv):
    drop, bridge = read(kcs_csv, "drop"), read(kcs_csv, "bridge")
    note = [n for n in drop.notes if "detached" in n]
    assert note and "dropped" in note[0]
    assert np.all(drop.area <= bridge.area * (1 + 1e-12))
    assert np.any(drop.area < bridge.area * (1 - 1e-6))


def test_error_refuses_a_detached_contour(kcs_csv):
    with pytest.raises(OffsetsError):
        read(kcs_csv, "error")


def test_unknown_detached_option(kcs_csv):
    with pytest.raises(ValueError, match="detached"):
        read(kcs_csv, "glue")
