schema_version: 1
name: speed_sweep_9km
description: stick-free level acceleration, throttle ramped up by 0.5 over 90 s, 9 000 m from 150 m/s
tags: [speed_sweep]
duration_s: 120.0
initial: {altitude_m: 9000.0, airspeed_mps: 150.0, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: throttle, kind: ramp, start_s: 5.0, duration_s: 90.0, amplitude: 0.5}
