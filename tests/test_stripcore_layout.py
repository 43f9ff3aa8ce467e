"""The flat module paths of stripcore keep working after the package layout.

Source of truth: the module list and the public names of ``stripcore`` at commit 8acfd77 (before the
package layout), taken with ``git ls-tree -r --name-only 8acfd77 stripcore`` and, per module, its
``__all__`` (or, without one, its public top-level functions, classes and constants). Every old path
``stripcore.<name>`` must import, be the very module object of its new home (so that monkeypatching the
old path patches the code that runs), and still provide each of those names.
"""
import importlib
import importlib.util
import subprocess
import sys

import pytest

import stripcore
import stripcore.errors

#: Old module path -> its public names at 8acfd77.
OLD_PUBLIC_NAMES = {
    "stripcore": ["__version__", "Hull", "Hydrostatics", "MassDistribution", "rao", "nondimensional", "hulls", "io",
                  "waves", "fukuda", "spectra", "response", "statistics", "slamming", "longterm", "HullInputError",
                  "OffsetsError", "MassError", "CaseError"],
    "stripcore.bench": ["main", "standard_case", "STANDARD", "available_method"],
    "stripcore.case": ["Case", "read_case", "read_weight_file"],
    "stripcore.cli": ["cmd_rao", "cmd_hull_info", "cmd_bench", "build_parser", "main", "EPILOG_RAO"],
    "stripcore.cli_spectral": ["add_stats_parser", "add_longterm_parser", "cmd_stats", "cmd_longterm",
                               "build_parser", "main"],
    "stripcore.coefficients": ["SectionCoefficients", "section_coefficients", "TABLE_TOLERANCE", "TABLE_POINTS",
                               "OMEGA_FLOOR"],
    "stripcore.errors": ["HullInputError", "OffsetsError", "MassError", "CaseError"],
    "stripcore.excitation": ["EXCITATIONS", "SectionalExcitation", "stf_excitation"],
    "stripcore.fukuda": ["StripModel", "THEORIES", "wave_factor", "operator", "system", "solve2", "loads",
                         "coefficients", "impedance", "run"],
    "stripcore.hull": ["Hull", "Hydrostatics", "WaterlineOffsets", "wrap_section_error", "DEFAULT_RHO", "DEFAULT_G"],
    "stripcore.hulls": ["series60", "wigley", "wigley_offsets", "kcs", "th1", "SERIES60_PARENTS", "SERIES60_LENGTH"],
    "stripcore.io": ["write", "read", "to_capytaine", "COMPLEX_DIM"],
    "stripcore.longterm": ["ScatterDiagram", "read_scatter", "write_scatter", "iacs_rec34", "dnv_worldwide",
                           "OperationalProfile", "longterm_exceedance", "longterm_level", "mean_upcrossing_rate",
                           "cycles_in", "weibull_fit", "weibull_fit_exceedance", "weibull_exceedance", "Gumbel",
                           "gumbel_lifetime_maximum", "short_term_moments", "long_term", "SECONDS_PER_YEAR",
                           "PROBABILITY_LEVELS"],
    "stripcore.mass": ["MassDistribution", "mass_distribution", "MASS_RTOL", "LCG_TOLERANCE", "GYRADIUS_TOLERANCE"],
    "stripcore.plot": ["plot_rao"],
    "stripcore.quadrature": ["trapezoid_weights", "integrate", "cut_integrals", "station_positions"],
    "stripcore.rao": ["rao", "nondimensional", "CONVENTIONS", "LOW_ENCOUNTER_THRESHOLD"],
    "stripcore.readers": ["read_offsets_csv", "read_series60_table", "read_hull", "write_offsets_csv"],
    "stripcore.response": ["response_spectrum", "response_spectra", "encounter_spectrum", "encounter_moments",
                           "encounter_remap_matrix", "encounter_edges", "encounter_frequency_deep", "short_crested",
                           "check_rao_dataset", "sorted_by_omega", "response_variables", "with_relative_velocity",
                           "NON_RESPONSES"],
    "stripcore.slamming": ["ochi_threshold_velocity", "emergence_probability", "slamming_probability",
                           "deck_wetness_probability", "events_per_hour", "slamming_statistics", "OCHI_COEFFICIENT"],
    "stripcore.spectra": ["SpectralInputError", "pierson_moskowitz", "bretschneider", "issc", "ittc", "jonswap",
                          "jonswap_normalisation", "period_ratio", "convert_period", "spectrum_values",
                          "wave_spectrum", "cosine_spreading", "cos2s_spreading", "spreading_density",
                          "spreading_weights", "directional_spreading", "directional_spectrum", "SIGMA_A", "SIGMA_B",
                          "PERIODS", "SPECTRUM_UNITS"],
    "stripcore.statistics": ["spectral_moments", "bandwidth", "significant_amplitude",
                             "significant_double_amplitude", "zero_upcrossing_period", "mean_period", "crest_period",
                             "peak_period", "upcrossing_rate", "rayleigh_exceedance", "maxima_exceedance",
                             "number_of_cycles", "most_probable_largest", "expected_largest",
                             "probability_of_exceeding_in", "short_term_statistics", "EULER_GAMMA"],
    "stripcore.waves": ["wavenumber", "encounter_frequency", "smith_factor", "breadth_factor", "wavelength",
                        "omega_from_wavelength", "froude_number", "speed_from_froude"],
    "stripcore.wavespectra_interop": ["have_wavespectra", "to_wavespectra", "from_wavespectra", "hs_wavespectra"],
}

