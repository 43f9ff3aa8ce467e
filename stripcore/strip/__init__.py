"""Strip theory: section coefficients, wave excitation and the heave-pitch motions and loads of a hull.

The pipeline of :func:`~stripcore.strip.rao.rao`: wave grid -> section
coefficients of every station -> wave excitation -> strip-theory solve
(motions, shear force, bending moment) -> the RAO Dataset.

Modules
-------
* :mod:`~stripcore.strip.waves` — incident-wave kinematics (wavenumber,
  encounter frequency, Smith and breadth factors, Froude number);
* :mod:`~stripcore.strip.coefficients` — sectional heave added mass and damping
  of every station over the encounter frequencies (:mod:`sections` routes);
* :mod:`~stripcore.strip.excitation` — Salvesen–Tuck–Faltinsen sectional
  Froude–Krylov and diffraction forces from the Frank potentials;
* :mod:`~stripcore.strip.fukuda` — Fukuda/Watanabe heave-pitch strip theory,
  ordinary and modified, with the loads along the hull;
* :mod:`~stripcore.strip.rao` — :func:`~stripcore.strip.rao.rao`, the
  orchestration, and :func:`~stripcore.strip.rao.nondimensional`.
"""
from . import coefficients, excitation, fukuda, waves
from .rao import nondimensional, rao

__all__ = ["rao", "nondimensional", "waves", "coefficients", "excitation", "fukuda"]
