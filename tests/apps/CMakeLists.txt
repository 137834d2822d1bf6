codrive_add_test(cli_tests
  SOURCES cli_test.cpp
  LIBS codrive_core codrive_model codrive_control codrive_sim nlohmann_json::nlohmann_json)
add_dependencies(cli_tests codrive)
codrive_add_test(study_cli_tests
  SOURCES study_cli_test.cpp
  LIBS codrive_core nlohmann_json::nlohmann_json)
add_dependencies(study_cli_tests codrive)
target_compile_definitions(study_cli_tests PRIVATE CODRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
codrive_add_test(report_cli_tests
  SOURCES report_cli_test.cpp
  LIBS codrive_report)
add_dependencies(report_cli_tests codrive)
target_include_directories(report_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/report)
codrive_add_test(report_browser_tests
  SOURCES report_browser_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(report_browser_tests codrive)
codrive_add_test(readme_tests
  SOURCES readme_test.cpp)
codrive_add_test(file_access_tests
  SOURCES file_access_test.cpp)
codrive_add_test(read_once_tests
  SOURCES read_once_test.cpp)
add_dependencies(read_once_tests codrive)
# the fuzz dictionaries' words come from the settings tables (scripts/fuzz.sh)
add_test(NAME SettingsDict.MpcKeys COMMAND codrive_settings_dict mpc_yaml)
set_tests_properties(SettingsDict.MpcKeys PROPERTIES PASS_REGULAR_EXPRESSION "\"stages_1\".*\"tracking_window_s\"|\"tracking_window_s\".*\"stages_1\"")
add_test(NAME SettingsDict.UnknownTargetFails COMMAND codrive_settings_dict nothing)
set_tests_properties(SettingsDict.UnknownTargetFails PROPERTIES WILL_FAIL TRUE)
