# The SIL bring-up description, read by `f16-sil`, the in-process graph and launch/sil.launch.py
# (f16_bringup.bringup.plan; installed to share/f16_bringup/config): which nodes run, as which
# executable, with which parameter file (relative to this file).
# Each node runs as its own process, in this order; the plant starts the flight when the nodes
# named in its ready_subscriptions have subscribed.
schema_version: 1
nodes:
  recorder:   {package: f16_bringup, executable: recorder_node, module: f16_bringup.recorder_node,
               params: params/recorder.yaml}
  plant:      {package: f16_nodes, executable: plant_node, module: f16_nodes.plant_node,
               params: params/plant.yaml}
  estimator:  {package: f16_nodes, executable: estimator_node, module: f16_nodes.estimator_node,
               params: params/estimator.yaml}
  controller: {package: f16_nodes, executable: controller_node, module: f16_nodes.controller_node,
               params: params/controller.yaml}
  scenario:   {package: f16_nodes, executable: scenario_node, module: f16_nodes.scenario_node,
               params: params/scenario.yaml}
