"""Bad-input harness: run a few hundred damaged or odd inputs through the CLI and the API and classify each run.

Usage (from the repository root)::

    python tools/bad_inputs.py --table bad.md --json bad.json          # this checkout
    python tools/bad_inputs.py --root /work/before --table before.md   # another checkout
    python tools/bad_inputs.py --only csv- --list                       # the case ids

Every case runs in a fresh temporary directory in a subprocess (a CLI command, or a ``python -c`` snippet
for the API) with a timeout of 120 s and an address-space limit of about 3 GB (``RLIMIT_AS``), at most two at
a time. Each case declares what a correct program does with it (its *expectation*):

``error``
    exit status 2 (CLI) or a ``ValueError`` subclass of ``stripcore.errors`` / ``sections.errors`` (API),
    with a one-line message that contains every substring of the case's ``names``;
``fault``
    exit status 1 with one line (a file-system fault; an ``OSError`` in the API);
``signal``
    exit status 130 (SIGINT) or 143 (SIGTERM), "interrupted" on stderr, no file left behind;
``ok``
    exit status 0; every netCDF file the run wrote opens and holds no NaN;
``warn-ok``
    ``ok`` plus a warning line (containing the case's ``names``, if any).

A case may accept alternatives (``"error|ok"``) where both are defensible. A run is classified as

``clean``           it met its expectation;
``vague``           the error does not name what the case's ``names`` list, is longer than one line, is not a
                    project error class, or has the wrong exit status (1 for 2 or vice versa);
``traceback``       a Python traceback on stderr, an uncaught exception, or a crash;
``silently-wrong``  exit 0 where an error was expected, NaN in a written file, a file left half-written,
                    a missing warning or a missing expected output;
``refused``         an error where the input is valid (it should have run);
``hang``            the timeout was reached;
``oom``             a ``MemoryError`` / failed allocation, or the address-space limit was hit.

``--root DIR`` runs the cases against another checkout: DIR goes first on ``PYTHONPATH`` and the CLI is
``python -m stripcore`` (without ``--root`` the ``stripcore`` console script of this environment is used).
The processes run without the capabilities that let root ignore file permissions, so that read-only
directories are read-only; the few cases that need another user (a read-only install, ``/dev/full``) run as
``nobody`` with read access only. This file is a tool, not a test: pytest does not collect it.
"""
from __future__ import annotations

import argparse
import ctypes
import hashlib
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor

__test__ = False  # a tool: pytest must not collect it

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bad_inputs_data.cases import API_PRELUDE, CHECKS, NOBODY, SETUPS, Case, all_cases, case_toml, hull_csv  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
TIMEOUT = 120.0
MEMORY_LIMIT = 3 * 1024 ** 3
CLASSES = ("clean", "vague", "traceback", "silently-wrong", "refused", "hang", "oom")
OOM_MARKERS = ("MemoryError", "Unable to allocate", "bad_alloc", "Cannot allocate memory", "out of memory")

# --------------------------------------------------------------------------------------------------- running

API_WRAPPER = """
import sys, warnings
warnings.simplefilter("always")
result = None
try:
    exec(compile({code!r}, "<case>", "exec"))
except ValueError as e:
    cls = type(e)
    sys.stderr.write("HARNESS-ERROR " + cls.__module__ + "." + cls.__qualname__ + ": " + str(e) + "\\n")
    sys.exit(2)
except RuntimeError as e:  # the project's numerical errors (ConvergenceError, MappingFitError) are errors
    cls = type(e)
    if not cls.__module__.startswith(("sections", "stripcore")):
        raise
    sys.stderr.write("HARNESS-ERROR " + cls.__module__ + "." + cls.__qualname__ + ": " + str(e) + "\\n")
    sys.exit(2)
except OSError as e:
    cls = type(e)
    sys.stderr.write("HARNESS-FAULT " + cls.__module__ + "." + cls.__qualname__ + ": " + str(e) + "\\n")
    sys.exit(1)
import numpy as np
def _bad(obj, depth=0):
    if depth > 3 or obj is None:
        return None
    if hasattr(obj, "data_vars"):
        for k, v in obj.variables.items():
            if v.dtype.kind in "fc" and not np.all(np.isfinite(v.values)):
                return f"non-finite values in {{k}}"
        return None
    if hasattr(obj, "added_mass") and hasattr(obj, "damping"):
        for k in ("added_mass", "damping"):
            a = np.asarray(getattr(obj, k))
            if not np.all(np.isfinite(a)):
                return f"non-finite {{k}}"
        b = np.asarray(obj.damping)
        d = np.diagonal(b, axis1=-2, axis2=-1)
        if np.any(d < 0):
            return f"negative damping {{d.min():.3g}}"
        return None
    if hasattr(obj, "values") and hasattr(obj, "dims"):
        return _bad(obj.to_dataset(name="v"), depth + 1)
    if isinstance(obj, dict):
        for v in obj.values():
            r = _bad(v, depth + 1)
            if r:
                return r
        return None
    if isinstance(obj, (list, tuple)):
        for v in obj:
            r = _bad(v, depth + 1)
            if r:
                return r
        return None
    try:
        a = np.asarray(obj, dtype=float)
    except (TypeError, ValueError):
        return None
    return None if np.all(np.isfinite(a)) else "non-finite result"
problem = _bad(result)
if problem:
    sys.stderr.write("HARNESS-NAN " + problem + "\\n")
    sys.exit(0)
"""

