"""Validation cases couette, poiseuille and shear2 (issue "Validation suite: error against run
time"): their quick levels run, the errors fall with resolution, and the finest quick error is
below a bound.

The bounds are the measured errors of the finest quick level (Wendland C2, support 3 dx, one
rank; the runs are deterministic) with a margin of about 20 % for other compilers and rank
counts, and for shear2 the issue's target:

* couette, M = 16: 0.0163 (measured).  Mostly the O(dx) offset of the no-slip plane, 0.09 dx
  beyond the first wall row, at t = 0.1 h^2/nu; bound 0.02.
* poiseuille, M = 16: 0.0383 (measured).  The same offset in the steady profile, which scales
  as (h + 2 delta)^2, and the effective viscosity of the lattice sums (0.994-0.997 nu); bound
  0.045.
* shear2, M = 10: 0.0151 (measured, at t = 1 s); bound: the issue's target 0.02.
"""
from __future__ import annotations

import importlib
from pathlib import Path

import pytest

BOUNDS = {"couette": 0.02, "poiseuille": 0.045, "shear2": 0.02}


@pytest.fixture(scope="module", params=sorted(BOUNDS))
def quick_results(request: pytest.FixtureRequest,
                  tmp_path_factory: pytest.TempPathFactory) -> tuple[object, list[dict]]:
    case = importlib.import_module(f"sdpdmelt.cases.{request.param}")
    root = tmp_path_factory.mktemp(request.param)
    results = []
    for level in case.levels(quick=True):
        workdir = root / level["label"]
        results.append(case.run_level(level, Path(workdir), 1))
    return case, results


def test_interface(quick_results: tuple[object, list[dict]]) -> None:
    case, results = quick_results
    assert case.ORDER_VAR == "dx" and case.NAME in BOUNDS
    assert len(case.levels(quick=True)) >= 4 and len(case.levels(quick=False)) >= 4
    for res in results:
        assert set(res) == {"resolution", "error", "metrics", "wall_time", "atom_steps"}
        assert res["wall_time"] > 0.0 and res["atom_steps"] > 0.0
        assert all(isinstance(v, float) for v in res["metrics"].values())
    assert results[0]["resolution"] > results[-1]["resolution"]    # coarse to fine


def test_errors_fall_with_resolution(quick_results: tuple[object, list[dict]]) -> None:
    case, results = quick_results
    errors = [r["error"] for r in results]
    assert all(b < a for a, b in zip(errors, errors[1:])), errors
    assert errors[-1] < BOUNDS[case.NAME], errors
    if case.TARGET is not None:
        assert errors[-1] < case.TARGET


def test_quick_levels_are_cheap(quick_results: tuple[object, list[dict]]) -> None:
    _, results = quick_results
    assert sum(r["wall_time"] for r in results) < 30.0


def test_no_slip_plane_on_the_first_wall_row(quick_results: tuple[object, list[dict]]) -> None:
    """The steady profile puts the plates 0.09-0.11 dx beyond the first wall rows (the lattice
    sums give 0.094 dx at 3 dx), the usual plane half a spacing beyond the last fluid row is
    much worse, and the effective viscosity is within 1 % of nu (measured 0.994-1.001 from
    Poiseuille's steady profile; from the start-up profile at the finest quick level 0.995
    (Couette), 1.001 (Poiseuille))."""
    case, results = quick_results
    if case.NAME not in ("couette", "poiseuille"):
        pytest.skip("channel cases only")
    for res in results:
        m = res["metrics"]
        assert 0.05 < m["plane_offset_dx"] < 0.15, m
        assert m["error_planes_half_spacing"] > 3.0 * res["error"], m
        if case.NAME == "poiseuille":
            assert 0.98 < m["nu_fit_steady"] < 1.01, m
    assert 0.98 < results[-1]["metrics"]["nu_fit"] < 1.01, results[-1]["metrics"]


def test_two_layer_symmetry_and_viscosity(quick_results: tuple[object, list[dict]]) -> None:
    case, results = quick_results
    if case.NAME != "shear2":
        pytest.skip("other case")
    for res in results:
        m = res["metrics"]
        assert max(m[f"asymmetry_t{t:g}"] for t in case.TIMES) < 1e-10, m
        assert 0.97 < m["nu_fit"] < 1.0, m
