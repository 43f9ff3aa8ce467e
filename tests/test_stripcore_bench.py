"""``stripcore bench`` and its work unit (stripcore/cli/bench.py, sections/bench.py).

Nothing here asserts a time: the tests check what is computed and how the figures are put together
(the workload's definition in docs/benchmarks.md "Work units", units = seconds / work unit, one row per
method and timing), on the small case and with the fresh interpreters replaced where they would cost
minutes.
"""
import io
import json

import numpy as np
import pytest
from scipy.special import exp1

from sections import bench as sbench
from stripcore.cli import bench, main


def test_workload_is_the_defined_one():
    """Truth: the definition of the work unit (400 random complex 36x36 systems solved, scipy.special.exp1
    and exp(-x)cos(x) of 200,000 points in [0.01, 30], best of 7 runs, fixed seed). The hook sees each of the
    three parts in every one of the 7 runs, on arrays of those shapes, and the results are the solutions
    (residual of A x - b at round-off), E1(x) and exp(-x)cos(x); the same seed gives the same systems; the
    returned time is positive."""
    seen = []

    def hook(part, arrays, result):
        seen.append(part)
        if part == "solve":
            a, b = arrays
            assert a.shape == (400, 36, 36) and b.shape == (400, 36, 1)
            assert a.dtype == np.complex128 and b.dtype == np.complex128
            assert np.abs(a.imag).max() > 0 and np.abs(b.imag).max() > 0
            assert np.max(np.abs(a @ result - b)) < 1e-9 * np.max(np.abs(b))
        else:
            (x,) = arrays
            assert x.shape == (200_000,) and x[0] == 0.01 and x[-1] == 30.0 and np.all(np.diff(x) > 0)
            want = exp1(x) if part == "exp1" else np.exp(-x) * np.cos(x)
            np.testing.assert_array_equal(result, want)

    seconds = sbench.reference_workload(hook=hook)
    assert seconds > 0
    assert seen == ["solve", "exp1", "exp_cos"] * 7
    one, two = sbench.workload_inputs(), sbench.workload_inputs()
    for k in ("a", "b", "x"):
        np.testing.assert_array_equal(one[k], two[k])
    other = sbench.workload_inputs(seed=sbench.WORKLOAD["seed"] + 1)
    assert not np.array_equal(one["a"], other["a"])


def _fake_child(wall, run, rss, workload, warm=None):
    """Figures as a fresh interpreter of the bench reports them (``_spawn``)."""
    out = {"wall": wall, "total": run, "run": run, "section": run / 2, "method": "m", "closure": 1e-13,
           "frequencies": "exact", "frequencies_solved": 30, "table_error": 0.0, "peak_rss": rss,
           "workload": workload}
    if warm is not None:
        out.update(warm=warm, warm_median=warm * 1.1, warm_section=warm / 2, warm_strip=warm / 4)
    return out


def test_rows_one_per_method_and_timing_units_are_seconds_per_work_unit(monkeypatch, tmp_path):
    """Truth: the definition of the table (one row per method and timing: cold, cached, warm; units =
    seconds / the work unit timed in the row's own interpreter; the run's figure is the median of those
    timings) and the JSON file holding the same figures. The fresh interpreters are replaced by given figures (a cold run per
    method would compile for a minute), so every expected number follows from those figures alone."""
    calls = []
    workloads = iter([0.04, 0.05, 0.06, 0.05, 0.07, 0.03])

    def spawn(method, cache_dir, repeat=0, case="standard", workload=True):
        calls.append((method, cache_dir, repeat, case))
        k = len(calls)
        return _fake_child(10.0 * k, 1.0 * k, (100 + k) * 2 ** 20, next(workloads), warm=0.1 * k if repeat else None)

    monkeypatch.setattr(bench, "_spawn", spawn)
    out = io.StringIO()
    path = tmp_path / "bench.json"
    res = bench.main(repeat=2, method=["frank", "auto"], stream=out, json_path=str(path))
    # cold and cached without repeats, warm with them, all three sharing one numba cache per method
    assert [(c[0], c[2]) for c in calls] == [("frank", 0), ("frank", 0), ("frank", 2),
                                             ("auto", 0), ("auto", 0), ("auto", 2)]
    assert calls[0][1] == calls[1][1] == calls[2][1] != calls[3][1] == calls[4][1] == calls[5][1]
    own = [0.04, 0.05, 0.06, 0.05, 0.07, 0.03]
    assert res["workload_seconds"] == float(np.median(own)) and res["workload_timings"] == own
    rows = res["rows"]
    assert [(r["method"], r["timing"]) for r in rows] == [(m, t) for m in ("frank", "auto")
                                                          for t in ("cold", "cached", "warm")]
    expect_seconds = [10.0, 20.0, 0.3, 40.0, 50.0, 0.6]
    for r, s, unit, k in zip(rows, expect_seconds, own, range(1, 7)):
        assert r["seconds"] == pytest.approx(s, rel=1e-15) and r["workload_seconds"] == unit
        assert r["units"] == pytest.approx(s / unit, rel=1e-15)
        assert r["peak_rss_mb"] == pytest.approx(100 + k, rel=1e-15)
        if r["timing"] != "warm":
            assert r["run_units"] == pytest.approx(r["run_seconds"] / unit, rel=1e-15)
    # the printed table: one line per row, naming its method and timing, with the units to one decimal
    lines = out.getvalue().splitlines()
    table = [ln for ln in lines if ln.split() and ln.split()[0] in ("frank", "auto") and " MB" in ln]
    assert len(table) == 6
    for ln, r in zip(table, rows):
        words = ln.split()
        assert words[0] == r["method"] and r["timing"] in ln and f"{r['units']:.1f}" in words
        assert f"{r['workload_seconds'] * 1e3:.1f}" in words
    assert json.loads(path.read_text()) == json.loads(json.dumps(res))