_libc = ctypes.CDLL(None, use_errno=True)
PR_CAPBSET_DROP = 24
CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH = 1, 2


def _preexec(case):
    def fn():
        # a shell starts background jobs with SIGINT ignored, which the child would inherit
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
        if case.fsize is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (case.fsize, case.fsize))
        if case.umask is not None:
            os.umask(case.umask)
        if os.geteuid() == 0 and case.user == "root":
            # root ignores permissions through these two capabilities; without them a 0555 directory is
            # read-only for it too (the bounding set is dropped before exec, so the new program lacks them)
            for cap in (CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH):
                _libc.prctl(PR_CAPBSET_DROP, cap, 0, 0, 0)
    return fn


def _command(case, ctx):
    """argv, env of the case's process (without the privilege wrapper)."""
    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    env["PYTHONUNBUFFERED"] = "1"
    env.pop("PYTHONWARNINGS", None)
    if ctx["root_opt"]:
        env["PYTHONPATH"] = ctx["root"] + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        env["PYTHONDONTWRITEBYTECODE"] = "1"
    env["NUMBA_CACHE_DIR"] = ctx["numba_cache"] + ("-nobody" if case.user == "nobody" else "")
    for k, v in case.env.items():
        if v is None:
            env.pop(k, None)
        else:
            env[k] = os.path.join(ctx["dir"], v) if k in ("HOME", "NUMBA_CACHE_DIR") else v
    if case.api is not None:
        argv = [sys.executable, "-c", API_WRAPPER.format(code=API_PRELUDE + case.api)]
    elif ctx["root_opt"] or not ctx["console"]:
        argv = [sys.executable, "-m", "stripcore"] + list(case.cli)
    else:
        argv = [ctx["console"]] + list(case.cli)
    if case.user == "nobody":
        argv = ["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups",
                "--inh-caps=+dac_read_search", "--ambient-caps=+dac_read_search",
                "--bounding-set=-all,+dac_read_search"] + argv
    return argv, env


def _materialise(case, d, ctx):
    for name, content in case.files.items():
        if callable(content):
            content = content(ctx)
        mode = "wb" if isinstance(content, bytes) else "w"
        with open(os.path.join(d, name), mode, **({} if mode == "wb" else {"encoding": "utf-8", "newline": ""})) as f:
            f.write(content)
    for name in case.needs:
        shutil.copy(os.path.join(ctx["fixtures"], name), os.path.join(d, name))
    if case.setup:
        SETUPS[case.setup](d)


def _listing(d):
    out = {}
    for base, dirs, files in os.walk(d):
        for f in files:
            p = os.path.join(base, f)
            try:
                st = os.stat(p)
            except OSError:
                continue
            out[os.path.relpath(p, d)] = (st.st_mtime_ns, st.st_size)
    return out


