schema_version: 1
name: nz_step_5kft_m040
description: 0.5 g Nz step and release, 5 000 ft, Mach 0.40
tags: [nz_step]
duration_s: 15.0
initial: {altitude_m: 1524.0, airspeed_mps: 134.2, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: pulse, start_s: 1.0, duration_s: 7.0, amplitude: 0.5}
