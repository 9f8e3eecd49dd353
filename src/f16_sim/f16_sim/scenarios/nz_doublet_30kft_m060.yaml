schema_version: 1
name: nz_doublet_30kft_m060
description: +-0.5 g Nz doublet (1.5 s each way), 30 000 ft, Mach 0.60
tags: [nz_doublet]
duration_s: 12.0
initial: {altitude_m: 9144.0, airspeed_mps: 181.9, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: doublet, start_s: 1.0, duration_s: 1.5, amplitude: 0.5}
