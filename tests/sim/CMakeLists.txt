codrive_add_test(sim_tests
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/tyre_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/car_params_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/actuators_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/brake_blend_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/car_physics_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/estimator_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/maneuvers_test.cpp
  LIBS codrive_sim codrive_control)
# It replaces operator new to count allocations: an executable of its own, so that no other
# test's code is inlined against the replacement.
codrive_add_test(car_dynamics_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/car_dynamics_test.cpp
  LIBS codrive_sim codrive_control)
