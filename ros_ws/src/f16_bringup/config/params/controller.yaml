# Controller node (f16_fcs controller_node). schedule_file defaults to the shipped gain schedule;
# use_estimator / gain_scale come from the scenario.
/**/controller:                    # any namespace (f16-sil --namespace)
  ros__parameters:
    autostart: true                # managed node: configure + activate itself (f16-sil passes false and
    #                                drives configure / activate, the plant last: f16_bringup.lifecycle)
    cpu_affinity: ""               # CPUs of the process, e.g. "0" (empty: any; f16-sil pins in real-time mode)
    use_sim_time: true
    require_pilot: true
    # max_age_s (s): an input older than this at a tick puts the law in failsafe hold; default
    # f16_plant.transport.MAX_INPUT_AGE_S (0.06), which the offline runner flies too
    input_timeout_s: 0.5           # realtime: wall time a frame waits for a late input; lockstep: log only
