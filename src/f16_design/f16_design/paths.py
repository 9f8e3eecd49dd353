"""Where the shipped design settings live: a module without imports, so a command's ``--help``
(which prints these defaults) does not load the design stack (python-control, scipy.signal,
matplotlib: about 4 s)."""

from pathlib import Path

CONFIG_DIR = Path(__file__).resolve().parent / "config"
DEFAULT_DESIGN = CONFIG_DIR / "design.yaml"         # synthesis, analysis, requirements, tuning, clearance
DEFAULT_GRID = CONFIG_DIR / "design_grid.yaml"      # the design grid's nodes
