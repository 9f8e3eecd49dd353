schema_version: 1
name: speed_sweep_3km
description: stick-free level acceleration, throttle ramped up by 0.6 over 90 s, 3 000 m from 120 m/s
tags: [speed_sweep]
duration_s: 120.0
initial: {altitude_m: 3000.0, airspeed_mps: 120.0, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: throttle, kind: ramp, start_s: 5.0, duration_s: 90.0, amplitude: 0.6}
