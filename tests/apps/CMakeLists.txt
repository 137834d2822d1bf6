codrive_add_test(cli_tests
  SOURCES cli_test.cpp
  LIBS codrive_core)
add_dependencies(cli_tests codrive)
