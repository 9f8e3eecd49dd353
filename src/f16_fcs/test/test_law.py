"""The flight control law: realisation, interpolation, discrete vs continuous, bumpless
rescheduling, anti-windup, input rejection, lateral SAS stability."""

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.signal
from f16_fcs.fcs import INPUTS, FlightControlSystem, PilotInput
from f16_fcs.law_linear import LawPoint, linear_controller, realise_matrices
from f16_fcs.longitudinal import LongitudinalLaw, LongitudinalSettings
from f16_fcs.schedule import POINT_FIELDS
from scipy.interpolate import RegularGridInterpolator

from f16_fcs import load_schedule

PS, M = 57196.0, 0.4730        # 15 000 ft, 500 ft/s


@pytest.fixture(scope="module")
def gs():
    return load_schedule()


def test_realisation_equals_scipy_tf2ss():
    rng = np.random.default_rng(2)
    den = np.real(np.poly(-rng.uniform(0.05, 20.0, 7)))
    num = rng.normal(size=(6, 7))
    for a, b in zip(realise_matrices(num, den), scipy.signal.tf2ss(num, den)):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12)


def test_interpolation_equals_regular_grid_interpolator(gs):
    axes = [gs.breakpoints[n] for n in gs.breakpoints]
    rng = np.random.default_rng(4)
    for _ in range(5):
        q = [rng.uniform(a[0], a[-1]) for a in axes]
        got = gs.at(*q)
        for name in ("k_plant", "generator_den", "alpha_trim_rad"):
            rgi = RegularGridInterpolator(axes, gs.fields[name], method="linear")
            np.testing.assert_allclose(got[name], rgi(q)[0], rtol=1e-10, atol=1e-14)
    assert len(got) == len(POINT_FIELDS)


def law_and_engage(gs, **kw):
    f = gs.at(PS, M, 0.30, 1.0)
    law = LongitudinalLaw(gs, LongitudinalSettings(**kw))
    y0 = np.array([152.4, f["alpha_trim_rad"], 0.0, 0.08, f["nz_trim_g"], PS, M])   # the trim reading
    law.engage(y0, f["elevator_trim_rad"])
    return law, y0, f


def test_discrete_law_matches_the_continuous_controller(gs):
    """Command step of 0.1 g with the measurements at trim: the 100 Hz law (ZOH-exact blocks)
    gives the continuous law's elevator command within 1 % of its peak. The input filters see
    constant inputs here, so they do not enter."""
    law, y0, f = law_and_engage(gs, reschedule_s=1e9)
    u_d = np.array([law.step(y0, 0.1 if k >= 10 else 0.0) - f["elevator_trim_rad"] for k in range(300)])
    k = linear_controller(LawPoint.from_schedule(f, gs.constants))
    n = k.a.shape[0]
    e = scipy.linalg.expm(np.block([[k.a, k.b_r], [np.zeros((1, n + 1))]]) * 0.01)
    x, u_c = np.zeros(n), []
    for j in range(300):
        r = 0.1 if j >= 10 else 0.0
        u_c.append(float((k.c @ x)[0]) + float(k.d_r[0, 0]) * r)
        x = e[:n, :n] @ x + e[:n, n] * r
    u_c = np.array(u_c)
    assert np.max(np.abs(u_d - u_c)) < 0.01 * np.max(np.abs(u_c))


