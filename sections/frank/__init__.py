"""Frank close-fit pulsating-source panel method, with irregular-frequency removal.

docs/theory.md §4.3–4.8, A.2. The starboard half-contour is cut into straight
panels of constant source strength :math:`\\gamma_j`; the port half follows by
symmetry (mirror panels, §4.5), so that the symmetric class (heave, the even
part of diffraction) and the antisymmetric class (sway, roll, the odd part)
are two independent systems of the half size:

.. math::
    \\tfrac12\\gamma_i+\\frac1{2\\pi}\\sum_j\\gamma_j\\,\\partial_{n_i}\\!\\int_{S_j\\pm S_{j'}}\\!G\\,dl'
    =V_n(p_i),\\qquad
    \\Phi(p_i)=\\frac1{2\\pi}\\sum_j\\gamma_j\\int_{S_j\\pm S_{j'}}\\!G\\,dl',

collocated at the panel midpoints, with the closed-form panel integrals of
:mod:`sections.green`.

**Irregular frequencies** (§4.8) are removed, by default, with an interior
lid: source panels on the interior waterline :math:`z=0,\\ |y|<y_w` with the
rows :math:`\\gamma_i-K\\sum_jP_{ij}\\gamma_j=0` (zero vertical velocity just
below the lid). The lid panel at the waterline corner is no wider than the
adjacent body panel and the lid panels grow geometrically (ratio 2)
toward the centreline, up to four times the mean body panel length (about
:math:`N/4` lid panels; the coefficients change by < 1e-4, and the minimum
singular values by < 10 %, between this and a lid three times as fine). ``lid=False``
switches the lid off (for study; results are then wrong near the interior
eigenfrequencies, and the output flags frequencies within 2 % of the
rectangle estimate of the first ones).

**Panelling** (:mod:`sections.frank.panels`): the nodes follow an
N-independent arc-length density clustered toward the waterline, the bilge
and the corners, with every corner a node, on a PCHIP interpolant of smooth
offsets or on the offset polygon.

**Accuracy and the automatic panel count** (:mod:`sections.frank.accuracy`).
The default result is the Richardson extrapolation :math:`f=2f_{2N}-f_N` of two
panellings of the same section, whose error is :math:`O(1/N^2)`.
``panels="auto"`` (default) picks :math:`N` from a three-level pilot
(:math:`N=12, 24, 48` at up to three probe frequencies of the request): the
smallest count whose estimated error of added mass and damping (each relative
to itself, floored at 1e-3 of :math:`|a-ib/\\omega|`) of the requested dofs is
below ``tolerance`` (default 2e-3, the same for heave, sway, roll and
sway–roll), clamped to [16, 96] (:func:`choose_panel_count`; the estimate is
recorded in the attribute ``error_estimate``). ``dofs=("Heave",)`` solves only
the symmetric class and sizes :math:`N` on heave alone. ``panels=<int>`` fixes
:math:`N`, ``richardson=False`` returns the plain :math:`f_N` (one solve, about
1-2 % error at N = 24). Measured at the default on the test cases: the
semicircle within 0.18 % of docs/theory.md §3.7 (N = 22/44 for KR <= 2); the
Lewis test vector with N = 40/80, heave and sway within 0.13 %, roll within
0.25 %, roll damping within 1e-4 absolute; twenty random Lewis forms against
:mod:`sections.multipole` within 0.27 % on every entry.

**Solution** (:mod:`sections.frank._kernel`, :mod:`sections.frank._linalg`,
:mod:`sections.frank.solution`): everything that does not depend on the
frequency is computed once per panelling; per frequency one tabulated
:math:`g(u)` per (field point, node) pair, the assembly of the real parts of the
panel integrals and, per symmetry class requested, one real LU solve with
Sherman–Morrison: the imaginary parts of the system and potential matrices are
exactly rank one (the wave term of :math:`G` is separable, docs/theory.md §4.1).
:math:`A` is singular at isolated wave numbers, so the residual of
:math:`Mx=r` is checked (relative 1e-12); on failure the shifted split
:math:`(A+uv^T)+(i-1)uv^T` and finally the complex LU are used
(``FrankSolution.solve_path``). Heave only assembles and solves the symmetric
class alone. ``python -m sections.bench`` times the kernel
(:func:`sections.bench.frank_benchmark`).

**Entry points** (:mod:`sections.frank.route`): :func:`solve_frank` (the
arrays, a :class:`sections.solution.SectionSolution`), :func:`frank_radiation`
(``sections.radiation(..., method="frank")``), :func:`frank_coefficients`,
:func:`wave_excitation`, :func:`radiation_potentials`.

References: Frank, W. (1967) Oscillation of cylinders in or below the free
surface of deep fluids, NSRDC Rep. 2375. Journée & Massie, *Offshore
Hydromechanics* §7.3.4. Irregular frequencies: John (1950); lid methods as in
Capytaine/WAMIT.
"""
from __future__ import annotations

from ..dataset import DOFS
from ..errors import FrankInputError, FrankSolveError
from ._kernel import CLASS_ALL, CLASS_ANTISYMMETRIC, CLASS_DIFFRACTION, CLASS_SYMMETRIC
from ._linalg import SMALL_LU
from .accuracy import (DEFAULT_TOLERANCE, MAX_PANELS, MIN_PANELS, PART_FLOOR, PILOT_PANELS,
                       ROLL_TOLERANCE_FACTOR, choose_panel_count)
from .panels import LID_GROWTH, Panelling, panelling
from .route import (frank_coefficients, frank_radiation, irregular_wavenumbers, near_irregular_frequency,
                    radiation_potentials, solve_frank, wave_excitation)
from .solution import ContourPotentials, FrankSolution, solve_panelling

# names that were importable from sections.frank as a single module (public names are a contract)
from ..dataset import radiation_dataset, select_dofs  # noqa: E402,F401
from ..errors import InvalidSectionError  # noqa: E402,F401
from ..geometry import Section  # noqa: E402,F401
from ..green import TABLE_LOG_RANGE, TWO_PI, fast_table, g_fast, g_table_row  # noqa: E402,F401
from ..radiation import register, validate_omega  # noqa: E402,F401

#: Names provided by :mod:`sections.bench` (looked up on first access: bench imports this package).
_BENCH_NAMES = {"benchmark": "frank_benchmark", "print_benchmark": "print_frank_benchmark"}


def __getattr__(name):
    """``sections.frank.benchmark`` and ``print_benchmark``: :func:`sections.bench.frank_benchmark` and
    :func:`sections.bench.print_frank_benchmark` (the one import of this package that points back at
    a module importing it)."""
    if name in _BENCH_NAMES:
        from .. import bench

        return getattr(bench, _BENCH_NAMES[name])
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = ["frank_radiation", "frank_coefficients", "solve_frank", "wave_excitation", "radiation_potentials",
           "ContourPotentials", "panelling", "Panelling",
           "solve_panelling", "FrankSolution", "choose_panel_count", "irregular_wavenumbers",
           "near_irregular_frequency", "benchmark", "print_benchmark", "FrankInputError", "FrankSolveError",
           "DEFAULT_TOLERANCE", "CLASS_SYMMETRIC", "CLASS_ANTISYMMETRIC", "CLASS_DIFFRACTION", "CLASS_ALL"]
