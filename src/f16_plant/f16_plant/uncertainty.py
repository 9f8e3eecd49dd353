"""Model uncertainty as parameters (issue 14, item 1): one dispersion of the plant, the terms it
may change and their ranges, the distributions a campaign draws them from, and the sampling.

A dispersion is a mapping term -> value (the nominal aircraft is the empty mapping). The terms
(``TERMS``) are

- scale factors (nominal 1) on the terms of the TP-1538 build-up (``f16_plant.aero``): the
  whole Cx and Cz, Cm's elevator increment Cm(de) - Cm(de = 0), the pitch damping Cm_q, the
  sideforce table CY(alpha, beta) (CY_beta), the rolling and yawing moments due to sideslip
  (Cl_beta, Cn_beta: the basic tables with their Brett corrections), the aileron and rudder
  increments of Cl and Cn, roll damping Cl_p and yaw damping Cn_r;
- ``cm_ref_shift_mac``: a shift (fraction of c-bar, + aft) of the moment reference, i.e. of the
  neutral point: Cm gains Cz * shift, the way an xcg error or a Cm_alpha error appears
  (dCm/dalpha changes by CZ_alpha * shift);
- ``inertia``: a scale of Ixx, Iyy, Izz and Ixz; ``elevator_bandwidth`` and ``elevator_rate``:
  scales of the elevator actuator's bandwidth and rate limit;
- ``delay_s``: extra loop delay on the elevator command (s, >= 0).

Mass, CG, the sensor noise seed and the flight condition are the scenario's own fields
(``initial.weight_factor``, ``initial.xcg``, ``sensors.seed``), which a campaign disperses too.
The aircraft is trimmed with the dispersed model; the flight control system is not told
(it flies its nominal schedule), as in a clearance of a real law against model error.
Sources: GARTEUR FM-AG11 (Fielding et al., "Advanced techniques for clearance of flight
control laws", LNCIS 283, 2002), ch. 2: uncertain parameters as scale factors and offsets on
the aerodynamic build-up, mass properties and actuator data.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from f16_plant.loading import InputError, Interval, Strict, check


@dataclass(frozen=True)
class Term:
    """One uncertain parameter: nominal value, the range any dispersion must stay in, unit."""

    nominal: float
    lo: float
    hi: float
    unit: str
    doc: str


AERO_SCALES: tuple[str, ...] = ("cx", "cz", "cm_de", "cm_q", "cy_beta", "cl_beta", "cn_beta", "cl_da",
                                "cl_dr", "cn_da", "cn_dr", "cl_p", "cn_r")
TERMS: dict[str, Term] = {
    "cx": Term(1.0, 0.5, 1.5, "1", "scale of Cx (axial force, whole build-up)"),
    "cz": Term(1.0, 0.5, 1.5, "1", "scale of Cz (normal force, whole build-up)"),
    "cm_de": Term(1.0, 0.5, 1.5, "1", "scale of Cm's elevator increment Cm(de) - Cm(de = 0)"),
    "cm_q": Term(1.0, 0.0, 3.0, "1", "scale of the pitch damping Cm_q (with its LEF increment)"),
    "cy_beta": Term(1.0, 0.5, 1.5, "1", "scale of the sideforce table CY(alpha, beta)"),
    "cl_beta": Term(1.0, 0.0, 2.0, "1", "scale of Cl(alpha, beta) + dCl_beta beta (dihedral effect)"),
    "cn_beta": Term(1.0, 0.0, 2.0, "1", "scale of Cn(alpha, beta) + dCn_beta beta (weathercock)"),
    "cl_da": Term(1.0, 0.5, 1.5, "1", "scale of the aileron increment of Cl"),
    "cl_dr": Term(1.0, 0.5, 1.5, "1", "scale of the rudder increment of Cl"),
    "cn_da": Term(1.0, 0.5, 1.5, "1", "scale of the aileron increment of Cn (adverse yaw)"),
    "cn_dr": Term(1.0, 0.5, 1.5, "1", "scale of the rudder increment of Cn"),
    "cl_p": Term(1.0, 0.0, 3.0, "1", "scale of the roll damping Cl_p"),
    "cn_r": Term(1.0, 0.0, 3.0, "1", "scale of the yaw damping Cn_r"),
    "cm_ref_shift_mac": Term(0.0, -0.05, 0.05, "c-bar", "shift of the moment reference (neutral point), "
                             "+ aft: Cm += Cz * shift"),
    "inertia": Term(1.0, 0.7, 1.3, "1", "scale of Ixx, Iyy, Izz, Ixz"),
    "elevator_bandwidth": Term(1.0, 0.5, 2.0, "1", "scale of the elevator actuator bandwidth"),
    "elevator_rate": Term(1.0, 0.5, 1.5, "1", "scale of the elevator rate limit"),
    "delay_s": Term(0.0, 0.0, 0.1, "s", "extra loop delay on the elevator command"),
}
NOMINAL_AERO = np.ones(len(AERO_SCALES) + 1)       # the scales, then cm_ref_shift_mac (0)
NOMINAL_AERO[-1] = 0.0


def check_dispersion(d, source: str = "dispersion") -> dict[str, float]:
    """A dispersion mapping, checked: known terms only, finite numbers inside each term's range;
    InputError naming the source, the term and the range otherwise."""
    if d is None:
        return {}
    if not isinstance(d, dict):
        raise InputError(f"{source}: a dispersion is a mapping of term: value, got {type(d).__name__}")
    out = {}
    for k, v in d.items():
        if k not in TERMS:
            raise InputError(f"{source}: unknown uncertainty term {k!r}; known: {', '.join(TERMS)}")
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise InputError(f"{source}: {k!r} = {v!r}: expected a finite number")
        t = TERMS[k]
        if not t.lo <= v <= t.hi:
            raise InputError(f"{source}: {k!r} = {v!r} outside its range [{t.lo}, {t.hi}] {t.unit}")
        out[k] = float(v)
    return out


def aero_vector(d: dict[str, float]) -> tuple[float, ...]:
    """The packed aero dispersion (``AircraftParams.aero_dispersion``): the scales of
    ``AERO_SCALES`` in order, then ``cm_ref_shift_mac``."""
    return tuple(float(d.get(k, TERMS[k].nominal)) for k in (*AERO_SCALES, "cm_ref_shift_mac"))


def apply(params, d: dict[str, float]):
    """``params`` (an ``AircraftParams``) with the dispersion ``d`` (``check_dispersion``) applied
    (every term but ``delay_s``, which the loop applies: ``extra_delay_s``)."""
    import dataclasses

    d = check_dispersion(d)
    if not d:
        return params
    k = d.get("inertia", 1.0)
    el = params.elevator
    elevator = dataclasses.replace(el, rate_rad_s=el.rate_rad_s * d.get("elevator_rate", 1.0),
                                   bandwidth_rad_s=el.bandwidth_rad_s * d.get("elevator_bandwidth", 1.0))
    return params.replace(ixx_kgm2=params.ixx_kgm2 * k, iyy_kgm2=params.iyy_kgm2 * k,
                          izz_kgm2=params.izz_kgm2 * k, ixz_kgm2=params.ixz_kgm2 * k, elevator=elevator,
                          aero_dispersion=aero_vector(d))


def extra_delay_s(d: dict[str, float]) -> float:
    """The dispersion's extra elevator delay (s)."""
    return float(d.get("delay_s", 0.0))