def nc_problem(path):
    """None if the netCDF file opens and no float variable holds NaN, else what is wrong."""
    import netCDF4
    import numpy as np

    try:
        with netCDF4.Dataset(path) as nc:
            groups = [nc]
            while groups:
                g = groups.pop()
                groups += list(g.groups.values())
                for name, v in g.variables.items():
                    if v.dtype == str or v.dtype.kind not in "fc":
                        continue
                    a = np.ma.filled(v[...].astype(float), np.nan) if v.size else np.zeros(0)
                    if np.isnan(a).any():
                        return f"NaN in {os.path.basename(path)}:{name} ({int(np.isnan(a).sum())} of {a.size})"
    except Exception as e:  # any failure to open is a damaged result file
        return f"{os.path.basename(path)} does not open: {type(e).__name__}: {e}"
    return None


def run_case(case, ctx):
    """Run one case; the raw result (rc, stdout, stderr, timings, written files)."""
    d = tempfile.mkdtemp(prefix=f"bad-{case.id[:40]}-", dir=ctx["tmp"])
    os.chmod(d, 0o755)
    cctx = dict(ctx, dir=d)
    res = {"id": case.id, "kind": case.kind, "expect": case.expect, "rc": None, "timeout": False,
           "stdout": "", "stderr": "", "seconds": 0.0, "written": [], "leftovers": [], "problems": []}
    try:
        _materialise(case, d, cctx)
    except Exception as e:
        res["problems"].append(f"harness setup failed: {type(e).__name__}: {e}")
        res["rc"] = -999
        return res
    before = _listing(d)
    argv, env = _command(case, cctx)
    out_p, err_p = os.path.join(ctx["tmp"], f"{os.path.basename(d)}.out"), \
        os.path.join(ctx["tmp"], f"{os.path.basename(d)}.err")
    t0 = time.time()
    with open(out_p, "wb") as fo, open(err_p, "wb") as fe:
        stdout = subprocess.PIPE if case.pipe else fo
        p = subprocess.Popen(argv, cwd=d, env=env, stdout=stdout, stderr=fe, stdin=subprocess.DEVNULL,
                             preexec_fn=_preexec(case), start_new_session=True)
        try:
            if case.pipe == "head":
                first = p.stdout.readline()
                fo.write(first)
                p.stdout.close()
            elif case.pipe == "close":
                p.stdout.close()
            if case.signal is not None:
                try:
                    p.wait(timeout=case.signal_after)
                    res["problems"].append("finished before the signal was sent")
                except subprocess.TimeoutExpired:
                    p.send_signal(case.signal)
            p.wait(timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            res["timeout"] = True
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.wait()
    res["seconds"] = round(time.time() - t0, 2)
    res["rc"] = p.returncode
    res["stdout"] = open(out_p, "rb").read().decode("utf-8", "replace")
    res["stderr"] = open(err_p, "rb").read().decode("utf-8", "replace")
    os.remove(out_p)
    os.remove(err_p)
    after = _listing(d)
    new = sorted(k for k, v in after.items() if before.get(k) != v)
    res["written"] = new
    for f in new:
        if f.endswith(".nc"):
            prob = nc_problem(os.path.join(d, f))
            if prob:
                res["problems"].append(prob)
    res["leftovers"] = [f for f in new if f.endswith(".tmp") or os.path.basename(f).startswith(".")
                        or (case.signal is not None and f.endswith(".nc"))]
    if case.check:
        prob = CHECKS[case.check](d, res)
        if prob:
            res["problems"].append(prob)
    if not ctx["keep"]:
        for base, dirs, files in os.walk(d):
            for x in dirs:
                os.chmod(os.path.join(base, x), 0o755)
        shutil.rmtree(d, ignore_errors=True)
    return res


def _message_lines(stderr):
    """stderr lines that are not warnings, notes, progress or argparse's usage block."""
    out, in_usage = [], False
    for line in stderr.replace("\r", "\n").splitlines():
        s = line.strip()
        if not s:
            in_usage = False
            continue
        if s.startswith("usage:"):
            in_usage = True
            continue
        if in_usage and line[:1].isspace():
            continue
        in_usage = False
        low = s.lower()
        if "warning" in low or low.startswith("note") or "%|" in s or "it/s" in s:
            continue
        out.append(s)
    return out


def _warning_lines(res):
    return [ln for ln in (res["stderr"] + "\n" + res["stdout"]).splitlines()
            if "warning" in ln.lower() or ln.strip().lower().startswith("note")]


def classify(case, res):
    """(class, detail) of one run; see the module docstring."""
    err = res["stderr"]
    first = next((ln for ln in err.splitlines() if ln.strip()), "")
    if res["rc"] == -999:
        return "traceback", "; ".join(res["problems"])
    if res["timeout"]:
        return "hang", f"no exit within {TIMEOUT:.0f} s"
    if any(m in err for m in OOM_MARKERS) and ("Traceback" in err or res["rc"] not in (1, 2)):
        line = next((ln for ln in err.splitlines() if any(m in ln for m in OOM_MARKERS)), first)
        return "oom", line.strip()
    if "Traceback (most recent call last)" in err:
        last = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith(" ")]
        return "traceback", (last[-1] if last else first).strip()
    if "Exception ignored" in err or "BrokenPipeError" in err:
        return "traceback", first.strip()
    rc = res["rc"]
    expected = set(case.expect.split("|"))
    if rc is not None and rc < 0 and not (case.pipe and rc == -signal.SIGPIPE):
        if rc == -signal.SIGKILL or rc == -signal.SIGSEGV or rc == -signal.SIGABRT:
            return ("oom" if case.kind == "resources" else "traceback"), f"killed by signal {-rc}"
        if case.signal is not None:
            return "vague", f"killed by signal {-rc} with no message (expected exit 130/143, 'interrupted')"
        return "traceback", f"killed by signal {-rc}"
    nan = [p for p in res["problems"] if p.startswith("NaN") or "does not open" in p or "non-finite" in p
           or "negative damping" in p]
    if "HARNESS-NAN" in err:
        nan.append(err.split("HARNESS-NAN", 1)[1].strip().splitlines()[0])
    if nan:
        return "silently-wrong", nan[0]
    if res["leftovers"] and (case.signal is not None or rc != 0):
        return "silently-wrong", f"left behind: {', '.join(res['leftovers'])}"
    if case.signal is not None:
        if rc in (130, 143):
            if "interrupted" not in err.lower():
                return "vague", f"exit {rc} without 'interrupted': {first.strip()}"
            return "clean", ""
        if rc == 0:
            return "silently-wrong", "finished normally (signal not seen)" if not res["problems"] else \
                res["problems"][0]
        return "vague", f"exit {rc} after the signal: {first.strip()}"
    if case.pipe:
        return ("clean", "") if rc in (0, 1, 120, 141) and not err.strip() else \
            ("vague", f"exit {rc}: {first.strip()}")
    if rc == 0:
        if not expected & {"ok", "warn-ok"}:
            return "silently-wrong", f"exit 0, expected {case.expect}"
        other = [p for p in res["problems"] if p != "finished before the signal was sent"]
        if other:
            return "silently-wrong", other[0]
        missing = [s for s in case.stdout_has if s not in res["stdout"]]
        if missing:
            return "silently-wrong", f"stdout lacks {missing[0]!r}"
        if "warn-ok" in expected and "ok" not in expected:
            warns = _warning_lines(res)
            ok = [w for w in warns if all(n.lower() in w.lower() for n in case.names)]
            if not ok:
                return "silently-wrong", "no warning" + (f" naming {', '.join(case.names)}" if case.names else "")
        return "clean", ""
    outcome = {2: "error", 1: "fault"}.get(rc, f"exit {rc}")
    if case.api is not None:
        lines = [ln for ln in err.splitlines() if ln.startswith(("HARNESS-ERROR", "HARNESS-FAULT"))]
        msg_line = lines[0] if lines else first
        msg = msg_line.split(": ", 1)[1] if ": " in msg_line else msg_line
        body = err.split(msg_line, 1)[1].strip() if msg_line in err else ""
        n_lines = 1 + (len(body.splitlines()) if body else 0)
        cls = msg_line.split(" ", 2)[1].rstrip(":") if msg_line.startswith("HARNESS") else ""
    else:
        msgs = _message_lines(err)
        msg = msgs[0] if msgs else ""
        n_lines = len(msgs)
        cls = ""
    if not expected & {"error", "fault"}:
        return "refused", (msg or first).strip()
    if outcome not in expected:
        return "vague", f"{outcome} (expected {case.expect}): {(msg or first).strip()}"
    if n_lines != 1:
        return "vague", f"{n_lines} lines: {(msg or first).strip()}"
    if case.api is not None and outcome == "error" and not cls.startswith(("stripcore.", "sections.")):
        return "vague", f"{cls} (not a project error class): {msg.strip()}"
    missing = [n for n in case.names if n.lower() not in msg.lower()]
    if missing:
        return "vague", f"does not name {', '.join(repr(m) for m in missing)}: {msg.strip()}"
    return "clean", ""


