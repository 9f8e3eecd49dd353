# Scenario node (f16_sim scenario_node).
/**/scenario:                    # any namespace (f16-sil --namespace)
  ros__parameters:
    autostart: true                # managed node: configure + activate itself (f16-sil passes false and
    #                                drives configure / activate, the plant last: f16_bringup.lifecycle)
    cpu_affinity: ""               # CPUs of the process, e.g. "0" (empty: any; f16-sil pins in real-time mode)
    use_sim_time: true
    scenario: sil_default          # a shipped name or a file
