codrive_add_bench(bench_report
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/report_page.cpp
  LIBS codrive_report)
# the synthetic runs of the report's tests (written with the real writers)
target_include_directories(bench_report PRIVATE ${PROJECT_SOURCE_DIR}/tests/report)
target_compile_definitions(bench_report PRIVATE CODRIVE_CHARTJS="${CODRIVE_CHARTJS}")
