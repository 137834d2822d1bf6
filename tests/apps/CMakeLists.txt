codrive_add_test(cli_tests
  SOURCES cli_test.cpp
  LIBS codrive_core nlohmann_json::nlohmann_json)
add_dependencies(cli_tests codrive)
