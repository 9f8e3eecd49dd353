"""Envelope protection (g and AoA limits), the generator's target under re-interpolation, the
scheduling-range status and log, anti-windup bounds and the lateral SAS through ``step``."""

import logging
import math

import numpy as np
import pytest
import scipy.linalg
from f16_fcs.fcs import FlightControlSystem, PilotInput, load_fcs_config
from f16_fcs.lateral import LateralSas
from f16_fcs.longitudinal import LongitudinalLaw, LongitudinalSettings
from f16_fcs.protection import AOA_LIMIT, G_MAX, G_MIN, EnvelopeProtection, ProtectionSettings
from f16_plant.atmosphere import isa1976

from f16_fcs import load_schedule
from f16_plant import linearize, nominal, trim

PS, M = 57196.0, 0.4730        # 15 000 ft, 500 ft/s


@pytest.fixture(scope="module")
def gs():
    return load_schedule()


def test_g_limits_and_their_weight_scaling():
    """+9 / -3 g total at and below the design weight; n W constant above it (7.5 / -2.5 g at
    1.2). At high qbar the AoA limit is far away, so the g limit is what binds."""
    base = nominal()
    for w, hi, lo in ((0.9, 9.0, -3.0), (1.0, 9.0, -3.0), (1.2, 7.5, -2.5)):
        p = EnvelopeProtection(ProtectionSettings(), base.with_weight_factor(w), w)
        assert (p.nz_max_g, p.nz_min_g) == pytest.approx((hi, lo), rel=1e-12)
        kw = dict(vt_mps=250.0, ps_pa=101325.0, mach=0.6, elevator_rad=0.0, q_rps=0.0)
        assert p.limit(20.0, **kw) == pytest.approx(hi - 1.0) and p.active == G_MAX
        assert p.limit(-20.0, **kw) == pytest.approx(lo - 1.0) and p.active == G_MIN
        assert p.limit(0.5, **kw) == 0.5 and p.active == 0
        # at the boundary: 0.01 g over the limit is clipped, 0.01 g under is flown as commanded
        assert p.limit(hi - 0.99, **kw) == pytest.approx(hi - 1.0) and p.active == G_MAX
        assert p.limit(hi - 1.01, **kw) == hi - 1.01 and p.active == 0
        assert p.limit(lo - 1.01, **kw) == pytest.approx(lo - 1.0) and p.active == G_MIN
        assert p.limit(lo - 0.99, **kw) == lo - 0.99 and p.active == 0


@pytest.mark.parametrize(("h", "v"), [(1524.0, 90.0), (6096.0, 110.0), (9144.0, 140.0)])
def test_aoa_limit_is_the_load_factor_at_that_alpha(h, v):
    """With the limit set at the 1-g trim alpha of a slow level flight, the limiter's load
    factor is the trim's: body-axis Nz = cos(theta) = cos(alpha) (thrust along body x, so the
    body-z force is all aerodynamic), within 0.005 (measured 0.0005-0.003: the limiter takes the
    LEF from its static law and q = 0; a unit or sign error is off by far more), and a pull is
    clipped to it."""
    prm = nominal()
    tr = trim(prm, altitude_m=h, airspeed_mps=v)
    ps = float(isa1976(h)[1])
    p = EnvelopeProtection(ProtectionSettings(alpha_limit_rad=tr.alpha_rad), prm, 1.0)
    nz = p.nz_at_alpha_limit(tr.qbar_pa, v, ps, tr.elevator_rad, 0.0)
    assert nz == pytest.approx(math.cos(tr.alpha_rad), abs=0.005)
    out = p.limit(3.0, vt_mps=v, ps_pa=ps, mach=tr.mach, elevator_rad=tr.elevator_rad, q_rps=0.0)
    assert out == pytest.approx(nz - 1.0, abs=1e-6) and p.active == AOA_LIMIT


def test_generator_target_stays_on_a_sustained_command_while_the_gains_move(gs):
    """A 2 g command held while Mach sweeps 0.40 -> 0.58 (the gains re-interpolated every
    0.2 s across two Mach nodes): the command model's target n_t stays within 0.001 g of the
    command once settled (after 5 s). (Taken from the plant-dependent generator with its
    canonical states kept, it drifted by 0.148 g here; the target filter P M is realised on its
    own and kept at the equilibrium of the command it flies.)"""
    f = gs.at(PS, 0.40, 0.30, 1.0)
    law = LongitudinalLaw(gs, LongitudinalSettings(reschedule_s=0.2))
    y0 = np.array([152.4, f["alpha_trim_rad"], 0.0, 0.08, f["nz_trim_g"], PS, 0.40])
    law.engage(y0, f["elevator_trim_rad"])
    target = []
    for k in range(1500):
        y = y0.copy()
        y[6] = 0.40 + 0.18 * k / 1500
        law.step(y, 2.0)
        target.append(float(law.tgt.output(np.array([2.0]))[0]))
    target = np.array(target)
    assert np.max(np.abs(target[500:] - 2.0)) < 0.001


def sample(**over):
    d = {"vt_mps": 152.4, "alpha_rad": 0.0791, "q_rps": 0.0, "theta_rad": 0.0791, "nz_g": 0.995,
         "ps_pa": PS, "mach": M, "p_rps": 0.0, "r_rps": 0.0, "phi_rad": 0.0,
         "beta_rad": 0.0}
    d.update(over)
    return d


