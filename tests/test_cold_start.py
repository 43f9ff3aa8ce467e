"""Cold start: what ``import stripcore``, ``import sections`` and ``stripcore --help`` load, and that the
lazily loaded public names still resolve.

Each check runs in a fresh interpreter (a subprocess), because the test process itself has imported
everything already. The truth is the rule of docs/design.md (Numerics, imports): the package imports load
no xarray, pandas, matplotlib, netCDF4, scipy or numba, the routes of :mod:`sections` and their kernels come
with the first solve, and no kernel is compiled at import (numba's own compile events are counted).
"""
import json
import os
import subprocess
import sys
import tempfile

import pytest

import sections
import stripcore

HEAVY = ("xarray", "pandas", "matplotlib", "netCDF4", "scipy", "numba")


def _run(code, **env):
    """Run ``code`` in a fresh interpreter; its last line of standard output, parsed as JSON."""
    full_env = dict(os.environ, **env)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=full_env, timeout=300,
                         check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


_LOADED = "import json, sys; print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in {}))); "


@pytest.mark.parametrize("package", ["stripcore", "sections"])
def test_package_import_loads_no_heavy_dependency(package):
    """``import stripcore`` / ``import sections`` load none of xarray, pandas, matplotlib, netCDF4, scipy,
    numba (checked in ``sys.modules`` of a fresh interpreter)."""
    loaded = _run(f"import {package}; " + _LOADED.format(set(HEAVY)))
    assert loaded == [], f"import {package} loaded {loaded}"


def test_help_loads_no_plotting_spectral_or_netcdf_library():
    """``stripcore --help`` loads none of matplotlib, netCDF4, xarray, numba, scipy, the section routes, the
    strip theory or the spectral package: the parsers need only the option names (stripcore.options)."""
    code = ("import sys, runpy; sys.argv = ['stripcore', '--help']\n"
            "import io, contextlib\n"
            "buf = io.StringIO()\n"
            "with contextlib.redirect_stdout(buf):\n"
            "    try:\n"
            "        from stripcore.cli import main; main(['--help'])\n"
            "    except SystemExit as e:\n"
            "        code = e.code\n"
            "import json\n"
            "print(json.dumps({'code': code, 'usage': buf.getvalue().startswith('usage: stripcore'),\n"
            "                  'loaded': sorted(m for m in sys.modules if m.split('.')[0] in {'matplotlib', 'netCDF4',\n"
            "                                   'xarray', 'numba', 'scipy'} or m.startswith('stripcore.spectral')\n"
            "                                   or m in ('sections.radiation', 'stripcore.strip.rao'))}))")
    got = _run(code)
    assert got["code"] == 0 and got["usage"]
    assert got["loaded"] == [], f"stripcore --help loaded {got['loaded']}"


def test_io_netcdf_import_loads_no_xarray():
    """``import stripcore.io`` (the netCDF functions) loads neither xarray nor the case files."""
    loaded = _run("import stripcore.io; import json, sys; "
                  "print(json.dumps(sorted(m for m in sys.modules if m == 'xarray' or m == 'stripcore.io.case')))")
    assert loaded == []


def test_every_public_name_resolves_in_a_fresh_interpreter():
    """Every name of ``stripcore.__all__``, ``sections.__all__`` and ``sections.frank.__all__`` resolves
    (``from package import name``) starting from a bare ``import`` of the package, and ``stripcore.rao`` is the
    function even after ``import stripcore.rao`` (the old module path) bound its module."""
    code = ("import importlib, json, types\n"
            "bad = []\n"
            "for pkg in ('stripcore', 'sections', 'sections.frank'):\n"
            "    m = importlib.import_module(pkg)\n"
            "    for n in m.__all__:\n"
            "        try:\n"
            "            exec(f'from {pkg} import {n}', {})\n"
            "        except Exception as e:\n"
            "            bad.append(f'{pkg}.{n}: {e!r}')\n"
            "import stripcore, stripcore.rao, sys\n"
            "ok = callable(stripcore.rao) and not isinstance(stripcore.rao, types.ModuleType)\n"
            "ok = ok and sys.modules['stripcore.rao'].rao is stripcore.rao\n"
            "import sections, sections.radiation\n"
            "ok = ok and callable(sections.radiation) and not isinstance(sections.radiation, types.ModuleType)\n"
            "print(json.dumps({'bad': bad, 'ok': ok}))")
    got = _run(code)
    assert got["bad"] == [] and got["ok"]
    assert set(stripcore.__all__) <= set(dir(stripcore)) and set(sections.__all__) <= set(dir(sections))


@pytest.mark.parametrize("first", ["from sections.radiation import SOLVERS",
                                   "import sections.frank",
                                   "import sections.multipole; import sections.radiation",
                                   "import stripcore.strip.rao",
                                   "import sections; sections.solve"])
def test_every_route_is_registered_whichever_module_comes_first(first):
    """The four routes (lewis, conformal, auto and frank, which registers itself) are in
    ``sections.radiation.SOLVERS`` however the route modules are first reached."""
    got = _run(first + "\nimport json; from sections.radiation import SOLVERS; print(json.dumps(sorted(SOLVERS)))")
    assert got == ["auto", "conformal", "frank", "lewis"]


def test_a_lewis_run_compiles_no_frank_kernel():
    """On an empty numba cache, a Lewis run of rao() compiles the multipole kernels (and the special
    functions they call) but no dispatcher of sections.frank or sections.green (numba's ``numba:compile``
    events), and importing the packages, sections.frank included, compiles nothing."""
    code = ("import json, numba.core.event as ev\n"
            "names = []\n"
            "class L(ev.Listener):\n"
            "    def on_start(self, event):\n"
            "        d = event.data['dispatcher'].py_func\n"
            "        names.append(d.__module__ + '.' + d.__qualname__)\n"
            "    def on_end(self, event):\n"
            "        pass\n"
            "ev.register('numba:compile', L())\n"
            "import stripcore, sections, sections.frank, stripcore.strip\n"
            "at_import = list(names)\n"
            "hull = stripcore.hulls.wigley('I', n_stations=7)\n"
            "stripcore.rao(hull, omega=[0.8, 1.2], section_method='lewis')\n"
            "print(json.dumps({'import': at_import, 'run': sorted(set(names))}))")
    with tempfile.TemporaryDirectory() as cache:
        got = _run(code, NUMBA_CACHE_DIR=cache)
    assert got["import"] == []
    ours = [n for n in got["run"] if n.split(".")[0] in ("sections", "stripcore")]   # not numba's own helpers
    assert ours, "the Lewis run compiled nothing: the check would not see the kernels"
    assert any(n.startswith("sections._multipole_kernels.") for n in ours), ours
    assert not [n for n in ours if n.startswith(("sections.frank.", "sections.green."))], ours


def test_hull_info_loads_no_xarray_or_plotting():
    """``stripcore hull info`` (hydrostatics of the embedded Series 60) needs neither xarray nor matplotlib
    nor netCDF4: they are imported where a Dataset, a plot or a file is made."""
    code = ("import contextlib, io, json, sys\n"
            "from stripcore.cli import main\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    status = main(['hull', 'info'])\n"
            "print(json.dumps({'status': status, 'loaded': sorted(m for m in sys.modules\n"
            "                  if m.split('.')[0] in {'xarray', 'matplotlib', 'netCDF4'})}))")
    got = _run(code)
    assert got == {"status": 0, "loaded": []}, got
