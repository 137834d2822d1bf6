file(GLOB track_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_track STATIC ${track_sources})
codrive_export_library(codrive_track)
target_link_libraries(codrive_track PUBLIC codrive_core yaml-cpp)