def test_child_reports_run_peak_rss_and_workload(capsys):
    """Truth: what a fresh interpreter of the bench must report (docs/benchmarks.md): the run of the case,
    the warm repeats (best <= median), its peak RSS (positive, at least the size of the arrays a run holds,
    and not above this process's own peak since it is this process) and the work unit's time, in one JSON
    line. Run in this interpreter on the small case."""
    bench._child("frank", 2, "small")
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert out["method"] == "frank" and out["run"] > 0 and out["total"] >= out["run"]
    assert 0 < out["warm"] <= out["warm_median"] and out["warm_section"] <= out["warm"]
    assert 10 * 2 ** 20 < out["peak_rss"] <= bench.peak_rss_bytes()
    assert out["workload"] > 0
    assert out["closure"] < 1e-10


def test_cli_no_cold_small_one_row_per_method(tmp_path, capsys):
    """Truth: the command's contract: `stripcore bench --no-cold --repeat 1 --small --section-method frank,lewis
    --json F` exits 0, prints one warm row per method (the comma-separated and the space-separated lists are
    the same list), and F holds units = seconds / work unit for each row."""
    path = tmp_path / "b.json"
    assert main(["bench", "--no-cold", "--repeat", "1", "--small", "--section-method", "frank,lewis",
                 "--json", str(path)]) == 0
    text = capsys.readouterr().out
    res = json.loads(path.read_text())
    assert res["methods"] == ["frank", "lewis"] and res["case"] == "small"
    assert [(r["method"], r["timing"]) for r in res["rows"]] == [("frank", "warm"), ("lewis", "warm")]
    assert len(res["workload_timings"]) == 2        # two fresh one-core interpreters, before and after
    for r in res["rows"]:
        assert r["workload_seconds"] == res["workload_seconds"] == float(np.median(res["workload_timings"]))
        assert r["units"] == pytest.approx(r["seconds"] / res["workload_seconds"], rel=1e-12)
        assert any(ln.split()[:2] == [r["method"], "warm"] for ln in text.splitlines())
    assert main(["bench", "--no-cold", "--repeat", "1", "--small", "--section-method", "lewis", "frank",
                 "--json", str(path)]) == 0
    assert json.loads(path.read_text())["methods"] == ["lewis", "frank"]


def test_cli_refuses_an_unwritable_json_before_timing(tmp_path, capsys, monkeypatch):
    """Truth: the project rule for outputs (a missing directory is a file-system fault: one line naming the
    file, exit 1, nothing timed) and for bad input (an unknown method in a list: one line, exit 2)."""
    monkeypatch.setattr(bench, "main", lambda **kw: pytest.fail("timed despite a bad output"))
    monkeypatch.setattr("stripcore.cli.bench.main", lambda **kw: pytest.fail("timed despite bad input"))
    missing = tmp_path / "no" / "b.json"
    assert main(["bench", "--no-cold", "--json", str(missing)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(missing) in err[0] and "does not exist" in err[0]
    assert main(["bench", "--no-cold", "--section-method", "frank,frnak"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "'frnak' is not a section method" in err[0]


def test_a_failing_child_names_its_last_words():
    """Truth: a fresh interpreter that fails must not be read as figures (nor as a JSON decoding error):
    the bench raises RuntimeError naming what was timed, the exit status and the child's last stderr line."""
    with pytest.raises(RuntimeError, match=r"'frank' failed \(exit status 3\): the last words"):
        bench._run_child("import sys; print('the last words', file=sys.stderr); sys.exit(3)", None, "frank")
