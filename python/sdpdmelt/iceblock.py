"""Analysis of the "ice block melting on a warm plate" scene: figures and a summary.

Run folder contract (what the scene's deck writes into a folder DIR):

``scene.json``
    The geometry and material of the scene, e.g. ``{"dimension": 2, "dx": 0.001, "dt": 1e-5,
    "vertical": "y", "block_x0": 0.0, "block_x1": 0.02, "block_bottom": 0.0, "block_top": 0.02,
    "plate_bottom": -0.003, "T_plate": 293.15, "T_melt": 273.15, "latent_heat": 333550.0,
    "ice_mass": 0.01834, "types": {"ice": 1, "water": 2, "wall": 3}, "dump": "ice.dump",
    "log": "log.ice-block"}`` (SI units, temperatures in K). The horizontal axis is x, the
    vertical one is "y" in 2D and "z" in 3D; a 3D scene also has ``block_y0`` / ``block_y1``.
    ``dt`` (s) converts dump steps to times; when it is missing it is taken from the log's
    Step and Time columns. In 2D energies and masses are per unit depth (J/m, kg/m).
``log.ice-block``
    The LAMMPS log. Its thermo blocks have the columns ``Step Time v_melted v_nsolid v_latent
    v_heatin v_dU v_ke v_pe``: time (s), melted mass fraction of the ice (0..1), number of solid
    particles, latent heat absorbed, cumulative heat in from the plate, change of internal energy
    since t = 0 (includes the latent heat), kinetic energy, change of gravitational potential
    energy. Several blocks (several ``run`` commands) are concatenated; the first row of a later
    block is dropped when its Step repeats the previous block's last Step. Blocks without these
    columns (a setup run, say) are ignored.
``ice.dump``
    A text ``dump custom`` with many frames and the columns ``id type x y z vx vy vz entropy
    temperature phase melt_fraction`` (phase 0 = solid, 1 = liquid; wall particles have type
    ``types["wall"]``).

The energy budget closes when heat in = dU + KE + PE; its relative error is
(dU + KE + PE - heat in) / heat in, evaluated only where the heat in exceeds 1 % of its final
value. Sensible heat = dU - latent.

``make_figures`` writes fig1_width.png (width and height of the solid), fig2_temperature.png
(temperature on the vertical centre line), fig3_sections.png (cross-sections coloured by
temperature), fig4_melted.png (melted fraction) and fig5_energy.png (energy budget);
``summary`` / ``write_summary`` give melting times, final state and budget errors
(summary.txt, summary.json). ``sdpdmelt plot DIR`` does both.
"""
from __future__ import annotations

import gzip
import json
import math
import sys
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

import numpy as np

from .errors import SdpdMeltError
from .logfile import iter_dump, read_thermo

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = [
    "Scene", "DumpSeries", "EnergyBudget", "load_scene", "concat_thermo", "load_thermo",
    "melting_times", "energy_budget", "ice_width", "centre_profile", "section_mask",
    "pick_frames", "dump_steps", "read_series", "make_figures", "summary", "format_summary",
    "write_summary", "plot_run", "THERMO_COLUMNS", "MELT_LEVELS", "FIGURES",
]

#: Thermo columns the analysis needs.
THERMO_COLUMNS: tuple[str, ...] = (
    "Step", "Time", "v_melted", "v_nsolid", "v_latent", "v_heatin", "v_dU", "v_ke", "v_pe",
)
#: Melted fractions whose first crossing time the summary reports.
MELT_LEVELS: tuple[float, ...] = (0.1, 0.5, 0.9, 1.0)
#: File names written by make_figures, in order.
FIGURES: tuple[str, ...] = (
    "fig1_width.png", "fig2_temperature.png", "fig3_sections.png", "fig4_melted.png",
    "fig5_energy.png",
)
SCENE_FILE = "scene.json"
KELVIN = 273.15
DEFAULT_TYPES: dict[str, int] = {"ice": 1, "water": 2, "wall": 3}
#: Rows where the heat in is below this fraction of its final value get no budget error.
BUDGET_THRESHOLD = 0.01
PROFILE_TIMES = 5
SECTION_TIMES = 4
DPI = 120


# --------------------------------------------------------------------------- scene

