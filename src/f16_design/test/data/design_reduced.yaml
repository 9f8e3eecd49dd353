# Reduced copy of f16_design/config/design.yaml for the regeneration test (4 tuning candidates).
# Design settings of the longitudinal EMF / LQRy gain schedule (issue 3). SI units and radians
# unless a name says otherwise. Each value says where it comes from.
schema_version: 1

synthesis:
  delay_s: 0.08                  # thesis: computation + transport + sampling, 80 ms in total
  filter_pole_ratio: 1.2         # W(s) poles at ratio * omega_z: a milder shaping than the 3x of
                                 # the prototype (design-reference sec. 0); 3x costs the Nz and
                                 # alpha sensor breaks 5-8 dB of gain margin at 15 000 ft / 500 ft/s
  speed_term_g_per_mps: -1.2e-3  # -2e-4 g per ft/s (design-reference sec. 0, lesson 4): stable
                                 # stick force per knot; e = Nz + c_V V
  error_max_g: 0.1               # Bryson scaling of the shaped Nz error
  elevator_max_deg: 5.0          # Bryson scaling of the elevator command (per g of error)
  lp_crossover_rad_s: 0.5        # sqrt(q_lp / q_sp): integral vs proportional error penalty
  generator_slow_zeta_min: 0.25  # command generator: slow zeros of (Nz + c_V V)/elevator with less
                                 # damping get this much (>= the 0.04 phugoid floor); more damping
                                 # costs Nz tracking at 5 s (0.7 gives -0.16 g 5 s after a 1 g step)
  generator_slow_decay_min_per_s: 0.0  # 0: the slow pair re-damped (design.yaml)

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
  cap_target: [0.6, 1.6]
  zeta_z: 0.7
  a_over_theta2: [2.0]
  weight_scale: [3.0e-3, 1.0e-2]
  speed_max_mps: [4.0]
  cap_preferred: 1.0             # also the command model M(s): omega_m = sqrt(1.0 n/alpha), zeta_z
  buffer_gain_margin_db: 0.5     # kept in hand for the cell-centre check with interpolated gains
  buffer_phase_margin_deg: 3.0
  buffer_zeta: 0.05              # damping band narrowed by this on both sides, and the CAP band by
  buffer_cap_ratio: 1.15         # this factor, for the interpolated gains between the nodes
