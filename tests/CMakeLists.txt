# One test executable per layer; each layer folder adds its sources with codrive_add_test.
# Tests write only into their own directory under CODRIVE_TEST_TMP_ROOT (tests/support/temp_dir.hpp),
# which is empty again after a run; TMPDIR points there too, so that a tool a test starts keeps its
# temporary files out of /tmp (a leftover then shows in the build tree).
set(CODRIVE_TEST_TMP_ROOT ${CMAKE_BINARY_DIR}/test_tmp)
file(MAKE_DIRECTORY ${CODRIVE_TEST_TMP_ROOT})  # TMPDIR must exist before any test makes its directory
function(codrive_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
  target_compile_definitions(${name} PRIVATE
    CODRIVE_BINARY="$<TARGET_FILE:codrive>" CODRIVE_TEST_TMP_ROOT="${CODRIVE_TEST_TMP_ROOT}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 900 ENVIRONMENT "TMPDIR=${CODRIVE_TEST_TMP_ROOT}")
endfunction()

foreach(layer core track model solver planning control sim loop realtime dds deploy identify report study apps install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