def test_rescheduling_does_not_jump_the_elevator(gs):
    """Velocity-form integral: a copy of the schedule whose integral gain doubles from the Mach
    0.5 node on; Mach swept 0.47 -> 0.55 in 4 s with alpha on the scheduled trim and the
    integral holding a 1.5 deg trim offset. A positional integral K_I(rho) x_I would move the
    elevator as K_I doubles; the velocity form moves it by less than 0.2 deg per frame (what is
    left is the 5 Hz staircase of the scheduled trim elevator and of the feedback gains on the
    actuator and delay models at this fast sweep)."""
    import copy
    gs2 = copy.deepcopy(gs)
    gs2.fields["k_integral"][:, 3:] *= 2.0
    gs2._flat = None
    law, y0, f = law_and_engage(gs2, reschedule_s=0.2)
    law.engage(y0, f["elevator_trim_rad"] + math.radians(1.5))     # the real trim differs
    out = []
    for k in range(400):
        m = 0.473 + (0.55 - 0.473) * k / 400
        y = y0.copy()
        y[6] = m
        y[1] = gs2.at(PS, m, 0.30, 1.0)["alpha_trim_rad"]
        out.append(law.step(y, 0.0))
    assert abs(law.u_i) > math.radians(1.0)          # the integral does hold the offset
    m_last = 0.473 + (0.55 - 0.473) * 380 / 400                 # the last reschedule (every 20 frames)
    assert law.law.k_integral == pytest.approx(2.0 * gs.at(PS, m_last, 0.3, 1.0)["k_integral"], rel=1e-9)
    # per frame: 0.13 deg measured at the Mach 0.5 node crossing (0.04 deg scheduled trim
    # elevator, the rest the actuator- and delay-model gains acting on the held 1.5 deg offset)
    assert np.max(np.abs(np.diff(out))) < math.radians(0.2)


def test_anti_windup_releases_the_elevator_quickly(gs):
    """A 10 g command with the measurements frozen drives the elevator to its stop; after the
    command is removed the elevator leaves the stop within 0.5 s (a wound-up integral would
    hold it there for the whole saturation time, 5 s)."""
    law, y0, f = law_and_engage(gs)
    for _ in range(500):
        law.step(y0, 10.0)
    assert law.saturated and law.cmd == pytest.approx(law.de_min)
    t_off = next(k for k in range(200) if law.step(y0, 0.0) > law.de_min + math.radians(0.5))
    assert t_off * 0.01 < 0.5


def test_saturated_deviation_models_follow_the_applied_surface_not_the_demand(gs):
    """On the stop, the actuator and delay deviation models are driven by the feedback part that
    is actually applied, (command - trim - u_ff), so they stay on the real surface. After 5 s of a
    10 g command with frozen measurements, both are within 0.005 rad of it. Following a ramp
    of that part at |dv/dt| 0.011 rad/s (u_ff still moving), their lag is |dv/dt| (tau/2 +
    2/omega_a) = 0.0015 rad. Driven by the demand, they would sit at its feedback part, 0.73 rad
    away (measured 2026-12-18)."""
    law, y0, _ = law_and_engage(gs)
    for _ in range(500):
        law.step(y0, 10.0)
    yf = law.filters.output(np.asarray(y0[:5], dtype=float))
    _, u_ff, _, fb_demand = law._demand(yf, 10.0, advance=False)
    applied = (law.cmd - law.fields["elevator_trim_rad"] - u_ff) / law.gain_scale
    assert law.saturated and abs(fb_demand - applied) > 0.1
    assert np.max(np.abs(law.dev.x - applied)) < 0.005, (law.dev.x, applied)


def sample(**over):
    d = {"vt_mps": 152.4, "alpha_rad": 0.0791, "q_rps": 0.0, "theta_rad": 0.0791, "nz_g": 0.995,
         "ps_pa": PS, "mach": M, "p_rps": 0.0, "r_rps": 0.0, "phi_rad": 0.0,
         "beta_rad": 0.0}
    d.update(over)
    return d


@pytest.mark.parametrize(("channel", "bad"), [("alpha_rad", math.nan), ("q_rps", math.inf),
                                              ("nz_g", 40.0), ("vt_mps", -3.0), ("mach", math.nan)])
def test_bad_inputs_are_rejected_and_the_last_good_value_is_held(gs, channel, bad):
    """The frame with the bad value gives exactly the command of a frame with the last good
    value, the channel's fault bit is set and counted, and nothing non-finite comes out."""
    a, b = FlightControlSystem(gs), FlightControlSystem(gs)
    for f in (a, b):
        f.engage(sample(), elevator_rad=-0.0392, throttle=0.2)
    p = PilotInput(nz_cmd_g=0.2, throttle=0.2)
    for _ in range(20):
        a.step(sample(), p)
        b.step(sample(), p)
    ca = a.step(sample(**{channel: bad}), p)
    cb = b.step(sample(), p)
    assert np.all(np.isfinite(ca)) and np.array_equal(ca, cb)
    assert a.status.faulted() == [channel] and a.status.rejected_total[channel] == 1
    ca2, cb2 = a.step(sample(), p), b.step(sample(), p)
    assert np.array_equal(ca2, cb2) and a.status.input_faults == 0
    assert INPUTS.index(channel) >= 0


