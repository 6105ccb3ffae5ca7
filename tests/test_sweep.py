"""Tests of parameter sweeps (sdpdmelt.sweep, ``sdpdmelt sweep``) and sweep plots.

The runs are tests/decks/sweep_melt.lmp (three isolated ice particles melting in about a second
of simulated time, 200 steps, well under a second of wall time each). pandas is not installed:
the results table is read with the csv module, which parses it the way pandas.read_csv does.
"""
from __future__ import annotations

import csv
import json
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import sdpdmelt
from sdpdmelt import cli
from sdpdmelt.paths import run_env
from sdpdmelt.sweep import (
    RESULT_FILE, ConfigError, available_cores, expand_runs, extract_quantities, first_crossing,
    load_config, load_sweep, read_table,
)

DECK = Path(__file__).resolve().parent / "decks" / "sweep_melt.lmp"
EXAMPLES = Path(__file__).resolve().parents[1] / "examples" / "sweep"
needs_mpi = pytest.mark.skipif(shutil.which("mpirun") is None, reason="mpirun not found")

QUANTITIES = """
[quantities]
melted = {thermo = "f_phase[1]"}
melt_time = {thermo = "f_phase[2]", first_time_below = 0.5}
half_time = {thermo = "f_phase[1]", first_time_above = 0.5}
peak_T = {thermo = "c_Tmax", at = "max"}
"""


def write_config(folder: Path, parameters: str, name: str = "sweep.toml", workers: int = 2,
                 variables: str = "nsteps = 200\nevery = 1", extra: str = "",
                 quantities: str = QUANTITIES) -> Path:
    """A sweep config over sweep_melt.lmp in folder/name (output: folder/out)."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(f"""
[sweep]
deck = "{DECK}"
output = "out"
workers = {workers}
{extra}

[variables]
{variables}

[parameters]
{parameters}
{quantities}
""")
    return path


FOUR = 'hc = [1000.0, 2000.0]\nthreshold = ["exact", "seed"]'


def rows_of(table: Path) -> list[dict[str, str]]:
    with open(table, newline="") as fh:
        return list(csv.DictReader(fh))


def one_line_error(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err
    assert err.startswith("sdpdmelt: error: "), err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err


def assert_png(path: Path) -> None:
    import matplotlib.image

    assert path.is_file() and path.stat().st_size > 2000, path
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    image = matplotlib.image.imread(path)
    assert image[..., :3].std() > 0.01  # not a blank canvas


@pytest.fixture(scope="module")
def four_runs(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished sweep of 4 runs (hc x threshold) on 2 workers; its folder."""
    cfg = write_config(tmp_path_factory.mktemp("four"), FOUR, variables=(
        "nsteps = 200\nevery = 1\npause = 0.3"))
    assert cli.main(["sweep", str(cfg), "--no-progress"]) == 0
    return cfg.parent / "out"


# --------------------------------------------------------------------------- config

def test_config_grid_list_and_ranges(tmp_path: Path) -> None:
    cfg = load_config(write_config(tmp_path, FOUR))
    assert cfg.deck == DECK and cfg.output == tmp_path / "out"
    assert cfg.ranks == 1 and cfg.workers == 2 and cfg.mode == "grid"
    assert cfg.log_name == "sweep_melt.log" and cfg.time == "Time"
    assert cfg.variables == {"nsteps": 200, "every": 1}
    runs = expand_runs(cfg)
    assert [r.name for r in runs] == ["hc=1000.0_threshold=exact", "hc=1000.0_threshold=seed",
                                      "hc=2000.0_threshold=exact", "hc=2000.0_threshold=seed"]
    assert runs[1].params == {"hc": 1000.0, "threshold": "seed"}
    q = cfg.quantities
    assert q["melted"].at == "last" and q["peak_T"].at == "max"
    assert (q["melt_time"].crossing, q["melt_time"].threshold) == ("below", 0.5)
    listed = load_config({"sweep": {"deck": str(DECK), "mode": "list"},
                          "parameters": {"hc": {"start": 1000, "stop": 3000, "num": 3},
                                         "dt": [0.01, 0.005, 0.0025]}}, base_dir=tmp_path)
    assert [r.params for r in listed.runs()] == [{"hc": 1000.0, "dt": 0.01},
                                                 {"hc": 2000.0, "dt": 0.005},
                                                 {"hc": 3000.0, "dt": 0.0025}]
    assert listed.output == tmp_path / "sweep_sweep"
    logs = load_config({"sweep": {"deck": str(DECK)},
                        "parameters": {"hc": {"start": 100, "stop": 10000, "num": 3,
                                              "log": True}}})
    assert logs.parameters["hc"] == [100.0, 1000.0, 10000.0]


