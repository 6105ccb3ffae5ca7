"""The side-by-side anchors of the validation suite: LAMMPS's own RHEO and SPH packages on the
one-phase Stefan problem and on two half-spaces in contact (quick levels, a few seconds)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from sdpdmelt.cases import anchor_rheo, anchor_sph


@pytest.fixture(scope="module")
def rheo_runs(tmp_path_factory: pytest.TempPathFactory) -> list[dict]:
    base = tmp_path_factory.mktemp("rheo")
    return [anchor_rheo.run_rheo_stefan(lv, base / lv["label"], 1)
            for lv in anchor_rheo.levels(quick=True)]


@pytest.fixture(scope="module")
def sph_runs(tmp_path_factory: pytest.TempPathFactory) -> list[dict]:
    base = tmp_path_factory.mktemp("sph")
    return [anchor_sph.run_sph_contact(lv, base / lv["label"], 1)
            for lv in anchor_sph.levels(quick=True)]


def _check_contract(run: dict) -> None:
    assert set(run) >= {"resolution", "error", "metrics", "wall_time", "atom_steps"}
    assert math.isfinite(run["error"]) and run["error"] >= 0.0
    assert run["wall_time"] > 0.0 and run["atom_steps"] > 0.0


def test_levels_coarse_to_fine() -> None:
    for mod in (anchor_rheo, anchor_sph):
        for quick in (True, False):
            dxs = [lv["dx"] for lv in mod.levels(quick)]
            assert len(dxs) >= 4 and dxs == sorted(dxs, reverse=True)
    assert [lv["dx"] for lv in anchor_rheo.levels(False)] == [5e-4, 2.5e-4, 1.25e-4, 6.25e-5]
    assert [lv["dx"] for lv in anchor_sph.levels(False)] == [2e-3, 1e-3, 5e-4, 2.5e-4]


def test_rheo_stefan_converges(rheo_runs: list[dict]) -> None:
    for run in rheo_runs:
        _check_contract(run)
        m = run["metrics"]
        assert m["max_speed"] == 0.0                     # nothing moves
        assert abs(m["wall_T_min"] - 293.15) < 1e-6      # the reservoir wall holds T_w
    errors = [r["error"] for r in rheo_runs]
    # measured 0.376, 0.182, 0.108, 0.054: first order, the front lagging (the constant-T
    # wall particles act as a wall about dx/2 below y = 0)
    assert all(b < a for a, b in zip(errors, errors[1:])), errors
    assert all(r["metrics"]["front_signed_error"] < 0.0 for r in rheo_runs)
    assert 0.03 < errors[-1] < 0.08
    order = np.polyfit(np.log([r["resolution"] for r in rheo_runs]), np.log(errors), 1)[0]
    assert 0.7 < order < 1.3, order
    l2 = [r["metrics"]["liquid_T_L2"] for r in rheo_runs[1:]]   # dx = 1 mm: nothing liquid
    assert all(math.isfinite(v) for v in l2) and all(b < a for a, b in zip(l2, l2[1:])), l2


def test_sph_contact_converges(sph_runs: list[dict]) -> None:
    for run in sph_runs:
        _check_contract(run)
        assert run["metrics"]["esph_drift"] < 1e-12      # sum esph = energy, conserved
    errors = [r["error"] for r in sph_runs]
    # measured 0.0080, 0.0024, 0.0010, 0.00067, tending to ~6e-4: the floor of the geometry, an
    # 80 mm periodic slab being not quite two half-spaces (a fine 1D finite-volume solution of
    # the slab gives 6.7e-4, profile L2 2.9e-3)
    assert all(b < a for a, b in zip(errors, errors[1:])), errors
    assert errors[-1] < 2e-3
    l2 = [r["metrics"]["profile_L2"] for r in sph_runs]
    assert all(b < a for a, b in zip(l2, l2[1:])), l2


def test_sph_single_lattice_conserves_temperature_not_energy(sph_runs: list[dict]) -> None:
    """esph = T on one lattice: T_c goes to the sqrt(alpha)-weighted mean, 3.5 K too cold."""
    for run in sph_runs[1:]:
        m = run["metrics"]
        assert abs(m["naive_Tc_fit"] - m["naive_Tc_limit"]) < 0.05
        assert m["naive_error"] > 0.15
