# AoA estimator node (f16_estimator estimator_node); `settings` (YAML mapping) comes from the scenario.
/**/estimator:                    # any namespace (f16-sil --namespace)
  ros__parameters:
    autostart: true                # managed node: configure + activate itself (f16-sil passes false and
    #                                drives configure / activate, the plant last: f16_bringup.lifecycle)
    cpu_affinity: ""               # CPUs of the process, e.g. "0" (empty: any; f16-sil pins in real-time mode)
    use_sim_time: true
    # max_age_s (s): a sensor topic older than this at a tick counts as dropped out; default
    # f16_plant.transport.MAX_INPUT_AGE_S (0.06), which the offline runner flies too
