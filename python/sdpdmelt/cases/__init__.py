"""Validation cases of ``sdpdmelt validate`` (one module per case).

Each case module defines:

``NAME``      short id used on the command line and in the report (``stefan1``)
``TITLE``     one line for the report
``METRIC``    what ``error`` means (e.g. "relative error of the melt front at t_end")
``TARGET``    the issue's bound on the error at the finest level, or None
``ORDER_VAR`` the resolution variable the convergence order refers to ("dx" or "dt")
``levels(quick: bool) -> list[dict]``  resolution levels, coarse to fine (4 or more); each a
              dict of deck variables plus "label"
``run_level(level: dict, workdir: Path, np: int) -> dict``  runs one level in ``workdir`` and
              returns {"resolution": float (the ORDER_VAR value, SI), "error": float,
              "metrics": {name: float, ...}, "wall_time": float (s), "atom_steps": float}
``ANCHORS``   optional {anchor name: run_level-like function} run at the same levels, for the
              side-by-side comparison (e.g. LAMMPS's RHEO or SPH package)

The decks live in ``examples/validation``.
"""
from __future__ import annotations

import importlib
from types import ModuleType

CASE_MODULES = ["stefan1", "stefan2", "contact", "couette", "poiseuille", "shear2", "equilibrium"]


def load(names: list[str] | None = None) -> list[ModuleType]:
    """The case modules (all known ones that import, or the named ones)."""
    wanted = names or CASE_MODULES
    out = []
    for name in wanted:
        if name not in CASE_MODULES:
            from ..errors import SdpdMeltError
            raise SdpdMeltError(f"unknown validation case '{name}' (known: {', '.join(CASE_MODULES)})")
        try:
            out.append(importlib.import_module(f"{__name__}.{name}"))
        except ModuleNotFoundError as exc:
            if names:    # asked for explicitly: say so
                from ..errors import SdpdMeltError
                raise SdpdMeltError(f"validation case '{name}' is not available: {exc}") from exc
    return out
