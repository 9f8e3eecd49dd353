"""The plant side of the closed loop: the trimmed aircraft, its sensors and the transport of the
actuator commands, stepped at the plant rate; shared by the offline runner (``f16_sim.runner``)
and the ROS plant node, so both integrate exactly the same way.

Timing (see ``f16_sim.runner``): a command computed in the frame at flight time t reaches the
actuators at t + frame + ``TRANSPORT_S``; each plant step first applies the commands that have
arrived, then integrates RK4 and feeds the new outputs to the sensors. The sensors get
``WARMUP_S`` of history at the trim before flight time 0, so the first sample is valid.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable

import numpy as np

from f16_plant import status, uncertainty
from f16_plant.params import nominal
from f16_plant.plant import evaluate, rk4_step
from f16_plant.sensors import DEFAULT_CHANNELS, ChannelSpec, Fault, SensorSuite
from f16_plant.trim import trim

TRANSPORT_S = 0.045             # s, command transport after the one-frame computation delay
WARMUP_S = 0.1                  # s, sensor history at the trim before flight time 0


class PlantSimulation:
    """Trim at (altitude m, airspeed m/s, flight-path angle rad, xcg fraction of c-bar, weight
    factor) and fly from there with steps of ``dt_s``; ``frame_s`` is the controller frame.
    ``on_update(t_s, sensors)`` is called after every sensor update (warm-up included), e.g. to
    publish what the sensors delivered."""

    def __init__(self, *, altitude_m: float, airspeed_mps: float, gamma_rad: float = 0.0, xcg: float = 0.30,
                 weight_factor: float = 1.0, dt_s: float = 0.005, frame_s: float = 0.01, seed: int = 0,
                 faults: tuple[Fault, ...] = (), noise: bool = True, extra_elevator_delay_s: float = 0.0,
                 channels: tuple[ChannelSpec, ...] = DEFAULT_CHANNELS, dispersion: dict | None = None,
                 on_update: Callable[[float, SensorSuite], None] | None = None):
        self.ratio = int(round(frame_s / dt_s))
        if self.ratio < 1 or abs(self.ratio * dt_s - frame_s) > 1e-12:
            raise ValueError(f"plant step {dt_s} s must divide the controller frame {frame_s} s")
        self.dispersion = uncertainty.check_dispersion(dispersion)
        self.params = uncertainty.apply(nominal().with_weight_factor(weight_factor).with_xcg(xcg),
                                        self.dispersion)
        self._prm = self.params.packed
        self.trim = trim(self.params, altitude_m=altitude_m, airspeed_mps=airspeed_mps, gamma_rad=gamma_rad)
        self.dt_s, self.frame_s = float(dt_s), float(frame_s)
        self.x, self.applied = self.trim.x.copy(), self.trim.u.copy()
        _, _, self.y = evaluate(self.x, self.applied, self._prm, math.nan)
        self.sensors = SensorSuite(dt_s, channels, seed=seed, faults=faults, noise=noise)
        self.n_warmup = int(round(WARMUP_S / dt_s))
        self._on_update = on_update
        for k in range(-self.n_warmup, 0):
            self.sensors.update(k * dt_s, self.y)
            if on_update is not None:
                on_update(k * dt_s, self.sensors)
        self.i = 0                                   # plant step index, flight time = i * dt_s
        self._queue: deque = deque()
        self._elev_queue: deque = deque()            # the elevator's own extra delay (margin tests)
        self._delay = frame_s + TRANSPORT_S
        self._extra = float(extra_elevator_delay_s) + uncertainty.extra_delay_s(self.dispersion)
        self.aborted = ""
        self.flags_seen = 0          # every soft status bit (f16_plant.status) set during the flight

    @property
    def t_s(self) -> float:
        """Flight time of the current state (s)."""
        return self.i * self.dt_s

    def command(self, t_s: float, cmd: np.ndarray) -> None:
        """Commands [throttle, elevator rad, aileron rad, rudder rad] computed in the frame at ``t_s``."""
        cmd = np.asarray(cmd, dtype=float)
        self._queue.append((t_s + self._delay - 1e-9, cmd))
        self._elev_queue.append((t_s + self._delay + self._extra - 1e-9, float(cmd[1])))

    def advance(self) -> bool:
        """One plant step; False (and ``aborted`` says why) when an envelope limit stops the flight."""
        t = self.i * self.dt_s
        while self._queue and self._queue[0][0] <= t:
            de = self.applied[1]
            self.applied = self._queue.popleft()[1].copy()
            self.applied[1] = de
        while self._elev_queue and self._elev_queue[0][0] <= t:
            self.applied[1] = self._elev_queue.popleft()[1]
        x_new, flags = rk4_step(self.x, self.applied, self._prm, self.dt_s, math.nan)
        if flags & status.HARD:
            self.aborted = f"t = {t:.2f} s: {status.describe(flags)}"
            return False
        self.x = x_new
        self.flags_seen |= int(flags)
        _, _, self.y = evaluate(self.x, self.applied, self._prm, math.nan)
        self.sensors.update(t + self.dt_s, self.y)
        self.i += 1
        if self._on_update is not None:
            self._on_update(t + self.dt_s, self.sensors)
        return True


def command_problems(cmd, params=None) -> list[str]:
    """What is wrong with a command [throttle 0..1, elevator, aileron, rudder (rad, within the
    actuators' position limits)]: the offending entries, empty if it is valid."""
    p = params or nominal()
    names = ("throttle", "elevator_rad", "aileron_rad", "rudder_rad")
    lim = [(0.0, 1.0)] + [(a.min_rad, a.max_rad) for a in (p.elevator, p.aileron, p.rudder)]
    if len(cmd) != 4:
        return [f"{len(cmd)} values instead of {names}"]
    return [f"{n}={float(v)!r}" for n, v, (lo, hi) in zip(names, cmd, lim)
            if not (math.isfinite(v) and lo - 1e-9 <= v <= hi + 1e-9)]
