"""Fast comparisons of the validation package, with thresholds.

Each test names its source of truth in its docstring; the report
(``python -m validation``) runs the same functions over more cases.
"""
import numpy as np

from validation import box_closed_form, pdstrip_series60, s175, sections2d, todd_hydrostatics


def test_semicircle_all_routes_within_half_percent_of_ursell():
    """Ursell (1949) semicircle heave file (validation/section2d_semicircle_ursell_vugts): a33* over
    Ka 0.05-2.5 and b33* to Ka 1 within 0.5 % of the peak, for lewis, conformal and frank."""
    c = sections2d.compare_semicircle_ursell()
    assert len(c.curves) == 6
    assert c.passed, c.summary()


def test_routes_agree_on_a_lewis_form():
    """Lewis form H0 1.6, sigma 0.92 (docs/theory.md §3.7 test vector): lewis and conformal within 0.5 % of Frank."""
    c = sections2d.compare_routes()
    assert c.passed, c.summary()


def test_conformal_vs_frank_on_series60_stations():
    """Todd's Series 60 Cb 0.70 stations 2, 5, 10, 15, 18: conformal within 0.5 % of Frank on the same offsets."""
    c = sections2d.compare_routes_series60()
    assert len(c.curves) == 10
    assert c.passed, c.summary()


def test_todd_hydrostatics():
    """Todd (1963) parent particulars (validation/series60_todd1963_offsets/SOURCE.md): Cb 0.70 parent Cb and Cp
    within 0.5 %, LCB within 0.2 % L; all five parents Cb, Cp within 1 %, LCB within 0.2 % L."""
    c = todd_hydrostatics.compare()
    i = list(c.curves[0].x).index(0.70)
    for cu in c.curves[:2]:
        assert abs(cu.computed[i] - 1) <= 5e-3, cu.label
    assert abs(c.curves[2].computed[i] - 1) <= 2e-3
    assert c.passed, c.summary()
    assert np.all(np.abs(c.curves[2].computed - 1) <= 2e-3)


def test_box_closed_form_at_zero_speed():
    """Closed form of Jensen et al. (2004/2008) (validation/box_closed_form.py): heave/zeta -> 1 and
    pitch/(k zeta) -> 1 in long head waves at Fn 0. stripcore (conformal) against it at Fn 0, head and
    bow-quartering (150 deg) seas, lambda/L 0.5-3: within 10 % of the closed form's peak. Source of the
    threshold: the measured deviations, 4.9 % heave and 7.8 % pitch in head seas, 7.3 % and 7.1 % at 150 deg,
    plus a margin of 2.2 points (ten times the 2e-3 of the peak by which later changes may move results); at
    Fn 0 the fore-aft symmetric box has no heave-pitch coupling, so the difference is the closed form's
    added-mass and damping models alone (at speed the comparison is reported only). In the longest waves
    (lambda/L 3) both approach the hydrostatic limit: |difference| <= 0.1 (measured 0.021)."""
    w = np.array([1e-3, 5e-3])
    hv, pv = box_closed_form.closed_form(w, length=100.0, beam=20.0, draft=5.0)
    k = w**2 / 9.81
    np.testing.assert_allclose(hv, 1.0, atol=1e-3)
    np.testing.assert_allclose(pv / k, 1.0, atol=1e-3)
    c = box_closed_form.compare(froude_numbers=(0.0,), headings_deg=(180.0, 150.0), section_method="conformal",
                                wavelength_over_length=np.linspace(0.5, 3.0, 11), threshold=0.10)
    assert len(c.curves) == 4 and set(c.threshold_on) == {cu.label for cu in c.curves}
    for cu in c.curves:
        assert cu.mask.sum() == 11, cu.label
        assert cu.max_deviation <= 0.10, f"{cu.label}: {cu.max_deviation:.1%}"
        i = np.argmax(cu.x)
        assert abs(cu.computed[i] - cu.reference[i]) < 0.1, cu.label
    assert c.passed, c.summary()


def test_pdstrip_series60_zero_speed_motions():
    """PDStrip run on the Series 60 Cb 0.70 (validation/series60_pdstrip_reference), head seas, Fn 0:
    heave/zeta and pitch/(k zeta) within 5 % of the PDStrip peak for lambda/L >= 0.4 (code to code at
    zero speed, where strip formulations differ only in their section solution)."""
    c = pdstrip_series60.compare_motions(speeds=(0.0,), section_method="conformal")
    for cu in c.curves:
        assert cu.max_deviation <= 0.05, f"{cu.label}: {cu.max_deviation:.1%}"


def test_pdstrip_series60_zero_speed_midship_vbm_about_waterline():
    """PDStrip midship VBM about the still waterline (vbm_wl = M_keel + T F_x, SOURCE.md), head seas, Fn 0:
    within 10 % of the PDStrip peak for lambda/L >= 0.4; the keel-axis values would differ by up to 28 %."""
    c = pdstrip_series60.compare_midship_loads(speeds=(0.0,), section_method="conformal")
    cu = c.curve("VBM Fn 0")
    assert cu.max_deviation <= 0.10, f"{cu.max_deviation:.1%}"


def test_s175_head_seas_zero_speed_vs_veres():
    """ShipX/VERES 4.02.3 S175 run (validation/s175_shipx_mss; VERES heading 0 = head seas), Fn 0, head seas:
    heave/zeta and pitch/(k zeta) within 5 % of the VERES peak for 0.4 <= lambda/L <= 3."""
    c = s175.compare(headings=(("head", 0.0),), speeds=(0.0,), section_method="conformal")
    assert len(c.curves) == 2
    for cu in c.curves:
        assert cu.max_deviation <= 0.05, f"{cu.label}: {cu.max_deviation:.1%}"


def test_s175_at_speed_modified_theory_vs_veres():
    """ShipX/VERES 4.02.3 S175 run at Fn 0.248 (validation/s175_shipx_mss), head and bow seas: VERES is an
    STF code and STF's coefficients are the modified (Tasai/Söding) form (docs/theory.md §5.8), so with
    theory='modified' heave/zeta and pitch/(k zeta) agree within 7 % of the VERES peak for
    0.4 <= lambda/L <= 3 (measured 3.3-5.8 %; the ordinary form is 10-11 % off in pitch; docs/theory.md §5.10
    reports about 2 % for an independent implementation with close-fit sections)."""
    c = s175.compare(headings=(("head", 0.0), ("bow", 30.0)), speeds=(0.248,), section_method="conformal",
                     theory="modified")
    assert len(c.curves) == 4
    for cu in c.curves:
        assert cu.max_deviation <= 0.07, f"{cu.label}: {cu.max_deviation:.1%}"


def test_s175_beam_seas_stf_excitation_vs_veres():
    """ShipX/VERES 4.02.3 S175 run, beam seas, Fn 0 and 0.248: with the STF excitation (exact
    Froude–Krylov + diffraction from the Frank potentials, docs/theory.md §5.8, as VERES computes it) heave/zeta
    is within 6 % of the VERES peak for 0.4 <= lambda/L <= 3 (measured 3.6 %, 3.0 %); the relative-motion
    excitation with the Smith factor is 22-23 % low at the beam-sea heave peak."""
    c = s175.compare(headings=(("beam", 90.0),), speeds=(0.0, 0.248), section_method="frank", theory="modified",
                     excitation="stf")
    heave = [cu for cu in c.curves if cu.label.startswith("heave")]
    assert len(heave) == 2
    for cu in heave:
        assert cu.max_deviation <= 0.06, f"{cu.label}: {cu.max_deviation:.1%}"
