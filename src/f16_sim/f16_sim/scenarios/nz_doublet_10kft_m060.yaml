schema_version: 1
name: nz_doublet_10kft_m060
description: +-1 g Nz doublet (1 s each way), 10 000 ft, Mach 0.60
tags: [nz_doublet]
duration_s: 12.0
initial: {altitude_m: 3048.0, airspeed_mps: 197.0, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: doublet, start_s: 1.0, duration_s: 1.0, amplitude: 1.0}
