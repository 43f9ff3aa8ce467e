"""stripcore against the Capytaine 3-D panel code at zero speed (optional `validation` extra).

Source of truth: Capytaine (Ancellin & Dias 2019), a 3-D linear potential-flow
panel code, on a panel mesh of the same hull. Issue 5: Wigley hull, Fn 0, head
seas, heave and pitch within 10 % of the peak value for λ/L >= 0.8; Series 60
Cb 0.70 and the bow and beam seas are reported.
"""
import pytest

from validation import capytaine_3d

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(not capytaine_3d.available(), reason="capytaine not installed (pip install .[validation])")]


def test_wigley_head_seas_within_10_percent_of_capytaine():
    """Capytaine on Wigley I (Journée 1992 definitions): head-sea heave and pitch within 10 % of its peak."""
    c = capytaine_3d.compare_wigley()
    for label in c.threshold_on:
        cu = c.curve(label)
        assert cu.mask.sum() >= 5
        assert cu.max_deviation <= 0.10, f"{label}: {cu.max_deviation:.1%}"
    assert c.passed


def test_series60_vs_capytaine_reported():
    """Capytaine on the Series 60 Cb 0.70: the comparison is produced for head, bow and beam seas (reported)."""
    c = capytaine_3d.compare_series60()
    assert c.threshold is None
    assert len(c.curves) == 6
    assert all(cu.mask.sum() >= 5 for cu in c.curves if not cu.label.startswith("pitch beam"))
