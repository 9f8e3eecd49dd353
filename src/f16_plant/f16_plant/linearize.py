"""Linearisation about a trim by central differences, in flight coordinates.

The full model is dxf/dt = f(xf, u), y = h(xf, u) with xf the 18 flight coordinates
(``state.FLIGHT_NAMES``: V, alpha, beta, Euler angles, rates, position, engine power,
surfaces, LEF, LEF filter) and u the 4 commands (+ ``thrust_n`` when the engine is bypassed);
outputs are ``plant.OUTPUT_NAMES`` (Nz at the accelerometer included).

Step sizes: delta_i = 1e-5 * s_i with s_i a physical scale (V: max(V, 1) m/s, angles and
surfaces: 1 rad, rates: 1 rad/s, positions: 1000 m, power: 100 %, throttle: 1, thrust: the
weight). The tables are multilinear, so inside a cell the second derivative in alpha, beta and
the surfaces is zero and central differences are exact up to round-off (about eps |f| / delta,
1e-11 relative); the smooth terms (qbar ~ V^2, trigonometry) give a truncation error
O(delta^2) ~ 1e-10 relative. delta is small enough that the perturbed actuator rates (K delta)
stay far inside the rate limits. Across a table breakpoint the central difference returns the
mean of the two slopes.

Reduced models take the surfaces' *positions* (and engine power or thrust) as inputs, i.e.
actuators and LEF held at trim, as in Russell 2003's 7-state hi-fi linearisation:
longitudinal (V, alpha, q, theta [, h]) with inputs (elevator_rad, power_pct | thrust_n);
lateral-directional (beta, p, r, phi [, psi]) with inputs (aileron_rad, rudder_rad).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from f16_plant import status
from f16_plant.params import AircraftParams, nominal
from f16_plant.plant import OUTPUT_NAMES, evaluate
from f16_plant.state import (
    CONTROL_NAMES,
    FLIGHT_NAMES,
    flight_derivative,
    flight_from_state,
    state_from_flight,
)
from f16_plant.trim import TrimResult
from f16_plant.units import G0_MPS2

if TYPE_CHECKING:
    import control as ct

REL_STEP = 1e-5
_SCALES = {"vt_mps": None, "north_m": 1000.0, "east_m": 1000.0, "alt_m": 1000.0,
           "power_pct": 100.0}
LONG_STATES = ("vt_mps", "alpha_rad", "q_rps", "theta_rad")
LAT_STATES = ("beta_rad", "p_rps", "r_rps", "phi_rad")
LONG_OUTPUTS = ("nz_g", "alpha_rad", "q_rps", "vt_mps", "theta_rad")
LAT_OUTPUTS = ("ny_g", "beta_rad", "p_rps", "r_rps", "phi_rad")


def _ss(*args, **kwargs) -> ct.StateSpace:
    """``control.ss``, imported on first use: python-control brings scipy.signal and matplotlib
    (about 2.4 s of import, measured 2026-12-23), which no node of the flight graph needs, and
    every process that imports ``f16_plant`` imports this module."""
    import control

    return control.ss(*args, **kwargs)


@dataclass(frozen=True)
class Linearization:
    """Full linear model about ``trim``: A (18x18), B (18 x m), C (n_y x 18), D, with names."""

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    d: np.ndarray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]
    trim: TrimResult

    def full(self) -> ct.StateSpace:
        """The full 18-state model with command inputs (actuators and engine lag inside)."""
        return _ss(self.a, self.b, self.c, self.d, states=list(self.state_names),
                     inputs=list(self.input_names), outputs=list(self.output_names),
                     name="f16_full")

    def _reduced(self, states, inputs, outputs, name) -> ct.StateSpace:
        si = [self.state_names.index(s) for s in states]
        ui = [self.state_names.index(s) for s in inputs]
        oi = [self.output_names.index(o) for o in outputs]
        a = self.a[np.ix_(si, si)]
        b = self.a[np.ix_(si, ui)]
        c = self.c[np.ix_(oi, si)]
        d = self.c[np.ix_(oi, ui)]
        return _ss(a, b, c, d, states=list(states), inputs=list(inputs),
                     outputs=list(outputs), name=name)

    def longitudinal(self, *, include_altitude: bool = False, include_lef: bool = False) -> ct.StateSpace:
        """States (V m/s, alpha rad, q rad/s, theta rad [, LEF rad, LEF lead-lag state] [, h m]);
        inputs (elevator_rad, power_pct or thrust_n); outputs (nz_g, alpha_rad, q_rps, vt_mps,
        theta_rad). Without ``include_lef`` the leading-edge flap is held at its trim position
        (Russell 2003); with it the flap follows its automatic schedule, as in flight."""
        states = (LONG_STATES + (("lef_rad", "lef_filter_rad") if include_lef else ())
                  + (("alt_m",) if include_altitude else ()))
        if self.trim.engine:
            return self._reduced(states, ("elevator_rad", "power_pct"), LONG_OUTPUTS, "f16_long")
        # bypass thrust is an input of the full model, not a state: splice its column in
        sys = self._reduced(states, ("elevator_rad",), LONG_OUTPUTS, "f16_long")
        j = self.input_names.index("thrust_n")
        si = [self.state_names.index(s) for s in states]
        oi = [self.output_names.index(o) for o in LONG_OUTPUTS]
        return _ss(sys.A, np.hstack([sys.B, self.b[si, j:j + 1]]), sys.C,
                     np.hstack([sys.D, self.d[oi, j:j + 1]]), states=list(states),
                     inputs=["elevator_rad", "thrust_n"], outputs=list(LONG_OUTPUTS),
                     name="f16_long")

    def lateral(self, *, include_heading: bool = False) -> ct.StateSpace:
        """States (beta rad, p rad/s, r rad/s, phi rad [, psi rad]); inputs (aileron_rad,
        rudder_rad); outputs (ny_g, beta_rad, p_rps, r_rps, phi_rad)."""
        states = LAT_STATES + (("psi_rad",) if include_heading else ())
        return self._reduced(states, ("aileron_rad", "rudder_rad"), LAT_OUTPUTS, "f16_lat")


def _steps(xf: np.ndarray) -> np.ndarray:
    steps = np.empty(len(FLIGHT_NAMES))
    for i, name in enumerate(FLIGHT_NAMES):
        scale = _SCALES.get(name, 1.0)
        steps[i] = REL_STEP * (max(abs(xf[i]), 1.0) if scale is None else scale)
    return steps


def linearize(trim_result: TrimResult, params: AircraftParams | None = None) -> Linearization:
    """Linearise the plant about ``trim_result`` (see module docstring); ``params`` must be the
    parameters the trim was computed with."""
    params = params if params is not None else nominal()
    prm = params.packed
    x0 = trim_result.x
    u0 = np.append(trim_result.u, 0.0 if trim_result.engine else trim_result.thrust_n)
    input_names = CONTROL_NAMES + (() if trim_result.engine else ("thrust_n",))
    u0 = u0[:len(input_names)]
    xf0 = flight_from_state(x0)

    def f(xf: np.ndarray, u: np.ndarray):
        x = state_from_flight(xf)
        thr = float(u[4]) if len(u) > 4 else np.nan
        xdot, flags, y = evaluate(x, u[:4].copy(), prm, thr)
        if flags & status.HARD:
            raise status.EnvelopeError(flags, "while perturbing the trim for linearisation")
        return flight_derivative(x, xdot), y

    sx = _steps(xf0)
    su = np.array([REL_STEP] * 4 + [REL_STEP * params.mass_kg * G0_MPS2])[:len(u0)]
    nx, nu, ny = len(xf0), len(u0), len(OUTPUT_NAMES)
    a, c = np.zeros((nx, nx)), np.zeros((ny, nx))
    b, d = np.zeros((nx, nu)), np.zeros((ny, nu))
    for i in range(nx):
        e = np.zeros(nx)
        e[i] = sx[i]
        fp, yp = f(xf0 + e, u0)
        fm, ym = f(xf0 - e, u0)
        a[:, i] = (fp - fm) / (2 * sx[i])
        c[:, i] = (yp - ym) / (2 * sx[i])
    for j in range(nu):
        e = np.zeros(nu)
        e[j] = su[j]
        fp, yp = f(xf0, u0 + e)
        fm, ym = f(xf0, u0 - e)
        b[:, j] = (fp - fm) / (2 * su[j])
        d[:, j] = (yp - ym) / (2 * su[j])
    return Linearization(a, b, c, d, FLIGHT_NAMES, input_names, OUTPUT_NAMES, trim_result)
