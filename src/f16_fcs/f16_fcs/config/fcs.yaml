# Flight control system settings (issue 4). SI units and radians.
schema_version: 1
rate_hz: 100.0                 # controller frame rate
reschedule_s: 0.2              # how often the gains are re-interpolated at the measured ps, Mach
longitudinal:                  # f16_fcs.longitudinal (issue 11)
  speed_term_limit_g: 0.02     # |c_V dV| in the tracked error e = Nz + c_V dV - n_t, i.e. the Nz a
                               # speed change may cost, at most this. Linear in |dV| <= 16.7 m/s
                               # (c_V -1.2e-3 g/(m/s)), so the clearance is unchanged. Measured:
                               # 5 g pull-up release error (low / high qbar) 0.061 / 0.146 g without
                               # the bound, 0.060 / 0.112 g with it; the sweep unchanged (69 / 120).
                               # A 5 m/s bound on V - V_r in the state feedback as well was rejected:
                               # low-energy 4 g turn peak alpha 26.2 -> 27.5 deg (limit + 2 = 27)
  trim_speed_band_mps: 10.0    # b: the law's alpha and elevator trims are taken at the speed
                               # V - b tanh((V - V_ref) / b) (f16_fcs.discrete.trim_mach): the
                               # reference speed to first order, as the clearance analyses the law;
                               # beyond about b they follow V, b behind. Measured (2026-12-17): b 10
                               # m/s: sweep 67 / 120, 5 g release tails 0.047 / 0.090 g, stick-free
                               # throttle ramp |Nz - 1| <= 0.146 g, phugoid decay 0.054 (test);
                               # b 15: 0.069 / 0.087 g, ramp 0.176 g; clipped instead of tanh, b 5 /
                               # 10 / 20: sweep 67 / 65 / 62, the +20 % weight step's Nz growing 1.37x
                               # at b 10; b 0 (the trims at the measured Mach): a neutral phugoid
lateral:                       # f16_fcs.lateral
  k_p: 0.2
  k_phi: 0.15
  k_r: 0.5
  washout_s: 1.0
  k_beta: 1.0                  # rudder per sideslip (rad/rad): holds |beta| < 5 deg in a low-energy roll-out
  bank_hold_pitch_rad: 1.0472  # 60 deg: above this pitch attitude the bank is not held (gimbal)
  qbar_ref_pa: 8955.0          # gains scale with qbar_ref / qbar (15 000 ft / 500 ft/s: scale 1)
  gain_scale_max: 4.0          # ... limited to [1/4, 4]
protection:                    # f16_fcs.protection: AoA and g limits on the Nz command
  alpha_limit_rad: 0.4363      # 25 deg, the F-16 FLCS AoA limit (TP-1538; Stevens & Lewis)
  nz_max_g: 9.0                # total load factor limits at the design weight (F-16: +9 / -3 g)
  nz_min_g: -3.0
  design_weight_factor: 1.0    # above it the limits scale with design / actual weight (n W const)
  alpha_gain_g_per_rad: 11.5   # 0.2 g/deg: the command falls further as alpha + lead q passes the onset
  alpha_lead_s: 0.3            # pitch-rate lead (s): low-energy 4 g turn peak alpha 27.2 -> 26.2 deg
  alpha_onset_rad: 0.0         # at the limit: the on-board model's error near stall. An onset 3 deg
                               # below it trimmed the entry overshoot by 0.3 deg but let a 10 deg vane
                               # bias cut the command before the monitor caught it (0.59 g transient)
autothrottle:                  # f16_fcs.autothrottle (off unless the scenario switches it on)
  k_p_per_mps: 0.02
  k_i_per_m: 0.002
# Valid ranges of the measurements the laws use: a sample outside (or NaN / Inf) is rejected,
# the last good value is held and the channel's fault flag is raised. Physical limits of the
# aircraft and its sensors, not flight-envelope limits.
valid_ranges:
  vt_mps: [20.0, 400.0]
  alpha_rad: [-0.35, 1.57]
  q_rps: [-3.0, 3.0]
  theta_rad: [-1.57, 1.57]
  nz_g: [-5.0, 12.0]
  ps_pa: [1000.0, 110000.0]
  mach: [0.05, 1.2]
  p_rps: [-6.0, 6.0]
  r_rps: [-3.0, 3.0]
  phi_rad: [-3.15, 3.15]
  beta_rad: [-0.6, 0.6]
