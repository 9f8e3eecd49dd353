# Design settings of the longitudinal EMF / LQRy gain schedule (issue 3). SI units and radians
# unless a name says otherwise. Each value says where it comes from.
schema_version: 1

synthesis:
  delay_s: 0.08                  # thesis: computation + transport + sampling, 80 ms in total
  filter_pole_ratio: 1.2         # W(s) poles at ratio * omega_z: a milder shaping than the 3x of
                                 # the prototype (design-reference sec. 0); 3x costs the Nz and
                                 # alpha sensor breaks 5-8 dB of gain margin at 15 000 ft / 500 ft/s
  speed_term_g_per_mps: -1.2e-3  # e = Nz + c_V V: stable stick force per knot (design-reference sec. 0,
                                 # lesson 4, gave -6.6e-4 = -2e-4 g per ft/s). Measured (issue 11,
                                 # clearance of 300 points, no theta washout): -6.6e-4 leaves the
                                 # speed mode at -0.0001..-0.004 1/s at 1-g trim alpha above 10 deg
                                 # (the back side of the drag curve); -1.2e-3 moves it to -0.004 or
                                 # beyond; -2e-3 to -0.008 but doubles the Nz of a stick-free speed change.
                                 # Tried and not adopted: an acceleration term c_A dV/dt in e
                                 # (-0.05 g per m/s^2 cleared 273 of 300 points, but a held 1 g pull
                                 # then lost 0.17 g by 5 s at 15 000 ft / 500 ft/s: the speed it bleeds)
  error_max_g: 0.1               # Bryson scaling of the shaped Nz error
  elevator_max_deg: 5.0          # Bryson scaling of the elevator command (per g of error)
  lp_crossover_rad_s: 0.5        # sqrt(q_lp / q_sp): integral vs proportional error penalty
  generator_slow_zeta_min: 0.25  # command generator: slow zeros of (Nz + c_V V)/elevator with less
                                 # damping get this much, so every generator pole is left of
                                 # -0.005 1/s (the slow pair sits near 0.02-0.035 rad/s). Measured at
                                 # 15 000 ft / 500 ft/s: Nz 5 s after a 1 g step 0.958 g (0.08: 0.982 g,
                                 # but generator poles at -0.002 1/s; 0.7: -0.16 g). Used only
                                 # when generator_slow_decay_min_per_s is 0.
  generator_slow_decay_min_per_s: 0.0  # > 0: the slow pair kept and lag-shaped instead of re-damped
                                 # (f16_design.controller.slow_lag): poles of q(s)(s + p) + d s left of
                                 # this. Measured with 0.007 (issue 11, 2026-12-17; not shipped): the
                                 # flown 1 g step at 15 000 ft / 500 ft/s -0.051 -> -0.026 g at 5 s,
                                 # clearance 279 of 300 either way, sweep 5-s error 1/19 -> 8/18, but
                                 # overshoot 34/37 -> 31/36, the low-qbar 5 g release 0.047 -> 0.060 g
                                 # and the low-energy turn at 6 km 25.8 -> 27.4 deg (limit 27)

analysis:
  pade_order: 5                  # eigenvalues, disk margins, step responses (>= 3: issue 3)
  omega_min_rad_s: 1.0e-3        # frequency grid of the margins (exact delay)
  omega_max_rad_s: 316.0
  omega_points: 1200
  step_duration_s: 10.0
  step_dt_s: 0.01
  stick_force_per_g_lbf: 5.0     # pilot path gradient: MIL-F-8785C Table V centre stick, n_L = 9,
                                 # Level 1 band about 3-7 lbf/g (design-reference sec. 4)
  # Sensor dynamics in the analysis model (design-reference sec. 0 and 3.1): rate gyro and
  # accelerometer second order at 80 rad/s, zeta 0.7 (tactical IMU bandwidth, above the 50 rad/s
  # of the first prototype to keep phase near the 2 rad/s crossover); AoA vane first order
  # 30 rad/s (vane + anti-alias filter, lighter than the 10 rad/s of the Stevens-Lewis CAS
  # examples, which costs 14 deg at 2.5 rad/s); airspeed and attitude first order 20 rad/s.
  sensors:
    vt_mps: {kind: first_order, bandwidth_rad_s: 20.0}
    alpha_rad: {kind: first_order, bandwidth_rad_s: 30.0}
    q_rps: {kind: second_order, bandwidth_rad_s: 80.0, zeta: 0.7}
    theta_rad: {kind: first_order, bandwidth_rad_s: 20.0}
    nz_g: {kind: second_order, bandwidth_rad_s: 80.0, zeta: 0.7}