@dataclass(frozen=True)
class Scene:
    """The contents of scene.json (SI units, K) and the folder it came from."""

    run_dir: Path
    dimension: int
    dx: float
    vertical: str
    block_x0: float
    block_x1: float
    block_bottom: float
    block_top: float
    T_plate: float
    T_melt: float
    dt: float | None = None
    block_y0: float | None = None
    block_y1: float | None = None
    plate_bottom: float | None = None
    latent_heat: float | None = None
    ice_mass: float | None = None
    types: dict[str, int] = field(default_factory=lambda: dict(DEFAULT_TYPES))
    dump: str = "ice.dump"
    log: str = "log.ice-block"

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], run_dir: Path) -> Scene:
        """Validate the parsed scene.json; raises SdpdMeltError naming the bad key."""
        where = f"{SCENE_FILE} in {run_dir}"

        def num(key: str, required: bool = False) -> float | None:
            if key not in data or data[key] is None:
                if required:
                    raise SdpdMeltError(f"{where}: missing key {key!r}")
                return None
            try:
                value = float(data[key])
            except (TypeError, ValueError):
                raise SdpdMeltError(f"{where}: {key!r} is not a number: {data[key]!r}") from None
            if not math.isfinite(value):
                raise SdpdMeltError(f"{where}: {key!r} is not finite: {data[key]!r}")
            return value

        def req(key: str) -> float:
            value = num(key, required=True)
            assert value is not None
            return value

        dimension = int(req("dimension"))
        if dimension not in (2, 3):
            raise SdpdMeltError(f"{where}: dimension must be 2 or 3, got {data['dimension']!r}")
        vertical = str(data.get("vertical", "y" if dimension == 2 else "z"))
        if vertical != ("y" if dimension == 2 else "z"):
            raise SdpdMeltError(f"{where}: vertical must be 'y' in 2D and 'z' in 3D, "
                                f"got {vertical!r} with dimension {dimension}")
        dx, dt = req("dx"), num("dt")
        if dx <= 0 or (dt is not None and dt <= 0):
            raise SdpdMeltError(f"{where}: dx and dt must be > 0")
        block_y0, block_y1 = num("block_y0", dimension == 3), num("block_y1", dimension == 3)
        types = dict(DEFAULT_TYPES)
        raw_types = data.get("types", {})
        if not isinstance(raw_types, Mapping):
            raise SdpdMeltError(f"{where}: 'types' must be an object, got {raw_types!r}")
        try:
            types.update({str(k): int(v) for k, v in raw_types.items()})
        except (TypeError, ValueError):
            raise SdpdMeltError(f"{where}: 'types' values must be integers") from None
        return cls(
            run_dir=Path(run_dir), dimension=dimension, dx=dx, vertical=vertical,
            block_x0=req("block_x0"), block_x1=req("block_x1"),
            block_bottom=req("block_bottom"), block_top=req("block_top"),
            T_plate=req("T_plate"), T_melt=req("T_melt"), dt=dt,
            block_y0=block_y0, block_y1=block_y1, plate_bottom=num("plate_bottom"),
            latent_heat=num("latent_heat"), ice_mass=num("ice_mass"), types=types,
            dump=str(data.get("dump", "ice.dump")), log=str(data.get("log", "log.ice-block")),
        )

    @property
    def x_centre(self) -> float:
        return 0.5 * (self.block_x0 + self.block_x1)

    @property
    def y_centre(self) -> float:
        """Centre of the block in y (3D only; 0 in 2D)."""
        if self.block_y0 is None or self.block_y1 is None:
            return 0.0
        return 0.5 * (self.block_y0 + self.block_y1)

    @property
    def wall_type(self) -> int:
        return self.types["wall"]

    @property
    def energy_unit(self) -> str:
        return "J/m" if self.dimension == 2 else "J"

    @property
    def mass_unit(self) -> str:
        return "kg/m" if self.dimension == 2 else "kg"

    @property
    def log_path(self) -> Path:
        return self.run_dir / self.log

    @property
    def dump_path(self) -> Path:
        return self.run_dir / self.dump

    @property
    def full_melt_latent(self) -> float | None:
        """latent_heat * ice_mass: the latent heat that melts all the ice (None if unknown)."""
        if self.latent_heat is None or self.ice_mass is None:
            return None
        return self.latent_heat * self.ice_mass


def _require_file(run_dir: Path, name: str) -> Path:
    path = Path(run_dir) / name
    if not path.is_file():
        raise SdpdMeltError(f"{name} not found in run folder {run_dir}")
    return path


