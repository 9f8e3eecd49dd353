<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>f16_bringup</name>
  <version>0.1.0</version>
  <description>Bring-up of the F-16 SIL graph: recorder node (rosbag2 MCAP via rosbags), the multi-process launcher f16-sil, bag reader, plots and metrics from the bag.</description>
  <maintainer email="f16-sil@example.org">F-16 SIL maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>f16_interfaces</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>f16_plant</exec_depend>
  <exec_depend>f16_fcs</exec_depend>
  <exec_depend>f16_estimator</exec_depend>
  <exec_depend>f16_sim</exec_depend>
  <exec_depend>f16_nodes</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-pydantic</exec_depend>
  <exec_depend>python3-rosbags-pip</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
