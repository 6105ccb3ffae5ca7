"""Run LAMMPS commands in-process (the `lammps` module) and get the error message they stop with.

Shared by the bad-input tests.  The module is imported after os.environ has the paths of
sdpdmelt's runner (LAMMPS_PLUGIN_PATH etc.), so the plugin loads."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

from sdpdmelt.paths import run_env

os.environ.update(run_env())
from lammps import lammps    # noqa: E402


def full_message(log: Path, exc: Exception) -> str:
    """The Python module cuts messages at 100 characters; the log file has the whole line."""
    lines = [ln for ln in log.read_text(errors="replace").splitlines() if ln.startswith("ERROR")]
    return lines[-1] if lines else str(exc)


def lammps_error(setup: str, commands: list[str]) -> str:
    """Run setup, then commands, in a fresh LAMMPS; its error message ('' if none)."""
    fd, name = tempfile.mkstemp(suffix=".log")
    os.close(fd)
    log = Path(name)
    lmp = lammps(cmdargs=["-log", str(log), "-screen", "none", "-nocite"])
    try:
        lmp.commands_string(setup)
        for cmd in commands:
            lmp.command(cmd)
    except Exception as exc:    # the lammps module raises on LAMMPS errors
        lmp.close()
        return full_message(log, exc)
    finally:
        lmp.close()
        log.unlink(missing_ok=True)
    return ""
