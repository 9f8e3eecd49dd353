# F-16 airframe, mass, actuator and leading-edge-flap data: the one source of truth.
# Values are kept in the units they were published in (names say the unit); f16_plant.params
# converts them to SI once, with the factors of f16_plant.units.
# Sources (see shared/docs/f16-validation-numbers.md):
#  - geometry, inertias, xcg_ref: Russell 2003 nlplant.c (= Stevens & Lewis; stanleybak/AeroBenchVVPython
#    subf16_model.py; AlexS12/FlightMechanicsSimulator.jl aircraft.jl)
#  - nominal weight 20 500 lb and nominal CG 0.30 c-bar: this project's decision (Russell: 636.94 slug)
#  - engine angular momentum 160 slug-ft^2/s: Stevens & Lewis (Russell uses 0)
#  - accelerometer 15 ft ahead of the CG: Stevens & Lewis (AeroBench xa = 15 ft)
#  - actuators and LEF: Russell F16_Actuator_Library.mdl / F16Block.mdl and manual sections 2.4-2.5
schema_version: 1
mass:
  weight_lb: 20500.0
  ixx_slug_ft2: 9496.0
  iyy_slug_ft2: 55814.0
  izz_slug_ft2: 63100.0
  ixz_slug_ft2: 982.0
geometry:
  wing_area_ft2: 300.0
  span_ft: 30.0
  mac_ft: 11.32
  xcg_ref_mac: 0.35
  xcg_nominal_mac: 0.30
  accelerometer_ahead_of_cg_ft: 15.0
engine:
  angular_momentum_slug_ft2_s: 160.0
aero:
  aileron_normalisation_deg: 20.0   # tables are the 20-deg-aileron case (project decision)
  rudder_normalisation_deg: 30.0
actuators:            # first order: x_dot = ratelimit(K * (clip(u_cmd) - x))
  elevator: {min_deg: -25.0, max_deg: 25.0, rate_deg_s: 60.0, bandwidth_rad_s: 20.2}
  aileron: {min_deg: -21.5, max_deg: 21.5, rate_deg_s: 80.0, bandwidth_rad_s: 20.2}
  rudder: {min_deg: -30.0, max_deg: 30.0, rate_deg_s: 120.0, bandwidth_rad_s: 20.2}
leading_edge_flap:    # dLEF_cmd = 1.38 * [(2s+7.25)/(s+7.25)] alpha - 9.05 qbar/ps + 1.45 (deg)
  min_deg: 0.0
  max_deg: 25.0
  rate_deg_s: 25.0
  tau_s: 0.136
  alpha_gain: 1.38
  qbar_over_ps_gain_deg: -9.05
  bias_deg: 1.45
  lead_lag_break_rad_s: 7.25
