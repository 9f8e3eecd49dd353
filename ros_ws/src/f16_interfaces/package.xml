<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>f16_interfaces</name>
  <version>0.1.0</version>
  <description>Typed messages of the F-16 SIL graph (SI units and radians, REP-103; the unit of every
    field is in its name and its comment): the sensor vectors no standard message fits, the frame
    tick, the trim, the truth state, the pilot input, the AoA estimate, the actuator command and
    the control-law status.</description>
  <maintainer email="f16-sil@example.org">F-16 SIL maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
