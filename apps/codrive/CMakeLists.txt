# What each command does, as a library: the command line below and the Python module (python/)
# call the same functions with the same options.
# The executable is main.cpp, version.cpp and the sub-commands' registrations (cmd_*.cpp).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
list(APPEND cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/version.cpp)
list(REMOVE_ITEM command_sources ${cli_sources})
# codrive drive and codrive plant serve talk DDS: built with the DDS layer only
set(car_process_sources car_process.cpp drive_run.cpp plant_run.cpp)
set(car_process_commands cmd_drive.cpp cmd_plant.cpp cmd_mission.cpp)
if(NOT TARGET codrive_dds)
  list(TRANSFORM car_process_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  list(TRANSFORM car_process_commands PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  list(REMOVE_ITEM command_sources ${car_process_sources})
  list(REMOVE_ITEM cli_sources ${car_process_commands})
endif()
add_library(codrive_commands STATIC ${command_sources})
target_include_directories(codrive_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(codrive_commands PUBLIC codrive_core CLI11::CLI11)
foreach(lib codrive_track codrive_model codrive_solver codrive_planning codrive_control codrive_sim
            codrive_loop codrive_realtime codrive_dds codrive_deploy codrive_identify codrive_report codrive_study)
  if(TARGET ${lib})
    target_link_libraries(codrive_commands PUBLIC ${lib})
  endif()
endforeach()
# The report's plotting library, inlined into each page (Debian: libjs-chart.js).
set(CODRIVE_CHARTJS "/usr/share/javascript/chart.js/chart.min.js" CACHE FILEPATH "Chart.js browser bundle for codrive report")
target_compile_definitions(codrive_commands PRIVATE CODRIVE_CHARTJS="${CODRIVE_CHARTJS}")

add_executable(codrive ${cli_sources})
target_link_libraries(codrive PRIVATE codrive_commands)
target_compile_definitions(codrive PRIVATE CODRIVE_WITH_DDS=$<BOOL:$<TARGET_EXISTS:codrive_dds>>)
install(TARGETS codrive RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The installed program finds its data from where it runs (PREFIX/bin -> PREFIX/share/codrive),
# whatever prefix it was installed to.
file(RELATIVE_PATH data_from_bindir /${CMAKE_INSTALL_BINDIR} /${CODRIVE_INSTALL_DATADIR})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/data_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "CODRIVE_DATA_FROM_BINDIR=\"${data_from_bindir}\"")

# codrive --version: the project version, and git describe of the sources at configure time
# (empty outside a git checkout; nothing is fetched).
set(CODRIVE_GIT_DESCRIBE "")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE CODRIVE_GIT_DESCRIBE
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE git_status)
  if(NOT git_status EQUAL 0)
    set(CODRIVE_GIT_DESCRIBE "")
  endif()
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "CODRIVE_VERSION=\"${PROJECT_VERSION}\";CODRIVE_GIT_DESCRIBE=\"${CODRIVE_GIT_DESCRIBE}\"")
