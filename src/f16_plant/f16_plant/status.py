"""Status bits the compiled kernels return, and the exceptions they turn into.

Hard bits (``HARD``) mean the model cannot be evaluated there: the Python wrappers raise
:class:`EnvelopeError` naming the quantity, its value and the valid range. Soft bits are
reported (``flags`` of a step or of the outputs) and never change the numbers silently:
each one documents what the model does there.
"""

ALPHA_OUT = 1  # hard: alpha outside the TP-1538 database, -20..90 deg
BETA_OUT = 2  # hard: |beta| > 30 deg
ALTITUDE_OUT = 4  # hard: altitude outside the atmosphere model (-500..32 000 m)
AIRSPEED_LOW = 8  # hard: true airspeed below MIN_AIRSPEED_MPS (alpha, beta, c/2V undefined)
NONFINITE = 16  # hard: NaN or Inf in the state, the command or the result
ELEVATOR_OUT = 32  # hard: elevator position outside the table range +-25 deg
LEF_HELD_45 = 64  # soft: alpha > 45 deg, LEF increments held at their 45-deg values
ENGINE_ENVELOPE = 128  # soft: Mach > 1 or h > 15 240 m, engine tables held at their edge
MACH_ABOVE_DATABASE = 256  # soft: Mach > 0.6, beyond the low-speed wind-tunnel database
THROTTLE_CLAMPED = 512  # soft: throttle command outside 0..1 was clamped

HARD = ALPHA_OUT | BETA_OUT | ALTITUDE_OUT | AIRSPEED_LOW | NONFINITE | ELEVATOR_OUT
MIN_AIRSPEED_MPS = 1.0

_TEXT = {
    ALPHA_OUT: "angle of attack outside the NASA TP-1538 database [-20, 90] deg",
    BETA_OUT: "sideslip outside the NASA TP-1538 database [-30, 30] deg",
    ALTITUDE_OUT: "altitude outside the atmosphere model [-500, 32000] m",
    AIRSPEED_LOW: f"true airspeed below {MIN_AIRSPEED_MPS} m/s",
    NONFINITE: "NaN or Inf in the state, the command or a derivative",
    ELEVATOR_OUT: "elevator position outside the table range [-25, 25] deg",
    LEF_HELD_45: "alpha above 45 deg: LEF increments held at their 45-deg values",
    ENGINE_ENVELOPE: "engine outside Mach < 1, h < 15240 m: thrust tables held at their edge",
    MACH_ABOVE_DATABASE: "Mach above 0.6, beyond the low-speed aero database",
    THROTTLE_CLAMPED: "throttle command outside [0, 1] clamped",
}


class EnvelopeError(ValueError):
    """The model was asked to evaluate outside its valid envelope or on non-finite input."""

    def __init__(self, flags: int, detail: str = ""):
        self.flags = int(flags)
        msg = "; ".join(describe(self.flags & HARD))
        super().__init__(f"{msg}{': ' + detail if detail else ''}")


def describe(flags: int) -> list[str]:
    """Human-readable list of the set status bits."""
    return [text for bit, text in _TEXT.items() if flags & bit]
