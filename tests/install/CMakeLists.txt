# The installed package as an outside project sees it (docs/install.md): install_test.sh installs
# this build into a prefix under the test's own directory, builds examples/consumer and a file of
# every installed header against it, runs them and the installed codrive, and removes the
# directory (ctest -L install).
get_property(exported GLOBAL PROPERTY CODRIVE_EXPORTED_LIBRARIES)
string(REPLACE ";" " " exported "${exported}")
add_test(NAME Install.ConsumerBuildsAndRuns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CODRIVE_TEST_TMP_ROOT}/install_test ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER} "${exported}")
set_tests_properties(Install.ConsumerBuildsAndRuns PROPERTIES LABELS install TIMEOUT 900
                     ENVIRONMENT "TMPDIR=${CODRIVE_TEST_TMP_ROOT}")