def load_scene(run_dir: str | Path) -> Scene:
    """Read and validate DIR/scene.json."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise SdpdMeltError(f"run folder {run_dir} does not exist")
    path = _require_file(run_dir, SCENE_FILE)
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise SdpdMeltError(f"cannot read {SCENE_FILE} in {run_dir}: {exc}") from None
    if not isinstance(data, dict):
        raise SdpdMeltError(f"{SCENE_FILE} in {run_dir} is not a JSON object")
    return Scene.from_dict(data, run_dir)


# --------------------------------------------------------------------------- thermo

def concat_thermo(blocks: Sequence[Mapping[str, np.ndarray]],
                  required: Sequence[str] = THERMO_COLUMNS) -> dict[str, np.ndarray]:
    """Join the non-empty thermo blocks that have all ``required`` columns (``Step`` first).

    Keeps the columns common to those blocks; a later block's first row is dropped when its
    Step equals the previous block's last Step. Returns {} when no block qualifies.
    """
    usable = [b for b in blocks if all(c in b for c in required) and len(b[required[0]])]
    if not usable:
        return {}
    step = required[0]
    keys = [k for k in usable[0] if all(k in b for b in usable)]
    parts: dict[str, list[np.ndarray]] = {k: [np.asarray(usable[0][k])] for k in keys}
    last = usable[0][step][-1]
    for block in usable[1:]:
        start = 1 if block[step][0] == last else 0
        for k in keys:
            parts[k].append(np.asarray(block[k])[start:])
        last = block[step][-1]
    return {k: np.concatenate(v) for k, v in parts.items()}


def load_thermo(run_dir: str | Path, scene: Scene | None = None) -> dict[str, np.ndarray]:
    """The concatenated thermo output (THERMO_COLUMNS and any common extras) of the run's log."""
    scene = scene or load_scene(run_dir)
    path = _require_file(scene.run_dir, scene.log)
    blocks = read_thermo(path)
    thermo = concat_thermo(blocks)
    if not thermo:
        if blocks:
            missing = [c for c in THERMO_COLUMNS if c not in blocks[-1]]
            what = f"last block lacks {' '.join(missing)}" if missing else "no rows"
        else:
            what = "no thermo block found"
        raise SdpdMeltError(f"{scene.log} in {scene.run_dir}: no thermo output with columns "
                            f"{' '.join(THERMO_COLUMNS)} ({what})")
    return thermo


def _dt_from_thermo(thermo: Mapping[str, np.ndarray], where: str) -> float:
    steps = np.asarray(thermo["Step"], dtype=float)
    times = np.asarray(thermo["Time"], dtype=float)
    if len(steps) < 2 or steps[-1] == steps[0]:
        raise SdpdMeltError(f"{where}: no 'dt' in {SCENE_FILE} and the log has too few steps "
                            f"to derive it")
    dt = float((times[-1] - times[0]) / (steps[-1] - steps[0]))
    if not dt > 0:
        raise SdpdMeltError(f"{where}: no 'dt' in {SCENE_FILE} and the log gives dt = {dt}")
    return dt


def melting_times(time: np.ndarray, melted: np.ndarray, levels: Iterable[float] = MELT_LEVELS,
                  tol: float = 1e-9) -> dict[float, float | None]:
    """First time the melted fraction reaches each level (None if never).

    Linear interpolation between the last row below the level and the first row at or above
    it (``level - tol`` counts as reached, so 0.9999999999 reaches 1.0).
    """
    time = np.asarray(time, dtype=float)
    melted = np.asarray(melted, dtype=float)
    out: dict[float, float | None] = {}
    for level in levels:
        hit = np.flatnonzero(melted >= level - tol)
        if not len(hit):
            out[level] = None
            continue
        i = int(hit[0])
        if i == 0 or melted[i] <= melted[i - 1]:
            out[level] = float(time[i])
            continue
        frac = min(max((level - melted[i - 1]) / (melted[i] - melted[i - 1]), 0.0), 1.0)
        out[level] = float(time[i - 1] + frac * (time[i] - time[i - 1]))
    return out


@dataclass(frozen=True)
class EnergyBudget:
    """Energy terms against time; ``error`` is NaN where the heat in is too small."""

    time: np.ndarray
    heat_in: np.ndarray
    dU: np.ndarray
    latent: np.ndarray
    sensible: np.ndarray
    kinetic: np.ndarray
    potential: np.ndarray
    error: np.ndarray

    @property
    def mechanical(self) -> np.ndarray:
        return self.kinetic + self.potential

    @property
    def final_error(self) -> float | None:
        """Relative budget error of the last row (None if not defined there)."""
        value = float(self.error[-1]) if len(self.error) else math.nan
        return value if math.isfinite(value) else None

    @property
    def max_abs_error(self) -> float | None:
        """max |relative error| over the rows where it is defined (None if none)."""
        finite = self.error[np.isfinite(self.error)]
        return float(np.max(np.abs(finite))) if len(finite) else None


