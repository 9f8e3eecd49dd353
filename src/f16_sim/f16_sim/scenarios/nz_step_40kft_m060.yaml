schema_version: 1
name: nz_step_40kft_m060
description: 0.3 g Nz step, 40 000 ft, Mach 0.60
tags: [nz_step]
duration_s: 12.0
initial: {altitude_m: 12192.0, airspeed_mps: 177.0, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: step, start_s: 1.0, amplitude: 0.3}
