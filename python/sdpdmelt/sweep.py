"""Parameter sweeps of a LAMMPS deck: locally on a pool of workers, or as one multi-partition
``mpirun`` job on a cluster; one folder and one ``result.json`` per run, a CSV table per sweep.

A sweep is described by a TOML config (every key is documented in doc/python.md)::

    [sweep]
    deck = "in.ice-block"          # the deck template (relative to the config file)
    ranks = 1                      # MPI ranks per run
    workers = 2                    # runs at once (local mode)

    [variables]                    # fixed LAMMPS variables of every run
    dx = 5e-4

    [parameters]                   # swept LAMMPS variables: all combinations (mode = "grid")
    Tplate = [288.15, 293.15]
    c = {start = 1.5, stop = 3.0, num = 2}

    [quantities]                   # what result.json and the table record for each run
    melted = {thermo = "v_melted", at = "last"}
    melt_time = {thermo = "v_nsolid", first_time_below = 0.5}
    budget = {python = "quantities.py:budget_error"}

Parameters and fixed variables reach the deck as index-style variables (``-var NAME VALUE``),
so the deck declares them with ``variable NAME index DEFAULT``.

Layout of the sweep folder::

    OUT/sweep.json                 the expanded sweep (parameters, runs, quantities)
    OUT/results.csv                one row per run: parameters, status, quantities, wall time
    OUT/runs/NAME/                 one run: the deck, params.json, log, dumps, result.json
    OUT/partition/                 partition mode: the generated driver input, partition logs

``sweep(config)`` runs what is missing: runs whose result.json says ``ok`` (for the same deck,
variables and parameters) are kept, failed ones are rerun only with ``retry_failed``. Both
modes write the same files, so a sweep started locally can be finished on a cluster and the
other way round.

Note: ``sdpdmelt.sweep`` (the package attribute) is the function ``sweep``; import the other
names from the module: ``from sdpdmelt.sweep import load_config``.
"""
from __future__ import annotations

import csv
import ctypes
import hashlib
import importlib
import importlib.util
import json
import math
import multiprocessing
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import threading
import time
import tomllib
import warnings
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import datetime, timezone
from itertools import product
from pathlib import Path
from typing import Any

import numpy as np

from .errors import LammpsError, SdpdMeltError
from .logfile import find_errors, read_thermo
from .paths import check_built, lmp_executable, plugin_library, run_env
from .runner import _deck_commands, default_log, run

__all__ = [
    "ConfigError", "Quantity", "SweepConfig", "RunSpec", "SweepResult", "load_config",
    "expand_runs", "extract_quantities", "first_crossing", "sweep", "partition_command",
    "collect", "format_command", "load_sweep", "read_result", "read_table", "write_table",
    "available_cores", "STATUS_OK", "STATUS_FAILED",
    "STATUS_PENDING", "RESULT_FILE", "TABLE_FILE", "SWEEP_FILE",
]

STATUS_OK = "ok"
STATUS_FAILED = "failed"
STATUS_PENDING = "pending"
RESULT_FILE = "result.json"
PARAMS_FILE = "params.json"
SWEEP_FILE = "sweep.json"
TABLE_FILE = "results.csv"
RUNS_DIR = "runs"
PARTITION_DIR = "partition"
#: partition mode: files the generated input writes into a run folder when it starts / ends
STARTED_MARKER = "sweep.started"
DONE_MARKER = "sweep.done"
#: local mode: present while a worker runs the folder
RUNNING_MARKER = ".running"
LOOP_VARIABLE = "sweep_i"

SWEEP_KEYS: dict[str, str] = {
    "deck": "the deck template (required)",
    "output": "the sweep folder (default: CONFIGSTEM_sweep beside the config)",
    "mode": "'grid' (all combinations) or 'list' (i-th values together)",
    "ranks": "MPI ranks per run (default 1)",
    "workers": "runs at once in local mode (default: cores // ranks)",
    "timeout": "seconds per run, local mode (default: none)",
    "oversubscribe": "allow ranks x workers > cores (default false)",
    "launcher": "'lmp' (a subprocess per run) or 'python' (in-process lammps module)",
    "log": "log file name in each run folder (default: log.NAME for in.NAME, else STEM.log)",
    "files": "extra files copied into each run folder",
    "extra_args": "extra LAMMPS command-line arguments",
    "time": "thermo column used as time by first_time_* quantities (default 'Time')",
}
TOP_KEYS = ("sweep", "variables", "parameters", "quantities")
AT_CHOICES = ("last", "first", "max", "min", "mean")
THERMO_QUANTITY_KEYS = ("thermo", "at", "first_time_above", "first_time_below", "time", "block")
RANGE_KEYS = ("start", "stop", "num", "log")
_NAME_RE = re.compile(r"^[A-Za-z_]\w*$")
_BAD_VALUE_RE = re.compile(r"[\s\"'#$&]")
_ERROR_LINE_RE = re.compile(r"^(ERROR.*?\([^()\s]+:\d+\))")

Scalar = str | int | float | bool


class ConfigError(SdpdMeltError):
    """A bad sweep config (one-line message naming the file and the key)."""


def available_cores() -> int:
    """Cores this process may use (its CPU affinity, else os.cpu_count())."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


# --------------------------------------------------------------------------- config

@dataclass(frozen=True)
class Quantity:
    """One recorded quantity: a thermo column reduced or crossed, or a Python callable.

    kind "thermo": ``column`` reduced by ``at`` (last first max min mean), or with
    ``crossing`` = "above"/"below" the first time (``time`` column, linearly interpolated)
    the column reaches ``threshold``; ``block`` picks one thermo block (default: all
    blocks joined). kind "python": ``target`` = "module:function" or "file.py:function",
    called with the run folder.
    """

    name: str
    kind: str
    column: str | None = None
    at: str = "last"
    crossing: str | None = None
    threshold: float | None = None
    time: str | None = None
    block: int | None = None
    target: str | None = None

    def spec(self) -> dict[str, Any]:
        """The definition as a JSON-ready dict (for signatures and sweep.json)."""
        if self.kind == "python":
            return {"python": self.target}
        out: dict[str, Any] = {"thermo": self.column}
        if self.crossing is not None:
            out[f"first_time_{self.crossing}"] = self.threshold
            out["time"] = self.time
        else:
            out["at"] = self.at
        if self.block is not None:
            out["block"] = self.block
        return out


@dataclass(frozen=True)
class RunSpec:
    """One run of a sweep: its position, folder name and parameter values."""

    index: int
    name: str
    params: dict[str, Scalar]


@dataclass
class SweepConfig:
    """A validated sweep config (paths resolved)."""

    deck: Path
    output: Path
    base_dir: Path
    path: Path | None = None
    mode: str = "grid"
    ranks: int = 1
    workers: int | None = None
    timeout: float | None = None
    oversubscribe: bool = False
    launcher: str = "lmp"
    log: str | None = None
    files: list[Path] = field(default_factory=list)
    extra_args: list[str] = field(default_factory=list)
    time: str = "Time"
    variables: dict[str, Scalar] = field(default_factory=dict)
    parameters: dict[str, list[Scalar]] = field(default_factory=dict)
    quantities: dict[str, Quantity] = field(default_factory=dict)

    @property
    def log_name(self) -> str:
        """The log file name inside each run folder."""
        return self.log or default_log(self.deck, Path(".")).name

    def runs(self) -> list[RunSpec]:
        """The runs of the sweep, in order (see expand_runs)."""
        return expand_runs(self)

    def signature(self, params: Mapping[str, Scalar]) -> str:
        """Hash of what determines a run's output: deck, copied files, variables, parameters."""
        h = hashlib.sha256()
        h.update(self.deck.read_bytes())
        for f in self.files:
            h.update(f.name.encode() + b"\0" + f.read_bytes())
        payload = {"variables": {k: _format(v) for k, v in self.variables.items()},
                   "params": {k: _format(v) for k, v in params.items()},
                   "extra_args": self.extra_args}
        h.update(json.dumps(payload, sort_keys=True).encode())
        return h.hexdigest()[:16]

    def quantities_signature(self) -> str:
        """Hash of the quantity definitions (a change re-extracts them from the logs)."""
        spec = {k: q.spec() for k, q in self.quantities.items()}
        spec["__time__"] = self.time  # type: ignore[assignment]
        return hashlib.sha256(json.dumps(spec, sort_keys=True).encode()).hexdigest()[:16]


