# The Python module `codrive` (docs/python.md), built into this directory of the build tree.
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(codrive_python MODULE NO_EXTRAS ${python_sources})
set_target_properties(codrive_python PROPERTIES OUTPUT_NAME codrive LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(codrive_python PRIVATE codrive_commands)
target_compile_definitions(codrive_python PRIVATE CODRIVE_VERSION="${PROJECT_VERSION}")

# The pytest files, one test each (ctest -R Python): run by Debian's interpreter against the module
# built here and the command line it is checked against; no bytecode or cache is written into the
# sources, temporary files go under the build tree.
if(CODRIVE_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    # the test's temporary directory is removed after it, whatever the outcome
    set(basetemp ${CMAKE_CURRENT_BINARY_DIR}/pytest-${name})
    add_test(NAME Python.${name}
             COMMAND /bin/sh -c "\"$0\" -B -m pytest -q -p no:cacheprovider --basetemp=\"$1\" \"$2\"; rc=$?; rm -rf \"$1\"; exit $rc"
                     ${Python3_EXECUTABLE} ${basetemp} ${test_file})
    set_tests_properties(Python.${name} PROPERTIES TIMEOUT 600
                         ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;CODRIVE_BINARY=$<TARGET_FILE:codrive>")
  endforeach()
endif()