def energy_budget(thermo: Mapping[str, np.ndarray],
                  threshold: float = BUDGET_THRESHOLD) -> EnergyBudget:
    """Split the thermo energies; error = (dU + KE + PE - heat in) / heat in.

    The error is computed only where |heat in| > threshold * |final heat in| (NaN elsewhere).
    """
    col = {k: np.asarray(thermo[k], dtype=float)
           for k in ("Time", "v_heatin", "v_dU", "v_latent", "v_ke", "v_pe")}
    heat_in, d_u = col["v_heatin"], col["v_dU"]
    total = d_u + col["v_ke"] + col["v_pe"]
    final = abs(heat_in[-1]) if len(heat_in) else 0.0
    ok = (np.abs(heat_in) > threshold * final) & (final > 0)
    error = np.full_like(heat_in, np.nan)
    error[ok] = (total[ok] - heat_in[ok]) / heat_in[ok]
    return EnergyBudget(time=col["Time"], heat_in=heat_in, dU=d_u, latent=col["v_latent"],
                        sensible=d_u - col["v_latent"], kinetic=col["v_ke"],
                        potential=col["v_pe"], error=error)


# --------------------------------------------------------------------------- frames

Frame = Mapping[str, np.ndarray]


def _wall(frame: Frame, scene: Scene) -> np.ndarray:
    return np.asarray(frame["type"]) == scene.wall_type


def _solid(frame: Frame, scene: Scene) -> np.ndarray:
    return (np.asarray(frame["phase"], dtype=float) < 0.5) & ~_wall(frame, scene)


def ice_width(frame: Frame, scene: Scene) -> tuple[float, float]:
    """(width, height) in m of the solid (phase 0, not wall) particles: extent + dx.

    (0, 0) when nothing is solid. Width is along x, height along the vertical axis.
    """
    solid = _solid(frame, scene)
    if not solid.any():
        return 0.0, 0.0
    x = np.asarray(frame["x"], dtype=float)[solid]
    h = np.asarray(frame[scene.vertical], dtype=float)[solid]
    return float(x.max() - x.min() + scene.dx), float(h.max() - h.min() + scene.dx)


