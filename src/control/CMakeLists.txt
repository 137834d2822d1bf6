# codrive_control: low-level controller (200 Hz), motor controller with traction control (1 kHz),
# baseline low-level controller.
file(GLOB control_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_control STATIC ${control_sources})
codrive_export_library(codrive_control)
target_link_libraries(codrive_control PUBLIC codrive_core codrive_model yaml-cpp Eigen3::Eigen)
