codrive_add_test(loop_components_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/loop_components_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/stack_spec_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/settings_tables_test.cpp
  LIBS codrive_loop)
codrive_add_test(closed_loop_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop_test.cpp
  LIBS codrive_loop)
codrive_add_test(emergency_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/emergency_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/plan_history_test.cpp
  LIBS codrive_loop)
codrive_add_test(estimate_log_tests
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/estimate_stamp_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/log_as_recorded_test.cpp
  LIBS codrive_loop)
codrive_add_test(scoring_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scoring_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/mapping_run_test.cpp
  LIBS codrive_loop)
codrive_add_test(safety_faults_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/safety_faults_test.cpp
  LIBS codrive_loop codrive_study)
