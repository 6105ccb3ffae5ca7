"""Bad input stops with a LAMMPS error that names the argument (never a crash or a NaN)."""
from __future__ import annotations


import pytest

from lmp_inprocess import lammps, lammps_error as _lammps_error

SETUP = """
units si
dimension {dim}
atom_style atomic
{atom_modify}
boundary p p p
lattice {lattice} 1e-6
region box block 0 5 0 5 {zrange}
create_box 1 box
create_atoms 1 box
mass 1 1e-15
neighbor 3e-7 bin
"""
GOOD_STYLE = "pair_style sdpd/melt 2.5e-6 noise no"
GOOD_COEFF = "pair_coeff 1 1 rho0 1000 c 1 cv 4186 eta 1e-3 kappa 0.6 T0 300"


def lammps_error(commands: list[str], dim: int = 3, atom_modify: str = "") -> str:
    """Run commands after SETUP (in dim dimensions) in a fresh LAMMPS; its error ('' if none)."""
    setup = SETUP.format(dim=dim, atom_modify=atom_modify, lattice="sc" if dim == 3 else "sq",
                         zrange="0 5" if dim == 3 else "-0.5 0.5")
    return _lammps_error(setup, commands)


CASES = [
    # (commands, substrings the message must contain)
    (["pair_style sdpd/melt"], ["expected a cutoff"]),
    (["pair_style sdpd/melt -1 noise no"], ["cutoff = -1", "must be > 0"]),
    (["pair_style sdpd/melt 0 noise no"], ["cutoff = 0", "must be > 0"]),
    (["pair_style sdpd/melt abc noise no"], ["abc"]),
    (["pair_style sdpd/melt 2.5e-6 kernel cubic noise no"], ["kernel", "cubic", "lucy or wendland"]),
    (["pair_style sdpd/melt 2.5e-6 eos ideal noise no"], ["eos", "ideal"]),
    (["pair_style sdpd/melt 2.5e-6 noise maybe"], ["noise", "maybe", "yes or no"]),
    (["pair_style sdpd/melt 2.5e-6"], ["noise yes needs 'seed N'"]),
    (["pair_style sdpd/melt 2.5e-6 seed -3"], ["seed", "-3", "must be > 0"]),
    (["pair_style sdpd/melt 2.5e-6 seed"], ["keyword 'seed' needs a value"]),
    (["pair_style sdpd/melt 2.5e-6 colour red noise no"], ["unknown keyword 'colour'"]),
    ([GOOD_STYLE, "pair_coeff 1 1"], ["expected I J keyword value"]),
    ([GOOD_STYLE, "pair_coeff 1 1 rho0 1000 c 1"], ["type 1 needs", "missing: cv eta kappa T0"]),
    ([GOOD_STYLE, GOOD_COEFF.replace("eta 1e-3", "eta -1")], ["eta = -1", "must be >= 0"]),
    ([GOOD_STYLE, GOOD_COEFF.replace("kappa 0.6", "kappa -0.5")], ["kappa = -0.5", "must be >= 0"]),
    ([GOOD_STYLE, GOOD_COEFF.replace("cv 4186", "cv -1")], ["cv = -1", "must be > 0"]),
    ([GOOD_STYLE, GOOD_COEFF.replace("cv 4186", "cv 0")], ["cv = 0", "must be > 0"]),
    ([GOOD_STYLE, GOOD_COEFF.replace("rho0 1000", "rho0 0")], ["rho0 = 0", "must be > 0"]),
    ([GOOD_STYLE, GOOD_COEFF.replace("c 1 ", "c -2 ")], ["c = -2", "must be > 0"]),
    ([GOOD_STYLE, GOOD_COEFF.replace("T0 300", "T0 -5")], ["T0 = -5", "must be > 0"]),
    ([GOOD_STYLE, GOOD_COEFF + " zeta -1"], ["zeta = -1", "must be >= 0"]),
    # 3D: zeta <= 5/3 eta
    ([GOOD_STYLE, GOOD_COEFF + " zeta 2e-3"], ["zeta = 0.002", "(D+2)/D eta", "zeta/cap"]),
    ([GOOD_STYLE, GOOD_COEFF + " gamma 1"], ["gamma = 1", "must be > 1"]),
    ([GOOD_STYLE, GOOD_COEFF + " cut -1"], ["cut = -1", "must be > 0"]),
    ([GOOD_STYLE, GOOD_COEFF + " viscosity 3"], ["unknown keyword 'viscosity'"]),
    ([GOOD_STYLE, GOOD_COEFF + " eta"], ["keyword 'eta' needs a value"]),
    ([GOOD_STYLE, GOOD_COEFF, "run 1"], ["needs fix sdpd/melt/nve"]),
    ([GOOD_STYLE, GOOD_COEFF, "fix 1 all sdpd/melt/nve extra"], ["unknown keyword extra"]),
    (["pair_style lj/cut 2.5e-6", "pair_coeff * * 1 1", "fix 1 all sdpd/melt/nve", "run 1"],
     ["needs pair_style sdpd/melt"]),
    ([GOOD_STYLE, GOOD_COEFF, "sdpd/melt/temperature all -4"], ["T = -4", "must be > 0"]),
    ([GOOD_STYLE, GOOD_COEFF, "sdpd/melt/temperature nogroup 300"], ["group 'nogroup'"]),
    ([GOOD_STYLE, GOOD_COEFF, "compute s all sdpd/melt/atom colour"], ["unknown value 'colour'"]),
    (["pair_style sdpd/melt 2.5e-6 eos taylor noise no", GOOD_COEFF + " alpha 10",
      "fix 1 all sdpd/melt/nve", "run 0"], ["alpha = 10", "non-convex"]),
]


@pytest.mark.parametrize("commands,expected", CASES, ids=[" | ".join(c[0][-1:]) for c in CASES])
def test_bad_input_names_the_argument(commands: list[str], expected: list[str]) -> None:
    msg = lammps_error(commands)
    assert msg, f"no error for {commands}"
    for text in expected:
        assert text in msg, f"{text!r} not in {msg!r}"


def test_wrong_atom_style_without_ids() -> None:
    msg = lammps_error([GOOD_STYLE, GOOD_COEFF, "fix 1 all sdpd/melt/nve", "run 0"],
                       atom_modify="atom_modify id no")
    assert "requires atom IDs" in msg


def test_units_without_consistent_energy() -> None:
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        lmp.commands_string(SETUP.replace("units si", "units real").format(
            dim=3, atom_modify="", lattice="sc", zrange="0 5").replace("1e-6", "3")
            .replace("neighbor 3e-7 bin", "neighbor 0.3 bin"))
        lmp.command("pair_style sdpd/melt 7 noise no")
        lmp.command(GOOD_COEFF)
        lmp.command("fix 1 all sdpd/melt/nve")
        with pytest.raises(Exception, match="does not support units real"):
            lmp.command("run 0")
    finally:
        lmp.close()


def test_zeta_above_limit_is_capped_on_request() -> None:
    # 2D limit: zeta <= 2 eta; with zeta/cap yes the run proceeds (with a warning)
    msg = lammps_error(["pair_style sdpd/melt 2.5e-6 noise no zeta/cap yes",
                        GOOD_COEFF + " zeta 5e-3", "fix 1 all sdpd/melt/nve", "run 1"], dim=2)
    assert msg == ""
    msg = lammps_error([GOOD_STYLE, GOOD_COEFF + " zeta 2.5e-3"], dim=2)
    assert "zeta = 0.0025" in msg and "0.002" in msg
