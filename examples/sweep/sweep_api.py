"""The ice-block sweep from Python: run it, read the table, plot, look into one trajectory.

    source scripts/env.sh
    python examples/sweep/sweep_api.py                  # local: 2 runs at a time
    python examples/sweep/sweep_api.py --partitions 2   # one mpirun job of 2 LAMMPS partitions
    python examples/sweep/sweep_api.py --config examples/sweep/melt.toml   # a faster sweep

Running it again only runs what is missing (nothing, the second time).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import sdpdmelt
from sdpdmelt.logfile import read_thermo
from sdpdmelt.sweep import load_config, read_table
from sdpdmelt.sweepplot import plot_sweep
from sdpdmelt.trajectory import column_series, open_trajectory

HERE = Path(__file__).resolve().parent


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=HERE / "ice-block.toml")
    parser.add_argument("--partitions", type=int, default=None)
    parser.add_argument("--out", type=Path, default=None, help="the sweep folder")
    args = parser.parse_args()

    # The TOML config, as `sdpdmelt sweep` reads it; it can be changed before running, e.g.
    # cfg.parameters["Tplate"].append(298.15). A dict of the same structure works too:
    # sdpdmelt.sweep({"sweep": {"deck": "in.deck"}, "parameters": {"T": [1, 2]}, ...}).
    cfg = load_config(args.config, output=args.out)
    result = sdpdmelt.sweep(cfg, partitions=args.partitions, progress=True)
    print(result.summary())

    # The table: one row per run. pandas users: pandas.read_csv(result.table).
    rows = read_table(result.table)
    columns = [*cfg.parameters, "status", *cfg.quantities]
    print("  ".join(columns))
    for row in rows:
        print("  ".join(row.get(c, "") or "-" for c in columns))

    # A quantity against a parameter, one line per combination of the others.
    for path in plot_sweep(result.folder):
        print(f"wrote {path}")

    # One run's trajectory with MDAnalysis: the number of solid (phase 0) particles over time.
    for res in result.results:
        run_dir = result.folder / "runs" / res["run"]
        dumps = sorted(run_dir.glob("*.dump"))
        if res["status"] != "ok" or not dumps:
            continue
        thermo = read_thermo(run_dir / res["log"])[-1]  # dt from the log's Step and Time
        dt = (thermo["Time"][-1] - thermo["Time"][0]) / (thermo["Step"][-1] - thermo["Step"][0])
        universe = open_trajectory(dumps[0], dt=float(dt))
        times, solid = column_series(universe, "phase", reduce=lambda p: np.sum(p == 0))
        print(f"{res['run']}: {universe.atoms.n_atoms} particles, {len(times)} frames; solid "
              f"particles {int(solid[0])} at t = {times[0]:g} -> {int(solid[-1])} at "
              f"t = {times[-1]:g}")
        break
    return 0 if not (result.failed or result.pending) else 1


if __name__ == "__main__":
    raise SystemExit(main())