def test_engage_refuses_without_valid_data(gs):
    f = FlightControlSystem(gs)
    with pytest.raises(ValueError, match="no valid value yet"):
        f.engage(sample(alpha_rad=math.nan), elevator_rad=-0.04, throttle=0.2)


def lateral_closed_loop(h: float, v: float, xcg: float, gains) -> np.ndarray | None:
    """Closed-loop A of the lateral model (beta, p, r, phi) + aileron / rudder actuators (20.2
    rad/s) + a 1st-order Pade of 80 ms + the SAS of ``f16_fcs.lateral`` (stability-axis rates at
    the trim alpha, yaw-rate washout, sideslip term, gains scaled with the trim qbar); None
    where the point does not trim."""
    from f16_plant import linearize, nominal, trim
    p = nominal().with_xcg(xcg)
    try:
        tr = trim(p, altitude_m=h, airspeed_mps=v)
    except ValueError:
        return None
    lat = linearize(tr, p).lateral()
    a, b = np.asarray(lat.A)[:4, :4], np.asarray(lat.B)[:4, :2]
    assert list(lat.state_labels)[:4] == ["beta_rad", "p_rps", "r_rps", "phi_rad"]
    ca, sa, k = math.cos(tr.alpha_rad), math.sin(tr.alpha_rad), gains.scale(tr.qbar_pa)
    # states: beta, p, r, phi, da, dr, pade_a, pade_r, r_lp
    w, tau = 20.2, 0.08
    A = np.zeros((9, 9))
    A[:4, :4], A[:4, 4:6] = a, b
    A[4, 4], A[5, 5] = -w, -w
    A[6, 6] = A[7, 7] = -2 / tau
    r_s = np.zeros(9)
    r_s[1], r_s[2] = -sa, ca
    ca_row = np.zeros(9)                      # aileron command: k (k_p p_s + k_phi phi)
    ca_row[1], ca_row[2], ca_row[3] = k * gains.k_p * ca, k * gains.k_p * sa, k * gains.k_phi
    cr_row = k * gains.k_r * r_s              # rudder command: k (k_r (r_s - r_lp) - k_beta beta)
    cr_row[8] -= k * gains.k_r
    cr_row[0] -= k * gains.k_beta
    for i, cmd in ((6, ca_row), (7, cr_row)):
        A[i] += 2 / tau * cmd
    A[4] += w * (2 * np.eye(9)[6] - ca_row)
    A[5] += w * (2 * np.eye(9)[7] - cr_row)
    A[8] = r_s / gains.washout_s
    A[8, 8] = -1 / gains.washout_s
    return A


def test_lateral_sas_is_stable_over_the_envelope():
    """The shipped lateral gains (fcs.yaml): every closed-loop eigenvalue of
    ``lateral_closed_loop`` in the left half-plane, Dutch roll damping at least 0.2, at every
    trimmable point of 1.5-12 km x 60-200 m/s x xcg 0.30 / 0.38 (qbar 0.6-21 kPa, trim alpha up
    to the stall: the low-energy end of a 4 g turn flies at 58 m/s)."""
    from f16_fcs.fcs import load_fcs_config
    g = load_fcs_config().lateral
    flown = 0
    for h in (1524.0, 6096.0, 12192.0):
        for v in (60.0, 100.0, 150.0, 200.0):
            for xcg in (0.30, 0.38):
                A = lateral_closed_loop(h, v, xcg, g)
                if A is None:
                    continue
                flown += 1
                ev = np.linalg.eigvals(A)
                assert np.max(ev.real) < 0, (h, v, xcg, ev)
                osc = [e for e in ev if 1.0 < abs(e) < 6.0 and e.imag > 0.5]
                assert all(-e.real / abs(e) > 0.2 for e in osc), (h, v, xcg, osc)
    assert flown >= 16