def test_config_unused_parameter_warns(tmp_path: Path) -> None:
    with pytest.warns(UserWarning, match="'nope' is not used in sweep_melt.lmp"):
        load_config(write_config(tmp_path, "nope = [1, 2]"))


BAD_CONFIGS: dict[str, tuple[str, str]] = {
    # name: (config text or "" for a missing file, expected part of the message)
    "missing": ("", "config file not found"),
    "syntax": ('[sweep]\ndeck = "x.lmp\n', "TOML syntax error"),
    "unknown_sweep_key": (f'[sweep]\ndeck = "{DECK}"\nwrkers = 2\n[parameters]\nhc = [1]\n',
                          "unknown key 'wrkers' in [sweep]"),
    "unknown_table": (f'[sweep]\ndeck = "{DECK}"\n[parameter]\nhc = [1]\n',
                      "unknown key 'parameter'"),
    "no_values": (f'[sweep]\ndeck = "{DECK}"\n[parameters]\nhc = []\n',
                  "[parameters] hc has no values"),
    "no_parameters": (f'[sweep]\ndeck = "{DECK}"\n', "[parameters] is missing"),
    "no_deck": ("[parameters]\nhc = [1]\n", "[sweep] deck is missing"),
    "deck_not_found": ('[sweep]\ndeck = "nowhere.lmp"\n[parameters]\nhc = [1]\n',
                       "deck not found"),
    "bad_at": (f'[sweep]\ndeck = "{DECK}"\n[parameters]\nhc = [1]\n'
               '[quantities]\nx = {thermo = "f_phase[1]", at = "median"}\n', "at must be one of"),
    "bad_python": (f'[sweep]\ndeck = "{DECK}"\n[parameters]\nhc = [1]\n'
                   '[quantities]\nx = {python = "no_such_module_xyz:f"}\n',
                   "cannot import no_such_module_xyz"),
    "list_lengths": (f'[sweep]\ndeck = "{DECK}"\nmode = "list"\n[parameters]\nhc = [1, 2]\n'
                     'dt = [1]\n', "same number of values"),
    "bad_type": (f'[sweep]\ndeck = "{DECK}"\nranks = "two"\n[parameters]\nhc = [1]\n',
                 "[sweep] ranks has the wrong type"),
    "value_with_space": (f'[sweep]\ndeck = "{DECK}"\n[parameters]\nhc = ["a b"]\n',
                         "without whitespace"),
    "too_many_ranks": (f'[sweep]\ndeck = "{DECK}"\nranks = {available_cores()}\nworkers = 2\n'
                       '[parameters]\nhc = [1000.0, 2000.0]\n', "pass --oversubscribe"),
}


@pytest.mark.parametrize("case", list(BAD_CONFIGS))
def test_bad_config_one_line_exit_2(case: str, tmp_path: Path,
                                    capsys: pytest.CaptureFixture[str]) -> None:
    text, expected = BAD_CONFIGS[case]
    path = tmp_path / "bad.toml"
    if text:
        path.write_text(text)
    assert cli.main(["sweep", str(path), "--no-progress"]) == 2
    err = one_line_error(capsys)
    assert expected in err, err
    if case != "missing":
        assert str(path) in err
    assert not (tmp_path / "bad_sweep").exists()  # nothing written


