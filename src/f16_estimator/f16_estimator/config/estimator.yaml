# AoA estimator settings (issue 5). Angles in the monitor block in degrees (converted on load).
schema_version: 1
order: 2                  # second-order complementary filter: removes a constant rate bias
tau_s: 3.0                # blending time constant, from `f16-aoa-eval --tau-sweep`: least RMS error through
                          # the vane failure in the pull-up among the taus whose 2nd-order filter settles a
                          # 0.2 deg/s rate bias below 0.2 deg within 10 s (3 s: 0.536 deg RMS, 6.1 s;
                          # in the Mach 0.58 pull-up)
zeta: 0.7
cz_scale: 1.0             # model C_Z = cz_scale * database C_Z; the evaluation uses 1.05 (5 % model error)
bias_time_s: 20.0         # model-bias learning while the vane is healthy (design-reference 6.3)
fade_s: 1.5               # switchover fade of the vane-minus-estimate difference
lookback_s: 0.3           # that difference is taken this long before the declaration
rate_filter_s: 0.05       # first-order filter of the differentiated gyro (lever-arm term)
monitor:
  residual_threshold_deg: 3.0
  suspect_threshold_deg: 2.0  # residual over this (not yet declared): the law flies the estimate at once;
  suspect_clear_deg: 1.5      # back on the vane below this. 1.5 deg bounds the nominal residual
                              # (test_no_false_alarm_in_30_min_of_manoeuvring), so nominal flights keep the vane
  persistence_s: 0.10
  range_min_deg: -20.0
  range_max_deg: 90.0
  rate_max_deg_s: 200.0
  stuck_window_s: 0.4
  stuck_spread_deg: 0.005
  stuck_motion_deg: 1.0
  dropout_samples: 5
