# codrive_identify: identification of the planning model from driven manoeuvres or logs.
file(GLOB identify_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_identify STATIC ${identify_sources})
codrive_export_library(codrive_identify)
target_link_libraries(codrive_identify PUBLIC codrive_model codrive_sim codrive_track Eigen3::Eigen)
