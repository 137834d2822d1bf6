# codrive_sim: the high-fidelity four-wheel vehicle simulator (plant, actuators, sensors) and its
# standard maneuvers. Deliberately independent of the planning model (src/model).
file(GLOB sim_car_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/car/*.cpp)
add_library(codrive_sim STATIC ${sim_car_sources})
codrive_export_library(codrive_sim)
target_link_libraries(codrive_sim PUBLIC codrive_core yaml-cpp Eigen3::Eigen)