def test_target_filter_is_the_generator_target_row_at_the_nodes(gs):
    """The flight computer's own target filter P(s) M(s) has the frequency response of the
    design's generator row n_t (whose N_e factors cancel) at the nodes, to 1e-8. Between nodes
    the interpolated generator row no longer cancels (measured: up to 11 % off P M), which is
    why the law flies the target from its own filter."""
    from f16_fcs.law_linear import target_filter_tf

    s = 1j * np.logspace(-2, 2, 50)
    bp = [gs.breakpoints[n] for n in gs.breakpoints]
    nodes = [p for p in gs.points if p["status"] == "designed"][::40]
    assert len(nodes) >= 4
    for p in nodes:
        q = [bp[i][j] for i, j in enumerate(p["index"])]
        law = LawPoint.from_schedule(gs.at(*q), gs.constants)
        num, den = target_filter_tf(law)
        want = np.polyval(law.generator_num[5], s) / np.polyval(law.generator_den, s)
        np.testing.assert_allclose(np.polyval(num, s) / np.polyval(den, s), want, rtol=1e-8, atol=1e-10)


def test_a_reversed_validity_range_is_refused_by_name(tmp_path):
    """fcs.yaml's valid_ranges are ordered intervals: [high, low] is one line naming the field."""
    from f16_fcs.fcs import DEFAULT_FCS, load_fcs_config
    from f16_plant.loading import InputError

    p = tmp_path / "fcs.yaml"
    p.write_text(DEFAULT_FCS.read_text().replace("vt_mps: [20.0, 400.0]", "vt_mps: [400.0, 20.0]"))
    with pytest.raises(InputError, match=r"valid_ranges\.vt_mps.*low 400\.0 must be below high 20\.0"):
        load_fcs_config(p)


@pytest.mark.parametrize("limit_g", [0.02, math.inf])
def test_the_speed_term_costs_at_most_its_bound(gs, limit_g):
    """Issue 11: e = Nz + sat(c_V dV) - n_t. The measured speed held 25 and 35 m/s above the
    reference (both beyond 0.02 g / |c_V| = 16.7 m/s) with everything else at trim: with the
    bound the integral sees the same error in both flights, so the elevator commands differ by a
    constant (the proportional speed feedback: drift below 1e-6 rad over 8 s, measured 2e-8);
    without it the integral drifts apart at K_I |c_V| 10 m/s (W(0) = 1), 4.2e-3 rad over 8 s,
    of which the elevator shows at least half (measured 74 %: the actuator and delay deviation
    models, driven by the applied command, take the rest)."""
    u = {}
    for dv in (25.0, 35.0):
        law, y0, f = law_and_engage(gs, reschedule_s=1e9, speed_term_limit_g=limit_g)
        y = y0.copy()
        y[0] += dv
        u[dv] = np.array([law.step(y, 0.0) for _ in range(1000)])
    assert not law.saturated
    d = u[35.0] - u[25.0]
    drift = abs(d[-1] - d[199])                            # from 2 s to 10 s
    integral = abs(law.law.k_integral * law.c_v) * 10.0 * 8.0
    if limit_g < 1.0:
        assert drift < 1e-6
    else:
        assert 0.5 * integral <= drift <= integral


