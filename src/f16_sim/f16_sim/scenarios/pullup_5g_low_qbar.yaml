schema_version: 1
name: pullup_5g_low_qbar
description: 5 g pull-up (4 g command for 3 s), 10 000 ft, 180 m/s (qbar 14.7 kPa)
tags: [pullup]
duration_s: 12.0
initial: {altitude_m: 3048.0, airspeed_mps: 180.0, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: pulse, start_s: 1.0, duration_s: 3.0, amplitude: 4.0}
