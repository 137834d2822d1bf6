codrive_add_test(core_math_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/periodic_spline_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/angles_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/periodic_spline_properties_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/yaml_strict_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/worker_pool_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/settings_table_test.cpp
  LIBS codrive_core)
