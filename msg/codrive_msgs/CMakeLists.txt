# The ROS 2 build of the messages (colcon in a ROS 2 workspace). codrive's own build does not use
# this file: src/dds/CMakeLists.txt turns the same .msg files into Cyclone DDS types.
cmake_minimum_required(VERSION 3.8)
project(codrive_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/VehicleState.msg"
  "msg/Targets.msg"
  "msg/Actuators.msg"
  "msg/MissionCommand.msg"
  "msg/MissionState.msg"
  DEPENDENCIES builtin_interfaces std_msgs)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