requirements:                    # issue 3; MIL-F-9490D 3.1.3.6, MIL-F-8785C Cat A Level 1
  gain_margin_db: 6.0            # both ways, actuator input and every sensor break
  phase_margin_deg: 45.0
  disk_gain_margin_db: 6.0       # actuator input
  zeta_sp: [0.35, 1.30]
  cap: [0.28, 3.6]               # 1/(g s^2)
  phugoid_zeta_min: 0.04         # every slow (< 0.3 rad/s) oscillatory closed-loop mode
  stability_real_max_1_s: -0.005 # every closed-loop eigenvalue at least this far left (issue 11): a
                                 # neutral mode is not a cleared one; time to half amplitude <= 139 s

tuning:
  # The knob is the target zeros (design-reference sec. 3.4): the short-period pair from a CAP
  # target (omega_z = sqrt(CAP n/alpha), zeta_z) and the long-period zero a_z = factor / T_theta2;
  # with them the LQ weight scale and the speed penalty. Every combination is designed and
  # analysed; the choice is the candidate that meets every requirement with the buffers below and
  # has its closed-loop CAP nearest cap_preferred (log distance); if none does, the one with the
  # smallest total normalised shortfall, and the report lists what it misses.
  cap_target: [0.3, 0.6, 1.0, 1.6]
  zeta_z: 0.7
  a_over_theta2: [1.0, 2.0, 3.0]
  weight_scale: [1.0e-3, 3.0e-3, 1.0e-2]
  speed_max_mps: [4.0]
  cap_preferred: 1.0             # also the command model M(s): omega_m = sqrt(1.0 n/alpha), zeta_z
  buffer_gain_margin_db: 0.5     # kept in hand for the cell-centre check with interpolated gains
  buffer_phase_margin_deg: 3.0
  buffer_zeta: 0.05              # damping band narrowed by this on both sides, and the CAP band by
  buffer_cap_ratio: 1.15         # this factor, for the interpolated gains between the nodes
  # The aero tables' alpha breaks (issue 11): TP-1538 is linear between 5-deg alpha breakpoints,
  # and at 10 deg the airframe goes from statically stable to divergent (10 668 m, xcg 0.35,
  # W 1.2: M_alpha -0.13 1/s^2 at 9.7 deg, +1.60 at 10.05 deg), at 15 deg back (+0.37 at 14.9,
  # -0.68 at 15.7 deg). Clearance points just above 10 deg failed most (trim alpha 10-10.5 deg:
  # 8 of 10; 9.5-10 deg: 0 of 20): their cell's lower-alpha corners fly gains designed for the
  # stable airframe. A node within alpha_break_window_deg of a break on its stable side, with an
  # altitude or Mach neighbour across it, is designed on a partner plant alpha_break_partner_deg
  # across the break (same altitude, xcg, weight; design.break_partners) and must hold on both.
  # Measured (f16-clear, seeds 2026 / 7 / 11): 279 / 268 / 270 of 300 against 268 / 258 / 266
  # without (the generator inverting the partner plant too: 277 / 271 / 268, but a 0.5 g step
  # at 15 000 ft / 500 ft/s, W 1.2 then missed its 5-s error, -0.052 g); with the 15-deg break too
  # 278 / 267 / 268 (measured with that generator; not kept); a 3-deg window 270 / 267 / 272; the
  # partner 0.5 deg across 279 / 264 / 271.
  alpha_breaks_deg: [10.0]
  alpha_break_window_deg: 2.0
  alpha_break_partner_deg: 0.1

clearance:                       # f16-clear: the flown (interpolated) schedule between the nodes (issue 11)
  altitude_m: [1500.0, 12000.0]  # the box the random points are drawn in (uniform)
  mach: [0.2, 0.6]               # 0.6: the TP-1538 database's limit
  xcg: [0.25, 0.38]              # fraction of c-bar
  weight_factor: [0.9, 1.2]      # relative to 20 500 lb; 0.9 = after fuel burn
  trim_alpha_max_deg: 15.0       # inside the envelope: 1-g level trim at or below this (the grid's limit)
  points: 300                    # points inside the envelope
  seed: 2026
