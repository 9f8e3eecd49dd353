"""What became of every actuator command the plant received (issue 13, "no flight that lies"):
applied, rejected (invalid), dropped (came too late for its frame window, never applied) or
replayed history (older than the last applied one: a restarted controller's latched past).
Stamps in integer nanoseconds of sim time; ROS-free, so the plant node stays an adapter."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from f16_plant.simulation import command_problems


@dataclass
class CommandLedger:
    window_ns: int                       # a command older than the tick by more than this is late
    pending: dict = field(default_factory=dict)
    applied: int = 0
    rejected: int = 0
    dropped: int = 0
    replayed: int = 0
    after_end: int = 0                   # valid, but received after the flight had ended
    last_applied_ns: int = -1

    def validate(self, values: Callable[[], dict], names, params=None) -> tuple[np.ndarray | None, str]:
        """The command [throttle, elevator, aileron, rudder] from a message's values (``values()``
        returns name -> value; ValueError if malformed), or None and why it is refused (then
        counted as rejected): a missing name, a non-finite value or one outside its limits."""
        try:
            d = values()
            cmd = np.array([d[n] for n in names], dtype=float)
            why = ", ".join(command_problems(cmd, params))
        except (KeyError, ValueError) as e:
            cmd, why = None, f"malformed ({e})"
        if why:
            self.rejected += 1
            return None, why
        return cmd, ""

    def ended(self, done: bool) -> bool:
        """``done``; a valid command received when the flight has ended is counted as after the end
        (in real time the last frames' commands can arrive after the plant's last step)."""
        self.after_end += bool(done)
        return done

    def offer(self, stamp_ns: int, cmd, tick_ns: int) -> bool:
        """Take a valid command; False (and counted) when it is too late or history."""
        if stamp_ns <= self.last_applied_ns:
            self.replayed += 1
            return False
        if stamp_ns <= tick_ns - self.window_ns:
            self.dropped += 1
            return False
        self.pending[stamp_ns] = cmd
        return True

    def due(self, tick_ns: int) -> list[tuple[int, object]]:
        """The pending commands up to ``tick_ns``, oldest first; counted as applied."""
        out = [(ns, self.pending.pop(ns)) for ns in sorted(k for k in self.pending if k <= tick_ns)]
        if out:
            self.applied += len(out)
            self.last_applied_ns = out[-1][0]
        return out

    def stats(self) -> dict[str, int]:
        return {"applied_commands": self.applied, "rejected_commands": self.rejected,
                "dropped_commands": self.dropped, "replayed_commands": self.replayed,
                "after_end_commands": self.after_end}
