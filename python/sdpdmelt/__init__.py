"""sdpd-melt: Python workflow for the sdpd-melt LAMMPS plugin."""
__version__ = "0.1.0"