#: Old module paths that are packages now (they export the old names themselves).
PACKAGES = {"stripcore", "stripcore.hull", "stripcore.io", "stripcore.cli"}

#: Old module path -> the module that holds its code now.
NEW_HOME = {
    "stripcore.bench": "stripcore.cli.bench", "stripcore.case": "stripcore.io.case",
    "stripcore.cli_spectral": "stripcore.cli.spectral", "stripcore.coefficients": "stripcore.strip.coefficients",
    "stripcore.errors": "stripcore.errors", "stripcore.excitation": "stripcore.strip.excitation",
    "stripcore.fukuda": "stripcore.strip.fukuda", "stripcore.hulls": "stripcore.hull.embedded",
    "stripcore.longterm": "stripcore.spectral.longterm", "stripcore.mass": "stripcore.hull.mass",
    "stripcore.plot": "stripcore.cli.plot", "stripcore.quadrature": "stripcore.hull.quadrature",
    "stripcore.rao": "stripcore.strip.rao", "stripcore.readers": "stripcore.hull.readers",
    "stripcore.response": "stripcore.spectral.response", "stripcore.slamming": "stripcore.spectral.slamming",
    "stripcore.spectra": "stripcore.spectral.spectra", "stripcore.statistics": "stripcore.spectral.statistics",
    "stripcore.waves": "stripcore.strip.waves", "stripcore.wavespectra_interop": "stripcore.spectral.wavespectra_interop",
}


def test_every_old_module_is_listed():
    """The table covers every module of 8acfd77 (``__main__`` is run, not imported: test_python_dash_m)."""
    assert set(OLD_PUBLIC_NAMES) == PACKAGES | set(NEW_HOME)
    assert len(OLD_PUBLIC_NAMES) == 24          # the 25 .py files of 8acfd77 less __main__


@pytest.mark.parametrize("old", sorted(OLD_PUBLIC_NAMES))
def test_old_path_imports_with_its_public_names(old):
    module = importlib.import_module(old)
    missing = [n for n in OLD_PUBLIC_NAMES[old] if not hasattr(module, n)]
    assert not missing, f"{old} lost {missing}"
    if old not in PACKAGES:
        assert module is importlib.import_module(NEW_HOME[old]), old
        assert sys.modules[old] is module


@pytest.mark.parametrize("old", sorted(set(NEW_HOME) - {"stripcore.errors"}))
def test_old_path_is_the_attribute_of_stripcore(old):
    """``stripcore.<name>`` without an import statement (except ``stripcore.rao``, the function)."""
    name = old.split(".", 1)[1]
    attr = getattr(stripcore, name)
    if name == "rao":
        assert callable(attr) and attr is sys.modules["stripcore.rao"].rao
    else:
        assert attr is sys.modules[old]


def test_monkeypatching_the_old_path_reaches_the_code(monkeypatch):
    """rao() looks ``run`` up in its own module; patching stripcore.rao.run (the old path, imported as a user
    does: ``import stripcore`` loads no module of it before first use) must reach it."""
    calls = []

    def fake_run(*args, **kwargs):
        calls.append(1)
        raise RuntimeError("patched")

    monkeypatch.setattr(importlib.import_module("stripcore.rao"), "run", fake_run)
    hull = stripcore.hulls.wigley("I", n_stations=11)
    with pytest.raises(RuntimeError, match="patched"):
        stripcore.rao(hull, omega=[1.0], section_method="lewis")
    assert calls == [1]


def test_hull_from_offsets_reads_files(tmp_path):
    h = stripcore.hulls.series60(0.7, n_stations=11)
    path = stripcore.readers.write_offsets_csv(h, tmp_path / "h.csv")
    assert stripcore.Hull.from_offsets(path).volume == pytest.approx(h.volume, rel=1e-12)
    case = tmp_path / "c.toml"
    case.write_text('[hull]\noffsets = "h.csv"\n')
    assert stripcore.Hull.from_offsets(case).volume == pytest.approx(h.volume, rel=1e-12)
    assert stripcore.io.load_hull(case).volume == pytest.approx(h.volume, rel=1e-12)


def test_rao_argument_errors_are_case_errors():
    hull = stripcore.hulls.wigley("I", n_stations=11)
    with pytest.raises(stripcore.errors.RaoInputError, match="wave_direction") as err:
        stripcore.rao(hull, omega=[1.0], wave_direction=180.0)
    assert isinstance(err.value, stripcore.CaseError) and isinstance(err.value, ValueError)


def test_spectral_input_error_has_one_class():
    assert stripcore.spectra.SpectralInputError is stripcore.errors.SpectralInputError


@pytest.mark.parametrize("module", ["stripcore", "stripcore.cli"])
def test_python_dash_m(module):
    r = subprocess.run([sys.executable, "-m", module, "--version"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.startswith("stripcore "), r.stderr
