"""Quantities of the ice-block sweep that are no thermo column (see ice-block.toml).

A quantity ``name = {python = "quantities.py:function"}`` calls ``function(run_dir)`` after the
run; it returns a number, a string, a bool, None, or a dict of those (one table column per key:
``name.key``).
"""
from __future__ import annotations

from pathlib import Path

from sdpdmelt.iceblock import summary


def budget_error(run_dir: Path) -> dict[str, float | None]:
    """The energy-budget error of the run, final and largest (fractions; sdpdmelt.iceblock)."""
    info = summary(run_dir)
    return {"final": info["budget_error_final"], "max_abs": info["budget_error_max_abs"]}
