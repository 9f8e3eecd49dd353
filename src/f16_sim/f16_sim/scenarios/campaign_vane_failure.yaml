schema_version: 1
name: campaign_vane_failure
description: "Campaign flight (30 s): the AoA vane sticks at 6 s during a 1 g pull held 8 s; the law flies the estimator's AoA; then a 0.5 g push-over and release"
tags: [campaign, aoa_fault, release]
duration_s: 30.0
initial: {altitude_m: 4572.0, airspeed_mps: 152.4, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: pulse, start_s: 4.0, duration_s: 8.0, amplitude: 1.0}
  - {channel: nz_cmd_g, kind: pulse, start_s: 18.0, duration_s: 6.0, amplitude: -0.5}
faults:
  - {channel: alpha_rad, kind: stuck, start_s: 6.0}
estimator: true
