"""Mode logic around the flight control system: engage, failsafe hold, bumpless re-engage and
the AoA source. Flown by the offline runner and by the controller node alike (issue 12), so the
graph-equals-runner tests cover it.

Each frame the caller passes the sensor sample (the last good value of every channel, SI), the
inputs it has lost (a sensor topic or the estimator output with no sample within the age limit;
names are the caller's, they only appear in the failsafe message), the pilot input and, when the
law flies the estimator, its selected AoA (rad).

- **Engage.** While not engaged and nothing is lost, the FCS engages from the current sample:
  at the first frame of a flight (t = 0, no command yet) from the trim elevator and throttle;
  later (a re-engage after a failsafe hold, or a controller restarted mid-flight) from the last
  command it sent or, with none, the measured elevator and the pilot's throttle. An engage the
  FCS refuses (no valid value yet for an input) counts as a lost input.
- **Failsafe hold.** With a lost input the last command holds (the trim command before the
  first one) and ``failsafe`` says why; the law disengages, so it re-engages bumplessly when the
  inputs are back.
- **AoA source.** Engaged with the estimator, the law flies its selected AoA in place of the vane.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from f16_plant.sensors import IS

from f16_fcs.fcs import FlightControlSystem, PilotInput


@dataclass(frozen=True)
class FrameOut:
    """One frame: the command [throttle, elevator rad, aileron rad, rudder rad], the FCS frame
    record (``FlightControlSystem.frame_record``; None in a failsafe hold), the failsafe reason
    ('' when flying the law) and whether the law (re-)engaged this frame after the first one."""

    command: list[float]
    record: tuple | None
    failsafe: str
    reengaged: bool


VANES = "/sensors/vanes"   # the AoA / sideslip vane topic (f16_plant.topic_contract)


def lost_inputs(stale_topics: list[str], *, use_estimator: bool) -> list[str]:
    """The inputs the law has lost, from the sensor topics whose newest sample is too old: all of
    them, except the vanes when the law flies the estimator's AoA (it does not need them)."""
    return [t for t in stale_topics if not (use_estimator and t == VANES)]


class Supervisor:
    def __init__(self, fcs: FlightControlSystem, *, trim_elevator_rad: float, trim_throttle: float,
                 use_estimator: bool):
        self.fcs = fcs
        self.trim_cmd = [float(trim_throttle), float(trim_elevator_rad), 0.0, 0.0]
        self.use_estimator = bool(use_estimator)
        self.engaged = False
        self.last_cmd: list[float] | None = None

    def frame(self, t_s: float, sample: np.ndarray, lost: list[str], pilot: PilotInput,
              alpha_used_rad: float = math.nan) -> FrameOut:
        """The command of the frame at flight time ``t_s`` (s); ``sample`` is not modified."""
        lost = list(lost)
        reengaged = False
        if not lost and not self.engaged:
            first = self.last_cmd is None and t_s == 0.0
            if first:
                elev, thr = self.trim_cmd[1], self.trim_cmd[0]
            elif self.last_cmd is not None:
                thr, elev = self.last_cmd[0], self.last_cmd[1]
            else:
                elev, thr = float(sample[IS["elevator_rad"]]), pilot.throttle
            thr = thr if math.isfinite(thr) else self.trim_cmd[0]
            try:
                self.fcs.engage(sample, elevator_rad=elev, throttle=thr)
                self.engaged, reengaged = True, not first
            except ValueError as e:
                lost.append(str(e))
        if lost:
            self.engaged = False
            self.last_cmd = list(self.last_cmd or self.trim_cmd)
            return FrameOut(self.last_cmd, None, f"failsafe hold: no valid input from {lost}", reengaged)
        if self.use_estimator:
            sample = np.array(sample, dtype=float)
            sample[IS["alpha_rad"]] = alpha_used_rad
        cmd = self.fcs.step(sample, pilot)
        self.last_cmd = [float(c) for c in cmd]
        return FrameOut(self.last_cmd, self.fcs.frame_record(pilot, cmd), "", reengaged)
