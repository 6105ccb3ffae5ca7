"""sdpd-melt: Python workflow for the sdpd-melt LAMMPS plugin."""
__version__ = "0.1.0"

from .errors import LammpsError, SdpdMeltError
from .logfile import find_errors, read_dump, read_thermo
from .runner import RunResult, run

__all__ = [
    "LammpsError", "SdpdMeltError", "RunResult", "run",
    "read_thermo", "read_dump", "find_errors", "__version__",
]
