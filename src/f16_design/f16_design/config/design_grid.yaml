# Design grid of the longitudinal gain schedule (issue 3). SI units; Mach dimensionless.
# Altitude 5 000..40 000 ft; Mach up to 0.6 (the TP-1538 database's range); the low-speed end of
# each altitude is set by the 1-g trim alpha limit below: points that need more are skipped,
# reported and filled from their neighbour. CG in fractions of c-bar; weight relative to the nominal 20 500 lb.
schema_version: 1
altitude_m: [1524.0, 3048.0, 4572.0, 6096.0, 7620.0, 9144.0, 10668.0, 12192.0]
# 5 000 ft steps (issue 11): the margins between the nodes fail where 1-g trim alpha is 10-15 deg
# and the plant changes fastest with altitude. Measured with f16-clear (300 points; seeds 2026 / 7 /
# 11): the 5-level grid 260 / 246 / 257 pass, this one 268 / 258 / 266; 15 levels (2 500 ft) 264 /
# 255 / 262; 9 Mach levels instead of 5: 258 / 251 / 256; 4 weight levels: 243 (seed 2026).
mach: [0.2, 0.3, 0.4, 0.5, 0.6]
xcg: [0.25, 0.30, 0.35, 0.38]
weight_factor: [0.9, 1.05, 1.2]    # 0.9: after fuel burn (issue 11)
# Nodes are designed up to 22 deg of 1-g trim alpha, beyond the 15 deg flight envelope that the
# clearance and the cell-centre checks cover (design.yaml 'clearance'): a node just outside the
# envelope designed at its own condition interpolates far better than one copied from its
# neighbour (measured: 258 instead of 240 of 300 clearance points meet every requirement, and no
# unstable point instead of 7).
trim_alpha_max_deg: 22.0