def _format(value: Scalar) -> str:
    """A value as LAMMPS gets it: bools as 1/0, floats by repr, the rest by str."""
    if isinstance(value, bool):
        return str(int(value))
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _check_keys(table: Mapping[str, Any], allowed: Sequence[str], where: str,
                err: Callable[..., ConfigError]) -> None:
    for key in table:
        if key not in allowed:
            raise err(f"unknown key {key!r} in {where} (allowed: {', '.join(allowed)})")


def _scalar(value: Any, where: str, err: Callable[..., ConfigError]) -> Scalar:
    if isinstance(value, bool) or isinstance(value, (int, float, str)):
        if isinstance(value, float) and not math.isfinite(value):
            raise err(f"{where}: value {value!r} is not finite")
        text = _format(value)
        if not text or _BAD_VALUE_RE.search(text):
            raise err(f"{where}: value {value!r} must be non-empty, without whitespace, quotes, "
                      f"'#', '$' or '&'")
        return value
    raise err(f"{where}: values must be numbers, strings or booleans, got {value!r}")


def _values(name: str, raw: Any, err: Callable[..., ConfigError]) -> list[Scalar]:
    where = f"[parameters] {name}"
    if isinstance(raw, Mapping):
        _check_keys(raw, RANGE_KEYS, where, err)
        missing = [k for k in ("start", "stop", "num") if k not in raw]
        if missing:
            raise err(f"{where}: a range needs start, stop and num (missing {', '.join(missing)})")
        start, stop, num, log = raw["start"], raw["stop"], raw["num"], raw.get("log", False)
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (start, stop)):
            raise err(f"{where}: start and stop must be numbers")
        if not isinstance(num, int) or isinstance(num, bool) or num < 1:
            raise err(f"{where}: num must be an integer >= 1, got {num!r}")
        if not isinstance(log, bool):
            raise err(f"{where}: log must be true or false, got {log!r}")
        if log and (start <= 0 or stop <= 0):
            raise err(f"{where}: a log range needs start and stop > 0")
        grid = np.geomspace(start, stop, num) if log else np.linspace(start, stop, num)
        return [float(f"{v:.12g}") for v in grid]
    if isinstance(raw, list):
        if not raw:
            raise err(f"{where} has no values")
        values = [_scalar(v, where, err) for v in raw]
        texts = [_format(v) for v in values]
        if len(set(texts)) != len(texts):
            raise err(f"{where}: repeated value")
        return values
    return [_scalar(raw, where, err)]


def _quantity(name: str, raw: Any, base_dir: Path, time_default: str,
              err: Callable[..., ConfigError]) -> Quantity:
    where = f"[quantities] {name}"
    if not _NAME_RE.match(name):
        raise err(f"{where}: a quantity name is letters, digits and '_'")
    if isinstance(raw, str):  # shorthand: name = "column" means the last value
        raw = {"thermo": raw}
    if not isinstance(raw, Mapping):
        raise err(f"{where} must be a table such as {{thermo = \"f_phase[1]\", at = \"last\"}}")
    if "python" in raw:
        _check_keys(raw, ("python",), where, err)
        target = raw["python"]
        if not isinstance(target, str) or ":" not in target:
            raise err(f"{where}: python must be \"module:function\" or \"file.py:function\"")
        try:
            _resolve_callable(target, base_dir)
        except SdpdMeltError as exc:
            raise err(f"{where}: {exc}") from None
        return Quantity(name, "python", target=target)
    if "thermo" not in raw:
        raise err(f"{where} needs 'thermo' (a thermo column) or 'python' (module:function)")
    _check_keys(raw, THERMO_QUANTITY_KEYS, where, err)
    column = raw["thermo"]
    if not isinstance(column, str) or not column:
        raise err(f"{where}: thermo must be a column name such as \"f_phase[1]\"")
    crossings = [k for k in ("first_time_above", "first_time_below") if k in raw]
    if len(crossings) > 1 or (crossings and "at" in raw):
        raise err(f"{where}: give one of at, first_time_above, first_time_below")
    block = raw.get("block")
    if block is not None and (not isinstance(block, int) or isinstance(block, bool)):
        raise err(f"{where}: block must be an integer (0 = first, -1 = last)")
    time_col = raw.get("time", time_default)
    if not isinstance(time_col, str) or not time_col:
        raise err(f"{where}: time must be a thermo column name")
    if crossings:
        threshold = raw[crossings[0]]
        if not isinstance(threshold, (int, float)) or isinstance(threshold, bool):
            raise err(f"{where}: {crossings[0]} must be a number")
        return Quantity(name, "thermo", column=column, crossing=crossings[0].split("_")[-1],
                        threshold=float(threshold), time=time_col, block=block)
    at = raw.get("at", "last")
    if at not in AT_CHOICES:
        raise err(f"{where}: at must be one of {', '.join(AT_CHOICES)}, got {at!r}")
    return Quantity(name, "thermo", column=column, at=at, block=block)


