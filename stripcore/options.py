"""The names and bounds of options shared by the API, the case files and the command line.

A leaf of the import graph (it imports nothing), so that the command-line parsers can offer the
choices and bounds without loading the numerical modules; the modules that apply the options
(:mod:`stripcore.hull.hull`, :mod:`stripcore.hull.readers`, :mod:`stripcore.strip.rao`) import them
from here and re-export them under the names they always had.
"""

#: Most stations a hull is resampled to: beyond, a station count is a slip (strip theory converges with a
#: few dozen stations, and every station costs a section solve per frequency).
MAX_STATIONS = 10_000

#: What ``detached=`` of :func:`stripcore.hull.readers.read_offsets_csv` accepts (``hull info --detached``).
DETACHED_CHOICES = ("error", "drop", "bridge")

#: How :func:`stripcore.rao` evaluates the section coefficients over the encounter frequencies.
FREQUENCY_MODES = ("auto", "exact", "table")

#: The built-in section methods (``sections.radiation.SOLVERS`` holds these and any registered later).
SECTION_METHODS = ("lewis", "conformal", "frank", "auto")

__all__ = ["MAX_STATIONS", "DETACHED_CHOICES", "FREQUENCY_MODES", "SECTION_METHODS"]
