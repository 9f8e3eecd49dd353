# Recorder node (f16_bringup recorder_node); bag_dir is set per run by f16-sil.
/**/recorder:                    # any namespace (f16-sil --namespace)
  ros__parameters:
    autostart: true                # managed node: configure + activate itself (f16-sil passes false and
    #                                drives configure / activate, the plant last: f16_bringup.lifecycle)
    cpu_affinity: ""               # CPUs of the process, e.g. "0" (empty: any; f16-sil pins in real-time mode)
    use_sim_time: false            # log times come from the /clock messages it records
    poll_s: 0.2