def load_config(source: str | Path | Mapping[str, Any], base_dir: str | Path | None = None,
                output: str | Path | None = None) -> SweepConfig:
    """Read and validate a sweep config: a TOML file, or the same structure as a dict.

    Relative paths are taken from the config file's folder (for a dict: ``base_dir``, default
    the current directory). ``output`` overrides ``[sweep] output``. Raises ConfigError (one
    line: file, key, what is wrong) for a missing file, TOML syntax error, unknown key, a
    parameter without values, a bad quantity and so on.
    """
    path: Path | None = None
    if isinstance(source, Mapping):
        data: Mapping[str, Any] = source
        label = "sweep config"
        base = Path(base_dir).expanduser().resolve() if base_dir is not None else Path.cwd()
    else:
        path = Path(source).expanduser()
        label = str(path)
        if not path.is_file():
            raise ConfigError(f"config file not found: {path}")
        try:
            data = tomllib.loads(path.read_text())
        except tomllib.TOMLDecodeError as exc:
            raise ConfigError(f"{label}: TOML syntax error: {exc}") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise ConfigError(f"{label}: cannot read: {exc}") from None
        path = path.resolve()
        base = Path(base_dir).expanduser().resolve() if base_dir is not None else path.parent

    def err(message: str) -> ConfigError:
        return ConfigError(f"{label}: {message}")

    _check_keys(data, TOP_KEYS, "the config", err)
    for key in TOP_KEYS:
        if key in data and not isinstance(data[key], Mapping):
            raise err(f"[{key}] must be a table")
    sw: Mapping[str, Any] = data.get("sweep", {})
    _check_keys(sw, tuple(SWEEP_KEYS), "[sweep]", err)

    def typed(key: str, kind: type | tuple[type, ...], default: Any) -> Any:
        value = sw.get(key, default)
        if value is default:
            return value
        if isinstance(value, bool) and kind is not bool:
            raise err(f"[sweep] {key} has the wrong type: {value!r}")
        if not isinstance(value, kind):
            raise err(f"[sweep] {key} has the wrong type: {value!r}")
        return value

    deck_raw = typed("deck", str, None)
    if deck_raw is None:
        raise err("[sweep] deck is missing (the LAMMPS deck template)")
    deck = (base / Path(deck_raw).expanduser()).resolve()
    if not deck.is_file():
        raise err(f"[sweep] deck not found: {deck}")
    mode = typed("mode", str, "grid")
    if mode not in ("grid", "list"):
        raise err(f"[sweep] mode must be 'grid' or 'list', got {mode!r}")
    ranks = typed("ranks", int, 1)
    if ranks < 1:
        raise err(f"[sweep] ranks must be >= 1, got {ranks}")
    workers = typed("workers", int, None)
    if workers is not None and workers < 1:
        raise err(f"[sweep] workers must be >= 1, got {workers}")
    timeout = typed("timeout", (int, float), None)
    if timeout is not None and not timeout > 0:
        raise err(f"[sweep] timeout must be > 0 seconds, got {timeout}")
    oversubscribe = typed("oversubscribe", bool, False)
    launcher = typed("launcher", str, "lmp")
    if launcher not in ("lmp", "python"):
        raise err(f"[sweep] launcher must be 'lmp' or 'python', got {launcher!r}")
    if launcher == "python" and ranks != 1:
        raise err("[sweep] launcher = 'python' runs LAMMPS in-process: ranks must be 1")
    if launcher == "python" and timeout is not None:
        raise err("[sweep] timeout needs launcher = 'lmp' (an in-process run cannot be killed)")
    log = typed("log", str, None)
    if log is not None and (not log or "/" in log or log in (RESULT_FILE, PARAMS_FILE)):
        raise err(f"[sweep] log must be a plain file name, got {log!r}")
    files_raw = typed("files", list, [])
    files: list[Path] = []
    for f in files_raw:
        if not isinstance(f, str):
            raise err(f"[sweep] files must be a list of paths, got {f!r}")
        fp = (base / Path(f).expanduser()).resolve()
        if not fp.is_file():
            raise err(f"[sweep] files: not found: {fp}")
        files.append(fp)
    extra_args = typed("extra_args", list, [])
    if not all(isinstance(a, str) for a in extra_args):
        raise err("[sweep] extra_args must be a list of strings")
    time_col = typed("time", str, "Time")
    out_raw = output if output is not None else typed("output", str, None)
    if out_raw is None:
        out_dir = base / f"{path.stem if path else 'sweep'}_sweep"
    else:
        out_dir = base / Path(out_raw).expanduser()

    variables: dict[str, Scalar] = {}
    for name, value in data.get("variables", {}).items():
        if not _NAME_RE.match(name):
            raise err(f"[variables] {name!r} is not a LAMMPS variable name")
        variables[name] = _scalar(value, f"[variables] {name}", err)
    parameters: dict[str, list[Scalar]] = {}
    for name, raw in data.get("parameters", {}).items():
        if not _NAME_RE.match(name):
            raise err(f"[parameters] {name!r} is not a LAMMPS variable name")
        if name in variables:
            raise err(f"{name!r} is both in [variables] and in [parameters]")
        if name == LOOP_VARIABLE:
            raise err(f"[parameters] {name!r} is reserved for partition mode")
        parameters[name] = _values(name, raw, err)
    if not parameters:
        raise err("[parameters] is missing or empty: name at least one swept variable")
    if mode == "list":
        lengths = {n: len(v) for n, v in parameters.items()}
        if len(set(lengths.values())) > 1:
            raise err("mode = 'list' needs the same number of values for every parameter, got "
                      + ", ".join(f"{n}: {k}" for n, k in lengths.items()))
    quantities = {name: _quantity(name, raw, base, time_col, err)
                  for name, raw in data.get("quantities", {}).items()}
    reserved = {"run", "status", "wall_time", "error"} | set(parameters)
    clash = sorted(reserved & set(quantities))
    if clash:
        raise err(f"[quantities] {clash[0]!r} clashes with a parameter or a table column")

    cfg = SweepConfig(
        deck=deck, output=out_dir.resolve(), base_dir=base, path=path, mode=mode, ranks=ranks,
        workers=workers, timeout=float(timeout) if timeout is not None else None,
        oversubscribe=oversubscribe, launcher=launcher, log=log, files=files,
        extra_args=list(extra_args), time=time_col, variables=variables, parameters=parameters,
        quantities=quantities,
    )
    _warn_unused(cfg)
    return cfg


def _warn_unused(cfg: SweepConfig) -> None:
    """Warn about parameters the deck never mentions (a typo, or used only by an include)."""
    text = cfg.deck.read_text(errors="replace")
    for name in cfg.parameters:
        pattern = rf"\$\{{{name}\}}|\bv_{name}\b" + (rf"|\${name}" if len(name) == 1 else "")
        if not re.search(pattern, text):
            warnings.warn(f"parameter {name!r} is not used in {cfg.deck.name} "
                          f"(no ${{{name}}} or v_{name})", stacklevel=3)


def _folder_name(params: Mapping[str, Scalar]) -> str:
    parts = [f"{k}={_format(v)}" for k, v in params.items()]
    return re.sub(r"[^A-Za-z0-9._=+-]", "_", "_".join(parts))


def expand_runs(cfg: SweepConfig) -> list[RunSpec]:
    """The runs: the grid (first parameter slowest) or the zipped lists, named from the
    parameters (``hc=1000.0_threshold=exact``; a hash is appended when names would clash or
    be longer than 120 characters)."""
    names = list(cfg.parameters)
    if cfg.mode == "grid":
        combos = list(product(*cfg.parameters.values()))
    else:
        combos = list(zip(*cfg.parameters.values()))
    runs: list[RunSpec] = []
    seen: set[str] = set()
    for i, combo in enumerate(combos):
        params = dict(zip(names, combo))
        name = _folder_name(params)
        if len(name) > 120 or name in seen:
            digest = hashlib.sha256(json.dumps({k: _format(v) for k, v in params.items()})
                                    .encode()).hexdigest()[:8]
            name = f"{name[:100]}-{digest}"
        seen.add(name)
        runs.append(RunSpec(i, name, params))
    return runs


# --------------------------------------------------------------------------- quantities

_CALLABLES: dict[tuple[str, str], Callable[[Path], Any]] = {}


