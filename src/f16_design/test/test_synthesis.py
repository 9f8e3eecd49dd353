"""Synthesis model: the added zeros, LQ asymptotics, and the controller realisation."""

import math

import numpy as np
import pytest
from f16_design.analysis import AnalysisSettings, SensorSpec, closed_loop
from f16_design.controller import MEASUREMENTS, command_generator, law_point, linear_controller
from f16_design.handling import n_alpha_g_per_rad, target_zeros
from f16_design.synthesis import SynthesisSettings, Weights, solve_gains, synthesis_model


def settings(cfg, speed_max_mps=4.0):
    return SynthesisSettings(cfg.analysis.actuator_bandwidth_rad_s, cfg.delay_s, cfg.filter_pole_ratio,
                             cfg.speed_term_g_per_mps, cfg.error_max_g, cfg.elevator_max_rad,
                             cfg.lp_crossover_rad_s, speed_max_mps)


@pytest.fixture(scope="module")
def zeros(ref_plant):
    n_a = n_alpha_g_per_rad(ref_plant.a, ref_plant.airspeed_mps)
    return target_zeros(n_a, cap_target=1.0, zeta=0.7, a_over_theta2=2.0, inv_t_theta2=-ref_plant.a[1, 1])


def nearest(points, targets):
    return np.array([min(points, key=lambda p: abs(p - t)) for t in targets])


def test_target_zeros_follow_cap(ref_plant, zeros):
    """omega_z = sqrt(CAP n/alpha). n/alpha at 15 000 ft / 500 ft/s: 10.49 g/rad with the LEF
    held, 9.95 with it following its schedule (residualised into the 4-state model, as the
    design uses it)."""
    n_a = n_alpha_g_per_rad(ref_plant.a, ref_plant.airspeed_mps)
    assert n_a == pytest.approx(9.945, rel=0.005)
    assert zeros.omega_rad_s == pytest.approx(math.sqrt(n_a), rel=1e-12)
    assert zeros.a_rad_s == pytest.approx(2.0 * -ref_plant.a[1, 1], rel=1e-12)


def test_criterion_has_the_three_added_zeros_within_1pct(ref_plant, zeros, cfg):
    m = synthesis_model(ref_plant, zeros, settings(cfg))
    z = m.criterion_tf_zeros()
    target = zeros.roots()
    got = nearest(z, target)
    assert np.all(np.abs(got - target) <= 0.01 * np.abs(target)), (got, target)


def test_lq_asymptotics_three_poles_go_to_the_zeros(ref_plant, zeros, cfg):
    """Cheap-control limit (Kwakernaak & Sivan): as the criterion weight grows three closed-loop
    poles approach the designed zeros; at 1e6 within 2 %, closer than at 1e2."""
    m = synthesis_model(ref_plant, zeros, settings(cfg, speed_max_mps=1e9))  # no speed penalty
    target = zeros.roots()
    errs = []
    for scale in (1e2, 1e6):
        e = solve_gains(m, Weights.bryson(settings(cfg, 1e9), scale)).e
        got = nearest(e, target)
        errs.append(np.max(np.abs(got - target) / np.abs(target)))
    assert errs[1] < 0.02
    assert errs[1] < errs[0]


def test_controller_reproduces_the_synthesis_closed_loop(ref_plant, zeros, cfg):
    """With ideal sensors and the analysis delay equal to the synthesis 1st-order Pade, plant +
    linear_controller has the eigenvalues of A_s - B_s K, plus the command generator's and the
    target filter's poles, plus -w_a and -2/tau once more (the difference between the true
    actuator / delay states and the controller's models of them is uncontrollable and decays at
    those rates): the controller realisation is the LQ compensator."""
    st_syn = settings(cfg)
    m = synthesis_model(ref_plant, zeros, st_syn)
    res = solve_gains(m, Weights.bryson(st_syn, 3e-3))
    law = law_point(m, res.k, ref_plant, command_model=zeros, speed_term_g_per_mps=cfg.speed_term_g_per_mps,
                    delay_s=cfg.delay_s, actuator_bandwidth_rad_s=st_syn.actuator_bandwidth_rad_s,
                    filter_pole_ratio=cfg.filter_pole_ratio,
                    generator_slow_zeta_min=cfg.generator_slow_zeta_min)
    st = AnalysisSettings(st_syn.actuator_bandwidth_rad_s, cfg.delay_s, 1,
                          {n: SensorSpec("none") for n in MEASUREMENTS})
    a, *_ = closed_loop(ref_plant, linear_controller(law), st)
    got = np.sort_complex(np.linalg.eigvals(a))
    from f16_fcs.law_linear import target_filter_tf
    gen = np.concatenate([np.roots(law.generator_den), np.roots(target_filter_tf(law)[1])])
    extra = [-st_syn.actuator_bandwidth_rad_s, -2.0 / cfg.delay_s]
    want = np.sort_complex(np.concatenate([np.linalg.eigvals(m.a - m.b @ res.k), gen, extra]))
    assert len(got) == len(want)
    for w in want:
        assert np.min(np.abs(got - w)) < 1e-6 * max(1.0, abs(w))


def test_command_generator_references_are_consistent(ref_plant, cfg, zeros):
    """Nz_r + c_V V_r equals the target n_t when no slow zero is re-damped (x_r from N_x / N_e)."""
    num, den, moved = command_generator(ref_plant, omega=zeros.omega_rad_s, zeta=0.7,
                                        speed_term_g_per_mps=cfg.speed_term_g_per_mps,
                                        delay_s=cfg.delay_s,
                                        actuator_bandwidth_rad_s=cfg.analysis.actuator_bandwidth_rad_s,
                                        slow_zeta_min=0.0)
    assert len(moved) == 0
    s = 1j * np.logspace(-2, 1.5, 40)
    h = np.array([np.polyval(r, s) for r in num]) / np.polyval(den, s)
    # Nz of the reference model: c_nz x_r + d_nz * elevator_r, elevator_r = P * actuator * u_ff
    wa, tau = cfg.analysis.actuator_bandwidth_rad_s, cfg.delay_s
    de = h[0] * (1 - s * tau / 2) / (1 + s * tau / 2) * wa / (s + wa)
    nz = ref_plant.c_nz[0] @ h[1:5] + ref_plant.d_nz * de
    lhs = nz + cfg.speed_term_g_per_mps * h[1]
    assert np.allclose(lhs, h[5], rtol=1e-7, atol=1e-9)
    # and (V, alpha, q, theta)_r obey the plant's equations under the delayed, actuated u_ff
    x = h[1:5]
    np.testing.assert_allclose(s * x, ref_plant.a @ x + np.outer(ref_plant.b[:, 0], de), rtol=1e-6, atol=1e-8)
