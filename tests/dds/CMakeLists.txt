if(NOT TARGET codrive_dds)
  return()  # the DDS layer is not built (CODRIVE_BUILD_DDS)
endif()
codrive_add_test(dds_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/dds_names_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/dds_convert_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/stamp_clock_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/latency_stats_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/dds_config_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/dds_loopback_test.cpp
  LIBS codrive_dds)
# the other process of the two-process loopback test
add_executable(dds_peer ${CMAKE_CURRENT_SOURCE_DIR}/dds_peer.cpp)
target_link_libraries(dds_peer PRIVATE codrive_dds)
add_dependencies(dds_tests dds_peer)
target_compile_definitions(dds_tests PRIVATE CODRIVE_DDS_PEER="$<TARGET_FILE:dds_peer>")
