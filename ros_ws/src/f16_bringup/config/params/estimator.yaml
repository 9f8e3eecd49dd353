# AoA estimator node (f16_estimator estimator_node); `settings` (YAML mapping) comes from the scenario.
/**/estimator:                    # any namespace (f16-sil --namespace)
  ros__parameters:
    use_sim_time: true
    # max_age_s (s): a sensor topic older than this at a tick counts as dropped out; default
    # f16_plant.transport.MAX_INPUT_AGE_S (0.06), which the offline runner flies too
