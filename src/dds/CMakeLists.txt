# codrive_dds: the closed loop's messages over Cyclone DDS, as ROS 2 names and types them
# (docs/deployment.md). The types come from the ROS 2 interface package msg/codrive_msgs at build
# time: msg2idl (ROS 2's own tool) writes IDL, cmake/ros2_dds_idl.py gives it the names ROS 2's
# DDS middleware uses (pkg::msg::dds_::Name_), Cyclone's idlc makes C types of it.
if(NOT CODRIVE_BUILD_DDS)
  return()
endif()

# msg2idl and its modules (rosidl_adapter, catkin_pkg, em) are Debian's, for Debian's Python.
set(CODRIVE_ROSIDL_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python that runs ROS 2's msg2idl.py")
set(msg_package codrive_msgs)
set(msg_package_dir ${PROJECT_SOURCE_DIR}/msg/${msg_package})
set(std_idl_dir ${PROJECT_SOURCE_DIR}/msg/std_idl)            # hand-written standard ROS 2 types
set(ros_copy_dir ${CMAKE_CURRENT_BINARY_DIR}/ros/${msg_package})  # msg2idl writes next to each .msg
set(dds_idl_dir ${CMAKE_CURRENT_BINARY_DIR}/idl)              # IDL in ROS 2's DDS names: idlc's base
set(wrap_script ${PROJECT_SOURCE_DIR}/cmake/ros2_dds_idl.py)
file(MAKE_DIRECTORY ${ros_copy_dir}/msg ${dds_idl_dir})

file(GLOB_RECURSE std_idl_names RELATIVE ${std_idl_dir} CONFIGURE_DEPENDS ${std_idl_dir}/*.idl)
set(dds_idl_files "")
foreach(name ${std_idl_names})
  add_custom_command(OUTPUT ${dds_idl_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${std_idl_dir}/${name} ${dds_idl_dir}/${name}
    DEPENDS ${std_idl_dir}/${name}
    COMMENT "Standard ROS 2 type ${name}"
    VERBATIM)
  list(APPEND dds_idl_files ${dds_idl_dir}/${name})
endforeach()

# msg2idl finds the package of a .msg by its package.xml, copied once for all of them.
add_custom_command(OUTPUT ${ros_copy_dir}/package.xml
  COMMAND ${CMAKE_COMMAND} -E copy ${msg_package_dir}/package.xml ${ros_copy_dir}/package.xml
  DEPENDS ${msg_package_dir}/package.xml
  VERBATIM)
file(GLOB msg_files CONFIGURE_DEPENDS ${msg_package_dir}/msg/*.msg)
foreach(msg ${msg_files})
  get_filename_component(name ${msg} NAME_WE)
  set(ros_idl ${ros_copy_dir}/msg/${name}.idl)
  set(dds_idl ${dds_idl_dir}/${msg_package}/msg/${name}.idl)
  add_custom_command(OUTPUT ${dds_idl}
    COMMAND ${CMAKE_COMMAND} -E copy ${msg} ${ros_copy_dir}/msg/${name}.msg
    COMMAND ${CODRIVE_ROSIDL_PYTHON} ${CODRIVE_MSG2IDL} ${ros_copy_dir}/msg/${name}.msg
    COMMAND ${CODRIVE_ROSIDL_PYTHON} ${wrap_script} ${ros_idl} ${dds_idl} --package ${msg_package}
            --std ${std_idl_names}
    DEPENDS ${msg} ${ros_copy_dir}/package.xml ${wrap_script} ${CODRIVE_MSG2IDL}
    COMMENT "ROS 2 IDL of ${msg_package}/msg/${name}.msg"
    VERBATIM)
  list(APPEND dds_idl_files ${dds_idl})
endforeach()

# Final extensibility: plain CDR, as ROS 2 types are. idlc's outputs mirror the IDL tree
# (codrive_msgs/msg/VehicleState.h ...) under this directory; each depends on every IDL file.
idlc_generate(TARGET ${msg_package}_idl FILES ${dds_idl_files} BASE_DIR ${dds_idl_dir} INCLUDES ${dds_idl_dir}
              DEFAULT_EXTENSIBILITY final)

# The generated types as a static C library (idlc_generate's target only lists the sources).
get_target_property(msg_generated ${msg_package}_idl INTERFACE_SOURCES)
list(FILTER msg_generated INCLUDE REGEX "\\.c$")
add_library(${msg_package}_c STATIC ${msg_generated})
add_dependencies(${msg_package}_c ${msg_package}_idl_generate)
target_include_directories(${msg_package}_c PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
                                                  $<INSTALL_INTERFACE:${CODRIVE_INSTALL_INCLUDEDIR}>)
target_link_libraries(${msg_package}_c PUBLIC CycloneDDS::ddsc)

# codrive's headers here are "dds/NAME.hpp", beside Cyclone's <dds/NAME.h>: the suffix keeps them apart.
file(GLOB dds_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_dds STATIC ${dds_sources})
target_link_libraries(codrive_dds PUBLIC codrive_loop ${msg_package}_c)
codrive_export_library(codrive_dds)
# the generated types go along, as codrive::codrive_msgs_c, their headers beside codrive's
set_target_properties(${msg_package}_c PROPERTIES EXPORT_NAME ${msg_package}_c)
install(TARGETS ${msg_package}_c EXPORT codriveTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${msg_package} DESTINATION ${CODRIVE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/std_msgs ${CMAKE_CURRENT_BINARY_DIR}/builtin_interfaces
        DESTINATION ${CODRIVE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
