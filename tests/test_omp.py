"""pair_style sdpd/melt/omp (-sf omp): the same results as the serial style.

The random numbers are keyed by (seed, step, tags), not by thread, so the threaded style must
reproduce the serial one: bitwise on one thread; to round-off on two threads with half lists
(the per-thread force copies are summed in another order); bitwise on any thread count with
`reproducible yes` (every thread writes only its own atoms, in tag order)."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import RunDeck, last_frame

COLUMNS = ("xu", "yu", "zu", "vx", "vy", "vz", "c_st[1]")


def _state(res) -> dict[str, np.ndarray]:
    return last_frame(res.log_path.parent / "final.dump")


def _omp(threads: int) -> tuple[str, ...]:
    return ("-sf", "omp", "-pk", "omp", str(threads))


def _uses_omp_style(res) -> bool:
    return "pair sdpd/melt/omp" in res.log_path.read_text()


@pytest.mark.parametrize("newton", ["on", "off"])
def test_omp_matches_serial(run_deck: RunDeck, newton: str) -> None:
    common = dict(noise="yes", nsteps=100, newton=newton)
    ref = _state(run_deck("box.lmp", name="serial", **common))
    one = run_deck("box.lmp", name="omp1", extra_args=_omp(1), **common)
    two = run_deck("box.lmp", name="omp2", extra_args=_omp(2), **common)
    assert _uses_omp_style(one) and _uses_omp_style(two)
    a, b = _state(one), _state(two)
    for col in COLUMNS:
        # one thread: the same operations in the same order as the serial style
        assert np.array_equal(a[col], ref[col]), col
        # two threads: the thread copies are reduced in another order; 100 noisy steps keep
        # round-off (1e-16) well below 1e-10
        scale = np.abs(ref[col]).max()
        assert np.abs(b[col] - ref[col]).max() <= 1e-10 * scale, col


def test_omp_reproducible_is_bitwise_for_any_thread_count(run_deck: RunDeck) -> None:
    common = dict(noise="yes", nsteps=100, reproducible="yes")
    ref = _state(run_deck("box.lmp", name="serial", **common))
    two = run_deck("box.lmp", name="omp2", extra_args=_omp(2), **common)
    three = run_deck("box.lmp", name="omp3", extra_args=_omp(3), **common)
    assert _uses_omp_style(two) and _uses_omp_style(three)
    for res in (two, three):
        st = _state(res)
        for col in COLUMNS:
            assert np.array_equal(st[col], ref[col]), col


def test_reproducible_matches_the_half_list(run_deck: RunDeck) -> None:
    # the full list evaluates every pair from both sides: the same physics, other round-off
    common = dict(noise="yes", nsteps=100)
    half = _state(run_deck("box.lmp", name="half", **common))
    full = _state(run_deck("box.lmp", name="full", reproducible="yes", **common))
    for col in COLUMNS:
        scale = np.abs(half[col]).max()
        assert np.abs(full[col] - half[col]).max() <= 1e-10 * scale, col


def test_omp_momentum_conserved(run_deck: RunDeck) -> None:
    res = run_deck("box.lmp", np=1, name="mom", extra_args=_omp(2), noise="yes", nsteps=200)
    th = res.thermo[-1]
    p = np.stack([th["c_P[1]"], th["c_P[2]"], th["c_P[3]"]], axis=1)
    # each pair adds and subtracts the same force: the total stays at round-off (see
    # test_pair_sdpd_melt.py)
    assert np.all(np.abs(p).max(axis=1) <= 1e-12 * th["c_P[4]"]), p
