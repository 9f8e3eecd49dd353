"""Sensor models: rate gyros, accelerometers (at their mounting point), air data, AoA vane and
sideslip vane, INS attitude; the *sensor sample* contract shared by the offline runner, the
estimator, the control law and the ROS topics.

Each channel samples a plant output (``plant.OUTPUT_NAMES``) at its own rate, through an optional
first-order lag (time constant ``lag_s``), adds a constant bias and white noise, quantises, and
is delivered ``latency_s`` later (zero-order hold between samples). Noise is given as a one-sided
density N (unit / sqrt(Hz)); at a sample rate f_s the standard deviation of one sample is
N sqrt(f_s / 2) (white noise band-limited to Nyquist). Times are quantised to the plant step the
suite is driven at (``update`` each step). A seeded ``numpy.random.Generator`` makes a run
reproducible; every channel draws every step, so changing one channel's rate does not change the
noise of the others.

Defaults (``config/sensors_default.yaml`` in spirit, here as ``DEFAULT_CHANNELS``): tactical-grade
IMU (gyro angle random walk 0.3 deg/sqrt(h) = 8.7e-5 rad/s/sqrt(Hz), bias 5 deg/h; accelerometer
velocity random walk 0.05 m/s/sqrt(h) = 8.3e-4 m/s^2/sqrt(Hz), bias 1 mg), air data and vanes at
100 Hz with 0.05 deg / 0.1 m/s class noise, INS attitude 1e-4 rad, surface position transducers
(elevator, LEF) 0.03 deg. Every channel has 20 ms of
latency: with one 10 ms controller frame, 45 ms of transport delay and the 5 ms mean age of a
100 Hz zero-order hold, the loop delay totals the thesis' 80 ms. The lags default to zero: the
sensor and anti-alias dynamics are the control law's input filters, which are the analysis
model's sensor blocks (one place, no double counting).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numba import njit

from f16_plant.plant import IY
from f16_plant.units import G0_MPS2

SAMPLE_NAMES = ("p_rps", "q_rps", "r_rps", "fx_mps2", "fy_mps2", "fz_mps2", "nz_g", "vt_mps",
                "qbar_pa", "ps_pa", "mach", "alt_m", "alpha_rad", "beta_rad", "phi_rad",
                "theta_rad", "psi_rad", "elevator_rad", "lef_rad")
IS = {n: i for i, n in enumerate(SAMPLE_NAMES)}
SAMPLE_UNITS = {"p_rps": "rad/s", "q_rps": "rad/s", "r_rps": "rad/s", "fx_mps2": "m/s^2",
                "fy_mps2": "m/s^2", "fz_mps2": "m/s^2", "nz_g": "g", "vt_mps": "m/s",
                "qbar_pa": "Pa", "ps_pa": "Pa", "mach": "1", "alt_m": "m", "alpha_rad": "rad",
                "beta_rad": "rad", "phi_rad": "rad", "theta_rad": "rad", "psi_rad": "rad",
                "elevator_rad": "rad", "lef_rad": "rad"}
FAULT_KINDS = ("stuck", "bias", "runaway", "noise", "dropout")


@dataclass(frozen=True)
class ChannelSpec:
    """One sensor channel: ``source`` is the plant output it measures (SI units of the sample)."""

    name: str
    source: str
    rate_hz: float
    latency_s: float
    noise_density: float       # unit / sqrt(Hz), one-sided
    bias: float                # unit
    quantum: float             # unit, 0 = none
    lag_s: float = 0.0         # first-order time constant, 0 = none

    def __post_init__(self):
        for f in ("rate_hz", "latency_s", "noise_density", "quantum", "lag_s"):
            v = getattr(self, f)
            if not (math.isfinite(v) and v >= 0) or (f == "rate_hz" and v == 0):
                raise ValueError(f"sensor {self.name}: {f} must be finite and >= 0 (rate > 0), got {v!r}")
        if not math.isfinite(self.bias):
            raise ValueError(f"sensor {self.name}: bias must be finite, got {self.bias!r}")


_D = 0.020  # s, latency of every channel (see the module docstring for the 80 ms budget)
DEFAULT_CHANNELS: tuple[ChannelSpec, ...] = (
    ChannelSpec("p_rps", "p_rps", 200.0, _D, 8.7e-5, 2.4e-5, 1e-5),
    ChannelSpec("q_rps", "q_rps", 200.0, _D, 8.7e-5, 2.4e-5, 1e-5),
    ChannelSpec("r_rps", "r_rps", 200.0, _D, 8.7e-5, 2.4e-5, 1e-5),
    ChannelSpec("fx_mps2", "fx_acc_mps2", 200.0, _D, 8.3e-4, 9.8e-3, 1e-3),
    ChannelSpec("fy_mps2", "fy_acc_mps2", 200.0, _D, 8.3e-4, 9.8e-3, 1e-3),
    ChannelSpec("fz_mps2", "fz_acc_mps2", 200.0, _D, 8.3e-4, 9.8e-3, 1e-3),
    ChannelSpec("vt_mps", "vt_mps", 100.0, _D, 0.014, 0.0, 0.01),
    ChannelSpec("qbar_pa", "qbar_pa", 100.0, _D, 1.4, 0.0, 0.1),
    ChannelSpec("ps_pa", "ps_pa", 100.0, _D, 1.4, 0.0, 0.1),
    ChannelSpec("mach", "mach", 100.0, _D, 4e-5, 0.0, 1e-5),
    ChannelSpec("alt_m", "alt_m", 100.0, _D, 0.14, 0.0, 0.1),
    ChannelSpec("alpha_rad", "alpha_rad", 100.0, _D, 1.2e-4, 0.0, 1.7e-4),
    ChannelSpec("beta_rad", "beta_rad", 100.0, _D, 1.2e-4, 0.0, 1.7e-4),
    ChannelSpec("phi_rad", "phi_rad", 100.0, _D, 1.4e-5, 0.0, 1e-5),
    ChannelSpec("theta_rad", "theta_rad", 100.0, _D, 1.4e-5, 0.0, 1e-5),
    ChannelSpec("psi_rad", "psi_rad", 100.0, _D, 1.4e-5, 0.0, 1e-5),
    ChannelSpec("elevator_rad", "elevator_pos_rad", 100.0, _D, 3e-5, 0.0, 1e-4),
    ChannelSpec("lef_rad", "lef_pos_rad", 100.0, _D, 3e-5, 0.0, 1e-4),
)


@dataclass(frozen=True)
class Fault:
    """A fault on one channel from ``start_s`` for ``duration_s`` (inf: to the end): 'stuck'
    (holds the value at the start), 'bias' (adds ``value``), 'runaway' (adds ``value`` per
    second), 'noise' (adds white noise of standard deviation ``value`` per sample), 'dropout'
    (NaN: no valid sample)."""

    channel: str
    kind: str
    start_s: float
    duration_s: float = math.inf
    value: float = 0.0

    def __post_init__(self):
        if self.kind not in FAULT_KINDS:
            raise ValueError(f"fault kind must be one of {FAULT_KINDS}, got {self.kind!r}")
        if self.channel not in IS or self.channel == "nz_g":
            raise ValueError(f"fault channel must be a sensor channel {SAMPLE_NAMES}, got {self.channel!r}")


class SensorSuite:
    """All channels, driven once per plant step of ``dt_s``; ``sample()`` is what the flight
    computer reads now (array in ``SAMPLE_NAMES`` order; nz_g is -fz / g0 of the accelerometer)."""

    def __init__(self, dt_s: float, channels: tuple[ChannelSpec, ...] = DEFAULT_CHANNELS, *,
                 seed: int = 0, faults: tuple[Fault, ...] = (), noise: bool = True):
        names = [c.name for c in channels]
        want = [n for n in SAMPLE_NAMES if n != "nz_g"]
        if sorted(names) != sorted(want):
            raise ValueError(f"sensor channels must be exactly {want}, got {names}")
        self.channels = tuple(sorted(channels, key=lambda c: want.index(c.name)))
        self.dt_s = float(dt_s)
        c = self.channels
        self._src = np.array([IY[ch.source] for ch in c])
        self._period = np.array([max(1, round(1.0 / (ch.rate_hz * dt_s))) for ch in c])
        self._lat = np.array([round(ch.latency_s / dt_s) for ch in c])
        self._sigma = np.array([ch.noise_density * math.sqrt(ch.rate_hz / 2.0) for ch in c]) * noise
        self._bias = np.array([ch.bias for ch in c])
        self._q = np.array([ch.quantum for ch in c])
        self._alpha = np.array([1.0 - math.exp(-dt_s / ch.lag_s) if ch.lag_s > 0 else 1.0 for ch in c])
        self._n = int(self._lat.max()) + 2
        self._cols = np.arange(len(c))
        self._ring = np.full((self._n, len(c)), np.nan)
        self._lagged = None
        self._held = np.full(len(c), np.nan)
        self._k = -1
        self._rng = np.random.default_rng(seed)
        self._fault_rng = np.random.default_rng(seed + 1_000_003)   # fault noise: own stream
        self._stuck: dict = {}
        self.set_faults(tuple(faults))

    def update(self, t_s: float, truth: np.ndarray) -> None:
        """Feed the plant outputs (``plant.OUTPUT_NAMES`` order) at time ``t_s``."""
        self._k += 1
        noise = self._rng.standard_normal(len(self._src))
        if self._lagged is None:
            self._lagged = np.asarray(truth, dtype=float)[self._src].copy()
        if not self.faults:                          # the common case, compiled
            update_channels(self._k, np.asarray(truth, dtype=float), self._src, self._lagged, self._alpha,
                    self._bias, self._sigma, noise, self._period, self._q, self._held, self._ring)
            return
        x = np.asarray(truth, dtype=float)[self._src]
        self._lagged += self._alpha * (x - self._lagged)
        due = (self._k % self._period) == 0
        meas = self._lagged + self._bias + self._sigma * noise
        for f, j in zip(self.faults, self._fault_ch):
            if not f.start_s <= t_s < f.start_s + f.duration_s:
                continue
            if f.kind == "stuck":
                meas[j] = self._stuck.setdefault(id(f), self._held[j])
            elif f.kind == "bias":
                meas[j] += f.value
            elif f.kind == "runaway":
                meas[j] += f.value * (t_s - f.start_s)
            elif f.kind == "noise":
                meas[j] += f.value * self._fault_rng.standard_normal()
            elif f.kind == "dropout":
                meas[j] = np.nan
        q = self._q
        meas = np.where(q > 0, np.round(meas / np.where(q > 0, q, 1.0)) * q, meas)
        self._held = np.where(due, meas, self._held)
        self._ring[self._k % self._n] = self._held

    def set_faults(self, faults: tuple[Fault, ...]) -> None:
        """Replace the fault list (times in the suite's time base, s); a fault already active
        keeps its stuck value only if the same ``Fault`` object stays in the list."""
        self.faults = tuple(faults)
        self._fault_ch = [[ch.name for ch in self.channels].index(f.channel) for f in self.faults]
        self._stuck = {k: v for k, v in self._stuck.items() if k in {id(f) for f in self.faults}}

    def channel_values(self) -> np.ndarray:
        """The delivered value of each channel now (``CHANNEL_NAMES`` order; NaN before the first)."""
        rows = (self._k - self._lat) % self._n
        vals = self._ring[rows, self._cols]
        return np.where(self._k - self._lat >= 0, vals, np.nan)

    def delivered(self) -> tuple[np.ndarray, np.ndarray]:
        """Which channels delivered a new sample at the latest ``update`` (bool, ``CHANNEL_NAMES``
        order) and how many plant steps ago each delivered value was measured (its latency)."""
        age = self._k - self._lat
        return (age >= 0) & (age % self._period == 0), self._lat.copy()

    def sample(self) -> np.ndarray:
        """The latest delivered measurements (NaN until the first sample has aged its latency)."""
        return assemble_sample(self.channel_values())


CHANNEL_NAMES = tuple(n for n in SAMPLE_NAMES if n != "nz_g")     # the measured channels


def assemble_sample(channel_values: np.ndarray) -> np.ndarray:
    """The sensor sample (``SAMPLE_NAMES`` order) from the channel values (``CHANNEL_NAMES``
    order): nz_g = -fz / g0 from the accelerometer."""
    vals = np.asarray(channel_values, dtype=float)
    out = np.empty(len(SAMPLE_NAMES))
    out[_CH_POS] = vals
    out[IS["nz_g"]] = -vals[IS_CH["fz_mps2"]] / G0_MPS2
    return out


IS_CH = {n: i for i, n in enumerate(CHANNEL_NAMES)}
_CH_POS = np.array([IS[n] for n in IS_CH])          # channel j -> its place in the sample


@njit(cache=True)
def update_channels(k, truth, src, lagged, alpha, bias, sigma, noise, period, quantum, held, ring):
    """The fault-free channel update of ``SensorSuite.update`` (same arithmetic, in place)."""
    row = k % ring.shape[0]
    for j in range(src.shape[0]):
        lagged[j] += alpha[j] * (truth[src[j]] - lagged[j])
        if k % period[j] == 0:
            m = lagged[j] + bias[j] + sigma[j] * noise[j]
            if quantum[j] > 0:
                m = np.round(m / quantum[j]) * quantum[j]
            held[j] = m
        ring[row, j] = held[j]


def channels_with(**changes: dict) -> tuple[ChannelSpec, ...]:
    """DEFAULT_CHANNELS with per-channel field changes, e.g. channels_with(alpha_rad={"bias": 0.01})."""
    out = []
    for c in DEFAULT_CHANNELS:
        out.append(replace(c, **changes[c.name]) if c.name in changes else c)
    unknown = set(changes) - {c.name for c in DEFAULT_CHANNELS}
    if unknown:
        raise ValueError(f"unknown sensor channels {sorted(unknown)}")
    return tuple(out)

