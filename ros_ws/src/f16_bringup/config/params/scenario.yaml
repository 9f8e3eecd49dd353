# Scenario node (f16_sim scenario_node).
/**/scenario:                    # any namespace (f16-sil --namespace)
  ros__parameters:
    use_sim_time: true
    scenario: sil_default          # a shipped name or a file
