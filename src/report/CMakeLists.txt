file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_report STATIC ${report_sources})
codrive_export_library(codrive_report)
target_link_libraries(codrive_report PUBLIC codrive_loop codrive_planning codrive_track nlohmann_json::nlohmann_json)
