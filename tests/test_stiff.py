"""Stability (issue 6): NaN/Inf detection, the hard time-step bounds, fix sdpd/melt/dt/reset, and
the stiff and extreme cases of doc/stability.rst, each of which runs stably or stops with its
message.  Decks: tests/decks/stiff_box.lmp (2D periodic liquid box), stiff_ice.lmp (ice in
water), and small inline decks."""
from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path

import numpy as np
import pytest

from conftest import DECKS
from sdpdmelt.logfile import read_thermo
from sdpdmelt.paths import run_env

os.environ.update(run_env())    # LAMMPS_PLUGIN_PATH etc. before the lammps module loads
from lammps import lammps    # noqa: E402

H = 1.5e-4    # half the kernel support of stiff_box.lmp (3 dx, dx = 1e-4 m)


class Run:
    """Outcome of one in-process LAMMPS run: the first ERROR line, warnings, last thermo block."""

    def __init__(self, log: Path, error: str, lmp_state: dict) -> None:
        text = log.read_text(errors="replace")
        self.errors = [ln for ln in text.splitlines() if ln.startswith("ERROR")]
        self.error = self.errors[0] if self.errors else error
        self.warnings = [ln for ln in text.splitlines() if ln.startswith("WARNING")]
        blocks = read_thermo(log)
        self.thermo = blocks[-1] if blocks else {}
        self.__dict__.update(lmp_state)


def run_lammps(commands: str, before=None) -> Run:
    """Run commands in a fresh LAMMPS instance (before(lmp) between the deck and a final
    'run' line if given); never raises on a LAMMPS error."""
    fd, name = tempfile.mkstemp(suffix=".log")
    os.close(fd)
    log = Path(name)
    lmp = lammps(cmdargs=["-log", str(log), "-screen", "none", "-nocite"])
    error, state = "", {}
    try:
        if before is None:
            lmp.commands_string(commands)
        else:
            body, last = commands.rsplit("\n", 1)
            lmp.commands_string(body)
            before(lmp)
            lmp.command(last)
    except Exception as exc:    # the lammps module raises on LAMMPS errors
        error = str(exc)
    finally:
        state = {"step": lmp.extract_global("ntimestep"), "natoms": lmp.get_natoms()}
        lmp.close()
    try:
        return Run(log, error, state)
    finally:
        log.unlink(missing_ok=True)


def deck(name: str, **variables: object) -> str:
    head = "".join(f'variable {k} index "{v}"\n' for k, v in variables.items())
    return head + (DECKS / name).read_text()


def box(**variables: object) -> str:
    return deck("stiff_box.lmp", **variables)


# ---- NaN / Inf detection ---------------------------------------------------------------------

def test_nan_velocity_stops_naming_atom_quantity_step() -> None:
    def poison(lmp) -> None:
        ids = lmp.numpy.extract_atom("id")
        v = lmp.numpy.extract_atom("v")
        v[int(np.flatnonzero(ids == 17)[0]), 0] = math.nan
    r = run_lammps(box(nsteps=10) + "\nrun 20", before=poison)
    assert "fix sdpd/melt/nve: atom 17 has a non-finite velocity (nan, " in r.error, r.error
    assert "at step 10: the integration is unstable" in r.error
    assert "against the stable limits of compute sdpd/melt/dt" in r.error


@pytest.mark.parametrize("value", ["1e308*10", "(1e308*10)-(1e308*10)"])
def test_non_finite_force_stops_in_the_first_kick(value: str) -> None:
    # an external force of inf (or nan) on atom 17: the kick of step 1 names the force
    r = run_lammps(box(nsteps=0) + f"""
variable bad equal {value}
group one id 17
fix bad one addforce v_bad 0 0
run 20""")
    assert "fix sdpd/melt/nve: atom 17 has a non-finite force (" in r.error, r.error
    assert "at step 1:" in r.error and r.step == 1


def test_runaway_atom_is_named_before_it_is_lost() -> None:
    # 1e300 m/s: it would cross 1e295 m in one step, far more than its 3e-4 m support; the fix
    # names it instead of LAMMPS's "Lost atoms"
    r = run_lammps(box(nsteps=0) + "\nset atom 17 vx 1e300\nrun 20")
    assert ("fix sdpd/melt/nve: atom 17 would move 1e+295 in one step at step 0 (speed 1e+300"
            in r.error), r.error
    assert "more than its kernel support 0.0003" in r.error


