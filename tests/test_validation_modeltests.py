"""Model-test data format: conversions, and the user drop-in folder picked up by the report.

Sources of truth: the definitions of the customary normalisations (heave/ζ,
pitch/(kζ) and pitch/(2πζ/L), Q/(ρgBLζ), M/(ρgBL²ζ); k = ω²/g, λ = 2πg/ω²,
ω_e = ω − ω²U cos μ/g) and the heading conventions (VERES 0° = head seas;
project/STF/Capytaine/PDStrip 180° = head seas) as stated in
validation/README.md; and, for the drop-in test, stripcore's own RAOs scaled by
a known factor (so the expected deviation is known exactly).
"""
import os

import numpy as np
import pytest

from validation import modeltests as mt
from validation import report

L, B, RHO, G = 121.92, 17.417, 1025.0, 9.81


def test_abscissa_round_trip_head_and_oblique_seas():
    """omega from lambda/L, omega sqrt(L/g) and omega_e sqrt(L/g) (head and bow seas at speed) and back."""
    w = np.array([0.4, 0.7, 1.1])
    U = 0.2 * np.sqrt(G * L)
    for mu in (np.pi, np.radians(135)):
        for kind in mt.ABSCISSAE:
            a = mt.abscissa_from_omega(kind, w, length=L, g=G, forward_speed=U, wave_direction=mu)
            back = [mt.omega_from_abscissa(kind, v, length=L, g=G, forward_speed=U, wave_direction=mu) for v in a]
            np.testing.assert_allclose(back, w, rtol=1e-12)
    assert mt.omega_from_abscissa("lambda_over_L", 1.0, length=L, g=G) == pytest.approx(np.sqrt(2 * np.pi * G / L))


def test_encounter_abscissa_in_following_seas_is_refused():
    """omega_e does not fix omega in following seas at speed: an error, not a guess."""
    with pytest.raises(mt.ModelTestFormatError, match="following"):
        mt.omega_from_abscissa("omega_e_sqrt_L_over_g", 1.0, length=L, g=G, forward_speed=5.0, wave_direction=0.0)


def test_heading_conventions():
    """VERES 0 deg = head = project 180 deg; VERES 90 = beam = 90; STF/Capytaine/PDStrip unchanged."""
    assert mt.heading_to_project(0.0, "veres") == pytest.approx(np.pi)
    assert mt.heading_to_project(30.0, "veres") == pytest.approx(np.radians(150))
    assert mt.heading_to_project(90.0, "veres") == pytest.approx(np.pi / 2)
    for c in ("stf", "capytaine", "pdstrip", "project"):
        assert mt.heading_to_project(180.0, c) == pytest.approx(np.pi)
    with pytest.raises(mt.ModelTestFormatError):
        mt.heading_to_project(0.0, "unknown")


def test_pitch_normalisations_agree(tmp_path):
    """pitch/(k zeta), pitch/(2 pi zeta/L), rad/m and deg/m rows of the same point give the same rad/m."""
    k = 2 * np.pi / (1.25 * L)
    theta = 0.8 * k                                          # rad/m
    p = tmp_path / "p.csv"
    p.write_text("quantity,heading_deg,froude_number,abscissa_kind,abscissa,amplitude,normalisation\n"
                 f"pitch,180,0,lambda_over_L,1.25,0.8,k_zeta\n"
                 f"pitch,180,0,lambda_over_L,1.25,{float(theta / (2 * np.pi / L))!r},2pi_zeta_over_L\n"
                 f"pitch,180,0,lambda_over_L,1.25,{float(theta)!r},rad_per_m\n"
                 f"pitch,180,0,lambda_over_L,1.25,{float(np.degrees(theta))!r},deg_per_m\n")
    d = mt.read_modeltest_csv(p, length=L, beam=B, rho=RHO, g=G)
    np.testing.assert_allclose(d.amplitude, theta, rtol=1e-12)


def test_bad_rows_name_file_and_row(tmp_path):
    """A normalisation that does not fit the quantity names the file and the row."""
    p = tmp_path / "bad.csv"
    p.write_text("quantity,heading_deg,froude_number,abscissa_kind,abscissa,amplitude,normalisation\n"
                 "heave,180,0,lambda_over_L,1.0,0.5,k_zeta\n")
    with pytest.raises(mt.ModelTestFormatError, match=r"bad.csv row 1"):
        mt.read_modeltest_csv(p, length=L, beam=B)


