# codrive_deploy: the stack as processes on the wall clock: the car's computer (drive loop: the
# planner and the controller, with the mission) and the car (plant loop: the four-wheel car, its
# estimator, its actuators and failsafe), whatever carries their messages between processes.
file(GLOB_RECURSE deploy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_deploy STATIC ${deploy_sources})
target_link_libraries(codrive_deploy PUBLIC codrive_realtime codrive_loop)
codrive_export_library(codrive_deploy)
