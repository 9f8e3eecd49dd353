# The SIL bring-up description, read by `f16-sil`, the in-process graph and launch/sil.launch.py
# (f16_bringup.bringup.plan; installed to share/f16_bringup/config): which nodes run, as which
# executable, with which parameter file (relative to this file).
# Each node runs as its own process, in this order; the plant starts the flight when the nodes
# named in its ready_subscriptions have subscribed.
schema_version: 1
nodes:
  recorder:   {package: f16_bringup, executable: recorder_node, module: f16_bringup.recorder_node,
               params: params/recorder.yaml}
  plant:      {package: f16_plant, executable: plant_node, module: f16_plant.ros.plant_node,
               params: params/plant.yaml}
  estimator:  {package: f16_estimator, executable: estimator_node, module: f16_estimator.ros.estimator_node,
               params: params/estimator.yaml}
  controller: {package: f16_fcs, executable: controller_node, module: f16_fcs.ros.controller_node,
               params: params/controller.yaml}
  scenario:   {package: f16_sim, executable: scenario_node, module: f16_sim.ros.scenario_node,
               params: params/scenario.yaml}