def _synthetic_folder(root, factor):
    """A user folder: case.toml + a CSV of stripcore's own values x factor, written in VERES headings,
    omega_e sqrt(L/g), pitch/(2 pi zeta/L), Q in N/m and M/(rho g B L^2 zeta)."""
    import stripcore

    folder = root / "my_s60_test"
    folder.mkdir()
    (folder / "case.toml").write_text(
        'title = "synthetic Series 60 test"\n[hull]\nembedded = "series60"\nblock_coefficient = 0.70\n'
        'n_stations = 21\n[mass]\nkg = 7.0\n[run]\nsection_method = "lewis"\n')
    from stripcore.case import read_case

    case = read_case(folder / "case.toml")
    h = case.hull
    lam = np.array([0.8, 1.0, 1.3, 1.8])
    rows = []
    for fn, mu_deg in ((0.0, 180.0), (0.2, 150.0)):
        ds = stripcore.rao(h, wavelength_over_length=lam, wave_direction=np.radians(mu_deg), froude_number=fn,
                           x=[0.0], section_method="lewis").isel(forward_speed=0, wave_direction=0)
        U = fn * np.sqrt(h.g * h.length)
        for i, w in enumerate(ds.omega.values):
            we = mt.abscissa_from_omega("omega_e_sqrt_L_over_g", w, length=h.length, g=h.g, forward_speed=U,
                                        wave_direction=np.radians(mu_deg))
            k = w**2 / h.g
            vals = {"heave": (abs(ds.heave.values[i]), "zeta"),
                    "pitch": (abs(ds.pitch.values[i]) / (2 * np.pi / h.length), "2pi_zeta_over_L"),
                    "vertical_shear_force": (abs(ds.vertical_shear_force.values[i, 0]), "N_per_m"),
                    "vertical_bending_moment": (abs(ds.vertical_bending_moment.values[i, 0])
                                                / (h.rho * h.g * h.beam * h.length**2), "rho_g_B_L2_zeta")}
            for q, (v, nm) in vals.items():
                rows.append(f"{q},{180 - mu_deg!r},veres,{fn!r},omega_e_sqrt_L_over_g,{float(we)!r},{float(factor * v)!r},,{nm},0.0,"
                            "synthetic")
            assert k > 0
    (folder / "tank.csv").write_text(
        "# title = synthetic\n# source = synthetic tank\nquantity,heading_deg,heading_convention,froude_number,"
        "abscissa_kind,abscissa,amplitude,phase_deg,normalisation,x_over_L,source\n" + "\n".join(rows) + "\n")
    return folder, h


def test_user_drop_in_folder_appears_in_report_and_round_trips(tmp_path):
    """Drop-in: the report finds the folder, and the deviation equals the known factor (1.05 -> 0.05/1.05);
    writing the data back in the customary normalisation and re-reading reproduces the numbers."""
    factor = 1.05
    folder, h = _synthetic_folder(tmp_path, factor)
    out = tmp_path / "report"
    path, comps, errors = report.run(out_dir=out, only=["modeltest_my_s60_test"], modeltest_roots=[tmp_path],
                                     progress=lambda s: None)
    assert not errors
    assert [c.name for c in comps] == ["modeltest_my_s60_test"]
    c = comps[0]
    assert len(c.curves) == 8                        # 4 quantities x 2 (Fn, heading) groups
    for cu in c.curves:
        np.testing.assert_allclose(cu.reference, factor * cu.computed, rtol=1e-6)
        assert cu.max_deviation == pytest.approx((factor - 1) / factor, rel=1e-6)
    text = open(path).read()
    assert "modeltest_my_s60_test" in text and "synthetic" in text
    assert os.path.isfile(out / "modeltest_my_s60_test.png")

    d1 = mt.read_modeltest_csv(folder / "tank.csv", length=h.length, beam=h.beam, rho=h.rho, g=h.g)
    back = tmp_path / "back.csv"
    mt.write_modeltest_csv(d1, back, abscissa_kind="lambda_over_L", heading_convention="project")
    d2 = mt.read_modeltest_csv(back, length=h.length, beam=h.beam, rho=h.rho, g=h.g)
    np.testing.assert_allclose(d2.amplitude, d1.amplitude, rtol=1e-12)
    np.testing.assert_allclose(d2.omega, d1.omega, rtol=1e-12)
    np.testing.assert_allclose(d2.wave_direction, d1.wave_direction, atol=1e-12)
    # the customary values written back: heave/zeta unchanged, pitch/(k zeta) = pitch/(2 pi zeta/L) * lambda/L
    raw = mt.read_modeltest_csv(folder / "tank.csv", length=h.length, beam=h.beam, rho=h.rho, g=h.g)
    lam = 2 * np.pi * h.g / raw.omega**2 / h.length
    pit = raw.quantity == "pitch"
    pitch_2pi = raw.amplitude[pit] / (2 * np.pi / h.length)
    np.testing.assert_allclose(d2.normalised()[pit], pitch_2pi * lam[pit], rtol=1e-12)
