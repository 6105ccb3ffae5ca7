"""Plots of a sweep folder (a quantity against a parameter) and of a plain run folder (its thermo
output). PNG files through matplotlib's Agg backend.

``plot_sweep(folder)`` writes ``QUANTITY_vs_PARAM.png`` into ``folder/plots``: for every numeric
quantity and every parameter, the quantity against that parameter, with one line per combination
of the other parameters. Failed and pending runs leave gaps (the title counts them). A numeric
parameter gets a numeric axis (logarithmic when its values are positive and span a factor of 100
or more), any other one a categorical axis in the order of the config. A quantity that returned
a dict is plotted per key (``name.key``), as in the results table.

``plot_run_thermo(run_dir)`` writes ``thermo.png``: each thermo column of the run's log against
Time (else Step), one panel per column. ``sdpdmelt plot DIR`` calls one or the other (or, for an
ice-block run folder with scene.json, the scene figures of sdpdmelt.iceblock).
"""
from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .errors import SdpdMeltError
from .logfile import read_thermo
from .sweep import PARAMS_FILE, RESULT_FILE, STATUS_OK, load_sweep

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_sweep", "plot_quantity", "plot_run_thermo", "find_log", "sweep_series",
           "numeric_quantities", "PLOTS_DIR", "THERMO_FIGURE"]

PLOTS_DIR = "plots"
THERMO_FIGURE = "thermo.png"
DPI = 120
MAX_PANELS = 12
MAX_LEGEND = 12
#: thermo columns left out of thermo.png (they are not physics)
SKIP_THERMO = frozenset({"Step", "Time", "CPU", "CPULeft", "cpuremain", "Elapsed", "elapsed",
                         "T/CPU", "S/CPU", "TPS", "Atoms"})


def _figure(**kwargs: Any) -> Figure:
    from matplotlib.figure import Figure

    return Figure(**kwargs)


def _save(fig: Figure, path: Path) -> Path:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI)
    return path


def _flat(prefix: str, value: Any, out: dict[str, Any]) -> None:
    if isinstance(value, Mapping):
        for k, v in value.items():
            _flat(f"{prefix}.{k}", v, out)
    else:
        out[prefix] = value


