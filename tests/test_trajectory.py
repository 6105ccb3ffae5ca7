"""Tests of the MDAnalysis reader for our dumps (sdpdmelt.trajectory)."""
from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np
import pytest

from sdpdmelt.errors import SdpdMeltError
from sdpdmelt.logfile import read_dump
from sdpdmelt.trajectory import (
    DUMP_COLUMNS, column_series, dump_atom_counts, dump_columns, open_trajectory,
)

from conftest import RunDeck

HEADER = "ITEM: ATOMS id type x y z vx vy vz entropy temperature phase melt_fraction\n"


def frame(step: int, rows: list[str], natoms: int | None = None) -> str:
    """One frame of a dump custom with our columns (rows in any id order)."""
    return (f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{natoms or len(rows)}\n"
            "ITEM: BOX BOUNDS pp pp pp\n0.0 6e-3\n-1e-3 2e-3\n-1e-3 1e-3\n"
            + HEADER + "".join(r + "\n" for r in rows))


# 3 particles; particle 2 melts between the frames (type 1 -> 2, phase 0 -> 1)
SYNTHETIC = (
    frame(0, ["2 1 3e-3 1e-3 0 0 0 0 0.0 273.15 0 0.0",
              "1 1 1e-3 1e-3 0 0 0 0 0.0 273.15 0 0.0",
              "3 1 5e-3 1e-3 0 0 0 0 0.0 273.15 0 0.0"])
    + frame(100, ["1 1 1e-3 1e-3 0 0 0 0 5.0 273.15 0 0.5",
                  "2 2 3e-3 1.5e-3 0 0 1e-3 0 12.0 275.15 1 1.0",
                  "3 1 5e-3 1e-3 0 0 0 0 5.0 273.15 0 0.5"])
)


def test_open_trajectory_custom_columns(tmp_path: Path) -> None:
    path = tmp_path / "melt.dump"
    path.write_text(SYNTHETIC)
    u = open_trajectory(path, dt=0.01)
    assert u.atoms.n_atoms == 3 and u.trajectory.n_frames == 2
    ts = u.trajectory[0]
    for name in (*DUMP_COLUMNS, "type"):
        assert name in ts.data, name
    np.testing.assert_allclose(ts.data["temperature"], [273.15] * 3)
    ts = u.trajectory[1]
    assert ts.time == pytest.approx(1.0) and ts.data["step"] == 100
    # in atom-id order, like read_dump
    np.testing.assert_allclose(ts.data["entropy"], [5.0, 12.0, 5.0])
    np.testing.assert_allclose(ts.data["phase"], [0, 1, 0])
    np.testing.assert_allclose(ts.data["melt_fraction"], [0.5, 1.0, 0.5])
    # the current type is in ts.data; the topology keeps the first frame's types
    np.testing.assert_allclose(ts.data["type"], [1, 2, 1])
    assert list(u.atoms.types) == ["1", "1", "1"]
    # positions from the box's lower corner (y from -1e-3), float32
    np.testing.assert_allclose(ts.positions[1], [3e-3, 2.5e-3, 1e-3], rtol=1e-6)
    np.testing.assert_allclose(ts.velocities[1], [0.0, 1e-3, 0.0])
    times, liquid = column_series(u, "phase", reduce=np.sum)
    np.testing.assert_allclose(times, [0.0, 1.0])
    np.testing.assert_allclose(liquid, [0, 1])
    _, t_solid = column_series(u, "temperature", where=lambda ts: ts.data["phase"] == 0)
    np.testing.assert_allclose(t_solid, [273.15, 273.15])


def test_selected_columns_and_gzip(tmp_path: Path) -> None:
    path = tmp_path / "melt.dump.gz"
    with gzip.open(path, "wt") as fh:
        fh.write(SYNTHETIC)
    u = open_trajectory(path, columns=["temperature"])
    ts = u.trajectory[1]
    assert set(ts.data) >= {"temperature", "type"} and "entropy" not in ts.data
    assert ts.time == pytest.approx(100.0)  # no dt: times are steps
    with pytest.raises(SdpdMeltError, match="no per-atom column 'entropy'"):
        column_series(u, "entropy")
    with pytest.raises(SdpdMeltError, match="no column pressure in the dump"):
        open_trajectory(path, columns=["temperature", "pressure"])
    assert dump_columns(path)[:2] == ["id", "type"]


def test_changing_particle_count_is_a_clear_error(tmp_path: Path) -> None:
    path = tmp_path / "lost.dump"
    path.write_text(SYNTHETIC + frame(200, ["1 1 1e-3 1e-3 0 0 0 0 5.0 273.15 0 0.5",
                                            "3 1 5e-3 1e-3 0 0 0 0 5.0 273.15 0 0.5"]))
    steps, counts = dump_atom_counts(path)
    assert steps.tolist() == [0, 100, 200] and counts.tolist() == [3, 3, 2]
    with pytest.raises(SdpdMeltError) as info:
        open_trajectory(path)
    message = str(info.value)
    assert "changes from 3 to 2 at timestep 200" in message and "iter_dump" in message
    assert "\n" not in message
    assert len(read_dump(path)) == 3  # our own reader copes


def test_bad_files(tmp_path: Path) -> None:
    with pytest.raises(SdpdMeltError, match="dump not found"):
        open_trajectory(tmp_path / "none.dump")
    (tmp_path / "empty.dump").write_text("")
    with pytest.raises(SdpdMeltError, match="no frame"):
        open_trajectory(tmp_path / "empty.dump")
    (tmp_path / "noid.dump").write_text(SYNTHETIC.replace("ITEM: ATOMS id type", "ITEM: ATOMS "
                                                          "ident kind"))
    with pytest.raises(SdpdMeltError, match="needs the id and type columns"):
        open_trajectory(tmp_path / "noid.dump")


def test_real_dump_matches_read_dump(run_deck: RunDeck, tmp_path: Path) -> None:
    """The dump of tests/decks/sweep_melt.lmp: MDAnalysis sees what read_dump sees, and the
    particles melt (phase 0 -> 1, type 1 -> 2) with the count unchanged."""
    run_deck("sweep_melt.lmp", name="melt", nsteps=200, every=20)
    path = tmp_path / "melt" / "melt.dump"
    u = open_trajectory(path, dt=0.01)
    frames = read_dump(path)
    assert u.trajectory.n_frames == len(frames) == 11
    for ts, (step, data) in zip(u.trajectory, frames):
        assert ts.data["step"] == step
        for name in DUMP_COLUMNS:
            np.testing.assert_allclose(ts.data[name], data[name], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(ts.data["type"], data["type"])
    times, liquid = column_series(u, "phase", reduce=np.sum)
    assert liquid[0] == 0 and liquid[-1] == 3
    np.testing.assert_allclose(times[-1], 2.0)
    assert u.trajectory[-1].data["type"].tolist() == [2, 2, 2]