def test_bad_sweep_arguments(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = write_config(tmp_path, FOUR)
    for argv in (["--print-command"], ["--workers", "0"], ["--partitions", "0"],
                 ["--collect", "--partitions", "2"]):
        assert cli.main(["sweep", str(cfg), *argv]) == 2
        one_line_error(capsys)


# --------------------------------------------------------------------------- quantities

SYNTHETIC_LOG = """\
Per MPI rank memory allocation (min/avg/max) = 3 | 3 | 3 Mbytes
   Step          Time          v_a            v_b
         0   0.0            0.0            3
        10   1.0            0.4            3
        20   2.0            0.8            1
Loop time of 0.1 on 1 procs for 20 steps with 3 atoms
Per MPI rank memory allocation (min/avg/max) = 3 | 3 | 3 Mbytes
   Step          Time          v_a            v_b
        20   2.0            0.8            1
        30   3.0            1.0            0
Loop time of 0.1 on 1 procs for 10 steps with 3 atoms
"""


def test_extract_quantities(tmp_path: Path) -> None:
    (tmp_path / "log.x").write_text(SYNTHETIC_LOG)
    (tmp_path / "extra.py").write_text(
        "import json\n"
        "def both(run_dir):\n    return {'n': 3, 'name': run_dir.name, 'nested': {'k': 1.5}}\n"
        "def broken(run_dir):\n    raise RuntimeError('no front found')\n")
    cfg = load_config({
        "sweep": {"deck": str(DECK)}, "parameters": {"hc": [1]},
        "quantities": {
            "last": {"thermo": "v_a"}, "first": {"thermo": "v_a", "at": "first"},
            "max_b": {"thermo": "v_b", "at": "max"}, "min_b": {"thermo": "v_b", "at": "min"},
            "mean_a": {"thermo": "v_a", "at": "mean"}, "short": "v_b",
            "up": {"thermo": "v_a", "first_time_above": 0.5},
            "down": {"thermo": "v_b", "first_time_below": 2},
            "never": {"thermo": "v_a", "first_time_above": 2.0},
            "at_step": {"thermo": "v_a", "first_time_above": 0.9, "time": "Step"},
            "block0": {"thermo": "v_a", "block": 0},
            "missing": {"thermo": "v_zzz"},
            "both": {"python": "extra.py:both"}, "broken": {"python": "extra.py:broken"},
        }}, base_dir=tmp_path)
    values, errors = extract_quantities(cfg.quantities, tmp_path, tmp_path / "log.x", tmp_path)
    assert values["last"] == 1.0 and values["first"] == 0.0
    assert values["max_b"] == 3.0 and values["min_b"] == 0.0 and values["short"] == 0.0
    assert values["mean_a"] == pytest.approx((0 + 0.4 + 0.8 + 1.0) / 4)  # repeated row dropped
    assert values["up"] == pytest.approx(1.25)  # between 0.4 at t=1 and 0.8 at t=2
    assert values["down"] == pytest.approx(1.5)
    assert values["never"] is None
    assert values["at_step"] == pytest.approx(25.0)
    assert values["block0"] == 0.8
    assert values["both"] == {"n": 3, "name": tmp_path.name, "nested": {"k": 1.5}}
    assert values["missing"] is None and values["broken"] is None
    assert "thermo column 'v_zzz' not in the log" in errors["missing"]
    assert errors["broken"] == "RuntimeError: no front found"
    assert set(errors) == {"missing", "broken"}
    assert first_crossing(np.array([0.0, 1.0]), np.array([1.0, 1.0]), 0.5, "above") == 0.0


# --------------------------------------------------------------------------- local sweeps

def test_sweep_four_runs_two_workers(four_runs: Path) -> None:
    rows = rows_of(four_runs / "results.csv")
    assert [r["run"] for r in rows] == ["hc=1000.0_threshold=exact", "hc=1000.0_threshold=seed",
                                        "hc=2000.0_threshold=exact", "hc=2000.0_threshold=seed"]
    assert list(rows[0]) == ["run", "hc", "threshold", "status", "melted", "melt_time",
                             "half_time", "peak_T", "wall_time", "error"]
    assert all(r["status"] == "ok" and r["error"] == "" for r in rows)
    by = {(float(r["hc"]), r["threshold"]): r for r in rows}
    for key, row in by.items():
        assert float(row["melted"]) == pytest.approx(1.0)
        assert float(row["wall_time"]) > 0.3  # the pause
    # the melt time is m L / (h_c (T_air - T_m) A): twice as long at half the h_c
    t1, t2 = float(by[1000.0, "exact"]["melt_time"]), float(by[2000.0, "exact"]["melt_time"])
    assert t1 == pytest.approx(2 * t2, rel=0.03)
    assert 1.0 < t1 < 1.3
    for name in by.values():
        run_dir = four_runs / "runs" / name["run"]
        for f in ("sweep_melt.lmp", "sweep_melt.log", "melt.dump", "params.json", RESULT_FILE):
            assert (run_dir / f).is_file(), (run_dir, f)
        res = json.loads((run_dir / RESULT_FILE).read_text())
        assert res["status"] == "ok" and res["error"] is None and res["mode"] == "local"
        assert res["quantities"]["melt_time"] == pytest.approx(float(name["melt_time"]))
    # 2 workers: some runs overlapped in time
    spans = []
    for row in rows:
        res = json.loads((four_runs / "runs" / row["run"] / RESULT_FILE).read_text())
        spans.append((datetime.fromisoformat(res["started"]).timestamp(),
                      datetime.fromisoformat(res["finished"]).timestamp()))
    assert any(a[0] < b[1] and b[0] < a[1] for i, a in enumerate(spans) for b in spans[i + 1:])
    meta, results = load_sweep(four_runs)
    assert meta["parameters"] == {"hc": [1000.0, 2000.0], "threshold": ["exact", "seed"]}
    assert [r["status"] for r in results] == ["ok"] * 4


def test_table_loads_like_pandas(four_runs: Path) -> None:
    """What pandas.read_csv needs: a header, one row per line, numbers as plain floats, empty
    cells for missing values (csv module here: pandas is not installed)."""
    text = (four_runs / "results.csv").read_text()
    lines = text.splitlines()
    assert len(lines) == 5 and text.endswith("\n")
    rows = read_table(four_runs)
    assert len(rows) == 4
    for row in rows:
        for col in ("hc", "melted", "melt_time", "half_time", "peak_T", "wall_time"):
            assert np.isfinite(float(row[col]))
    assert len({len(line.split(",")) for line in lines}) == 1


def test_rerun_keeps_finished_runs(four_runs: Path, tmp_path: Path,
                                   capsys: pytest.CaptureFixture[str]) -> None:
    copy = tmp_path / "out"
    shutil.copytree(four_runs, copy)
    cfg = write_config(tmp_path, FOUR, variables="nsteps = 200\nevery = 1\npause = 0.3")
    before = {p: p.stat().st_mtime_ns for p in copy.glob("runs/*/*.log")}
    assert cli.main(["sweep", str(cfg), "--no-progress"]) == 0
    assert "(0 run now, 4 kept)" in capsys.readouterr().out
    assert {p: p.stat().st_mtime_ns for p in copy.glob("runs/*/*.log")} == before
    # a new quantity is extracted from the logs, without running LAMMPS again
    cfg = write_config(tmp_path, FOUR, variables="nsteps = 200\nevery = 1\npause = 0.3",
                       quantities=QUANTITIES + 'T_end = {thermo = "c_Tmax"}\n')
    assert cli.main(["sweep", str(cfg), "--no-progress"]) == 0
    assert {p: p.stat().st_mtime_ns for p in copy.glob("runs/*/*.log")} == before
    rows = rows_of(copy / "results.csv")
    assert all(float(r["T_end"]) > 290 for r in rows)
    # a changed fixed variable makes the runs stale: they are redone
    cfg = write_config(tmp_path, 'hc = [1000.0]\nthreshold = ["exact"]',
                       variables="nsteps = 150\nevery = 1")
    assert cli.main(["sweep", str(cfg), "--no-progress"]) == 0
    assert "(1 run now, 0 kept)" in capsys.readouterr().out


def test_failing_run_recorded(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = write_config(tmp_path, 'threshold = ["exact", "bogus", "seed"]')
    assert cli.main(["sweep", str(cfg), "--no-progress"]) == 1
    out = capsys.readouterr().out
    assert "failed threshold=bogus: LAMMPS failed" in out and "2 ok, 1 failed" in out
    rows = {r["threshold"]: r for r in rows_of(tmp_path / "out" / "results.csv")}
    assert rows["exact"]["status"] == "ok" and rows["seed"]["status"] == "ok"
    assert rows["bogus"]["status"] == "failed" and rows["bogus"]["melted"] == ""
    assert "'bogus' is not accepted" in rows["bogus"]["error"]
    res = json.loads((tmp_path / "out" / "runs" / "threshold=bogus" / RESULT_FILE).read_text())
    assert res["status"] == "failed" and "\n" not in res["error"] and res["wall_time"] > 0
    # kept on a rerun, redone with --retry-failed (and still failing)
    results = sorted((tmp_path / "out" / "runs").glob(f"*/{RESULT_FILE}"))
    before = {p: p.stat().st_mtime_ns for p in results}
    assert cli.main(["sweep", str(cfg), "--no-progress"]) == 1
    assert {p: p.stat().st_mtime_ns for p in results} == before
    assert cli.main(["sweep", str(cfg), "--no-progress", "--retry-failed"]) == 1
    after = {p.parent.name: p.stat().st_mtime_ns != before[p] for p in results}
    assert after == {"threshold=bogus": True, "threshold=exact": False, "threshold=seed": False}


def test_crashing_worker_fails_only_its_run(tmp_path: Path) -> None:
    """A worker process that dies (here: a quantity's callable kills it) fails its own run
    only; the runs in flight beside it are run again."""
    (tmp_path / "crash.py").write_text(
        "import os, signal\n"
        "def value(run_dir):\n"
        "    if 'hc=2000' in run_dir.name:\n"
        "        os.kill(os.getpid(), signal.SIGKILL)\n"
        "    return 1\n")
    cfg = write_config(tmp_path, "hc = [1000.0, 2000.0, 3000.0]", variables="nsteps = 50",
                       quantities='[quantities]\nx = {python = "crash.py:value"}\n')
    result = sdpdmelt.sweep(cfg, progress=False)
    assert result.failed == ["hc=2000.0"] and result.ok == ["hc=1000.0", "hc=3000.0"]
    failed = next(r for r in result.results if r["status"] == "failed")
    assert "worker process died" in failed["error"]


def _lmp_in(folder: Path) -> list[int]:
    """Pids of processes whose working directory is inside ``folder`` (Linux /proc)."""
    pids = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cwd = os.readlink(proc / "cwd")
        except OSError:
            continue
        if cwd.startswith(str(folder)):
            pids.append(int(proc.name))
    return pids


def test_interrupt_and_resume(tmp_path: Path) -> None:
    cfg = write_config(tmp_path, "hc = [1000.0, 1500.0, 2000.0, 2500.0]", workers=1,
                       variables="nsteps = 200\nevery = 1\npause = 0.8")
    runs = tmp_path / "out" / "runs"
    proc = subprocess.Popen([sys.executable, "-m", "sdpdmelt", "sweep", str(cfg), "--no-progress"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    deadline = time.monotonic() + 60
    while not list(runs.glob(f"*/{RESULT_FILE}")):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "no run finished in 60 s"
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGTERM)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 130 and err == "sdpdmelt: error: interrupted\n", err
    finished = sorted(runs.glob(f"*/{RESULT_FILE}"))
    assert 1 <= len(finished) < 4
    deadline = time.monotonic() + 10  # the killed run's LAMMPS is gone too
    while _lmp_in(runs) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _lmp_in(runs)
    rows = rows_of(tmp_path / "out" / "results.csv")  # written up to the interruption
    assert len(rows) == 4 and sum(r["status"] == "ok" for r in rows) == len(finished)
    kept = {p: (p.stat().st_mtime_ns, (p.parent / "sweep_melt.log").stat().st_mtime_ns)
            for p in finished}

    result = sdpdmelt.sweep(cfg, progress=False)
    assert result.skipped == len(finished) and result.ran == 4 - len(finished)
    assert {p: (p.stat().st_mtime_ns, (p.parent / "sweep_melt.log").stat().st_mtime_ns)
            for p in finished} == kept
    rows = rows_of(tmp_path / "out" / "results.csv")
    assert [r["status"] for r in rows] == ["ok"] * 4
    assert [float(r["hc"]) for r in rows] == [1000.0, 1500.0, 2000.0, 2500.0]
    times = [float(r["melt_time"]) for r in rows]
    assert times == sorted(times, reverse=True)  # faster melting with more heat


def test_api_dict_config_inprocess_launcher(four_runs: Path, tmp_path: Path) -> None:
    """sdpdmelt.sweep with a dict config and launcher = "python" (the lammps module in the
    worker processes) gives the same quantities as the lmp subprocesses."""
    config: dict[str, Any] = {
        "sweep": {"deck": str(DECK), "launcher": "python", "workers": 2},
        "variables": {"nsteps": 200, "every": 1},
        "parameters": {"hc": [1000.0, 2000.0], "threshold": ["exact", "seed"]},
        "quantities": {"melt_time": {"thermo": "f_phase[2]", "first_time_below": 0.5}},
    }
    result = sdpdmelt.sweep(config, out=tmp_path / "api", progress=False)
    assert result.folder == tmp_path / "api" and result.table == tmp_path / "api" / "results.csv"
    assert not result.pending and len(result.ok) == 4
    reference = {r["run"]: float(r["melt_time"]) for r in rows_of(four_runs / "results.csv")}
    for res in result.results:
        assert res["launcher"] == "python"
        # (a second LAMMPS instance in one worker process once read stale kick-state slots of
        # fix sdpd/melt/nve at set-up, about 1 run in 50: fixed, so every run must succeed)
        assert res["status"] == "ok", res["error"]
        assert res["quantities"]["melt_time"] == pytest.approx(reference[res["run"]], rel=1e-12)
    config["parameters"]["threshold"] = ["bogus"]
    failed = sdpdmelt.sweep(config, out=tmp_path / "api2", progress=False)
    assert len(failed.failed) == 2
    assert all("'bogus' is not accepted" in r["error"] for r in failed.results)


# --------------------------------------------------------------------------- partitions

@needs_mpi
def test_partition_mode(four_runs: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
                        ) -> None:
    cfg = write_config(tmp_path, FOUR)
    assert cli.main(["sweep", str(cfg), "--partitions", "2", "--no-progress"]) == 0
    out = tmp_path / "out"
    driver = (out / "partition" / "sweep.lmp").read_text()
    assert "variable sweep_i uloop 4" in driver and "jump SELF sweep_loop" in driver
    assert "Running on 2 partitions" in (out / "partition" / "log.universe").read_text()
    rows = rows_of(out / "results.csv")
    reference = {r["run"]: r for r in rows_of(four_runs / "results.csv")}
    assert [r["run"] for r in rows] == list(reference)
    for row in rows:
        assert row["status"] == "ok"
        for q in ("melted", "melt_time", "half_time", "peak_T"):
            assert float(row[q]) == pytest.approx(float(reference[row["run"]][q]), rel=1e-12)
        res = json.loads((out / "runs" / row["run"] / RESULT_FILE).read_text())
        assert res["mode"] == "partition" and res["wall_time"] >= 0
    capsys.readouterr()
    # nothing left: no command to print
    assert cli.main(["sweep", str(cfg), "--partitions", "2", "--print-command"]) == 0
    assert capsys.readouterr().out == ""
    # resume across modes: two results lost, a local sweep redoes just those
    for row in rows[:2]:
        (out / "runs" / row["run"] / RESULT_FILE).unlink()
    assert cli.main(["sweep", str(cfg), "--no-progress"]) == 0
    assert "(2 run now, 2 kept)" in capsys.readouterr().out


@needs_mpi
def test_partition_failing_run(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """LAMMPS ends a partition job at the first error; the sweep starts it again for the
    runs left, so the failing run is recorded and the others still run."""
    cfg = write_config(tmp_path, 'threshold = ["bogus", "exact", "seed"]')
    assert cli.main(["sweep", str(cfg), "--partitions", "2", "--no-progress"]) == 1
    rows = {r["threshold"]: r for r in rows_of(tmp_path / "out" / "results.csv")}
    assert rows["exact"]["status"] == "ok" and rows["seed"]["status"] == "ok"
    assert rows["bogus"]["status"] == "failed"
    assert "'bogus' is not accepted" in rows["bogus"]["error"]


@needs_mpi
def test_print_command_job_and_collect(tmp_path: Path, capsys: pytest.CaptureFixture[str]
                                       ) -> None:
    """The cluster workflow: print the mpirun command, run it as a job script would, collect."""
    cfg = write_config(tmp_path, FOUR)
    assert cli.main(["sweep", str(cfg), "--partitions", "2", "--print-command"]) == 0
    captured = capsys.readouterr()
    assert captured.out.count("\n") == 1
    argv = shlex.split(captured.out)
    assert argv[:3] == ["mpirun", "-np", "2"] and "-partition" in argv
    assert argv[argv.index("-partition") + 1] == "2x1"
    assert argv[argv.index("-in") + 1] == str(tmp_path / "out" / "partition" / "sweep.lmp")
    assert "--collect" in captured.err
    rows = rows_of(tmp_path / "out" / "results.csv")
    assert [r["status"] for r in rows] == ["pending"] * 4
    job = subprocess.run(argv, cwd=tmp_path, env=run_env(), capture_output=True, text=True,
                         timeout=120)
    assert job.returncode == 0, job.stdout + job.stderr
    assert cli.main(["sweep", str(cfg), "--collect"]) == 0
    rows = rows_of(tmp_path / "out" / "results.csv")
    assert [r["status"] for r in rows] == ["ok"] * 4
    assert all(float(r["melted"]) == pytest.approx(1.0) for r in rows)


# --------------------------------------------------------------------------- plots

def test_sweep_plots(four_runs: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["plot", str(four_runs), "--out", str(tmp_path / "plots")]) == 0
    out = capsys.readouterr().out
    names = sorted(p.name for p in (tmp_path / "plots").iterdir())
    assert names == sorted(f"{q}_vs_{p}.png" for q in ("melted", "melt_time", "half_time",
                                                       "peak_T") for p in ("hc", "threshold"))
    for path in (tmp_path / "plots").iterdir():
        assert_png(path)
        assert f"wrote {path}" in out
    assert cli.main(["plot", str(four_runs), "--x", "hc", "--quantity", "melt_time"]) == 0
    assert_png(four_runs / "plots" / "melt_time_vs_hc.png")
    assert cli.main(["plot", str(four_runs), "--quantity", "nope"]) == 2
    assert "no numeric values of quantity 'nope'" in one_line_error(capsys)
    assert cli.main(["plot", str(four_runs), "--x", "nope"]) == 2
    assert "unknown parameter 'nope'" in one_line_error(capsys)


def test_run_folder_thermo_plot(four_runs: Path, tmp_path: Path,
                                capsys: pytest.CaptureFixture[str]) -> None:
    run_dir = four_runs / "runs" / "hc=1000.0_threshold=exact"
    assert cli.main(["plot", str(run_dir), "--out", str(tmp_path)]) == 0
    assert f"wrote {tmp_path / 'thermo.png'}" in capsys.readouterr().out
    assert_png(tmp_path / "thermo.png")


def test_plot_sweep_without_results(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = write_config(tmp_path, FOUR)
    assert cli.main(["sweep", str(cfg), "--partitions", "2", "--print-command"]) == 0
    capsys.readouterr()
    assert cli.main(["plot", str(tmp_path / "out")]) == 2
    assert "nothing to plot" in one_line_error(capsys)


# --------------------------------------------------------------------------- examples

def test_example_configs_load() -> None:
    configs = sorted(EXAMPLES.glob("*.toml"))
    assert configs, EXAMPLES
    for path in configs:
        cfg = load_config(path)
        assert cfg.runs() and cfg.quantities


def test_errors_are_config_errors(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="config file not found"):
        load_config(tmp_path / "none.toml")
