"""numba's on-disk cache on a read-only installation (sections._numba_cache).

Source of truth: numba 0.68's cache locators (numba.core.caching: NUMBA_CACHE_DIR, the source's __pycache__,
the user-wide cache dir; with none writable it raises "no locator available" when a kernel is decorated) and
the rule of docs/design.md 'Bad input': `import sections` works without a writable home or package
directory, with one warning line.

Each test copies the package into a read-only directory, points HOME at a read-only directory and runs a
fresh interpreter; as root the child runs without CAP_DAC_OVERRIDE (setpriv) so that permissions apply.
"""
import os
import shutil
import subprocess
import sys

import pytest
from permissions import drop_dac_override

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

SOLVE = ("import sections, os; s = sections.Section.lewis_form(10.0, 4.0, 0.8); "
         "a = sections.solve(s, [0.8], 'lewis').added_mass; "
         "print('MODE', sections._numba_cache.MODE); print('DIR', os.environ.get('NUMBA_CACHE_DIR')); "
         "print('A33', a[0, 1, 1])")


_prefix = drop_dac_override


@pytest.fixture
def readonly_install(tmp_path):
    """A copy of `sections` without __pycache__ in a read-only tree, a read-only HOME and a writable TMPDIR."""
    pkg = tmp_path / "pkg"
    shutil.copytree(os.path.join(ROOT, "sections"), pkg / "sections",
                    ignore=shutil.ignore_patterns("__pycache__"))
    home = tmp_path / "home"
    home.mkdir()
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    ro_tmp = tmp_path / "ro_tmp"
    ro_tmp.mkdir()
    paths = [home, ro_tmp] + [p for p in pkg.rglob("*")] + [pkg]
    for p in paths:
        p.chmod(0o555 if p.is_dir() else 0o444)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_CACHE_DIR", "XDG_CACHE_HOME"))}
    env.update(HOME=str(home), PYTHONPATH=str(pkg), PYTHONDONTWRITEBYTECODE="1", TMPDIR=str(tmp))
    yield pkg, env, tmp, ro_tmp
    for p in paths:
        p.chmod(0o755 if p.is_dir() else 0o644)


def _run(code, env, cwd):
    return subprocess.run(_prefix() + [sys.executable, "-c", code], env=env, cwd=cwd, capture_output=True,
                          text=True, timeout=900)


def _values(stdout):
    return dict(line.split(" ", 1) for line in stdout.strip().splitlines())


def test_numba_alone_cannot_import_a_readonly_install(readonly_install):
    """The fault this module exists for (numba 0.68): with no writable cache location, decorating a
    cache=True kernel raises 'no locator available' (checked on a kernel of its own, not the package)."""
    pkg, env, tmp, ro_tmp = readonly_install
    (tmp / "k").mkdir()
    mod = tmp / "k" / "kern.py"
    mod.write_text("import numba\n@numba.njit(cache=True)\ndef f(x):\n    return x + 1\n")
    os.chmod(mod.parent, 0o555)
    try:
        r = _run(f"import sys; sys.path.insert(0, {str(mod.parent)!r}); import kern", env, str(tmp))
    finally:
        os.chmod(mod.parent, 0o755)
    assert r.returncode != 0 and "no locator available" in r.stderr


def test_readonly_install_caches_in_a_private_temporary_directory(readonly_install):
    """Package directory and HOME read-only: `import sections` works, warns once (one line, a
    NumbaCacheWarning), sets NUMBA_CACHE_DIR to <TMPDIR>/stripcore-numba-cache-<uid> (mode 0o700) and the
    compiled kernels are cached there; the Lewis a33 equals that of the normal installation."""
    pkg, env, tmp, ro_tmp = readonly_install
    r = _run(SOLVE, env, str(tmp))
    assert r.returncode == 0, r.stderr
    v = _values(r.stdout)
    expected = os.path.join(str(tmp), f"stripcore-numba-cache-{os.getuid()}")
    assert v["MODE"] == "temporary" and v["DIR"] == expected
    assert oct(os.stat(expected).st_mode & 0o777) == oct(0o700)
    assert any(n.endswith(".nbi") for _, _, files in os.walk(expected) for n in files)
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "NumbaCacheWarning" in lines[0] and expected in lines[0]
    import sections
    ref = sections.solve(sections.Section.lewis_form(10.0, 4.0, 0.8), [0.8], "lewis").added_mass[0, 1, 1]
    assert float(v["A33"]) == pytest.approx(ref, rel=1e-12)


def test_nothing_writable_switches_the_disk_cache_off(readonly_install):
    """Package directory, HOME and the temporary directory read-only: `import sections` still works, with one
    warning line; the kernels compile in memory and give the same a33."""
    pkg, env, tmp, ro_tmp = readonly_install
    code = f"import tempfile; tempfile.tempdir = {str(ro_tmp)!r}; " + SOLVE
    r = _run(code, env, str(ro_tmp))
    assert r.returncode == 0, r.stderr
    v = _values(r.stdout)
    assert v["MODE"] == "off" and v["DIR"] == "None"
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "NumbaCacheWarning" in lines[0] and "compiled in every new process" in lines[0]
    assert os.listdir(tmp) == []
    import sections
    ref = sections.solve(sections.Section.lewis_form(10.0, 4.0, 0.8), [0.8], "lewis").added_mass[0, 1, 1]
    assert float(v["A33"]) == pytest.approx(ref, rel=1e-12)


def test_writable_locations_change_nothing(tmp_path):
    """A normal installation (writable __pycache__) and a user's writable NUMBA_CACHE_DIR are kept: no
    warning, NUMBA_CACHE_DIR untouched."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "mine"))
    r = subprocess.run([sys.executable, "-W", "error::UserWarning", "-c", SOLVE], env=env, cwd=ROOT,
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    v = _values(r.stdout)
    assert v["MODE"] == "default" and v["DIR"] == str(tmp_path / "mine") and r.stderr.strip() == ""
