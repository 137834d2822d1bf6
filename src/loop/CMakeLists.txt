# codrive_loop: the closed loop. Components (the plant, estimator, MPC-Curv, safety layer, LLC,
# motor controller) on one executor, exchanging messages over links with latencies; observers
# that time, judge, score and log a run; the race set-up before the car moves.
file(GLOB_RECURSE loop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_loop STATIC ${loop_sources})
codrive_export_library(codrive_loop)
target_link_libraries(codrive_loop PUBLIC codrive_sim codrive_control codrive_planning)
