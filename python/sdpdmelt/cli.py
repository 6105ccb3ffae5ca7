"""Command line interface: ``sdpdmelt SUBCOMMAND ...``."""
from __future__ import annotations

import argparse
import subprocess
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NoReturn

from . import __version__
from .errors import LammpsError, SdpdMeltError
from .paths import build_dir, check_built, lmp_executable, plugin_library, repo_root, run_env

PROG = "sdpdmelt"


class UsageError(SdpdMeltError):
    """Bad command line arguments."""


class _Parser(argparse.ArgumentParser):
    """ArgumentParser that raises UsageError instead of printing usage and exiting."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(message)


def _fail(message: str) -> None:
    print(f"{PROG}: error: {' '.join(str(message).split())}", file=sys.stderr)


# --------------------------------------------------------------------------- run

def _add_run(p: argparse.ArgumentParser) -> None:
    p.add_argument("deck", type=Path, help="LAMMPS input deck")
    p.add_argument("--np", type=int, default=1, metavar="N", help="MPI ranks (mpirun -np N; default 1)")
    p.add_argument("-v", "--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="pass a LAMMPS variable (-var NAME VALUE); repeatable")
    p.add_argument("--workdir", type=Path, default=None, metavar="DIR",
                   help="working directory (default: the deck's folder)")
    p.add_argument("--log", type=Path, default=None, metavar="FILE",
                   help="LAMMPS log file (default: log.NAME / NAME.log in the working directory)")
    p.add_argument("--timeout", type=float, default=None, metavar="SECONDS", help="kill LAMMPS after this time")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _cmd_run(args: argparse.Namespace) -> int:
    from .runner import run

    if args.np < 1:
        raise UsageError(f"--np must be >= 1, got {args.np}")
    result = run(
        args.deck, np=args.np, variables=dict(args.var), workdir=args.workdir,
        log=args.log, progress=not args.no_progress, timeout=args.timeout,
    )
    print(f"{PROG}: done in {result.wall_time:.2f} s, {result.steps} steps, log: {result.log_path}")
    return 0


# --------------------------------------------------------------------------- info

def _add_info(p: argparse.ArgumentParser) -> None:
    pass


def _lammps_version(lmp: Path) -> list[str]:
    try:
        out = subprocess.run([str(lmp), "-h"], env=run_env(), capture_output=True, text=True,
                             errors="replace", timeout=60, stdin=subprocess.DEVNULL).stdout
    except (OSError, subprocess.TimeoutExpired) as exc:
        return [f"(lmp -h failed: {exc})"]
    lines = [ln.strip() for ln in out.splitlines() if ln.strip()]
    keep = lines[:1] + [ln for ln in lines if ln.startswith(("OS:", "MPI v"))]
    pkgs = next((lines[i + 1] for i, ln in enumerate(lines[:-1]) if ln == "Installed packages:"), None)
    if pkgs:
        keep.append(f"Packages: {pkgs}")
    return keep or ["(no output from lmp -h)"]


def _cmd_info(args: argparse.Namespace) -> int:
    lmp = lmp_executable()
    print(f"sdpdmelt   {__version__}")
    print(f"repo root  {repo_root()}")
    print(f"build dir  {build_dir()}")
    print(f"lmp        {lmp}{'' if lmp.is_file() else '  (missing)'}")
    plugin = plugin_library()
    print(f"plugin     {plugin}{'' if plugin.is_file() else '  (missing)'}")
    if lmp.is_file():
        for line in _lammps_version(lmp):
            print(f"LAMMPS     {line}")
    try:
        check_built()
        print("build      ok")
    except SdpdMeltError as exc:
        print(f"build      not ready: {exc}")
    return 0


# --------------------------------------------------------------------------- plot

def _add_plot(p: argparse.ArgumentParser) -> None:
    p.add_argument("dir", type=Path, metavar="DIR",
                   help="ice-block run folder (scene.json, LAMMPS log, dump)")
    p.add_argument("--out", type=Path, default=None, metavar="OUTDIR",
                   help="where to write the figures and summary (default: DIR)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _cmd_plot(args: argparse.Namespace) -> int:
    from .iceblock import format_summary, plot_run

    info, paths = plot_run(args.dir, args.out, progress=False if args.no_progress else None)
    print(format_summary(info))
    for path in paths:
        print(f"wrote {path}")
    return 0


# --------------------------------------------------------------------------- dispatch

#: subcommand -> (help, add-arguments function, handler)
COMMANDS: dict[str, tuple[str, Callable[[argparse.ArgumentParser], None],
                          Callable[[argparse.Namespace], int]]] = {
    "run": ("run a LAMMPS deck with the plugin", _add_run, _cmd_run),
    "info": ("show paths, LAMMPS version and build status", _add_info, _cmd_info),
    "plot": ("figures and summary of an ice-block run folder", _add_plot, _cmd_plot),
}


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with one subparser per entry of COMMANDS."""
    parser = _Parser(prog=PROG, description="Run and analyse sdpd-melt (LAMMPS SDPD) simulations.")
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (help_text, add_args, handler) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        add_args(p)
        p.set_defaults(handler=handler)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns 0 on success, 1 when LAMMPS fails, 2 on other errors."""
    parser = build_parser()
    try:
        args = parser.parse_args(list(argv) if argv is not None else None)
        if args.command is None:
            raise UsageError(f"missing command (choose from {', '.join(COMMANDS)}; see {PROG} --help)")
        return args.handler(args)
    except SystemExit as exc:  # --help / --version
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    except LammpsError as exc:
        _fail(str(exc))
        return 1
    except FileNotFoundError as exc:
        _fail(str(exc) if exc.filename is None else f"{exc.strerror or 'not found'}: {exc.filename}")
        return 2
    except SdpdMeltError as exc:
        _fail(str(exc))
        return 2
    except KeyboardInterrupt:
        _fail("interrupted")
        return 130


if __name__ == "__main__":
    sys.exit(main())
