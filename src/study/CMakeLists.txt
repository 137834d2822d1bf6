# codrive_study: the Monte Carlo study of the closed loop under plant perturbations (codrive study).
file(GLOB study_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_study STATIC ${study_sources})
codrive_export_library(codrive_study)
target_link_libraries(codrive_study PUBLIC codrive_loop codrive_report nlohmann_json::nlohmann_json)
