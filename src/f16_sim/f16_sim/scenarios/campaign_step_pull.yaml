schema_version: 1
name: campaign_step_pull
description: "Campaign flight (30 s): a 0.5 g step held 8 s and released, a 2 g pull for 3 s and released, a roll doublet; the flight condition and the model come from the campaign's draw"
tags: [campaign, nz_step, release, lateral]
duration_s: 30.0
initial: {altitude_m: 4572.0, airspeed_mps: 152.4, xcg: 0.30, weight_factor: 1.0}
inputs:
  - {channel: nz_cmd_g, kind: pulse, start_s: 1.0, duration_s: 8.0, amplitude: 0.5}
  - {channel: nz_cmd_g, kind: pulse, start_s: 14.0, duration_s: 3.0, amplitude: 1.0}
  - {channel: roll_rate_cmd_rps, kind: doublet, start_s: 23.0, duration_s: 1.0, amplitude: 0.5}