def make_fixtures(ctx):
    """The shared valid RAO files (rao1.nc one heading, rao3.nc three) written by the code under test,
    a foreign netCDF, an RAO file without heave and a copy of rao1.nc with one data byte flipped."""
    import netCDF4
    import numpy as np

    fx = ctx["fixtures"]
    os.makedirs(fx, exist_ok=True)
    with open(os.path.join(fx, "hull.csv"), "w") as f:
        f.write(hull_csv())
    with open(os.path.join(fx, "case1.toml"), "w") as f:
        f.write(case_toml({"output.netcdf": '"rao1.nc"',
                           "run.wavelength_over_length": "{ start = 0.4, stop = 3.0, num = 12 }"}))
    with open(os.path.join(fx, "case3.toml"), "w") as f:
        f.write(case_toml({"output.netcdf": '"rao3.nc"', "run.wave_direction_deg": "[120, 150, 180]",
                           "run.wavelength_over_length": "{ start = 0.4, stop = 3.0, num = 12 }"}))
    for c in ("case1.toml", "case3.toml"):
        argv, env = _command(Case("fixture", "", "ok", cli=["rao", c, "-q"]), dict(ctx, dir=fx))
        r = subprocess.run(argv, cwd=fx, env=env, capture_output=True, text=True, timeout=600)
        if r.returncode != 0:
            raise SystemExit(f"fixture {c} failed: {r.stderr}")
    import xarray as xr

    xr.Dataset({"temperature": (("time",), np.linspace(280, 290, 10))},
               coords={"time": np.arange(10.0)}).to_netcdf(os.path.join(fx, "foreign.nc"))
    # an RAO file without heave: copy with netCDF4, leaving the variables named heave* out
    with netCDF4.Dataset(os.path.join(fx, "rao1.nc")) as src, \
            netCDF4.Dataset(os.path.join(fx, "noheave.nc"), "w") as dst:
        dst.setncatts({k: src.getncattr(k) for k in src.ncattrs()})
        for n, dim in src.dimensions.items():
            dst.createDimension(n, len(dim))
        for n, v in src.variables.items():
            if n.startswith("heave"):
                continue
            if v.dtype == str or v.dtype.kind not in "fiubV":
                continue
            w = dst.createVariable(n, v.dtype, v.dimensions)
            w.setncatts({k: v.getncattr(k) for k in v.ncattrs() if k != "_FillValue"})
            w[...] = v[...]
    # one byte flipped in the data: the most significant byte of a float64 of the largest float variable
    raw = bytearray(open(os.path.join(fx, "rao1.nc"), "rb").read())
    with netCDF4.Dataset(os.path.join(fx, "rao1.nc")) as nc:
        var = max((v for v in nc.variables.values() if v.dtype != str and v.dtype.kind == "f" and v.size >= 4),
                  key=lambda v: v.size)
        vals = np.asarray(var[...], dtype=var.dtype).ravel()
        var_name = var.name
    needle = vals[1:3].astype("<f8").tobytes()
    at = bytes(raw).find(needle)
    if at >= 0:
        raw[at + 7] ^= 0x40  # exponent byte of the second value: a factor of about 1e+/-77 (or more)
        ctx["flip_note"] = f"flipped the exponent byte of {var_name}[1] at offset {at + 7}"
    else:  # compressed data: flip a byte at two thirds of the file
        raw[2 * len(raw) // 3] ^= 0xFF
        ctx["flip_note"] = f"data not found raw; flipped byte {2 * len(raw) // 3}"
    ctx["flipped"] = bytes(raw)


def table(results, cases, root, elapsed):
    """The markdown table: counts per class and per kind, one line per non-clean case."""
    by_id = {c.id: c for c in cases}
    lines = [f"# Bad-input harness: {root}", "",
             f"{len(results)} cases, {elapsed:.0f} s (`python tools/bad_inputs.py"
             f"{' --root ' + root if root != REPO else ''}`).", "",
             "| class | count |", "|---|---|"]
    for cl in CLASSES:
        lines.append(f"| {cl} | {sum(r['class'] == cl for r in results)} |")
    kinds = sorted({r["kind"] for r in results})
    lines += ["", "| kind | " + " | ".join(CLASSES) + " |", "|---" * (len(CLASSES) + 1) + "|"]
    for k in kinds:
        rs = [r for r in results if r["kind"] == k]
        lines.append(f"| {k} | " + " | ".join(str(sum(r["class"] == cl for r in rs)) for cl in CLASSES) + " |")
    lines += ["", "| case | kind | expected | class | exit | first stderr line / detail |", "|---|---|---|---|---|---|"]
    for r in results:
        if r["class"] == "clean":
            continue
        detail = r["detail"].replace("|", "\\|").replace("\n", " ")
        if len(detail) > 220:
            detail = detail[:217] + "..."
        lines.append(f"| {r['id']} | {r['kind']} | {by_id[r['id']].expect} | {r['class']} | {r['rc']} | {detail} |")
    return "\n".join(lines) + "\n"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--root", help="checkout to run against (first on PYTHONPATH; python -m stripcore)")
    p.add_argument("--table", help="write the markdown table here")
    p.add_argument("--json", help="write every result here")
    p.add_argument("--only", nargs="+", help="run the cases whose id starts with one of these")
    p.add_argument("--jobs", type=int, default=2, help="processes at a time (at most 2)")
    p.add_argument("--list", action="store_true", help="list the case ids and exit")
    p.add_argument("--keep", action="store_true", help="keep the case directories")
    p.add_argument("--resume", help="a JSON-lines file of results: the cases in it are not run again, and "
                                    "every new result is appended to it")
    a = p.parse_args(argv)
    cases = all_cases()
    if a.only:
        cases = [c for c in cases if c.id.startswith(tuple(a.only))]
    if a.list:
        for c in cases:
            print(f"{c.id:50s} {c.kind:14s} {c.expect}")
        print(f"{len(cases)} cases")
        return 0
    root = os.path.abspath(a.root) if a.root else REPO
    tmp = tempfile.mkdtemp(prefix="bad_inputs-")
    os.chmod(tmp, 0o755)
    cache = os.path.join(tempfile.gettempdir(), "bad_inputs_numba_cache",
                         hashlib.sha1(root.encode()).hexdigest()[:12])
    os.makedirs(cache, exist_ok=True)
    os.makedirs(cache + "-nobody", exist_ok=True)
    os.chown(cache + "-nobody", NOBODY, NOBODY)
    ctx = {"root": root, "root_opt": bool(a.root), "tmp": tmp, "fixtures": os.path.join(tmp, "fixtures"),
           "numba_cache": cache, "console": shutil.which("stripcore"), "keep": a.keep}
    t0 = time.time()
    make_fixtures(ctx)
    print(f"fixtures ready ({time.time() - t0:.0f} s); {ctx.get('flip_note')}", file=sys.stderr)
    results, lock = [], threading.Lock()
    if a.resume and os.path.exists(a.resume):
        with open(a.resume) as f:
            done = {r["id"]: r for r in map(json.loads, f) if r.get("id")}
        wanted = {c.id for c in cases}
        results = [r for i, r in done.items() if i in wanted]
        cases_to_run = [c for c in cases if c.id not in done]
    else:
        cases_to_run = cases

    def one(case):
        res = run_case(case, ctx)
        res["class"], res["detail"] = classify(case, res)
        with lock:
            results.append(res)
            if a.resume:
                with open(a.resume, "a") as f:
                    f.write(json.dumps(res) + "\n")
            print(f"[{len(results):3d}/{len(cases)}] {res['class']:15s} {case.id} ({res['seconds']:.1f} s)"
                  + (f": {res['detail'][:150]}" if res["class"] != "clean" else ""), file=sys.stderr)
        return res

    with ThreadPoolExecutor(max_workers=max(1, min(2, a.jobs))) as ex:
        list(ex.map(one, cases_to_run))
    order = {c.id: i for i, c in enumerate(cases)}
    results.sort(key=lambda r: order[r["id"]])
    elapsed = time.time() - t0
    md = table(results, cases, root, elapsed)
    if a.table:
        with open(a.table, "w") as f:
            f.write(md)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"root": root, "elapsed": elapsed, "results": results}, f, indent=1)
    counts = {cl: sum(r["class"] == cl for r in results) for cl in CLASSES}
    print(" ".join(f"{k} {v}" for k, v in counts.items()), file=sys.stderr)
    if not a.keep:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
