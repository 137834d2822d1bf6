codrive_add_test(control_tests
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/motor_controller_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/torque_allocator_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/target_sampler_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/acceleration_controller_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/llc_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/llc_config_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/steering_lag_estimator_test.cpp
  LIBS codrive_control)