def centre_profile(frame: Frame, scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """(height in m, temperature in K) on the vertical line through the block centre.

    Takes the particles with |x - x_centre| < dx (3D: also |y - y_centre| < dx), wall included,
    bins them by height in bins of dx (the lowest particle at a bin centre) and averages each
    bin; sorted by height.
    """
    x = np.asarray(frame["x"], dtype=float)
    near = np.abs(x - scene.x_centre) < scene.dx
    if scene.dimension == 3:
        near &= np.abs(np.asarray(frame["y"], dtype=float) - scene.y_centre) < scene.dx
    h = np.asarray(frame[scene.vertical], dtype=float)[near]
    temp = np.asarray(frame["temperature"], dtype=float)[near]
    if not len(h):
        return np.empty(0), np.empty(0)
    bins = np.floor((h - (h.min() - 0.5 * scene.dx)) / scene.dx).astype(np.int64)
    _, inverse, counts = np.unique(bins, return_inverse=True, return_counts=True)
    height = np.bincount(inverse, weights=h) / counts
    mean_t = np.bincount(inverse, weights=temp) / counts
    order = np.argsort(height)
    return height[order], mean_t[order]


def section_mask(frame: Frame, scene: Scene) -> np.ndarray:
    """Particles of the cross-section: all in 2D; in 3D the particle layer nearest y_centre."""
    n = len(frame["x"])
    if scene.dimension == 2:
        return np.ones(n, dtype=bool)
    y = np.asarray(frame["y"], dtype=float)
    if not n:
        return np.zeros(0, dtype=bool)
    nearest = y[int(np.argmin(np.abs(y - scene.y_centre)))]
    return np.abs(y - nearest) < 0.5 * scene.dx


def pick_frames(times: Sequence[float] | np.ndarray, count: int) -> list[int]:
    """Indices of up to ``count`` frames nearest to times spread evenly over the run."""
    times = np.asarray(times, dtype=float)
    if not len(times) or count < 1:
        return []
    targets = np.linspace(times[0], times[-1], count)
    return sorted({int(np.argmin(np.abs(times - t))) for t in targets})


def _open_binary(path: Path) -> IO[bytes]:
    return gzip.open(path, "rb") if path.suffix == ".gz" else open(path, "rb")


def dump_steps(path: str | Path) -> np.ndarray:
    """Timesteps of all frames of a text dump (a quick scan, no parsing of atoms)."""
    steps: list[int] = []
    with _open_binary(Path(path)) as fh:
        for line in fh:
            if line.startswith(b"ITEM: TIMESTEP"):
                tokens = fh.readline().split()
                if tokens:
                    steps.append(int(tokens[0]))
    return np.asarray(steps, dtype=np.int64)


@dataclass
class DumpSeries:
    """Per-frame width/height of the solid, and the frames kept for the snapshot figures."""

    steps: np.ndarray
    times: np.ndarray
    width: np.ndarray
    height: np.ndarray
    frames: dict[int, dict[str, np.ndarray]]

    def kept(self, indices: Iterable[int]) -> list[int]:
        """``indices`` mapped onto kept frames (past the end -> last frame), deduplicated."""
        last = len(self.steps) - 1
        return sorted({min(i, last) for i in indices if min(i, last) in self.frames})


def read_series(scene: Scene, keep: Iterable[int] = (), progress: bool | None = None,
                total: int | None = None) -> DumpSeries:
    """Read the dump frame by frame: width/height of the solid per frame; keep frames ``keep``.

    The last frame is always kept. ``progress`` (default: stderr is a TTY) shows a tqdm bar.
    """
    from tqdm import tqdm

    path = _require_file(scene.run_dir, scene.dump)
    if scene.dt is None:
        raise SdpdMeltError(f"{SCENE_FILE} in {scene.run_dir}: missing key 'dt'")
    keep = set(keep)
    need = {"type", "x", scene.vertical, "temperature", "phase"} | (
        {"y"} if scene.dimension == 3 else set())
    steps: list[int] = []
    sizes: list[tuple[float, float]] = []
    frames: dict[int, dict[str, np.ndarray]] = {}
    last: dict[str, np.ndarray] | None = None
    show = sys.stderr.isatty() if progress is None else progress
    bar = tqdm(iter_dump(path), total=total, desc=scene.dump, unit="frame", disable=not show,
               dynamic_ncols=True)
    try:
        for index, (step, frame) in enumerate(bar):
            if index == 0 and not need <= frame.keys():
                raise SdpdMeltError(
                    f"{scene.dump} in {scene.run_dir}: missing dump column(s) "
                    f"{' '.join(sorted(need - frame.keys()))} (has {' '.join(frame)})")
            steps.append(step)
            sizes.append(ice_width(frame, scene))
            if index in keep:
                frames[index] = frame
            last = frame
    finally:
        bar.close()
    if last is None:
        raise SdpdMeltError(f"no complete frame in {scene.dump} in run folder {scene.run_dir}")
    frames[len(steps) - 1] = last
    size = np.asarray(sizes, dtype=float).reshape(-1, 2)
    step_arr = np.asarray(steps, dtype=np.int64)
    return DumpSeries(steps=step_arr, times=step_arr * scene.dt, width=size[:, 0],
                      height=size[:, 1], frames=frames)


# --------------------------------------------------------------------------- figures

def _figure(**kwargs: Any) -> Figure:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(layout="constrained", **kwargs)
    FigureCanvasAgg(fig)
    return fig


def _save(fig: Figure, path: Path) -> Path:
    fig.savefig(path, dpi=DPI)
    return path


def _mm(values: np.ndarray | float) -> np.ndarray:
    return np.asarray(values, dtype=float) * 1e3


def _celsius(values: np.ndarray | float) -> np.ndarray:
    return np.asarray(values, dtype=float) - KELVIN


def plot_width(series: DumpSeries, scene: Scene, path: Path) -> Path:
    """fig1: width and height of the solid (mm) against time, as steps."""
    fig = _figure(figsize=(6.4, 4.0))
    ax = fig.add_subplot()
    ax.plot(series.times, _mm(series.width), drawstyle="steps-post", label="width (x)")
    ax.plot(series.times, _mm(series.height), drawstyle="steps-post",
            label=f"height ({scene.vertical})")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("size of the ice (mm)")
    ax.set_ylim(bottom=0)
    ax.set_title(f"ice block on a warm plate: size of the solid (dx = {scene.dx * 1e3:g} mm)")
    ax.legend()
    return _save(fig, path)


def plot_profiles(series: DumpSeries, indices: Sequence[int], scene: Scene, path: Path) -> Path:
    """fig2: temperature (degC) against height (mm) on the centre line at a few times."""
    fig = _figure(figsize=(6.4, 4.4))
    ax = fig.add_subplot()
    for i in indices:
        height, temp = centre_profile(series.frames[i], scene)
        ax.plot(_mm(height), _celsius(temp), ".-", ms=4, lw=1,
                label=f"t = {series.times[i]:.3g} s")
    for value, name in ((scene.T_melt, "T_melt"), (scene.T_plate, "T_plate")):
        ax.axhline(float(_celsius(value)), color="grey", ls="--", lw=0.7)
        ax.annotate(name, (1.0, float(_celsius(value))), xycoords=("axes fraction", "data"),
                    ha="right", va="bottom", fontsize=8, color="grey")
    ax.axvline(float(_mm(scene.block_bottom)), color="grey", ls=":", lw=0.7)
    ax.set_xlabel(f"height {scene.vertical} (mm); plate below {scene.block_bottom * 1e3:g} mm")
    ax.set_ylabel("temperature (°C)")
    ax.set_title("temperature on the vertical line through the block centre")
    ax.legend(fontsize=8)
    return _save(fig, path)


def _marker_sizes(ax: Axes, scene: Scene, fig: Figure) -> tuple[float, float]:
    """Size (points) of dx on the axes (in mm), and of a smaller wall marker."""
    fig.canvas.draw()
    x0, x1 = ax.get_xlim()
    width_pts = ax.get_window_extent().width * 72.0 / fig.dpi
    side = float(_mm(scene.dx)) * width_pts / max(x1 - x0, 1e-300)
    return max(side, 0.5), max(0.6 * side, 0.3)


def plot_sections(series: DumpSeries, indices: Sequence[int], scene: Scene, path: Path) -> Path:
    """fig3: cross-sections coloured by temperature (solid squares, liquid circles, grey wall)."""
    from matplotlib.colors import Normalize
    from matplotlib.lines import Line2D

    cols = 2 if len(indices) > 1 else 1
    rows = max(1, math.ceil(len(indices) / cols))
    fig = _figure(figsize=(4.2 * cols + 1.2, 3.6 * rows + 0.6))
    axes = fig.subplots(rows, cols, sharex=True, sharey=True, squeeze=False).ravel()
    parts = []
    for i in indices:
        frame = series.frames[i]
        sec = section_mask(frame, scene)
        wall = _wall(frame, scene) & sec
        solid = _solid(frame, scene) & sec
        liquid = sec & ~wall & ~solid
        x = _mm(frame["x"])
        h = _mm(frame[scene.vertical])
        temp = _celsius(frame["temperature"])
        parts.append((i, x, h, temp, wall, solid, liquid))
    fluid_t = np.concatenate([p[3][p[5] | p[6]] for p in parts] or [np.empty(0)])
    lo = float(fluid_t.min()) if len(fluid_t) else float(_celsius(scene.T_melt))
    hi = float(fluid_t.max()) if len(fluid_t) else float(_celsius(scene.T_plate))
    if hi - lo < 1e-6:
        lo, hi = lo - 0.5, hi + 0.5
    norm = Normalize(vmin=lo, vmax=hi)
    pad = scene.dx * 1e3
    xs = np.concatenate([p[1][p[4] | p[5] | p[6]] for p in parts])
    hs = np.concatenate([p[2][p[4] | p[5] | p[6]] for p in parts])
    mappable = None
    colls = []
    for ax, (i, x, h, temp, wall, solid, liquid) in zip(axes, parts):
        ax.set_aspect("equal")
        ax.set_xlim(xs.min() - pad, xs.max() + pad)
        ax.set_ylim(hs.min() - pad, hs.max() + pad)
        cw = ax.scatter(x[wall], h[wall], s=1, marker="s", c="0.6", linewidths=0, snap=False)
        cl = ax.scatter(x[liquid], h[liquid], s=1, marker="o", c=temp[liquid], cmap="viridis",
                        norm=norm, linewidths=0, snap=False)
        cs = ax.scatter(x[solid], h[solid], s=1, marker="s", c=temp[solid], cmap="viridis",
                        norm=norm, edgecolors="k", snap=False)
        mappable = cs
        colls.append((cw, cl, cs))
        ax.set_title(f"t = {series.times[i]:.3g} s", fontsize=10)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel(f"{scene.vertical} (mm)")
    for ax in axes[:len(parts)]:
        ax.label_outer()
    for ax in axes[len(parts):]:
        ax.set_visible(False)
    assert mappable is not None
    cbar = fig.colorbar(mappable, ax=list(axes[:len(parts)]), shrink=0.9)
    cbar.set_label("temperature (°C)")
    side, wall_side = _marker_sizes(axes[0], scene, fig)
    for cw, cl, cs in colls:
        cw.set_sizes([wall_side ** 2])
        cl.set_sizes([(0.9 * side) ** 2])
        cs.set_sizes([side ** 2])  # squares of side dx tile the solid
        cs.set_linewidth(min(0.5, 0.12 * side))
    handles = [
        Line2D([], [], ls="", marker="s", mfc="white", mec="k", label="solid"),
        Line2D([], [], ls="", marker="o", mfc="C0", mec="none", label="liquid"),
        Line2D([], [], ls="", marker="s", ms=4, mfc="0.6", mec="none", label="wall (plate)"),
    ]
    title = "cross-sections" + (" (mid-plane y slab)" if scene.dimension == 3 else "")
    fig.suptitle(title)
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=9)
    return _save(fig, path)


