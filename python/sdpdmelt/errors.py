"""Exceptions raised by sdpdmelt."""
from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path


class SdpdMeltError(Exception):
    """Base class for sdpdmelt errors (bad input, missing build, ...)."""


class LammpsError(SdpdMeltError):
    """LAMMPS failed: carries its ``ERROR: ...`` line(s) and the log path."""

    def __init__(
        self,
        errors: Sequence[str],
        log_path: Path | None = None,
        returncode: int | None = None,
        last_input: str | None = None,
        detail: str | None = None,
    ) -> None:
        self.errors: list[str] = list(errors)
        self.log_path: Path | None = Path(log_path) if log_path is not None else None
        self.returncode: int | None = returncode
        self.last_input: str | None = last_input
        self.detail: str | None = detail
        super().__init__(self._message())

    def _message(self) -> str:
        if self.errors:
            what = "; ".join(self.errors)
        elif self.detail:
            what = self.detail
        else:
            what = "no ERROR message"
        parts = ["LAMMPS failed"]
        if self.returncode is not None:
            parts.append(f" (exit code {self.returncode})")
        parts.append(f": {what}")
        if self.last_input and self.errors:
            parts.append(f" [last input line: {self.last_input}]")
        if self.log_path is not None:
            parts.append(f" [log: {self.log_path}]")
        return " ".join("".join(parts).split())  # always one line
