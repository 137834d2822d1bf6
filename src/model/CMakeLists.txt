file(GLOB model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_model STATIC ${model_sources})
codrive_export_library(codrive_model)
target_link_libraries(codrive_model PUBLIC codrive_core yaml-cpp)