def plot_melted(thermo: Mapping[str, np.ndarray], scene: Scene, path: Path) -> Path:
    """fig4: melted mass fraction against time, with the melting times marked."""
    time = np.asarray(thermo["Time"], dtype=float)
    melted = np.asarray(thermo["v_melted"], dtype=float)
    fig = _figure(figsize=(6.4, 4.0))
    ax = fig.add_subplot()
    ax.plot(time, melted, lw=1.5, label="melted fraction")
    for level, t in melting_times(time, melted).items():
        ax.axhline(level, color="grey", ls=":", lw=0.6)
        if t is not None:
            ax.plot([t], [level], "o", color="C3", ms=4)
            ax.annotate(f"{t:.3g} s", (t, level), xytext=(4, -10), textcoords="offset points",
                        fontsize=8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("melted mass fraction of the ice")
    ax.set_ylim(-0.02, 1.05)
    ax.set_title("melted fraction")
    return _save(fig, path)


def plot_energy(budget: EnergyBudget, scene: Scene, path: Path) -> Path:
    """fig5: heat in vs stacked latent / sensible / mechanical energy; relative error in %."""
    fig = _figure(figsize=(6.4, 6.0))
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[2.2, 1])
    top.stackplot(budget.time, budget.latent, budget.sensible, budget.mechanical,
                  labels=["latent", "sensible (dU - latent)", "kinetic + potential"], alpha=0.75)
    top.plot(budget.time, budget.heat_in, "k--", lw=1.5, label="heat in from the plate")
    unit = scene.energy_unit + (", per unit depth" if scene.dimension == 2 else "")
    top.set_ylabel(f"energy ({unit})")
    top.set_title("energy budget")
    top.legend(fontsize=8, loc="upper left")
    bottom.plot(budget.time, budget.error * 100.0, lw=1)
    bottom.axhline(0.0, color="grey", lw=0.6)
    bottom.set_xlabel("time (s)")
    bottom.set_ylabel("budget error (%)")
    bottom.set_title("(dU + KE + PE - heat in) / heat in", fontsize=9)
    return _save(fig, path)


