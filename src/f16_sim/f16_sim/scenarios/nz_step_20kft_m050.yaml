schema_version: 1
name: nz_step_20kft_m050
description: 0.5 g Nz step by stick force (5 lbf/g), 20 000 ft, Mach 0.50
tags: [nz_step, stick]
duration_s: 12.0
initial: {altitude_m: 6096.0, airspeed_mps: 158.2, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: stick_force_n, kind: step, start_s: 1.0, amplitude: 11.12}
