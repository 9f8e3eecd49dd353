# The default campaign (issue 14), the main job's companion: 500 Latin-hypercube draws of the
# flight condition and the model x 2 flights = 1 000 dispersed 30-s flights, the linear criteria
# at each draw, and worst-case searches of the release error and of the phase margin. `f16-campaign` (or ./scripts/campaign.sh) flies it on Dask.
schema_version: 1
name: default
description: "1 000 dispersed 30-s flights over the envelope (1.5-10 km, Mach 0.3-0.6, xcg 0.25-0.38, weight 0.9-1.2) with aerodynamic, inertia, actuator and delay dispersions"
seed: 2026
samples: 500
sampling: lhs
scenarios: [linear, campaign_step_pull, campaign_vane_failure]   # linear: the flown schedule's
                                   # margins, eigenvalues, CAP on each dispersed aircraft (no flight)
flight:
  altitude_m: {dist: uniform, low: 1500.0, high: 10000.0}
  mach: {dist: uniform, low: 0.3, high: 0.6}
  xcg: {dist: uniform, low: 0.25, high: 0.38}
  weight_factor: {dist: uniform, low: 0.9, high: 1.2}
dispersions:                       # GARTEUR FM-AG11-style tolerances on the build-up
  cx: {dist: normal, mean: 1.0, sd: 0.05}
  cz: {dist: normal, mean: 1.0, sd: 0.05}
  cm_de: {dist: uniform, low: 0.85, high: 1.15}
  cm_q: {dist: uniform, low: 0.8, high: 1.2}
  cm_ref_shift_mac: {dist: truncnorm, mean: 0.0, sd: 0.01, low: -0.02, high: 0.02}
  cy_beta: {dist: uniform, low: 0.8, high: 1.2}
  cl_beta: {dist: uniform, low: 0.8, high: 1.2}
  cn_beta: {dist: uniform, low: 0.8, high: 1.2}
  cl_da: {dist: uniform, low: 0.85, high: 1.15}
  cn_dr: {dist: uniform, low: 0.85, high: 1.15}
  cl_p: {dist: uniform, low: 0.8, high: 1.2}
  cn_r: {dist: uniform, low: 0.8, high: 1.2}
  inertia: {dist: uniform, low: 0.9, high: 1.1}
  elevator_bandwidth: {dist: uniform, low: 0.8, high: 1.2}
  elevator_rate: {dist: uniform, low: 0.9, high: 1.1}
  delay_s: {dist: uniform, low: 0.0, high: 0.02}
trim_alpha_max_deg: 15.0
worst_case:
  - {criterion: release_error_g, scenario: campaign_step_pull, maxiter: 3, popsize: 24, seed: 1}
  - {criterion: lin_phase_margin, scenario: linear, maxiter: 10, popsize: 40, seed: 1}
