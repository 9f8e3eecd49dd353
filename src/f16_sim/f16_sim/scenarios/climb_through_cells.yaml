schema_version: 1
name: climb_through_cells
description: pitch up to a climb (0.4 g for 3 s) at 5 000 ft, speed held by the autothrottle, through the 10 000 and 20 000 ft schedule nodes
tags: [climb]
duration_s: 215.0
initial: {altitude_m: 1524.0, airspeed_mps: 180.0, xcg: 0.30, weight_factor: 1.0}
autothrottle: {on_s: 0.0, speed_ref_mps: 180.0}
inputs:
  - {channel: nz_cmd_g, kind: pulse, start_s: 2.0, duration_s: 3.0, amplitude: 0.4}
