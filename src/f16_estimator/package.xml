<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>f16_estimator</name>
  <version>0.1.0</version>
  <description>F-16 angle-of-attack estimation: model-based AoA from the aero database, kinematic AoA rate, complementary filter, vane monitor and switchover (ROS-free).</description>
  <maintainer email="f16-sil@example.org">F-16 SIL maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>f16_plant</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-pydantic</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>


  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
