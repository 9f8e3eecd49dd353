# Design grid of the longitudinal gain schedule (issue 3). SI units; Mach dimensionless.
# Altitude 5 000..40 000 ft; Mach up to 0.6 (the TP-1538 database's range); the low-speed end of
# each altitude is set by the 1-g trim alpha limit below: points that need more are skipped and
# reported. CG in fractions of c-bar; weight relative to the nominal 20 500 lb.
schema_version: 1
altitude_m: [1524.0, 3048.0, 6096.0, 9144.0, 12192.0]
mach: [0.2, 0.3, 0.4, 0.5, 0.6]
xcg: [0.25, 0.30, 0.35, 0.38]
weight_factor: [1.0, 1.2]
trim_alpha_max_deg: 15.0
