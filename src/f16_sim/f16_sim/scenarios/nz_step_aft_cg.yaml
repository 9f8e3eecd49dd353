schema_version: 1
name: nz_step_aft_cg
description: 0.5 g Nz step at aft CG 0.38 (open-loop unstable), 15 000 ft, 500 ft/s
tags: [nz_step, off_nominal]
duration_s: 12.0
initial: {altitude_m: 4572.0, airspeed_mps: 152.4, xcg: 0.38, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: step, start_s: 1.0, amplitude: 0.5}