def _number(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    value = float(value)
    return value if math.isfinite(value) else None


def numeric_quantities(results: Sequence[Mapping[str, Any]]) -> list[str]:
    """Quantity columns (dicts flattened as name.key) with a number in at least one ok run."""
    names: list[str] = []
    for res in results:
        if res.get("status") != STATUS_OK:
            continue
        flat: dict[str, Any] = {}
        for name, value in (res.get("quantities") or {}).items():
            _flat(name, value, flat)
        for name, value in flat.items():
            if _number(value) is not None and name not in names:
                names.append(name)
    return names


def _value(res: Mapping[str, Any], quantity: str) -> float | None:
    if res.get("status") != STATUS_OK:
        return None
    flat: dict[str, Any] = {}
    for name, value in (res.get("quantities") or {}).items():
        _flat(name, value, flat)
    return _number(flat.get(quantity))


def _label(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def sweep_series(parameters: Mapping[str, Sequence[Any]], results: Sequence[Mapping[str, Any]],
                 quantity: str, x: str) -> list[tuple[dict[str, Any], list[Any], list[float]]]:
    """The lines of one sweep plot: (values of the other parameters, x values, y values), one
    per combination of the other parameters, x in the config's order, NaN for missing runs."""
    others = [p for p in parameters if p != x]
    lines: dict[tuple[str, ...], tuple[dict[str, Any], dict[str, float]]] = {}
    for res in results:
        params = res.get("params") or {}
        if x not in params:
            continue
        key = tuple(json.dumps(params.get(p)) for p in others)
        entry = lines.setdefault(key, ({p: params.get(p) for p in others}, {}))
        y = _value(res, quantity)
        entry[1][json.dumps(params[x])] = np.nan if y is None else y
    xs = list(parameters[x])
    out = []
    for other_values, ys in lines.values():
        out.append((other_values, xs, [ys.get(json.dumps(v), np.nan) for v in xs]))
    return out


def plot_quantity(parameters: Mapping[str, Sequence[Any]], results: Sequence[Mapping[str, Any]],
                  quantity: str, x: str, path: Path, title: str = "") -> Path:
    """One sweep figure: ``quantity`` against parameter ``x``, a line per other combination."""
    xs_raw = list(parameters[x])
    numeric = all(_number(v) is not None for v in xs_raw)
    series = sweep_series(parameters, results, quantity, x)
    fig = _figure(figsize=(6.4, 4.4), layout="constrained")
    ax = fig.add_subplot()
    positions = np.array([float(v) for v in xs_raw]) if numeric else np.arange(len(xs_raw))
    order = np.argsort(positions, kind="stable")
    missing = 0
    for other, _, ys in series:
        y = np.asarray(ys, dtype=float)
        missing += int(np.isnan(y).sum())
        label = ", ".join(f"{k} = {_label(v)}" for k, v in other.items()) or None
        ax.plot(positions[order], y[order], marker="o", ms=4, lw=1.2, label=label)
    if numeric:
        pos = positions[positions > 0]
        if len(pos) == len(positions) and len(pos) > 1 and pos.max() / pos.min() >= 100:
            ax.set_xscale("log")
    else:
        ax.set_xticks(np.arange(len(xs_raw)), [_label(v) for v in xs_raw])
    ax.set_xlabel(x)
    ax.set_ylabel(quantity)
    note = f" ({missing} runs missing)" if missing else ""
    ax.set_title(f"{title}{quantity} against {x}{note}", fontsize=10)
    ax.grid(True, lw=0.4, alpha=0.5)
    if 1 < len(series) <= MAX_LEGEND:
        ax.legend(fontsize=8)
    elif len(series) > MAX_LEGEND:
        ax.text(0.99, 0.01, f"{len(series)} lines (one per combination of the other "
                f"parameters)", transform=ax.transAxes, ha="right", va="bottom", fontsize=7)
    return _save(fig, path)


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "._-" else "_" for c in name)


def plot_sweep(folder: str | Path, out: str | Path | None = None,
               x: Sequence[str] | None = None,
               quantities: Sequence[str] | None = None) -> list[Path]:
    """Write QUANTITY_vs_PARAM.png for each numeric quantity and parameter of the sweep in
    ``folder`` (default output: folder/plots); the paths. Raises SdpdMeltError when there is
    nothing to plot or a name is unknown."""
    folder = Path(folder)
    meta, results = load_sweep(folder)
    parameters: dict[str, list[Any]] = dict(meta.get("parameters") or {})
    if not parameters:
        raise SdpdMeltError(f"{folder}: the sweep has no parameters")
    for name in x or ():
        if name not in parameters:
            raise SdpdMeltError(f"unknown parameter {name!r} (the sweep has "
                                f"{', '.join(parameters)})")
    available = numeric_quantities(results)
    if quantities:
        for q in quantities:
            if q not in available:
                raise SdpdMeltError(f"no numeric values of quantity {q!r} in {folder} (numeric "
                                    f"quantities: {', '.join(available) or 'none'})")
        chosen = list(quantities)
    else:
        chosen = available
    if not chosen:
        ok = sum(r.get("status") == STATUS_OK for r in results)
        raise SdpdMeltError(f"nothing to plot in {folder}: no numeric quantity in its "
                            f"{ok} ok runs (of {len(results)})")
    out_dir = Path(out) if out is not None else folder / PLOTS_DIR
    paths = []
    for q in chosen:
        for p in (x or list(parameters)):
            paths.append(plot_quantity(parameters, results, q, p,
                                       out_dir / f"{_safe(q)}_vs_{_safe(p)}.png"))
    return paths


def find_log(run_dir: str | Path) -> Path | None:
    """The LAMMPS log of a run folder: the one result.json names, else log.lammps, else the
    first log.* or *.log file; None if there is none."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        return None
    try:
        named = json.loads((run_dir / RESULT_FILE).read_text()).get("log")
    except (OSError, ValueError, AttributeError):
        named = None
    if isinstance(named, str) and (run_dir / named).is_file():
        return run_dir / named
    if (run_dir / "log.lammps").is_file():
        return run_dir / "log.lammps"
    for path in sorted(run_dir.iterdir()):
        if path.is_file() and path.name != "log.cite" and (
                path.name.startswith("log.") or path.suffix == ".log"):
            return path
    return None


def plot_run_thermo(run_dir: str | Path, out: str | Path | None = None,
                    columns: Sequence[str] | None = None) -> Path:
    """Write thermo.png: the run's thermo columns (default: all but Step, Time and timing ones,
    at most 12) against Time, else Step; blocks of several runs are joined."""
    run_dir = Path(run_dir)
    log = find_log(run_dir)
    if log is None:
        raise SdpdMeltError(f"no LAMMPS log in {run_dir}")
    blocks = [b for b in read_thermo(log) if b and len(next(iter(b.values())))]
    if not blocks:
        raise SdpdMeltError(f"{log}: no thermo output")
    xname = "Time" if all("Time" in b for b in blocks) else "Step"
    names = [c for c in blocks[-1] if c not in SKIP_THERMO] if columns is None else list(columns)
    unknown = [c for c in names if not any(c in b for b in blocks)]
    if unknown:
        raise SdpdMeltError(f"{log}: no thermo column {', '.join(map(repr, unknown))} (it has "
                            f"{', '.join(blocks[-1])})")
    names = [c for c in names if all(c in b for b in blocks if xname in b)][:MAX_PANELS]
    if not names:
        raise SdpdMeltError(f"{log}: no thermo column to plot")
    ncols = min(3, len(names))
    nrows = math.ceil(len(names) / ncols)
    fig = _figure(figsize=(4.0 * ncols, 2.6 * nrows + 0.6), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False)
    for ax, name in zip(axes.flat, names):
        for b in blocks:
            if xname in b and name in b:
                ax.plot(b[xname], b[name], lw=1.2, color="C0")
        ax.set_title(name, fontsize=9)
        ax.set_xlabel(xname.lower() if xname == "Time" else "step", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, lw=0.4, alpha=0.5)
    for ax in list(axes.flat)[len(names):]:
        ax.set_axis_off()
    title = run_dir.resolve().name
    try:
        params = json.loads((run_dir / PARAMS_FILE).read_text()).get("params") or {}
        if params:
            title += ": " + ", ".join(f"{k} = {_label(v)}" for k, v in params.items())
    except (OSError, ValueError, AttributeError):
        pass
    fig.suptitle(title, fontsize=10)
    out_dir = Path(out) if out is not None else run_dir
    return _save(fig, out_dir / THERMO_FIGURE)
