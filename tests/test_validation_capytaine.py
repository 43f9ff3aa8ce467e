"""stripcore against the Capytaine 3-D panel code at zero speed (optional `validation` extra).

Source of truth: Capytaine (Ancellin & Dias 2019), a 3-D linear potential-flow
panel code, on a panel mesh of the same hull. Threshold (validation/README.md): Wigley hull, Fn 0, head
seas, heave and pitch within 10 % of the peak value for λ/L >= 0.8. The Series 60
Cb 0.70 against Capytaine and the bow and beam seas have no threshold: they are in
the validation report (``python -m validation``, ``capytaine_series60``), not tests.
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
