# Plant node (f16_plant plant_node). The flight's initial condition, duration, step, sensor seed
# and faults come from the scenario node at start-up (parameter service); these are the defaults.
/**/plant:                    # any namespace (f16-sil --namespace)
  ros__parameters:
    autostart: true                # managed node: configure + activate itself (f16-sil passes false and
    #                                drives configure / activate, the plant last: f16_bringup.lifecycle)
    cpu_affinity: ""               # CPUs of the process, e.g. "0" (empty: any; f16-sil pins in real-time mode)
    use_sim_time: false            # the plant owns /clock
    mode: lockstep                 # lockstep | realtime
    frame_s: 0.01                  # control frame (s) = the controller's period
    clock_resend_s: 0.05           # lockstep: re-send /clock after this much wall time without a command
    exit_when_done: true
    # start when these nodes have subscribed (topic:node+node or topic:count): the graph's nodes
    # the frame ticks and the sensor streams, the recorder every topic it must log from the first
    # message (the streams are volatile: what is published before a subscription is not seen)
    ready_subscriptions: "/plant/frame:estimator+controller+scenario+recorder,/clock:recorder,/truth/state:recorder,/truth/odometry:recorder,/diagnostics:recorder,/fcs/actuator_cmd:recorder,/fcs/status:recorder,/estimator/aoa:recorder,/pilot/input:recorder,/plant/inject:recorder,/sensors/imu:estimator+controller+recorder,/sensors/attitude:estimator+controller+recorder,/sensors/static_pressure:estimator+controller+recorder,/sensors/dynamic_pressure:estimator+controller+recorder,/sensors/air_data:estimator+controller+recorder,/sensors/vanes:estimator+controller+recorder,/sensors/surfaces:estimator+controller+recorder"
    # ROS-level faults (sensor faults: parameter `faults`, set by the scenario)
    loss_topics: ""
    loss_probability: 0.0
    delay_topics: ""
    delay_extra_s: 0.0
