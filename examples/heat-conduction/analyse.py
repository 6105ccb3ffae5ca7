"""Compare the heat-conduction example with the analytic contact solution; write a PNG.

Usage: python analyse.py RUN_DIR   (RUN_DIR holds profile.dump of in.heat-conduction)
"""
from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt    # noqa: E402
import numpy as np    # noqa: E402

from sdpdmelt.analytic import (Material, contact_profile, contact_temperature,    # noqa: E402
                               fit_contact_temperature, periodic_interface_distance)
from sdpdmelt.logfile import read_dump    # noqa: E402

ICE = Material(k=2.1, rho=917.0, c=2097.0)
WATER = Material(k=0.561, rho=999.84, c=4219.9)
T_ICE, T_WATER, LENGTH = 273.15, 293.15, 80e-3


def main(run_dir: Path) -> int:
    step, frame = read_dump(run_dir / "profile.dump")[-1]
    t_end = step * 0.02    # the deck's default time step
    s = periodic_interface_distance(frame["x"], LENGTH)
    temp = frame["c_st"]
    tc = contact_temperature(ICE, T_ICE, WATER, T_WATER)
    tc_fit = fit_contact_temperature(s, temp, t_end, ICE, T_ICE, WATER, T_WATER)
    exact = contact_profile(s, t_end, ICE, T_ICE, WATER, T_WATER)
    l2 = np.sqrt(np.mean((temp - exact) ** 2)) / (T_WATER - T_ICE)

    order = np.argsort(s)
    xs = np.linspace(s.min(), s.max(), 400)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(xs * 1e3, contact_profile(xs, t_end, ICE, T_ICE, WATER, T_WATER) - 273.15, "k-",
            label="analytic")
    ax.plot(s[order] * 1e3, temp[order] - 273.15, "o", ms=3, label="sdpd/melt particles")
    ax.axhline(tc - 273.15, color="grey", ls=":", label=f"Tc = {tc - 273.15:.2f} C")
    ax.set_xlabel("distance from interface (mm), ice < 0 < water")
    ax.set_ylabel("temperature (C)")
    ax.set_title(f"two blocks in contact, t = {t_end:g} s")
    ax.legend()
    fig.tight_layout()
    png = run_dir / "profile.png"
    fig.savefig(png, dpi=120)
    print(f"contact temperature: {tc_fit:.3f} K measured, {tc:.3f} K analytic "
          f"({abs(tc_fit - tc) / (T_WATER - T_ICE) * 100:.2f} % of the step); "
          f"profile L2 error {l2 * 100:.2f} %; plot: {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else ".")))