def test_dt_far_beyond_the_limits_with_the_check_at_warn_stops_with_a_message() -> None:
    # 10x the sound limit (3.2e-5 s): the run blows up within a few steps (measured: stable up
    # to 7x, doc/stability.rst); with dtcheck warn the fix names the first runaway atom
    r = run_lammps(box(dt=3.2e-4, nsteps=200, vrand=0.05, nve="dtcheck warn"))
    assert "exceeds the sound limit" in " ".join(r.warnings)
    assert "would move" in r.error and "more than its kernel support" in r.error, r.error
    assert 0 < r.step < 200


# ---- hard bounds -----------------------------------------------------------------------------

def test_hard_bound_at_setup_names_limit_factor_and_bound() -> None:
    # viscous limit 0.125 h^2 rho0/eta = 2.8125e-6 s with eta = 1 Pa s: 2.5x stops at set-up
    # (default hard/viscous 1.5; measured blow-up 2-2.5x)
    r = run_lammps(box(eta=1.0, dt=7.03e-6))
    assert ("fix sdpd/melt/nve: timestep 7.03e-06 exceeds the viscous limit 2.8125e-06 by a "
            "factor 2.5 at step 0, more than the hard bound 1.5" in r.error), r.error
    assert "use timestep <= 2.8125e-06" in r.error and r.step == 0


def test_hard_bound_keywords() -> None:
    # hard/viscous 3 lets 2.5x start; the instability is then caught by the displacement check
    r = run_lammps(box(eta=1.0, dt=7.03e-6, nsteps=2000, nve="hard/viscous 3"))
    assert "exceeds the viscous limit 2.8125e-06; suggested" in " ".join(r.warnings)
    assert "would move" in r.error, r.error
    # dtcheck no: no warning, no hard error at set-up
    r = run_lammps(box(eta=1.0, dt=7.03e-6, nsteps=5, nve="dtcheck no"))
    assert not r.error and not [w for w in r.warnings if "sdpd/melt/nve" in w]


def test_tiny_sound_speed_decks_run_above_the_sound_limit() -> None:
    # 3.2x the sound limit, as tests/decks/melt_single.lmp (stable up to 7x): a warning only
    r = run_lammps(box(dt=1.2e-4, nsteps=50))
    assert not r.error, r.error
    assert any("exceeds the sound limit" in w for w in r.warnings)


def test_hard_bound_checked_during_the_run() -> None:
    # dt = 4x the sound limit 0.25 h / c at rest; the box accelerates at 1000 m/s^2, so c + v
    # passes 1.25 c (5x) at t = 0.25 ms (step 2): the check every 10 steps stops it at step 10
    r = run_lammps(box(dt=1.5e-4, u0=0, jitter=0, nsteps=0, nve="every 10") + """
fix g all gravity 1000 vector 1 0 0
run 100""")
    assert "exceeds the sound limit" in r.error and "at step 10, more than the hard bound 5" \
        in r.error, r.error


def test_bad_keywords() -> None:
    for args, message in [("dtcheck maybe", "dtcheck must be error, warn or no (got maybe)"),
                          ("hard 0.5", "hard must be a finite factor >= 1 (got 0.5)"),
                          ("hard/thermal 0.9", "hard/thermal must be a finite factor >= 1 (got 0.9)"),
                          ("every -1", "every must be >= 0 steps"),
                          ("every", "keyword every needs a value"),
                          ("fast yes", "unknown keyword fast")]:
        r = run_lammps(box(nsteps=0) + f"\nfix bad all sdpd/melt/nve {args}")
        assert message in r.error, (args, r.error)


# ---- fix sdpd/melt/dt/reset ------------------------------------------------------------------

ACCEL = """
fix g all gravity 1000 vector 1 0 0
fix adapt all sdpd/melt/dt/reset {N} 0.5 {extra}
thermo_style custom step time dt f_adapt c_lim[5] c_vmax c_Tmin c_Tmax
thermo_modify format float %.17g
thermo 1
run {nsteps}"""