@pytest.mark.parametrize("dv", [2.0, -2.0, -20.0])
def test_the_trims_are_taken_at_the_reference_speed_for_small_speed_changes(gs, dv):
    """Clear what flies (issue 11): the law subtracts the scheduled trims (alpha, elevator) at
    the speed V_t = V - b tanh((V - V_ref) / b), b = ``trim_speed_band_mps``, at the measured
    static pressure. Their change with V is zero to first order at V_ref, as in the cleared
    linear law. Taken at the measured Mach they add K_alpha d(alpha_t)/dV + d(de_t)/dV =
    +1.6e-3 rad per m/s at 15 000 ft / 500 ft/s, three times the designed k_V and of the
    opposite sign. At V_ref +- 2 m/s the trims move 1.3 % of the way to those at the measured
    Mach; at - 20 m/s they follow, 9.6 m/s behind (52 %; the Mach stays in the 0.4-0.5 cell)."""
    band = 10.0
    law, y0, f = law_and_engage(gs, reschedule_s=0.01, trim_speed_band_mps=band)
    y = y0.copy()
    y[0] += dv
    y[6] *= y[0] / y0[0]                                     # the same speed of sound
    law.step(y, 0.0)
    law.step(y, 0.0)                                         # rescheduled at the new speed
    v_t = y[0] - band * math.tanh(dv / band)
    want = gs.at(PS, y[6] * v_t / y[0], 0.30, 1.0)
    measured = gs.at(PS, y[6], 0.30, 1.0)
    for name in ("alpha_trim_rad", "elevator_trim_rad", "nz_trim_g"):
        assert law.fields[name] == pytest.approx(want[name], abs=1e-12), name
        share = (law.fields[name] - f[name]) / (measured[name] - f[name])
        assert share == pytest.approx((v_t - y0[0]) / dv, abs=1e-6), name
    assert abs(law.fields["alpha_trim_rad"] - measured["alpha_trim_rad"]) > 1e-5   # the test can tell


@pytest.mark.parametrize("channel, delta", [("vt_mps", 0.5), ("alpha_rad", math.radians(0.2)),
                                            ("q_rps", math.radians(0.5)), ("nz_g", 0.05)])
def test_the_flown_law_answers_a_measurement_step_as_the_cleared_law_does(gs, channel, delta):
    """Clear what flies (issue 11): a small step in one measurement at 15 000 ft / 500 ft/s,
    flown by ``LongitudinalLaw`` as in flight (rescheduled every 0.2 s at the measured static
    pressure and Mach; the Mach moves with the airspeed), gives the elevator command of the
    linear controller the clearance analyses (``law_linear.linear_controller`` of the
    interpolated law, behind the same input filters, ZOH at 100 Hz) within 2 % of its largest
    deviation over 3 s. Measured: airspeed 1.07 % (the steps are small, as a linearisation's are:
    at 1 and 2 m/s the gains' and the trims' second- and third-order changes give 2.6 and 7.6 %),
    alpha 0.27 %, pitch rate 0.26 %, Nz 0.33 %. With the trims at the measured Mach the airspeed
    step was off by 366 % (the speed feedback the clearance did not see)."""
    from f16_fcs.discrete import input_filters
    from f16_fcs.schedule import MEASUREMENTS

    law, y0, f = law_and_engage(gs, reschedule_s=0.2, trim_speed_band_mps=10.0)
    j = MEASUREMENTS.index(channel)
    y = y0.copy()
    y[j] += delta
    if channel == "vt_mps":
        y[6] *= y[0] / y0[0]                                  # the Mach moves with the airspeed
    n = 300
    u_law = np.array([law.step(y, 0.0) for _ in range(n)]) - f["elevator_trim_rad"]
    sensors = gs.metadata["model_settings"]["sensors"]
    filt = input_filters([(sensors[m]["kind"], float(sensors[m]["bandwidth_rad_s"]),
                           float(sensors[m]["zeta"])) for m in MEASUREMENTS], 0.01)
    dy = y[:5] - y0[:5]
    filt.set_steady(np.zeros(5))
    k = linear_controller(LawPoint.from_schedule(f, gs.constants))
    nk = k.a.shape[0]
    e = scipy.linalg.expm(np.block([[k.a, k.b_y], [np.zeros((5, nk + 5))]]) * 0.01)
    x, u_lin = np.zeros(nk), []
    for _ in range(n):
        yf = filt.output(dy)
        filt.advance(dy)
        u_lin.append(float((k.c @ x)[0] + (k.d_y @ yf)[0]))
        x = e[:nk, :nk] @ x + e[:nk, nk:] @ yf
    u_lin = np.array(u_lin)
    assert np.max(np.abs(u_law - u_lin)) <= 0.02 * np.max(np.abs(u_lin)), (np.max(np.abs(u_law - u_lin)),
                                                                              np.max(np.abs(u_lin)))
