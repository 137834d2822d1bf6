codrive_add_test(identify_tests
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/levenberg_marquardt_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/block_least_squares_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/identify_model_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/identify_noise_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/log_csv_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_yaml_patch_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/bundled_vehicle_test.cpp
  LIBS codrive_identify codrive_report)
