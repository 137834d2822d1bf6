# The installed package (docs/install.md): the layers' static libraries and headers, the codrive
# program, the bundled data, and the CMake files with which find_package(codrive) imports them.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CODRIVE_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/codrive)
set(CODRIVE_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/codrive)
set(CODRIVE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/codrive)

# codrive_export_library(codrive_NAME): one call in a layer's CMakeLists.txt, after its
# add_library, exports the library as codrive::NAME (also an alias in the build tree), installs
# the headers of its folder where consumers include them as the sources do ("track/....hpp" with
# include/codrive on the include path) and adds it to the umbrella target codrive::codrive.
function(codrive_export_library target)
  string(REGEX REPLACE "^codrive_" "" name ${target})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  if(folder MATCHES "^\\.\\.")
    message(FATAL_ERROR "codrive_export_library(${target}): a layer lives under src/")
  endif()
  # the source tree's include root, as a path relative to the prefix once installed
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                              $<INSTALL_INTERFACE:${CODRIVE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(codrive::${name} ALIAS ${target})
  install(TARGETS ${target} EXPORT codriveTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CODRIVE_INSTALL_INCLUDEDIR}/${folder}
          FILES_MATCHING PATTERN "*.hpp")
  set_property(GLOBAL APPEND PROPERTY CODRIVE_EXPORTED_LIBRARIES ${target})
endfunction()

# After every layer: the umbrella target, the export set, the package files and the data.
function(codrive_install_package)
  get_property(libraries GLOBAL PROPERTY CODRIVE_EXPORTED_LIBRARIES)
  add_library(codrive_libraries INTERFACE)
  target_link_libraries(codrive_libraries INTERFACE ${libraries})
  set_target_properties(codrive_libraries PROPERTIES EXPORT_NAME codrive)
  add_library(codrive::codrive ALIAS codrive_libraries)
  install(TARGETS codrive_libraries EXPORT codriveTargets)
  install(EXPORT codriveTargets NAMESPACE codrive:: DESTINATION ${CODRIVE_INSTALL_CMAKEDIR})

  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/codriveConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/codriveConfig.cmake
                                INSTALL_DESTINATION ${CODRIVE_INSTALL_CMAKEDIR}
                                PATH_VARS CODRIVE_INSTALL_DATADIR)
  # 0.x: a minor version may break the interface
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/codriveConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/codriveConfig.cmake ${PROJECT_BINARY_DIR}/codriveConfigVersion.cmake
          DESTINATION ${CODRIVE_INSTALL_CMAKEDIR})

  # What the library and the program read at run time: the settings and the tracks and report
  # template (data/tracks/README.md and licenses/ go along with the tracks).
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/config ${PROJECT_SOURCE_DIR}/data DESTINATION ${CODRIVE_INSTALL_DATADIR})
  # where colcon and ROS tools look for an installed package's manifest
  install(FILES ${PROJECT_SOURCE_DIR}/package.xml DESTINATION ${CODRIVE_INSTALL_DATADIR})
endfunction()
