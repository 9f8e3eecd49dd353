# Reduced design grid of the regeneration test (test_regeneration.py): 2 x 2 x 2 x 1 nodes.
schema_version: 1
altitude_m: [3048.0, 6096.0]
mach: [0.4, 0.5]
xcg: [0.30, 0.35]
weight_factor: [1.0]
trim_alpha_max_deg: 15.0