def _resolve_callable(target: str, base_dir: Path) -> Callable[[Path], Any]:
    """Import "module:function" or "path/file.py:function" (relative to base_dir)."""
    key = (target, str(base_dir))
    if key in _CALLABLES:
        return _CALLABLES[key]
    module_name, _, func_name = target.rpartition(":")
    if not module_name or not func_name:
        raise SdpdMeltError(f"{target!r} is not \"module:function\"")
    try:
        if module_name.endswith(".py"):
            file = (base_dir / module_name).resolve()
            if not file.is_file():
                raise SdpdMeltError(f"{file} not found")
            mod_id = "sdpdmelt_quantities_" + hashlib.sha256(str(file).encode()).hexdigest()[:8]
            spec = importlib.util.spec_from_file_location(mod_id, file)
            assert spec is not None and spec.loader is not None
            module = importlib.util.module_from_spec(spec)
            sys.modules[mod_id] = module
            spec.loader.exec_module(module)
        else:
            added = str(base_dir) not in sys.path
            if added:
                sys.path.insert(0, str(base_dir))
            try:
                module = importlib.import_module(module_name)
            finally:
                if added:
                    sys.path.remove(str(base_dir))
    except SdpdMeltError:
        raise
    except Exception as exc:  # noqa: BLE001 - any import failure of user code
        raise SdpdMeltError(f"cannot import {module_name}: {type(exc).__name__}: {exc}") from None
    func = getattr(module, func_name, None)
    if not callable(func):
        raise SdpdMeltError(f"{module_name} has no function {func_name!r}")
    _CALLABLES[key] = func
    return func