def test_adaptive_dt_follows_the_sound_limit_of_an_accelerating_box() -> None:
    r = run_lammps(box(nsteps=0) + ACCEL.format(N=1, extra="", nsteps=300))
    assert not r.error, r.error
    th = r.thermo
    dt, t, vmax = th["Dt"], th["Time"], th["c_vmax"]
    # every step dt = 0.5 * the smallest limit of the same state (the thermo compute sees the
    # state the fix saw): exact; here the sound limit 0.25 h/(c + vmax) binds
    np.testing.assert_allclose(dt, 0.5 * th["c_lim[5]"], rtol=1e-15)
    np.testing.assert_allclose(dt, 0.5 * 0.25 * H / (1.0 + vmax), rtol=1e-12)
    np.testing.assert_array_equal(th["f_adapt"], dt)
    # elapsed time = sum of the time steps (rounding of the printed times only)
    np.testing.assert_allclose(np.diff(t), dt[:-1], rtol=1e-9)
    # the box accelerates uniformly: vmax = g t + the initial flow (shear 0.01 m/s + pressure
    # waves, < 0.05 m/s), and the step shrinks by the factor (c + v0)/(c + v)
    assert vmax[-1] == pytest.approx(1000 * t[-1], abs=0.05)
    assert vmax[-1] > 2.0 and dt[-1] < dt[0] / 2.5
    assert th["c_Tmin"].min() > 299.99 and th["c_Tmax"].max() < 300.01    # stable, no heating


def test_adaptive_dt_every_n_steps_and_clamps() -> None:
    r = run_lammps(box(nsteps=0) + ACCEL.format(N=10, extra="", nsteps=100))
    th = r.thermo
    changed = th["Step"][1:][np.diff(th["Dt"]) != 0]
    assert len(changed) >= 5 and np.all(changed % 10 == 0)    # only at multiples of N
    r = run_lammps(box(nsteps=0) + ACCEL.format(N=1, extra="max 5e-6", nsteps=20))
    np.testing.assert_array_equal(r.thermo["Dt"], 5e-6)    # 0.5 * limit = 9e-6 s > max
    r = run_lammps(box(nsteps=0) + ACCEL.format(N=1, extra="min 5e-5", nsteps=5))
    assert not r.error and np.all(r.thermo["Dt"] == 5e-5)
    assert any("the minimum time step 5e-05 exceeds the smallest stable limit" in w
               for w in r.warnings)


def test_adaptive_dt_restart_continues_exactly(tmp_path: Path) -> None:
    # 73 steps in one run == 33 steps, restart file, 40 steps (N = 5: the reset schedule and
    # the kick state carry over); reproducible yes: the sums do not depend on the atom order,
    # which the restart changes, so time, dt and positions are bitwise the same
    def final(commands: str) -> tuple[np.ndarray, float, float]:
        out = {}

        def grab(lmp) -> None:
            x = np.array(lmp.numpy.extract_atom("x"))[:256].copy()
            ids = np.array(lmp.numpy.extract_atom("id"))[:256]
            out["x"], out["t"], out["dt"] = x[np.argsort(ids)], lmp.get_thermo("time"), \
                lmp.get_thermo("dt")
        run_lammps(commands + "\nprint done", before=grab)
        return out["x"], out["t"], out["dt"]

    restart = tmp_path / "a.restart"
    fixes = "fix g all gravity 1000 vector 1 0 0\nfix adapt all sdpd/melt/dt/reset 5 0.5\n"
    xa, ta, dta = final(box(nsteps=0, reproducible="yes") + fixes + "run 73")
    r = run_lammps(box(nsteps=0, reproducible="yes") + fixes + f"run 33\nwrite_restart {restart}")
    assert not r.error, r.error
    xb, tb, dtb = final(f"read_restart {restart}\nneighbor 3e-5 bin\n"
                        "neigh_modify every 1 delay 0 check yes\n"
                        "fix integrate all sdpd/melt/nve\n" + fixes + "run 40")
    assert (tb, dtb) == (ta, dta)
    d = xa - xb
    d -= 1.6e-3 * np.round(d / 1.6e-3)    # periodic images
    # write_restart comes after the run, not at a rebuild of the lists: the restarted run wraps
    # positions into the box at other steps, which rounds them differently (a few ulp of the
    # 1.6 mm box)
    assert np.abs(d).max() < 1e-18


def test_dt_reset_bad_arguments() -> None:
    for args, message in [("0 0.5", "N must be >= 1 steps (got 0)"),
                          ("1 1.5", "safety must be in (0, 1] (got 1.5)"),
                          ("1", "expected N safety [min DT] [max DT]"),
                          ("1 0.5 min 0", "min must be a finite time step > 0"),
                          ("1 0.5 min 2e-5 max 1e-5", "min 2e-05 must not exceed max 1e-05"),
                          ("1 0.5 every 3", "unknown keyword every")]:
        r = run_lammps(box(nsteps=0) + f"\nfix bad all sdpd/melt/dt/reset {args}")
        assert message in r.error, (args, r.error)


