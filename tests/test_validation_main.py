"""``python -m validation``'s verdict: which runs fail (validation/__main__.py docstring is the rule)."""
from types import SimpleNamespace

from validation.__main__ import KNOWN_DEVIATION_MARGIN, KNOWN_DEVIATIONS, verdict


def comparison(name, value, threshold=0.1, passed=None):
    """A stand-in for validation.common.Comparison with the fields verdict() reads."""
    if passed is None and threshold is not None:
        passed = value <= threshold
    return SimpleNamespace(name=name, thresholded_max=value, threshold=threshold, passed=passed, absolute=True)


def test_required_comparisons_fail_and_reported_ones_do_not():
    """A thresholded comparison beyond its threshold fails the run, one without a threshold never does,
    and a comparison that raised fails it."""
    failed, known = verdict([comparison("a", 0.05), comparison("b", 0.2), comparison("c", 9.0, None)],
                            [("d", "ValueError: x")])
    assert [f.split(":")[0] for f in failed] == ["b", "d"] and known == []


def test_a_known_deviation_fails_only_if_it_grows():
    """Within its recorded figure plus the margin a known deviation is listed, not failed; beyond it the
    run fails; one that now passes is said to pass."""
    name, k = next(iter(KNOWN_DEVIATIONS.items()))
    cases = {k.figure: "known deviation", k.figure + 2 * KNOWN_DEVIATION_MARGIN: "WORSE", 0.05: "now passes"}
    for value, status in cases.items():
        failed, known = verdict([comparison(name, value)], [])
        assert len(known) == 1 and status in known[0]
        assert bool(failed) == (status == "WORSE")