def _jsonable(value: Any) -> Any:
    """Numbers, strings, bools, None, lists and dicts of them; NaN and inf become None."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, Path):
        return str(value)
    raise SdpdMeltError(f"returned {type(value).__name__}, not a number, string, list or dict")


def _join_blocks(blocks: Sequence[Mapping[str, np.ndarray]], columns: Sequence[str]
                 ) -> dict[str, np.ndarray]:
    usable = [b for b in blocks if all(c in b for c in columns) and len(b[columns[0]])]
    out: dict[str, list[np.ndarray]] = {c: [] for c in columns}
    last_step: float | None = None
    for b in usable:
        start = 0
        if "Step" in b and last_step is not None and len(b["Step"]) and b["Step"][0] == last_step:
            start = 1  # a later run repeats the previous block's last row
        for c in columns:
            out[c].append(np.asarray(b[c], dtype=float)[start:])
        if "Step" in b and len(b["Step"]):
            last_step = b["Step"][-1]
    return {c: np.concatenate(v) if v else np.array([]) for c, v in out.items()}


def first_crossing(time: np.ndarray, values: np.ndarray, threshold: float,
                   direction: str) -> float | None:
    """First time ``values`` reaches ``threshold`` going ``direction`` ("above": >=, "below":
    <=), linearly interpolated between the rows around it; None if it never does."""
    time = np.asarray(time, dtype=float)
    values = np.asarray(values, dtype=float)
    hit = np.flatnonzero(values >= threshold if direction == "above" else values <= threshold)
    if not len(hit):
        return None
    i = int(hit[0])
    if i == 0 or values[i] == values[i - 1]:
        return float(time[i])
    frac = min(max((threshold - values[i - 1]) / (values[i] - values[i - 1]), 0.0), 1.0)
    return float(time[i - 1] + frac * (time[i] - time[i - 1]))


def _thermo_quantity(q: Quantity, blocks: list[dict[str, np.ndarray]]) -> Any:
    assert q.column is not None
    columns = [q.column] + ([q.time] if q.crossing and q.time != q.column else [])
    if q.block is not None:
        try:
            chosen = [blocks[q.block]]
        except IndexError:
            raise SdpdMeltError(f"block {q.block} does not exist (the log has {len(blocks)} "
                                f"thermo blocks)") from None
    else:
        chosen = blocks
    present = [c for c in columns if any(c in b for b in chosen)]
    if len(present) < len(columns):
        missing = next(c for c in columns if c not in present)
        have = sorted({k for b in chosen for k in b})
        raise SdpdMeltError(f"thermo column {missing!r} not in the log (columns: "
                            f"{' '.join(have) or 'none'})")
    data = _join_blocks(chosen, columns)
    values = data[q.column]
    if not len(values):
        raise SdpdMeltError(f"no thermo rows with {' and '.join(columns)}")
    if q.crossing:
        assert q.time is not None and q.threshold is not None
        return first_crossing(data[q.time], values, q.threshold, q.crossing)
    reduce = {"last": lambda v: v[-1], "first": lambda v: v[0], "max": np.nanmax,
              "min": np.nanmin, "mean": np.nanmean}[q.at]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN columns give None
        return _jsonable(float(reduce(values)))


def extract_quantities(quantities: Mapping[str, Quantity], run_dir: Path, log: Path,
                       base_dir: Path) -> tuple[dict[str, Any], dict[str, str]]:
    """Evaluate the quantities of one run: (name -> value, name -> error message).

    A quantity that cannot be evaluated (missing column, an exception in a callable) gets the
    value None and an error; the others are still evaluated.
    """
    values: dict[str, Any] = {}
    errors: dict[str, str] = {}
    blocks: list[dict[str, np.ndarray]] | None = None
    for name, q in quantities.items():
        try:
            if q.kind == "python":
                assert q.target is not None
                values[name] = _jsonable(_resolve_callable(q.target, base_dir)(run_dir))
            else:
                if blocks is None:
                    if not log.is_file():
                        raise SdpdMeltError(f"log {log.name} not found")
                    blocks = read_thermo(log)
                values[name] = _thermo_quantity(q, blocks)
        except Exception as exc:  # noqa: BLE001 - user callables may raise anything
            values[name] = None
            text = str(exc) if isinstance(exc, SdpdMeltError) else f"{type(exc).__name__}: {exc}"
            errors[name] = " ".join(text.split())
    return values, errors


# --------------------------------------------------------------------------- run folders

def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="milliseconds")


def _write_json(path: Path, data: Mapping[str, Any]) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2) + "\n")
    os.replace(tmp, path)


def read_result(run_dir: Path) -> dict[str, Any] | None:
    """The run's result.json, or None when it is missing or unreadable."""
    try:
        data = json.loads((run_dir / RESULT_FILE).read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def _prepare_run_dir(cfg: SweepConfig, spec: RunSpec, run_dir: Path) -> Path:
    """Empty the run folder, copy the deck and the extra files in, write params.json."""
    if run_dir.exists():
        shutil.rmtree(run_dir)
    run_dir.mkdir(parents=True)
    deck = run_dir / cfg.deck.name
    shutil.copy2(cfg.deck, deck)
    for f in cfg.files:
        shutil.copy2(f, run_dir / f.name)
    _write_json(run_dir / PARAMS_FILE, {"index": spec.index, "run": spec.name,
                                        "params": spec.params, "variables": cfg.variables})
    return deck


def _one_line_error(text: str) -> str:
    """The ERROR lines of LAMMPS output, cut after their (file:line), joined in one line."""
    lines = []
    for line in find_errors(text):
        m = _ERROR_LINE_RE.match(line)
        lines.append(m.group(1) if m else line)
    return " ".join("; ".join(lines).split())


def _base_result(cfg: SweepConfig, spec: RunSpec, mode: str) -> dict[str, Any]:
    return {
        "run": spec.name, "index": spec.index, "params": spec.params,
        "status": STATUS_PENDING, "error": None, "wall_time": None, "quantities": {},
        "quantity_errors": {}, "mode": mode, "launcher": cfg.launcher if mode == "local" else
        "lmp", "ranks": cfg.ranks, "log": cfg.log_name, "started": None, "finished": None,
        "signature": cfg.signature(spec.params),
        "quantities_signature": cfg.quantities_signature(),
    }


def _finish_result(cfg: SweepConfig, result: dict[str, Any], run_dir: Path) -> dict[str, Any]:
    """Add the quantities (for an ok run), the time stamp; write result.json."""
    if result["status"] == STATUS_OK:
        values, errors = extract_quantities(cfg.quantities, run_dir, run_dir / cfg.log_name,
                                            cfg.base_dir)
        result["quantities"], result["quantity_errors"] = values, errors
    result["finished"] = _now()
    _write_json(run_dir / RESULT_FILE, result)
    return result


# --------------------------------------------------------------------------- local workers

class _Terminated(BaseException):
    """SIGTERM/SIGINT inside a worker task (BaseException: runner.run kills LAMMPS on it)."""


_IN_TASK = False


def _worker_signal(signum: int, frame: Any) -> None:
    if _IN_TASK:
        raise _Terminated()
    os._exit(128 + signum)


def _worker_init() -> None:
    """Worker set-up: die with the sweep (Linux), turn SIGTERM/SIGINT into clean kills."""
    signal.signal(signal.SIGTERM, _worker_signal)
    signal.signal(signal.SIGINT, _worker_signal)
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG: SIGTERM when the sweep dies
        except (OSError, AttributeError):
            pass
    # the parent may have died before prctl
    if os.getppid() == 1:
        os._exit(143)


def _run_inprocess(deck: Path, run_dir: Path, log: Path, variables: Mapping[str, Scalar],
                   extra_args: Sequence[str]) -> None:
    """Run the deck with the ``lammps`` Python module in this (worker) process."""
    try:
        from lammps import lammps
    except ImportError as exc:
        raise SdpdMeltError(f"launcher = 'python' needs the lammps Python module: {exc}") from None
    os.environ.update(run_env())  # the plugin path, read by LAMMPS when the instance starts
    os.chdir(run_dir)
    args = ["-log", str(log), "-screen", "none"]
    for name, value in variables.items():
        args += ["-var", name, _format(value)]
    lmp = lammps(cmdargs=args + list(extra_args))
    try:
        lmp.file(str(deck))
    except Exception as exc:  # noqa: BLE001 - the module raises plain Exception
        text = log.read_text(errors="replace") if log.is_file() else ""
        errors = find_errors(text) or [" ".join(str(exc).split())]
        raise LammpsError(errors, log) from None
    finally:
        lmp.close()


def _run_one(cfg: SweepConfig, spec: RunSpec, run_dir: Path) -> dict[str, Any]:
    """Worker task: prepare the folder, run LAMMPS, write result.json; returns its contents."""
    global _IN_TASK
    _IN_TASK = True
    try:
        deck = _prepare_run_dir(cfg, spec, run_dir)
        (run_dir / RUNNING_MARKER).touch()
        result = _base_result(cfg, spec, "local")
        variables = {**cfg.variables, **spec.params}
        log = run_dir / cfg.log_name
        result["started"] = _now()
        t0 = time.perf_counter()
        try:
            if cfg.launcher == "python":
                _run_inprocess(deck, run_dir, log, variables, cfg.extra_args)
            else:
                run(deck, np=cfg.ranks, variables=dict(variables), workdir=run_dir, log=log,
                    extra_args=cfg.extra_args, timeout=cfg.timeout)
            result["status"] = STATUS_OK
        except (SdpdMeltError, OSError) as exc:
            result["status"] = STATUS_FAILED
            if isinstance(exc, LammpsError):  # the message without the log path
                errors = [_one_line_error(e) or e for e in exc.errors]
                exc = LammpsError(errors, None, exc.returncode, exc.last_input, exc.detail)
            result["error"] = " ".join(str(exc).split())
        result["wall_time"] = round(time.perf_counter() - t0, 4)
        result = _finish_result(cfg, result, run_dir)
        (run_dir / RUNNING_MARKER).unlink(missing_ok=True)
        return result
    except _Terminated:
        os._exit(143)  # runner.run has killed LAMMPS; no result: the run stays pending
    finally:
        _IN_TASK = False


class _Interrupted(KeyboardInterrupt):
    """SIGTERM in the sweep's main process."""


@contextmanager
def _sigterm_as_interrupt() -> Iterator[None]:
    """In the main thread, turn SIGTERM into KeyboardInterrupt while the sweep runs."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, frame: Any) -> None:
        raise _Interrupted()

    old = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def _progress_bar(total: int, initial: int, enabled: bool | None, desc: str) -> Any:
    from tqdm import tqdm

    class _Bar(tqdm):  # type: ignore[misc, type-arg]
        monitor_interval = 0  # no monitor thread: workers may be forked later

    if enabled is None:
        enabled = sys.stderr.isatty()
    return _Bar(total=total, initial=initial, desc=desc, unit="run", disable=not enabled,
                dynamic_ncols=True, file=sys.stderr)


def _stop_executor(executor: ProcessPoolExecutor) -> None:
    """Cancel what has not started and terminate the workers (they kill their LAMMPS)."""
    procs = list((getattr(executor, "_processes", None) or {}).values())
    executor.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        try:
            p.terminate()
        except (OSError, ValueError, AttributeError):
            pass
    for p in procs:
        p.join(timeout=10)


def _pool_round(cfg: SweepConfig, folder: Path, batch: list[RunSpec], workers: int, ctx: Any,
                bar: Any, on_result: Callable[[RunSpec, dict[str, Any]], None]) -> set[str]:
    """Run ``batch`` on a fresh pool; the names of the runs done (all of them unless a worker
    died: the executor then stops every worker)."""
    for spec in batch:
        (folder / RUNS_DIR / spec.name / RUNNING_MARKER).unlink(missing_ok=True)
    executor = ProcessPoolExecutor(max_workers=min(workers, len(batch)), mp_context=ctx,
                                   initializer=_worker_init)
    futures: dict[Future[dict[str, Any]], RunSpec] = {}
    done_names: set[str] = set()
    try:
        for spec in batch:
            futures[executor.submit(_run_one, cfg, spec, folder / RUNS_DIR / spec.name)] = spec
        pending = set(futures)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                spec = futures[fut]
                try:
                    result = fut.result()
                except BrokenProcessPool:
                    continue
                except Exception as exc:  # noqa: BLE001 - a bug must not stop the sweep
                    result = _base_result(cfg, spec, "local")
                    result["status"] = STATUS_FAILED
                    result["error"] = " ".join(f"internal error: {exc!r}".split())
                    run_dir = folder / RUNS_DIR / spec.name
                    run_dir.mkdir(parents=True, exist_ok=True)
                    result = _finish_result(cfg, result, run_dir)
                done_names.add(spec.name)
                on_result(spec, result)
                bar.update(1)
    except BaseException:
        _stop_executor(executor)
        raise
    executor.shutdown(wait=True)
    return done_names


def _run_local(cfg: SweepConfig, folder: Path, todo: list[RunSpec], workers: int,
               bar: Any, on_result: Callable[[RunSpec, dict[str, Any]], None]) -> None:
    """Run ``todo`` on a process pool of ``workers``; on_result after each run.

    If a worker process dies (a crash in in-process LAMMPS or in a quantity's callable), the
    pool stops all its workers; the runs they had started are then run again one at a time,
    so that only the one that crashes is recorded as failed.
    """
    methods = multiprocessing.get_all_start_methods()
    ctx = multiprocessing.get_context("fork" if "fork" in methods else "spawn")
    remaining = list(todo)
    suspects: list[RunSpec] = []
    while remaining or suspects:
        alone = bool(suspects)
        batch = [suspects.pop(0)] if alone else list(remaining)
        done = _pool_round(cfg, folder, batch, 1 if alone else workers, ctx, bar, on_result)
        if not alone:
            remaining = [s for s in remaining if s.name not in done]
        left = [s for s in batch if s.name not in done]
        started = [s for s in left if (folder / RUNS_DIR / s.name / RUNNING_MARKER).is_file()]
        if alone and left:  # it crashed on its own
            spec = left[0]
            result = _base_result(cfg, spec, "local")
            result["status"] = STATUS_FAILED
            result["error"] = "the worker process died while running it (a crash?)"
            run_dir = folder / RUNS_DIR / spec.name
            run_dir.mkdir(parents=True, exist_ok=True)
            result = _finish_result(cfg, result, run_dir)
            (run_dir / RUNNING_MARKER).unlink(missing_ok=True)
            on_result(spec, result)
            bar.update(1)
        elif left:
            if not started:  # died before any run started: do not loop forever
                started = left[:1]
            suspects += started
            remaining = [s for s in remaining if s not in started]


# --------------------------------------------------------------------------- partition mode

def _lmp_quote(text: str) -> str:
    if '"' in text or "$" in text:
        raise SdpdMeltError(f"path {text!r} contains '\"' or '$': LAMMPS cannot quote it")
    return f'"{text}"'


def _deck_variable_names(deck: Path) -> list[str]:
    names: list[str] = []
    for cmd in _deck_commands(deck):
        words = cmd.split()
        if len(words) >= 3 and words[0] == "variable" and words[1] not in names:
            names.append(words[1])
    return names


def _partition_input(cfg: SweepConfig, folder: Path, todo: list[RunSpec]) -> Path:
    """Write partition/sweep.lmp (the uloop driver) and partition/run_I.lmp (one per run)."""
    pdir = folder / PARTITION_DIR
    if pdir.exists():
        shutil.rmtree(pdir)
    pdir.mkdir(parents=True)
    names_to_reset = [n for n in _deck_variable_names(cfg.deck) if n != LOOP_VARIABLE]
    for i, spec in enumerate(todo, start=1):
        run_dir = folder / RUNS_DIR / spec.name
        deck = _prepare_run_dir(cfg, spec, run_dir)
        variables = {**cfg.variables, **spec.params}
        lines = [
            f"# sdpdmelt sweep: run {spec.index} ({spec.name})",
            f"shell cd {_lmp_quote(str(run_dir))}",
            f'print "{_now()}" file {STARTED_MARKER} screen no',
            f"log {_lmp_quote(str(run_dir / cfg.log_name))}",
            "# a fresh start: the deck's own variables are deleted, the sweep's set",
        ]
        for name in dict.fromkeys(names_to_reset + list(variables)):
            lines.append(f"variable {name} delete")
        for name, value in variables.items():
            lines.append(f"variable {name} index {_format(value)}")
        lines += [
            f"include {_lmp_quote(str(deck))}",
            f'print "done" file {DONE_MARKER} screen no',
            "log none",
            f"shell cd {_lmp_quote(str(pdir))}",
            "",
        ]
        (pdir / f"run_{i}.lmp").write_text("\n".join(lines))
    driver = pdir / "sweep.lmp"
    driver.write_text("\n".join([
        f"# sdpdmelt sweep: {len(todo)} runs of {cfg.deck.name}, handed out to the partitions",
        "# by the uloop variable (each partition takes the next run when it is free)",
        f"plugin load {_lmp_quote(str(plugin_library()))}",
        "# the job may start anywhere: work here (the uloop counter file lives here too)",
        f"shell cd {_lmp_quote(str(pdir))}",
        f"variable {LOOP_VARIABLE} uloop {len(todo)}",
        "label sweep_loop",
        # relative: LAMMPS does not substitute variables inside quotes (each run's file
        # goes back to this folder)
        f"include run_${{{LOOP_VARIABLE}}}.lmp",
        "clear",
        f"next {LOOP_VARIABLE}",
        "jump SELF sweep_loop",
        "",
    ]))
    _write_json(pdir / "runs.json", {str(i): s.name for i, s in enumerate(todo, start=1)})
    return driver


def _partition_argv(cfg: SweepConfig, folder: Path, driver: Path, partitions: int,
                    mpirun: str, local: bool) -> list[str]:
    """The job's command line; ``local``: for this machine (OpenMPI's --oversubscribe when
    there are more ranks than cores)."""
    pdir = folder / PARTITION_DIR
    nprocs = partitions * cfg.ranks
    cmd = [mpirun, "-np", str(nprocs)]
    if local and nprocs > available_cores():
        cmd.append("--oversubscribe")
    cmd += [str(lmp_executable()), "-partition", f"{partitions}x{cfg.ranks}", "-in", str(driver),
            "-log", str(pdir / "log.universe"), "-plog", str(pdir / "log.partition"),
            "-pscreen", str(pdir / "screen")]
    return cmd + cfg.extra_args


def _collect_partition_run(cfg: SweepConfig, spec: RunSpec, run_dir: Path
                           ) -> dict[str, Any] | None:
    """Result of a run of a partition job from its markers and log (None: not finished)."""
    started, done = run_dir / STARTED_MARKER, run_dir / DONE_MARKER
    if not started.is_file():
        return None
    log = run_dir / cfg.log_name
    text = log.read_text(errors="replace") if log.is_file() else ""
    result = _base_result(cfg, spec, "partition")
    result["started"] = datetime.fromtimestamp(started.stat().st_mtime, timezone.utc).isoformat(
        timespec="milliseconds")
    if done.is_file():
        result["status"] = STATUS_OK
        result["wall_time"] = round(max(0.0, done.stat().st_mtime - started.stat().st_mtime), 4)
    else:
        error = _one_line_error(text)
        if not error:
            return None  # killed with the job (another run's error, or the job's time limit)
        result["status"] = STATUS_FAILED
        result["error"] = f"LAMMPS failed: {error}"
    return _finish_result(cfg, result, run_dir)


# --------------------------------------------------------------------------- tables

def _flatten(prefix: str, value: Any, out: dict[str, Any]) -> None:
    if isinstance(value, Mapping):
        for k, v in value.items():
            _flatten(f"{prefix}.{k}", v, out)
    elif isinstance(value, list):
        out[prefix] = json.dumps(value)
    else:
        out[prefix] = value


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    return str(value)


def write_table(path: Path, runs: Sequence[RunSpec], results: Mapping[str, Mapping[str, Any]],
                parameters: Sequence[str], quantities: Sequence[str]) -> Path:
    """The CSV table: run, parameters, status, quantities (dicts flattened as name.key),
    wall_time, error. Empty cells for missing values; loads with ``pandas.read_csv``."""
    rows: list[dict[str, Any]] = []
    q_columns: list[str] = []
    for spec in runs:
        res = results.get(spec.name) or {"status": STATUS_PENDING}
        row: dict[str, Any] = {"run": spec.name, **spec.params, "status": res.get("status")}
        flat: dict[str, Any] = {}
        for name in quantities:
            _flatten(name, (res.get("quantities") or {}).get(name), flat)
        for col in flat:
            if col not in q_columns:
                q_columns.append(col)
        row.update(flat)
        errors = [res["error"]] if res.get("error") else []
        errors += [f"{k}: {v}" for k, v in (res.get("quantity_errors") or {}).items()]
        row["wall_time"] = res.get("wall_time")
        row["error"] = "; ".join(errors) or None
        rows.append(row)
    header = ["run", *parameters, "status", *q_columns, "wall_time", "error"]
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="") as fh:
        writer = csv.writer(fh, lineterminator="\n")
        writer.writerow(header)
        for row in rows:
            writer.writerow([_cell(row.get(col)) for col in header])
    os.replace(tmp, path)
    return path


def read_table(path: str | Path) -> list[dict[str, str]]:
    """The rows of a results.csv as dicts of strings (csv module; pandas.read_csv also works)."""
    path = Path(path)
    if path.is_dir():
        path = path / TABLE_FILE
    if not path.is_file():
        raise SdpdMeltError(f"results table not found: {path}")
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


# --------------------------------------------------------------------------- the sweep

@dataclass
class SweepResult:
    """What a sweep call left: the folder, the table and one result dict per run."""

    folder: Path
    table: Path
    results: list[dict[str, Any]]
    ran: int = 0
    skipped: int = 0
    command: list[str] | None = None

    def _with(self, status: str) -> list[str]:
        return [r["run"] for r in self.results if r.get("status") == status]

    @property
    def ok(self) -> list[str]:
        """Names of the runs that finished."""
        return self._with(STATUS_OK)

    @property
    def failed(self) -> list[str]:
        """Names of the runs that failed."""
        return self._with(STATUS_FAILED)

    @property
    def pending(self) -> list[str]:
        """Names of the runs not done (yet)."""
        return self._with(STATUS_PENDING)

    def summary(self) -> str:
        """One line: counts and the table's path."""
        n = len(self.results)
        parts = [f"{len(self.ok)} ok", f"{len(self.failed)} failed"]
        if self.pending:
            parts.append(f"{len(self.pending)} pending")
        return (f"sweep {self.folder}: {n} runs ({self.ran} run now, {self.skipped} kept): "
                f"{', '.join(parts)}; table: {self.table}")


class _State:
    """The sweep folder's results, kept in sync with sweep.json and the table."""

    def __init__(self, cfg: SweepConfig) -> None:
        self.cfg = cfg
        self.folder = cfg.output
        self.runs = cfg.runs()
        self.results: dict[str, dict[str, Any]] = {}
        (self.folder / RUNS_DIR).mkdir(parents=True, exist_ok=True)
        _write_json(self.folder / SWEEP_FILE, {
            "version": 1,
            "config": str(cfg.path) if cfg.path else None,
            "deck": str(cfg.deck),
            "mode": cfg.mode,
            "ranks": cfg.ranks,
            "variables": cfg.variables,
            "parameters": cfg.parameters,
            "quantities": {k: q.spec() for k, q in cfg.quantities.items()},
            "log": cfg.log_name,
            "table": TABLE_FILE,
            "runs": [{"index": r.index, "run": r.name, "params": r.params} for r in self.runs],
        })
        for spec in self.runs:
            res = read_result(self.run_dir(spec))
            if res is not None and res.get("signature") == cfg.signature(spec.params):
                self.results[spec.name] = res

    def run_dir(self, spec: RunSpec) -> Path:
        return self.folder / RUNS_DIR / spec.name

    def reload(self) -> None:
        """Pick up result.json files written but not yet recorded (a worker can finish a run
        just before an interruption reaches the main process)."""
        for spec in self.runs:
            if self.status(spec) == STATUS_PENDING:
                res = read_result(self.run_dir(spec))
                if res is not None and res.get("signature") == self.cfg.signature(spec.params):
                    self.results[spec.name] = res

    def status(self, spec: RunSpec) -> str:
        return str(self.results.get(spec.name, {}).get("status", STATUS_PENDING))

    def refresh_quantities(self) -> None:
        """Re-extract the quantities of kept ok runs when their definitions changed."""
        sig = self.cfg.quantities_signature()
        for spec in self.runs:
            res = self.results.get(spec.name)
            if res and res.get("status") == STATUS_OK and res.get("quantities_signature") != sig:
                res["quantities_signature"] = sig
                self.results[spec.name] = _finish_result(self.cfg, res, self.run_dir(spec))

    def todo(self, retry_failed: bool) -> list[RunSpec]:
        keep = {STATUS_OK} | (set() if retry_failed else {STATUS_FAILED})
        return [s for s in self.runs if self.status(s) not in keep]

    def record(self, spec: RunSpec, result: dict[str, Any]) -> None:
        self.results[spec.name] = result
        self.write_table()

    def write_table(self) -> Path:
        return write_table(self.folder / TABLE_FILE, self.runs, self.results,
                           list(self.cfg.parameters), list(self.cfg.quantities))

    def result(self, ran: int, skipped: int, command: list[str] | None = None) -> SweepResult:
        table = self.write_table()
        rows = []
        for spec in self.runs:
            res = self.results.get(spec.name)
            rows.append(res if res is not None else {"run": spec.name, "index": spec.index,
                                                     "params": spec.params,
                                                     "status": STATUS_PENDING})
        return SweepResult(self.folder, table, rows, ran, skipped, command)


def _check_cores(cfg: SweepConfig, nprocs: int, what: str, oversubscribe: bool) -> None:
    cores = available_cores()
    if nprocs <= cores:
        return
    message = f"{cfg.path or 'sweep config'}: {what} = {nprocs} MPI ranks at once on {cores} cores"
    if not oversubscribe:
        raise ConfigError(f"{message}: lower workers or ranks, or pass --oversubscribe "
                          f"(oversubscribe = true)")
    print(f"sdpdmelt: warning: {message} (oversubscribed)", file=sys.stderr)


def _as_config(config: str | Path | Mapping[str, Any] | SweepConfig,
               out: str | Path | None) -> SweepConfig:
    if isinstance(config, SweepConfig):
        if out is not None:
            config.output = Path(out).expanduser().resolve()
        return config
    return load_config(config, output=Path(out).expanduser().resolve() if out else None)


def sweep(config: str | Path | Mapping[str, Any] | SweepConfig, *, out: str | Path | None = None,
          workers: int | None = None, partitions: int | None = None, retry_failed: bool = False,
          oversubscribe: bool | None = None, progress: bool | None = None) -> SweepResult:
    """Run the sweep of ``config`` (a TOML path, a dict of the same structure, or a
    SweepConfig) and return its results; the table is written after every run.

    Local mode (default): a pool of ``workers`` processes (default: config, else cores //
    ranks) runs one run each at a time. ``partitions = M``: one ``mpirun -np M*ranks lmp
    -partition Mxranks`` job runs them all (LAMMPS's multi-partition mode); LAMMPS ends such a
    job at the first failing run, so the job is started again for the runs left, until none is
    left or a job finishes none. Runs already ok are kept; failed runs are kept too unless
    ``retry_failed``. ``oversubscribe`` allows more ranks than cores. ``progress``: a bar over
    the runs (None: when stderr is a terminal). Raises ConfigError for a bad config,
    KeyboardInterrupt on SIGINT/SIGTERM (the runs in progress are killed and stay pending).
    """
    cfg = _as_config(config, out)
    check_built()
    over = cfg.oversubscribe if oversubscribe is None else oversubscribe
    nruns = len(cfg.runs())
    if partitions is not None:
        if partitions < 1:
            raise ConfigError(f"partitions must be >= 1, got {partitions}")
        m = min(partitions, nruns)
        _check_cores(cfg, m * cfg.ranks, f"partitions x ranks = {m} x {cfg.ranks}", over)
    nworkers = workers or cfg.workers or max(1, available_cores() // cfg.ranks)
    if nworkers < 1:
        raise ConfigError(f"workers must be >= 1, got {nworkers}")
    if partitions is None:
        _check_cores(cfg, cfg.ranks * min(nworkers, nruns),
                     f"ranks x workers = {cfg.ranks} x {min(nworkers, nruns)}", over)
    state = _State(cfg)
    state.refresh_quantities()
    todo = state.todo(retry_failed)
    total, skipped = len(state.runs), len(state.runs) - len(todo)
    if partitions is not None:
        return _sweep_partitions(cfg, state, todo, partitions, progress, skipped)
    bar = _progress_bar(total, skipped, progress, "sweep")
    try:
        with _sigterm_as_interrupt():
            if todo:
                _run_local(cfg, state.folder, todo, nworkers, bar, state.record)
    finally:
        bar.close()
        state.reload()
        state.write_table()
    return state.result(len(todo), skipped)


def _sweep_partitions(cfg: SweepConfig, state: _State, todo: list[RunSpec], partitions: int,
                      progress: bool | None, skipped: int) -> SweepResult:
    mpirun = os.environ.get("SDPDMELT_MPIRUN") or shutil.which("mpirun")
    if not mpirun:
        raise SdpdMeltError("mpirun not found on PATH (needed for --partitions)")
    bar = _progress_bar(len(state.runs), skipped, progress, "sweep")
    ran = 0
    try:
        with _sigterm_as_interrupt():
            while todo:
                m = min(partitions, len(todo))
                driver = _partition_input(cfg, state.folder, todo)
                argv = _partition_argv(cfg, state.folder, driver, m, mpirun, local=True)
                rc, tail = _launch_job(argv, state.folder / PARTITION_DIR, todo, state, bar)
                finished = [s for s in todo if state.status(s) != STATUS_PENDING]
                ran += len(finished)
                if not finished:
                    raise LammpsError([], state.folder / PARTITION_DIR / "log.universe", rc,
                                      detail=f"the partition job finished no run: {tail}")
                # the job ends at the first error: start it again for the runs left
                todo = [s for s in todo if state.status(s) == STATUS_PENDING]
    finally:
        bar.close()
        state.reload()
        state.write_table()
    return state.result(ran, skipped)


def _launch_job(argv: list[str], pdir: Path, todo: list[RunSpec], state: _State, bar: Any
                ) -> tuple[int, str]:
    """Run the partition job, collecting runs as they finish; (exit code, output tail)."""
    out_path = pdir / "mpirun.out"
    collected: set[str] = set()

    def collect_new() -> None:
        for spec in todo:
            if spec.name in collected:
                continue
            run_dir = state.run_dir(spec)
            if not (run_dir / DONE_MARKER).is_file():
                continue
            res = _collect_partition_run(state.cfg, spec, run_dir)
            if res is not None:
                collected.add(spec.name)
                state.record(spec, res)
                bar.update(1)

    with open(out_path, "w") as out:
        try:
            proc = subprocess.Popen(argv, cwd=pdir, env=run_env(), stdin=subprocess.DEVNULL,
                                    stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        except OSError as exc:
            raise SdpdMeltError(f"cannot start {argv[0]}: {exc}") from exc
        try:
            while proc.poll() is None:
                time.sleep(0.3)
                collect_new()
        except BaseException:
            _killpg(proc)
            raise
    rc = proc.wait()
    collect_new()
    for spec in todo:  # failed runs (ERROR in their log) and runs killed with the job
        if spec.name not in collected:
            res = _collect_partition_run(state.cfg, spec, state.run_dir(spec))
            if res is not None:
                state.record(spec, res)
                bar.update(1)
    text = out_path.read_text(errors="replace")
    for path in sorted(pdir.glob("screen*")) + sorted(pdir.glob("log.partition*")):
        text += "\n" + path.read_text(errors="replace")
    tail = _one_line_error(text) or " | ".join(
        [ln.strip() for ln in out_path.read_text(errors="replace").splitlines()
         if ln.strip()][-3:])
    return rc, tail


def _killpg(proc: subprocess.Popen[Any]) -> None:
    for sig in (signal.SIGTERM, signal.SIGKILL):
        if proc.poll() is not None:
            return
        try:
            os.killpg(proc.pid, sig)
        except (ProcessLookupError, PermissionError):
            proc.send_signal(sig)
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            continue


def partition_command(config: str | Path | Mapping[str, Any] | SweepConfig, partitions: int, *,
                      out: str | Path | None = None, retry_failed: bool = False,
                      mpirun: str = "mpirun") -> list[str]:
    """Prepare the sweep folder for a partition job over the runs left and return its command
    (``mpirun -np M*R lmp -partition MxR -in OUT/partition/sweep.lmp ...``) for a cluster job
    script. After the job, ``collect(config)`` (``sdpdmelt sweep CONFIG --collect``) records the
    results. M is lowered to the number of runs left; [] when no run is left."""
    cfg = _as_config(config, out)
    if partitions < 1:
        raise ConfigError(f"partitions must be >= 1, got {partitions}")
    state = _State(cfg)
    state.refresh_quantities()
    todo = state.todo(retry_failed)
    state.write_table()
    if not todo:
        return []
    driver = _partition_input(cfg, state.folder, todo)
    return _partition_argv(cfg, state.folder, driver, min(partitions, len(todo)), mpirun,
                           local=False)


def collect(config: str | Path | Mapping[str, Any] | SweepConfig, *,
            out: str | Path | None = None) -> SweepResult:
    """Record the runs a partition job finished (or failed) in result.json and the table;
    runs never started or killed with the job stay pending. Runs nothing."""
    cfg = _as_config(config, out)
    state = _State(cfg)
    state.refresh_quantities()
    found = 0
    for spec in state.runs:
        if state.status(spec) != STATUS_PENDING:
            continue  # already recorded
        res = _collect_partition_run(cfg, spec, state.run_dir(spec))
        if res is not None:
            state.results[spec.name] = res
            found += 1
    return state.result(found, len(state.runs) - found)


def format_command(argv: Sequence[str]) -> str:
    """The command as one shell line."""
    return shlex.join(list(argv))


# --------------------------------------------------------------------------- reading back

def load_sweep(folder: str | Path) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """(sweep.json, one result per run in order) of a sweep folder; a run without result.json
    is {"run", "params", "status": "pending"}. Raises SdpdMeltError if it is no sweep folder."""
    folder = Path(folder)
    meta_path = folder / SWEEP_FILE
    if not meta_path.is_file():
        raise SdpdMeltError(f"{SWEEP_FILE} not found in {folder}: not a sweep folder")
    try:
        meta = json.loads(meta_path.read_text())
    except (OSError, ValueError) as exc:
        raise SdpdMeltError(f"cannot read {meta_path}: {exc}") from None
    runs = meta.get("runs", []) if isinstance(meta, dict) else None
    if not (isinstance(runs, list) and all(isinstance(r, dict) and isinstance(r.get("run"), str)
                                           for r in runs)
            and isinstance(meta.get("parameters") or {}, dict)):
        raise SdpdMeltError(f"{meta_path} is not a sweep description (a JSON object with "
                            f"'parameters' and a list of 'runs', as sdpdmelt sweep writes it)")
    results = []
    for run_entry in runs:
        res = read_result(folder / RUNS_DIR / run_entry["run"])
        results.append(res if res is not None else {**run_entry, "status": STATUS_PENDING})
    return meta, results