# ---- stiff and extreme cases (doc/stability.rst) ---------------------------------------------

def energy_drift(th: dict) -> float:
    return float(np.max(np.abs(th["c_E"] - th["c_E"][0])) / abs(th["c_E"][0]))


@pytest.mark.parametrize("eta,limit", [(1e4, 2.8125e-10), (1e13, 2.8125e-19)])
def test_high_viscosity(eta: float, limit: float) -> None:
    # a step of the sound limit's size stops at set-up, naming the viscous limit
    r = run_lammps(box(eta=eta, dt=1e-5))
    assert f"exceeds the viscous limit {limit:.6g} by a factor" in r.error, r.error
    # at 0.7x the viscous limit it runs; the shear wave decays (1e13: positions do not even
    # change in double precision, v dt / x ~ 1e-18)
    r = run_lammps(box(eta=eta, dt=0.7 * limit, nsteps=100))
    assert not r.error, r.error
    assert energy_drift(r.thermo) < 1e-9    # E conserved to rounding over 100 steps


def test_high_conductivity_keeps_temperatures_in_bounds() -> None:
    # kappa 1e4 W/m/K: thermal limit 0.1 rho cv h^2/kappa = 9.4e-7 s; at 0.8x the 290/310 K
    # jump diffuses without overshoot (maximum principle), at 3x it stops at set-up (hard 2)
    r = run_lammps(box(kappa=1e4, T1=290, T2=310, u0=0, dt=7.5e-7, nsteps=400))
    assert not r.error, r.error
    th = r.thermo
    assert th["c_Tmin"].min() >= 290 - 1e-9 and th["c_Tmax"].max() <= 310 + 1e-9
    assert th["c_Tmax"][-1] - th["c_Tmin"][-1] < 5.0    # diffused: 4 ms >> h^2/alpha
    assert energy_drift(th) < 1e-5
    r = run_lammps(box(kappa=1e4, T1=290, T2=310, dt=2.8e-6))
    assert "exceeds the thermal limit 9.4185e-07 by a factor 2.97" in r.error, r.error


def test_zero_to_hundred_celsius_jump() -> None:
    r = run_lammps(box(T1=273.15, T2=373.15, u0=0, dt=2.5e-5, nsteps=400))
    assert not r.error, r.error
    th = r.thermo
    assert th["c_Tmin"].min() >= 273.15 - 1e-9 and th["c_Tmax"].max() <= 373.15 + 1e-9
    assert energy_drift(th) < 1e-9


def test_real_water_sound_speed() -> None:
    # c = 1402 m/s: sound limit 0.25 h / (c + vmax) = 2.67e-8 s
    r = run_lammps(box(c=1402, dt=1e-5))
    assert "exceeds the sound limit 2.67" in r.error and "by a factor 374" in r.error, r.error
    r = run_lammps(box(c=1402, dt=2.5e-8, nsteps=400, vrand=0.01))
    assert not r.error, r.error
    assert r.thermo["c_vmax"].max() < 100    # pressure waves of the 5 % jitter: c * 0.05 = 70
    assert energy_drift(r.thermo) < 0.01    # measured 0.5 % (mostly kinetic energy exchange)


@pytest.mark.parametrize("hfac,dt", [(1.5, 1e-5), (6.0, 1e-5)])
def test_coarse_and_wide_kernels(hfac: float, dt: float) -> None:
    # support 1.5 dx (4 neighbours) and 6 dx (about 110 neighbours)
    r = run_lammps(box(hfac=hfac, dt=dt, nsteps=500, vrand=0.05, n=12))
    assert not r.error, r.error
    assert energy_drift(r.thermo) < 1e-3
    assert r.thermo["c_vmax"][-1] < r.thermo["c_vmax"][0]    # damped, not growing


def test_fine_resolution_with_noise() -> None:
    # dx = 0.1 um: viscous limit 2.8e-9 s, thermal 1.6e-8 s; dt = 0.7x
    r = run_lammps(box(dx=1e-7, dt=2e-9, nsteps=300, noise="yes"))
    assert not r.error, r.error
    assert abs(np.mean(r.thermo["c_Tmin"]) - 300) < 1.0


def ice(**variables: object) -> Run:
    return run_lammps(deck("stiff_ice.lmp", **variables))


