schema_version: 1
name: nz_step_15kft_500fps
description: 0.5 g Nz step, 15 000 ft, 500 ft/s (the published point)
tags: [nz_step]
duration_s: 12.0
initial: {altitude_m: 4572.0, airspeed_mps: 152.4, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: step, start_s: 1.0, amplitude: 0.5}