def test_scheduling_variable_outside_the_grid_sets_its_bit_and_logs_once(gs, caplog):
    """Weight factor 0.8 (below the designed 0.9): bit 3 set on every frame and one warning that
    names the variable, its value and the range, however many frames fly; Mach noise around the
    0.6 edge is one excursion, not one per crossing (1 % hysteresis)."""
    f = FlightControlSystem(gs, weight_factor=0.8)
    with caplog.at_level(logging.INFO, logger="f16_fcs"):
        f.engage(sample(), elevator_rad=-0.0392, throttle=0.2)
        for _ in range(50):
            f.step(sample(), PilotInput(throttle=0.2))
            assert f.status.schedule_out_of_range == 1 << 3
        for k in range(40):
            f.step(sample(mach=0.6 + (0.001 if k % 2 else -0.001)), PilotInput(throttle=0.2))
    msgs = [r.getMessage() for r in caplog.records]
    wf = [m for m in msgs if "weight_factor" in m]
    assert len(wf) == 1 and "0.8" in wf[0] and "[0.9, 1.2]" in wf[0], msgs
    assert len([m for m in msgs if m.startswith("scheduling variable mach")]) == 1, msgs
    assert f.status.schedule_out_of_range & 1 << 1


def test_anti_windup_bounds_the_integral_and_releases_the_stop(gs):
    """A 10 g command (limiters off) with the measurements frozen drives the elevator to its
    stop for 5 s: the integral's elevator share u_I moves by less than 1 deg while the surface
    sits on the stop (without anti-windup it winds by tens of degrees), and after the command
    is reversed the elevator leaves the stop within 0.3 s."""
    f = gs.at(PS, M, 0.30, 1.0)
    law = LongitudinalLaw(gs, LongitudinalSettings())
    y0 = np.array([152.4, f["alpha_trim_rad"], 0.0, 0.08, f["nz_trim_g"], PS, M])   # the trim reading
    law.engage(y0, f["elevator_trim_rad"])
    while not law.saturated:
        law.step(y0, 10.0)
    u_i0 = law.u_i
    for _ in range(500):
        law.step(y0, 10.0)
        assert law.saturated
    assert abs(law.u_i - u_i0) < math.radians(1.0)
    t_off = next(k for k in range(100) if law.step(y0, -1.0) > law.de_min + math.radians(0.5))
    assert t_off * 0.01 < 0.3


def test_lateral_sas_step_with_the_shipped_gains_flies_the_linear_aircraft():
    """``LateralSas.step`` with the fcs.yaml gains, at 100 Hz, on the lateral linear model at
    15 000 ft / 500 ft/s with the 20.2 rad/s actuators and the 80 ms delay (8 frames): a 0.3 rad/s
    roll-rate command for 1 s banks the aircraft to 0.3 rad (the wings leveller then holds the
    bank it was commanded to) within 0.015 rad after 6 s, an initial 2 deg sideslip is damped
    (|beta| < 0.2 deg after 6 s) and every surface stays inside its travel."""
    cfg = load_fcs_config()
    prm = nominal()
    tr = trim(prm, altitude_m=4572.0, airspeed_mps=152.4)
    lat = linearize(tr, prm).lateral()
    a, b = np.asarray(lat.A)[:4, :4], np.asarray(lat.B)[:4, :2]
    labels = list(lat.state_labels)[:4]
    assert labels[:4] == ["beta_rad", "p_rps", "r_rps", "phi_rad"], labels
    dt, wa = cfg.dt_s, 20.2
    # plant + actuators, ZOH
    A = np.zeros((6, 6))
    A[:4, :4], A[:4, 4:6] = a, b
    A[4, 4] = A[5, 5] = -wa
    B = np.zeros((6, 2))
    B[4, 0] = B[5, 1] = wa
    e = scipy.linalg.expm(np.block([[A, B], [np.zeros((2, 8))]]) * dt)
    phi, gam = e[:6, :6], e[:6, 6:]
    sas = LateralSas(cfg.lateral, dt)
    x = np.zeros(6)
    x[0] = math.radians(2.0)
    sas.engage(0.0, 0.0)
    queue = [np.zeros(2)] * 8
    for k in range(600):
        p_cmd = 0.3 if 100 <= k < 200 else 0.0
        da, dr = sas.step(x[1], x[2], x[3], p_cmd)
        assert abs(da) <= cfg.lateral.aileron_limit_rad + 1e-12 and abs(dr) <= cfg.lateral.rudder_limit_rad
        queue.append(np.array([da, dr]))
        x = phi @ x + gam @ queue.pop(0)
    assert abs(x[3] - 0.3) < 0.015
    assert abs(math.degrees(x[0])) < 0.2


def test_a_command_held_at_engagement_is_faded_in_over_one_second(gs):
    """Engaged (or re-engaged) with the pilot already holding +0.5 g, the law flies the command
    as a 1 s ramp (0.005 g per 10 ms frame), not as a step; a command that starts later is not
    touched."""
    f = FlightControlSystem(gs)
    f.engage(sample(), elevator_rad=-0.0392, throttle=0.2)
    got = []
    for _ in range(150):
        f.step(sample(), PilotInput(nz_cmd_g=0.5, throttle=0.2))
        got.append(f.status.nz_cmd_limited_g)
    assert got[0] == pytest.approx(0.005) and got[49] == pytest.approx(0.25)
    assert got[99:] == pytest.approx([0.5] * 51)
