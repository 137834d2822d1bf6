codrive_add_bench(control_bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/control_step.cpp
  LIBS codrive_control)
