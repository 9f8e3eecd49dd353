schema_version: 1
name: sil_default
description: "SIL default: Nz steps, a 4 g pull-up, AoA vane stuck mid-pull-up at 8.8 s (estimator takes over); 3 000 m, 190 m/s (Mach 0.58, inside the aero database)"
tags: [sil, nz_step, pullup, aoa_fault]
duration_s: 16.0
initial: {altitude_m: 3000.0, airspeed_mps: 190.0, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: pulse, start_s: 1.0, duration_s: 3.0, amplitude: 0.5}
  - {channel: nz_cmd_g, kind: pulse, start_s: 4.0, duration_s: 2.0, amplitude: -0.5}
  - {channel: nz_cmd_g, kind: ramp, start_s: 8.0, duration_s: 2.0, amplitude: 3.0}
  - {channel: nz_cmd_g, kind: step, start_s: 12.0, amplitude: -3.0}
faults:
  - {channel: alpha_rad, kind: stuck, start_s: 8.8}
estimator: {cz_scale: 1.05}
sensors: {seed: 11}
