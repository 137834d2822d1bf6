codrive_add_test(cli_tests
  SOURCES cli_test.cpp
  LIBS codrive_core codrive_model codrive_sim nlohmann_json::nlohmann_json)
add_dependencies(cli_tests codrive)