# -- distributions and sampling (campaigns) ---------------------------------------------------
class _Bounded(Interval):
    """A distribution on [low, high]; low must be below high."""


class Uniform(_Bounded):
    dist: Literal["uniform"]

    def ppf(self, u: np.ndarray) -> np.ndarray:
        return self.low + (self.high - self.low) * u


class Normal(Strict):
    dist: Literal["normal"]
    mean: float
    sd: float = Field(gt=0.0)

    def ppf(self, u: np.ndarray) -> np.ndarray:
        from scipy.stats import norm

        return norm.ppf(u, self.mean, self.sd)


class TruncNormal(_Bounded):
    dist: Literal["truncnorm"]
    mean: float
    sd: float = Field(gt=0.0)

    def ppf(self, u: np.ndarray) -> np.ndarray:
        from scipy.stats import truncnorm

        a, b = (self.low - self.mean) / self.sd, (self.high - self.mean) / self.sd
        return truncnorm.ppf(u, a, b, loc=self.mean, scale=self.sd)


Distribution = Annotated[Uniform | Normal | TruncNormal, Field(discriminator="dist")]


@dataclass(frozen=True)
class Space:
    """Named distributions (term -> distribution) a campaign samples; the bounds every draw must
    respect are the terms' ranges (``TERMS``) or, for the scenario's own fields, ``extra``."""

    dists: dict
    bounds: dict[str, tuple[float, float]]

    def sample(self, n: int, seed: int, method: str = "monte_carlo") -> list[dict[str, float]]:
        """``n`` draws, reproducible by ``seed``: ``monte_carlo`` (independent uniforms mapped by
        each inverse CDF), ``lhs`` (a Latin hypercube, scipy.stats.qmc) or ``grid`` (the
        product of ``n`` levels per term at the centres of ``n`` equal-probability bins)."""
        names = list(self.dists)
        if not names:
            return [{} for _ in range(n)]
        k = len(names)
        if method == "monte_carlo":
            u = np.random.default_rng(seed).random((n, k))
        elif method == "lhs":
            from scipy.stats import qmc

            u = qmc.LatinHypercube(d=k, seed=np.random.default_rng(seed)).random(n)
        elif method == "grid":
            levels = (np.arange(n) + 0.5) / n
            u = np.array(np.meshgrid(*[levels] * k, indexing="ij")).reshape(k, -1).T
        else:
            raise ValueError(f"sampling method {method!r}; known: monte_carlo, lhs, grid")
        cols = {nm: np.asarray(self.dists[nm].ppf(u[:, i]), dtype=float) for i, nm in enumerate(names)}
        rows = []
        for j in range(u.shape[0]):
            row = {}
            for nm in names:
                lo, hi = self.bounds[nm]
                row[nm] = float(min(max(cols[nm][j], lo), hi))   # a normal's tail stays in range
            rows.append(row)
        return rows


class _SpaceModel(Strict):
    terms: dict[str, Distribution]


def space(d, extra: dict[str, tuple[float, float]] | None = None, source: str = "dispersions") -> Space:
    """A ``Space`` from a mapping name -> distribution (``{dist: uniform, low, high}``,
    ``{dist: normal, mean, sd}``, ``{dist: truncnorm, mean, sd, low, high}``); names are
    ``TERMS`` or the keys of ``extra`` (name -> allowed range); InputError naming the source
    and the key otherwise."""
    extra = extra or {}
    m = check(_SpaceModel, {"terms": d or {}}, source)
    bounds = {}
    for k, dist in m.terms.items():
        if k in TERMS:
            bounds[k] = (TERMS[k].lo, TERMS[k].hi)
        elif k in extra:
            bounds[k] = extra[k]
        else:
            raise InputError(f"{source}: unknown dispersion {k!r}; known: {', '.join([*TERMS, *extra])}")
        lo, hi = bounds[k]
        for end in ("low", "high"):
            v = getattr(dist, end, None)
            if v is not None and not lo <= v <= hi:
                raise InputError(f"{source}: {k}.{end} = {v} outside the allowed range [{lo}, {hi}]")
    return Space(dict(m.terms), bounds)
