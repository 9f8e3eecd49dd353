cmake_minimum_required(VERSION 3.16)
project(f16_interfaces NONE)
# C for the type support; no C++ code of its own (rosidl generates and compiles it)
enable_language(C CXX)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

file(GLOB _msgs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} "msg/*.msg")
list(SORT _msgs)
rosidl_generate_interfaces(${PROJECT_NAME} ${_msgs} DEPENDENCIES std_msgs)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
