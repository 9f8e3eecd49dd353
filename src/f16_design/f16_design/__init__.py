"""Offline longitudinal design of the F-16 (ROS-free): explicit-model-following LQRy over the
envelope, checked on an analysis model with the 80 ms delay, written as the gain schedule.

Pipeline (``run.run_design``, command ``f16-design``): ``grid`` (trim every node) ->
``design`` (per point: ``synthesis`` model with the added zeros, ``lqry``, ``controller``,
``analysis`` margins / modes / step, ``requirements``, target-zero tuning) ->
``schedule_build`` (``f16_fcs.schedule`` file, cell-centre checks) -> ``report``.
"""

__version__ = "0.1.0"
# Nothing is imported here: ``f16_design.lqry`` imports python-control (with scipy.signal and
# matplotlib, about 4 s), which ``f16-design --help`` and ``f16-clear --help`` do not need.
