schema_version: 1
name: pullup_5g_high_qbar
description: 5 g pull-up (4 g command for 3 s), 5 000 ft, 200 m/s (Mach 0.59, qbar 21 kPa)
tags: [pullup]
duration_s: 12.0
initial: {altitude_m: 1524.0, airspeed_mps: 200.0, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: pulse, start_s: 1.0, duration_s: 3.0, amplitude: 4.0}
