# AoA estimator node (f16_estimator estimator_node); `settings` (YAML mapping) comes from the scenario.
/**/estimator:                    # any namespace (f16-sil --namespace)
  ros__parameters:
    use_sim_time: true
    max_age_s: 0.06                # a sensor topic older than this at a tick counts as dropped out
