<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>f16_nodes</name>
  <version>0.1.0</version>
  <description>The ROS 2 nodes of the F-16 SIL graph (plant, AoA estimator, controller, scenario): thin adapters of the ROS-free cores on one frame-synced base, the SIL topic contract and fault injection.</description>
  <maintainer email="f16-sil@example.org">F-16 SIL maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>f16_interfaces</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>f16_plant</exec_depend>
  <exec_depend>f16_fcs</exec_depend>
  <exec_depend>f16_estimator</exec_depend>
  <exec_depend>f16_sim</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-pydantic</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
