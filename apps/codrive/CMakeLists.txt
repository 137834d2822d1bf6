file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(codrive ${app_sources})
target_link_libraries(codrive PRIVATE codrive_core CLI11::CLI11)
foreach(lib codrive_track codrive_model codrive_solver codrive_planning codrive_control codrive_sim
            codrive_closed_loop codrive_identify codrive_report codrive_study)
  if(TARGET ${lib})
    target_link_libraries(codrive PRIVATE ${lib})
  endif()
endforeach()
# The report's plotting library, inlined into each page (Debian: libjs-chart.js).
set(CODRIVE_CHARTJS "/usr/share/javascript/chart.js/chart.min.js" CACHE FILEPATH "Chart.js browser bundle for codrive report")
target_compile_definitions(codrive PRIVATE CODRIVE_CHARTJS="${CODRIVE_CHARTJS}")