def make_figures(run_dir: str | Path, out: str | Path | None = None,
                 progress: bool | None = None) -> list[Path]:
    """Write the five figures of the run in DIR into ``out`` (default DIR); their paths."""
    scene = load_scene(run_dir)
    thermo = load_thermo(scene.run_dir, scene)
    _require_file(scene.run_dir, scene.dump)
    if scene.dt is None:
        scene = replace(scene, dt=_dt_from_thermo(thermo, f"{scene.log} in {scene.run_dir}"))
    assert scene.dt is not None
    out_dir = Path(out) if out is not None else scene.run_dir
    out_dir.mkdir(parents=True, exist_ok=True)
    steps = dump_steps(scene.dump_path)
    times = steps * scene.dt
    prof, sec = pick_frames(times, PROFILE_TIMES), pick_frames(times, SECTION_TIMES)
    series = read_series(scene, keep=set(prof) | set(sec), progress=progress, total=len(steps))
    names = iter(FIGURES)
    return [
        plot_width(series, scene, out_dir / next(names)),
        plot_profiles(series, series.kept(prof), scene, out_dir / next(names)),
        plot_sections(series, series.kept(sec), scene, out_dir / next(names)),
        plot_melted(thermo, scene, out_dir / next(names)),
        plot_energy(energy_budget(thermo), scene, out_dir / next(names)),
    ]


