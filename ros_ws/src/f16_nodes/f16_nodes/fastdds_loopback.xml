<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.14 default participant profile of the SIL graph: UDPv4 on 127.0.0.1 only (no other
     interface, no shared memory). Read through FASTRTPS_DEFAULT_PROFILES_FILE (the 2.x name), set by
     f16_plant.ros.node_util.network_safe_env. Measured (issue 13, tests/test_ros_sockets.py): its
     transport applies with ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT only; under the project's
     LOCALHOST rule rmw_fastrtps keeps the default transports (see the README, "What is bound"). -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>udp_loopback</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="f16_sil_loopback" is_default_profile="true">
    <rtps>
      <userTransports><transport_id>udp_loopback</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
