"""F-16 flight control system core (ROS-free): the gain-schedule contract.

The gain schedule written by ``f16_design`` and flown by the control law is defined, loaded,
validated and interpolated in ``f16_fcs.schedule``.
"""

from f16_fcs.schedule import DEFAULT_SCHEDULE, GainSchedule, ScheduleError, load_schedule

__version__ = "0.1.0"
__all__ = ["DEFAULT_SCHEDULE", "GainSchedule", "ScheduleError", "load_schedule"]
