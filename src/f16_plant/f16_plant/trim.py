"""Trim at static equilibrium: straight and level, steady climb, coordinated turn, pull-up.

Formulation (Stevens, Lewis & Johnson 3rd ed. sec. 3.6, solved as a square nonlinear
least-squares problem with bounds, scipy ``least_squares``):

* given: altitude h (m), true airspeed V (m/s), flight-path angle gamma (rad), heading psi,
  weight and CG (``AircraftParams``); sideslip beta = 0 (zero-sideslip coordination) except in
  the pull-up, which holds the wings level (phi = 0) and frees beta;
* free: alpha, theta, throttle (or thrust in N when the engine is bypassed), elevator, aileron,
  rudder, and by manoeuvre: bank phi (straight / turn at a given rate), turn rate psi_dot
  (turn at a given bank), sideslip beta and pitch rate q (pull-up);
* constraints: V_dot = alpha_dot = beta_dot = p_dot = q_dot = r_dot = 0, the flight path
  h_dot / V = sin(gamma), and for the pull-up nz = requested Nz (wings level, instantaneous);
* kinematics: turn body rates (p, q, r) = psi_dot (-sin theta, sin phi cos theta,
  cos phi cos theta) (S&L eq. 3.6-4); engine power = tgear(throttle) (P_dot = 0); LEF at the
  steady law clip(1.38 alpha - 9.05 qbar/ps + 1.45 deg), lead-lag state = -alpha.

The residual is scaled (V_dot in g, angular terms in rad/s and rad/s^2); a trim is accepted
when its norm is below ``tol``. Otherwise :class:`TrimError` names the limits that bind
(elevator, throttle / thrust, alpha, bank, ...) and the residual.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from f16_plant import status
from f16_plant.actuators import lef_command
from f16_plant.atmosphere import H_MAX_M, H_MIN_M
from f16_plant.engine import tgear
from f16_plant.loading import InputError
from f16_plant.params import AircraftParams, nominal
from f16_plant.plant import IY, evaluate
from f16_plant.state import IF, N_FLIGHT, flight_derivative, state_from_flight
from f16_plant.units import DEG, G0_MPS2


class TrimError(InputError):
    """No equilibrium within the limits; ``limits`` names the bounds that bind (a flight
    condition the user asked for that the aircraft cannot hold: an input error)."""

    def __init__(self, message: str, limits: list[str], residual_norm: float):
        self.limits = limits
        self.residual_norm = residual_norm
        super().__init__(message)


@dataclass(frozen=True)
class TrimResult:
    """A trimmed flight condition (SI, rad). ``x`` (19) and ``u`` (4) are ready for the plant;
    ``thrust_n`` is the engine thrust, or the bypass thrust when ``engine`` is False."""

    kind: str
    altitude_m: float
    airspeed_mps: float
    gamma_rad: float
    alpha_rad: float
    beta_rad: float
    phi_rad: float
    theta_rad: float
    turn_rate_rps: float
    p_rps: float
    q_rps: float
    r_rps: float
    throttle: float
    power_pct: float
    thrust_n: float
    elevator_rad: float
    aileron_rad: float
    rudder_rad: float
    lef_rad: float
    nz_g: float
    mach: float
    qbar_pa: float
    engine: bool
    residual_norm: float
    flags: int
    x: np.ndarray = field(repr=False)
    u: np.ndarray = field(repr=False)

    @property
    def thrust_override_n(self) -> float | None:
        """Thrust to pass to the plant (None when the engine flies)."""
        return None if self.engine else self.thrust_n

    def to_dict(self) -> dict:
        """JSON-friendly dict (SI and rad; ``*_deg`` copies for people)."""
        d = {k: v for k, v in asdict(self).items() if k not in ("x", "u")}
        for k in list(d):
            if k.endswith("_rad"):
                d[k[:-4] + "_deg"] = math.degrees(d[k])
        d["x"] = self.x.tolist()
        d["u"] = self.u.tolist()
        d["status"] = status.describe(self.flags)
        return d


# free-variable layout: name, lower, upper (rad, 0..1, N / weight)
_ANGLE_LIMIT = 89.0 * DEG


def _variables(params: AircraftParams, kind: str, engine: bool) -> list[tuple[str, float, float]]:
    v = [("alpha_rad", -20.0 * DEG, 90.0 * DEG), ("theta_rad", -_ANGLE_LIMIT, _ANGLE_LIMIT),
         ("throttle", 0.0, 1.0) if engine else ("thrust_per_weight", -0.5, 2.0),
         ("elevator_rad", params.elevator.min_rad, params.elevator.max_rad),
         ("aileron_rad", params.aileron.min_rad, params.aileron.max_rad),
         ("rudder_rad", params.rudder.min_rad, params.rudder.max_rad)]
    if kind == "turn_bank":
        v.append(("turn_rate_rps", -1.0, 1.0))
    elif kind == "pull_up":  # symmetric: wings level, sideslip balances the lateral terms
        v += [("beta_rad", -30.0 * DEG, 30.0 * DEG), ("q_rps", -2.0, 2.0)]
    else:
        v.append(("phi_rad", -_ANGLE_LIMIT, _ANGLE_LIMIT))
    return v


_RESIDUAL_NAMES = ("V_dot", "alpha_dot", "beta_dot", "p_dot", "q_dot", "r_dot", "flight path",
                   "Nz")
_LIMIT_TEXT = {
    "alpha_rad": "angle of attack at its {:.1f} deg limit",
    "theta_rad": "pitch attitude at its {:.1f} deg limit",
    "throttle": "throttle at {:.2f} (0 = idle, 1 = maximum afterburner): thrust required is "
                "beyond the engine",
    "thrust_per_weight": "bypass thrust at {:.2f} x weight",
    "elevator_rad": "elevator at its {:.1f} deg limit",
    "aileron_rad": "aileron at its {:.1f} deg limit",
    "rudder_rad": "rudder at its {:.1f} deg limit",
    "phi_rad": "bank at its {:.1f} deg limit",
    "turn_rate_rps": "turn rate at its {:.2f} rad/s limit",
    "q_rps": "pitch rate at its {:.2f} rad/s limit",
}


def trim(params: AircraftParams | None = None, *, altitude_m: float, airspeed_mps: float,
         gamma_rad: float = 0.0, turn_rate_rps: float | None = None,
         bank_rad: float | None = None, nz_g: float | None = None, heading_rad: float = 0.0,
         engine: bool = True, tol: float = 1e-8) -> TrimResult:
    """Trim the F-16 (see module docstring). At most one of ``turn_rate_rps``, ``bank_rad``
    (coordinated level turn, rad/s or rad) and ``nz_g`` (wings-level pull-up, g) may be given.
    ``engine=False`` solves for a bypass thrust instead of the throttle."""
    params = params if params is not None else nominal()
    for name, value in (("altitude_m", altitude_m), ("airspeed_mps", airspeed_mps),
                        ("gamma_rad", gamma_rad), ("heading_rad", heading_rad)):
        if not math.isfinite(value):
            raise ValueError(f"{name}={value!r} must be finite")
    if not airspeed_mps > status.MIN_AIRSPEED_MPS:
        raise ValueError(f"airspeed_mps={airspeed_mps!r} must be > {status.MIN_AIRSPEED_MPS} m/s")
    if not H_MIN_M <= altitude_m <= H_MAX_M:
        raise ValueError(f"altitude_m={altitude_m!r} outside the atmosphere [{H_MIN_M}, {H_MAX_M}] m")
    if abs(gamma_rad) >= 60.0 * DEG:
        raise ValueError(f"gamma_rad={gamma_rad!r}: |gamma| must be < 60 deg for a steady trim")
    given = [n for n, v in (("turn_rate_rps", turn_rate_rps), ("bank_rad", bank_rad),
                            ("nz_g", nz_g)) if v is not None]
    if len(given) > 1:
        raise ValueError(f"give at most one of turn_rate_rps, bank_rad, nz_g (got {given})")
    if bank_rad is not None and not abs(bank_rad) < 85.0 * DEG:
        raise ValueError(f"bank_rad={bank_rad!r}: |bank| must be < 85 deg")
    if nz_g is not None and not (math.isfinite(nz_g) and -3.0 <= nz_g <= 9.0):
        raise ValueError(f"nz_g={nz_g!r} outside [-3, 9] g")
    if turn_rate_rps is not None and not (math.isfinite(turn_rate_rps) and abs(turn_rate_rps) < 1.0):
        raise ValueError(f"turn_rate_rps={turn_rate_rps!r}: |turn rate| must be < 1 rad/s")
    kind = ("pull_up" if nz_g is not None else "turn_bank" if bank_rad is not None
            else "turn_rate" if turn_rate_rps else "climb" if gamma_rad else "level")
    variables = _variables(params, kind, engine)
    names = [v[0] for v in variables]
    lo = np.array([v[1] for v in variables])
    hi = np.array([v[2] for v in variables])
    prm = params.packed
    weight_n = params.mass_kg * G0_MPS2

    def assemble(z: np.ndarray):
        d = dict(zip(names, z))
        phi = bank_rad if bank_rad is not None else d.get("phi_rad", 0.0)
        psid = d.get("turn_rate_rps", turn_rate_rps or 0.0)
        theta, alpha = d["theta_rad"], d["alpha_rad"]
        xf = np.zeros(N_FLIGHT)
        xf[IF["vt_mps"]], xf[IF["alpha_rad"]] = airspeed_mps, alpha
        xf[IF["beta_rad"]] = d.get("beta_rad", 0.0)
        xf[IF["phi_rad"]], xf[IF["theta_rad"]], xf[IF["psi_rad"]] = phi, theta, heading_rad
        xf[IF["p_rps"]] = -psid * math.sin(theta)
        xf[IF["q_rps"]] = psid * math.sin(phi) * math.cos(theta) + d.get("q_rps", 0.0)
        xf[IF["r_rps"]] = psid * math.cos(phi) * math.cos(theta)
        xf[IF["alt_m"]] = altitude_m
        throttle = d.get("throttle", 0.0)
        xf[IF["power_pct"]] = tgear(throttle)
        xf[IF["elevator_rad"]] = d["elevator_rad"]
        xf[IF["aileron_rad"]] = d["aileron_rad"]
        xf[IF["rudder_rad"]] = d["rudder_rad"]
        xf[IF["lef_filter_rad"]] = -alpha
        x = state_from_flight(xf)
        # LEF at its steady law (needs qbar/ps: one evaluation gives the command)
        thr = math.nan if engine else d["thrust_per_weight"] * weight_n
        u = np.array([throttle, d["elevator_rad"], d["aileron_rad"], d["rudder_rad"]])
        _, _, y = evaluate(x, u, prm, thr)
        x[17] = lef_command(alpha, y[IY["qbar_pa"]] / y[IY["ps_pa"]], prm) if y[0] > 0 else 0.0
        return x, u, thr, psid

    def residual(z: np.ndarray) -> np.ndarray:
        x, u, thr, _ = assemble(z)
        xdot, flags, y = evaluate(x, u, prm, thr)
        if flags & status.HARD:
            return np.full(len(names), 1e3)
        fd = flight_derivative(x, xdot)
        r = [fd[IF["vt_mps"]] / G0_MPS2, fd[IF["alpha_rad"]], fd[IF["beta_rad"]],
             fd[IF["p_rps"]], fd[IF["q_rps"]], fd[IF["r_rps"]],
             -xdot[2] / airspeed_mps - math.sin(gamma_rad)]
        if kind == "pull_up":
            r.append(y[IY["nz_g"]] - nz_g)
        return np.array(r)

    from scipy.optimize import least_squares  # here: 0.6-0.8 s of import every node would pay

    best = None
    for alpha0_deg in (4.0, 10.0, 1.0, 20.0):
        z0 = np.zeros(len(names))
        z0[names.index("alpha_rad")] = alpha0_deg * DEG
        z0[names.index("theta_rad")] = alpha0_deg * DEG + gamma_rad
        z0[2] = 0.3 if engine else 0.1
        if bank_rad is not None:
            z0[names.index("turn_rate_rps")] = G0_MPS2 * math.tan(bank_rad) / airspeed_mps
        if kind == "pull_up":
            z0[names.index("q_rps")] = (nz_g - 1.0) * G0_MPS2 / airspeed_mps
        z0 = np.clip(z0, lo + 1e-9, hi - 1e-9)
        sol = least_squares(residual, z0, bounds=(lo, hi), method="trf", x_scale="jac",
                            xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=400)
        norm = float(np.linalg.norm(sol.fun))
        if best is None or norm < best[1]:
            best = (sol.x, norm)
        if norm < tol:
            break
    z, norm = best
    if norm >= tol:
        bound = [n for n, v, a, b in zip(names, z, lo, hi) if v - a < 1e-6 or b - v < 1e-6]
        text = []
        for n in bound:
            v = z[names.index(n)]
            text.append(_LIMIT_TEXT[n].format(math.degrees(v) if n.endswith("_rad") else v))
        where = (f"{kind} trim at h={altitude_m:.0f} m, V={airspeed_mps:.1f} m/s, "
                 f"gamma={math.degrees(gamma_rad):.1f} deg")
        reason = "; ".join(text) if text else "solver did not converge inside the limits"
        res = residual(z)
        worst = _RESIDUAL_NAMES[int(np.argmax(np.abs(res)))]
        raise TrimError(f"no trim for {where}: {reason} (residual {norm:.2e}, largest {worst}; "
                        f"best attempt alpha={math.degrees(z[0]):.1f} deg, "
                        f"elevator={math.degrees(z[3]):.1f} deg)", bound, norm)
    x, u, thr, psid = assemble(z)
    xdot, flags, y = evaluate(x, u, prm, thr)
    d = dict(zip(names, z))
    return TrimResult(
        kind=kind, altitude_m=altitude_m, airspeed_mps=airspeed_mps, gamma_rad=gamma_rad,
        alpha_rad=d["alpha_rad"], beta_rad=d.get("beta_rad", 0.0), phi_rad=float(y[IY["phi_rad"]]),
        theta_rad=d["theta_rad"], turn_rate_rps=psid, p_rps=float(x[10]), q_rps=float(x[11]),
        r_rps=float(x[12]), throttle=float(u[0]), power_pct=float(x[13]),
        thrust_n=float(y[IY["thrust_n"]]), elevator_rad=d["elevator_rad"],
        aileron_rad=d["aileron_rad"], rudder_rad=d["rudder_rad"], lef_rad=float(x[17]),
        nz_g=float(y[IY["nz_g"]]), mach=float(y[IY["mach"]]), qbar_pa=float(y[IY["qbar_pa"]]),
        engine=engine, residual_norm=norm, flags=int(flags), x=x, u=u)
