codrive_add_test(realtime_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/wall_clock_executor_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/shared_link_test.cpp
  LIBS codrive_realtime)