@pytest.mark.parametrize("body", ["rigid", "pinned", "free"])
def test_ice_far_below_zero(body: str) -> None:
    r = ice(T_ice=223.15, body=body, nsteps=200)
    assert not r.error, r.error
    th = r.thermo
    assert np.all(th["f_phase[2]"] == 36)    # nothing melts
    assert 223.15 <= th["c_Tmin"][-1] < 230    # the coldest ice warms by conduction
    assert energy_drift(th) < 1e-9


@pytest.mark.parametrize("body", ["rigid", "free"])
def test_all_ice_melts_in_one_step(body: str) -> None:
    # every ice atom starts just past the end of its plateau: all 36 melt at step 1 and the
    # rigid body is left empty
    r = ice(frac=1.000001, T_water=273.15, body=body, nsteps=50)
    assert not r.error, r.error
    th = r.thermo
    assert th["f_phase[2]"][0] == 36 and np.all(th["f_phase[2]"][1:] == 0)
    assert energy_drift(th) < 1e-9    # the switch books U_liquid - U_solid


SMALL = """
units si
dimension 2
atom_style atomic
atom_modify map array
boundary {bnd}
region box block 0 1e-3 0 1e-3 -5e-5 5e-5 units box
create_box 1 box
mass 1 1e-5
neighbor 3e-5 bin
neigh_modify every 1 delay 0 check yes
pair_style sdpd/melt 3e-4 kernel wendland noise yes seed 5
pair_coeff 1 1 rho0 1000 c 1 cv 4186 eta 1e-3 kappa 0.6 T0 300
compute lim all sdpd/melt/dt
compute E all sdpd/melt/energy
"""


def test_single_particle() -> None:
    # alone: no pressure, friction, noise or conduction; the sound, viscous and thermal limits
    # do not apply (inf) and it moves ballistically through the periodic box
    r = run_lammps(SMALL.format(bnd="p p p") + """
create_atoms 1 single 5e-4 5e-4 0 units box
velocity all set 0.1 0 0 units box
fix integrate all sdpd/melt/nve
fix adapt all sdpd/melt/dt/reset 1 0.5
sdpd/melt/temperature all 300
variable vx1 equal vx[1]
thermo_style custom step time dt c_lim[1] c_lim[5] v_vx1 c_E
timestep 1e-4
thermo 50
run 200""")
    assert not r.error, r.error
    th = r.thermo
    assert np.all(np.isinf(th["c_lim[5]"])) and np.all(th["Dt"] == 1e-4)    # dt kept
    assert np.all(th["v_vx1"] == 0.1) and energy_drift(th) == 0.0


def test_empty_group() -> None:
    r = run_lammps(SMALL.format(bnd="p p p") + """
create_atoms 1 single 5e-4 5e-4 0 units box
create_atoms 1 single 6e-4 5e-4 0 units box
group none empty
fix integrate none sdpd/melt/nve
fix adapt none sdpd/melt/dt/reset 1 0.5
compute limnone none sdpd/melt/dt
sdpd/melt/temperature all 300
thermo_style custom step dt c_limnone[5] f_adapt
timestep 1e-5
thermo 50
run 100""")
    assert not r.error, r.error
    assert np.all(np.isinf(r.thermo["c_limnone[5]"])) and np.all(r.thermo["Dt"] == 1e-5)


BLOB = """
lattice sq 1e-4 origin 0.5 0.5 0
region blob block 2 6 2 6 INF INF
create_atoms 1 region blob
velocity all set 0.2 0 0 units box
fix integrate all sdpd/melt/nve
sdpd/melt/temperature all 300
thermo_style custom step atoms c_E
{modify}
timestep 2e-5
thermo 50
run 1000"""


def test_particles_leaving_a_non_periodic_box() -> None:
    # fixed boundaries: LAMMPS's lost-atoms error (default), or the atoms are deleted
    r = run_lammps(SMALL.format(bnd="f f p") + BLOB.format(modify=""))
    assert "Lost atoms: original 16" in r.error, r.error
    r = run_lammps(SMALL.format(bnd="f f p") + BLOB.format(modify="thermo_modify lost ignore"))
    assert not r.error, r.error
    assert r.natoms < 16 and r.step == 1000
    # shrink-wrapped: the box follows the blob
    r = run_lammps(SMALL.format(bnd="s s p") + BLOB.format(modify=""))
    assert not r.error and r.natoms == 16, r.error