# --------------------------------------------------------------------------- summary

def _finite(value: float | np.floating) -> float | None:
    value = float(value)
    return value if math.isfinite(value) else None


def _count(value: float | np.floating) -> int | None:
    value = float(value)
    return int(round(value)) if math.isfinite(value) else None


def summary(run_dir: str | Path, scene: Scene | None = None,
            thermo: Mapping[str, np.ndarray] | None = None) -> dict[str, Any]:
    """Melting times, final state, heat in and budget errors (JSON-ready; errors are fractions)."""
    scene = scene or load_scene(run_dir)
    thermo = thermo if thermo is not None else load_thermo(scene.run_dir, scene)
    time = np.asarray(thermo["Time"], dtype=float)
    melted = np.asarray(thermo["v_melted"], dtype=float)
    budget = energy_budget(thermo)
    times = {str(float(lvl)): t for lvl, t in melting_times(time, melted).items()}
    return {
        "run_dir": str(scene.run_dir),
        "dimension": scene.dimension,
        "dx": scene.dx,
        "energy_unit": scene.energy_unit,
        "final_time": _finite(time[-1]),
        "melting_times": times,
        "final_melted_fraction": _finite(melted[-1]),
        "final_solid_particles": _count(thermo["v_nsolid"][-1]),
        "heat_in": _finite(budget.heat_in[-1]),
        "latent_heat_absorbed": _finite(budget.latent[-1]),
        "latent_heat_full_melt": scene.full_melt_latent,
        "budget_error_final": budget.final_error,
        "budget_error_max_abs": budget.max_abs_error,
        "budget_error_threshold": BUDGET_THRESHOLD,
    }


def _pct(value: float | None, signed: bool = True) -> str:
    if value is None:
        return "n/a"
    pct = value * 100
    # small errors (the budget closes to round-off) in scientific notation, not as 0.000 %
    fmt = ("+.3g" if signed else ".3g") if abs(pct) < 0.01 and pct != 0 else ("+.3f" if signed else ".3f")
    return f"{pct:{fmt}} %"


def _g(value: float | None, unit: str = "") -> str:
    if value is None:
        return "n/a"
    return f"{value:.6g}{' ' + unit if unit else ''}"


def format_summary(info: Mapping[str, Any]) -> str:
    """The summary as a few lines of text."""
    unit = info["energy_unit"]
    depth = ", energies per unit depth" if unit == "J/m" else ""
    lines = [f"ice block run: {info['run_dir']} ({info['dimension']}D, "
             f"dx = {info['dx'] * 1e3:g} mm{depth})"]
    for level, t in info["melting_times"].items():
        lines.append(f"  melted fraction {level:>4} reached at: "
                     f"{'not reached' if t is None else _g(t, 's')}")
    solid = info["final_solid_particles"]
    lines.append(f"  final (t = {_g(info['final_time'], 's')}): melted fraction "
                 f"{_g(info['final_melted_fraction'])}, "
                 f"{'n/a' if solid is None else solid} solid particles")
    full = info.get("latent_heat_full_melt")
    lines.append(f"  heat in from the plate: {_g(info['heat_in'], unit)}; latent absorbed "
                 f"{_g(info['latent_heat_absorbed'], unit)}"
                 + ("" if full is None else f" (full melt: {_g(full, unit)})"))
    lines.append(f"  energy budget error: final {_pct(info['budget_error_final'])}, "
                 f"max |error| {_pct(info['budget_error_max_abs'], signed=False)} (rows with "
                 f"heat in > {info['budget_error_threshold'] * 100:g} % of its final value)")
    return "\n".join(lines)


def write_summary(info: Mapping[str, Any], out: str | Path) -> list[Path]:
    """Write summary.txt and summary.json into ``out``; their paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    txt, js = out / "summary.txt", out / "summary.json"
    txt.write_text(format_summary(info) + "\n")
    js.write_text(json.dumps(dict(info), indent=2) + "\n")
    return [txt, js]


def plot_run(run_dir: str | Path, out: str | Path | None = None,
             progress: bool | None = None) -> tuple[dict[str, Any], list[Path]]:
    """Figures and summary files of a run: (summary dict, paths written)."""
    scene = load_scene(run_dir)
    out_dir = Path(out) if out is not None else scene.run_dir
    figures = make_figures(scene.run_dir, out_dir, progress=progress)
    info = summary(scene.run_dir, scene)
    return info, figures + write_summary(info, out_dir)
