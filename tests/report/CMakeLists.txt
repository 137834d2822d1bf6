codrive_add_test(report_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/report_test.cpp
  LIBS codrive_report)
target_compile_definitions(report_tests PRIVATE CODRIVE_CHARTJS="${CODRIVE_CHARTJS}")
